// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Part of the labeling phase of Polycube.h: a local search that removes the labeling issues the
// repairs leave, and the relabeling of a labeling whose embedding flips triangles.
#include "polycube/PolycubeLabelSearch.h"
#include "common/Abort.h"

#include "polycube/PolycubeLabeling.h"
#include "polycube/PolycubeMesh.h"
#include "polycube/PolycubeWork.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

namespace hexshell
{
namespace
{
struct SearchState
{
  const PolycubeMesh& mesh;
  const std::vector<std::array<double, 3>>& normals;
  double ell;

  double unary(std::int64_t t, int l) const
  {
    return mesh.area[t] * (1.0 - labelSign(l) * normals[t][labelAxis(l)]);
  }
  /// Energy change of giving the triangles `tris` the label `l` (each triangle once).
  double delta(const std::vector<int>& labels, const std::vector<std::int64_t>& tris, int l,
    std::vector<int>& scratch) const
  {
    double d = 0;
    for (std::int64_t t : tris)
    {
      scratch[t] = l;
    }
    for (std::int64_t t : tris)
    {
      d += unary(t, l) - unary(t, labels[t]);
      for (int i = 0; i < 3; ++i)
      {
        const std::int64_t n = mesh.adjacent[t][i];
        const bool nChanged = scratch[n] != labels[n];
        // An edge between two changed triangles is counted from both sides: halve it.
        const double w = (nChanged ? 0.5 : 1.0) * ell * meshEdgeLength(mesh, t, i);
        const int before = labels[t] != labels[n];
        const int after = scratch[t] != scratch[n];
        d += w * (after - before);
      }
    }
    for (std::int64_t t : tris)
    {
      scratch[t] = labels[t];
    }
    return d;
  }
};

}

std::vector<std::int64_t> trianglesWithinRings(const PolycubeMesh& mesh,
  std::vector<std::int64_t> seeds, int rings, const std::function<bool(std::int64_t)>& allowed,
  std::vector<char>& mark)
{
  std::vector<std::int64_t> out;
  for (std::int64_t t : seeds)
  {
    mark[t] = 1;
  }
  std::vector<std::int64_t> frontier = seeds;
  for (int r = 0; r < rings; ++r)
  {
    std::vector<std::int64_t> next;
    for (std::int64_t t : frontier)
    {
      for (int i = 0; i < 3; ++i)
      {
        for (std::int64_t n : mesh.fans[mesh.tris[t][i]])
        {
          if (!mark[n] && allowed(n))
          {
            mark[n] = 1;
            next.push_back(n);
            out.push_back(n);
          }
        }
      }
    }
    frontier.swap(next);
  }
  for (std::int64_t t : seeds)
  {
    mark[t] = 0;
  }
  for (std::int64_t t : out)
  {
    mark[t] = 0;
  }
  return out;
}

std::vector<ChartIssue> singleTriangleCornerIssues(const PolycubeMesh& mesh,
  const ChartStructure& cs, const std::vector<std::pair<std::int64_t, int>>& corners)
{
  std::vector<ChartIssue> issues;
  for (const auto& vl : corners)
  {
    const std::int64_t v = vl.first;
    if (v < 0 || v >= mesh.numberOfPoints || cs.chartsOfVertex[v].size() < 3)
    {
      continue;
    }
    for (const int c : cs.chartsOfVertex[v])
    {
      if (cs.chartLabel[c] != vl.second)
      {
        continue;
      }
      int inChart = 0;
      for (const std::int64_t t : mesh.fans[v])
      {
        inChart += cs.chartOfTriangle[t] == c;
      }
      if (inChart == 1)
      {
        ChartIssue is;
        is.kind = ChartIssue::Kind::Embedding;
        is.chart = c;
        is.label = vl.second;
        is.vertex = v;
        is.reason = "a single triangle at a corner where the chart turns through 270 degrees";
        issues.push_back(is);
      }
    }
  }
  return issues;
}

namespace
{
/// A candidate move: the triangles `tris` take `label` (or perLabel[k], where given).
struct Move
{
  std::vector<std::int64_t> tris;
  int label;
  std::vector<int> perLabel;
};

int labelOf(const Move& mv, std::size_t k)
{
  return mv.perLabel.empty() ? mv.label : mv.perLabel[k];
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

/// The state of searchLabeling: the labels, their chart structure and the moves around an
/// issue.
struct LabelSearch
{
  const PolycubeMesh& mesh;
  const std::vector<double>& deformed;
  std::vector<int>& labels;
  const bool facingSides;
  const std::vector<std::pair<std::int64_t, int>>& reflexCorners;
  const std::int64_t nt;
  const std::vector<std::array<double, 3>> normals; ///< of `deformed`
  const SearchState st;
  std::vector<int> scratch; ///< equal to labels between moves
  std::vector<char> mark;   ///< all 0 between calls of trianglesWithinRings
  ChartStructure cs;        ///< of labels
  ChartStructure trial;     ///< of a candidate's labeling (its storage reused)
  std::vector<std::vector<std::int64_t>> chartTris; ///< the triangles of each chart of cs

  LabelSearch(const PolycubeMesh& m, const std::vector<double>& d, double ell,
    std::vector<int>& l, bool facing, const std::vector<std::pair<std::int64_t, int>>& reflex)
    : mesh(m)
    , deformed(d)
    , labels(l)
    , facingSides(facing)
    , reflexCorners(reflex)
    , nt(static_cast<std::int64_t>(m.tris.size()))
    , normals(triangleNormals(m, d))
    , st{ m, normals, ell }
    , scratch(l)
    , mark(nt, 0)
  {
    this->update();
  }

  /// The labeling's issues, with the facing sides (in `deformed`) and the single triangles at
  /// the given reflex corners where asked for.
  ChartStructure analyze(const std::vector<int>& l) const
  {
    ChartStructure c = analyzeCharts(mesh, l);
    if (facingSides)
    {
      const std::vector<ChartIssue> more = facingSideIssues(mesh, c, deformed);
      c.issues.insert(c.issues.end(), more.begin(), more.end());
    }
    if (!reflexCorners.empty())
    {
      const std::vector<ChartIssue> more = singleTriangleCornerIssues(mesh, c, reflexCorners);
      c.issues.insert(c.issues.end(), more.begin(), more.end());
    }
    return c;
  }

  /// The number of issues of labeling l (as analyze(l).issues.size()).
  std::size_t countIssues(const std::vector<int>& l)
  {
    analyzeCharts(mesh, l, trial);
    std::size_t n = trial.issues.size();
    if (facingSides)
    {
      n += facingSideIssues(mesh, trial, deformed).size();
    }
    if (!reflexCorners.empty())
    {
      n += singleTriangleCornerIssues(mesh, trial, reflexCorners).size();
    }
    return n;
  }

  /// The moves' labelings as sorted (triangle, label) lists: equal keys, equal labelings.
  static std::vector<std::int64_t> moveKey(const Move& mv)
  {
    std::vector<std::pair<std::int64_t, int>> tl(mv.tris.size());
    for (std::size_t k = 0; k < mv.tris.size(); ++k)
    {
      tl[k] = { mv.tris[k], labelOf(mv, k) };
    }
    std::sort(tl.begin(), tl.end());
    tl.erase(std::unique(tl.begin(), tl.end()), tl.end());
    std::vector<std::int64_t> key;
    key.reserve(2 * tl.size());
    for (const auto& p : tl)
    {
      key.push_back(p.first);
      key.push_back(p.second);
    }
    return key;
  }

  /// cs and chartTris of the current labels.
  void update()
  {
    cs = analyze(labels);
    chartTris.assign(cs.numberOfCharts(), {});
    for (std::int64_t t = 0; t < nt; ++t)
    {
      chartTris[cs.chartOfTriangle[t]].push_back(t);
    }
  }

  std::set<int> neighbours(int c) const
  {
    std::set<int> out;
    for (std::int64_t t : chartTris[c])
    {
      for (int i = 0; i < 3; ++i)
      {
        const int n = cs.chartOfTriangle[mesh.adjacent[t][i]];
        if (n != c)
        {
          out.insert(n);
        }
      }
    }
    return out;
  }

  /// The seeds and the triangles within k rings of them.
  std::vector<std::int64_t> ringOf(const std::vector<std::int64_t>& seeds, int k)
  {
    std::vector<std::int64_t> ring = seeds;
    const auto more = trianglesWithinRings(
      mesh, seeds, k, [](std::int64_t) { return true; }, mark);
    ring.insert(ring.end(), more.begin(), more.end());
    return ring;
  }

  /// The triangles of chart `into` within k rings of the triangles of chart `from`.
  std::vector<std::int64_t> grownInto(int from, int k, int into)
  {
    return trianglesWithinRings(
      mesh, chartTris[from], k, [&](std::int64_t t) { return cs.chartOfTriangle[t] == into; },
      mark);
  }

  /// At a vertex: its k-ring (or the part of it in one chart) takes the label of one of the
  /// charts around it (any label for the 1-ring).
  void vertexMoves(const ChartIssue& is, std::vector<Move>& out)
  {
    const auto& fan = mesh.fans[is.vertex];
    const std::vector<std::int64_t> seeds(fan.begin(), fan.end());
    const auto& around = cs.chartsOfVertex[is.vertex];
    for (int k = 0; k <= 3; ++k)
    {
      const std::vector<std::int64_t> ring = ringOf(seeds, k);
      for (int l = 0; l < 6; ++l)
      {
        const bool near = std::any_of(
          around.begin(), around.end(), [&](int x) { return cs.chartLabel[x] == l; });
        if (near || k == 0)
        {
          out.push_back({ ring, l, {} });
        }
      }
      for (int x : around)
      {
        std::vector<std::int64_t> part;
        for (std::int64_t t : ring)
        {
          if (cs.chartOfTriangle[t] == x)
          {
            part.push_back(t);
          }
        }
        for (int y : around)
        {
          if (y != x && cs.chartLabel[y] != cs.chartLabel[x])
          {
            out.push_back({ part, cs.chartLabel[y], {} });
          }
        }
      }
    }
  }

  /// A chart's issue: the chart takes another label, a neighbour takes its label, or it grows
  /// into a neighbour (or the neighbour into it) by a few rings.
  void chartMoves(const ChartIssue& is, std::vector<Move>& out)
  {
    const int c = is.chart;
    for (int l = 0; l < 6; ++l)
    {
      if (l != cs.chartLabel[c])
      {
        out.push_back({ chartTris[c], l, {} });
      }
    }
    for (int n : neighbours(c))
    {
      if (chartTris[n].size() <= 4 * chartTris[c].size() + 50)
      {
        out.push_back({ chartTris[n], cs.chartLabel[c], {} });
      }
      for (int k : { 1, 2, 4 })
      {
        out.push_back({ grownInto(c, k, n), cs.chartLabel[c], {} });
        out.push_back({ grownInto(n, k, c), cs.chartLabel[n], {} });
      }
    }
  }

  /// Opposite labels side by side: the band along their boundary, on either side, takes a
  /// label of another axis.
  void oppositeBandMoves(const ChartIssue& is, std::vector<Move>& out)
  {
    const int pair[2] = { is.chart, is.related[0] };
    for (int side = 0; side < 2; ++side)
    {
      const int x = pair[side], y = pair[1 - side];
      for (int k : { 1, 2, 3 })
      {
        const auto band = grownInto(y, k, x);
        for (int l = 0; l < 6; ++l)
        {
          if (labelAxis(l) != labelAxis(cs.chartLabel[x]))
          {
            out.push_back({ band, l, {} });
          }
        }
      }
    }
  }

  /// An edge between is.chart and related[0] that related[1..] bound at both ends: one of the
  /// two charts, or the triangles along their edge, go to an end chart.
  void edgeMoves(const ChartIssue& is, std::vector<Move>& out)
  {
    for (std::size_t e = 1; e < is.related.size(); ++e)
    {
      const int y = is.related[e];
      for (int x : { is.chart, is.related[0] })
      {
        out.push_back({ chartTris[x], cs.chartLabel[y], {} });
        for (int k : { 1, 2, 4 })
        {
          out.push_back({ grownInto(y, k, x), cs.chartLabel[y], {} });
        }
      }
    }
  }

  /// Around both ends of the edge: the triangles of one or both of its charts within k rings
  /// of either end take an end chart's label.
  void edgeEndMoves(const ChartIssue& is, std::vector<Move>& out)
  {
    std::vector<std::int64_t> seeds(mesh.fans[is.vertex].begin(), mesh.fans[is.vertex].end());
    seeds.insert(seeds.end(), mesh.fans[is.otherVertex].begin(), mesh.fans[is.otherVertex].end());
    for (int k = 0; k <= 3; ++k)
    {
      std::vector<std::int64_t> ring = ringOf(seeds, k);
      std::sort(ring.begin(), ring.end());
      ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      for (std::size_t e = 1; e < is.related.size(); ++e)
      {
        const int y = is.related[e];
        std::vector<std::int64_t> inC, inB, inBoth;
        for (std::int64_t t : ring)
        {
          const int x = cs.chartOfTriangle[t];
          if (x == is.chart || x == is.related[0])
          {
            inBoth.push_back(t);
            (x == is.chart ? inC : inB).push_back(t);
          }
        }
        out.push_back({ inC, cs.chartLabel[y], {} });
        out.push_back({ inB, cs.chartLabel[y], {} });
        out.push_back({ inBoth, cs.chartLabel[y], {} });
      }
    }
  }

  /// The far end's 0-2 rings take the label of a chart around it.
  void farEndMoves(const ChartIssue& is, std::vector<Move>& out)
  {
    const auto& fan = mesh.fans[is.otherVertex];
    const std::vector<std::int64_t> seeds(fan.begin(), fan.end());
    for (int k = 0; k <= 2; ++k)
    {
      const std::vector<std::int64_t> ring = ringOf(seeds, k);
      for (int x : cs.chartsOfVertex[is.otherVertex])
      {
        out.push_back({ ring, cs.chartLabel[x], {} });
      }
    }
  }

  /// A step: the triangles of the facing plane's charts between the two edges' levels (in the
  /// target), tilted toward the chart's direction, take its label, so that the two edges can
  /// lie on two planes.
  void stepMoves(const ChartIssue& is, std::vector<Move>& out)
  {
    const int lc = cs.chartLabel[is.chart], ac = labelAxis(lc);
    const int e = labelAxis(cs.chartLabel[is.related[0]]);
    const int g = cs.planeGroup[is.related[0]];
    const double z0 = deformed[3 * is.vertex + e], z1 = deformed[3 * is.otherVertex + e];
    const double lo = std::min(z0, z1), hi = std::max(z0, z1), span = hi - lo;
    for (double margin : { 0.0, 0.1, 0.25 })
    {
      for (double tilt : { 0.0, 0.3 })
      {
        Move mv{ {}, lc, {} };
        for (std::int64_t t = 0; t < nt; ++t)
        {
          const int n = cs.chartOfTriangle[t];
          if (cs.planeGroup[n] != g || labelAxis(cs.chartLabel[n]) != e)
          {
            continue;
          }
          double z = 0;
          for (int i = 0; i < 3; ++i)
          {
            z += deformed[3 * mesh.tris[t][i] + e] / 3.0;
          }
          if (z > lo + margin * span && z < hi - margin * span &&
            labelSign(lc) * normals[t][ac] > tilt)
          {
            mv.tris.push_back(t);
          }
        }
        if (!mv.tris.empty())
        {
          out.push_back(mv);
        }
      }
    }
  }

  /// The chord repair of the labeling step, as one move.
  void chordMove(std::vector<Move>& out)
  {
    std::vector<int> repaired = labels;
    if (repairChords(mesh, cs, repaired, true))
    {
      Move mv{ {}, -1, {} };
      for (std::int64_t t = 0; t < nt; ++t)
      {
        if (repaired[t] != labels[t])
        {
          mv.tris.push_back(t);
          mv.perLabel.push_back(repaired[t]);
        }
      }
      out.push_back(mv);
    }
  }

  std::vector<Move> candidates(const ChartIssue& is)
  {
    std::vector<Move> out;
    if (is.vertex >= 0)
    {
      vertexMoves(is, out);
    }
    if (is.kind != ChartIssue::Kind::Corner && is.chart >= 0)
    {
      chartMoves(is, out);
    }
    if (is.kind == ChartIssue::Kind::Corner && is.chart >= 0 && is.related.size() == 1)
    {
      oppositeBandMoves(is, out);
    }
    if (is.chart >= 0 && is.related.size() >= 2)
    {
      edgeMoves(is, out);
    }
    if (is.otherVertex >= 0 && is.vertex >= 0 && is.related.size() >= 2)
    {
      edgeEndMoves(is, out);
    }
    if (is.otherVertex >= 0)
    {
      farEndMoves(is, out);
    }
    if (is.kind == ChartIssue::Kind::Facing && is.vertex >= 0 && is.otherVertex >= 0 &&
      is.related.size() == 2)
    {
      stepMoves(is, out);
    }
    if (is.kind == ChartIssue::Kind::Chord)
    {
      chordMove(out);
    }
    return out;
  }

  /// Drops from each move the triangles that keep their label, and returns the (energy
  /// change, index) of each move left, sorted (local, cheap).
  std::vector<std::pair<double, int>> byEnergy(std::vector<Move>& cands)
  {
    std::vector<std::pair<double, int>> order;
    for (std::size_t m = 0; m < cands.size(); ++m)
    {
      Move& mv = cands[m];
      if (mv.perLabel.empty())
      {
        mv.tris.erase(std::remove_if(mv.tris.begin(), mv.tris.end(),
                        [&](std::int64_t t) { return labels[t] == mv.label; }),
          mv.tris.end());
      }
      if (mv.tris.empty())
      {
        continue;
      }
      double d = 0;
      if (mv.perLabel.empty())
      {
        d = st.delta(labels, mv.tris, mv.label, scratch);
      }
      else
      {
        // Per-triangle labels (the chord repair): fidelity only.
        for (std::size_t k = 0; k < mv.tris.size(); ++k)
        {
          d += st.unary(mv.tris[k], mv.perLabel[k]) - st.unary(mv.tris[k], labels[mv.tris[k]]);
        }
      }
      order.emplace_back(d, static_cast<int>(m));
    }
    std::sort(order.begin(), order.end());
    return order;
  }

  /// The move (index) that leaves the fewest issues, fewer than `issues`, the earlier (lower
  /// energy) on ties; -1 if none lowers the count. Each move is scored (the first that helps
  /// is often a poor one: taking it leaves issues that no later move removes); `spent` counts
  /// the work.
  int bestMove(const std::vector<Move>& cands, const std::vector<std::pair<double, int>>& order,
    std::size_t issues, double& spent)
  {
    int best = -1;
    std::size_t bestIssues = issues;
    // A move whose labeling an earlier one of the order gave cannot leave fewer issues than
    // it: it is not scored again.
    std::set<std::vector<std::int64_t>> seen;
    for (const auto& dm : order)
    {
      const Move& mv = cands[dm.second];
      // The search's own budget counts a repeated move as scored, as it always has.
      spent += static_cast<double>(facingSides ? 2 * nt : nt);
      if (!seen.insert(moveKey(mv)).second)
      {
        continue;
      }
      for (std::size_t k = 0; k < mv.tris.size(); ++k)
      {
        scratch[mv.tris[k]] = labelOf(mv, k);
      }
      const std::size_t count = countIssues(scratch);
      for (std::size_t k = 0; k < mv.tris.size(); ++k)
      {
        scratch[mv.tris[k]] = labels[mv.tris[k]];
      }
      if (count < bestIssues)
      {
        bestIssues = count;
        best = dm.second;
      }
    }
    return best;
  }

  /// First improvement over the issues, best improvement among one issue's moves. Work
  /// budget: each candidate is scored by a full analysis of the labeling (linear in the
  /// triangles), so the number of analyses shrinks as the surface grows.
  int run(int maximumMoves, const ProgressFunction& progress)
  {
    const double budget = 3e7;
    double spent = 0;
    std::size_t which = 0;
    std::size_t issues = cs.issues.size();
    int moves = 0;
    while (issues > 0 && moves < maximumMoves && which < cs.issues.size() && spent < budget)
    {
      pollAbort();
      if (progress)
      {
        progress(0.6 + 0.05 * moves / maximumMoves, "labeling search");
      }
      std::vector<Move> cands = candidates(cs.issues[which]);
      const std::vector<std::pair<double, int>> order = byEnergy(cands);
      const int best = bestMove(cands, order, issues, spent);
      if (best < 0)
      {
        ++which;
        continue;
      }
      const Move& mv = cands[best];
      for (std::size_t k = 0; k < mv.tris.size(); ++k)
      {
        labels[mv.tris[k]] = labelOf(mv, k);
        scratch[mv.tris[k]] = labels[mv.tris[k]];
      }
      ++moves;
      update();
      issues = cs.issues.size();
      which = 0;
    }
    return moves;
  }
};
}

int searchLabeling(const PolycubeMesh& mesh, const std::vector<double>& deformed, double ell,
  std::vector<int>& labels, int maximumMoves, const ProgressFunction& progress, bool facingSides,
  const std::vector<std::pair<std::int64_t, int>>& reflexCorners)
{
  LabelSearch search(mesh, deformed, ell, labels, facingSides, reflexCorners);
  return search.run(maximumMoves, progress);
}

std::size_t repairFacingSides(const PolycubeMesh& mesh, const std::vector<double>& deformed,
  double ell, std::vector<int>& labels)
{
  const std::vector<int> given = labels;
  const std::size_t before = facingSideIssues(mesh, analyzeCharts(mesh, labels), deformed).size();
  if (before == 0)
  {
    return 0;
  }
  searchLabeling(mesh, deformed, ell, labels, 50, nullptr, true);
  // A move that removes a facing pair may leave a labeling issue (facing pairs and labeling
  // issues count alike there): chord repairs and the plain search remove it.
  for (int round = 0; round < 10; ++round)
  {
    pollAbort();
    const ChartStructure rc = analyzeCharts(mesh, labels);
    if (rc.issues.empty() || !repairChords(mesh, rc, labels, true))
    {
      break;
    }
  }
  if (!analyzeCharts(mesh, labels).issues.empty())
  {
    searchLabeling(mesh, deformed, ell, labels, 50);
  }
  const ChartStructure cs = analyzeCharts(mesh, labels);
  const std::size_t after = facingSideIssues(mesh, cs, deformed).size();
  if (!cs.issues.empty() || after >= before)
  {
    labels = given;
    return before;
  }
  return after;
}

namespace
{
/// The state of embedWithRelabeling: the best embedding so far, the flipped triangles of its
/// P0, and the budget of embeddings.
struct Relabeler
{
  /// Embeddings without a lower flip count before the moves near each flip give up.
  static constexpr int maximumStall = 4;
  /// Only a few flips are a local matter of the labeling (a corner whose chart has one triangle
  /// at a reflex angle, a boundary point squeezed between two corners); many are not.
  static constexpr std::size_t maximumFlips = 60;

