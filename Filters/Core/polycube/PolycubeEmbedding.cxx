// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Step 5, the embedding of a labeling: positions on P0, the planes on the lattice, the
// untangling of flipped triangles, the checks, the distortion and the whole map (computePolycube).
#include "polycube/Polycube.h"
#include "common/Abort.h"

#include "polycube/ChartUntangle.h"
#include "polycube/PolycubeBijection.h"
#include "polycube/PolycubeLabeling.h"
#include "polycube/PolycubeMesh.h"
#include "polycube/PolycubeSphere.h"
#include "polycube/PolycubeDistortion.h"
#include "polycube/PolycubeWork.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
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
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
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
  auto edgeCharts = [&](std::int64_t a, std::int64_t b, int& ca, int& cb)
  {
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
  return segs;
}

/// Per axis d, the least squares of sum w |p_i - p_j - (y_i - y_j)|^2 (targetWeight 1) or of
/// sum w |p_i - p_j|^2 (targetWeight 0) over the unknowns, every other coordinate held at
/// `coords`; `unknownOf[v]` is the unknown of vertex v in this axis (or -1: held), unknowns
/// [0, nUnknowns). Plus a tiny anchor to `target` that removes the null space.
bool solveAxis(const PolycubeMesh& mesh, const std::vector<double>& target,
  const std::vector<std::array<double, 3>>& w, int d, const std::vector<int>& unknownOf,
  int nUnknowns, double targetWeight, std::vector<double>& coords,
  std::vector<double>* unknownValues)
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

/// The plane relations of a labeling and, per segment, the relation it runs along (or -1)
/// and its sense (+1 when it runs from plane lo to plane hi where the orientation is +1).
struct RelationSet
{
  std::vector<PlaneRelation> relations;
  std::map<long long, int> relationOf; ///< key of (axis, lo, hi) -> index in relations
  std::vector<int> segRelation, segSense;

  explicit RelationSet(std::size_t numberOfSegments)
    : segRelation(numberOfSegments, -1)
    , segSense(numberOfSegments, 0)
  {
  }

  /// The index of the relation between planes lo < hi of axis t (out of nc plane groups),
  /// added with no votes (orientation +1) where it is new.
  int index(int t, int lo, int hi, int nc)
  {
    const long long key = (static_cast<long long>(t) * (nc + 1) + lo) * (nc + 1) + hi;
    const auto found = relationOf.emplace(key, static_cast<int>(relations.size()));
    if (found.second)
    {
      relations.push_back({ t, lo, hi, 0.0, 0.0, 1 });
    }
    return found.first->second;
  }

  /// Segment k runs along axis t from plane g0 to plane g1 (g0 != g1): its vote for the
  /// relation of the two planes, weighted by how clearly the target turns at it (the
  /// convexity cv, else the extent dt along t), `up` where the geometry wants g0 below g1,
  /// `continuousUp` where the continuous solve does.
  void vote(
    std::size_t k, int t, int g0, int g1, int nc, double cv, double dt, bool up, bool continuousUp)
  {
    const int lo = std::min(g0, g1), hi = std::max(g0, g1);
    const int r = index(t, lo, hi, nc);
    const int sense = g0 == lo ? 1 : -1; // sigma = sense * orientation of r
    const double strength = std::abs(cv) > 0 ? std::abs(cv) : 1e-6 * std::abs(dt);
    relations[r].vote += strength * (up ? sense : -sense);
    relations[r].continuousVote += continuousUp ? sense : -sense;
    segRelation[k] = r;
    segSense[k] = sense;
  }

  /// Each relation oriented as its vote says (where the vote is zero, as the continuous one).
  void orientByVotes()
  {
    for (PlaneRelation& r : relations)
    {
      r.orientation = r.vote > 0 ? 1 : (r.vote < 0 ? -1 : (r.continuousVote >= 0 ? 1 : -1));
    }
  }
};

/// Walking a segment from -> to with chart A (label la) on the left runs along
/// +-(n_A x n_B) on a convex edge and the other way on a concave one: this sign.
double edgeCross(int la, int lb)
{
  const int a = labelAxis(la), b = labelAxis(lb);
  return labelSign(la) * labelSign(lb) * (((a + 1) % 3 == b) ? 1.0 : -1.0);
}

/// One polycube edge of a chart loop: chart A of a segment walks it from -> to, chart B
/// to -> from (each keeps its chart on the left).
struct Step
{
  int seg;
  bool forward;
};

/// A closed boundary loop of one chart.
struct Loop
{
  int chart;
  std::vector<Step> steps;
  int required;                ///< the turning it must have: +4 the outer loop, -4 a hole
  double area;                 ///< signed area in the target, seen along the label
  std::vector<char> singleFan; ///< per step: its end corner has one triangle of the chart
};

using LoopStarts = std::map<std::pair<int, std::int64_t>, std::vector<Step>>;

/// Follows the steps of one chart from `start` (the chart and a corner) until the loop comes
/// back there, taking at each corner the next step not `used` yet; the loop's area is summed
/// on the way. Returns false when it does not close.
bool walkLoop(const ChartStructure& cs, const std::vector<double>& target,
  const std::vector<Segment>& segs, const LoopStarts& startsAt,
  std::map<std::pair<int, std::int64_t>, std::size_t>& used,
  const std::pair<int, std::int64_t>& start, Loop& loop)
{
  auto key = start;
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
      loop.area +=
        target[3 * p + pu] * target[3 * q + pv] - target[3 * q + pu] * target[3 * p + pv];
    }
    const std::int64_t end = st.forward ? sg.to : sg.from;
    key = { loop.chart, end };
    if (key == start)
    {
      closed = true;
      break;
    }
  }
  loop.area *= 0.5 * labelSign(l);
  return closed;
}

/// The closed boundary loops of every chart, each with its required turning: the outer loop
/// of a chart is the one of the largest signed area in the target.
std::vector<Loop> chartLoops(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<double>& target, const std::vector<Segment>& segs)
{
  LoopStarts startsAt;
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    startsAt[{ segs[k].chartA, segs[k].from }].push_back({ static_cast<int>(k), true });
    startsAt[{ segs[k].chartB, segs[k].to }].push_back({ static_cast<int>(k), false });
  }
  std::vector<Loop> loops;
  std::map<std::pair<int, std::int64_t>, std::size_t> used;
  for (auto& kv : startsAt)
  {
    while (used[kv.first] < kv.second.size())
    {
      Loop loop;
      if (!walkLoop(cs, target, segs, startsAt, used, kv.first, loop))
      {
        continue;
      }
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
  std::vector<int> outer(cs.numberOfCharts(), -1);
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
  return loops;
}

/// An order lo -> hi of two planes of one axis (plane lo below plane hi on P0).
struct Order
{
  int lo, hi;
};

/// Kahn's topological sort of the planes [0, G) under `orders`, the ready planes taken last
/// in first out; `visit(g, h)` is called for each order g -> h when g is taken, while h's
/// count of open predecessors still counts g. Returns false when a cycle leaves planes untaken.
template <class Visit>
bool topologicalSort(int G, const std::vector<Order>& orders, Visit visit)
{
  std::vector<std::vector<int>> succ(G);
  std::vector<int> indeg(G, 0);
  for (const Order& o : orders)
  {
    succ[o.lo].push_back(o.hi);
    ++indeg[o.hi];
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
      visit(g, h);
      if (--indeg[h] == 0)
      {
        ready.push_back(h);
      }
    }
  }
  return done == G;
}

/// A reversal of one or two plane relations, the chart loops' total turning error after it
/// and the votes it costs.
struct Reversal
{
  int first = -1, second = -1;
  int error = 0;
  double cost = 0;
};

