// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShellDomainMap
 * @brief   maps a point set between the shell M and its shelled parametric domain P
 *
 * vtkShellDomainMap applies the volumetric map of Han, Xia and He 2011 (section 3.3) between
 * the shell M and the domain shell P = P0 x [0, 1] (P0: the polycube, unit sphere or capped
 * cylinder of the quad-carrying boundary), embedded in space as
 * X = p0 + s h f n(p0) (domainmap/DomainShell.h): p0 a point's `DomainCoordinates`, f its
 * `HarmonicField` level, n P0's outward normal face by face (so that P1 is P0 offset by h), h
 * the DomainThickness, s = +1 (outward) or -1 (inward) as LevelDirection says.
 * - FORWARD (M -> P): a point with DomainCoordinates and HarmonicField goes to its place X; a
 *   tet mesh of the shell with HarmonicField and HarmonicGradient but no DomainCoordinates
 *   (vtkShellHarmonicField's output) gets them by its integral curves: each point's curve of
 *   grad f is followed to the reference's level-0 faces (level 1 where it has none on 0), and
 *   the foot takes the DomainCoordinates interpolated there (a point whose curve stalls is
 *   located instead); any other point without them is located in the reference mesh and gets
 *   the interpolation of the places of its cell's points (and the two arrays).
 * - INVERSE (P -> M): a point placed in P is located in P's image of the reference mesh (its
 *   points moved to their places, its cells kept) and gets the interpolation of the cell's
 *   points in M, and point data DomainCoordinates and HarmonicField.
 * On the reference mesh's cells the two are each other's inverse (trilinear on hexes, linear
 * on tets), so forward then inverse returns a point to where it was.
 *
 * Inputs:
 * - port 0: the vtkPointSet to map (its points are replaced; cells and data are kept).
 * - port 1 (optional for FORWARD when port 0 has the arrays; required for INVERSE, or for
 *   geometry without the arrays): the reference mesh, a vtkDataSet of tetrahedra or hexahedra
 *   with point data DomainCoordinates (3 components) and HarmonicField (the hex mesh of
 *   vtkHexShellMesher or vtkShellHexSweep). It fixes the domain's shape (field data `Domain`,
 *   else from the coordinates), P0's faces (its cells' faces on one level boundary), h and s.
 *   Without it, port 0 plays its part.
 *
 * Output: the input's type, points mapped, plus field data `DomainShellThickness` (double, h),
 * `DomainShellDirection` (int, s), `Domain` (int: 0 polycube, 1 sphere, 2 cylinder),
 * `InvertedDomainCells` (vtkIdType: reference cells inverted in P's image; a warning when > 0);
 * a tet mesh mapped by its curves also `DomainCurvesTraced` and `DomainCurvesLocated` (vtkIdType:
 * points mapped by their curve, by location) and `DomainFootDistanceMaximum` (double, model
 * units: the largest distance from a curve's foot to the reference's faces).
 *
 * @warning A point outside P (INVERSE) or outside M (FORWARD without the arrays) is an error
 * naming how many and the first; so is an input without DomainCoordinates where they are
 * needed. Only linear tets and hexes of the reference are located in.
 *
 * @sa vtkShellSolidTexture vtkShellGeometricTexture vtkHexShellMesher vtkShellHexSweep
 */
#ifndef vtkShellDomainMap_h
#define vtkShellDomainMap_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkPointSetAlgorithm.h"

class vtkDataSet;

class HEXSHELLFILTERS_EXPORT vtkShellDomainMap : public vtkPointSetAlgorithm
{
public:
  static vtkShellDomainMap* New();
  vtkTypeMacro(vtkShellDomainMap, vtkPointSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum DirectionType
  {
    FORWARD = 0, ///< M -> P
    INVERSE = 1  ///< P -> M
  };

  /// How the level runs in P (hexshell::LevelDirectionChoice).
  enum LevelDirectionType
  {
    LEVEL_AUTOMATIC = 0, ///< the one that keeps the reference cells' orientation
    LEVEL_OUTWARD = 1,   ///< along P0's outward normal (s = +1)
    LEVEL_INWARD = 2     ///< against it (s = -1)
  };

  ///@{
  /**
   * The direction of the map: FORWARD (0, M -> P) or INVERSE (1, P -> M). Default: FORWARD.
   */
  vtkSetClampMacro(Direction, int, FORWARD, INVERSE);
  vtkGetMacro(Direction, int);
  void SetDirectionToForward() { this->SetDirection(FORWARD); }
  void SetDirectionToInverse() { this->SetDirection(INVERSE); }
  ///@}

  ///@{
  /**
   * The thickness h of the domain shell P, a fraction of the diagonal of the bounding box of
   * the reference's DomainCoordinates, in [0, 1]; 0 = automatic: 0.05, and on a polycube at
   * most half of the shortest edge of P0's faces (next to a concave edge of P0 the faces moved
   * by h overlap over a width h, which inverts thinner cells). Default: 0.
   */
  vtkSetClampMacro(DomainThickness, double, 0.0, 1.0);
  vtkGetMacro(DomainThickness, double);
  ///@}

  ///@{
  /**
   * How the level runs in P: LEVEL_AUTOMATIC (0: the direction that keeps the reference cells'
   * orientation), LEVEL_OUTWARD (1) or LEVEL_INWARD (2). Default: LEVEL_AUTOMATIC.
   */
  vtkSetClampMacro(LevelDirection, int, LEVEL_AUTOMATIC, LEVEL_INWARD);
  vtkGetMacro(LevelDirection, int);
  ///@}

  ///@{
  /**
   * FORWARD only: keep the points where they are (in M) and only add DomainCoordinates and
   * HarmonicField, e.g. to give a tet mesh to vtkShellSolidTexture. Default: off (points go to P).
   */
  vtkSetMacro(KeepPoints, vtkTypeBool);
  vtkGetMacro(KeepPoints, vtkTypeBool);
  vtkBooleanMacro(KeepPoints, vtkTypeBool);
  ///@}

  /// The reference mesh (port 1); nullptr to unset.
  void SetReferenceData(vtkDataSet* reference);
  void SetReferenceConnection(vtkAlgorithmOutput* output);

protected:
  vtkShellDomainMap();
  ~vtkShellDomainMap() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Direction = FORWARD;
  double DomainThickness = 0.0;
  int LevelDirection = LEVEL_AUTOMATIC;
  vtkTypeBool KeepPoints = 0;

private:
  vtkShellDomainMap(const vtkShellDomainMap&) = delete;
  void operator=(const vtkShellDomainMap&) = delete;
};

#endif
