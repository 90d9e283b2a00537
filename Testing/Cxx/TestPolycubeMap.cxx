// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPolycubeMap on generated shapes (cube-sphere, vtkSphereSource, round torus) and on
// cuboid_torus_with_step and eight: P0 is checked here independently of the filter's
// own flag: every triangle on its chart's axis-aligned plane to 1e-9 of the size of P0, the
// plane on the lattice u Z (to 1e-9 of the size), positive area seen along its label's outward
// axis; PolycubeValid == 1; chart and corner counts in the expected ranges. Also the user's
// labeling path (the cube-sphere's exact labeling gives 6 charts and 8 corners) and an invalid
// labeling (reported, PolycubeValid == 0, labels returned as given), fertility (genus 4) with a
// valid map and, through its nearest-normal labeling, an invalid one (the flag must agree with
// the independent check), the bunny, bob and kitten (genus 1) with shape-following maps,
// fandisk through the cube fallback.
#include "HexShellData.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellShapeSource.h"
#include "vtkPolycubeMap.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iostream>

using namespace hexshell_test;

namespace
{
double field(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : -1e300;
}

/// Independent check of the output contract. Returns the number of bad triangles.
long long checkP0(vtkPolyData* out, vtkPolyData* cube, const std::string& what)
{
  vtkDataArray* pc = out->GetPointData()->GetArray("PolycubeCoordinates");
  vtkDataArray* lab = out->GetCellData()->GetArray("ChartLabel");
  if (!pc || !lab || pc->GetNumberOfComponents() != 3 ||
    lab->GetNumberOfTuples() != out->GetNumberOfCells())
  {
    std::cout << "FAIL: " << what << ": PolycubeCoordinates / ChartLabel missing\n";
    return -1;
  }
  if (cube->GetNumberOfPoints() != out->GetNumberOfPoints() ||
    cube->GetNumberOfCells() != out->GetNumberOfCells())
  {
    std::cout << "FAIL: " << what << ": P0 does not have M0's points and triangles\n";
    return -1;
  }
  const double u = field(out, "PolycubeLatticeSpacing");
  double b[6];
  cube->GetBounds(b);
  const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  long long bad = 0;
  auto it = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  vtkIdType t = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++t)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    const int l = static_cast<int>(lab->GetTuple1(t));
    const int a = l / 2, s = (l % 2) ? -1 : 1, p = (a + 1) % 3, q = (a + 2) % 3;
    double x[3][3];
    for (int k = 0; k < 3; ++k)
    {
      pc->GetTuple(ids[k], x[k]);
      double c[3];
      cube->GetPoint(ids[k], c);
      if (std::abs(c[0] - x[k][0]) + std::abs(c[1] - x[k][1]) + std::abs(c[2] - x[k][2]) > 0)
      {
        ++bad;
      }
    }
    const bool planar = std::abs(x[1][a] - x[0][a]) <= 1e-9 * size &&
      std::abs(x[2][a] - x[0][a]) <= 1e-9 * size;
    const double m = x[0][a] / u;
    const bool lattice = std::abs(m - std::round(m)) * u <= 1e-9 * size;
    const double area = 0.5 * s *
      ((x[1][p] - x[0][p]) * (x[2][q] - x[0][q]) - (x[1][q] - x[0][q]) * (x[2][p] - x[0][p]));
    if (!planar || !lattice || !(area > 0))
    {
      if (bad < 5)
      {
        std::cout << "  " << what << ": triangle " << t << " label " << l << (planar ? "" : " off-plane")
                  << (lattice ? "" : " off-lattice") << (area > 0 ? "" : " flipped") << "\n";
      }
      ++bad;
    }
  }
  return bad;
}

