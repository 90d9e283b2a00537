// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShellSolidTexture
 * @brief   samples a 3D texture of the domain shell P at each point's place in P
 *
 * vtkShellSolidTexture is the solid texture mapping of Han, Xia and He 2011 (Fig. 9): each point
 * of the input goes to its place X in the domain shell P (vtkShellDomainMap's FORWARD map: X =
 * p0 + s h f n(p0), from its `DomainCoordinates` p0 and `HarmonicField` f), and the texture is
 * sampled there: a vtkImageData over P given on port 1 (trilinear between its samples), or a
 * procedural wood (rings around TextureAxis through the centre of P's bounding box, perturbed
 * by gradient noise) or marble (a sine across TextureAxis perturbed by turbulence;
 * domainmap/SolidTexture.h). The texture is a function of the place in P only, so it runs
 * seamlessly through the shell and across the charts of the domain.
 *
 * Inputs:
 * - port 0: a vtkDataSet with point data DomainCoordinates (3 components) and HarmonicField:
 *   the hex mesh of vtkHexShellMesher or vtkShellHexSweep, or a slice, clip or surface of it.
 *   It also sets P up (shape, faces, h, s; see vtkShellDomainMap): give the whole mesh, or
 *   LevelDirection explicitly for a part without cells that span the levels.
 * - port 1 (optional, used by the IMAGE texture): a vtkImageData whose point scalars (the active
 *   ones, else the first point array; any number of components) cover P's bounding box.
 *
 * Output: the input with point data `SolidTexture` (double; 1 component for wood and marble, the
 * image array's components for IMAGE), field data as vtkShellDomainMap's.
 *
 * @warning IMAGE without an image, an image without point scalars, or one that leaves a place
 * of P uncovered (more than 1e-6 of a sample spacing outside its box) is an error naming the
 * bounds; so is an input without DomainCoordinates or HarmonicField.
 *
 * @sa vtkShellDomainMap vtkShellGeometricTexture
 */
#ifndef vtkShellSolidTexture_h
#define vtkShellSolidTexture_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

class vtkImageData;

class HEXSHELLFILTERS_EXPORT vtkShellSolidTexture : public vtkDataSetAlgorithm
{
public:
  static vtkShellSolidTexture* New();
  vtkTypeMacro(vtkShellSolidTexture, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum TextureType
  {
    IMAGE = 0, ///< the image on port 1
    WOOD = 1,  ///< rings around TextureAxis
    MARBLE = 2 ///< veins across TextureAxis
  };

  ///@{
  /**
   * The texture: IMAGE (0, the image on port 1), WOOD (1) or MARBLE (2). Default: WOOD.
   */
  vtkSetClampMacro(Texture, int, IMAGE, MARBLE);
  vtkGetMacro(Texture, int);
  void SetTextureToImage() { this->SetTexture(IMAGE); }
  void SetTextureToWood() { this->SetTexture(WOOD); }
  void SetTextureToMarble() { this->SetTexture(MARBLE); }
  ///@}

  ///@{
  /**
   * The thickness h of P, a fraction of the diagonal of the DomainCoordinates' bounding box, in
   * [0, 1]; 0 = automatic (vtkShellDomainMap's DomainThickness). Default: 0.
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
   * Rings (wood) or veins (marble) across the diagonal of P's bounding box, > 0. Default: 8.
   */
  vtkSetClampMacro(Frequency, double, 1e-6, 1e6);
  vtkGetMacro(Frequency, double);
  ///@}

  ///@{
  /**
   * The noise's strength, in rings or veins, >= 0 (0: perfect rings or straight veins).
   * Default: 0.5.
   */
  vtkSetClampMacro(NoiseAmplitude, double, 0.0, 1e3);
  vtkGetMacro(NoiseAmplitude, double);
  ///@}

  ///@{
  /**
   * Noise lattice cells across the diagonal of P's bounding box, > 0: larger gives finer grain.
   * Default: 4.
   */
  vtkSetClampMacro(NoiseScale, double, 1e-6, 1e6);
  vtkGetMacro(NoiseScale, double);
  ///@}

  ///@{
  /**
   * The wood's ring axis and the direction across the marble's veins (normalized; a zero vector
   * is an error). Default: (0, 0, 1).
   */
  vtkSetVector3Macro(TextureAxis, double);
  vtkGetVector3Macro(TextureAxis, double);
  ///@}

  ///@{
  /**
   * The seed of the noise's gradients, >= 0. Default: 0.
   */
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  /// The texture image (port 1); nullptr to unset.
  void SetTextureImageData(vtkImageData* image);
  void SetTextureImageConnection(vtkAlgorithmOutput* output);

protected:
  vtkShellSolidTexture();
  ~vtkShellSolidTexture() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Texture = WOOD;
  double DomainThickness = 0.0;
  int LevelDirection = 0;
  double Frequency = 8.0;
  double NoiseAmplitude = 0.5;
  double NoiseScale = 4.0;
  double TextureAxis[3] = { 0.0, 0.0, 1.0 };
  int RandomSeed = 0;

private:
  vtkShellSolidTexture(const vtkShellSolidTexture&) = delete;
  void operator=(const vtkShellSolidTexture&) = delete;
};

#endif