  const PolycubeMesh& mesh;
  const std::vector<double>& target;
  const PolycubeParams& params;
  const ProgressFunction& progress;
  const std::int64_t nt;
  const double ell;
  std::vector<char> mark;
  PolycubeResult res;
  int embeddings = 1;
  int maximumEmbeddings;
  int sinceImprovement = 0;
  /// Where the labeling has sides facing each other on one plane, the moves must not add any.
  std::size_t facingLimit = std::numeric_limits<std::size_t>::max();
  bool watchFacing = false;
  std::vector<std::int64_t> flipped; ///< of res's P0, this round
  /// Corners (vertex, label) where a chart turns through 270 degrees, remembered from round to
  /// round.
  std::vector<std::pair<std::int64_t, int>> reflex;

  Relabeler(const PolycubeMesh& m, const std::vector<double>& t, const PolycubeParams& p,
    const ProgressFunction& pr, PolycubeResult first, int maximum)
    : mesh(m)
    , target(t)
    , params(p)
    , progress(pr)
    , nt(static_cast<std::int64_t>(m.tris.size()))
    , ell(labelingBoundaryWeight(m, p))
    , mark(nt, 0)
    , res(std::move(first))
    // Each embedding costs about linear time in the triangles: fewer on large surfaces.
    , maximumEmbeddings(std::min(maximum,
        std::max(4, static_cast<int>(2e5 / static_cast<double>(std::max<std::int64_t>(nt, 1))))))
  {
  }

