// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The shell map's Core (domainmap/): on layered hex shells between spheres with exact domain
// coordinates (DomainMapTestMeshes.h), for the sphere domain and the cube as a polycube:
// - the embedding X = p0 + s h f n(p0): on the sphere |X| = 1 + s h f (1e-14); on the cube the
//   normal is the face's axis, the sum of two on an edge, of three at a corner (exactly), and
//   P1 is the cube offset by h face by face; a point off P0 takes its nearest face's normal;
// - orientationSign: +1 for an outward shell, -1 for an inward one; no inverted cell in P's
//   image either way (both domains); levelFaces: the 6 n^2 quads of M0;
// - ShellCellLocator: random points of random hexes in P's image are found in their own hex
//   with their own weights (1e-9), and the map P -> M -> P returns them within 1e-9 of the
//   shell's size; a point outside P is not found; tets by their barycentric weights; a small
//   hex far from the origin (Newton stalls at rounding there) still locates its points;
// - textures: a linear ramp sampled trilinearly is exact (1e-12) inside its box and refused
//   outside it; the noise is 0 at lattice points and within [-1.1, 1.1], wood and
//   marble in [0, 1]; a seed changes the noise.
#include "DomainMapTestMeshes.h"
#include "HexShellTestUtilities.h"
#include "domainmap/DomainShell.h"
#include "domainmap/ShellCellLocator.h"
#include "domainmap/SolidTexture.h"
#include "common/Vector3.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

using namespace hexshell_test;

