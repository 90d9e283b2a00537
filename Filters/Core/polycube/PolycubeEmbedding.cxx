// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Steps 4-5 of Polycube.h: positions on P0, quantization to the lattice, checks, distortion.
#include "polycube/Polycube.h"

#include "polycube/ChartUntangle.h"
#include "polycube/PolycubeBijection.h"
#include "polycube/PolycubeLabeling.h"
#include "polycube/PolycubeMesh.h"
#include "polycube/PolycubeSphere.h"
#include "polycube/PolycubeDistortion.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace hexshell
{

namespace
{

/// A polycube edge: the chain of boundary vertices between two corners, between two charts.
struct Segment
{
  std::int64_t from = -1, to = -1;
  int chartA = -1, chartB = -1;
  std::vector<std::int64_t> chain; ///< from .. to
};

double dist3(const double* a, const double* b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
    (a[2] - b[2]) * (a[2] - b[2]));
}

/// Chains of chart-boundary edges between corners (loops without a corner are skipped: the
/// labeling check reports them).
std::vector<Segment> extractSegments(const PolycubeMesh& mesh, const ChartStructure& cs)
{
  const std::int64_t nv = mesh.numberOfPoints;
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  std::vector<std::vector<std::int64_t>> bnbr(nv);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const std::int64_t a = mesh.tris[t][i], b = mesh.tris[t][(i + 1) % 3];
      if (a < b && cs.chartOfTriangle[t] != cs.chartOfTriangle[mesh.adjacent[t][i]])
      {
        bnbr[a].push_back(b);
        bnbr[b].push_back(a);
      }
    }
  }
  auto isCorner = [&](std::int64_t v) { return cs.chartsOfVertex[v].size() >= 3; };
  auto edgeCharts = [&](std::int64_t a, std::int64_t b, int& ca, int& cb) {
    for (std::int64_t t : mesh.fans[a])
    {
      for (int i = 0; i < 3; ++i)
      {
        if (mesh.tris[t][i] == a && mesh.tris[t][(i + 1) % 3] == b)
        {
          ca = cs.chartOfTriangle[t];
          cb = cs.chartOfTriangle[mesh.adjacent[t][i]];
          return;
        }
      }
    }
  };
  std::vector<Segment> segs;
  std::vector<char> visitedStart(nv, 0);
  for (std::int64_t c : cs.corners)
  {
    for (std::int64_t first : bnbr[c])
    {
      // Walk once per direction; keep the segment only from its smaller end (or both ends
      // equal: a segment from a corner back to itself, kept once by its first edge order).
      Segment s;
      s.from = c;
      s.chain.push_back(c);
      std::int64_t prev = c, cur = first;
      edgeCharts(c, first, s.chartA, s.chartB);
      std::size_t guard = 0;
      while (!isCorner(cur) && guard++ < static_cast<std::size_t>(nv))
      {
        s.chain.push_back(cur);
        std::int64_t nxt = -1;
        for (std::int64_t w : bnbr[cur])
        {
          if (w != prev)
          {
            nxt = w;
            break;
          }
        }
        if (nxt < 0)
        {
          break;
        }
        prev = cur;
        cur = nxt;
      }
      s.chain.push_back(cur);
      s.to = cur;
      const std::int64_t second = s.chain[1];
      const std::int64_t penult = s.chain[s.chain.size() - 2];
      if (s.from < s.to || (s.from == s.to && second < penult) ||
        (s.from == s.to && second == penult && s.chain.size() <= 2 && first < c))
      {
        segs.push_back(std::move(s));
      }
    }
  }
  (void)visitedStart;
  return segs;
}

/// Per axis d, the least squares of sum w |p_i - p_j - (y_i - y_j)|^2 (targetWeight 1) or of
/// sum w |p_i - p_j|^2 (targetWeight 0) over the unknowns, every other coordinate held at
/// `coords`; `unknownOf[v]` is the unknown of vertex v in this axis (or -1: held), unknowns
/// [0, nUnknowns). Plus a tiny anchor to `target` that removes the null space.
bool solveAxis(const PolycubeMesh& mesh, const std::vector<double>& target,
  const std::vector<std::array<double, 3>>& w, int d, const std::vector<int>& unknownOf,
  int nUnknowns, double targetWeight, std::vector<double>& coords, std::vector<double>* unknownValues)
{
  if (nUnknowns == 0)
  {
    return true;
  }
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(12 * nt);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nUnknowns);
  std::vector<double> diag(nUnknowns, 0.0), anchorSum(nUnknowns, 0.0);
  std::vector<int> members(nUnknowns, 0);
  double wsum = 0;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const std::int64_t a = mesh.tris[t][i], b = mesh.tris[t][(i + 1) % 3];
      const int ua = unknownOf[a], ub = unknownOf[b];
      const double wi = w[t][i];
      wsum += wi;
      const double g = targetWeight * (target[3 * a + d] - target[3 * b + d]);
      if (ua >= 0 && ua == ub)
      {
        continue;
      }
      if (ua >= 0)
      {
        trip.emplace_back(ua, ua, wi);
        rhs[ua] += wi * g;
        if (ub >= 0)
        {
          trip.emplace_back(ua, ub, -wi);
        }
        else
        {
          rhs[ua] += wi * coords[3 * b + d];
        }
      }
      if (ub >= 0)
      {
        trip.emplace_back(ub, ub, wi);
        rhs[ub] -= wi * g;
        if (ua >= 0)
        {
          trip.emplace_back(ub, ua, -wi);
        }
        else
        {
          rhs[ub] += wi * coords[3 * a + d];
        }
      }
    }
  }
  const double eps = 1e-8 * wsum / static_cast<double>(3 * nt);
  for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
  {
    const int u = unknownOf[v];
    if (u >= 0)
    {
      trip.emplace_back(u, u, eps);
      rhs[u] += eps * target[3 * v + d];
    }
  }
  Eigen::SparseMatrix<double> A(nUnknowns, nUnknowns);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  Eigen::VectorXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
  {
    if (unknownOf[v] >= 0)
    {
      coords[3 * v + d] = x[unknownOf[v]];
    }
  }
  if (unknownValues)
  {
    unknownValues->assign(x.data(), x.data() + nUnknowns);
  }
  return true;
}

/// The order of two planes of one axis that polycube edges run between: every edge between
/// them runs the same way along the axis.
struct PlaneRelation
{
  int axis, lo, hi;      ///< planes lo < hi (indices) of one axis
  double vote;           ///< > 0: the geometry wants plane lo below plane hi
  double continuousVote; ///< the same from the continuous solve
  int orientation;       ///< +1: plane lo below plane hi on P0, -1: above
};

/// The index in `relations` of the relation between planes lo < hi of axis t (out of nc plane
/// groups), added with no votes (orientation +1) where it is new.
int relationIndex(std::vector<PlaneRelation>& relations, std::map<long long, int>& relationOf,
  int t, int lo, int hi, int nc)
{
  const long long key = (static_cast<long long>(t) * (nc + 1) + lo) * (nc + 1) + hi;
  const auto found = relationOf.emplace(key, static_cast<int>(relations.size()));
  if (found.second)
  {
    relations.push_back({ t, lo, hi, 0.0, 0.0, 1 });
  }
  return found.first->second;
}