  /// Sides of a chart facing each other on one plane (a band between two parts of one chart)
  /// give the chart zero width on P0, whatever the plane positions: the labeling search
  /// removes them first, and the result is kept if it embeds better.
  void removeFacingSides(const std::vector<int>& labels)
  {
    if (!res.valid)
    {
      const std::size_t facing = facingSideIssues(mesh, res.charts, target).size();
      if (facing > 0)
      {
        facingLimit = facing;
        std::vector<int> trial = labels;
        repairFacingSides(mesh, target, ell, trial);
        if (trial != labels)
        {
          PolycubeResult r = computeEmbedding(mesh, trial, target, params, progress);
          ++embeddings;
          if (r.ok() && (r.valid || r.flippedTriangles < res.flippedTriangles))
          {
            res = std::move(r);
            facingLimit = facingSideIssues(mesh, res.charts, target).size();
          }
        }
      }
    }
    watchFacing = facingLimit != std::numeric_limits<std::size_t>::max();
  }

  /// Valid, and with no more facing sides than the limit where they are watched.
  bool acceptable(const std::vector<int>& trial) const
  {
    const ChartStructure tc = analyzeCharts(mesh, trial);
    return tc.issues.empty() &&
      (!watchFacing || facingSideIssues(mesh, tc, target).size() <= facingLimit);
  }

