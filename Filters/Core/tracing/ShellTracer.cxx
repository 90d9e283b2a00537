// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "tracing/ShellTracer.h"

#include "common/MortonOrder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace hexshell
{
namespace
{
// Barycentric tolerances. Inside a walk a point may sit a rounding error outside its tet;
// a start point may come from a locator that accepts points a little outside.
constexpr double kInsideTol = 1e-10;
constexpr double kStartTol = 1e-6;
constexpr double kExitTol = 1e-12;
constexpr int kMaxWalk = 4096;
constexpr int kMaxZeroMoves = 16;
constexpr int kMaxSlides = 8; // slides along M0 per curve before it ends with ReachedM0
// A curve is stalled after kStallSteps poor steps in a row, and goes on by the steepest ascent
// of the P1 field (Walk::rescueStep). A step of length h is poor when f does not rise above its
// maximum so far by kPoorRise h |grad f| (the per-tet gradient where the step starts; a tet
// crossing of ConstantPerTet, a slide or a forced step: when f does not rise). A step along the
// field raises f by about h |grad f|, so that a sound curve never has a run of poor steps that
// long and is never touched.
constexpr int kStallSteps = 50;
constexpr double kPoorRise = 0.1;

inline double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline void cross3(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
inline double dist3(const double a[3], const double b[3])
{
  const double d[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
  return std::sqrt(dot3(d, d));
}
}

// The affine map x -> barycentric coordinates of one tet, computed when the walk enters it.
struct Frame
{
  std::int64_t tet = -1;
  std::int64_t v[4];
  double x[4][3];
  double grad[4][3]; // gradients of the four barycentric coordinates
  double g[4][3];    // vertex gradients of f
  double f[4];       // vertex values of f
  double meanEdge = 0;
  double gradNorm = 0; // |per-tet gradient of f|

  void bary(const double p[3], double l[4]) const
  {
    const double d[3] = { p[0] - x[3][0], p[1] - x[3][1], p[2] - x[3][2] };
    l[0] = dot3(grad[0], d);
    l[1] = dot3(grad[1], d);
    l[2] = dot3(grad[2], d);
    l[3] = 1.0 - l[0] - l[1] - l[2];
  }
  int localIndex(std::int64_t id) const
  {
    for (int i = 0; i < 4; ++i)
    {
      if (v[i] == id)
      {
        return i;
      }
    }
    return -1;
  }
};

struct ShellTracer::Impl
{
  const ShellTracer& T;

  void setFrame(Frame& F, std::int64_t t) const
  {
    F.tet = t;
    for (int i = 0; i < 4; ++i)
    {
      F.v[i] = T.tets_[4 * t + i];
      const double* p = &T.vertexData_[8 * F.v[i]];
      F.x[i][0] = p[0];
      F.x[i][1] = p[1];
      F.x[i][2] = p[2];
      F.g[i][0] = p[3];
      F.g[i][1] = p[4];
      F.g[i][2] = p[5];
      F.f[i] = p[6];
    }
    double c[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        c[i][k] = F.x[i][k] - F.x[3][k];
      }
    }
    cross3(c[1], c[2], F.grad[0]);
    cross3(c[2], c[0], F.grad[1]);
    cross3(c[0], c[1], F.grad[2]);
    const double det = dot3(c[0], F.grad[0]);
    const double inv = 1.0 / det; // build() rejects degenerate tets
    for (int i = 0; i < 3; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        F.grad[i][k] *= inv;
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      F.grad[3][k] = -(F.grad[0][k] + F.grad[1][k] + F.grad[2][k]);
    }
    F.meanEdge = T.tetScale_[2 * t];
    F.gradNorm = T.tetScale_[2 * t + 1];
  }

  double fieldAt(const Frame& F, const double l[4]) const
  {
    return l[0] * F.f[0] + l[1] * F.f[1] + l[2] * F.f[2] + l[3] * F.f[3];
  }

  void interpGradient(const Frame& F, const double l[4], double g[3]) const
  {
    g[0] = g[1] = g[2] = 0;
    for (int i = 0; i < 4; ++i)
    {
      const double* gv = F.g[i];
      g[0] += l[i] * gv[0];
      g[1] += l[i] * gv[1];
      g[2] += l[i] * gv[2];
    }
  }

  // Normalized interpolated gradient at the located point; false if it vanishes.
  bool direction(const Frame& F, const double l[4], double d[3]) const
  {
    interpGradient(F, l, d);
    const double n = std::sqrt(dot3(d, d));
    if (!(n * F.meanEdge > 1e-12))
    {
      return false;
    }
    d[0] /= n;
    d[1] /= n;
    d[2] /= n;
    return true;
  }

  // Point with the given barycentrics after forcing coordinate `zero` to 0 and clamping
  // negatives: it lies on the tet (on face `zero` when zero >= 0) to rounding error.
  void clampedPoint(const Frame& F, double l[4], int zero, double p[3]) const
  {
    if (zero >= 0)
    {
      l[zero] = 0;
    }
    double s = 0;
    for (int i = 0; i < 4; ++i)
    {
      l[i] = std::max(l[i], 0.0);
      s += l[i];
    }
    if (s <= 0)
    {
      l[0] = l[1] = l[2] = l[3] = 0.25;
      s = 1;
    }
    p[0] = p[1] = p[2] = 0;
    for (int i = 0; i < 4; ++i)
    {
      l[i] /= s;
      p[0] += l[i] * F.x[i][0];
      p[1] += l[i] * F.x[i][1];
      p[2] += l[i] * F.x[i][2];
    }
  }

  // Local index, in tet n, of the vertex not on face i of tet F.
  int entryFaceIn(const Frame& F, int i, std::int64_t n) const
  {
    const std::int64_t* nv = &T.tets_[4 * n];
    for (int j = 0; j < 4; ++j)
    {
      bool onFace = false;
      for (int k = 0; k < 4; ++k)
      {
        if (k != i && F.v[k] == nv[j])
        {
          onFace = true;
        }
      }
      if (!onFace)
      {
        return j;
      }
    }
    return -1;
  }

  // Visibility walk from F's tet towards p. On return F is the tet reached and l the
  // barycentrics of p in it (unclamped); true when p is inside it within tol.
  bool locateWalk(const double p[3], Frame& F, double l[4], double tol) const
  {
    std::int64_t previous = -1;
    for (int it = 0; it < kMaxWalk; ++it)
    {
      F.bary(p, l);
      int worst = -1;
      double worstValue = -tol;
      for (int i = 0; i < 4; ++i)
      {
        if (l[i] < worstValue)
        {
          worstValue = l[i];
          worst = i;
        }
      }
      if (worst < 0)
      {
        return true;
      }
      std::int64_t n = T.neighbors_[4 * F.tet + worst];
      if (n < 0 || n == previous)
      {
        // The most violated face is on the boundary: try another violated face that leads
        // somewhere new (concave boundary); otherwise p is outside.
        n = -1;
        double best = -tol;
        for (int i = 0; i < 4; ++i)
        {
          const std::int64_t c = T.neighbors_[4 * F.tet + i];
          if (l[i] < best && c >= 0 && c != previous)
          {
            best = l[i];
            n = c;
          }
        }
        if (n < 0)
        {
          return false;
        }
      }
      previous = F.tet;
      setFrame(F, n);
    }
    return false;
  }

  // How well direction d points into tet t from its vertex v: the smallest rate of increase
  // of the other three barycentrics, scaled to the tet size (>= 0: d is in the tet's cone).
  double coneScore(std::int64_t t, std::int64_t v, const double d[3]) const
  {
    Frame F;
    setFrame(F, t);
    const int j = F.localIndex(v);
    const double n = std::sqrt(dot3(d, d));
    if (j < 0 || !(n > 0))
    {
      return -std::numeric_limits<double>::infinity();
    }
    double score = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i)
    {
      if (i != j)
      {
        score = std::min(score, dot3(F.grad[i], d) * F.meanEdge / n);
      }
    }
    return score;
  }

  // True when d, from F's local vertex j (a vertex of M0), leaves the tet (a barycentric
  // decreases) or runs along one of its M0 faces (a face through j on M0, on which f stays 0).
  // Running along another face (a side of the shell, an interior face) is fine.
  bool pointsOutOfM0(const Frame& F, int j, const double d[3]) const
  {
    const double n = std::sqrt(dot3(d, d));
    if (!(n > 0))
    {
      return false;
    }
    for (int k = 0; k < 4; ++k)
    {
      if (k != j)
      {
        const double rate = dot3(F.grad[k], d) * F.meanEdge / n;
        if (rate < -1e-9 || (rate < 1e-9 && T.kindOf(F.tet, k) == static_cast<int>(Termination::ReachedM0)))
        {
          return true;
        }
      }
    }
    return false;
  }

  // A unit direction strictly inside the cone of tet F at its local vertex j, close to d: the
  // rates a_k = grad(lambda_k) . d of the other barycentrics are raised to at least a tenth
  // of their largest (all set equal when none is positive), d' = sum a_k (x_k - x_j).
  void projectIntoCone(const Frame& F, int j, const double d[3], double out[3]) const
  {
    double a[4] = { 0, 0, 0, 0 }, amax = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (k != j)
      {
        a[k] = dot3(F.grad[k], d);
        amax = std::max(amax, a[k]);
      }
    }
    out[0] = out[1] = out[2] = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (k != j)
      {
        const double ak = amax > 0 ? std::max(a[k], 0.1 * amax) : 1.0;
        for (int c = 0; c < 3; ++c)
        {
          out[c] += ak * (F.x[k][c] - F.x[j][c]);
        }
      }
    }
    const double n = std::sqrt(dot3(out, out));
    for (int c = 0; c < 3; ++c)
    {
      out[c] /= n;
    }
  }

  // The incident tet of vertex v into which d points best (per tet: its own gradient when
  // perTetGradient is set).
  std::int64_t bestIncidentTet(std::int64_t v, const double* d, bool perTetGradient) const
  {
    std::int64_t best = -1;
    double bestScore = -std::numeric_limits<double>::infinity();
    for (std::int64_t k = T.vertexTetOffsets_[v]; k < T.vertexTetOffsets_[v + 1]; ++k)
    {
      const std::int64_t t = T.vertexTets_[k];
      const double* dir = perTetGradient ? &T.cellGradient_[3 * t] : d;
      const double s = dir ? coneScore(t, v, dir) : 0.0;
      if (best < 0 || s > bestScore)
      {
        best = t;
        bestScore = s;
      }
    }
    if (perTetGradient && bestScore < 0 && d)
    {
      return bestIncidentTet(v, d, false);
    }
    return best;
  }

  // Start tet for the hint, before walking to the point.
  std::int64_t hintTet(const double p[3], const StartHint& hint, const double* direction, bool perTet) const
  {
    const std::int64_t nt = T.numberOfTets();
    const std::int64_t np = T.numberOfPoints();
    switch (hint.kind)
    {
      case StartHint::Kind::Tet:
        return (hint.ids[0] >= 0 && hint.ids[0] < nt) ? hint.ids[0] : -1;
      case StartHint::Kind::Vertex:
      {
        const std::int64_t v = hint.ids[0];
        if (v < 0 || v >= np || T.vertexTetOffsets_[v] == T.vertexTetOffsets_[v + 1])
        {
          return -1;
        }
        const double* x = &T.points_[3 * v];
        const double off[3] = { p[0] - x[0], p[1] - x[1], p[2] - x[2] };
        Frame F;
        setFrame(F, T.vertexTets_[T.vertexTetOffsets_[v]]);
        if (std::sqrt(dot3(off, off)) > 1e-9 * F.meanEdge)
        {
          return bestIncidentTet(v, off, false);
        }
        return bestIncidentTet(v, direction ? direction : &T.vertexGradient_[3 * v], perTet);
      }
      case StartHint::Kind::Triangle:
      {
        const std::int64_t a = hint.ids[0], b = hint.ids[1], c = hint.ids[2];
        if (a < 0 || a >= np || b < 0 || b >= np || c < 0 || c >= np)
        {
          return -1;
        }
        std::int64_t found = -1;
        for (std::int64_t k = T.vertexTetOffsets_[a]; k < T.vertexTetOffsets_[a + 1]; ++k)
        {
          const std::int64_t t = T.vertexTets_[k];
          const std::int64_t* tv = &T.tets_[4 * t];
          int hits = 0, other = -1;
          for (int i = 0; i < 4; ++i)
          {
            if (tv[i] == a || tv[i] == b || tv[i] == c)
            {
              ++hits;
            }
            else
            {
              other = i;
            }
          }
          if (hits == 3)
          {
            found = t;
            if (T.neighbors_[4 * t + other] < 0)
            {
              break; // prefer the tet on which the triangle is a boundary face
            }
          }
        }
        return found;
      }
      default:
        return -1;
    }
  }

  // Walk the straight segment p0 -> q from F's tet. Returns 0 when q is reached (F = its tet),
  // 1 when the segment leaves the mesh (exit point, f and face set), 2 when the walk failed.
  // Crossing points with interior faces are passed to vis.crossing().
  template <class V>
  int segmentWalk(const double p0[3], const double q[3], Frame& F, int entry, V& vis, double exitPoint[3],
    double& exitField, int& exitFace) const
  {
    double p[3] = { p0[0], p0[1], p0[2] };
    for (int it = 0; it < kMaxWalk; ++it)
    {
      double lp[4], lq[4];
      F.bary(p, lp);
      F.bary(q, lq);
      int best = -1;
      double sBest = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 4; ++i)
      {
        if (i == entry || !(lq[i] < -kExitTol))
        {
          continue;
        }
        const double a = std::max(lp[i], 0.0);
        const double s = a / (a - lq[i]);
        const bool tie = std::abs(s - sBest) <= 1e-14;
        if (s < sBest - 1e-14 ||
          (tie && best >= 0 && T.neighbors_[4 * F.tet + best] < 0 && T.neighbors_[4 * F.tet + i] >= 0))
        {
          sBest = s;
          best = i;
        }
      }
      if (best < 0)
      {
        return 0;
      }
      double mu[4];
      for (int i = 0; i < 4; ++i)
      {
        mu[i] = lp[i] + sBest * (lq[i] - lp[i]);
      }
      double c[3];
      clampedPoint(F, mu, best, c);
      const double fc = fieldAt(F, mu);
      const std::int64_t n = T.neighbors_[4 * F.tet + best];
      if (n < 0)
      {
        exitPoint[0] = c[0];
        exitPoint[1] = c[1];
        exitPoint[2] = c[2];
        exitField = fc;
        exitFace = best;
        return 1;
      }
      vis.crossing(c, fc);
      entry = entryFaceIn(F, best, n);
      setFrame(F, n);
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
    }
    return 2;
  }

  // One step of the steepest ascent of the P1 field (Walk::rescueStep): along a tet's gradient,
  // along a face's tangential gradient, or along an edge to its higher end; or the point is on
  // M1 already.
  struct Ascent
  {
    enum class Kind
    {
      Tet,
      Face,
      Edge,
      OnM1
    };
    Kind kind = Kind::Tet;
    std::int64_t tet = -1; // the tet the step is taken in
    int face = -1;         // Face: the local face slid along; OnM1: the M1 face holding the point
    int vertex = -1;       // Edge: the local index of the higher end
    bool zero[4] = { false, false, false, false }; // local vertices not in the point's carrier
    double dir[3] = { 0, 0, 0 }; // Tet, Face: the direction (not normalized)
    double rate = 0;             // the rise of f per unit length
  };

  // Where every vertex of the carrier of a point (the vertices of its tet with a barycentric
  // above 1e-9) is on M1, f = 1 there: the point is on M1, or on an edge or face through the
  // shell between M1 points (f = 1 on it too), where a curve ends as well.
  bool carrierOnM1(const std::int64_t* carrier, int nc) const
  {
    bool on = nc > 0;
    for (int i = 0; i < nc; ++i)
    {
      on = on && T.boundary_[carrier[i]] == 1;
    }
    return on;
  }
  bool carrierOnM1(const Frame& F, const double p[3]) const
  {
    double l[4];
    F.bary(p, l);
    std::int64_t carrier[4];
    int nc = 0;
    for (int i = 0; i < 4; ++i)
    {
      if (l[i] > 1e-9)
      {
        carrier[nc++] = F.v[i];
      }
    }
    return carrierOnM1(carrier, nc);
  }

  // The steepest rising direction of the P1 field at p (F: a tet holding p) among the tets,
  // faces and edges that hold p (the simplex spanned by F's vertices with a barycentric above
  // 1e-9, the carrier, and every simplex that contains it). False where f rises in no
  // direction. Candidates in a fixed order (the vertex -> tet incidence), the first of equal
  // rates kept: deterministic.
  bool steepestAscent(const double p[3], const Frame& F, Ascent& best) const
  {
    constexpr double zt = 1e-9, tol = 1e-9;
    double l[4];
    F.bary(p, l);
    std::int64_t carrier[4];
    int nc = 0;
    for (int i = 0; i < 4; ++i)
    {
      if (l[i] > zt)
      {
        carrier[nc++] = F.v[i];
      }
    }
    if (nc == 0)
    {
      return false;
    }
    const bool onM1 = carrierOnM1(carrier, nc);
    best.rate = 0;
    bool found = false;
    auto consider = [&](const Ascent& a)
    {
      if (a.rate > best.rate)
      {
        best = a;
        found = true;
      }
    };
    const std::int64_t first = nc == 4 ? 0 : T.vertexTetOffsets_[carrier[0]];
    const std::int64_t last = nc == 4 ? 1 : T.vertexTetOffsets_[carrier[0] + 1];
    for (std::int64_t k = first; k < last; ++k)
    {
      const std::int64_t t = nc == 4 ? F.tet : T.vertexTets_[k];
      Frame G;
      setFrame(G, t);
      Ascent a;
      a.tet = t;
      int nz = 0, inCarrier = 0;
      for (int i = 0; i < 4; ++i)
      {
        a.zero[i] = std::find(carrier, carrier + nc, G.v[i]) == carrier + nc;
        nz += a.zero[i];
        inCarrier += !a.zero[i];
      }
      if (inCarrier != nc)
      {
        continue; // t does not hold the carrier
      }
      for (int i = 0; i < 4 && onM1; ++i)
      {
        if (a.zero[i] && T.neighbors_[4 * t + i] < 0 && T.kindOf(t, i) == static_cast<int>(Termination::ReachedM1))
        {
          best.kind = Ascent::Kind::OnM1;
          best.tet = t;
          best.face = i;
          return true;
        }
      }
      const double* g = &T.cellGradient_[3 * t];
      const double gn = std::sqrt(dot3(g, g));
      if (!(gn > 0))
      {
        continue;
      }
      // The tet's own gradient, if it does not leave the tet through a face holding p.
      bool into = true;
      for (int i = 0; i < 4; ++i)
      {
        into = into && (!a.zero[i] || dot3(G.grad[i], g) * G.meanEdge / gn >= -tol);
      }
      if (into)
      {
        a.kind = Ascent::Kind::Tet;
        std::copy(g, g + 3, a.dir);
        a.rate = gn;
        consider(a);
      }
      // Each face holding p: the gradient's part in its plane, if it stays on the face.
      for (int i = 0; i < 4; ++i)
      {
        if (!a.zero[i])
        {
          continue;
        }
        const double* nrm = G.grad[i];
        const double c = dot3(g, nrm) / dot3(nrm, nrm);
        double tg[3] = { g[0] - c * nrm[0], g[1] - c * nrm[1], g[2] - c * nrm[2] };
        const double tn = std::sqrt(dot3(tg, tg));
        bool stays = tn > 0;
        for (int j = 0; j < 4 && stays; ++j)
        {
          stays = j == i || !a.zero[j] || dot3(G.grad[j], tg) * G.meanEdge / tn >= -tol;
        }
        if (stays)
        {
          a.kind = Ascent::Kind::Face;
          a.face = i;
          std::copy(tg, tg + 3, a.dir);
          a.rate = tn;
          consider(a);
        }
      }
      // Each edge holding p (p on an edge or at a vertex): towards its higher end.
      for (int i = 0; i < 4 && nz >= 2; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          if (!a.zero[i] || !a.zero[j])
          {
            continue;
          }
          int e[2], ne = 0;
          for (int m = 0; m < 4; ++m)
          {
            if (m != i && m != j)
            {
              e[ne++] = m;
            }
          }
          const int hi = G.f[e[0]] >= G.f[e[1]] ? e[0] : e[1], lo = hi == e[0] ? e[1] : e[0];
          if (nc == 1 && carrier[0] == G.v[hi])
          {
            continue; // p is at the higher end already
          }
          const double len = dist3(G.x[hi], G.x[lo]);
          if (len > 0 && G.f[hi] > G.f[lo])
          {
            a.kind = Ascent::Kind::Edge;
            a.vertex = hi;
            a.rate = (G.f[hi] - G.f[lo]) / len;
            consider(a);
          }
        }
      }
    }
    if (onM1)
    {
      best.kind = Ascent::Kind::OnM1;
      best.tet = F.tet;
      best.face = -1;
      return true;
    }
    return found && best.rate * F.meanEdge > 1e-12;
  }

  // Move p along the ascent step a to the end of its tet, face or edge; F becomes a.tet.
  // exitFace: the local face of F that a Tet step ends on, else -1. False if the step has no end
  // (rounding: a direction that leaves through no face).
  bool moveAlong(const Ascent& a, Frame& F, double p[3], double& fp, int& exitFace) const
  {
    exitFace = -1;
    setFrame(F, a.tet);
    double l[4];
    F.bary(p, l);
    if (a.kind == Ascent::Kind::Edge)
    {
      std::copy(F.x[a.vertex], F.x[a.vertex] + 3, p);
      fp = F.f[a.vertex];
      return true;
    }
    double dl[4];
    int best = -1;
    double sBest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i)
    {
      dl[i] = dot3(F.grad[i], a.dir);
      if (a.zero[i])
      {
        l[i] = 0;
      }
      else if (dl[i] < 0 && l[i] / -dl[i] < sBest)
      {
        sBest = l[i] / -dl[i];
        best = i;
      }
    }
    if (best < 0)
    {
      return false;
    }
    double mu[4];
    for (int i = 0; i < 4; ++i)
    {
      mu[i] = a.zero[i] ? 0.0 : l[i] + sBest * dl[i];
    }
    mu[best] = 0;
    clampedPoint(F, mu, best, p);
    fp = fieldAt(F, mu);
    exitFace = a.kind == Ascent::Kind::Tet ? best : -1;
    return true;
  }

  struct Outcome
  {
    Termination reason = Termination::None;
    int steps = 0;
    std::int64_t endTet = -1;
    int endFace = -1;
  };

  // Evaluate the normalized interpolated gradient at x, walking G (a scratch frame, kept
  // from one stage to the next: the stage points of a step are close together) to it.
  bool stageDirection(const double x[3], Frame& G, double d[3]) const
  {
    double l[4];
    G.bary(x, l);
    if (std::min({ l[0], l[1], l[2], l[3] }) >= -kInsideTol)
    {
      return direction(G, l, d); // the usual case: the stage point is in the current tet
    }
    locateWalk(x, G, l, kInsideTol); // outside the mesh: the last tet's linear extrapolation
    return direction(G, l, d);
  }

  // One curve being traced: the current tet F, the barycentrics l of the current point p in
  // it, f(p), and the state of the slides along M0. vis.start/step/crossing receive the path's
  // points; step() returning false stops the trace (reason None).
  template <class V>
  struct Walk
  {
    const Impl& I;
    const TraceParams& prm;
    V& vis;
    const bool constant = prm.integrator == TracerIntegrator::ConstantPerTet;
    Outcome out;
    Frame F;
    double l[4] = { 0, 0, 0, 0 };
    double p[3] = { 0, 0, 0 };
    double fp = 0;
    // forced: a direction into the mesh that replaces the field's for one Euler step (set at a
    // seed whose gradient points out of the shell, and after a step that ran into M0).
    bool forcedSet = false;
    double forced[3] = { 0, 0, 0 };
    int slides = 0;
    // Stall detection and rescue (see stalled, rescueStep): fMax is the highest f of the curve so
    // far, flat the number of poor steps in a row.
    bool rescue = false;
    double stepRise = 0; // h |per-tet grad f| at the start of the last Euler or RK4 step, else 0
    double fMax = -std::numeric_limits<double>::infinity();
    int flat = 0;
    int entry = -1;    // ConstantPerTet: the local face the walk entered F through
    int zeroMoves = 0; // ConstantPerTet: crossings in a row that did not move the point

    void trace(const double start[3], const StartHint& hint)
    {
      if (!locateStart(start, hint))
      {
        return;
      }
      const int maxSteps = std::max(prm.maximumNumberOfSteps, 0);
      if (maxSteps > 0 && !creaseSeedStep())
      {
        return;
      }
      fMax = fp;
      for (; out.steps < maxSteps; ++out.steps)
      {
        bool more = true;
        stepRise = 0;
        if (forcedSet)
        {
          entry = -1; // a slide along M0 (see smoothStep), whatever the integrator
          more = smoothStepReported(false);
        }
        else if (rescue)
        {
          more = rescueStep();
        }
        else if (!constant)
        {
          more = smoothStepReported(prm.integrator == TracerIntegrator::RK4);
        }
        else
        {
          more = constantStep();
        }
        if (!more && !rescue && out.reason == Termination::Stagnated)
        {
          startRescue(); // the integrator's field vanished: the exact per-tet field may not
          continue;
        }
        if (!more)
        {
          return;
        }
        if (!stalled(kPoorRise * stepRise))
        {
          continue;
        }
        if (rescue)
        {
          out.reason = Termination::Stagnated; // even the per-tet field makes no progress
          return;
        }
        startRescue();
      }
      out.reason = Termination::StepLimit;
    }

    // True after kStallSteps poor steps in a row: steps that did not raise f above its maximum
    // so far by `need` (and by 1e-12).
    bool stalled(double need)
    {
      const bool poor = !(fp > fMax + std::max(need, 1e-12));
      fMax = std::max(fMax, fp);
      flat = poor ? flat + 1 : 0;
      return flat >= kStallSteps;
    }

    // From here on the curve ascends the P1 field from the current point (f rises at every step
    // again, from the current f rather than the maximum before the stall).
    void startRescue()
    {
      rescue = true;
      fMax = fp;
      flat = 0;
      out.reason = Termination::None;
      entry = -1;
      zeroMoves = 0;
    }

    // A stalled curve (the interpolated gradient has a sink or a cycle there, which a field
    // averaged from per-tet gradients can have where tets are thin or flat, or the integrator's
    // field vanishes) goes on by steepest ascent of the P1 field itself: from the current point,
    // along the steepest direction in which f rises among the tets, faces and edges that hold
    // the point (a tet's own gradient, a face's tangential gradient where two tets' gradients
    // meet at it, an edge towards its higher end), to the end of that tet, face or edge. f rises
    // strictly at every step, so the curve cannot cycle; it ends on M1, or stagnates only at a
    // point from which f rises in no direction (where f is constant around it, or at a local
    // maximum of the P1 field). False when the trace ends.
    bool rescueStep()
    {
      Ascent a;
      if (!I.steepestAscent(p, F, a))
      {
        out.reason = Termination::Stagnated;
        out.endTet = F.tet;
        return false;
      }
      if (a.kind == Ascent::Kind::OnM1)
      {
        out.endTet = F.tet;
        out.endFace = a.face;
        out.reason = Termination::ReachedM1;
        return false; // p is on M1 and was reported
      }
      int exitFace = -1;
      if (!I.moveAlong(a, F, p, fp, exitFace))
      {
        out.reason = Termination::Stagnated;
        out.endTet = F.tet;
        return false;
      }
      if (exitFace >= 0 && I.T.neighbors_[4 * F.tet + exitFace] < 0)
      {
        finishAt(p, fp, exitFace);
        return false;
      }
      if (I.carrierOnM1(F, p))
      {
        out.reason = Termination::ReachedM1; // at an M1 vertex or on an edge between M1 points
        report();
        return false;
      }
      return report();
    }

    // Locate the start in its tet (F, l, p, fp) and report it; false when the trace ends there.
    bool locateStart(const double start[3], const StartHint& hint)
    {
      const std::int64_t t0 = I.hintTet(start, hint, nullptr, constant);
      bool inside = false;
      if (t0 >= 0)
      {
        I.setFrame(F, t0);
        inside = I.locateWalk(start, F, l, kStartTol);
        if (inside && hint.kind != StartHint::Kind::Vertex)
        {
          startAtVertex(start);
        }
        out.endTet = F.tet;
      }
      if (!inside)
      {
        vis.start(start, std::numeric_limits<double>::quiet_NaN());
        out.reason = Termination::LeftMesh;
        return false;
      }
      // A start point outside its tet by more than rounding (a locator's tolerance) is moved
      // onto the tet; otherwise it is kept bit for bit (level 0 gives the seed itself).
      p[0] = start[0];
      p[1] = start[1];
      p[2] = start[2];
      if (*std::min_element(l, l + 4) < -kInsideTol)
      {
        I.clampedPoint(F, l, -1, p);
      }
      fp = I.fieldAt(F, l);
      return vis.start(p, fp);
    }

    // A start at a mesh vertex (a seed on M0's vertices given by a tet or triangle hint): start
    // in the incident tet into which the field points, so that the first step does not leave
    // through a boundary face at the vertex.
    void startAtVertex(const double start[3])
    {
      for (int i = 0; i < 4; ++i)
      {
        if (l[i] > 1.0 - 1e-9)
        {
          const std::int64_t t = I.bestIncidentTet(F.v[i], &I.T.vertexGradient_[3 * F.v[i]], constant);
          if (t >= 0 && t != F.tet)
          {
            I.setFrame(F, t);
            F.bary(start, l);
          }
          return;
        }
      }
    }

    // A seed at a vertex of M0 whose gradient does not point into the start tet (at a crease of
    // M0 the averaged vertex gradient can point out of the shell): the first step goes along the
    // gradient projected into the start tet's cone at that vertex. False when the trace ends.
    bool creaseSeedStep()
    {
      for (int i = 0; i < 4; ++i)
      {
        if (l[i] > 1.0 - 1e-9 && I.T.boundary_[F.v[i]] == 0)
        {
          const double* gv = &I.T.vertexGradient_[3 * F.v[i]];
          const double* g0 = constant ? &I.T.cellGradient_[3 * F.tet] : gv;
          if (!I.pointsOutOfM0(F, i, g0))
          {
            return true;
          }
          I.projectIntoCone(F, i, gv, forced);
          forcedSet = true;
          if (!smoothStep(false))
          {
            out.endTet = F.tet;
            return false;
          }
          out.steps = 1;
          return report();
        }
      }
      return true;
    }

    // Record the tet of the current point and report the point; false when the visitor stops.
    bool report()
    {
      out.endTet = F.tet;
      return vis.step(p, fp);
    }

    // smoothStep and its report; false when the trace ends.
    bool smoothStepReported(bool rk4)
    {
      if (!smoothStep(rk4))
      {
        out.endTet = F.tet;
        return false;
      }
      return report();
    }

    // The curve ends at c on local face `face` of F (a boundary face).
    void finishAt(const double c[3], double fc, int face)
    {
      out.endTet = F.tet;
      out.endFace = face;
      out.reason = static_cast<Termination>(I.T.kindOf(F.tet, face));
      vis.step(c, fc);
    }

    // The end q of one step from p of length h (Euler or RK4; the forced direction, if set,
    // for one Euler step). False (reason Stagnated) where the gradient vanishes.
    bool stepTarget(bool rk4, double h, double q[3])
    {
      double k1[3];
      const bool useForced = forcedSet;
      forcedSet = false;
      stepRise = 0;
      if (useForced)
      {
        std::copy(forced, forced + 3, k1);
      }
      else if (I.direction(F, l, k1))
      {
        stepRise = h * F.gradNorm;
      }
      else
      {
        out.reason = Termination::Stagnated;
        return false;
      }
      if (!rk4 || useForced)
      {
        for (int k = 0; k < 3; ++k)
        {
          q[k] = p[k] + h * k1[k];
        }
        return true;
      }
      double k2[3], k3[3], k4[3], x[3];
      for (int k = 0; k < 3; ++k)
      {
        x[k] = p[k] + 0.5 * h * k1[k];
      }
      Frame G = F;
      bool ok = I.stageDirection(x, G, k2);
      for (int k = 0; k < 3; ++k)
      {
        x[k] = p[k] + 0.5 * h * k2[k];
      }
      ok = ok && I.stageDirection(x, G, k3);
      for (int k = 0; k < 3; ++k)
      {
        x[k] = p[k] + h * k3[k];
      }
      ok = ok && I.stageDirection(x, G, k4);
      if (!ok)
      {
        out.reason = Termination::Stagnated;
        return false;
      }
      for (int k = 0; k < 3; ++k)
      {
        q[k] = p[k] + h / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]);
      }
      return true;
    }

    // f rises along a gradient curve, so it cannot come back to M0 (f = 0); a discrete step can,
    // next to a crease of M0 where the interpolated gradient points out of the shell. Slide
    // instead: continue from the crossing point c on M0 face `face` along the step's direction
    // turned into the tet (its component along the face's inward normal made positive). True
    // if it slid (p, fp and the forced direction set).
    bool slideAlongM0(const double q[3], const double c[3], double fc, int face)
    {
      ++slides;
      const double* nrm = F.grad[face]; // grad of the face's barycentric: points inward
      double dir[3] = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
      const double dn = std::sqrt(dot3(dir, dir)), nn = dot3(nrm, nrm);
      if (!(dn > 0 && nn > 0))
      {
        return false;
      }
      const double a = (0.1 * dn * std::sqrt(nn) - dot3(nrm, dir)) / nn;
      for (int k = 0; k < 3; ++k)
      {
        forced[k] = (dir[k] + a * nrm[k]);
      }
      const double fn = std::sqrt(dot3(forced, forced));
      for (int k = 0; k < 3; ++k)
      {
        forced[k] /= fn;
      }
      forcedSet = true;
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
      fp = fc;
      return true;
    }

    // One step along the interpolated gradient (Euler or RK4) from p in F, its segment walked
    // through the tets it crosses. Returns false when the curve ended (out.reason set).
    bool smoothStep(bool rk4)
    {
      F.bary(p, l);
      const double h = prm.stepLength * F.meanEdge;
      double q[3];
      if (!stepTarget(rk4, h, q))
      {
        return false;
      }
      double c[3], fc;
      int face = -1;
      const int r = I.segmentWalk(p, q, F, -1, vis, c, fc, face);
      if (r == 1 && I.T.kindOf(F.tet, face) == static_cast<int>(Termination::ReachedM0) && slides < kMaxSlides &&
        slideAlongM0(q, c, fc, face))
      {
        return true;
      }
      if (r == 1)
      {
        finishAt(c, fc, face);
        return false;
      }
      if (r == 2 && !I.locateWalk(q, F, l, kInsideTol))
      {
        out.reason = Termination::LeftMesh;
        out.endTet = F.tet;
        return false;
      }
      F.bary(q, l);
      const double moved = dist3(p, q);
      p[0] = q[0];
      p[1] = q[1];
      p[2] = q[2];
      fp = I.fieldAt(F, l);
      if (!(moved > 1e-12 * F.meanEdge))
      {
        out.reason = Termination::Stagnated;
        return false;
      }
      return true;
    }

    // ConstantPerTet: follow the tet's constant gradient exactly to the exit face. Where the
    // piecewise-constant field has no transversal continuation, bridge with one Euler step of
    // the interpolated gradient. False when the trace ends.
    bool constantStep()
    {
      const double* g = &I.T.cellGradient_[3 * F.tet];
      const double gn = std::sqrt(dot3(g, g));
      if (!(gn * F.meanEdge > 1e-12))
      {
        out.reason = Termination::Stagnated;
        return false;
      }
      F.bary(p, l);
      double dl[4];
      for (int i = 0; i < 4; ++i)
      {
        l[i] = std::max(l[i], 0.0);
        dl[i] = dot3(F.grad[i], g);
      }
      int best = -1;
      double sBest = std::numeric_limits<double>::infinity();
      const bool stuck = !exitFace(dl, gn, best, sBest);
      if (stuck || zeroMoves > kMaxZeroMoves)
      {
        entry = -1;
        zeroMoves = 0;
        return smoothStepReported(false);
      }
      double mu[4];
      for (int i = 0; i < 4; ++i)
      {
        mu[i] = l[i] + sBest * dl[i];
      }
      double c[3];
      I.clampedPoint(F, mu, best, c);
      const double fc = I.fieldAt(F, mu);
      const std::int64_t n = I.T.neighbors_[4 * F.tet + best];
      if (n < 0)
      {
        finishAt(c, fc, best);
        return false;
      }
      const bool moved = dist3(p, c) > 1e-12 * F.meanEdge;
      zeroMoves = moved ? 0 : zeroMoves + 1;
      entry = I.entryFaceIn(F, best, n);
      I.setFrame(F, n);
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
      fp = fc;
      out.endTet = F.tet;
      return !moved || vis.step(p, fp);
    }

    // The face through which the constant gradient leaves F (best) and the parameter of the
    // exit (sBest); false if it has none, or if it runs back through the entry face.
    bool exitFace(const double dl[4], double gn, int& best, double& sBest) const
    {
      if (entry >= 0 && dl[entry] * F.meanEdge / gn < -1e-9)
      {
        return false;
      }
      for (int i = 0; i < 4; ++i)
      {
        if (i != entry && dl[i] * F.meanEdge / gn < -1e-14)
        {
          const double s = l[i] / -dl[i];
          if (s < sBest)
          {
            sBest = s;
            best = i;
          }
        }
      }
      return best >= 0;
    }
  };

  // The tracing loop, shared by trace() and levelPoints().
  template <class V>
  Outcome run(const double start[3], const StartHint& hint, const TraceParams& prm, V& vis) const
  {
    Walk<V> walk{ *this, prm, vis };
    walk.trace(start, hint);
    return walk.out;
  }
};