/// Orientations of the plane relations (the directions of the polycube edges). Each starts
/// from its vote (the convexity of the target along its edges); then, where a chart's polygon
/// would not turn once around positively (a rectilinear polygon turns +4 quarter turns along
/// its outer loop and -4 along each hole, counting +1 at each left and -1 at each right
/// corner), single relations are reversed, the one that lowers the total turning error most
/// and costs the least vote first, as long as the orders of each axis stay acyclic. A polygon
/// with the wrong turning number cannot be simple, so no interior embedding of it can be free
/// of flips (blub: two small charts came out mirrored, two large ones turned twice).
std::vector<ChartIssue> chooseEdgeDirections(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<double>& target, const std::vector<Segment>& segs,
  const std::vector<int>& segRelation, const std::vector<int>& segSense,
  std::vector<PlaneRelation>& relations, bool search, bool describe = false,
  int* totalError = nullptr)
{
  if (search)
  {
    for (PlaneRelation& r : relations)
    {
      r.orientation = r.vote > 0 ? 1 : (r.vote < 0 ? -1 : (r.continuousVote >= 0 ? 1 : -1));
    }
  }
  const int nc = cs.numberOfCharts();
  // Loops of each chart as cycles of (segment, forward): chart A of a segment walks it
  // from -> to, chart B to -> from (each keeps its chart on the left).
  struct Step
  {
    int seg;
    bool forward;
  };
  std::map<std::pair<int, std::int64_t>, std::vector<Step>> startsAt;
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    startsAt[{ segs[k].chartA, segs[k].from }].push_back({ static_cast<int>(k), true });
    startsAt[{ segs[k].chartB, segs[k].to }].push_back({ static_cast<int>(k), false });
  }
  struct Loop
  {
    int chart;
    std::vector<Step> steps;
    int required;
    double area;
    std::vector<char> singleFan; ///< per step: its end corner has one triangle of the chart
  };
  std::vector<Loop> loops;
  std::map<std::pair<int, std::int64_t>, std::size_t> used;
  for (auto& kv : startsAt)
  {
    while (used[kv.first] < kv.second.size())
    {
      auto key = kv.first;
      Loop loop;
      loop.chart = key.first;
      loop.area = 0;
      const int l = cs.chartLabel[loop.chart], ax = labelAxis(l), pu = (ax + 1) % 3, pv = (ax + 2) % 3;
      bool closed = false;
      for (std::size_t guard = 0; guard <= segs.size(); ++guard)
      {
        auto it = startsAt.find(key);
        if (it == startsAt.end() || used[key] >= it->second.size())
        {
          break;
        }
        const Step st = it->second[used[key]++];
        loop.steps.push_back(st);
        const Segment& sg = segs[st.seg];
        const std::size_t n = sg.chain.size();
        for (std::size_t j = 0; j + 1 < n; ++j)
        {
          const std::int64_t p = st.forward ? sg.chain[j] : sg.chain[n - 1 - j];
          const std::int64_t q = st.forward ? sg.chain[j + 1] : sg.chain[n - 2 - j];
          loop.area += target[3 * p + pu] * target[3 * q + pv] - target[3 * q + pu] * target[3 * p + pv];
        }
        const std::int64_t end = st.forward ? sg.to : sg.from;
        key = { loop.chart, end };
        if (key == kv.first)
        {
          closed = true;
          break;
        }
      }
      loop.area *= 0.5 * labelSign(l);
      if (closed)
      {
        for (const Step& st : loop.steps)
        {
          const std::int64_t v = st.forward ? segs[st.seg].to : segs[st.seg].from;
          int inChart = 0;
          for (std::int64_t t : mesh.fans[v])
          {
            inChart += cs.chartOfTriangle[t] == loop.chart;
          }
          loop.singleFan.push_back(inChart == 1);
        }
        loops.push_back(std::move(loop));
      }
    }
  }
  // The outer loop of each chart: the one of the largest signed area in the target.
  std::vector<int> outer(nc, -1);
  for (std::size_t k = 0; k < loops.size(); ++k)
  {
    int& o = outer[loops[k].chart];
    if (o < 0 || loops[k].area > loops[o].area)
    {
      o = static_cast<int>(k);
    }
  }
  for (std::size_t k = 0; k < loops.size(); ++k)
  {
    loops[k].required = outer[loops[k].chart] == static_cast<int>(k) ? 4 : -4;
  }
  auto turning = [&](const Loop& loop, bool& known, int* badReflex = nullptr,
                   std::vector<int>* perCorner = nullptr) {
    const int l = cs.chartLabel[loop.chart], ax = labelAxis(l), pu = (ax + 1) % 3, pv = (ax + 2) % 3;
    const double sg = labelSign(l);
    int sum = 0;
    known = true;
    const std::size_t n = loop.steps.size();
    auto dir = [&](const Step& st, int& axis) {
      const Segment& s = segs[st.seg];
      const int la = labelAxis(cs.chartLabel[s.chartA]), lb = labelAxis(cs.chartLabel[s.chartB]);
      axis = 3 - la - lb;
      const int r = segRelation[st.seg];
      if (r < 0)
      {
        return 0;
      }
      const int sigma = segSense[st.seg] * relations[r].orientation;
      return st.forward ? sigma : -sigma;
    };
    for (std::size_t k = 0; k < n; ++k)
    {
      int t1 = 0, t2 = 0;
      const int s1 = dir(loop.steps[k], t1), s2 = dir(loop.steps[(k + 1) % n], t2);
      if (s1 == 0 || s2 == 0)
      {
        known = false;
        return 0;
      }
      double cross = 0;
      if (t1 == pu && t2 == pv)
      {
        cross = sg * s1 * s2;
      }
      else if (t1 == pv && t2 == pu)
      {
        cross = -sg * s1 * s2;
      }
      sum += cross > 0 ? 1 : (cross < 0 ? -1 : 0);
      if (perCorner)
      {
        perCorner->push_back(cross > 0 ? 1 : (cross < 0 ? -1 : 0));
      }
      if (badReflex && cross < 0 && loop.singleFan[k])
      {
        ++*badReflex;
      }
    }
    return sum;
  };
  auto error = [&]() {
    int e = 0;
    for (const Loop& loop : loops)
    {
      bool known = true;
      int bad = 0;
      const int tn = turning(loop, known, &bad);
      if (known)
      {
        e += std::abs(tn - loop.required);
      }
    }
    return e;
  };
  auto acyclic = [&](int axis) {
    int G = 0;
    for (const PlaneRelation& r : relations)
    {
      if (r.axis == axis)
      {
        G = std::max(G, r.hi + 1);
      }
    }
    std::vector<std::vector<int>> succ(G);
    std::vector<int> indeg(G, 0);
    for (const PlaneRelation& r : relations)
    {
      if (r.axis == axis)
      {
        const int a = r.orientation > 0 ? r.lo : r.hi, b = r.orientation > 0 ? r.hi : r.lo;
        succ[a].push_back(b);
        ++indeg[b];
      }
    }
    std::vector<int> ready;
    for (int g = 0; g < G; ++g)
    {
      if (indeg[g] == 0)
      {
        ready.push_back(g);
      }
    }
    int done = 0;
    while (!ready.empty())
    {
      const int g = ready.back();
      ready.pop_back();
      ++done;
      for (int h : succ[g])
      {
        if (--indeg[h] == 0)
        {
          ready.push_back(h);
        }
      }
    }
    return done == G;
  };
  auto candidates = [&]() {
    std::vector<int> list;
    std::vector<char> seen(relations.size(), 0);
    for (const Loop& loop : loops)
    {
      bool known = true;
      int bad = 0;
      if (turning(loop, known, &bad) != loop.required && known)
      {
        for (const Step& st : loop.steps)
        {
          const int r = segRelation[st.seg];
          if (r >= 0 && !seen[r])
          {
            seen[r] = 1;
            list.push_back(r);
          }
        }
      }
    }
    return list;
  };
  // Reversing a relation loses the vote it agreed with (or gains the one it contradicted).
  auto flip = [&](int r) {
    relations[r].orientation = -relations[r].orientation;
    return -relations[r].orientation * relations[r].vote * 2.0;
  };
  int e = error();
  for (int iteration = 0; search && e > 0 && iteration < 200; ++iteration)
  {
    // Single reversals first; where none lowers the error, pairs (the second among the
    // relations of the loops that the first one leaves wrong).
    int best1 = -1, best2 = -1, bestE = e;
    double bestCost = 0;
    const std::vector<int> first = candidates();
    for (int depth = 1; depth <= 2 && best1 < 0; ++depth)
    {
      for (int r : first)
      {
        const bool wasAcyclic = acyclic(relations[r].axis);
        const double c1 = flip(r);
        if (!acyclic(relations[r].axis) && wasAcyclic)
        {
          flip(r);
          continue;
        }
        if (depth == 1)
        {
          const int e2 = error();
          if (e2 < bestE || (e2 == bestE && best1 >= 0 && c1 < bestCost))
          {
            best1 = r;
            bestE = e2;
            bestCost = c1;
          }
        }
        else
        {
          for (int r2 : candidates())
          {
            if (r2 == r)
            {
              continue;
            }
            const bool was2 = acyclic(relations[r2].axis);
            const double c2 = flip(r2);
            if (acyclic(relations[r2].axis) || !was2)
            {
              const int e2 = error();
              if (e2 < bestE || (e2 == bestE && best1 >= 0 && c1 + c2 < bestCost))
              {
                best1 = r;
                best2 = r2;
                bestE = e2;
                bestCost = c1 + c2;
              }
            }
            flip(r2);
          }
        }
        flip(r);
      }
    }
    if (best1 < 0)
    {
      break;
    }
    flip(best1);
    if (best2 >= 0)
    {
      flip(best2);
    }
    e = bestE;
  }
  // What is still wrong, as issues (every one of them flips a triangle on P0).
  if (totalError)
  {
    *totalError = error();
  }
  std::vector<ChartIssue> issues;
  for (const Loop& loop : loops)
  {
    bool known = true;
    int bad = 0;
    const int tn = turning(loop, known, &bad);
    if (!known)
    {
      continue;
    }
    const int l = cs.chartLabel[loop.chart];
    if (tn != loop.required)
    {
      ChartIssue is;
      is.kind = ChartIssue::Kind::Embedding;
      is.chart = loop.chart;
      is.label = l;
      is.vertex = loop.steps.empty()
        ? -1
        : (loop.steps[0].forward ? segs[loop.steps[0].seg].from : segs[loop.steps[0].seg].to);
      // The charts along the loop, in its order, one entry per polycube edge (a chart that the
      // loop meets twice appears twice: the repairs try moves between them).
      for (const Step& st : loop.steps)
      {
        const Segment& sg = segs[st.seg];
        is.related.push_back(sg.chartA == loop.chart ? sg.chartB : sg.chartA);
      }
      std::ostringstream why;
      why << "its " << (loop.required > 0 ? "outer boundary" : "hole") << " of " << loop.steps.size()
          << " polycube edges turns " << tn << " quarter turns instead of " << loop.required
          << (search ? " with every order of its neighbours' planes that suits the other charts"
                     : " with these orders of its neighbours' planes")
          << " (its polygon cannot be simple: e.g. two charts of one label between the same four"
             " planes, one of them mirrored; relabel it)";
      if (describe)
      {
        // Each polycube edge as neighbour chart (label), then the turn at its end corner.
        why << "; edges:";
        std::vector<int> perCorner;
        turning(loop, known, nullptr, &perCorner);
        for (std::size_t k = 0; k < loop.steps.size(); ++k)
        {
          const Segment& sg = segs[loop.steps[k].seg];
          const int other = sg.chartA == loop.chart ? sg.chartB : sg.chartA;
          why << " " << other << "(" << labelName(cs.chartLabel[other]) << ")"
              << (perCorner[k] > 0 ? "L" : (perCorner[k] < 0 ? "R" : "-"));
        }
      }
      is.reason = why.str();
      issues.push_back(is);
    }
    for (std::size_t k = 0; k < loop.steps.size() && bad > 0; ++k)
    {
      if (!loop.singleFan[k])
      {
        continue;
      }
      // Recount this corner's turn alone.
      Loop one;
      one.chart = loop.chart;
      one.steps = { loop.steps[k], loop.steps[(k + 1) % loop.steps.size()] };
      one.singleFan = { 1, 0 };
      int b1 = 0;
      bool kn = true;
      turning(one, kn, &b1);
      if (b1 > 0)
      {
        ChartIssue is;
        is.kind = ChartIssue::Kind::Embedding;
        is.chart = loop.chart;
        is.label = l;
        is.vertex = loop.steps[k].forward ? segs[loop.steps[k].seg].to : segs[loop.steps[k].seg].from;
        std::ostringstream why;
        why << "it has a single triangle at corner vertex " << is.vertex
            << ", where its face turns through 270 degrees: that triangle must flip (give it a"
               " neighbour's label, or grow the chart there)";
        is.reason = why.str();
        issues.push_back(is);
      }
    }
  }
  return issues;
}

/// Signed area (w.r.t. the label's outward axis) of triangle t on P0.
double faceArea(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& x, std::int64_t t)
{
  const int l = labels[t], a = labelAxis(l), pu = (a + 1) % 3, pv = (a + 2) % 3;
  const double* x0 = &x[3 * mesh.tris[t][0]];
  const double* x1 = &x[3 * mesh.tris[t][1]];
  const double* x2 = &x[3 * mesh.tris[t][2]];
  return 0.5 * labelSign(l) *
    ((x1[pu] - x0[pu]) * (x2[pv] - x0[pv]) - (x1[pv] - x0[pv]) * (x2[pu] - x0[pu]));
}