bool runCase(vtkPolyData* input, const std::string& what, int chartsLo, int chartsHi,
  int cornersLo, int cornersHi, bool expectValid = true, double areaMeanHi = 2.0,
  double angleMeanHi = -1.0)
{
  vtkNew<vtkPolycubeMap> f;
  f->SetInputData(input);
  f->Update();
  vtkPolyData* out = f->GetOutput(0);
  vtkPolyData* cube = f->GetOutput(1);
  const int charts = static_cast<int>(field(out, "NumberOfCharts"));
  const int corners = static_cast<int>(field(out, "NumberOfCorners"));
  std::cout << what << ": charts " << charts << ", corners " << corners << ", valid "
            << field(out, "PolycubeValid") << ", u " << field(out, "PolycubeLatticeSpacing")
            << ", angle distortion " << field(out, "AngleDistortionMean") << " / "
            << field(out, "AngleDistortionMax") << ", area distortion "
            << field(out, "AreaDistortionMean") << " / " << field(out, "AreaDistortionMax") << "\n";
  bool ok = check(what + ": output 0 keeps the triangles", out->GetNumberOfPolys() == input->GetNumberOfPolys());
  ok &= checkRange(what + ": lattice spacing > 0", field(out, "PolycubeLatticeSpacing"), 1e-300, 1e300);
  if (expectValid)
  {
    ok &= checkNear(what + ": PolycubeValid", field(out, "PolycubeValid"), 1, 0);
    ok &= checkNear(what + ": bad triangles of P0", static_cast<double>(checkP0(out, cube, what)), 0, 0);
    ok &= checkRange(what + ": charts", charts, chartsLo, chartsHi);
    ok &= checkRange(what + ": corners", corners, cornersLo, cornersHi);
    ok &= checkRange(what + ": mean angle distortion", field(out, "AngleDistortionMean"), 1.0,
      angleMeanHi > 0 ? angleMeanHi : (areaMeanHi > 2.0 ? 1.3 : 2.0));
    ok &= checkRange(what + ": mean area distortion", field(out, "AreaDistortionMean"), 1.0, areaMeanHi);
  }
  return ok;
}

/// The ChartLabel of `in` as the filter sees it: carried, triangle by triangle, into the
/// canonical order of hexshell::prepareSurface (the order of the filter's output).
vtkSmartPointer<vtkDataArray> preparedLabels(vtkPolyData* in)
{
  vtkNew<vtkPolyData> prepared;
  hexshell::SurfacePreparation report;
  std::string why;
  hexshell::prepareSurface(in, prepared, report, why);
  return prepared->GetCellData()->GetArray("ChartLabel");
}

bool userLabeling()
{
  // The cube-sphere's exact labeling, given as ChartLabel: used as is.
  vtkNew<vtkHexShellShapeSource> src;
  src->SetShapeToCubeSphere();
  src->SetResolution(6);
  src->GeneratePolycubeMapOn();
  src->Update();
  vtkNew<vtkPolyData> in;
  in->ShallowCopy(src->GetOutput());
  in->GetPointData()->RemoveArray("PolycubeCoordinates");
  in->GetFieldData()->Initialize();
  vtkNew<vtkPolycubeMap> f;
  f->SetInputData(in);
  f->Update();
  vtkPolyData* out = f->GetOutput();
  bool ok = checkNear("user labeling: valid", field(out, "PolycubeValid"), 1, 0);
  ok &= checkNear("user labeling: charts", field(out, "NumberOfCharts"), 6, 0);
  ok &= checkNear("user labeling: corners", field(out, "NumberOfCorners"), 8, 0);
  ok &= checkNear("user labeling: bad triangles", static_cast<double>(checkP0(out, f->GetOutput(1), "user")), 0, 0);
  vtkSmartPointer<vtkDataArray> given = preparedLabels(in);
  vtkDataArray* lab = out->GetCellData()->GetArray("ChartLabel");
  long long differ = 0;
  for (vtkIdType t = 0; t < in->GetNumberOfCells(); ++t)
  {
    differ += given->GetTuple1(t) != lab->GetTuple1(t);
  }
  ok &= checkNear("user labeling: labels kept", static_cast<double>(differ), 0, 0);

  // An invalid labeling: every triangle +X except a band of -X: one label covers most of the
  // surface, opposite labels touch. Reported, PolycubeValid = 0, labels returned as given.
  vtkNew<vtkIntArray> badLabels;
  badLabels->SetName("ChartLabel");
  badLabels->SetNumberOfTuples(in->GetNumberOfCells());
  for (vtkIdType t = 0; t < in->GetNumberOfCells(); ++t)
  {
    badLabels->SetValue(
      t, static_cast<int>(in->GetCellData()->GetArray("ChartLabel")->GetTuple1(t)) == 0 ? 1 : 0);
  }
  vtkNew<vtkPolyData> in2;
  in2->ShallowCopy(in);
  in2->GetCellData()->AddArray(badLabels);
  vtkNew<vtkPolycubeMap> g;
  g->SetInputData(in2);
  std::cout << "(a warning about invalid charts is expected next)\n";
  g->Update();
  vtkPolyData* o2 = g->GetOutput();
  ok &= checkNear("invalid labeling: PolycubeValid", field(o2, "PolycubeValid"), 0, 0);
  ok &= check("invalid labeling: outputs still produced",
    o2->GetNumberOfCells() == in->GetNumberOfCells() &&
      o2->GetPointData()->GetArray("PolycubeCoordinates") != nullptr);
  vtkDataArray* l2 = o2->GetCellData()->GetArray("ChartLabel");
  vtkSmartPointer<vtkDataArray> bad = preparedLabels(in2);
  differ = 0;
  for (vtkIdType t = 0; t < in->GetNumberOfCells(); ++t)
  {
    differ += bad->GetTuple1(t) != l2->GetTuple1(t);
  }
  ok &= checkNear("invalid labeling: labels returned as given", static_cast<double>(differ), 0, 0);
  return ok;
}
}