namespace
{
struct CurveVisitor
{
  TracedCurve& c;
  void add(const double x[3], double f)
  {
    c.points.push_back(x[0]);
    c.points.push_back(x[1]);
    c.points.push_back(x[2]);
    c.field.push_back(f);
  }
  bool start(const double x[3], double f)
  {
    add(x, f);
    return true;
  }
  bool step(const double x[3], double f)
  {
    add(x, f);
    return true;
  }
  void crossing(const double*, double) {}
};

struct LevelVisitor
{
  const double* levels;
  int k;
  double* out;
  LevelStatus* status;
  int next = 0;
  double prev[3] = { 0, 0, 0 };
  double prevF = 0;
  double last[3] = { 0, 0, 0 };
  double lastF = 0;

  void put(int i, const double x[3], LevelStatus s)
  {
    out[3 * i] = x[0];
    out[3 * i + 1] = x[1];
    out[3 * i + 2] = x[2];
    status[i] = s;
  }
  bool start(const double x[3], double f)
  {
    std::copy(x, x + 3, prev);
    std::copy(x, x + 3, last);
    prevF = lastF = f;
    if (std::isnan(f))
    {
      return false;
    }
    while (next < k && levels[next] <= f + 1e-12)
    {
      put(next, x, levels[next] < f - 1e-9 ? LevelStatus::BelowStart : LevelStatus::Ok);
      ++next;
    }
    return next < k;
  }
  void crossing(const double x[3], double f)
  {
    while (next < k && levels[next] <= f)
    {
      const double t = levels[next];
      double w = f > prevF ? (t - prevF) / (f - prevF) : 1.0;
      w = std::min(1.0, std::max(0.0, w));
      const double y[3] = { prev[0] + w * (x[0] - prev[0]), prev[1] + w * (x[1] - prev[1]),
        prev[2] + w * (x[2] - prev[2]) };
      put(next, y, LevelStatus::Ok);
      ++next;
    }
    // f is monotone along the curve up to rounding; the running maximum keeps the
    // bracketing consistent if it is not.
    if (f >= prevF)
    {
      std::copy(x, x + 3, prev);
      prevF = f;
    }
    std::copy(x, x + 3, last);
    lastF = f;
  }
  bool step(const double x[3], double f)
  {
    crossing(x, f);
    return next < k;
  }
  void finish(Termination reason)
  {
    for (; next < k; ++next)
    {
      const bool ok = reason == Termination::ReachedM1 && levels[next] <= std::max(lastF, 1.0) + 1e-9;
      put(next, last, ok ? LevelStatus::Ok : LevelStatus::NotReached);
    }
  }
};
}

