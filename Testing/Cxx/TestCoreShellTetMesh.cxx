// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/tetmesh's bounds, on the shell between two icospheres (radius 1 and 0.5):
// - estimateShellTetMesh: the shell volume equals the polyhedral volumes' difference to 1e-12
//   relative, and the expected tets and bytes are positive and grow with a smaller volume bound;
// - qualityCpuSeconds: a CPU time too short for TetGen's refinement gives the mesh without
//   the quality bounds (qualityFallback set, tets filling the shell, every input point kept),
//   and no limit gives the quality mesh (qualityFallback empty).
#include "HexShellSphereShell.h"
#include "HexShellTestUtilities.h"
#include "tetmesh/ShellTetMesh.h"

#include <cmath>
#include <iostream>

using namespace hexshell_test;

namespace
{
double polyhedronVolume(const std::vector<double>& x, const std::vector<hexshell::Triangle>& t)
{
  double v = 0.0;
  for (const auto& f : t)
  {
    const double* a = &x[3 * f[0]];
    const double* b = &x[3 * f[1]];
    const double* c = &x[3 * f[2]];
    v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0])) /
      6.0;
  }
  return std::fabs(v);
}
}

int TestCoreShellTetMesh(int, char*[])
{
  std::vector<double> xo, xi;
  std::vector<hexshell::Triangle> to, ti;
  icosphere(3, 1.0, xo, to);
  icosphere(2, 0.5, xi, ti);
  const double expected = polyhedronVolume(xo, to) - polyhedronVolume(xi, ti);
  std::vector<double> xyz = xo;
  xyz.insert(xyz.end(), xi.begin(), xi.end());
  std::vector<hexshell::Triangle> tris = to;
  std::vector<int> labels(to.size(), 1);
  const std::int64_t no = static_cast<std::int64_t>(xo.size() / 3);
  for (auto t : ti)
  {
    for (auto& i : t)
    {
      i += no;
    }
    std::swap(t[1], t[2]);
    tris.push_back(t);
    labels.push_back(0);
  }
  bool ok = true;
  const auto coarse = hexshell::estimateShellTetMesh(xyz, tris, labels, 1e-3, 0);
  const auto fine = hexshell::estimateShellTetMesh(xyz, tris, labels, 1e-4, 0);
  ok &= checkRange("estimated shell volume", coarse.shellVolume, expected * (1 - 1e-12),
    expected * (1 + 1e-12));
  ok &= checkRange("estimated tets", static_cast<double>(coarse.tets), 1.0, 1e9);
  ok &= checkRange("estimated tets, 10x smaller bound", static_cast<double>(fine.tets),
    coarse.tets + 1.0, 1e9);
  ok &= checkRange("estimated bytes", static_cast<double>(coarse.bytes), 1.0, 1e12);

  for (const double cpu : { 0.0, 1e-6 })
  {
    hexshell::ShellTetMeshParams params;
    params.maxVolume = 1e-4;
    params.qualityCpuSeconds = cpu;
    const auto r = hexshell::meshShell(xyz, tris, labels, params);
    std::cout << "CPU limit " << cpu << ": " << r.tets.size() / 4 << " tets, fallback '"
              << r.qualityFallback << "' " << r.message << "\n";
    ok &= checkRange("meshed", r.ok() ? 1 : 0, 1, 1);
    ok &= checkRange("tets", static_cast<double>(r.tets.size() / 4), 1.0, 1e9);
    ok &= checkRange("input points kept", static_cast<double>(r.points.size()),
      static_cast<double>(xyz.size()), 1e12);
#if defined(__unix__) || defined(__APPLE__)
    ok &= checkRange("fell back to the mesh without quality bounds",
      r.qualityFallback.empty() ? 0 : 1, cpu > 0 ? 1 : 0, cpu > 0 ? 1 : 0);
#endif
    double volume = 0.0;
    for (std::size_t t = 0; t + 3 < r.tets.size(); t += 4)
    {
      const double* p[4];
      for (int k = 0; k < 4; ++k)
      {
        p[k] = &r.points[3 * r.tets[t + k]];
      }
      double e[3][3];
      for (int k = 0; k < 3; ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          e[k][c] = p[k + 1][c] - p[0][c];
        }
      }
      volume += (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                  e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                  e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
        6.0;
    }
    ok &= checkRange("tet volume = shell volume", volume, expected * (1 - 1e-9),
      expected * (1 + 1e-9));
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
