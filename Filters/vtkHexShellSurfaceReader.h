// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHexShellSurfaceReader
 * @brief   reads a triangle surface from any of the formats that surface models come in
 *
 * vtkHexShellSurfaceReader picks a reader by the file's extension (case-insensitive):
 * `.stl` (binary or ASCII) and `.obj` (`f v/vt/vn`; groups, materials, texture coordinates
 * and normals are skipped) by its own parser (HexShellSurfaceFiles), which gives the points
 * VTK's readers give; `.ply` (vtkPLYReader, once the header's counts and every list length
 * are checked against the file), `.vtp` (vtkXMLPolyDataReader), `.vtk` (legacy polydata,
 * vtkPolyDataReader), `.off` (vtkOFFReader); VTK's PLY, XML and legacy readers trust their
 * files' counts and offsets, so they run in a child process where the system has fork() (a
 * crash inside them, or a read past 30 s, is an error). Whatever reader ran, its output is checked
 * before use: consistent cell arrays, every point id inside the point list, every coordinate
 * finite and within +-1e100. It then prepares the surface as every HexShell filter does
 * (HexShellData's prepareSurface): polygons and strips triangulated, exactly coincident points
 * merged (STL stores each triangle's corners separately, OBJ readers split vertices where
 * texture coordinates differ), and where the surface is still open, points within 1e-6 or
 * 1e-5 of the bounding-box diagonal if that closes it (with a warning); unused points,
 * vertices and lines dropped; points sorted by (x, y, z) and triangles by their point ids, so
 * that the same surface in any vertex order reads the same.
 *
 * Output: a vtkPolyData of triangles only, with the points and no point or cell arrays: what
 * the HexShell filters take as M0; field data `MergedPoints`, `TriangulatedPolygons`
 * (vtkIdType) and `MergeTolerance` (double, model units, 0 for exact merging only). No repair
 * is made: an open or non-manifold surface stays so, for the filters to report.
 *
 * @warning An unknown extension, a missing file, a file that yields no triangle, and a corrupt
 * file (a count that the file cannot hold, an index out of range, a number that is not
 * finite, memory that cannot be had) are errors that name the file and, where it applies, the
 * line, with an empty output; the reader never crashes on a file's content.
 *
 * @sa vtkOFFReader vtkOffsetShell
 */
#ifndef vtkHexShellSurfaceReader_h
#define vtkHexShellSurfaceReader_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class HEXSHELLFILTERS_EXPORT vtkHexShellSurfaceReader : public vtkPolyDataAlgorithm
{
public:
  static vtkHexShellSurfaceReader* New();
  vtkTypeMacro(vtkHexShellSurfaceReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Path of the surface file. Default: none (nullptr), which is an error at update.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * True if the extension is one this reader handles (.stl .obj .ply .vtp .vtk .off).
   */
  static bool IsSupportedExtension(const char* fileName);

protected:
  vtkHexShellSurfaceReader();
  ~vtkHexShellSurfaceReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  // Reads FileName into `output`, prepared; false with `why` on any failure.
  bool ReadAndPrepare(vtkPolyData* output, std::string& why);
  // Reads FileName (extension `ext`, not .obj or .stl) with VTK's reader into `raw`.
  bool ReadWithVTK(const std::string& ext, vtkPolyData* raw, std::string& why);

  vtkHexShellSurfaceReader(const vtkHexShellSurfaceReader&) = delete;
  void operator=(const vtkHexShellSurfaceReader&) = delete;
};

#endif
