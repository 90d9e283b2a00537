// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The inputs that crashed, aborted or hung a reader once (Testing/Data/ReaderRegression: face
// and texture indices out of range, counts that the file cannot hold, a face index past the
// int range in PLY, a huge point count and a corrupt zlib block header in VTP), each read by
// vtkHexShellSurfaceReader: no crash, and either an error naming the file with an empty
// output, or a valid triangle surface. With an argument, that one file (CTest runs each file as
// its own test, Cxx.ReaderRegression.<file>); without, it checks that the files are there and
// small.
#include "HexShellTestUtilities.h"
#include "ReaderFuzzer.h"

#include "vtksys/Directory.hxx"

#include <iostream>
#include <string>
#include <vector>

using namespace hexshell_test;

int TestReaderRegression(int argc, char* argv[])
{
  const std::string dir = std::string(HEXSHELL_DATA_DIR) + "/../Testing/Data/ReaderRegression";
  std::vector<std::string> files;
  if (argc > 1)
  {
    files.push_back(dir + "/" + argv[1]);
  }
  else
  {
    vtksys::Directory d;
    d.Load(dir);
    for (unsigned long i = 0; i < d.GetNumberOfFiles(); ++i)
    {
      const std::string name = d.GetFile(i);
      if (name[0] != '.')
      {
        files.push_back(dir + "/" + name);
      }
    }
  }
  Tally tally;
  bool ok = check("regression files found", !files.empty());
  for (const std::string& f : files)
  {
    // Without an argument, only that the files are there and small (CTest reads each).
    const std::size_t size = readWholeFile(f).size();
    ok &= argc > 1 ? readCase(f, f, tally) : check(f + ": small (" + std::to_string(size) + " bytes)", size > 0 && size < 16384);
  }
  std::cout << tally.cases << " files: " << tally.read << " read, " << tally.refused
            << " refused with an error, " << tally.broken << " broken\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
