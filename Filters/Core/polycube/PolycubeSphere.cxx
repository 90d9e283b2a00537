// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The single-cube labeling of a genus-0 surface (Polycube.h, computeCubeLabeling): the surface
// is flowed to a round sphere by conformalized mean-curvature flow (Kazhdan, Solomon and
// Ben-Chen 2012: the stiffness of the input, the mass of the current surface, one implicit step
// per iteration), and each triangle takes the cube face its direction on the sphere points to.
// The six charts are then the six faces of one cube, which is always a valid polycube of a
// genus-0 surface; each chart has four corners and a convex (rectangular) face, so that the
// positive-weight (Tutte) embedding of each chart inside its fixed boundary cannot fold.
#include "polycube/PolycubeSphere.h"

#include "polycube/PolycubeLabeling.h"
#include "polycube/PolycubeMesh.h"
#include "polycube/PolycubeWork.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <map>

namespace hexshell
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double triangleArea(const std::vector<double>& x, const Triangle& t)
{
  const double* p0 = &x[3 * t[0]];
  const double* p1 = &x[3 * t[1]];
  const double* p2 = &x[3 * t[2]];
  const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  const double c[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
    e1[0] * e2[1] - e1[1] * e2[0] };
  return 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

/// Centre the surface at its area centroid and scale it to the area of the unit sphere.
void normalize(const PolycubeMesh& mesh, std::vector<double>& x)
{
  double c[3] = { 0, 0, 0 }, total = 0;
  for (const Triangle& t : mesh.tris)
  {
    const double a = triangleArea(x, t);
    total += a;
    for (int k = 0; k < 3; ++k)
    {
      for (int d = 0; d < 3; ++d)
      {
        c[d] += a * x[3 * t[k] + d] / 3.0;
      }
    }
  }
  if (!(total > 0))
  {
    return;
  }
  const double s = std::sqrt(4.0 * Pi / total);
  for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      x[3 * v + d] = (x[3 * v + d] - c[d] / total) * s;
    }
  }
}

/// Stiffness of the flow: the true cotangent weights of the input, not polycubeEdgeWeight's
/// clamped ones (the flow needs them to be conformal; clamped, a UV sphere's skinny polar
/// triangles keep it from rounding).
Eigen::SparseMatrix<double> flowStiffness(const PolycubeMesh& mesh)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  const std::int64_t nv = mesh.numberOfPoints;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(12 * nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const double w = 0.5 * std::max(std::min(oppositeCotangent(mesh.xyz, mesh.tris[t], i), 1e3), -1e3);
      const std::int64_t a = mesh.tris[t][i], b = mesh.tris[t][(i + 1) % 3];
      trip.emplace_back(a, a, w);
      trip.emplace_back(b, b, w);
      trip.emplace_back(a, b, -w);
      trip.emplace_back(b, a, -w);
    }
  }
  Eigen::SparseMatrix<double> L(nv, nv);
  L.setFromTriplets(trip.begin(), trip.end());
  return L;
}

/// Lumped mass of each vertex: a third of the area of each triangle around it in x.
Eigen::VectorXd lumpedMass(const PolycubeMesh& mesh, const std::vector<double>& x)
{
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(mesh.numberOfPoints);
  for (const Triangle& t : mesh.tris)
  {
    const double a = std::max(triangleArea(x, t), 1e-12) / 3.0;
    for (int k = 0; k < 3; ++k)
    {
      mass[t[k]] += a;
    }
  }
  return mass;
}

