// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Tet meshes with known harmonic fields, for the harmonic-field tests and bench/bench_harmonic:
 * the shell between two concentric spheres (the paper's Fig. 5: f(r) = (1/r - 1)/(1/r1 - 1)
 * for M0 the sphere of radius 1 and M1 that of radius r1 < 1), meshed with TetGen from two
 * icospheres, and a jittered slab [0,1]^3 cut into tets (f = x with M0 at x = 0, M1 at x = 1).
 * Header-only; needs TetGen (TETLIBRARY) and VTK's CommonDataModel.
 */
#ifndef HexShellHarmonicTestMeshes_h
#define HexShellHarmonicTestMeshes_h

#include "tetgen.h"
#include "tetmesh/TetGenInput.h"

#include "vtkCellArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace hexshell_test
{
/// A tet mesh in plain arrays, with the ShellBoundary code of every point.
struct TetMesh
{
  std::vector<double> points;     // 3 per point
  std::vector<std::int64_t> tets; // 4 per tet
  std::vector<int> boundary;      // 0 = M0, 1 = M1, -1 interior
  std::int64_t numberOfPoints() const { return static_cast<std::int64_t>(boundary.size()); }
  std::int64_t numberOfTets() const { return static_cast<std::int64_t>(tets.size() / 4); }
};

/// Unit icosphere subdivided `level` times (20 * 4^level triangles), scaled to `radius`.
inline void icosphere(int level, double radius, std::vector<double>& pts, std::vector<int>& tris)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 },
    { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 },
    { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
    { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 },
    { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  auto normalize = [](std::array<double, 3> p) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return std::array<double, 3>{ p[0] / l, p[1] / l, p[2] / l };
  };
  for (auto& p : v)
  {
    p = normalize(p);
  }
  for (int l = 0; l < level; ++l)
  {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      v.push_back(normalize({ v[a][0] + v[b][0], v[a][1] + v[b][1], v[a][2] + v[b][2] }));
      const int id = static_cast<int>(v.size()) - 1;
      mid[key] = id;
      return id;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& tri : f)
    {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                c = midpoint(tri[2], tri[0]);
      g.push_back({ tri[0], a, c });
      g.push_back({ tri[1], b, a });
      g.push_back({ tri[2], c, b });
      g.push_back({ a, b, c });
    }
    f.swap(g);
  }
  pts.clear();
  tris.clear();
  for (const auto& p : v)
  {
    pts.insert(pts.end(), { radius * p[0], radius * p[1], radius * p[2] });
  }
  for (const auto& tri : f)
  {
    tris.insert(tris.end(), { tri[0], tri[1], tri[2] });
  }
}

/**
 * TetGen mesh of the shell between the sphere of radius 1 (icosphere level outerLevel, M0) and
 * that of radius innerRadius (level innerLevel, M1), with a hole at the origin, quality
 * radius-edge ratio `quality` and tets no larger than maxVolume (<= 0: no limit). -Y keeps the
 * two surfaces as given, so the first points are M0's, then M1's, then TetGen's interior ones.
 * Returns false (and `why`) if TetGen fails.
 */
inline bool sphereShell(int outerLevel, int innerLevel, double innerRadius, double maxVolume,
  double quality, TetMesh& mesh, std::string& why)
{
  std::vector<double> p0, p1;
  std::vector<int> t0, t1;
  icosphere(outerLevel, 1.0, p0, t0);
  icosphere(innerLevel, innerRadius, p1, t1);
  const int n0 = static_cast<int>(p0.size() / 3), n1 = static_cast<int>(p1.size() / 3);
  std::vector<double> xyz = p0;
  xyz.insert(xyz.end(), p1.begin(), p1.end());
  const int nf = static_cast<int>((t0.size() + t1.size()) / 3);
  std::vector<hexshell::Triangle> tris(static_cast<std::size_t>(nf));
  std::vector<int> labels(static_cast<std::size_t>(nf)); // marker 1 outer, 2 inner
  for (int k = 0; k < nf; ++k)
  {
    const bool outer = 3 * k < static_cast<int>(t0.size());
    const int* tri = outer ? &t0[3 * k] : &t1[3 * k - t0.size()];
    for (int c = 0; c < 3; ++c)
    {
      tris[k][c] = tri[c] + (outer ? 0 : n0);
    }
    labels[k] = outer ? 0 : 1;
  }
  tetgenio in, out;
  hexshell::fillTetGenInput(in, xyz, tris, &labels);
  in.numberofholes = 1;
  in.holelist = new REAL[3]{ 0.0, 0.0, 0.0 };
  std::string sw = "pq" + std::to_string(quality) + "YQ";
  if (maxVolume > 0)
  {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "a%.9g", maxVolume);
    sw += buf;
  }
  std::vector<char> swBuf(sw.begin(), sw.end());
  swBuf.push_back('\0');
  try
  {
    tetrahedralize(swBuf.data(), &in, &out);
  }
  catch (int code)
  {
    why = "TetGen failed with code " + std::to_string(code);
    return false;
  }
  if (out.numberoftetrahedra <= 0 || out.numberofpoints < n0 + n1)
  {
    why = "TetGen produced no tets";
    return false;
  }
  mesh.points.assign(out.pointlist, out.pointlist + 3 * out.numberofpoints);
  mesh.tets.resize(4 * static_cast<std::size_t>(out.numberoftetrahedra));
  for (std::size_t k = 0; k < mesh.tets.size(); ++k)
  {
    // TetGen's 10-node output is off here (no -o2), so corners are the 4 first of each.
    mesh.tets[k] = out.tetrahedronlist[(k / 4) * out.numberofcorners + k % 4];
  }
  mesh.boundary.assign(out.numberofpoints, -1);
  for (int i = 0; i < n0 + n1; ++i)
  {
    mesh.boundary[i] = i < n0 ? 0 : 1;
  }
  return true;
}

