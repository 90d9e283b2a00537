// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShellGeometricTexture
 * @brief   maps geometry placed in the domain shell P into the shell M (a shell map)
 *
 * vtkShellGeometricTexture is the geometric texture (shell map) of Han, Xia and He 2011
 * (Fig. 10): polydata placed in the domain shell P (between P0 and P1 of vtkShellDomainMap's
 * embedding, X = p0 + s h f n(p0)) is carried into M's shell by the inverse map, so that a
 * pattern laid out once on the simple domain (a layer of small spheres, a relief) follows the
 * shape of M. Triangles are first split until no edge is longer than MaximumEdgeLength
 * (vtkAdaptiveSubdivisionFilter), so that their images bend with the shell instead of cutting
 * across it.
 *
 * Inputs:
 * - port 0: a vtkPolyData placed in P (for instance spheres whose centres are p0 + s h f n at
 *   levels f in (0, 1)); its point data (scalar fields) is carried along.
 * - port 1 (required): the reference mesh, a vtkDataSet of tetrahedra or hexahedra with point
 *   data DomainCoordinates and HarmonicField (the hex mesh of vtkHexShellMesher).
 *
 * Output: a vtkPolyData: the input (split), each point moved to its image in M, with point data
 * `DomainCoordinates` and `HarmonicField` (the point's place in the domain shell: its level f
 * is its depth in M's shell), field data as vtkShellDomainMap's.
 *
 * @warning A point outside P is an error naming how many and the first: place the geometry
 * between P0 and P1 with the same DomainThickness as the reference gives.
 *
 * @sa vtkShellDomainMap vtkShellSolidTexture
 */
#ifndef vtkShellGeometricTexture_h
#define vtkShellGeometricTexture_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkDataSet;

class HEXSHELLFILTERS_EXPORT vtkShellGeometricTexture : public vtkPolyDataAlgorithm
{
public:
  static vtkShellGeometricTexture* New();
  vtkTypeMacro(vtkShellGeometricTexture, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The thickness h of P, a fraction of the diagonal of the reference's DomainCoordinates'
   * bounding box, in [0, 1]; 0 = automatic (vtkShellDomainMap's DomainThickness). Default: 0.
   */
  vtkSetClampMacro(DomainThickness, double, 0.0, 1.0);
  vtkGetMacro(DomainThickness, double);
  ///@}

  ///@{
  /**
   * How the level runs in P: 0 automatic, 1 outward, 2 inward (vtkShellDomainMap's
   * LevelDirection). Default: 0.
   */
  vtkSetClampMacro(LevelDirection, int, 0, 2);
  vtkGetMacro(LevelDirection, int);
  ///@}

  ///@{
  /**
   * Longest edge of the input's triangles before the map, a fraction of the diagonal of the
   * reference's DomainCoordinates' bounding box, in [0, 1]; 0 = no splitting. Default: 0.01.
   */
  vtkSetClampMacro(MaximumEdgeLength, double, 0.0, 1.0);
  vtkGetMacro(MaximumEdgeLength, double);
  ///@}

  /// The reference mesh (port 1).
  void SetReferenceData(vtkDataSet* reference);
  void SetReferenceConnection(vtkAlgorithmOutput* output);

protected:
  vtkShellGeometricTexture();
  ~vtkShellGeometricTexture() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double DomainThickness = 0.0;
  int LevelDirection = 0;
  double MaximumEdgeLength = 0.01;

private:
  vtkShellGeometricTexture(const vtkShellGeometricTexture&) = delete;
  void operator=(const vtkShellGeometricTexture&) = delete;
};

#endif