  /// Embeds a trial labeling; keeps it (and says so) if P0 is valid or has fewer flips.
  bool tryLabels(const std::vector<int>& trial)
  {
    PolycubeResult r = computeEmbedding(mesh, trial, target, params, progress);
    ++embeddings;
    if (!r.ok())
    {
      return false;
    }
    std::vector<std::int64_t> fl;
    std::int64_t o2 = 0, f2 = 0;
    checkPolycube(mesh, r.labels, r.coordinates, o2, f2, &fl);
    if (!r.valid && (o2 != 0 || fl.size() >= flipped.size()))
    {
      return false;
    }
    res = std::move(r);
    sinceImprovement = 0;
    return true;
  }

  /// The charts that come out inside out (most of their triangles flip: a small chart whose
  /// planes are in the reverse order of its neighbours'), smallest first; where one chart
  /// holds most of the flips (a fold across a whole chart), its small neighbours too (one of
  /// them may make the plane order contradictory: a thin step between two parallel charts).
  std::vector<int> invertedCharts(const std::vector<int>& size) const
  {
    const ChartStructure& cs = res.charts;
    std::vector<int> perChart(cs.numberOfCharts(), 0);
    for (std::int64_t t : flipped)
    {
      ++perChart[cs.chartOfTriangle[t]];
    }
    std::vector<int> inverted;
    for (int c = 0; c < cs.numberOfCharts(); ++c)
    {
      // Small charts only (a large inside-out chart is an embedding matter).
      if (2 * perChart[c] > size[c] && size[c] * 100 < nt)
      {
        inverted.push_back(c);
      }
    }
    const int worst = static_cast<int>(
      std::max_element(perChart.begin(), perChart.end()) - perChart.begin());
    if (4 * perChart[worst] > static_cast<int>(flipped.size()) && perChart[worst] >= 20)
    {
      std::set<int> near;
      for (std::int64_t t = 0; t < nt; ++t)
      {
        if (cs.chartOfTriangle[t] != worst)
        {
          continue;
        }
        for (int i = 0; i < 3; ++i)
        {
          for (int c : cs.chartsOfVertex[mesh.tris[t][i]])
          {
            if (c != worst && size[c] * 50 < nt)
            {
              near.insert(c);
            }
          }
        }
      }
      for (int c : near)
      {
        if (std::find(inverted.begin(), inverted.end(), c) == inverted.end())
        {
          inverted.push_back(c);
        }
      }
    }
    std::sort(inverted.begin(), inverted.end(), [&](int a, int b) { return size[a] < size[b]; });
    return inverted;
  }

