// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "quadmesh/QuadSmoothing.h"
#include "common/Abort.h"
#include "common/Vector3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace hexshell
{
namespace
{
// Two unit vectors t1, t2 that complete n to an orthonormal frame (vtkMath::Perpendiculars
// with theta = 0): n's components are taken from its largest one, so nothing divides by 0.
void perpendiculars(const double n[3], double t1[3], double t2[3])
{
  const double sq0 = n[0] * n[0], sq1 = n[1] * n[1], sq2 = n[2] * n[2];
  const double r = std::sqrt(sq0 + sq1 + sq2);
  int i0 = 2, i1 = 0, i2 = 1;
  if (sq0 > sq1 && sq0 > sq2)
  {
    i0 = 0;
    i1 = 1;
    i2 = 2;
  }
  else if (sq1 > sq2)
  {
    i0 = 1;
    i1 = 2;
    i2 = 0;
  }
  const double a = n[i0] / r, b = n[i1] / r, c = n[i2] / r;
  const double tmp = std::sqrt(a * a + c * c);
  t1[i0] = c / tmp;
  t1[i1] = 0;
  t1[i2] = -a / tmp;
  t2[i0] = -a * b / tmp;
  t2[i1] = tmp;
  t2[i2] = -b * c / tmp;
}

// Squared distance from p to triangle abc, the closest point q and (if asked) its barycentric
// coordinates (Ericson, Real-Time Collision Detection, 5.1.5).
double closestOnTriangle(const double p[3], const double a[3], const double b[3], const double c[3],
  double q[3], double* bary = nullptr)
{
  double ab[3], ac[3], ap[3];
  for (int d = 0; d < 3; ++d)
  {
    ab[d] = b[d] - a[d];
    ac[d] = c[d] - a[d];
    ap[d] = p[d] - a[d];
  }
  auto set = [&](double u, double v, double w)
  {
    for (int d = 0; d < 3; ++d)
    {
      q[d] = u * a[d] + v * b[d] + w * c[d];
    }
    if (bary)
    {
      bary[0] = u;
      bary[1] = v;
      bary[2] = w;
    }
    return distance2(p, q);
  };
  const double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return set(1, 0, 0);
  }
  double bp[3], cpv[3];
  for (int d = 0; d < 3; ++d)
  {
    bp[d] = p[d] - b[d];
    cpv[d] = p[d] - c[d];
  }
  const double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return set(0, 1, 0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double v = d1 / (d1 - d3);
    return set(1 - v, v, 0);
  }
  const double d5 = dot3(ab, cpv), d6 = dot3(ac, cpv);
  if (d6 >= 0 && d5 <= d6)
  {
    return set(0, 0, 1);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double w = d2 / (d2 - d6);
    return set(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return set(0, 1 - w, w);
  }
  const double den = 1.0 / (va + vb + vc);
  const double v = vb * den, w = vc * den;
  return set(1 - v - w, v, w);
}
}

double quadScaledJacobian(const double* p[4])
{
  double e[4][3], len[4];
  for (int k = 0; k < 4; ++k)
  {
    for (int d = 0; d < 3; ++d)
    {
      e[k][d] = p[(k + 1) % 4][d] - p[k][d];
    }
    len[k] = norm3(e[k]);
    if (len[k] <= 1e-300)
    {
      return 0.0;
    }
  }
  double a0[3], a1[3], n[3];
  for (int d = 0; d < 3; ++d)
  {
    a0[d] = e[0][d] - e[2][d];
    a1[d] = e[1][d] - e[3][d];
  }
  cross3(a0, a1, n);
  if (normalize3(n) <= 0)
  {
    return 0.0;
  }
  double m = 1e300;
  for (int k = 0; k < 4; ++k)
  {
    double c[3];
    cross3(e[(k + 3) % 4], e[k], c);
    m = std::min(m, dot3(n, c) / (len[k] * len[(k + 3) % 4]));
  }
  return m;
}

namespace
{
// The cells around each of the n vertices, as compressed rows: cells off[v] .. off[v + 1] - 1 of
// adj, in increasing order.
template <typename Cells>
void cellsAroundVertices(std::int64_t n, const Cells& cells, std::vector<std::int64_t>& off,
  std::vector<std::int64_t>& adj)
{
  const std::int64_t nc = static_cast<std::int64_t>(cells.size());
  off.assign(n + 1, 0);
  adj.resize(std::tuple_size<typename Cells::value_type>::value * cells.size());
  for (const auto& cell : cells)
  {
    for (auto v : cell)
    {
      ++off[v + 1];
    }
  }
  for (std::int64_t v = 0; v < n; ++v)
  {
    off[v + 1] += off[v];
  }
  std::vector<std::int64_t> fill(off.begin(), off.end() - 1);
  for (std::int64_t c = 0; c < nc; ++c)
  {
    for (auto v : cells[c])
    {
      adj[fill[v]++] = c;
    }
  }
}

struct CornerTerm
{
  std::int64_t c, next, prev; // corner vertex and its neighbours in the quad
  const double* n;            // M0's normal at the corner vertex
};

struct TangentEnergy;

// The quad mesh on M0 with what its optimisation needs: vertex -> quads, the neighbours of
// each vertex (all, and those along a polycube edge), M0's vertex -> triangles for the
// closest-point walk, M0's smooth normal at every quad vertex, and a colouring of the
// vertices such that no two of one colour share a quad (a colour's moves read and write
// disjoint data, so they run in parallel and the result does not depend on the threads).
class QuadSurface
{
public:
  QuadSurface(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
    PolycubeQuadResult& res, const ParallelFor& parallelFor)
    : xyz_(xyz)
    , tris_(tris)
    , res_(res)
    , parallelFor_(parallelFor)
  {
    nv_ = static_cast<std::int64_t>(res.points.size() / 3);
    nq_ = static_cast<std::int64_t>(res.quads.size());
    x_ = res.points.data();
    buildQuadAdjacency();
    buildEdges();
    buildTriangleAdjacency();
    buildNormals();
    buildColours();
  }

  std::int64_t numberOfVertices() const { return nv_; }
  std::int64_t numberOfQuads() const { return nq_; }

  /// A polycube corner (three or more charts meet at the vertex).
  bool isCorner(std::int64_t v) const { return !feature_[v].empty() && feature_[v].size() != 2; }

  /// Quality of quad q: the smaller of Verdict's quad scaled Jacobian and the corners'
  /// scaled Jacobians around M0's normal at each corner. The hex sweep leaves M0 along the
  /// harmonic gradient, which is close to that normal, so a quad corner whose edges turn the
  /// wrong way around it (a quad bent over a crease or a tight fold) would give an inverted
  /// hex even where Verdict's measure, taken around the quad's own centre normal, is positive.
  double quality(std::int64_t q) const
  {
    const double* p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = x_ + 3 * res_.quads[q][k];
    }
    double m = quadScaledJacobian(p);
    for (int k = 0; k < 4; ++k)
    {
      double e0[3], e1[3], c[3];
      for (int d = 0; d < 3; ++d)
      {
        e0[d] = p[k][d] - p[(k + 3) % 4][d];
        e1[d] = p[(k + 1) % 4][d] - p[k][d];
      }
      const double l = norm3(e0) * norm3(e1);
      if (l <= 1e-300)
      {
        return 0.0;
      }
      cross3(e0, e1, c);
      m = std::min(m, dot3(c, &qNormal_[3 * res_.quads[q][k]]) / l);
    }
    return m;
  }

  /// Smallest and summed quality of the quads around v.
  double local(std::int64_t v, double& sum, double* verdictMin = nullptr) const
  {
    double m = 1e300;
    sum = 0;
    if (verdictMin)
    {
      *verdictMin = 1e300;
    }
    for (std::int64_t i = qOff_[v]; i < qOff_[v + 1]; ++i)
    {
      const double q = quality(qAdj_[i]);
      m = std::min(m, q);
      sum += q;
      if (verdictMin)
      {
        *verdictMin = std::min(*verdictMin, verdict(qAdj_[i]));
      }
    }
    return m;
  }

  /// Verdict's quad scaled Jacobian of quad q (vtkMeshQuality's).
  double verdict(std::int64_t q) const
  {
    const double* p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = x_ + 3 * res_.quads[q][k];
    }
    return quadScaledJacobian(p);
  }

  /// Quality of every quad (threaded); returns the smallest Verdict quad scaled Jacobian.
  double qualities(std::vector<double>& out) const
  {
    out.resize(nq_);
    std::vector<double> v(nq_);
    runParallel(parallelFor_, nq_,
      [&](std::int64_t b, std::int64_t e)
      {
        for (std::int64_t q = b; q < e; ++q)
        {
          out[q] = quality(q);
          v[q] = verdict(q);
        }
      });
    return nq_ ? *std::min_element(v.begin(), v.end()) : 1.0;
  }

  /// Runs f(v) over the vertices for which `pick(v)` holds, colour by colour.
  template <typename Pick, typename F>
  void forEachByColour(const Pick& pick, const F& f) const
  {
    for (const auto& g : groups_)
    {
      runParallel(parallelFor_, static_cast<std::int64_t>(g.size()),
        [&](std::int64_t b, std::int64_t e)
        {
          for (std::int64_t i = b; i < e; ++i)
          {
            if (pick(g[i]))
            {
              f(g[i]);
            }
          }
        });
    }
  }

  /// Greedy smoothing move of v (see QuadSmoothing.h); returns true if kept.
  bool smoothVertex(std::int64_t v, bool fixCorners)
  {
    const std::vector<std::int64_t>* nb = nullptr;
    if (feature_[v].empty())
    {
      nb = &all_[v];
    }
    else if (feature_[v].size() == 2)
    {
      nb = &feature_[v];
    }
    else if (!fixCorners)
    {
      nb = &all_[v]; // a polycube corner: toward all its neighbours
    }
    else
    {
      return false; // a polycube corner stays where h^-1 put it
    }
    double c[3] = { 0, 0, 0 };
    for (auto w : *nb)
    {
      for (int d = 0; d < 3; ++d)
      {
        c[d] += x_[3 * w + d] / static_cast<double>(nb->size());
      }
    }
    LocalQuality before;
    before.min = local(v, before.sum, &before.verdict);
    before.chord = localChord(v);
    const Saved old = save(v);
    moveTo(v, c);
    if (!accepted(v, before, true))
    {
      restore(v, old);
      return false;
    }
    return true;
  }

  /// The quality down to which a move may lower a quad of v's to raise the sum over v's quads
  /// (see QuadSmoothingParams::tradeFloor); +inf (the default) allows no such trade.
  void setTradeFloor(double quality, double verdict)
  {
    tradeFloor_ = quality;
    verdictFloor_ = verdict;
  }

  /// One untangling step of v: minimises over v's tangent plane the untangling and shape
  /// energy of the quad corners around v (see untangleOnSurface), then projects onto M0 and
  /// keeps the move if the energy dropped (and, with keepMinimum, under the smoothing's rule:
  /// the local minimum quality and the local minimum Verdict scaled Jacobian do not drop, and
  /// one of them or the local sum rises). Returns true if v moved.
  bool untangleVertex(std::int64_t v, bool fixCorners, double epsilon, bool keepMinimum = false);

  /// Positions, triangles and normals of all vertices (to keep the best state seen).
  void snapshot(std::vector<double>& out) const
  {
    out.resize(7 * nv_);
    for (std::int64_t v = 0; v < nv_; ++v)
    {
      std::copy(x_ + 3 * v, x_ + 3 * v + 3, &out[7 * v]);
      std::copy(&qNormal_[3 * v], &qNormal_[3 * v] + 3, &out[7 * v + 3]);
      out[7 * v + 6] = static_cast<double>(res_.vertexTriangle[v]);
    }
  }
  void restoreSnapshot(const std::vector<double>& in)
  {
    for (std::int64_t v = 0; v < nv_; ++v)
    {
      std::copy(&in[7 * v], &in[7 * v] + 3, x_ + 3 * v);
      std::copy(&in[7 * v + 3], &in[7 * v] + 6, &qNormal_[3 * v]);
      res_.vertexTriangle[v] = static_cast<std::int64_t>(in[7 * v + 6]);
    }
  }

private:
  struct Saved
  {
    double x[3];
    double n[3];
    std::int64_t triangle;
  };
  struct LocalQuality
  {
    double min = 0, sum = 0, verdict = 0, chord = 0;
  };
  // The smoothing's rule for v's new position against `before`: the local minimum of the
  // quality and of Verdict's measure do not fall, and one of them or the local sum rises; or,
  // with a trade floor, the local sum rises, neither minimum falls below the smaller of its
  // value before and the floor (so no quad falls below the floor unless it was lower already,
  // and then it does not fall further) and the chord volume of v's quads does not grow (a
  // trade must not make the hexes' faces miss more of the curved M0: that volume error is
  // what the mesher refines the lattice for).
  // The centroid move (`centroid`) asks the local minimum not to fall at all and counts a rise
  // of Verdict's minimum alone as no gain; the untangling step allows for rounding in both.
  bool accepted(std::int64_t v, const LocalQuality& before, bool centroid = false) const
  {
    double sumAfter, verdictAfter;
    const double minAfter = local(v, sumAfter, &verdictAfter);
    const bool kept = centroid
      ? minAfter >= before.min && verdictAfter >= before.verdict - 1e-12 &&
        (minAfter > before.min + 1e-12 || sumAfter > before.sum)
      : minAfter >= before.min - 1e-12 && verdictAfter >= before.verdict - 1e-12 &&
        (minAfter > before.min + 1e-12 || verdictAfter > before.verdict + 1e-12 ||
          sumAfter > before.sum);
    if (kept || !(tradeFloor_ < 1))
    {
      return kept; // without a trade floor, the max-min rule alone
    }
    return sumAfter > before.sum + 1e-12 &&
      minAfter >= std::min(before.min, tradeFloor_) - 1e-12 &&
      verdictAfter >= std::min(before.verdict, verdictFloor_) - 1e-12 &&
      localChord(v) <= before.chord * (1 + 1e-12);
  }
  // The chord volume of quad q: its area times the depth of its bilinear centre c under M0,
  // estimated from M0's normals n_k at the corners x_k as |sum_k n_k . (x_k - c)| / 8 (exact
  // to second order: on a sphere it is the centre's distance to the sphere). It is what the
  // hexes' faces miss of the curved boundary, the volume error the lattice is refined for.
  double chord(std::int64_t q) const
  {
    const double* p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = x_ + 3 * res_.quads[q][k];
    }
    double c[3], d0[3], d1[3], n[3];
    for (int d = 0; d < 3; ++d)
    {
      c[d] = 0.25 * (p[0][d] + p[1][d] + p[2][d] + p[3][d]);
      d0[d] = p[2][d] - p[0][d];
      d1[d] = p[3][d] - p[1][d];
    }
    cross3(d0, d1, n);
    double depth = 0;
    for (int k = 0; k < 4; ++k)
    {
      const double* nk = &qNormal_[3 * res_.quads[q][k]];
      depth += nk[0] * (p[k][0] - c[0]) + nk[1] * (p[k][1] - c[1]) + nk[2] * (p[k][2] - c[2]);
    }
    return 0.5 * norm3(n) * std::fabs(depth) / 8;
  }
  // Summed chord volume of the quads around v.
  double localChord(std::int64_t v) const
  {
    double sum = 0;
    for (std::int64_t i = qOff_[v]; i < qOff_[v + 1]; ++i)
    {
      sum += chord(qAdj_[i]);
    }
    return sum;
  }
  double tradeFloor_ = std::numeric_limits<double>::infinity();
  double verdictFloor_ = std::numeric_limits<double>::infinity();
  // The corner terms of the quads around v: the corner at v and its two neighbours' corners.
  std::vector<CornerTerm> cornerTerms(std::int64_t v) const;
  // Mean squared length of v's edges.
  double meanSquaredEdge(std::int64_t v) const;
  // Projects v's displacement st onto M0 and keeps it if the energy drops below e0 (and, with
  // `before`, under the smoothing's rule), else halves it, up to four times.
  bool keepProjected(std::int64_t v, const Saved& start, const TangentEnergy& energy, double e0,
    double st[2], const LocalQuality* before);
  Saved save(std::int64_t v) const
  {
    Saved s;
    std::copy(x_ + 3 * v, x_ + 3 * v + 3, s.x);
    std::copy(&qNormal_[3 * v], &qNormal_[3 * v] + 3, s.n);
    s.triangle = res_.vertexTriangle[v];
    return s;
  }
  void restore(std::int64_t v, const Saved& s)
  {
    std::copy(s.x, s.x + 3, x_ + 3 * v);
    std::copy(s.n, s.n + 3, &qNormal_[3 * v]);
    res_.vertexTriangle[v] = s.triangle;
  }
  // Moves v to the closest point of M0 to c (near v's triangle) and updates its normal.
  void moveTo(std::int64_t v, const double c[3])
  {
    double cp[3];
    res_.vertexTriangle[v] = project(c, res_.vertexTriangle[v], cp);
    std::copy(cp, cp + 3, x_ + 3 * v);
    updateNormal(v);
  }

  // Closest point of M0 to c near triangle `start`: the best over the triangles that share a
  // vertex with the current best, repeated while the best changes (a walk over M0).
  std::int64_t project(const double c[3], std::int64_t start, double cp[3]) const
  {
    const auto& xyz = xyz_;
    const auto& tris = tris_;
    std::int64_t best = start;
    double bestD2 = closestOnTriangle(
      c, &xyz[3 * tris[start][0]], &xyz[3 * tris[start][1]], &xyz[3 * tris[start][2]], cp);
    for (int step = 0; step < 64; ++step)
    {
      const std::int64_t from = best;
      for (auto p : tris[from])
      {
        for (std::int64_t i = tOff_[p]; i < tOff_[p + 1]; ++i)
        {
          const std::int64_t t = tAdj_[i];
          double q[3];
          const double d2 = closestOnTriangle(
            c, &xyz[3 * tris[t][0]], &xyz[3 * tris[t][1]], &xyz[3 * tris[t][2]], q);
          if (d2 < bestD2)
          {
            bestD2 = d2;
            best = t;
            std::copy(q, q + 3, cp);
          }
        }
      }
      if (best == from)
      {
        break;
      }
    }
    return best;
  }

  // M0's smooth normal (area-weighted vertex normals interpolated in v's triangle).
  void updateNormal(std::int64_t v)
  {
    const auto& t = tris_[res_.vertexTriangle[v]];
    double cp[3], bc[3];
    closestOnTriangle(x_ + 3 * v, &xyz_[3 * t[0]], &xyz_[3 * t[1]], &xyz_[3 * t[2]], cp, bc);
    double* n = &qNormal_[3 * v];
    for (int d = 0; d < 3; ++d)
    {
      n[d] = bc[0] * m0Normal_[3 * t[0] + d] + bc[1] * m0Normal_[3 * t[1] + d] +
        bc[2] * m0Normal_[3 * t[2] + d];
    }
    normalize3(n);
  }

  void buildQuadAdjacency() { cellsAroundVertices(nv_, res_.quads, qOff_, qAdj_); }

  // Mesh edges with the charts of their two quads: an edge between two charts is on a
  // polycube edge.
  void buildEdges()
  {
    struct E
    {
      std::int64_t a, b, chart;
    };
    std::vector<E> edges;
    edges.reserve(4 * nq_);
    for (std::int64_t q = 0; q < nq_; ++q)
    {
      for (int k = 0; k < 4; ++k)
      {
        const std::int64_t a = res_.quads[q][k], b = res_.quads[q][(k + 1) % 4];
        edges.push_back({ std::min(a, b), std::max(a, b), res_.quadChart[q] });
      }
    }
    std::sort(edges.begin(), edges.end(),
      [](const E& x, const E& y)
      { return std::tie(x.a, x.b, x.chart) < std::tie(y.a, y.b, y.chart); });
    all_.assign(nv_, {});
    feature_.assign(nv_, {});
    for (std::size_t e = 0; e + 1 < edges.size(); e += 2)
    {
      const bool f = edges[e].chart != edges[e + 1].chart;
      all_[edges[e].a].push_back(edges[e].b);
      all_[edges[e].b].push_back(edges[e].a);
      if (f)
      {
        feature_[edges[e].a].push_back(edges[e].b);
        feature_[edges[e].b].push_back(edges[e].a);
      }
    }
  }

  void buildTriangleAdjacency()
  {
    cellsAroundVertices(static_cast<std::int64_t>(xyz_.size() / 3), tris_, tOff_, tAdj_);
  }

  void buildNormals()
  {
    const std::int64_t np = static_cast<std::int64_t>(xyz_.size() / 3);
    m0Normal_.assign(3 * np, 0.0);
    for (const auto& t : tris_)
    {
      const double* a = &xyz_[3 * t[0]];
      const double* b = &xyz_[3 * t[1]];
      const double* c = &xyz_[3 * t[2]];
      const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      double n[3];
      cross3(u, w, n);
      for (auto p : t)
      {
        for (int d = 0; d < 3; ++d)
        {
          m0Normal_[3 * p + d] += n[d];
        }
      }
    }
    for (std::int64_t p = 0; p < np; ++p)
    {
      normalize3(&m0Normal_[3 * p]);
    }
    qNormal_.assign(3 * nv_, 0.0);
    for (std::int64_t v = 0; v < nv_; ++v)
    {
      updateNormal(v);
    }
  }

  void buildColours()
  {
    std::vector<int> colour(nv_, -1);
    std::vector<char> used;
    for (std::int64_t v = 0; v < nv_; ++v)
    {
      used.assign(groups_.size() + 1, 0);
      for (std::int64_t i = qOff_[v]; i < qOff_[v + 1]; ++i)
      {
        for (auto w : res_.quads[qAdj_[i]])
        {
          if (colour[w] >= 0)
          {
            used[colour[w]] = 1;
          }
        }
      }
      int c = 0;
      while (used[c])
      {
        ++c;
      }
      colour[v] = c;
      if (c == static_cast<int>(groups_.size()))
      {
        groups_.emplace_back();
      }
      groups_[c].push_back(v);
    }
  }

  const std::vector<double>& xyz_;
  const std::vector<Triangle>& tris_;
  PolycubeQuadResult& res_;
  const ParallelFor& parallelFor_;
  std::int64_t nv_ = 0, nq_ = 0;
  double* x_ = nullptr;
  std::vector<std::int64_t> qOff_, qAdj_, tOff_, tAdj_;
  std::vector<std::vector<std::int64_t>> all_, feature_, groups_;
  std::vector<double> m0Normal_, qNormal_;
};