// The steps of ShellTracer::build, in their order, on the tracer being built.
struct ShellTracer::Builder
{
  ShellTracer& T;
  const TracerMesh& m;
  const std::int64_t n = m.numberOfPoints, nt = m.numberOfTets;

  // Missing arrays, point ids out of range, non-finite values. False (r failed) on any.
  bool checkInput(Result& r) const
  {
    if (!m.points || !m.tets || !m.field || !m.vertexGradient || m.numberOfPoints <= 0 || m.numberOfTets <= 0)
    {
      r.fail(Status::InvalidInput,
        "the tracer needs points, tets, the field f and its vertex gradient (got an empty or missing array); "
        "give a tetrahedral mesh with HarmonicField and HarmonicGradient");
      return false;
    }
    for (std::int64_t i = 0; i < 4 * nt; ++i)
    {
      if (m.tets[i] < 0 || m.tets[i] >= n)
      {
        std::ostringstream s;
        s << "tet " << i / 4 << " refers to point " << m.tets[i] << " outside [0, " << n
          << "); give a valid tetrahedral mesh";
        r.fail(Status::InvalidInput, s.str());
        return false;
      }
    }
    for (std::int64_t i = 0; i < n; ++i)
    {
      const double* g = m.vertexGradient + 3 * i;
      const double* x = m.points + 3 * i;
      if (!std::isfinite(m.field[i]) || !std::isfinite(g[0]) || !std::isfinite(g[1]) || !std::isfinite(g[2]) ||
        !std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      {
        std::ostringstream s;
        s << "a coordinate, f or its gradient is not finite at point " << i << "; recompute the harmonic field";
        r.fail(Status::InvalidInput, s.str());
        return false;
      }
    }
    return true;
  }

  // The ids 0..k-1 sorted by key (ties by id), and the inverse permutation.
  static void sortByKey(const std::vector<std::uint64_t>& keys, std::vector<std::int64_t>& toExternal,
    std::vector<std::int64_t>& toInternal)
  {
    const std::int64_t k = static_cast<std::int64_t>(keys.size());
    toExternal.resize(k);
    for (std::int64_t i = 0; i < k; ++i)
    {
      toExternal[i] = i;
    }
    std::sort(toExternal.begin(), toExternal.end(),
      [&](std::int64_t a, std::int64_t b) { return keys[a] != keys[b] ? keys[a] < keys[b] : a < b; });
    toInternal.resize(k);
    for (std::int64_t i = 0; i < k; ++i)
    {
      toInternal[toExternal[i]] = i;
    }
  }

  // Internally points (by position) and tets (by centroid) are renumbered along a Morton curve,
  // so that the tets and vertices a curve visits one after another sit close in memory (a walk
  // is bound by cache misses). The public API speaks the caller's ids; the maps convert at its
  // boundary.
  void renumber()
  {
    const MortonFrame frame(m.points, n);
    std::vector<std::uint64_t> keys(n);
    for (std::int64_t i = 0; i < n; ++i)
    {
      keys[i] = frame.key(&m.points[3 * i]);
    }
    sortByKey(keys, T.vertexToExternal_, T.vertexToInternal_);
    keys.resize(nt);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      double c[3] = { 0, 0, 0 };
      for (int j = 0; j < 4; ++j)
      {
        for (int k = 0; k < 3; ++k)
        {
          c[k] += 0.25 * m.points[3 * m.tets[4 * t + j] + k];
        }
      }
      keys[t] = frame.key(c);
    }
    sortByKey(keys, T.tetToExternal_, T.tetToInternal_);
  }