  /// Chart c takes a neighbour's label (each in turn), the labeling search repairing what that
  /// breaks. Returns whether an embedding improved.
  bool relabelChart(int c)
  {
    const ChartStructure& cs = res.charts;
    std::set<int> neighbourLabels;
    for (std::int64_t t = 0; t < nt; ++t)
    {
      if (cs.chartOfTriangle[t] != c)
      {
        continue;
      }
      for (int i = 0; i < 3; ++i)
      {
        const int n = cs.chartOfTriangle[mesh.adjacent[t][i]];
        if (n != c)
        {
          neighbourLabels.insert(cs.chartLabel[n]);
        }
      }
    }
    for (int l : neighbourLabels)
    {
      if (embeddings >= maximumEmbeddings)
      {
        break;
      }
      std::vector<int> trial = res.labels;
      for (std::int64_t t = 0; t < nt; ++t)
      {
        if (cs.chartOfTriangle[t] == c)
        {
          trial[t] = l;
        }
      }
      if (!analyzeCharts(mesh, trial).issues.empty())
      {
        // A repair costs about as much as an embedding: it counts as one.
        ++embeddings;
        searchLabeling(mesh, target, ell, trial, 5, nullptr, watchFacing);
      }
      if (acceptable(trial) && tryLabels(trial))
      {
        return true;
      }
    }
    return false;
  }

