# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Private: the 3D textures of obscurance shading (upload, bind, release).

The Python twin of Rendering/vtkObscuranceShadingTextures.cxx.  The field texture holds the
obscurance (R) and, when saliency drives the opacity, the saliency (G); the spectral texture
the RGB spectral obscurance.  Values are clamped to [0, 1] and stored as 8-bit normalised
texels, so 1 stays exactly 1.  A texture is uploaded again only when one of its arrays
changed.  One OpenGL context at a time.
"""

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_NEAREST_INTERPOLATION, VTK_UNSIGNED_CHAR
from vtkmodules.vtkRenderingOpenGL2 import vtkTextureObject


def to_unorm8(array, component, nan_value):
    """Component `component` of the vtkDataArray `array` as 8-bit normalised texels of
    values expected in [0, 1]; NaN gives nan_value."""
    values = vtk_to_numpy(array)
    if values.ndim > 1:
        values = values[:, component]
    values = values.astype(np.float64, copy=False)
    texels = np.floor(np.clip(values, 0.0, 1.0) * 255.0 + 0.5)
    texels[np.isnan(values)] = nan_value
    return texels.astype(np.uint8)


def _same(a, b):
    """True when a and b wrap the same VTK object (wrappers may be rebuilt)."""
    if a is None or b is None:
        return a is b
    return a.GetAddressAsString("vtkObject") == b.GetAddressAsString("vtkObject")


class _Slot:
    """A texture and the arrays (address, modification time) it was made from."""

    def __init__(self):
        self.texture = None
        self.key = None


class ShadingTextures:
    """The obscurance textures of one OpenGL context."""

    def __init__(self):
        self._context = None
        self._field = _Slot()  # R: obscurance, G: saliency (when on)
        self._spectral = _Slot()  # RGB spectral obscurance
        self._active = False

    @property
    def context(self):
        """The render window whose context holds the textures (None before an upload)."""
        return self._context

    def _upload_slot(self, slot, channels, nan_values, dims):
        wanted = [(array.GetAddressAsString("vtkDataArray"), array.GetMTime())
                  for array, _ in channels]
        if slot.texture is not None and slot.key == wanted:
            return True
        texels = np.empty((dims[0] * dims[1] * dims[2], len(channels)), dtype=np.uint8)
        for c, (array, component) in enumerate(channels):
            texels[:, c] = to_unorm8(array, component, nan_values[c])
        texture = vtkTextureObject()
        texture.SetContext(self._context)
        texture.SetWrapS(vtkTextureObject.ClampToEdge)
        texture.SetWrapT(vtkTextureObject.ClampToEdge)
        texture.SetWrapR(vtkTextureObject.ClampToEdge)
        if not texture.Create3DFromRaw(dims[0], dims[1], dims[2], len(channels),
                                       VTK_UNSIGNED_CHAR, np.ascontiguousarray(texels)):
            slot.texture, slot.key = None, None
            return False
        if slot.texture is not None:
            slot.texture.ReleaseGraphicsResources(self._context)
        slot.texture, slot.key = texture, wanted
        return True

    def upload(self, window, obscurance, spectral, saliency, dims, interpolation):
        """Creates or refreshes the textures in `window`'s context; `spectral` and `saliency`
        may be None.  False when OpenGL refused a texture."""
        if not _same(self._context, window):
            # Textures belong to one context; the old ones are freed in theirs.
            self.release(None)
            self._context = window
        # NaN voxels: O = 1 as in vtkImageObscurance, saliency 0.
        channels, nan_values = [(obscurance, 0)], [255]
        if saliency is not None:
            channels.append((saliency, 0))
            nan_values.append(0)
        if not self._upload_slot(self._field, channels, nan_values, dims):
            return False
        if spectral is not None:
            if not self._upload_slot(self._spectral, [(spectral, 0), (spectral, 1), (spectral, 2)],
                                     [255, 255, 255], dims):
                return False
        elif self._spectral.texture is not None:
            self._spectral.texture.ReleaseGraphicsResources(self._context)
            self._spectral = _Slot()
        mode = (vtkTextureObject.Nearest if interpolation == VTK_NEAREST_INTERPOLATION
                else vtkTextureObject.Linear)
        for texture in self._textures():
            texture.SetMinificationFilter(mode)
            texture.SetMagnificationFilter(mode)
        return True

    def _textures(self):
        return [s.texture for s in (self._field, self._spectral) if s.texture is not None]

    def activate(self):
        """Binds the textures to texture units of their own (for one render)."""
        for texture in self._textures():
            texture.Activate()
        self._active = True

    def deactivate(self):
        """Undoes activate; nothing when not active."""
        if not self._active:
            return
        for texture in self._textures():
            texture.Deactivate()
        self._active = False

    def field_unit(self):
        """Texture unit of the field texture after activate (-1 without one)."""
        return self._field.texture.GetTextureUnit() if self._field.texture is not None else -1

    def spectral_unit(self):
        """Texture unit of the spectral texture after activate (-1 without one)."""
        return self._spectral.texture.GetTextureUnit() if self._spectral.texture is not None else -1

    def release(self, window=None):
        """Frees the textures in their context (when `window` is it, or None)."""
        if window is not None and self._context is not None and not _same(window, self._context):
            return
        if self._context is not None:
            for texture in self._textures():
                texture.ReleaseGraphicsResources(self._context)
        self._field = _Slot()
        self._spectral = _Slot()
        self._active = False
        self._context = None
