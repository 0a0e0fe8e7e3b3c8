# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Saliency on numpy arrays, and the saliency filters for pip's vtk, on the core.

numpy functions: ``saliency(obscurance, ...)`` (the voxel saliency, Ruiz et al. 2008, sec.
4), ``saliency_opacity(scalars, saliency, opacity, ...)`` (sec. 5.2) and
``viewpoint_saliency(scalars, saliency, opacity, ...)`` (eq. 6, the most salient views), on
arrays indexed [z, y, x].  VTK classes with the C++ classes' names, methods and pipelines:
``vtkImageSaliency``, ``vtkImageSaliencyOpacity`` and ``vtkViewpointSaliency``.  The
computation is the core's, which the C++ filters call too: both give the same bits.
"""
import warnings

import numpy as np

from . import _core
from ._saliency_filters import (MODES, WEIGHT_FUNCTIONS, vtkImageSaliency,  # noqa: F401
                                vtkImageSaliencyOpacity)
from ._viewpoint_saliency import vtkViewpointSaliency  # noqa: F401
from .arrays import SUPPORTED_DTYPES, _triple, opacity_nodes


# --- numpy functions ---------------------------------------------------------------------
def _index(value, names, what):
    """The number of an option given by number or by name (any case)."""
    if isinstance(value, str):
        for index, name in enumerate(names):
            if value.lower() == name.lower():
                return index
    elif isinstance(value, (int, np.integer)) and not isinstance(value, bool) and \
            0 <= int(value) < len(names):
        return int(value)
    raise ValueError(f"{what} must be one of {', '.join(names)} (0 to {len(names) - 1}), "
                     f"not {value!r}")


def _integer(value, what):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{what} must be an integer, not {type(value).__name__}")
    return int(value)


def _threads(threads):
    threads = 0 if threads is None else threads
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 0:
        raise ValueError("threads must be a non-negative integer (0: one per core), not "
                         f"{threads!r}")
    return int(threads)


def _flat(array, what, components=None):
    """(flat values, components, extent) of a numpy volume [z, y, x] or [z, y, x, c]."""
    if not isinstance(array, np.ndarray):
        raise TypeError(f"{what} must be a numpy array, not {type(array).__name__}")
    if array.dtype not in SUPPORTED_DTYPES:
        raise TypeError(f"unsupported dtype {array.dtype} of {what}: it must be "
                        + ", ".join(str(t) for t in SUPPORTED_DTYPES))
    if array.ndim not in (3, 4):
        raise ValueError(f"{what} must be 3D [z, y, x], or 4D [z, y, x, component], not "
                         f"{array.ndim}D")
    count = array.shape[3] if array.ndim == 4 else 1
    if components is not None and count not in components:
        raise ValueError(f"{what} has {count} components: expected "
                         + " or ".join(str(c) for c in components))
    if min(array.shape) == 0:
        raise ValueError(f"{what} has no voxels (shape {array.shape})")
    nz, ny, nx = array.shape[:3]
    # The core reads x-fastest memory: a strided view is copied first (never misread).
    return np.ascontiguousarray(array).reshape(-1), count, (0, nx - 1, 0, ny - 1, 0, nz - 1)


def compute_saliency(obscurance, spacing=(1.0, 1.0, 1.0), radius=_core.DEFAULT_SALIENCY_RADIUS,
                     weight_function="Distance", normalize_gradient=True,
                     scale_to_unit_range=True, scale_maximum=0.0, output_gradient=False,
                     threads=None, progress=None):
    """The core's saliency with everything it reports, as a dict: "saliency" [z, y, x],
    "gradient" [z, y, x, 3] or None, "saliency_maximum" (the largest unscaled value),
    "scale_maximum" (the divisor used, 0 without scaling), "non_finite_voxels"; None when
    ``progress`` stopped it.  The arguments are saliency()'s."""
    flat, components, extent = _flat(obscurance, "obscurance", (1, 3))
    result = _core.saliency(
        flat, 0, components, extent, _triple(spacing, "spacing"), extent, None,
        _integer(radius, "radius"), _index(weight_function, WEIGHT_FUNCTIONS, "weight_function"),
        bool(normalize_gradient), bool(scale_to_unit_range), float(scale_maximum),
        bool(output_gradient), components == 3, _threads(threads), progress)
    values, gradient, maximum, scale, non_finite, aborted = result
    if aborted:
        return None
    shape = obscurance.shape[:3]
    return {"saliency": values.reshape(shape),
            "gradient": None if gradient is None else gradient.reshape(shape + (3,)),
            "saliency_maximum": maximum, "scale_maximum": scale,
            "non_finite_voxels": non_finite}


