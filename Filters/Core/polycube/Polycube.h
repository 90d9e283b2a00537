// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The polycube map h: M0 -> P0 of a closed triangle surface, in plain C++ (no VTK).
 *
 * Labels: 0..5 = +X, -X, +Y, -Y, +Z, -Z (axis = label / 2, sign = + for even labels).
 * A chart is a connected set of triangles (across edges) with one label; a corner is a vertex
 * where three or more charts meet.
 *
 * This header holds the types that every part of the polycube step shares and its top-level
 * API (computePolycube, embedWithRelabeling, computeEmbedding); the parts have their own
 * headers: PolycubeMesh.h (charts and their validity), PolycubeLabeling.h (the automatic
 * labeling), PolycubeLabelSearch.h (local search on labelings), PolycubeSphere.h (the cube
 * fallback's labeling), PolycubeBijection.h (whether h is a bijection), PolycubeDistortion.h
 * and ChartUntangle.h.
 *
 * The method (the ingredients follow Gregson et al. 2011 and Livesu et al. 2013), in phases:
 *  - labeling: a few Poisson steps rotate each triangle toward its nearest axis direction (one
 *    factorisation, three solves per step); each triangle takes the nearest axis of its
 *    deformed normal, then iterated conditional modes on area * (1 - n.a) + compactness *
 *    edge length (never opposite labels side by side), then repairs: opposite labels, small
 *    charts, corners with more than three charts, chords (inner chart edges between two points
 *    of one polycube edge, which collapse on P0); where issues remain, a local search
 *    (searchLabeling) tries moves around each one and keeps the move that leaves the fewest
 *    issues, the cheapest in energy among equals;
 *  - validation: each chart of genus 0, every boundary loop with >= 4 corners, corners of
 *    exactly three charts, no pinched chart, no opposite labels meeting, no polycube edge whose
 *    two end corners lie on one plane (charts of one axis that share a vertex share a plane;
 *    such an edge would have zero length), no two rectangular charts of one label between the
 *    same four planes in opposite cyclic orders (one of them would be mirrored: the smaller is
 *    merged into a neighbour);
 *  - positions: per axis, one unknown per chart plane and per free vertex coordinate, a
 *    positive-weight least squares toward the (deformed) edge vectors;
 *  - quantization: chart planes on the lattice u Z (longest path over the plane orders) while
 *    every polycube edge keeps its direction (one order per pair of planes, voted by the
 *    convexity of the target along the edges between them, then reversed where that makes
 *    every chart polygon turn +4 quarter turns around its outer loop and -4 around each hole)
 *    and a length >= u, and parallel edges of one chart that face each other keep their order
 *    and stay apart; a polygon that still turns wrongly, or a corner where a chart has one
 *    triangle and a 270-degree angle, is reported as an Embedding issue of its chart; the free
 *    coordinates are solved again;
 *  - untangling: where triangles flip, the chart boundaries are re-placed (least squares made
 *    monotone along each edge, or arc length) and each chart's interior by least squares or a
 *    Tutte embedding, charts that still fold are untangled with a barrier (ChartUntangle.h,
 *    Garanzha et al. 2021), and each candidate by Gauss-Seidel moves of vertices into their
 *    kernels (2D in a chart, 1D along a polycube edge; a move never flips a triangle); flips
 *    left (at most 200) are untangled by the barrier again on patches of 2, 4, 8, 16 rings;
 *    where flips remain, embedWithRelabeling tries small relabelings next to them;
 *  - distortion reduction: on a valid P0, the distortion is lowered without changing the
 *    polycube: projected Newton on a mostly conformal energy from M0, chart-interior vertices
 *    in their planes, edge vertices along their edges, corners fixed, no step flipping a
 *    triangle, kept only if no mean or worst distortion rises (else tried again with a 5x,
 *    then 25x area weight); a map with a mean area distortion above 100 (a cube that squeezes
 *    thin parts) is first tried with squeezedAreaWeight and kept where its mean area
 *    distortion falls tenfold (PolycubeDistortion.h, reduceMapDistortion);
 *  - check: every triangle on its chart's plane and of positive area seen along its label's
 *    outward axis (checkPolycube), and no chart overlapping itself or another chart on its
 *    plane, every plane on the lattice (PolycubeBijection.h): then h is a bijection.
 */
#ifndef hexshell_Polycube_h
#define hexshell_Polycube_h

#include "common/Result.h"
#include "common/SurfaceCheck.h" // for Triangle

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace hexshell
{
inline int labelAxis(int label) { return label / 2; }
inline double labelSign(int label) { return (label % 2) ? -1.0 : 1.0; }
inline bool labelsOpposite(int a, int b) { return a != b && a / 2 == b / 2; }
/// "+X", "-X", ... "-Z" (or "?" for an invalid code).
const char* labelName(int label);

/// Adjacency of a closed, manifold, consistently oriented triangle surface.
struct PolycubeMesh
{
  std::int64_t numberOfPoints = 0;
  std::vector<double> xyz;                 ///< 3 per point
  std::vector<Triangle> tris;
  std::vector<std::array<std::int64_t, 3>> adjacent; ///< triangle across edge (v[i], v[i+1])
  std::vector<std::vector<std::int64_t>> fans;       ///< per vertex: its triangles, in order
  std::vector<double> area;                          ///< per triangle
  double totalArea = 0.0;
  double diagonal = 0.0;                             ///< of the bounding box
  double meanEdge = 0.0;

  /// Build the adjacency; fails (InvalidInput) on an open or non-manifold surface.
  Result build(const std::vector<double>& xyz, const std::vector<Triangle>& tris);
};

/// One invalid chart (or corner) and why.
struct ChartIssue
{
  enum class Kind
  {
    Corner, ///< at a vertex: corner of more than three charts, pinch, opposite labels meeting
    Chart,  ///< a chart that cannot be a polycube face (topology, corners of a loop)
    Chord,  ///< inner edges of a chart between two points of one polycube edge
    Edge,   ///< a polycube edge whose two ends lie on one plane (zero length on P0)
    Embedding, ///< found by the position solve: flipped triangles, collapsed edges
    Facing     ///< two sides of a chart facing each other on one plane (facingSideIssues)
  };
  Kind kind = Kind::Chart;
  int chart = -1;       ///< chart id (-1 when the issue belongs to a vertex)
  int label = -1;       ///< the chart's label (-1 when not a chart issue)
  std::int64_t vertex = -1; ///< a vertex where the problem is (or -1)
  std::int64_t otherVertex = -1; ///< a second such vertex (the far end of an edge), or -1
  std::vector<int> related; ///< other charts involved (the repairs try moves between them)
  std::string reason;
};

/// Charts, corners and the validity of a labeling.
struct ChartStructure
{
  std::vector<int> chartOfTriangle;
  std::vector<int> chartLabel;          ///< per chart
  std::vector<double> chartArea;        ///< per chart
  std::vector<std::int64_t> corners;    ///< vertices of >= 3 charts
  std::vector<std::vector<int>> chartsOfVertex; ///< distinct charts around each vertex
  std::vector<int> planeGroup;          ///< per chart: a chart of its plane group (charts of one
                                        ///< axis that share a vertex lie on one plane)
  std::vector<ChartIssue> issues;       ///< empty when the labeling is valid
  int numberOfCharts() const { return static_cast<int>(chartLabel.size()); }
};

struct PolycubeParams
{
  double compactness = 1.0;          ///< weight of the boundary length in the labeling (>= 0)
  double minimumChartArea = 0.002;   ///< charts below this fraction of the area are merged
  int deformationIterations = 6;     ///< Poisson steps toward the axes before labeling (0 = off)
  double latticeSpacing = 0.0;       ///< u in model units; 0 = automatic (diagonal / 40)
  int maximumRepairIterations = 100;///< rounds of the labeling repairs
  int automaticRetries = 3;          ///< labelings with other settings tried when invalid
  bool cubeFallback = true;          ///< genus 0: one cube when no labeling above is valid
  int distortionIterations = 30;     ///< Newton steps lowering the distortion of a valid P0
                                     ///< (distortion reduction; 0 = off)
  double distortionAreaWeight = 0.02;///< weight of the area term against the angles there
  double squeezedAreaWeight = 0.5;   ///< on a map with mean area distortion > 100: the area
                                     ///< weight tried first, in [0, 100] (0 = as any other map)
  double workPerTriangle = 6000.0;   ///< work budget of the automatic map (PolycubeWork.h units)
                                     ///< per triangle, counting at least workMinimumTriangles,
                                     ///< >= 0 (0 = no limit); see computePolycube
};

/// Everything the filter needs.
struct PolycubeResult : Result
{
  std::vector<int> labels;               ///< per triangle
  std::vector<double> deformed;          ///< 3 per point: the deformed surface
  std::vector<double> coordinates;       ///< 3 per point: the position on P0
  ChartStructure charts;
  double latticeSpacing = 0.0;
  bool valid = false;                    ///< P0 is a valid polycube and h a bijection
  std::int64_t flippedTriangles = 0;
  std::int64_t offPlaneTriangles = 0;
  bool untangled = false;                ///< the first solve flipped triangles (untangling re-placed them)
  double angleDistortionMean = 0, angleDistortionMax = 0;
  double areaDistortionMean = 0, areaDistortionMax = 0;
  double distortionEnergyBefore = 0;     ///< the distortion reduction's energy per area at its
                                         ///< start (1 = a similarity keeping areas; 0 if it
                                         ///< did not run)
  double distortionEnergyAfter = 0;      ///< and at its end
  int distortionIterations = 0;          ///< the distortion reduction's Newton steps
  std::vector<ChartIssue> issues;        ///< labeling and embedding problems (empty if valid)
  double work = 0;                       ///< work units (PolycubeWork.h) of computePolycube's
                                         ///< search (labelings, embeddings, cube fallback)
  double workBudget = 0;                 ///< the budget of that work (0 = none)
  bool budgetSpent = false;              ///< the search stopped at the budget; this is the
                                         ///< best result it had then
  std::string summary() const;           ///< issues as text, a line each (first 20)
};

using ProgressFunction = std::function<void(double, const char*)>;

/// Validation, positions, quantization, untangling and check for a given labeling; `target` (3 per point) is the geometry the positions follow
/// (the deformed surface, or the input).
PolycubeResult computeEmbedding(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& target, const PolycubeParams& params,
  const ProgressFunction& progress = nullptr);

/// Charts whose polygon turns wrongly under the plane orders that the convexity of `target`
/// votes for (each plane relation oriented as the polycube edges between its two planes say,
/// before computeEmbedding reverses any to repair the turning): a loop of a chart's boundary
/// that does not turn +4 quarter turns (outer loop) or -4 (hole), counting +1 at each left and
/// -1 at each right corner. Such a chart cannot be embedded without flips under the voted
/// orders, and reversing an order to repair it moves planes against the target's shape. One issue (Kind::Embedding,
/// `vertex` a corner of the loop, `related` the neighbour chart of each of the loop's polycube
/// edges in the loop's order, so a chart the loop meets twice appears twice) per loop;
/// with `describe`, the reason lists the loop's edges as neighbour (label) and the turn at its
/// end corner (L, R); `totalError` (if given) receives the sum over the loops of |turning -
/// required|. Uses only the labels, the plane groups and the target's dihedral signs.
std::vector<ChartIssue> votedTurningIssues(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<double>& target, bool describe = false, int* totalError = nullptr);

/// computeEmbedding, then, where P0 is not valid and the labeling has sides facing each other on
/// one plane, repairFacingSides (its labeling is kept if it embeds with fewer flips; the moves
/// below then never add such sides), then labeling moves while P0 has flipped triangles: a chart that comes
/// out inside out (most of its triangles flip) takes a neighbour's label and searchLabeling
/// repairs the rest; where at most 60 triangles flip, one move of a kind at every flipped spot
/// at once (at a corner, the triangle across one of its edges takes its label; the flipped
/// triangle and its chart's triangles within 0-1 rings take a neighbouring label; the
/// neighbours within 1-2 rings take its label), then such moves one spot at a time. Only moves
/// that keep the labeling valid are embedded; the first that lowers the number of flips is
/// kept. Where the one-spot moves find nothing, the ones that would break the labeling are
/// tried once more, each repaired by a short searchLabeling (counted as an embedding). It stops
/// when P0 is valid, when no move helps, after four embeddings in a row without
/// progress, or after `maximumEmbeddings` embeddings (at most 2e5 / triangles, at least 4).
/// Then, where the embedding reports corners at which a chart has a single triangle and turns
/// through 270 degrees, up to three rounds: each such chart takes the triangle's two fan
/// neighbours, the search (with these corners counted, singleTriangleCornerIssues) repairs the
/// labeling, singles put back are grown again; kept while it embeds with fewer flips. The
/// result's `labels` is the labeling it embeds; where P0 is not valid, its issues include the
/// facing sides left.
PolycubeResult embedWithRelabeling(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& target, const PolycubeParams& params, int maximumEmbeddings = 20,
  const ProgressFunction& progress = nullptr);

/// The whole map: labeling (unless `userLabels` is given, used as is), the other phases, the
/// retries with other settings and the cube fallback (genus 0) where no map is valid.
///
/// The automatic map's search (labelings, their repairs and local search, the embeddings
/// with the relabelings, the retries and the cube fallback) runs under a work budget of
/// params.workPerTriangle units per triangle, counting at least workMinimumTriangles
/// (PolycubeWork.h): the shape-following labelings get three quarters of it where a cube can
/// follow (genus 0), all of it otherwise, and the cube fallback what is left. Where the budget
/// is spent, the best map found until then is returned with `budgetSpent` set (valid if it is
/// a bijection, else with an issue that says the search stopped at the budget). The count is
/// deterministic, so the result is the same on every run. The distortion reduction of the map
/// returned is bounded by its iteration count and is not charged; neither is the embedding of
/// a given labeling.
PolycubeResult computePolycube(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const PolycubeParams& params, const std::vector<int>* userLabels = nullptr,
  const ProgressFunction& progress = nullptr);

/// Check P0 (`coords`) against the labeling: counts of triangles off their chart plane (by
/// more than 1e-9 of the size of P0) and of flipped or degenerate triangles.
void checkPolycube(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& coords, std::int64_t& offPlane, std::int64_t& flipped,
  std::vector<std::int64_t>* flippedList = nullptr);
}

#endif
