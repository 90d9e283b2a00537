// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "sweep/SweepDiagnosis.h"

#include "sweep/HexSweep.h"
#include "sweep/HexUntangle.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace hexshell
{
namespace
{
double distance(const double* a, const double* b)
{
  return std::sqrt(
    (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
}
}

void quadCentreAndThickness(
  const double* const bottom[4], const double* const top[4], double centre[3], double& thickness)
{
  centre[0] = centre[1] = centre[2] = 0;
  thickness = 0;
  for (int i = 0; i < 4; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      centre[c] += bottom[i][c] / 4;
    }
    thickness += distance(bottom[i], top[i]) / 4;
  }
}

FarQuads countFarQuads(const std::vector<double>& ratios)
{
  FarQuads far;
  for (std::size_t q = 0; q < ratios.size(); ++q)
  {
    if (ratios[q] > 0.5)
    {
      ++far.count;
    }
    if (ratios[q] > far.worstRatio)
    {
      far.worstRatio = ratios[q];
      far.worst = static_cast<std::int64_t>(q);
    }
  }
  return far;
}

double longestCurveUnderInvertedHexes(const SweptMeshView& mesh)
{
  const std::vector<double>& x = *mesh.points;
  const std::vector<std::int64_t>& hexes = *mesh.hexes;
  const std::vector<std::int64_t>& quads = *mesh.quads;
  const std::size_t nv = static_cast<std::size_t>(mesh.numberOfQuadVertices);
  const std::size_t top = static_cast<std::size_t>(mesh.numberOfLayers) * nv;
  const std::size_t nq = quads.size() / 4, nh = hexes.size() / 8;
  std::vector<double> chord(nv);
  for (std::size_t v = 0; v < nv; ++v)
  {
    chord[v] = distance(&x[3 * v], &x[3 * (v + top)]);
  }
  std::vector<double> sorted(chord);
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted.empty() ? 0 : sorted[sorted.size() / 2];
  double longest = 0;
  for (std::size_t h = 0; h < nh && median > 0; ++h)
  {
    const double* c[8];
    for (int i = 0; i < 8; ++i)
    {
      c[i] = &x[3 * static_cast<std::size_t>(hexes[8 * h + i])];
    }
    if (hexScaledJacobian(c) <= 0)
    {
      for (int i = 0; i < 4; ++i)
      {
        longest = std::max(longest, chord[quads[4 * (h % nq) + i]] / median);
      }
    }
  }
  return longest;
}

std::string invertedHexesCause(const SweptMeshView& mesh, const FarQuads& far,
  const UntangleResult* untangled, std::int64_t inverted)
{
  std::ostringstream why;
  bool crevices = false;
  if (!far.count)
  {
    const double longest = longestCurveUnderInvertedHexes(mesh);
    crevices = longest >= 2;
    if (crevices)
    {
      why << "the curves under them are up to " << std::setprecision(3) << longest
          << " times as long as the median curve: the shell is much thicker there than "
             "elsewhere, typically where it fills a crevice of M0 narrower than twice its "
             "thickness (a smaller thickness would avoid them)";
    }
  }
  if (far.count)
  {
    why << far.count
        << " quads do not follow M0 (their centres lie farther from M0 than half the shell's "
        << "thickness; worst: quad " << far.worst << ", "
        << (far.worstRatio >= 2 ? "2 or more" : std::to_string(far.worstRatio))
        << " thicknesses): the quad mesh is too coarse for M0 there (a polycube map that "
           "squeezes a feature, or a feature thinner than the quads); give a finer or better "
           "quad mesh";
  }
  else if (!crevices)
  {
    why << "the quad mesh folds or the curves were traced too coarsely (lower StepLength)";
  }
  if (untangled)
  {
    why << " (the untangling moved " << untangled->movedVertices << " vertices and left "
        << inverted << " of " << untangled->invertedBefore
        << " inverted: a layer of hexes over these quads cannot be untangled "
        << "with the vertices on M0 and M1)";
  }
  return why.str();
}
}
