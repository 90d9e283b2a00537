// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPolycubeQuadMesher.h"

#include "HexShellSurfaceTools.h"
#include "PolycubeQuadMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkGenericCell.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkPolycubeQuadMesher);

namespace
{
// Fold-free smoothing of the quad vertices on M0 (see the class documentation). Returns the
// number of accepted moves.
// Squared distance from p to triangle abc, the closest point q and (if asked) its barycentric
// coordinates (Ericson, Real-Time Collision Detection, 5.1.5).
double closestOnTriangle(const double p[3], const double a[3], const double b[3], const double c[3],
  double q[3], double* bary = nullptr)
{
  double ab[3], ac[3], ap[3];
  for (int d = 0; d < 3; ++d)
  {
    ab[d] = b[d] - a[d];
    ac[d] = c[d] - a[d];
    ap[d] = p[d] - a[d];
  }
  auto set = [&](double u, double v, double w) {
    for (int d = 0; d < 3; ++d)
    {
      q[d] = u * a[d] + v * b[d] + w * c[d];
    }
    if (bary)
    {
      bary[0] = u;
      bary[1] = v;
      bary[2] = w;
    }
    return vtkMath::Distance2BetweenPoints(p, q);
  };
  const double d1 = vtkMath::Dot(ab, ap), d2 = vtkMath::Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return set(1, 0, 0);
  }
  double bp[3], cpv[3];
  for (int d = 0; d < 3; ++d)
  {
    bp[d] = p[d] - b[d];
    cpv[d] = p[d] - c[d];
  }
  const double d3 = vtkMath::Dot(ab, bp), d4 = vtkMath::Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return set(0, 1, 0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double v = d1 / (d1 - d3);
    return set(1 - v, v, 0);
  }
  const double d5 = vtkMath::Dot(ab, cpv), d6 = vtkMath::Dot(ac, cpv);
  if (d6 >= 0 && d5 <= d6)
  {
    return set(0, 0, 1);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double w = d2 / (d2 - d6);
    return set(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return set(0, 1 - w, w);
  }
  const double den = 1.0 / (va + vb + vc);
  const double v = vb * den, w = vc * den;
  return set(1 - v - w, v, w);
}

// Verdict's quad scaled Jacobian (what vtkMeshQuality reports), inlined for the smoothing's
// inner loop: min over the corners of the corner normal's component along the quad's centre
// normal, divided by the two edge lengths.
double quadScaledJacobian(const double* p[4])
{
  double e[4][3], len[4];
  for (int k = 0; k < 4; ++k)
  {
    for (int d = 0; d < 3; ++d)
    {
      e[k][d] = p[(k + 1) % 4][d] - p[k][d];
    }
    len[k] = vtkMath::Norm(e[k]);
    if (len[k] <= 1e-300)
    {
      return 0.0;
    }
  }
  double a0[3], a1[3], n[3];
  for (int d = 0; d < 3; ++d)
  {
    a0[d] = e[0][d] - e[2][d];
    a1[d] = e[1][d] - e[3][d];
  }
  vtkMath::Cross(a0, a1, n);
  if (vtkMath::Normalize(n) <= 0)
  {
    return 0.0;
  }
  double m = 1e300;
  for (int k = 0; k < 4; ++k)
  {
    double c[3];
    vtkMath::Cross(e[(k + 3) % 4], e[k], c);
    m = std::min(m, vtkMath::Dot(n, c) / (len[k] * len[(k + 3) % 4]));
  }
  return m;
}

std::int64_t smoothOnSurface(const std::vector<double>& xyz,
  const std::vector<hexshell::Triangle>& tris, vtkPolyData* m0,
  hexshell::PolycubeQuadResult& res, int sweeps, bool fixCorners, vtkPolycubeQuadMesher* self)
{
  const std::int64_t nv = static_cast<std::int64_t>(res.points.size() / 3);
  const std::int64_t nq = static_cast<std::int64_t>(res.quads.size());
  // Vertex -> quads (CSR).
  std::vector<std::int64_t> qOff(nv + 1, 0), qAdj(4 * nq);
  for (const auto& q : res.quads)
  {
    for (auto v : q)
    {
      ++qOff[v + 1];
    }
  }
  for (std::int64_t v = 0; v < nv; ++v)
  {
    qOff[v + 1] += qOff[v];
  }
  {
    std::vector<std::int64_t> fill(qOff.begin(), qOff.end() - 1);
    for (std::int64_t q = 0; q < nq; ++q)
    {
      for (auto v : res.quads[q])
      {
        qAdj[fill[v]++] = q;
      }
    }
  }
  // Mesh edges with the charts of their two quads: an edge between two charts is on a
  // polycube edge.
  struct E
  {
    std::int64_t a, b, chart;
  };
  std::vector<E> edges;
  edges.reserve(4 * nq);
  for (std::int64_t q = 0; q < nq; ++q)
  {
    for (int k = 0; k < 4; ++k)
    {
      const std::int64_t a = res.quads[q][k], b = res.quads[q][(k + 1) % 4];
      edges.push_back({ std::min(a, b), std::max(a, b), res.quadChart[q] });
    }
  }
  std::sort(edges.begin(), edges.end(),
    [](const E& x, const E& y) { return std::tie(x.a, x.b, x.chart) < std::tie(y.a, y.b, y.chart); });
  std::vector<std::vector<std::int64_t>> all(nv), feature(nv);
  for (std::size_t e = 0; e + 1 < edges.size(); e += 2)
  {
    const bool f = edges[e].chart != edges[e + 1].chart;
    all[edges[e].a].push_back(edges[e].b);
    all[edges[e].b].push_back(edges[e].a);
    if (f)
    {
      feature[edges[e].a].push_back(edges[e].b);
      feature[edges[e].b].push_back(edges[e].a);
    }
  }

  // M0 point -> triangles (CSR), for the local closest-point walk.
  const std::int64_t np = m0->GetNumberOfPoints();
  const std::int64_t nt = static_cast<std::int64_t>(tris.size());
  std::vector<std::int64_t> tOff(np + 1, 0), tAdj(3 * nt);
  for (const auto& t : tris)
  {
    for (auto p : t)
    {
      ++tOff[p + 1];
    }
  }
  for (std::int64_t p = 0; p < np; ++p)
  {
    tOff[p + 1] += tOff[p];
  }
  {
    std::vector<std::int64_t> fill(tOff.begin(), tOff.end() - 1);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      for (auto p : tris[t])
      {
        tAdj[fill[p]++] = t;
      }
    }
  }
  // Closest point of M0 to c near triangle `start`: the best over the triangles that share a
  // vertex with the current best, repeated while the best changes (a walk over M0).
  auto project = [&](const double c[3], std::int64_t start, double cp[3]) {
    std::int64_t best = start;
    double bestD2 = closestOnTriangle(c, &xyz[3 * tris[start][0]], &xyz[3 * tris[start][1]],
      &xyz[3 * tris[start][2]], cp);
    for (int step = 0; step < 64; ++step)
    {
      const std::int64_t from = best;
      for (auto p : tris[from])
      {
        for (std::int64_t i = tOff[p]; i < tOff[p + 1]; ++i)
        {
          const std::int64_t t = tAdj[i];
          double q[3];
          const double d2 = closestOnTriangle(
            c, &xyz[3 * tris[t][0]], &xyz[3 * tris[t][1]], &xyz[3 * tris[t][2]], q);
          if (d2 < bestD2)
          {
            bestD2 = d2;
            best = t;
            std::copy(q, q + 3, cp);
          }
        }
      }
      if (best == from)
      {
        break;
      }
    }
    return best;
  };
  double* x = res.points.data();
  // M0's smooth normal field (area-weighted vertex normals, interpolated in the triangle that
  // holds a point). The hex sweep leaves M0 along the harmonic gradient, which is close to
  // this normal, so a quad corner whose edges turn the wrong way around it (a quad bent over a
  // crease or a tight fold) would give an inverted hex even where Verdict's quad scaled
  // Jacobian, taken around the quad's own centre normal, is positive.
  std::vector<double> m0Normal(3 * np, 0.0);
  for (const auto& t : tris)
  {
    const double* a = &xyz[3 * t[0]];
    const double* b = &xyz[3 * t[1]];
    const double* c = &xyz[3 * t[2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double n[3];
    vtkMath::Cross(u, w, n);
    for (auto p : t)
    {
      for (int d = 0; d < 3; ++d)
      {
        m0Normal[3 * p + d] += n[d];
      }
    }
  }
  for (std::int64_t p = 0; p < np; ++p)
  {
    vtkMath::Normalize(&m0Normal[3 * p]);
  }
  std::vector<double> qNormal(3 * nv, 0.0);
  auto updateNormal = [&](std::int64_t v) {
    const auto& t = tris[res.vertexTriangle[v]];
    double cp[3], bc[3];
    closestOnTriangle(x + 3 * v, &xyz[3 * t[0]], &xyz[3 * t[1]], &xyz[3 * t[2]], cp, bc);
    double* n = &qNormal[3 * v];
    for (int d = 0; d < 3; ++d)
    {
      n[d] = bc[0] * m0Normal[3 * t[0] + d] + bc[1] * m0Normal[3 * t[1] + d] +
        bc[2] * m0Normal[3 * t[2] + d];
    }
    vtkMath::Normalize(n);
  };
  for (std::int64_t v = 0; v < nv; ++v)
  {
    updateNormal(v);
  }
  auto sj = [&](std::int64_t q) {
    const double* p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = x + 3 * res.quads[q][k];
    }
    double m = quadScaledJacobian(p);
    for (int k = 0; k < 4; ++k)
    {
      double e0[3], e1[3], c[3];
      for (int d = 0; d < 3; ++d)
      {
        e0[d] = p[k][d] - p[(k + 3) % 4][d];
        e1[d] = p[(k + 1) % 4][d] - p[k][d];
      }
      const double l = vtkMath::Norm(e0) * vtkMath::Norm(e1);
      if (l <= 1e-300)
      {
        return 0.0;
      }
      vtkMath::Cross(e0, e1, c);
      m = std::min(m, vtkMath::Dot(c, &qNormal[3 * res.quads[q][k]]) / l);
    }
    return m;
  };
  // Smallest and summed scaled Jacobian of the quads around v.
  auto local = [&](std::int64_t v, double& sum) {
    double m = 1e300;
    sum = 0;
    for (std::int64_t i = qOff[v]; i < qOff[v + 1]; ++i)
    {
      const double q = sj(qAdj[i]);
      m = std::min(m, q);
      sum += q;
    }
    return m;
  };
  // Colour the vertices so that no two of one colour share a quad: a colour's moves read and
  // write disjoint data and run in parallel, and the result does not depend on the threads.
  std::vector<int> colour(nv, -1);
  std::vector<std::vector<std::int64_t>> groups;
  {
    std::vector<char> used;
    for (std::int64_t v = 0; v < nv; ++v)
    {
      used.assign(groups.size() + 1, 0);
      for (std::int64_t i = qOff[v]; i < qOff[v + 1]; ++i)
      {
        for (auto w : res.quads[qAdj[i]])
        {
          if (colour[w] >= 0)
          {
            used[colour[w]] = 1;
          }
        }
      }
      int c = 0;
      while (used[c])
      {
        ++c;
      }
      colour[v] = c;
      if (c == static_cast<int>(groups.size()))
      {
        groups.emplace_back();
      }
      groups[c].push_back(v);
    }
  }
  std::atomic<std::int64_t> accepted(0);
  auto move = [&](std::int64_t v) {
    const std::vector<std::int64_t>* nb = nullptr;
    if (feature[v].empty())
    {
      nb = &all[v];
    }
    else if (feature[v].size() == 2)
    {
      nb = &feature[v];
    }
    else if (!fixCorners)
    {
      nb = &all[v]; // a polycube corner: toward all its neighbours
    }
    else
    {
      return; // a polycube corner stays where h^-1 put it
    }
    double c[3] = { 0, 0, 0 };
    for (auto w : *nb)
    {
      for (int d = 0; d < 3; ++d)
      {
        c[d] += x[3 * w + d] / static_cast<double>(nb->size());
      }
    }
    double cp[3];
    const std::int64_t cid = project(c, res.vertexTriangle[v], cp);
    double sumBefore, sumAfter;
    const double before = local(v, sumBefore);
    const double old[3] = { x[3 * v], x[3 * v + 1], x[3 * v + 2] };
    std::copy(cp, cp + 3, x + 3 * v);
    const std::int64_t oldTriangle = res.vertexTriangle[v];
    const double oldNormal[3] = { qNormal[3 * v], qNormal[3 * v + 1], qNormal[3 * v + 2] };
    res.vertexTriangle[v] = cid;
    updateNormal(v);
    const double after = local(v, sumAfter);
    // Keep the move if it raises the local minimum, or keeps it and raises the local sum.
    if (after < before || (after <= before + 1e-12 && sumAfter <= sumBefore))
    {
      std::copy(old, old + 3, x + 3 * v);
      std::copy(oldNormal, oldNormal + 3, &qNormal[3 * v]);
      res.vertexTriangle[v] = oldTriangle;
    }
    else
    {
      ++accepted;
    }
  };
  for (int it = 0; it < sweeps; ++it)
  {
    for (const auto& g : groups)
    {
      vtkSMPTools::For(0, static_cast<vtkIdType>(g.size()), [&](vtkIdType b, vtkIdType e) {
        for (vtkIdType i = b; i < e; ++i)
        {
          move(g[i]);
        }
      });
    }
    self->UpdateProgress(0.8 + 0.15 * (it + 1) / sweeps);
  }
  return accepted.load();
}
}

int vtkPolycubeQuadMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output polydata.");
    return 0;
  }

  // Phase 1: validate the polycube map.
  this->SetProgressText("Checking the polycube map");
  vtkDataArray* pcArray = input->GetPointData()->GetArray("PolycubeCoordinates");
  vtkDataArray* labelArray = input->GetCellData()->GetArray("ChartLabel");
  vtkDataArray* uArray = input->GetFieldData()->GetArray("PolycubeLatticeSpacing");
  vtkDataArray* validArray = input->GetFieldData()->GetArray("PolycubeValid");
  if (!pcArray || pcArray->GetNumberOfComponents() != 3 ||
    pcArray->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The input has no point array PolycubeCoordinates with 3 components per point: "
                  "give the output of Polycube Map (vtkPolycubeMap).");
    return 0;
  }
  if (!labelArray || labelArray->GetNumberOfComponents() != 1 ||
    labelArray->GetNumberOfTuples() != input->GetNumberOfCells())
  {
    vtkErrorMacro("The input has no cell array ChartLabel with one value per cell: give the "
                  "output of Polycube Map (vtkPolycubeMap).");
    return 0;
  }
  if (!uArray || uArray->GetNumberOfTuples() < 1 || !(uArray->GetTuple1(0) > 0))
  {
    vtkErrorMacro("The input has no positive field value PolycubeLatticeSpacing: give the "
                  "output of Polycube Map (vtkPolycubeMap).");
    return 0;
  }
  if (!validArray || validArray->GetNumberOfTuples() < 1)
  {
    vtkErrorMacro("The input has no field value PolycubeValid: give the output of Polycube Map "
                  "(vtkPolycubeMap).");
    return 0;
  }
  if (validArray->GetTuple1(0) != 1)
  {
    vtkErrorMacro("The polycube map is not valid (PolycubeValid = "
      << validArray->GetTuple1(0)
      << "): Polycube Map could not make every chart planar or h a bijection; fix the labeling "
         "(see its error messages) before meshing.");
    return 0;
  }
  hexshell::SurfaceReport report;
  std::string why;
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> tris;
  if (!hexshell::checkClosedSurface(input, "The input surface", report, why, xyz, tris))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  const vtkIdType nPts = input->GetNumberOfPoints();
  std::vector<double> pc(static_cast<std::size_t>(3 * nPts));
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    pcArray->GetTuple(i, &pc[3 * i]);
  }
  std::vector<int> labels(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    labels[t] = static_cast<int>(labelArray->GetTuple1(static_cast<vtkIdType>(t)));
  }
  const double u = uArray->GetTuple1(0);
  this->UpdateProgress(0.1);

  // Phase 2: the lattice spacing. Automatic: about as many quad vertices as M0 has points
  // (a closed quad mesh has about as many vertices as quads, area(P0) / s^2).
  const double area = hexshell::polycubeArea(pc, tris);
  double target = this->TargetEdgeLength;
  if (target <= 0)
  {
    target = std::sqrt(area / static_cast<double>(nPts));
  }
  const double kReal = std::round(u / target);
  if (!(kReal < 1e6))
  {
    vtkErrorMacro("TargetEdgeLength " << target << " is too small for the polycube lattice "
                                      << "spacing " << u << " (more than 1e6 subdivisions).");
    return 0;
  }
  const int k = std::max(1, static_cast<int>(kReal));
  const double s = u / k;
  if (area / (s * s) > 5e7)
  {
    vtkErrorMacro("TargetEdgeLength " << target << " would give about " << area / (s * s)
                                      << " quads (more than 5e7): give a larger TargetEdgeLength.");
    return 0;
  }

  // Phase 3: the lattice quads (Core), with the point location threaded.
  this->SetProgressText("Locating the lattice points on P0");
  hexshell::PolycubeQuadParams params;
  params.latticeSpacing = s;
  params.parallelFor = [](std::int64_t n,
                         const std::function<void(std::int64_t, std::int64_t)>& body) {
    vtkSMPTools::For(0, n, [&body](std::int64_t b, std::int64_t e) { body(b, e); });
  };
  params.progress = [this](double f) { this->UpdateProgress(0.1 + 0.7 * f); };
  hexshell::PolycubeQuadResult res = hexshell::polycubeQuadMesh(xyz, pc, tris, labels, u, params);
  if (!res.ok())
  {
    vtkErrorMacro("Cannot build the quad mesh: " << res.message << ".");
    return 0;
  }
  this->UpdateProgress(0.8);

  // Phase 4: optional fold-free smoothing on M0.
  if (this->SmoothingIterations > 0)
  {
    this->SetProgressText("Smoothing the quad mesh on the surface");
    smoothOnSurface(xyz, tris, input, res, this->SmoothingIterations, this->FixCorners, this);
  }

  // Phase 5: the output polydata.
  this->SetProgressText("Writing the quad mesh");
  const vtkIdType nOut = static_cast<vtkIdType>(res.points.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nOut);
  vtkNew<vtkDoubleArray> outPc;
  outPc->SetName("PolycubeCoordinates");
  outPc->SetNumberOfComponents(3);
  outPc->SetNumberOfTuples(nOut);
  for (vtkIdType i = 0; i < nOut; ++i)
  {
    points->SetPoint(i, &res.points[3 * i]);
    outPc->SetTuple(i, &res.polycube[3 * i]);
  }
  vtkNew<vtkIdTypeArray> outTri;
  outTri->SetName("SurfaceCellId");
  outTri->SetNumberOfTuples(nOut);
  for (vtkIdType i = 0; i < nOut; ++i)
  {
    outTri->SetValue(i, static_cast<vtkIdType>(res.vertexTriangle[i]));
  }
  vtkNew<vtkCellArray> quads;
  quads->AllocateExact(static_cast<vtkIdType>(res.quads.size()), 4 * res.quads.size());
  vtkNew<vtkIntArray> outLabel;
  outLabel->SetName("ChartLabel");
  outLabel->SetNumberOfTuples(static_cast<vtkIdType>(res.quads.size()));
  for (std::size_t q = 0; q < res.quads.size(); ++q)
  {
    const vtkIdType ids[4] = { res.quads[q][0], res.quads[q][1], res.quads[q][2], res.quads[q][3] };
    quads->InsertNextCell(4, ids);
    outLabel->SetValue(static_cast<vtkIdType>(q), res.quadLabel[q]);
  }
  output->SetPoints(points);
  output->SetPolys(quads);
  output->GetPointData()->AddArray(outPc);
  output->GetPointData()->AddArray(outTri);
  output->GetCellData()->AddArray(outLabel);
  vtkNew<vtkDoubleArray> spacing;
  spacing->SetName("LatticeSpacing");
  spacing->InsertNextValue(s);
  output->GetFieldData()->AddArray(spacing);
  vtkNew<vtkIntArray> subdiv;
  subdiv->SetName("LatticeSubdivisions");
  subdiv->InsertNextValue(k);
  output->GetFieldData()->AddArray(subdiv);
  vtkNew<vtkIntArray> corners;
  corners->SetName("NumberOfCorners");
  corners->InsertNextValue(static_cast<int>(res.numberOfCorners));
  output->GetFieldData()->AddArray(corners);
  vtkNew<vtkIntArray> irregular;
  irregular->SetName("IrregularVertices");
  irregular->InsertNextValue(static_cast<int>(res.irregularVertices));
  output->GetFieldData()->AddArray(irregular);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPolycubeQuadMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "FixCorners: " << this->FixCorners << "\n";
}
