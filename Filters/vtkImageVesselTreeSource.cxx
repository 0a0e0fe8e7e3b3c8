// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImageVesselTreeSource.h"

#include "vtkPhantomSourceHelpers.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include "obscurance/Parallel.h"
#include "obscurance/Phantoms.h"

vtkStandardNewMacro(vtkImageVesselTreeSource);

/// The tree, grown by the core for one (Size, Seed, NumberOfGenerations).
class vtkImageVesselTreeSource::vtkInternals
{
public:
  obscurance::VesselTree Tree;
};

//------------------------------------------------------------------------------
vtkImageVesselTreeSource::vtkImageVesselTreeSource()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkImageVesselTreeSource::~vtkImageVesselTreeSource()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkImageVesselTreeSource::UpdateGeometry()
{
  this->Internals->Tree.Build(this->Size, this->Seed, this->NumberOfGenerations);
}

//------------------------------------------------------------------------------
void vtkImageVesselTreeSource::GetAneurysmCenter(double center[3])
{
  this->UpdateGeometry();
  this->Internals->Tree.GetAneurysmCenter(center);
}

//------------------------------------------------------------------------------
double vtkImageVesselTreeSource::GetAneurysmRadius()
{
  this->UpdateGeometry();
  return this->Internals->Tree.GetAneurysmRadius();
}

//------------------------------------------------------------------------------
double vtkImageVesselTreeSource::GetAneurysmVesselRadius()
{
  this->UpdateGeometry();
  return this->Internals->Tree.GetAneurysmVesselRadius();
}

//------------------------------------------------------------------------------
int vtkImageVesselTreeSource::GetNumberOfVessels()
{
  this->UpdateGeometry();
  return this->Internals->Tree.GetNumberOfVessels();
}

//------------------------------------------------------------------------------
int vtkImageVesselTreeSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPhantomSourceHelpers::SetCubicInformation(outputVector->GetInformationObject(0), this->Size);
  this->UpdateGeometry();
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageVesselTreeSource::RequestData(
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
  // The geometry depends on the parameters only, never on the extent: pieces match.
  this->UpdateGeometry();
  obscurance::SetNumberOfThreads(vtkSMPTools::GetEstimatedNumberOfThreads());
  this->Internals->Tree.Fill(this->Seed, this->BackgroundNoise, this->VesselIntensity,
    this->Aneurysm, piece.Extent, piece.Data);
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageVesselTreeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "NumberOfGenerations: " << this->NumberOfGenerations << "\n";
  os << indent << "VesselIntensity: " << this->VesselIntensity << "\n";
  os << indent << "BackgroundNoise: " << this->BackgroundNoise << "\n";
  os << indent << "Aneurysm: " << (this->Aneurysm ? "On" : "Off") << "\n";
}
