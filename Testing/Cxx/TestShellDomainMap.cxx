// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellDomainMap, vtkShellSolidTexture and vtkShellGeometricTexture on hex meshes of the
// generated shapes (vtkHexShellShapeSource, vtkHexShellMesher, L = 3, thickness 2%, the first
// lattice): the box
// torus on the polycube domain (genus 1) and the cube-sphere on the sphere domain.
// - The map: no cell of the hex mesh inverted in P's image; level-0 points land on their
//   DomainCoordinates (exactly); M -> P -> M returns the hex points, and 300 random points of
//   random hexes (no arrays: located in M), within 1e-6 of the shell's thickness |d|.
// - Solid texture: a linear ramp image over P gives, at every point, a x X + b of its place X;
//   on M0 (level 0) a x DomainCoordinates + b; along every column (the points of one
//   DomainCoordinates) a field linear in the level: all within 1e-9 of the ramp's range.
//   Wood and marble lie in [0, 1].
// - Geometric texture: small spheres placed in P at level 1/2 land in M's shell (every point in
//   a hex), their points' levels within 1/2 +- the sphere radius over h (2e-3), their mean 1/2 +- 0.02.
// - The tet mesh by its curves: exact on a radial shell cut into tets; against the hexes' map
//   on the shapes; the Fig. 5 spheres: no tet flipped in P, P -> M -> P to rounding.
// - Errors: a dataset without DomainCoordinates, points outside P, an image that does not
//   cover P, INVERSE without the reference: each an error naming it.
#include "HexShellMessages.h"
#include "DomainMapTestMeshes.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellShapeSource.h"
#include "vtkOffsetShell.h"
#include "vtkShellHarmonicField.h"
#include "vtkShellTetMesher.h"
#include "vtkShellDomainMap.h"
#include "vtkShellGeometricTexture.h"
#include "vtkShellSolidTexture.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"
#include "vtkCellType.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <random>
#include <string>

using namespace hexshell_test;

namespace
{
double dist(const double a[3], const double b[3])
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
    (a[2] - b[2]) * (a[2] - b[2]));
}

vtkSmartPointer<vtkUnstructuredGrid> hexMesh(int shape, bool sphere)
{
  vtkNew<vtkHexShellShapeSource> source;
  source->SetShape(shape);
  source->SetResolution(4);
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputConnection(source->GetOutputPort());
  mesher->SetNumberOfLayers(3);
  mesher->SetThickness(2.0);
  mesher->SetMaximumVolumeError(0.0); // the first lattice: a small mesh is enough here
  if (sphere)
  {
    mesher->SetDomainToSphere();
  }
  mesher->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(mesher->GetOutput());
  return out;
}

// Runs `alg`, expecting an error containing `expected`.
bool refused(const std::string& what, vtkAlgorithm* alg, const std::string& expected)
{
  vtkNew<Messages> errors;
  alg->AddObserver(vtkCommand::ErrorEvent, errors);
  alg->Update();
  std::cout << what << ": " << errors->Text;
  return check(what + ": error names '" + expected + "'",
    errors->Text.find(expected) != std::string::npos);
}

