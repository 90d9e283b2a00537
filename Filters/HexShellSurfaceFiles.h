// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Surface files read without trusting them (VTK-side helpers of vtkHexShellSurfaceReader, not
 * wrapped). A file from anywhere may carry counts that do not fit its size, indices outside
 * its vertex list, or numbers that are not finite; every such case is a `false` return with
 * `why` naming the file, the line (or byte offset) and the problem, before anything is
 * allocated from the count or indexed by the index. Memory grows only with what the file
 * actually holds.
 *
 * - readOBJ: Wavefront OBJ vertices (`v x y z [w | r g b [a]]`, the first three values) and
 *   faces (`f v`, `f v/vt`, `f v/vt/vn`, `f v//vn`; 1-based or negative, relative indices);
 *   texture coordinates, normals, groups, materials, `l` and `p` lines are skipped. Points are
 *   the precision VTK's OBJ reader gives: double, or single where a face's texture or normal
 *   index differs from its vertex index (VTK's reader splits the vertices then).
 * - readSTL: binary STL (its triangle count checked against the file's size) and ASCII STL
 *   (`solid ... facet ... outer loop / vertex x y z ... endloop`), each triangle's corners as
 *   separate single-precision points, as VTK's STL reader gives them without merging.
 * - checkPLY: walks a PLY file's header and every element of its body (ASCII or binary, either
 *   byte order) and checks that each count and list length fits the bytes or numbers left and
 *   that each face names vertices the file has, so
 *   that VTK's PLY reader is given only files whose structure is sound.
 * - checkVTP, checkLegacyVTK: the counts that VTK's XML and legacy readers allocate from, checked
 *   against the file's size.
 * - readIsolated: VTK's readers, which trust their files, run in a child process.
 * - checkSurfaceData: what any reader produced: the cell arrays' offsets and connectivity
 *   consistent, every point id inside the point list, every coordinate finite and within
 *   +-1e100 (so that squared distances stay finite).
 */
#ifndef HexShellSurfaceFiles_h
#define HexShellSurfaceFiles_h

#include <functional>
#include <string>

class vtkPolyData;

namespace hexshell
{
/// Reads the OBJ file `path` into `out` (points and polygons).
bool readOBJ(const std::string& path, vtkPolyData* out, std::string& why);
/// Reads the STL file `path` into `out`; `note` says where a binary header's triangle count
/// disagreed with the file's size and the size was followed ("" otherwise).
bool readSTL(const std::string& path, vtkPolyData* out, std::string& note, std::string& why);
/// True if the PLY file `path` is structurally sound (see above).
bool checkPLY(const std::string& path, std::string& why);
/// True if the counts in the VTP file `path` (NumberOfPoints, ...Polys, ...Tuples) fit its
/// size, compressed data allowed for, and NumberOfComponents is in [1, 4096].
bool checkVTP(const std::string& path, std::string& why);
/// True if the counts of the legacy VTK file `path`'s sections (POINTS, POLYGONS, ...,
/// POINT_DATA, FIELD arrays) fit its size.
bool checkLegacyVTK(const std::string& path, std::string& why);
/// Runs `read` (which fills a vtkPolyData, or returns false with a message) in a child
/// process where the system has fork(), so that a reader that crashes, aborts or runs past
/// `seconds` of CPU time (or ten times that in wall time, waiting) gives an error naming `what`
/// instead of taking the program down or hanging; the points (their
/// precision kept), polygons and strips come back, checked by checkSurfaceData. Elsewhere it
/// calls `read` directly.
bool readIsolated(const std::function<bool(vtkPolyData*, std::string&)>& read, vtkPolyData* out,
  const std::string& what, double seconds, std::string& why);
/// True if `pd`'s cells and points can be traversed safely; `what` names the input.
bool checkSurfaceData(vtkPolyData* pd, const std::string& what, std::string& why);
}

#endif
