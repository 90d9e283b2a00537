// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ShellTetMesh.h"

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace hexshell
{
namespace
{
using Key = std::array<std::int64_t, 3>;

Key sortedKey(std::int64_t a, std::int64_t b, std::int64_t c)
{
  Key k{ a, b, c };
  std::sort(k.begin(), k.end());
  return k;
}

struct KeyHash
{
  std::size_t operator()(const Key& k) const
  {
    std::uint64_t h = 1469598103934665603ULL;
    for (auto v : k)
    {
      h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h);
  }
};

std::string tetgenErrorText(int code)
{
  switch (code)
  {
    case 1:
      return "TetGen ran out of memory: use a larger TargetEdgeLength";
    case 2:
      return "TetGen hit an internal error; try PreserveBoundary off or a larger RadiusEdgeRatio";
    case 3:
      return "TetGen found a self-intersection of the input: M0 and M1 must be disjoint and "
             "neither may intersect itself; use a smaller thickness or repair the surface";
    case 4:
      return "TetGen found a very small input feature (two input points or edges almost "
             "touching): the surfaces are too close somewhere; use a larger thickness or "
             "remesh the surface";
    case 5:
      return "TetGen found two nearly coincident input facets: the surfaces nearly touch; use "
             "a larger thickness or repair the surface";
    case 10:
      return "TetGen rejected the input (a degenerate or invalid facet)";
    default:
      return "TetGen failed with code " + std::to_string(code);
  }
}

/// Run TetGen; returns "" on success, else the reason.
std::string runTetGen(const std::string& switches, tetgenio* in, tetgenio* out, tetgenio* addin,
  bool allowEmpty = false)
{
  std::vector<char> buffer(switches.begin(), switches.end());
  buffer.push_back('\0');
  try
  {
    tetrahedralize(buffer.data(), in, out, addin, nullptr);
  }
  catch (int code)
  {
    return tetgenErrorText(code);
  }
  catch (const std::exception& e)
  {
    return std::string("TetGen failed: ") + e.what();
  }
  if (!allowEmpty && out->numberoftetrahedra <= 0)
  {
    return "TetGen produced no tetrahedra";
  }
  return std::string();
}

double signedVolume6(const double* p0, const double* p1, const double* p2, const double* p3)
{
  const double a[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double b[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  const double c[3] = { p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2] };
  return (a[1] * b[2] - a[2] * b[1]) * c[0] + (a[2] * b[0] - a[0] * b[2]) * c[1] +
    (a[0] * b[1] - a[1] * b[0]) * c[2];
}

/// Fill a tetgenio PLC with one facet per triangle, marker = label + 1.
void fillPLC(tetgenio& in, const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const std::vector<int>& labels)
{
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(xyz.size() / 3);
  in.pointlist = new REAL[xyz.size()];
  std::copy(xyz.begin(), xyz.end(), in.pointlist);
  in.numberoffacets = static_cast<int>(tris.size());
  in.facetlist = new tetgenio::facet[tris.size()];
  in.facetmarkerlist = new int[tris.size()];
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    tetgenio::facet& f = in.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
    {
      f.polygonlist[0].vertexlist[k] = static_cast<int>(tris[t][k]);
    }
    in.facetmarkerlist[t] = labels[t] + 1;
  }
}

/// Boundary label of every output point: the input points keep theirs; a Steiner point is on
/// the boundary when it is a corner of an output boundary face (marker = label + 1).
std::vector<int> classifyPoints(const tetgenio& out, const std::vector<int>& inputPointLabel)
{
  std::vector<int> label(static_cast<std::size_t>(out.numberofpoints), -1);
  const std::size_t nIn = inputPointLabel.size();
  std::copy(inputPointLabel.begin(), inputPointLabel.end(), label.begin());
  if (out.trifacelist && out.trifacemarkerlist)
  {
    for (int f = 0; f < out.numberoftrifaces; ++f)
    {
      const int m = out.trifacemarkerlist[f] - 1;
      if (m != 0 && m != 1)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const int p = out.trifacelist[3 * f + k];
        if (static_cast<std::size_t>(p) >= nIn && label[p] < 0)
        {
          label[p] = m;
        }
      }
    }
  }
  return label;
}

std::int64_t countSame(const tetgenio& out, const std::vector<int>& label, tetgenio* addin)
{
  std::int64_t count = 0;
  std::vector<double> centroids;
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    const int* v = out.tetrahedronlist + 4 * t;
    const int l = label[v[0]];
    if (l < 0 || label[v[1]] != l || label[v[2]] != l || label[v[3]] != l)
    {
      continue;
    }
    ++count;
    if (addin)
    {
      for (int c = 0; c < 3; ++c)
      {
        centroids.push_back(0.25 *
          (out.pointlist[3 * v[0] + c] + out.pointlist[3 * v[1] + c] +
            out.pointlist[3 * v[2] + c] + out.pointlist[3 * v[3] + c]));
      }
    }
  }
  if (addin && count)
  {
    addin->firstnumber = 0;
    addin->numberofpoints = static_cast<int>(centroids.size() / 3);
    addin->pointlist = new REAL[centroids.size()];
    std::copy(centroids.begin(), centroids.end(), addin->pointlist);
  }
  return count;
}

