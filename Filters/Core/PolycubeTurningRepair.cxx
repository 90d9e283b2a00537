// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Step 2c of Polycube.h: relabeling the charts whose polygon turns wrongly under the plane
// orders that the target's convexity votes for (votedTurningIssues), before the embedding.
#include "Polycube.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

namespace hexshell
{
namespace
{
/// Labeling energy (as in the labeling step): area * (1 - n.a) plus `ell` times the length of
/// the chart boundaries, with the normals of the target.
double labelingEnergy(const PolycubeMesh& mesh, const std::vector<std::array<double, 3>>& normals,
  double ell, const std::vector<int>& labels)
{
  double e = 0;
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  for (std::int64_t t = 0; t < nt; ++t)
  {
    const int l = labels[t];
    e += mesh.area[t] * (1.0 - labelSign(l) * normals[t][labelAxis(l)]);
    for (int i = 0; i < 3; ++i)
    {
      const std::int64_t n = mesh.adjacent[t][i];
      if (n > t && labels[n] != l)
      {
        e += ell * meshEdgeLength(mesh, t, i);
      }
    }
  }
  return e;
}

/// Triangles of chart `into` within `rings` vertex rings of the triangles of chart `from`.
std::vector<std::int64_t> ringsInto(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<std::int64_t>& from, int into, int rings, std::vector<char>& mark)
{
  return trianglesWithinRings(
    mesh, from, rings, [&](std::int64_t n) { return cs.chartOfTriangle[n] == into; }, mark);
}

/// Level band of chart c: its triangles whose centroid level along the chart's axis (in
/// `deformed`) lies between the fractions f1 and f2 of its range, counted from the inside (the
/// side the label points away from), each take the label of the other two axes nearest to its
/// normal. A chart that covers parts of the surface at very different levels (blub's sides: the
/// body, the tail and the dorsal fin, all on one plane) is so split into parts whose planes can
/// lie apart, joined by steps.
void relabelLevelBand(const PolycubeMesh& mesh, const std::vector<double>& deformed,
  const std::vector<std::array<double, 3>>& normals, const ChartStructure& cs, int c, double f1,
  double f2, std::vector<int>& labels)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  const int lc = cs.chartLabel[c], ax = labelAxis(lc);
  auto level = [&](std::int64_t t) {
    return (deformed[3 * mesh.tris[t][0] + ax] + deformed[3 * mesh.tris[t][1] + ax] +
             deformed[3 * mesh.tris[t][2] + ax]) /
      3.0;
  };
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    if (cs.chartOfTriangle[t] == c)
    {
      lo = std::min(lo, level(t));
      hi = std::max(hi, level(t));
    }
  }
  if (!(hi > lo))
  {
    return;
  }
  for (std::int64_t t = 0; t < nt; ++t)
  {
    if (cs.chartOfTriangle[t] != c)
    {
      continue;
    }
    const double f = (labelSign(lc) > 0 ? level(t) - lo : hi - level(t)) / (hi - lo);
    if (f < f1 || f > f2)
    {
      continue;
    }
    int best = -1;
    double nearest = -2;
    for (int l = 0; l < 6; ++l)
    {
      const double dot = labelSign(l) * normals[t][labelAxis(l)];
      if (labelAxis(l) != ax && dot > nearest)
      {
        nearest = dot;
        best = l;
      }
    }
    labels[t] = best;
  }
}

std::vector<std::array<double, 3>> triangleNormals(
  const PolycubeMesh& mesh, const std::vector<double>& x)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  std::vector<std::array<double, 3>> normals(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    triangleNormal(x, mesh.tris[t], normals[t].data());
  }
  return normals;
}
}