  /// The inside-out charts are removed: each takes a neighbour's label.
  bool removeInvertedCharts()
  {
    std::vector<int> size(res.charts.numberOfCharts(), 0);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      ++size[res.charts.chartOfTriangle[t]];
    }
    for (int c : invertedCharts(size))
    {
      if (relabelChart(c))
      {
        return true;
      }
    }
    return false;
  }

  /// The triangles that the move of `kind` at flipped triangle t0 relabels, and their label
  /// (see movesAtAllFlips); an empty set or a negative label where it has none.
  void flipSpotMove(int kind, std::int64_t t0, std::vector<std::int64_t>& set, int& label)
  {
    const ChartStructure& cs = res.charts;
    const int c0 = cs.chartOfTriangle[t0];
    label = cs.chartLabel[c0];
    if (kind >= 4)
    {
      // At a corner of the flipped triangle: one of the triangles across its edges there, from
      // another chart, takes its label (a chart with one triangle at a reflex corner cannot
      // turn through 270 degrees; two can).
      for (int i = 0; i < 3 && set.empty(); ++i)
      {
        if (cs.chartsOfVertex[mesh.tris[t0][i]].size() < 3)
        {
          continue;
        }
        // The edges of t0 at vertex i are edges i (v_i v_i+1) and i+2 (v_i+2 v_i).
        const std::int64_t across = mesh.adjacent[t0][kind == 4 ? i : (i + 2) % 3];
        if (cs.chartOfTriangle[across] != c0)
        {
          set.push_back(across);
        }
      }
    }
    else if (kind < 2)
    {
      set = trianglesWithinRings(
        mesh, std::vector<std::int64_t>(1, t0), kind + 1,
        [&](std::int64_t t) { return cs.chartOfTriangle[t] != c0; }, mark);
    }
    else
    {
      set.assign(1, t0);
      const auto more = trianglesWithinRings(
        mesh, set, kind - 2, [&](std::int64_t t) { return cs.chartOfTriangle[t] == c0; }, mark);
      set.insert(set.end(), more.begin(), more.end());
      label = -1;
      for (int i = 0; i < 3 && label < 0; ++i)
      {
        for (int c : cs.chartsOfVertex[mesh.tris[t0][i]])
        {
          if (c != c0)
          {
            label = cs.chartLabel[c];
            break;
          }
        }
      }
    }
  }

