// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The polycube map h: M0 -> P0 of a closed triangle surface, in plain C++ (no VTK).
 *
 * Labels: 0..5 = +X, -X, +Y, -Y, +Z, -Z (axis = label / 2, sign = + for even labels).
 * A chart is a connected set of triangles (across edges) with one label; a corner is a vertex
 * where three or more charts meet.
 *
 * The method (ours; the ingredients follow Gregson et al. 2011 and Livesu et al. 2013):
 *  1. deformation (optional): a few iterations of a Poisson solve that rotates each
 *     triangle toward its nearest axis direction (one factorisation, three solves per step);
 *  2. labeling: the nearest axis of the deformed normal, then iterated conditional modes on
 *     area * (1 - n.a) + compactness * edge length (never opposite labels side by side), then
 *     repairs: opposite labels, small charts, corners with more than three charts, chords
 *     (inner chart edges between two points of one polycube edge, which collapse on P0);
 *     where issues remain, a local search (searchLabeling) tries moves around each one and
 *     keeps the move that leaves the fewest issues, the cheapest in energy among equals;
 *  3. validation of the labeling: each chart of genus 0, every boundary loop with >= 4
 *     corners, corners of exactly three charts, no pinched chart, no opposite labels meeting,
 *     no polycube edge whose two end corners lie on one plane (charts of one axis that share
 *     a vertex share a plane; such an edge would have zero length), no two rectangular charts
 *     of one label between the same four planes in opposite cyclic orders (one of them would
 *     be mirrored: the smaller is merged into a neighbour);
 *  4. positions: per axis, one unknown per chart plane and per free vertex coordinate, a
 *     positive-weight least squares toward the (deformed) edge vectors; chart planes are then
 *     quantized to the lattice u Z (longest path over the plane orders) while every polycube
 *     edge keeps its direction (one order per pair of planes, voted by the convexity of the
 *     target along the edges between them, then reversed where that makes every chart polygon
 *     turn +4 quarter turns around its outer loop and -4 around each hole) and a length >= u,
 *     and parallel edges of one chart that face each other keep their order and stay apart
 *     (the most clearly separated first, skipping any that would close a cycle); a polygon
 *     that still turns wrongly, or a corner where a chart has one triangle and a 270-degree
 *     angle, is reported as an Embedding issue of its chart; the free coordinates are solved
 *     again; where triangles flip, the chart boundaries are re-placed (least squares made
 *     monotone along each edge, or arc length)
 *     and each chart's interior by least squares or a Tutte embedding, charts that still fold
 *     are untangled with a barrier (ChartUntangle.h, Garanzha et al. 2021), and each candidate
 *     by Gauss-Seidel moves of vertices into their kernels (2D in a chart, 1D along a
 *     polycube edge; a move never flips a triangle); flips left (at most 200) are untangled
 *     by the barrier again on patches of 2, 4, 8, 16 rings around them;
 *  4e. on the valid P0 that computePolycube returns, the distortion is lowered without
 *     changing the polycube: projected Newton on a mostly conformal energy from M0,
 *     chart-interior vertices in their planes, edge vertices along their edges, corners fixed,
 *     no step flipping a triangle, kept only if no mean or worst distortion rises (else tried
 *     again with a 5x, then 25x area weight); a map with a mean area distortion above 100
 *     (a cube that squeezes limbs) is first tried with squeezedAreaWeight and kept where its
 *     mean area distortion falls tenfold (PolycubeDistortion.h, reduceMapDistortion);
 *  5. check: every triangle on its chart's plane and of positive area seen along its label's
 *     outward axis.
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

/// Split a labeling into charts and check it (step 3).
ChartStructure analyzeCharts(const PolycubeMesh& mesh, const std::vector<int>& labels);