// The untangling energy of the quad corners around v, at v's trial position y (the other
// vertices where they are): for each corner with edges a (to the next vertex) and b (to the
// previous one) and M0's normal N at the corner vertex, with sigma = (a x b).N / L2 and
// nrm = (|a|^2 + |b|^2) / L2 (L2: v's mean squared edge length), the term
// nrm / (2 h(sigma)), h(sigma) = (sigma + sqrt(sigma^2 + 4 delta^2)) / 2 (Escobar et al.
// 2003, "Simultaneous untangling and smoothing of tetrahedral meshes", for the corner's
// condition number: 1 for a square corner, +inf as the corner folds when delta = 0). Also the
// gradient with respect to y (3 doubles), if asked.
double cornerEnergy(const std::vector<CornerTerm>& terms, std::int64_t v, const double* y,
  const double* x, double invL2, double delta2, double* grad, double* minSigma)
{
  double e = 0;
  if (grad)
  {
    grad[0] = grad[1] = grad[2] = 0;
  }
  if (minSigma)
  {
    *minSigma = 1e300;
  }
  for (const CornerTerm& t : terms)
  {
    const double* pc = t.c == v ? y : x + 3 * t.c;
    const double* pn = t.next == v ? y : x + 3 * t.next;
    const double* pp = t.prev == v ? y : x + 3 * t.prev;
    double a[3], b[3], axb[3];
    for (int d = 0; d < 3; ++d)
    {
      a[d] = pn[d] - pc[d];
      b[d] = pp[d] - pc[d];
    }
    cross3(a, b, axb);
    const double sigma = dot3(axb, t.n) * invL2;
    const double nrm = (dot3(a, a) + dot3(b, b)) * invL2;
    if (minSigma)
    {
      *minSigma = std::min(*minSigma, sigma);
    }
    const double root = std::sqrt(sigma * sigma + 4 * delta2);
    const double h = 0.5 * (sigma + root);
    if (!(h > 1e-300))
    {
      return std::numeric_limits<double>::infinity();
    }
    e += nrm / (2 * h);
    if (grad)
    {
      // d(term) = dnrm / (2h) - nrm h' dsigma / (2 h^2), h' = h / root.
      const double cn = 1.0 / (2 * h) * invL2;
      const double cs = -nrm / (2 * h * root) * invL2;
      double gs[3], gn[3];
      if (t.next == v)
      {
        cross3(b, t.n, gs); // d((a x b).N)/d(next) = b x N
        for (int d = 0; d < 3; ++d)
        {
          gn[d] = 2 * a[d];
        }
      }
      else if (t.prev == v)
      {
        cross3(t.n, a, gs); // d((a x b).N)/d(prev) = N x a
        for (int d = 0; d < 3; ++d)
        {
          gn[d] = 2 * b[d];
        }
      }
      else
      {
        double g1[3], g2[3];
        cross3(b, t.n, g1);
        cross3(t.n, a, g2);
        for (int d = 0; d < 3; ++d)
        {
          gs[d] = -g1[d] - g2[d];
          gn[d] = -2 * a[d] - 2 * b[d];
        }
      }
      for (int d = 0; d < 3; ++d)
      {
        grad[d] += cn * gn[d] + cs * gs[d];
      }
    }
  }
  return e;
}

