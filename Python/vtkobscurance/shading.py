# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Obscurance shading of a vtkVolume for pip's VTK (9.3 to 9.7), in pure Python.

``vtkObscuranceVolumeShading`` is the Python twin of the C++ class of the same name
(Rendering/vtkObscuranceVolumeShading.h): same methods, defaults and behaviour, for users of
the PyPI ``vtk`` wheels, which ship no C++ headers to build the C++ class against.  It
installs the GLSL of vtkObscuranceVolumeShadingFS.glsl as vtkShaderProperty replacements on
the volume and uploads the obscurance as 8-bit 3D textures; it needs only ``vtk`` and numpy.

    shading = vtkObscuranceVolumeShading()
    shading.SetVolume(volume)                 # mapper: vtkGPUVolumeRayCastMapper
    shading.SetObscuranceImage(image)         # point array "Obscurance", in [0, 1]
    window.Render()                           # installs itself on the first frame
    shading.SetLowHigh(0.4, 0.6)              # next frame, no shader rebuild

Differences from the C++ class, all forced by what pip's VTK exposes to Python:
- a vtkSmartVolumeMapper is refused (its GPU mapper is protected): use a
  vtkGPUVolumeRayCastMapper (PyVista: ``add_volume(..., mapper="gpu")``);
- the mapper's partitions have no getter: only SetPartitions calls made from Python after
  SetVolume are seen (and refused);
- each generated ray-cast shader is checked for every replacement: a VTK whose shader text
  no longer matches is reported once (ObscuranceShadingWarning) instead of rendering
  silently unshaded.  On VTK >= 9.4 AmbientOnly uses the sections MatchAmbientTerm94 /
  AmbientTerm94 (VTK renamed in_ambient[component] to in_ambient[lightingComponent]).
