// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core polycubeQuadMesh without VTK: a 12-triangle cube P0 = [0, 2]^3 (u = 1) and M0 an affine
// image of it, so that h^-1 is that affine map and every quad vertex must be exactly the
// affine image of its lattice point; the lattice counts (6 (2k)^2 quads, 6 (2k)^2 + 2 vertices,
// 8 corners of valence 3, the rest of valence 4); the same result with a chunked parallelFor;
// two sheets of P0 through the same lattice points (two cubes whose polycubes touch along an
// edge, or share a whole face) stay two sheets; and the refusals (opposite labels side by side, a chart plane off the lattice, a flipped
// triangle, a spacing that does not divide u).
#include "PolycubeQuadMesh.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

using namespace hexshell;

namespace
{
bool expect(const std::string& what, bool cond)
{
  if (!cond)
  {
    std::cout << "FAIL: " << what << "\n";
  }
  return cond;
}

const double A[3][3] = { { 1.2, 0.3, 0.0 }, { -0.1, 0.9, 0.2 }, { 0.05, 0.0, 1.1 } };
const double B[3] = { 0.5, -2.0, 3.0 };

void affine(const double* p, double* x)
{
  for (int r = 0; r < 3; ++r)
  {
    x[r] = B[r] + A[r][0] * p[0] + A[r][1] * p[1] + A[r][2] * p[2];
  }
}

struct Cube
{
  std::vector<double> m0, pc;
  std::vector<Triangle> tris;
  std::vector<int> labels;
};

Cube cube()
{
  Cube c;
  for (int i = 0; i < 8; ++i)
  {
    const double p[3] = { 2.0 * (i & 1), 2.0 * ((i >> 1) & 1), 2.0 * ((i >> 2) & 1) };
    double x[3];
    affine(p, x);
    c.pc.insert(c.pc.end(), p, p + 3);
    c.m0.insert(c.m0.end(), x, x + 3);
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
      std::int64_t q[4];
      const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
      for (int k = 0; k < 4; ++k)
      {
        int bits[3];
        bits[axis] = side ? 0 : 1;
        bits[ua] = du[k];
        bits[va] = dv[k];
        q[k] = bits[0] + 2 * bits[1] + 4 * bits[2];
      }
      if (side == 0)
      {
        c.tris.push_back({ q[0], q[1], q[2] });
        c.tris.push_back({ q[0], q[2], q[3] });
      }
      else
      {
        c.tris.push_back({ q[0], q[2], q[1] });
        c.tris.push_back({ q[0], q[3], q[2] });
      }
      c.labels.push_back(2 * axis + side);
      c.labels.push_back(2 * axis + side);
    }
  }
  return c;
}

bool checkLattice(const Cube& c, int k, const ParallelFor& pf, const std::string& name)
{
  PolycubeQuadParams p;
  p.latticeSpacing = 1.0 / k;
  p.parallelFor = pf;
  const PolycubeQuadResult r = polycubeQuadMesh(c.m0, c.pc, c.tris, c.labels, 1.0, p);
  bool ok = expect(name + ": ok (" + r.message + ")", r.ok());
  if (!r.ok())
  {
    return false;
  }
  const std::size_t nq = 6 * (2 * k) * (2 * k);
  ok &= expect(name + ": quad count " + std::to_string(r.quads.size()), r.quads.size() == nq);
  ok &= expect(name + ": vertex count", r.points.size() / 3 == nq + 2);
  ok &= expect(name + ": 6 charts", r.numberOfCharts == 6);
  ok &= expect(name + ": 8 corners", r.numberOfCorners == 8);
  ok &= expect(name + ": 8 irregular, all corners", r.irregularVertices == 8 && r.irregularNonCorners == 0);
  ok &= expect(name + ": chi 2", r.eulerCharacteristic == 2);
  double worst = 0, worstLattice = 0;
  for (std::size_t v = 0; v < r.points.size() / 3; ++v)
  {
    double x[3];
    affine(&r.polycube[3 * v], x);
    for (int d = 0; d < 3; ++d)
    {
      worst = std::max(worst, std::fabs(x[d] - r.points[3 * v + d]));
      const double q = r.polycube[3 * v + d] * k;
      worstLattice = std::max(worstLattice, std::fabs(q - std::round(q)));
    }
  }
  ok &= expect(name + ": vertices are h^-1 of their lattice points (err " + std::to_string(worst) + ")", worst < 1e-12);
  ok &= expect(name + ": PolycubeCoordinates on the lattice", worstLattice < 1e-12);
  const SurfaceReport rep = analyzeQuadSurface(r.points, r.quads);
  ok &= expect(name + ": closed manifold oriented", rep.isValidClosedSurface());
  ok &= expect(name + ": outward", rep.signedVolume > 0);
  // Volume of the affine image of [0,2]^3: 8 det(A) (the quads are planar here).
  const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
    A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) + A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  ok &= expect(name + ": volume 8 det(A)", std::fabs(rep.signedVolume - 8 * det) < 1e-9);
  return ok;
}

