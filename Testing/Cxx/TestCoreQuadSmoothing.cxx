// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core smoothQuadMesh on plain containers, on the cube M0 = P0 = [0, 2]^3 (each face a 4 x 4 grid
// of squares, two triangles each) and its lattice quad mesh at s = 1/4 (384 quads): the face
// vertices are moved in their face's plane by up to 0.4 s, and three face centres by 1.2 s, which
// folds quads. The untangling alone must run and end with no folded quad and a worst Verdict
// scaled Jacobian >= its margin 0.1, the same (bitwise) with a chunked, out-of-order
// parallelFor; the defaults end with a worst scaled Jacobian above 0.5 and a mean above 0.9;
// every vertex stays on M0 (to 1e-12) and the quads are unchanged. The smoothing alone, on a
// mesh perturbed without folds, never lowers the worst scaled Jacobian and raises the mean. On a
// curved M0 (the cube's grid pushed onto a sphere, P0 the cube), the trades of a quad's quality
// down to the floor raise the mean over the max-min rule's and keep h^-1's worst; on a flattened
// ellipsoid they keep the chord volume (what the quads' bilinear faces miss of M0) within 0.048
// of the volume, where trades without the chord condition miss 0.0489.
#include "HexShellTestUtilities.h"
#include "quadmesh/PolycubeQuadMesh.h"
#include "quadmesh/QuadSmoothing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

using namespace hexshell;
using hexshell_test::check;

namespace
{
// The cube [0, 2]^3 with m x m squares per face, labelled by face (its own polycube map).
struct GridCube
{
  std::vector<double> xyz;
  std::vector<Triangle> tris;
  std::vector<int> labels;
};

GridCube gridCube(int m)
{
  GridCube c;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
      const std::int64_t base = static_cast<std::int64_t>(c.xyz.size() / 3);
      for (int i = 0; i <= m; ++i)
      {
        for (int j = 0; j <= m; ++j)
        {
          double p[3];
          p[axis] = side ? 0.0 : 2.0;
          p[ua] = 2.0 * i / m;
          p[va] = 2.0 * j / m;
          c.xyz.insert(c.xyz.end(), p, p + 3);
        }
      }
      auto id = [&](int i, int j) { return base + i * (m + 1) + j; };
      for (int i = 0; i < m; ++i)
      {
        for (int j = 0; j < m; ++j)
        {
          // Counter-clockwise around +axis on side 0 (label 2 axis), reversed on side 1.
          if (side == 0)
          {
            c.tris.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
            c.tris.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
          }
          else
          {
            c.tris.push_back({ id(i, j), id(i + 1, j + 1), id(i + 1, j) });
            c.tris.push_back({ id(i, j), id(i, j + 1), id(i + 1, j + 1) });
          }
          c.labels.push_back(2 * axis + side);
          c.labels.push_back(2 * axis + side);
        }
      }
    }
  }
  // Merge the copies of the points on the cube's edges (exact coordinates).
  std::vector<std::int64_t> remap(c.xyz.size() / 3);
  std::vector<double> merged;
  for (std::size_t p = 0; p < remap.size(); ++p)
  {
    std::int64_t found = -1;
    for (std::size_t q = 0; q < merged.size() / 3 && found < 0; ++q)
    {
      if (std::equal(&c.xyz[3 * p], &c.xyz[3 * p] + 3, &merged[3 * q]))
      {
        found = static_cast<std::int64_t>(q);
      }
    }
    if (found < 0)
    {
      found = static_cast<std::int64_t>(merged.size() / 3);
      merged.insert(merged.end(), &c.xyz[3 * p], &c.xyz[3 * p] + 3);
    }
    remap[p] = found;
  }
  c.xyz = merged;
  for (Triangle& t : c.tris)
  {
    for (auto& v : t)
    {
      v = remap[v];
    }
  }
  return c;
}

