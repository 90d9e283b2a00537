// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellSurfaceReader's own OBJ and STL parsers against VTK's readers: on every OBJ and
// STL model of Data/ and ../shared/models (and an ASCII STL written from one), the prepared
// surface (points and triangles after prepareSurface) must be bitwise the one that
// vtkOBJReader / vtkSTLReader give. Then the errors for corrupt files: each names the file
// and the line (or byte) and leaves an empty output.
#include "HexShellData.h"
#include "HexShellErrorCatcher.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSTLWriter.h"
#include "vtkSmartPointer.h"

#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace hexshell_test;

namespace
{
vtkSmartPointer<vtkPolyData> prepared(vtkAlgorithm* reader)
{
  reader->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  hexshell::SurfacePreparation report;
  hexshell::SurfacePreparationOptions options;
  options.requireClosed = false;
  std::string why;
  if (!hexshell::prepareSurface(vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0)), out,
        report, why, options))
  {
    std::cout << "prepareSurface: " << why << "\n";
    return nullptr;
  }
  return out;
}

bool sameSurface(const std::string& what, vtkPolyData* a, vtkPolyData* b)
{
  if (!check(what + ": both read", a && b && a->GetNumberOfPoints() > 0))
  {
    return false;
  }
  bool ok = check(what + ": same point count", a->GetNumberOfPoints() == b->GetNumberOfPoints());
  ok &= check(what + ": same triangle count", a->GetNumberOfPolys() == b->GetNumberOfPolys());
  for (vtkIdType i = 0; ok && i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    ok &= check(what + ": point " + std::to_string(i) + " bitwise equal", std::memcmp(p, q, sizeof p) == 0);
  }
  vtkIdType n1, n2;
  const vtkIdType *c1, *c2;
  auto it1 = vtk::TakeSmartPointer(a->GetPolys()->NewIterator());
  auto it2 = vtk::TakeSmartPointer(b->GetPolys()->NewIterator());
  for (it1->GoToFirstCell(), it2->GoToFirstCell(); ok && !it1->IsDoneWithTraversal();
       it1->GoToNextCell(), it2->GoToNextCell())
  {
    it1->GetCurrentCell(n1, c1);
    it2->GetCurrentCell(n2, c2);
    ok &= check(what + ": same triangle", n1 == n2 && std::equal(c1, c1 + n1, c2));
  }
  if (ok)
  {
    std::cout << what << ": " << a->GetNumberOfPoints() << " points, " << a->GetNumberOfPolys()
              << " triangles, bitwise equal\n";
  }
  return ok;
}

bool compareWithVTK(const std::string& path)
{
  vtkNew<vtkHexShellSurfaceReader> ours;
  ours->SetFileName(path.c_str());
  ours->Update();
  vtkSmartPointer<vtkPolyData> theirs;
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".obj") == 0)
  {
    vtkNew<vtkOBJReader> r;
    r->SetFileName(path.c_str());
    theirs = prepared(r);
  }
  else
  {
    vtkNew<vtkSTLReader> r;
    r->SetFileName(path.c_str());
    r->MergingOff();
    theirs = prepared(r);
  }
  return sameSurface(path, ours->GetOutput(), theirs);
}

// Each corrupt file must give an empty output and an error naming `expect`.
bool corruptGivesError(const std::string& name, const std::string& content, const std::string& expect)
{
  const std::string path = outputDir() + "/TestSurfaceReaderFormats_" + name;
  {
    std::ofstream(path, std::ios::binary) << content;
  }
  vtkNew<vtkHexShellSurfaceReader> r;
  hexshell::ErrorCatcher errors;
  errors.attach(r);
  r->SetFileName(path.c_str());
  r->Update();
  const std::string message = errors.message();
  std::cout << name << ": " << message << "\n";
  bool ok = check(name + ": empty output", r->GetOutput()->GetNumberOfPoints() == 0);
  ok &= check(name + ": the error names the file", message.find(path) != std::string::npos);
  ok &= check(name + ": the error says '" + expect + "'", message.find(expect) != std::string::npos);
  return ok;
}

bool corruptFiles()
{
  const std::string tet = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  bool ok = corruptGivesError("index.obj", tet + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 9\n", "line 8");
  ok &= corruptGivesError("relative.obj", tet + "f -1 -2 -5\n", "line 5");
  ok &= corruptGivesError("nan.obj", "v 0 nan 0\n" + tet, "line 1");
  ok &= corruptGivesError("texture.obj", tet + "vt 0 0\nf 1/7 3/8 2/9\nf x 2 4\n", "line 7");
  std::string stl(84, '\0');
  stl[80] = '\xff'; // 255 triangles in a file with none
  ok &= corruptGivesError("count.stl", stl + std::string(60, '\0'), "byte 80");
  ok &= corruptGivesError("ascii.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n", "line 5");
  ok &= corruptGivesError("count.off", "OFF\n4 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n", "line 2");
  ok &= corruptGivesError("count.ply",
    "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
    "property float z\nend_header\n0 0 0\n",
    "too large");
  ok &= corruptGivesError("list.ply",
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n200 0 1 2\n",
    "line 13");
  ok &= corruptGivesError("index.ply",
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n",
    "vertex '5'");
  return ok;
}
}

int TestSurfaceReaderFormats(int, char*[])
{
  bool ok = true;
  std::vector<std::string> files;
  for (const char* name : { "bamboo_pen.obj", "blub_triangulated.obj", "bob_tri.obj",
         "cube_minus_sphere.obj", "goathead.obj" })
  {
    files.push_back(dataDir() + "/" + name);
  }
  for (const char* name : { "armadillo.obj", "boot.obj", "bunny.obj", "cat-low-resolution.obj",
         "cylinder.obj", "falconstatue.obj", "fandisk.obj", "hand_closed.obj", "koala.obj",
         "moai.obj", "rocker-arm.obj", "skull.obj", "sword.obj", "bad/cow.obj",
         "bad/stanford-bunny.obj", "cuboid_torus_with_step.stl", "encrusted_cube.stl",
         "pipe_helix.stl" })
  {
    const std::string path = modelPath(name);
    if (!path.empty())
    {
      files.push_back(path);
    }
  }
  // An ASCII STL: the OBJ model through VTK's writer.
  {
    vtkNew<vtkOBJReader> r;
    r->SetFileName((dataDir() + "/bamboo_pen.obj").c_str());
    vtkNew<vtkSTLWriter> w;
    w->SetInputConnection(r->GetOutputPort());
    w->SetFileTypeToASCII();
    files.push_back(outputDir() + "/TestSurfaceReaderFormats_ascii.stl");
    w->SetFileName(files.back().c_str());
    ok &= check("ASCII STL written", w->Write() == 1);
  }
  for (const std::string& f : files)
  {
    ok &= compareWithVTK(f);
  }
  ok &= corruptFiles();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