/// f(r) of the Fig. 5 shell: 0 at r = 1, 1 at r = innerRadius.
inline double sphereShellField(double r, double innerRadius)
{
  return (1.0 / r - 1.0) / (1.0 / innerRadius - 1.0);
}

/**
 * The slab [0,1]^3 cut into n^3 cubes of 6 tets each (all around the main diagonal), interior
 * points jittered by up to `jitter` of the spacing (boundary points stay on their faces):
 * ShellBoundary 0 on x = 0, 1 on x = 1, -1 elsewhere (the four side faces are free).
 */
inline TetMesh slab(int n, double jitter, unsigned seed = 7)
{
  TetMesh mesh;
  const int np = n + 1;
  auto id = [np](int i, int j, int k) { return static_cast<std::int64_t>((k * np + j) * np + i); };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const double h = 1.0 / n;
  for (int k = 0; k < np; ++k)
  {
    for (int j = 0; j < np; ++j)
    {
      for (int i = 0; i < np; ++i)
      {
        double p[3] = { i * h, j * h, k * h };
        const int idx[3] = { i, j, k };
        for (int c = 0; c < 3; ++c)
        {
          if (idx[c] > 0 && idx[c] < n)
          {
            p[c] += u(rng) * h;
          }
        }
        mesh.points.insert(mesh.points.end(), { p[0], p[1], p[2] });
        mesh.boundary.push_back(i == 0 ? 0 : (i == n ? 1 : -1));
      }
    }
  }
  // Kuhn's 6 tets of a cube: paths 000 -> 111 along the axes in every order.
  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        for (const auto& pm : perms)
        {
          int c[3] = { i, j, k };
          std::int64_t tet[4];
          tet[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[pm[s]];
            tet[s + 1] = id(c[0], c[1], c[2]);
          }
          mesh.tets.insert(mesh.tets.end(), tet, tet + 4);
        }
      }
    }
  }
  return mesh;
}

/// The mesh as a vtkUnstructuredGrid of VTK_TETRA with point data ShellBoundary (int).
inline vtkSmartPointer<vtkUnstructuredGrid> toUnstructuredGrid(const TetMesh& mesh)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(mesh.numberOfPoints());
  for (std::int64_t i = 0; i < mesh.numberOfPoints(); ++i)
  {
    pts->SetPoint(i, &mesh.points[3 * i]);
  }
  ug->SetPoints(pts);
  vtkNew<vtkIdTypeArray> conn, offsets;
  conn->SetNumberOfValues(static_cast<vtkIdType>(mesh.tets.size()));
  for (std::size_t k = 0; k < mesh.tets.size(); ++k)
  {
    conn->SetValue(static_cast<vtkIdType>(k), static_cast<vtkIdType>(mesh.tets[k]));
  }
  offsets->SetNumberOfValues(mesh.numberOfTets() + 1);
  for (std::int64_t c = 0; c <= mesh.numberOfTets(); ++c)
  {
    offsets->SetValue(c, 4 * c);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  ug->SetCells(VTK_TETRA, cells);
  vtkNew<vtkIntArray> b;
  b->SetName("ShellBoundary");
  b->SetNumberOfValues(mesh.numberOfPoints());
  for (std::int64_t i = 0; i < mesh.numberOfPoints(); ++i)
  {
    b->SetValue(i, mesh.boundary[i]);
  }
  ug->GetPointData()->AddArray(b);
  return ug;
}
}

#endif
