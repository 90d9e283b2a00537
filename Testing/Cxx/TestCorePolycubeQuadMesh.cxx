// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core polycubeQuadMesh without VTK: a 12-triangle cube P0 = [0, 2]^3 (u = 1) and M0 an affine
// image of it, so that h^-1 is that affine map and every quad vertex must be exactly the
// affine image of its lattice point; the lattice counts (6 (2k)^2 quads, 6 (2k)^2 + 2 vertices,
// 8 corners of valence 3, the rest of valence 4); the same result with a chunked parallelFor;
// two sheets of P0 through the same lattice points (two cubes whose polycubes touch along an
// edge, or share a whole face) stay two sheets; and the refusals (opposite labels side by side, a
// chart plane off the lattice, a flipped triangle, a spacing that does not divide u).
// triangleSplitQuadMesh on the same 12 triangles (V = 8, E = 18, T = 12), without pairs: 3 T k^2
// quads and V + E (2k - 1) + T (1 + 3 (k - 1) + 3 (k - 1)^2) vertices (k = 1: 36 and 38; k = 3: 324
// and 326); with pairs, the two triangles of each of the 6 faces paired (the cube's edges are 90
// degrees): 24 k^2 quads and 8 + 12 (2k - 1) + 6 (2k - 1)^2 vertices, valence 3 at the corners
// only; closed and of M0's Euler characteristic, every vertex in its triangle's plane and inside
// it, every quad planar, wound like its triangle, their areas summing to M0's (to 1e-12 relative);
// valence 3 at the 12 centroids, M0's valence at M0's vertices; refusals of k = 0, an id out of
// range and an open surface.
#include "quadmesh/PolycubeQuadMesh.h"
#include "quadmesh/QuadSmoothing.h"
#include "quadmesh/TriangleSplit.h"
#include "common/Vector3.h"

#include <algorithm>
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

// Two disjoint cubes of M0 whose P0 cubes touch: along the edge x = y = 2 (second cube
// shifted by (2, 2, 0)), or over the whole face x = 2 (shifted by (2, 0, 0)). Coordinates
// alone would merge the lattice points there; the charts' adjacency keeps two sheets: two
// closed components, chi 4, 2 (6 (2k)^2 + 2) vertices.
bool checkTouchingCubes(const Cube& c, int faceContact)
{
  bool ok = true;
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
  return ok;
}

// Each split vertex in its triangle: barycentric coordinates >= 0 and on the plane.
bool checkSplitVertices(const Cube& c, const PolycubeQuadResult& r, std::size_t nv,
  const std::string& name)
{
  bool ok = true;
  // Each vertex in its triangle: barycentric coordinates >= 0 and on the plane.
  double worstOff = 0, worstInside = 0;
  for (std::size_t v = 0; v < nv; ++v)
  {
    const Triangle& t = c.tris[r.vertexTriangle[v]];
    const double *a = &c.m0[3 * t[0]], *b = &c.m0[3 * t[1]], *cc = &c.m0[3 * t[2]];
    double e1[3], e2[3], n[3], p[3], q[3];
    sub3(b, a, e1);
    sub3(cc, a, e2);
    cross3(e1, e2, n);
    sub3(&r.points[3 * v], a, p);
    const double nn = dot3(n, n);
    worstOff = std::max(worstOff, std::fabs(dot3(p, n)) / std::sqrt(nn));
    // Barycentric: the signed areas of the sub-triangles.
    double pb[3], pc[3];
    sub3(b, &r.points[3 * v], pb);
    sub3(cc, &r.points[3 * v], pc);
    cross3(pb, pc, q);
    const double la = dot3(q, n) / nn;
    cross3(p, e2, q);
    const double lb = dot3(q, n) / nn;
    worstInside = std::min({ worstInside, la, lb, 1 - la - lb });
  }
  ok &= expect(name + ": vertices in their triangles' planes", worstOff < 1e-12);
  ok &= expect(name + ": vertices inside their triangles", worstInside > -1e-12);
  return ok;
}

