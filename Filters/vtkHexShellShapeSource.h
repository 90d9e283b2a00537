// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHexShellShapeSource
 * @brief   generates closed test surfaces with known answers (and, for some, a known polycube map)
 *
 * vtkHexShellShapeSource makes closed, outward-facing triangle surfaces of known genus, volume
 * and (where the shape has one) exact polycube map, for tests, demos and the hexshell tool's
 * default model:
 * - CubeSphere (0, genus 0): the six faces of a cube, each an n x n grid of quads split into
 *   triangles, projected radially onto the sphere of radius `Radius` centred at the origin.
 *   The radial projection is an exact polycube map onto the cube [-R, R]^3.
 * - Torus (1, genus 1): a round torus of major radius `Radius` and minor radius
 *   `MinorRadius` in the z = 0 plane, a (4n x 2n) grid. No polycube map.
 * - BoxTorus (2, genus 1): a square ring of 3 x 3 x 1 cubes minus the centre one, each cube of
 *   edge `Radius`, each cube face an n x n grid. It is its own polycube.
 * - DoubleBoxTorus (3, genus 2): 5 x 3 x 1 cubes minus two, likewise.
 * `Warp` (a fraction of the cube edge) bends the box shapes smoothly and bijectively, so that
 * M0 differs from its polycube.
 *
 * Output: a vtkPolyData of triangles. With `GeneratePolycubeMap` on, and for the shapes other
 * than Torus: point data `PolycubeCoordinates` (3 doubles, the point's position on the
 * polycube), cell data `ChartLabel` (int, 0..5 = +X, -X, +Y, -Y, +Z, -Z), and field data
 * `PolycubeLatticeSpacing` (double: half the cube edge for the box shapes, R for the
 * cube-sphere) and
 * `PolycubeValid` (int, 1): the same contract as vtkPolycubeMap's output.
 *
 * @sa vtkPolycubeMap vtkPolycubeQuadMesher
 */
#ifndef vtkHexShellShapeSource_h
#define vtkHexShellShapeSource_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class HEXSHELLFILTERS_EXPORT vtkHexShellShapeSource : public vtkPolyDataAlgorithm
{
public:
  static vtkHexShellShapeSource* New();
  vtkTypeMacro(vtkHexShellShapeSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum class ShapeType : int
  {
    CubeSphere = 0,
    Torus = 1,
    BoxTorus = 2,
    DoubleBoxTorus = 3
  };

  ///@{
  /**
   * The shape: 0 CubeSphere, 1 Torus, 2 BoxTorus, 3 DoubleBoxTorus. Default: 0 (CubeSphere).
   */
  vtkSetClampMacro(Shape, int, 0, 3);
  vtkGetMacro(Shape, int);
  void SetShape(ShapeType s) { this->SetShape(static_cast<int>(s)); }
  void SetShapeToCubeSphere() { this->SetShape(ShapeType::CubeSphere); }
  void SetShapeToTorus() { this->SetShape(ShapeType::Torus); }
  void SetShapeToBoxTorus() { this->SetShape(ShapeType::BoxTorus); }
  void SetShapeToDoubleBoxTorus() { this->SetShape(ShapeType::DoubleBoxTorus); }
  ///@}

  ///@{
  /**
   * Sphere radius; torus major radius; cube edge of the box shapes. Model units, > 0.
   * Default: 1.
   */
  vtkSetClampMacro(Radius, double, 1e-12, 1e12);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * Minor (tube) radius of the Torus, in (0, Radius). Default: 0.4.
   */
  vtkSetClampMacro(MinorRadius, double, 1e-12, 1e12);
  vtkGetMacro(MinorRadius, double);
  ///@}

  ///@{
  /**
   * Grid subdivisions per cube edge (CubeSphere, box shapes); the Torus gets 4n x 2n.
   * In [1, 1000]. Default: 8.
   */
  vtkSetClampMacro(Resolution, int, 1, 1000);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Amplitude of the smooth bijective bend of the box shapes, as a fraction of the cube edge,
   * in [0, 0.1]. Default: 0 (the surface is its own polycube).
   */
  vtkSetClampMacro(Warp, double, 0.0, 0.1);
  vtkGetMacro(Warp, double);
  ///@}

  ///@{
  /**
   * Attach the exact polycube map (PolycubeCoordinates, ChartLabel, field data) where the
   * shape has one. Default: off.
   */
  vtkSetMacro(GeneratePolycubeMap, bool);
  vtkGetMacro(GeneratePolycubeMap, bool);
  vtkBooleanMacro(GeneratePolycubeMap, bool);
  ///@}

protected:
  vtkHexShellShapeSource();
  ~vtkHexShellShapeSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Shape = 0;
  double Radius = 1.0;
  double MinorRadius = 0.4;
  int Resolution = 8;
  double Warp = 0.0;
  bool GeneratePolycubeMap = false;

private:
  vtkHexShellShapeSource(const vtkHexShellShapeSource&) = delete;
  void operator=(const vtkHexShellShapeSource&) = delete;
};

#endif
