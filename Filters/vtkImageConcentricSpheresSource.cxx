// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImageConcentricSpheresSource.h"

#include "vtkPhantomSourceHelpers.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include "obscurance/Parallel.h"
#include "obscurance/Phantoms.h"

#include <string>

vtkStandardNewMacro(vtkImageConcentricSpheresSource);

//------------------------------------------------------------------------------
vtkImageConcentricSpheresSource::vtkImageConcentricSpheresSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
bool vtkImageConcentricSpheresSource::HasValidParameters() const
{
  return obscurance::ConcentricSpheresProblem(this->Radii, this->Densities).empty();
}

//------------------------------------------------------------------------------
int vtkImageConcentricSpheresSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPhantomSourceHelpers::SetCubicInformation(outputVector->GetInformationObject(0), this->Size);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageConcentricSpheresSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  const std::string problem = obscurance::ConcentricSpheresProblem(this->Radii, this->Densities);
  if (!problem.empty())
  {
    output->Initialize();
    vtkErrorMacro(<< problem);
    return 0;
  }
  vtkPhantomSourceHelpers::Piece piece;
  if (!vtkPhantomSourceHelpers::AllocatePiece(outInfo, output, piece))
  {
    vtkErrorMacro("Cannot allocate the phantom's scalars");
    return 0;
  }
  if (piece.IsEmpty())
  {
    return 1;
  }

  // The shells are the core's (Core/Phantoms.cxx).
  obscurance::SetNumberOfThreads(vtkSMPTools::GetEstimatedNumberOfThreads());
  obscurance::FillConcentricSpheres(
    this->Size, this->Radii, this->Densities, piece.Extent, piece.Data);
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageConcentricSpheresSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Radii: (" << this->Radii[0] << ", " << this->Radii[1] << ", " << this->Radii[2]
     << ")\n";
  os << indent << "Densities: (" << this->Densities[0] << ", " << this->Densities[1] << ", "
     << this->Densities[2] << ")\n";
}