/// Moves vertex v to the centre of its kernel: the points of its plane (interior vertex: 2D)
/// or of its polycube edge (boundary vertex: 1D) from which every triangle around it has
/// positive area (at least `margin` times its opposite edge squared). Corners do not move.
/// Returns false when the kernel is empty (v stays).
bool moveIntoKernel(const PolycubeMesh& mesh, const ChartStructure& cs, const std::vector<int>& labels,
  std::vector<double>& x, std::int64_t v, double margin)
{
  const auto& cv = cs.chartsOfVertex[v];
  const auto& fan = mesh.fans[v];
  if (cv.size() == 1)
  {
    const int l = cs.chartLabel[cv[0]], a = labelAxis(l), pu = (a + 1) % 3, pv = (a + 2) % 3;
    const double s = labelSign(l);
    // Half-planes g . p >= h, then Sutherland-Hodgman clipping of a box around the ring.
    double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
    std::vector<std::array<double, 3>> hp;
    for (std::int64_t f : fan)
    {
      int k = 0;
      while (mesh.tris[f][k] != v)
      {
        ++k;
      }
      const double* b = &x[3 * mesh.tris[f][(k + 1) % 3]];
      const double* c = &x[3 * mesh.tris[f][(k + 2) % 3]];
      const double bu = b[pu], bv = b[pv], cu = c[pu], cvv = c[pv];
      const double len2 = (bu - cu) * (bu - cu) + (bv - cvv) * (bv - cvv);
      hp.push_back({ s * (bv - cvv), s * (cu - bu), margin * len2 - s * (bu * cvv - bv * cu) });
      lo[0] = std::min({ lo[0], bu, cu });
      lo[1] = std::min({ lo[1], bv, cvv });
      hi[0] = std::max({ hi[0], bu, cu });
      hi[1] = std::max({ hi[1], bv, cvv });
    }
    std::vector<std::array<double, 2>> poly = { { lo[0], lo[1] }, { hi[0], lo[1] },
      { hi[0], hi[1] }, { lo[0], hi[1] } };
    std::vector<std::array<double, 2>> out;
    for (const auto& h : hp)
    {
      out.clear();
      const std::size_t n = poly.size();
      for (std::size_t i = 0; i < n; ++i)
      {
        const auto& P = poly[i];
        const auto& Q = poly[(i + 1) % n];
        const double dp = h[0] * P[0] + h[1] * P[1] - h[2];
        const double dq = h[0] * Q[0] + h[1] * Q[1] - h[2];
        if (dp >= 0)
        {
          out.push_back(P);
        }
        if ((dp >= 0) != (dq >= 0))
        {
          const double r = dp / (dp - dq);
          out.push_back({ P[0] + r * (Q[0] - P[0]), P[1] + r * (Q[1] - P[1]) });
        }
      }
      poly.swap(out);
      if (poly.size() < 3)
      {
        return false;
      }
    }
    // Area centroid of the kernel.
    double A = 0, cx = 0, cy = 0;
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const auto& P = poly[i];
      const auto& Q = poly[(i + 1) % n];
      const double cr = P[0] * Q[1] - Q[0] * P[1];
      A += cr;
      cx += (P[0] + Q[0]) * cr;
      cy += (P[1] + Q[1]) * cr;
    }
    if (std::abs(A) < 1e-300)
    {
      return false;
    }
    x[3 * v + pu] = cx / (3 * A);
    x[3 * v + pv] = cy / (3 * A);
    return true;
  }
  if (cv.size() == 2)
  {
    const int a0 = labelAxis(cs.chartLabel[cv[0]]), a1 = labelAxis(cs.chartLabel[cv[1]]);
    if (a0 == a1)
    {
      return false;
    }
    const int t = 3 - a0 - a1;
    double lo = -1e300, hi = 1e300;
    for (std::int64_t f : fan)
    {
      const int l = labels[f], a = labelAxis(l), pu = (a + 1) % 3, pv = (a + 2) % 3;
      const double s = labelSign(l);
      int k = 0;
      while (mesh.tris[f][k] != v)
      {
        ++k;
      }
      const double* b = &x[3 * mesh.tris[f][(k + 1) % 3]];
      const double* c = &x[3 * mesh.tris[f][(k + 2) % 3]];
      const double bu = b[pu], bv = b[pv], cu = c[pu], cvv = c[pv];
      const double len2 = (bu - cu) * (bu - cu) + (bv - cvv) * (bv - cvv);
      double coef, cst;
      if (t == pu)
      {
        coef = s * (bv - cvv);
        cst = s * ((bu * cvv - bv * cu) + x[3 * v + pv] * (cu - bu));
      }
      else
      {
        coef = s * (cu - bu);
        cst = s * ((bu * cvv - bv * cu) + x[3 * v + pu] * (bv - cvv));
      }
      const double need = margin * len2 - cst;
      if (std::abs(coef) < 1e-300)
      {
        if (need > 0)
        {
          return false;
        }
        continue;
      }
      if (coef > 0)
      {
        lo = std::max(lo, need / coef);
      }
      else
      {
        hi = std::min(hi, need / coef);
      }
    }
    if (!(lo < hi) || lo < -1e299 || hi > 1e299)
    {
      return false;
    }
    x[3 * v + t] = 0.5 * (lo + hi);
    return true;
  }
  return false;
}

/// Local untangling: vertices of flipped triangles (and, when that stalls, a widening ring
/// around them) move into their kernels, Gauss-Seidel, until no triangle is flipped. A move
/// never flips a triangle, so the count of flipped triangles never rises.
void untangle(const PolycubeMesh& mesh, const ChartStructure& cs, const std::vector<int>& labels,
  std::vector<double>& x, int rounds)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  const std::int64_t nv = mesh.numberOfPoints;
  std::int64_t best = -1;
  int ring = 0, stall = 0;
  std::vector<int> mark(nv, -1);
  for (int r = 0; r < rounds; ++r)
  {
    std::vector<std::int64_t> active;
    std::int64_t flipped = 0;
    for (std::int64_t t = 0; t < nt; ++t)
    {
      if (faceArea(mesh, labels, x, t) <= 0)
      {
        ++flipped;
        for (int k = 0; k < 3; ++k)
        {
          const std::int64_t v = mesh.tris[t][k];
          if (mark[v] != r)
          {
            mark[v] = r;
            active.push_back(v);
          }
        }
      }
    }
    if (flipped == 0)
    {
      return;
    }
    if (best < 0 || flipped < best)
    {
      best = flipped;
      stall = 0;
    }
    else if (++stall >= 3)
    {
      ++ring;
      stall = 0;
      if (ring > 12)
      {
        return;
      }
    }
    for (int g = 0; g < ring; ++g)
    {
      const std::size_t n = active.size();
      for (std::size_t i = 0; i < n; ++i)
      {
        for (std::int64_t f : mesh.fans[active[i]])
        {
          for (int k = 0; k < 3; ++k)
          {
            const std::int64_t w = mesh.tris[f][k];
            if (mark[w] != r)
            {
              mark[w] = r;
              active.push_back(w);
            }
          }
        }
      }
    }
    for (std::int64_t v : active)
    {
      // A move is kept only if every triangle around v ends positive (a kernel that is
      // nearly a segment gives an unreliable centre), so the flipped count never rises.
      const double old[3] = { x[3 * v], x[3 * v + 1], x[3 * v + 2] };
      bool ok = false;
      for (double margin : { 1e-3, 1e-6 })
      {
        if (!moveIntoKernel(mesh, cs, labels, x, v, margin))
        {
          continue;
        }
        ok = true;
        for (std::int64_t f : mesh.fans[v])
        {
          ok &= faceArea(mesh, labels, x, f) > 0;
        }
        if (ok)
        {
          break;
        }
      }
      if (!ok)
      {
        x[3 * v] = old[0];
        x[3 * v + 1] = old[1];
        x[3 * v + 2] = old[2];
      }
    }
  }
}

/// Convexity of a polycube edge in geometry x: the sum over its chain's edges (a, b), chart A
/// on the left, of (n_A x n_B) . (b - a) with the unit normals of the two triangles at the
/// edge; > 0 convex, < 0 concave (about the length times the sine of the dihedral's turn).
double segmentConvexity(const PolycubeMesh& mesh, const std::vector<double>& x, const Segment& s)
{
  auto normal = [&](std::int64_t t, double n[3]) { triangleNormal(x, mesh.tris[t], n); };
  double sum = 0;
  for (std::size_t k = 0; k + 1 < s.chain.size(); ++k)
  {
    const std::int64_t a = s.chain[k], b = s.chain[k + 1];
    for (std::int64_t t : mesh.fans[a])
    {
      int i = 0;
      while (i < 3 && !(mesh.tris[t][i] == a && mesh.tris[t][(i + 1) % 3] == b))
      {
        ++i;
      }
      if (i == 3)
      {
        continue;
      }
      double nA[3], nB[3];
      normal(t, nA);
      normal(mesh.adjacent[t][i], nB);
      const double c[3] = { nA[1] * nB[2] - nA[2] * nB[1], nA[2] * nB[0] - nA[0] * nB[2],
        nA[0] * nB[1] - nA[1] * nB[0] };
      sum += c[0] * (x[3 * b] - x[3 * a]) + c[1] * (x[3 * b + 1] - x[3 * a + 1]) +
        c[2] * (x[3 * b + 2] - x[3 * a + 2]);
      break;
    }
  }
  return sum;
}

