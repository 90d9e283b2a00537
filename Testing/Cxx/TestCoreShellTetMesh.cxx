// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/tetmesh's bounds, on the shell between two icospheres (radius 1 and 0.5):
// - estimateShellTetMesh: the shell volume equals the polyhedral volumes' difference to 1e-12
//   relative, and the expected tets and bytes are positive and grow with a smaller volume bound;
// - the memory model from counts (max(4 tets per point, volume / bound), 700 bytes per tet and
//   200 per point) and checkTetMeshMemory: a run that fits, one refused with a larger tet edge
//   length that then fits, one refused where only fewer points help; HEXSHELL_MEMORY_LIMIT
//   read with its K / M / G suffixes, an unreadable value ignored;
// - qualityCpuSeconds: a CPU time too short for TetGen's refinement gives the mesh without
//   the quality bounds (qualityFallback set, tets filling the shell, every input point kept),
//   and no limit gives the quality mesh (qualityFallback empty).
#include "HexShellSphereShell.h"
#include "HexShellTestUtilities.h"
#include "tetmesh/ShellTetMesh.h"

#include <cmath>
#include <cstdlib>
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

bool checkMemoryModel()
{
  bool ok = true;
  // 1000 points, shell volume 10, the bound of a regular tet of edge h (volume 1e-3).
  const double h = std::cbrt(6.0 * std::sqrt(2.0) * 1e-3);
  const auto e = hexshell::estimateShellTetMesh(1000, 10.0, 1e-3);
  ok &= checkRange("tets from counts (max(4 x 1000, 10 / 1e-3))", static_cast<double>(e.tets),
    9999.0, 10001.0);
  ok &= checkRange("bytes from counts (700 x 10000 + 200 x 1000)", static_cast<double>(e.bytes),
    7.2e6 - 1.0, 7.2e6 + 1.0);
  const auto coarseBound = hexshell::estimateShellTetMesh(1000, 10.0, 1e-2);
  ok &= checkRange("tets where the points are the finer (4 x 1000)",
    static_cast<double>(coarseBound.tets), 4000, 4000);
  const auto none = hexshell::estimateShellTetMesh(1000, 10.0, 0.0);
  ok &= checkRange("tets without a volume bound", static_cast<double>(none.tets), 4000, 4000);

  // Fits: 1 MB resident + 7.2 MB < 20 MB; no limit (0) fits too.
  auto c = hexshell::checkTetMeshMemory(e, h, 1000000, 20000000, "The test mesh");
  ok &= checkRange("fits under 20 MB", c.fits ? 1 : 0, 1, 1);
  ok &= checkRange("expected peak (bytes)", c.peakBytes, 8.2e6 - 1, 8.2e6 + 1);
  ok &= checkRange("no message where it fits", static_cast<double>(c.message.size()), 0, 0);
  ok &= checkRange("no limit: fits", hexshell::checkTetMeshMemory(e, h, 0, 0, "x").fits ? 1 : 0, 1, 1);

  // 8 MB: 0.9 x 7 MB left, less 200 bytes per point, holds 8714.29 tets of the bound: a tet
  // edge of h x cbrt(10000 / 8714.29) = 1.04696 h.
  c = hexshell::checkTetMeshMemory(e, h, 1000000, 8000000, "The test mesh");
  std::cout << c.message << "\n";
  ok &= checkRange("refused under 8 MB", c.fits ? 1 : 0, 0, 0);
  ok &= checkRange("larger tet edge / h", c.edgeLength / h, 1.0469, 1.0470);
  ok &= checkRange("message names the estimate, the limit and the edge",
    c.message.find("The test mesh would need about 10000 tets") == 0 &&
        c.message.find("8.2 MB") != std::string::npos &&
        c.message.find("8 MB allowed") != std::string::npos &&
        c.message.find("of " + std::to_string(c.edgeLength).substr(0, 5)) != std::string::npos
      ? 1
      : 0,
    1, 1);
  const double vBound = c.edgeLength * c.edgeLength * c.edgeLength / (6.0 * std::sqrt(2.0));
  const auto after = hexshell::estimateShellTetMesh(1000, 10.0, vBound);
  const auto recheck = hexshell::checkTetMeshMemory(after, c.edgeLength, 1000000, 8000000, "x");
  ok &= checkRange("with that edge it fits", recheck.fits ? 1 : 0, 1, 1);
  ok &= checkRange("and takes 90% of what is left", static_cast<double>(after.bytes),
    0.9 * 7e6 - 700, 0.9 * 7e6 + 700);

  // 3 MB: 0.9 x 2 MB left holds 600 points of 3000 bytes, whatever the edge.
  c = hexshell::checkTetMeshMemory(e, h, 1000000, 3000000, "The test mesh");
  std::cout << c.message << "\n";
  ok &= checkRange("refused under 3 MB", c.fits ? 1 : 0, 0, 0);
  ok &= checkRange("no edge length helps", c.edgeLength, 0, 0);
  ok &= checkRange("points that fit", static_cast<double>(c.points), 599, 600);
  ok &= checkRange("message names the points", c.message.find("at most about 60") !=
      std::string::npos ? 1 : 0, 1, 1);

  ok &= checkRange("1.25e9 bytes", hexshell::formatBytes(1.25e9) == "1.25 GB" ? 1 : 0, 1, 1);
  ok &= checkRange("3.1e8 bytes", hexshell::formatBytes(3.1e8) == "310 MB" ? 1 : 0, 1, 1);

#if defined(__unix__) || defined(__APPLE__)
  const std::int64_t physical = hexshell::physicalMemoryBytes();
  ok &= checkRange("physical memory (bytes)", static_cast<double>(physical), 1e8, 1e14);
  ok &= checkRange("resident memory (bytes)", static_cast<double>(hexshell::residentMemoryBytes()),
    1e5, static_cast<double>(physical));
  ::setenv("HEXSHELL_MEMORY_LIMIT", "512M", 1);
  ok &= checkRange("limit 512M", static_cast<double>(hexshell::memoryLimitBytes()), 536870912.0,
    536870912.0);
  ::setenv("HEXSHELL_MEMORY_LIMIT", "1.5G", 1);
  ok &= checkRange("limit 1.5G", static_cast<double>(hexshell::memoryLimitBytes()), 1610612736.0,
    1610612736.0);
  ::setenv("HEXSHELL_MEMORY_LIMIT", "4096", 1);
  ok &= checkRange("limit 4096", static_cast<double>(hexshell::memoryLimitBytes()), 4096, 4096);
  for (const char* bad : { "lots", "12X", "-5M", "" })
  {
    ::setenv("HEXSHELL_MEMORY_LIMIT", bad, 1);
    ok &= checkRange(std::string("limit '") + bad + "' ignored: 80% of the physical memory",
      static_cast<double>(hexshell::memoryLimitBytes()), 0.8 * physical - 1, 0.8 * physical + 1);
  }
  ::unsetenv("HEXSHELL_MEMORY_LIMIT");
  ok &= checkRange("default limit: 80% of the physical memory",
    static_cast<double>(hexshell::memoryLimitBytes()), 0.8 * physical - 1, 0.8 * physical + 1);
#endif
  return ok;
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

  ok &= checkMemoryModel();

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
