// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHexShellShapeSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

vtkStandardNewMacro(vtkHexShellShapeSource);

namespace
{
using Cell = std::array<int, 3>;

// The boundary of a union of unit cubes (voxels), each cube face split into n x n quads and
// each quad into two triangles, wound so that the normal points out of the solid. Points are
// keyed by their integer coordinates on the 1/n lattice, so faces of neighbouring voxels share
// points. The voxel sets used here have no edge- or vertex-only contacts, so the result is a
// closed 2-manifold.
struct VoxelSurface
{
  std::vector<std::array<double, 3>> lattice; // point positions in voxel units
  std::vector<std::array<vtkIdType, 3>> tris;
  std::vector<int> label; // 0..5 = +X, -X, +Y, -Y, +Z, -Z
};

VoxelSurface voxelSurface(const std::set<Cell>& voxels, int n)
{
  VoxelSurface s;
  std::map<std::array<long, 3>, vtkIdType> ids;
  auto point = [&](const std::array<long, 3>& key) {
    auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    const vtkIdType id = static_cast<vtkIdType>(s.lattice.size());
    s.lattice.push_back({ double(key[0]) / n, double(key[1]) / n, double(key[2]) / n });
    ids.emplace(key, id);
    return id;
  };
  for (const Cell& c : voxels)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int side = 0; side < 2; ++side)
      {
        Cell nb = c;
        nb[axis] += side ? -1 : 1;
        if (voxels.count(nb))
        {
          continue;
        }
        const int label = 2 * axis + side; // side 0: +axis face, 1: -axis face
        const int u = (axis + 1) % 3, v = (axis + 2) % 3; // (u, v, axis) is right-handed
        const long w = long(c[axis] + (side ? 0 : 1)) * n;
        for (int i = 0; i < n; ++i)
        {
          for (int j = 0; j < n; ++j)
          {
            vtkIdType q[4];
            const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
            for (int k = 0; k < 4; ++k)
            {
              std::array<long, 3> key;
              key[axis] = w;
              key[u] = long(c[u]) * n + i + du[k];
              key[v] = long(c[v]) * n + j + dv[k];
              q[k] = point(key);
            }
            // q0 q1 q2 q3 turn counter-clockwise around +axis; reverse them on a -axis face.
            if (side == 0)
            {
              s.tris.push_back({ q[0], q[1], q[2] });
              s.tris.push_back({ q[0], q[2], q[3] });
            }
            else
            {
              s.tris.push_back({ q[0], q[2], q[1] });
              s.tris.push_back({ q[0], q[3], q[2] });
            }
            s.label.push_back(label);
            s.label.push_back(label);
          }
        }
      }
    }
  }
  return s;
}
}

vtkHexShellShapeSource::vtkHexShellShapeSource()
{
  this->SetNumberOfInputPorts(0);
}

int vtkHexShellShapeSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const int n = this->Resolution;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;

  if (this->Shape == static_cast<int>(ShapeType::Torus))
  {
    if (this->MinorRadius >= this->Radius)
    {
      vtkErrorMacro("MinorRadius (" << this->MinorRadius << ") must be smaller than Radius ("
                                    << this->Radius << ") for a torus without self-intersection.");
      return 0;
    }
    const int nu = 4 * n, nv = 2 * n;
    for (int i = 0; i < nu; ++i)
    {
      for (int j = 0; j < nv; ++j)
      {
        const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
        const double rr = this->Radius + this->MinorRadius * std::cos(b);
        points->InsertNextPoint(rr * std::cos(a), rr * std::sin(a), this->MinorRadius * std::sin(b));
      }
    }
    auto id = [&](int i, int j) { return vtkIdType(((i + nu) % nu) * nv + (j + nv) % nv); };
    for (int i = 0; i < nu; ++i)
    {
      for (int j = 0; j < nv; ++j)
      {
        const vtkIdType a[3] = { id(i, j), id(i + 1, j), id(i + 1, j + 1) };
        const vtkIdType b[3] = { id(i, j), id(i + 1, j + 1), id(i, j + 1) };
        polys->InsertNextCell(3, a);
        polys->InsertNextCell(3, b);
      }
    }
    output->SetPoints(points);
    output->SetPolys(polys);
    return 1;
  }

  // Voxel shapes: the polycube is the voxel boundary itself.
  std::set<Cell> voxels;
  double scale = this->Radius; // model units per voxel
  std::array<double, 3> origin{ 0, 0, 0 };
  if (this->Shape == static_cast<int>(ShapeType::CubeSphere))
  {
    voxels.insert({ 0, 0, 0 });
    scale = 2 * this->Radius;
    origin = { -0.5, -0.5, -0.5 };
  }
  else
  {
    const int nx = this->Shape == static_cast<int>(ShapeType::BoxTorus) ? 3 : 5;
    for (int i = 0; i < nx; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        voxels.insert({ i, j, 0 });
      }
    }
    voxels.erase({ 1, 1, 0 });
    if (nx == 5)
    {
      voxels.erase({ 3, 1, 0 });
    }
    origin = { -0.5 * nx, -1.5, -0.5 };
  }
  this->UpdateProgress(0.3);
  const VoxelSurface vs = voxelSurface(voxels, n);

  vtkNew<vtkDoubleArray> pcoords;
  pcoords->SetName("PolycubeCoordinates");
  pcoords->SetNumberOfComponents(3);
  pcoords->SetNumberOfTuples(static_cast<vtkIdType>(vs.lattice.size()));
  const bool sphere = this->Shape == static_cast<int>(ShapeType::CubeSphere);
  const double w = this->Warp;
  for (std::size_t p = 0; p < vs.lattice.size(); ++p)
  {
    double c[3];
    for (int k = 0; k < 3; ++k)
    {
      c[k] = (vs.lattice[p][k] + origin[k]) * scale; // centred polycube position
    }
    pcoords->SetTuple(static_cast<vtkIdType>(p), c);
    double x[3] = { c[0], c[1], c[2] };
    if (sphere)
    {
      const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      for (int k = 0; k < 3; ++k)
      {
        x[k] = this->Radius * c[k] / len;
      }
    }
    else if (w > 0)
    {
      // x + w s sin(pi y/s) ...: the Jacobian is I plus an off-diagonal part of norm <= w pi,
      // so for w <= 0.1 it stays positive definite: a smooth bijection.
      const double s = scale;
      x[0] = c[0] + w * s * std::sin(M_PI * c[1] / s);
      x[1] = c[1] + w * s * std::sin(M_PI * c[2] / s);
      x[2] = c[2] + w * s * std::sin(M_PI * c[0] / s);
    }
    points->InsertNextPoint(x);
  }
  vtkNew<vtkIntArray> labels;
  labels->SetName("ChartLabel");
  labels->SetNumberOfTuples(static_cast<vtkIdType>(vs.tris.size()));
  for (std::size_t t = 0; t < vs.tris.size(); ++t)
  {
    polys->InsertNextCell(3, vs.tris[t].data());
    labels->SetValue(static_cast<vtkIdType>(t), vs.label[t]);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  if (this->GeneratePolycubeMap)
  {
    output->GetPointData()->AddArray(pcoords);
    output->GetCellData()->AddArray(labels);
    vtkNew<vtkDoubleArray> spacing;
    spacing->SetName("PolycubeLatticeSpacing");
    // Box shapes are centred, so their planes sit at multiples of half a cube edge.
    spacing->InsertNextValue(sphere ? this->Radius : 0.5 * scale);
    output->GetFieldData()->AddArray(spacing);
    vtkNew<vtkIntArray> valid;
    valid->SetName("PolycubeValid");
    valid->InsertNextValue(1);
    output->GetFieldData()->AddArray(valid);
  }
  return 1;
}

void vtkHexShellShapeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shape: " << this->Shape << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "MinorRadius: " << this->MinorRadius << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "Warp: " << this->Warp << "\n";
  os << indent << "GeneratePolycubeMap: " << this->GeneratePolycubeMap << "\n";
}