/// The plane relations of a labeling with their votes (the convexity of `target` along each
/// polycube edge, as in computeEmbedding's phase 4b), each oriented as its vote says (where the
/// vote is zero, as the target's coordinates along the edges say).
std::vector<PlaneRelation> votedRelations(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<double>& target, const std::vector<Segment>& segs,
  std::vector<int>& segRelation, std::vector<int>& segSense)
{
  const int nc = cs.numberOfCharts();
  auto groupAt = [&](std::int64_t v, int d) {
    for (int c : cs.chartsOfVertex[v])
    {
      if (labelAxis(cs.chartLabel[c]) == d)
      {
        return cs.planeGroup[c];
      }
    }
    return -1;
  };
  std::vector<PlaneRelation> relations;
  std::map<long long, int> relationOf;
  segRelation.assign(segs.size(), -1);
  segSense.assign(segs.size(), 0);
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    const Segment& s = segs[k];
    const int la = cs.chartLabel[s.chartA], lb = cs.chartLabel[s.chartB];
    const int a = labelAxis(la), b = labelAxis(lb);
    if (a == b)
    {
      continue;
    }
    const int t = 3 - a - b;
    const int g0 = groupAt(s.from, t), g1 = groupAt(s.to, t);
    if (g0 < 0 || g1 < 0 || g0 == g1)
    {
      continue;
    }
    const double dt = target[3 * s.to + t] - target[3 * s.from + t];
    const double cv = segmentConvexity(mesh, target, s);
    const double cross = labelSign(la) * labelSign(lb) * (((a + 1) % 3 == b) ? 1.0 : -1.0);
    const bool up = cv != 0 ? (cross * cv > 0) : dt > 0;
    const int lo = std::min(g0, g1), hi = std::max(g0, g1);
    const int r = relationIndex(relations, relationOf, t, lo, hi, nc);
    const int sense = g0 == lo ? 1 : -1;
    const double strength = std::abs(cv) > 0 ? std::abs(cv) : 1e-6 * std::abs(dt);
    relations[r].vote += strength * (up ? sense : -sense);
    relations[r].continuousVote += dt > 0 ? sense : -sense;
    segRelation[k] = r;
    segSense[k] = sense;
  }
  for (PlaneRelation& r : relations)
  {
    r.orientation = r.vote > 0 ? 1 : (r.vote < 0 ? -1 : (r.continuousVote >= 0 ? 1 : -1));
  }
  return relations;
}

/// Triangles of one chart as a patch for untangleChart (ChartUntangle.h): the patch's
/// vertices (mesh ids), its triangles in patch ids, each triangle's reference shape (its M0
/// triangle laid flat) and the vertices' positions in the chart's plane (u along axis + 1,
/// v along axis + 2 times the label's sign, so that positive area is counter-clockwise).
struct ChartPatch
{
  int pu = 0, pv = 0;
  double sign = 1.0;
  std::vector<std::int64_t> verts;
  std::vector<std::array<std::int64_t, 3>> tris;
  std::vector<std::array<double, 6>> ref;
  std::vector<double> uv;
};

/// `local` (mesh point -> patch id) must be all -1; it holds the patch ids until storePatch.
ChartPatch makeChartPatch(const PolycubeMesh& mesh, int label,
  const std::vector<std::int64_t>& triangles, const std::vector<double>& x,
  std::vector<std::int64_t>& local)
{
  ChartPatch p;
  const int ax = labelAxis(label);
  p.pu = (ax + 1) % 3;
  p.pv = (ax + 2) % 3;
  p.sign = labelSign(label);
  for (std::int64_t t : triangles)
  {
    std::array<std::int64_t, 3> lt;
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t v = mesh.tris[t][k];
      if (local[v] < 0)
      {
        local[v] = static_cast<std::int64_t>(p.verts.size());
        p.verts.push_back(v);
      }
      lt[k] = local[v];
    }
    p.tris.push_back(lt);
    const double* p0 = &mesh.xyz[3 * mesh.tris[t][0]];
    const double* p1 = &mesh.xyz[3 * mesh.tris[t][1]];
    const double* p2 = &mesh.xyz[3 * mesh.tris[t][2]];
    const double l1 = dist3(p0, p1), l2 = dist3(p0, p2);
    const double dp = (p1[0] - p0[0]) * (p2[0] - p0[0]) + (p1[1] - p0[1]) * (p2[1] - p0[1]) +
      (p1[2] - p0[2]) * (p2[2] - p0[2]);
    const double x2 = l1 > 0 ? dp / l1 : 0.0;
    p.ref.push_back({ 0.0, 0.0, l1, 0.0, x2, std::sqrt(std::max(0.0, l2 * l2 - x2 * x2)) });
  }
  p.uv.resize(2 * p.verts.size());
  for (std::size_t i = 0; i < p.verts.size(); ++i)
  {
    p.uv[2 * i] = x[3 * p.verts[i] + p.pu];
    p.uv[2 * i + 1] = p.sign * x[3 * p.verts[i] + p.pv];
  }
  return p;
}

/// Write the patch's positions back into `x` (unless `keep` is false) and reset `local`.
void storePatch(const ChartPatch& p, std::vector<double>& x, std::vector<std::int64_t>& local,
  bool keep = true)
{
  for (std::size_t i = 0; i < p.verts.size(); ++i)
  {
    if (keep)
    {
      x[3 * p.verts[i] + p.pu] = p.uv[2 * i];
      x[3 * p.verts[i] + p.pv] = p.sign * p.uv[2 * i + 1];
    }
    local[p.verts[i]] = -1;
  }
}

/// Conformal distortion (s1/s2 + s2/s1)/2 of triangle t from M0 to x (1e300 if degenerate).
double conformalDistortion(const PolycubeMesh& mesh, const std::vector<double>& x, std::int64_t t)
{
  auto frame = [&](const std::vector<double>& p, double q[4]) {
    const double* p0 = &p[3 * mesh.tris[t][0]];
    const double* p1 = &p[3 * mesh.tris[t][1]];
    const double* p2 = &p[3 * mesh.tris[t][2]];
    const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
    const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
    const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    const double x2 = l1 > 0 ? (e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]) / l1 : 0;
    const double e2n2 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
    q[0] = l1;
    q[1] = 0;
    q[2] = x2;
    q[3] = std::sqrt(std::max(0.0, e2n2 - x2 * x2));
  };
  double a[4], b[4];
  frame(mesh.xyz, a);
  frame(x, b);
  const double detA = a[0] * a[3] - a[2] * a[1];
  if (std::abs(detA) < 1e-300)
  {
    return 1.0;
  }
  const double Ai[2][2] = { { a[3] / detA, -a[2] / detA }, { -a[1] / detA, a[0] / detA } };
  double J[2][2];
  for (int r = 0; r < 2; ++r)
  {
    for (int c = 0; c < 2; ++c)
    {
      J[r][c] = b[r] * Ai[0][c] + b[2 + r] * Ai[1][c];
    }
  }
  const double fro = J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[1][0] * J[1][0] + J[1][1] * J[1][1];
  const double det = std::abs(J[0][0] * J[1][1] - J[0][1] * J[1][0]);
  return det > 1e-300 * fro ? fro / (2 * det) : 1e300;
}

/// On a valid P0, the vertices of the most squeezed triangles (area ratio to M0's beyond 20
/// either way, relative to the totals) move to the centre of their kernel where that lowers
/// the worst ratio of their fan; every move keeps each triangle of the fan positive.
void relieveSqueezed(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<int>& labels, std::vector<double>& x, int rounds, bool withAngles = false)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  double totalP = 0;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    totalP += std::abs(faceArea(mesh, labels, x, t));
  }
  if (!(totalP > 0))
  {
    return;
  }
  auto badness = [&](std::int64_t t) {
    const double a = faceArea(mesh, labels, x, t);
    if (a <= 0)
    {
      return 1e300;
    }
    const double r = (a / totalP) / (mesh.area[t] / mesh.totalArea);
    const double ar = 0.5 * (r + 1 / r);
    // With angles: a conformal distortion of c counts as an area distortion of 2c (so the
    // trigger at 20 means c = 10).
    return withAngles ? std::max(ar, 2.0 * conformalDistortion(mesh, x, t)) : ar;
  };
  auto fanWorst = [&](std::int64_t v) {
    double w = 0;
    for (std::int64_t f : mesh.fans[v])
    {
      w = std::max(w, badness(f));
    }
    return w;
  };
  for (int r = 0; r < rounds; ++r)
  {
    std::vector<std::int64_t> verts;
    for (std::int64_t t = 0; t < nt; ++t)
    {
      if (badness(t) > 20)
      {
        for (int k = 0; k < 3; ++k)
        {
          if (cs.chartsOfVertex[mesh.tris[t][k]].size() <= 2)
          {
            verts.push_back(mesh.tris[t][k]);
          }
        }
      }
    }
    if (verts.empty())
    {
      return;
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    bool moved = false;
    for (std::int64_t v : verts)
    {
      const double old[3] = { x[3 * v], x[3 * v + 1], x[3 * v + 2] };
      const double before = fanWorst(v);
      bool keep = moveIntoKernel(mesh, cs, labels, x, v, 1e-3);
      if (keep)
      {
        for (std::int64_t f : mesh.fans[v])
        {
          keep &= faceArea(mesh, labels, x, f) > 0;
        }
        keep = keep && fanWorst(v) < before;
      }
      if (!keep)
      {
        x[3 * v] = old[0];
        x[3 * v + 1] = old[1];
        x[3 * v + 2] = old[2];
      }
      moved |= keep;
    }
    if (!moved)
    {
      return;
    }
  }
}

