// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceShadingTextures.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkSystemIncludes.h" // for VTK_NEAREST_INTERPOLATION
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>

namespace vtkObscuranceShading
{
namespace
{
/// 8-bit normalised texel of a value expected in [0, 1]; NaN gives nanValue.
inline unsigned char ToUnorm8(double value, unsigned char nanValue)
{
  if (std::isnan(value))
  {
    return nanValue;
  }
  return static_cast<unsigned char>(std::floor(std::min(1.0, std::max(0.0, value)) * 255.0 + 0.5));
}

/// Writes component `component` of `array` into every `stride`-th byte of `texels`.
void Interleave(vtkDataArray* array, int component, unsigned char nanValue, int stride, int offset,
  std::vector<unsigned char>& texels)
{
  const vtkIdType n = array->GetNumberOfTuples();
  const int numComps = array->GetNumberOfComponents();
  vtkFloatArray* floats = vtkFloatArray::SafeDownCast(array);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      if (floats)
      {
        const float* values = floats->GetPointer(0);
        for (vtkIdType i = begin; i < end; ++i)
        {
          texels[i * stride + offset] = ToUnorm8(values[i * numComps + component], nanValue);
        }
      }
      else
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          texels[i * stride + offset] = ToUnorm8(array->GetComponent(i, component), nanValue);
        }
      }
    });
}
} // namespace

//------------------------------------------------------------------------------
ShadingTextures::ShadingTextures() = default;

//------------------------------------------------------------------------------
ShadingTextures::~ShadingTextures() = default;

//------------------------------------------------------------------------------
bool ShadingTextures::UploadSlot(Slot& slot,
  const std::vector<std::pair<vtkDataArray*, int>>& channels,
  const std::vector<unsigned char>& nanValues, const int dims[3])
{
  UploadKey wanted;
  for (const auto& channel : channels)
  {
    wanted.emplace_back(channel.first, channel.first->GetMTime());
  }
  if (slot.Texture && slot.Key == wanted)
  {
    return true;
  }
  const int numComps = static_cast<int>(channels.size());
  std::vector<unsigned char> texels(
    static_cast<std::size_t>(dims[0]) * dims[1] * dims[2] * numComps);
  for (int c = 0; c < numComps; ++c)
  {
    Interleave(channels[c].first, channels[c].second, nanValues[c], numComps, c, texels);
  }
  slot.Texture = vtkSmartPointer<vtkTextureObject>::New();
  slot.Texture->SetContext(this->Context);
  slot.Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  slot.Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  slot.Texture->SetWrapR(vtkTextureObject::ClampToEdge);
  if (!slot.Texture->Create3DFromRaw(
        dims[0], dims[1], dims[2], numComps, VTK_UNSIGNED_CHAR, texels.data()))
  {
    slot = Slot();
    return false;
  }
  slot.Key = wanted;
  return true;
}

//------------------------------------------------------------------------------
bool ShadingTextures::Upload(vtkOpenGLRenderWindow* window, vtkDataArray* obscurance,
  vtkDataArray* spectral, vtkDataArray* saliency, const int dims[3], int interpolation)
{
  if (this->Context != window)
  {
    // Textures belong to one context; the old ones are freed in theirs.
    this->Release(nullptr);
    this->Context = window;
  }

  // NaN voxels: O = 1 as in vtkImageObscurance, saliency 0.
  std::vector<std::pair<vtkDataArray*, int>> fieldChannels = { { obscurance, 0 } };
  std::vector<unsigned char> fieldNaN = { 255 };
  if (saliency)
  {
    fieldChannels.emplace_back(saliency, 0);
    fieldNaN.push_back(0);
  }
  if (!this->UploadSlot(this->Field, fieldChannels, fieldNaN, dims))
  {
    return false;
  }
  if (spectral)
  {
    if (!this->UploadSlot(this->Spectral, { { spectral, 0 }, { spectral, 1 }, { spectral, 2 } },
          { 255, 255, 255 }, dims))
    {
      return false;
    }
  }
  else
  {
    this->Spectral = Slot();
  }

  const int filter = interpolation == VTK_NEAREST_INTERPOLATION ? vtkTextureObject::Nearest
                                                                : vtkTextureObject::Linear;
  for (vtkTextureObject* texture : { this->Field.Texture.Get(), this->Spectral.Texture.Get() })
  {
    if (texture)
    {
      texture->SetMinificationFilter(filter);
      texture->SetMagnificationFilter(filter);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void ShadingTextures::Activate()
{
  for (vtkTextureObject* texture : { this->Field.Texture.Get(), this->Spectral.Texture.Get() })
  {
    if (texture)
    {
      texture->Activate();
    }
  }
  this->Active = true;
}

//------------------------------------------------------------------------------
void ShadingTextures::Deactivate()
{
  if (!this->Active)
  {
    return;
  }
  for (vtkTextureObject* texture : { this->Field.Texture.Get(), this->Spectral.Texture.Get() })
  {
    if (texture)
    {
      texture->Deactivate();
    }
  }
  this->Active = false;
}

//------------------------------------------------------------------------------
int ShadingTextures::GetFieldUnit() const
{
  return this->Field.Texture ? this->Field.Texture->GetTextureUnit() : -1;
}

//------------------------------------------------------------------------------
int ShadingTextures::GetSpectralUnit() const
{
  return this->Spectral.Texture ? this->Spectral.Texture->GetTextureUnit() : -1;
}

//------------------------------------------------------------------------------
void ShadingTextures::Release(vtkOpenGLRenderWindow* window)
{
  if (window && this->Context && window != this->Context.GetPointer())
  {
    return;
  }
  for (vtkTextureObject* texture : { this->Field.Texture.Get(), this->Spectral.Texture.Get() })
  {
    if (texture && this->Context)
    {
      texture->ReleaseGraphicsResources(this->Context);
    }
  }
  this->Field = Slot();
  this->Spectral = Slot();
  this->Active = false;
  this->Context = nullptr;
}
} // namespace vtkObscuranceShading
