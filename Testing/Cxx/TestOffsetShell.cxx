// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkOffsetShell on a sphere, where the answer is known: the offset of a sphere of radius R at
// signed distance d is the sphere of radius R + d. The input is a triangulated sphere, so the
// exact offset of the polyhedron lies between the offsets of its inscribed and circumscribed
// spheres; every M1 vertex must also be at exactly |d| from M0 (1e-6 |d|). Output layout,
// arrays, orientation and topology follow the contract (contracts.md).
#include "HexShellData.h"
#include "HexShellTestUtilities.h"
#include "offset/OffsetGeometry.h"
#include "OffsetShellTestTools.h"
#include "vtkOffsetShell.h"

#include "vtkCellData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <regex>
#include <iostream>

using namespace hexshell_test;

namespace
{
bool sphereCase(double d)
{
  const double R = 1.0;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(R);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  sphere->Update();
  // M0 in the output is the input prepared as every filter prepares it (hexshell::
  // prepareSurface: the same points and triangles, in canonical order).
  vtkNew<vtkPolyData> in;
  hexshell::SurfacePreparation preparation;
  std::string why;
  if (!check("sphere prepared (" + why + ")",
        hexshell::prepareSurface(sphere->GetOutput(), in, preparation, why)))
  {
    return false;
  }

  vtkNew<vtkOffsetShell> f;
  f->SetInputData(sphere->GetOutput());
  f->SetThickness(d);
  f->SetThicknessUnitsToModelUnits();
  f->Update();
  vtkPolyData* out = f->GetOutput();
  const std::string tag = "sphere d=" + std::to_string(d) + ": ";
  bool ok = check(tag + "non-empty output", out->GetNumberOfCells() > in->GetNumberOfCells());
  offset_test::Split s;
  ok &= check(tag + "triangles with ShellBoundary", offset_test::split(out, s));
  if (!ok)
  {
    return false;
  }
  // M0 first: the (prepared) input points and triangles unchanged.
  ok &= checkNear(tag + "M0 triangles", double(s.m0.size()), double(in->GetNumberOfPolys()), 0);
  double maxMove = 0;
  for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    in->GetPoint(i, a);
    out->GetPoint(i, b);
    maxMove = std::max(maxMove, std::sqrt(vtkMath::Distance2BetweenPoints(a, b)));
  }
  ok &= checkNear(tag + "M0 points unchanged", maxMove, 0.0, 0.0);
  vtkIdType changed = 0;
  vtkNew<vtkIdList> ids;
  for (std::size_t c = 0; c < s.m0.size(); ++c)
  {
    in->GetCellPoints(static_cast<vtkIdType>(c), ids);
    for (int k = 0; k < 3; ++k)
    {
      changed += s.m0[c][k] != ids->GetId(k);
    }
  }
  ok &= checkNear(tag + "M0 triangles unchanged (corners that differ)", double(changed), 0, 0);
  // Radii of M1 between the offsets of the inscribed and circumscribed spheres.
  double rIn = R;
  for (const auto& t : s.m0)
  {
    double n[3];
    const double* P[3] = { &s.xyz[3 * t[0]], &s.xyz[3 * t[1]], &s.xyz[3 * t[2]] };
    vtkMath::Cross(std::array<double, 3>{ P[1][0] - P[0][0], P[1][1] - P[0][1], P[1][2] - P[0][2] }.data(),
      std::array<double, 3>{ P[2][0] - P[0][0], P[2][1] - P[0][1], P[2][2] - P[0][2] }.data(), n);
    vtkMath::Normalize(n);
    rIn = std::min(rIn, std::abs(vtkMath::Dot(n, P[0])));
  }
  double rMin = 1e300, rMax = 0;
  for (std::size_t i = 0; i < s.xyz1.size() / 3; ++i)
  {
    const double r = vtkMath::Norm(&s.xyz1[3 * i]);
    rMin = std::min(rMin, r);
    rMax = std::max(rMax, r);
  }
  ok &= checkRange(tag + "M1 min radius", rMin, rIn + d - 1e-9, R + d + 1e-9);
  ok &= checkRange(tag + "M1 max radius", rMax, rIn + d - 1e-9, R + d + 1e-9);
  const offset_test::Deviation dev = offset_test::deviation(out, s, std::abs(d));
  ok &= checkRange(tag + "max deviation / |d|", dev.maxDev, 0, 1e-6);
  ok &= checkRange(tag + "min distance of M1 to M0 / |d|", dev.minDist / std::abs(d), 0.9, 1.0 + 1e-6);
  ok &= checkNear(tag + "filter's MaximumDeviation", f->GetMaximumDeviation(), dev.maxDev, 1e-9);
  // Topology and orientation.
  const hexshell::SurfaceReport r1 = hexshell::analyzeSurface(s.xyz1, s.m1c);
  ok &= check(tag + "M1 closed manifold: " + r1.describeProblems(), r1.isValidClosedSurface());
  ok &= checkNear(tag + "M1 genus", r1.genus, 0, 0);
  ok &= check(tag + "M1 faces outward", r1.signedVolume > 0);
  const double v1 = 4.0 / 3.0 * M_PI * std::pow(R + d, 3);
  ok &= checkNear(tag + "M1 volume / sphere volume", r1.signedVolume / v1, 1.0, 0.03);
  ok &= checkNear(tag + "field Thickness", fieldValue(out, "Thickness"), d, 0);
  ok &= check(tag + "field SampleSpacing > 0", fieldValue(out, "SampleSpacing") > 0);
  std::cout << tag << "M1 " << s.m1c.size() << " triangles, max dev " << dev.maxDev << ", h "
            << fieldValue(out, "SampleSpacing") << "\n";
  return ok;
}
}