std::vector<CornerTerm> QuadSurface::cornerTerms(std::int64_t v) const
{
  std::vector<CornerTerm> terms;
  terms.reserve(3 * (qOff_[v + 1] - qOff_[v]));
  for (std::int64_t i = qOff_[v]; i < qOff_[v + 1]; ++i)
  {
    const auto& q = res_.quads[qAdj_[i]];
    int j = 0;
    while (q[j] != v)
    {
      ++j;
    }
    for (int k : { j + 3, j, j + 1 })
    {
      const std::int64_t c = q[k % 4];
      terms.push_back({ c, q[(k + 1) % 4], q[(k + 3) % 4], &qNormal_[3 * c] });
    }
  }
  return terms;
}

double QuadSurface::meanSquaredEdge(std::int64_t v) const
{
  double l2 = 0;
  for (auto w : all_[v])
  {
    l2 += distance2(x_ + 3 * v, x_ + 3 * w);
  }
  l2 /= static_cast<double>(std::max<std::size_t>(1, all_[v].size()));
  return l2;
}

// The corner energy of v's corner terms as a function of v's displacement st in its tangent
// plane (t1, t2) from `origin`, with its gradient in that plane.
struct TangentEnergy
{
  const std::vector<CornerTerm>& terms;
  std::int64_t v;
  const double* origin;
  const double* x;
  const double* t1;
  const double* t2;
  double invL2, delta2;

