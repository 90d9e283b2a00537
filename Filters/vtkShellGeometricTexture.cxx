// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShellGeometricTexture.h"

#include "HexShellDomainShell.h"

#include "vtkAdaptiveSubdivisionFilter.h"
#include "vtkCellArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>

vtkStandardNewMacro(vtkShellGeometricTexture);

vtkShellGeometricTexture::vtkShellGeometricTexture()
{
  this->SetNumberOfInputPorts(2);
}

void vtkShellGeometricTexture::SetReferenceData(vtkDataSet* reference)
{
  this->SetInputData(1, reference);
}

void vtkShellGeometricTexture::SetReferenceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkShellGeometricTexture::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkShellGeometricTexture::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkDataSet* reference = vtkDataSet::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("ShellGeometricTexture needs polydata on port 0");
    return 0;
  }
  if (!reference)
  {
    vtkErrorMacro("ShellGeometricTexture needs the reference mesh on port 1 (the hex or tet mesh "
                  "with DomainCoordinates and HarmonicField)");
    return 0;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  hexshell::ReferenceShell ref;
  std::string why;
  if (!hexshell::setUpReferenceShell(reference, "The reference mesh (port 1)",
        this->DomainThickness, static_cast<hexshell::LevelDirectionChoice>(this->LevelDirection),
        ref, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.2);

  // Phase 1: split long triangle edges (only a surface of triangles alone can be split).
  const bool split = this->MaximumEdgeLength > 0 && input->GetNumberOfPolys() > 0 &&
    input->GetNumberOfLines() == 0 && input->GetNumberOfVerts() == 0 &&
    input->GetNumberOfStrips() == 0 && input->GetPolys()->IsHomogeneous() == 3;
  if (split)
  {
    vtkNew<vtkAdaptiveSubdivisionFilter> subdivide;
    subdivide->SetInputData(input);
    subdivide->SetMaximumEdgeLength(
      std::max(this->MaximumEdgeLength * ref.shell.diagonal(), 1e-6));
    subdivide->Update();
    output->ShallowCopy(subdivide->GetOutput());
  }
  else
  {
    output->ShallowCopy(input);
  }
  output->GetFieldData()->PassData(input->GetFieldData());
  this->UpdateProgress(0.5);

  // Phase 2: P -> M.
  if (!hexshell::mapPointsToShell(ref, output, why))
  {
    vtkErrorMacro(<< why);
    output->Initialize();
    return 0;
  }
  if (ref.inverted > 0)
  {
    vtkWarningMacro(<< ref.inverted << " cells of the reference mesh are inverted in P's image: "
                    << "lower DomainThickness so that P does not overlap itself");
  }
  hexshell::addDomainShellFieldData(ref, output->GetFieldData());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkShellGeometricTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DomainThickness: " << this->DomainThickness << "\n";
  os << indent << "LevelDirection: " << this->LevelDirection << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
}