int repairTurning(const PolycubeMesh& mesh, const std::vector<double>& deformed, double ell,
  std::vector<int>& labels, int maximumMoves)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  std::vector<std::array<double, 3>> normals(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    triangleNormal(deformed, mesh.tris[t], normals[t].data());
  }
  std::vector<char> mark(nt, 0);
  ChartStructure cs = analyzeCharts(mesh, labels);
  if (!cs.issues.empty())
  {
    return -1;
  }
  int error = 0;
  std::vector<ChartIssue> turning = votedTurningIssues(mesh, cs, deformed, false, &error);
  std::size_t facing = facingSideIssues(mesh, cs, deformed).size();
  for (int move = 0; move < maximumMoves && error > 0; ++move)
  {
    const int nc = cs.numberOfCharts();
    std::vector<std::vector<std::int64_t>> chartTris(nc);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      chartTris[cs.chartOfTriangle[t]].push_back(t);
    }
    std::vector<std::set<int>> nbr(nc);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      for (int i = 0; i < 3; ++i)
      {
        const int a = cs.chartOfTriangle[t], b = cs.chartOfTriangle[mesh.adjacent[t][i]];
        if (a != b)
        {
          nbr[a].insert(b);
        }
      }
    }
    // Candidate moves around each wrongly turning chart C and each chart n along its loop:
    // n merged into C, n taking another neighbour's label, C's triangles near n taking n's
    // label, n's triangles near C taking C's label.
    struct Move
    {
      std::vector<std::int64_t> tris;
      int label;
      bool group;                ///< a whole protrusion
      std::vector<int> perLabel; ///< per triangle, where label is -1
    };
    std::vector<Move> moves;
    std::set<std::pair<int, int>> seenPair;
    std::set<std::vector<int>> seenGroup;
    for (const ChartIssue& is : turning)
    {
      const int c = is.chart;
      // Excursions: where the loop meets a chart m twice, the charts it passes between the two
      // meetings (the shorter way round), with the charts that touch only them, C and m (a
      // protrusion such as blub's fins, whose boundary winds once more around C), all take
      // m's label or C's.
      const int len = static_cast<int>(is.related.size());
      for (int i = 0; i < len; ++i)
      {
        for (int j = i + 1; j < len; ++j)
        {
          const int m = is.related[i];
          if (is.related[j] != m)
          {
            continue;
          }
          const int inner = j - i - 1, outer = len - (j - i) - 1;
          std::vector<int> group;
          if (inner <= outer)
          {
            group.assign(is.related.begin() + i + 1, is.related.begin() + j);
          }
          else
          {
            group.assign(is.related.begin() + j + 1, is.related.end());
            group.insert(group.end(), is.related.begin(), is.related.begin() + i);
          }
          std::sort(group.begin(), group.end());
          group.erase(std::unique(group.begin(), group.end()), group.end());
          if (group.empty() || std::find(group.begin(), group.end(), m) != group.end())
          {
            continue;
          }
          for (bool grew = true; grew;)
          {
            grew = false;
            for (int x = 0; x < nc; ++x)
            {
              if (x == c || x == m || std::binary_search(group.begin(), group.end(), x))
              {
                continue;
              }
              bool enclosed = !nbr[x].empty();
              bool touches = false;
              for (int y : nbr[x])
              {
                const bool in = std::binary_search(group.begin(), group.end(), y);
                touches = touches || in;
                enclosed = enclosed && (in || y == c || y == m);
              }
              if (enclosed && touches)
              {
                group.insert(std::upper_bound(group.begin(), group.end(), x), x);
                grew = true;
              }
            }
          }
          std::size_t size = 0;
          for (int x : group)
          {
            size += chartTris[x].size();
          }
          if (size > chartTris[c].size() || size > chartTris[m].size() ||
            !seenGroup.insert(group).second)
          {
            continue;
          }
          std::vector<std::int64_t> tris;
          for (int x : group)
          {
            tris.insert(tris.end(), chartTris[x].begin(), chartTris[x].end());
          }
          moves.push_back({ tris, cs.chartLabel[m], true });
          moves.push_back({ tris, cs.chartLabel[c], true });
          // Or each chart of the group the one of the two labels its normals are nearer to
          // (a flap's two sides go to the two charts, not both onto one plane).
          {
            Move mv{ {}, -1, true, {} };
            for (int x : group)
            {
              double fc = 0, fm = 0;
              const int lc = cs.chartLabel[c], lm = cs.chartLabel[m];
              for (std::int64_t t : chartTris[x])
              {
                fc += mesh.area[t] * labelSign(lc) * normals[t][labelAxis(lc)];
                fm += mesh.area[t] * labelSign(lm) * normals[t][labelAxis(lm)];
              }
              for (std::int64_t t : chartTris[x])
              {
                mv.tris.push_back(t);
                mv.perLabel.push_back(fc >= fm ? lc : lm);
              }
            }
            moves.push_back(mv);
          }
        }
      }
      for (int n : is.related)
      {
        if (!seenPair.insert({ c, n }).second)
        {
          continue;
        }
        moves.push_back({ chartTris[n], cs.chartLabel[c], false });
        std::set<int> ls;
        for (int m : nbr[n])
        {
          ls.insert(cs.chartLabel[m]);
        }
        for (int l : ls)
        {
          if (l != cs.chartLabel[c])
          {
            moves.push_back({ chartTris[n], l, false });
          }
        }
        for (int k : { 1, 2, 3, 5, 8 })
        {
          moves.push_back(
            { ringsInto(mesh, cs, chartTris[n], c, k, mark), cs.chartLabel[n], false });
          moves.push_back(
            { ringsInto(mesh, cs, chartTris[c], n, k, mark), cs.chartLabel[c], false });
        }
      }
    }
    int bestError = error;
    double bestEnergy = std::numeric_limits<double>::max();
    bool bestGroup = false;
    std::vector<int> best;
    for (const Move& mv : moves)
    {
      if (mv.tris.empty())
      {
        continue;
      }
      std::vector<int> trial = labels;
      for (std::size_t k = 0; k < mv.tris.size(); ++k)
      {
        trial[mv.tris[k]] = mv.label >= 0 ? mv.label : mv.perLabel[k];
      }
      ChartStructure tc = analyzeCharts(mesh, trial);
      for (int round = 0; round < 5 && !tc.issues.empty(); ++round)
      {
        if (!repairChords(mesh, tc, trial, true))
        {
          break;
        }
        tc = analyzeCharts(mesh, trial);
      }
      if (!tc.issues.empty() && mv.group)
      {
        // A whole protrusion removed: the labeling search mends the corners it leaves.
        searchLabeling(mesh, deformed, ell, trial, 10);
        tc = analyzeCharts(mesh, trial);
      }
      if (!tc.issues.empty())
      {
        continue;
      }
      int e = 0;
      votedTurningIssues(mesh, tc, deformed, false, &e);
      if (e > bestError || (e == bestError && e == error))
      {
        continue;
      }
      if (facingSideIssues(mesh, tc, deformed).size() > facing)
      {
        continue;
      }
      const double en = labelingEnergy(mesh, normals, ell, trial);
      // A whole protrusion removed beats a local move of the same error (measured on blub:
      // growing the belly into the side repairs the belly and breaks the side).
      if (e < bestError || (mv.group && !bestGroup) || (mv.group == bestGroup && en < bestEnergy))
      {
        bestGroup = mv.group;
        bestError = e;
        bestEnergy = en;
        best.swap(trial);
      }
    }
    if (best.empty())
    {
      break;
    }
    labels.swap(best);
    cs = analyzeCharts(mesh, labels);
    turning = votedTurningIssues(mesh, cs, deformed, false, &error);
    facing = facingSideIssues(mesh, cs, deformed).size();
  }
  return error;
}