void distortion(const PolycubeMesh& mesh, const std::vector<double>& coords, double& angleMean,
  double& angleMax, double& areaMean, double& areaMax)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  double totalP = 0;
  std::vector<double> areaP(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    const double* p0 = &coords[3 * mesh.tris[t][0]];
    const double* p1 = &coords[3 * mesh.tris[t][1]];
    const double* p2 = &coords[3 * mesh.tris[t][2]];
    const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
    const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
    const double c[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    areaP[t] = 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    totalP += areaP[t];
  }
  const double scale = totalP > 0 ? mesh.totalArea / totalP : 1.0;
  angleMean = areaMean = 0;
  angleMax = areaMax = 0;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    // Local 2D frames of the triangle on M0 and on P0; J maps the first to the second.
    auto frame = [&](const std::vector<double>& x, double q[3][2]) {
      const double* p0 = &x[3 * mesh.tris[t][0]];
      const double* p1 = &x[3 * mesh.tris[t][1]];
      const double* p2 = &x[3 * mesh.tris[t][2]];
      double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
      const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
      const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
      const double x2 = l1 > 0 ? (e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]) / l1 : 0;
      const double e2n = std::sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
      const double y2 = std::sqrt(std::max(0.0, e2n * e2n - x2 * x2));
      q[0][0] = 0;
      q[0][1] = 0;
      q[1][0] = l1;
      q[1][1] = 0;
      q[2][0] = x2;
      q[2][1] = y2;
    };
    double a[3][2], b[3][2];
    frame(mesh.xyz, a);
    frame(coords, b);
    const double s = std::sqrt(scale);
    // J = B A^-1 with A = [a1 a2], B = [b1 b2] (columns).
    const double detA = a[1][0] * a[2][1] - a[2][0] * a[1][1];
    if (std::abs(detA) < 1e-300)
    {
      continue;
    }
    const double Ai[2][2] = { { a[2][1] / detA, -a[2][0] / detA }, { -a[1][1] / detA, a[1][0] / detA } };
    double J[2][2];
    for (int r = 0; r < 2; ++r)
    {
      for (int c = 0; c < 2; ++c)
      {
        J[r][c] = s * (b[1][r] * Ai[0][c] + b[2][r] * Ai[1][c]);
      }
    }
    const double fro = J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[1][0] * J[1][0] + J[1][1] * J[1][1];
    const double det = std::abs(J[0][0] * J[1][1] - J[0][1] * J[1][0]);
    // Conformal distortion (s1/s2 + s2/s1)/2 = |J|_F^2 / (2 det); area (det + 1/det)/2.
    const double ang = det > 1e-300 ? fro / (2 * det) : 1e300;
    const double ar = det > 1e-300 ? 0.5 * (det + 1.0 / det) : 1e300;
    const double wgt = mesh.area[t] / mesh.totalArea;
    angleMean += wgt * std::min(ang, 1e6);
    areaMean += wgt * std::min(ar, 1e6);
    angleMax = std::max(angleMax, ang);
    areaMax = std::max(areaMax, ar);
  }
}
}

void checkPolycube(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& coords, std::int64_t& offPlane, std::int64_t& flipped,
  std::vector<std::int64_t>* flippedList)
{
  offPlane = flipped = 0;
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = std::min(lo[c], coords[3 * v + c]);
      hi[c] = std::max(hi[c], coords[3 * v + c]);
    }
  }
  const double size = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300 });
  // Degenerate: the area seen along the axis must exceed a tiny fraction of size^2.
  const double minArea = 1e-14 * size * size;
  for (std::size_t t = 0; t < mesh.tris.size(); ++t)
  {
    const int l = labels[t];
    const int a = labelAxis(l), u = (a + 1) % 3, w = (a + 2) % 3;
    const double* p0 = &coords[3 * mesh.tris[t][0]];
    const double* p1 = &coords[3 * mesh.tris[t][1]];
    const double* p2 = &coords[3 * mesh.tris[t][2]];
    if (std::abs(p1[a] - p0[a]) > 1e-9 * size || std::abs(p2[a] - p0[a]) > 1e-9 * size)
    {
      ++offPlane;
    }
    const double cr = (p1[u] - p0[u]) * (p2[w] - p0[w]) - (p1[w] - p0[w]) * (p2[u] - p0[u]);
    if (labelSign(l) * cr * 0.5 <= minArea)
    {
      ++flipped;
      if (flippedList)
      {
        flippedList->push_back(static_cast<std::int64_t>(t));
      }
    }
  }
}

