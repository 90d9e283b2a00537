// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellMeshChecks.h"

#include "sweep/HexSweep.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace hexshell
{
namespace
{
// Genus of a closed, edge-manifold quad surface (every edge in exactly two quads, opposite
// directions), or -1.
int quadSurfaceGenus(const std::vector<std::int64_t>& quads)
{
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  std::set<std::int64_t> vertices(quads.begin(), quads.end());
  for (std::size_t q = 0; q < quads.size() / 4; ++q)
  {
    for (int i = 0; i < 4; ++i)
    {
      ++directed[{ quads[4 * q + i], quads[4 * q + (i + 1) % 4] }];
    }
  }
  std::size_t edges = 0;
  for (const auto& kv : directed)
  {
    if (kv.second != 1 || directed.count({ kv.first.second, kv.first.first }) == 0)
    {
      return -1;
    }
    edges += kv.first.first < kv.first.second ? 1 : 0;
  }
  const long chi = static_cast<long>(vertices.size()) - static_cast<long>(edges) + static_cast<long>(quads.size() / 4);
  return (chi % 2 == 0) ? static_cast<int>((2 - chi) / 2) : -1;
}
}

HexShellCheck checkHexShell(vtkUnstructuredGrid* hex, vtkUnstructuredGrid* tets, int genus,
  double minimumMeanScaledJacobian, double volumeTolerance)
{
  HexShellCheck r;
  std::ostringstream fail;
  if (!hex || hex->GetNumberOfCells() == 0)
  {
    r.failures = "empty hex mesh";
    return r;
  }
  const vtkIdType nh = hex->GetNumberOfCells();
  r.onlyHexes = true;
  std::vector<std::int64_t> conn(8 * static_cast<std::size_t>(nh));
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nh; ++c)
  {
    if (hex->GetCellType(c) != VTK_HEXAHEDRON || (hex->GetCellPoints(c, ids), ids->GetNumberOfIds() != 8))
    {
      r.onlyHexes = false;
      continue;
    }
    for (int k = 0; k < 8; ++k)
    {
      conn[8 * c + k] = ids->GetId(k);
    }
  }
  if (!r.onlyHexes)
  {
    fail << "cells other than hexahedra; ";
  }
  r.quality = hexQuality(hex);
  if (r.quality.inverted)
  {
    fail << r.quality.inverted << " inverted hexes; ";
  }
  if (r.quality.scaledJacobian[1] < minimumMeanScaledJacobian)
  {
    fail << "mean scaled Jacobian " << r.quality.scaledJacobian[1] << " < " << minimumMeanScaledJacobian << "; ";
  }

  vtkDataArray* layer = hex->GetCellData()->GetArray("Layer");
  if (!layer)
  {
    fail << "no Layer cell data; ";
  }
  else
  {
    r.numberOfLayers = static_cast<int>(layer->GetRange()[1]) + 1;
    std::vector<vtkIdType> count(static_cast<std::size_t>(std::max(1, r.numberOfLayers)), 0);
    for (vtkIdType c = 0; c < nh; ++c)
    {
      const int l = static_cast<int>(layer->GetTuple1(c));
      if (l >= 0 && l < r.numberOfLayers)
      {
        ++count[l];
      }
    }
    r.hexesPerLayer = count[0];
    r.layersEqual = std::all_of(count.begin(), count.end(), [&](vtkIdType n) { return n == count[0]; }) &&
      count[0] * r.numberOfLayers == nh;
    if (!r.layersEqual)
    {
      fail << "layers of different sizes; ";
    }
  }

  const HexFaceReport faces = hexFaces(conn);
  r.nonConformingFaces = faces.nonConformingFaces;
  r.boundaryFaces = faces.boundaryFaces;
  if (faces.nonConformingFaces)
  {
    fail << faces.nonConformingFaces << " non-conforming faces; ";
  }
  // Boundary faces by level: all four points on level 0 (ids < Nq) or on level L.
  const vtkIdType np = hex->GetNumberOfPoints();
  const vtkIdType nq = r.numberOfLayers > 0 ? np / (r.numberOfLayers + 1) : 0;
  std::vector<std::int64_t> bottom, top;
  for (std::size_t q = 0; q < faces.boundaryQuads.size() / 4; ++q)
  {
    const std::int64_t* f = &faces.boundaryQuads[4 * q];
    const bool b = std::all_of(f, f + 4, [&](std::int64_t p) { return p < nq; });
    const bool t = std::all_of(f, f + 4, [&](std::int64_t p) { return p >= np - nq; });
    if (b)
    {
      bottom.insert(bottom.end(), f, f + 4);
    }
    else if (t)
    {
      top.insert(top.end(), f, f + 4);
    }
    else
    {
      ++r.otherBoundaryFaces;
    }
  }
  if (r.otherBoundaryFaces)
  {
    fail << r.otherBoundaryFaces << " boundary faces on neither M0 nor M1 (the layers are not closed); ";
  }
  r.genusM0 = quadSurfaceGenus(bottom);
  r.genusM1 = quadSurfaceGenus(top);
  if (static_cast<vtkIdType>(bottom.size() / 4) != r.hexesPerLayer ||
    static_cast<vtkIdType>(top.size() / 4) != r.hexesPerLayer)
  {
    fail << "boundary quads (M0 " << bottom.size() / 4 << ", M1 " << top.size() / 4 << ") differ from the hexes per layer ("
         << r.hexesPerLayer << "); ";
  }
  if (r.genusM0 != genus || r.genusM1 != genus)
  {
    fail << "boundary genus M0 " << r.genusM0 << ", M1 " << r.genusM1 << " (expected " << genus << "; -1 = not closed); ";
  }
  r.hexVolume = meshVolume(hex);
  if (tets)
  {
    r.shellVolume = meshVolume(tets);
    if (!(std::fabs(r.hexVolume - r.shellVolume) <= volumeTolerance * std::fabs(r.shellVolume)))
    {
      fail << "hex volume " << r.hexVolume << " vs shell volume " << r.shellVolume << "; ";
    }
  }
  r.failures = fail.str();
  return r;
}
}
