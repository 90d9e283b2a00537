// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHexShellSurfaceReader
 * @brief   reads a triangle surface from any of the formats that surface models come in
 *
 * vtkHexShellSurfaceReader picks a VTK reader by the file's extension (case-insensitive):
 * `.stl` (binary or ASCII, vtkSTLReader), `.obj` (vtkOBJReader: `f v/vt/vn`, groups,
 * materials and smoothing lines are accepted, a missing material library is ignored), `.ply`
 * (vtkPLYReader), `.vtp` (vtkXMLPolyDataReader), `.vtk` (legacy polydata, vtkPolyDataReader),
 * `.off` (vtkOFFReader). It then triangulates the polygons and merges points with exactly equal
 * coordinates (STL stores each triangle's corners separately, OBJ readers split vertices where
 * texture coordinates differ), and drops unused points, vertices and lines.
 *
 * Output: a vtkPolyData of triangles only, with the points and no point or cell arrays: what
 * the HexShell filters take as M0. No repair is made: an open or non-manifold surface stays
 * so, for the filters to report.
 *
 * @warning An unknown extension, a missing file, or a file that yields no triangle is an
 * error with an empty output.
 *
 * @sa vtkOFFReader vtkOffsetShell
 */
#ifndef vtkHexShellSurfaceReader_h
#define vtkHexShellSurfaceReader_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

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
  vtkHexShellSurfaceReader(const vtkHexShellSurfaceReader&) = delete;
  void operator=(const vtkHexShellSurfaceReader&) = delete;
};

#endif
