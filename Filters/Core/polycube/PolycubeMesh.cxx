// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Adjacency of the surface, the chart structure of a labeling and its validation (the
// validation phase of Polycube.h).
#include "polycube/PolycubeMesh.h"

#include "polycube/PolycubeLabeling.h"
#include "polycube/PolycubeWork.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace hexshell
{
const char* labelName(int label)
{
  static const char* names[6] = { "+X", "-X", "+Y", "-Y", "+Z", "-Z" };
  return (label >= 0 && label < 6) ? names[label] : "?";
}

namespace
{
/// Adjacency across each triangle edge (every edge must have exactly two triangles) and the
/// mean edge length.
Result buildAdjacency(PolycubeMesh& m)
{
  Result r;
  const std::int64_t nt = static_cast<std::int64_t>(m.tris.size());
  struct HalfEdge
  {
    std::int64_t a, b, t;
    int i;
  };
  std::vector<HalfEdge> he;
  he.reserve(3 * nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const std::int64_t a = m.tris[t][i], b = m.tris[t][(i + 1) % 3];
      if (a < 0 || b < 0 || a >= m.numberOfPoints || b >= m.numberOfPoints || a == b)
      {
        r.fail(Status::InvalidInput, "a triangle has a bad or repeated point index");
        return r;
      }
      he.push_back({ std::min(a, b), std::max(a, b), t, i });
    }
  }
  std::sort(he.begin(), he.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  m.adjacent.assign(nt, { { -1, -1, -1 } });
  double edgeSum = 0.0;
  std::size_t nEdges = 0;
  for (std::size_t k = 0; k < he.size();)
  {
    std::size_t n = k + 1;
    while (n < he.size() && he[n].a == he[k].a && he[n].b == he[k].b)
    {
      ++n;
    }
    if (n - k != 2)
    {
      r.fail(Status::InvalidInput,
        n - k == 1 ? "the surface is open (an edge with one triangle): close it first"
                   : "the surface is not manifold (an edge with three or more triangles)");
      return r;
    }
    m.adjacent[he[k].t][he[k].i] = he[k + 1].t;
    m.adjacent[he[k + 1].t][he[k + 1].i] = he[k].t;
    double l2 = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double d = m.xyz[3 * he[k].a + c] - m.xyz[3 * he[k].b + c];
      l2 += d * d;
    }
    edgeSum += std::sqrt(l2);
    ++nEdges;
    k = n;
  }
  m.meanEdge = edgeSum / static_cast<double>(std::max<std::size_t>(nEdges, 1));
  return r;
}

/// Ordered fans: the triangle after t around v is the one across t's edge (v_prev, v). Fails
/// where a vertex has more than one fan or the orientation is not consistent.
Result buildFans(PolycubeMesh& m)
{
  Result r;
  const std::int64_t nt = static_cast<std::int64_t>(m.tris.size());
  std::vector<std::vector<std::int64_t>> unordered(m.numberOfPoints);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      unordered[m.tris[t][i]].push_back(t);
    }
  }
  m.fans.assign(m.numberOfPoints, {});
  for (std::int64_t v = 0; v < m.numberOfPoints; ++v)
  {
    if (unordered[v].empty())
    {
      continue;
    }
    auto& fan = m.fans[v];
    const std::int64_t t0 = unordered[v][0];
    std::int64_t cur = t0;
    do
    {
      fan.push_back(cur);
      int k = 0;
      while (m.tris[cur][k] != v)
      {
        ++k;
      }
      cur = m.adjacent[cur][(k + 2) % 3];
    } while (cur != t0 && fan.size() <= unordered[v].size());
    if (fan.size() != unordered[v].size())
    {
      r.fail(Status::InvalidInput,
        "the surface has a pinched vertex (more than one fan of triangles) or is not consistently "
        "oriented: repair it first");
      return r;
    }
  }
  return r;
}

/// Triangle areas, their total, and the diagonal of the bounding box of the used points.
void measure(PolycubeMesh& m)
{
  const std::int64_t nt = static_cast<std::int64_t>(m.tris.size());
  const std::vector<double>& pts = m.xyz;
  m.area.assign(nt, 0.0);
  m.totalArea = 0.0;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    const double* p0 = &pts[3 * m.tris[t][0]];
    const double* p1 = &pts[3 * m.tris[t][1]];
    const double* p2 = &pts[3 * m.tris[t][2]];
    const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
    const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
    const double c[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    m.area[t] = 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    m.totalArea += m.area[t];
  }
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (std::int64_t v = 0; v < m.numberOfPoints; ++v)
  {
    if (m.fans[v].empty())
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = std::min(lo[c], pts[3 * v + c]);
      hi[c] = std::max(hi[c], pts[3 * v + c]);
    }
  }
  m.diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
}
}

