// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The checks of issue 4 on a quad mesh of a surface M0, shared by the quad-mesher tests and
 * the benchmark: only quads; closed, manifold, oriented like M0 (signed volume > 0), one
 * component, M0's Euler characteristic; every vertex on M0 (to 1e-6 of the bounding-box
 * diagonal); no folded quad (scaled Jacobian > 0) and a mean scaled Jacobian >= 0.9; valence
 * other than 4 only where quads of three or more chart labels meet (polycube corners).
 * Header-only so that bench/ can include it too.
 */
#ifndef QuadMeshChecks_h
#define QuadMeshChecks_h

#include "quadmesh/PolycubeQuadMesh.h"
#include "common/SurfaceCheck.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace quadmesh_check
{
struct Numbers
{
  long quads = 0, vertices = 0, nonQuads = 0;
  bool closedManifold = false;
  int components = 0, euler = 0;
  double signedVolume = 0, maxDistance = 0, diagonal = 0;
  double sjMin = 0, sjMean = 0;
  long irregular = 0, irregularNonCorner = 0, folded = 0;
};

inline Numbers measure(vtkPolyData* quads, vtkPolyData* m0)
{
  Numbers n;
  n.quads = static_cast<long>(quads->GetNumberOfCells());
  n.vertices = static_cast<long>(quads->GetNumberOfPoints());
  std::vector<double> xyz(3 * quads->GetNumberOfPoints());
  for (vtkIdType i = 0; i < quads->GetNumberOfPoints(); ++i)
  {
    quads->GetPoint(i, &xyz[3 * i]);
  }
  std::vector<hexshell::Quad> qs;
  for (vtkIdType c = 0; c < quads->GetNumberOfCells(); ++c)
  {
    if (quads->GetCellType(c) != VTK_QUAD)
    {
      ++n.nonQuads;
      continue;
    }
    const vtkIdType* ids;
    vtkIdType np;
    quads->GetCellPoints(c, np, ids);
    qs.push_back({ ids[0], ids[1], ids[2], ids[3] });
  }
  const hexshell::SurfaceReport r = hexshell::analyzeQuadSurface(xyz, qs);
  n.closedManifold = r.isValidClosedSurface();
  n.components = r.components;
  n.euler = r.eulerCharacteristic;
  n.signedVolume = r.signedVolume;
  n.diagonal = r.diagonal;

  vtkNew<vtkStaticCellLocator> loc;
  loc->SetDataSet(m0);
  loc->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType i = 0; i < quads->GetNumberOfPoints(); ++i)
  {
    double cp[3], d2;
    vtkIdType cid;
    int sub;
    loc->FindClosestPoint(&xyz[3 * i], cp, cell, cid, sub, d2);
    n.maxDistance = std::max(n.maxDistance, std::sqrt(d2));
  }

  vtkNew<vtkMeshQuality> mq;
  mq->SetInputData(quads);
  mq->SetQuadQualityMeasureToScaledJacobian();
  mq->Update();
  vtkDataArray* q =
    vtkDataSet::SafeDownCast(mq->GetOutput())->GetCellData()->GetArray("Quality");
  n.sjMin = 1e300;
  double sum = 0;
  for (vtkIdType c = 0; q && c < q->GetNumberOfTuples(); ++c)
  {
    const double v = q->GetTuple1(c);
    n.sjMin = std::min(n.sjMin, v);
    n.folded += v <= 0 ? 1 : 0;
    sum += v;
  }
  n.sjMean = q && q->GetNumberOfTuples() ? sum / q->GetNumberOfTuples() : 0;

  // Corners, independently of the mesher: vertices where quads of >= 3 chart labels meet.
  vtkDataArray* lab = quads->GetCellData()->GetArray("ChartLabel");
  std::vector<std::set<int>> labelsAt(quads->GetNumberOfPoints());
  const std::vector<int> val = hexshell::quadValences(quads->GetNumberOfPoints(), qs);
  for (std::size_t c = 0; c < qs.size(); ++c)
  {
    for (auto v : qs[c])
    {
      labelsAt[v].insert(lab ? static_cast<int>(lab->GetTuple1(static_cast<vtkIdType>(c))) : -1);
    }
  }
  for (vtkIdType i = 0; i < quads->GetNumberOfPoints(); ++i)
  {
    if (val[i] != 4)
    {
      ++n.irregular;
      n.irregularNonCorner += labelsAt[i].size() >= 3 ? 0 : 1;
    }
  }
  return n;
}

inline void print(const std::string& name, const Numbers& n)
{
  std::cout << name << ": " << n.quads << " quads, " << n.vertices << " vertices, chi " << n.euler
            << ", components " << n.components << ", max distance to M0 " << n.maxDistance
            << " (diag " << n.diagonal << "), scaled Jacobian min " << n.sjMin << " mean "
            << n.sjMean << ", irregular " << n.irregular << " (" << n.irregularNonCorner
            << " off corners)\n";
}

/// Every criterion of issue 4; prints what fails.
inline bool passes(const std::string& name, const Numbers& n, int expectedEuler, double minMean = 0.9)
{
  bool ok = true;
  auto req = [&](const std::string& what, bool c) {
    if (!c)
    {
      std::cout << "FAIL: " << name << ": " << what << "\n";
      ok = false;
    }
  };
  req("only quads", n.nonQuads == 0 && n.quads > 0);
  req("closed, manifold, oriented", n.closedManifold);
  req("one component", n.components == 1);
  req("Euler characteristic " + std::to_string(n.euler) + " == " + std::to_string(expectedEuler),
    n.euler == expectedEuler);
  req("outward (signed volume > 0)", n.signedVolume > 0);
  req("vertices on M0 within 1e-6 diag", n.maxDistance <= 1e-6 * n.diagonal);
  req("no folded quad (min scaled Jacobian > 0)", n.folded == 0 && n.sjMin > 0);
  req("mean scaled Jacobian >= " + std::to_string(minMean), n.sjMean >= minMean);
  req("irregular vertices only at polycube corners", n.irregularNonCorner == 0);
  return ok;
}
}

#endif
