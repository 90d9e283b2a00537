// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "sweep/HexSweep.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

namespace hexshell
{
LevelsResult sweepLevels(
  int numberOfLayers, LayerSpacing spacing, double firstLayerThickness, double growthRatio)
{
  LevelsResult r;
  const int L = numberOfLayers;
  if (L <= 0)
  {
    r.fail(Status::InvalidInput,
      "NumberOfLayers is " + std::to_string(L) +
        " (zero layers): a hex shell needs at least one layer; set NumberOfLayers >= 1.");
    return r;
  }
  r.levels.resize(static_cast<std::size_t>(L) + 1);
  r.levels[0] = 0;
  if (spacing == LayerSpacing::Uniform || L == 1)
  {
    for (int k = 1; k <= L; ++k)
    {
      r.levels[k] = static_cast<double>(k) / L;
    }
  }
  else
  {
    const double a = firstLayerThickness, g = growthRatio;
    if (!(a > 0 && a < 1) || !(g > 0) || !std::isfinite(g))
    {
      r.fail(Status::InvalidInput,
        "Graded layers need 0 < FirstLayerThickness < 1 and GrowthRatio > 0 (got " +
          std::to_string(a) + " and " + std::to_string(g) + ").");
      return r;
    }
    double t = 0, h = a;
    for (int k = 1; k < L; ++k)
    {
      t += h;
      r.levels[k] = t;
      h *= g;
    }
    if (!(t < 1))
    {
      // Largest a with a (1 + g + ... + g^(L-2)) < 1.
      double s = 0, p = 1;
      for (int k = 0; k < L - 1; ++k, p *= g)
      {
        s += p;
      }
      r.levels.clear();
      r.fail(Status::InvalidInput,
        "Graded layers: the first " + std::to_string(L - 1) +
          " layers already fill the shell (FirstLayerThickness " + std::to_string(a) +
          ", GrowthRatio " + std::to_string(g) + "); use FirstLayerThickness < " +
          std::to_string(1.0 / s) + " or a smaller GrowthRatio.");
      return r;
    }
  }
  r.levels[L] = 1;
  return r;
}

std::vector<std::int64_t> layeredHexes(const std::vector<std::int64_t>& quads,
  std::int64_t numberOfQuadVertices, int numberOfLayers, bool reverse)
{
  const std::size_t nq = quads.size() / 4;
  std::vector<std::int64_t> hexes(8 * nq * static_cast<std::size_t>(std::max(0, numberOfLayers)));
  std::size_t h = 0;
  for (int k = 0; k < numberOfLayers; ++k)
  {
    for (std::size_t q = 0; q < nq; ++q, ++h)
    {
      for (int i = 0; i < 4; ++i)
      {
        const std::int64_t p = quads[4 * q + (reverse ? (4 - i) % 4 : i)];
        hexes[8 * h + i] = p + k * numberOfQuadVertices;
        hexes[8 * h + 4 + i] = p + (k + 1) * numberOfQuadVertices;
      }
    }
  }
  return hexes;
}

HexFaceReport hexFaces(const std::vector<std::int64_t>& hexes)
{
  // VTK_HEXAHEDRON faces, oriented outward for a hex of positive volume.
  static const int faces[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 },
    { 2, 3, 7, 6 }, { 3, 0, 4, 7 } };
  HexFaceReport r;
  struct Use
  {
    std::array<std::int64_t, 4> oriented;
    int count = 0;
    bool sameOrientation = false;
  };
  std::map<std::array<std::int64_t, 4>, Use> uses;
  const std::size_t nh = hexes.size() / 8;
  for (std::size_t h = 0; h < nh; ++h)
  {
    for (const auto& f : faces)
    {
      std::array<std::int64_t, 4> q = { hexes[8 * h + f[0]], hexes[8 * h + f[1]],
        hexes[8 * h + f[2]], hexes[8 * h + f[3]] };
      std::array<std::int64_t, 4> key = q;
      std::sort(key.begin(), key.end());
      Use& u = uses[key];
      if (u.count == 0)
      {
        u.oriented = q;
      }
      else if (u.count == 1)
      {
        // A conforming neighbour runs the face the other way round.
        const auto it = std::find(u.oriented.begin(), u.oriented.end(), q[0]);
        const std::size_t j = static_cast<std::size_t>(it - u.oriented.begin());
        u.sameOrientation = it != u.oriented.end() && u.oriented[(j + 1) % 4] == q[1];
      }
      ++u.count;
    }
  }
  for (const auto& kv : uses)
  {
    const Use& u = kv.second;
    if (u.count == 1)
    {
      ++r.boundaryFaces;
      r.boundaryQuads.insert(r.boundaryQuads.end(), u.oriented.begin(), u.oriented.end());
    }
    else if (u.count == 2 && !u.sameOrientation)
    {
      ++r.interiorFaces;
    }
    else
    {
      ++r.nonConformingFaces;
    }
  }
  if (r.nonConformingFaces)
  {
    r.fail(Status::Failed,
      std::to_string(r.nonConformingFaces) +
        " hex faces are shared by more than two hexes or by two hexes of the same orientation.");
  }
  return r;
}

namespace
{
inline double det3(const double a[3], const double b[3], const double c[3])
{
  return a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
}

inline double norm2(const double a[3])
{
  return a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
}

}

bool hexCornerJacobian(const double* const x[8], int i, double& out)
{
  if (i < 8)
  {
    // Corner i: the edges to its three neighbours, in the order that gives +1 for a cube.
    const int* n = kHexCornerNeighbours[i];
    double e[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        e[k][c] = x[n[k]][c] - x[i][c];
      }
    }
    const double l = norm2(e[0]) * norm2(e[1]) * norm2(e[2]);
    if (norm2(e[0]) <= DBL_MIN || norm2(e[1]) <= DBL_MIN || norm2(e[2]) <= DBL_MIN)
    {
      return false;
    }
    out = det3(e[0], e[1], e[2]) / std::sqrt(l);
    return true;
  }
  // Centre: the principal axes (Verdict's calc_hex_efg 1, 2, 3).
  double xi[3], et[3], ze[3];
  for (int c = 0; c < 3; ++c)
  {
    xi[c] = (x[1][c] - x[0][c]) + (x[2][c] - x[3][c]) + (x[5][c] - x[4][c]) + (x[6][c] - x[7][c]);
    et[c] = (x[3][c] - x[0][c]) + (x[2][c] - x[1][c]) + (x[7][c] - x[4][c]) + (x[6][c] - x[5][c]);
    ze[c] = (x[4][c] - x[0][c]) + (x[5][c] - x[1][c]) + (x[6][c] - x[2][c]) + (x[7][c] - x[3][c]);
  }
  if (norm2(xi) <= DBL_MIN || norm2(et) <= DBL_MIN || norm2(ze) <= DBL_MIN)
  {
    return false;
  }
  out = det3(xi, et, ze) / std::sqrt(norm2(xi) * norm2(et) * norm2(ze));
  return true;
}

bool hexCornerJacobians(const double* const x[8], double out[9])
{
  for (int i = 0; i < 9; ++i)
  {
    if (!hexCornerJacobian(x, i, out[i]))
    {
      return false;
    }
  }
  return true;
}

double hexScaledJacobian(const double* const x[8])
{
  double j[9];
  if (!hexCornerJacobians(x, j))
  {
    return DBL_MAX;
  }
  return *std::min_element(j, j + 9);
}
}