/// ThicknessUnits PercentOfDiagonal (the default): the thickness used is Thickness percent of
/// M0's bounding-box diagonal (the field data Thickness and ThicknessUsed say so, in model
/// units); zero is an error with an empty output; ModelUnits takes Thickness as it is.
bool unitsCase()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(2.0);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  sphere->Update();
  double b[6];
  sphere->GetOutput()->GetBounds(b);
  const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
  vtkNew<vtkOffsetShell> f;
  f->SetInputData(sphere->GetOutput());
  f->SetThickness(-2.0);
  f->Update();
  vtkPolyData* out = f->GetOutput();
  bool ok = check("percent: non-empty output", out->GetNumberOfCells() > 0);
  ok &= checkNear("percent: field Thickness = -0.02 * diagonal", fieldValue(out, "Thickness"),
    -0.02 * diag, 1e-12 * diag);
  ok &= checkNear("percent: ThicknessUsed = -0.02 * diagonal", f->GetThicknessUsed(), -0.02 * diag,
    1e-12 * diag);
  ok &= checkRange("percent: OffsetDeviationMaximum", f->GetMaximumDeviation(), 0.0, 0.1);
  f->SetThickness(0.0);
  f->Update();
  ok &= check("percent: zero Thickness gives an empty output", f->GetOutput()->GetNumberOfCells() == 0);
  ok &= checkNear("percent: zero Thickness: ThicknessUsed 0", f->GetThicknessUsed(), 0, 0);
  f->SetThicknessUnitsToModelUnits();
  f->SetThickness(-0.1);
  f->Update();
  ok &= checkNear("model units: field Thickness", fieldValue(f->GetOutput(), "Thickness"), -0.1, 0);
  ok &= checkNear("model units: ThicknessUsed", f->GetThicknessUsed(), -0.1, 0);
  return ok;
}

int TestOffsetShell(int, char*[])
{
  bool ok = true;
  ok &= unitsCase();
  ok &= sphereCase(-0.05);
  ok &= sphereCase(0.05);
  ok &= sphereCase(-0.3);
  {
    // The XML default_values must equal the C++ in-class defaults.
    vtkNew<vtkOffsetShell> f;
    std::string source = HEXSHELL_DATA_DIR; // <source>/Data
    source = source.substr(0, source.rfind('/'));
    const std::string xmlPath = source + "/Plugin/XML/OffsetShell.xml";
    std::ifstream in(xmlPath);
    const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ok &= check("read " + xmlPath, !xml.empty());
    auto xmlDefault = [&](const std::string& name) {
      const std::regex re("name=\"" + name + "\"[^>]*default_values=\"([^\"]+)\"");
      std::smatch m;
      return std::regex_search(xml, m, re) ? std::stod(m[1]) : std::nan("");
    };
    ok &= checkNear("default Thickness", f->GetThickness(), 1.0, 0);
    ok &= checkNear("XML Thickness default", xmlDefault("Thickness"), f->GetThickness(), 0);
    ok &= checkNear("default ThicknessUnits (PercentOfDiagonal)", f->GetThicknessUnits(), 0, 0);
    ok &= checkNear("XML ThicknessUnits default", xmlDefault("ThicknessUnits"), f->GetThicknessUnits(), 0);
    ok &= checkNear("XML SampleSpacing default", xmlDefault("SampleSpacing"), f->GetSampleSpacing(), 0);
    ok &= checkNear("XML MaximumNumberOfVoxels default", xmlDefault("MaximumNumberOfVoxels"),
      f->GetMaximumNumberOfVoxels(), 0);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