namespace
{
std::vector<double> image(const hexshell::DomainShell& shell, const std::vector<double>& domain,
  const std::vector<double>& level)
{
  std::vector<double> out(domain.size());
  for (std::size_t i = 0; i < level.size(); ++i)
  {
    shell.place(&domain[3 * i], level[i], &out[3 * i]);
  }
  return out;
}

// Random points of random hexes of P's image, located and mapped back and forth.
bool roundTrip(const std::string& what, const LayeredShell& s, const std::vector<double>& p,
  double size)
{
  hexshell::CellList cells;
  cells.offsets = s.offsets;
  cells.nodes = s.nodes;
  hexshell::ShellCellLocator inP, inM;
  bool ok = check(what + ": locators built", inP.build(p, cells).ok() && inM.build(s.points, cells).ok());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0, worstWeight = 0.0;
  int notFound = 0, otherCell = 0;
  const int samples = 400;
  for (int i = 0; i < samples; ++i)
  {
    const std::int64_t c = std::min<std::int64_t>(
      static_cast<std::int64_t>(u(rng) * cells.size()), cells.size() - 1);
    const double r[3] = { u(rng), u(rng), u(rng) };
    hexshell::CellLocation at;
    at.cell = c;
    at.count = 8;
    hexshell::ShellCellLocator::hexWeights(r, at.weights);
    double X[3], x[3], back[3];
    inP.interpolate(at, p, 3, X);
    const hexshell::CellLocation found = inP.locate(X);
    if (found.cell < 0)
    {
      ++notFound;
      continue;
    }
    otherCell += found.cell != c ? 1 : 0;
    for (int k = 0; k < 8 && found.cell == c; ++k)
    {
      worstWeight = std::max(worstWeight, std::abs(found.weights[k] - at.weights[k]));
    }
    inP.interpolate(found, s.points, 3, x); // P -> M
    const hexshell::CellLocation again = inM.locate(x);
    if (again.cell < 0)
    {
      ++notFound;
      continue;
    }
    inM.interpolate(again, p, 3, back); // M -> P
    worst = std::max(worst, std::sqrt(hexshell::distance2(X, back)) / size);
  }
  std::cout << what << ": " << samples << " random points, not found " << notFound
            << ", in a neighbour " << otherCell << ", weights off by " << worstWeight
            << ", P -> M -> P off by " << worst << " of the shell's size\n";
  ok &= checkNear(what + ": points not found", notFound, 0, 0);
  ok &= checkRange(what + ": weights off", worstWeight, 0, 1e-9);
  ok &= checkRange(what + ": round trip", worst, 0, 1e-9);
  const double outside[3] = { 0.0, 0.0, 0.5 }; // inside P0, under the shell
  ok &= check(what + ": a point inside P0 is not in P", inP.locate(outside).cell < 0);
  return ok;
}

bool sphereDomain(double t)
{
  const std::string what = std::string("sphere domain, ") + (t > 0 ? "outward" : "inward") + " shell";
  const LayeredShell s = makeLayeredShell(6, 3, t);
  hexshell::CellList cells;
  cells.offsets = s.offsets;
  cells.nodes = s.nodes;
  hexshell::DomainShell shell;
  const double h = 0.25;
  bool ok = check(what + ": set up",
    shell.setUp(hexshell::DomainShape::Sphere, s.sphere, hexshell::FaceList(), h, 1).ok());
  const int sign = hexshell::orientationSign(s.points, image(shell, s.sphere, s.level), cells);
  ok &= checkNear(what + ": orientation sign", sign, t > 0 ? 1 : -1, 0);
  shell.setUp(hexshell::DomainShape::Sphere, s.sphere, hexshell::FaceList(), h, sign);
  const std::vector<double> p = image(shell, s.sphere, s.level);
  double worst = 0.0;
  for (std::size_t i = 0; i < s.level.size(); ++i)
  {
    worst = std::max(worst, std::abs(hexshell::norm3(&p[3 * i]) - (1.0 + sign * h * s.level[i])));
  }
  ok &= checkRange(what + ": |X| - (1 + s h f)", worst, 0, 1e-14);
  ok &= checkNear(what + ": inverted cells in P", hexshell::countInvertedCells(s.points, p, cells), 0, 0);
  ok &= checkNear(what + ": level-0 faces", hexshell::levelFaces(cells, s.level).size(), 6 * 36, 0);
  return ok && roundTrip(what, s, p, h);
}

bool polycubeDomain(double t)
{
  const std::string what = std::string("cube domain, ") + (t > 0 ? "outward" : "inward") + " shell";
  const LayeredShell s = makeLayeredShell(4, 2, t);
  hexshell::CellList cells;
  cells.offsets = s.offsets;
  cells.nodes = s.nodes;
  const hexshell::FaceList faces = hexshell::levelFaces(cells, s.level);
  hexshell::DomainShell shell;
  const double h = 0.2;
  bool ok = check(what + ": set up",
    shell.setUp(hexshell::DomainShape::Polycube, s.cube, faces, h, 1).ok());
  // Normals: a face point, an edge point, a corner, a point just off a face.
  const double pts[5][3] = { { 1, 0.5, 0 }, { 1, 1, 0 }, { -1, 1, -1 }, { 0.2, -1, 0.3 },
    { 0.4, 0.3, 1.05 } };
  const double want[5][3] = { { 1, 0, 0 }, { 1, 1, 0 }, { -1, 1, -1 }, { 0, -1, 0 }, { 0, 0, 1 } };
  for (int i = 0; i < 5; ++i)
  {
    double n[3];
    shell.normal(pts[i], n);
    double err = 0.0;
    for (int d = 0; d < 3; ++d)
    {
      err = std::max(err, std::abs(n[d] - want[i][d]));
    }
    ok &= checkRange(what + ": normal " + std::to_string(i), err, 0, 0);
  }
  const int sign = hexshell::orientationSign(s.points, image(shell, s.cube, s.level), cells);
  ok &= checkNear(what + ": orientation sign", sign, t > 0 ? 1 : -1, 0);
  shell.setUp(hexshell::DomainShape::Polycube, s.cube, faces, h, sign);
  const std::vector<double> p = image(shell, s.cube, s.level);
  // P1 is the cube of half-edge 1 + s h: every level-1 point has max |x_d| = 1 + s h.
  double worst = 0.0;
  for (std::size_t i = 0; i < s.level.size(); ++i)
  {
    const double m = std::max({ std::abs(p[3 * i]), std::abs(p[3 * i + 1]), std::abs(p[3 * i + 2]) });
    worst = std::max(worst, std::abs(m - (1.0 + sign * h * s.level[i])));
  }
  ok &= checkRange(what + ": P's levels are cubes", worst, 0, 1e-14);
  ok &= checkNear(what + ": inverted cells in P", hexshell::countInvertedCells(s.points, p, cells), 0, 0);
  return ok && roundTrip(what, s, p, h);
}

bool cylinderNormals()
{
  // A capped cylinder of radius 1, caps at z = +-0.75.
  const std::vector<double> domain = { 1, 0, 0.75, 0, -1, -0.75, 0.2, 0.1, 0.75, -1, 0, 0.1 };
  hexshell::DomainShell shell;
  bool ok = check("cylinder: set up",
    shell.setUp(hexshell::DomainShape::Cylinder, domain, hexshell::FaceList(), 0.1, 1).ok());
  ok &= checkNear("cylinder: half height", shell.halfHeight(), 0.75, 0);
  const double pts[4][3] = { { 0.6, 0.8, 0.2 }, { 0.3, -0.2, -0.75 }, { 0, -1, 0.75 }, { 0.1, 0, 0.3 } };
  const double want[4][3] = { { 0.6, 0.8, 0 }, { 0, 0, -1 }, { 0, -1, 1 }, { 0, 0, 1 } };
  for (int i = 0; i < 4; ++i)
  {
    double n[3], err = 0.0;
    shell.normal(pts[i], n);
    for (int d = 0; d < 3; ++d)
    {
      err = std::max(err, std::abs(n[d] - want[i][d]));
    }
    ok &= checkRange("cylinder: normal " + std::to_string(i), err, 0, 1e-15);
  }
  // Projection onto P0: chord points inside go to the nearer of the side and the caps.
  const double inside[4][3] = { { 0.5, 0, 0.1 }, { 0.1, 0.2, 0.7 }, { 0.9, 0, 0.72 }, { 1.5, 0, -0.8 } };
  const double onP0[4][3] = { { 1, 0, 0.1 }, { 0.1, 0.2, 0.75 }, { 0.9, 0, 0.75 }, { 1, 0, -0.75 } };
  for (int i = 0; i < 4; ++i)
  {
    double p[3] = { inside[i][0], inside[i][1], inside[i][2] }, err = 0.0;
    shell.project(p);
    for (int d = 0; d < 3; ++d)
    {
      err = std::max(err, std::abs(p[d] - onP0[i][d]));
    }
    ok &= checkRange("cylinder: projection " + std::to_string(i), err, 0, 1e-15);
  }
  hexshell::DomainShell sphere;
  ok &= check("sphere: set up", sphere.setUp(hexshell::DomainShape::Sphere, { 1, 0, 0, 0, 0, -1 }, hexshell::FaceList(), 0.1, 1).ok());
  double p[3] = { 0.3, 0, 0.4 };
  sphere.project(p);
  ok &= checkRange("sphere: projection", std::abs(p[0] - 0.6) + std::abs(p[1]) + std::abs(p[2] - 0.8), 0, 1e-15);
  return ok;
}

bool tetLocation()
{
  const std::vector<double> xyz = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1 };
  hexshell::CellList cells;
  cells.nodes = { 0, 1, 2, 3, 1, 2, 3, 4 };
  cells.offsets = { 0, 4, 8 };
  hexshell::ShellCellLocator loc;
  bool ok = check("tets: built", loc.build(xyz, cells).ok());
  const double x[3] = { 0.1, 0.2, 0.3 };
  const hexshell::CellLocation at = loc.locate(x);
  ok &= checkNear("tets: cell", at.cell, 0, 0);
  ok &= checkNear("tets: weight 0", at.weights[0], 0.4, 1e-15);
  ok &= checkNear("tets: weight 3", at.weights[3], 0.3, 1e-15);
  const double y[3] = { 0.6, 0.6, 0.6 };
  ok &= checkNear("tets: second cell", loc.locate(y).cell, 1, 0);
  const double z[3] = { 2, 2, 2 };
  ok &= checkNear("tets: outside", loc.locate(z).cell, -1, 0);
  hexshell::CellList bad;
  bad.nodes = { 0, 1, 2, 3, 4 };
  bad.offsets = { 0, 5 };
  const hexshell::Result r = hexshell::ShellCellLocator().build(xyz, bad);
  std::cout << "a pyramid: " << r.message << "\n";
  ok &= check("tets: a 5-point cell refused", !r.ok() && r.message.find("5 points") != std::string::npos);
  return ok;
}