std::string formatSwitch(char c, double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%c%.17g", c, v);
  return buf;
}
}

std::int64_t countSameBoundaryTets(const std::vector<std::int64_t>& tets,
  const std::vector<int>& pointBoundary)
{
  std::int64_t count = 0;
  for (std::size_t t = 0; t + 3 < tets.size(); t += 4)
  {
    const int l = pointBoundary[tets[t]];
    if (l >= 0 && pointBoundary[tets[t + 1]] == l && pointBoundary[tets[t + 2]] == l &&
      pointBoundary[tets[t + 3]] == l)
    {
      ++count;
    }
  }
  return count;
}

ShellTetMeshResult meshShell(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const std::vector<int>& labels, const ShellTetMeshParams& params,
  const ProgressFunction& progress)
{
  ShellTetMeshResult r;
  auto report = [&](double f, const char* what) {
    if (progress)
    {
      progress(f, what);
    }
  };

  // Phase 0: validate the labelled triangles.
  const std::int64_t nPts = static_cast<std::int64_t>(xyz.size() / 3);
  if (tris.empty() || nPts < 4)
  {
    r.fail(Status::InvalidInput, "the input has no triangles: give both shell boundaries");
    return r;
  }
  if (labels.size() != tris.size())
  {
    r.fail(Status::InvalidInput, "one ShellBoundary label per triangle is needed");
    return r;
  }
  if (nPts > 0x7ffffff0LL || tris.size() > 0x7ffffff0ULL)
  {
    r.fail(Status::InvalidInput, "the input is too large for TetGen (more than 2^31 items)");
    return r;
  }
  if (!(params.radiusEdgeRatio >= 1.0))
  {
    r.fail(Status::InvalidInput, "RadiusEdgeRatio must be at least 1");
    return r;
  }
  std::vector<int> pointLabel(static_cast<std::size_t>(nPts), -1);
  std::int64_t count[2] = { 0, 0 };
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    const int l = labels[t];
    if (l != 0 && l != 1)
    {
      std::ostringstream s;
      s << "triangle " << t << " has ShellBoundary " << l << "; only 0 (M0) and 1 (M1) are valid";
      r.fail(Status::InvalidInput, s.str());
      return r;
    }
    ++count[l];
    for (auto p : tris[t])
    {
      if (p < 0 || p >= nPts)
      {
        std::ostringstream s;
        s << "triangle " << t << " refers to point " << p << " outside [0, " << nPts << ")";
        r.fail(Status::InvalidInput, s.str());
        return r;
      }
      if (pointLabel[p] >= 0 && pointLabel[p] != l)
      {
        std::ostringstream s;
        s << "point " << p << " belongs to both M0 and M1: the two surfaces must be disjoint";
        r.fail(Status::InvalidInput, s.str());
        return r;
      }
      pointLabel[p] = l;
    }
  }
  if (count[0] == 0 || count[1] == 0)
  {
    std::ostringstream s;
    s << "only one boundary is present (" << count[0] << " triangles with ShellBoundary 0, "
      << count[1] << " with 1): give both M0 and M1, e.g. the output of OffsetShell";
    r.fail(Status::InvalidInput, s.str());
    return r;
  }
  const auto unused = std::count(pointLabel.begin(), pointLabel.end(), -1);
  if (unused)
  {
    std::ostringstream s;
    s << unused << " input points are not used by any triangle; remove them first "
      << "(vtkCleanPolyData) so that tet point ids can equal input point ids";
    r.fail(Status::InvalidInput, s.str());
    return r;
  }

  // Phase 1: constrained Delaunay tetrahedralization of both surfaces, to find the cavities.
  // TetGen 1.5.0 crashes (in freememory, before it can throw) when it meets intersecting
  // facets during boundary recovery, so intersections are looked for first (-d only reports).
  report(0.0, "Self-intersection check");
  {
    tetgenio in, out;
    fillPLC(in, xyz, tris, labels);
    const std::string why = runTetGen("dQ", &in, &out, nullptr, true);
    if (!why.empty())
    {
      r.fail(Status::Failed, why);
      return r;
    }
    if (out.numberoftrifaces > 0)
    {
      std::ostringstream s;
      s << out.numberoftrifaces << " input triangles intersect others: "
        << tetgenErrorText(3);
      r.fail(Status::Failed, s.str());
      return r;
    }
  }
  report(0.05, "Constrained Delaunay tetrahedralization");
  std::vector<double> holes;
  {
    tetgenio in, out;
    fillPLC(in, xyz, tris, labels);
    const std::string why = runTetGen("pYnQ", &in, &out, nullptr);
    if (!why.empty())
    {
      r.fail(Status::Failed, why);
      return r;
    }
    std::unordered_map<Key, int, KeyHash> faceLabel;
    faceLabel.reserve(tris.size() * 2);
    for (std::size_t t = 0; t < tris.size(); ++t)
    {
      faceLabel[sortedKey(tris[t][0], tris[t][1], tris[t][2])] = labels[t];
    }
    const int nTets = out.numberoftetrahedra;
    std::vector<int> region(static_cast<std::size_t>(nTets), -1);
    struct Region
    {
      bool touches[2] = { false, false };
      int largestTet = -1;
      double largestVolume = -1.0;
    };
    std::vector<Region> regions;
    std::vector<int> stack;
    for (int seed = 0; seed < nTets; ++seed)
    {
      if (region[seed] >= 0)
      {
        continue;
      }
      const int id = static_cast<int>(regions.size());
      regions.emplace_back();
      Region& reg = regions.back();
      region[seed] = id;
      stack.assign(1, seed);
      while (!stack.empty())
      {
        const int t = stack.back();
        stack.pop_back();
        const int* v = out.tetrahedronlist + 4 * t;
        const double vol = std::fabs(signedVolume6(out.pointlist + 3 * v[0],
          out.pointlist + 3 * v[1], out.pointlist + 3 * v[2], out.pointlist + 3 * v[3]));
        if (vol > reg.largestVolume)
        {
          reg.largestVolume = vol;
          reg.largestTet = t;
        }
        for (int k = 0; k < 4; ++k)
        {
          // Face k is opposite vertex k; neighbour k shares it.
          const auto key = sortedKey(v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4]);
          const auto it = faceLabel.find(key);
          if (it != faceLabel.end())
          {
            reg.touches[it->second] = true;
            continue;
          }
          const int n = out.neighborlist[4 * t + k];
          if (n >= 0 && region[n] < 0)
          {
            region[n] = id;
            stack.push_back(n);
          }
        }
      }
    }
    int shells = 0;
    for (const Region& reg : regions)
    {
      if (reg.touches[0] && reg.touches[1])
      {
        ++shells;
        continue;
      }
      const int* v = out.tetrahedronlist + 4 * reg.largestTet;
      for (int c = 0; c < 3; ++c)
      {
        holes.push_back(0.25 *
          (out.pointlist[3 * v[0] + c] + out.pointlist[3 * v[1] + c] +
            out.pointlist[3 * v[2] + c] + out.pointlist[3 * v[3] + c]));
      }
    }
    if (shells == 0)
    {
      r.fail(Status::InvalidInput,
        "M0 and M1 are not nested: no region lies between them; one surface must enclose "
        "the other");
      return r;
    }
    r.holes = static_cast<int>(holes.size() / 3);
  }

  // Phase 2: the quality mesh of the shell alone.
  report(0.2, "Quality tetrahedralization of the shell");
  std::string quality = formatSwitch('q', params.radiusEdgeRatio);
  if (params.maxVolume > 0.0)
  {
    quality += formatSwitch('a', params.maxVolume);
  }
  const std::string keep = params.preserveBoundary ? "Y" : "";
  const bool seeded = params.interiorPoints.size() >= 3;
  r.switches = "p" + keep + (seeded ? "i" : "") + quality + "Q";
  auto current = std::make_unique<tetgenio>();
  {
    tetgenio in, seeds;
    if (seeded)
    {
      seeds.firstnumber = 0;
      seeds.numberofpoints = static_cast<int>(params.interiorPoints.size() / 3);
      seeds.pointlist = new REAL[3 * static_cast<std::size_t>(seeds.numberofpoints)];
      std::copy_n(params.interiorPoints.begin(), 3 * seeds.numberofpoints, seeds.pointlist);
      r.seedPoints = seeds.numberofpoints;
    }
    fillPLC(in, xyz, tris, labels);
    in.numberofholes = static_cast<int>(holes.size() / 3);
    if (in.numberofholes)
    {
      in.holelist = new REAL[holes.size()];
      std::copy(holes.begin(), holes.end(), in.holelist);
    }
    const std::string why = runTetGen(r.switches, &in, current.get(), seeded ? &seeds : nullptr);
    if (!why.empty())
    {
      r.fail(Status::Failed, why);
      return r;
    }
  }

  // Phase 3: split the tets that have all four vertices on one boundary.
  report(0.7, "Steiner points in same-boundary tets");
  std::vector<int> label = classifyPoints(*current, pointLabel);
  {
    auto addin = std::make_unique<tetgenio>();
    std::int64_t bad = countSame(*current, label, addin.get());
    r.initialSameBoundaryTets = bad;
    while (bad > 0 && r.steinerRounds < params.maxSteinerRounds)
    {
      ++r.steinerRounds;
      r.insertedPoints += addin->numberofpoints;
      auto next = std::make_unique<tetgenio>();
      // -r refines the given mesh (its boundary faces stay, no carving), -i inserts addin.
      const std::string why = runTetGen("r" + keep + "i" + quality + "Q", current.get(), next.get(),
        addin.get());
      if (!why.empty())
      {
        r.fail(Status::Failed, "while inserting Steiner points into same-boundary tets: " + why);
        return r;
      }
      current = std::move(next);
      label = classifyPoints(*current, pointLabel);
      addin = std::make_unique<tetgenio>();
      bad = countSame(*current, label, addin.get());
    }
    if (bad > 0)
    {
      std::ostringstream s;
      s << bad << " tets still have all four vertices on one boundary after " << r.steinerRounds
        << " rounds of Steiner points; try a smaller TargetEdgeLength or PreserveBoundary off";
      r.fail(Status::NotConverged, s.str());
      return r;
    }
  }

  // Phase 4: copy out, check the input points kept their ids, orient the tets.
  report(0.95, "Output");
  const tetgenio& out = *current;
  if (out.numberofpoints < nPts)
  {
    r.fail(Status::Failed, "TetGen dropped input points (duplicate points in the input?); "
                           "merge duplicates first (vtkCleanPolyData)");
    return r;
  }
  for (std::int64_t i = 0; i < 3 * nPts; ++i)
  {
    if (out.pointlist[i] != xyz[i])
    {
      r.fail(Status::Failed, "TetGen merged or moved input points (nearly coincident points in "
                             "the input?); merge them first (vtkCleanPolyData with a tolerance)");
      return r;
    }
  }
  r.points.assign(out.pointlist, out.pointlist + 3 * static_cast<std::size_t>(out.numberofpoints));
  r.pointBoundary = std::move(label);
  r.tets.resize(4 * static_cast<std::size_t>(out.numberoftetrahedra));
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    const int* v = out.tetrahedronlist + out.numberofcorners * t;
    std::int64_t* w = &r.tets[4 * static_cast<std::size_t>(t)];
    for (int k = 0; k < 4; ++k)
    {
      w[k] = v[k];
    }
    if (signedVolume6(&r.points[3 * w[0]], &r.points[3 * w[1]], &r.points[3 * w[2]],
          &r.points[3 * w[3]]) < 0.0)
    {
      std::swap(w[0], w[1]);
    }
  }
  report(1.0, "Done");
  return r;
}
}