  double operator()(const double st[2], double g2[2]) const
  {
    double y[3], g[3];
    for (int d = 0; d < 3; ++d)
    {
      y[d] = origin[d] + st[0] * t1[d] + st[1] * t2[d];
    }
    const double e = cornerEnergy(terms, v, y, x, invL2, delta2, g2 ? g : nullptr, nullptr);
    if (g2)
    {
      g2[0] = dot3(g, t1);
      g2[1] = dot3(g, t2);
    }
    return e;
  }
};

// The Newton direction at st from a finite-difference Hessian of the analytic gradient g,
// steepest descent where that Hessian is not positive definite, at most half an edge long (so
// that the tangent plane stays a fair chart of M0). False where the gradient vanishes.
bool descentDirection(
  const TangentEnergy& energy, const double st[2], const double g[2], double len, double dir[2])
{
  const double hstep = 1e-4 * len;
  double hess[2][2];
  bool finite = true;
  for (int c = 0; c < 2; ++c)
  {
    double sp[2] = { st[0], st[1] }, sm[2] = { st[0], st[1] }, gp[2], gm[2];
    sp[c] += hstep;
    sm[c] -= hstep;
    finite &= std::isfinite(energy(sp, gp)) && std::isfinite(energy(sm, gm));
    hess[0][c] = (gp[0] - gm[0]) / (2 * hstep);
    hess[1][c] = (gp[1] - gm[1]) / (2 * hstep);
  }
  const double h01 = 0.5 * (hess[0][1] + hess[1][0]);
  const double det = hess[0][0] * hess[1][1] - h01 * h01;
  if (finite && hess[0][0] > 0 && det > 0)
  {
    dir[0] = -(hess[1][1] * g[0] - h01 * g[1]) / det;
    dir[1] = -(-h01 * g[0] + hess[0][0] * g[1]) / det;
  }
  else
  {
    const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1]);
    if (!(gn > 0))
    {
      return false;
    }
    dir[0] = -g[0] / gn * 0.5 * len;
    dir[1] = -g[1] / gn * 0.5 * len;
  }
  const double dn = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1]);
  if (dn > 0.5 * len)
  {
    dir[0] *= 0.5 * len / dn;
    dir[1] *= 0.5 * len / dn;
  }
  return true;
}

