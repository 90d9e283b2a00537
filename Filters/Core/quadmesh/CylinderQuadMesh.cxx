// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "quadmesh/CylinderQuadMesh.h"

#include "quadmesh/SphereQuadMesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace hexshell
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int Meridians = 64;
constexpr int Latitudes = 4096;

// The Moebius transformation of the unit sphere that sends direction a to the north pole
// (0, 0, 1) and direction b to the south pole: the rotation R (a to the north pole), then the
// stereographic projection from the north pole, a translation by -w0 (w0: the image of R b)
// and the projection back.
struct PoleFrame
{
  double r[3][3];
  double w0[2] = { 0, 0 };
  double north[3], south[3]; // a and b themselves: the poles map back exactly

  static void project(const double y[3], double uv[2])
  {
    const double d = std::max(1e-300, 1.0 - y[2]);
    uv[0] = y[0] / d;
    uv[1] = y[1] / d;
  }
  static void unproject(const double uv[2], double y[3])
  {
    const double q = uv[0] * uv[0] + uv[1] * uv[1];
    y[0] = 2 * uv[0] / (1 + q);
    y[1] = 2 * uv[1] / (1 + q);
    y[2] = (q - 1) / (1 + q);
  }
  PoleFrame(const double a[3], const double b[3])
  {
    std::copy(a, a + 3, north);
    std::copy(b, b + 3, south);
    // Rows e1, e2, e3 = a, right-handed.
    const double* e3 = a;
    double t[3] = { 1, 0, 0 };
    if (std::fabs(e3[0]) > 0.6)
    {
      t[0] = 0;
      t[1] = 1;
    }
    const double d = t[0] * e3[0] + t[1] * e3[1] + t[2] * e3[2];
    double e1[3] = { t[0] - d * e3[0], t[1] - d * e3[1], t[2] - d * e3[2] };
    const double l = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (double& c : e1)
    {
      c /= l;
    }
    const double e2[3] = { e3[1] * e1[2] - e3[2] * e1[1], e3[2] * e1[0] - e3[0] * e1[2],
      e3[0] * e1[1] - e3[1] * e1[0] };
    for (int k = 0; k < 3; ++k)
    {
      r[0][k] = e1[k];
      r[1][k] = e2[k];
      r[2][k] = e3[k];
    }
    double y[3];
    rotate(b, y);
    project(y, w0);
  }
  void rotate(const double s[3], double y[3]) const
  {
    for (int i = 0; i < 3; ++i)
    {
      y[i] = r[i][0] * s[0] + r[i][1] * s[1] + r[i][2] * s[2];
    }
  }
  // The original sphere's direction s to the normalised sphere.
  void forward(const double s[3], double n[3]) const
  {
    double y[3];
    rotate(s, y);
    if (y[2] > 1 - 1e-15)
    {
      n[0] = n[1] = 0;
      n[2] = 1;
      return;
    }
    double uv[2];
    project(y, uv);
    uv[0] -= w0[0];
    uv[1] -= w0[1];
    unproject(uv, n);
  }
  // The normalised sphere's direction n back to the original sphere.
  void inverse(const double n[3], double s[3]) const
  {
    if (n[2] > 1 - 1e-15 || n[2] < -1 + 1e-15)
    {
      std::copy(n[2] > 0 ? north : south, (n[2] > 0 ? north : south) + 3, s);
      return;
    }
    double y[3] = { 0, 0, 1 };
    if (n[2] < 1 - 1e-15)
    {
      double uv[2];
      project(n, uv);
      uv[0] += w0[0];
      uv[1] += w0[1];
      unproject(uv, y);
    }
    for (int i = 0; i < 3; ++i)
    {
      s[i] = r[0][i] * y[0] + r[1][i] * y[1] + r[2][i] * y[2];
    }
  }
};