/// Roundness: the spread (max - min) / max of |x| (0 on a sphere about the origin).
double radiusSpread(const std::vector<double>& x, std::int64_t nv)
{
  double lo = 1e300, hi = 0;
  for (std::int64_t v = 0; v < nv; ++v)
  {
    const double r = std::sqrt(x[3 * v] * x[3 * v] + x[3 * v + 1] * x[3 * v + 1] +
      x[3 * v + 2] * x[3 * v + 2]);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  return hi > 0 ? (hi - lo) / hi : 1.0;
}

/// Conformalized mean-curvature flow of x (the normalized input): stiffness L of the input,
/// fixed, mass M of the current surface; (M + dt L) x' = M x, renormalised each step, until
/// the radii spread less than 2% or after 40 steps. Returns the final spread.
double flowToSphere(const PolycubeMesh& mesh, std::vector<double>& x, const ProgressFunction& progress)
{
  const std::int64_t nv = mesh.numberOfPoints;
  const Eigen::SparseMatrix<double> L = flowStiffness(mesh);
  const double dt = 1.0;
  const int iterations = 40;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  double spread = 1.0;
  for (int it = 0; it < iterations; ++it)
  {
    // A factorization and a solve per step.
    chargeWork(4.0 * solveWork * static_cast<double>(nv));
    if (progress)
    {
      progress(0.4 * it / iterations, "flow to a sphere");
    }
    const Eigen::VectorXd mass = lumpedMass(mesh, x);
    Eigen::SparseMatrix<double> A = dt * L;
    for (std::int64_t v = 0; v < nv; ++v)
    {
      A.coeffRef(v, v) += mass[v];
    }
    if (it == 0)
    {
      solver.analyzePattern(A);
    }
    solver.factorize(A);
    if (solver.info() != Eigen::Success)
    {
      break;
    }
    Eigen::MatrixXd rhs(nv, 3);
    for (std::int64_t v = 0; v < nv; ++v)
    {
      for (int d = 0; d < 3; ++d)
      {
        rhs(v, d) = mass[v] * x[3 * v + d];
      }
    }
    const Eigen::MatrixXd sol = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !sol.allFinite())
    {
      break;
    }
    for (std::int64_t v = 0; v < nv; ++v)
    {
      for (int d = 0; d < 3; ++d)
      {
        x[3 * v + d] = sol(v, d);
      }
    }
    normalize(mesh, x);
    spread = radiusSpread(x, nv);
    if (spread < 0.02)
    {
      break;
    }
  }
  return spread;
}

/// The sphere's triangles: the unit direction of each (the mean of its corners' directions)
/// and its area and edge lengths on the sphere.
struct SphereTriangles
{
  std::vector<std::array<double, 3>> dir;
  std::vector<double> area;
  std::vector<std::array<double, 3>> edge;
};

SphereTriangles sphereTriangles(const PolycubeMesh& mesh, const std::vector<double>& x)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  SphereTriangles s;
  s.dir.resize(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    double c[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      const double* p = &x[3 * mesh.tris[t][k]];
      const double r = std::max(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1e-300);
      for (int d = 0; d < 3; ++d)
      {
        c[d] += p[d] / r;
      }
    }
    const double r = std::max(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), 1e-300);
    for (int d = 0; d < 3; ++d)
    {
      s.dir[t][d] = c[d] / r;
    }
  }
  s.area.resize(nt);
  s.edge.resize(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    s.area[t] = triangleArea(x, mesh.tris[t]);
    for (int i = 0; i < 3; ++i)
    {
      const double* a = &x[3 * mesh.tris[t][i]];
      const double* b = &x[3 * mesh.tris[t][(i + 1) % 3]];
      s.edge[t][i] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]));
    }
  }
  return s;
}

/// A few sweeps of iterated conditional modes with a boundary-length term, so that the chart
/// boundaries are not jagged at the triangle scale. On the unit sphere a cube face has an area
/// of about 2.1 and a perimeter of about 5.3: the boundary weight straightens the boundaries at
/// the triangle scale without moving them far.
void smoothCubeLabels(const PolycubeMesh& mesh, const SphereTriangles& s, std::vector<int>& labels)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  const double ell = 0.02;
  auto cost = [&](std::int64_t t, int l) {
    double c = s.area[t] * (1.0 - labelSign(l) * s.dir[t][labelAxis(l)]);
    for (int i = 0; i < 3; ++i)
    {
      const int ln = labels[mesh.adjacent[t][i]];
      if (ln != l)
      {
        c += ell * s.edge[t][i] + (labelsOpposite(ln, l) ? 1e30 : 0.0);
      }
    }
    return c;
  };
  for (int sweep = 0; sweep < 10; ++sweep)
  {
    std::int64_t changed = 0;
    for (std::int64_t t = 0; t < nt; ++t)
    {
      const int best = cheapestLabel(labels[t], [&](int l) { return cost(t, l); });
      if (best != labels[t])
      {
        labels[t] = best;
        ++changed;
      }
    }
    if (!changed)
    {
      break;
    }
  }
}

