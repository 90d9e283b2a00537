// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "sweep/HexUntangle.h"
#include "common/Abort.h"

#include "sweep/HexSweep.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numeric>
#include <string>

namespace hexshell
{
namespace
{
inline double norm2(const double a[3])
{
  return a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
}
}

namespace
{
// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
void closestOnTriangle(
  const double* p, const double* a, const double* b, const double* c, double* out)
{
  double ab[3], ac[3], ap[3];
  for (int i = 0; i < 3; ++i)
  {
    ab[i] = b[i] - a[i];
    ac[i] = c[i] - a[i];
    ap[i] = p[i] - a[i];
  }
  auto dot = [](const double* u, const double* v)
  { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  auto set = [&](double u, double v) { // out = a + u ab + v ac
    for (int i = 0; i < 3; ++i)
    {
      out[i] = a[i] + u * ab[i] + v * ac[i];
    }
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return set(0, 0);
  }
  double bp[3], cp[3];
  for (int i = 0; i < 3; ++i)
  {
    bp[i] = p[i] - b[i];
    cp[i] = p[i] - c[i];
  }
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return set(1, 0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    return set(d1 / (d1 - d3), 0);
  }
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return set(0, 1);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    return set(0, d2 / (d2 - d6));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return set(1 - w, w);
  }
  const double denom = 1 / (va + vb + vc);
  return set(vb * denom, vc * denom);
}

// Closest-point projection onto a triangle surface by a walk: from the current triangle to
// the best triangle of the fans of its three vertices, until none is closer. The moves of the
// untangler are short (at most a few edge lengths), so the walk stays local and exact.
class SurfaceWalker
{
public:
  explicit SurfaceWalker(const SlideSurface& s)
    : s_(s)
  {
    std::int64_t np = 0;
    for (std::int64_t i = 0; i < 3 * s.numberOfTriangles; ++i)
    {
      np = std::max(np, s.triangles[i] + 1);
    }
    fanStart_.assign(static_cast<std::size_t>(np) + 1, 0);
    for (std::int64_t i = 0; i < 3 * s.numberOfTriangles; ++i)
    {
      ++fanStart_[s.triangles[i] + 1];
    }
    std::partial_sum(fanStart_.begin(), fanStart_.end(), fanStart_.begin());
    fan_.resize(static_cast<std::size_t>(3 * s.numberOfTriangles));
    std::vector<std::int64_t> fill(fanStart_.begin(), fanStart_.end() - 1);
    for (std::int64_t t = 0; t < s.numberOfTriangles; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        fan_[fill[s.triangles[3 * t + k]]++] = t;
      }
    }
  }

  bool empty() const { return s_.numberOfTriangles == 0; }

  double distance2(const double* p, std::int64_t t, double* out) const
  {
    const std::int64_t* v = &s_.triangles[3 * t];
    closestOnTriangle(p, &s_.points[3 * v[0]], &s_.points[3 * v[1]], &s_.points[3 * v[2]], out);
    return (out[0] - p[0]) * (out[0] - p[0]) + (out[1] - p[1]) * (out[1] - p[1]) +
      (out[2] - p[2]) * (out[2] - p[2]);
  }

  /// Project p, starting at triangle `t` (updated to the closest point's triangle).
  void project(const double* p, std::int64_t& t, double* out) const
  {
    double best = this->distance2(p, t, out);
    // The triangles measured so far (the most recent kSeen): one measured again has the same
    // distance, which cannot be below the best so far by the margin, so it is skipped.
    constexpr int kSeen = 128;
    std::int64_t seen[kSeen];
    int nSeen = 0;
    seen[nSeen++] = t;
    auto measured = [&](std::int64_t f)
    {
      for (int i = 0; i < std::min(nSeen, kSeen); ++i)
      {
        if (seen[i] == f)
        {
          return true;
        }
      }
      seen[nSeen++ % kSeen] = f;
      return false;
    };
    for (int guard = 0; guard < 1000; ++guard)
    {
      std::int64_t next = t;
      double q[3];
      for (int k = 0; k < 3; ++k)
      {
        const std::int64_t v = s_.triangles[3 * t + k];
        for (std::int64_t f = fanStart_[v]; f < fanStart_[v + 1]; ++f)
        {
          if (measured(fan_[f]))
          {
            continue;
          }
          const double d = this->distance2(p, fan_[f], q);
          if (d < best * (1 - 1e-12) - 1e-300)
          {
            best = d;
            next = fan_[f];
            std::copy(q, q + 3, out);
          }
        }
      }
      if (next == t)
      {
        return;
      }
      t = next;
    }
  }

private:
  const SlideSurface& s_;
  std::vector<std::int64_t> fanStart_, fan_;
};
}

