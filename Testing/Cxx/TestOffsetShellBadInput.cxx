// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkOffsetShell on bad input: each case must give an error whose text names the problem (the
// words checked below), an empty output, and no crash. Also the SecondSurface input, accepted
// (a sphere around a smaller one) and rejected (intersecting, other genus, not nested).
#include "HexShellTestUtilities.h"
#include "OffsetShellTestTools.h"
#include "vtkOffsetShell.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <cmath>
#include <iostream>
#include <limits>

using namespace hexshell_test;

namespace
{
vtkSmartPointer<vtkPolyData> sphere(double r, double cx = 0, int res = 32)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(r);
  s->SetCenter(cx, 0, 0);
  s->SetThetaResolution(res);
  s->SetPhiResolution(res);
  s->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(s->GetOutput());
  pd->GetPointData()->Initialize();
  return pd;
}

using offset_test::torus;

/// Run the filter and expect failure with every word of `words` in the error text.
bool expectError(const std::string& what, vtkPolyData* in, double d, std::vector<std::string> words,
  vtkPolyData* second = nullptr)
{
  vtkNew<vtkOffsetShell> f;
  vtkNew<offset_test::ErrorCatcher> errors;
  f->AddObserver(vtkCommand::ErrorEvent, errors);
  f->SetInputData(in);
  if (second)
  {
    f->SetSecondSurfaceData(second);
  }
  f->SetThickness(d);
  f->SetThicknessUnitsToModelUnits();
  f->SetAdaptiveThickness(false); // the refusals of a uniform offset
  f->Update();
  bool ok = check(what + ": an error is reported", errors->Count > 0);
  ok &= checkNear(what + ": output cells", double(f->GetOutput()->GetNumberOfCells()), 0, 0);
  ok &= checkNear(what + ": output points", double(f->GetOutput()->GetNumberOfPoints()), 0, 0);
  for (const std::string& w : words)
  {
    ok &= check(what + ": error names '" + w + "': " + errors->Text, errors->Text.find(w) != std::string::npos);
  }
  std::cout << what << " -> " << errors->Text << "\n";
  return ok;
}
}

