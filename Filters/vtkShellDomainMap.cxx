// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShellDomainMap.h"

#include "HexShellData.h"
#include "HexShellDomainShell.h"

#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

vtkStandardNewMacro(vtkShellDomainMap);

vtkShellDomainMap::vtkShellDomainMap()
{
  this->SetNumberOfInputPorts(2);
}

void vtkShellDomainMap::SetReferenceData(vtkDataSet* reference)
{
  this->SetInputData(1, reference);
}

void vtkShellDomainMap::SetReferenceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkShellDomainMap::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkShellDomainMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkDataSet* reference = vtkDataSet::GetData(inputVector[1], 0);
  vtkPointSet* output = vtkPointSet::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("ShellDomainMap needs a point set (polydata, unstructured grid) on port 0");
    return 0;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  const bool inverse = this->Direction == INVERSE;
  if (inverse && !reference)
  {
    vtkErrorMacro("ShellDomainMap INVERSE needs the reference mesh on port 1 (the hex or tet "
                  "mesh with DomainCoordinates and HarmonicField) to locate the points in P");
    return 0;
  }
  hexshell::ReferenceShell ref;
  std::string why;
  if (!hexshell::setUpReferenceShell(reference ? reference : input,
        reference ? "The reference mesh (port 1)" : "The input (no reference mesh on port 1)",
        this->DomainThickness,
        static_cast<hexshell::LevelDirectionChoice>(this->LevelDirection), ref, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.3);
  // The points are replaced, not modified: the input's stay as they are.
  output->ShallowCopy(input);
  // A tet mesh of the shell with its field but no DomainCoordinates (Shell Harmonic Field's
  // output) is mapped by its integral curves; other data by its arrays or by location.
  const bool byCurves = !inverse && reference && reference != input &&
    !input->GetPointData()->GetArray("DomainCoordinates") && hexshell::hasShellField(input);
  hexshell::CurveMapCounts curves;
  bool mapped = false;
  if (inverse)
  {
    mapped = hexshell::mapPointsToShell(ref, output, why);
  }
  else if (byCurves)
  {
    mapped = hexshell::mapPointsByCurves(ref, output, this->KeepPoints != 0, curves, why);
  }
  else
  {
    mapped = hexshell::mapPointsToDomain(ref, output, true, !reference || reference == input, why);
    if (mapped && this->KeepPoints)
    {
      output->SetPoints(input->GetPoints());
    }
  }
  if (!mapped)
  {
    vtkErrorMacro(<< (inverse ? "INVERSE (P -> M): " : "FORWARD (M -> P): ") << why);
    output->Initialize();
    return 0;
  }
  if (byCurves)
  {
    hexshell::setFieldId(output->GetFieldData(), "DomainCurvesTraced", curves.traced);
    hexshell::setFieldId(output->GetFieldData(), "DomainCurvesLocated", curves.located);
    hexshell::setFieldValue(output->GetFieldData(), "DomainFootDistanceMaximum", curves.footDistanceMaximum);
  }
  if (ref.inverted > 0)
  {
    vtkWarningMacro(<< ref.inverted << " cells of the reference mesh are inverted in P's image "
                    << "(DomainThickness " << this->DomainThickness << ", level "
                    << (ref.shell.direction() > 0 ? "outward" : "inward")
                    << "): lower DomainThickness so that P does not overlap itself");
  }
  hexshell::addDomainShellFieldData(ref, output->GetFieldData());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkShellDomainMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Direction: " << this->Direction << "\n";
  os << indent << "DomainThickness: " << this->DomainThickness << "\n";
  os << indent << "LevelDirection: " << this->LevelDirection << "\n";
  os << indent << "KeepPoints: " << this->KeepPoints << "\n";
}