double distance(const double* a, const double* b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The latitude profile of the surface on the normalised sphere: at polar angle theta[i], the
// mean arc length sigma[i] of the surface along the meridians from the north pole and the
// length circ[i] of the latitude circle's image.
struct Profile
{
  std::vector<double> theta, sigma, circ;

  // theta where sigma = s (sigma is non-decreasing; linear between samples).
  double thetaAt(double s) const { return interpolate(sigma, theta, s); }
  // sigma at theta = th (theta is increasing).
  double sigmaAt(double th) const { return interpolate(theta, sigma, th); }
  // The circumference of the latitude circle at sigma = s.
  double circAt(double s) const { return interpolate(sigma, circ, s); }

private:
  // y at x on the piecewise-linear curve through (xs[i], ys[i]), xs non-decreasing, clamped to
  // the ends; where xs repeats a value, the first sample's y.
  static double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x)
  {
    if (x <= xs.front())
    {
      return ys.front();
    }
    if (x >= xs.back())
    {
      return ys.back();
    }
    const auto it = std::upper_bound(xs.begin(), xs.end(), x);
    const std::size_t i = static_cast<std::size_t>(it - xs.begin());
    const double d = xs[i] - xs[i - 1];
    const double t = d > 0 ? (x - xs[i - 1]) / d : 0;
    return ys[i - 1] + t * (ys[i] - ys[i - 1]);
  }
};

// The surface point of the normalised sphere's direction n; false where the map holds none.
bool toSurface(const SphereMapLocator& locator, const PoleFrame& frame, const double n[3],
  double x[3], std::int64_t* triangle = nullptr)
{
  double s[3], w[3];
  frame.inverse(n, s);
  const std::int64_t t = locator.locate(s, w);
  if (t < 0)
  {
    return false;
  }
  locator.surfacePoint(t, w, x);
  if (triangle)
  {
    *triangle = t;
  }
  return true;
}

void direction(double theta, double phi, double n[3])
{
  n[0] = std::sin(theta) * std::cos(phi);
  n[1] = std::sin(theta) * std::sin(phi);
  n[2] = std::cos(theta);
}

// The poles: the vertices at the two ends of the principal axis of the vertices, or those
// nearest the given points.
void choosePoles(const std::vector<double>& xyz, const CylinderQuadParams& params,
  CylinderQuadResult& r)
{
  const std::int64_t nv = static_cast<std::int64_t>(xyz.size() / 3);
  if (params.givenPoles)
  {
    for (int p = 0; p < 2; ++p)
    {
      double best = -1;
      for (std::int64_t v = 0; v < nv; ++v)
      {
        const double d = distance(&xyz[3 * v], params.poles + 3 * p);
        if (best < 0 || d < best)
        {
          best = d;
          r.poleVertex[p] = v;
        }
      }
    }
  }
  else
  {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::int64_t v = 0; v < nv; ++v)
    {
      mean += Eigen::Vector3d(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]);
    }
    mean /= std::max<double>(1, nv);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::int64_t v = 0; v < nv; ++v)
    {
      const Eigen::Vector3d d = Eigen::Vector3d(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]) - mean;
      cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3d axis = eig.eigenvectors().col(2);
    int big = 0;
    for (int k = 1; k < 3; ++k)
    {
      big = std::fabs(axis[k]) > std::fabs(axis[big]) ? k : big;
    }
    if (axis[big] < 0) // a sign that does not depend on the solver
    {
      axis = -axis;
    }
    double lo = 0, hi = 0;
    for (std::int64_t v = 0; v < nv; ++v)
    {
      const double h = axis.dot(Eigen::Vector3d(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]));
      if (r.poleVertex[0] < 0 || h > hi)
      {
        hi = h;
        r.poleVertex[0] = v;
      }
      if (r.poleVertex[1] < 0 || h < lo)
      {
        lo = h;
        r.poleVertex[1] = v;
      }
    }
  }
  const double* n = &xyz[3 * r.poleVertex[0]];
  const double* s = &xyz[3 * r.poleVertex[1]];
  const double l = distance(n, s);
  for (int k = 0; k < 3 && l > 0; ++k)
  {
    r.axis[k] = (n[k] - s[k]) / l;
  }
}

