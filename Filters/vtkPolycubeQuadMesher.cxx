// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPolycubeQuadMesher.h"

#include "HexShellData.h"
#include "quadmesh/PolycubeQuadMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkPolycubeQuadMesher);

namespace
{
// Fold-free smoothing of the quad vertices on M0 (see the class documentation). Returns the
// number of accepted moves.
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
    return vtkMath::Distance2BetweenPoints(p, q);
  };
  const double d1 = vtkMath::Dot(ab, ap), d2 = vtkMath::Dot(ac, ap);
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
  const double d3 = vtkMath::Dot(ab, bp), d4 = vtkMath::Dot(ac, bp);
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
  const double d5 = vtkMath::Dot(ab, cpv), d6 = vtkMath::Dot(ac, cpv);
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

// Verdict's quad scaled Jacobian (what vtkMeshQuality reports), inlined for the smoothing's
// inner loop: min over the corners of the corner normal's component along the quad's centre
// normal, divided by the two edge lengths.
double quadScaledJacobian(const double* p[4])
{
  double e[4][3], len[4];
  for (int k = 0; k < 4; ++k)
  {
    for (int d = 0; d < 3; ++d)
    {
      e[k][d] = p[(k + 1) % 4][d] - p[k][d];
    }
    len[k] = vtkMath::Norm(e[k]);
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
  vtkMath::Cross(a0, a1, n);
  if (vtkMath::Normalize(n) <= 0)
  {
    return 0.0;
  }
  double m = 1e300;
  for (int k = 0; k < 4; ++k)
  {
    double c[3];
    vtkMath::Cross(e[(k + 3) % 4], e[k], c);
    m = std::min(m, vtkMath::Dot(n, c) / (len[k] * len[(k + 3) % 4]));
  }
  return m;
}

// The quad mesh on M0 with what its optimisation needs: vertex -> quads, the neighbours of
// each vertex (all, and those along a polycube edge), M0's vertex -> triangles for the
// closest-point walk, M0's smooth normal at every quad vertex, and a colouring of the
// vertices such that no two of one colour share a quad (a colour's moves read and write
// disjoint data, so they run in parallel and the result does not depend on the threads).
class QuadSurface
{
public:
  QuadSurface(const std::vector<double>& xyz, const std::vector<hexshell::Triangle>& tris,
    hexshell::PolycubeQuadResult& res)
    : Xyz(xyz)
    , Tris(tris)
    , Res(res)
  {
    this->Nv = static_cast<std::int64_t>(res.points.size() / 3);
    this->Nq = static_cast<std::int64_t>(res.quads.size());
    this->X = res.points.data();
    this->buildQuadAdjacency();
    this->buildEdges();
    this->buildTriangleAdjacency();
    this->buildNormals();
    this->buildColours();
  }

  std::int64_t numberOfVertices() const { return this->Nv; }
  std::int64_t numberOfQuads() const { return this->Nq; }

  /// A polycube corner (three or more charts meet at the vertex).
  bool isCorner(std::int64_t v) const
  {
    return !this->Feature[v].empty() && this->Feature[v].size() != 2;
  }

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
      p[k] = this->X + 3 * this->Res.quads[q][k];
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
      const double l = vtkMath::Norm(e0) * vtkMath::Norm(e1);
      if (l <= 1e-300)
      {
        return 0.0;
      }
      vtkMath::Cross(e0, e1, c);
      m = std::min(m, vtkMath::Dot(c, &this->QNormal[3 * this->Res.quads[q][k]]) / l);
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
    for (std::int64_t i = this->QOff[v]; i < this->QOff[v + 1]; ++i)
    {
      const double q = this->quality(this->QAdj[i]);
      m = std::min(m, q);
      sum += q;
      if (verdictMin)
      {
        *verdictMin = std::min(*verdictMin, this->verdict(this->QAdj[i]));
      }
    }
    return m;
  }

  /// Verdict's quad scaled Jacobian of quad q (vtkMeshQuality's, the criterion of issue 4).
  double verdict(std::int64_t q) const
  {
    const double* p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = this->X + 3 * this->Res.quads[q][k];
    }
    return quadScaledJacobian(p);
  }

  /// Quality of every quad (threaded); returns the smallest Verdict quad scaled Jacobian.
  double qualities(std::vector<double>& out) const
  {
    out.resize(this->Nq);
    std::vector<double> v(this->Nq);
    vtkSMPTools::For(0, this->Nq,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType q = b; q < e; ++q)
        {
          out[q] = this->quality(q);
          v[q] = this->verdict(q);
        }
      });
    return this->Nq ? *std::min_element(v.begin(), v.end()) : 1.0;
  }

  /// Runs f(v) over the vertices for which `pick(v)` holds, colour by colour.
  template <typename Pick, typename F>
  void forEachByColour(const Pick& pick, const F& f) const
  {
    for (const auto& g : this->Groups)
    {
      vtkSMPTools::For(0, static_cast<vtkIdType>(g.size()),
        [&](vtkIdType b, vtkIdType e)
        {
          for (vtkIdType i = b; i < e; ++i)
          {
            if (pick(g[i]))
            {
              f(g[i]);
            }
          }
        });
    }
  }

  /// Greedy smoothing move of v (see the class documentation); returns true if kept.
  bool smoothVertex(std::int64_t v, bool fixCorners)
  {
    const std::vector<std::int64_t>* nb = nullptr;
    if (this->Feature[v].empty())
    {
      nb = &this->All[v];
    }
    else if (this->Feature[v].size() == 2)
    {
      nb = &this->Feature[v];
    }
    else if (!fixCorners)
    {
      nb = &this->All[v]; // a polycube corner: toward all its neighbours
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
        c[d] += this->X[3 * w + d] / static_cast<double>(nb->size());
      }
    }
    double sumBefore, sumAfter, verdictBefore, verdictAfter;
    const double before = this->local(v, sumBefore, &verdictBefore);
    const Saved old = this->save(v);
    this->moveTo(v, c);
    const double after = this->local(v, sumAfter, &verdictAfter);
    // Keep the move if it raises the local minimum, or keeps it and raises the local sum,
    // and does not lower the local minimum of Verdict's measure alone.
    if (after < before || (after <= before + 1e-12 && sumAfter <= sumBefore) ||
      verdictAfter < verdictBefore - 1e-12)
    {
      this->restore(v, old);
      return false;
    }
    return true;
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
    out.resize(7 * this->Nv);
    for (std::int64_t v = 0; v < this->Nv; ++v)
    {
      std::copy(this->X + 3 * v, this->X + 3 * v + 3, &out[7 * v]);
      std::copy(&this->QNormal[3 * v], &this->QNormal[3 * v] + 3, &out[7 * v + 3]);
      out[7 * v + 6] = static_cast<double>(this->Res.vertexTriangle[v]);
    }
  }
  void restoreSnapshot(const std::vector<double>& in)
  {
    for (std::int64_t v = 0; v < this->Nv; ++v)
    {
      std::copy(&in[7 * v], &in[7 * v] + 3, this->X + 3 * v);
      std::copy(&in[7 * v + 3], &in[7 * v] + 6, &this->QNormal[3 * v]);
      this->Res.vertexTriangle[v] = static_cast<std::int64_t>(in[7 * v + 6]);
    }
  }