PolycubeResult computeEmbedding(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& target, const PolycubeParams& params, const ProgressFunction& progress)
{
  PolycubeResult res;
  res.labels = labels;
  const std::int64_t nv = mesh.numberOfPoints;
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  if (progress)
  {
    progress(0.6, "charts and corners");
  }
  res.charts = analyzeCharts(mesh, labels);
  const ChartStructure& cs = res.charts;
  res.issues = cs.issues;
  const int nc = cs.numberOfCharts();

  // Plane groups (charts of one axis that share a vertex share a plane): cs.planeGroup.
  // Per axis: plane unknowns [0, G_d), then one unknown per free vertex coordinate.
  std::vector<int> groupIndex(nc, -1);
  std::array<int, 3> nGroups = { 0, 0, 0 };
  std::vector<int> groupOfIndex[3];
  for (int c = 0; c < nc; ++c)
  {
    const int r = cs.planeGroup[c];
    if (groupIndex[r] < 0)
    {
      const int d = labelAxis(cs.chartLabel[r]);
      groupIndex[r] = nGroups[d]++;
      groupOfIndex[d].push_back(r);
    }
  }
  std::array<std::vector<int>, 3> vertexGroup; // per axis: plane index of the vertex or -1
  for (int d = 0; d < 3; ++d)
  {
    vertexGroup[d].assign(nv, -1);
  }
  for (std::int64_t v = 0; v < nv; ++v)
  {
    for (int c : cs.chartsOfVertex[v])
    {
      const int d = labelAxis(cs.chartLabel[c]);
      vertexGroup[d][v] = groupIndex[cs.planeGroup[c]];
    }
  }
  std::vector<std::array<double, 3>> w(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      w[t][i] = polycubeEdgeWeight(target, mesh.tris[t], i);
    }
  }

  // Phase 4a: continuous solve, planes free.
  if (progress)
  {
    progress(0.65, "positions");
  }
  res.coordinates = target;
  std::array<std::vector<double>, 3> plane;
  for (int d = 0; d < 3; ++d)
  {
    std::vector<int> unknownOf(nv, -1);
    int n = nGroups[d];
    for (std::int64_t v = 0; v < nv; ++v)
    {
      unknownOf[v] = vertexGroup[d][v] >= 0 ? vertexGroup[d][v] : n++;
    }
    std::vector<double> values;
    if (!solveAxis(mesh, target, w, d, unknownOf, n, 1.0, res.coordinates, &values))
    {
      res.fail(Status::Failed, "the position solve failed (singular system)");
      return res;
    }
    plane[d].assign(values.begin(), values.begin() + nGroups[d]);
  }

  // Phase 4b: quantize the planes. Each polycube edge (segment) along axis t runs between the
  // planes of its two end corners in axis t: their order is kept and they stay >= u apart.
  res.latticeSpacing = params.latticeSpacing > 0 ? params.latticeSpacing : mesh.diagonal / 40.0;
  const double u = res.latticeSpacing;
  const std::vector<Segment> segs = extractSegments(mesh, cs);
  // Each segment's direction along its axis t (which end corner's t-plane is the lower) is
  // taken from the geometry the positions follow: the sign of target[to] - target[from] along
  // t, which is the sum of the chain's edge vectors, so it follows the convexity of the whole
  // polycube edge rather than the continuous planes (a least-squares solve can swap two
  // nearby parallel planes, which mirrors the chart polygons between them). Where those
  // directions contradict each other (a cycle), the continuous order is used instead.
  struct Order
  {
    int lo, hi;
  };
  std::array<std::vector<Order>, 3> geometric, continuous;
  using Relation = PlaneRelation;
  std::vector<Relation> relations;
  std::map<long long, int> relationOf;
  std::vector<int> segRelation(segs.size(), -1), segSense(segs.size(), 0);
  struct Side
  {
    int axis, group;
    double lo, hi, pos; ///< extent along the edge, mean position across it (target)
  };
  std::vector<std::vector<Side>> sides(nc);
  for (const Segment& s : segs)
  {
    const int la = cs.chartLabel[s.chartA], lb = cs.chartLabel[s.chartB];
    const int a = labelAxis(la), b = labelAxis(lb);
    if (a == b)
    {
      continue; // opposite labels: reported by the labeling check
    }
    const int t = 3 - a - b;
    const int g0 = vertexGroup[t][s.from], g1 = vertexGroup[t][s.to];
    if (g0 < 0 || g1 < 0)
    {
      continue;
    }
    if (g0 == g1)
    {
      ChartIssue is;
      is.kind = ChartIssue::Kind::Embedding;
      is.chart = s.chartA;
      is.label = la;
      is.vertex = s.from;
      std::ostringstream why;
      why << "its edge with chart " << s.chartB << " (" << labelName(lb)
          << ") has both ends on one plane (the edge would have zero length)";
      is.reason = why.str();
      res.issues.push_back(is);
      continue;
    }
    const double c0 = plane[t][g0], c1 = plane[t][g1];
    const double dt = target[3 * s.to + t] - target[3 * s.from + t];
    const double cv = segmentConvexity(mesh, target, s);
    // Walking from -> to with chart A on the left runs along +-(n_A x n_B) on a convex edge
    // and the other way on a concave one.
    const double cross = labelSign(la) * labelSign(lb) * (((a + 1) % 3 == b) ? 1.0 : -1.0);
    const bool upC = c0 < c1 || (c0 == c1 && dt > 0);
    const bool upG = cv != 0 ? (cross * cv > 0) : (dt > 0 || (dt == 0 && c0 < c1));
    continuous[t].push_back(upC ? Order{ g0, g1 } : Order{ g1, g0 });
    // The relation between the planes g0 and g1 of axis t (one per pair of planes: every
    // segment between them must run the same way) gets this segment's vote, weighted by how
    // clearly the target turns at it.
    {
      const int lo = std::min(g0, g1), hi = std::max(g0, g1);
      const int r = relationIndex(relations, relationOf, t, lo, hi, nc);
      const int sense = g0 == lo ? 1 : -1; // sigma = sense * orientation of r
      const double strength = std::abs(cv) > 0 ? std::abs(cv) : 1e-6 * std::abs(dt);
      relations[r].vote += strength * (upG ? sense : -sense);
      relations[r].continuousVote += (upC ? sense : -sense);
      segRelation[&s - segs.data()] = r;
      segSense[&s - segs.data()] = sense;
    }
    double lo = 1e300, hi = -1e300, posA = 0, posB = 0;
    for (std::int64_t v : s.chain)
    {
      lo = std::min(lo, target[3 * v + t]);
      hi = std::max(hi, target[3 * v + t]);
      posA += target[3 * v + b] / static_cast<double>(s.chain.size());
      posB += target[3 * v + a] / static_cast<double>(s.chain.size());
    }
    const int gb = vertexGroup[b][s.from], ga = vertexGroup[a][s.from];
    if (gb >= 0)
    {
      sides[s.chartA].push_back({ b, gb, lo, hi, posA });
    }
    if (ga >= 0)
    {
      sides[s.chartB].push_back({ a, ga, lo, hi, posB });
    }
  }
  chooseEdgeDirections(mesh, cs, target, segs, segRelation, segSense, relations, true);
  for (const Relation& r : relations)
  {
    geometric[r.axis].push_back(r.orientation > 0 ? Order{ r.lo, r.hi } : Order{ r.hi, r.lo });
  }
  // Inside one chart, two parallel polygon edges on different planes whose extents overlap
  // face each other (or nest, a hole inside the outer loop): the polygon stays simple only if
  // their order is kept and they stay apart, so their planes are ordered as in the target.
  std::array<std::vector<Order>, 3> withSides = geometric;
  struct SideOrder
  {
    int axis;
    double separation;
    Order order;
  };
  std::vector<SideOrder> sideOrders;
  for (int c = 0; c < nc; ++c)
  {
    const auto& sc = sides[c];
    for (std::size_t i = 0; i < sc.size(); ++i)
    {
      for (std::size_t j = i + 1; j < sc.size(); ++j)
      {
        if (sc[i].axis != sc[j].axis || sc[i].group == sc[j].group ||
          std::min(sc[i].hi, sc[j].hi) <= std::max(sc[i].lo, sc[j].lo))
        {
          continue;
        }
        sideOrders.push_back({ sc[i].axis, std::abs(sc[i].pos - sc[j].pos),
          sc[i].pos < sc[j].pos ? Order{ sc[i].group, sc[j].group } : Order{ sc[j].group, sc[i].group } });
      }
    }
  }
  // The facing orders join the edge orders most clearly separated first; one that would close
  // a cycle (contradicting the edge directions or the facing orders before it) is left out.
  std::sort(sideOrders.begin(), sideOrders.end(),
    [](const SideOrder& x, const SideOrder& y) { return x.separation > y.separation; });
  for (const SideOrder& so : sideOrders)
  {
    const int d = so.axis;
    std::vector<std::vector<int>> succ(nGroups[d]);
    for (const Order& o : withSides[d])
    {
      succ[o.lo].push_back(o.hi);
    }
    // Does o.hi reach o.lo already?
    std::vector<char> seen(nGroups[d], 0);
    std::vector<int> stack(1, so.order.hi);
    seen[so.order.hi] = 1;
    bool cycle = false;
    while (!stack.empty() && !cycle)
    {
      const int g = stack.back();
      stack.pop_back();
      for (int h : succ[g])
      {
        if (h == so.order.lo)
        {
          cycle = true;
          break;
        }
        if (!seen[h])
        {
          seen[h] = 1;
          stack.push_back(h);
        }
      }
    }
    if (!cycle)
    {
      withSides[d].push_back(so.order);
    }
  }
  // Longest path over the DAG of plane orders, from the rounded continuous planes: every
  // edge gets a length >= u. Returns false on a cycle.
  auto quantize = [&](int d, const std::vector<Order>& orders, std::vector<long long>& qd) {
    const int G = nGroups[d];
    std::vector<std::vector<int>> succ(G);
    std::vector<int> indeg(G, 0);
    for (const Order& o : orders)
    {
      succ[o.lo].push_back(o.hi);
      ++indeg[o.hi];
    }
    qd.resize(G);
    for (int g = 0; g < G; ++g)
    {
      qd[g] = std::llround(plane[d][g] / u);
    }
    std::vector<int> ready;
    for (int g = 0; g < G; ++g)
    {
      if (indeg[g] == 0)
      {
        ready.push_back(g);
      }
    }
    int done = 0;
    while (!ready.empty())
    {
      const int g = ready.back();
      ready.pop_back();
      ++done;
      for (int h : succ[g])
      {
        qd[h] = std::max(qd[h], qd[g] + 1);
        if (--indeg[h] == 0)
        {
          ready.push_back(h);
        }
      }
    }
    return done == G;
  };
  std::array<std::vector<long long>, 3> q;
  for (int d = 0; d < 3; ++d)
  {
    const bool qs = quantize(d, withSides[d], q[d]);
    const bool qg = !qs && quantize(d, geometric[d], q[d]);
    if (!qs && !qg && !quantize(d, continuous[d], q[d]))
    {
      ChartIssue is;
      is.kind = ChartIssue::Kind::Embedding;
      std::ostringstream why;
      why << "the order of the " << "XYZ"[d]
          << " planes has a cycle (polycube edges that must run both ways)";
      is.reason = why.str();
      res.issues.push_back(is);
    }
  }

  // The turning of every chart polygon with the planes as quantized (the fallbacks above can
  // change the directions): a polygon that does not turn once around cannot be simple.
  for (Relation& r : relations)
  {
    const long long dq = q[r.axis][r.hi] - q[r.axis][r.lo];
    r.orientation = dq > 0 ? 1 : (dq < 0 ? -1 : 0);
  }
  {
    const std::vector<ChartIssue> turns =
      chooseEdgeDirections(mesh, cs, target, segs, segRelation, segSense, relations, false);
    res.issues.insert(res.issues.end(), turns.begin(), turns.end());
  }

  // Phase 4c: planes fixed at the lattice, free coordinates solved again.
  if (progress)
  {
    progress(0.75, "positions on the lattice");
  }
  for (std::int64_t v = 0; v < nv; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      if (vertexGroup[d][v] >= 0)
      {
        res.coordinates[3 * v + d] = static_cast<double>(q[d][vertexGroup[d][v]]) * u;
      }
    }
  }
  auto solveFree = [&](std::vector<double>& coords, const std::vector<char>* held, double tw) {
    for (int d = 0; d < 3; ++d)
    {
      std::vector<int> unknownOf(nv, -1);
      int n = 0;
      for (std::int64_t v = 0; v < nv; ++v)
      {
        if (vertexGroup[d][v] < 0 && !(held && (*held)[v]))
        {
          unknownOf[v] = n++;
        }
      }
      if (!solveAxis(mesh, target, w, d, unknownOf, n, tw, coords, nullptr))
      {
        return false;
      }
    }
    return true;
  };
  if (!solveFree(res.coordinates, nullptr, 1.0))
  {
    res.fail(Status::Failed, "the position solve on the lattice failed (singular system)");
    return res;
  }
  std::vector<std::int64_t> flippedList;
  checkPolycube(mesh, labels, res.coordinates, res.offPlaneTriangles, res.flippedTriangles, &flippedList);

  // Phase 4d: where triangles flipped, the boundaries are placed again: each segment keeps its
  // least-squares positions where they run monotonically between its corners, and is placed
  // by arc length otherwise (or everywhere, the second variant). Each chart's interior is then
  // solved by least squares toward the target and by a Tutte embedding (positive weights: no
  // fold in a convex face), and the one with fewer flips is kept per chart (both share the
  // boundary, so the charts combine freely); charts that still fold (non-convex faces) are
  // untangled by the barrier of ChartUntangle.h with their boundary fixed.
  if (res.flippedTriangles > 0)
  {
    res.untangled = true;
    if (progress)
    {
      progress(0.85, "untangling");
    }
    std::vector<char> held(nv, 0);
    for (std::int64_t v = 0; v < nv; ++v)
    {
      held[v] = cs.chartsOfVertex[v].size() >= 2;
    }
    std::vector<std::vector<std::int64_t>> trisOfChart(nc);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      trisOfChart[cs.chartOfTriangle[t]].push_back(t);
    }
    const double arcW = 0.5; // bunny/bob: 0.1 squeezes pooled runs (area max 7e3), 0.9 loses the fit
    auto placeBoundary = [&](std::vector<double>& x, bool keepMonotone) {
      for (const Segment& s : segs)
      {
        const int a = labelAxis(cs.chartLabel[s.chartA]), b = labelAxis(cs.chartLabel[s.chartB]);
        if (a == b)
        {
          continue;
        }
        const int t = 3 - a - b;
        const double x0 = x[3 * s.from + t], x1 = x[3 * s.to + t];
        std::vector<double> acc(s.chain.size(), 0.0);
        for (std::size_t k = 1; k < s.chain.size(); ++k)
        {
          acc[k] = acc[k - 1] + dist3(&target[3 * s.chain[k - 1]], &target[3 * s.chain[k]]);
        }
        const double L = acc.back() > 0 ? acc.back() : 1.0;
        const std::size_t n = s.chain.size();
        if (!keepMonotone || n < 3 || x1 == x0)
        {
          for (std::size_t k = 1; k + 1 < n; ++k)
          {
            x[3 * s.chain[k] + t] = x0 + (x1 - x0) * acc[k] / L;
          }
          continue;
        }
        // The least-squares positions made monotone (pool-adjacent-violators isotonic
        // regression of the fraction along the edge, clamped to [0, 1]), blended half and half
        // with the arc length so that the order is strict and pooled runs keep some spacing.
        std::vector<double> val, wgt;
        std::vector<std::size_t> len;
        for (std::size_t k = 1; k + 1 < n; ++k)
        {
          val.push_back(std::min(1.0, std::max(0.0, (x[3 * s.chain[k] + t] - x0) / (x1 - x0))));
          wgt.push_back(1.0);
          len.push_back(1);
          while (val.size() > 1 && val[val.size() - 2] > val.back())
          {
            const std::size_t m = val.size();
            val[m - 2] = (wgt[m - 2] * val[m - 2] + wgt[m - 1] * val[m - 1]) / (wgt[m - 2] + wgt[m - 1]);
            wgt[m - 2] += wgt[m - 1];
            len[m - 2] += len[m - 1];
            val.pop_back();
            wgt.pop_back();
            len.pop_back();
          }
        }
        std::size_t k = 1;
        for (std::size_t blk = 0; blk < val.size(); ++blk)
        {
          for (std::size_t i = 0; i < len[blk]; ++i, ++k)
          {
            const double f = (1 - arcW) * val[blk] + arcW * acc[k] / L;
            x[3 * s.chain[k] + t] = x0 + (x1 - x0) * f;
          }
        }
      }
    };
    auto flipsPerChart = [&](const std::vector<double>& x) {
      std::vector<std::int64_t> list, per(nc, 0);
      std::int64_t o = 0, f = 0;
      checkPolycube(mesh, labels, x, o, f, &list);
      for (std::int64_t t : list)
      {
        ++per[cs.chartOfTriangle[t]];
      }
      return per;
    };
    // The barrier untangling of one chart, in its plane's coordinates (the second one
    // mirrored for a negative label, so that positive area is counter-clockwise), reference
    // shapes from M0.
    double workLeft = 1.5e7;
    auto untangleCharts = [&](std::vector<double>& x) {
      const std::vector<std::int64_t> per = flipsPerChart(x);
      std::vector<std::int64_t> local(nv, -1);
      for (int c = 0; c < nc; ++c)
      {
        // A chart with a large share of folded triangles has a polygon that is not simple
        // (plane orders no embedding can satisfy): no untangling can help it.
        if (per[c] == 0 || 3 * per[c] > static_cast<std::int64_t>(trisOfChart[c].size()))
        {
          continue;
        }
        ChartPatch patch = makeChartPatch(mesh, cs.chartLabel[c], trisOfChart[c], x, local);
        std::vector<char> freeVertex(patch.verts.size());
        for (std::size_t i = 0; i < patch.verts.size(); ++i)
        {
          freeVertex[i] = !held[patch.verts[i]];
        }
        // Work budget per embedding: about 1.5e7 triangle evaluations over all charts (a
        // labeling that cannot be embedded must not cost minutes).
        const double perStep = 2.0 * static_cast<double>(patch.tris.size());
        const int steps = static_cast<int>(std::min(12000.0, workLeft / perStep));
        if (steps < 50)
        {
          storePatch(patch, x, local, false);
          continue;
        }
        const ChartUntangleResult ur =
          untangleChart(patch.uv, patch.tris, patch.ref, freeVertex, 30, steps);
        workLeft -= perStep * ur.innerIterations;
        storePatch(patch, x, local);
      }
    };
    std::vector<std::vector<double>> candidates;
    for (bool keepMonotone : { true, false })
    {
      std::vector<double> bnd = res.coordinates;
      placeBoundary(bnd, keepMonotone);
      std::vector<double> ls = bnd, tutte = bnd;
      if (!solveFree(ls, &held, 1.0) || !solveFree(tutte, &held, 0.0))
      {
        continue;
      }
      const std::vector<std::int64_t> c1 = flipsPerChart(ls), c2 = flipsPerChart(tutte);
      for (std::int64_t v = 0; v < nv; ++v)
      {
        if (cs.chartsOfVertex[v].size() == 1 && c2[cs.chartsOfVertex[v][0]] < c1[cs.chartsOfVertex[v][0]])
        {
          for (int d = 0; d < 3; ++d)
          {
            ls[3 * v + d] = tutte[3 * v + d];
          }
        }
      }
      if (keepMonotone)
      {
        untangleCharts(ls);
      }
      candidates.push_back(std::move(ls));
    }
    candidates.push_back(res.coordinates);
    std::int64_t bestFlips = -1;
    double bestScore = 0;
    for (std::size_t k = 0; k < candidates.size(); ++k)
    {
      std::vector<double>& x = candidates[k];
      std::int64_t off2 = 0, flip2 = 0;
      checkPolycube(mesh, labels, x, off2, flip2, nullptr);
      if (flip2 > 0)
      {
        untangle(mesh, cs, labels, x, 300);
        checkPolycube(mesh, labels, x, off2, flip2, nullptr);
      }
      if (flip2 == 0)
      {
        relieveSqueezed(mesh, cs, labels, x, 5);
        checkPolycube(mesh, labels, x, off2, flip2, nullptr);
      }
      // Fewest flips; between valid candidates, the lower mean angle + area distortion.
      double score = 0;
      if (flip2 == 0)
      {
        double am = 0, ax = 0, rm = 0, rx = 0;
        distortion(mesh, x, am, ax, rm, rx);
        score = am + rm;
      }
      if (bestFlips < 0 || flip2 < bestFlips || (flip2 == 0 && score < bestScore))
      {
        bestFlips = flip2;
        bestScore = score;
        res.coordinates = x;
      }
    }
    // The barrier on patches: the triangles of the same chart within `radius` edge rings of
    // the seed triangles. Only vertices inside the chart whose whole fan is in the patch move,
    // so no triangle outside the patch changes. With `improve`, patches without a fold are
    // optimised too (the barrier's energy: conformal plus area distortion).
    auto patchBarrier = [&](std::vector<double>& x, const std::vector<std::int64_t>& seeds,
                          int radius, bool improve) {
      std::vector<char> inPatch(nt, 0);
      std::vector<std::int64_t> frontier = seeds;
      for (std::int64_t t : seeds)
      {
        inPatch[t] = 1;
      }
      for (int r = 0; r < radius; ++r)
      {
        std::vector<std::int64_t> next;
        for (std::int64_t t : frontier)
        {
          for (int i = 0; i < 3; ++i)
          {
            const std::int64_t n = mesh.adjacent[t][i];
            if (!inPatch[n] && cs.chartOfTriangle[n] == cs.chartOfTriangle[t])
            {
              inPatch[n] = 1;
              next.push_back(n);
            }
          }
        }
        frontier.swap(next);
      }
      std::vector<std::vector<std::int64_t>> patchOfChart(nc);
      for (std::int64_t t = 0; t < nt; ++t)
      {
        if (inPatch[t])
        {
          patchOfChart[cs.chartOfTriangle[t]].push_back(t);
        }
      }
      std::vector<std::int64_t> local(nv, -1);
      for (int c = 0; c < nc; ++c)
      {
        if (patchOfChart[c].empty())
        {
          continue;
        }
        ChartPatch patch = makeChartPatch(mesh, cs.chartLabel[c], patchOfChart[c], x, local);
        std::vector<char> freeVertex(patch.verts.size(), 0);
        for (std::size_t i = 0; i < patch.verts.size(); ++i)
        {
          bool inside = !held[patch.verts[i]];
          for (std::int64_t t : mesh.fans[patch.verts[i]])
          {
            inside = inside && inPatch[t];
          }
          freeVertex[i] = inside;
        }
        const int steps = static_cast<int>(
          std::min(20000.0, 4e6 / (2.0 * static_cast<double>(patch.tris.size()))));
        untangleChart(patch.uv, patch.tris, patch.ref, freeVertex, 40, std::max(steps, 50), improve);
        storePatch(patch, x, local);
      }
    };
    // Few flips left (at most 200): patches of 2, 4, 8, 16 rings around them, with a
    // generous budget each.
    for (int radius : { 2, 4, 8, 16 })
    {
      std::vector<std::int64_t> list;
      std::int64_t o = 0, f = 0;
      checkPolycube(mesh, labels, res.coordinates, o, f, &list);
      if (f == 0 || o > 0 || f > 200)
      {
        break;
      }
      std::vector<double> x = res.coordinates;
      patchBarrier(x, list, radius, false);
      std::int64_t o2 = 0, f2 = 0;
      checkPolycube(mesh, labels, x, o2, f2, nullptr);
      if (o2 == 0 && f2 < f)
      {
        if (f2 == 0)
        {
          relieveSqueezed(mesh, cs, labels, x, 10, true);
          checkPolycube(mesh, labels, x, o2, f2, nullptr);
        }
        res.coordinates.swap(x);
      }
    }
    // On a valid P0, nearly degenerate triangles (conformal distortion above 10) are
    // optimised by the barrier on patches of 3 rings around them; kept if P0 stays valid and
    // the worst conformal distortion drops.
    {
      std::int64_t o = 0, f = 0;
      checkPolycube(mesh, labels, res.coordinates, o, f, nullptr);
      std::vector<std::int64_t> bad;
      double worst = 0;
      for (std::int64_t t = 0; t < nt && o == 0 && f == 0; ++t)
      {
        const double c = conformalDistortion(mesh, res.coordinates, t);
        worst = std::max(worst, c);
        if (c > 10)
        {
          bad.push_back(t);
        }
      }
      if (!bad.empty() && bad.size() < static_cast<std::size_t>(nt / 10))
      {
        std::vector<double> x = res.coordinates;
        patchBarrier(x, bad, 3, true);
        std::int64_t o2 = 0, f2 = 0;
        checkPolycube(mesh, labels, x, o2, f2, nullptr);
        double worst2 = 0;
        for (std::int64_t t = 0; t < nt; ++t)
        {
          worst2 = std::max(worst2, conformalDistortion(mesh, x, t));
        }
        if (o2 == 0 && f2 == 0 && worst2 < worst)
        {
          res.coordinates.swap(x);
        }
      }
    }
    flippedList.clear();
    checkPolycube(mesh, labels, res.coordinates, res.offPlaneTriangles, res.flippedTriangles, &flippedList);
  }
  else if (res.offPlaneTriangles == 0)
  {
    // A first solve without flips can still squeeze triangles (the cube maps' limbs); the
    // relief is kept only if it lowers the mean area distortion without raising the angles'.
    std::vector<double> relieved = res.coordinates;
    relieveSqueezed(mesh, cs, labels, relieved, 5);
    std::int64_t o = 0, f = 0;
    checkPolycube(mesh, labels, relieved, o, f, nullptr);
    double a0 = 0, a0x = 0, r0 = 0, r0x = 0, a1 = 0, a1x = 0, r1 = 0, r1x = 0;
    distortion(mesh, res.coordinates, a0, a0x, r0, r0x);
    distortion(mesh, relieved, a1, a1x, r1, r1x);
    if (o == 0 && f == 0 && a1 <= a0 && r1 < r0)
    {
      res.coordinates.swap(relieved);
    }
  }
  if (res.flippedTriangles > 0)
  {
    // Report per chart.
    std::vector<int> perChart(nc, 0);
    for (std::int64_t t : flippedList)
    {
      ++perChart[cs.chartOfTriangle[t]];
    }
    for (int c = 0; c < nc; ++c)
    {
      if (perChart[c])
      {
        ChartIssue is;
        is.kind = ChartIssue::Kind::Embedding;
        is.chart = c;
        is.label = cs.chartLabel[c];
        std::ostringstream why;
        why << perChart[c] << " triangles flip or degenerate on the polycube face";
        is.reason = why.str();
        res.issues.push_back(is);
      }
    }
  }
  if (res.offPlaneTriangles > 0)
  {
    ChartIssue is;
        is.kind = ChartIssue::Kind::Embedding;
    std::ostringstream why;
    why << res.offPlaneTriangles << " triangles are off their chart plane";
    is.reason = why.str();
    res.issues.push_back(is);
  }
  if (progress)
  {
    progress(0.95, "distortion");
  }
  distortion(mesh, res.coordinates, res.angleDistortionMean, res.angleDistortionMax,
    res.areaDistortionMean, res.areaDistortionMax);
  res.valid = res.issues.empty() && res.flippedTriangles == 0 && res.offPlaneTriangles == 0;
  checkBijection(mesh.tris, res);
  return res;
}