int TestOffsetShellBadInput(int, char*[])
{
  bool ok = true;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // Empty input, points only, lines only.
  {
    vtkNew<vtkPolyData> empty;
    ok &= expectError("empty input", empty, -0.1, { "empty" });
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(0, 0, 0);
    pts->InsertNextPoint(1, 0, 0);
    pts->InsertNextPoint(0, 1, 0);
    vtkNew<vtkCellArray> verts, lines;
    for (vtkIdType i = 0; i < 3; ++i)
    {
      verts->InsertNextCell(1, &i);
    }
    const vtkIdType l[3] = { 0, 1, 2 };
    lines->InsertNextCell(3, l);
    vtkNew<vtkPolyData> pointsOnly;
    pointsOnly->SetPoints(pts);
    pointsOnly->SetVerts(verts);
    ok &= expectError("points only", pointsOnly, -0.1, { "no polygons", "3 vertex cells" });
    vtkNew<vtkPolyData> linesOnly;
    linesOnly->SetPoints(pts);
    linesOnly->SetLines(lines);
    ok &= expectError("lines only", linesOnly, -0.1, { "no polygons", "1 lines" });
  }
  // NaN coordinates.
  {
    auto s = sphere(1.0);
    s->GetPoints()->SetPoint(5, nan, 0, 0);
    ok &= expectError("NaN coordinates", s, -0.1, { "NaN" });
  }
  // Zero and non-finite thickness.
  ok &= expectError("zero thickness", sphere(1.0), 0.0, { "Thickness is 0", "non-zero" });
  ok &= expectError("NaN thickness", sphere(1.0), nan, { "Thickness is nan" });
  // Open sphere (one triangle removed).
  {
    auto s = sphere(1.0);
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 1; c < s->GetNumberOfPolys(); ++c)
    {
      s->GetCellPoints(c, ids);
      polys->InsertNextCell(ids);
    }
    vtkNew<vtkPolyData> open;
    open->SetPoints(s->GetPoints());
    open->SetPolys(polys);
    ok &= expectError("open sphere", open, -0.1, { "open", "1 hole (boundary loops; 3 edges belong to one face only)" });
  }
  // Self-intersecting: two overlapping spheres in one surface.
  {
    vtkNew<vtkAppendPolyData> app;
    app->AddInputData(sphere(1.0));
    app->AddInputData(sphere(1.0, 1.0));
    app->Update();
    ok &= expectError("two overlapping spheres", app->GetOutput(), -0.05, { "intersects itself" });
  }
  // Too thick: inward beyond the radius (M1 vanishes), outward over a torus hole (genus changes).
  ok &= expectError("sphere, inward offset past its centre", sphere(1.0), -1.5, { "too large", "empty" });
  ok &= expectError("torus R=2 r=0.5, outward offset 2.0 closes the hole", torus(2.0, 0.5), 2.0,
    { "too large", "genus 0", "genus 1", "largest safe thickness" });

  // The shared bad models.
  const std::string openBunny = modelPath("bad/stanford-bunny.obj");
  if (!openBunny.empty())
  {
    ok &= expectError("bad/stanford-bunny.obj", readSurface(openBunny), -0.0025, { "open", "223 edges" });
  }
  const std::string cow = modelPath("bad/cow.obj");
  if (!cow.empty())
  {
    ok &= expectError("bad/cow.obj", readSurface(cow), -0.12, { "1 vertices are pinched" });
  }

  // SecondSurface: accepted.
  {
    vtkNew<vtkOffsetShell> f;
    f->SetInputData(sphere(1.0));
    f->SetSecondSurfaceData(sphere(1.5, 0.1));
    f->Update();
    vtkPolyData* out = f->GetOutput();
    offset_test::Split s;
    ok &= check("SecondSurface accepted", offset_test::split(out, s));
    ok &= checkNear("SecondSurface: M1 triangles", double(s.m1.size()), double(sphere(1.5)->GetNumberOfPolys()), 0);
    ok &= check("SecondSurface: no Thickness field", std::isnan(fieldValue(out, "Thickness")));
    ok &= checkNear("SecondSurface: SampleSpacing field", fieldValue(out, "SampleSpacing"), 0, 0);
    const hexshell::SurfaceReport r1 = hexshell::analyzeSurface(s.xyz1, s.m1c);
    ok &= check("SecondSurface: M1 faces outward", r1.signedVolume > 0);
    // An inward-facing given M1 is reoriented.
    auto inner = sphere(0.5);
    vtkNew<vtkPolyData> flipped;
    flipped->SetPoints(inner->GetPoints());
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < inner->GetNumberOfPolys(); ++c)
    {
      inner->GetCellPoints(c, ids);
      const vtkIdType t[3] = { ids->GetId(0), ids->GetId(2), ids->GetId(1) };
      polys->InsertNextCell(3, t);
    }
    flipped->SetPolys(polys);
    vtkNew<vtkOffsetShell> g;
    g->SetInputData(sphere(1.0));
    g->SetSecondSurfaceData(flipped);
    g->Update();
    offset_test::Split s2;
    ok &= check("SecondSurface inside, inward-facing: accepted", offset_test::split(g->GetOutput(), s2));
    ok &= check("SecondSurface inside: M1 reoriented outward",
      hexshell::analyzeSurface(s2.xyz1, s2.m1c).signedVolume > 0);
  }
  // SecondSurface: rejected.
  ok &= expectError("SecondSurface intersecting", sphere(1.0), -0.1, { "SecondSurface", "intersects" },
    sphere(1.0, 0.5));
  ok &= expectError("SecondSurface of another genus", sphere(1.0), -0.1,
    { "SecondSurface", "same topology" }, torus(3.0, 0.5));
  ok &= expectError("SecondSurface not nested", sphere(1.0), -0.1, { "not nested" }, sphere(0.5, 5.0));
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
