// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "domainmap/SolidTexture.h"

#include <algorithm>
#include <cmath>

namespace hexshell
{
namespace
{
const double pi = 3.14159265358979323846;

// A 32-bit integer hash (the finaliser of MurmurHash3) of a lattice point and the seed.
std::uint32_t hashLattice(std::int64_t i, std::int64_t j, std::int64_t k, std::uint32_t seed)
{
  std::uint32_t h = seed * 0x9e3779b9u;
  h ^= static_cast<std::uint32_t>(i) * 0x85ebca6bu;
  h = (h << 13) | (h >> 19);
  h ^= static_cast<std::uint32_t>(j) * 0xc2b2ae35u;
  h = (h << 13) | (h >> 19);
  h ^= static_cast<std::uint32_t>(k) * 0x27d4eb2fu;
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

// Improved noise's 12 gradients (the cube's edge midpoints), chosen by the hash.
double gradDot(std::uint32_t h, double x, double y, double z)
{
  switch (h % 12u)
  {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    default: return -y - z;
  }
}

double fade(double t)
{
  return t * t * t * (t * (t * 6 - 15) + 10);
}

double lerp(double t, double a, double b)
{
  return a + t * (b - a);
}
}

double gradientNoise(const double p[3], std::uint32_t seed)
{
  const double fx = std::floor(p[0]), fy = std::floor(p[1]), fz = std::floor(p[2]);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy),
             k = static_cast<std::int64_t>(fz);
  const double x = p[0] - fx, y = p[1] - fy, z = p[2] - fz;
  const double u = fade(x), v = fade(y), w = fade(z);
  auto g = [&](int a, int b, int c) {
    return gradDot(hashLattice(i + a, j + b, k + c, seed), x - a, y - b, z - c);
  };
  return lerp(w,
    lerp(v, lerp(u, g(0, 0, 0), g(1, 0, 0)), lerp(u, g(0, 1, 0), g(1, 1, 0))),
    lerp(v, lerp(u, g(0, 0, 1), g(1, 0, 1)), lerp(u, g(0, 1, 1), g(1, 1, 1))));
}

double turbulence(const double p[3], int octaves, std::uint32_t seed)
{
  double sum = 0.0, scale = 1.0;
  for (int o = 0; o < octaves; ++o)
  {
    const double q[3] = { p[0] * scale, p[1] * scale, p[2] * scale };
    sum += std::abs(gradientNoise(q, seed + static_cast<std::uint32_t>(o))) / scale;
    scale *= 2.0;
  }
  return sum;
}

double woodTexture(const ProceduralTexture& t, const double x[3])
{
  double q[3], along = 0.0;
  for (int d = 0; d < 3; ++d)
  {
    q[d] = x[d] - t.centre[d];
    along += q[d] * t.axis[d];
  }
  double r2 = 0.0;
  for (int d = 0; d < 3; ++d)
  {
    const double c = q[d] - along * t.axis[d];
    r2 += c * c;
  }
  const double s[3] = { x[0] * t.noiseScale, x[1] * t.noiseScale, x[2] * t.noiseScale };
  const double v = t.frequency * std::sqrt(r2) + t.amplitude * gradientNoise(s, t.seed);
  return 0.5 * (1.0 - std::cos(2.0 * pi * v));
}

double marbleTexture(const ProceduralTexture& t, const double x[3])
{
  double along = 0.0;
  for (int d = 0; d < 3; ++d)
  {
    along += (x[d] - t.centre[d]) * t.axis[d];
  }
  const double s[3] = { x[0] * t.noiseScale, x[1] * t.noiseScale, x[2] * t.noiseScale };
  const double v = t.frequency * along + t.amplitude * turbulence(s, 5, t.seed);
  return 0.5 * (1.0 + std::sin(2.0 * pi * v));
}

bool sampleImage(const ImageGrid& image, const double x[3], double* out, double tolerance)
{
  std::int64_t i0[3];
  double frac[3];
  int step[3];
  for (int d = 0; d < 3; ++d)
  {
    if (image.dims[d] <= 1)
    {
      i0[d] = 0;
      frac[d] = 0.0;
      step[d] = 0;
      continue;
    }
    const double t = (x[d] - image.origin[d]) / image.spacing[d];
    const double top = image.dims[d] - 1;
    if (!(t >= -tolerance && t <= top + tolerance))
    {
      return false;
    }
    const double c = std::clamp(t, 0.0, top);
    i0[d] = std::min(static_cast<std::int64_t>(std::floor(c)), static_cast<std::int64_t>(top) - 1);
    frac[d] = c - static_cast<double>(i0[d]);
    step[d] = 1;
  }
  const int nc = image.components;
  const std::int64_t nx = image.dims[0], nxy = nx * image.dims[1];
  for (int k = 0; k < nc; ++k)
  {
    out[k] = 0.0;
  }
  for (int c = 0; c < 8; ++c)
  {
    const int a = c & 1, b = (c >> 1) & 1, e = (c >> 2) & 1;
    if ((a && !step[0]) || (b && !step[1]) || (e && !step[2]))
    {
      continue;
    }
    const double w = (a ? frac[0] : 1 - frac[0]) * (b ? frac[1] : 1 - frac[1]) *
      (e ? frac[2] : 1 - frac[2]);
    const std::int64_t idx = (i0[0] + a) + (i0[1] + b) * nx + (i0[2] + e) * nxy;
    for (int k = 0; k < nc; ++k)
    {
      out[k] += w * image.values[static_cast<std::size_t>(idx * nc + k)];
    }
  }
  return true;
}
}
