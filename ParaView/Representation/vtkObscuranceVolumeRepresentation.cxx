// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceVolumeRepresentation.h"

#include "vtkAlgorithmOutput.h"
#include "vtkInformation.h"
#include "vtkLODProp3D.h"
#include "vtkObjectFactory.h"
#include "vtkObscuranceVolumeShading.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkVolume.h"

vtkStandardNewMacro(vtkObscuranceVolumeRepresentation);

namespace
{
/// vtkPVLODVolume keeps its vtkLODProp3D protected; a derived class may name it, and the
/// member pointer reads it from any instance without a cast.
struct LODVolumeAccess : public vtkPVLODVolume
{
  static vtkLODProp3D* GetLODProp(vtkPVLODVolume* volume)
  {
    return volume->*(&LODVolumeAccess::LODProp);
  }
};

/// The inner vtkVolume of `actor` that `mapper` renders, or null.
vtkVolume* FindRenderedVolume(vtkPVLODVolume* actor, vtkAbstractVolumeMapper* mapper)
{
  vtkLODProp3D* lod = actor ? LODVolumeAccess::GetLODProp(actor) : nullptr;
  if (!lod)
  {
    return nullptr;
  }
  vtkNew<vtkPropCollection> volumes;
  lod->GetVolumes(volumes);
  vtkCollectionSimpleIterator it;
  volumes->InitTraversal(it);
  while (vtkProp* prop = volumes->GetNextProp(it))
  {
    auto* volume = vtkVolume::SafeDownCast(prop);
    if (volume && volume->GetMapper() == mapper)
    {
      return volume;
    }
  }
  return nullptr;
}
} // namespace

//------------------------------------------------------------------------------
vtkObscuranceVolumeRepresentation::vtkObscuranceVolumeRepresentation()
{
  // The shading observes the GPU mappers of a vtkSmartVolumeMapper, which exist from its
  // construction; ParaView's vtkMultiBlockVolumeMapper creates them only while rendering.
  this->VolumeMapper = vtkSmartPointer<vtkSmartVolumeMapper>::New();
}

//------------------------------------------------------------------------------
vtkObscuranceVolumeRepresentation::~vtkObscuranceVolumeRepresentation()
{
  this->Shading->SetVolume(nullptr);
}

//------------------------------------------------------------------------------
int vtkObscuranceVolumeRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkObscuranceVolumeRepresentation::AddToView(vtkView* view)
{
  auto* renderView = vtkPVRenderView::SafeDownCast(view);
  if (!renderView || !this->Superclass::AddToView(view))
  {
    return false;
  }
  this->Renderer = renderView->GetRenderer();
  return true;
}

//------------------------------------------------------------------------------
bool vtkObscuranceVolumeRepresentation::RemoveFromView(vtkView* view)
{
  auto* renderView = vtkPVRenderView::SafeDownCast(view);
  if (renderView && renderView->GetRenderer() == this->Renderer)
  {
    this->Shading->SetVolume(nullptr);
    this->Shading->SetRenderer(nullptr);
    this->Renderer = nullptr;
  }
  return this->Superclass::RemoveFromView(view);
}

//------------------------------------------------------------------------------
int vtkObscuranceVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request, inInfo, outInfo))
  {
    return 0;
  }
  if (request == vtkPVView::REQUEST_RENDER())
  {
    // The superclass has given the mapper its input and the actor its mapper.
    this->AttachShading(vtkPVRenderView::GetPieceProducer(inInfo, this, 0));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::AttachShading(vtkAlgorithmOutput* volumeProducer)
{
  vtkVolume* rendered = FindRenderedVolume(this->Actor, this->VolumeMapper);
  this->Shading->SetVolume(rendered);
  this->Shading->SetRenderer(this->Renderer);
  // The image the mapper renders, so the obscurance always has the volume's dimensions.
  this->Shading->SetObscuranceConnection(volumeProducer);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetObscuranceArrayName(const char* name)
{
  this->Shading->SetObscuranceArrayName(name);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetSpectralObscuranceArrayName(const char* name)
{
  this->Shading->SetSpectralObscuranceArrayName(name);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetSaliencyArrayName(const char* name)
{
  this->Shading->SetSaliencyArrayName(name);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetObscuranceShading(bool enabled)
{
  this->Shading->SetEnabled(enabled);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetShadingMode(int mode)
{
  this->Shading->SetMode(mode);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetLow(double low)
{
  this->Shading->SetLow(low);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetHigh(double high)
{
  this->Shading->SetHigh(high);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetAmbientOnly(bool ambientOnly)
{
  this->Shading->SetAmbientOnly(ambientOnly);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetObscuranceInterpolation(int interpolation)
{
  this->Shading->SetInterpolationType(interpolation);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetSaliencyOpacityMode(int mode)
{
  this->Shading->SetSaliencyOpacityMode(mode);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetSaliencyThreshold(double threshold)
{
  this->Shading->SetSaliencyThreshold(threshold);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::SetSaliencyGain(double gain)
{
  this->Shading->SetSaliencyGain(gain);
}

//------------------------------------------------------------------------------
vtkObscuranceVolumeShading* vtkObscuranceVolumeRepresentation::GetShading()
{
  return this->Shading;
}

//------------------------------------------------------------------------------
bool vtkObscuranceVolumeRepresentation::GetShadingActive()
{
  return this->Shading->IsActive();
}

//------------------------------------------------------------------------------
const char* vtkObscuranceVolumeRepresentation::GetShadingRefusalReason()
{
  return this->Shading->GetRefusalReason();
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shading:\n";
  this->Shading->PrintSelf(os, indent.GetNextIndent());
}
