// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Projected-Newton minimisation of the distortion energy over a valid P0 (see
// PolycubeDistortion.h).
#include "polycube/PolycubeDistortion.h"
#include "common/Abort.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexshell
{
namespace
{
/// One triangle with at least one free coordinate.
struct Element
{
  std::int64_t v[3];
  int pu, pv;        ///< global axes of the plane coordinates (q0 = x[pu], q1 = sign x[pv])
  double sign;       ///< the label's sign
  std::int64_t u[6]; ///< unknown of plane coordinate (j, r) at 2j + r, or -1 (held)
  double f[6];       ///< d q / d x of that coordinate (1 or the sign)
  double Dc[3][2];   ///< d J_rc / d q_{j,r} (from the reference inverse)
  double weight;     ///< scaled reference area (0: no energy, only the flip guard)
};

/// The triangle's plane coordinates, with the step `d` (unknowns) times `alpha` added.
void corners(const Element& e, const std::vector<double>& x, const std::vector<double>* d,
  double alpha, double q[3][2])
{
  for (int j = 0; j < 3; ++j)
  {
    q[j][0] = x[3 * e.v[j] + e.pu];
    q[j][1] = e.sign * x[3 * e.v[j] + e.pv];
    if (d)
    {
      for (int r = 0; r < 2; ++r)
      {
        const std::int64_t u = e.u[2 * j + r];
        if (u >= 0)
        {
          q[j][r] += alpha * e.f[2 * j + r] * (*d)[u];
        }
      }
    }
  }
}

/// det of the edge matrix [q1 - q0, q2 - q0].
double edgeDeterminant(const double q[3][2])
{
  return (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
}

void jacobian(const Element& e, const double q[3][2], double J[2][2])
{
  for (int r = 0; r < 2; ++r)
  {
    for (int c = 0; c < 2; ++c)
    {
      J[r][c] = e.Dc[0][c] * q[0][r] + e.Dc[1][c] * q[1][r] + e.Dc[2][c] * q[2][r];
    }
  }
}

/// Energy density |J|^2 / D + w (D + 1/D) of J (D = det J > 0) and, if asked, its gradient
/// and Hessian in vec J = (J00, J01, J10, J11).
double density(double w, const double J[2][2], Eigen::Vector4d* grad, Eigen::Matrix4d* hess)
{
  const double D = J[0][0] * J[1][1] - J[0][1] * J[1][0];
  const double F = J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[1][0] * J[1][0] + J[1][1] * J[1][1];
  const double iD = 1.0 / D, iD2 = iD * iD, iD3 = iD2 * iD;
  const double E = F * iD + w * (D + iD);
  if (!grad)
  {
    return E;
  }
  // d D / d vecJ = cof(J); the Hessian of D is constant (HD).
  const Eigen::Vector4d j(J[0][0], J[0][1], J[1][0], J[1][1]);
  const Eigen::Vector4d cof(J[1][1], -J[1][0], -J[0][1], J[0][0]);
  Eigen::Matrix4d HD = Eigen::Matrix4d::Zero();
  HD(0, 3) = HD(3, 0) = 1.0;
  HD(1, 2) = HD(2, 1) = -1.0;
  const Eigen::Matrix4d cc = cof * cof.transpose();
  *grad = 2.0 * iD * j - F * iD2 * cof + w * (1.0 - iD2) * cof;
  *hess = 2.0 * iD * Eigen::Matrix4d::Identity() -
    2.0 * iD2 * (j * cof.transpose() + cof * j.transpose()) + 2.0 * F * iD3 * cc - F * iD2 * HD +
    w * (2.0 * iD3 * cc + (1.0 - iD2) * HD);
  return E;
}

/// Energy of all elements at x + alpha d (infinite if a triangle is not positive).
double energy(double w, const std::vector<Element>& elems, const std::vector<double>& x,
  const std::vector<double>* d, double alpha)
{
  double E = 0;
  for (const Element& e : elems)
  {
    double q[3][2];
    corners(e, x, d, alpha, q);
    if (!(edgeDeterminant(q) > 0))
    {
      return std::numeric_limits<double>::infinity();
    }
    if (e.weight <= 0)
    {
      continue;
    }
    double J[2][2];
    jacobian(e, q, J);
    const double D = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if (!(D > 0))
    {
      return std::numeric_limits<double>::infinity();
    }
    E += e.weight * density(w, J, nullptr, nullptr);
  }
  return E;
}

/// Smallest alpha > 0 at which det(P + alpha dP) = 0 (infinity if none).
double firstDegeneracy(const Element& e, const std::vector<double>& x, const std::vector<double>& d)
{
  double q[3][2], p[3][2];
  corners(e, x, nullptr, 0.0, q);
  corners(e, x, &d, 1.0, p);
  const double P[2][2] = { { q[1][0] - q[0][0], q[2][0] - q[0][0] },
    { q[1][1] - q[0][1], q[2][1] - q[0][1] } };
  const double Q[2][2] = { { p[1][0] - p[0][0], p[2][0] - p[0][0] },
    { p[1][1] - p[0][1], p[2][1] - p[0][1] } };
  double dP[2][2];
  for (int r = 0; r < 2; ++r)
  {
    for (int c = 0; c < 2; ++c)
    {
      dP[r][c] = Q[r][c] - P[r][c];
    }
  }
  const double a = dP[0][0] * dP[1][1] - dP[0][1] * dP[1][0];
  const double b =
    P[0][0] * dP[1][1] + dP[0][0] * P[1][1] - P[0][1] * dP[1][0] - dP[0][1] * P[1][0];
  const double c = P[0][0] * P[1][1] - P[0][1] * P[1][0];
  const double inf = std::numeric_limits<double>::infinity();
  const double scale = std::abs(a) + std::abs(b) + std::abs(c);
  if (!(scale > 0))
  {
    return inf;
  }
  if (std::abs(a) <= 1e-14 * scale)
  {
    return b < 0 ? -c / b : inf;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0)
  {
    return inf;
  }
  // Numerically stable roots.
  const double sq = std::sqrt(disc);
  const double qq = -0.5 * (b + (b >= 0 ? sq : -sq));
  double best = inf;
  for (double r : { qq / a, qq != 0 ? c / qq : inf })
  {
    if (r > 0 && r < best)
    {
      best = r;
    }
  }
  return best;
}

/// The free coordinates of P0: 2 inside a chart, the edge's axis on a polycube edge, none at
/// a corner. unknownOf[3 v + c] is the unknown of coordinate c of vertex v (or -1).
struct Unknowns
{
  std::vector<std::int64_t> unknownOf;
  std::vector<std::int64_t> coordOfUnknown;
};

Unknowns freeUnknowns(const PolycubeMesh& mesh, const ChartStructure& cs)
{
  const std::int64_t nv = mesh.numberOfPoints;
  Unknowns un;
  un.unknownOf.assign(3 * nv, -1);
  for (std::int64_t v = 0; v < nv; ++v)
  {
    const auto& cv = cs.chartsOfVertex[v];
    if (cv.size() == 1)
    {
      const int a = labelAxis(cs.chartLabel[cv[0]]);
      for (int c : { (a + 1) % 3, (a + 2) % 3 })
      {
        un.unknownOf[3 * v + c] = static_cast<std::int64_t>(un.coordOfUnknown.size());
        un.coordOfUnknown.push_back(3 * v + c);
      }
    }
    else if (cv.size() == 2)
    {
      const int a0 = labelAxis(cs.chartLabel[cv[0]]), a1 = labelAxis(cs.chartLabel[cv[1]]);
      if (a0 != a1)
      {
        const int t = 3 - a0 - a1;
        un.unknownOf[3 * v + t] = static_cast<std::int64_t>(un.coordOfUnknown.size());
        un.coordOfUnknown.push_back(3 * v + t);
      }
    }
  }
  return un;
}

/// Per chart: its area on P0 (areaP) and on M0 (areaM). False where a triangle of P0 is
/// flipped or degenerate.
bool chartAreas(const PolycubeMesh& mesh, const ChartStructure& cs, const std::vector<int>& labels,
  const std::vector<double>& coords, std::vector<double>& areaP, std::vector<double>& areaM)
{
  const int nc = cs.numberOfCharts();
  areaP.assign(nc, 0.0);
  areaM.assign(nc, 0.0);
  for (std::size_t t = 0; t < mesh.tris.size(); ++t)
  {
    const int l = labels[t], a = labelAxis(l), pu = (a + 1) % 3, pv = (a + 2) % 3;
    const double* x0 = &coords[3 * mesh.tris[t][0]];
    const double* x1 = &coords[3 * mesh.tris[t][1]];
    const double* x2 = &coords[3 * mesh.tris[t][2]];
    const double area = 0.5 * labelSign(l) *
      ((x1[pu] - x0[pu]) * (x2[pv] - x0[pv]) - (x1[pv] - x0[pv]) * (x2[pu] - x0[pu]));
    if (!(area > 0))
    {
      return false;
    }
    areaP[cs.chartOfTriangle[t]] += area;
    areaM[cs.chartOfTriangle[t]] += mesh.area[t];
  }
  return true;
}

/// The reference of element e: its M0 triangle laid flat (r0 = 0, r1 = (l1, 0),
/// r2 = (x2, y2)) scaled by s; sets Dc and the weight (both 0 for a degenerate reference).
void setReference(const PolycubeMesh& mesh, double s, Element& e)
{
  const double* p0 = &mesh.xyz[3 * e.v[0]];
  const double* p1 = &mesh.xyz[3 * e.v[1]];
  const double* p2 = &mesh.xyz[3 * e.v[2]];
  const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  const double x2 = l1 > 0 ? (e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]) / l1 : 0.0;
  const double y2 =
    std::sqrt(std::max(0.0, e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2] - x2 * x2));
  const double R[2][2] = { { s * l1, s * x2 }, { 0.0, s * y2 } };
  const double det = R[0][0] * R[1][1] - R[0][1] * R[1][0];
  e.weight = 0;
  for (auto& row : e.Dc)
  {
    row[0] = row[1] = 0;
  }
  if (det > 1e-14 * (R[0][0] * R[0][0] + R[0][1] * R[0][1] + R[1][1] * R[1][1]))
  {
    const double Ri[2][2] = { { R[1][1] / det, -R[0][1] / det },
      { -R[1][0] / det, R[0][0] / det } };
    // J = [q1 - q0, q2 - q0] Ri: J_rc = sum_j Dc[j][c] q_{j,r}.
    for (int cc = 0; cc < 2; ++cc)
    {
      e.Dc[1][cc] = Ri[0][cc];
      e.Dc[2][cc] = Ri[1][cc];
      e.Dc[0][cc] = -Ri[0][cc] - Ri[1][cc];
    }
    e.weight = 0.5 * det;
  }
}

/// The elements: every triangle with a free coordinate, its reference scaled so that each
/// chart's total area equals its area on P0; `totalWeight` sums their weights.
std::vector<Element> makeElements(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<int>& labels, const std::vector<std::int64_t>& unknownOf,
  const std::vector<double>& areaP, const std::vector<double>& areaM, double& totalWeight)
{
  std::vector<Element> elems;
  totalWeight = 0;
  for (std::size_t t = 0; t < mesh.tris.size(); ++t)
  {
    Element e;
    const int l = labels[t], a = labelAxis(l);
    e.pu = (a + 1) % 3;
    e.pv = (a + 2) % 3;
    e.sign = labelSign(l);
    bool any = false;
    for (int j = 0; j < 3; ++j)
    {
      e.v[j] = mesh.tris[t][j];
      e.u[2 * j] = unknownOf[3 * e.v[j] + e.pu];
      e.u[2 * j + 1] = unknownOf[3 * e.v[j] + e.pv];
      e.f[2 * j] = 1.0;
      e.f[2 * j + 1] = e.sign;
      any = any || e.u[2 * j] >= 0 || e.u[2 * j + 1] >= 0;
    }
    if (!any)
    {
      continue; // three held corners: a constant
    }
    const int c = cs.chartOfTriangle[t];
    setReference(mesh, areaM[c] > 0 ? std::sqrt(areaP[c] / areaM[c]) : 0.0, e);
    totalWeight += e.weight;
    elems.push_back(e);
  }
  return elems;
}

/// The projected Newton system of one step: gradient g, the lower triangle of the
/// projected Hessian as triplets, its diagonal, and the factorisation reused across steps.
struct NewtonSystem
{
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::SparseMatrix<double> H;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analyzed = false;
  Eigen::VectorXd g, step;
  std::vector<double> diag;

  explicit NewtonSystem(std::int64_t n, std::size_t numberOfElements)
    : H(n, n)
    , g(n)
    , step(n)
  {
    trip.reserve(36 * numberOfElements);
  }
};

/// Element e's gradient and projected Hessian (eigenvalues clamped at 0) in its six plane
/// coordinates, at coords.
void elementDerivatives(const Element& e, double w, const std::vector<double>& coords,
  Eigen::Matrix<double, 6, 1>& gq, Eigen::Matrix<double, 6, 6>& Hq)
{
  double q[3][2], J[2][2];
  corners(e, coords, nullptr, 0.0, q);
  jacobian(e, q, J);
  Eigen::Vector4d gJ;
  Eigen::Matrix4d HJ;
  density(w, J, &gJ, &HJ);
  gJ *= e.weight;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(HJ);
  Eigen::Vector4d lam = eig.eigenvalues();
  for (int k = 0; k < 4; ++k)
  {
    lam[k] = std::max(lam[k], 0.0);
  }
  HJ = e.weight * eig.eigenvectors() * lam.asDiagonal() * eig.eigenvectors().transpose();
  // B: d vecJ / d q, vecJ index 2r + c, local coordinate 2j + r.
  Eigen::Matrix<double, 4, 6> B = Eigen::Matrix<double, 4, 6>::Zero();
  for (int r = 0; r < 2; ++r)
  {
    for (int c = 0; c < 2; ++c)
    {
      for (int jj = 0; jj < 3; ++jj)
      {
        B(2 * r + c, 2 * jj + r) = e.Dc[jj][c];
      }
    }
  }
  gq = B.transpose() * gJ;
  Hq = B.transpose() * HJ * B;
}

/// Gradient and projected Hessian of the energy over the unknowns at coords.
void assemble(const std::vector<Element>& elems, double w, const std::vector<double>& coords,
  std::int64_t n, NewtonSystem& ns)
{
  ns.trip.clear();
  ns.g.setZero();
  ns.diag.assign(n, 0.0);
  for (const Element& e : elems)
  {
    if (e.weight <= 0)
    {
      continue;
    }
    Eigen::Matrix<double, 6, 1> gq;
    Eigen::Matrix<double, 6, 6> Hq;
    elementDerivatives(e, w, coords, gq, Hq);
    for (int a = 0; a < 6; ++a)
    {
      const std::int64_t ua = e.u[a];
      if (ua < 0)
      {
        continue;
      }
      ns.g[ua] += e.f[a] * gq[a];
      for (int b = 0; b < 6; ++b)
      {
        const std::int64_t ub = e.u[b];
        if (ub >= 0 && ub <= ua)
        {
          ns.trip.emplace_back(
            static_cast<int>(ua), static_cast<int>(ub), e.f[a] * e.f[b] * Hq(a, b));
        }
      }
      ns.diag[ua] += Hq(a, a);
    }
  }
}

enum class NewtonSolve
{
  Solved,
  Stop,  ///< no curvature left to step along
  Failed ///< the system could not be factorised
};

/// The Newton step ns.step = -H^-1 g, with a small shift that keeps the projected Hessian
/// definite (its null modes: vertices whose triangles all project to zero curvature along
/// some direction), raised 100x per failed attempt.
NewtonSolve solveStep(std::int64_t n, NewtonSystem& ns)
{
  double meanDiag = 0;
  for (double v : ns.diag)
  {
    meanDiag += v;
  }
  meanDiag = meanDiag / static_cast<double>(n);
  if (!(meanDiag > 0) || !std::isfinite(meanDiag))
  {
    return NewtonSolve::Stop;
  }
  double mu = 1e-8 * meanDiag;
  for (int attempt = 0; attempt < 6; ++attempt, mu *= 100)
  {
    std::vector<Eigen::Triplet<double>> all = ns.trip;
    for (std::int64_t i = 0; i < n; ++i)
    {
      all.emplace_back(
        static_cast<int>(i), static_cast<int>(i), mu + 1e-12 * std::max(ns.diag[i], 0.0));
    }
    ns.H.setFromTriplets(all.begin(), all.end());
    if (!ns.analyzed)
    {
      ns.solver.analyzePattern(ns.H);
      ns.analyzed = true;
    }
    ns.solver.factorize(ns.H);
    if (ns.solver.info() != Eigen::Success)
    {
      continue;
    }
    ns.step = ns.solver.solve(-ns.g);
    if (ns.solver.info() == Eigen::Success && ns.step.allFinite())
    {
      return NewtonSolve::Solved;
    }
  }
  return NewtonSolve::Failed;
}

/// The line search along d from energy E (directional derivative `slope`): from 0.9 times the
/// first step at which a triangle degenerates (at most 1), halved until the energy decreases
/// enough (Armijo). Returns false when no step is accepted; else the step `alpha` and its
/// energy ENew.
bool lineSearch(double w, const std::vector<Element>& elems, const std::vector<double>& coords,
  const std::vector<double>& d, double E, double slope, double& alpha, double& ENew)
{
  double alphaMax = std::numeric_limits<double>::infinity();
  for (const Element& e : elems)
  {
    alphaMax = std::min(alphaMax, firstDegeneracy(e, coords, d));
  }
  alpha = std::min(1.0, 0.9 * alphaMax);
  ENew = std::numeric_limits<double>::infinity();
  for (int ls = 0; ls < 40; ++ls, alpha *= 0.5)
  {
    ENew = energy(w, elems, coords, &d, alpha);
    if (std::isfinite(ENew) && ENew <= E + 1e-4 * alpha * slope)
    {
      return true;
    }
  }
  return false;
}
}

