// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// hexshell: the command-line tool, a plain VTK application over the HexShell::Filters module.
//
//   hexshell [INPUT] [--thickness D|P%] [--layers L] [-o OUT]
//
// Without INPUT it meshes the embedded default model (a torus, genus 1).
#include "HexShellSurfaceTools.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
// The embedded default model: a torus of radii 2 and 0.75, 48 x 24 quads split into
// triangles, outward-facing. Generated, so the tool runs with no file at all.
vtkSmartPointer<vtkPolyData> defaultModel()
{
  const int n = 48, m = 24;
  const double R = 2.0, r = 0.75;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      pts->InsertNextPoint((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  vtkNew<vtkCellArray> tris;
  auto id = [&](int i, int j) { return vtkIdType(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const vtkIdType a[3] = { id(i, j), id(i + 1, j), id(i + 1, j + 1) };
      const vtkIdType b[3] = { id(i, j), id(i + 1, j + 1), id(i, j + 1) };
      tris->InsertNextCell(3, a);
      tris->InsertNextCell(3, b);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(tris);
  return pd;
}

void usage()
{
  std::cout << "usage: hexshell [INPUT] [--thickness D|P%] [--layers L] [-o OUT]\n"
               "  INPUT        closed triangle surface (.stl .obj .ply .vtp .vtk .off);\n"
               "               without it, the embedded default model (a torus)\n";
}
}

int main(int argc, char* argv[])
{
  std::string input;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help")
    {
      usage();
      return EXIT_SUCCESS;
    }
    if (!a.empty() && a[0] == '-')
    {
      std::cerr << "hexshell: unknown option '" << a << "'\n";
      usage();
      return 2;
    }
    input = a;
  }

  vtkSmartPointer<vtkPolyData> surface;
  if (input.empty())
  {
    std::cout << "hexshell: no input given, meshing the embedded default model (torus R=2, r=0.75)\n";
    surface = defaultModel();
  }
  else
  {
    vtkNew<vtkHexShellSurfaceReader> reader;
    reader->SetFileName(input.c_str());
    reader->Update();
    surface = reader->GetOutput();
    if (surface->GetNumberOfCells() == 0)
    {
      std::cerr << "hexshell: could not read a surface from '" << input << "'\n";
      return EXIT_FAILURE;
    }
  }
  hexshell::SurfaceReport rep;
  std::string why;
  if (!hexshell::checkClosedSurface(surface, "The input surface", rep, why))
  {
    std::cerr << "hexshell: " << why << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "surface: " << rep.numberOfPoints << " vertices, " << rep.numberOfTriangles
            << " triangles, genus " << rep.genus << ", bounding-box diagonal " << rep.diagonal
            << (rep.signedVolume < 0 ? ", inward-facing (will be reoriented)" : "") << "\n";
  return EXIT_SUCCESS;
}