bool mapRoundTrip(const std::string& what, vtkUnstructuredGrid* hex, double size, bool sphere)
{
  vtkNew<vtkShellDomainMap> forward;
  forward->SetInputData(hex);
  forward->Update();
  vtkPointSet* p = forward->GetOutput();
  bool ok = checkNear(what + ": points in P", p->GetNumberOfPoints(), hex->GetNumberOfPoints(), 0);
  ok &= checkNear(what + ": InvertedDomainCells", fieldValue(p, "InvertedDomainCells"), 0, 0);
  vtkDataArray* dc = hex->GetPointData()->GetArray("DomainCoordinates");
  vtkDataArray* f = hex->GetPointData()->GetArray("HarmonicField");
  double onP0 = 0.0;
  for (vtkIdType i = 0; i < hex->GetNumberOfPoints(); ++i)
  {
    if (f->GetComponent(i, 0) == 0.0)
    {
      double X[3], d[3];
      p->GetPoint(i, X);
      dc->GetTuple(i, d);
      onP0 = std::max(onP0, dist(X, d));
    }
  }
  ok &= checkRange(what + ": level 0 on P0", onP0, 0, 0);

  vtkNew<vtkShellDomainMap> inverse;
  inverse->SetInputData(p);
  inverse->SetReferenceData(hex);
  inverse->SetDirectionToInverse();
  inverse->Update();
  ok &= checkNear(what + ": points back in M", inverse->GetOutput()->GetNumberOfPoints(),
    hex->GetNumberOfPoints(), 0);
  if (!ok)
  {
    return false;
  }
  double worst = 0.0;
  for (vtkIdType i = 0; i < hex->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    hex->GetPoint(i, a);
    inverse->GetOutput()->GetPoint(i, b);
    worst = std::max(worst, dist(a, b) / size);
  }
  ok &= checkRange(what + ": hex points M -> P -> M", worst, 0, 1e-6);

  // Random points of random hexes, without arrays: located in M, then in P.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkGenericCell> cell;
  for (int i = 0; i < 300; ++i)
  {
    const vtkIdType c = std::min<vtkIdType>(
      static_cast<vtkIdType>(u(rng) * hex->GetNumberOfCells()), hex->GetNumberOfCells() - 1);
    hex->GetCell(c, cell);
    double r[3] = { u(rng), u(rng), u(rng) }, x[3], w[8];
    int sub = 0;
    cell->EvaluateLocation(sub, r, x, w);
    pts->InsertNextPoint(x);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pts);
  vtkNew<vtkShellDomainMap> f2;
  f2->SetInputData(cloud);
  f2->SetReferenceData(hex);
  vtkNew<vtkShellDomainMap> i2;
  i2->SetInputConnection(f2->GetOutputPort());
  i2->SetReferenceData(hex);
  i2->SetDirectionToInverse();
  i2->Update();
  double worstRandom = 0.0;
  ok &= checkNear(what + ": random points mapped", i2->GetOutput()->GetNumberOfPoints(), 300, 0);
  if (!ok)
  {
    return false;
  }
  for (vtkIdType i = 0; i < i2->GetOutput()->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    pts->GetPoint(i, a);
    i2->GetOutput()->GetPoint(i, b);
    worstRandom = std::max(worstRandom, dist(a, b) / size);
  }
  std::cout << what << ": " << hex->GetNumberOfCells() << " hexes, h "
            << fieldValue(p, "DomainShellThickness") << ", direction "
            << fieldValue(p, "DomainShellDirection") << "; round trip off by " << worst
            << " (hex points), " << worstRandom << " (random points) of |d|\n";
  ok &= checkRange(what + ": random points M -> P -> M", worstRandom, 0, 1e-6);

  // The other way: those points of P to M (the inverse adds the exact DomainCoordinates and
  // level of each point's place), and back by these arrays. Exact where P0's normal is one
  // direction (the sphere, a polycube's faces); over a polycube's edges the faces' offsets
  // leave wedges that only the hexes' images fill, and there the arrays are interpolated.
  vtkNew<vtkShellDomainMap> f3;
  f3->SetInputConnection(i2->GetOutputPort());
  f3->SetReferenceData(hex);
  f3->Update();
  double worstP = 0.0;
  int exact = 0;
  for (vtkIdType i = 0; i < f3->GetOutput()->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    f2->GetOutput()->GetPoint(i, a);
    f3->GetOutput()->GetPoint(i, b);
    worstP = std::max(worstP, dist(a, b) / size);
    exact += dist(a, b) <= 1e-9 * size ? 1 : 0;
  }
  std::cout << what << ": random points P -> M -> P off by " << worstP << " of |d|, " << exact
            << " of 300 within 1e-9\n";
  ok &= checkNear(what + ": random points P -> M -> P", f3->GetOutput()->GetNumberOfPoints(), 300, 0);
  ok &= checkRange(what + ": random points P -> M -> P exact", exact, sphere ? 300 : 240, 300);
  return ok;
}