DistortionReductionResult reduceDistortion(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<int>& labels, std::vector<double>& coords, int maximumIterations,
  double areaWeight, double relativeTolerance)
{
  DistortionReductionResult res;
  const std::int64_t nv = mesh.numberOfPoints;
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  if (static_cast<std::int64_t>(coords.size()) != 3 * nv ||
    static_cast<std::int64_t>(labels.size()) != nt ||
    static_cast<std::int64_t>(cs.chartOfTriangle.size()) != nt)
  {
    res.fail(Status::InvalidInput,
      "reduceDistortion: coordinates, labels and charts do not match the mesh");
    return res;
  }
  const Unknowns un = freeUnknowns(mesh, cs);
  const std::int64_t n = static_cast<std::int64_t>(un.coordOfUnknown.size());
  res.freeCoordinates = n;
  // Per chart: area on P0 / area on M0, the square of the reference scale.
  std::vector<double> areaP, areaM;
  if (!chartAreas(mesh, cs, labels, coords, areaP, areaM))
  {
    res.fail(Status::InvalidInput, "reduceDistortion: P0 has a flipped or degenerate triangle");
    return res;
  }
  const double w = areaWeight;
  const double identity[2][2] = { { 1.0, 0.0 }, { 0.0, 1.0 } };
  double totalWeight = 0;
  const std::vector<Element> elems =
    makeElements(mesh, cs, labels, un.unknownOf, areaP, areaM, totalWeight);
  double E = energy(w, elems, coords, nullptr, 0.0);
  const double norm = totalWeight > 0 ? totalWeight * density(w, identity, nullptr, nullptr) : 1.0;
  res.energyBefore = res.energyAfter = E / norm;
  if (n == 0 || !(totalWeight > 0))
  {
    return res;
  }
  if (!std::isfinite(E))
  {
    res.fail(Status::InvalidInput, "reduceDistortion: P0 has a flipped or degenerate triangle");
    return res;
  }
  NewtonSystem ns(n, elems.size());
  std::vector<double> d(n);
  for (int it = 0; it < maximumIterations; ++it)
  {
    pollAbort();
    assemble(elems, w, coords, n, ns);
    const NewtonSolve solved = solveStep(n, ns);
    if (solved == NewtonSolve::Failed)
    {
      res.fail(Status::Failed, "reduceDistortion: the Newton system could not be factorised");
    }
    if (solved != NewtonSolve::Solved)
    {
      break;
    }
    const double slope = ns.g.dot(ns.step);
    if (!(slope < 0))
    {
      break;
    }
    for (std::int64_t i = 0; i < n; ++i)
    {
      d[i] = ns.step[i];
    }
    double alpha = 0, ENew = 0;
    if (!lineSearch(w, elems, coords, d, E, slope, alpha, ENew))
    {
      break;
    }
    for (std::int64_t i = 0; i < n; ++i)
    {
      coords[un.coordOfUnknown[i]] += alpha * d[i];
    }
    ++res.iterations;
    const double drop = E - ENew;
    E = ENew;
    if (drop <= relativeTolerance * E)
    {
      break;
    }
  }
  res.energyAfter = E / norm;
  return res;
}
}