/// Sides of a chart that face each other on one plane: two polycube edges of chart C with
/// charts of one plane group (one plane on P0), one convex and one concave in `target` (so C
/// lies on opposite sides of that plane at them), overlapping along their common direction, or
/// both with one and the same chart N (they lie on one line, and C and N would both have to
/// cross it between them), overlapping or not.
/// Between them C would have zero width on P0 (its triangles there flip). One issue (Kind::Facing,
/// `related` = the two neighbour charts, `vertex` / `otherVertex` on either edge) per chart and
/// plane.
std::vector<ChartIssue> facingSideIssues(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<double>& target);

/// One round of chord repairs. A chord is an edge inside chart C whose two ends both touch one
/// neighbour chart N: it lies on the line where the planes of C and N meet, so the part of C
/// between it and the boundary collapses on P0. The triangle on that side (the one touching N
/// along more edges) takes N's label; triangles next to a changed one wait for the next round.
/// With `keepOppositeApart`, a change that would put opposite labels side by side is skipped.
/// Returns whether a label changed.
bool repairChords(const PolycubeMesh& mesh, const ChartStructure& cs, std::vector<int>& labels,
  bool keepOppositeApart);

/// Unit normal of triangle `t` in geometry x (zero for a degenerate triangle).
void triangleNormal(const std::vector<double>& x, const Triangle& t, double n[3]);

/// Length of the edge (v[i], v[i+1]) of triangle t of the mesh.
double meshEdgeLength(const PolycubeMesh& mesh, std::int64_t t, int i);

/// Cotangent of the angle opposite the edge (v[i], v[i+1]) of `tri` in geometry x (0 for a
/// degenerate angle).
double oppositeCotangent(const std::vector<double>& x, const Triangle& tri, int i);

/// Positive (clamped) cotangent weight of that edge: 0.5 cot, cot clamped to [0.1, 10].
double polycubeEdgeWeight(const std::vector<double>& x, const Triangle& tri, int i);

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
                                     ///< (step 4e, PolycubeDistortion.h; 0 = off)
  double distortionAreaWeight = 0.02;///< weight of the area term against the angles in step 4e
  double squeezedAreaWeight = 0.1;   ///< step 4e on a map with mean area distortion > 100: the
                                     ///< area weight tried first (0 = as any other map)
};

/// Everything the filter needs.
struct PolycubeResult : Result
{
  std::vector<int> labels;               ///< per triangle
  std::vector<double> deformed;          ///< 3 per point: the surface after step 1
  std::vector<double> coordinates;       ///< 3 per point: the position on P0
  ChartStructure charts;
  double latticeSpacing = 0.0;
  bool valid = false;                    ///< P0 is a valid polycube and h a bijection
  std::int64_t flippedTriangles = 0;
  std::int64_t offPlaneTriangles = 0;
  bool untangled = false;                ///< the first solve flipped triangles (step 4 re-placed them)
  double angleDistortionMean = 0, angleDistortionMax = 0;
  double areaDistortionMean = 0, areaDistortionMax = 0;
  double distortionEnergyBefore = 0;     ///< step 4e's energy per area at its start (1 = a
                                         ///< similarity keeping areas; 0 if 4e did not run)
  double distortionEnergyAfter = 0;      ///< and at its end
  int distortionIterations = 0;          ///< step 4e's Newton steps
  std::vector<ChartIssue> issues;        ///< labeling and embedding problems (empty if valid)
  std::string summary() const;           ///< issues as text, a line each (first 20)
};

using ProgressFunction = std::function<void(double, const char*)>;

/// Weight of the boundary length in the labeling energy (model length units):
/// 0.05 sqrt(area / 6) times the compactness.
double labelingBoundaryWeight(const PolycubeMesh& mesh, const PolycubeParams& params);

/// Automatic labeling (steps 1-2) of a built mesh.
std::vector<int> computeLabeling(const PolycubeMesh& mesh, const PolycubeParams& params,
  std::vector<double>& deformed, const ProgressFunction& progress = nullptr);

