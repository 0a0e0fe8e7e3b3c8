// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceShadingInputs.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMultiVolume.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeInputHelper.h"
#include "vtkVolumeTexture.h"

#include "vtkMatrix3x3.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vtkObscuranceShading
{
namespace
{
vtkDataArray* FindPointArray(vtkImageData* image, const std::string& name)
{
  return image ? image->GetPointData()->GetArray(name.c_str()) : nullptr;
}

/// vtkSmartVolumeMapper keeps its GPU mappers protected (9.1 has no getter for the
/// low-resolution one); a derived class may name them, and member pointers read them from
/// any instance without a cast.
struct SmartMapperAccess : public vtkSmartVolumeMapper
{
  static std::vector<vtkGPUVolumeRayCastMapper*> Get(vtkSmartVolumeMapper* smart)
  {
    std::vector<vtkGPUVolumeRayCastMapper*> mappers;
    for (auto member : { &SmartMapperAccess::GPUMapper, &SmartMapperAccess::GPULowResMapper })
    {
      if (vtkGPUVolumeRayCastMapper* mapper = smart->*member)
      {
        mappers.push_back(mapper);
      }
    }
    return mappers;
  }
};

/// The renderer drawing the volume now: the one among its consumers whose window is current.
vtkRenderer* FindRenderer(vtkVolume* volume)
{
  vtkRenderer* fallback = nullptr;
  for (int i = 0; i < volume->GetNumberOfConsumers(); ++i)
  {
    vtkRenderer* ren = vtkRenderer::SafeDownCast(volume->GetConsumer(i));
    if (!ren || !vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()))
    {
      continue;
    }
    if (ren->GetRenderWindow()->IsCurrent())
    {
      return ren;
    }
    fallback = fallback ? fallback : ren;
  }
  return fallback;
}

/**
 * The affine map from the volume texture's coordinates to those of an obscurance texture on
 * another grid (a coarse preview): both are point data, texel i centred at (i + 0.5) / n.
 * False when the obscurance's texels do not cover the volume's points or the grids are not
 * parallel.
 */
bool TextureTransform(vtkImageData* volume, const int volumeSize[3], vtkImageData* obscurance,
  float scale[3], float shift[3])
{
  const double* a = volume->GetDirectionMatrix()->GetData();
  const double* b = obscurance->GetDirectionMatrix()->GetData();
  for (int i = 0; i < 9; ++i)
  {
    if (std::abs(a[i] - b[i]) > 1e-9)
    {
      return false;
    }
  }
  int dims[3];
  obscurance->GetDimensions(dims);
  for (int c = 0; c < 3; ++c)
  {
    const double s = volume->GetSpacing()[c], sc = obscurance->GetSpacing()[c];
    const double first = volume->GetOrigin()[c] + volume->GetExtent()[2 * c] * s;
    const double firstCoarse = obscurance->GetOrigin()[c] + obscurance->GetExtent()[2 * c] * sc;
    const int n = volumeSize[c], N = dims[c];
    if (!(s > 0.0) || !(sc > 0.0))
    {
      return false;
    }
    const double tolerance = 1e-6 * std::max(s * n, sc * N);
    const double low = firstCoarse - 0.5 * sc, high = firstCoarse + (N - 0.5) * sc;
    if (low > first + tolerance || high < first + (n - 1) * s - tolerance)
    {
      return false;
    }
    scale[c] = static_cast<float>(n * s / (N * sc));
    shift[c] = static_cast<float>((first - 0.5 * s - firstCoarse + 0.5 * sc) / (N * sc));
  }
  return true;
}

ShadingInputs Refusal(const std::string& why)
{
  ShadingInputs inputs;
  inputs.Status = ShadingInputs::Refuse;
  inputs.Reason = why;
  return inputs;
}
} // namespace

//------------------------------------------------------------------------------
std::vector<vtkGPUVolumeRayCastMapper*> GetGPUMappers(vtkSmartVolumeMapper* smart)
{
  return SmartMapperAccess::Get(smart);
}