  // The points, f, the vertex gradients and the tets in the internal numbering; the per-vertex
  // block of what a step reads, and the mean edge length of every tet.
  void copyRenumbered()
  {
    T.points_.resize(3 * n);
    T.field_.resize(n);
    T.vertexGradient_.resize(3 * n);
    for (std::int64_t i = 0; i < n; ++i)
    {
      const std::int64_t e = T.vertexToExternal_[i];
      std::copy(m.points + 3 * e, m.points + 3 * e + 3, &T.points_[3 * i]);
      std::copy(m.vertexGradient + 3 * e, m.vertexGradient + 3 * e + 3, &T.vertexGradient_[3 * i]);
      T.field_[i] = m.field[e];
    }
    T.tets_.resize(4 * nt);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      const std::int64_t e = T.tetToExternal_[t];
      for (int j = 0; j < 4; ++j)
      {
        T.tets_[4 * t + j] = T.vertexToInternal_[m.tets[4 * e + j]];
      }
    }
    T.vertexData_.assign(8 * n, 0.0);
    for (std::int64_t i = 0; i < n; ++i)
    {
      std::copy(&T.points_[3 * i], &T.points_[3 * i] + 3, &T.vertexData_[8 * i]);
      std::copy(&T.vertexGradient_[3 * i], &T.vertexGradient_[3 * i] + 3, &T.vertexData_[8 * i + 3]);
      T.vertexData_[8 * i + 6] = T.field_[i];
    }
    T.tetScale_.assign(2 * nt, 0.0f);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      double sum = 0;
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          sum += dist3(&T.points_[3 * T.tets_[4 * t + i]], &T.points_[3 * T.tets_[4 * t + j]]);
        }
      }
      T.tetScale_[2 * t] = static_cast<float>(sum / 6.0);
    }
  }

  // The per-tet gradients (the caller's, or the P1 gradient of f); returns the number of
  // degenerate tets, which would make the barycentric walk divide by zero.
  std::int64_t cellGradients()
  {
    Impl impl{ T };
    std::int64_t degenerate = 0;
    T.cellGradient_.assign(3 * nt, 0.0);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      double c[3][3];
      const std::int64_t* v = &T.tets_[4 * t];
      for (int i = 0; i < 3; ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          c[i][k] = T.points_[3 * v[i] + k] - T.points_[3 * v[3] + k];
        }
      }
      double cx[3];
      cross3(c[1], c[2], cx);
      const double det = dot3(c[0], cx);
      const double scale = std::max({ dot3(c[0], c[0]), dot3(c[1], c[1]), dot3(c[2], c[2]) });
      if (!(std::abs(det) > 1e-14 * scale * std::sqrt(scale)))
      {
        ++degenerate;
        continue;
      }
      if (m.cellGradient)
      {
        const std::int64_t e = T.tetToExternal_[t];
        std::copy(m.cellGradient + 3 * e, m.cellGradient + 3 * e + 3, &T.cellGradient_[3 * t]);
        continue;
      }
      Frame F;
      impl.setFrame(F, t);
      for (int i = 0; i < 4; ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          T.cellGradient_[3 * t + k] += T.field_[v[i]] * F.grad[i][k];
        }
      }
    }
    return degenerate;
  }

  // ShellBoundary per point: the caller's (0, 1, else -1), or f <= 1e-9 / f >= 1 - 1e-9.
  void classifyBoundary()
  {
    T.boundary_.assign(n, -1);
    for (std::int64_t i = 0; i < n; ++i)
    {
      if (m.boundary)
      {
        const int b = m.boundary[T.vertexToExternal_[i]];
        T.boundary_[i] = static_cast<signed char>(b == 0 ? 0 : (b == 1 ? 1 : -1));
      }
      else
      {
        T.boundary_[i] = static_cast<signed char>(T.field_[i] <= 1e-9 ? 0 : (T.field_[i] >= 1.0 - 1e-9 ? 1 : -1));
      }
    }
  }

  // Vertex -> tet incidence (compressed rows).
  void vertexTetIncidence()
  {
    T.vertexTetOffsets_.assign(n + 1, 0);
    for (std::int64_t i = 0; i < 4 * nt; ++i)
    {
      ++T.vertexTetOffsets_[T.tets_[i] + 1];
    }
    for (std::int64_t i = 0; i < n; ++i)
    {
      T.vertexTetOffsets_[i + 1] += T.vertexTetOffsets_[i];
    }
    T.vertexTets_.assign(4 * nt, -1);
    std::vector<std::int64_t> fill(T.vertexTetOffsets_.begin(), T.vertexTetOffsets_.end() - 1);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      for (int i = 0; i < 4; ++i)
      {
        T.vertexTets_[fill[T.tets_[4 * t + i]]++] = t;
      }
    }
  }

  struct FaceEntry
  {
    std::int64_t b, c, tf; // the two larger vertex ids, 4 * tet + local face
  };

  // The vertex ids of local face i of tet t, sorted.
  void sortedFace(std::int64_t t, int i, std::int64_t f[3]) const
  {
    for (int j = 0, k = 0; j < 4; ++j)
    {
      if (j != i)
      {
        f[k++] = T.tets_[4 * t + j];
      }
    }
    if (f[0] > f[1])
      std::swap(f[0], f[1]);
    if (f[1] > f[2])
      std::swap(f[1], f[2]);
    if (f[0] > f[1])
      std::swap(f[0], f[1]);
  }

  // Every tet face in the bucket of its smallest vertex id (bucket a: faces[offsets[a] ..
  // offsets[a + 1]), in tet order).
  void bucketFaces(std::vector<std::int64_t>& offsets, std::vector<FaceEntry>& faces) const
  {
    offsets.assign(n + 1, 0);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      for (int i = 0; i < 4; ++i)
      {
        std::int64_t f[3];
        sortedFace(t, i, f);
        ++offsets[f[0] + 1];
      }
    }
    for (std::int64_t i = 0; i < n; ++i)
    {
      offsets[i + 1] += offsets[i];
    }
    faces.resize(4 * nt);
    std::vector<std::int64_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      for (int i = 0; i < 4; ++i)
      {
        std::int64_t f[3];
        sortedFace(t, i, f);
        faces[fill[f[0]]++] = { f[1], f[2], 4 * t + i };
      }
    }
  }

  // Face adjacency: bucket every tet face by its smallest vertex id, sort each (small) bucket
  // by the other two ids and pair equal neighbours. O(m) with small sorts. Returns the number
  // of triangles shared by more than two tets.
  std::int64_t faceAdjacency()
  {
    T.neighbors_.assign(4 * nt, -1);
    std::vector<std::int64_t> offsets;
    std::vector<FaceEntry> faces;
    bucketFaces(offsets, faces);
    std::int64_t nonManifold = 0;
    for (std::int64_t a = 0; a < n; ++a)
    {
      FaceEntry* first = faces.data() + offsets[a];
      FaceEntry* last = faces.data() + offsets[a + 1];
      std::sort(first, last, [](const FaceEntry& x, const FaceEntry& y) {
        return x.b != y.b ? x.b < y.b : (x.c != y.c ? x.c < y.c : x.tf < y.tf);
      });
      for (FaceEntry* e = first; e < last;)
      {
        FaceEntry* g = e + 1;
        while (g < last && g->b == e->b && g->c == e->c)
        {
          ++g;
        }
        if (g - e == 2)
        {
          T.neighbors_[e->tf] = e[1].tf / 4;
          T.neighbors_[e[1].tf] = e->tf / 4;
        }
        else if (g - e > 2)
        {
          ++nonManifold;
        }
        e = g;
      }
    }
    return nonManifold;
  }

  // The number of boundary faces of each kind.
  void countBoundaryFaces()
  {
    std::fill(T.boundaryFaceCounts_, T.boundaryFaceCounts_ + 4, 0);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      for (int i = 0; i < 4; ++i)
      {
        ++T.boundaryFaceCounts_[T.kindOf(t, i)];
      }
    }
    T.boundaryFaceCounts_[0] = 0;
  }
};