// The cap's layout in disk coordinates (model units, radius `radius`): the central square of
// s x s cells and `rings` rings of 4 s quads out to the rim, whose vertex j lies at angle
// phi0 + 2 pi j / (4 s). Appends the points; `rim` receives the ids of the rim's vertices
// (given: the side's row), `corners` the square's four corners.
struct CapGrid
{
  std::vector<double> disk;               // 2 per vertex
  std::vector<std::int64_t> ids;          // global id per local vertex
  std::vector<std::array<int, 4>> quads;  // local ids, counter-clockwise in (x, y)
  std::array<int, 4> corners{};
};

CapGrid capGrid(int s, int rings, double radius, double squareFraction, double phi0)
{
  CapGrid g;
  const int m = 4 * s;
  const double a = squareFraction * radius;
  auto add = [&](double x, double y)
  {
    g.disk.push_back(x);
    g.disk.push_back(y);
    return static_cast<int>(g.disk.size() / 2 - 1);
  };
  std::vector<int> square((s + 1) * (s + 1));
  for (int i = 0; i <= s; ++i)
  {
    for (int k = 0; k <= s; ++k)
    {
      square[i * (s + 1) + k] = add(-a + 2 * a * i / s, -a + 2 * a * k / s);
    }
  }
  auto sq = [&](int i, int k) { return square[i * (s + 1) + k]; };
  for (int i = 0; i < s; ++i)
  {
    for (int k = 0; k < s; ++k)
    {
      g.quads.push_back({ sq(i, k), sq(i + 1, k), sq(i + 1, k + 1), sq(i, k + 1) });
    }
  }
  g.corners = { sq(s, 0), sq(s, s), sq(0, s), sq(0, 0) };
  // The square's boundary counter-clockwise from its corner (a, -a), at angle -pi/4.
  std::vector<std::vector<int>> ring(rings + 1, std::vector<int>(m));
  for (int j = 0; j < m; ++j)
  {
    const int e = j / s, o = j % s;
    ring[0][j] = e == 0 ? sq(s, o) : e == 1 ? sq(s - o, s) : e == 2 ? sq(0, s - o) : sq(o, 0);
  }
  for (int r = 1; r <= rings; ++r)
  {
    const double t = static_cast<double>(r) / rings;
    for (int j = 0; j < m; ++j)
    {
      const double* b = &g.disk[2 * ring[0][j]];
      const double phi = phi0 + 2 * Pi * j / m;
      ring[r][j] = add((1 - t) * b[0] + t * radius * std::cos(phi),
        (1 - t) * b[1] + t * radius * std::sin(phi));
    }
  }
  for (int r = 0; r < rings; ++r)
  {
    for (int j = 0; j < m; ++j)
    {
      const int j1 = (j + 1) % m;
      g.quads.push_back({ ring[r][j], ring[r + 1][j], ring[r + 1][j1], ring[r][j1] });
    }
  }
  g.ids.assign(g.disk.size() / 2, -1);
  // The rim's local ids, in order, are the last m vertices.
  return g;
}

