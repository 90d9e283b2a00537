// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The exported .inp in a solver, against an exact solution: a thick spherical shell under
// internal pressure. M0 is a generated sphere of radius A (the cube-sphere with its exact
// polycube map), the shell grows outward by the thickness T (model units, exact: adaptive
// thickness off), so the inner and outer radii are A and B = A + T. vtkHexShellMesher meshes it
// with L layers, vtkHexShellMeshWriter writes the .inp, and CalculiX (ccx) solves the linear
// elastic problem with the pressure P on M0_SURFACE (*DSLOAD) and three nodes holding the six
// rigid motions (3-2-1: no reaction, since a uniform pressure on a closed surface has no
// resultant). The displacement's rigid part is undefined in that problem, so its least-squares
// rigid motion against the exact field is taken out; then the radial displacement of every node
// is compared with Lame's solution
//   u(r) = P A^3 / (E (B^3 - A^3)) ((1 - 2 nu) r + (1 + nu) B^3 / (2 r^2)),
// relative to u(A) (worst node). Asserted: within 2% at L = 3; at L = 6 within 1% and at most
// 0.8 times the L = 3 error (more layers: better). The sphere is coarse (16 x 16 quads a cube
// face) so that it runs in seconds; its faceting bounds the error from below.
// Returns 125 (skipped) where ccx is not installed (Debian calculix-ccx).
#include "HexShellTestUtilities.h"
#include "vtkHexShellMeshWriter.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellShapeSource.h"

#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

using namespace hexshell_test;

namespace
{
const double A = 1.0, T = 0.5, B = A + T; // radii (model units)
const double E = 1000.0, NU = 0.3, P = 1.0; // Young's modulus, Poisson's ratio, pressure

double lame(double r)
{
  return P * A * A * A / (E * (B * B * B - A * A * A)) *
    ((1 - 2 * NU) * r + (1 + NU) * B * B * B / (2 * r * r));
}

// The 3-2-1 supports: the node of largest x (all three), of smallest x (y, z), of largest y (z).
std::string supports(vtkPoints* pts)
{
  vtkIdType ids[3] = { 0, 0, 0 };
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    pts->GetPoint(i, p);
    if (p[0] > (pts->GetPoint(ids[0], q), q[0]))
      ids[0] = i;
    if (p[0] < (pts->GetPoint(ids[1], q), q[0]))
      ids[1] = i;
    if (p[1] > (pts->GetPoint(ids[2], q), q[1]))
      ids[2] = i;
  }
  std::ostringstream s;
  s << ids[0] + 1 << ", 1, 3\n" << ids[1] + 1 << ", 2, 3\n" << ids[2] + 1 << ", 3, 3\n";
  return s.str();
}

void writeJob(const std::string& path, const std::string& boundary)
{
  std::ofstream os(path);
  os << "*INCLUDE, INPUT=mesh.inp\n"
        "*MATERIAL, NAME=ELASTIC\n*ELASTIC\n"
     << E << ", " << NU
     << "\n*SOLID SECTION, ELSET=SHELL, MATERIAL=ELASTIC\n"
        "*BOUNDARY\n"
     << boundary
     << "*STEP\n*STATIC\n*DSLOAD\nM0_SURFACE, P, " << P
     << "\n*NODE PRINT, NSET=ALLNODES\nU\n*END STEP\n";
}

// The displacements of the .dat file's `*NODE PRINT` block: node id (from 1) to (ux, uy, uz).
std::map<long, std::array<double, 3>> readDisplacements(const std::string& path)
{
  std::map<long, std::array<double, 3>> u;
  std::ifstream in(path);
  std::string line;
  bool inBlock = false;
  while (std::getline(in, line))
  {
    if (line.find("displacements") != std::string::npos)
    {
      inBlock = true;
      continue;
    }
    std::istringstream s(line);
    long id;
    std::array<double, 3> v;
    if (inBlock && (s >> id >> v[0] >> v[1] >> v[2]))
      u[id] = v;
  }
  return u;
}

