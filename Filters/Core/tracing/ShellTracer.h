// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Step 4, the integral curves of the gradient of a harmonic field f on a tetrahedral shell
 * mesh, in plain C++ (no VTK): the core of vtkShellStreamTracer and of the hex sweep (step 7).
 *
 * Build once from flat arrays (points 3n doubles, tets 4m int64, f n doubles, the vertex
 * gradient 3n, the per-tet gradient 3m, ShellBoundary n ints); build() copies them (renumbered
 * internally along a Morton curve for memory locality; every id in the API is the caller's),
 * computes the tet-face adjacency and the vertex -> tet incidence. After that every query is
 * const and thread-safe (call trace() / levelPoints() from any number of threads).
 *
 * Point location walks across tet faces from the current tet; it never searches globally. A
 * query therefore needs a start hint: a tet that contains (or is near) the start point, a mesh
 * vertex, or a boundary triangle given by its three vertex ids (a triangle of M0).
 *
 * Integrators (TraceParams::integrator):
 *  - ConstantPerTet (0), the traditional method: the gradient is constant in each tet, so the
 *    curve is followed exactly, tet by tet, to the exit face along the tet's gradient. Where the
 *    piecewise-constant field has no transversal continuation (the next tet's gradient points
 *    back through the face just crossed, or the exit is degenerate), one Euler step along the
 *    interpolated gradient bridges it. One tet crossing counts as one step.
 *  - Euler (1), the paper's Algorithm 3: steps of length h along the normalized gradient
 *    interpolated barycentrically from the vertex gradients.
 *  - RK4 (2): classical fourth-order Runge-Kutta on the same normalized interpolated field.
 * For 1 and 2, h = stepLength * (mean edge length of the current tet). Each step's straight
 * segment is walked through the tets it crosses, so a curve that leaves the mesh ends exactly
 * at the crossing point on the boundary face (computed from the face's barycentric
 * coordinates, so it lies on the face to rounding error).
 *
 * Seeds on M0 and creases: f rises along a gradient curve, so a curve from M0 never comes back
 * to it; but at a crease of M0 the averaged vertex gradient can point out of the shell. A seed
 * at an M0 vertex whose gradient does not point into the chosen start tet takes its first step
 * along the gradient projected into that tet's cone at the vertex, and a step that runs into
 * an M0 face slides: it goes on from the crossing point with the step's direction turned into
 * the tet (at most 8 times per curve; after that the curve ends with reason 2).
 *
 * Stalled curves: the interpolated vertex gradients are averages of per-tet gradients, and where
 * the tets across a thin part of the shell are slivers they can have a sink or a cycle, where
 * a curve stops rising (Euler and RK4), or they can vanish. A curve whose step found no
 * direction, or whose last 50 steps of length h each raised f above its maximum so far by less
 * than 0.1 h |grad f| (a tet crossing of ConstantPerTet: not at all), goes on by the steepest
 * ascent of the P1 field itself: along its tet's gradient, or where two tets' gradients meet at
 * their common face along the face's tangential gradient, or along an edge to its higher end,
 * each to the end of that tet, face or edge. f then rises strictly at every step, so the curve
 * reaches M1 (or a point where every vertex of its face or edge is on M1, where f = 1 too)
 * unless it meets a point from which f rises in no direction (reason 5: a region where f is
 * constant, e.g. numerically zero where M1 does not reach that part of the shell). A sound
 * curve never stalls, so that its points do not depend on this fallback.
 *
 * Termination reasons (DESIGN.md): 1 reached M1, 2 reached M0, 3 left the mesh through a face
 * that is neither (or the start point is outside the mesh), 4 step limit, 5 stagnated (zero
 * gradient or no progress). A boundary face is M1 when its three vertices have ShellBoundary 1,
 * M0 when they have 0 (without a ShellBoundary array: f >= 1 - 1e-9, f <= 1e-9).
 *
 * levelPoints() gives, for a start point and sorted levels t_1 < ... < t_k, the points of the
 * curve where f = t_i. f along the curve is the P1 interpolant of the vertex values; the curve
 * is piecewise linear and every piece between two consecutive face crossings lies in one tet,
 * where f is linear, so interpolating between those points gives f = t_i exactly (up to
 * rounding). A level at f(start) gives the start point, level 1 the exit point on M1.
 */
#ifndef hexshell_ShellTracer_h
#define hexshell_ShellTracer_h

#include "common/Result.h"

#include <cstdint>
#include <vector>

namespace hexshell
{
/// Flat input arrays of ShellTracer::build (not owned; build() copies them).
struct TracerMesh
{
  const double* points = nullptr;         ///< 3 * numberOfPoints
  std::int64_t numberOfPoints = 0;
  const std::int64_t* tets = nullptr;     ///< 4 * numberOfTets point ids
  std::int64_t numberOfTets = 0;
  const double* field = nullptr;          ///< f, numberOfPoints values
  const double* vertexGradient = nullptr; ///< 3 * numberOfPoints
  const double* cellGradient = nullptr;   ///< 3 * numberOfTets; nullptr: computed from f (P1)
  const int* boundary = nullptr;          ///< ShellBoundary per point (0, 1, -1); may be nullptr
};

enum class TracerIntegrator
{
  ConstantPerTet = 0,
  Euler = 1,
  RK4 = 2
};

/// DESIGN.md codes of ReasonForTermination.
enum class Termination
{
  None = 0, ///< not traced (invalid query)
  ReachedM1 = 1,
  ReachedM0 = 2,
  LeftMesh = 3,
  StepLimit = 4,
  Stagnated = 5
};

struct TraceParams
{
  TracerIntegrator integrator = TracerIntegrator::RK4;
  /// Step length as a fraction of the mean edge length of the current tet (Euler and RK4, and
  /// the bridging Euler steps of ConstantPerTet); > 0. Default 0.2, the filters' StepLength.
  double stepLength = 0.2;
  /// Steps (ConstantPerTet: tet crossings) after which a curve stops with StepLimit.
  int maximumNumberOfSteps = 2000;
};

/// Where a query starts from. Location walks from the hinted tet(s); no global search.
struct StartHint
{
  enum class Kind
  {
    None,     ///< no hint: the point counts as outside the mesh (reason 3)
    Tet,      ///< ids[0] = a tet containing the point or near it
    Vertex,   ///< ids[0] = a mesh vertex at (or next to) the point
    Triangle  ///< ids[0..2] = vertex ids of a boundary triangle containing the point
  };
  Kind kind = Kind::None;
  std::int64_t ids[3] = { -1, -1, -1 };

  static StartHint tet(std::int64_t t) { return { Kind::Tet, { t, -1, -1 } }; }
  static StartHint vertex(std::int64_t v) { return { Kind::Vertex, { v, -1, -1 } }; }
  static StartHint triangle(std::int64_t a, std::int64_t b, std::int64_t c)
  {
    return { Kind::Triangle, { a, b, c } };
  }
};

/// A traced curve: its points (3 per point) and f at each, the reason it ended, where it ended.
struct TracedCurve : Result
{
  std::vector<double> points;
  std::vector<double> field;
  Termination reason = Termination::None;
  int numberOfSteps = 0;
  std::int64_t endTet = -1; ///< tet of the last point
  /// Local face (opposite vertex endFace) crossed when leaving; else -1 (also where a stalled
  /// curve ends at f = 1 on an edge or face through the shell between M1 points).
  int endFace = -1;
};

enum class LevelStatus
{
  Ok = 0,         ///< the point where f = level
  BelowStart = 1, ///< level < f(start): the start point is given
  NotReached = 2  ///< the curve ended (reason != 1) before f reached the level: its end point
};

/// The answer of levelPoints: one point (3 doubles) and one status per level.
struct LevelPointsResult : Result
{
  std::vector<double> points;
  std::vector<LevelStatus> levelStatus;
  Termination reason = Termination::None; ///< how the curve ended (or None if it was not needed)
};

/// A located point: its tet and barycentric coordinates in it.
struct TetLocation
{
  std::int64_t tet = -1;
  double bary[4] = { 0, 0, 0, 0 };
  bool inside = false; ///< all barycentrics >= -tolerance
};

class ShellTracer
{
public:
  /// Copy the mesh, check it, build the adjacency. Not thread-safe; call once before queries.
  Result build(const TracerMesh& mesh);
  bool isBuilt() const { return built_; }

  std::int64_t numberOfPoints() const { return static_cast<std::int64_t>(field_.size()); }
  std::int64_t numberOfTets() const { return static_cast<std::int64_t>(tets_.size() / 4); }
  /// Tet across local face i (opposite vertex i) of tet t, or -1 on the boundary.
  std::int64_t neighbor(std::int64_t t, int i) const;
  /// 1 = M1, 2 = M0, 3 = other boundary face, 0 = interior face (the Termination codes).
  int faceKind(std::int64_t t, int i) const;
  /// The three point ids of local face i of tet t (ordered as in the tet).
  void faceVertices(std::int64_t t, int i, std::int64_t ids[3]) const;
  /// Number of boundary faces of each kind: [0] unused, [1] M1, [2] M0, [3] other.
  const std::int64_t* boundaryFaceCounts() const { return boundaryFaceCounts_; }

  /// Locate p starting from the hint (walk across faces). For a Vertex hint at the vertex
  /// itself, the incident tet into which `direction` points (if given) is chosen.
  TetLocation locate(const double p[3], const StartHint& hint, const double* direction = nullptr) const;

  /// Trace the curve of grad f from `start`.
  TracedCurve trace(const double start[3], const StartHint& hint, const TraceParams& params = TraceParams()) const;

  /// The points of the curve from `start` where f equals each of `levels` (sorted ascending,
  /// normally in [0, 1]). Stops tracing once the highest level is passed.
  LevelPointsResult levelPoints(const double start[3], const StartHint& hint, const std::vector<double>& levels,
    const TraceParams& params = TraceParams()) const;

  /// Same, writing k points to out (3k doubles) and k statuses; returns how the curve ended
  /// (None when the query is invalid, e.g. not built). Allocation-free apart from the walk.
  Termination levelPoints(const double start[3], const StartHint& hint, const double* levels, int k, double* out,
    LevelStatus* status, const TraceParams& params = TraceParams()) const;

  struct Impl; // the walker (private)

private:
  struct Builder; // the steps of build()
  int kindOf(std::int64_t internalTet, int i) const;
  StartHint toInternal(const StartHint& hint) const;

  bool built_ = false;
  std::vector<double> points_;
  std::vector<std::int64_t> tets_;
  std::vector<std::int64_t> neighbors_;
  std::vector<double> field_;
  std::vector<double> vertexGradient_;
  std::vector<double> cellGradient_;
  std::vector<signed char> boundary_; ///< 0, 1, -1 per point
  /// Per point x, y, z, gx, gy, gz, f, 0: what a step reads of a vertex, in one cache line.
  std::vector<double> vertexData_;
  std::vector<float> tetScale_; ///< per tet: its mean edge length and |per-tet gradient|, side by side
  /// Internal (spatially sorted) <-> caller's ids of points and tets.
  std::vector<std::int64_t> vertexToExternal_, vertexToInternal_, tetToExternal_, tetToInternal_;
  std::vector<std::int64_t> vertexTetOffsets_;
  std::vector<std::int64_t> vertexTets_;
  std::int64_t boundaryFaceCounts_[4] = { 0, 0, 0, 0 };
  friend struct Impl;
};
}

#endif