/// Phase 2: the latitude profile of the surface seen from the poles, on a Mercator spacing of
/// the polar angle (dense at both poles, where a Moebius translation may have gathered much of
/// the surface). False, with r failed, where the sphere map leaves a gap.
bool measureProfile(const SphereMapLocator& locator, const PoleFrame& frame, Profile& prof, CylinderQuadResult& r)
{
  std::vector<double> prev(3 * Meridians), cur(3 * Meridians);
  for (int i = 0; i <= Latitudes + 1; ++i)
  {
    double theta = 0;
    if (i > Latitudes)
    {
      theta = Pi;
    }
    else if (i > 0)
    {
      const double y = -10.0 + 20.0 * (i - 1) / (Latitudes - 1);
      theta = 2 * std::atan(std::exp(y));
    }
    double arc = 0, circ = 0;
    for (int k = 0; k < Meridians; ++k)
    {
      double n[3];
      direction(theta, 2 * Pi * k / Meridians, n);
      if (!toSurface(locator, frame, n, &cur[3 * k]))
      {
        r.fail(Status::InvalidInput,
          "the sphere map does not cover the sphere (no triangle holds the meridian sample at "
          "polar angle " + std::to_string(theta) + ")");
        return false;
      }
      if (i > 0)
      {
        arc += distance(&cur[3 * k], &prev[3 * k]);
      }
    }
    for (int k = 0; k < Meridians; ++k)
    {
      circ += distance(&cur[3 * k], &cur[3 * ((k + 1) % Meridians)]);
    }
    prof.theta.push_back(theta);
    prof.sigma.push_back(i == 0 ? 0.0 : prof.sigma.back() + arc / Meridians);
    prof.circ.push_back(circ);
    prev.swap(cur);
  }
  r.length = prof.sigma.back();
  return true;
}

/// Where the side ends (arc lengths from the north pole) and how many columns it has.
struct Layout
{
  double sTop = 0, sBottom = 0; ///< the side's rows run from sigma = sTop to sBottom
  int s = 2;                    ///< quads along each side of a cap's square
  int m = 8;                    ///< the side's columns (4 s)
  double frac = 0.5;            ///< the cap square's half-width / the cap's radius
};