void reduceMapDistortion(const PolycubeMesh& mesh, PolycubeResult& res, const PolycubeParams& params,
  const ProgressFunction& progress)
{
  if (params.distortionIterations <= 0 || !res.ok() || !res.valid)
  {
    return;
  }
  if (progress)
  {
    progress(0.96, "distortion reduction");
  }
  // Kept only if none of the four measures gets worse: on a map that is nearly isometric
  // already (the blown cube of TestPolycubeDistortion, area mean 1.012), the mostly conformal
  // energy trades area for angles. Where it does, the area weight is raised (5x, then 25x) and
  // the reduction run again from the same start: fertility's map, w = 0.02: angle mean / max
  // 1.88 / 48.7 -> 1.42 / 24.3 but area 1.39 / 58.5 -> 1.42 / 99.9 (refused); w = 0.1: area
  // 1.35 / 49.4, every measure lower (kept).
  //
  // A map that squeezes whole parts of the surface (mean area distortion above 100: the single
  // cube of blub, 36268, and of the armadillo, 56162, whose fins and limbs get a few lattice
  // cells, so that their quads no longer follow M0 and the hexes miss 20-32% of the shell's
  // volume) needs the opposite trade: areas first. There params.squeezedAreaWeight is tried
  // first, with up to 3x the Newton steps, and kept where it lowers the mean area distortion at
  // least tenfold and leaves no angle distortion above 30 (where quads can fold, as in
  // computePolycube's cube rule), even though the mean angle distortion rises. At w = 0.1 (the
  // default): blub's cube area mean / max 36268 / 5e8 -> 2.38 / 30, angle 1.10 / 40.9 -> 1.22 /
  // 8.0; the armadillo's area 56163 / 4e9 -> 5.07 / 122, angle 1.07 / 3.4 -> 1.42 / 5.7. At
  // w = 0.5 (what vtkHexShellMesher asks for): blub 1.50 / 8.9 and 1.38 / 11.6 (33 steps), the
  // armadillo 2.58 / 32.6 and 1.68 / 9.1. The stronger weight covers the fins with quads of
  // the same size as the rest (the shell's volume), the weaker keeps the quads squarer.
  double a0 = 0, a0x = 0, r0 = 0, r0x = 0;
  distortion(mesh, res.coordinates, a0, a0x, r0, r0x);
  const double w0 = params.distortionAreaWeight;
  const bool squeezed = r0 > 100 && params.squeezedAreaWeight > 0;
  std::vector<double> weights{ w0, 5 * w0, 25 * w0 };
  if (squeezed)
  {
    weights.insert(weights.begin(), params.squeezedAreaWeight);
  }
  for (std::size_t attempt = 0; attempt < weights.size(); ++attempt)
  {
    const double w = weights[attempt];
    const bool areaFirst = squeezed && attempt == 0;
    const bool first = attempt == (squeezed ? 1u : 0u); // the run at the given weight
    std::vector<double> x = res.coordinates;
    const DistortionReductionResult dr = reduceDistortion(mesh, res.charts, res.labels, x,
      areaFirst ? 3 * params.distortionIterations : params.distortionIterations, w);
    std::int64_t o = 0, f = 0;
    checkPolycube(mesh, res.labels, x, o, f, nullptr);
    if (first)
    {
      res.distortionEnergyBefore = dr.energyBefore;
      res.distortionEnergyAfter = dr.energyBefore;
    }
    if (dr.iterations == 0 || o != 0 || f != 0)
    {
      if (first)
      {
        return; // nothing to keep (as before the retries)
      }
      continue;
    }
    double a1 = 0, a1x = 0, r1 = 0, r1x = 0;
    distortion(mesh, x, a1, a1x, r1, r1x);
    const bool keep =
      areaFirst ? 10 * r1 <= r0 && a1x <= 30 : a1 <= a0 && a1x <= a0x && r1 <= r0 && r1x <= r0x;
    if (keep)
    {
      res.coordinates.swap(x);
      // The energies of the weight that was kept (per area, 1 = a similarity keeping areas).
      res.distortionEnergyBefore = dr.energyBefore;
      res.distortionEnergyAfter = dr.energyAfter;
      res.distortionIterations = dr.iterations;
      res.angleDistortionMean = a1;
      res.angleDistortionMax = a1x;
      res.areaDistortionMean = r1;
      res.areaDistortionMax = r1x;
      return;
    }
    if (w0 <= 0)
    {
      return; // no area term to raise
    }
  }
}