def saliency(obscurance, spacing=(1.0, 1.0, 1.0), radius=_core.DEFAULT_SALIENCY_RADIUS,
             weight_function="Distance", normalize_gradient=True, scale_to_unit_range=True,
             scale_maximum=0.0, output_gradient=False, threads=None, progress=None):
    """The voxel saliency of an obscurance volume, as vtkImageSaliency computes it.

    obscurance: numpy array [z, y, x] (any dtype), or [z, y, x, 3] (a spectral obscurance,
        reduced to its Rec. 709 luminance).
    spacing: the world distance between voxels along x, y, z.
    radius: the neighbourhood radius R, 2 (5^3 voxels, default) or 1 (3^3).
    weight_function: "Distance" (default, the paper's), "InverseDistance" or "Uniform".
    normalize_gradient: the regression's gradient (exact for linear fields; default) or,
        False, the paper's literal sums.
    scale_to_unit_range: divide by the maximum (default) or by ``scale_maximum`` when it is
        positive (values above it become 1); False: the unscaled 2 |gradient|.
    output_gradient: also return the gradient [z, y, x, 3] (never scaled).
    threads: threads to use (None: one per core).  progress: called with the fraction done;
        returning False stops (the result is None).

    Returns a float32 array [z, y, x], or (saliency, gradient) with ``output_gradient``.
    Voxels whose neighbourhood holds a non-finite value get 0, with a RuntimeWarning.
    """
    result = compute_saliency(obscurance, spacing, radius, weight_function, normalize_gradient,
                              scale_to_unit_range, scale_maximum, output_gradient, threads,
                              progress)
    if result is None:
        return None
    if result["non_finite_voxels"]:
        warnings.warn(f"{result['non_finite_voxels']} voxels have a non-finite obscurance "
                      "gradient: their saliency is 0", RuntimeWarning, stacklevel=2)
    if output_gradient:
        return result["saliency"], result["gradient"]
    return result["saliency"]


def _volume_and_saliency(scalars, saliency_values, component):
    flat, components, extent = _flat(scalars, "scalars")
    component = _integer(component, "component")
    if not 0 <= component < components:
        raise ValueError(f"component {component} does not exist: the volume has {components}")
    salient, _, saliency_extent = _flat(saliency_values, "saliency", (1,))
    if saliency_extent != extent:
        raise ValueError(f"saliency's shape {saliency_values.shape[:3]} differs from the "
                         f"volume's {scalars.shape[:3]}")
    return flat, component, components, extent, salient


def _nodes(opacity):
    if opacity is None:
        return None
    return opacity_nodes(opacity)


def saliency_opacity(scalars, saliency_values, opacity, mode="Multiply", threshold=0.2,
                     gain=1.0, component=0, threads=None, progress=None):
    """The saliency-driven opacity, as vtkImageSaliencyOpacity computes it.

    scalars: the volume [z, y, x] (or [z, y, x, c] with ``component``), any dtype.
    saliency_values: its saliency in [0, 1] (saliency()), [z, y, x].
    opacity: a vtkPiecewiseFunction or nodes [(x, y), ...] or [(x, y, midpoint, sharpness)].
    mode: "Multiply" (alpha S, default) or "ThresholdGain" (0 below ``threshold``, else
        min(1, alpha ``gain``)).

    Returns the modulated opacity, float32 [z, y, x] in [0, 1] (None when ``progress``
    stopped it).
    """
    flat, component, stride, extent, salient = _volume_and_saliency(
        scalars, saliency_values, component)
    mode = _index(mode, MODES, "mode")
    given = _nodes(opacity)
    problem = _core.check_saliency_opacity(extent, extent, extent, given is not None, mode)
    if problem:
        raise ValueError(problem)
    nodes, clamping, log_scale = given
    values, aborted = _core.saliency_opacity(
        flat, component, stride, extent, salient, 0, 1, extent, extent, nodes, clamping,
        log_scale, mode, float(threshold), float(gain), _threads(threads), progress)
    return None if aborted else values.reshape(scalars.shape[:3])


def viewpoint_saliency(scalars, saliency_values, opacity, spacing=(1.0, 1.0, 1.0),
                       viewpoints=_core.DEFAULT_NUMBER_OF_VIEWPOINTS, area_opacity_threshold=0.0,
                       component=0, threads=None, progress=None):
    """The saliency of viewpoints around a volume, as vtkViewpointSaliency computes it.

    scalars, saliency_values, opacity, component: as saliency_opacity().
    spacing: the world distance between voxels along x, y, z.
    viewpoints: 12, 42, 162 (default), 642 or 2562 (the obscurance's directions).
    area_opacity_threshold: a ray counts in ProjectedArea above this opacity (default 0).

    Returns a dict of vtkViewpointSaliency's table: "ViewpointDirection" (K, 3) and
    "Saliency", "VoxelSaliency", "ProjectedArea", "SaliencyPerUnitArea" (K,), float64, and
    the rows "MostSalientView", "LeastSalientView", "MostSalientPerUnitAreaView" (None when
    ``progress`` stopped it).
    """
    flat, component, stride, extent, salient = _volume_and_saliency(
        scalars, saliency_values, component)
    spacing = _triple(spacing, "spacing")
    given = _nodes(opacity)
    problem = _core.check_viewpoint_saliency(extent, extent, spacing, given is not None,
                                             _integer(viewpoints, "viewpoints"),
                                             float(area_opacity_threshold))
    if problem:
        raise ValueError(problem)
    nodes, clamping, log_scale = given
    columns, aborted = _core.viewpoint_saliency(
        flat, component, stride, extent, spacing, salient, 0, 1, nodes, clamping, log_scale,
        int(viewpoints), float(area_opacity_threshold), _threads(threads), progress)
    return None if aborted else columns
