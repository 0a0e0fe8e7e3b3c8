# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Rendering test of the pure-Python vtkObscuranceVolumeShading on pip's VTK (9.3 .. 9.7).

Renders a small synthetic volume (a 48^3 radial ramp, GPU ray casting, semi-transparent
transfer function, 200x200 pixels) with and without obscurance shading and compares the
images: constant obscurances scale the colour exactly as the 8-bit texel says, Low/High,
spectral, AmbientOnly, ObscuranceOnly, saliency opacity and Enabled behave as in the C++
class, the refusals are clear messages, and a shader text that this VTK does not generate is
reported once.  Prints one line per check; exits 0 when all pass, 1 otherwise.

Run under Xvfb:  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" python test_shading.py
It uses the installed package vtkobscurance when it imports, else the source folder
$VTKOBSCURANCE_PYTHON_DIR (default: ../../Python/vtkobscurance from this file).
"""

import gc
import importlib
import os
import sys
import types
import warnings

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy


def import_package():
    """The vtkobscurance package: the installed one, or the source folder loaded as a
    package without its __init__.py (which imports the compiled module)."""
    try:
        import vtkobscurance  # noqa: F401 (installed?)
        name = "vtkobscurance"
    except ImportError:
        here = os.path.dirname(os.path.abspath(__file__))
        source = os.environ.get("VTKOBSCURANCE_PYTHON_DIR") or os.path.join(
            here, "..", "..", "Python", "vtkobscurance")
        name = "_vtkobscurance_source"
        package = types.ModuleType(name)
        package.__path__ = [os.path.abspath(source)]
        sys.modules[name] = package
    return (importlib.import_module(name + ".shading"),
            importlib.import_module(name + "._shader_replacements"))


shading_module, replacements_module = import_package()
vtkObscuranceVolumeShading = shading_module.vtkObscuranceVolumeShading
ObscuranceShadingWarning = shading_module.ObscuranceShadingWarning

N = 48  # volume size
SIZE = 200  # image size
HALF = 128.0 / 255.0  # O = 0.5 as an 8-bit texel
# O = 0.5 should give 128/255 = 0.502 of the plain image's mean.  Each pixel is rounded to
# 8 bits after compositing, which moves the ratio of means by a few thousandths (0.5025
# measured on 9.3.1 and 9.7.2): 0.49 .. 0.51 admits that and nothing else (O = 0.45 or 0.55
# would be off by 0.05).
RATIO_TOLERANCE = 0.01

failures = []
passes = []


def check(name, ok, detail):
    print("%s %s: %s" % ("PASS" if ok else "FAIL", name, detail))
    sys.stdout.flush()
    (passes if ok else failures).append(name)


class Scene:
    """A volume in a 200x200 window: radial ramp, one colour, semi-transparent opacity."""

    def __init__(self, background=(0, 0, 0), shade=False, color=(1, 1, 1), mapper=None):
        x = np.linspace(-1, 1, N)
        X, Y, Z = np.meshgrid(x, x, x, indexing="ij")
        ramp = 255 * np.clip(1 - np.sqrt(X ** 2 + Y ** 2 + Z ** 2), 0, 1)
        self.image = vtk.vtkImageData()
        self.image.SetDimensions(N, N, N)
        self.image.GetPointData().SetScalars(
            numpy_to_vtk(ramp.ravel(order="F").astype(np.float32), deep=True))
        self.mapper = mapper if mapper is not None else vtk.vtkGPUVolumeRayCastMapper()
        self.mapper.SetInputData(self.image)
        prop = vtk.vtkVolumeProperty()
        ctf = vtk.vtkColorTransferFunction()
        ctf.AddRGBPoint(0, *color)
        ctf.AddRGBPoint(255, *color)
        otf = vtk.vtkPiecewiseFunction()
        otf.AddPoint(0, 0.0)
        otf.AddPoint(60, 0.0)
        otf.AddPoint(255, 0.5)
        prop.SetColor(ctf)
        prop.SetScalarOpacity(otf)
        prop.SetInterpolationTypeToLinear()
        if shade:
            prop.ShadeOn()
            prop.SetAmbient(0.5)
            prop.SetDiffuse(0.5)
            prop.SetSpecular(0.0)
        self.property = prop
        self.volume = vtk.vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(prop)
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(*background)
        self.renderer.AddVolume(self.volume)
        self.window = vtk.vtkRenderWindow()
        self.window.SetSize(SIZE, SIZE)
        self.window.AddRenderer(self.renderer)
        self.renderer.ResetCamera()
        self.plain = self.grab()

    def grab(self):
        """Renders and returns the image as a float (height, width, 3) array."""
        self.window.Render()
        w2i = vtk.vtkWindowToImageFilter()
        w2i.SetInput(self.window)
        w2i.ReadFrontBufferOff()
        w2i.Update()
        out = w2i.GetOutput()
        dims = out.GetDimensions()
        pixels = vtk_to_numpy(out.GetPointData().GetScalars())
        return pixels.reshape(dims[1], dims[0], -1)[:, :, :3].astype(np.float64)

    def shade(self, image, **settings):
        """A shading object on this volume with `settings` (setter name -> value)."""
        shading = vtkObscuranceVolumeShading()
        for setter, value in settings.items():
            getattr(shading, setter)(*(value if isinstance(value, tuple) else (value,)))
        shading.SetObscuranceImage(image)
        shading.SetVolume(self.volume)
        return shading

    def close(self):
        self.window.Finalize()


def field(values=1.0, spectral=None, saliency=None, dims=(N, N, N), spacing=(1, 1, 1),
          name="Obscurance"):
    """An obscurance image: constant or given (x-fastest) values."""
    image = vtk.vtkImageData()
    image.SetDimensions(*dims)
    image.SetSpacing(*spacing)
    n = dims[0] * dims[1] * dims[2]
    arrays = [(name, np.broadcast_to(np.asarray(values, np.float32), (n,)))]
    if spectral is not None:
        arrays.append(("SpectralObscurance",
                       np.broadcast_to(np.asarray(spectral, np.float32), (n, 3))))
    if saliency is not None:
        arrays.append(("Saliency", np.broadcast_to(np.asarray(saliency, np.float32), (n,))))
    for array_name, values_ in arrays:
        array = numpy_to_vtk(np.ascontiguousarray(values_), deep=True)
        array.SetName(array_name)
        image.GetPointData().AddArray(array)
    return image


def detach(shading):
    shading.SetVolume(None)
    del shading
    gc.collect()


class Messages:
    """Collects the ObscuranceShadingWarnings said inside a with block."""

    def __enter__(self):
        self._context = warnings.catch_warnings(record=True)
        self.records = self._context.__enter__()
        warnings.simplefilter("always")
        return self

    def __exit__(self, *exc):
        self._context.__exit__(*exc)

    def texts(self):
        return [str(w.message) for w in self.records if w.category is ObscuranceShadingWarning]


def ratio(image, plain):
    return image.mean() / plain.mean()


def max_diff(a, b):
    return float(np.abs(a - b).max())


def test_modulate_and_enabled():
    scene = Scene()
    plain = scene.plain
    check("plain image has a volume", plain.mean() > 5, "mean %.4f" % plain.mean())

    shading = scene.shade(field(1.0))
    one = scene.grab()
    check("O = 1 equals the plain image", max_diff(one, plain) == 0 and shading.IsActive(),
          "max |difference| %.1f, active %s" % (max_diff(one, plain), shading.IsActive()))
    detach(shading)

    shading = scene.shade(field(0.5))
    half = scene.grab()
    r = ratio(half, plain)
    check("O = 0.5 halves the image (8-bit texel 128/255 = %.4f)" % HALF,
          abs(r - 0.5) <= RATIO_TOLERANCE, "mean %.4f / %.4f = ratio %.4f" % (
              half.mean(), plain.mean(), r))

    shading.SetLowHigh(0.6, 1.0)
    low = scene.grab()
    check("Low 0.6 turns O = 0.5 black", low.max() == 0, "max %.1f, mean %.4f" % (
        low.max(), low.mean()))
    shading.SetLowHigh(0.0, 0.4)
    high = scene.grab()
    check("High 0.4 turns O = 0.5 into 1 (plain image)", max_diff(high, plain) == 0,
          "max |difference| %.1f" % max_diff(high, plain))
    shading.SetLowHigh(0.0, 1.0)

    shading.EnabledOff()
    off = scene.grab()
    check("Enabled off gives the plain image", max_diff(off, plain) == 0 and not shading.IsActive(),
          "max |difference| %.1f, active %s" % (max_diff(off, plain), shading.IsActive()))
    shading.EnabledOn()
    again = scene.grab()
    check("Enabled on again shades again", max_diff(again, half) == 0,
          "ratio %.4f" % ratio(again, plain))

    with Messages() as messages:
        shading.SetModeToSpectral()
        spectral_missing = scene.grab()
        scene.grab()
    texts = [t for t in messages.texts() if "Spectral mode needs" in t]
    check("Spectral without its array: Modulate and one warning",
          max_diff(spectral_missing, half) == 0 and len(texts) == 1,
          "max |difference| to Modulate %.1f, warnings %r" % (max_diff(spectral_missing, half),
                                                            texts))
    detach(shading)

    # A pipeline connection is updated at the start of every frame: a change upstream shows
    # without an Update() of ours.
    source = field(1.0)
    source.GetPointData().SetActiveScalars("Obscurance")  # what vtkImageShiftScale reads
    scale = vtk.vtkImageShiftScale()
    scale.SetInputData(source)
    scale.SetScale(0.5)
    scale.SetOutputScalarTypeToFloat()
    shading = vtkObscuranceVolumeShading()
    shading.SetObscuranceConnection(scale.GetOutputPort())
    shading.SetVolume(scene.volume)
    first = ratio(scene.grab(), plain)
    scale.SetScale(1.0)
    second = scene.grab()
    check("ObscuranceConnection follows its producer", abs(first - 0.5) <= RATIO_TOLERANCE
          and max_diff(second, plain) == 0, "ratio %.4f, then (scale 1) max |difference| %.1f"
          % (first, max_diff(second, plain)))
    detach(shading)

    # The preview grid: a linear obscurance on a 24^3 grid of spacing 2 sampled through the
    # affine map equals the same obscurance on the volume's grid (up to 8-bit texels and the
    # last half texel, clamped).
    ramp = lambda x: 0.25 + 0.7 * x / (N - 1)  # noqa: E731
    xs = np.arange(N, dtype=np.float64)
    fine = np.tile(ramp(xs), N * N)
    xc = 2.0 * np.arange(N // 2)
    coarse = np.tile(ramp(xc), (N // 2) ** 2)
    shading = scene.shade(field(fine))
    fine_image = scene.grab()
    detach(shading)
    shading = scene.shade(field(coarse, dims=(N // 2,) * 3, spacing=(2, 2, 2)))
    coarse_image = scene.grab()
    d = np.abs(coarse_image - fine_image)
    check("coarse preview grid through the affine map matches the full grid",
          shading.IsActive() and d.max() <= 3 and d.mean() < 0.2 and ratio(fine_image, plain) < 0.9,
          "max |difference| %.1f, mean %.4f (ramp ratio %.4f)" % (d.max(), d.mean(),
                                                                  ratio(fine_image, plain)))
    detach(shading)
    scene.close()


def test_spectral():
    scene = Scene()
    plain = scene.plain
    shading = scene.shade(field(1.0, spectral=(1.0, 0.5, 0.25)), SetMode=1)
    image = scene.grab()
    r = [image[:, :, c].mean() / plain[:, :, c].mean() for c in range(3)]
    check("spectral (1, 0.5, 0.25) scales R, G, B",
          np.abs(image[:, :, 0] - plain[:, :, 0]).max() == 0 and abs(r[1] - HALF) <= RATIO_TOLERANCE
          and abs(r[2] - 64 / 255) <= RATIO_TOLERANCE,
          "ratios R %.4f G %.4f B %.4f (texels 1, %.4f, %.4f)" % (r[0], r[1], r[2], HALF, 64 / 255))
    detach(shading)
    scene.close()


def test_ambient_only():
    scene = Scene(shade=True)
    plain = scene.plain
    shading = scene.shade(field(0.5))
    modulate = ratio(scene.grab(), plain)
    shading.AmbientOnlyOn()
    ambient = ratio(scene.grab(), plain)
    check("AmbientOnly darkens less than Modulate and more than nothing (lit)",
          modulate + 0.05 < ambient < 0.98,
          "plain mean %.4f, Modulate ratio %.4f, AmbientOnly ratio %.4f"
          % (plain.mean(), modulate, ambient))
    detach(shading)

    # The check of the generated shader: install only the AmbientOnly variant that this VTK
    # does not generate; it must be reported once and AmbientOnly then has no effect.
    version = (vtk.vtkVersion.GetVTKMajorVersion(), vtk.vtkVersion.GetVTKMinorVersion())
    wrong = (("MatchAmbientTerm", "AmbientTerm") if version >= (9, 4)
             else ("MatchAmbientTerm94", "AmbientTerm94"))
    saved = replacements_module.AMBIENT_ONLY_REPLACEMENTS
    replacements_module.AMBIENT_ONLY_REPLACEMENTS = (wrong,)
    try:
        with Messages() as messages:
            shading = scene.shade(field(0.5), SetAmbientOnly=True)
            images = [scene.grab() for _ in range(3)]
        texts = [t for t in messages.texts() if "AmbientOnly has no effect" in t]
        check("a replacement whose text this VTK lacks is reported once",
              len(texts) == 1 and wrong[0] in texts[0] and max_diff(images[-1], plain) == 0,
              "ratio %.4f, %d message(s): %s" % (ratio(images[-1], plain), len(texts),
                                                  texts[0] if texts else "none"))
        detach(shading)
    finally:
        replacements_module.AMBIENT_ONLY_REPLACEMENTS = saved
    scene.close()


def test_obscurance_only():
    scene = Scene(color=(1, 0, 0))
    plain = scene.plain
    shading = scene.shade(field(0.5), SetMode=2)
    image = scene.grab()
    red = plain[:, :, 0].mean()
    grey = [image[:, :, c].mean() / red for c in range(3)]
    check("ObscuranceOnly draws the grey obscurance with the volume's opacity",
          plain[:, :, 1].max() == 0 and all(abs(g - HALF) <= RATIO_TOLERANCE for g in grey),
          "R, G, B means / plain red mean: %.4f %.4f %.4f" % tuple(grey))
    detach(shading)
    scene.close()


def test_opacity():
    """On a white background: dark pixels are opaque, background pixels transparent."""
    scene = Scene(background=(1, 1, 1))
    plain = scene.plain
    white = np.full_like(plain, 255.0)
    shading = scene.shade(field(0.5), SetLowHigh=(0.6, 1.0))
    black = scene.grab()
    check("Low makes the colour black, not the sample transparent",
          black.min() < plain.min() and black.mean() < plain.mean(),
          "min %.1f (plain %.1f), mean %.4f (plain %.4f)" % (black.min(), plain.min(),
                                                            black.mean(), plain.mean()))
    detach(shading)

    shaded_scene = scene.shade(field(0.5))
    shaded = scene.grab()
    detach(shaded_scene)
    for s_value, expected, name in ((0.0, white, "empty image"), (1.0, shaded, "shaded image")):
        shading = scene.shade(field(0.5, saliency=s_value), SetSaliencyOpacityMode=1)
        image = scene.grab()
        check("saliency Multiply with S = %g gives the %s" % (s_value, name),
              max_diff(image, expected) == 0 and shading.IsActive(),
              "max |difference| %.1f" % max_diff(image, expected))
        detach(shading)
    # Partial saliency: each sample's opacity x 0.5 (or x 2) makes the volume lighter (darker)
    # on white, by less than the factor since a ray composites many samples (0.82 and 1.12
    # measured on 9.3.1 and 9.7.2); a mode or gain that did not reach the shader gives 1.
    darkness = lambda image: (255.0 - image).mean()  # noqa: E731
    for mode, setters, low, high, name in (
            (1, {}, 0.5, 0.95, "Multiply, S = 0.5, lowers the opacity"),
            (2, {"SetSaliencyThreshold": 0.4, "SetSaliencyGain": 2.0}, 1.05, 2.0,
             "ThresholdGain, S = 0.5, gain 2 raises the opacity")):
        shading = scene.shade(field(0.5, saliency=0.5), SetSaliencyOpacityMode=mode, **setters)
        r = darkness(scene.grab()) / darkness(shaded)
        check("saliency %s" % name, low < r < high,
              "darkness (255 - mean) ratio to the shaded image %.4f" % r)
        detach(shading)
    for threshold, expected, name in ((0.6, white, "empty image"), (0.4, shaded, "shaded image")):
        shading = scene.shade(field(0.5, saliency=0.5), SetSaliencyOpacityMode=2,
                              SetSaliencyThreshold=threshold)
        image = scene.grab()
        check("saliency ThresholdGain, S = 0.5, threshold %g gives the %s" % (threshold, name),
              max_diff(image, expected) == 0, "max |difference| %.1f" % max_diff(image, expected))
        detach(shading)
    scene.close()


def refused(scene, shading, frames, words):
    """Renders `frames` frames and checks: plain image, inactive, one message with `words`."""
    with Messages() as messages:
        if shading is None:
            shading = frames[0]()
            frames = frames[1:]
        images = [f() for f in frames]
    texts = messages.texts()
    ok = (len(texts) == 1 and all(w in texts[0] for w in words) and not shading.IsActive()
          and all(max_diff(i, scene.plain) == 0 for i in images))
    return ok, shading, (texts[0] if texts else "no message: %r" % texts)


def test_refusals():
    scene = Scene()
    for name, image, words in (
            ("missing array", field(0.5, name="Other"),
             ["no one-component point array 'Obscurance'"]),
            ("wrong dimensions", field(0.5, dims=(40, 40, 40)),
             ["dimensions 40 x 40 x 40", "48 x 48 x 48"])):
        ok, shading, text = refused(scene, None, [lambda: scene.shade(image), scene.grab,
                                                  scene.grab], words)
        check("refusal: %s" % name, ok, text)
        detach(shading)

    # Partitions: SetPartitions after the shading is attached (the call pip's VTK lets us see).
    shading = scene.shade(field(0.5))
    scene.grab()
    scene.mapper.SetPartitions(2, 1, 1)
    scene.image.Modified()  # the mapper splits the volume when it reloads it
    with Messages() as messages:
        images = [scene.grab(), scene.grab()]
    texts = messages.texts()
    check("refusal: partitions", len(texts) == 1 and "2 x 1 x 1 blocks" in texts[0]
          and not shading.IsActive() and abs(ratio(images[-1], scene.plain) - 1) < 0.02,
          "%s (ratio to plain %.4f)" % (texts[0] if texts else "no message",
                                        ratio(images[-1], scene.plain)))
    scene.mapper.SetPartitions(1, 1, 1)
    scene.image.Modified()
    back = scene.grab()
    check("one block again: shaded again", shading.IsActive()
          and abs(ratio(back, scene.plain) - 0.5) <= RATIO_TOLERANCE,
          "ratio %.4f" % ratio(back, scene.plain))
    detach(shading)
    scene.close()

    smart = Scene(mapper=vtk.vtkSmartVolumeMapper())
    ok, shading, text = refused(smart, None, [lambda: smart.shade(field(0.5)), smart.grab],
                                ["vtkSmartVolumeMapper", "vtkGPUVolumeRayCastMapper"])
    check("refusal: vtkSmartVolumeMapper (its GPU mapper is out of Python's reach)", ok, text)
    detach(shading)
    smart.close()

    cpu = Scene(mapper=vtk.vtkFixedPointVolumeRayCastMapper())
    ok, shading, text = refused(cpu, None, [lambda: cpu.shade(field(0.5)), cpu.grab],
                                ["vtkFixedPointVolumeRayCastMapper", "vtkGPUVolumeRayCastMapper"])
    check("refusal: CPU mapper", ok, text)
    detach(shading)
    cpu.close()


def main():
    print("VTK %s, shading from %s" % (vtk.vtkVersion.GetVTKVersion(), shading_module.__file__))
    for test in (test_modulate_and_enabled, test_spectral, test_ambient_only,
                 test_obscurance_only, test_opacity, test_refusals):
        try:
            test()
        except Exception as error:  # a crash is a failure of that test, the others still run
            import traceback
            traceback.print_exc()
            check(test.__name__, False, "raised %s: %s" % (type(error).__name__, error))
    print("%d passed, %d failed" % (len(passes), len(failures)))
    if failures:
        print("FAILED: " + "; ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
