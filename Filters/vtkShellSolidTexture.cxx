// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShellSolidTexture.h"

#include "HexShellDomainShell.h"
#include "common/Vector3.h"
#include "domainmap/SolidTexture.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkShellSolidTexture);

vtkShellSolidTexture::vtkShellSolidTexture()
{
  this->SetNumberOfInputPorts(2);
}

void vtkShellSolidTexture::SetTextureImageData(vtkImageData* image)
{
  this->SetInputData(1, image);
}

void vtkShellSolidTexture::SetTextureImageConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkShellSolidTexture::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

namespace
{
std::string bounds6(const double* b)
{
  std::ostringstream s;
  s.precision(6);
  s << "[" << b[0] << ", " << b[1] << "] x [" << b[2] << ", " << b[3] << "] x [" << b[4] << ", "
    << b[5] << "]";
  return s.str();
}

// The image's point scalars into Core's grid; false with why.
bool imageGrid(vtkImageData* image, hexshell::ImageGrid& grid, std::string& why)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  a = a ? a : image->GetPointData()->GetArray(0);
  if (!a || a->GetNumberOfTuples() != image->GetNumberOfPoints() || image->GetNumberOfPoints() == 0)
  {
    why = "the texture image (port 1) has no point scalars: give it a point array (cell data "
          "is not sampled)";
    return false;
  }
  int ext[6];
  image->GetExtent(ext);
  image->GetDimensions(grid.dims);
  image->GetSpacing(grid.spacing);
  double origin[3];
  image->GetOrigin(origin);
  for (int d = 0; d < 3; ++d)
  {
    grid.origin[d] = origin[d] + ext[2 * d] * grid.spacing[d];
    if (grid.dims[d] > 1 && !(grid.spacing[d] > 0))
    {
      why = "the texture image (port 1) has a spacing that is not positive";
      return false;
    }
  }
  const bool identity = image->GetDirectionMatrix()->IsIdentity();
  if (!identity)
  {
    why = "the texture image (port 1) has a direction matrix other than the identity; resample "
          "it onto an axis-aligned grid";
    return false;
  }
  grid.components = a->GetNumberOfComponents();
  grid.values.resize(static_cast<std::size_t>(a->GetNumberOfTuples()) * grid.components);
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    a->GetTuple(i, &grid.values[static_cast<std::size_t>(i) * grid.components]);
  }
  return true;
}
}

int vtkShellSolidTexture::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkImageData* image = vtkImageData::GetData(inputVector[1], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("ShellSolidTexture needs a dataset on port 0");
    return 0;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  if (this->Texture == IMAGE && !image)
  {
    vtkErrorMacro("Texture IMAGE needs the texture image on port 1 (a vtkImageData over the "
                  "domain shell P); or choose WOOD or MARBLE");
    return 0;
  }
  double axis[3] = { this->TextureAxis[0], this->TextureAxis[1], this->TextureAxis[2] };
  if (this->Texture != IMAGE && hexshell::normalize3(axis) == 0.0)
  {
    vtkErrorMacro("TextureAxis is the zero vector: give the rings' axis (e.g. 0 0 1)");
    return 0;
  }

  // Phase 1: every point's place in P.
  hexshell::ReferenceShell ref;
  std::string why;
  if (!hexshell::setUpReferenceShell(input, "The input", this->DomainThickness,
        static_cast<hexshell::LevelDirectionChoice>(this->LevelDirection), ref, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  const std::vector<double>& X = ref.image;
  double b[6] = { std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(), -std::numeric_limits<double>::max() };
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int d = 0; d < 3; ++d)
    {
      b[2 * d] = std::min(b[2 * d], X[3 * i + d]);
      b[2 * d + 1] = std::max(b[2 * d + 1], X[3 * i + d]);
    }
  }
  this->UpdateProgress(0.2);

  // Phase 2: the texture at each place.
  vtkNew<vtkDoubleArray> texture;
  texture->SetName("SolidTexture");
  if (this->Texture == IMAGE)
  {
    hexshell::ImageGrid grid;
    if (!imageGrid(image, grid, why))
    {
      vtkErrorMacro(<< why);
      return 0;
    }
    texture->SetNumberOfComponents(grid.components);
    texture->SetNumberOfTuples(n);
    std::atomic<vtkIdType> outside(0), first(n);
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      std::vector<double> v(static_cast<std::size_t>(grid.components));
      for (vtkIdType i = begin; i < end; ++i)
      {
        if (!hexshell::sampleImage(grid, &X[3 * i], v.data()))
        {
          ++outside;
          vtkIdType f = first.load();
          while (i < f && !first.compare_exchange_weak(f, i))
          {
          }
          std::fill(v.begin(), v.end(), 0.0);
        }
        texture->SetTypedTuple(i, v.data());
      }
    });
    if (outside > 0)
    {
      double ib[6];
      image->GetBounds(ib);
      const vtkIdType i = first.load();
      vtkErrorMacro(<< outside << " of " << n << " places in P lie outside the texture image "
                    << bounds6(ib) << " (the first: point " << i << " at ("
                    << X[3 * i] << ", " << X[3 * i + 1] << ", " << X[3 * i + 2]
                    << ")); P spans " << bounds6(b)
                    << " with this DomainThickness: give an image that covers it");
      return 0;
    }
  }
  else
  {
    const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
    hexshell::ProceduralTexture t;
    for (int d = 0; d < 3; ++d)
    {
      t.centre[d] = 0.5 * (b[2 * d] + b[2 * d + 1]);
      t.axis[d] = axis[d];
    }
    const double unit = diag > 0 ? 1.0 / diag : 1.0;
    t.frequency = this->Frequency * unit;
    t.amplitude = this->NoiseAmplitude;
    t.noiseScale = this->NoiseScale * unit;
    t.seed = static_cast<std::uint32_t>(this->RandomSeed);
    const bool wood = this->Texture == WOOD;
    texture->SetNumberOfTuples(n);
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        texture->SetValue(
          i, wood ? hexshell::woodTexture(t, &X[3 * i]) : hexshell::marbleTexture(t, &X[3 * i]));
      }
    });
  }
  output->ShallowCopy(input);
  output->GetPointData()->AddArray(texture);
  output->GetPointData()->SetActiveScalars("SolidTexture");
  hexshell::addDomainShellFieldData(ref, output->GetFieldData());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkShellSolidTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Texture: " << this->Texture << "\n";
  os << indent << "DomainThickness: " << this->DomainThickness << "\n";
  os << indent << "LevelDirection: " << this->LevelDirection << "\n";
  os << indent << "Frequency: " << this->Frequency << "\n";
  os << indent << "NoiseAmplitude: " << this->NoiseAmplitude << "\n";
  os << indent << "NoiseScale: " << this->NoiseScale << "\n";
  os << indent << "TextureAxis: " << this->TextureAxis[0] << " " << this->TextureAxis[1] << " "
     << this->TextureAxis[2] << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
}