bool solidTexture(const std::string& what, vtkUnstructuredGrid* hex)
{
  vtkNew<vtkShellDomainMap> forward;
  forward->SetInputData(hex);
  forward->Update();
  double b[6];
  forward->GetOutput()->GetBounds(b);
  // A ramp image a . x + b over P's box, a little larger.
  const double a[3] = { 0.7, -0.4, 1.3 }, c = 0.25;
  vtkNew<vtkImageData> image;
  image->SetDimensions(9, 8, 7);
  double origin[3], spacing[3];
  for (int d = 0; d < 3; ++d)
  {
    const double pad = 0.05 * (b[2 * d + 1] - b[2 * d]);
    origin[d] = b[2 * d] - pad;
    spacing[d] = (b[2 * d + 1] - b[2 * d] + 2 * pad) / (image->GetDimensions()[d] - 1);
  }
  image->SetOrigin(origin);
  image->SetSpacing(spacing);
  vtkNew<vtkDoubleArray> ramp;
  ramp->SetName("Ramp");
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double x[3];
    image->GetPoint(i, x);
    ramp->InsertNextValue(a[0] * x[0] + a[1] * x[1] + a[2] * x[2] + c);
  }
  image->GetPointData()->SetScalars(ramp);
  vtkNew<vtkShellSolidTexture> texture;
  texture->SetInputData(hex);
  if (!check(what + ": P's box", forward->GetOutput()->GetNumberOfPoints() > 0))
  {
    return false;
  }
  texture->SetTextureImageData(image);
  texture->SetTextureToImage();
  texture->Update();
  vtkDataArray* t = vtkDataSet::SafeDownCast(texture->GetOutput())->GetPointData()->GetArray("SolidTexture");
  bool ok = check(what + ": SolidTexture", t != nullptr);
  if (!ok)
  {
    return false;
  }
  const double range = std::abs(a[0]) * (b[1] - b[0]) + std::abs(a[1]) * (b[3] - b[2]) +
    std::abs(a[2]) * (b[5] - b[4]);
  vtkDataArray* dc = hex->GetPointData()->GetArray("DomainCoordinates");
  vtkDataArray* f = hex->GetPointData()->GetArray("HarmonicField");
  double offPlace = 0.0, offP0 = 0.0, offColumn = 0.0;
  std::map<std::array<double, 3>, std::vector<vtkIdType>> columns;
  for (vtkIdType i = 0; i < hex->GetNumberOfPoints(); ++i)
  {
    double X[3], d[3];
    forward->GetOutput()->GetPoint(i, X);
    dc->GetTuple(i, d);
    const double v = t->GetComponent(i, 0);
    offPlace = std::max(offPlace, std::abs(v - (a[0] * X[0] + a[1] * X[1] + a[2] * X[2] + c)));
    if (f->GetComponent(i, 0) == 0.0)
    {
      offP0 = std::max(offP0, std::abs(v - (a[0] * d[0] + a[1] * d[1] + a[2] * d[2] + c)));
    }
    columns[{ d[0], d[1], d[2] }].push_back(i);
  }
  // Along each column: the texture is linear in the level (a line through its two ends).
  for (const auto& col : columns)
  {
    vtkIdType lo = col.second[0], hi = col.second[0];
    for (vtkIdType i : col.second)
    {
      lo = f->GetComponent(i, 0) < f->GetComponent(lo, 0) ? i : lo;
      hi = f->GetComponent(i, 0) > f->GetComponent(hi, 0) ? i : hi;
    }
    const double f0 = f->GetComponent(lo, 0), f1 = f->GetComponent(hi, 0);
    for (vtkIdType i : col.second)
    {
      if (f1 > f0)
      {
        const double s = (f->GetComponent(i, 0) - f0) / (f1 - f0);
        const double line = t->GetComponent(lo, 0) + s * (t->GetComponent(hi, 0) - t->GetComponent(lo, 0));
        offColumn = std::max(offColumn, std::abs(t->GetComponent(i, 0) - line));
      }
    }
  }
  std::cout << what << ": ramp texture off by " << offPlace / range << " (places), "
            << offP0 / range << " (M0 in the domain coordinates), " << offColumn / range
            << " (columns) of its range, " << columns.size() << " columns\n";
  ok &= checkRange(what + ": ramp at the places", offPlace / range, 0, 1e-9);
  ok &= checkRange(what + ": ramp on M0 in the domain coordinates", offP0 / range, 0, 1e-9);
  ok &= checkRange(what + ": ramp linear along the columns", offColumn / range, 0, 1e-9);

  for (int kind : { vtkShellSolidTexture::WOOD, vtkShellSolidTexture::MARBLE })
  {
    vtkNew<vtkShellSolidTexture> proc;
    proc->SetInputData(hex);
    proc->SetTexture(kind);
    proc->Update();
    double r[2];
    vtkDataSet::SafeDownCast(proc->GetOutput())->GetPointData()->GetArray("SolidTexture")->GetRange(r);
    ok &= checkRange(what + ": procedural texture low", r[0], 0, 0.2);
    ok &= checkRange(what + ": procedural texture high", r[1], 0.8, 1);
  }
  // An image that covers half of P.
  vtkNew<vtkImageData> small;
  small->DeepCopy(image);
  double half[3] = { spacing[0] * 0.5, spacing[1], spacing[2] };
  small->SetSpacing(half);
  vtkNew<vtkShellSolidTexture> uncovered;
  uncovered->SetInputData(hex);
  uncovered->SetTextureImageData(small);
  uncovered->SetTextureToImage();
  ok &= refused(what + ": an image short of P", uncovered, "outside the texture image");
  return ok;
}

