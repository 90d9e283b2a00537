// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Quad mesh of any closed triangle surface M0, without a polycube map (the fallback where no
 * valid map exists), in plain C++.
 *
 * 1. Triangles are paired across shared edges into quads (a, b, c, d) where the quad's worst
 *    corner scaled Jacobian (around the two triangles' mean normal) is at least `pairQuality`
 *    and the two triangles are at most 30 degrees apart (pairQuality > 1: no pairs): greedily,
 *    best first, then along augmenting paths (Edmonds' blossom search within 8, then 24 rings
 *    of pairs around each unpaired triangle) that re-pair the triangles on the path so that
 *    two more are paired: a maximum matching of these pairs wherever such a path exists there.
 *    Each unpaired triangle costs a vertex of valence 3 (its centroid) and raises its corners'
 *    valence. No pair or path leaves a vertex of M0 with fewer than 3 quads around it. Ties are
 *    broken by triangle id: the filters give M0 in an order that does not depend on the file's.
 * 2. A pair is split into 2k x 2k quads: the grid of the unit square mapped affinely onto each
 *    of its two triangles (the diagonal onto their shared edge). Each unpaired triangle is split
 *    into three quads, one per corner (the corner, the midpoints of its two edges and the
 *    centroid, wound like the triangle), each into k x k.
 * 3. The result is checked like polycubeQuadMesh's: closed, manifold, oriented, M0's Euler
 *    characteristic.
 *
 * Every vertex lies on M0 (in its triangle), and every quad of an unpaired triangle is planar.
 * Vertices on a triangle edge are shared by the faces on both sides (identified by the edge and
 * the position along it, never by coordinates). Valence: a vertex of M0 has one quad per pair
 * and per unpaired triangle around it, a centroid 3, every other vertex 4.
 */
#ifndef hexshell_TriangleSplit_h
#define hexshell_TriangleSplit_h

#include "quadmesh/PolycubeQuadMesh.h"

namespace hexshell
{
/// The split quad mesh of M0 (`m0`, `tris`), k >= 1 subdivisions (see above). Fields as
/// polycubeQuadMesh's: `polycube` is the vertex itself, `quadLabel` -1 (no chart), `quadChart`
/// 0, `vertexCharts` 0, `pairedTriangles` the triangles paired into quads. Fails
/// (InvalidInput) on k < 1 or a triangle with an out-of-range point id, (Failed) where the
/// triangles are not a closed oriented manifold.
PolycubeQuadResult triangleSplitQuadMesh(const std::vector<double>& m0,
  const std::vector<Triangle>& tris, int k, double pairQuality = 0.5);
}

#endif