std::vector<ChartIssue> votedTurningIssues(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<double>& target, bool describe, int* totalError)
{
  const std::vector<Segment> segs = extractSegments(mesh, cs);
  std::vector<int> segRelation, segSense;
  std::vector<PlaneRelation> relations =
    votedRelations(mesh, cs, target, segs, segRelation, segSense);
  std::vector<ChartIssue> all = chooseEdgeDirections(
    mesh, cs, target, segs, segRelation, segSense, relations, false, describe, totalError);
  // Only the loops' turning (a single-triangle reflex corner is a matter of its own).
  std::vector<ChartIssue> issues;
  for (ChartIssue& is : all)
  {
    if (!is.related.empty())
    {
      issues.push_back(std::move(is));
    }
  }
  return issues;
}

PolycubeResult computePolycube(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const PolycubeParams& params, const std::vector<int>* userLabels, const ProgressFunction& progress)
{
  PolycubeMesh mesh;
  Result b = mesh.build(xyz, tris);
  if (!b.ok())
  {
    PolycubeResult r;
    r.fail(b.status, b.message);
    return r;
  }
  std::vector<double> deformed;
  std::vector<int> labels;
  if (userLabels)
  {
    if (userLabels->size() != tris.size())
    {
      PolycubeResult r;
      r.fail(Status::InvalidInput, "the given labeling has not one label per triangle");
      return r;
    }
    for (int l : *userLabels)
    {
      if (l < 0 || l > 5)
      {
        PolycubeResult r;
        r.fail(Status::InvalidInput, "a given label is outside 0..5 (+X,-X,+Y,-Y,+Z,-Z)");
        return r;
      }
    }
    labels = *userLabels;
    deformed = xyz;
  }
  else
  {
    // Automatic labeling: the given settings first; where they give no valid polycube, a few
    // variations (stronger compactness, more deformation) are tried, and the first valid
    // result, else the one with the fewest problems, is kept.
    std::vector<PolycubeParams> attempts(1, params);
    for (int k = 1; k <= params.automaticRetries; ++k)
    {
      PolycubeParams q = params;
      q.compactness = params.compactness * (k % 2 ? 3.0 : 0.5) * (1 + k / 2);
      q.deformationIterations = params.deformationIterations + 4 * ((k + 1) / 2);
      attempts.push_back(q);
    }
    PolycubeResult best;
    bool have = false;
    for (const PolycubeParams& q : attempts)
    {
      std::vector<double> d;
      std::vector<int> l = computeLabeling(mesh, q, d, progress);
      // The retries get a smaller relabeling budget: they rarely need many embeddings.
      PolycubeResult r = embedWithRelabeling(mesh, l, d, q, &q == &attempts[0] ? 20 : 6, progress);
      if (!r.ok())
      {
        if (!have)
        {
          best = std::move(r);
        }
        continue;
      }
      const auto badness = [](const PolycubeResult& x) {
        return static_cast<double>(x.flippedTriangles + x.offPlaneTriangles) +
          1000.0 * static_cast<double>(x.charts.issues.size());
      };
      if (!have || !best.ok() || badness(r) < badness(best))
      {
        r.deformed = std::move(d);
        best = std::move(r);
        have = true;
      }
      if (best.valid)
      {
        break;
      }
    }
    // A genus-0 surface always has a valid polycube: one cube. Where the labelings that follow
    // the shape fail, the six faces of a cube are taken from the surface flowed to a sphere.
    // A shape-following map that is valid only after the untangling of step 4 can be much
    // more distorted than the cube; then the cube is computed too and kept if both its mean
    // angle and mean area distortion are lower, or if the shape-following map has nearly
    // degenerate triangles (angle distortion above 30, where the quad mesh can fold: fandisk's
    // 21-chart map, max 35, folds quads at half the target edge length; bob's, max 23, and
    // the bunny's, max 9, do not) and the cube's worst is lower.
    const std::int64_t euler = mesh.numberOfPoints - static_cast<std::int64_t>(tris.size()) / 2;
    if ((!best.valid || best.untangled) && params.cubeFallback && euler == 2)
    {
      std::vector<double> d;
      std::vector<int> l = computeCubeLabeling(mesh, d, nullptr, progress);
      PolycubeResult r = computeEmbedding(mesh, l, d, params, progress);
      const bool better = best.valid
        ? (r.valid &&
            ((r.angleDistortionMean < best.angleDistortionMean &&
               r.areaDistortionMean < best.areaDistortionMean) ||
              (best.angleDistortionMax > 30 && r.angleDistortionMax < best.angleDistortionMax)))
        : (r.ok() && (r.valid || !have || !best.ok()));
      // A cube that squeezes whole parts of the surface (mean area distortion above 1000:
      // blub's fins and tail, armadillo's limbs; the quad mesh then misses them) loses to a valid
      // shape-following map whose distortion reduction (step 4e) brings its mean area
      // distortion below a hundredth of the cube's: the comparison above, before 4e, sees
      // only the shape map's nearly degenerate triangles, which 4e removes.
      if (better && best.valid && r.areaDistortionMean > 1000)
      {
        PolycubeResult reduced = best;
        reduceMapDistortion(mesh, reduced, params, progress);
        if (reduced.valid && 100 * reduced.areaDistortionMean < r.areaDistortionMean)
        {
          return reduced;
        }
      }
      if (better)
      {
        r.deformed = std::move(d);
        best = std::move(r);
      }
    }
    reduceMapDistortion(mesh, best, params, progress);
    return best;
  }
  PolycubeResult r = computeEmbedding(mesh, labels, deformed, params, progress);
  r.deformed = std::move(deformed);
  reduceMapDistortion(mesh, r, params, progress);
  return r;
}
}
