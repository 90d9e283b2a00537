// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * 3D textures sampled in the domain shell P (the paper's Fig. 9, solid texture mapping): a
 * regular grid of values (an image over the domain, trilinear between its samples) and two
 * procedural textures, wood and marble, built on gradient noise (Perlin's improved noise: a
 * pseudo-random unit gradient at each integer lattice point, blended by the quintic fade).
 *
 * - Wood: rings around an axis through a centre: v = frequency r + amplitude noise(noiseScale x),
 *   r the distance from the axis; the value is (1 - cos(2 pi v)) / 2 in [0, 1] (0 where a ring
 *   starts: a smooth profile, so that the rings stay smooth where the value is interpolated
 *   between mesh points).
 * - Marble: v = frequency (x - centre) . axis + amplitude turbulence(noiseScale x), turbulence
 *   the sum over 5 octaves of |noise| halved per octave; the value is (1 + sin(2 pi v)) / 2.
 * Both are seamless over P because they are functions of the place in space only.
 */
#ifndef hexshell_SolidTexture_h
#define hexshell_SolidTexture_h

#include <cstdint>
#include <vector>

namespace hexshell
{
/// Gradient noise at p, in about [-1, 1], 0 at every integer lattice point; seed picks the
/// gradients.
double gradientNoise(const double p[3], std::uint32_t seed);
/// Sum of |gradientNoise(2^k p)| / 2^k over octaves k = 0 .. octaves - 1.
double turbulence(const double p[3], int octaves, std::uint32_t seed);

struct ProceduralTexture
{
  double centre[3] = { 0, 0, 0 };
  double axis[3] = { 0, 0, 1 }; ///< unit; wood: the rings' axis; marble: across the veins
  double frequency = 1.0;       ///< rings or veins per unit length
  double amplitude = 0.5;       ///< noise, in rings or veins
  double noiseScale = 1.0;      ///< noise lattice cells per unit length
  std::uint32_t seed = 0;
};

double woodTexture(const ProceduralTexture& t, const double x[3]);
double marbleTexture(const ProceduralTexture& t, const double x[3]);

/// A regular grid of samples: dims points along each axis (1 along an axis: constant along
/// it), point (i, j, k) at origin + (i, j, k) * spacing, components values per point, x fastest.
struct ImageGrid
{
  int dims[3] = { 1, 1, 1 };
  double origin[3] = { 0, 0, 0 };
  double spacing[3] = { 1, 1, 1 };
  int components = 1;
  std::vector<double> values;
};

/**
 * The trilinear value of the grid at x into out (components doubles). Returns false, with out
 * unset, when x lies outside the grid's box by more than tolerance x spacing along an axis
 * (axes with one point accept any coordinate); a point within the tolerance is clamped.
 */
bool sampleImage(const ImageGrid& image, const double x[3], double* out, double tolerance = 1e-6);
}

#endif
