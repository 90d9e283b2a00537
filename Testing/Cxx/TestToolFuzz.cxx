// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The hexshell tool on mutated inputs (ReaderFuzzer.h; 8 cases from each of the sphere's OBJ,
// OFF, binary STL and ASCII PLY, fixed seed), each run with a fixed thickness of 60% of the
// diagonal so that a surface that reads is mostly refused soon after (the test stays short):
// every run must end by exit(), not a signal; a failure must say why ("hexshell: ...") and
// leave neither the output file nor a temporary file; a success must leave the output.
#include "HexShellTestUtilities.h"
#include "ReaderFuzzer.h"

#include "vtksys/Directory.hxx"
#include "vtksys/SystemTools.hxx"

#include <cstdlib>
#include <iostream>
#include <string>
#include <sys/wait.h>

using namespace hexshell_test;

int TestToolFuzz(int, char*[])
{
  const std::string dir = outputDir() + "/TestToolFuzz";
  vtksys::SystemTools::RemoveADirectory(dir);
  vtksys::SystemTools::MakeDirectory(dir);
  const std::vector<FuzzSeed> all = sphereSeeds(dir);
  bool ok = true;
  int runs = 0, refused = 0;
  for (const FuzzSeed& seed : all)
  {
    if (seed.extension == ".vtp" || seed.extension == ".vtk" || (seed.extension == ".stl" && !seed.binary) ||
      (seed.extension == ".ply" && seed.binary))
    {
      continue;
    }
    for (std::uint64_t k = 0; k < 8; ++k)
    {
      const std::string input = dir + "/case" + seed.extension;
      const std::string output = dir + "/out.inp";
      const std::string log = dir + "/log.txt";
      writeWholeFile(input, fuzzCase(seed, 1918, k));
      const std::string command = std::string("\"") + HEXSHELL_TOOL + "\" \"" + input +
        "\" --thickness 60% --adaptive-thickness off --layers 1 -o \"" + output + "\" > \"" + log + "\" 2>&1";
      const int status = std::system(command.c_str());
      ++runs;
      const std::string label = seed.extension + " case " + std::to_string(k);
      const std::string messages = readWholeFile(log);
      const bool exited = WIFEXITED(status) && WEXITSTATUS(status) < 128;
      ok &= check(label + ": the tool exited (no signal; status " + std::to_string(status) + ")", exited);
      if (exited && WEXITSTATUS(status) == 0) // a mutation that still meshes
      {
        ok &= check(label + ": success writes the output", vtksys::SystemTools::FileExists(output));
        vtksys::SystemTools::RemoveFile(output);
        continue;
      }
      ok &= check(label + ": a message", messages.find("hexshell:") != std::string::npos);
      ok &= check(label + ": no output file after an error", !vtksys::SystemTools::FileExists(output));
      refused += messages.find(input) != std::string::npos ? 1 : 0;
      vtksys::Directory d;
      d.Load(dir);
      for (unsigned long i = 0; i < d.GetNumberOfFiles(); ++i)
      {
        ok &= check(label + ": no temporary file (" + d.GetFile(i) + ")",
          std::string(d.GetFile(i)).find("tmp") == std::string::npos);
      }
    }
  }
  std::cout << runs << " runs of the tool, " << refused << " refused naming the input, the others "
            << "after reading it\n";
  ok &= check("a few dozen runs", runs >= 24);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