/// The edge length to aim for: TargetEdgeLength, or the surface's mean edge capped at 2% of
/// its bounding-box diagonal.
double targetEdge(const std::vector<double>& xyz, const std::vector<Triangle>& tris, const CylinderQuadParams& params)
{
  if (params.targetEdgeLength > 0)
  {
    return params.targetEdgeLength;
  }
  double edges = 0;
  for (const Triangle& t : tris)
  {
    for (int i = 0; i < 3; ++i)
    {
      edges += distance(&xyz[3 * t[i]], &xyz[3 * t[(i + 1) % 3]]);
    }
  }
  double lo[3] = { xyz[0], xyz[1], xyz[2] }, hi[3] = { xyz[0], xyz[1], xyz[2] };
  for (std::size_t i = 0; i < xyz.size(); ++i)
  {
    lo[i % 3] = std::min(lo[i % 3], xyz[i]);
    hi[i % 3] = std::max(hi[i % 3], xyz[i]);
  }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
    (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  return std::min(edges / (3.0 * tris.size()), 0.02 * diagonal);
}

/// Phase 3: the caps' edges, the columns and rows of the side, the caps' rings (in r).
Layout chooseLayout(const Profile& prof, double h, const CylinderQuadParams& params, CylinderQuadResult& r)
{
  const double length = r.length;
  // A cap ends where its circle's circumference stops growing: where dC/dsigma, over a window
  // of +-h, first falls to a quarter of a flat disk's 2 pi.
  auto capEdge = [&](bool north)
  {
    const double step = std::max(1e-3 * h, length / 4096.0);
    for (double sig = 2 * h; sig < 0.4 * length; sig += step)
    {
      const double a = north ? sig - h : length - sig + h, b = north ? sig + h : length - sig - h;
      if (std::fabs(prof.circAt(b) - prof.circAt(a)) <= 0.25 * 2 * Pi * 2 * h)
      {
        return sig;
      }
    }
    return 0.4 * length;
  };
  Layout L;
  r.capRadius[0] = capEdge(true);
  r.capRadius[1] = capEdge(false);
  L.sTop = r.capRadius[0];
  L.sBottom = length - r.capRadius[1];
  double circSum = 0, circWeight = 0;
  for (std::size_t i = 1; i < prof.sigma.size(); ++i)
  {
    const double s = 0.5 * (prof.sigma[i] + prof.sigma[i - 1]);
    if (s >= L.sTop && s <= L.sBottom)
    {
      const double ds = prof.sigma[i] - prof.sigma[i - 1];
      circSum += ds * 0.5 * (prof.circ[i] + prof.circ[i - 1]);
      circWeight += ds;
    }
  }
  const double circMean = circWeight > 0 ? circSum / circWeight : prof.circ[prof.circ.size() / 2];
  const int s = static_cast<int>(std::lround(circMean / (4 * h)));
  L.s = std::max(std::max(2, params.minimumColumns / 4), std::min(params.maximumColumns / 4, s));
  L.m = 4 * L.s;
  r.columns = L.m;
  r.rows = std::max(1, static_cast<int>(std::lround((L.sBottom - L.sTop) / (circMean / L.m))));
  r.height = 2 * Pi * (L.sBottom - L.sTop) / circMean;
  L.frac = std::min(0.65, std::max(0.1, params.squareFraction));
  for (int c = 0; c < 2; ++c)
  {
    const double radius = r.capRadius[c];
    const double a = L.frac * radius;
    const double spacing = 0.5 * (2 * a / L.s + 2 * Pi * radius / L.m);
    r.rings[c] = std::max(1, static_cast<int>(std::lround((radius - a) / spacing)));
  }
  return L;
}

/// Phase 4: the grid on the normalised sphere (3 per vertex): the side's rows (vertex
/// (row, column)), then each cap's square and inner rings (the outermost ring is the side's
/// first or last row); its quads and irregular vertices go to r.
std::vector<double> gridOnSphere(const Profile& prof, const Layout& L, double phi0, CylinderQuadResult& r)
{
  const int m = L.m;
  std::vector<double> nsphere;
  auto addVertex = [&](double theta, double phi)
  {
    double n[3];
    direction(theta, phi, n);
    nsphere.insert(nsphere.end(), n, n + 3);
    return static_cast<std::int64_t>(nsphere.size() / 3 - 1);
  };
  for (int row = 0; row <= r.rows; ++row)
  {
    const double theta = prof.thetaAt(L.sTop + (L.sBottom - L.sTop) * row / r.rows);
    for (int c = 0; c < m; ++c)
    {
      addVertex(theta, phi0 + 2 * Pi * c / m);
    }
  }
  auto side = [&](int row, int c) -> std::int64_t { return row * m + (c % m); };
  for (int row = 0; row < r.rows; ++row)
  {
    for (int c = 0; c < m; ++c)
    {
      const std::int64_t q[4] = { side(row, c), side(row + 1, c), side(row + 1, c + 1),
        side(row, c + 1) };
      r.quads.insert(r.quads.end(), q, q + 4);
    }
  }
  for (int cap = 0; cap < 2; ++cap)
  {
    CapGrid g = capGrid(L.s, r.rings[cap], r.capRadius[cap], L.frac, phi0);
    const int nLocal = static_cast<int>(g.ids.size());
    const int rimRow = cap == 0 ? 0 : r.rows;
    for (int v = 0; v < nLocal; ++v)
    {
      if (v >= nLocal - m) // the rim: the side's row
      {
        g.ids[v] = side(rimRow, v - (nLocal - m));
        continue;
      }
      const double x = g.disk[2 * v], y = g.disk[2 * v + 1];
      const double rho = std::hypot(x, y);
      const double theta = prof.thetaAt(cap == 0 ? rho : r.length - rho);
      g.ids[v] = addVertex(theta, rho > 0 ? std::atan2(y, x) : 0.0);
    }
    for (const auto& q : g.quads)
    {
      // Counter-clockwise in (x, y) faces outward at the north pole, inward at the south.
      std::int64_t ids[4] = { g.ids[q[0]], g.ids[q[1]], g.ids[q[2]], g.ids[q[3]] };
      if (cap == 1)
      {
        std::swap(ids[1], ids[3]);
      }
      r.quads.insert(r.quads.end(), ids, ids + 4);
    }
    for (int c : g.corners)
    {
      r.irregular.push_back(g.ids[c]);
    }
  }
  return nsphere;
}

/// Phase 5 (end): each vertex's cylinder coordinates from its final place on the sphere.
void cylinderCoordinates(const PoleFrame& frame, const Profile& prof, const Layout& L,
  const std::vector<double>& onSphere, CylinderQuadResult& r)
{
  const std::int64_t nq = static_cast<std::int64_t>(onSphere.size() / 3);
  r.cylinder.resize(3 * nq);
  for (std::int64_t v = 0; v < nq; ++v)
  {
    double n[3];
    frame.forward(&onSphere[3 * v], n);
    const double theta = std::acos(std::max(-1.0, std::min(1.0, n[2])));
    const double phi = std::atan2(n[1], n[0]);
    const double sigma = prof.sigmaAt(theta);
    double* d = &r.cylinder[3 * v];
    if (sigma <= L.sTop || sigma >= L.sBottom)
    {
      const bool north = sigma <= L.sTop;
      const double rho = (north ? sigma : r.length - sigma) / r.capRadius[north ? 0 : 1];
      d[0] = rho * std::cos(phi);
      d[1] = rho * std::sin(phi);
      d[2] = (north ? 0.5 : -0.5) * r.height;
    }
    else
    {
      d[0] = std::cos(phi);
      d[1] = std::sin(phi);
      d[2] = r.height * (0.5 - (sigma - L.sTop) / (L.sBottom - L.sTop));
    }
  }
}
}

