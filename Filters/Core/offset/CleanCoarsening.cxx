// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "offset/CleanCoarsening.h"

#include "offset/EdgeCollapse.h"
#include "offset/TriangleIntersection.h"

#include <algorithm>

namespace hexshell
{
namespace
{
/// The points of `s` within `radius` of one of `centres` (3 per point).
std::vector<char> pointsNear(const TriangleSurface& s, const std::vector<double>& centres, double radius)
{
  TriangleSurface pts;
  pts.xyz = centres;
  for (std::size_t i = 0; i < centres.size() / 3; ++i)
  {
    const std::int64_t v = static_cast<std::int64_t>(i);
    pts.tris.push_back({ v, v, v });
  }
  TriangleBins bins;
  bins.build(pts);
  std::vector<char> near(s.xyz.size() / 3, 0);
  std::vector<std::int64_t> cand;
  for (std::size_t v = 0; v < near.size(); ++v)
  {
    const double* p = &s.xyz[3 * v];
    const double bb[6] = { p[0] - radius, p[0] + radius, p[1] - radius, p[1] + radius, p[2] - radius,
      p[2] + radius };
    bins.query(bb, cand);
    for (const std::int64_t c : cand)
    {
      const double* q = &centres[3 * c];
      const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
      if (dx * dx + dy * dy + dz * dz <= radius * radius)
      {
        near[v] = 1;
        break;
      }
    }
  }
  return near;
}
}

std::vector<double> surfaceCrossings(const TriangleSurface& s, const TriangleSurface& m0, const TriangleBins& m0Bins,
  const ParallelFor& pf)
{
  TriangleBins own;
  own.build(s);
  std::vector<double> out;
  const auto add = [&](std::int64_t t) {
    for (int k = 0; k < 3; ++k)
    {
      out.push_back((s.xyz[3 * s.tris[t][0] + k] + s.xyz[3 * s.tris[t][1] + k] + s.xyz[3 * s.tris[t][2] + k]) / 3.0);
    }
  };
  for (const auto& pair : findIntersections(s, m0, m0Bins, false, pf))
  {
    add(pair[0]);
  }
  for (const auto& pair : findIntersections(s, s, own, true, pf))
  {
    add(pair[0]);
    add(pair[1]);
  }
  return out;
}

CoarsenClearResult coarsenClear(const TriangleSurface& fine, double minLength,
  const std::function<void(double p[3])>& project, const TriangleSurface& m0, const TriangleBins& m0Bins,
  const ParallelFor& pf, TriangleSurface& coarse)
{
  CoarsenClearResult r;
  coarse = fine;
  collapseShortEdges(coarse.xyz, coarse.tris, minLength, project);
  r.crossings = surfaceCrossings(coarse, m0, m0Bins, pf);
  if (r.crossings.empty())
  {
    return r;
  }
  const std::vector<double> fineCrossings = surfaceCrossings(fine, m0, m0Bins, pf);
  if (!fineCrossings.empty())
  {
    r.crossings = fineCrossings;
    r.fail(Status::Failed, "the surface meets M0 or itself before its coarsening");
    coarse = fine;
    return r;
  }
  std::vector<double> centres = r.crossings;
  double radius = 2 * minLength;
  for (int retry = 0; retry < 3; ++retry, radius *= 2)
  {
    ++r.retries;
    const std::vector<char> keep = pointsNear(fine, centres, radius);
    r.keptPoints = static_cast<std::int64_t>(std::count(keep.begin(), keep.end(), 1));
    coarse = fine;
    collapseShortEdges(coarse.xyz, coarse.tris, minLength, project, keep);
    const std::vector<double> left = surfaceCrossings(coarse, m0, m0Bins, pf);
    if (left.empty())
    {
      return r;
    }
    centres.insert(centres.end(), left.begin(), left.end());
  }
  coarse = fine;
  r.wholeFine = true;
  r.keptPoints = static_cast<std::int64_t>(fine.xyz.size() / 3);
  return r;
}
}