Result PolycubeMesh::build(const std::vector<double>& pts, const std::vector<Triangle>& triangles)
{
  Result r;
  this->xyz = pts;
  this->tris = triangles;
  this->numberOfPoints = static_cast<std::int64_t>(pts.size() / 3);
  const std::int64_t nt = static_cast<std::int64_t>(triangles.size());
  if (nt < 4 || this->numberOfPoints < 4)
  {
    r.fail(Status::InvalidInput, "the surface has fewer than 4 triangles or points");
    return r;
  }
  r = buildAdjacency(*this);
  if (r.ok())
  {
    r = buildFans(*this);
  }
  if (r.ok())
  {
    measure(*this);
  }
  return r;
}

namespace
{
/// A boundary half-edge of chart c, from a to b, with chart n across it.
struct BoundaryEdge
{
  int c;
  std::int64_t a, b;
  int n;
};

bool boundaryEdgeBefore(const BoundaryEdge& x, const BoundaryEdge& y)
{
  return x.c != y.c ? x.c < y.c : x.a < y.a;
}

/// The work of analyzeCharts, phase by phase; the issues are appended to cs.issues in the
/// order of the phases.
struct ChartAnalysis
{
  const PolycubeMesh& mesh;
  const std::vector<int>& labels;
  ChartStructure& cs;
  std::int64_t nt = 0, nv = 0;
  int nc = 0;
  std::vector<int> vertexCount;           ///< per chart: its vertices
  std::vector<std::int64_t> boundaryEdges; ///< per chart
  std::vector<std::int64_t> faces;         ///< per chart: its triangles
  std::vector<BoundaryEdge> next;          ///< sorted by chart and start
  std::vector<char> used;                  ///< per entry of next: walked
  std::vector<int> group;                  ///< union-find of the plane groups
  std::set<std::pair<int, int>> zeroLengthEdges;
  std::vector<int> loops;                  ///< per chart: boundary loops
  std::vector<std::vector<int>> loopCorners; ///< per chart and loop: corners
  /// Per chart, the plane groups of its neighbours in the order its (first) loop meets them.
  std::vector<std::vector<int>> sidePlanes;

  ChartAnalysis(const PolycubeMesh& m, const std::vector<int>& l, ChartStructure& s)
    : mesh(m)
    , labels(l)
    , cs(s)
    , nt(static_cast<std::int64_t>(m.tris.size()))
    , nv(m.numberOfPoints)
  {
  }

  /// The charts: connected pieces of one label, each flooded from its first triangle.
  void floodCharts()
  {
    cs.chartOfTriangle.assign(nt, -1);
    std::vector<std::int64_t> stack;
    for (std::int64_t s = 0; s < nt; ++s)
    {
      if (cs.chartOfTriangle[s] >= 0)
      {
        continue;
      }
      const int id = static_cast<int>(cs.chartLabel.size());
      cs.chartLabel.push_back(labels[s]);
      cs.chartArea.push_back(0.0);
      cs.chartOfTriangle[s] = id;
      stack.assign(1, s);
      while (!stack.empty())
      {
        const std::int64_t t = stack.back();
        stack.pop_back();
        cs.chartArea[id] += mesh.area[t];
        for (int i = 0; i < 3; ++i)
        {
          const std::int64_t n = mesh.adjacent[t][i];
          if (cs.chartOfTriangle[n] < 0 && labels[n] == labels[t])
          {
            cs.chartOfTriangle[n] = id;
            stack.push_back(n);
          }
        }
      }
    }
    nc = cs.numberOfCharts();
  }

  /// Fills chartsOfVertex[v] (in fan order) and returns the number of runs of the fan.
  int fanRuns(std::int64_t v)
  {
    const auto& fan = mesh.fans[v];
    auto& cv = cs.chartsOfVertex[v];
    int runs = 0;
    for (std::size_t k = 0; k < fan.size(); ++k)
    {
      const int c = cs.chartOfTriangle[fan[k]];
      if (std::find(cv.begin(), cv.end(), c) == cv.end())
      {
        cv.push_back(c);
      }
      if (c != cs.chartOfTriangle[fan[(k + 1) % fan.size()]])
      {
        ++runs;
      }
    }
    return runs;
  }