namespace
{
// The fewest attempts of a wave that are run on the threads (a smaller wave runs on the
// calling thread: the attempts cost tens of microseconds each, about what it costs to wake the
// threads, and much less than that on a busy machine).
constexpr std::int64_t kMinimumParallelWave = 64;

// The untangler's state: the mesh, its adjacency and every hex's current quality.
class Untangler
{
public:
  Untangler(std::vector<double>& points, const std::vector<std::int64_t>& hexes,
    const std::vector<VertexConstraint>& constraint, const SlideSurface& m0, const SlideSurface& m1,
    const std::vector<std::int64_t>& startTriangle, const UntangleParams& params)
    : x_(points)
    , hexes_(hexes)
    , constraint_(constraint)
    , m0_(m0)
    , m1_(m1)
    , triangle_(startTriangle)
    , params_(params)
  {
    const std::size_t nv = points.size() / 3, nh = hexes.size() / 8;
    // Vertex -> hexes (CSR) and vertex -> edge neighbours.
    hexStart_.assign(nv + 1, 0);
    for (const std::int64_t v : hexes)
    {
      ++hexStart_[v + 1];
    }
    std::partial_sum(hexStart_.begin(), hexStart_.end(), hexStart_.begin());
    hexOf_.resize(hexes.size());
    std::vector<std::int64_t> fill(hexStart_.begin(), hexStart_.end() - 1);
    for (std::size_t h = 0; h < nh; ++h)
    {
      for (int i = 0; i < 8; ++i)
      {
        hexOf_[fill[hexes[8 * h + i]]++] = static_cast<std::int64_t>(h);
      }
    }
    static const int edges[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 },
      { 6, 7 }, { 7, 4 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
    std::vector<std::vector<std::int64_t>> nbr(nv);
    for (std::size_t h = 0; h < nh; ++h)
    {
      for (const auto& e : edges)
      {
        const std::int64_t a = hexes[8 * h + e[0]], b = hexes[8 * h + e[1]];
        nbr[a].push_back(b);
        nbr[b].push_back(a);
      }
    }
    nbrStart_.assign(nv + 1, 0);
    for (std::size_t v = 0; v < nv; ++v)
    {
      auto& n = nbr[v];
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
      nbrStart_[v + 1] = nbrStart_[v] + static_cast<std::int64_t>(n.size());
    }
    nbrOf_.reserve(static_cast<std::size_t>(nbrStart_[nv]));
    for (auto& n : nbr)
    {
      nbrOf_.insert(nbrOf_.end(), n.begin(), n.end());
    }
    quality_.resize(nh);
    for (std::size_t h = 0; h < nh; ++h)
    {
      quality_[h] = hexQualityOf(static_cast<std::int64_t>(h));
    }
    start_ = points;
    shortestStart_.resize(nv);
    for (std::size_t v = 0; v < nv; ++v)
    {
      shortestStart_[v] = this->shortestEdge(static_cast<std::int64_t>(v));
    }
  }

  // A degenerate hex counts as inverted here (Verdict would give it DBL_MAX).
  double hexQualityOf(std::int64_t h) const
  {
    const double* c[8];
    for (int i = 0; i < 8; ++i)
    {
      c[i] = &x_[3 * static_cast<std::size_t>(hexes_[8 * h + i])];
    }
    double j[9];
    return hexCornerJacobians(c, j) ? *std::min_element(j, j + 9) : -1.0;
  }

  // Soft minimum of all corner Jacobians of v's hexes (smooth, so its gradient pulls every
  // nearly-worst corner up, not only the one that happens to be the minimum).
  struct Local
  {
    double minimum = DBL_MAX; // worst scaled Jacobian of the vertex's hexes
    int inverted = 0;         // how many of them are inverted
    double soft = -DBL_MAX;   // soft minimum of all their corner Jacobians (the tie-breaker)
    double sum = -DBL_MAX;    // the sum of their scaled Jacobians (the mean phase's measure)
  };

  // The corner Jacobians of a vertex's hexes (at most 64 of them), kept for the soft minimum.
  struct Corners
  {
    double j[64][9];
    int n = 0;
  };

  // The soft minimum (smooth, so its gradient pulls every nearly-worst corner up, not only the
  // one that happens to be the minimum) of the corners `c` whose minimum is `minimum`:
  // -tau log sum exp(-J / tau) over the corners.
  double softOf(const Corners& c, double minimum) const
  {
    const double tau = tau_;
    double sum = 0;
    for (int m = 0; m < c.n; ++m)
    {
      for (int i = 0; i < 9; ++i)
      {
        sum += std::exp(-(c.j[m][i] - minimum) / tau);
      }
    }
    return c.n ? minimum - tau * std::log(sum) : -DBL_MAX;
  }

  // v's hexes at its position when an attempt starts: their corner Jacobians as computed
  // (`raw`, valid where that corner is not degenerate), v's node in each and whether a value
  // that a move of v cannot change (a corner neither at v nor next to it) is degenerate. A
  // trial position recomputes only the other five values of each hex (v's corner, its three
  // neighbours and the centre): the result is evaluate's to the bit.
  struct Home
  {
    double raw[64][9];
    int node[64];
    bool fixedDegenerate[64];
    int n = 0;
  };

  // The vertex's hexes at its current position (evaluate's values), filling `home`.
  Local evaluateHome(std::int64_t v, Home& home, Corners& c) const
  {
    Local l;
    c.n = 0;
    for (std::int64_t k = hexStart_[v]; k < hexStart_[v + 1] && c.n < 64; ++k, ++c.n)
    {
      const std::int64_t h = hexOf_[k];
      const double* x[8];
      int node = 0;
      for (int i = 0; i < 8; ++i)
      {
        x[i] = &x_[3 * static_cast<std::size_t>(hexes_[8 * h + i])];
        node = hexes_[8 * h + i] == v ? i : node;
      }
      const int* nb = kHexCornerNeighbours[node];
      double* raw = home.raw[c.n];
      bool degenerate = false, fixedDegenerate = false;
      for (int i = 0; i < 9; ++i)
      {
        if (!hexCornerJacobian(x, i, raw[i]))
        {
          degenerate = true;
          const bool moves = i == 8 || i == node || i == nb[0] || i == nb[1] || i == nb[2];
          fixedDegenerate = fixedDegenerate || !moves;
        }
      }
      home.node[c.n] = node;
      home.fixedDegenerate[c.n] = fixedDegenerate;
      double* js = c.j[c.n];
      if (degenerate)
      {
        std::fill(js, js + 9, -1.0); // a degenerate hex counts as inverted here
      }
      else
      {
        std::copy(raw, raw + 9, js);
      }
      const double q = *std::min_element(js, js + 9);
      l.minimum = std::min(l.minimum, q);
      l.inverted += q <= 0 ? 1 : 0;
      l.sum = (c.n ? l.sum : 0.0) + q;
    }
    home.n = c.n;
    return l;
  }

  // evaluate(v, c) after a move of v alone from where evaluateHome saw it.
  Local evaluateMoved(std::int64_t v, const Home& home, Corners& c) const
  {
    Local l;
    c.n = 0;
    for (std::int64_t k = hexStart_[v]; k < hexStart_[v + 1] && c.n < 64; ++k, ++c.n)
    {
      const std::int64_t h = hexOf_[k];
      double* js = c.j[c.n];
      bool degenerate = home.fixedDegenerate[c.n];
      if (!degenerate)
      {
        const double* x[8];
        for (int i = 0; i < 8; ++i)
        {
          x[i] = &x_[3 * static_cast<std::size_t>(hexes_[8 * h + i])];
        }
        std::copy(home.raw[c.n], home.raw[c.n] + 9, js);
        const int node = home.node[c.n];
        const int* nb = kHexCornerNeighbours[node];
        degenerate = !hexCornerJacobian(x, node, js[node]) ||
          !hexCornerJacobian(x, nb[0], js[nb[0]]) || !hexCornerJacobian(x, nb[1], js[nb[1]]) ||
          !hexCornerJacobian(x, nb[2], js[nb[2]]) || !hexCornerJacobian(x, 8, js[8]);
      }
      if (degenerate)
      {
        std::fill(js, js + 9, -1.0); // a degenerate hex counts as inverted here
      }
      const double q = *std::min_element(js, js + 9);
      l.minimum = std::min(l.minimum, q);
      l.inverted += q <= 0 ? 1 : 0;
      l.sum = (c.n ? l.sum : 0.0) + q;
    }
    return l;
  }

  // evaluateMoved with the soft minimum (the mean phase does not use it).
  Local evaluate(std::int64_t v, const Home& home) const
  {
    Corners c;
    Local l = this->evaluateMoved(v, home, c);
    if (!meanMode_)
    {
      l.soft = this->softOf(c, l.minimum);
    }
    return l;
  }

  // Whether better(a, b) can depend on a.soft: where it cannot, a is not better whatever its
  // soft minimum, and the exponentials are not computed.
  bool softMatters(const Local& a, const Local& b) const
  {
    if (meanMode_)
    {
      return false;
    }
    if (energyMode_)
    {
      return a.inverted <= b.inverted && a.minimum >= floor_;
    }
    return a.inverted <= b.inverted && a.minimum >= b.minimum;
  }

  // The shortest edge at v (at the current positions).
  double shortestEdge(std::int64_t v) const
  {
    double shortest = DBL_MAX;
    const double* xv = &x_[3 * v];
    for (std::int64_t k = nbrStart_[v]; k < nbrStart_[v + 1]; ++k)
    {
      const double* y = &x_[3 * nbrOf_[k]];
      shortest = std::min(shortest,
        (y[0] - xv[0]) * (y[0] - xv[0]) + (y[1] - xv[1]) * (y[1] - xv[1]) +
          (y[2] - xv[2]) * (y[2] - xv[2]));
    }
    return std::sqrt(shortest);
  }

  // Put v at p (projected for surface vertices, `trial` then the triangle of the projection);
  // false if that leaves its allowed ball (radius2: its squared radius).
  bool place(std::int64_t v, const double p[3], std::int64_t& trial, double radius2)
  {
    double y[3] = { p[0], p[1], p[2] };
    if (constraint_[v] == VertexConstraint::OnM0 || constraint_[v] == VertexConstraint::OnM1)
    {
      trial = triangle_[v];
      (constraint_[v] == VertexConstraint::OnM0 ? m0_ : m1_).project(p, trial, y);
    }
    const double* s = &start_[3 * v];
    const double d2 =
      (y[0] - s[0]) * (y[0] - s[0]) + (y[1] - s[1]) * (y[1] - s[1]) + (y[2] - s[2]) * (y[2] - s[2]);
    if (!(d2 <= radius2))
    {
      return false;
    }
    std::copy(y, y + 3, &x_[3 * v]);
    return true;
  }

  // Better: fewer inverted, or a higher minimum, or (a tie) a higher soft minimum, which lifts
  // the other nearly-worst corners and frees the next move from a plateau. In the quality
  // phase (energyMode_) the vertex's hexes' soft minimum alone decides (it falls monotonically
  // over the sweep of vertices), as long as their worst stays above floor_.
  bool better(const Local& a, const Local& b) const
  {
    if (energyMode_)
    {
      return a.inverted <= b.inverted && a.minimum >= floor_ && a.soft > b.soft + 1e-9;
    }
    if (meanMode_)
    {
      return a.inverted <= b.inverted && a.minimum >= std::min(b.minimum, floor_) &&
        a.sum > b.sum + 1e-9;
    }
    return (a.inverted < b.inverted && a.minimum >= b.minimum) ||
      (a.inverted <= b.inverted && a.minimum > b.minimum + 1e-12) ||
      (a.inverted <= b.inverted && a.minimum >= b.minimum && a.soft > b.soft + 1e-6);
  }

  // The mean incident edge length h at v and the sum and count of its neighbours on the same
  // surface (all of them for a Free vertex, which smooths toward every neighbour); false if v
  // has no edge of positive length.
  bool edgeScale(std::int64_t v, double& h, double centroid[3], int& sameKind) const
  {
    const double* xv = &x_[3 * v];
    const std::int64_t nn = nbrStart_[v + 1] - nbrStart_[v];
    h = 0;
    for (std::int64_t k = nbrStart_[v]; k < nbrStart_[v + 1]; ++k)
    {
      const double* y = &x_[3 * nbrOf_[k]];
      h += std::sqrt((y[0] - xv[0]) * (y[0] - xv[0]) + (y[1] - xv[1]) * (y[1] - xv[1]) +
        (y[2] - xv[2]) * (y[2] - xv[2]));
      if (constraint_[v] == VertexConstraint::Free || constraint_[nbrOf_[k]] == constraint_[v])
      {
        for (int c = 0; c < 3; ++c)
        {
          centroid[c] += y[c];
        }
        ++sameKind;
      }
    }
    if (nn == 0 || !(h > 0))
    {
      return false;
    }
    h /= static_cast<double>(nn);
    return true;
  }

  // One relax(v) call's search: v's start, its allowed ball and the best position so far.
  struct Search
  {
    std::int64_t v = -1;
    double home[3] = { 0, 0, 0 };
    double radius2 = 0;
    double edgeFloor = 0;    // the shortest edge v may get (quality rounds; 0 otherwise)
    std::int64_t trial = -1; // the triangle of the last projection
    double best[3] = { 0, 0, 0 };
    Local bestLocal;
    std::int64_t bestTriangle = -1;
    const Home* start = nullptr; // v's hexes at home
  };

  // Evaluate v at p; true (and remembered) if better than the best so far. v goes back home.
  bool tryAt(Search& s, const double p[3])
  {
    double* xv = &x_[3 * s.v];
    bool improved = false;
    if (this->place(s.v, p, s.trial, s.radius2) &&
      (!(energyMode_ || meanMode_) || this->shortestEdge(s.v) >= s.edgeFloor))
    {
      Corners c;
      Local l = this->evaluateMoved(s.v, *s.start, c);
      if (this->softMatters(l, s.bestLocal))
      {
        l.soft = this->softOf(c, l.minimum);
      }
      if (this->better(l, s.bestLocal))
      {
        s.bestLocal = l;
        s.bestTriangle = s.trial;
        std::copy(xv, xv + 3, s.best);
        improved = true;
      }
    }
    std::copy(s.home, s.home + 3, xv);
    return improved;
  }

  // Tries point(t) for t = t0, t0 / 2, ... while t > tEnd, up to the first step that is not
  // better than a found one.
  template <class Point>
  void backtrack(Search& s, double t0, double tEnd, Point point)
  {
    bool found = false;
    for (double t = t0; t > tEnd; t *= 0.5)
    {
      double p[3];
      point(t, p);
      const bool improved = this->tryAt(s, p);
      if (found && !improved)
      {
        break;
      }
      found = found || improved;
    }
  }

  // Candidate 1: along the gradient of the soft minimum (central differences), from 2h.
  void tryGradient(Search& s, double h)
  {
    double* xv = &x_[3 * s.v];
    const double* home = s.home;
    double g[3];
    const double delta = 1e-4 * h;
    for (int c = 0; c < 3; ++c)
    {
      xv[c] = home[c] + delta;
      const Local lp = this->evaluate(s.v, *s.start);
      xv[c] = home[c] - delta;
      const Local lm = this->evaluate(s.v, *s.start);
      const double fp = meanMode_ ? lp.sum : lp.soft, fm = meanMode_ ? lm.sum : lm.soft;
      xv[c] = home[c];
      g[c] = (fp - fm) / (2 * delta);
    }
    const double gn = std::sqrt(norm2(g));
    if (gn > 0 && std::isfinite(gn))
    {
      this->backtrack(s, 2 * h, 1e-4 * h,
        [&](double t, double p[3])
        {
          p[0] = home[0] + t * g[0] / gn;
          p[1] = home[1] + t * g[1] / gn;
          p[2] = home[2] + t * g[2] / gn;
        });
    }
  }

  // Candidate 2: toward the centroid of the neighbours (Laplacian smoothing).
  void tryCentroid(Search& s, const double centroid[3])
  {
    const double* home = s.home;
    this->backtrack(s, 1, 0.1,
      [&](double t, double p[3])
      {
        p[0] = home[0] + t * (centroid[0] - home[0]);
        p[1] = home[1] + t * (centroid[1] - home[1]);
        p[2] = home[2] + t * (centroid[2] - home[2]);
      });
  }

  // One Gauss-Seidel step at v; true if v moved.
  bool relax(std::int64_t v)
  {
    double* xv = &x_[3 * v];
    Search s;
    s.v = v;
    std::copy(xv, xv + 3, s.home);
    Home home;
    Local before;
    {
      Corners c;
      before = this->evaluateHome(v, home, c);
      if (!meanMode_)
      {
        before.soft = this->softOf(c, before.minimum);
      }
    }
    s.start = &home;
    // Length scale: the mean incident edge length; the allowed ball around the start.
    double h = 0, centroid[3] = { 0, 0, 0 };
    int sameKind = 0;
    if (!this->edgeScale(v, h, centroid, sameKind))
    {
      return false;
    }
    // The ball is fixed at the first attempt (from the edge lengths around the start).
    if (radiusOf_[v] < 0)
    {
      radiusOf_[v] = params_.maximumDisplacement * h;
    }
    s.radius2 = radiusOf_[v] * radiusOf_[v];
    std::copy(s.home, s.home + 3, s.best);
    s.bestLocal = before;
    s.bestTriangle = triangle_[v];
    // The quality rounds follow the scaled Jacobian alone, which does not see a hex being
    // flattened (its corners stay right-angled while an edge shrinks): there no incident edge
    // of v may become shorter than half v's shortest one at the start, or than it is now.
    s.edgeFloor = energyMode_ || meanMode_ ? std::min(0.5 * shortestStart_[v], this->shortestEdge(v)) : 0.0;
    this->tryGradient(s, h);
    if (sameKind)
    {
      for (int c = 0; c < 3; ++c)
      {
        centroid[c] /= sameKind;
      }
      this->tryCentroid(s, centroid);
    }
    // The shell test is costly (a point location): only the chosen position is tested.
    if (!this->better(s.bestLocal, before) ||
      (constraint_[v] == VertexConstraint::Free && params_.insideShell &&
        !params_.insideShell(s.best)))
    {
      return false;
    }
    std::copy(s.best, s.best + 3, xv);
    triangle_[v] = s.bestTriangle;
    for (std::int64_t k = hexStart_[v]; k < hexStart_[v + 1]; ++k)
    {
      quality_[hexOf_[k]] = this->hexQualityOf(hexOf_[k]);
    }
    return true;
  }
  // The hexes below target, worst first.
  std::vector<std::int64_t> poorHexes(double target) const
  {
    std::vector<std::int64_t> poor;
    for (std::size_t h = 0; h < quality_.size(); ++h)
    {
      if (quality_[h] < target)
      {
        poor.push_back(static_cast<std::int64_t>(h));
      }
    }
    std::sort(poor.begin(), poor.end(),
      [&](std::int64_t a, std::int64_t b) { return quality_[a] < quality_[b]; });
    return poor;
  }

  // A phase's bookkeeping. A vertex whose hexes did not change since its last failed attempt
  // would fail again: only dirty vertices (never tried, or a vertex of one of their hexes
  // moved) are tried; queued: tried in this pass. The rest serves wavePass.
  struct PassState
  {
    explicit PassState(std::size_t nv)
      : dirty(nv, 1)
      , queued(nv, 0)
      , seen(nv, 0)
      , lastWave(nv, -1)
    {
    }
    std::vector<char> dirty, queued, seen, ok;
    std::vector<int> lastWave, waveOf;
    std::vector<std::int64_t> attempts, waveStart, order;
  };

  // After v moved: one more move, v moved, and every vertex of its hexes may now improve.
  void recordMove(
    std::int64_t v, PassState& st, std::vector<char>& moved, std::int64_t& moves) const
  {
    ++moves;
    moved[v] = 1;
    for (std::int64_t k = hexStart_[v]; k < hexStart_[v + 1]; ++k)
    {
      for (int j = 0; j < 8; ++j)
      {
        st.dirty[hexes_[8 * hexOf_[k] + j]] = 1;
      }
    }
  }

  // Gauss-Seidel passes over the movable vertices of the hexes below target, worst hex first,
  // until a pass without a move or maximumPasses: in parallel waves with params_.parallelFor,
  // else one after the other (the same result).
  void runPhase(double target, int maximumPasses, UntangleResult& r, std::vector<char>& moved)
  {
    PassState st(x_.size() / 3);
    for (int pass = 0; pass < maximumPasses; ++pass)
    {
      pollAbort();
      const std::vector<std::int64_t> poor = this->poorHexes(target);
      if (poor.empty())
      {
        break;
      }
      ++r.passes;
      std::fill(st.queued.begin(), st.queued.end(), 0);
      // A pass over few hexes has waves of a few attempts each, where handing each wave to the
      // threads costs more than the attempts (the same result either way).
      const bool parallel = params_.parallelFor &&
        8 * static_cast<std::int64_t>(poor.size()) >= kMinimumParallelWave;
      const std::int64_t moves =
        parallel ? this->wavePass(poor, st, moved) : this->serialPass(poor, st, moved);
      r.moves += moves;
      if (moves == 0)
      {
        break;
      }
    }
  }

  // One pass in the serial order: the movable vertices of the poor hexes, worst hex first.
  std::int64_t serialPass(
    const std::vector<std::int64_t>& poor, PassState& st, std::vector<char>& moved)
  {
    std::int64_t moves = 0;
    for (const std::int64_t h : poor)
    {
      for (int i = 0; i < 8; ++i)
      {
        const std::int64_t v = hexes_[8 * h + i];
        if (st.queued[v] || !st.dirty[v] || constraint_[v] == VertexConstraint::Fixed)
        {
          continue;
        }
        st.queued[v] = 1;
        st.dirty[v] = 0;
        if (this->relax(v))
        {
          this->recordMove(v, st, moved, moves);
        }
      }
    }
    return moves;
  }

  // serialPass's attempts (a vertex of a poor hex, in its order) in waves: an attempt one
  // wave after the last earlier attempt at its vertex or at a vertex sharing a hex with it. A
  // vertex dirty at the start of the pass is tried at its first occurrence; any other may
  // become dirty during the pass, so each of its occurrences is an attempt (skipped unless
  // dirty by then), as in the serial order. Fills st.order (the attempts by wave, in their
  // order) and st.waveStart; returns the number of waves.
  int planWaves(const std::vector<std::int64_t>& poor, PassState& st) const
  {
    st.attempts.clear();
    st.waveOf.clear();
    int waves = 0;
    for (const std::int64_t h : poor)
    {
      for (int i = 0; i < 8; ++i)
      {
        const std::int64_t v = hexes_[8 * h + i];
        if (constraint_[v] == VertexConstraint::Fixed || (st.dirty[v] && st.seen[v]))
        {
          continue;
        }
        st.seen[v] = 1;
        int w = st.lastWave[v];
        for (std::int64_t k = hexStart_[v]; k < hexStart_[v + 1]; ++k)
        {
          for (int j = 0; j < 8; ++j)
          {
            w = std::max(w, st.lastWave[hexes_[8 * hexOf_[k] + j]]);
          }
        }
        st.lastWave[v] = w + 1;
        waves = std::max(waves, w + 2);
        st.attempts.push_back(v);
        st.waveOf.push_back(w + 1);
      }
    }
    // Attempts by wave (counting sort, keeping their order).
    st.waveStart.assign(static_cast<std::size_t>(waves) + 1, 0);
    for (const int w : st.waveOf)
    {
      ++st.waveStart[w + 1];
    }
    std::partial_sum(st.waveStart.begin(), st.waveStart.end(), st.waveStart.begin());
    st.order.resize(st.attempts.size());
    std::vector<std::int64_t> fill(st.waveStart.begin(), st.waveStart.end() - 1);
    for (std::size_t e = 0; e < st.attempts.size(); ++e)
    {
      st.order[fill[st.waveOf[e]]++] = st.attempts[e];
    }
    for (const std::int64_t v : st.attempts)
    {
      st.lastWave[v] = -1; // only attempts' vertices were given a wave
      st.seen[v] = 0;
    }
    return waves;
  }

  // serialPass with the same result, in parallel: an attempt reads and writes only its
  // vertex's hexes, so the attempts of one wave (planWaves) are independent and see what they
  // would see in the serial order; the dirty marks of a wave's moves are set after it.
  std::int64_t wavePass(
    const std::vector<std::int64_t>& poor, PassState& st, std::vector<char>& moved)
  {
    const int waves = this->planWaves(poor, st);
    std::int64_t moves = 0;
    for (int w = 0; w < waves; ++w)
    {
      const std::int64_t b0 = st.waveStart[w], n = st.waveStart[w + 1] - b0;
      st.ok.assign(static_cast<std::size_t>(n), 0);
      auto body = [&](std::int64_t begin, std::int64_t end)
      {
        for (std::int64_t i = begin; i < end; ++i)
        {
          const std::int64_t v = st.order[b0 + i];
          if (st.queued[v] || !st.dirty[v])
          {
            continue;
          }
          st.queued[v] = 1;
          st.dirty[v] = 0;
          st.ok[i] = this->relax(v) ? 1 : 0;
        }
      };
      if (n >= kMinimumParallelWave)
      {
        params_.parallelFor(n, body);
      }
      else
      {
        body(0, n);
      }
      for (std::int64_t i = 0; i < n; ++i)
      {
        if (st.ok[i])
        {
          this->recordMove(st.order[b0 + i], st, moved, moves);
        }
      }
    }
    return moves;
  }
  UntangleResult run()
  {
    UntangleResult r;
    const std::size_t nh = quality_.size(), nv = x_.size() / 3;
    radiusOf_.assign(nv, -1.0);
    auto summary = [&](double& minimum, std::int64_t& inverted)
    {
      minimum = nh ? *std::min_element(quality_.begin(), quality_.end()) : 0;
      inverted = std::count_if(quality_.begin(), quality_.end(), [](double q) { return q <= 0; });
    };
    summary(r.minimumBefore, r.invertedBefore);
    std::vector<char> moved(nv, 0);
    // Two phases: first the inverted and nearly inverted hexes alone (all the effort where
    // it matters most), then every hex below the target.
    this->runPhase(std::min(0.05, params_.targetQuality), params_.maximumPasses, r, moved);
    this->runPhase(params_.targetQuality, params_.maximumPasses, r, moved);
    // Quality rounds: a sweep that follows the soft minimum of the poor hexes' corners even
    // where it lowers a vertex's worst hex for a while (down to a floor), which frees the
    // configurations where two corners of one hex hold each other down (a Gauss-Seidel step
    // on the worst value alone cannot raise both), then the max-min sweep again. A round is
    // kept only if it raised the mesh's worst hex without adding an inverted one.
    for (int round = 0; round < params_.qualityRounds; ++round)
    {
      pollAbort();
      double minimum = 0;
      std::int64_t inverted = 0;
      summary(minimum, inverted);
      const std::vector<double> x0 = x_, q0 = quality_;
      const std::vector<std::int64_t> t0 = triangle_;
      const std::vector<char> moved0 = moved;
      const std::int64_t moves0 = r.moves;
      const int passes0 = r.passes;
      energyMode_ = true;
      tau_ = params_.qualityTau;
      floor_ = minimum > 0 ? params_.qualityFloor * minimum : minimum;
      this->runPhase(params_.targetQuality, params_.qualityPasses, r, moved);
      energyMode_ = false;
      tau_ = 0.05;
      this->runPhase(params_.targetQuality, params_.qualityPasses, r, moved);
      double after = 0;
      std::int64_t invertedAfter = 0;
      summary(after, invertedAfter);
      if (!(after > minimum + 1e-6) || invertedAfter > inverted)
      {
        x_ = x0;
        quality_ = q0;
        triangle_ = t0;
        moved = moved0;
        r.moves = moves0;
        r.passes = passes0;
        break;
      }
    }
    // The mean phase: moves that raise the summed scaled Jacobian of a vertex's hexes, each
    // hex staying above the smaller of its worst value and the floor (at least the mesh's
    // worst, so the worst hex and the inverted count never get worse).
    if (params_.meanTarget > 0 && params_.meanPasses > 0)
    {
      pollAbort();
      double minimum = 0;
      std::int64_t inverted = 0;
      summary(minimum, inverted);
      meanMode_ = true;
      floor_ = std::max(minimum, params_.meanFloor);
      this->runPhase(params_.meanTarget, params_.meanPasses, r, moved);
      meanMode_ = false;
    }
    summary(r.minimumAfter, r.invertedAfter);
    r.movedVertices = std::count(moved.begin(), moved.end(), 1);
    return r;
  }

private:
  std::vector<double>& x_;
  const std::vector<std::int64_t>& hexes_;
  const std::vector<VertexConstraint>& constraint_;
  SurfaceWalker m0_, m1_;
  std::vector<std::int64_t> triangle_; // each sliding vertex's current triangle
  const UntangleParams& params_;
  std::vector<std::int64_t> hexStart_, hexOf_, nbrStart_, nbrOf_;
  std::vector<double> quality_, start_, radiusOf_, shortestStart_;
  bool energyMode_ = false; // the quality rounds' acceptance (see run)
  bool meanMode_ = false;   // the mean phase's acceptance (see run)
  double floor_ = -DBL_MAX; // ... and the worst value a vertex's hexes may fall to there
  double tau_ = 0.05;       // the soft minimum's temperature
};
}

UntangleResult untangleHexes(std::vector<double>& points, const std::vector<std::int64_t>& hexes,
  const std::vector<VertexConstraint>& constraint, const SlideSurface& m0, const SlideSurface& m1,
  const std::vector<std::int64_t>& startTriangle, const UntangleParams& params)
{
  UntangleResult bad;
  const std::size_t nv = points.size() / 3;
  if (constraint.size() != nv || startTriangle.size() != nv || points.size() % 3 ||
    hexes.size() % 8)
  {
    bad.fail(Status::InvalidInput,
      "untangleHexes: points (" + std::to_string(points.size()) + " values), hexes (" +
        std::to_string(hexes.size()) + " ids), constraints (" + std::to_string(constraint.size()) +
        ") and start triangles (" + std::to_string(startTriangle.size()) +
        ") do not match: 3 values per point, 8 ids per hex, one constraint and one triangle per "
        "point.");
    return bad;
  }
  for (const std::int64_t v : hexes)
  {
    if (v < 0 || static_cast<std::size_t>(v) >= nv)
    {
      bad.fail(Status::InvalidInput,
        "untangleHexes: a hex uses point id " + std::to_string(v) + " out of range.");
      return bad;
    }
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    const VertexConstraint c = constraint[v];
    const SlideSurface& s = c == VertexConstraint::OnM0 ? m0 : m1;
    if ((c == VertexConstraint::OnM0 || c == VertexConstraint::OnM1) &&
      (startTriangle[v] < 0 || startTriangle[v] >= s.numberOfTriangles))
    {
      bad.fail(Status::InvalidInput,
        "untangleHexes: sliding vertex " + std::to_string(v) + " has no valid start triangle (" +
          std::to_string(startTriangle[v]) + " of " + std::to_string(s.numberOfTriangles) +
          "): give the triangle of its surface that it lies on.");
      return bad;
    }
  }
  Untangler u(points, hexes, constraint, m0, m1, startTriangle, params);
  return u.run();
}
}