// The largest |u_r - u(r)| / u(A) over the nodes, after the least-squares rigid motion
// (t + w x p) of the difference to the exact field is taken out; -1 without a full result.
double radialError(vtkPoints* pts, const std::map<long, std::array<double, 3>>& u)
{
  const vtkIdType n = pts->GetNumberOfPoints();
  if (static_cast<vtkIdType>(u.size()) != n)
    return -1;
  Eigen::MatrixXd G(3 * n, 6);
  Eigen::VectorXd d(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const std::array<double, 3>& ui = u.at(i + 1);
    for (int c = 0; c < 3; ++c)
      d(3 * i + c) = ui[c] - lame(r) * p[c] / r;
    // Rows of t + w x p.
    G.block(3 * i, 0, 3, 6) << 1, 0, 0, 0, p[2], -p[1], 0, 1, 0, -p[2], 0, p[0], 0, 0, 1, p[1],
      -p[0], 0;
  }
  const Eigen::VectorXd rigid = G.colPivHouseholderQr().solve(d);
  const Eigen::VectorXd rest = d - G * rigid;
  double worst = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double radial =
      (rest(3 * i) * p[0] + rest(3 * i + 1) * p[1] + rest(3 * i + 2) * p[2]) / r;
    worst = std::max(worst, std::fabs(radial) / lame(A));
  }
  return worst;
}

// Meshes the shell with `layers` layers, runs ccx on it; the worst radial error, or -1.
double solve(vtkHexShellShapeSource* sphere, int layers, const std::string& ccx)
{
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputConnection(sphere->GetOutputPort());
  mesher->SetThicknessUnitsToModelUnits();
  mesher->SetThickness(T);
  mesher->SetAdaptiveThickness(false);
  mesher->SetNumberOfLayers(layers);
  mesher->Update();
  vtkUnstructuredGrid* hex = mesher->GetOutput();
  if (!check("L = " + std::to_string(layers) + ": hex mesh", hex->GetNumberOfCells() > 0))
    return -1;
  const std::string dir = outputDir() + "/CalculiXSphereShell_L" + std::to_string(layers);
  ::mkdir(dir.c_str(), 0755);
  vtkNew<vtkHexShellMeshWriter> writer;
  writer->SetInputData(hex);
  writer->SetFileName((dir + "/mesh.inp").c_str());
  if (!check("L = " + std::to_string(layers) + ": .inp written", writer->Write() == 1))
    return -1;
  writeJob(dir + "/job.inp", supports(hex->GetPoints()));
  std::remove((dir + "/job.dat").c_str());
  const std::string command =
    "cd '" + dir + "' && OMP_NUM_THREADS=1 '" + ccx + "' -i job > job.log 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log(dir + "/job.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  const bool ran = status == 0 && text.find("*ERROR") == std::string::npos &&
    text.find("Job finished") != std::string::npos;
  if (!check("L = " + std::to_string(layers) + ": ccx ran (" + dir + "/job.log)", ran))
    return -1;
  const double error = radialError(hex->GetPoints(), readDisplacements(dir + "/job.dat"));
  std::cout << "L = " << layers << ": " << hex->GetNumberOfCells() << " hexes, "
            << hex->GetNumberOfPoints() << " nodes, worst radial error " << 100 * error
            << "% of u(A) = " << lame(A) << std::endl;
  return error;
}
}

int TestCalculiXSphereShell(int, char*[])
{
  const char* env = std::getenv("HEXSHELL_CCX");
  const std::string ccx = env && *env ? env : "ccx";
  if (std::system(("command -v '" + ccx + "' > /dev/null 2>&1").c_str()) != 0)
  {
    std::cout << "SKIPPED: CalculiX (" << ccx << ") not found; install calculix-ccx" << std::endl;
    return 125;
  }
  vtkNew<vtkHexShellShapeSource> sphere;
  sphere->SetShapeToCubeSphere();
  sphere->SetRadius(A);
  sphere->SetResolution(16);
  sphere->GeneratePolycubeMapOn();
  bool ok = true;
  const double e3 = solve(sphere, 3, ccx);
  const double e6 = solve(sphere, 6, ccx);
  ok &= checkRange("L = 3: radial displacement within 2% of Lame's", e3, 0, 0.02);
  ok &= checkRange("L = 6: radial displacement within 1% of Lame's", e6, 0, 0.01);
  ok &= checkRange("L = 6: error at most 0.8 times L = 3's", e6, 0, 0.8 * e3);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