  /// The opposite charts that meet at the vertex with charts cv, each pair once (counting
  /// its vertices in oppositePairs); pairA, pairB receive the first new pair.
  std::string oppositeReason(const std::vector<int>& cv,
    std::map<std::pair<int, int>, std::pair<std::size_t, int>>& oppositePairs, int& pairA,
    int& pairB)
  {
    std::string why;
    for (std::size_t a = 0; a < cv.size(); ++a)
    {
      for (std::size_t b = a + 1; b < cv.size(); ++b)
      {
        if (labelsOpposite(cs.chartLabel[cv[a]], cs.chartLabel[cv[b]]))
        {
          const auto key = std::make_pair(std::min(cv[a], cv[b]), std::max(cv[a], cv[b]));
          auto found = oppositePairs.find(key);
          if (found != oppositePairs.end())
          {
            ++found->second.second;
            continue;
          }
          oppositePairs[key] = std::make_pair(cs.issues.size(), 1);
          if (pairA < 0)
          {
            pairA = cv[a];
            pairB = cv[b];
          }
          why += std::string("opposite labels ") + labelName(cs.chartLabel[cv[a]]) +
            " (chart " + std::to_string(cv[a]) + ") and " + labelName(cs.chartLabel[cv[b]]) +
            " (chart " + std::to_string(cv[b]) + ") meet";
        }
      }
    }
    return why;
  }

  /// Vertices: distinct charts, runs of the fan, corners; one issue per pinched vertex, corner
  /// of more than three charts, or pair of opposite charts that meet.
  void vertexIssues()
  {
    // Cleared in place: the inner vectors keep their storage from an earlier analysis.
    cs.chartsOfVertex.resize(nv);
    for (auto& cv : cs.chartsOfVertex)
    {
      cv.clear();
    }
    vertexCount.assign(nc, 0);
    std::map<std::pair<int, int>, std::pair<std::size_t, int>> oppositePairs;
    for (std::int64_t v = 0; v < nv; ++v)
    {
      if (mesh.fans[v].empty())
      {
        continue;
      }
      const int runs = fanRuns(v);
      const auto& cv = cs.chartsOfVertex[v];
      for (int c : cv)
      {
        ++vertexCount[c];
      }
      const int distinct = static_cast<int>(cv.size());
      if (distinct >= 3)
      {
        cs.corners.push_back(v);
      }
      std::string why; // built only for an issue (this loop runs over every vertex)
      int pairA = -1, pairB = -1; // the first pair of opposite charts that meet here
      if (runs >= 2 && distinct < runs)
      {
        why = "a chart touches itself at a vertex (pinched chart: " + std::to_string(runs) +
          " fan runs but " + std::to_string(distinct) + " charts)";
      }
      else if (distinct > 3)
      {
        why = "corner where " + std::to_string(distinct) +
          " charts meet (a polycube corner needs exactly 3)";
      }
      else
      {
        why = oppositeReason(cv, oppositePairs, pairA, pairB);
      }
      if (!why.empty())
      {
        ChartIssue is;
        is.kind = ChartIssue::Kind::Corner;
        is.vertex = v;
        is.chart = pairA >= 0 ? pairA : cv[0];
        is.label = cs.chartLabel[is.chart];
        if (pairB >= 0)
        {
          is.related.push_back(pairB);
        }
        is.reason = why;
        cs.issues.push_back(is);
      }
    }
    for (const auto& kv : oppositePairs)
    {
      if (kv.second.second > 1)
      {
        cs.issues[kv.second.first].reason +=
          " (at " + std::to_string(kv.second.second) + " vertices)";
      }
    }
  }

  /// Chords: an edge inside a chart whose two ends both touch one neighbour chart lies on the
  /// line where the two planes meet, so the part of the chart it cuts off collapses on P0.
  void chordIssues()
  {
    std::vector<int> chords(nc, 0);
    std::vector<std::int64_t> chordVertex(nc, -1);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      const int c = cs.chartOfTriangle[t];
      for (int i = 0; i < 3; ++i)
      {
        const std::int64_t sn = mesh.adjacent[t][i];
        if (sn < t || cs.chartOfTriangle[sn] != c)
        {
          continue;
        }
        const auto& ca = cs.chartsOfVertex[mesh.tris[t][i]];
        const auto& cb = cs.chartsOfVertex[mesh.tris[t][(i + 1) % 3]];
        for (int x : ca)
        {
          if (x != c && std::find(cb.begin(), cb.end(), x) != cb.end())
          {
            ++chords[c];
            chordVertex[c] = mesh.tris[t][i];
            break;
          }
        }
      }
    }
    for (int c = 0; c < nc; ++c)
    {
      if (chords[c])
      {
        ChartIssue is;
        is.kind = ChartIssue::Kind::Chord;
        is.chart = c;
        is.label = cs.chartLabel[c];
        is.vertex = chordVertex[c];
        is.reason = std::to_string(chords[c]) +
          " inner edges join two points of one polycube edge (the part they cut off collapses)";
        cs.issues.push_back(is);
      }
    }
  }