//------------------------------------------------------------------------------
ShadingInputs CheckShadingInputs(vtkObject* caller, const ShadingRequest& request)
{
  auto* mapper = vtkOpenGLGPUVolumeRayCastMapper::SafeDownCast(caller);
  if (!mapper)
  {
    return Refusal(std::string("the GPU mapper is a ") + caller->GetClassName() +
      ", not a vtkOpenGLGPUVolumeRayCastMapper (is vtk_module_autoinit missing for "
      "VTK::RenderingVolumeOpenGL2?)");
  }
  vtkRenderer* ren = request.Renderer ? request.Renderer : FindRenderer(request.Volume);
  if (!ren || !vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()))
  {
    // Not in a renderer we can see (e.g. inside an assembly): nothing to bind to.
    return Refusal("the volume is not directly in a renderer of an OpenGL render window "
                   "(SetRenderer names the renderer of a volume drawn inside another prop)");
  }
  if (vtkMultiVolume::SafeDownCast(request.Volume) || mapper->GetInputCount() > 1)
  {
    return Refusal("multi-volume rendering (vtkMultiVolume) is not supported");
  }

  ShadingInputs skip; // Skip: the mapper reports its own problem, or has nothing to draw
  // Load the volume texture now (the mapper would right after this event) so that its
  // dimensions and block layout are known before anything is drawn.
  if (!mapper->PreLoadData(ren, request.Volume))
  {
    return skip;
  }
  if (!vtkImageData::SafeDownCast(mapper->GetInput()))
  {
    return Refusal(std::string("the mapper's input is a ") + mapper->GetInput()->GetClassName() +
      "; obscurance shading needs vtkImageData");
  }
  auto inputIt = mapper->AssembledInputs.find(0);
  if (inputIt == mapper->AssembledInputs.end() || !inputIt->second.Texture)
  {
    return skip;
  }
  vtkVolumeTexture* volumeTexture = inputIt->second.Texture;
  const auto& partitions = volumeTexture->GetPartitions();
  if (partitions[0] > 1 || partitions[1] > 1 || partitions[2] > 1)
  {
    // VTK marks a texture split into blocks as uploaded only when its blocks are drawn, so
    // the render that follows would load it a second time before sorting its blocks, which
    // throws (vtkVolumeTexture::ClearBlocks).  The blocks are loaded when drawn anyway.
    volumeTexture->UploadTime.Modified();
    std::ostringstream why;
    why << "the mapper splits the volume into " << partitions[0] << " x " << partitions[1] << " x "
        << partitions[2]
        << " blocks (vtkOpenGLGPUVolumeRayCastMapper::SetPartitions); obscurance shading "
           "samples its textures at the block's texture coordinate and needs a single block";
    return Refusal(why.str());
  }
  if (!volumeTexture->GetCurrentBlock())
  {
    return skip;
  }
  const auto& textureSize = volumeTexture->GetCurrentBlock()->TextureSize;

  ShadingInputs inputs;
  vtkImageData* image = request.ObscuranceImage;
  image->GetDimensions(inputs.Dims);
  const int* dims = inputs.Dims;
  inputs.Obscurance = FindPointArray(image, request.ObscuranceArrayName);
  if (!inputs.Obscurance || inputs.Obscurance->GetNumberOfComponents() != 1)
  {
    return Refusal(
      "ObscuranceImage has no one-component point array '" + request.ObscuranceArrayName + "'");
  }
  const bool sameDims =
    dims[0] == textureSize[0] && dims[1] == textureSize[1] && dims[2] == textureSize[2];
  const int volumeSize[3] = { textureSize[0], textureSize[1], textureSize[2] };
  if (!sameDims &&
    (volumeTexture->IsCellData ||
      !TextureTransform(vtkImageData::SafeDownCast(mapper->GetInput()), volumeSize, image,
        inputs.TextureScale, inputs.TextureShift)))
  {
    std::ostringstream why;
    why << "ObscuranceImage has dimensions " << dims[0] << " x " << dims[1] << " x " << dims[2]
        << " but the volume texture has " << textureSize[0] << " x " << textureSize[1] << " x "
        << textureSize[2]
        << (volumeTexture->IsCellData
               ? " (cell scalars; the obscurance must be point data of the volume's dimensions)"
               : ", and its grid does not cover the volume's points (an obscurance on another "
                 "grid needs the volume's direction matrix and texels that cover its bounds)");
    return Refusal(why.str());
  }
  inputs.Spectral = FindPointArray(image, request.SpectralObscuranceArrayName);
  if (inputs.Spectral && inputs.Spectral->GetNumberOfComponents() != 3)
  {
    return Refusal(
      "the point array '" + request.SpectralObscuranceArrayName + "' must have three components");
  }
  if (request.WantSaliency)
  {
    vtkImageData* saliencyImage = request.SaliencyImage ? request.SaliencyImage : image;
    inputs.Saliency = FindPointArray(saliencyImage, request.SaliencyArrayName);
    if (inputs.Saliency)
    {
      int saliencyDims[3];
      saliencyImage->GetDimensions(saliencyDims);
      if (inputs.Saliency->GetNumberOfComponents() != 1 || saliencyDims[0] != dims[0] ||
        saliencyDims[1] != dims[1] || saliencyDims[2] != dims[2])
      {
        return Refusal("the saliency array '" + request.SaliencyArrayName +
          "' must have one component and the obscurance's dimensions");
      }
    }
    inputs.SaliencyMissing = inputs.Saliency == nullptr;
  }
  inputs.Renderer = ren;
  inputs.Window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  inputs.Status = ShadingInputs::Ready;
  return inputs;
}
} // namespace vtkObscuranceShading