  /// The move of `kind` at every flipped spot at once, in one embedding; the moves that would
  /// make the labeling unacceptable are skipped, and the flipped triangles within 3 rings of a
  /// spot are handled by its move. Returns whether the embedding improved.
  bool moveAtAllFlips(int kind)
  {
    std::vector<int> trial = res.labels;
    std::vector<char> handled(nt, 0);
    int applied = 0;
    for (std::int64_t t0 : flipped)
    {
      if (handled[t0])
      {
        continue;
      }
      std::vector<std::int64_t> set;
      int label = -1;
      flipSpotMove(kind, t0, set, label);
      if (set.empty() || label < 0)
      {
        continue;
      }
      std::vector<int> before(set.size());
      for (std::size_t k = 0; k < set.size(); ++k)
      {
        before[k] = trial[set[k]];
        trial[set[k]] = label;
      }
      if (!acceptable(trial))
      {
        for (std::size_t k = 0; k < set.size(); ++k)
        {
          trial[set[k]] = before[k];
        }
        continue;
      }
      ++applied;
      for (std::int64_t t : trianglesWithinRings(
             mesh, std::vector<std::int64_t>(1, t0), 3, [](std::int64_t) { return true; }, mark))
      {
        handled[t] = 1;
      }
    }
    return applied > 0 && tryLabels(trial);
  }

  /// One move of a kind at every flipped spot at once: at a corner, the triangle across one of
  /// the flipped triangle's two edges there takes its label (kinds 4, 5); the flipped triangle
  /// and its chart's triangles within k rings take the first other label around them (kinds 2,
  /// 3: k = 0, 1); the neighbours' triangles within k rings take the flipped triangle's label
  /// (kinds 0, 1: k = 1, 2). The surgical corner moves first; growing the neighbours into the
  /// chart rarely helps, so it comes last.
  bool movesAtAllFlips()
  {
    for (int kind : { 4, 5, 2, 3, 0, 1 })
    {
      if (embeddings >= maximumEmbeddings)
      {
        break;
      }
      if (moveAtAllFlips(kind))
      {
        return true;
      }
    }
    return false;
  }

  /// The moves near flipped triangle t0 at ring k: the triangles of its chart within k rings
  /// take the label of another chart that touches those rings, or (the other way round: a
  /// reflex corner whose chart has too few triangles to turn through 270 degrees) the other
  /// charts' triangles within k + 1 rings take its chart's label.
  std::vector<std::pair<std::vector<std::int64_t>, int>> nearFlipMoves(std::int64_t t0, int k)
  {
    const ChartStructure& cs = res.charts;
    const int c0 = cs.chartOfTriangle[t0];
    std::vector<std::int64_t> ring(1, t0);
    const auto more = trianglesWithinRings(
      mesh, ring, k, [&](std::int64_t t) { return cs.chartOfTriangle[t] == c0; }, mark);
    ring.insert(ring.end(), more.begin(), more.end());
    const std::vector<std::int64_t> outside = trianglesWithinRings(
      mesh, std::vector<std::int64_t>(1, t0), k + 1,
      [&](std::int64_t t) { return cs.chartOfTriangle[t] != c0; }, mark);
    std::vector<std::pair<std::vector<std::int64_t>, int>> trials;
    std::set<int> others;
    for (std::int64_t t : ring)
    {
      for (int i = 0; i < 3; ++i)
      {
        for (int c : cs.chartsOfVertex[mesh.tris[t][i]])
        {
          if (c != c0)
          {
            others.insert(cs.chartLabel[c]);
          }
        }
      }
    }
    for (int l : others)
    {
      trials.emplace_back(ring, l);
    }
    if (!outside.empty())
    {
      trials.emplace_back(outside, cs.chartLabel[c0]);
    }
    return trials;
  }

  /// Whether a trial of the moves near the flips is embedded in this pass: pass 0 takes the
  /// acceptable ones; pass 1 only the others that make the labeling invalid, each repaired by a
  /// short search (5 moves, counted as an embedding) and then acceptable.
  bool nearTrialReady(int pass, std::vector<int>& trial)
  {
    if (acceptable(trial) == (pass == 1))
    {
      return false;
    }
    if (pass == 1)
    {
      if (analyzeCharts(mesh, trial).issues.empty())
      {
        return false; // it adds facing sides only
      }
      ++embeddings;
      searchLabeling(mesh, target, ell, trial, 5, nullptr, watchFacing);
      if (!acceptable(trial))
      {
        return false;
      }
    }
    return true;
  }

  /// One pass of the moves near each flipped triangle, smallest first, with a stall count
  /// (embeddings without improvement). Returns whether an embedding improved.
  bool nearFlipPass(int pass)
  {
    int stall = pass == 0 ? sinceImprovement : 0;
    for (std::size_t f = 0;
         f < flipped.size() && embeddings < maximumEmbeddings && stall < maximumStall; ++f)
    {
      for (int k = 0; k <= 2 && embeddings < maximumEmbeddings && stall < maximumStall; ++k)
      {
        for (const auto& trialMove : nearFlipMoves(flipped[f], k))
        {
          std::vector<int> trial = res.labels;
          for (std::int64_t t : trialMove.first)
          {
            trial[t] = trialMove.second;
          }
          if (!nearTrialReady(pass, trial))
          {
            continue;
          }
          ++stall;
          if (pass == 0)
          {
            ++sinceImprovement;
          }
          if (tryLabels(trial))
          {
            return true;
          }
          if (embeddings >= maximumEmbeddings || stall >= maximumStall)
          {
            break;
          }
        }
      }
    }
    return false;
  }