// Split quads planar, wound like their triangle (unpaired: quad q lies in triangle q / (3 k^2);
// paired: in a face of the convex cube, so outward from its centre), their areas M0's.
bool checkSplitQuads(const Cube& c, const PolycubeQuadResult& r, std::size_t nq, int k,
  bool pairs, const std::string& name)
{
  bool ok = true;
  double centre[3] = { 0, 0, 0 };
  for (int v = 0; v < 8; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      centre[d] += c.m0[3 * v + d] / 8;
    }
  }
  double area = 0, m0Area = 0, worstPlanar = 0, worstWinding = 1;
  for (std::size_t q = 0; q < std::min(nq, r.quads.size()); ++q)
  {
    const double* x[4];
    for (int i = 0; i < 4; ++i)
    {
      x[i] = &r.points[3 * r.quads[q][i]];
    }
    double d02[3], d13[3], qn[3], off[3], n[3];
    sub3(x[2], x[0], d02);
    sub3(x[3], x[1], d13);
    cross3(d02, d13, qn);
    if (pairs)
    {
      sub3(x[0], centre, n); // a face's outward normal has a positive dot with it...
      const double outward = dot3(n, qn) > 0 ? 1 : -1;
      for (int d = 0; d < 3; ++d)
      {
        n[d] = qn[d]; // ... and planarity is measured against the quad's own normal
      }
      worstWinding = std::min(worstWinding, outward);
    }
    else
    {
      const Triangle& t = c.tris[q / (3 * k * k)];
      double e1[3], e2[3];
      sub3(&c.m0[3 * t[1]], &c.m0[3 * t[0]], e1);
      sub3(&c.m0[3 * t[2]], &c.m0[3 * t[0]], e2);
      cross3(e1, e2, n);
    }
    const double nl = std::sqrt(dot3(n, n));
    area += 0.5 * std::sqrt(dot3(qn, qn));
    worstWinding = std::min(worstWinding, dot3(qn, n) / (nl * std::sqrt(dot3(qn, qn))));
    for (int i = 1; i < 4; ++i)
    {
      sub3(x[i], x[0], off);
      worstPlanar = std::max(worstPlanar, std::fabs(dot3(off, n)) / nl);
    }
  }
  for (const Triangle& t : c.tris)
  {
    double e1[3], e2[3], n[3];
    sub3(&c.m0[3 * t[1]], &c.m0[3 * t[0]], e1);
    sub3(&c.m0[3 * t[2]], &c.m0[3 * t[0]], e2);
    cross3(e1, e2, n);
    m0Area += 0.5 * std::sqrt(dot3(n, n));
  }
  ok &= expect(name + ": quads planar", worstPlanar < 1e-12);
  ok &= expect(name + ": quads wound like their triangles (outward)", worstWinding > 1 - 1e-9);
  ok &= expect(name + ": quad area = M0's area", std::fabs(area - m0Area) < 1e-12 * m0Area);
  return ok;
}

// Split valences: 3 at the cube corners (paired) or at the centroids (unpaired), M0's valence
// kept at M0's vertices.
bool checkSplitValences(const Cube& c, const PolycubeQuadResult& r, std::size_t nv, bool pairs,
  const std::string& name)
{
  bool ok = true;
  const std::vector<int> val = quadValences(static_cast<std::int64_t>(nv), r.quads);
  std::vector<int> triValence(8, 0);
  for (const Triangle& t : c.tris)
  {
    for (const std::int64_t v : t)
    {
      ++triValence[v];
    }
  }
  int three = 0, m0Kept = 0;
  for (std::size_t v = 0; v < nv; ++v)
  {
    three += val[v] == 3 ? 1 : 0;
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    const double* x = &r.points[3 * v];
    for (int w = 0; w < 8; ++w)
    {
      if (x[0] == c.m0[3 * w] && x[1] == c.m0[3 * w + 1] && x[2] == c.m0[3 * w + 2])
      {
        m0Kept += val[v] == triValence[w] ? 1 : 0;
      }
    }
  }
  int m0Three = 0;
  for (int w = 0; w < 8; ++w)
  {
    m0Three += triValence[w] == 3 ? 1 : 0;
  }
  if (pairs)
  {
    // A cube corner has three faces, so three quads; everything else four.
    ok &= expect(name + ": valence 3 at the 8 corners, 4 elsewhere",
      three == 8 && r.irregularVertices == 8);
  }
  else
  {
    ok &= expect(name + ": M0's 8 vertices keep their valence", m0Kept == 8);
    ok &= expect(name + ": valence 3 at the 12 centroids (and M0's valence-3 vertices)",
      three == 12 + m0Three);
  }
  return ok;
}