private:
  struct Saved
  {
    double x[3];
    double n[3];
    std::int64_t triangle;
  };
  Saved save(std::int64_t v) const
  {
    Saved s;
    std::copy(this->X + 3 * v, this->X + 3 * v + 3, s.x);
    std::copy(&this->QNormal[3 * v], &this->QNormal[3 * v] + 3, s.n);
    s.triangle = this->Res.vertexTriangle[v];
    return s;
  }
  void restore(std::int64_t v, const Saved& s)
  {
    std::copy(s.x, s.x + 3, this->X + 3 * v);
    std::copy(s.n, s.n + 3, &this->QNormal[3 * v]);
    this->Res.vertexTriangle[v] = s.triangle;
  }
  // Moves v to the closest point of M0 to c (near v's triangle) and updates its normal.
  void moveTo(std::int64_t v, const double c[3])
  {
    double cp[3];
    this->Res.vertexTriangle[v] = this->project(c, this->Res.vertexTriangle[v], cp);
    std::copy(cp, cp + 3, this->X + 3 * v);
    this->updateNormal(v);
  }

  // Closest point of M0 to c near triangle `start`: the best over the triangles that share a
  // vertex with the current best, repeated while the best changes (a walk over M0).
  std::int64_t project(const double c[3], std::int64_t start, double cp[3]) const
  {
    const auto& xyz = this->Xyz;
    const auto& tris = this->Tris;
    std::int64_t best = start;
    double bestD2 = closestOnTriangle(
      c, &xyz[3 * tris[start][0]], &xyz[3 * tris[start][1]], &xyz[3 * tris[start][2]], cp);
    for (int step = 0; step < 64; ++step)
    {
      const std::int64_t from = best;
      for (auto p : tris[from])
      {
        for (std::int64_t i = this->TOff[p]; i < this->TOff[p + 1]; ++i)
        {
          const std::int64_t t = this->TAdj[i];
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
    const auto& t = this->Tris[this->Res.vertexTriangle[v]];
    double cp[3], bc[3];
    closestOnTriangle(
      this->X + 3 * v, &this->Xyz[3 * t[0]], &this->Xyz[3 * t[1]], &this->Xyz[3 * t[2]], cp, bc);
    double* n = &this->QNormal[3 * v];
    for (int d = 0; d < 3; ++d)
    {
      n[d] = bc[0] * this->M0Normal[3 * t[0] + d] + bc[1] * this->M0Normal[3 * t[1] + d] +
        bc[2] * this->M0Normal[3 * t[2] + d];
    }
    vtkMath::Normalize(n);
  }

  void buildQuadAdjacency()
  {
    this->QOff.assign(this->Nv + 1, 0);
    this->QAdj.resize(4 * this->Nq);
    for (const auto& q : this->Res.quads)
    {
      for (auto v : q)
      {
        ++this->QOff[v + 1];
      }
    }
    for (std::int64_t v = 0; v < this->Nv; ++v)
    {
      this->QOff[v + 1] += this->QOff[v];
    }
    std::vector<std::int64_t> fill(this->QOff.begin(), this->QOff.end() - 1);
    for (std::int64_t q = 0; q < this->Nq; ++q)
    {
      for (auto v : this->Res.quads[q])
      {
        this->QAdj[fill[v]++] = q;
      }
    }
  }

  // Mesh edges with the charts of their two quads: an edge between two charts is on a
  // polycube edge.
  void buildEdges()
  {
    struct E
    {
      std::int64_t a, b, chart;
    };
    std::vector<E> edges;
    edges.reserve(4 * this->Nq);
    for (std::int64_t q = 0; q < this->Nq; ++q)
    {
      for (int k = 0; k < 4; ++k)
      {
        const std::int64_t a = this->Res.quads[q][k], b = this->Res.quads[q][(k + 1) % 4];
        edges.push_back({ std::min(a, b), std::max(a, b), this->Res.quadChart[q] });
      }
    }
    std::sort(edges.begin(), edges.end(),
      [](const E& x, const E& y)
      { return std::tie(x.a, x.b, x.chart) < std::tie(y.a, y.b, y.chart); });
    this->All.assign(this->Nv, {});
    this->Feature.assign(this->Nv, {});
    for (std::size_t e = 0; e + 1 < edges.size(); e += 2)
    {
      const bool f = edges[e].chart != edges[e + 1].chart;
      this->All[edges[e].a].push_back(edges[e].b);
      this->All[edges[e].b].push_back(edges[e].a);
      if (f)
      {
        this->Feature[edges[e].a].push_back(edges[e].b);
        this->Feature[edges[e].b].push_back(edges[e].a);
      }
    }
  }

  void buildTriangleAdjacency()
  {
    const std::int64_t np = static_cast<std::int64_t>(this->Xyz.size() / 3);
    const std::int64_t nt = static_cast<std::int64_t>(this->Tris.size());
    this->TOff.assign(np + 1, 0);
    this->TAdj.resize(3 * nt);
    for (const auto& t : this->Tris)
    {
      for (auto p : t)
      {
        ++this->TOff[p + 1];
      }
    }
    for (std::int64_t p = 0; p < np; ++p)
    {
      this->TOff[p + 1] += this->TOff[p];
    }
    std::vector<std::int64_t> fill(this->TOff.begin(), this->TOff.end() - 1);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      for (auto p : this->Tris[t])
      {
        this->TAdj[fill[p]++] = t;
      }
    }
  }

  void buildNormals()
  {
    const std::int64_t np = static_cast<std::int64_t>(this->Xyz.size() / 3);
    this->M0Normal.assign(3 * np, 0.0);
    for (const auto& t : this->Tris)
    {
      const double* a = &this->Xyz[3 * t[0]];
      const double* b = &this->Xyz[3 * t[1]];
      const double* c = &this->Xyz[3 * t[2]];
      const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      double n[3];
      vtkMath::Cross(u, w, n);
      for (auto p : t)
      {
        for (int d = 0; d < 3; ++d)
        {
          this->M0Normal[3 * p + d] += n[d];
        }
      }
    }
    for (std::int64_t p = 0; p < np; ++p)
    {
      vtkMath::Normalize(&this->M0Normal[3 * p]);
    }
    this->QNormal.assign(3 * this->Nv, 0.0);
    for (std::int64_t v = 0; v < this->Nv; ++v)
    {
      this->updateNormal(v);
    }
  }

  void buildColours()
  {
    std::vector<int> colour(this->Nv, -1);
    std::vector<char> used;
    for (std::int64_t v = 0; v < this->Nv; ++v)
    {
      used.assign(this->Groups.size() + 1, 0);
      for (std::int64_t i = this->QOff[v]; i < this->QOff[v + 1]; ++i)
      {
        for (auto w : this->Res.quads[this->QAdj[i]])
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
      if (c == static_cast<int>(this->Groups.size()))
      {
        this->Groups.emplace_back();
      }
      this->Groups[c].push_back(v);
    }
  }

  const std::vector<double>& Xyz;
  const std::vector<hexshell::Triangle>& Tris;
  hexshell::PolycubeQuadResult& Res;
  std::int64_t Nv = 0, Nq = 0;
  double* X = nullptr;
  std::vector<std::int64_t> QOff, QAdj, TOff, TAdj;
  std::vector<std::vector<std::int64_t>> All, Feature, Groups;
  std::vector<double> M0Normal, QNormal;
};

// The untangling energy of the quad corners around v, at v's trial position y (the other
// vertices where they are): for each corner with edges a (to the next vertex) and b (to the
// previous one) and M0's normal N at the corner vertex, with sigma = (a x b).N / L2 and
// nrm = (|a|^2 + |b|^2) / L2 (L2: v's mean squared edge length), the term
// nrm / (2 h(sigma)), h(sigma) = (sigma + sqrt(sigma^2 + 4 delta^2)) / 2 (Escobar et al.
// 2003, "Simultaneous untangling and smoothing of tetrahedral meshes", for the corner's
// condition number: 1 for a square corner, +inf as the corner folds when delta = 0). Also the
// gradient with respect to y (3 doubles), if asked.
struct CornerTerm
{
  std::int64_t c, next, prev; // corner vertex and its neighbours in the quad
  const double* n;            // M0's normal at the corner vertex
};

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
    vtkMath::Cross(a, b, axb);
    const double sigma = vtkMath::Dot(axb, t.n) * invL2;
    const double nrm = (vtkMath::Dot(a, a) + vtkMath::Dot(b, b)) * invL2;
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
        vtkMath::Cross(b, t.n, gs); // d((a x b).N)/d(next) = b x N
        for (int d = 0; d < 3; ++d)
        {
          gn[d] = 2 * a[d];
        }
      }
      else if (t.prev == v)
      {
        vtkMath::Cross(t.n, a, gs); // d((a x b).N)/d(prev) = N x a
        for (int d = 0; d < 3; ++d)
        {
          gn[d] = 2 * b[d];
        }
      }
      else
      {
        double g1[3], g2[3];
        vtkMath::Cross(b, t.n, g1);
        vtkMath::Cross(t.n, a, g2);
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

bool QuadSurface::untangleVertex(std::int64_t v, bool fixCorners, double epsilon, bool keepMinimum)
{
  if (fixCorners && this->isCorner(v))
  {
    return false;
  }
  std::vector<CornerTerm> terms;
  terms.reserve(3 * (this->QOff[v + 1] - this->QOff[v]));
  for (std::int64_t i = this->QOff[v]; i < this->QOff[v + 1]; ++i)
  {
    const auto& q = this->Res.quads[this->QAdj[i]];
    int j = 0;
    while (q[j] != v)
    {
      ++j;
    }
    for (int k : { j + 3, j, j + 1 })
    {
      const std::int64_t c = q[k % 4];
      terms.push_back({ c, q[(k + 1) % 4], q[(k + 3) % 4], &this->QNormal[3 * c] });
    }
  }
  double l2 = 0;
  for (auto w : this->All[v])
  {
    l2 += vtkMath::Distance2BetweenPoints(this->X + 3 * v, this->X + 3 * w);
  }
  l2 /= static_cast<double>(std::max<std::size_t>(1, this->All[v].size()));
  if (!(l2 > 1e-300))
  {
    return false;
  }
  const double invL2 = 1.0 / l2, len = std::sqrt(l2);
  double sumBefore = 0, minBefore = 0, verdictBefore = 0;
  if (keepMinimum)
  {
    minBefore = this->local(v, sumBefore, &verdictBefore);
  }
  // The corner normal at v itself stays v's present normal during the step.
  const Saved start = this->save(v);
  double minSigma;
  cornerEnergy(terms, v, start.x, this->X, invL2, 0.0, nullptr, &minSigma);
  const double delta2 = minSigma < epsilon ? epsilon * (epsilon - minSigma) : 0.0;
  // Tangent frame at v.
  const double* n = start.n;
  double t1[3], t2[3];
  vtkMath::Perpendiculars(n, t1, t2, 0.0);
  auto energy2 = [&](const double st[2], double g2[2])
  {
    double y[3], g[3];
    for (int d = 0; d < 3; ++d)
    {
      y[d] = start.x[d] + st[0] * t1[d] + st[1] * t2[d];
    }
    const double e = cornerEnergy(terms, v, y, this->X, invL2, delta2, g2 ? g : nullptr, nullptr);
    if (g2)
    {
      g2[0] = vtkMath::Dot(g, t1);
      g2[1] = vtkMath::Dot(g, t2);
    }
    return e;
  };
  double st[2] = { 0, 0 }, g[2];
  const double e0 = energy2(st, g);
  if (!std::isfinite(e0))
  {
    return false;
  }
  double e = e0;
  for (int it = 0; it < 8; ++it)
  {
    // Newton direction from a finite-difference Hessian of the analytic gradient, steepest
    // descent where that Hessian is not positive definite.
    const double hstep = 1e-4 * len;
    double hess[2][2];
    bool finite = true;
    for (int c = 0; c < 2; ++c)
    {
      double sp[2] = { st[0], st[1] }, sm[2] = { st[0], st[1] }, gp[2], gm[2];
      sp[c] += hstep;
      sm[c] -= hstep;
      finite &= std::isfinite(energy2(sp, gp)) && std::isfinite(energy2(sm, gm));
      hess[0][c] = (gp[0] - gm[0]) / (2 * hstep);
      hess[1][c] = (gp[1] - gm[1]) / (2 * hstep);
    }
    const double h01 = 0.5 * (hess[0][1] + hess[1][0]);
    const double det = hess[0][0] * hess[1][1] - h01 * h01;
    double dir[2];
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
        break;
      }
      dir[0] = -g[0] / gn * 0.5 * len;
      dir[1] = -g[1] / gn * 0.5 * len;
    }
    // At most half an edge per step, so that the tangent plane stays a fair chart of M0.
    const double dn = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1]);
    if (dn > 0.5 * len)
    {
      dir[0] *= 0.5 * len / dn;
      dir[1] *= 0.5 * len / dn;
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
      et = energy2(trial, nullptr);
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
    e = energy2(st, g);
    if (small)
    {
      break;
    }
  }
  if (st[0] == 0 && st[1] == 0)
  {
    return false;
  }
  // Onto M0; keep the move if the energy (at M0's point, normal at v unchanged) dropped,
  // else try half the displacement.
  for (int tries = 0; tries < 4; ++tries, st[0] *= 0.5, st[1] *= 0.5)
  {
    double y[3];
    for (int d = 0; d < 3; ++d)
    {
      y[d] = start.x[d] + st[0] * t1[d] + st[1] * t2[d];
    }
    this->moveTo(v, y);
    std::copy(start.n, start.n + 3, &this->QNormal[3 * v]);
    const double ep =
      cornerEnergy(terms, v, this->X + 3 * v, this->X, invL2, delta2, nullptr, nullptr);
    if (std::isfinite(ep) && ep < e0)
    {
      this->updateNormal(v);
      if (!keepMinimum)
      {
        return true;
      }
      double sumAfter, verdictAfter;
      const double minAfter = this->local(v, sumAfter, &verdictAfter);
      if (minAfter >= minBefore - 1e-12 && verdictAfter >= verdictBefore - 1e-12 &&
        (minAfter > minBefore + 1e-12 || verdictAfter > verdictBefore + 1e-12 ||
          sumAfter > sumBefore))
      {
        return true;
      }
    }
    this->restore(v, start);
  }
  return false;
}

