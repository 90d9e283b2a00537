// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/tetmesh's local repairs of the tet mesh step:
// - repairFlatTets on a sliver of four (nearly) coplanar points, 6 V / h^3 about 1e-14:
//   (a) inside a bipyramid over its quad (the sliver between the quad's two triangulations);
//   (b) on the boundary, its two lower faces boundary faces (M1's triangles), the two tets
//       above it sharing the other diagonal (TetGen's sliver on a flat stretch of M1).
//   Each time: no tet flatter than 1e-8 left, one point and one cavity added, every tet
//   positively oriented, the total volume kept to 1e-12 relative, every point used, the
//   boundary faces unchanged (the same sorted triples), no face shared by more than two tets.
//   (c) the same as (b) with the apex on M1 too: every cavity has all its vertices on one
//   boundary, so nothing is repaired (left = 1, the tets unchanged);
//   (d) a mesh without flat tets is left exactly as it was.
// - meshShell on a blade that M1 reaches only at one end (M0 a 12 x 1 x 0.08 box of fine
//   triangles, M1 a small box inside its first unit): the tets of the rest of the blade have
//   only M0 vertices, far more than 64 tets away from any other vertex; the call fails with
//   Status::InvalidInput naming how many tets, where (x beyond 1) and the distance to M1.
#include "HexShellTestUtilities.h"
#include "tetmesh/FlatTets.h"
#include "tetmesh/ShellTetMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>

using namespace hexshell_test;

namespace
{
using Face = std::array<std::int64_t, 3>;

double volume6(const std::vector<double>& x, const std::int64_t* t)
{
  const double* p = &x[3 * t[0]];
  double e[3][3];
  for (int k = 0; k < 3; ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      e[k][c] = x[3 * t[k + 1] + c] - p[c];
    }
  }
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
    e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
    e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}

/// Face -> number of tets on it.
std::map<Face, int> faceUses(const std::vector<std::int64_t>& tets)
{
  std::map<Face, int> uses;
  for (std::size_t t = 0; t + 3 < tets.size(); t += 4)
  {
    for (int k = 0; k < 4; ++k)
    {
      Face f{ tets[t + (k + 1) % 4], tets[t + (k + 2) % 4], tets[t + (k + 3) % 4] };
      std::sort(f.begin(), f.end());
      ++uses[f];
    }
  }
  return uses;
}

std::vector<Face> boundaryFaces(const std::vector<std::int64_t>& tets)
{
  std::vector<Face> b;
  for (const auto& e : faceUses(tets))
  {
    if (e.second == 1)
    {
      b.push_back(e.first);
    }
  }
  return b;
}

/// Orient every tet positively.
void orient(const std::vector<double>& x, std::vector<std::int64_t>& tets)
{
  for (std::size_t t = 0; t + 3 < tets.size(); t += 4)
  {
    if (volume6(x, &tets[t]) < 0)
    {
      std::swap(tets[t], tets[t + 1]);
    }
  }
}

/// The quad a b c d (z = 0, d lifted by 1e-14 so that the sliver a b c d is flat but
/// positive), the apex e above, f below.
std::vector<double> quadPoints()
{
  return { 0, 0, 0, /* a */ 1, 0, 0, /* b */ 1.1, 1, 0, /* c */ -0.1, 1, 1e-14, /* d */
    0.5, 0.5, 0.7, /* e */ 0.5, 0.5, -0.7 /* f */ };
}