/// Triangles within `rings` vertex rings of the `seeds` (not the seeds themselves) for which
/// `allowed` holds, in breadth-first order; `mark` (one per triangle, all 0) is left all 0.
std::vector<std::int64_t> trianglesWithinRings(const PolycubeMesh& mesh,
  std::vector<std::int64_t> seeds, int rings, const std::function<bool(std::int64_t)>& allowed,
  std::vector<char>& mark);

/// Local search on a labeling whose repairs left issues (step 2b): around each issue, moves
/// that give a set of triangles one label (a vertex's k-ring or the part of it in one chart, a
/// whole chart, a chart grown into a neighbour by a few rings; for opposite labels side by
/// side, the band along their boundary taking a label of the third axes; for an edge with
/// both ends on one plane, either chart of the edge, or its triangles near the edge's ends,
/// taking the label of an end chart) are scored by the number of
/// issues of the result, then by the change of the labeling energy (fidelity to the normals of
/// `deformed` plus `ell` times the boundary length); the best move that lowers the number of
/// issues is applied, until none is left or no move helps. With `facingSides`, the issues of
/// facingSideIssues (in `deformed`) count too; with `reflexCorners`, those of
/// singleTriangleCornerIssues (a move that puts a single triangle back at such a corner is no
/// gain). Returns the number of moves made.
int searchLabeling(const PolycubeMesh& mesh, const std::vector<double>& deformed, double ell,
  std::vector<int>& labels, int maximumMoves, const ProgressFunction& progress = nullptr,
  bool facingSides = false,
  const std::vector<std::pair<std::int64_t, int>>& reflexCorners = {});

/// Corners (vertex, label) where a chart of that label turns through 270 degrees on P0: one
/// issue (Kind::Embedding, `vertex`, `chart`) for each that is still a corner and where a chart
/// of that label has a single triangle in the vertex's fan (a triangle cannot span 270
/// degrees: it flips).
std::vector<ChartIssue> singleTriangleCornerIssues(const PolycubeMesh& mesh,
  const ChartStructure& cs, const std::vector<std::pair<std::int64_t, int>>& corners);

/// Removes the sides facing each other on one plane (facingSideIssues in `deformed`) from a
/// valid labeling: searchLabeling counting them (its moves for them include a step: the
/// triangles of the plane's charts between the two edges' levels, tilted toward the chart's
/// direction, take its label), then chord repairs and the plain search for what that leaves.
/// The labels change only if the result is valid and has fewer such sides. Returns the number
/// of facing-side issues left.
std::size_t repairFacingSides(const PolycubeMesh& mesh, const std::vector<double>& deformed,
  double ell, std::vector<int>& labels);

/// The single-cube labeling of a genus-0 surface: conformalized mean-curvature flow to a
/// sphere, each triangle labelled by the cube face its direction points to, one chart per
/// label, chords removed. `target` receives the sphere (model area, centred on the model),
/// which the embedding follows; `roundness` (if given) the final spread (max-min)/max of the
/// sphere's radii.
std::vector<int> computeCubeLabeling(const PolycubeMesh& mesh, std::vector<double>& target,
  double* roundness = nullptr, const ProgressFunction& progress = nullptr);

/// Steps 3-5 for a given labeling; `target` (3 per point) is the geometry the positions follow
/// (the deformed surface, or the input).
PolycubeResult computeEmbedding(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& target, const PolycubeParams& params,
  const ProgressFunction& progress = nullptr);

/// Charts whose polygon turns wrongly under the plane orders that the convexity of `target`
/// votes for (each plane relation oriented as the polycube edges between its two planes say,
/// before computeEmbedding reverses any to repair the turning): a loop of a chart's boundary
/// that does not turn +4 quarter turns (outer loop) or -4 (hole), counting +1 at each left and
/// -1 at each right corner. Such a chart cannot be embedded without flips under the voted
/// orders, and reversing an order to repair it moves planes against the target's shape (blub:
/// charts 0, 2, 10 turn 12, 8, 8; the reversals fold the -Z chart). One issue (Kind::Embedding,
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

/// The whole map: labeling (unless `userLabels` is given, used as is), embedding, checks.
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