// Up to 8 damped Newton steps from st = 0 (energy e0, gradient g), with an Armijo line search;
// st receives the displacement reached.
void minimiseInTangentPlane(
  const TangentEnergy& energy, double e0, double g[2], double len, double st[2])
{
  double e = e0;
  for (int it = 0; it < 8; ++it)
  {
    double dir[2];
    if (!descentDirection(energy, st, g, len, dir))
    {
      break;
    }
    const double slope = g[0] * dir[0] + g[1] * dir[1];
    if (!(slope < 0))
    {
      break;
    }
    double step = 1.0, trial[2], et = e;
    bool found = false;
    for (int ls = 0; ls < 30; ++ls, step *= 0.5)
    {
      trial[0] = st[0] + step * dir[0];
      trial[1] = st[1] + step * dir[1];
      et = energy(trial, nullptr);
      if (std::isfinite(et) && et <= e + 1e-4 * step * slope)
      {
        found = true;
        break;
      }
    }
    if (!found)
    {
      break;
    }
    st[0] = trial[0];
    st[1] = trial[1];
    const bool small = e - et < 1e-9 * e;
    e = energy(st, g);
    if (small)
    {
      break;
    }
  }
}

bool QuadSurface::keepProjected(std::int64_t v, const Saved& start, const TangentEnergy& energy,
  double e0, double st[2], const LocalQuality* before)
{
  // Onto M0; keep the move if the energy (at M0's point, normal at v unchanged) dropped,
  // else try half the displacement.
  for (int tries = 0; tries < 4; ++tries, st[0] *= 0.5, st[1] *= 0.5)
  {
    double y[3];
    for (int d = 0; d < 3; ++d)
    {
      y[d] = start.x[d] + st[0] * energy.t1[d] + st[1] * energy.t2[d];
    }
    moveTo(v, y);
    std::copy(start.n, start.n + 3, &qNormal_[3 * v]);
    const double ep =
      cornerEnergy(energy.terms, v, x_ + 3 * v, x_, energy.invL2, energy.delta2, nullptr, nullptr);
    if (std::isfinite(ep) && ep < e0)
    {
      updateNormal(v);
      if (!before || accepted(v, *before))
      {
        return true;
      }
    }
    restore(v, start);
  }
  return false;
}

