// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHexShellMeshWriter
 * @brief   writes a hex shell mesh as .vtu, Abaqus/CalculiX .inp, Gmsh .msh or Exodus II,
 *          never partially
 *
 * vtkHexShellMeshWriter writes the output of vtkShellHexSweep / vtkHexShellMesher for a
 * finite-element code. The format follows `FileFormat`, by default the file name's extension:
 * - `.vtu`: VTK XML unstructured grid (vtkXMLUnstructuredGridWriter, zlib-compressed), all
 *   arrays kept;
 * - `.inp`: Abaqus / CalculiX input deck: `*NODE`, `*ELEMENT, TYPE=C3D8` (VTK_HEXAHEDRON node
 *   order is the C3D8 order), `*ELSET` LAYER1..LAYERL (from cell data `Layer`), node sets `M0`
 *   and `M1`, element sets `M0_ELEMENTS` / `M1_ELEMENTS` and element surfaces `M0_SURFACE`
 *   (face S1 of the layer-0 hexes, on M0) and `M1_SURFACE` (face S2 of the last layer's hexes)
 *   on which loads and supports are put (see common/HexMeshExport.h); coordinates with 13
 *   significant digits, every field and line within what CalculiX and Abaqus read;
 * - `.msh`: Gmsh ASCII mesh, format 4.1 or 2.2 (`GmshFormat`): the hexes, the M0 and M1 quads,
 *   physical groups `LAYER1`..`LAYERL` (3D) and `M0`, `M1` (2D), full double precision (see
 *   common/HexMeshExport.h), for Gmsh-based codes (Elmer, FEniCS through meshio, Code_Aster);
 * - `.exo`, `.e`, `.ex2`: Exodus II through vtkExodusIIWriter (one element block HEX8, point
 *   and cell arrays as nodal and element variables).
 *
 * Input: a vtkUnstructuredGrid. For `.inp` and `.msh` every cell must be a VTK_HEXAHEDRON;
 * `Layer` (int cell data, 0 at M0) is optional (without it, one layer: M0/M1 sets are then the
 * bottom/top faces of every hex).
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
    Exodus = 3,
    Gmsh = 4
  };

  enum class MshFormat : int
  {
    Msh41 = 0,
    Msh22 = 1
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
   * File format: 0 Automatic (from the extension: .vtu, .inp, .msh, .exo/.e/.ex2), 1 VTU,
   * 2 Abaqus .inp, 3 Exodus II, 4 Gmsh .msh. Default: 0 (Automatic).
   */
  vtkSetClampMacro(FileFormat, int, 0, 4);
  vtkGetMacro(FileFormat, int);
  void SetFileFormat(Format f) { this->SetFileFormat(static_cast<int>(f)); }
  void SetFileFormatToAutomatic() { this->SetFileFormat(Format::Automatic); }
  void SetFileFormatToVTU() { this->SetFileFormat(Format::VTU); }
  void SetFileFormatToAbaqus() { this->SetFileFormat(Format::Abaqus); }
  void SetFileFormatToExodus() { this->SetFileFormat(Format::Exodus); }
  void SetFileFormatToGmsh() { this->SetFileFormat(Format::Gmsh); }
  ///@}

  ///@{
  /**
   * Version of a Gmsh .msh file: 0 format 4.1 (Gmsh 4's own), 1 format 2.2 (for readers that
   * take only the legacy format). Default: 0 (4.1). Other formats ignore it.
   */
  vtkSetClampMacro(GmshFormat, int, 0, 1);
  vtkGetMacro(GmshFormat, int);
  void SetGmshFormatTo41() { this->SetGmshFormat(static_cast<int>(MshFormat::Msh41)); }
  void SetGmshFormatTo22() { this->SetGmshFormat(static_cast<int>(MshFormat::Msh22)); }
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
  int GmshFormat = 0;

private:
  vtkHexShellMeshWriter(const vtkHexShellMeshWriter&) = delete;
  void operator=(const vtkHexShellMeshWriter&) = delete;
};

#endif