bool geometricTexture(const std::string& what, vtkUnstructuredGrid* hex)
{
  vtkNew<vtkShellDomainMap> forward;
  forward->SetInputData(hex);
  forward->Update();
  vtkPointSet* p = forward->GetOutput();
  const double h = fieldValue(p, "DomainShellThickness");
  if (!check(what + ": points in P", p->GetNumberOfPoints() == hex->GetNumberOfPoints()))
  {
    return false;
  }
  const double radius = 0.2 * h;
  // Spheres centred half-way up the columns of a few level-0 points: the middle of the segment
  // from the point's place at level 0 to that at level 1 (P's levels are linear there).
  vtkDataArray* dc = hex->GetPointData()->GetArray("DomainCoordinates");
  vtkDataArray* f = hex->GetPointData()->GetArray("HarmonicField");
  std::map<std::array<double, 3>, std::array<vtkIdType, 2>> ends;
  for (vtkIdType i = 0; i < hex->GetNumberOfPoints(); ++i)
  {
    double d[3];
    dc->GetTuple(i, d);
    auto& e = ends.emplace(std::array<double, 3>{ d[0], d[1], d[2] }, std::array<vtkIdType, 2>{ -1, -1 }).first->second;
    if (f->GetComponent(i, 0) == 0.0)
    {
      e[0] = i;
    }
    if (f->GetComponent(i, 0) == 1.0)
    {
      e[1] = i;
    }
  }
  vtkNew<vtkAppendPolyData> spheres;
  int placed = 0, k = 0;
  for (const auto& e : ends)
  {
    if (e.second[0] < 0 || e.second[1] < 0 || (k++ % 37) != 0 || placed >= 12)
    {
      continue;
    }
    double a[3], b[3];
    p->GetPoint(e.second[0], a);
    p->GetPoint(e.second[1], b);
    vtkNew<vtkSphereSource> s;
    s->SetCenter(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]));
    s->SetRadius(radius);
    s->SetThetaResolution(12);
    s->SetPhiResolution(8);
    spheres->AddInputConnection(s->GetOutputPort());
    ++placed;
  }
  vtkNew<vtkShellGeometricTexture> geo;
  geo->SetInputConnection(spheres->GetOutputPort());
  geo->SetReferenceData(hex);
  geo->Update();
  vtkPolyData* out = geo->GetOutput();
  vtkDataArray* level = out->GetPointData()->GetArray("HarmonicField");
  bool ok = check(what + ": spheres mapped", out->GetNumberOfPoints() > 0 && level);
  if (!ok)
  {
    return false;
  }
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(hex);
  locator->BuildLocator();
  vtkIdType outside = 0;
  double lo = 1, hi = 0, mean = 0;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3], pc[3], w[8];
    out->GetPoint(i, x);
    outside += locator->FindCell(x, 1e-9, cell, pc, w) < 0 ? 1 : 0;
    const double l = level->GetComponent(i, 0);
    lo = std::min(lo, l);
    hi = std::max(hi, l);
    mean += l;
  }
  mean /= out->GetNumberOfPoints();
  std::cout << what << ": " << placed << " spheres, " << out->GetNumberOfPoints()
            << " points in M, " << outside << " outside the hexes, levels [" << lo << ", " << hi
            << "], mean " << mean << "\n";
  ok &= checkNear(what + ": sphere points outside M's shell", outside, 0, 0);
  // (P's image of a hex is trilinear: on the sphere its faces are chords, 1e-3 off the levels.)
  ok &= checkRange(what + ": lowest level", lo, 0.5 - 0.2 - 2e-3, 0.5);
  ok &= checkRange(what + ": highest level", hi, 0.5, 0.5 + 0.2 + 2e-3);
  ok &= checkNear(what + ": mean level", mean, 0.5, 0.02);

  // A sphere above P1.
  vtkNew<vtkSphereSource> far;
  double a[3];
  p->GetPoint(ends.begin()->second[1], a);
  far->SetCenter(a[0] * 3, a[1] * 3, a[2] * 3);
  far->SetRadius(radius);
  vtkNew<vtkShellGeometricTexture> bad;
  bad->SetInputConnection(far->GetOutputPort());
  bad->SetReferenceData(hex);
  ok &= refused(what + ": a sphere outside P", bad, "outside the domain shell P");
  return ok;
}

// The tet mesh of the same shell (steps 1-3 on the shape at the mesher's thickness), with its
// harmonic field and no DomainCoordinates.
vtkSmartPointer<vtkUnstructuredGrid> tetMesh(int shape)
{
  vtkNew<vtkHexShellShapeSource> source;
  source->SetShape(shape);
  source->SetResolution(4);
  vtkNew<vtkOffsetShell> offset;
  offset->SetInputConnection(source->GetOutputPort());
  offset->SetThickness(2.0);
  vtkNew<vtkShellTetMesher> tets;
  tets->SetInputConnection(offset->GetOutputPort());
  vtkNew<vtkShellHarmonicField> field;
  field->SetInputConnection(tets->GetOutputPort());
  field->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(field->GetOutput());
  return out;
}

double signedTetVolume(vtkPointSet* ds, vtkIdType c)
{
  vtkNew<vtkIdList> ids;
  ds->GetCellPoints(c, ids);
  double p[4][3];
  for (int k = 0; k < 4; ++k)
  {
    ds->GetPoint(ids->GetId(k), p[k]);
  }
  double a[3], b[3], e[3];
  for (int d = 0; d < 3; ++d)
  {
    a[d] = p[1][d] - p[0][d];
    b[d] = p[2][d] - p[0][d];
    e[d] = p[3][d] - p[0][d];
  }
  return a[0] * (b[1] * e[2] - b[2] * e[1]) - a[1] * (b[0] * e[2] - b[2] * e[0]) +
    a[2] * (b[0] * e[1] - b[1] * e[0]);
}