// A deterministic value in [-1, 1).
double jitter(std::uint64_t& state)
{
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  return static_cast<double>(state >> 11) / static_cast<double>(1ULL << 52) - 1.0;
}

// Moves every vertex inside a face (one chart around it) in the face's plane by up to
// amplitude * s per axis, and the face centres by fold * s along the face's first axis.
void perturb(PolycubeQuadResult& r, double s, double amplitude, double fold)
{
  std::uint64_t state = 12345;
  for (std::size_t v = 0; v < r.points.size() / 3; ++v)
  {
    if (r.vertexCharts[v] != 1)
    {
      continue;
    }
    double* x = &r.points[3 * v];
    int axis = 0;
    for (int d = 0; d < 3; ++d)
    {
      if (x[d] == 0.0 || x[d] == 2.0)
      {
        axis = d;
      }
    }
    const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
    const bool centre = x[ua] == 1.0 && x[va] == 1.0;
    x[ua] += amplitude * s * jitter(state);
    x[va] += amplitude * s * jitter(state);
    if (centre && x[axis] == 2.0)
    {
      x[ua] += fold * s;
    }
  }
}

struct Quality
{
  double min = 1e300, mean = 0;
  int folded = 0;
};

Quality measure(const PolycubeQuadResult& r)
{
  Quality q;
  for (const Quad& quad : r.quads)
  {
    const double* p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = &r.points[3 * quad[k]];
    }
    const double sj = quadScaledJacobian(p);
    q.min = std::min(q.min, sj);
    q.mean += sj / static_cast<double>(r.quads.size());
    q.folded += sj <= 0 ? 1 : 0;
  }
  return q;
}

// The volume the quads enclose, each quad's bilinear face taken as the mean of its two
// diagonal splits (exact for a bilinear patch), against the point c inside.
double enclosedVolume(const PolycubeQuadResult& r, const double c[3])
{
  auto tet = [&](std::int64_t a, std::int64_t b, std::int64_t d)
  {
    double u[3], v[3], w[3];
    for (int k = 0; k < 3; ++k)
    {
      u[k] = r.points[3 * a + k] - c[k];
      v[k] = r.points[3 * b + k] - c[k];
      w[k] = r.points[3 * d + k] - c[k];
    }
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
             u[2] * (v[0] * w[1] - v[1] * w[0])) /
      6;
  };
  double volume = 0;
  for (const Quad& q : r.quads)
  {
    volume += 0.5 *
      (tet(q[0], q[1], q[2]) + tet(q[0], q[2], q[3]) + tet(q[0], q[1], q[3]) +
        tet(q[1], q[2], q[3]));
  }
  return std::fabs(volume);
}

// Largest distance of a vertex to the cube's surface.
double offSurface(const PolycubeQuadResult& r)
{
  double worst = 0;
  for (std::size_t v = 0; v < r.points.size() / 3; ++v)
  {
    double toFace = 1e300, outside = 0;
    for (int d = 0; d < 3; ++d)
    {
      const double x = r.points[3 * v + d];
      toFace = std::min({ toFace, std::fabs(x), std::fabs(x - 2.0) });
      outside = std::max({ outside, -x, x - 2.0 });
    }
    worst = std::max({ worst, toFace, outside });
  }
  return worst;
}
}