bool checkRepaired(const std::string& what, const std::vector<double>& x0,
  const std::vector<std::int64_t>& t0, std::vector<int> labels)
{
  bool ok = true;
  std::vector<double> x = x0;
  std::vector<std::int64_t> tets = t0;
  double before = 0.0;
  for (std::size_t t = 0; t + 3 < t0.size(); t += 4)
  {
    before += volume6(x0, &t0[t]);
  }
  const auto flat = hexshell::findFlatTets(x, tets, 1e-8);
  ok &= checkRange(what + ": flat tets before", static_cast<double>(flat.size()), 1, 1);
  ok &= checkRange(what + ": the sliver's 6 V / h^3", hexshell::tetShapeRatio(x, &tets[4 * flat[0]]),
    1e-16, 1e-13);
  const auto r = hexshell::repairFlatTets(x, tets, labels, 1e-8, 1e-7);
  std::cout << what << ": " << r.cavities << " cavity, " << tets.size() / 4
            << " tets, worst new 6 V / h^3 " << r.worstNew << "\n";
  ok &= checkRange(what + ": found", static_cast<double>(r.found), 1, 1);
  ok &= checkRange(what + ": cavities", static_cast<double>(r.cavities), 1, 1);
  ok &= checkRange(what + ": left", static_cast<double>(r.left), 0, 0);
  ok &= checkRange(what + ": flat tets after", static_cast<double>(hexshell::findFlatTets(x, tets, 1e-8).size()), 0, 0);
  ok &= checkRange(what + ": points added", static_cast<double>(x.size() / 3 - x0.size() / 3), 1, 1);
  ok &= checkRange(what + ": the new point is interior", labels.back(), -1, -1);
  ok &= checkRange(what + ": worst new tet (6 V / h^3)", r.worstNew, 1e-3, 1.0);
  double after = 0.0, smallest = 1e300;
  std::vector<char> used(x.size() / 3, 0);
  for (std::size_t t = 0; t + 3 < tets.size(); t += 4)
  {
    const double v = volume6(x, &tets[t]);
    after += v;
    smallest = std::min(smallest, v);
    for (int k = 0; k < 4; ++k)
    {
      used[tets[t + k]] = 1;
    }
  }
  ok &= checkRange(what + ": every tet positive (6 V)", smallest, 1e-6, 1e9);
  ok &= checkNear(what + ": volume kept (6 V)", after, before, 1e-12 * before);
  std::vector<char> usedBefore(x0.size() / 3, 0);
  for (const std::int64_t v : t0)
  {
    usedBefore[v] = 1;
  }
  const double expectUsed = static_cast<double>(std::count(usedBefore.begin(), usedBefore.end(), 1) + 1);
  ok &= checkRange(what + ": every point used (and the new one)",
    static_cast<double>(std::count(used.begin(), used.end(), 1)), expectUsed, expectUsed);
  ok &= check(what + ": the boundary faces unchanged", boundaryFaces(tets) == boundaryFaces(t0));
  int most = 0;
  for (const auto& e : faceUses(tets))
  {
    most = std::max(most, e.second);
  }
  ok &= checkRange(what + ": tets per face at most", most, 1, 2);
  return ok;
}

/// A closed box surface [x0,x1] x [y0,y1] x [z0,z1] of n[0] x n[1] x n[2] cells per side,
/// outward (flip: inward), appended to xyz / tris with `label`.
void box(const double lo[3], const double hi[3], const int n[3], bool flip, int label,
  std::vector<double>& xyz, std::vector<hexshell::Triangle>& tris, std::vector<int>& labels)
{
  std::map<std::array<int, 3>, std::int64_t> ids;
  auto id = [&](int i, int j, int k) {
    const std::array<int, 3> key{ i, j, k };
    const auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    const std::int64_t v = static_cast<std::int64_t>(xyz.size() / 3);
    const int g[3] = { i, j, k };
    for (int c = 0; c < 3; ++c)
    {
      xyz.push_back(lo[c] + (hi[c] - lo[c]) * g[c] / n[c]);
    }
    ids[key] = v;
    return v;
  };
  // Each side: axis a fixed at 0 or n[a]; u, v the other two, (u, v, a) right-handed.
  for (int a = 0; a < 3; ++a)
  {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (int side = 0; side < 2; ++side)
    {
      for (int i = 0; i < n[u]; ++i)
      {
        for (int j = 0; j < n[v]; ++j)
        {
          std::int64_t q[4];
          const int c[4][2] = { { i, j }, { i + 1, j }, { i + 1, j + 1 }, { i, j + 1 } };
          for (int m = 0; m < 4; ++m)
          {
            int g[3];
            g[a] = side ? n[a] : 0;
            g[u] = c[m][0];
            g[v] = c[m][1];
            q[m] = id(g[0], g[1], g[2]);
          }
          // Outward: +a on side 1 keeps (u, v) counter-clockwise, side 0 reverses it.
          const bool reverse = (side == 0) != flip;
          hexshell::Triangle t1{ q[0], q[1], q[2] }, t2{ q[0], q[2], q[3] };
          if (reverse)
          {
            std::swap(t1[1], t1[2]);
            std::swap(t2[1], t2[2]);
          }
          tris.push_back(t1);
          tris.push_back(t2);
          labels.push_back(label);
          labels.push_back(label);
        }
      }
    }
  }
}
}