// The tet mesh of the shell laid out in P by its integral curves (ShellDomainMap FORWARD with
// the hex mesh as reference): every point gets DomainCoordinates, nearly all by their curve;
// they agree with the hex mesh's own map (location in its hexes) where a tet point lies in a
// hex; the tets keep their orientation in P; back to M through the hex mesh within a small part
// of the thickness; KeepPoints leaves the points and a solid texture samples the result.
bool tetMeshByCurves(const std::string& what, int shape, vtkUnstructuredGrid* hex, double size)
{
  vtkSmartPointer<vtkUnstructuredGrid> tets = tetMesh(shape);
  const vtkIdType n = tets->GetNumberOfPoints();
  bool ok = check(what + ": tet mesh", n > 0 && !tets->GetPointData()->GetArray("DomainCoordinates"));
  vtkNew<vtkShellDomainMap> forward;
  forward->SetInputData(tets);
  forward->SetReferenceData(hex);
  forward->Update();
  vtkPointSet* p = forward->GetOutput();
  vtkDataArray* dc = p->GetPointData()->GetArray("DomainCoordinates");
  ok &= check(what + ": tet DomainCoordinates", p->GetNumberOfPoints() == n && dc);
  if (!ok)
  {
    return false;
  }
  const double traced = fieldValue(p, "DomainCurvesTraced");
  const double located = fieldValue(p, "DomainCurvesLocated");
  std::cout << what << ": " << n << " tet points, " << traced << " by their curve, " << located
            << " located, foot distance at most " << fieldValue(p, "DomainFootDistanceMaximum")
            << std::endl;
  ok &= checkNear(what + ": every point mapped", traced + located, static_cast<double>(n), 0);
  ok &= checkRange(what + ": points located instead of traced", located, 0, 0.002 * n);
  // M0 of the tet mesh against the quads of the hex mesh's first lattice: their chords.
  ok &= checkRange(what + ": foot distance / |d|", fieldValue(p, "DomainFootDistanceMaximum") / size, 0, 0.75);

  // Against the hex mesh's map where a tet point lies in a hex.
  double worst = 0.0, sum = 0.0;
  vtkIdType compared = 0;
  {
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(hex);
    locator->BuildLocator();
    vtkNew<vtkGenericCell> cell;
    vtkDataArray* hexDc = hex->GetPointData()->GetArray("DomainCoordinates");
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3], pc[3], w[8];
      tets->GetPoint(i, x);
      const vtkIdType c = locator->FindCell(x, 0.0, cell, pc, w);
      if (c < 0)
      {
        continue;
      }
      double d[3] = { 0, 0, 0 }, e[3];
      for (int k = 0; k < 8; ++k)
      {
        hexDc->GetTuple(cell->GetPointId(k), e);
        for (int j = 0; j < 3; ++j)
        {
          d[j] += w[k] * e[j];
        }
      }
      dc->GetTuple(i, e);
      const double gap = dist(d, e);
      worst = std::max(worst, gap);
      sum += gap;
      ++compared;
    }
  }
  // The lattice's spacing in P0: the mean edge of the hexes' faces on level 0, in domain units.
  double edgeSum = 0.0;
  vtkIdType edges = 0;
  {
    vtkDataArray* hexDc = hex->GetPointData()->GetArray("DomainCoordinates");
    vtkDataArray* hexF = hex->GetPointData()->GetArray("HarmonicField");
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < hex->GetNumberOfCells(); ++c)
    {
      hex->GetCellPoints(c, ids);
      for (int k = 0; k < 4; ++k)
      {
        const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 4);
        if (hexF->GetComponent(a, 0) == 0.0 && hexF->GetComponent(b, 0) == 0.0)
        {
          double da[3], db[3];
          hexDc->GetTuple(a, da);
          hexDc->GetTuple(b, db);
          edgeSum += dist(da, db);
          ++edges;
        }
      }
    }
  }
  const double spacing = edgeSum / std::max<vtkIdType>(edges, 1);
  std::cout << what << ": against the hexes' map at " << compared << " points: mean "
            << sum / std::max<vtkIdType>(compared, 1) << ", worst " << worst << " (lattice spacing "
            << spacing << ")" << std::endl;
  ok &= checkRange(what + ": tet points inside hexes", static_cast<double>(compared), 0.25 * n, n);
  ok &= checkRange(what + ": mean gap to the hexes' map / spacing",
    sum / std::max<vtkIdType>(compared, 1) / spacing, 0, 0.05);
  // The worst is over a polycube's convex edges, where the hexes spread the sector of M that
  // every curve leaves onto the edge (and a stalled curve's climb along the tets' gradients
  // ends a little farther along it).
  ok &= checkRange(what + ": worst gap to the hexes' map / spacing", worst / spacing, 0, 2.0);

  // Orientation in P: linear tets cannot follow P where the curves converge (over a convex
  // edge of a polycube they all end on the edge) or next to a curved sheet (a tet's face on
  // M1 is a chord in M and in P at another scale): a few percent flip there.
  vtkIdType flipped = 0;
  for (vtkIdType c = 0; c < tets->GetNumberOfCells(); ++c)
  {
    const double before = signedTetVolume(tets, c), after = signedTetVolume(p, c);
    flipped += (before > 0) != (after > 0) ? 1 : 0;
  }
  std::cout << what << ": " << flipped << " of " << tets->GetNumberOfCells() << " tets flipped in P"
            << std::endl;
  ok &= checkRange(what + ": tets flipped in P", static_cast<double>(flipped), 0,
    0.08 * tets->GetNumberOfCells());

  // KeepPoints, then a solid texture on the tet mesh in M.
  vtkNew<vtkShellDomainMap> keep;
  keep->SetInputData(tets);
  keep->SetReferenceData(hex);
  keep->KeepPointsOn();
  vtkNew<vtkShellSolidTexture> wood;
  wood->SetInputConnection(keep->GetOutputPort());
  wood->Update();
  double moved = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double a[3], b[3];
    tets->GetPoint(i, a);
    keep->GetOutput()->GetPoint(i, b);
    moved = std::max(moved, dist(a, b));
  }
  ok &= checkRange(what + ": KeepPoints moves no point", moved, 0, 0);
  vtkDataArray* texture = wood->GetOutput()->GetPointData()->GetArray("SolidTexture");
  ok &= check(what + ": wood on the tet mesh", texture && texture->GetNumberOfTuples() == n);
  if (texture)
  {
    ok &= checkRange(what + ": wood in [0, 1] (low)", texture->GetRange()[0], 0, 1);
    ok &= checkRange(what + ": wood in [0, 1] (high)", texture->GetRange()[1], 0, 1);
  }
  return ok;
}