Result ShellTracer::build(const TracerMesh& m)
{
  Result r;
  built_ = false;
  Builder b{ *this, m };
  if (!b.checkInput(r))
  {
    return r;
  }
  b.renumber();
  b.copyRenumbered();
  if (const std::int64_t degenerate = b.cellGradients())
  {
    std::ostringstream s;
    s << degenerate << " of the " << b.nt << " tets have (nearly) zero volume; remesh (ShellTetMesh) so that every "
      << "tet has positive volume";
    r.fail(Status::InvalidInput, s.str());
    return r;
  }
  for (std::int64_t t = 0; t < b.nt; ++t)
  {
    tetScale_[2 * t + 1] = static_cast<float>(std::sqrt(dot3(&cellGradient_[3 * t], &cellGradient_[3 * t])));
  }
  b.classifyBoundary();
  b.vertexTetIncidence();
  if (const std::int64_t nonManifold = b.faceAdjacency())
  {
    std::ostringstream s;
    s << nonManifold << " triangles are shared by more than two tets; give a conforming tetrahedral mesh";
    r.fail(Status::InvalidInput, s.str());
    return r;
  }
  b.countBoundaryFaces();
  built_ = true;
  return r;
}

int ShellTracer::kindOf(std::int64_t t, int i) const
{
  if (neighbors_[4 * t + i] >= 0)
  {
    return 0;
  }
  int ones = 0, zeros = 0;
  for (int j = 0; j < 4; ++j)
  {
    if (j != i)
    {
      const signed char b = boundary_[tets_[4 * t + j]];
      ones += b == 1;
      zeros += b == 0;
    }
  }
  return ones == 3 ? 1 : (zeros == 3 ? 2 : 3);
}