bool QuadSurface::untangleVertex(std::int64_t v, bool fixCorners, double epsilon, bool keepMinimum)
{
  if (fixCorners && isCorner(v))
  {
    return false;
  }
  const std::vector<CornerTerm> terms = cornerTerms(v);
  const double l2 = meanSquaredEdge(v);
  if (!(l2 > 1e-300))
  {
    return false;
  }
  const double invL2 = 1.0 / l2, len = std::sqrt(l2);
  LocalQuality before;
  if (keepMinimum)
  {
    before.min = local(v, before.sum, &before.verdict);
    before.chord = localChord(v);
  }
  // The corner normal at v itself stays v's present normal during the step.
  const Saved start = save(v);
  double minSigma;
  cornerEnergy(terms, v, start.x, x_, invL2, 0.0, nullptr, &minSigma);
  const double delta2 = minSigma < epsilon ? epsilon * (epsilon - minSigma) : 0.0;
  double t1[3], t2[3];
  perpendiculars(start.n, t1, t2);
  const TangentEnergy energy{ terms, v, start.x, x_, t1, t2, invL2, delta2 };
  double st[2] = { 0, 0 }, g[2];
  const double e0 = energy(st, g);
  if (!std::isfinite(e0))
  {
    return false;
  }
  minimiseInTangentPlane(energy, e0, g, len, st);
  if (st[0] == 0 && st[1] == 0)
  {
    return false;
  }
  return keepProjected(v, start, energy, e0, st, keepMinimum ? &before : nullptr);
}