int TestPolycubeMap(int, char*[])
{
  bool ok = true;
  {
    vtkNew<vtkHexShellShapeSource> src;
    src->SetShapeToCubeSphere();
    src->SetResolution(10);
    src->Update();
    ok &= runCase(src->GetOutput(), "cube-sphere", 6, 6, 8, 8);
  }
  {
    vtkNew<vtkSphereSource> s;
    s->SetThetaResolution(48);
    s->SetPhiResolution(32);
    s->SetCenter(0.3, -1.0, 2.0);
    s->SetRadius(2.5);
    s->Update();
    ok &= runCase(s->GetOutput(), "vtkSphereSource", 6, 6, 8, 8);
  }
  {
    // A round torus needs a polycube with a hole: 4 outer, 4 inner, a top and a bottom chart.
    vtkNew<vtkHexShellShapeSource> src;
    src->SetShapeToTorus();
    src->SetResolution(10);
    src->Update();
    ok &= runCase(src->GetOutput(), "torus", 10, 14, 16, 24);
  }
  ok &= userLabeling();
  // Fertility (genus 4, 9000 triangles): the automatic labeling gives a valid polycube (its
  // first attempt: the facing-side repair, with edges of one chart pair on one line counted,
  // and the relabel loop; measured 37 charts / 78 corners). Its distortion reduction (step 4e)
  // is kept only with the area weight raised 5x (at the default weight the area distortion
  // rises): mean angle / area distortion 1.88 / 1.39 -> 1.42 / 1.35, bounded at 1.6 / 1.5. Then an invalid map of it (the plain nearest-normal labeling, no deformation,
  // no retries, no cube: measured ~200 flips): the flag must be honest (invalid only if the
  // independent check finds bad triangles or the filter reports flips or invalid charts), and
  // both outputs must still be there for inspection.
  for (const char* m : { "fertility.off" })
  {
    const std::string path = modelPath(m);
    if (path.empty())
    {
      continue;
    }
    auto pd = readSurface(path);
    if (!pd)
    {
      ok = false;
      continue;
    }
    ok &= runCase(pd, m, 30, 45, 66, 90, true, 1.5, 1.6);
    vtkNew<vtkPolycubeMap> f;
    f->SetInputData(pd);
    f->SetNumberOfDeformationIterations(0);
    f->SetNumberOfRetries(0);
    f->CubeFallbackOff();
    f->GlobalWarningDisplayOff();
    f->Update();
    vtkPolyData* out = f->GetOutput(0);
    const std::string what = std::string(m) + " (nearest-normal labeling)";
    const long long bad = checkP0(out, f->GetOutput(1), what);
    const double valid = field(out, "PolycubeValid");
    std::cout << what << ": valid " << valid << ", bad triangles " << bad
              << ", flipped (reported) " << field(out, "FlippedTriangles") << "\n";
    ok &= check(what + ": outputs produced", out->GetNumberOfCells() == pd->GetNumberOfCells() &&
        f->GetOutput(1)->GetNumberOfCells() == pd->GetNumberOfCells());
    ok &= checkNear(what + ": PolycubeValid", valid, 0, 0);
    ok &= check(what + ": invalid map has bad triangles and reported flips",
      bad > 0 && field(out, "FlippedTriangles") > 0);
    // The filter also counts degenerate triangles (area below 1e-14 of P0's size squared)
    // that this check, which looks only at the sign, lets pass: at most 10% more.
    ok &= checkRange(what + ": reported flips >= independently found flips",
      field(out, "FlippedTriangles"), static_cast<double>(bad), 1.1 * static_cast<double>(bad));
  }
  // The CAD ring with a step (genus 1, 52 long thin triangles): a box torus with a step,
  // 10 charts and 16 corners; eight (genus 2).
  struct Model
  {
    const char* file;
    int chartsLo, chartsHi, cornersLo, cornersHi;
  };
  const Model models[] = { { "cuboid_torus_with_step.stl", 10, 12, 16, 20 },
    { "eight.off", 10, 40, 16, 60 } };
  for (const Model& m : models)
  {
    const std::string path = modelPath(m.file);
    if (path.empty())
    {
      continue;
    }
    auto pd = readSurface(path);
    ok &= pd && runCase(pd, m.file, m.chartsLo, m.chartsHi, m.cornersLo, m.cornersHi);
  }
  // Organic models whose labelings the local searches (searchLabeling, embedWithRelabeling)
  // make valid: a polycube that follows the shape (the bunny's ears get their own charts;
  // measured 25 charts / 46 corners, angle / area distortion mean 1.38 / 1.33; bob, genus 1,
  // 19 / 36, 1.24 / 2.36).
  // kitten (genus 1): 15 / 28; its last flips (points squeezed next to reflex corners) are
  // untangled on patches around them and its nearly degenerate triangles optimised there
  // (measured mean angle / area distortion 1.56 / 1.62).
  const Model organic[] = { { "bunny.obj", 15, 40, 30, 70 }, { "bob_tri.obj", 12, 30, 24, 50 },
    { "kitten.nf20k.off", 10, 25, 20, 45 } };
  const double organicAreaMeanHi[] = { 2.0, 3.0, 2.5 };
  const double organicAngleMeanHi[] = { -1.0, -1.0, 2.0 };
  for (const Model& m : organic)
  {
    const double areaHi = organicAreaMeanHi[&m - organic];
    const double angleHi = organicAngleMeanHi[&m - organic];
    const std::string path = modelPath(m.file);
    if (path.empty())
    {
      continue;
    }
    auto pd = readSurface(path);
    ok &= pd && runCase(pd, m.file, m.chartsLo, m.chartsHi, m.cornersLo, m.cornersHi, true, areaHi, angleHi);
  }
  // A genus-0 model where the shape-following labelings fail: the cube fallback maps it onto
  // one cube (6 charts, 8 corners) without a flip. The angle distortion stays low (measured
  // mean 1.06 on fandisk); the area distortion is large where protrusions are squeezed onto
  // small parts of a face, so only the angle is bounded here.
  for (const char* m : { "fandisk.obj" })
  {
    const std::string path = modelPath(m);
    if (path.empty())
    {
      continue;
    }
    auto pd = readSurface(path);
    ok &= pd && runCase(pd, std::string(m) + " (cube fallback)", 6, 6, 8, 8, true, 1e300);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