bool refused(const std::string& name, const Cube& c, double u, double s, const std::string& word)
{
  PolycubeQuadParams p;
  p.latticeSpacing = s;
  const PolycubeQuadResult r = polycubeQuadMesh(c.m0, c.pc, c.tris, c.labels, u, p);
  const bool ok = !r.ok() && r.quads.empty() && r.message.find(word) != std::string::npos;
  if (!ok)
  {
    std::cout << "FAIL: " << name << ": expected a refusal mentioning '" << word << "', got '"
              << r.message << "'\n";
  }
  return ok;
}
}

int TestCorePolycubeQuadMesh(int, char*[])
{
  bool ok = true;
  const Cube c = cube();
  ok &= checkLattice(c, 1, nullptr, "k=1");
  ok &= checkLattice(c, 5, nullptr, "k=5");
  // Chunks of 3 triangles, run in reverse order: the two-pass fill must not depend on order.
  const ParallelFor chunked = [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
    for (std::int64_t b = ((n - 1) / 3) * 3; b >= 0; b -= 3)
    {
      body(b, std::min(n, b + 3));
    }
  };
  ok &= checkLattice(c, 4, chunked, "k=4 chunked");

  // Two disjoint cubes of M0 whose P0 cubes touch: along the edge x = y = 2 (second cube
  // shifted by (2, 2, 0)), or over the whole face x = 2 (shifted by (2, 0, 0)). Coordinates
  // alone would merge the lattice points there; the charts' adjacency keeps two sheets: two
  // closed components, chi 4, 2 (6 (2k)^2 + 2) vertices.
  for (int faceContact = 0; faceContact < 2; ++faceContact)
  {
    Cube two = c;
    const std::int64_t n0 = static_cast<std::int64_t>(c.pc.size() / 3);
    const double shift[3] = { 2.0, faceContact ? 0.0 : 2.0, 0.0 };
    for (std::int64_t v = 0; v < n0; ++v)
    {
      for (int d = 0; d < 3; ++d)
      {
        two.pc.push_back(c.pc[3 * v + d] + shift[d]);
        two.m0.push_back(c.m0[3 * v + d] + 10.0 * shift[d]); // apart on M0
      }
    }
    for (std::size_t t = 0; t < c.tris.size(); ++t)
    {
      two.tris.push_back({ c.tris[t][0] + n0, c.tris[t][1] + n0, c.tris[t][2] + n0 });
      two.labels.push_back(c.labels[t]);
    }
    const std::string name = faceContact ? "cubes sharing a P0 face" : "cubes touching along a P0 edge";
    PolycubeQuadParams p;
    p.latticeSpacing = 0.5;
    const PolycubeQuadResult r = polycubeQuadMesh(two.m0, two.pc, two.tris, two.labels, 1.0, p);
    ok &= expect(name + ": ok (" + r.message + ")", r.ok());
    ok &= expect(name + ": 2 x 96 quads", r.quads.size() == 192);
    ok &= expect(name + ": 2 x 98 vertices", r.points.size() / 3 == 196);
    ok &= expect(name + ": 16 corners", r.numberOfCorners == 16);
    const SurfaceReport rep = analyzeQuadSurface(r.points, r.quads);
    ok &= expect(name + ": closed manifold, 2 components, chi 4",
      rep.isValidClosedSurface() && rep.components == 2 && rep.eulerCharacteristic == 4);
  }

  Cube opposite = c;
  opposite.labels[0] = 1; // +X triangle labelled -X next to its +X twin
  ok &= refused("opposite labels", opposite, 1.0, 0.5, "opposite");
  ok &= refused("plane off the lattice", c, 0.75, 0.375, "not a multiple");
  Cube flipped = c;
  std::swap(flipped.tris[0][1], flipped.tris[0][2]);
  ok &= refused("flipped triangle", flipped, 1.0, 0.5, "flipped");
  ok &= refused("spacing not dividing u", c, 1.0, 0.3, "integer");
  Cube bent = c;
  bent.pc[3 * 7 + 0] += 0.1; // corner (2,2,2) off the +X plane
  ok &= refused("non-planar chart", bent, 1.0, 0.5, "not planar");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
