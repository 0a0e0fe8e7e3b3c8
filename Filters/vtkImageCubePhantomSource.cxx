// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImageCubePhantomSource.h"

#include "vtkPhantomSourceHelpers.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include "obscurance/Parallel.h"
#include "obscurance/Phantoms.h"

vtkStandardNewMacro(vtkImageCubePhantomSource);

//------------------------------------------------------------------------------
vtkImageCubePhantomSource::vtkImageCubePhantomSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkImageCubePhantomSource::GetEffectiveWallThickness() const
{
  return obscurance::CubeWallThickness(this->Size, this->WallThickness);
}

//------------------------------------------------------------------------------
int vtkImageCubePhantomSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPhantomSourceHelpers::SetCubicInformation(outputVector->GetInformationObject(0), this->Size);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageCubePhantomSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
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

  // The labels are the core's (Core/Phantoms.cxx).
  obscurance::SetNumberOfThreads(vtkSMPTools::GetEstimatedNumberOfThreads());
  obscurance::FillCubePhantom(this->Size, this->WallThickness, piece.Extent, piece.Data);
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageCubePhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "WallThickness: " << this->WallThickness
     << (this->WallThickness == 0 ? " (automatic)" : "") << "\n";
  os << indent << "EffectiveWallThickness: " << this->GetEffectiveWallThickness() << "\n";
}