// A small, sheared hex far from the origin (Newton's steps stall at rounding there) and a hex
// pinched to 2% at one end: their points must be found, with weights that reproduce them to
// 1e-9 of the cell.
bool farHex()
{
  std::vector<double> xyz;
  const double base[3] = { 700.3, -650.1, 60.7 }, e = 2e-3;
  for (int i = 0; i < 8; ++i)
  {
    const double u = (i == 1 || i == 2 || i == 5 || i == 6) ? 1 : 0,
                 v = (i == 2 || i == 3 || i == 6 || i == 7) ? 1 : 0, w = i >= 4 ? 1 : 0;
    xyz.push_back(base[0] + e * (u + 0.3 * v * w));
    xyz.push_back(base[1] + e * (v + 0.2 * u * w));
    xyz.push_back(base[2] + e * 0.4 * (w + 0.1 * u * v));
  }
  hexshell::CellList cells;
  cells.nodes = { 0, 1, 2, 3, 4, 5, 6, 7 };
  cells.offsets = { 0, 8 };
  hexshell::ShellCellLocator loc;
  bool ok = check("far hex: built", loc.build(xyz, cells).ok());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  int missed = 0;
  double worst = 0.0;
  // 200 random points of hex 0 of (locator, its points): located again and interpolated back,
  // the largest distance (divided by `scale`) into worst, points not found into missed.
  auto roundTrips = [&](const hexshell::ShellCellLocator& l, const std::vector<double>& pts, double scale) {
    for (int i = 0; i < 200; ++i)
    {
      hexshell::CellLocation at;
      at.cell = 0;
      at.count = 8;
      const double r[3] = { u(rng), u(rng), u(rng) };
      hexshell::ShellCellLocator::hexWeights(r, at.weights);
      double x[3], y[3];
      l.interpolate(at, pts, 3, x);
      const hexshell::CellLocation found = l.locate(x);
      if (found.cell < 0)
      {
        ++missed;
        continue;
      }
      l.interpolate(found, pts, 3, y);
      worst = std::max(worst, std::sqrt(hexshell::distance2(x, y)) / scale);
    }
  };
  roundTrips(loc, xyz, e);
  // A hex pinched in v at its centre's level (the v edges of its top face nearly collapsed):
  // Newton's first step from the centre lands tens of cells away and comes back.
  std::vector<double> pinched = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 0.02,
    1, 0, 0.02, 1 };
  hexshell::ShellCellLocator pl;
  pl.build(pinched, cells);
  roundTrips(pl, pinched, 1.0);
  ok &= checkNear("far and pinched hexes: points not found", missed, 0, 0);
  ok &= checkRange("far hex: reproduced", worst, 0, 1e-9);
  return ok;
}

