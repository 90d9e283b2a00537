// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHexShellMeshWriter
 * @brief   writes a hex shell mesh as .vtu, Abaqus/CalculiX .inp or Exodus II, never partially
 *
 * vtkHexShellMeshWriter writes the output of vtkShellHexSweep / vtkHexShellMesher for a
 * finite-element code. The format follows `FileFormat`, by default the file name's extension:
 * - `.vtu`: VTK XML unstructured grid (vtkXMLUnstructuredGridWriter, zlib-compressed), all
 *   arrays kept;
 * - `.inp`: Abaqus / CalculiX input deck: `*NODE`, `*ELEMENT, TYPE=C3D8` (VTK_HEXAHEDRON node
 *   order is the C3D8 order), `*ELSET` LAYER1..LAYERL (from cell data `Layer`), node sets `M0`
 *   and `M1`, element sets `M0_ELEMENTS` / `M1_ELEMENTS` and element surfaces `M0_SURFACE`
 *   (face S1 of the layer-0 hexes, on M0) and `M1_SURFACE` (face S2 of the last layer's hexes)
 *   on which loads and supports are put (see common/HexMeshExport.h);
 * - `.exo`, `.e`, `.ex2`: Exodus II through vtkExodusIIWriter (one element block HEX8, point
 *   and cell arrays as nodal and element variables).
 *
 * Input: a vtkUnstructuredGrid. For `.inp` every cell must be a VTK_HEXAHEDRON; `Layer` (int
 * cell data, 0 at M0) is optional (without it, one layer: M0/M1 sets are then the bottom/top
 * faces of every hex).
 *
 * The file is written to a temporary file in the target's folder and renamed when complete,
 * so a failed write never leaves a partial (or truncated previous) output file. Write()
 * returns 1 on success, 0 on failure with a vtkErrorMacro naming the reason.
 *
 * @sa vtkShellHexSweep vtkHexShellMesher vtkExodusIIWriter
 */
#ifndef vtkHexShellMeshWriter_h
#define vtkHexShellMeshWriter_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkWriter.h"

class vtkUnstructuredGrid;

class HEXSHELLFILTERS_EXPORT vtkHexShellMeshWriter : public vtkWriter
{
public:
  static vtkHexShellMeshWriter* New();
  vtkTypeMacro(vtkHexShellMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum class Format : int
  {
    Automatic = 0,
    VTU = 1,
    Abaqus = 2,
    Exodus = 3
  };

  ///@{
  /**
   * Output file name. Default: none (Write() fails with an error).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * File format: 0 Automatic (from the extension: .vtu, .inp, .exo/.e/.ex2), 1 VTU, 2 Abaqus
   * .inp, 3 Exodus II. Default: 0 (Automatic).
   */
  vtkSetClampMacro(FileFormat, int, 0, 3);
  vtkGetMacro(FileFormat, int);
  void SetFileFormat(Format f) { this->SetFileFormat(static_cast<int>(f)); }
  void SetFileFormatToAutomatic() { this->SetFileFormat(Format::Automatic); }
  void SetFileFormatToVTU() { this->SetFileFormat(Format::VTU); }
  void SetFileFormatToAbaqus() { this->SetFileFormat(Format::Abaqus); }
  void SetFileFormatToExodus() { this->SetFileFormat(Format::Exodus); }
  ///@}

  /// The format that FileFormat and FileName select (never Automatic; VTU if unknown).
  int GetResolvedFileFormat();

  vtkUnstructuredGrid* GetInput();

protected:
  vtkHexShellMeshWriter() = default;
  ~vtkHexShellMeshWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  int FileFormat = 0;

private:
  vtkHexShellMeshWriter(const vtkHexShellMeshWriter&) = delete;
  void operator=(const vtkHexShellMeshWriter&) = delete;
};

#endif
