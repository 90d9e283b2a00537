// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Export of a layered hex shell mesh to finite-element input decks, in plain C++ (no VTK):
 * the Abaqus / CalculiX `.inp` format, Gmsh's `.msh` (ASCII 4.1 or 2.2), and a helper that
 * makes any file write atomic (write to a temporary file next to the target, then rename), so
 * a failed export never leaves a partial output file behind.
 *
 * The `.inp` deck holds:
 *  - `*NODE` (ids from 1), `*ELEMENT, TYPE=C3D8, ELSET=SHELL` (ids from 1). The C3D8 node
 *    order is VTK's VTK_HEXAHEDRON order (nodes 1-4 one face, counter-clockwise seen from the
 *    opposite face 5-8), so a hex of positive VTK volume is a C3D8 of positive Jacobian.
 *  - one `*ELSET` per layer (`LAYER1` .. `LAYERL`),
 *  - the two boundary surfaces: node sets `M0` / `M1` (the nodes of the bottom faces of layer
 *    0 / the top faces of the last layer), element sets `M0_ELEMENTS` / `M1_ELEMENTS`, and
 *    element-based surfaces `*SURFACE, TYPE=ELEMENT, NAME=M0_SURFACE` (`M0_ELEMENTS, S1`, face
 *    1-2-3-4) and `M1_SURFACE` (`M1_ELEMENTS, S2`, face 5-8-7-6), on which loads
 *    (`*DSLOAD`) and supports (`*BOUNDARY`) can be put directly.
 * Its lines keep within what CalculiX and Abaqus read: coordinates in exponent form with 13
 * significant digits (at most 20 characters a field), at most 16 entries on a set's data line,
 * no line over 256 characters. The full double precision is in the .msh, .vtu and .exo files.
 *
 * The `.msh` file (ASCII, format 4.1 or 2.2) holds the same nodes (tags from 1, coordinates
 * with 17 significant digits) and hexes (type 5, tag = hex index + 1, VTK_HEXAHEDRON order,
 * which is Gmsh's), then the boundary quads (type 3, tags after the hexes), with physical
 * groups: one volume per layer, `LAYER1`..`LAYERL` (physical tags 1..L), and the surfaces `M0`
 * (tag L+1: the bottom faces of the first layer) and `M1` (tag L+2: the top faces of the last
 * layer), each quad oriented with its normal out of the shell. In 4.1 the nodes are one block
 * on volume entity 1; elementary entities are volumes 1..L and surfaces 1 (M0), 2 (M1).
 * The hex convention expected here is the one of vtkShellHexSweep: nodes 1-4 lie on the lower
 * level (toward M0), nodes 5-8 on the upper level.
 */
#ifndef hexshell_HexMeshExport_h
#define hexshell_HexMeshExport_h

#include "common/Result.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hexshell
{
/// A layered hex mesh as flat arrays (not owned).
struct HexMeshView
{
  const double* points = nullptr; ///< 3 * numberOfPoints
  std::int64_t numberOfPoints = 0;
  const std::int64_t* hexes = nullptr; ///< 8 * numberOfHexes point ids (VTK_HEXAHEDRON order)
  std::int64_t numberOfHexes = 0;
  const int* layer = nullptr; ///< layer per hex (0 = on M0); nullptr: one layer
};

/// Write the `.inp` deck described above to `path` (atomically). `heading` goes to *HEADING.
Result writeAbaqusInp(const std::string& path, const HexMeshView& mesh, const std::string& heading);

/// Gmsh's ASCII format versions that writeGmshMsh writes.
enum class GmshVersion
{
  V41, ///< 4.1, Gmsh 4's own (default of the writers)
  V22  ///< 2.2, for readers that take only the legacy format
};

/// Write the `.msh` file described above to `path` (atomically).
Result writeGmshMsh(const std::string& path, const HexMeshView& mesh, GmshVersion version);

/**
 * Run `write(temporaryPath)`, which must create the file and return Ok; on success rename the
 * temporary file to `path` (replacing it), on failure remove the temporary file and return
 * the failure. The temporary file lives in the folder of `path`, so the rename is atomic.
 */
Result writeAtomically(
  const std::string& path, const std::function<Result(const std::string&)>& write);
}

#endif
