# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""PyVista helpers for obscurance shading.

``add_obscurance_volume(plotter, grid, obscurance)`` is ``plotter.add_volume(grid,
mapper="gpu", ...)`` with a vtkObscuranceVolumeShading attached to the new actor;
``shade_volume(actor, obscurance)`` shades an actor that ``add_volume(..., mapper="gpu")``
returned.  Both return the shading object, whose Low/High/mode can be changed afterwards
(``plotter.render()`` shows it); ``shading.GetVolume()`` is the actor.

The obscurance is a vtkImageData (a pyvista.ImageData) with an "Obscurance" point array, or
a numpy array on the volume's points in VTK's x-fastest order, as vtkobscurance.obscurance()
returns it: indexed [z, y, x] (shape ``grid.dimensions[::-1]``) or flat (``grid.n_points``
values).  An array indexed [x, y, z] (shape ``grid.dimensions``) is ``a.transpose(2, 1, 0)``.
Spectral obscurance ([z, y, x, 3] or (n_points, 3)) and saliency may be given the same way.
Only the GPU mapper can be shaded (PyVista's default "smart" mapper hides its GPU mapper from
Python).
"""

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import VTK_LINEAR_INTERPOLATION, VTK_NEAREST_INTERPOLATION
from vtkmodules.vtkCommonDataModel import vtkImageData

try:
    from . import _core
    from .shading import vtkObscuranceVolumeShading
except ImportError:  # imported as a top-level module from this folder
    import _core
    from shading import vtkObscuranceVolumeShading

__all__ = ["add_obscurance_volume", "shade_volume", "obscurance_image"]

_MODES = {"modulate": 0, "spectral": 1, "obscurance_only": 2, "obscuranceonly": 2}
_SALIENCY_MODES = {"none": 0, "nosaliency": 0, "multiply": 1, "threshold_gain": 2,
                   "thresholdgain": 2}
_INTERPOLATIONS = {"linear": VTK_LINEAR_INTERPOLATION, "nearest": VTK_NEAREST_INTERPOLATION}

# shade_volume options: name -> (setter, table of names for string values or None).
_OPTIONS = {
    "low": ("SetLow", None),
    "high": ("SetHigh", None),
    "mode": ("SetMode", _MODES),
    "ambient_only": ("SetAmbientOnly", None),
    "saliency_mode": ("SetSaliencyOpacityMode", _SALIENCY_MODES),
    "saliency_threshold": ("SetSaliencyThreshold", None),
    "saliency_gain": ("SetSaliencyGain", None),
    "interpolation": ("SetInterpolationType", _INTERPOLATIONS),
    "enabled": ("SetEnabled", None),
}


def _point_values(values, dims, components, what):
    """`values` ([z, y, x] or flat, x fastest) as a flat float32 array, (n_points, components)
    for several components."""
    array = np.asarray(values, dtype=np.float32)
    n_points = int(dims[0]) * int(dims[1]) * int(dims[2])
    zyx = tuple(int(d) for d in dims[::-1]) + ((components,) if components > 1 else ())
    flat = (n_points, components) if components > 1 else (n_points,)
    if array.shape not in (zyx, flat):
        raise ValueError("%s has shape %s; expected %s (indexed [z, y, x]) or %s (x fastest)"
                         % (what, array.shape, zyx, flat))
    return np.ascontiguousarray(array.reshape(flat))


def obscurance_image(grid, obscurance, spectral=None, saliency=None):
    """A vtkImageData with the geometry of `grid` and the point arrays "Obscurance"
    (and "SpectralObscurance", "Saliency" when given) made from numpy arrays."""
    image = vtkImageData()
    image.CopyStructure(grid)
    dims = grid.GetDimensions()
    for name, values, components in ((_core.OBSCURANCE_ARRAY_NAME, obscurance, 1),
                                     (_core.SPECTRAL_OBSCURANCE_ARRAY_NAME, spectral, 3),
                                     (_core.SALIENCY_ARRAY_NAME, saliency, 1)):
        if values is None:
            continue
        array = numpy_to_vtk(_point_values(values, dims, components, name), deep=True)
        array.SetName(name)
        image.GetPointData().AddArray(array)
    return image


def _set_options(shading, options):
    options = dict(options)
    if "low" in options or "high" in options:
        # Both at once, clamped as the C++ SetLowHigh does (not one against the other's old value).
        shading.SetLowHigh(options.pop("low", shading.GetLow()),
                           options.pop("high", shading.GetHigh()))
    for name, value in options.items():
        if name not in _OPTIONS:
            raise TypeError("unknown obscurance shading option %r; valid: %s"
                            % (name, ", ".join(sorted(_OPTIONS))))
        setter, names = _OPTIONS[name]
        if names is not None and isinstance(value, str):
            key = value.lower()
            if key not in names:
                raise ValueError("%s=%r; valid: %s" % (name, value, ", ".join(sorted(names))))
            value = names[key]
        getattr(shading, setter)(value)


def shade_volume(actor, obscurance, *, spectral=None, saliency=None, **options):
    """Shades `actor` (from ``add_volume(..., mapper="gpu")``) with `obscurance` and returns
    the vtkObscuranceVolumeShading.

    obscurance: a vtkImageData with an "Obscurance" point array (and optionally
    "SpectralObscurance", "Saliency"), or a numpy array on the volume's points (see the module
    description); spectral and saliency: numpy arrays likewise (with a numpy obscurance).
    options: low, high, mode ("modulate", "spectral", "obscurance_only"), ambient_only,
    saliency_mode ("none", "multiply", "threshold_gain"), saliency_threshold, saliency_gain,
    interpolation ("linear", "nearest"), enabled.  The shading lives as long as the actor.
    """
    mapper = actor.GetMapper()
    if mapper is None or not mapper.IsA("vtkGPUVolumeRayCastMapper"):
        raise ValueError("obscurance shading needs the GPU mapper: add_volume(..., mapper='gpu') "
                         "(this actor's mapper is %s)"
                         % (mapper.GetClassName() if mapper is not None else "none"))
    if isinstance(obscurance, vtkImageData):
        if spectral is not None or saliency is not None:
            raise ValueError("with an image obscurance, give spectral obscurance and saliency "
                             "as its point arrays 'SpectralObscurance' and 'Saliency'")
        image = obscurance
    else:
        grid = mapper.GetInput()
        if grid is None:
            raise ValueError("the actor's mapper has no input to take the grid from")
        image = obscurance_image(grid, obscurance, spectral, saliency)
    shading = vtkObscuranceVolumeShading()
    _set_options(shading, options)
    shading.SetObscuranceImage(image)
    shading.SetVolume(actor)
    # The shading observes the actor with weak references: keep it alive with the actor.
    actor._obscurance_shading = shading
    return shading


def add_obscurance_volume(plotter, grid, obscurance=None, *, spectral=None, saliency=None,
                          low=0.0, high=1.0, mode="modulate", ambient_only=False,
                          saliency_mode="none", saliency_threshold=0.2, saliency_gain=1.0,
                          interpolation="linear", **add_volume_kwargs):
    """``plotter.add_volume(grid, mapper="gpu", **add_volume_kwargs)`` shaded with obscurance;
    returns the vtkObscuranceVolumeShading (its GetVolume() is the new actor).

    obscurance: as for shade_volume; None takes the grid's own "Obscurance" point array.
    The shading options are those of shade_volume, with the C++ class's defaults.
    """
    mapper = add_volume_kwargs.pop("mapper", "gpu")
    if mapper != "gpu":
        raise ValueError("obscurance shading needs mapper='gpu' (got %r)" % (mapper,))
    if obscurance is None:
        if grid.GetPointData().GetArray(_core.OBSCURANCE_ARRAY_NAME) is None:
            raise ValueError("no obscurance given and the grid has no 'Obscurance' point array")
        obscurance = grid
    actor = plotter.add_volume(grid, mapper="gpu", **add_volume_kwargs)
    if isinstance(actor, (list, tuple)):
        raise ValueError("obscurance shading takes one ImageData, not a MultiBlock")
    return shade_volume(actor, obscurance, spectral=spectral, saliency=saliency, low=low,
                        high=high, mode=mode, ambient_only=ambient_only,
                        saliency_mode=saliency_mode, saliency_threshold=saliency_threshold,
                        saliency_gain=saliency_gain, interpolation=interpolation)