int TestCoreTetMeshRepairs(int, char*[])
{
  bool ok = true;
  const std::vector<double> x = quadPoints();
  enum { a, b, c, d, e, f };

  // (a) Inside: the sliver between the lower tets (diagonal a c) and the upper (b d).
  {
    std::vector<std::int64_t> tets = { a, b, c, d, a, b, d, e, b, c, d, e, a, b, c, f, a, c, d, f };
    orient(x, tets);
    ok &= checkRepaired("sliver inside", x, tets, { 1, 1, 1, 1, -1, -1 });
  }
  // (b) On the boundary: a b c and a c d are M1's triangles, the sliver on them.
  std::vector<std::int64_t> onM1 = { a, b, c, d, a, b, d, e, b, c, d, e };
  orient(x, onM1);
  ok &= checkRepaired("sliver on M1", x, onM1, { 1, 1, 1, 1, 0, -1 });
  // (c) Every vertex on M1: no cavity may be used.
  {
    std::vector<double> y = x;
    std::vector<std::int64_t> tets = onM1;
    std::vector<int> labels = { 1, 1, 1, 1, 1, 1 };
    const auto r = hexshell::repairFlatTets(y, tets, labels, 1e-8, 1e-7);
    ok &= checkRange("all on M1: repaired", static_cast<double>(r.cavities), 0, 0);
    ok &= checkRange("all on M1: left", static_cast<double>(r.left), 1, 1);
    ok &= check("all on M1: tets unchanged", tets == onM1 && y == x);
  }
  // (d) No flat tet: nothing changes.
  {
    std::vector<double> y = x;
    std::vector<std::int64_t> tets = { a, b, d, e, b, c, d, e, a, b, d, f, b, c, d, f };
    orient(y, tets);
    const std::vector<std::int64_t> t0 = tets;
    std::vector<int> labels = { 1, 1, 1, 1, -1, -1 };
    const auto r = hexshell::repairFlatTets(y, tets, labels, 1e-8, 1e-7);
    ok &= checkRange("no flat tet: found", static_cast<double>(r.found), 0, 0);
    ok &= check("no flat tet: mesh unchanged", tets == t0 && y == x && labels.size() == 6);
  }

  // The blade: M1 only inside its first unit of length.
  {
    std::vector<double> xyz;
    std::vector<hexshell::Triangle> tris;
    std::vector<int> labels;
    const double lo0[3] = { 0, 0, 0 }, hi0[3] = { 12, 1, 0.08 };
    const int n0[3] = { 100, 6, 1 };
    box(lo0, hi0, n0, false, 0, xyz, tris, labels);
    const double lo1[3] = { 0.2, 0.2, 0.02 }, hi1[3] = { 0.8, 0.8, 0.06 };
    const int n1[3] = { 3, 3, 1 };
    box(lo1, hi1, n1, true, 1, xyz, tris, labels);
    hexshell::ShellTetMeshParams params;
    const auto r = hexshell::meshShell(xyz, tris, labels, params);
    std::cout << "blade: " << r.message << "\n";
    ok &= checkRange("blade: refused as invalid input",
      r.status == hexshell::Status::InvalidInput ? 1 : 0, 1, 1);
    const std::string& m = r.message;
    ok &= check("blade: names the tets on M0 and the depth",
      m.find("tets with all four vertices on M0 lie more than 64 tets away") != std::string::npos);
    const std::size_t at = m.find("one near (");
    ok &= check("blade: names where", at != std::string::npos);
    if (at != std::string::npos)
    {
      std::istringstream where(m.substr(at + 10));
      double px = 0.0;
      where >> px;
      ok &= checkRange("blade: where (x, beyond M1's end at 0.8)", px, 1.0, 12.0);
    }
    ok &= check("blade: names the distance to M1", m.find("from the nearest point of M1") != std::string::npos);
    std::istringstream count(m);
    double n = 0.0;
    count >> n;
    ok &= checkRange("blade: tets too deep", n, 100, 1e7);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
