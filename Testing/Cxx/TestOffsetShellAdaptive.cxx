// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkOffsetShell's adaptive and per-vertex thickness on generated shapes:
// - a dumbbell (two lobes of radius 1 joined by a neck of radius 0.06) inward at d = -0.1: the
//   uniform offset splits at the neck; AdaptiveThickness off refuses and names the narrowest
//   place; on, M1 is one closed genus-0 surface disjoint from M0, LocalThickness is d far from
//   the neck and in [MinimumThicknessRatio |d|, 0.45 x the neck's width] at the neck;
// - a torus (R = 1, r = 0.8: a hole 0.4 across) outward at d = 0.25: the uniform offset fills
//   the hole; adaptive keeps genus 1;
// - a sphere where the uniform shell fits: adaptive on and off give the same points and
//   triangles, LocalThickness == d everywhere, ReducedAreaFraction == 0;
// - ThicknessArray: a per-vertex thickness on the sphere, used as given.
#include "HexShellTestUtilities.h"
#include "OffsetShellTestTools.h"
#include "vtkOffsetShell.h"

#include "common/SurfaceCheck.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <functional>
#include <iostream>

using namespace hexshell_test;

namespace
{
/// A closed surface of revolution about z: points (r(phi) cos theta, r(phi) sin theta, z(phi))
/// for phi in (0, pi), with one pole point at each end.
vtkSmartPointer<vtkPolyData> revolve(const std::function<double(double)>& r,
  const std::function<double(double)>& z, int nPhi, int nTheta)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->InsertNextPoint(0, 0, z(0));
  for (int i = 1; i < nPhi; ++i)
  {
    const double phi = M_PI * i / nPhi;
    for (int j = 0; j < nTheta; ++j)
    {
      const double th = 2 * M_PI * j / nTheta;
      pts->InsertNextPoint(r(phi) * std::cos(th), r(phi) * std::sin(th), z(phi));
    }
  }
  const vtkIdType south = pts->InsertNextPoint(0, 0, z(M_PI));
  vtkNew<vtkCellArray> polys;
  auto id = [&](int i, int j) { return vtkIdType(1 + (i - 1) * nTheta + (j + nTheta) % nTheta); };
  for (int j = 0; j < nTheta; ++j)
  {
    const vtkIdType top[3] = { 0, id(1, j), id(1, j + 1) };
    polys->InsertNextCell(3, top);
    const vtkIdType bottom[3] = { south, id(nPhi - 1, j + 1), id(nPhi - 1, j) };
    polys->InsertNextCell(3, bottom);
    for (int i = 1; i + 1 < nPhi; ++i)
    {
      offset_test::addQuad(polys, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  return pd;
}


/// Run the filter at d (model units); `errors` gets the error text.
vtkSmartPointer<vtkPolyData> offset(vtkPolyData* in, double d, bool adaptive, std::string& errors,
  const char* array = nullptr)
{
  vtkNew<vtkOffsetShell> f;
  vtkNew<offset_test::ErrorCatcher> catcher;
  f->AddObserver(vtkCommand::ErrorEvent, catcher);
  f->SetInputData(in);
  f->SetThickness(d);
  f->SetThicknessUnitsToModelUnits();
  f->SetAdaptiveThickness(adaptive);
  f->SetThicknessArray(array);
  f->Update();
  errors = catcher->Text;
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(f->GetOutput());
  return out;
}

/// M1 closed, of the given genus, one component, disjoint from M0 (its points at >= minDist).
bool checkShell(const std::string& tag, vtkPolyData* out, int genus, double minDist)
{
  offset_test::Split s;
  bool ok = check(tag + "output splits into M0 and M1", offset_test::split(out, s));
  if (!ok)
  {
    return false;
  }
  const hexshell::SurfaceReport r1 = hexshell::analyzeSurface(s.xyz1, s.m1c);
  ok &= check(tag + "M1 closed manifold: " + r1.describeProblems(), r1.isValidClosedSurface());
  ok &= checkNear(tag + "M1 components", r1.components, 1, 0);
  ok &= checkNear(tag + "M1 genus", r1.genus, genus, 0);
  const offset_test::Deviation dev = offset_test::deviation(out, s, 1.0);
  ok &= checkRange(tag + "M1 distance to M0", dev.minDist, minDist, 1e300);
  return ok;
}

/// LocalThickness at M0's points: smallest and largest magnitude.
void localRange(vtkPolyData* out, vtkIdType n0, double& lo, double& hi)
{
  vtkDataArray* a = out->GetPointData()->GetArray("LocalThickness");
  lo = 1e300;
  hi = -1e300;
  for (vtkIdType i = 0; a && i < n0; ++i)
  {
    lo = std::min(lo, std::abs(a->GetTuple1(i)));
    hi = std::max(hi, std::abs(a->GetTuple1(i)));
  }
}
}

int TestOffsetShellAdaptive(int, char*[])
{
  bool ok = true;
  std::string err;
  // Dumbbell: neck radius 0.06 at z = 0, lobes of radius ~1.
  auto dumbbell = revolve(
    [](double phi) { return std::sin(phi) * (1.0 - 0.94 * std::exp(-std::pow((phi - M_PI / 2) / 0.12, 2))); },
    [](double phi) { return 2.0 * std::cos(phi); }, 120, 32);
  const vtkIdType nd = dumbbell->GetNumberOfPoints();
  {
    auto refused = offset(dumbbell, -0.1, false, err);
    ok &= check("dumbbell, adaptive off: refused", refused->GetNumberOfCells() == 0);
    ok &= check("dumbbell, adaptive off: names the narrowest place: " + err,
      err.find("narrowest place is near") != std::string::npos);
    auto out = offset(dumbbell, -0.1, true, err);
    ok &= check("dumbbell, adaptive: an offset (" + err + ")", out->GetNumberOfCells() > 0);
    ok &= checkShell("dumbbell, adaptive: ", out, 0, 0.1 * 0.1);
    double lo, hi;
    localRange(out, nd, lo, hi);
    ok &= checkRange("dumbbell: smallest LocalThickness", lo, 0.025, 0.45 * 0.12 + 1e-9);
    ok &= checkNear("dumbbell: largest LocalThickness", hi, 0.1, 0);
    ok &= checkRange("dumbbell: ReducedAreaFraction", fieldValue(out, "ReducedAreaFraction"), 1e-4, 0.7);
    ok &= checkNear("dumbbell: LocalThicknessMinimum", fieldValue(out, "LocalThicknessMinimum"), lo, 0);
    ok &= checkRange("dumbbell: LocalThicknessMean", fieldValue(out, "LocalThicknessMean"), 0.06, 0.1);
    ok &= checkNear("dumbbell: field Thickness", fieldValue(out, "Thickness"), -0.1, 0);
  }
  // Torus with a small hole, outward.
  {
    auto t = offset_test::torus(1.0, 0.8, 64, 32);
    auto refused = offset(t, 0.25, false, err);
    ok &= check("torus, adaptive off: refused", refused->GetNumberOfCells() == 0);
    auto out = offset(t, 0.25, true, err);
    ok &= check("torus, adaptive: an offset (" + err + ")", out->GetNumberOfCells() > 0);
    ok &= checkShell("torus, adaptive: ", out, 1, 0.2 * 0.25);
    double lo, hi;
    localRange(out, t->GetNumberOfPoints(), lo, hi);
    ok &= checkRange("torus: smallest LocalThickness", lo, 0.0625, 0.45 * 0.4 + 1e-9);
    ok &= checkNear("torus: largest LocalThickness", hi, 0.25, 0);
  }
  // A sphere where the uniform shell fits: adaptive is a no-op, bitwise.
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(48);
    sphere->Update();
    vtkPolyData* in = sphere->GetOutput();
    auto on = offset(in, -0.1, true, err);
    auto off = offset(in, -0.1, false, err);
    bool same = on->GetNumberOfPoints() == off->GetNumberOfPoints() && on->GetNumberOfCells() == off->GetNumberOfCells();
    for (vtkIdType i = 0; same && i < on->GetNumberOfPoints(); ++i)
    {
      double a[3], b[3];
      on->GetPoint(i, a);
      off->GetPoint(i, b);
      same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    }
    ok &= check("sphere: adaptive on and off give the same M1", same && on->GetNumberOfCells() > 0);
    double lo, hi;
    localRange(on, in->GetNumberOfPoints(), lo, hi);
    ok &= checkNear("sphere: LocalThickness min == |d|", lo, 0.1, 0);
    ok &= checkNear("sphere: LocalThickness max == |d|", hi, 0.1, 0);
    ok &= checkNear("sphere: ReducedAreaFraction", fieldValue(on, "ReducedAreaFraction"), 0, 0);
    ok &= checkNear("sphere: LocalThicknessMean", fieldValue(on, "LocalThicknessMean"), 0.1, 1e-12);

    // ThicknessArray: 0.05 + 0.05 (z + 1) / 2 magnitudes, inward.
    vtkNew<vtkPolyData> withArray;
    withArray->ShallowCopy(in);
    vtkNew<vtkDoubleArray> t;
    t->SetName("Wall");
    for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
    {
      t->InsertNextValue(0.05 + 0.025 * (in->GetPoint(i)[2] + 1));
    }
    withArray->GetPointData()->AddArray(t);
    auto var = offset(withArray, -0.1, true, err, "Wall");
    ok &= checkShell("ThicknessArray: ", var, 0, 0.04);
    localRange(var, in->GetNumberOfPoints(), lo, hi);
    ok &= checkNear("ThicknessArray: smallest LocalThickness", lo, 0.05, 1e-3);
    ok &= checkNear("ThicknessArray: largest LocalThickness", hi, 0.1, 1e-3);
    ok &= checkRange("ThicknessArray: OffsetDeviationMaximum", fieldValue(var, "OffsetDeviationMaximum"), 0, 0.05);
    auto missing = offset(withArray, -0.1, true, err, "NoSuchArray");
    ok &= check("ThicknessArray missing: refused naming it: " + err,
      missing->GetNumberOfCells() == 0 && err.find("NoSuchArray") != std::string::npos);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