int ShellTracer::faceKind(std::int64_t t, int i) const
{
  return kindOf(tetToInternal_[t], i);
}

std::int64_t ShellTracer::neighbor(std::int64_t t, int i) const
{
  const std::int64_t n = neighbors_[4 * tetToInternal_[t] + i];
  return n < 0 ? -1 : tetToExternal_[n];
}

void ShellTracer::faceVertices(std::int64_t t, int i, std::int64_t ids[3]) const
{
  const std::int64_t u = tetToInternal_[t];
  for (int j = 0, k = 0; j < 4; ++j)
  {
    if (j != i)
    {
      ids[k++] = vertexToExternal_[tets_[4 * u + j]];
    }
  }
}

StartHint ShellTracer::toInternal(const StartHint& hint) const
{
  StartHint h;
  const std::int64_t np = numberOfPoints(), nt = numberOfTets();
  switch (hint.kind)
  {
    case StartHint::Kind::Tet:
      if (hint.ids[0] >= 0 && hint.ids[0] < nt)
      {
        h = StartHint::tet(tetToInternal_[hint.ids[0]]);
      }
      break;
    case StartHint::Kind::Vertex:
      if (hint.ids[0] >= 0 && hint.ids[0] < np)
      {
        h = StartHint::vertex(vertexToInternal_[hint.ids[0]]);
      }
      break;
    case StartHint::Kind::Triangle:
    {
      bool valid = true;
      for (int k = 0; k < 3; ++k)
      {
        valid = valid && hint.ids[k] >= 0 && hint.ids[k] < np;
      }
      if (valid)
      {
        h = StartHint::triangle(
          vertexToInternal_[hint.ids[0]], vertexToInternal_[hint.ids[1]], vertexToInternal_[hint.ids[2]]);
      }
      break;
    }
    default:
      break;
  }
  return h;
}