/// The triangles of every chart but the largest of its label (a stray piece) take the most
/// common label across their edges, never an opposite one. Returns whether a label changed.
bool absorbStrayPieces(const PolycubeMesh& mesh, const ChartStructure& cs, std::vector<int>& labels)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  std::vector<int> largest(6, -1);
  for (int c = 0; c < cs.numberOfCharts(); ++c)
  {
    const int l = cs.chartLabel[c];
    if (largest[l] < 0 || cs.chartArea[c] > cs.chartArea[largest[l]])
    {
      largest[l] = c;
    }
  }
  bool changed = false;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    const int c = cs.chartOfTriangle[t];
    if (c == largest[cs.chartLabel[c]])
    {
      continue;
    }
    int count[6] = { 0, 0, 0, 0, 0, 0 };
    for (int i = 0; i < 3; ++i)
    {
      const std::int64_t n = mesh.adjacent[t][i];
      if (cs.chartOfTriangle[n] != c)
      {
        ++count[labels[n]];
      }
    }
    int best = -1;
    for (int l = 0; l < 6; ++l)
    {
      if (count[l] > 0 && !labelsOpposite(l, labels[t]) && (best < 0 || count[l] > count[best]))
      {
        best = l;
      }
    }
    if (best >= 0)
    {
      labels[t] = best;
      changed = true;
    }
  }
  return changed;
}

/// The target geometry of the embedding: the sphere x at the model's area and centroid, so
/// that the cube has about the model's size (the lattice spacing is in model units).
void sphereTarget(const PolycubeMesh& mesh, const std::vector<double>& x, std::vector<double>& target)
{
  const std::int64_t nv = mesh.numberOfPoints;
  double c[3] = { 0, 0, 0 };
  for (std::int64_t v = 0; v < nv; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      c[d] += mesh.xyz[3 * v + d] / static_cast<double>(nv);
    }
  }
  const double R = std::sqrt(mesh.totalArea / (4.0 * Pi));
  target.resize(3 * nv);
  for (std::int64_t v = 0; v < nv; ++v)
  {
    const double* p = &x[3 * v];
    const double r = std::max(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1e-300);
    for (int d = 0; d < 3; ++d)
    {
      target[3 * v + d] = c[d] + R * p[d] / r;
    }
  }
}
}

std::vector<int> computeCubeLabeling(const PolycubeMesh& mesh, std::vector<double>& target,
  double* roundness, const ProgressFunction& progress)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());

  // Phase 1: the flow to a sphere.
  std::vector<double> x = mesh.xyz;
  normalize(mesh, x);
  const double spread = flowToSphere(mesh, x, progress);
  if (roundness)
  {
    *roundness = spread;
  }

  // Phase 2: the labels by the cube face each triangle's direction points to, smoothed.
  const SphereTriangles s = sphereTriangles(mesh, x);
  std::vector<int> labels(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    labels[t] = nearestLabel(s.dir[t].data());
  }
  smoothCubeLabels(mesh, s, labels);

  // Phase 3: one chart per label (the largest piece keeps the label), and no chord (an inner
  // edge of a chart whose two ends touch one neighbour chart: the part it cuts off would
  // collapse on the cube's edge).
  for (int round = 0; round < 50; ++round)
  {
    if (progress)
    {
      progress(0.45 + 0.1 * round / 50.0, "cube labeling repairs");
    }
    const ChartStructure cs = analyzeCharts(mesh, labels);
    if (absorbStrayPieces(mesh, cs, labels))
    {
      continue;
    }
    if (!repairChords(mesh, cs, labels, true))
    {
      break;
    }
  }
  sphereTarget(mesh, x, target);
  return labels;
}

double flowSurfaceToSphere(
  const PolycubeMesh& mesh, std::vector<double>& x, const ProgressFunction& progress)
{
  x = mesh.xyz;
  normalize(mesh, x);
  return flowToSphere(mesh, x, progress);
}
}
