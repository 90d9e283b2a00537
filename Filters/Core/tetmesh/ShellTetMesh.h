// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Tetrahedral mesh of the region between two nested closed triangle surfaces (a shell), with
 * TetGen 1.5, in plain C++ (no VTK).
 *
 * meshShell() takes the points and triangles of both boundaries, each triangle labelled 0 (M0)
 * or 1 (M1), and returns the tets that fill only the shell: the cavity inside the inner surface
 * and the outside of the outer one are removed, whichever of M0 and M1 is the inner one.
 *
 * Algorithm.
 *  1. A constrained Delaunay tetrahedralization of the two surfaces (TetGen -pY, no
 *     refinement). Its tets are split into face-connected regions, never crossing an input
 *     triangle. The region whose boundary holds triangles of both surfaces is the shell; every
 *     other region is a cavity, and the centroid of its largest tet becomes a TetGen hole point
 *     (a point strictly inside the cavity, found without assuming convexity or genus).
 *  2. The quality mesh: TetGen -pq<ratio>a<volume>o/150 (and -Y to keep the boundary triangles),
 *     with the hole points; the given interior points are isolated vertices of the input PLC
 *     (so they enter the initial Delaunay tetrahedralization, before the boundary is
 *     recovered; TetGen's -i inserts them later and its point location fails an assertion in
 *     a carved mesh). Interior points that fall outside the shell are dropped. If TetGen fails
 *     with the interior points, the shell is meshed without them (seedFailure says why).
 *     Then the flat tets (6 V / h^3 under 1e-8: TetGen's slivers of four nearly coplanar points
 *     on a flat stretch of a kept boundary) are re-triangulated with a few neighbours as the
 *     cone from one new interior point (FlatTets.h), before the splits below would make flat
 *     children of them; the boundary faces stay the input's.
 *  3. A tet whose four vertices lie on one boundary has a zero harmonic gradient and stops the
 *     integral curves that enter it. For each, an interior face whose other tet has its far
 *     vertex off that boundary is split at its centroid (both tets become three), so the new
 *     point is a neighbour of a vertex with another f and no new tet is flat in f; the mesh
 *     stays conforming and every volume positive, and no TetGen call is needed. (A split at
 *     the tet's own centroid would not do: a point joined only to corners with f = 0 gets
 *     f = 0.) Tets surrounded by same-boundary tets are split in later passes. Where such
 *     tets lie more than 64 tets (face to face) from any tet with a vertex off their boundary,
 *     the other boundary does not reach that part of the shell (a blade thinner than the shell
 *     with no M1 inside it): the call fails there at once, naming the place and the distance
 *     to the other boundary.
 *  4. A tet made of three vertices of M0 and one of M1 (a big M0 triangle under an M1 vertex,
 *     whose circumsphere the seeds miss) is split at its centroid into four: the integral
 *     curve from inside any triangle of M0 then crosses at least three tets (the tet on the
 *     triangle has an interior vertex, and no tet with a face on M0 and an interior vertex has
 *     a face on M1).
 *  5. The curve from a vertex v of M0 starts in a tet T of v's star and leaves it through the
 *     face F opposite v. Where F lies on M1, or holds two M1 vertices p, q with the tet behind F
 *     having a face on M1, the curve crosses the shell in one or two tets. Such a T is split at
 *     the centroid of its face (v, p, q) (both tets on it become three), again until no tet is
 *     in that position; then the curve from v leaves T through a face with at most one M1
 *     vertex into a tet without a face on M1, and crosses a third tet. Only the tets whose cone
 *     at v comes within crossingFaceMaxAngle of v's normal are split (the curve leaves v close
 *     to its normal), so curves from M0's vertices that leave further off the normal are not
 *     covered: the guarantee holds for those within the angle only.
 *  6. An interior face whose three vertices lie on M1 (a tet bridging a valley of M1) has
 *     f = 1 all over it, a ridge of the field where integral curves end short of M1. Each is
 *     split at its centroid (an interior point, so f < 1 there); the curves then end on M1.
 *  Last, a tet flatter than 6 V / h^3 = 1e-10 (none where step 2's repair succeeded: a split
 *  keeps a third or a quarter of its parent's volume and no longer edges) is re-triangulated
 *  the same way; the tets that stay flatter than 1e-12 (where every cavity tried is itself
 *  too flat, e.g. a thin shell over long coplanar triangles) are counted in flatTetsLeft.
 *
 * Coarse CAD triangulations (long thin triangles, coplanar fans). Where TetGen's default
 * recovery of a kept boundary (-Y) fails, its two other Steiner-point algorithms (-Y/2, -Y/0)
 * are tried in turn; the boundary stays the input's. TetGen merges coplanar neighbouring
 * triangles and may triangulate them anew, so the regions of step 1 are bounded by TetGen's own
 * boundary faces as well as by the input triangles. The result always has boundary faces on
 * both M0 and M1, or the call fails with Status::Failed. Next to such triangles TetGen's
 * refinement (-q, -a) may not split them and rejects every point it tries, each after a cavity
 * search over many tets: with qualityCpuSeconds > 0 the quality mesh gets that much CPU time,
 * and where it runs out the shell is meshed again with the seeds but without -q, -a and -o
 * (qualityFallback says so). The limit is CPU time, not wall time, so a loaded machine does not
 * cut a run short; a much slower processor may fall back where a fast one does not.
 * estimateShellTetMesh() gives the expected tets and memory before any TetGen call.
 *
 * TetGen 1.5.0 aborts the process on some inputs (failed assertions). On POSIX systems every
 * TetGen call therefore runs in a forked child process that sends its mesh back through a
 * pipe; a crash of the child becomes a Status::Failed message instead of the end of the caller
 * (ParaView, a script); the child runs with the default signal actions and without output.
 * Set the environment variable HEXSHELL_TETGEN_IN_PROCESS to run TetGen
 * in-process (for debuggers).
 *
 * Point ids: the input points come first, in their order (point i of the output is point i of
 * the input); the interior points kept, TetGen's Steiner points, the points of the flat-tet
 * repairs, the face centroids of step 3, the tet centroids of step 4, the face centroids of
 * steps 5 and 6 and the points of the last repair follow. Tets are oriented positively in
 * VTK's convention ((p1-p0) x (p2-p0) . (p3-p0) > 0).
 */
#ifndef hexshell_ShellTetMesh_h
#define hexshell_ShellTetMesh_h

#include "common/Result.h"
#include "common/SurfaceCheck.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hexshell
{
struct ShellTetMeshParams
{
  /// Largest tet volume (TetGen -a); 0 = no volume bound.
  double maxVolume = 0.0;
  /// Largest radius-edge ratio (TetGen -q); must be >= 1.
  double radiusEdgeRatio = 1.5;
  /// Keep the input triangles exactly (TetGen -Y): no Steiner point on the boundary.
  bool preserveBoundary = true;
  /// Points (3 per point) added inside the shell to the quality mesh (step 2); points outside
  /// the shell are dropped. With a boundary kept exactly (-Y), TetGen rejects every refinement
  /// point that encroaches on a boundary triangle, so where the triangles are larger than the
  /// thickness only such seeds put vertices across the shell.
  std::vector<double> interiorPoints;
  /// Split every tet made of three vertices of M0 and one of M1 at its centroid (step 4).
  bool splitSpanningTets = true;
  /// Split the tets through which the curve from an M0 vertex could cross the shell in one or
  /// two tets (step 5).
  bool splitCrossingFaces = true;
  /// Step 5 only splits the tets whose cone at the M0 vertex comes within this angle
  /// (degrees) of the vertex's normal (area-weighted, either sense); >= 180 = all of them.
  double crossingFaceMaxAngle = 30.0;
  /// Split every interior face whose three vertices lie on M1 at its centroid (step 6).
  bool splitRidgeFaces = true;
  /// Dihedral angle (degrees) above which TetGen's optimisation pass works on a tet (TetGen
  /// -o/<angle>; TetGen's own default is 165); 0 = TetGen's default.
  double optimizeMaxDihedral = 150.0;
  /// CPU time (seconds) that the quality mesh of step 2 may take in TetGen; where it runs out,
  /// the shell is meshed again without the radius-edge, volume and optimisation switches (the
  /// constrained Delaunay mesh of the surfaces and the seeds; qualityFallback says so).
  /// 0 = no limit. Only where TetGen runs in a child process. Default: 0.
  double qualityCpuSeconds = 0.0;
};

struct ShellTetMeshResult : Result
{
  std::vector<double> points;       ///< 3 per point; the input points first, in order
  std::vector<std::int64_t> tets;   ///< 4 per tet, positively oriented
  std::vector<int> pointBoundary;   ///< per point: 0 on M0, 1 on M1, -1 interior
  std::int64_t initialSameBoundaryTets = 0; ///< same-boundary tets before step 3
  std::int64_t insertedPoints = 0;  ///< face centroids added in step 3 (one per split)
  /// flat tets re-triangulated (one new point each) before step 3 and after step 6
  std::int64_t flatTetsRepaired = 0;
  /// tets left flatter than 6 V / h^3 = 1e-12 (kFlatTetRatio), which no repair removed
  std::int64_t flatTetsLeft = 0;
  double flatTetWhere[3] = { 0.0, 0.0, 0.0 }; ///< the centroid of the first of those

  std::int64_t spanningTetsSplit = 0; ///< tets split at their centroid in step 4 (one point each)
  std::int64_t crossingFacesSplit = 0; ///< faces split at their centroid in step 5 (one point each)
  std::int64_t ridgeFacesSplit = 0; ///< interior faces on M1 split in step 6 (one point each)
  std::int64_t seedPoints = 0;      ///< interior points given to step 2
  std::int64_t seedPointsDropped = 0; ///< of those, the ones outside the shell (not in a tet)
  std::string seedFailure;          ///< why TetGen failed with the seeds (then meshed without)
  std::string qualityFallback;      ///< why step 2 was meshed without its quality bounds
  int holes = 0;                    ///< cavities removed
  std::string switches;             ///< the TetGen switches of step 2
};

/// Progress callback: fraction in [0, 1] and a phase label.
using ProgressFunction = std::function<void(double, const char*)>;

/**
 * Mesh the shell between the labelled triangles (label 0 = M0, 1 = M1) over `xyz`. Every point
 * of `xyz` must be a corner of at least one triangle, and no point may belong to both surfaces.
 * Fails with Status::InvalidInput for bad labels, unused or shared points, or non-nested
 * surfaces; with Status::Failed when TetGen fails (the message says why, e.g. a
 * self-intersection of the input).
 */
ShellTetMeshResult meshShell(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const std::vector<int>& labels, const ShellTetMeshParams& params,
  const ProgressFunction& progress = nullptr);

/// What a meshShell call is expected to make and need, before TetGen runs.
struct ShellTetMeshEstimate
{
  double shellVolume = 0.0; ///< |vol(M0) - vol(M1)|, from the labelled triangles (model units^3)
  std::int64_t points = 0;  ///< input points plus interior seeds
  std::int64_t tets = 0;    ///< expected tets: max(4 per point, shellVolume / maxVolume)
  std::int64_t bytes = 0;   ///< memory the tet mesh step adds to its process at its peak (bytes)
};

/// Bytes the tet mesh step adds per expected tet and per point (estimateShellTetMesh's model).
constexpr double kTetMeshBytesPerTet = 700.0;
constexpr double kTetMeshBytesPerPoint = 200.0;

/**
 * Estimate the tets and the memory of meshShell on this input: a thin shell's Delaunay mesh has
 * about 4 tets per vertex (the boundary points and the seeds), or about shellVolume / maxVolume
 * where that volume bound is the finer (maxVolume 0: none). The memory is the peak that
 * the step adds to a process: TetGen's mesh in its child process (whose resident size counts
 * the caller's pages it shares), or in the caller the arrays sent back, the result and the face
 * tables of the local splits: kTetMeshBytesPerTet per tet and kTetMeshBytesPerPoint per point.
 */
ShellTetMeshEstimate estimateShellTetMesh(const std::vector<double>& xyz,
  const std::vector<Triangle>& tris, const std::vector<int>& labels, double maxVolume,
  std::int64_t seedPoints);

/// The same model from counts alone, for a bound before the shell exists: `points` boundary
/// points and seeds, a shell of volume `shellVolume` (model units^3), the volume bound
/// `maxVolume` (0: none).
ShellTetMeshEstimate estimateShellTetMesh(
  std::int64_t points, double shellVolume, double maxVolume);

/// The machine's physical memory in bytes (0 where it cannot be read).
std::int64_t physicalMemoryBytes();

/// This process's resident memory now, in bytes (0 where it cannot be read: only Linux's
/// /proc/self/statm is read).
std::int64_t residentMemoryBytes();

/**
 * The memory a run may use, in bytes: the environment variable HEXSHELL_MEMORY_LIMIT where set
 * (a number of bytes, or with the suffix K, M or G: 1024-based; e.g. "512M"), else 80% of
 * physicalMemoryBytes(); 0 where neither is known (no limit). An unreadable
 * HEXSHELL_MEMORY_LIMIT is ignored.
 */
std::int64_t memoryLimitBytes();

/// "1.25 GB", "310 MB": bytes for a message (decimal units, 3 significant digits).
std::string formatBytes(double bytes);

/// Where a tet mesh step of estimate `e` would not fit: what it needs and why not.
struct TetMeshMemoryCheck
{
  bool fits = true;            ///< resident + e.bytes <= limit (always true with limit 0)
  double peakBytes = 0.0;      ///< resident + e.bytes: the process's expected peak (bytes)
  double edgeLength = 0.0;     ///< a tet edge length that would fit (0: none does, see points)
  std::int64_t points = 0;     ///< where no edge length fits: the most points that would
  std::string message;         ///< "" where it fits, else the estimate and the remedy
};

/**
 * Check the estimate `e` of a tet mesh step with the tet edge length `edgeLength` (the volume
 * bound of a regular tet of that edge, model units) against `limit` bytes, for a process that
 * holds `resident` bytes already. Where it does not fit, the message gives the estimate and a
 * remedy: a larger edge length (the one at which the estimate is 90% of what is left), or,
 * where the 4 tets per point alone pass the limit, a coarser surface with at most `points`
 * points. `what` names the step in the message (e.g. "The tet mesh of the shell").
 */
TetMeshMemoryCheck checkTetMeshMemory(const ShellTetMeshEstimate& e, double edgeLength,
  std::int64_t resident, std::int64_t limit, const std::string& what);

/// Number of tets whose four vertices carry the same boundary label (0 or 1).
std::int64_t countSameBoundaryTets(const std::vector<std::int64_t>& tets,
  const std::vector<int>& pointBoundary);
}

#endif