/// The turning of the chart loops under the relations' current orientations (a rectilinear
/// polygon turns +4 quarter turns along its outer loop and -4 along each hole, counting +1 at
/// each left and -1 at each right corner), and the search over reversals that lowers the
/// total turning error.
struct TurningSearch
{
  const ChartStructure& cs;
  const std::vector<Segment>& segs;
  RelationSet& rs;
  std::vector<Loop> loops;

  /// The direction (+-1) of a step along its axis, 0 where its segment has no relation.
  int direction(const Step& st, int& axis) const
  {
    const Segment& s = segs[st.seg];
    const int la = labelAxis(cs.chartLabel[s.chartA]), lb = labelAxis(cs.chartLabel[s.chartB]);
    axis = 3 - la - lb;
    const int r = rs.segRelation[st.seg];
    if (r < 0)
    {
      return 0;
    }
    const int sigma = rs.segSense[st.seg] * rs.relations[r].orientation;
    return st.forward ? sigma : -sigma;
  }

  /// The loop's turning number (known false where a step has no direction); counts in
  /// `badReflex` the right turns at corners with a single triangle of the chart and lists in
  /// `perCorner` each corner's turn.
  int turning(const Loop& loop, bool& known, int* badReflex = nullptr,
    std::vector<int>* perCorner = nullptr) const
  {
    const int l = cs.chartLabel[loop.chart], ax = labelAxis(l), pu = (ax + 1) % 3,
              pv = (ax + 2) % 3;
    const double sg = labelSign(l);
    int sum = 0;
    known = true;
    const std::size_t n = loop.steps.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      int t1 = 0, t2 = 0;
      const int s1 = direction(loop.steps[k], t1), s2 = direction(loop.steps[(k + 1) % n], t2);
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
  }

  int error() const
  {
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
  }

  bool acyclic(int axis) const
  {
    int G = 0;
    std::vector<Order> orders;
    for (const PlaneRelation& r : rs.relations)
    {
      if (r.axis == axis)
      {
        G = std::max(G, r.hi + 1);
      }
    }
    for (const PlaneRelation& r : rs.relations)
    {
      if (r.axis == axis)
      {
        orders.push_back(r.orientation > 0 ? Order{ r.lo, r.hi } : Order{ r.hi, r.lo });
      }
    }
    return topologicalSort(G, orders, [](int, int) {});
  }

  /// The relations along the loops whose turning is wrong, each once.
  std::vector<int> candidates() const
  {
    std::vector<int> list;
    std::vector<char> seen(rs.relations.size(), 0);
    for (const Loop& loop : loops)
    {
      bool known = true;
      int bad = 0;
      if (turning(loop, known, &bad) != loop.required && known)
      {
        for (const Step& st : loop.steps)
        {
          const int r = rs.segRelation[st.seg];
          if (r >= 0 && !seen[r])
          {
            seen[r] = 1;
            list.push_back(r);
          }
        }
      }
    }
    return list;
  }

  /// Reverses relation r; returns the vote that costs (reversing a relation loses the vote it
  /// agreed with, or gains the one it contradicted).
  double flip(int r)
  {
    rs.relations[r].orientation = -rs.relations[r].orientation;
    return -rs.relations[r].orientation * rs.relations[r].vote * 2.0;
  }

  /// With relation r reversed already (at cost c1): the best second reversal among the
  /// relations of the loops still wrong.
  void tryPairs(int r, double c1, Reversal& best)
  {
    for (int r2 : candidates())
    {
      if (r2 == r)
      {
        continue;
      }
      const bool was2 = acyclic(rs.relations[r2].axis);
      const double c2 = flip(r2);
      if (acyclic(rs.relations[r2].axis) || !was2)
      {
        const int e2 = error();
        if (e2 < best.error || (e2 == best.error && best.first >= 0 && c1 + c2 < best.cost))
        {
          best = { r, r2, e2, c1 + c2 };
        }
      }
      flip(r2);
    }
  }

  /// The reversal that lowers the error `e` most and costs the least vote: single reversals
  /// first; where none lowers the error, pairs. Every order of an axis that was acyclic stays
  /// so. first < 0 when none helps.
  Reversal bestReversal(int e)
  {
    Reversal best;
    best.error = e;
    const std::vector<int> first = candidates();
    for (int depth = 1; depth <= 2 && best.first < 0; ++depth)
    {
      for (int r : first)
      {
        const bool wasAcyclic = acyclic(rs.relations[r].axis);
        const double c1 = flip(r);
        if (!acyclic(rs.relations[r].axis) && wasAcyclic)
        {
          flip(r);
          continue;
        }
        if (depth == 1)
        {
          const int e2 = error();
          if (e2 < best.error || (e2 == best.error && best.first >= 0 && c1 < best.cost))
          {
            best = { r, -1, e2, c1 };
          }
        }
        else
        {
          tryPairs(r, c1, best);
        }
        flip(r);
      }
    }
    return best;
  }

  void search()
  {
    int e = error();
    for (int iteration = 0; e > 0 && iteration < 200; ++iteration)
    {
      const Reversal best = bestReversal(e);
      if (best.first < 0)
      {
        break;
      }
      flip(best.first);
      if (best.second >= 0)
      {
        flip(best.second);
      }
      e = best.error;
    }
  }

  /// The issue of a loop whose turning tn is not the required one; with `describe`, each
  /// polycube edge as neighbour chart (label), then the turn at its end corner.
  ChartIssue turningIssue(const Loop& loop, int tn, bool searched, bool describe) const
  {
    ChartIssue is;
    is.kind = ChartIssue::Kind::Embedding;
    is.chart = loop.chart;
    is.label = cs.chartLabel[loop.chart];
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
        << (searched ? " with every order of its neighbours' planes that suits the other charts"
                     : " with these orders of its neighbours' planes")
        << " (its polygon cannot be simple: e.g. two charts of one label between the same four"
           " planes, one of them mirrored; relabel it)";
    if (describe)
    {
      why << "; edges:";
      std::vector<int> perCorner;
      bool known = true;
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
    return is;
  }

  /// The corners of the loop where a single triangle of the chart turns right (`bad` of
  /// them in all): each such triangle must flip.
  void reflexIssues(const Loop& loop, int bad, std::vector<ChartIssue>& issues) const
  {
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
        is.label = cs.chartLabel[loop.chart];
        is.vertex =
          loop.steps[k].forward ? segs[loop.steps[k].seg].to : segs[loop.steps[k].seg].from;
        std::ostringstream why;
        why << "it has a single triangle at corner vertex " << is.vertex
            << ", where its face turns through 270 degrees: that triangle must flip (give it a"
               " neighbour's label, or grow the chart there)";
        is.reason = why.str();
        issues.push_back(is);
      }
    }
  }

  /// What is still wrong, as issues (every one of them flips a triangle on P0).
  std::vector<ChartIssue> issues(bool searched, bool describe) const
  {
    std::vector<ChartIssue> list;
    for (const Loop& loop : loops)
    {
      bool known = true;
      int bad = 0;
      const int tn = turning(loop, known, &bad);
      if (!known)
      {
        continue;
      }
      if (tn != loop.required)
      {
        list.push_back(turningIssue(loop, tn, searched, describe));
      }
      reflexIssues(loop, bad, list);
    }
    return list;
  }
};