// If a quad is (nearly) folded (Verdict's scaled Jacobian < margin), untangles the mesh where
// its quality (QuadSurface::quality) is below `margin`: vertex by vertex, colour by colour, each
// vertex near a bad quad (within `rings` quad rings, widened while the worst quad does not improve)
// minimises the untangling energy of its quad corners (cornerEnergy) in its tangent plane and is
// projected back onto M0. Vertices on polycube edges may leave the edge (the quads only have to lie
// on M0); corners move unless fixCorners. Stops when no quad is folded and every quad's quality is
// >= margin, when nothing improved for 10 sweeps at 16 rings, or after maxSweeps sweeps, and ends
// in the best state seen (fewest Verdict folds, then the highest worst quality, then the least
// quality below the margin). Returns the sweeps run (0: every Verdict SJ >= margin).
int untangleOnSurface(QuadSurface& qs, const hexshell::PolycubeQuadResult& res, bool fixCorners,
  double margin, int maxSweeps)
{
  std::vector<double> quality;
  const double verdictMin = qs.qualities(quality);
  double folded = std::min(verdictMin, 0.0);
  double worst = *std::min_element(quality.begin(), quality.end());
  if (verdictMin >= margin)
  {
    return 0; // no quad folded or nearly folded by Verdict's measure
  }
  const std::int64_t nv = qs.numberOfVertices(), nq = qs.numberOfQuads();
  std::vector<char> active(nv, 0);
  int rings = 2, stalled = 0, sweep = 0;
  double best = worst, bestSeen = worst, bestBelow = 0, bestFolded = folded;
  for (double q : quality)
  {
    bestBelow += std::min(q - margin, 0.0);
  }
  std::vector<double> bestState;
  qs.snapshot(bestState);
  for (; sweep < maxSweeps && (worst < margin || folded < 0); ++sweep)
  {
    // Active: vertices of bad quads, then `rings` rings of quads around them.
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
    const double epsilon = 1e-3;
    qs.forEachByColour([&](std::int64_t v) { return active[v] != 0; },
      [&](std::int64_t v) { qs.untangleVertex(v, fixCorners, epsilon); });
    folded = std::min(qs.qualities(quality), 0.0);
    worst = *std::min_element(quality.begin(), quality.end());
    double below = 0;
    for (double q : quality)
    {
      below += std::min(q - margin, 0.0);
    }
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

int vtkPolycubeQuadMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output polydata.");
    return 0;
  }
  hexshell::PreparedInput prepared(this, output);
  if (std::string why; !prepared.prepare(input, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  input = prepared.surface();

  // The surface, checked (closed, manifold triangles) for either method.
  hexshell::SurfaceReport report;
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> tris;
  auto checkSurface = [&]()
  {
    std::string why;
    if (!hexshell::checkClosedSurface(input, "The input surface", report, why, xyz, tris))
    {
      vtkErrorMacro(<< why);
      return false;
    }
    return true;
  };
  hexshell::PolycubeQuadResult res;
  double s = 0; // the lattice spacing (TriangleSplit: the mean quad edge length before smoothing)
  int k = 1;    // its subdivisions
  if (this->Method == vtkPolycubeQuadMesher::TRIANGLE_SPLIT)
  {
    // Phases 1-3 (TriangleSplit): three quads per triangle, each split k x k, k from the
    // target edge length (1 when automatic: as fine as M0's own triangles).
    this->SetProgressText("Splitting the triangles into quads");
    if (!checkSurface())
    {
      return 0;
    }
    // A quad's edges at k = 1: half edges of M0 (and, in an unpaired triangle, two from the
    // midpoints to the centroid, about 0.29 of an edge): about half the mean edge.
    const double base = 0.5 * hexshell::meanEdgeLength(input);
    const double kReal = this->TargetEdgeLength > 0 ? std::round(base / this->TargetEdgeLength) : 1;
    if (!(3.0 * static_cast<double>(tris.size()) * kReal * kReal <= 5e7))
    {
      vtkErrorMacro("TargetEdgeLength " << this->TargetEdgeLength << " would split each of the "
                                        << tris.size() << " triangles into " << 3 * kReal * kReal
                                        << " quads (more than 5e7 in all): give a larger "
                                           "TargetEdgeLength.");
      return 0;
    }
    k = std::max(1, static_cast<int>(kReal));
    s = base / k;
    res = hexshell::triangleSplitQuadMesh(xyz, tris, k);
    if (!res.ok())
    {
      vtkErrorMacro("Cannot build the quad mesh: " << res.message << ".");
      return 0;
    }
    this->UpdateProgress(0.8);
  }
  else
  {
    // Phase 1: validate the polycube map.
    this->SetProgressText("Checking the polycube map");
    vtkDataArray* pcArray = input->GetPointData()->GetArray("PolycubeCoordinates");
    vtkDataArray* labelArray = input->GetCellData()->GetArray("ChartLabel");
    vtkDataArray* uArray = input->GetFieldData()->GetArray("PolycubeLatticeSpacing");
    vtkDataArray* validArray = input->GetFieldData()->GetArray("PolycubeValid");
    if (!pcArray || pcArray->GetNumberOfComponents() != 3 ||
      pcArray->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      vtkErrorMacro("The input has no point array PolycubeCoordinates with 3 components per point: "
                    "give the output of Polycube Map (vtkPolycubeMap).");
      return 0;
    }
    if (!labelArray || labelArray->GetNumberOfComponents() != 1 ||
      labelArray->GetNumberOfTuples() != input->GetNumberOfCells())
    {
      vtkErrorMacro("The input has no cell array ChartLabel with one value per cell: give the "
                    "output of Polycube Map (vtkPolycubeMap).");
      return 0;
    }
    if (!uArray || uArray->GetNumberOfTuples() < 1 || !(uArray->GetTuple1(0) > 0))
    {
      vtkErrorMacro("The input has no positive field value PolycubeLatticeSpacing: give the "
                    "output of Polycube Map (vtkPolycubeMap).");
      return 0;
    }
    if (!validArray || validArray->GetNumberOfTuples() < 1)
    {
      vtkErrorMacro("The input has no field value PolycubeValid: give the output of Polycube Map "
                    "(vtkPolycubeMap).");
      return 0;
    }
    if (validArray->GetTuple1(0) != 1)
    {
      vtkErrorMacro("The polycube map is not valid (PolycubeValid = "
        << validArray->GetTuple1(0)
        << "): Polycube Map could not make every chart planar or h a bijection; fix the labeling "
           "(see its error messages) before meshing.");
      return 0;
    }
    if (!checkSurface())
    {
      return 0;
    }
    const vtkIdType nPts = input->GetNumberOfPoints();
    std::vector<double> pc(static_cast<std::size_t>(3 * nPts));
    for (vtkIdType i = 0; i < nPts; ++i)
    {
      pcArray->GetTuple(i, &pc[3 * i]);
    }
    std::vector<int> labels(tris.size());
    for (std::size_t t = 0; t < tris.size(); ++t)
    {
      labels[t] = static_cast<int>(labelArray->GetTuple1(static_cast<vtkIdType>(t)));
    }
    const double u = uArray->GetTuple1(0);
    this->UpdateProgress(0.1);

    // Phase 2: the lattice spacing. Automatic: about as many quad vertices as M0 has points
    // (a closed quad mesh has about as many vertices as quads, area(P0) / s^2).
    const double area = hexshell::polycubeArea(pc, tris);
    double target = this->TargetEdgeLength;
    if (target <= 0)
    {
      target = std::sqrt(area / static_cast<double>(nPts));
    }
    const double kReal = std::round(u / target);
    if (!(kReal < 1e6))
    {
      vtkErrorMacro("TargetEdgeLength " << target << " is too small for the polycube lattice "
                                        << "spacing " << u << " (more than 1e6 subdivisions).");
      return 0;
    }
    k = std::max(1, static_cast<int>(kReal));
    s = u / k;
    if (area / (s * s) > 5e7)
    {
      vtkErrorMacro("TargetEdgeLength "
        << target << " would give about " << area / (s * s)
        << " quads (more than 5e7): give a larger TargetEdgeLength.");
      return 0;
    }

    // Phase 3: the lattice quads (Core), with the point location threaded.
    this->SetProgressText("Locating the lattice points on P0");
    hexshell::PolycubeQuadParams params;
    params.latticeSpacing = s;
    params.parallelFor =
      [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body)
    { vtkSMPTools::For(0, n, [&body](std::int64_t b, std::int64_t e) { body(b, e); }); };
    params.progress = [this](double f) { this->UpdateProgress(0.1 + 0.7 * f); };
    res = hexshell::polycubeQuadMesh(xyz, pc, tris, labels, u, params);
    if (!res.ok())
    {
      vtkErrorMacro("Cannot build the quad mesh: " << res.message << ".");
      return 0;
    }
    this->UpdateProgress(0.8);
  }

  // Phase 4: optional untangling and fold-free smoothing on M0.
  if (this->Untangle || this->SmoothingIterations > 0)
  {
    this->SetProgressText("Untangling and smoothing the quad mesh on the surface");
    QuadSurface qs(xyz, tris, res);
    auto smooth = [&](double from, double to)
    {
      for (int it = 0; it < this->SmoothingIterations; ++it)
      {
        // The centroid move, else the minimiser of the corner energy (the untangler's step,
        // a barrier once no corner around the vertex folds), both under the smoothing's rule.
        qs.forEachByColour([](std::int64_t) { return true; },
          [&](std::int64_t v)
          {
            if (!qs.smoothVertex(v, this->FixCorners))
            {
              qs.untangleVertex(v, this->FixCorners, 1e-3, true);
            }
          });
        this->UpdateProgress(from + (to - from) * (it + 1) / this->SmoothingIterations);
      }
    };
    smooth(0.8, 0.85);
    if (this->Untangle)
    {
      // Untangle only if a quad is (nearly) folded after the smoothing (scaled Jacobian < 0.1;
      // rocker-arm's distortion-reduced map: 0.025 without, 0.350 with it), up to a
      // quality of 0.1 everywhere (a margin for the smoothing after it; higher margins were
      // measured to end lower on rocker-arm: 0.3 gave 0.09, 0.5 ran out of sweeps).
      const int sweeps = untangleOnSurface(qs, res, this->FixCorners, 0.1, 500);
      if (sweeps > 0)
      {
        smooth(0.9, 0.95);
      }
    }
  }

  // Phase 5: the output polydata.
  this->SetProgressText("Writing the quad mesh");
  const vtkIdType nOut = static_cast<vtkIdType>(res.points.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nOut);
  vtkNew<vtkDoubleArray> outPc;
  outPc->SetName("PolycubeCoordinates");
  outPc->SetNumberOfComponents(3);
  outPc->SetNumberOfTuples(nOut);
  for (vtkIdType i = 0; i < nOut; ++i)
  {
    points->SetPoint(i, &res.points[3 * i]);
    outPc->SetTuple(i, &res.polycube[3 * i]);
  }
  vtkNew<vtkIdTypeArray> outTri;
  outTri->SetName("SurfaceCellId");
  outTri->SetNumberOfTuples(nOut);
  for (vtkIdType i = 0; i < nOut; ++i)
  {
    outTri->SetValue(i, static_cast<vtkIdType>(res.vertexTriangle[i]));
  }
  vtkNew<vtkCellArray> quads;
  quads->AllocateExact(static_cast<vtkIdType>(res.quads.size()), 4 * res.quads.size());
  vtkNew<vtkIntArray> outLabel;
  outLabel->SetName("ChartLabel");
  outLabel->SetNumberOfTuples(static_cast<vtkIdType>(res.quads.size()));
  for (std::size_t q = 0; q < res.quads.size(); ++q)
  {
    const vtkIdType ids[4] = { res.quads[q][0], res.quads[q][1], res.quads[q][2], res.quads[q][3] };
    quads->InsertNextCell(4, ids);
    outLabel->SetValue(static_cast<vtkIdType>(q), res.quadLabel[q]);
  }
  output->SetPoints(points);
  output->SetPolys(quads);
  if (this->Method != vtkPolycubeQuadMesher::TRIANGLE_SPLIT)
  {
    output->GetPointData()->AddArray(outPc); // no polycube behind the split quads
  }
  output->GetPointData()->AddArray(outTri);
  output->GetCellData()->AddArray(outLabel);
  vtkNew<vtkDoubleArray> spacing;
  spacing->SetName("LatticeSpacing");
  spacing->InsertNextValue(s);
  output->GetFieldData()->AddArray(spacing);
  vtkNew<vtkIntArray> subdiv;
  subdiv->SetName("LatticeSubdivisions");
  subdiv->InsertNextValue(k);
  output->GetFieldData()->AddArray(subdiv);
  vtkNew<vtkIntArray> corners;
  corners->SetName("NumberOfCorners");
  corners->InsertNextValue(static_cast<int>(res.numberOfCorners));
  output->GetFieldData()->AddArray(corners);
  if (this->Method == vtkPolycubeQuadMesher::TRIANGLE_SPLIT)
  {
    vtkNew<vtkIntArray> paired;
    paired->SetName("PairedTriangles");
    paired->InsertNextValue(static_cast<int>(res.pairedTriangles));
    output->GetFieldData()->AddArray(paired);
  }
  vtkNew<vtkIntArray> irregular;
  irregular->SetName("IrregularVertices");
  irregular->InsertNextValue(static_cast<int>(res.irregularVertices));
  output->GetFieldData()->AddArray(irregular);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPolycubeQuadMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: "
     << (this->Method == vtkPolycubeQuadMesher::TRIANGLE_SPLIT ? "TriangleSplit"
                                                               : "PolycubeLattice")
     << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "FixCorners: " << this->FixCorners << "\n";
  os << indent << "Untangle: " << this->Untangle << "\n";
}