// Marks the vertices of the quads of quality below `margin`, then `rings` rings of quads
// around them.
void markActive(const PolycubeQuadResult& res, const std::vector<double>& quality, double margin,
  int rings, std::vector<char>& active)
{
  const std::int64_t nq = static_cast<std::int64_t>(res.quads.size());
  std::fill(active.begin(), active.end(), 0);
  for (std::int64_t q = 0; q < nq; ++q)
  {
    if (quality[q] < margin)
    {
      for (auto v : res.quads[q])
      {
        active[v] = 1;
      }
    }
  }
  for (int r = 0; r < rings; ++r)
  {
    std::vector<char> grow(active);
    for (std::int64_t q = 0; q < nq; ++q)
    {
      const auto& quad = res.quads[q];
      if (active[quad[0]] || active[quad[1]] || active[quad[2]] || active[quad[3]])
      {
        for (auto v : quad)
        {
          grow[v] = 1;
        }
      }
    }
    active.swap(grow);
  }
}

// The quality below `margin`, summed over the quads (<= 0).
double belowMargin(const std::vector<double>& quality, double margin)
{
  double below = 0;
  for (double q : quality)
  {
    below += std::min(q - margin, 0.0);
  }
  return below;
}

// If a quad is (nearly) folded (Verdict's scaled Jacobian < margin), untangles the mesh where
// its quality (QuadSurface::quality) is below `margin` (see the header). Returns the sweeps
// run (0: every Verdict scaled Jacobian >= margin).
int untangleOnSurface(
  QuadSurface& qs, const PolycubeQuadResult& res, bool fixCorners, double margin, int maxSweeps)
{
  std::vector<double> quality;
  const double verdictMin = qs.qualities(quality);
  double folded = std::min(verdictMin, 0.0);
  double worst = *std::min_element(quality.begin(), quality.end());
  if (verdictMin >= margin)
  {
    return 0; // no quad folded or nearly folded by Verdict's measure
  }
  std::vector<char> active(qs.numberOfVertices(), 0);
  int rings = 2, stalled = 0, sweep = 0;
  double best = worst, bestSeen = worst, bestBelow = belowMargin(quality, margin);
  double bestFolded = folded;
  std::vector<double> bestState;
  qs.snapshot(bestState);
  for (; sweep < maxSweeps && (worst < margin || folded < 0); ++sweep)
  {
    markActive(res, quality, margin, rings, active);
    const double epsilon = 1e-3;
    qs.forEachByColour([&](std::int64_t v) { return active[v] != 0; },
      [&](std::int64_t v) { qs.untangleVertex(v, fixCorners, epsilon); });
    folded = std::min(qs.qualities(quality), 0.0);
    worst = *std::min_element(quality.begin(), quality.end());
    const double below = belowMargin(quality, margin);
    // Better: less folded by Verdict's measure, then a higher worst quality, then less of
    // the quality below the margin summed over the quads.
    if (folded > bestFolded + 1e-12 ||
      (folded >= bestFolded - 1e-12 &&
        (worst > bestSeen + 1e-12 || (worst >= bestSeen - 1e-12 && below > bestBelow))))
    {
      bestFolded = folded;
      bestSeen = worst;
      bestBelow = below;
      qs.snapshot(bestState);
    }
    if (worst > best + 1e-3)
    {
      best = worst;
      stalled = 0;
    }
    else if (++stalled >= 10)
    {
      if (rings >= 16)
      {
        break; // no progress with the widest neighbourhood either
      }
      rings *= 2;
      stalled = 0;
    }
  }
  qs.restoreSnapshot(bestState);
  return sweep;
}
}