bool checkSplit(const Cube& c, int k, bool pairs)
{
  bool ok = true;
  const std::string name =
    std::string(pairs ? "paired" : "unpaired") + " triangle split k=" + std::to_string(k);
  const PolycubeQuadResult r = triangleSplitQuadMesh(c.m0, c.tris, k, pairs ? 0.5 : 2.0);
  ok &= expect(name + ": ok (" + r.message + ")", r.ok());
  // Paired: the two triangles of each face of the cube (its edges are 90 degrees), each
  // pair a 2k x 2k grid.
  const std::size_t nq = pairs ? 6 * 4 * k * k : 12 * 3 * k * k,
                    nv = pairs
    ? 8 + 12 * (2 * k - 1) + 6 * (2 * k - 1) * (2 * k - 1)
    : 8 + 18 * (2 * k - 1) + 12 * (1 + 3 * (k - 1) + 3 * (k - 1) * (k - 1));
  ok &= expect(name + ": paired triangles", r.pairedTriangles == (pairs ? 12 : 0));
  ok &= expect(name + ": " + std::to_string(nq) + " quads", r.quads.size() == nq);
  ok &= expect(name + ": " + std::to_string(nv) + " vertices", r.points.size() / 3 == nv);
  const SurfaceReport rep = analyzeQuadSurface(r.points, r.quads);
  ok &= expect(name + ": closed manifold, chi 2",
    rep.isValidClosedSurface() && rep.components == 1 && rep.eulerCharacteristic == 2);
  ok &= checkSplitVertices(c, r, nv, name);
  ok &= checkSplitQuads(c, r, nq, k, pairs, name);
  ok &= checkSplitValences(c, r, nv, pairs, name);
  return ok;
}

bool checkSplitRefusals(const Cube& c)
{
  bool ok = true;
  ok &= expect("triangle split k=0 refused", !triangleSplitQuadMesh(c.m0, c.tris, 0).ok());
  std::vector<Triangle> outOfRange = c.tris;
  outOfRange[3][1] = 8;
  const PolycubeQuadResult r1 = triangleSplitQuadMesh(c.m0, outOfRange, 1);
  ok &= expect("triangle split, id out of range refused (" + r1.message + ")",
    !r1.ok() && r1.message.find("out of range") != std::string::npos);
  std::vector<Triangle> open(c.tris.begin() + 1, c.tris.end());
  const PolycubeQuadResult r2 = triangleSplitQuadMesh(c.m0, open, 1);
  ok &= expect("triangle split, open surface refused (" + r2.message + ")",
    !r2.ok() && r2.message.find("boundary edges") != std::string::npos);
  return ok;
}

bool checkLatticeRefusals(const Cube& c)
{
  bool ok = true;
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

  for (int faceContact = 0; faceContact < 2; ++faceContact)
  {
    ok &= checkTouchingCubes(c, faceContact);
  }
  for (const int k : { 1, 3 })
  {
    for (const bool pairs : { false, true })
    {
      ok &= checkSplit(c, k, pairs);
    }
  }
  ok &= checkSplitRefusals(c);
  ok &= checkLatticeRefusals(c);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