// The layered shell of DomainMapTestMeshes.h (M0 the sphere through the cube's grid points,
// f linear in the radius, every curve radial) as the reference, with its cube coordinates (a
// polycube), and its tets: each hex cut into 24 around its centre and its faces' centres, f
// and the radial gradient at every point. A hex vertex's curve runs down its column's edges,
// which are tet edges along which the interpolated gradient is radial: it ends on the column's
// level-0 point, whose DomainCoordinates it gets to rounding. A centre's curve ends near the
// middle of its face's or hex's columns.
bool exactCurves()
{
  const int n = 4, layers = 2;
  const double t = 0.2;
  const LayeredShell shell = makeLayeredShell(n, layers, t);
  const vtkIdType np = static_cast<vtkIdType>(shell.level.size());
  vtkNew<vtkPoints> hexPoints;
  hexPoints->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> dc, level;
  dc->SetName("DomainCoordinates");
  dc->SetNumberOfComponents(3);
  level->SetName("HarmonicField");
  for (vtkIdType i = 0; i < np; ++i)
  {
    hexPoints->InsertNextPoint(&shell.points[3 * i]);
    dc->InsertNextTuple(&shell.cube[3 * i]);
    level->InsertNextValue(shell.level[i]);
  }
  vtkNew<vtkUnstructuredGrid> hex;
  hex->SetPoints(hexPoints);
  hex->GetPointData()->AddArray(dc);
  hex->GetPointData()->AddArray(level);
  const std::size_t nh = shell.offsets.size() - 1;
  for (std::size_t c = 0; c < nh; ++c)
  {
    vtkIdType ids[8];
    std::copy(&shell.nodes[8 * c], &shell.nodes[8 * c] + 8, ids);
    hex->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }

  // The tets: points = the hex points, then the face centres (shared), then the hex centres.
  std::vector<double> xyz(shell.points), f(shell.level);
  auto addPoint = [&](const std::vector<vtkIdType>& of) {
    double c[3] = { 0, 0, 0 }, fc = 0.0;
    for (vtkIdType v : of)
    {
      for (int d = 0; d < 3; ++d)
      {
        c[d] += xyz[3 * v + d] / of.size();
      }
      fc += f[v] / of.size();
    }
    xyz.insert(xyz.end(), c, c + 3);
    f.push_back(fc);
    return static_cast<vtkIdType>(f.size() - 1);
  };
  static const int faces[6][4] = { { 0, 1, 2, 3 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 },
    { 2, 3, 7, 6 }, { 3, 0, 4, 7 } };
  std::map<std::array<vtkIdType, 4>, vtkIdType> faceCentre;
  std::vector<std::array<vtkIdType, 4>> tetList;
  for (std::size_t c = 0; c < nh; ++c)
  {
    const std::int64_t* h = &shell.nodes[8 * c];
    const vtkIdType centre = addPoint({ h, h + 8 });
    for (const auto& face : faces)
    {
      std::array<vtkIdType, 4> key = { h[face[0]], h[face[1]], h[face[2]], h[face[3]] };
      std::sort(key.begin(), key.end());
      auto it = faceCentre.find(key);
      const vtkIdType fc = it != faceCentre.end()
        ? it->second
        : (faceCentre[key] = addPoint({ h[face[0]], h[face[1]], h[face[2]], h[face[3]] }));
      for (int k = 0; k < 4; ++k)
      {
        tetList.push_back({ h[face[k]], h[face[(k + 1) % 4]], fc, centre });
      }
    }
  }
  vtkNew<vtkPoints> tetPoints;
  tetPoints->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> tf, grad, boundary;
  tf->SetName("HarmonicField");
  grad->SetName("HarmonicGradient");
  grad->SetNumberOfComponents(3);
  boundary->SetName("ShellBoundary");
  for (std::size_t i = 0; i < f.size(); ++i)
  {
    const double* x = &xyz[3 * i];
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    tetPoints->InsertNextPoint(x);
    tf->InsertNextValue(f[i]);
    grad->InsertNextTuple3(x[0] / (r * t), x[1] / (r * t), x[2] / (r * t));
    boundary->InsertNextValue(f[i] == 0.0 ? 0 : f[i] == 1.0 ? 1 : -1);
  }
  vtkNew<vtkUnstructuredGrid> tets;
  tets->SetPoints(tetPoints);
  for (auto tet : tetList)
  {
    vtkIdType ids[4] = { tet[0], tet[1], tet[2], tet[3] };
    tets->InsertNextCell(VTK_TETRA, 4, ids);
    if (signedTetVolume(tets, tets->GetNumberOfCells() - 1) < 0)
    {
      std::swap(ids[0], ids[1]);
      tets->ReplaceCell(tets->GetNumberOfCells() - 1, 4, ids);
    }
  }
  tets->GetPointData()->AddArray(tf);
  tets->GetPointData()->AddArray(grad);
  tets->GetPointData()->AddArray(boundary);

  vtkNew<vtkShellDomainMap> map;
  map->SetInputData(tets);
  map->SetReferenceData(hex);
  map->KeepPointsOn();
  map->Update();
  vtkDataArray* got = map->GetOutput()->GetPointData()->GetArray("DomainCoordinates");
  bool ok = check("exact curves: DomainCoordinates", got && got->GetNumberOfTuples() == tets->GetNumberOfPoints());
  if (!ok)
  {
    return false;
  }
  ok &= checkNear("exact curves: every point by its curve", fieldValue(map->GetOutput(), "DomainCurvesTraced"),
    static_cast<double>(tets->GetNumberOfPoints()), 0);
  double vertexGap = 0.0, centreGap = 0.0;
  for (vtkIdType i = 0; i < tets->GetNumberOfPoints(); ++i)
  {
    double d[3], e[3];
    got->GetTuple(i, d);
    if (i < np)
    {
      vertexGap = std::max(vertexGap, dist(d, &shell.cube[3 * i]));
      continue;
    }
    // A centre: the column under it is the face's (or hex's) columns; their mean on the cube.
    const double* x = &xyz[3 * i];
    const int axis = std::abs(x[0]) >= std::abs(x[1]) && std::abs(x[0]) >= std::abs(x[2]) ? 0
      : std::abs(x[1]) >= std::abs(x[2])                                               ? 1
                                                                                       : 2;
    for (int k = 0; k < 3; ++k)
    {
      e[k] = x[k] / std::abs(x[axis]); // the radial line through the cube's face
    }
    centreGap = std::max(centreGap, dist(d, e));
  }
  std::cout << "exact curves: " << tets->GetNumberOfPoints() << " points, hex vertices off by "
            << vertexGap << ", centres off the radial line's cube point by " << centreGap << std::endl;
  // RK4 steps from a vertex leave its column's edge by rounding and come back: 1e-4 of the
  // cube's size 2. A centre's radial line meets the cube where its columns' linear
  // interpolation on M0's chords does not quite: 15% of the quad edge 2/n.
  ok &= checkRange("exact curves: hex vertices' DomainCoordinates", vertexGap, 0, 2e-4);
  ok &= checkRange("exact curves: centres' DomainCoordinates", centreGap, 0, 0.15 * 2.0 / n);
  return ok;
}