int smoothQuadMesh(const std::vector<double>& m0, const std::vector<Triangle>& tris,
  PolycubeQuadResult& quads, const QuadSmoothingParams& params)
{
  if (!params.untangle && params.smoothingIterations <= 0)
  {
    return 0;
  }
  QuadSurface qs(m0, tris, quads, params.parallelFor);
  auto smooth = [&](double from, double to)
  {
    std::vector<double> quality;
    for (int it = 0; it < params.smoothingIterations; ++it)
    {
      pollAbort();
      const double tradeFloor = params.tradeFloor;
      if (tradeFloor < 1)
      {
        // The floors are at least the mesh's worst qualities: a trade never lowers them.
        const double verdictWorst = qs.qualities(quality);
        const double worst = quality.empty() ? 1.0 : *std::min_element(quality.begin(), quality.end());
        qs.setTradeFloor(std::max(tradeFloor, worst), std::max(tradeFloor, verdictWorst));
      }
      // The centroid move, else the minimiser of the corner energy (the untangler's step,
      // a barrier once no corner around the vertex folds), both under the smoothing's rule.
      qs.forEachByColour([](std::int64_t) { return true; },
        [&](std::int64_t v)
        {
          if (!qs.smoothVertex(v, params.fixCorners))
          {
            qs.untangleVertex(v, params.fixCorners, 1e-3, true);
          }
        });
      if (params.progress)
      {
        params.progress(from + (to - from) * (it + 1) / params.smoothingIterations);
      }
    }
  };
  smooth(0.0, 0.25);
  int sweeps = 0;
  if (params.untangle)
  {
    // The margin leaves room for the smoothing after the untangling.
    sweeps = untangleOnSurface(
      qs, quads, params.fixCorners, params.untangleMargin, params.maxUntangleSweeps);
    if (sweeps > 0)
    {
      smooth(0.5, 0.75);
    }
  }
  return sweeps;
}
}
