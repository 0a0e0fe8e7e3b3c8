// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkObscuranceShadingInputs.h
 * @brief  Private: the checks obscurance shading makes before a frame, and what they find.
 *
 * CheckShadingInputs looks at the GPU mapper that is about to render, its loaded volume
 * texture and the obscurance arrays, and returns either everything the frame needs (the
 * renderer, the arrays, their dimensions) or why the volume must render without
 * obscurance.  An obscurance on another grid is accepted when its texels cover the volume's
 * points (a coarse preview); the frame then maps texture coordinates between the two.
 * It changes nothing but the mapper's loaded texture (PreLoadData).
 */
#ifndef vtkObscuranceShadingInputs_h
#define vtkObscuranceShadingInputs_h

#include <string>
#include <vector>

class vtkDataArray;
class vtkGPUVolumeRayCastMapper;
class vtkImageData;
class vtkObject;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkSmartVolumeMapper;
class vtkVolume;

namespace vtkObscuranceShading
{
/// What the user asked for (the shading's settings that decide which arrays are read).
struct ShadingRequest
{
  vtkVolume* Volume = nullptr;
  vtkRenderer* Renderer = nullptr; // null: the volume's renderer whose window is current
  vtkImageData* ObscuranceImage = nullptr;
  vtkImageData* SaliencyImage = nullptr; // null: ObscuranceImage
  std::string ObscuranceArrayName;
  std::string SpectralObscuranceArrayName;
  std::string SaliencyArrayName;
  bool WantSaliency = false;
};

/// The outcome of the checks.
struct ShadingInputs
{
  enum Verdict
  {
    Ready, ///< every requirement holds
    Skip,  ///< render without obscurance this frame, silently (the mapper reports its own)
    Refuse ///< render without obscurance, and report Reason
  };
  Verdict Status = Skip;
  std::string Reason;
  vtkRenderer* Renderer = nullptr;
  vtkOpenGLRenderWindow* Window = nullptr;
  vtkDataArray* Obscurance = nullptr;
  vtkDataArray* Spectral = nullptr; // null: no spectral array
  vtkDataArray* Saliency = nullptr; // null: saliency not wanted, or no saliency array
  bool SaliencyMissing = false;     // wanted but the array is absent (a warning, not a refusal)
  int Dims[3] = { 0, 0, 0 };
  // Volume texture coordinate to obscurance texture coordinate (identity for the volume's
  // own dimensions; an affine map for an obscurance on a coarser grid that covers it).
  float TextureScale[3] = { 1.f, 1.f, 1.f };
  float TextureShift[3] = { 0.f, 0.f, 0.f };
};

/// Checks `request` against the GPU mapper `caller` that is about to render.
ShadingInputs CheckShadingInputs(vtkObject* caller, const ShadingRequest& request);

/// The GPU mappers that render for `smart` (full and low resolution).
std::vector<vtkGPUVolumeRayCastMapper*> GetGPUMappers(vtkSmartVolumeMapper* smart);
} // namespace vtkObscuranceShading

#endif
// VTK-HeaderTest-Exclude: vtkObscuranceShadingInputs.h