  /// The boundary half-edges of every chart, sorted; the triangles and boundary edges per chart.
  void collectBoundaries()
  {
    boundaryEdges.assign(nc, 0);
    faces.assign(nc, 0);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      const int c = cs.chartOfTriangle[t];
      ++faces[c];
      for (int i = 0; i < 3; ++i)
      {
        if (cs.chartOfTriangle[mesh.adjacent[t][i]] != c)
        {
          ++boundaryEdges[c];
          next.push_back({ c, mesh.tris[t][i], mesh.tris[t][(i + 1) % 3],
            cs.chartOfTriangle[mesh.adjacent[t][i]] });
        }
      }
    }
    std::sort(next.begin(), next.end(), boundaryEdgeBefore);
    used.assign(next.size(), 0);
  }

  /// The first unwalked boundary half-edge of chart c that starts at a, or -1.
  std::int64_t findNext(int c, std::int64_t a) const
  {
    auto it = std::lower_bound(next.begin(), next.end(), BoundaryEdge{ c, a, 0 }, boundaryEdgeBefore);
    while (it != next.end() && it->c == c && it->a == a)
    {
      if (!used[it - next.begin()])
      {
        return it - next.begin();
      }
      ++it;
    }
    return -1;
  }

  int findGroup(int c)
  {
    while (group[c] != c)
    {
      c = group[c] = group[group[c]];
    }
    return c;
  }

  /// Plane groups, as the embedding makes them: charts of one axis that share a vertex lie on
  /// one plane.
  void planeGroups()
  {
    group.resize(nc);
    std::iota(group.begin(), group.end(), 0);
    for (std::int64_t v = 0; v < nv; ++v)
    {
      const auto& cv = cs.chartsOfVertex[v];
      for (std::size_t a = 0; a < cv.size(); ++a)
      {
        for (std::size_t b = a + 1; b < cv.size(); ++b)
        {
          if (labelAxis(cs.chartLabel[cv[a]]) == labelAxis(cs.chartLabel[cv[b]]))
          {
            group[findGroup(cv[a])] = findGroup(cv[b]);
          }
        }
      }
    }
    cs.planeGroup.resize(nc);
    for (int c = 0; c < nc; ++c)
    {
      cs.planeGroup[c] = findGroup(c);
    }
  }

  /// The plane group of the chart of that axis at v, or -1.
  int groupAt(std::int64_t v, int axis)
  {
    for (int c : cs.chartsOfVertex[v])
    {
      if (labelAxis(cs.chartLabel[c]) == axis)
      {
        return findGroup(c);
      }
    }
    return -1;
  }

  /// The issue of the polycube edge between charts c and b, from start.a to end.b, whose two
  /// end corners lie on one plane of the third axis t (the edge would have zero length).
  void zeroLengthEdgeIssue(int c, int b, int t, const BoundaryEdge& start, const BoundaryEdge& end,
    std::size_t edgeLength)
  {
    ChartIssue is;
    is.kind = ChartIssue::Kind::Edge;
    is.chart = c;
    is.label = cs.chartLabel[c];
    is.vertex = start.a;
    int endChart = -1, otherEnd = -1;
    for (int x : cs.chartsOfVertex[start.a])
    {
      endChart = labelAxis(cs.chartLabel[x]) == t ? x : endChart;
    }
    for (int x : cs.chartsOfVertex[end.b])
    {
      otherEnd = labelAxis(cs.chartLabel[x]) == t ? x : otherEnd;
    }
    is.otherVertex = end.b;
    is.related = { b, endChart };
    if (otherEnd != endChart)
    {
      is.related.push_back(otherEnd);
    }
    is.reason = "its edge with chart " + std::to_string(b) + " (" + labelName(cs.chartLabel[b]) +
      ", " + std::to_string(edgeLength) + " mesh edges long) has both ends on the plane of chart " +
      std::to_string(endChart) + " (the edge would have zero length)";
    cs.issues.push_back(is);
  }

  /// The polycube edges of a loop of chart c (its half-edges loopEdges, a corner at the start
  /// of loopEdges[first]), from corner to corner: the side planes of the first loop, and the
  /// issue of each zero-length edge (each edge once: from its lower chart). A polycube edge
  /// between charts of axes a and b runs along the third axis t; when the t-charts at its two
  /// end corners are of one group, the edge has zero length.
  void polycubeEdges(int c, const std::vector<std::int64_t>& loopEdges, std::size_t first)
  {
    const std::size_t m = loopEdges.size();
    const bool firstLoop = loops[c] == 1;
    for (std::size_t i = 0; i < m;)
    {
      const BoundaryEdge& start = next[loopEdges[(first + i) % m]];
      std::size_t j = i;
      while (cs.chartsOfVertex[next[loopEdges[(first + j) % m]].b].size() < 3)
      {
        ++j;
      }
      const BoundaryEdge& end = next[loopEdges[(first + j) % m]];
      const std::size_t edgeLength = j - i + 1;
      i = j + 1;
      const int b = start.n;
      if (firstLoop)
      {
        sidePlanes[c].push_back(findGroup(b));
      }
      const int la = labelAxis(cs.chartLabel[c]), lb = labelAxis(cs.chartLabel[b]);
      if (c > b || la == lb || end.n != b)
      {
        continue;
      }
      const int g0 = groupAt(start.a, 3 - la - lb);
      if (g0 >= 0 && g0 == groupAt(end.b, 3 - la - lb) &&
        zeroLengthEdges.insert(std::make_pair(c, b)).second)
      {
        zeroLengthEdgeIssue(c, b, 3 - la - lb, start, end, edgeLength);
      }
    }
  }

  /// Walks every boundary loop of every chart: its corners, then its polycube edges.
  void walkLoops()
  {
    loops.assign(nc, 0);
    loopCorners.assign(nc, {});
    sidePlanes.assign(nc, {});
    std::vector<std::int64_t> loopEdges;
    for (std::size_t k = 0; k < next.size(); ++k)
    {
      if (used[k])
      {
        continue;
      }
      const int c = next[k].c;
      int corners = 0;
      loopEdges.clear();
      std::int64_t e = static_cast<std::int64_t>(k);
      while (e >= 0)
      {
        used[e] = 1;
        loopEdges.push_back(e);
        if (cs.chartsOfVertex[next[e].b].size() >= 3)
        {
          ++corners;
        }
        e = findNext(c, next[e].b);
      }
      ++loops[c];
      loopCorners[c].push_back(corners);
      std::size_t first = loopEdges.size();
      for (std::size_t i = 0; i < loopEdges.size(); ++i)
      {
        if (cs.chartsOfVertex[next[loopEdges[i]].a].size() >= 3)
        {
          first = i;
          break;
        }
      }
      if (corners >= 2 && first != loopEdges.size())
      {
        polycubeEdges(c, loopEdges, first);
      }
    }
  }

  /// Mirrored twins: two rectangular charts of one label between the same four planes, met in
  /// opposite cyclic orders. A rectangle between four given planes has one orientation, so one
  /// of the two comes out mirrored on P0 whatever the plane positions: the smaller is reported.
  void mirroredTwinIssues()
  {
    std::map<std::pair<int, std::vector<int>>, std::vector<int>> rectangles;
    for (int c = 0; c < nc; ++c)
    {
      const auto& sp = sidePlanes[c];
      if (loops[c] != 1 || sp.size() != 4)
      {
        continue;
      }
      std::vector<int> key = sp;
      std::sort(key.begin(), key.end());
      if (std::adjacent_find(key.begin(), key.end()) == key.end())
      {
        rectangles[std::make_pair(cs.chartLabel[c], key)].push_back(c);
      }
    }
    for (const auto& kv : rectangles)
    {
      const auto& list = kv.second;
      for (std::size_t a = 0; a < list.size(); ++a)
      {
        for (std::size_t b = a + 1; b < list.size(); ++b)
        {
          const int ca = list[a], cb = list[b];
          if (sameCycle(sidePlanes[ca], sidePlanes[cb]))
          {
            continue;
          }
          const int smaller = cs.chartArea[ca] <= cs.chartArea[cb] ? ca : cb;
          const int larger = smaller == ca ? cb : ca;
          ChartIssue is;
          is.kind = ChartIssue::Kind::Chart;
          is.chart = smaller;
          is.label = cs.chartLabel[smaller];
          is.related = { larger };
          is.reason = "it and chart " + std::to_string(larger) + " (" +
            labelName(cs.chartLabel[larger]) + ") lie between the same four planes in opposite " +
            "orders, so one of them would be mirrored on P0 (merge this one into a neighbour)";
          cs.issues.push_back(is);
        }
      }
    }
  }

  /// Whether y is a cyclic rotation of x (of the same size).
  static bool sameCycle(const std::vector<int>& x, const std::vector<int>& y)
  {
    for (std::size_t r = 0; r < x.size(); ++r)
    {
      bool same = true;
      for (std::size_t k = 0; k < x.size() && same; ++k)
      {
        same = x[k] == y[(k + r) % y.size()];
      }
      if (same)
      {
        return true;
      }
    }
    return false;
  }

  /// Charts that cannot be a polycube face: the whole surface, a handle (genus from the Euler
  /// characteristic), a boundary loop with fewer than 4 corners.
  void topologyIssues()
  {
    for (int c = 0; c < nc; ++c)
    {
      const std::int64_t E = (3 * faces[c] + boundaryEdges[c]) / 2;
      const std::int64_t chi = vertexCount[c] - E + faces[c];
      const std::int64_t genus2 = 2 - chi - loops[c];
      std::ostringstream why;
      if (loops[c] == 0)
      {
        why << "one label covers the whole surface";
      }
      else if (genus2 != 0)
      {
        why << "the chart wraps around a handle (genus " << genus2 / 2.0 << ")";
      }
      else
      {
        for (int k : loopCorners[c])
        {
          if (k < 4)
          {
            why << "a boundary loop of the chart has " << k
                << " corners (a polycube face needs at least 4)";
            break;
          }
        }
      }
      if (!why.str().empty())
      {
        ChartIssue is;
        is.chart = c;
        is.label = cs.chartLabel[c];
        is.reason = why.str();
        cs.issues.push_back(is);
      }
    }
  }
};
}