/// Orientations of the plane relations (the directions of the polycube edges). With
/// `search`, each starts from its vote (the convexity of the target along its edges); then,
/// where a chart's polygon would not turn once around positively, single relations are
/// reversed, the one that lowers the total turning error most and costs the least vote first,
/// as long as the orders of each axis stay acyclic. A polygon with the wrong turning number
/// cannot be simple, so no interior embedding of it can be free of flips (two charts of one
/// label between the same planes come out mirrored, or a large chart turns twice). Returns
/// the loops still wrong as issues and their total turning error in `totalError`.
std::vector<ChartIssue> chooseEdgeDirections(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<double>& target, const std::vector<Segment>& segs, RelationSet& rs, bool search,
  bool describe = false, int* totalError = nullptr)
{
  if (search)
  {
    rs.orientByVotes();
  }
  TurningSearch ts{ cs, segs, rs, chartLoops(mesh, cs, target, segs) };
  if (search)
  {
    ts.search();
  }
  if (totalError)
  {
    *totalError = ts.error();
  }
  return ts.issues(search, describe);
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

/// The edge (b, c) of triangle f opposite its vertex v (v, b, c in the triangle's order), in
/// the plane coordinates pu, pv, and its length squared.
struct OppositeEdge
{
  double bu, bv, cu, cv, len2;
};

OppositeEdge oppositeEdge(const PolycubeMesh& mesh, const std::vector<double>& x, std::int64_t f,
  std::int64_t v, int pu, int pv)
{
  int k = 0;
  while (mesh.tris[f][k] != v)
  {
    ++k;
  }
  const double* b = &x[3 * mesh.tris[f][(k + 1) % 3]];
  const double* c = &x[3 * mesh.tris[f][(k + 2) % 3]];
  const double bu = b[pu], bv = b[pv], cu = c[pu], cvv = c[pv];
  return { bu, bv, cu, cvv, (bu - cu) * (bu - cu) + (bv - cvv) * (bv - cvv) };
}

/// The kernel of an interior vertex v in its chart's plane: the polygon of the points from
/// which every triangle of its fan has positive area (at least `margin` times its opposite
/// edge squared), as half-planes g . p >= h clipping (Sutherland-Hodgman) a box around the
/// ring. Returns false when the kernel is empty.
bool interiorKernel(const PolycubeMesh& mesh, const std::vector<double>& x, std::int64_t v, int l,
  double margin, std::vector<std::array<double, 2>>& poly)
{
  const int a = labelAxis(l), pu = (a + 1) % 3, pv = (a + 2) % 3;
  const double s = labelSign(l);
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  std::vector<std::array<double, 3>> hp;
  for (std::int64_t f : mesh.fans[v])
  {
    const OppositeEdge oe = oppositeEdge(mesh, x, f, v, pu, pv);
    const double bu = oe.bu, bv = oe.bv, cu = oe.cu, cvv = oe.cv, len2 = oe.len2;
    hp.push_back({ s * (bv - cvv), s * (cu - bu), margin * len2 - s * (bu * cvv - bv * cu) });
    lo[0] = std::min({ lo[0], bu, cu });
    lo[1] = std::min({ lo[1], bv, cvv });
    hi[0] = std::max({ hi[0], bu, cu });
    hi[1] = std::max({ hi[1], bv, cvv });
  }
  poly = { { lo[0], lo[1] }, { hi[0], lo[1] }, { hi[0], hi[1] }, { lo[0], hi[1] } };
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
  return true;
}

/// Moves interior vertex v (of the chart of label l) to the area centroid of its kernel.
bool moveIntoPlaneKernel(
  const PolycubeMesh& mesh, std::vector<double>& x, std::int64_t v, int l, double margin)
{
  std::vector<std::array<double, 2>> poly;
  if (!interiorKernel(mesh, x, v, l, margin, poly))
  {
    return false;
  }
  const int a = labelAxis(l), pu = (a + 1) % 3, pv = (a + 2) % 3;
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

/// Moves vertex v of a polycube edge along the edge's axis t to the middle of its kernel
/// (an interval: each triangle of its fan bounds it on one side).
bool moveIntoEdgeKernel(const PolycubeMesh& mesh, const std::vector<int>& labels,
  std::vector<double>& x, std::int64_t v, int t, double margin)
{
  double lo = -1e300, hi = 1e300;
  for (std::int64_t f : mesh.fans[v])
  {
    const int l = labels[f], a = labelAxis(l), pu = (a + 1) % 3, pv = (a + 2) % 3;
    const double s = labelSign(l);
    const OppositeEdge oe = oppositeEdge(mesh, x, f, v, pu, pv);
    const double bu = oe.bu, bv = oe.bv, cu = oe.cu, cvv = oe.cv, len2 = oe.len2;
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

/// Moves vertex v to the centre of its kernel: the points of its plane (interior vertex: 2D)
/// or of its polycube edge (boundary vertex: 1D) from which every triangle around it has
/// positive area (at least `margin` times its opposite edge squared). Corners do not move.
/// Returns false when the kernel is empty (v stays).
bool moveIntoKernel(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<int>& labels, std::vector<double>& x, std::int64_t v, double margin)
{
  const auto& cv = cs.chartsOfVertex[v];
  if (cv.size() == 1)
  {
    return moveIntoPlaneKernel(mesh, x, v, cs.chartLabel[cv[0]], margin);
  }
  if (cv.size() == 2)
  {
    const int a0 = labelAxis(cs.chartLabel[cv[0]]), a1 = labelAxis(cs.chartLabel[cv[1]]);
    if (a0 == a1)
    {
      return false;
    }
    return moveIntoEdgeKernel(mesh, labels, x, v, 3 - a0 - a1, margin);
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
  // The flipped triangles, in increasing order: scanned once, then updated around the
  // vertices that moved (only their fans can change).
  std::set<std::int64_t> flippedSet;
  chargeWork(static_cast<double>(nt));
  for (std::int64_t t = 0; t < nt; ++t)
  {
    if (faceArea(mesh, labels, x, t) <= 0)
    {
      flippedSet.insert(t);
    }
  }
  for (int r = 0; r < rounds; ++r)
  {
    pollAbort();
    std::vector<std::int64_t> active;
    const std::int64_t flipped = static_cast<std::int64_t>(flippedSet.size());
    for (std::int64_t t : flippedSet)
    {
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
    chargeWork(static_cast<double>(flipped + 8 * static_cast<std::int64_t>(active.size())));
    std::vector<std::int64_t> moved;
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
      if (x[3 * v] != old[0] || x[3 * v + 1] != old[1] || x[3 * v + 2] != old[2])
      {
        moved.push_back(v);
      }
    }
    for (std::int64_t v : moved)
    {
      for (std::int64_t f : mesh.fans[v])
      {
        if (faceArea(mesh, labels, x, f) <= 0)
        {
          flippedSet.insert(f);
        }
        else
        {
          flippedSet.erase(f);
        }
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
/// polycube edge, as computeEmbedding votes), each oriented as its vote says (where the vote
/// is zero, as the target's coordinates along the edges say). Planes are named here by their
/// representative chart (ChartStructure::planeGroup).
RelationSet votedRelations(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<double>& target, const std::vector<Segment>& segs)
{
  const int nc = cs.numberOfCharts();
  auto groupAt = [&](std::int64_t v, int d)
  {
    for (int c : cs.chartsOfVertex[v])
    {
      if (labelAxis(cs.chartLabel[c]) == d)
      {
        return cs.planeGroup[c];
      }
    }
    return -1;
  };
  RelationSet rs(segs.size());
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
    const bool up = cv != 0 ? (edgeCross(la, lb) * cv > 0) : dt > 0;
    rs.vote(k, t, g0, g1, nc, cv, dt, up, dt > 0);
  }
  rs.orientByVotes();
  return rs;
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
void storePatch(
  const ChartPatch& p, std::vector<double>& x, std::vector<std::int64_t>& local, bool keep = true)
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
  auto frame = [&](const std::vector<double>& p, double q[4])
  {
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
  auto badness = [&](std::int64_t t)
  {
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
  auto fanWorst = [&](std::int64_t v)
  {
    double w = 0;
    for (std::int64_t f : mesh.fans[v])
    {
      w = std::max(w, badness(f));
    }
    return w;
  };
  for (int r = 0; r < rounds; ++r)
  {
    pollAbort();
    chargeWork(static_cast<double>(nt));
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
  chargeWork(static_cast<double>(nt));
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
    auto frame = [&](const std::vector<double>& x, double q[3][2])
    {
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
    const double Ai[2][2] = { { a[2][1] / detA, -a[2][0] / detA },
      { -a[1][1] / detA, a[1][0] / detA } };
    double J[2][2];
    for (int r = 0; r < 2; ++r)
    {
      for (int c = 0; c < 2; ++c)
      {
        J[r][c] = s * (b[1][r] * Ai[0][c] + b[2][r] * Ai[1][c]);
      }
    }
    const double fro =
      J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[1][0] * J[1][0] + J[1][1] * J[1][1];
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

/// What the phases of computeEmbedding share: the input, its charts, the plane groups and
/// the polycube edges.
struct Embedding
{
  const PolycubeMesh& mesh;
  const std::vector<int>& labels;
  const std::vector<double>& target;
  const ChartStructure& cs;
  std::int64_t nv = 0, nt = 0;
  int nc = 0;
  /// Planes per axis: charts of one axis that share a vertex share a plane (cs.planeGroup),
  /// numbered [0, nGroups[d]) per axis d.
  std::array<int, 3> nGroups = { 0, 0, 0 };
  std::array<std::vector<int>, 3> vertexGroup; ///< per axis: plane index of the vertex or -1
  std::vector<std::array<double, 3>> w;        ///< per triangle edge: polycubeEdgeWeight
  std::vector<Segment> segs;
  std::vector<char> held;                             ///< vertices on two or more charts
  std::vector<std::vector<std::int64_t>> trisOfChart; ///< filled for the untangling

  Embedding(const PolycubeMesh& m, const std::vector<int>& l, const std::vector<double>& t,
    const ChartStructure& c)
    : mesh(m)
    , labels(l)
    , target(t)
    , cs(c)
    , nv(m.numberOfPoints)
    , nt(static_cast<std::int64_t>(m.tris.size()))
    , nc(c.numberOfCharts())
  {
    std::vector<int> groupIndex(nc, -1);
    for (int ch = 0; ch < nc; ++ch)
    {
      const int r = cs.planeGroup[ch];
      if (groupIndex[r] < 0)
      {
        groupIndex[r] = nGroups[labelAxis(cs.chartLabel[r])]++;
      }
    }
    for (int d = 0; d < 3; ++d)
    {
      vertexGroup[d].assign(nv, -1);
    }
    for (std::int64_t v = 0; v < nv; ++v)
    {
      for (int ch : cs.chartsOfVertex[v])
      {
        vertexGroup[labelAxis(cs.chartLabel[ch])][v] = groupIndex[cs.planeGroup[ch]];
      }
    }
    w.resize(nt);
    for (std::int64_t tr = 0; tr < nt; ++tr)
    {
      for (int i = 0; i < 3; ++i)
      {
        w[tr][i] = polycubeEdgeWeight(target, mesh.tris[tr], i);
      }
    }
  }

  /// Solves every axis for the coordinates that lie on no plane and are not `heldVertex`
  /// (targetWeight as in solveAxis), the others as they are in `coords`.
  bool solveFree(std::vector<double>& coords, const std::vector<char>* heldVertex, double tw) const
  {
    for (int d = 0; d < 3; ++d)
    {
      std::vector<int> unknownOf(nv, -1);
      int n = 0;
      for (std::int64_t v = 0; v < nv; ++v)
      {
        if (vertexGroup[d][v] < 0 && !(heldVertex && (*heldVertex)[v]))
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
  }

  /// The triangles that flip or degenerate in x, counted per chart.
  std::vector<std::int64_t> flipsPerChart(const std::vector<double>& x) const
  {
    std::vector<std::int64_t> list, per(nc, 0);
    std::int64_t o = 0, f = 0;
    checkPolycube(mesh, labels, x, o, f, &list);
    for (std::int64_t t : list)
    {
      ++per[cs.chartOfTriangle[t]];
    }
    return per;
  }

  /// Off-plane and flipped triangles of x (checkPolycube).
  void check(const std::vector<double>& x, std::int64_t& offPlane, std::int64_t& flipped,
    std::vector<std::int64_t>* list = nullptr) const
  {
    checkPolycube(mesh, labels, x, offPlane, flipped, list);
  }
};

ChartIssue embeddingIssue(int chart, int label, const std::string& reason)
{
  ChartIssue is;
  is.kind = ChartIssue::Kind::Embedding;
  is.chart = chart;
  is.label = label;
  is.reason = reason;
  return is;
}

/// The continuous solve, planes free: `coords` from the target, `plane[d]` each plane's
/// position on axis d.
bool solveContinuous(
  const Embedding& e, std::vector<double>& coords, std::array<std::vector<double>, 3>& plane)
{
  for (int d = 0; d < 3; ++d)
  {
    std::vector<int> unknownOf(e.nv, -1);
    int n = e.nGroups[d];
    for (std::int64_t v = 0; v < e.nv; ++v)
    {
      unknownOf[v] = e.vertexGroup[d][v] >= 0 ? e.vertexGroup[d][v] : n++;
    }
    std::vector<double> values;
    if (!solveAxis(e.mesh, e.target, e.w, d, unknownOf, n, 1.0, coords, &values))
    {
      return false;
    }
    plane[d].assign(values.begin(), values.begin() + e.nGroups[d]);
  }
  return true;
}

/// A polycube edge as a side of one chart's polygon: its axis and plane across, its extent
/// along the edge and its mean position across it (target).
struct Side
{
  int axis, group;
  double lo, hi, pos;
};

/// The orders of the planes that the polycube edges run between.
struct EdgeOrders
{
  RelationSet rs;
  std::array<std::vector<Order>, 3> continuous; ///< as the continuous planes lie
  std::vector<std::vector<Side>> sides;         ///< per chart

  EdgeOrders(std::size_t numberOfSegments, int nc)
    : rs(numberOfSegments)
    , sides(nc)
  {
  }
};

/// Segment s, which runs along axis t (charts of axes a, b), as a side of each of its charts.
void addSides(const Embedding& e, const Segment& s, int t, int a, int b, EdgeOrders& eo)
{
  double lo = 1e300, hi = -1e300, posA = 0, posB = 0;
  for (std::int64_t v : s.chain)
  {
    lo = std::min(lo, e.target[3 * v + t]);
    hi = std::max(hi, e.target[3 * v + t]);
    posA += e.target[3 * v + b] / static_cast<double>(s.chain.size());
    posB += e.target[3 * v + a] / static_cast<double>(s.chain.size());
  }
  const int gb = e.vertexGroup[b][s.from], ga = e.vertexGroup[a][s.from];
  if (gb >= 0)
  {
    eo.sides[s.chartA].push_back({ b, gb, lo, hi, posA });
  }
  if (ga >= 0)
  {
    eo.sides[s.chartB].push_back({ a, ga, lo, hi, posB });
  }
}

/// Each polycube edge (segment) along axis t runs between the planes of its two end corners
/// in axis t. Its direction (which end's plane is the lower) is voted from the geometry the
/// positions follow: the convexity of the target along the edge, else the sign of
/// target[to] - target[from] along t (the sum of the chain's edge vectors), rather than from
/// the continuous planes (a least-squares solve can swap two nearby parallel planes, which
/// mirrors the chart polygons between them); the continuous order is kept as the fallback.
/// A segment with both ends on one plane is an issue.
EdgeOrders collectEdgeOrders(const Embedding& e, const std::array<std::vector<double>, 3>& plane,
  std::vector<ChartIssue>& issues)
{
  const ChartStructure& cs = e.cs;
  EdgeOrders eo(e.segs.size(), e.nc);
  for (std::size_t k = 0; k < e.segs.size(); ++k)
  {
    const Segment& s = e.segs[k];
    const int la = cs.chartLabel[s.chartA], lb = cs.chartLabel[s.chartB];
    const int a = labelAxis(la), b = labelAxis(lb);
    if (a == b)
    {
      continue; // opposite labels: reported by the labeling check
    }
    const int t = 3 - a - b;
    const int g0 = e.vertexGroup[t][s.from], g1 = e.vertexGroup[t][s.to];
    if (g0 < 0 || g1 < 0)
    {
      continue;
    }
    if (g0 == g1)
    {
      std::ostringstream why;
      why << "its edge with chart " << s.chartB << " (" << labelName(lb)
          << ") has both ends on one plane (the edge would have zero length)";
      ChartIssue is = embeddingIssue(s.chartA, la, why.str());
      is.vertex = s.from;
      issues.push_back(is);
      continue;
    }
    const double c0 = plane[t][g0], c1 = plane[t][g1];
    const double dt = e.target[3 * s.to + t] - e.target[3 * s.from + t];
    const double cv = segmentConvexity(e.mesh, e.target, s);
    const bool upC = c0 < c1 || (c0 == c1 && dt > 0);
    const bool upG = cv != 0 ? (edgeCross(la, lb) * cv > 0) : (dt > 0 || (dt == 0 && c0 < c1));
    eo.continuous[t].push_back(upC ? Order{ g0, g1 } : Order{ g1, g0 });
    eo.rs.vote(k, t, g0, g1, e.nc, cv, dt, upG, upC);
    addSides(e, s, t, a, b, eo);
  }
  return eo;
}

/// Does plane `from` reach plane `to` along `orders` (G planes)?
bool reaches(int G, const std::vector<Order>& orders, int from, int to)
{
  std::vector<std::vector<int>> succ(G);
  for (const Order& o : orders)
  {
    succ[o.lo].push_back(o.hi);
  }
  std::vector<char> seen(G, 0);
  std::vector<int> stack(1, from);
  seen[from] = 1;
  while (!stack.empty())
  {
    const int g = stack.back();
    stack.pop_back();
    for (int h : succ[g])
    {
      if (h == to)
      {
        return true;
      }
      if (!seen[h])
      {
        seen[h] = 1;
        stack.push_back(h);
      }
    }
  }
  return false;
}

/// Inside one chart, two parallel polygon edges on different planes whose extents overlap
/// face each other (or nest, a hole inside the outer loop): the polygon stays simple only if
/// their order is kept and they stay apart, so their planes are ordered as in the target.
/// These facing orders join the edge orders `geometric` most clearly separated first; one
/// that would close a cycle (contradicting the orders taken already) is left out.
std::array<std::vector<Order>, 3> withFacingOrders(const Embedding& e,
  const std::array<std::vector<Order>, 3>& geometric, const std::vector<std::vector<Side>>& sides)
{
  struct SideOrder
  {
    int axis;
    double separation;
    Order order;
  };
  std::vector<SideOrder> sideOrders;
  for (int c = 0; c < e.nc; ++c)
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
          sc[i].pos < sc[j].pos ? Order{ sc[i].group, sc[j].group }
                                : Order{ sc[j].group, sc[i].group } });
      }
    }
  }
  std::sort(sideOrders.begin(), sideOrders.end(),
    [](const SideOrder& x, const SideOrder& y) { return x.separation > y.separation; });
  std::array<std::vector<Order>, 3> withSides = geometric;
  for (const SideOrder& so : sideOrders)
  {
    const int d = so.axis;
    if (!reaches(e.nGroups[d], withSides[d], so.order.hi, so.order.lo))
    {
      withSides[d].push_back(so.order);
    }
  }
  return withSides;
}

/// Longest path over the DAG of plane orders, from the rounded continuous planes: every
/// edge gets a length >= u. Returns false on a cycle.
bool quantize(int G, const std::vector<double>& plane, double u, const std::vector<Order>& orders,
  std::vector<long long>& qd)
{
  qd.resize(G);
  for (int g = 0; g < G; ++g)
  {
    qd[g] = std::llround(plane[g] / u);
  }
  return topologicalSort(G, orders, [&](int g, int h) { qd[h] = std::max(qd[h], qd[g] + 1); });
}

/// The planes on the lattice of spacing u: quantized under the edge and facing orders, else
/// the edge orders alone, else the continuous orders; an axis where all three have a cycle
/// is an issue.
std::array<std::vector<long long>, 3> quantizePlanes(const Embedding& e,
  const std::array<std::vector<double>, 3>& plane, double u, const EdgeOrders& eo,
  std::vector<ChartIssue>& issues)
{
  std::array<std::vector<Order>, 3> geometric;
  for (const PlaneRelation& r : eo.rs.relations)
  {
    geometric[r.axis].push_back(r.orientation > 0 ? Order{ r.lo, r.hi } : Order{ r.hi, r.lo });
  }
  const std::array<std::vector<Order>, 3> withSides = withFacingOrders(e, geometric, eo.sides);
  std::array<std::vector<long long>, 3> q;
  for (int d = 0; d < 3; ++d)
  {
    const int G = e.nGroups[d];
    const bool qs = quantize(G, plane[d], u, withSides[d], q[d]);
    const bool qg = !qs && quantize(G, plane[d], u, geometric[d], q[d]);
    if (!qs && !qg && !quantize(G, plane[d], u, eo.continuous[d], q[d]))
    {
      std::ostringstream why;
      why << "the order of the "
          << "XYZ"[d] << " planes has a cycle (polycube edges that must run both ways)";
      issues.push_back(embeddingIssue(-1, -1, why.str()));
    }
  }
  return q;
}

/// The fractions along a polycube edge (chain of n vertices, ends x0 != x1 on axis t) of its
/// inner vertices' positions in x, clamped to [0, 1] and made monotone by the
/// pool-adjacent-violators isotonic regression: `val` per pooled block of `len` vertices.
void monotoneFractions(const Segment& s, const std::vector<double>& x, int t, double x0, double x1,
  std::vector<double>& val, std::vector<std::size_t>& len)
{
  std::vector<double> wgt;
  const std::size_t n = s.chain.size();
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
}

/// Places the inner vertices of every polycube edge again along its axis: by arc length (in
/// the target) or, with `keepMonotone`, at the least-squares positions made monotone,
/// blended with the arc length so that the order is strict and pooled runs keep some
/// spacing (arcW = 0.5: a small share squeezes the pooled runs, a large one loses the fit).
void placeBoundary(const Embedding& e, std::vector<double>& x, bool keepMonotone)
{
  const double arcW = 0.5;
  for (const Segment& s : e.segs)
  {
    const int a = labelAxis(e.cs.chartLabel[s.chartA]), b = labelAxis(e.cs.chartLabel[s.chartB]);
    if (a == b)
    {
      continue;
    }
    const int t = 3 - a - b;
    const double x0 = x[3 * s.from + t], x1 = x[3 * s.to + t];
    std::vector<double> acc(s.chain.size(), 0.0);
    for (std::size_t k = 1; k < s.chain.size(); ++k)
    {
      acc[k] = acc[k - 1] + dist3(&e.target[3 * s.chain[k - 1]], &e.target[3 * s.chain[k]]);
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
    std::vector<double> val;
    std::vector<std::size_t> len;
    monotoneFractions(s, x, t, x0, x1, val, len);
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
}

/// The barrier untangling (ChartUntangle.h) of each chart of x that folds, boundary fixed,
/// in its plane's coordinates, reference shapes from M0; `workLeft` is the budget of triangle
/// evaluations left over all charts (a labeling that cannot be embedded must not cost
/// minutes).
void untangleCharts(const Embedding& e, std::vector<double>& x, double& workLeft)
{
  const std::vector<std::int64_t> per = e.flipsPerChart(x);
  std::vector<std::int64_t> local(e.nv, -1);
  for (int c = 0; c < e.nc; ++c)
  {
    // A chart with a large share of folded triangles has a polygon that is not simple
    // (plane orders no embedding can satisfy): no untangling can help it.
    if (per[c] == 0 || 3 * per[c] > static_cast<std::int64_t>(e.trisOfChart[c].size()))
    {
      continue;
    }
    ChartPatch patch = makeChartPatch(e.mesh, e.cs.chartLabel[c], e.trisOfChart[c], x, local);
    std::vector<char> freeVertex(patch.verts.size());
    for (std::size_t i = 0; i < patch.verts.size(); ++i)
    {
      freeVertex[i] = !e.held[patch.verts[i]];
    }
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
}

/// The candidate embeddings of the untangling from the lattice solve `coords`: per
/// boundary placement (monotone, then arc length), each chart's interior by least squares
/// toward the target or by a Tutte embedding (positive weights: no fold in a convex face),
/// whichever flips fewer triangles of the chart (both share the boundary, so the charts
/// combine freely); the monotone one untangled by the barrier. `coords` itself last.
std::vector<std::vector<double>> candidateEmbeddings(
  const Embedding& e, const std::vector<double>& coords)
{
  double workLeft = 1.5e7;
  std::vector<std::vector<double>> candidates;
  for (bool keepMonotone : { true, false })
  {
    std::vector<double> bnd = coords;
    placeBoundary(e, bnd, keepMonotone);
    std::vector<double> ls = bnd, tutte = bnd;
    if (!e.solveFree(ls, &e.held, 1.0) || !e.solveFree(tutte, &e.held, 0.0))
    {
      continue;
    }
    const std::vector<std::int64_t> c1 = e.flipsPerChart(ls), c2 = e.flipsPerChart(tutte);
    for (std::int64_t v = 0; v < e.nv; ++v)
    {
      const auto& cv = e.cs.chartsOfVertex[v];
      if (cv.size() == 1 && c2[cv[0]] < c1[cv[0]])
      {
        for (int d = 0; d < 3; ++d)
        {
          ls[3 * v + d] = tutte[3 * v + d];
        }
      }
    }
    if (keepMonotone)
    {
      untangleCharts(e, ls, workLeft);
    }
    candidates.push_back(std::move(ls));
  }
  candidates.push_back(coords);
  return candidates;
}

/// Each candidate untangled locally where it still flips and relieved where it is valid;
/// `coords` becomes the one with the fewest flips and, between valid ones, the lowest mean
/// angle + area distortion.
void chooseCandidate(
  const Embedding& e, std::vector<std::vector<double>>& candidates, std::vector<double>& coords)
{
  std::int64_t bestFlips = -1;
  double bestScore = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k)
  {
    std::vector<double>& x = candidates[k];
    std::int64_t off2 = 0, flip2 = 0;
    e.check(x, off2, flip2);
    if (flip2 > 0)
    {
      untangle(e.mesh, e.cs, e.labels, x, 300);
      e.check(x, off2, flip2);
    }
    if (flip2 == 0)
    {
      relieveSqueezed(e.mesh, e.cs, e.labels, x, 5);
      e.check(x, off2, flip2);
    }
    double score = 0;
    if (flip2 == 0)
    {
      double am = 0, ax = 0, rm = 0, rx = 0;
      distortion(e.mesh, x, am, ax, rm, rx);
      score = am + rm;
    }
    if (bestFlips < 0 || flip2 < bestFlips || (flip2 == 0 && score < bestScore))
    {
      bestFlips = flip2;
      bestScore = score;
      coords = x;
    }
  }
}

/// The triangles of the same chart within `radius` edge rings of the seed triangles.
std::vector<char> growPatch(const Embedding& e, const std::vector<std::int64_t>& seeds, int radius)
{
  std::vector<char> inPatch(e.nt, 0);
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
        const std::int64_t n = e.mesh.adjacent[t][i];
        if (!inPatch[n] && e.cs.chartOfTriangle[n] == e.cs.chartOfTriangle[t])
        {
          inPatch[n] = 1;
          next.push_back(n);
        }
      }
    }
    frontier.swap(next);
  }
  return inPatch;
}

/// The barrier on patches: the triangles of the same chart within `radius` edge rings of
/// the seed triangles. Only vertices inside the chart whose whole fan is in the patch move,
/// so no triangle outside the patch changes. With `improve`, patches without a fold are
/// optimised too (the barrier's energy: conformal plus area distortion).
void patchBarrier(const Embedding& e, std::vector<double>& x,
  const std::vector<std::int64_t>& seeds, int radius, bool improve)
{
  const std::vector<char> inPatch = growPatch(e, seeds, radius);
  std::vector<std::vector<std::int64_t>> patchOfChart(e.nc);
  for (std::int64_t t = 0; t < e.nt; ++t)
  {
    if (inPatch[t])
    {
      patchOfChart[e.cs.chartOfTriangle[t]].push_back(t);
    }
  }
  std::vector<std::int64_t> local(e.nv, -1);
  for (int c = 0; c < e.nc; ++c)
  {
    if (patchOfChart[c].empty())
    {
      continue;
    }
    ChartPatch patch = makeChartPatch(e.mesh, e.cs.chartLabel[c], patchOfChart[c], x, local);
    std::vector<char> freeVertex(patch.verts.size(), 0);
    for (std::size_t i = 0; i < patch.verts.size(); ++i)
    {
      bool inside = !e.held[patch.verts[i]];
      for (std::int64_t t : e.mesh.fans[patch.verts[i]])
      {
        inside = inside && inPatch[t];
      }
      freeVertex[i] = inside;
    }
    const int steps =
      static_cast<int>(std::min(20000.0, 4e6 / (2.0 * static_cast<double>(patch.tris.size()))));
    untangleChart(patch.uv, patch.tris, patch.ref, freeVertex, 40, std::max(steps, 50), improve);
    storePatch(patch, x, local);
  }
}

/// Few flips left (at most 200): the barrier on patches of 2, 4, 8, 16 rings around them,
/// with a generous budget each, kept where it lowers the flips (and relieved where none is
/// left).
void barrierOnFlips(const Embedding& e, std::vector<double>& coords)
{
  for (int radius : { 2, 4, 8, 16 })
  {
    std::vector<std::int64_t> list;
    std::int64_t o = 0, f = 0;
    e.check(coords, o, f, &list);
    if (f == 0 || o > 0 || f > 200)
    {
      break;
    }
    std::vector<double> x = coords;
    patchBarrier(e, x, list, radius, false);
    std::int64_t o2 = 0, f2 = 0;
    e.check(x, o2, f2);
    if (o2 == 0 && f2 < f)
    {
      if (f2 == 0)
      {
        relieveSqueezed(e.mesh, e.cs, e.labels, x, 10, true);
        e.check(x, o2, f2);
      }
      coords.swap(x);
    }
  }
}

/// On a valid P0, nearly degenerate triangles (conformal distortion above 10) are optimised
/// by the barrier on patches of 3 rings around them; kept if P0 stays valid and the worst
/// conformal distortion drops.
void barrierOnDegenerate(const Embedding& e, std::vector<double>& coords)
{
  std::int64_t o = 0, f = 0;
  e.check(coords, o, f);
  std::vector<std::int64_t> bad;
  double worst = 0;
  for (std::int64_t t = 0; t < e.nt && o == 0 && f == 0; ++t)
  {
    const double c = conformalDistortion(e.mesh, coords, t);
    worst = std::max(worst, c);
    if (c > 10)
    {
      bad.push_back(t);
    }
  }
  if (bad.empty() || bad.size() >= static_cast<std::size_t>(e.nt / 10))
  {
    return;
  }
  std::vector<double> x = coords;
  patchBarrier(e, x, bad, 3, true);
  std::int64_t o2 = 0, f2 = 0;
  e.check(x, o2, f2);
  double worst2 = 0;
  for (std::int64_t t = 0; t < e.nt; ++t)
  {
    worst2 = std::max(worst2, conformalDistortion(e.mesh, x, t));
  }
  if (o2 == 0 && f2 == 0 && worst2 < worst)
  {
    coords.swap(x);
  }
}

/// Where the lattice solve flips triangles, the boundaries are placed again and the
/// interiors solved and untangled (candidateEmbeddings, chooseCandidate); the flips left are
/// untangled by the barrier on patches around them, and nearly degenerate triangles after.
void untangleEmbedding(Embedding& e, std::vector<double>& coords)
{
  e.held.assign(e.nv, 0);
  for (std::int64_t v = 0; v < e.nv; ++v)
  {
    e.held[v] = e.cs.chartsOfVertex[v].size() >= 2;
  }
  e.trisOfChart.assign(e.nc, {});
  for (std::int64_t t = 0; t < e.nt; ++t)
  {
    e.trisOfChart[e.cs.chartOfTriangle[t]].push_back(t);
  }
  std::vector<std::vector<double>> candidates = candidateEmbeddings(e, coords);
  chooseCandidate(e, candidates, coords);
  barrierOnFlips(e, coords);
  barrierOnDegenerate(e, coords);
}

/// A lattice solve without flips can still squeeze triangles: the relief is kept only if
/// it lowers the mean area distortion without raising the angles'.
void relieveValid(const Embedding& e, std::vector<double>& coords)
{
  std::vector<double> relieved = coords;
  relieveSqueezed(e.mesh, e.cs, e.labels, relieved, 5);
  std::int64_t o = 0, f = 0;
  e.check(relieved, o, f);
  double a0 = 0, a0x = 0, r0 = 0, r0x = 0, a1 = 0, a1x = 0, r1 = 0, r1x = 0;
  distortion(e.mesh, coords, a0, a0x, r0, r0x);
  distortion(e.mesh, relieved, a1, a1x, r1, r1x);
  if (o == 0 && f == 0 && a1 <= a0 && r1 < r0)
  {
    coords.swap(relieved);
  }
}

/// The flipped triangles (`flippedList`), as one issue per chart, and the off-plane ones.
void reportInvalid(
  const Embedding& e, const std::vector<std::int64_t>& flippedList, PolycubeResult& res)
{
  if (res.flippedTriangles > 0)
  {
    std::vector<int> perChart(e.nc, 0);
    for (std::int64_t t : flippedList)
    {
      ++perChart[e.cs.chartOfTriangle[t]];
    }
    for (int c = 0; c < e.nc; ++c)
    {
      if (perChart[c])
      {
        std::ostringstream why;
        why << perChart[c] << " triangles flip or degenerate on the polycube face";
        res.issues.push_back(embeddingIssue(c, e.cs.chartLabel[c], why.str()));
      }
    }
  }
  if (res.offPlaneTriangles > 0)
  {
    std::ostringstream why;
    why << res.offPlaneTriangles << " triangles are off their chart plane";
    res.issues.push_back(embeddingIssue(-1, -1, why.str()));
  }
}

/// The planes of P0 on the lattice: the continuous solve gives their positions, the edge
/// orders (chooseEdgeDirections) and facing orders their order, quantizePlanes their lattice
/// positions; the chart polygons' turning under the planes as quantized (the fallbacks of
/// quantizePlanes can change the directions) is checked, since a polygon that does not turn
/// once around cannot be simple. Returns false where the solve fails.
bool latticePlanes(
  const Embedding& e, PolycubeResult& res, double u, std::array<std::vector<long long>, 3>& q)
{
  std::array<std::vector<double>, 3> plane;
  if (!solveContinuous(e, res.coordinates, plane))
  {
    return false;
  }
  EdgeOrders eo = collectEdgeOrders(e, plane, res.issues);
  chooseEdgeDirections(e.mesh, e.cs, e.target, e.segs, eo.rs, true);
  q = quantizePlanes(e, plane, u, eo, res.issues);
  for (PlaneRelation& r : eo.rs.relations)
  {
    const long long dq = q[r.axis][r.hi] - q[r.axis][r.lo];
    r.orientation = dq > 0 ? 1 : (dq < 0 ? -1 : 0);
  }
  const std::vector<ChartIssue> turns =
    chooseEdgeDirections(e.mesh, e.cs, e.target, e.segs, eo.rs, false);
  res.issues.insert(res.issues.end(), turns.begin(), turns.end());
  return true;
}
}

void checkPolycube(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& coords, std::int64_t& offPlane, std::int64_t& flipped,
  std::vector<std::int64_t>* flippedList)
{
  chargeWork(static_cast<double>(mesh.tris.size()));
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
  if (progress)
  {
    progress(0.6, "charts and corners");
  }
  // The sparse solves of the positions, on the lattice and of the candidates' interiors.
  chargeWork(embeddingSolveWork * static_cast<double>(mesh.tris.size()));
  res.charts = analyzeCharts(mesh, labels);
  res.issues = res.charts.issues;
  Embedding e(mesh, labels, target, res.charts);

  // The planes: solved freely, then ordered and put on the lattice of spacing u, each
  // polycube edge keeping its direction and a length >= u.
  if (progress)
  {
    progress(0.65, "positions");
  }
  res.coordinates = target;
  const double u = params.latticeSpacing > 0 ? params.latticeSpacing : mesh.diagonal / 40.0;
  e.segs = extractSegments(mesh, res.charts);
  std::array<std::vector<long long>, 3> q;
  if (!latticePlanes(e, res, u, q))
  {
    res.fail(Status::Failed, "the position solve failed (singular system)");
    return res;
  }
  res.latticeSpacing = u;

  // The planes fixed at the lattice, the free coordinates solved again.
  if (progress)
  {
    progress(0.75, "positions on the lattice");
  }
  for (std::int64_t v = 0; v < e.nv; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      if (e.vertexGroup[d][v] >= 0)
      {
        res.coordinates[3 * v + d] = static_cast<double>(q[d][e.vertexGroup[d][v]]) * u;
      }
    }
  }
  if (!e.solveFree(res.coordinates, nullptr, 1.0))
  {
    res.fail(Status::Failed, "the position solve on the lattice failed (singular system)");
    return res;
  }
  std::vector<std::int64_t> flippedList;
  e.check(res.coordinates, res.offPlaneTriangles, res.flippedTriangles, &flippedList);

  if (res.flippedTriangles > 0)
  {
    res.untangled = true;
    if (progress)
    {
      progress(0.85, "untangling");
    }
    untangleEmbedding(e, res.coordinates);
    flippedList.clear();
    e.check(res.coordinates, res.offPlaneTriangles, res.flippedTriangles, &flippedList);
  }
  else if (res.offPlaneTriangles == 0)
  {
    relieveValid(e, res.coordinates);
  }
  reportInvalid(e, flippedList, res);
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

void reduceMapDistortion(const PolycubeMesh& mesh, PolycubeResult& res,
  const PolycubeParams& params, const ProgressFunction& progress)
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
  // already, the mostly conformal energy trades area for angles. Where it does, the area
  // weight is raised (5x, then 25x) and the reduction run again from the same start.
  //
  // A map that squeezes whole parts of the surface (mean area distortion above 100: thin
  // parts that get a few lattice cells, so that their quads no longer follow M0 and the hexes
  // miss part of the shell's volume) needs the opposite trade: areas first. There
  // params.squeezedAreaWeight is tried first, with 3x the Newton steps, and kept where it
  // lowers the mean area distortion at least tenfold and leaves no angle distortion above 30
  // (where quads can fold, as in computePolycube's cube rule), even though the mean angle
  // distortion rises. A stronger weight covers the squeezed parts with quads of the same size
  // as the rest (the shell's volume), a weaker one keeps the quads squarer.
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
    pollAbort();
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
        return; // the run at the given weight could not move: no retry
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
  RelationSet rs = votedRelations(mesh, cs, target, segs);
  std::vector<ChartIssue> all =
    chooseEdgeDirections(mesh, cs, target, segs, rs, false, describe, totalError);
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

namespace
{
/// A failed result where the given labeling has not one label in 0..5 per triangle.
bool badUserLabels(
  const std::vector<int>& userLabels, std::size_t numberOfTriangles, PolycubeResult& r)
{
  if (userLabels.size() != numberOfTriangles)
  {
    r.fail(Status::InvalidInput, "the given labeling has not one label per triangle");
    return true;
  }
  for (int l : userLabels)
  {
    if (l < 0 || l > 5)
    {
      r.fail(Status::InvalidInput, "a given label is outside 0..5 (+X,-X,+Y,-Y,+Z,-Z)");
      return true;
    }
  }
  return false;
}

/// The automatic labeling that follows the shape: the given settings first; where they give
/// no valid polycube, a few variations (stronger compactness, more deformation) are tried,
/// and the first valid result, else the one with the fewest problems, is kept. `have` says
/// whether any attempt gave a result that is ok().
PolycubeResult shapeFollowingMap(const PolycubeMesh& mesh, const PolycubeParams& params,
  const ProgressFunction& progress, bool& have)
{
  std::vector<PolycubeParams> attempts(1, params);
  for (int k = 1; k <= params.automaticRetries; ++k)
  {
    pollAbort();
    PolycubeParams q = params;
    q.compactness = params.compactness * (k % 2 ? 3.0 : 0.5) * (1 + k / 2);
    q.deformationIterations = params.deformationIterations + 4 * ((k + 1) / 2);
    attempts.push_back(q);
  }
  const auto badness = [](const PolycubeResult& x)
  {
    return static_cast<double>(x.flippedTriangles + x.offPlaneTriangles) +
      1000.0 * static_cast<double>(x.charts.issues.size());
  };
  PolycubeResult best;
  have = false;
  bool stopped = false;
  for (const PolycubeParams& q : attempts)
  {
    std::vector<double> d;
    PolycubeResult r;
    try
    {
      std::vector<int> l = computeLabeling(mesh, q, d, progress);
      // The retries get a smaller relabeling budget: they rarely need many embeddings.
      r = embedWithRelabeling(mesh, l, d, q, &q == &attempts[0] ? 20 : 6, progress);
    }
    catch (const WorkBudgetSpent&)
    {
      stopped = true;
      break;
    }
    stopped = r.budgetSpent;
    if (!r.ok())
    {
      if (!have)
      {
        best = std::move(r);
      }
      continue;
    }
    if (!have || !best.ok() || badness(r) < badness(best))
    {
      r.deformed = std::move(d);
      best = std::move(r);
      have = true;
    }
    if (best.valid || stopped)
    {
      break;
    }
  }
  best.budgetSpent = stopped;
  return best;
}

/// Where the budget was spent before any labeling was embedded: the input's nearest-axis
/// labeling, its charts and issues, P0 at M0's positions, not valid.
PolycubeResult stoppedResult(const PolycubeMesh& mesh)
{
  const WorkBudget report(0.0, true);
  PolycubeResult r;
  r.labels.resize(mesh.tris.size());
  for (std::size_t t = 0; t < mesh.tris.size(); ++t)
  {
    double n[3];
    triangleNormal(mesh.xyz, mesh.tris[t], n);
    r.labels[t] = nearestLabel(n);
  }
  r.charts = analyzeCharts(mesh, r.labels);
  r.issues = r.charts.issues;
  r.coordinates = mesh.xyz;
  r.deformed = mesh.xyz;
  r.valid = false;
  r.budgetSpent = true;
  return r;
}

/// The cube fallback of automaticMap (genus 0): where the shape-following map `best` is not
/// valid or was untangled, the cube map, kept as automaticMap says. Returns true where `best`
/// has had its distortion reduced already.
bool cubeFallback(const PolycubeMesh& mesh, const PolycubeParams& params,
  const ProgressFunction& progress, bool have, PolycubeResult& best)
{
  const std::int64_t euler =
    mesh.numberOfPoints - static_cast<std::int64_t>(mesh.tris.size()) / 2;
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
    // A cube that squeezes whole parts of the surface (mean area distortion above 1000: the
    // quad mesh then misses them) loses to a valid shape-following map whose distortion
    // reduction brings its mean area distortion below a hundredth of the cube's: the
    // comparison above, made without the reduction, sees only the shape map's nearly
    // degenerate triangles, which the reduction removes.
    if (better && best.valid && r.areaDistortionMean > 1000)
    {
      PolycubeResult reduced = best;
      {
        const WorkBudget reduction(0.0, true); // bounded by its iteration count
        reduceMapDistortion(mesh, reduced, params, progress);
      }
      if (reduced.valid && 100 * reduced.areaDistortionMean < r.areaDistortionMean)
      {
        // Reduced already: the second reduction (automaticMap's) finds nothing to lower.
        best = std::move(reduced);
        return true;
      }
    }
    if (better)
    {
      r.deformed = std::move(d);
      const bool stopped = best.budgetSpent;
      best = std::move(r);
      best.budgetSpent = stopped;
    }
  }
  return false;
}

/// The automatic map. A genus-0 surface always has a valid polycube: one cube. Where the
/// labelings that follow the shape fail, the six faces of a cube are taken from the surface
/// flowed to a sphere. A shape-following map that is valid only after the untangling can be
/// much more distorted than the cube; then the cube is computed too and kept if both its mean
/// angle and mean area distortion are lower, or if the shape-following map has nearly
/// degenerate triangles (angle distortion above 30, where the quad mesh can fold) and the
/// cube's worst is lower. The map returned has its distortion reduced.
PolycubeResult automaticMap(const PolycubeMesh& mesh, std::size_t numberOfTriangles,
  const PolycubeParams& params, const ProgressFunction& progress)
{
  const double units = params.workPerTriangle *
    std::max(static_cast<double>(numberOfTriangles), workMinimumTriangles);
  const WorkBudget total(units);
  bool have = false;
  PolycubeResult best;
  {
    // A quarter is kept for the cube where there can be one (genus 0).
    const std::int64_t euler =
      mesh.numberOfPoints - static_cast<std::int64_t>(numberOfTriangles) / 2;
    const WorkBudget shapes(params.cubeFallback && euler == 2 ? 0.75 * units : units);
    best = shapeFollowingMap(mesh, params, progress, have);
  }
  const bool stopped = best.budgetSpent;
  bool reduced = false;
  try
  {
    reduced = cubeFallback(mesh, params, progress, have, best);
  }
  catch (const WorkBudgetSpent&)
  {
    best.budgetSpent = true;
  }
  best.budgetSpent = best.budgetSpent || stopped;
  if (best.ok() && best.labels.empty())
  {
    best = stoppedResult(mesh);
  }
  best.work = total.spent();
  best.workBudget = units;
  if (best.budgetSpent && !best.valid)
  {
    std::ostringstream why;
    why << "the search stopped at its work budget (" << params.workPerTriangle
        << " units per triangle, " << units << " in all) without a valid polycube";
    best.issues.push_back(embeddingIssue(-1, -1, why.str()));
  }
  if (!reduced)
  {
    const WorkBudget reduction(0.0, true); // bounded by its iteration count
    reduceMapDistortion(mesh, best, params, progress);
  }
  return best;
}

}

PolycubeResult computePolycube(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const PolycubeParams& params, const std::vector<int>* userLabels,
  const ProgressFunction& progress)
{
  PolycubeMesh mesh;
  Result b = mesh.build(xyz, tris);
  if (!b.ok())
  {
    PolycubeResult r;
    r.fail(b.status, b.message);
    return r;
  }
  if (!userLabels)
  {
    return automaticMap(mesh, tris.size(), params, progress);
  }
  PolycubeResult r;
  if (badUserLabels(*userLabels, tris.size(), r))
  {
    return r;
  }
  std::vector<double> deformed = xyz;
  r = computeEmbedding(mesh, *userLabels, deformed, params, progress);
  r.deformed = std::move(deformed);
  reduceMapDistortion(mesh, r, params, progress);
  return r;
}
}