// The paper's Fig. 5 shell (concentric spheres of radii 1 and 0.5, the inner one given as M1)
// on the sphere domain: its tet mesh laid out in P by its curves keeps every tet's orientation,
// its DomainCoordinates lie on the unit sphere and near the radial direction (the field's own
// error on this coarse mesh: 0.036), and random points of P go to M and back to rounding with
// the tet mesh itself as the reference.
bool fig5Spheres()
{
  vtkNew<vtkSphereSource> outer, inner;
  outer->SetRadius(1.0);
  outer->SetThetaResolution(48);
  outer->SetPhiResolution(48);
  inner->SetRadius(0.5);
  inner->SetThetaResolution(24);
  inner->SetPhiResolution(24);
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputConnection(outer->GetOutputPort());
  mesher->SetSecondSurfaceConnection(inner->GetOutputPort());
  mesher->SetDomainToSphere();
  mesher->SetNumberOfLayers(3);
  vtkNew<vtkOffsetShell> offset;
  offset->SetInputConnection(outer->GetOutputPort());
  offset->SetSecondSurfaceConnection(inner->GetOutputPort());
  vtkNew<vtkShellTetMesher> tets;
  tets->SetInputConnection(offset->GetOutputPort());
  vtkNew<vtkShellHarmonicField> field;
  field->SetInputConnection(tets->GetOutputPort());
  vtkNew<vtkShellDomainMap> inP, keep;
  inP->SetInputConnection(field->GetOutputPort());
  inP->SetReferenceConnection(mesher->GetOutputPort());
  keep->SetInputConnection(field->GetOutputPort());
  keep->SetReferenceConnection(mesher->GetOutputPort());
  keep->KeepPointsOn();
  inP->Update();
  keep->Update();
  vtkDataSet* m = field->GetOutput();
  vtkPointSet* p = inP->GetOutput();
  vtkDataArray* dc = p->GetPointData()->GetArray("DomainCoordinates");
  bool ok = check("Fig. 5: tets in P", m->GetNumberOfPoints() > 0 && p->GetNumberOfPoints() == m->GetNumberOfPoints() && dc);
  if (!ok)
  {
    return false;
  }
  double offSphere = 0.0, offRadial = 0.0;
  for (vtkIdType i = 0; i < m->GetNumberOfPoints(); ++i)
  {
    double x[3], d[3];
    m->GetPoint(i, x);
    dc->GetTuple(i, d);
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    const double u[3] = { x[0] / r, x[1] / r, x[2] / r };
    offSphere = std::max(offSphere, std::abs(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 1.0));
    offRadial = std::max(offRadial, dist(d, u));
  }
  vtkIdType flipped = 0;
  for (vtkIdType c = 0; c < p->GetNumberOfCells(); ++c)
  {
    flipped += (signedTetVolume(vtkPointSet::SafeDownCast(m), c) > 0) != (signedTetVolume(p, c) > 0) ? 1 : 0;
  }
  std::cout << "Fig. 5: " << m->GetNumberOfCells() << " tets, " << flipped << " flipped in P; "
            << "DomainCoordinates off the unit sphere by " << offSphere << ", off the radial "
            << "direction by " << offRadial << std::endl;
  ok &= checkNear("Fig. 5: tets flipped in P", static_cast<double>(flipped), 0, 0);
  ok &= checkRange("Fig. 5: DomainCoordinates on the unit sphere", offSphere, 0, 1e-12);
  ok &= checkRange("Fig. 5: DomainCoordinates radial", offRadial, 0, 0.03);

  // Random points of P (in the tets' images) to M and back, the tet mesh as the reference.
  vtkNew<vtkShellDomainMap> refInP;
  refInP->SetInputData(keep->GetOutput());
  refInP->Update();
  vtkPointSet* image = refInP->GetOutput();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkIdList> ids;
  for (int i = 0; i < 2000; ++i)
  {
    const vtkIdType c = std::min<vtkIdType>(static_cast<vtkIdType>(u(rng) * image->GetNumberOfCells()),
      image->GetNumberOfCells() - 1);
    image->GetCellPoints(c, ids);
    double w[4], sum = 0.0, x[3] = { 0, 0, 0 };
    for (double& wk : w)
    {
      sum += (wk = -std::log(std::max(u(rng), 1e-300))); // uniform in the tet
    }
    for (int k = 0; k < 4; ++k)
    {
      double y[3];
      image->GetPoint(ids->GetId(k), y);
      for (int d = 0; d < 3; ++d)
      {
        x[d] += w[k] / sum * y[d];
      }
    }
    pts->InsertNextPoint(x);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pts);
  vtkNew<vtkShellDomainMap> toM, toP;
  toM->SetInputData(cloud);
  toM->SetReferenceData(keep->GetOutput());
  toM->SetDirectionToInverse();
  toP->SetInputConnection(toM->GetOutputPort());
  toP->SetReferenceData(keep->GetOutput());
  toP->Update();
  ok &= checkNear("Fig. 5: random points P -> M -> P", toP->GetOutput()->GetNumberOfPoints(), 2000, 0);
  double back = 0.0;
  for (vtkIdType i = 0; i < toP->GetOutput()->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    pts->GetPoint(i, a);
    toP->GetOutput()->GetPoint(i, b);
    back = std::max(back, dist(a, b) / 0.5);
  }
  std::cout << "Fig. 5: random points P -> M -> P off by " << back << " of the shell's thickness" << std::endl;
  ok &= checkRange("Fig. 5: random points P -> M -> P", back, 0, 1e-6);
  return ok;
}

