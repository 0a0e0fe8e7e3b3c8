// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkObscuranceShadingTextures.h
 * @brief  Private: the 3D textures of obscurance shading (upload, bind, release).
 *
 * The field texture holds the obscurance (R) and, when saliency drives the opacity, the
 * saliency (G); the spectral texture the RGB spectral obscurance.  Values are clamped to
 * [0, 1] and stored as 8-bit normalised texels, so 1 stays exactly 1.  A texture is
 * uploaded again only when one of its arrays changed.  One OpenGL context at a time.
 */
#ifndef vtkObscuranceShadingTextures_h
#define vtkObscuranceShadingTextures_h

#include "vtkSmartPointer.h" // for the textures
#include "vtkType.h"         // for vtkMTimeType
#include "vtkWeakPointer.h"  // for the context

#include <utility>
#include <vector>

class vtkDataArray;
class vtkOpenGLRenderWindow;
class vtkTextureObject;

namespace vtkObscuranceShading
{
class ShadingTextures
{
public:
  ShadingTextures();
  ~ShadingTextures();

  /**
   * Creates or refreshes the textures in `window`'s context; `spectral` and `saliency` may be
   * null.  False when OpenGL refused a texture.
   */
  bool Upload(vtkOpenGLRenderWindow* window, vtkDataArray* obscurance, vtkDataArray* spectral,
    vtkDataArray* saliency, const int dims[3], int interpolation);

  /// Binds the textures to texture units of their own (for one render).
  void Activate();
  /// Undoes Activate; nothing when not active.
  void Deactivate();

  /// Texture units after Activate (-1 without a texture).
  int GetFieldUnit() const;
  int GetSpectralUnit() const;

  /// Frees the textures in their context (when `window` is it, or null).
  void Release(vtkOpenGLRenderWindow* window);

private:
  /// The arrays behind a texture and their modification times.
  using UploadKey = std::vector<std::pair<const void*, vtkMTimeType>>;
  struct Slot
  {
    vtkSmartPointer<vtkTextureObject> Texture;
    UploadKey Key;
  };
  bool UploadSlot(Slot& slot, const std::vector<std::pair<vtkDataArray*, int>>& channels,
    const std::vector<unsigned char>& nanValues, const int dims[3]);

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  Slot Field;    // R: obscurance, G: saliency (when on)
  Slot Spectral; // RGB spectral obscurance
  bool Active = false;
};
} // namespace vtkObscuranceShading

#endif
// VTK-HeaderTest-Exclude: vtkObscuranceShadingTextures.h