bool textures()
{
  hexshell::ImageGrid g;
  g.dims[0] = 5;
  g.dims[1] = 4;
  g.dims[2] = 3;
  g.origin[0] = -1;
  g.origin[1] = -2;
  g.origin[2] = 0.5;
  g.spacing[0] = 0.5;
  g.spacing[1] = 1.0;
  g.spacing[2] = 0.25;
  const double a[3] = { 0.3, -1.2, 2.5 }, b = 0.7;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i)
      {
        const double x[3] = { g.origin[0] + i * g.spacing[0], g.origin[1] + j * g.spacing[1],
          g.origin[2] + k * g.spacing[2] };
        g.values.push_back(hexshell::dot3(a, x) + b);
      }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  bool ok = true;
  for (int i = 0; i < 200; ++i)
  {
    const double x[3] = { -1 + 2 * u(rng), -2 + 3 * u(rng), 0.5 + 0.5 * u(rng) };
    double v = 0.0;
    ok &= hexshell::sampleImage(g, x, &v);
    worst = std::max(worst, std::abs(v - hexshell::dot3(a, x) - b));
  }
  ok &= check("ramp: every sample inside", ok);
  ok &= checkRange("ramp: trilinear samples off the ramp", worst, 0, 1e-12);
  const double out[3] = { 1.1, 0, 0.6 };
  double v = 0.0;
  ok &= check("ramp: a point outside the box is refused", !hexshell::sampleImage(g, out, &v));

  double lo = 0, hi = 0, atLattice = 0;
  hexshell::ProceduralTexture t;
  t.frequency = 3.0;
  double woodLo = 1, woodHi = 0, marbleLo = 1, marbleHi = 0, seedDiff = 0;
  for (int i = 0; i < 2000; ++i)
  {
    const double x[3] = { 4 * u(rng), 4 * u(rng), 4 * u(rng) };
    const double n = hexshell::gradientNoise(x, 0);
    lo = std::min(lo, n);
    hi = std::max(hi, n);
    seedDiff = std::max(seedDiff, std::abs(n - hexshell::gradientNoise(x, 1)));
    const double w = hexshell::woodTexture(t, x), m = hexshell::marbleTexture(t, x);
    woodLo = std::min(woodLo, w);
    woodHi = std::max(woodHi, w);
    marbleLo = std::min(marbleLo, m);
    marbleHi = std::max(marbleHi, m);
    const double g3[3] = { std::floor(x[0]), std::floor(x[1]), std::floor(x[2]) };
    atLattice = std::max(atLattice, std::abs(hexshell::gradientNoise(g3, 0)));
  }
  std::cout << "noise in [" << lo << ", " << hi << "], wood in [" << woodLo << ", " << woodHi
            << "], marble in [" << marbleLo << ", " << marbleHi << "]\n";
  ok &= checkRange("noise at lattice points", atLattice, 0, 0);
  ok &= checkRange("noise low", lo, -1.1, -0.3);
  ok &= checkRange("noise high", hi, 0.3, 1.1);
  ok &= checkRange("noise: another seed differs", seedDiff, 0.1, 3);
  ok &= checkRange("wood low", woodLo, 0, 0.05);
  ok &= checkRange("wood high", woodHi, 0.95, 1.0);
  ok &= checkRange("marble low", marbleLo, 0, 0.05);
  ok &= checkRange("marble high", marbleHi, 0.95, 1);
  return ok;
}
}

int TestCoreDomainMap(int, char*[])
{
  bool ok = sphereDomain(0.1);
  ok &= sphereDomain(-0.1);
  ok &= polycubeDomain(0.15);
  ok &= polycubeDomain(-0.15);
  ok &= cylinderNormals();
  ok &= tetLocation();
  ok &= farHex();
  ok &= textures();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
