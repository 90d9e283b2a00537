// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The VTK side of the shell map (domainmap/DomainShell.h, ShellCellLocator.h), shared by
// vtkShellDomainMap, vtkShellSolidTexture and vtkShellGeometricTexture: a reference mesh
// (a dataset with point data DomainCoordinates and HarmonicField) read into Core, the domain
// shell P set up from it, and the maps of a point set between M and P through it.
#ifndef HexShellDomainShell_h
#define HexShellDomainShell_h

#include "domainmap/DomainShell.h"
#include "domainmap/ShellCellLocator.h"

#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataSet;
class vtkFieldData;
class vtkPointSet;

namespace hexshell
{
/// How the level runs in P (the filters' LevelDirection): from the reference's cells (+1 when
/// it has none with varying levels, or the field data DomainShellDirection a shell-map output
/// carries), along P0's outward normal, or inward.
enum class LevelDirectionChoice : int
{
  Automatic = 0,
  Outward = 1,
  Inward = 2
};

struct ReferenceShell
{
  std::vector<double> points, domain, level; // per point of the reference
  CellList cells;                            // its tetrahedra and hexahedra
  DomainShell shell;
  std::vector<double> image;                 // the points' places in P
  vtkIdType inverted = 0;                    // cells inverted in P's image
  std::string directionSource;               // how the direction was chosen
  FaceList feet;                             // its cells' faces on level 0 (else 1), over points

  /// The locators, built on first use: in P's image and in M.
  const ShellCellLocator* inP(std::string& why);
  const ShellCellLocator* inM(std::string& why);

private:
  ShellCellLocator inP_, inM_;
  bool builtP_ = false, builtM_ = false;
};

/**
 * Reads `ds` (`what` names it in messages) and sets the domain shell up: the shape from the
 * field data `Domain` (0 polycube, 1 sphere, 2 cylinder) or else from the coordinates (all on
 * the unit sphere: sphere; all on a capped cylinder of radius 1 along z: cylinder; else
 * polycube), h = thicknessFraction x the diagonal of the DomainCoordinates' bounding box
 * (thicknessFraction 0: automatic, 5% of it, on a polycube at most half of the shortest edge
 * of P0's faces), the direction by `choice`. False with `why` when an array is missing or mis-sized, a value is not
 * finite, or the polycube has no faces on a level boundary.
 */
bool setUpReferenceShell(vtkDataSet* ds, const char* what, double thicknessFraction,
  LevelDirectionChoice choice, ReferenceShell& ref, std::string& why);

/// The field data that records the shell: DomainShellThickness (h), DomainShellDirection (s),
/// Domain (the shape), InvertedDomainCells.
void addDomainShellFieldData(const ReferenceShell& ref, vtkFieldData* fd);

/**
 * Maps the points of `out` (a copy of the input) from P to M: each is located in P's image of
 * the reference and gets the interpolated position in M and point data DomainCoordinates and
 * HarmonicField. False with `why` (the count, the first point, P's extent, the remedy) when
 * a point lies outside P.
 */
bool mapPointsToShell(ReferenceShell& ref, vtkPointSet* out, std::string& why);

/**
 * Maps the points of `out` from M to P: by their own DomainCoordinates and HarmonicField when
 * `out` has them (and useArrays), else by locating them in the reference mesh in M.
 * isReference: `out` is a copy of the reference itself (its places are ref.image).
 */
bool mapPointsToDomain(
  ReferenceShell& ref, vtkPointSet* out, bool useArrays, bool isReference, std::string& why);

/// What mapPointsByCurves did: points mapped by their curve's foot, by location instead (their
/// curve did not reach the feet's level), and the largest distance from a foot to the
/// reference's faces there (M0 of the tet mesh against the reference's quads: their chords).
struct CurveMapCounts
{
  vtkIdType traced = 0;
  vtkIdType located = 0;
  double footDistanceMaximum = 0.0;
};

/// Whether `ds` can be mapped by mapPointsByCurves: only VTK_TETRA cells, point data
/// HarmonicField (1 component) and HarmonicGradient (3), as vtkShellHarmonicField gives them.
bool hasShellField(vtkDataSet* ds);

/**
 * Maps the points of `out`, a tet mesh of the shell with its harmonic field (hasShellField), from
 * M to P by their integral curves, the definition of DomainCoordinates: each point's curve of
 * grad f is followed to the level of the reference's faces `ref.feet` (0, M0: down the field;
 * 1 where the reference has none on 0); the point gets the DomainCoordinates interpolated at the
 * nearest point of those faces (linear on the triangles of a fan of each face), keeps its own
 * HarmonicField, and goes to its place in P (or, keepPoints, stays where it is). A point whose
 * curve does not reach that level is located in the reference instead. False with `why` when the
 * tracer cannot use `out`, the reference has no faces on a level, or a point is neither traced
 * nor inside the reference (their number and the first).
 */
bool mapPointsByCurves(ReferenceShell& ref, vtkPointSet* out, bool keepPoints, CurveMapCounts& counts,
  std::string& why);

/// The DomainCoordinates and HarmonicField of ds (3 and 1 components, one tuple per point);
/// false with `why` naming what is missing and the remedy.
bool readDomainArrays(vtkDataSet* ds, const char* what, std::vector<double>& domain,
  std::vector<double>& level, std::string& why);
}

#endif
