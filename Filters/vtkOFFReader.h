// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOFFReader
 * @brief   reads Object File Format (.off) polygon meshes
 *
 * vtkOFFReader reads the Object File Format of Geomview and of most geometry-processing
 * datasets (AIM@SHAPE, Princeton shape benchmark): a header line `OFF` (also `COFF`, `NOFF`,
 * `CNOFF`, `STOFF`: the per-vertex extras are skipped), the counts of vertices, faces and edges,
 * the vertex coordinates, then one line per face `n i0 ... i(n-1)` with zero-based indices and
 * optional face colours (ignored). `#` starts a comment anywhere.
 *
 * Output: a vtkPolyData with the points and one polygon per face; no point or cell arrays.
 *
 * @warning A malformed file (a bad header, counts that the rest of the file cannot hold, too
 * few numbers, a coordinate that is not finite, an index out of range, a face with fewer than
 * three vertices) gives an error naming the line, and an empty output; nothing is allocated
 * from a count before it is checked against the file's content.
 * Binary OFF and the `4OFF`/`nOFF` dimension variants are rejected with an error.
 *
 * @sa vtkHexShellSurfaceReader
 */
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class vtkPolyData;

class HEXSHELLFILTERS_EXPORT vtkOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Path of the .off file to read. Default: none (nullptr), which is an error at update.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * True if the file starts with an OFF header (used by ParaView to pick the reader).
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkOFFReader();
  ~vtkOFFReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  // RequestData's work; 0 with an error on a malformed file.
  int ReadOFF(vtkPolyData* output);

  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;
};

#endif