void embedWithTurningRepair(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& target, const PolycubeParams& params, int maximumEmbeddings,
  const ProgressFunction& progress, PolycubeResult& res)
{
  int error = 0;
  votedTurningIssues(mesh, analyzeCharts(mesh, labels), target, false, &error);
  if (error == 0)
  {
    return;
  }
  std::vector<int> trial = labels;
  repairTurning(mesh, target, labelingBoundaryWeight(mesh, params), trial);
  if (trial == labels || !analyzeCharts(mesh, trial).issues.empty())
  {
    return;
  }
  PolycubeResult r = embedWithRelabeling(mesh, trial, target, params, maximumEmbeddings, progress);
  if (r.ok() && r.valid)
  {
    // On the valid map: per axis, the largest charts of its two labels split by their level
    // bands (fractions 0.2-0.7 from the inside) at once, the labeling repaired (chord repairs,
    // the labeling search, repairTurning), embedded; the valid result of the lowest mean angle
    // plus area distortion is kept if it is below the map's. blub: its sides (+X, -X) cover
    // the body, the tail and the dorsal fin on one plane each, which squeezed P0 to one lattice
    // step in x; split, the tail gets its own planes (angle mean 505 -> 2.4, area 1039 -> 5.6
    // before step 4e). One side alone leaves the other turning wrongly.
    const double ell = labelingBoundaryWeight(mesh, params);
    const std::vector<std::array<double, 3>> normals = triangleNormals(mesh, target);
    const ChartStructure rc = analyzeCharts(mesh, r.labels);
    const std::size_t facing = facingSideIssues(mesh, rc, target).size();
    PolycubeResult best;
    double bestScore = r.angleDistortionMean + r.areaDistortionMean;
    for (int d = 0; d < 3; ++d)
    {
      int largest[2] = { -1, -1 };
      for (int c = 0; c < rc.numberOfCharts(); ++c)
      {
        const int side = rc.chartLabel[c] % 2;
        if (labelAxis(rc.chartLabel[c]) == d &&
          (largest[side] < 0 || rc.chartArea[c] > rc.chartArea[largest[side]]))
        {
          largest[side] = c;
        }
      }
      if (largest[0] < 0 || largest[1] < 0)
      {
        continue;
      }
      std::vector<int> band = r.labels;
      for (int c : largest)
      {
        relabelLevelBand(mesh, target, normals, rc, c, 0.2, 0.7, band);
      }
      ChartStructure bc = analyzeCharts(mesh, band);
      for (int round = 0; round < 10 && !bc.issues.empty(); ++round)
      {
        if (!repairChords(mesh, bc, band, true))
        {
          break;
        }
        bc = analyzeCharts(mesh, band);
      }
      for (int round = 0; round < 4 && !bc.issues.empty(); ++round)
      {
        searchLabeling(mesh, target, ell, band, 50);
        bc = analyzeCharts(mesh, band);
      }
      if (!bc.issues.empty() || repairTurning(mesh, target, ell, band) != 0)
      {
        continue;
      }
      bc = analyzeCharts(mesh, band);
      if (!bc.issues.empty() || facingSideIssues(mesh, bc, target).size() > facing)
      {
        continue;
      }
      PolycubeResult rb =
        embedWithRelabeling(mesh, band, target, params, maximumEmbeddings, progress);
      const double score = rb.angleDistortionMean + rb.areaDistortionMean;
      if (rb.ok() && rb.valid && score < bestScore)
      {
        bestScore = score;
        best = std::move(rb);
      }
    }
    if (best.ok() && best.valid)
    {
      r = std::move(best);
    }
  }
  if (r.ok() && (r.valid || r.flippedTriangles < res.flippedTriangles))
  {
    res = std::move(r);
  }
}
}