  /// Moves against the flips of P0, one embedding at a time, while one improves.
  void improveFlips()
  {
    while (res.ok() && !res.valid && embeddings < maximumEmbeddings)
    {
      pollAbort();
      flipped.clear();
      std::int64_t off = 0, flips = 0;
      checkPolycube(mesh, res.labels, res.coordinates, off, flips, &flipped);
      if (flipped.empty() || off > 0)
      {
        break;
      }
      if (removeInvertedCharts())
      {
        continue;
      }
      if (flipped.size() > maximumFlips)
      {
        break;
      }
      if (movesAtAllFlips())
      {
        continue;
      }
      if (!nearFlipPass(0) && !nearFlipPass(1))
      {
        break;
      }
    }
  }

  /// Adds the corners of res's embedding issues to the remembered reflex corners.
  void rememberReflexCorners()
  {
    for (const ChartIssue& is : res.issues)
    {
      if (is.kind == ChartIssue::Kind::Embedding && is.vertex >= 0 && is.chart >= 0 &&
        is.chart < res.charts.numberOfCharts())
      {
        const std::pair<std::int64_t, int> vl(is.vertex, res.charts.chartLabel[is.chart]);
        if (std::find(reflex.begin(), reflex.end(), vl) == reflex.end())
        {
          reflex.push_back(vl);
        }
      }
    }
  }

  /// The chart of each single triangle at the remembered corners takes its two fan neighbours
  /// (never next to an opposite label); returns the number of triangles relabeled.
  int growSingles(std::vector<int>& trial) const
  {
    const ChartStructure tc = analyzeCharts(mesh, trial);
    int grown = 0;
    for (const ChartIssue& is : singleTriangleCornerIssues(mesh, tc, reflex))
    {
      const auto& fan = mesh.fans[is.vertex];
      const std::size_t n = fan.size();
      for (std::size_t k = 0; k < n; ++k)
      {
        if (tc.chartOfTriangle[fan[k]] != is.chart)
        {
          continue;
        }
        for (const std::int64_t t : { fan[(k + n - 1) % n], fan[(k + 1) % n] })
        {
          if (trial[t] != is.label && !labelsOpposite(trial[t], is.label))
          {
            trial[t] = is.label;
            ++grown;
          }
        }
        break;
      }
    }
    return grown;
  }

  /// Up to three passes: the search repairs the grown trial (counting a single triangle back
  /// at a remembered corner as an issue, then, where that cannot make it valid, the plain
  /// search), and the singles it still puts back are grown again. Returns the last acceptable
  /// labeling of the passes (empty if none).
  std::vector<int> repairedGrowth(std::vector<int>& trial)
  {
    std::vector<int> candidate;
    for (int pass = 0; pass < 3; ++pass)
    {
      pollAbort();
      if (!analyzeCharts(mesh, trial).issues.empty())
      {
        searchLabeling(mesh, target, ell, trial, 50, nullptr, watchFacing, reflex);
        if (!analyzeCharts(mesh, trial).issues.empty())
        {
          searchLabeling(mesh, target, ell, trial, 50, nullptr, watchFacing);
        }
      }
      if (acceptable(trial))
      {
        candidate = trial;
      }
      if (growSingles(trial) == 0)
      {
        break;
      }
    }
    return candidate;
  }

  /// Corners where a chart has a single triangle at a 270-degree angle (the embedding reports
  /// them; each forces a flip): where the moves above leave P0 invalid, the chart takes the
  /// triangles next to its one in the corner's fan, at every such corner at once, and the
  /// search repairs what that breaks. Kept while it embeds with fewer flips.
  void growReflexCorners()
  {
    for (int round = 0; round < 3 && res.ok() && !res.valid && res.charts.issues.empty() &&
         embeddings < maximumEmbeddings + 3;
         ++round)
    {
      pollAbort();
      const std::size_t known = reflex.size();
      rememberReflexCorners();
      std::vector<int> trial = res.labels;
      if (growSingles(trial) == 0)
      {
        if (reflex.size() == known)
        {
          break;
        }
        continue;
      }
      const std::vector<int> candidate = repairedGrowth(trial);
      if (candidate.empty())
      {
        break;
      }
      PolycubeResult r = computeEmbedding(mesh, candidate, target, params, progress);
      ++embeddings;
      if (!r.ok() || !(r.valid || r.flippedTriangles < res.flippedTriangles))
      {
        break;
      }
      res = std::move(r);
    }
  }
};
}

PolycubeResult embedWithRelabeling(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& target, const PolycubeParams& params, int maximumEmbeddings,
  const ProgressFunction& progress)
{
  PolycubeResult first = computeEmbedding(mesh, labels, target, params, progress);
  if (!first.charts.issues.empty())
  {
    // Every move below keeps a valid labeling valid; an invalid one is the search's matter.
    return first;
  }
  Relabeler r(mesh, target, params, progress, std::move(first), maximumEmbeddings);
  try
  {
    r.removeFacingSides(labels);
    r.improveFlips();
    r.growReflexCorners();
  }
  catch (const WorkBudgetSpent&)
  {
    // r.res is only ever replaced by a whole embedding: it is the best one so far.
    r.res.budgetSpent = true;
  }
  if (r.res.ok() && !r.res.valid)
  {
    const WorkBudget report(0.0, true); // the report is not part of the search
    // Say where the labeling gives a chart zero width (the flips there are the labeling's).
    const std::vector<ChartIssue> facing = facingSideIssues(mesh, r.res.charts, target);
    r.res.issues.insert(r.res.issues.end(), facing.begin(), facing.end());
  }
  return std::move(r.res);
}
}
