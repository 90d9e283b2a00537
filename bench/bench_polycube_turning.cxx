// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The automatic labeling of a model (Core computeLabeling, default settings) and its charts
// that turn wrongly under the plane orders the target's convexity votes for
// (votedTurningIssues), their relabeling alone (repairTurning), then the relabel-and-embed
// (embedWithRelabeling, which ends with embedWithTurningRepair where P0 is not valid) and the
// distortion reduction (step 4e): charts with their neighbours and boxes, the wrong loops (each
// edge's neighbour and the turn at its end), flips, boxes on P0 and conformal distortion per
// chart, time.
//   bench_polycube_turning [--compactness c] [--deformation n] [--no-embed] model ...
#include "HexShellSurfaceTools.h"
#include "Polycube.h"
#include "PolycubeDistortion.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  hexshell::PolycubeParams params;
  bool embed = true;
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--compactness" && i + 1 < argc)
    {
      params.compactness = std::atof(argv[++i]);
    }
    else if (a == "--deformation" && i + 1 < argc)
    {
      params.deformationIterations = std::atoi(argv[++i]);
    }
    else if (a == "--no-embed")
    {
      embed = false;
    }

    else
    {
      models.push_back(a);
    }
  }
  const char* env = std::getenv("HEXSHELL_MODELS_DIR");
  const std::string dir = env ? env : HEXSHELL_DEFAULT_MODELS_DIR;
  for (const std::string& m : models)
  {
    vtkNew<vtkHexShellSurfaceReader> r;
    r->SetFileName((dir + "/" + m).c_str());
    r->Update();
    std::vector<double> xyz;
    std::vector<hexshell::Triangle> tris;
    std::string why;
    hexshell::PolycubeMesh mesh;
    if (!hexshell::polyDataToTriangles(r->GetOutput(), xyz, tris, why) ||
      !mesh.build(xyz, tris).ok())
    {
      std::printf("%s: could not be read (%s)\n", m.c_str(), why.c_str());
      continue;
    }
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    std::vector<double> deformed;
    const std::vector<int> labels = hexshell::computeLabeling(mesh, params, deformed);
    timer->StopTimer();
    const hexshell::ChartStructure cs = hexshell::analyzeCharts(mesh, labels);
    std::printf("%s: %zu triangles, %d charts, %zu corners, %zu labeling issues (%.2f s)\n",
      m.c_str(), tris.size(), cs.numberOfCharts(), cs.corners.size(), cs.issues.size(),
      timer->GetElapsedTime());
    std::vector<std::array<double, 9>> box(
      cs.numberOfCharts(), { 0, 0, 0, 1e300, 1e300, 1e300, -1e300, -1e300, -1e300 });
    for (std::size_t t = 0; t < tris.size(); ++t)
    {
      auto& b = box[cs.chartOfTriangle[t]];
      for (int i = 0; i < 3; ++i)
      {
        for (int d = 0; d < 3; ++d)
        {
          const double x = xyz[3 * tris[t][i] + d];
          b[d] += mesh.area[t] * x / 3;
          b[3 + d] = std::min(b[3 + d], x);
          b[6 + d] = std::max(b[6 + d], x);
        }
      }
    }
    for (int c = 0; c < cs.numberOfCharts(); ++c)
    {
      const auto& b = box[c];
      const double A = cs.chartArea[c];
      std::printf("  chart %2d %s area %.4f centroid %6.3f %6.3f %6.3f box [%6.3f %6.3f] [%6.3f "
                  "%6.3f] [%6.3f %6.3f]\n",
        c, hexshell::labelName(cs.chartLabel[c]), A / mesh.totalArea, b[0] / A, b[1] / A, b[2] / A,
        b[3], b[6], b[4], b[7], b[5], b[8]);
    }
    for (int c = 0; c < cs.numberOfCharts(); ++c)
    {
      std::vector<int> nb;
      for (std::size_t t = 0; t < tris.size(); ++t)
      {
        if (cs.chartOfTriangle[t] != c)
        {
          continue;
        }
        for (int i = 0; i < 3; ++i)
        {
          const int n = cs.chartOfTriangle[mesh.adjacent[t][i]];
          if (n != c && std::find(nb.begin(), nb.end(), n) == nb.end())
          {
            nb.push_back(n);
          }
        }
      }
      std::sort(nb.begin(), nb.end());
      std::printf("  chart %2d %s neighbours", c, hexshell::labelName(cs.chartLabel[c]));
      for (int n : nb)
      {
        std::printf(" %d(%s)", n, hexshell::labelName(cs.chartLabel[n]));
      }
      std::printf("\n");
    }
    vtkNew<vtkTimerLog> tt;
    tt->StartTimer();
    const std::vector<hexshell::ChartIssue> turning =
      hexshell::votedTurningIssues(mesh, cs, deformed, true);
    tt->StopTimer();
    std::printf("  votedTurningIssues: %.4f s\n", tt->GetElapsedTime());
    std::printf("  %zu loops turn wrongly under the voted orders\n", turning.size());
    for (const hexshell::ChartIssue& is : turning)
    {
      std::printf(
        "  chart %d (%s): %s\n", is.chart, hexshell::labelName(is.label), is.reason.c_str());
    }
    std::vector<int> repaired = labels;
    timer->StartTimer();
    const int left = hexshell::repairTurning(
      mesh, deformed, hexshell::labelingBoundaryWeight(mesh, params), repaired, 8);
    timer->StopTimer();
    {
      const hexshell::ChartStructure rc = hexshell::analyzeCharts(mesh, repaired);
      std::size_t changed = 0;
      for (std::size_t t = 0; t < labels.size(); ++t)
      {
        changed += labels[t] != repaired[t];
      }
      std::printf("  repairTurning: error left %d, %zu triangles relabelled, %d charts, %zu issues "
                  "(%.2f s)\n",
        left, changed, rc.numberOfCharts(), rc.issues.size(), timer->GetElapsedTime());
      for (const hexshell::ChartIssue& is : hexshell::votedTurningIssues(mesh, rc, deformed, true))
      {
        std::printf(
          "  chart %d (%s): %s\n", is.chart, hexshell::labelName(is.label), is.reason.c_str());
      }
    }
    if (!embed)
    {
      continue;
    }
    timer->StartTimer();
    hexshell::PolycubeResult res = hexshell::embedWithRelabeling(mesh, labels, deformed, params);
    timer->StopTimer();
    std::map<int, int> perChart;
    {
      std::int64_t off = 0, flips = 0;
      std::vector<std::int64_t> list;
      hexshell::checkPolycube(mesh, res.labels, res.coordinates, off, flips, &list);
      for (std::int64_t t : list)
      {
        ++perChart[res.charts.chartOfTriangle[t]];
      }
    }
    std::printf("  embedded: %d charts, %lld flipped, valid %s, untangled %d, angle %.3f (max "
                "%.3g), area %.3f (max %.3g) (%.2f s)\n",
      res.charts.numberOfCharts(), static_cast<long long>(res.flippedTriangles),
      res.valid ? "yes" : "no", res.untangled ? 1 : 0, res.angleDistortionMean,
      res.angleDistortionMax, res.areaDistortionMean, res.areaDistortionMax,
      timer->GetElapsedTime());
    if (res.valid)
    {
      hexshell::reduceMapDistortion(mesh, res, params, nullptr);
      std::printf("  after 4e: angle %.3f (max %.3g), area %.3f (max %.3g), flipped %lld\n",
        res.angleDistortionMean, res.angleDistortionMax, res.areaDistortionMean,
        res.areaDistortionMax, static_cast<long long>(res.flippedTriangles));
    }
    {
      // Per chart: area-weighted mean and worst conformal distortion (s1/s2 + s2/s1)/2 of M0 ->
      // P0, and the triangles above 10.
      const int nc = res.charts.numberOfCharts();
      std::vector<double> sum(nc, 0), area(nc, 0), worst(nc, 0);
      std::vector<int> above(nc, 0);
      for (std::size_t t = 0; t < tris.size(); ++t)
      {
        double e[2][3], f[2][3];
        for (int d = 0; d < 3; ++d)
        {
          e[0][d] = xyz[3 * tris[t][1] + d] - xyz[3 * tris[t][0] + d];
          e[1][d] = xyz[3 * tris[t][2] + d] - xyz[3 * tris[t][0] + d];
          f[0][d] = res.coordinates[3 * tris[t][1] + d] - res.coordinates[3 * tris[t][0] + d];
          f[1][d] = res.coordinates[3 * tris[t][2] + d] - res.coordinates[3 * tris[t][0] + d];
        }
        // 2D frames: (|e0|, 0), (e1.e0/|e0|, |e0 x e1|/|e0|) and likewise for f.
        auto frame = [](double a[2][3], double m[2][2]) {
          const double l = std::sqrt(a[0][0] * a[0][0] + a[0][1] * a[0][1] + a[0][2] * a[0][2]);
          const double dot = a[1][0] * a[0][0] + a[1][1] * a[0][1] + a[1][2] * a[0][2];
          const double cx = a[0][1] * a[1][2] - a[0][2] * a[1][1],
                       cy = a[0][2] * a[1][0] - a[0][0] * a[1][2],
                       cz = a[0][0] * a[1][1] - a[0][1] * a[1][0];
          m[0][0] = l;
          m[0][1] = dot / l;
          m[1][0] = 0;
          m[1][1] = std::sqrt(cx * cx + cy * cy + cz * cz) / l;
        };
        double E[2][2], F[2][2];
        frame(e, E);
        frame(f, F);
        // J = F E^-1 (columns are edge vectors).
        const double det = E[0][0] * E[1][1] - E[0][1] * E[1][0];
        const double inv[2][2] = { { E[1][1] / det, -E[0][1] / det },
          { -E[1][0] / det, E[0][0] / det } };
        double J[2][2];
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j)
            J[i][j] = F[i][0] * inv[0][j] + F[i][1] * inv[1][j];
        const double fro =
          J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[1][0] * J[1][0] + J[1][1] * J[1][1];
        const double dj = std::abs(J[0][0] * J[1][1] - J[0][1] * J[1][0]);
        const double conf = dj > 0 ? fro / (2 * dj) : 1e300;
        const int c = res.charts.chartOfTriangle[t];
        sum[c] += mesh.area[t] * conf;
        area[c] += mesh.area[t];
        worst[c] = std::max(worst[c], conf);
        above[c] += conf > 10;
      }
      std::vector<std::array<double, 6>> pbox(nc, { 1e300, 1e300, 1e300, -1e300, -1e300, -1e300 });
      for (std::size_t t = 0; t < tris.size(); ++t)
      {
        auto& b = pbox[res.charts.chartOfTriangle[t]];
        for (int i = 0; i < 3; ++i)
        {
          for (int d = 0; d < 3; ++d)
          {
            b[d] = std::min(b[d], res.coordinates[3 * tris[t][i] + d]);
            b[3 + d] = std::max(b[3 + d], res.coordinates[3 * tris[t][i] + d]);
          }
        }
      }
      for (int c = 0; c < nc; ++c)
      {
        const auto& b = pbox[c];
        std::printf("    chart %2d on P0: [%6.3f %6.3f] [%6.3f %6.3f] [%6.3f %6.3f]\n", c, b[0],
          b[3], b[1], b[4], b[2], b[5]);
        std::printf("    chart %2d %s area %.4f conformal mean %.3f max %.3g, %d above 10\n", c,
          hexshell::labelName(res.charts.chartLabel[c]), area[c] / mesh.totalArea, sum[c] / area[c],
          worst[c], above[c]);
      }
    }
    for (const auto& kv : perChart)
    {
      std::printf("    chart %d (%s): %d flipped\n", kv.first,
        hexshell::labelName(res.charts.chartLabel[kv.first]), kv.second);
    }
    const std::vector<hexshell::ChartIssue> after =
      hexshell::votedTurningIssues(mesh, res.charts, deformed, true);
    std::printf(
      "  %zu loops turn wrongly under the voted orders of the embedded labeling\n", after.size());
    for (const hexshell::ChartIssue& is : after)
    {
      std::printf(
        "  chart %d (%s): %s\n", is.chart, hexshell::labelName(is.label), is.reason.c_str());
    }
  }
  return 0;
}
