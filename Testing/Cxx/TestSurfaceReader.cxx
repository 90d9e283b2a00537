// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellSurfaceReader and vtkOFFReader on every shared model: the counts, genus and
// orientation must be those listed in ../shared/models/README.md (exactly: they are integers),
// and the bad models must be read but found invalid for the reason the README gives.
#include "HexShellData.h"
#include "HexShellTestUtilities.h"
#include "vtkOFFReader.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <fstream>
#include <iostream>

using namespace hexshell_test;

namespace
{
struct Expected
{
  const char* file;
  long long v, f;
  int genus;
  int orientation; // +1 out, -1 in
};

bool checkOFFParsing()
{
  const std::string path = outputDir() + "/TestSurfaceReader_quad.off";
  {
    std::ofstream out(path);
    out << "# a unit tetrahedron with a quad comment\nOFF\n4 4 6\n0 0 0\n1 0 0 # x\n0 1 0\n0 0 1\n"
           "3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  }
  vtkNew<vtkOFFReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  bool ok = check("OFF: 4 points", r->GetOutput()->GetNumberOfPoints() == 4);
  ok &= check("OFF: 4 faces", r->GetOutput()->GetNumberOfPolys() == 4);
  ok &= check("OFF: CanReadFile", vtkOFFReader::CanReadFile(path.c_str()) == 1);

  const std::string bad = outputDir() + "/TestSurfaceReader_bad.off";
  {
    std::ofstream out(bad);
    out << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  }
  vtkNew<vtkOFFReader> rb;
  rb->SetFileName(bad.c_str());
  std::cout << "(an error about an index outside [0, 2] is expected next)\n";
  rb->Update();
  ok &= check("OFF: bad index gives empty output", rb->GetOutput()->GetNumberOfCells() == 0);
  return ok;
}
}

int TestSurfaceReader(int, char*[])
{
  bool ok = checkOFFParsing();

  const Expected models[] = {
    { "cuboid_torus_with_step.stl", 26, 52, 1, 1 },
    { "eight.off", 766, 1536, 2, 1 },
    { "bunny.obj", 3301, 6598, 0, 1 },
    { "fertility.off", 4494, 9000, 4, 1 },
    { "bob_tri.obj", 5344, 10688, 1, 1 },
    { "fandisk.obj", 6475, 12946, 0, 1 },
    { "blub_triangulated.obj", 7106, 14208, 0, 1 },
    { "kitten.nf20k.off", 10000, 20000, 1, 1 },
    { "rocker-arm.obj", 10044, 20088, 1, 1 },
    { "armadillo.obj", 14587, 29170, 0, 1 },
    { "moai.obj", 17385, 34766, 0, -1 },
    { "skull.obj", 49999, 100002, 2, 1 },
  };
  int skipped = 0;
  for (const Expected& e : models)
  {
    const std::string path = modelPath(e.file);
    if (path.empty())
    {
      ++skipped;
      continue;
    }
    auto pd = readSurface(path);
    if (!pd)
    {
      ok = false;
      continue;
    }
    hexshell::SurfaceReport rep;
    std::string why;
    const bool valid = hexshell::checkClosedSurface(pd, e.file, rep, why);
    ok &= check(std::string(e.file) + " valid: " + why, valid);
    ok &= checkNear(std::string(e.file) + " points", double(rep.numberOfPoints), double(e.v), 0);
    ok &= checkNear(std::string(e.file) + " triangles", double(rep.numberOfTriangles), double(e.f), 0);
    ok &= checkNear(std::string(e.file) + " genus", rep.genus, e.genus, 0);
    ok &= check(std::string(e.file) + " orientation", (rep.signedVolume > 0 ? 1 : -1) == e.orientation);
    std::cout << e.file << ": V " << rep.numberOfPoints << " F " << rep.numberOfTriangles << " genus "
              << rep.genus << " volume " << rep.signedVolume << "\n";
  }

  // The bad models: read, but rejected for the README's reasons.
  const std::string openBunny = modelPath("bad/stanford-bunny.obj");
  if (!openBunny.empty())
  {
    auto pd = readSurface(openBunny);
    hexshell::SurfaceReport rep;
    std::string why;
    ok &= check("open bunny rejected", pd && !hexshell::checkClosedSurface(pd, "bunny", rep, why));
    ok &= checkNear("open bunny boundary edges", double(rep.boundaryEdges), 223, 0);
    ok &= check("open bunny message names the holes: " + why, why.find("open") != std::string::npos);
  }
  const std::string cow = modelPath("bad/cow.obj");
  if (!cow.empty())
  {
    auto pd = readSurface(cow);
    hexshell::SurfaceReport rep;
    std::string why;
    ok &= check("cow rejected", pd && !hexshell::checkClosedSurface(pd, "cow", rep, why));
    ok &= checkNear("cow pinched vertices", double(rep.nonManifoldVertices), 1, 0);
    ok &= checkNear("cow boundary edges", double(rep.boundaryEdges), 0, 0);
  }
  if (skipped)
  {
    std::cout << skipped << " shared models were absent and skipped\n";
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