int TestCoreQuadSmoothing(int, char*[])
{
  const GridCube c = gridCube(4);
  const double s = 0.25;
  PolycubeQuadParams lp;
  lp.latticeSpacing = s;
  const PolycubeQuadResult lattice = polycubeQuadMesh(c.xyz, c.xyz, c.tris, c.labels, 1.0, lp);
  bool ok = check("lattice ok (" + lattice.message + ")", lattice.ok());
  if (!ok)
  {
    return EXIT_FAILURE;
  }
  ok &= check("384 quads", lattice.quads.size() == 384);

  // Untangling and smoothing of a folded mesh.
  PolycubeQuadResult folded = lattice;
  perturb(folded, s, 0.4, 1.2);
  const Quality before = measure(folded);
  ok &= check(
    "the perturbation folds quads (" + std::to_string(before.folded) + ")", before.folded > 0);
  // The untangling alone (no smoothing sweeps, which could unfold the mesh first).
  PolycubeQuadResult serial = folded;
  QuadSmoothingParams params;
  params.smoothingIterations = 0;
  const int sweeps = smoothQuadMesh(c.xyz, c.tris, serial, params);
  const Quality untangled = measure(serial);
  std::cout << "folded " << before.folded << ", min " << before.min << " -> untangled min "
            << untangled.min << " after " << sweeps << " sweeps\n";
  ok &= check("the untangling ran", sweeps > 0);
  ok &= check("no folded quad after the untangling", untangled.folded == 0);
  ok &= check("worst scaled Jacobian >= 0.1 after the untangling", untangled.min >= 0.1);
  ok &= check("untangled vertices on M0", offSurface(serial) < 1e-12);
  ok &= check("quads unchanged", serial.quads == lattice.quads);

  // The defaults: smoothing, untangling if still needed, smoothing.
  PolycubeQuadResult defaults = folded;
  smoothQuadMesh(c.xyz, c.tris, defaults, QuadSmoothingParams());
  const Quality after = measure(defaults);
  std::cout << "defaults: min " << after.min << ", mean " << after.mean << "\n";
  ok &= check("no folded quad with the defaults", after.folded == 0);
  ok &= check("worst scaled Jacobian > 0.5", after.min > 0.5);
  ok &= check("mean scaled Jacobian > 0.9", after.mean > 0.9);
  ok &= check("every vertex on M0", offSurface(defaults) < 1e-12);

  // The same with a parallelFor that runs chunks of 7 in reverse order.
  PolycubeQuadResult chunked = folded;
  params.parallelFor =
    [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body)
  {
    for (std::int64_t b = ((n - 1) / 7) * 7; b >= 0; b -= 7)
    {
      body(b, std::min(n, b + 7));
    }
  };
  smoothQuadMesh(c.xyz, c.tris, chunked, params);
  ok &= check("same points with a chunked parallelFor", chunked.points == serial.points);
  ok &= check(
    "same triangles with a chunked parallelFor", chunked.vertexTriangle == serial.vertexTriangle);

  // The smoothing alone never lowers the worst scaled Jacobian.
  PolycubeQuadResult jittered = lattice;
  perturb(jittered, s, 0.3, 0.0);
  const Quality unfoldedBefore = measure(jittered);
  QuadSmoothingParams smoothOnly;
  smoothOnly.untangle = false;
  const int none = smoothQuadMesh(c.xyz, c.tris, jittered, smoothOnly);
  const Quality smoothed = measure(jittered);
  std::cout << "smoothing alone: min " << unfoldedBefore.min << " -> " << smoothed.min << "\n";
  ok &= check("no untangling when off", none == 0);
  ok &= check("the jitter folds nothing", unfoldedBefore.folded == 0);
  ok &= check("smoothing keeps the minimum", smoothed.min >= unfoldedBefore.min - 1e-12);
  ok &= check("smoothing raises the mean", smoothed.mean > unfoldedBefore.mean);
  ok &= check("smoothed vertices on M0", offSurface(jittered) < 1e-12);

  // The trade floor, on a curved M0: the cube's grid pushed onto the sphere of radius sqrt(3)
  // about its centre (P0 stays the cube), so that h^-1 skews the quads near the cube's corners.
  // Moves that lower a quad (not below the floor or the mesh's worst) where they raise the
  // quads around their vertex give a higher mean and keep the worst.
  const GridCube fine = gridCube(8);
  std::vector<double> ball = fine.xyz;
  for (std::size_t p = 0; p < ball.size(); p += 3)
  {
    const double d[3] = { ball[p] - 1, ball[p + 1] - 1, ball[p + 2] - 1 };
    const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; ++k)
    {
      ball[p + k] = 1 + std::sqrt(3.0) * d[k] / r;
    }
  }
  const PolycubeQuadResult onBall = polycubeQuadMesh(ball, fine.xyz, fine.tris, fine.labels, 1.0, lp);
  ok &= check("ball lattice ok (" + onBall.message + ")", onBall.ok());
  PolycubeQuadResult strict = onBall, traded = onBall;
  QuadSmoothingParams strictRule = smoothOnly, tradeRule = smoothOnly;
  strictRule.tradeFloor = 1.0;
  smoothQuadMesh(ball, fine.tris, strict, strictRule);
  smoothQuadMesh(ball, fine.tris, traded, tradeRule);
  const Quality q0 = measure(onBall), qs = measure(strict), qt = measure(traded);
  std::cout << "ball: h^-1 min " << q0.min << ", mean " << q0.mean << "; max-min rule: min "
            << qs.min << ", mean " << qs.mean << "; trade floor " << tradeRule.tradeFloor << ": min " << qt.min << ", mean "
            << qt.mean << "\n";
  const double centre[3] = { 1, 1, 1 };
  // A flattened ellipsoid (semi-axes sqrt(3), sqrt(3), sqrt(3) / 4: its rim is curved 16 times
  // more than its faces): a trade may not deepen the chords where it moves quads over the rim.
  {
    std::vector<double> lens = fine.xyz;
    const double axes[3] = { std::sqrt(3.0), std::sqrt(3.0), std::sqrt(3.0) / 4 };
    for (std::size_t p = 0; p < lens.size(); p += 3)
    {
      const double d[3] = { lens[p] - 1, lens[p + 1] - 1, lens[p + 2] - 1 };
      double r = 0;
      for (int k = 0; k < 3; ++k)
      {
        r += d[k] * d[k] / (axes[k] * axes[k]);
      }
      for (int k = 0; k < 3; ++k)
      {
        lens[p + k] = 1 + d[k] / std::sqrt(r);
      }
    }
    const PolycubeQuadResult onLens = polycubeQuadMesh(lens, fine.xyz, fine.tris, fine.labels, 1.0, lp);
    PolycubeQuadResult ls = onLens, lt = onLens;
    smoothQuadMesh(lens, fine.tris, ls, strictRule);
    smoothQuadMesh(lens, fine.tris, lt, tradeRule);
    double lensVolume = 0;
    {
      PolycubeQuadResult tri;
      tri.points = lens;
      for (const Triangle& t : fine.tris)
      {
        tri.quads.push_back({ t[0], t[1], t[2], t[2] });
      }
      lensVolume = enclosedVolume(tri, centre);
    }
    const Quality q0l = measure(onLens), qsl = measure(ls), qtl = measure(lt);
    const double chordLS = 1 - enclosedVolume(ls, centre) / lensVolume,
                 chordLT = 1 - enclosedVolume(lt, centre) / lensVolume;
    std::cout << "lens: mean h^-1 " << q0l.mean << ", max-min rule " << qsl.mean << ", trades "
              << qtl.mean << "; chord volume / lens: max-min rule " << chordLS << ", trades "
              << chordLT << "\n";
    ok &= check("lens: trades keep the worst", qtl.min >= q0l.min - 1e-12);
    // Without the chord condition the trades' chord volume is 0.0489 (0.0473 with it).
    ok &= check("lens: trades' chord volume <= 0.0480 of the lens", chordLT <= 0.0480);
  }
  ok &= check("the default trade floor is 0.7", QuadSmoothingParams().tradeFloor == 0.7);
  ok &= check("trades keep the worst", qt.min >= q0.min - 1e-12);
  ok &= check("trades raise the mean by >= 0.0005 over the max-min rule's",
    qt.mean >= qs.mean + 0.0005);
  ok &= check("mean after the trades >= 0.9855 (h^-1: 0.961)", qt.mean >= 0.9855);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