Messages (refusals and warnings) are Python warnings of class ObscuranceShadingWarning, each
said once per reason; GetRefusalReason() returns the current refusal.
"""

import math
import warnings
import weakref

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import (VTK_LINEAR_INTERPOLATION, VTK_NEAREST_INTERPOLATION,
                                      VTK_OBJECT, vtkCommand, vtkObject, vtkVersion)
from vtkmodules.vtkCommonDataModel import vtkImageData
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (the GPU mapper's OpenGL override)

try:
    from . import _core
    from . import _shader_replacements as _repl
    from . import _shading_inputs as _inputs
    from . import _shading_textures as _textures
except ImportError:  # imported as a top-level module from this folder
    import _core
    import _shader_replacements as _repl
    import _shading_inputs as _inputs
    import _shading_textures as _textures

__all__ = ["vtkObscuranceVolumeShading", "ObscuranceShadingWarning"]


class ObscuranceShadingWarning(UserWarning):
    """A refusal or a warning of vtkObscuranceVolumeShading (each said once per reason)."""


def _weak_callback(obj, method_name, with_calldata=False):
    """An observer that calls obj.method_name without keeping obj alive."""
    ref = weakref.ref(obj)

    if with_calldata:
        @calldata_type(VTK_OBJECT)
        def callback(caller, event, calldata=None):  # None: no program (a failed compile)
            target = ref()
            if target is not None:
                getattr(target, method_name)(caller, calldata)
    else:
        def callback(caller, event):
            target = ref()
            if target is not None:
                getattr(target, method_name)(caller, None)
    return callback


def _clamp(value, low, high):
    return min(max(value, low), high)


class vtkObscuranceVolumeShading(vtkObject):
    """Obscurance shading for a vtkVolume drawn by vtkGPUVolumeRayCastMapper.

    Shading of a sample with VTK's colour C and the obscurance O' after the Low/High mapping:
    Modulate C O' (AmbientOnly: only VTK's ambient term times O'); Spectral C times the RGB
    spectral obscurance; ObscuranceOnly the grey O' itself.  Saliency scales the opacity
    (Multiply: x S; ThresholdGain: 0 below the threshold, x gain above).  See the C++
    header for the full description; defaults and ranges are the same.
    """

    # ShadingModes
    Modulate = 0
    Spectral = 1
    ObscuranceOnly = 2
    # SaliencyOpacityModes
    NoSaliency = 0
    Multiply = 1
    ThresholdGain = 2

    def __init__(self):
        super().__init__()
        self._volume = None
        self._obscurance_image = None
        self._saliency_image = None
        self._obscurance_connection = None
        self._saliency_connection = None
        self._renderer = None
        # The filters' names, as the core defines them.
        self._obscurance_array_name = _core.OBSCURANCE_ARRAY_NAME
        self._spectral_array_name = _core.SPECTRAL_OBSCURANCE_ARRAY_NAME
        self._saliency_array_name = _core.SALIENCY_ARRAY_NAME
        self._interpolation_type = VTK_LINEAR_INTERPOLATION
        self._enabled = True
        self._mode = self.Modulate
        self._ambient_only = False
        self._low = 0.0
        self._high = 1.0
        self._saliency_opacity_mode = self.NoSaliency
        self._saliency_threshold = 0.2
        self._saliency_gain = 1.0
        # Internals.
        self._observed_volume = None
        self._volume_tag = None
        self._observed_mappers = []  # (mapper, [observer tags])
        self._replacements = _repl.ShaderReplacements()
        self._textures = _textures.ShadingTextures()
        self._active = False
        self._refusal_reason = ""
        self._warned = set()
        self._warned_spectral = False
        self._warned_saliency = False
        self._checked_shader = None  # (features, shader hash) last checked
        self._incompatible = None  # (property address, features) whose shader check failed

    def __del__(self):
        try:
            self._uninstall()
            self._volume = None
            self._update_observers()
            self._textures.release(None)
        except Exception:  # interpreter shutdown: VTK may be gone already
            pass

    # ----------------------------------------------------------------- inputs
    def SetVolume(self, volume):
        """The volume to shade (mapper: vtkGPUVolumeRayCastMapper).  Default None."""
        if _same(volume, self._volume):
            return
        self._uninstall()  # the old volume renders as it did before us
        self._volume = volume
        self._refusal_reason = ""
        self._incompatible = None
        self._update_observers()
        self.Modified()

    def GetVolume(self):
        return self._volume

    def SetObscuranceImage(self, image):
        """The obscurance image: a one-component point array ObscuranceArrayName in [0, 1]
        on the volume's grid (or on a coarser one that covers it), optionally
        SpectralObscuranceArrayName (three components) and SaliencyArrayName.  Default None."""
        if not _same(image, self._obscurance_image):
            self._obscurance_image = image
            self.Modified()

    def GetObscuranceImage(self):
        return self._obscurance_image

    def SetObscuranceConnection(self, output):
        """The obscurance image as a pipeline connection, updated at the start of every
        frame; used instead of ObscuranceImage when set.  Default None."""
        if not _same(output, self._obscurance_connection):
            self._obscurance_connection = output
            self.Modified()

    def GetObscuranceConnection(self):
        return self._obscurance_connection

    def SetSaliencyImage(self, image):
        """An image with the point array SaliencyArrayName; None: ObscuranceImage's."""
        if not _same(image, self._saliency_image):
            self._saliency_image = image
            self.Modified()

    def GetSaliencyImage(self):
        return self._saliency_image

    def SetSaliencyConnection(self, output):
        """The saliency image as a pipeline connection, updated before each frame."""
        if not _same(output, self._saliency_connection):
            self._saliency_connection = output
            self.Modified()

    def GetSaliencyConnection(self):
        return self._saliency_connection

    def SetRenderer(self, renderer):
        """The renderer that draws Volume; None (default): the one among the volume's
        consumers whose window is current."""
        if not _same(renderer, self._renderer):
            self._renderer = renderer
            self.Modified()

    def GetRenderer(self):
        return self._renderer

    # ------------------------------------------------------------ array names
    def _set_attr(self, name, value):
        if getattr(self, name) != value:
            setattr(self, name, value)
            self.Modified()

    def SetObscuranceArrayName(self, name):
        """Default "Obscurance"."""
        self._set_attr("_obscurance_array_name", str(name) if name is not None else "")

    def GetObscuranceArrayName(self):
        return self._obscurance_array_name

    def SetSpectralObscuranceArrayName(self, name):
        """Default "SpectralObscurance"."""
        self._set_attr("_spectral_array_name", str(name) if name is not None else "")

    def GetSpectralObscuranceArrayName(self):
        return self._spectral_array_name

    def SetSaliencyArrayName(self, name):
        """Default "Saliency"."""
        self._set_attr("_saliency_array_name", str(name) if name is not None else "")

    def GetSaliencyArrayName(self):
        return self._saliency_array_name

    # -------------------------------------------------------------- settings
    def SetInterpolationType(self, value):
        """VTK_LINEAR_INTERPOLATION (default) or VTK_NEAREST_INTERPOLATION (clamped)."""
        self._set_attr("_interpolation_type",
                       _clamp(int(value), VTK_NEAREST_INTERPOLATION, VTK_LINEAR_INTERPOLATION))

    def GetInterpolationType(self):
        return self._interpolation_type

    def SetInterpolationTypeToNearest(self):
        self.SetInterpolationType(VTK_NEAREST_INTERPOLATION)

    def SetInterpolationTypeToLinear(self):
        self.SetInterpolationType(VTK_LINEAR_INTERPOLATION)

    def SetEnabled(self, value):
        """On (default): shade; off: every replacement and uniform is removed."""
        self._set_attr("_enabled", bool(value))

    def GetEnabled(self):
        return self._enabled

    def EnabledOn(self):
        self.SetEnabled(True)

    def EnabledOff(self):
        self.SetEnabled(False)

    def SetMode(self, value):
        """Modulate (default), Spectral or ObscuranceOnly (clamped); a uniform."""
        self._set_attr("_mode", _clamp(int(value), self.Modulate, self.ObscuranceOnly))

    def GetMode(self):
        return self._mode

    def SetModeToModulate(self):
        self.SetMode(self.Modulate)

    def SetModeToSpectral(self):
        self.SetMode(self.Spectral)

    def SetModeToObscuranceOnly(self):
        self.SetMode(self.ObscuranceOnly)

    def GetModeAsString(self):
        return {self.Spectral: "Spectral", self.ObscuranceOnly: "ObscuranceOnly"}.get(
            self._mode, "Modulate")

    def SetAmbientOnly(self, value):
        """Off (default): the whole colour times O (eq. 5); on: only VTK's ambient term.
        Changing it rebuilds the shader once."""
        self._set_attr("_ambient_only", bool(value))

    def GetAmbientOnly(self):
        return self._ambient_only

    def AmbientOnlyOn(self):
        self.SetAmbientOnly(True)

    def AmbientOnlyOff(self):
        self.SetAmbientOnly(False)

    def SetLow(self, low):
        """Low threshold in [0, High] (default 0); a NaN is ignored with a warning."""
        if math.isnan(low):
            self._warn("Low is NaN: ignored")
            return
        self._set_attr("_low", min(max(float(low), 0.0), self._high))

    def GetLow(self):
        return self._low

    def SetHigh(self, high):
        """High threshold in [Low, 1] (default 1); a NaN is ignored with a warning."""
        if math.isnan(high):
            self._warn("High is NaN: ignored")
            return
        self._set_attr("_high", max(min(float(high), 1.0), self._low))

    def GetHigh(self):
        return self._high

    def SetLowHigh(self, low, high):
        """Both thresholds: High clamped to [0, 1] first, then Low to [0, High]."""
        if math.isnan(low) or math.isnan(high):
            self._warn("Low or High is NaN: ignored")
            return
        high = _clamp(float(high), 0.0, 1.0)
        low = _clamp(float(low), 0.0, high)
        if (low, high) != (self._low, self._high):
            self._low, self._high = low, high
            self.Modified()

    def SetSaliencyOpacityMode(self, value):
        """NoSaliency (default), Multiply or ThresholdGain (clamped)."""
        self._set_attr("_saliency_opacity_mode",
                       _clamp(int(value), self.NoSaliency, self.ThresholdGain))

    def GetSaliencyOpacityMode(self):
        return self._saliency_opacity_mode

    def SetSaliencyOpacityModeToNone(self):
        self.SetSaliencyOpacityMode(self.NoSaliency)

    def SetSaliencyOpacityModeToMultiply(self):
        self.SetSaliencyOpacityMode(self.Multiply)

    def SetSaliencyOpacityModeToThresholdGain(self):
        self.SetSaliencyOpacityMode(self.ThresholdGain)

    def GetSaliencyOpacityModeAsString(self):
        return {self.Multiply: "Multiply", self.ThresholdGain: "ThresholdGain"}.get(
            self._saliency_opacity_mode, "NoSaliency")

    def SetSaliencyThreshold(self, value):
        """ThresholdGain: samples with saliency below it become transparent.  Default 0.2."""
        self._set_attr("_saliency_threshold", _clamp(float(value), 0.0, 1.0))

    def GetSaliencyThreshold(self):
        return self._saliency_threshold

    def SetSaliencyGain(self, value):
        """ThresholdGain: opacity factor of the other samples.  Default 1, in [0, 1000]."""
        self._set_attr("_saliency_gain", _clamp(float(value), 0.0, 1000.0))

    def GetSaliencyGain(self):
        return self._saliency_gain

    # ----------------------------------------------------------------- state
    def IsActive(self):
        """True after a frame in which every requirement held and the replacements were
        installed."""
        return self._active

    def GetRefusalReason(self):
        """The reason of the last refusal, empty when none."""
        return self._refusal_reason

    def ReleaseGraphicsResources(self, window):
        """Releases the textures (safe to call anytime)."""
        self._textures.release(window)

    def __str__(self):
        fields = [
            ("Volume", self._volume is not None),
            ("ObscuranceImage", self._obscurance_image is not None),
            ("ObscuranceArrayName", self._obscurance_array_name),
            ("SpectralObscuranceArrayName", self._spectral_array_name),
            ("SaliencyArrayName", self._saliency_array_name),
            ("InterpolationType", "Nearest" if self._interpolation_type == VTK_NEAREST_INTERPOLATION
             else "Linear"),
            ("Enabled", self._enabled), ("Mode", self.GetModeAsString()),
            ("AmbientOnly", self._ambient_only), ("Low", self._low), ("High", self._high),
            ("SaliencyOpacityMode", self.GetSaliencyOpacityModeAsString()),
            ("SaliencyThreshold", self._saliency_threshold), ("SaliencyGain", self._saliency_gain),
            ("Active", self._active), ("RefusalReason", self._refusal_reason or "(none)"),
        ]
        return "vtkObscuranceVolumeShading (Python)\n" + "".join(
            "  %s: %s\n" % field for field in fields)

    # ------------------------------------------------------------- internals
    def _warn(self, message):
        warnings.warn(message, ObscuranceShadingWarning, stacklevel=3)

    def _warn_once(self, message):
        if message not in self._warned:
            self._warned.add(message)
            self._warn(message)

    def _update_observers(self):
        if not _same(self._observed_volume, self._volume):
            if self._observed_volume is not None:
                self._observed_volume.RemoveObserver(self._volume_tag)
            self._observed_volume = self._volume
            self._volume_tag = None
            if self._volume is not None:
                self._volume_tag = self._volume.AddObserver(
                    vtkCommand.ModifiedEvent, _weak_callback(self, "_on_volume_modified"))

        mapper = self._volume.GetMapper() if self._volume is not None else None
        gpu = mapper if mapper is not None and mapper.IsA("vtkGPUVolumeRayCastMapper") else None
        if mapper is not None and gpu is None:
            if mapper.IsA("vtkSmartVolumeMapper"):
                why = ("the volume's mapper is a vtkSmartVolumeMapper, whose GPU mapper pip's VTK "
                       "does not expose to Python; obscurance shading needs a "
                       "vtkGPUVolumeRayCastMapper (PyVista: add_volume(..., mapper='gpu'))")
            else:
                why = ("the volume's mapper is a %s; obscurance shading needs a "
                       "vtkGPUVolumeRayCastMapper" % mapper.GetClassName())
            if why != self._refusal_reason:
                self._warn(why)
                self._refusal_reason = why

        observed = [m for m, _ in self._observed_mappers]
        if len(observed) == (gpu is not None) and all(_same(m, gpu) for m in observed):
            return
        for m, tags in self._observed_mappers:
            for tag in tags:
                m.RemoveObserver(tag)
        self._observed_mappers = []
        if gpu is not None:
            _inputs.watch_partitions(gpu)
            tags = [
                gpu.AddObserver(vtkCommand.VolumeMapperRenderStartEvent,
                                _weak_callback(self, "_on_render_start")),
                gpu.AddObserver(vtkCommand.VolumeMapperRenderEndEvent,
                                _weak_callback(self, "_on_render_end")),
                gpu.AddObserver(vtkCommand.UpdateShaderEvent,
                                _weak_callback(self, "_on_update_shader", with_calldata=True)),
            ]
            self._observed_mappers.append((gpu, tags))

    def _on_volume_modified(self, caller, calldata):
        # A new mapper or a new shader property: follow it.
        self._update_observers()
        installed_on = self._replacements.shader_property
        if (self._replacements.is_installed() and self._volume is not None
                and not _same(installed_on, self._volume.GetShaderProperty())):
            self._uninstall()

    def _uninstall(self):
        self._active = False
        self._replacements.uninstall()
        self._checked_shader = None

    def _refuse(self, why):
        if why != self._refusal_reason:
            self._warn(why + "; the volume renders without obscurance")
            self._refusal_reason = why
        self._uninstall()

    def _update_images(self):
        """The images of this frame: from the connections when set (updated), else as given;
        None when a connection failed (refused)."""
        images = {"ObscuranceConnection": self._obscurance_image,
                  "SaliencyConnection": self._saliency_image}
        for name, output in (("ObscuranceConnection", self._obscurance_connection),
                             ("SaliencyConnection", self._saliency_connection)):
            producer = output.GetProducer() if output is not None else None
            if producer is None:
                continue
            port = output.GetIndex()
            if not producer.GetExecutive().Update(port):
                self._refuse("the update of %s (%s) failed" % (name, producer.GetClassName()))
                return None
            data = producer.GetOutputDataObject(port)
            if not isinstance(data, vtkImageData):
                self._refuse("%s produces a %s, not a vtkImageData" % (
                    name, data.GetClassName() if data is not None else "null data object"))
                return None
            images[name] = data
        return images["ObscuranceConnection"], images["SaliencyConnection"]

    def _on_render_start(self, mapper, calldata):
        self._active = False
        has_obscurance = (self._obscurance_image is not None
                          or self._obscurance_connection is not None)
        if not self._enabled or self._volume is None or not has_obscurance:
            self._uninstall()
            return

        # 1. Validation: everything this frame needs, or why it renders without obscurance.
        images = self._update_images()
        if images is None:
            return
        request = _inputs.ShadingRequest(
            self._volume, self._renderer, images[0], images[1], self._obscurance_array_name,
            self._spectral_array_name, self._saliency_array_name,
            self._saliency_opacity_mode != self.NoSaliency)
        inputs = _inputs.check_shading_inputs(mapper, request)
        if inputs.status == _inputs.SKIP:
            self._uninstall()
            return
        if inputs.status == _inputs.REFUSE:
            self._refuse(inputs.reason)
            return
        if inputs.saliency_missing and not self._warned_saliency:
            self._warn("SaliencyOpacityMode is %s but there is no saliency array '%s': opacity "
                       "is not changed" % (self.GetSaliencyOpacityModeAsString(),
                                           self._saliency_array_name))
        self._warned_saliency = inputs.saliency_missing

        features = _repl.Features(inputs.spectral is not None, inputs.saliency is not None,
                                  self._ambient_only)
        prop = self._volume.GetShaderProperty()
        if self._incompatible == (prop.GetAddressAsString("vtkObject"), features):
            self._uninstall()  # this VTK's shader lacks a text we replace (reported once)
            return

        # 2. Texture upload (only what changed).
        if not self._textures.upload(inputs.window, inputs.obscurance, inputs.spectral,
                                     inputs.saliency, inputs.dims, self._interpolation_type):
            self._refuse("could not create the obscurance textures")
            return
        self._refusal_reason = ""

        # 3. Replacements: installed again only when a feature or the shader property changed.
        if not self._replacements.is_installed(prop, features):
            self._replacements.install(prop, features)
            self._checked_shader = None

        # 4. Per-frame state: the textures bound for the whole render, the uniforms (the
        # mapper uploads custom uniforms on every draw, rebuild or not).
        self._textures.activate()
        self._set_frame_uniforms(prop, features.spectral, features.saliency)
        uniforms = prop.GetFragmentCustomUniforms()
        uniforms.SetUniform3f(_repl.FIELD_SCALE_UNIFORM, list(inputs.texture_scale))
        uniforms.SetUniform3f(_repl.FIELD_SHIFT_UNIFORM, list(inputs.texture_shift))
        self._active = True

    def _set_frame_uniforms(self, prop, spectral, saliency):
        mode = self._mode
        if mode == self.Spectral and not spectral:
            if not self._warned_spectral:
                self._warn("Spectral mode needs the point array '%s': rendering as Modulate"
                           % self._spectral_array_name)
                self._warned_spectral = True
            mode = self.Modulate
        elif mode == self.Spectral:
            self._warned_spectral = False
        uniforms = prop.GetFragmentCustomUniforms()
        uniforms.SetUniformi(_repl.MODE_UNIFORM, mode)
        uniforms.SetUniformf(_repl.LOW_UNIFORM, self._low)
        uniforms.SetUniformf(_repl.HIGH_UNIFORM, self._high)
        uniforms.SetUniformi(_repl.FIELD_TEXTURE_UNIFORM, self._textures.field_unit())
        if spectral:
            uniforms.SetUniformi(_repl.SPECTRAL_TEXTURE_UNIFORM, self._textures.spectral_unit())
        if saliency:
            uniforms.SetUniformi(_repl.SALIENCY_MODE_UNIFORM, self._saliency_opacity_mode)
            uniforms.SetUniformf(_repl.SALIENCY_THRESHOLD_UNIFORM, self._saliency_threshold)
            uniforms.SetUniformf(_repl.SALIENCY_GAIN_UNIFORM, self._saliency_gain)

    def _on_render_end(self, mapper, calldata):
        self._textures.deactivate()
        if not self._replacements.is_installed():
            return
        # The ray-cast program is the last one the mapper bound, unless it drew a resampled
        # image afterwards; UpdateShaderEvent gives it on the frames without a rebuild.
        window = self._textures.context
        cache = window.GetShaderCache() if window is not None else None
        program = cache.GetLastShaderBound() if cache is not None else None
        if program is not None:
            self._check_shader(program)

    def _on_update_shader(self, mapper, program):
        if not self._replacements.is_installed():
            return
        if program is None:
            # The mapper has no program: the shader with our replacements did not compile
            # (VTK printed its log).  Take them off so that the volume renders again.
            features = self._replacements.features
            prop = self._replacements.shader_property
            self._incompatible = (prop.GetAddressAsString("vtkObject"), features)
            self._refuse("the ray-cast shader of VTK %s with the obscurance replacements failed "
                         "to compile (see VTK's error)" % vtkVersion.GetVTKVersion())
            return
        self._check_shader(program)

    def _check_shader(self, program):
        """Checks the generated ray-cast shader for every installed replacement; says once
        what did not land."""
        shader = program.GetFragmentShader()
        source = shader.GetSource() if shader is not None else None
        if not source or "g_dataPos" not in source or _repl.FIELD_TEXTURE_UNIFORM not in source:
            return  # not a ray-cast program built with our uniforms
        features = self._replacements.features
        key = (features, hash(source))
        if key == self._checked_shader:
            return
        self._checked_shader = key
        core, optional = self._replacements.check(source)
        sections = _repl.sections()
        version = vtkVersion.GetVTKVersion()
        if optional:
            self._warn_once(
                "AmbientOnly has no effect: none of the texts %s was found in the ray-cast shader "
                "of VTK %s" % (", ".join("%s (%r)" % (m, sections[m]) for m in optional), version))
        if core:
            prop = self._replacements.shader_property
            self._incompatible = (prop.GetAddressAsString("vtkObject"), features)
            self._refuse("the ray-cast shader of VTK %s does not contain the text of %s, which "
                         "obscurance shading replaces" % (version, ", ".join(
                             "%s (%r)" % (m, sections[m]) for m in core)))


def _same(a, b):
    """True when a and b wrap the same VTK object (or are both None)."""
    if a is None or b is None:
        return a is b
    return a is b or a.GetAddressAsString("vtkObjectBase") == b.GetAddressAsString("vtkObjectBase")