bool errors()
{
  vtkNew<vtkSphereSource> plain;
  vtkNew<vtkShellDomainMap> map;
  map->SetInputConnection(plain->GetOutputPort());
  bool ok = refused("no DomainCoordinates (map)", map, "no point data DomainCoordinates");
  vtkNew<vtkShellSolidTexture> tex;
  tex->SetInputConnection(plain->GetOutputPort());
  ok &= refused("no DomainCoordinates (texture)", tex, "no point data DomainCoordinates");
  vtkNew<vtkShellDomainMap> inverse;
  inverse->SetInputConnection(plain->GetOutputPort());
  inverse->SetDirectionToInverse();
  ok &= refused("INVERSE without a reference", inverse, "needs the reference mesh");
  vtkNew<vtkShellSolidTexture> image;
  image->SetInputConnection(plain->GetOutputPort());
  image->SetTextureToImage();
  ok &= refused("IMAGE without an image", image, "needs the texture image");
  return ok;
}
}

int TestShellDomainMap(int, char*[])
{
  bool ok = errors();
  ok &= exactCurves();
  ok &= fig5Spheres();
  struct Case
  {
    const char* name;
    int shape;
    bool sphere;
  };
  for (const Case& c : { Case{ "box torus, polycube", 2, false }, Case{ "cube-sphere, sphere", 0, true } })
  {
    vtkSmartPointer<vtkUnstructuredGrid> hex = hexMesh(c.shape, c.sphere);
    if (!check(std::string(c.name) + ": hex mesh", hex->GetNumberOfCells() > 0 &&
          hex->GetPointData()->GetArray("DomainCoordinates")))
    {
      ok = false;
      continue;
    }
    const double size = std::abs(fieldValue(hex, "Thickness"));
    ok &= mapRoundTrip(c.name, hex, size, c.sphere);
    ok &= solidTexture(c.name, hex);
    ok &= geometricTexture(c.name, hex);
    ok &= tetMeshByCurves(c.name, c.shape, hex, size);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