void analyzeCharts(const PolycubeMesh& mesh, const std::vector<int>& labels, ChartStructure& cs)
{
  chargeWork(static_cast<double>(mesh.tris.size()));
  cs.chartLabel.clear();
  cs.chartArea.clear();
  cs.corners.clear();
  cs.planeGroup.clear();
  cs.issues.clear();
  ChartAnalysis a(mesh, labels, cs);
  a.floodCharts();
  a.vertexIssues();
  a.chordIssues();
  a.collectBoundaries();
  a.planeGroups();
  a.walkLoops();
  a.mirroredTwinIssues();
  a.topologyIssues();
}

ChartStructure analyzeCharts(const PolycubeMesh& mesh, const std::vector<int>& labels)
{
  ChartStructure cs;
  analyzeCharts(mesh, labels, cs);
  return cs;
}

bool repairChords(const PolycubeMesh& mesh, const ChartStructure& cs, std::vector<int>& labels,
  bool keepOppositeApart)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  std::vector<char> dirty(nt, 0);
  bool changed = false;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    const int c = cs.chartOfTriangle[t];
    for (int i = 0; i < 3 && !dirty[t]; ++i)
    {
      const std::int64_t sn = mesh.adjacent[t][i];
      if (cs.chartOfTriangle[sn] != c || dirty[sn])
      {
        continue;
      }
      const auto& ca = cs.chartsOfVertex[mesh.tris[t][i]];
      const auto& cb = cs.chartsOfVertex[mesh.tris[t][(i + 1) % 3]];
      int common = -1;
      for (int x : ca)
      {
        if (x != c && std::find(cb.begin(), cb.end(), x) != cb.end())
        {
          common = x;
          break;
        }
      }
      if (common < 0 || (keepOppositeApart && labelsOpposite(cs.chartLabel[common], labels[t])))
      {
        continue;
      }
      auto touching = [&](std::int64_t tri) {
        int k = 0;
        for (int e = 0; e < 3; ++e)
        {
          k += cs.chartOfTriangle[mesh.adjacent[tri][e]] == common;
        }
        return k;
      };
      const std::int64_t victim = touching(sn) > touching(t) ? sn : t;
      if (keepOppositeApart)
      {
        bool opposite = false;
        for (int e = 0; e < 3; ++e)
        {
          opposite |= labelsOpposite(labels[mesh.adjacent[victim][e]], cs.chartLabel[common]);
        }
        if (opposite)
        {
          continue;
        }
      }
      labels[victim] = cs.chartLabel[common];
      dirty[victim] = 1;
      for (int e = 0; e < 3; ++e)
      {
        dirty[mesh.adjacent[victim][e]] = 1;
      }
      changed = true;
    }
  }
  return changed;
}