TetLocation ShellTracer::locate(const double p[3], const StartHint& hint, const double* direction) const
{
  TetLocation loc;
  if (!built_)
  {
    return loc;
  }
  Impl impl{ *this };
  const std::int64_t t0 = impl.hintTet(p, toInternal(hint), direction, false);
  if (t0 < 0)
  {
    return loc;
  }
  Frame F;
  impl.setFrame(F, t0);
  loc.inside = impl.locateWalk(p, F, loc.bary, kStartTol);
  loc.tet = tetToExternal_[F.tet];
  return loc;
}

TracedCurve ShellTracer::trace(const double start[3], const StartHint& hint, const TraceParams& params) const
{
  TracedCurve c;
  if (!built_)
  {
    c.fail(Status::InvalidInput, "ShellTracer::trace called before a successful build()");
    return c;
  }
  if (!(params.stepLength > 0))
  {
    c.fail(Status::InvalidInput, "the step length must be > 0 (a fraction of the local mean edge length)");
    return c;
  }
  Impl impl{ *this };
  c.points.reserve(3 * 64);
  c.field.reserve(64);
  CurveVisitor vis{ c };
  const Impl::Outcome o = impl.run(start, toInternal(hint), params, vis);
  c.reason = o.reason;
  c.numberOfSteps = o.steps;
  c.endTet = o.endTet >= 0 ? tetToExternal_[o.endTet] : -1;
  c.endFace = o.endFace;
  return c;
}

