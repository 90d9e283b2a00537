// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellMeshWriter never leaves a partial file: for .inp, .exo and .vtu, a target whose
// folder does not exist, and a target that is a folder (the rename fails after the data were
// written, as on a full or read-only disk; the tests run as root, so permissions cannot
// stand in), each give Write() == 0 and an error, with no file at the target and no
// temporary file beside it. A writable target, for contrast, is written.
#include "HexShellErrorCatcher.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellMeshWriter.h"

#include "vtkCellType.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtksys/Directory.hxx"
#include "vtksys/SystemTools.hxx"

#include <iostream>
#include <string>

using namespace hexshell_test;

namespace
{
vtkNew<vtkUnstructuredGrid> unitHex()
{
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> p;
  const double x[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  for (const auto& c : x)
  {
    p->InsertNextPoint(c);
  }
  g->SetPoints(p);
  const vtkIdType ids[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
  g->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  return g;
}

// Files in `dir` whose name contains `part`.
int filesWith(const std::string& dir, const std::string& part)
{
  vtksys::Directory d;
  int n = 0;
  if (d.Load(dir))
  {
    for (unsigned long i = 0; i < d.GetNumberOfFiles(); ++i)
    {
      n += std::string(d.GetFile(i)).find(part) != std::string::npos ? 1 : 0;
    }
  }
  return n;
}

bool writes(vtkUnstructuredGrid* g, const std::string& path, std::string& message)
{
  vtkNew<vtkHexShellMeshWriter> w;
  hexshell::ErrorCatcher errors;
  errors.attach(w);
  w->SetInputData(g);
  w->SetFileName(path.c_str());
  const int rc = w->Write();
  message = errors.message();
  return rc == 1;
}
}

int TestMeshWriterAtomic(int, char*[])
{
  auto g = unitHex();
  const std::string dir = outputDir() + "/TestMeshWriterAtomic";
  vtksys::SystemTools::RemoveADirectory(dir);
  vtksys::SystemTools::MakeDirectory(dir);
  bool ok = true;
  for (const char* ext : { ".inp", ".exo", ".vtu" })
  {
    std::string message;
    const std::string missing = dir + "/no-such-folder/mesh" + ext;
    ok &= check(std::string(ext) + ": no folder: Write() fails", !writes(g, missing, message));
    ok &= check(std::string(ext) + ": no folder: an error (" + message + ")", !message.empty());
    ok &= check(std::string(ext) + ": no folder: no file", !vtksys::SystemTools::FileExists(missing));

    const std::string folder = dir + "/folder" + ext;
    vtksys::SystemTools::MakeDirectory(folder);
    ok &= check(std::string(ext) + ": a folder as target: Write() fails", !writes(g, folder, message));
    ok &= check(std::string(ext) + ": a folder as target: an error (" + message + ")", !message.empty());
    ok &= check(std::string(ext) + ": a folder as target: it stays a folder",
      vtksys::SystemTools::FileIsDirectory(folder));

    const std::string good = dir + "/mesh" + ext;
    ok &= check(std::string(ext) + ": a writable target is written", writes(g, good, message) &&
        vtksys::SystemTools::FileExists(good, true));
  }
  ok &= check("no temporary file is left", filesWith(dir, "tmp") == 0);
  std::cout << filesWith(dir, "mesh") << " files written, " << filesWith(dir, "tmp")
            << " temporary files left\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