std::string PolycubeResult::summary() const
{
  std::ostringstream s;
  std::size_t k = 0;
  for (const auto& is : this->issues)
  {
    if (k++ == 20)
    {
      s << "... and " << this->issues.size() - 20 << " more\n";
      break;
    }
    if (is.chart >= 0)
    {
      s << "chart " << is.chart << " (" << labelName(is.label) << ")";
    }
    if (is.vertex >= 0)
    {
      s << (is.chart >= 0 ? ", " : "") << "vertex " << is.vertex;
    }
    s << ": " << is.reason << "\n";
  }
  return s.str();
}
}

namespace hexshell
{
namespace
{
// A mesh edge on the boundary of chart c with chart n of another axis, with the sign of the
// bend of `target` across it (cv: positive convex).
struct FacingEdge
{
  int c, n;
  std::int64_t a, b;
  double cv;
};

// A maximal chain of such edges between one pair of charts.
struct FacingSegment
{
  int c, n;
  double cv = 0, length = 0;
  double lo = 1e300, hi = -1e300; // extent along the edge axis
  std::int64_t vertex = -1;        // a vertex in its middle
};

// Boundary mesh edges between charts of different axes.
std::vector<FacingEdge> facingEdges(
  const PolycubeMesh& mesh, const ChartStructure& cs, const std::vector<double>& target)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  std::vector<FacingEdge> edges;
  std::vector<std::array<double, 3>> normal(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    triangleNormal(target, mesh.tris[t], normal[t].data());
  }
  for (std::int64_t t = 0; t < nt; ++t)
  {
    const int c = cs.chartOfTriangle[t];
    for (int i = 0; i < 3; ++i)
    {
      const std::int64_t s = mesh.adjacent[t][i];
      const int n = cs.chartOfTriangle[s];
      if (n == c || labelAxis(cs.chartLabel[n]) == labelAxis(cs.chartLabel[c]))
      {
        continue;
      }
      const std::int64_t a = mesh.tris[t][i], b = mesh.tris[t][(i + 1) % 3];
      const double* na = normal[t].data();
      const double* nb = normal[s].data();
      const double x[3] = { na[1] * nb[2] - na[2] * nb[1], na[2] * nb[0] - na[0] * nb[2],
        na[0] * nb[1] - na[1] * nb[0] };
      double cv = 0;
      for (int d = 0; d < 3; ++d)
      {
        cv += x[d] * (target[3 * b + d] - target[3 * a + d]);
      }
      edges.push_back({ c, n, a, b, cv });
    }
  }
  return edges;
}

// The first edge of the segment through edge k0: walked back to a corner, or k0 itself around a
// closed loop.
std::size_t segmentStart(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<FacingEdge>& edges,
  const std::map<std::pair<int, std::int64_t>, std::size_t>& startAt, std::size_t k0)
{
  // Walk back to the segment's start (a corner), or around a closed loop.
  std::size_t k = k0;
  for (std::size_t guard = 0; guard < edges.size(); ++guard)
  {
    if (cs.chartsOfVertex[edges[k].a].size() >= 3)
    {
      break;
    }
    // The edge before k ends at k.a: find it by searching the edges of chart c ending at a.
    bool found = false;
    for (std::int64_t t : mesh.fans[edges[k].a])
    {
      if (cs.chartOfTriangle[t] != edges[k].c)
      {
        continue;
      }
      for (int i = 0; i < 3 && !found; ++i)
      {
        if (mesh.tris[t][(i + 1) % 3] == edges[k].a &&
          cs.chartOfTriangle[mesh.adjacent[t][i]] == edges[k].n)
        {
          auto it = startAt.find({ edges[k].c, mesh.tris[t][i] });
          if (it != startAt.end() && edges[it->second].n == edges[k].n)
          {
            k = it->second;
            found = true;
          }
        }
      }
      if (found)
      {
        break;
      }
    }
    if (!found || k == k0)
    {
      break;
    }
  }
  return k;
}

// The segment that starts at edge k: its edges marked `id` in segOf, its bend, length, extent
// and middle vertex.
FacingSegment chainSegment(const ChartStructure& cs, const std::vector<FacingEdge>& edges,
  const std::map<std::pair<int, std::int64_t>, std::size_t>& startAt,
  const std::vector<double>& target, std::size_t k, int id, std::vector<int>& segOf)
{
  FacingSegment sg;
  sg.c = edges[k].c;
  sg.n = edges[k].n;
  const int t = 3 - labelAxis(cs.chartLabel[sg.c]) - labelAxis(cs.chartLabel[sg.n]);
  std::vector<std::int64_t> chain;
  for (std::size_t guard = 0; guard <= edges.size(); ++guard)
  {
    if (segOf[k] >= 0)
    {
      break;
    }
    segOf[k] = id;
    const FacingEdge& e = edges[k];
    chain.push_back(e.b);
    sg.cv += e.cv;
    double l2 = 0;
    for (int d = 0; d < 3; ++d)
    {
      l2 += (target[3 * e.b + d] - target[3 * e.a + d]) * (target[3 * e.b + d] - target[3 * e.a + d]);
    }
    sg.length += std::sqrt(l2);
    sg.lo = std::min({ sg.lo, target[3 * e.a + t], target[3 * e.b + t] });
    sg.hi = std::max({ sg.hi, target[3 * e.a + t], target[3 * e.b + t] });
    if (cs.chartsOfVertex[e.b].size() >= 3)
    {
      break;
    }
    auto it = startAt.find({ e.c, e.b });
    if (it == startAt.end() || edges[it->second].n != e.n)
    {
      break;
    }
    k = it->second;
  }
  sg.vertex = chain.empty() ? edges[k].a : chain[chain.size() / 2];
  return sg;
}

// One Facing issue per chart and plane with two segments facing each other.
std::vector<ChartIssue> facingIssues(const ChartStructure& cs,
  const std::vector<FacingSegment>& segs)
{
  // Per chart and neighbouring plane: the segments, with the side of that plane the chart lies
  // on (behind the neighbour's outward normal at a convex edge, in front at a concave one).
  std::map<std::pair<int, int>, std::vector<int>> byPlane;
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    byPlane[{ segs[k].c, cs.planeGroup[segs[k].n] }].push_back(static_cast<int>(k));
  }
  std::vector<ChartIssue> issues;
  std::set<std::pair<int, int>> reported;
  for (const auto& kv : byPlane)
  {
    const auto& list = kv.second;
    for (std::size_t i = 0; i < list.size(); ++i)
    {
      for (std::size_t j = i + 1; j < list.size(); ++j)
      {
        const FacingSegment& p = segs[list[i]];
        const FacingSegment& q = segs[list[j]];
        const double bp = p.cv / std::max(p.length, 1e-300), bq = q.cv / std::max(q.length, 1e-300);
        if (std::abs(bp) < 0.05 || std::abs(bq) < 0.05 || (bp > 0) == (bq > 0))
        {
          continue; // same side (or a bend too slight to tell)
        }
        // Edges with one and the same neighbour N lie on one line (where the planes of C and N
        // meet), with C on opposite sides of N's plane and N on opposite sides of C's: both
        // charts must cross that line between the edges, which the plane orders the target
        // votes for do not allow (the only turning-number fix reverses the convex edge's order
        // and squeezes the chart). Such edges count whether or not they
        // overlap; edges with two different charts of one plane only where they overlap.
        const bool oneNeighbour = p.n == q.n;
        if ((!oneNeighbour && std::min(p.hi, q.hi) <= std::max(p.lo, q.lo)) ||
          !reported.insert(kv.first).second)
        {
          continue; // apart along their axis (with two charts), or reported already
        }
        ChartIssue is;
        is.kind = ChartIssue::Kind::Facing;
        is.chart = p.c;
        is.label = cs.chartLabel[p.c];
        is.related = { p.n, q.n };
        is.vertex = p.vertex;
        is.otherVertex = q.vertex;
        is.reason = "its edges with chart " + std::to_string(p.n) + " (" +
          labelName(cs.chartLabel[p.n]) + ") and chart " + std::to_string(q.n) + " (" +
          labelName(cs.chartLabel[q.n]) + ") lie on one plane, one convex and one concave, " +
          "facing each other: the chart between them would have zero width on P0";
        issues.push_back(is);
      }
    }
  }
  return issues;
}
}

std::vector<ChartIssue> facingSideIssues(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<double>& target)
{
  chargeWork(static_cast<double>(mesh.tris.size()));
  // Boundary mesh edges between charts of different axes, joined into segments (maximal
  // chains between one pair of charts, through vertices of only those two charts).
  const std::vector<FacingEdge> edges = facingEdges(mesh, cs, target);
  // Chain the edges of each (chart, neighbour) pair: edge k ends at the vertex where the next
  // one starts, unless that vertex is a corner.
  std::map<std::pair<int, std::int64_t>, std::size_t> startAt; // (chart, a) -> edge
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    startAt[{ edges[k].c, edges[k].a }] = k;
  }
  std::vector<int> segOf(edges.size(), -1);
  std::vector<FacingSegment> segs;
  for (std::size_t k0 = 0; k0 < edges.size(); ++k0)
  {
    if (segOf[k0] >= 0)
    {
      continue;
    }
    const std::size_t k = segmentStart(mesh, cs, edges, startAt, k0);
    segs.push_back(chainSegment(cs, edges, startAt, target, k, static_cast<int>(segs.size()), segOf));
  }
  return facingIssues(cs, segs);
}
}