Termination ShellTracer::levelPoints(const double start[3], const StartHint& hint, const double* levels, int k,
  double* out, LevelStatus* status, const TraceParams& params) const
{
  if (!built_ || k < 0 || (k > 0 && (!levels || !out || !status)) || !(params.stepLength > 0))
  {
    return Termination::None;
  }
  for (int i = 1; i < k; ++i)
  {
    if (levels[i] < levels[i - 1])
    {
      return Termination::None;
    }
  }
  Impl impl{ *this };
  LevelVisitor vis{ levels, k, out, status };
  const Impl::Outcome o = impl.run(start, toInternal(hint), params, vis);
  vis.finish(o.reason);
  return o.reason;
}

LevelPointsResult ShellTracer::levelPoints(const double start[3], const StartHint& hint,
  const std::vector<double>& levels, const TraceParams& params) const
{
  LevelPointsResult r;
  const int k = static_cast<int>(levels.size());
  if (!built_)
  {
    r.fail(Status::InvalidInput, "ShellTracer::levelPoints called before a successful build()");
    return r;
  }
  if (!std::is_sorted(levels.begin(), levels.end()))
  {
    r.fail(Status::InvalidInput, "levelPoints needs the levels sorted in ascending order");
    return r;
  }
  if (!(params.stepLength > 0))
  {
    r.fail(Status::InvalidInput, "the step length must be > 0 (a fraction of the local mean edge length)");
    return r;
  }
  r.points.assign(3 * static_cast<std::size_t>(k), 0.0);
  r.levelStatus.assign(k, LevelStatus::NotReached);
  r.reason = levelPoints(start, hint, levels.data(), k, r.points.data(), r.levelStatus.data(), params);
  return r;
}
}