CylinderQuadResult cylinderQuadMesh(const std::vector<double>& xyz,
  const std::vector<Triangle>& tris, const std::vector<double>& sphere,
  const CylinderQuadParams& params)
{
  CylinderQuadResult r;
  if (xyz.empty() || tris.empty() || sphere.size() != xyz.size())
  {
    r.fail(Status::InvalidInput, "the cylinder domain needs a surface and its sphere map");
    return r;
  }
  // Phase 1: the poles, and the Moebius frame that puts them at the sphere's poles.
  choosePoles(xyz, params, r);
  const double* a = &sphere[3 * r.poleVertex[0]];
  const double* b = &sphere[3 * r.poleVertex[1]];
  if (r.poleVertex[0] == r.poleVertex[1] || distance(a, b) < 1e-9)
  {
    r.fail(Status::InvalidInput,
      "the two poles of the cylinder domain coincide (vertex " + std::to_string(r.poleVertex[0]) +
        "): give two distinct poles");
    return r;
  }
  const PoleFrame frame(a, b);
  const SphereMapLocator locator(xyz, tris, sphere);

  // Phase 2: the latitude profile.
  Profile prof;
  if (!measureProfile(locator, frame, prof, r))
  {
    return r;
  }
  // Phase 3: the resolution, the caps' edges, the side's rows.
  const Layout layout = chooseLayout(prof, targetEdge(xyz, tris, params), params, r);
  // Phase 4: the grid on the normalised sphere.
  const std::vector<double> nsphere = gridOnSphere(prof, layout, -Pi / 4, r);

  // Phase 5: each vertex carried to the surface, smoothed there; its domain coordinates from
  // its final place.
  const std::int64_t nq = static_cast<std::int64_t>(nsphere.size() / 3);
  r.xyz.resize(3 * nq);
  r.triangle.resize(nq);
  for (std::int64_t v = 0; v < nq; ++v)
  {
    if (!toSurface(locator, frame, &nsphere[3 * v], &r.xyz[3 * v], &r.triangle[v]))
    {
      r.fail(Status::InvalidInput,
        "the sphere map does not cover the sphere (no triangle holds grid vertex " +
          std::to_string(v) + ")");
      return r;
    }
  }
  std::vector<double> onSphere;
  r.worstQuadScaledJacobian = smoothQuadsOnSurface(xyz, tris, locator, r.quads,
    params.smoothingIterations, r.xyz, r.triangle, onSphere);
  cylinderCoordinates(frame, prof, layout, onSphere, r);
  return r;
}
}
