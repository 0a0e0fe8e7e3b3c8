# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Obscurance of numpy arrays: the core (vtkobscurance._core) with Python's conveniences.

A volume is a numpy array indexed ``[z, y, x]`` (VTK's memory order: x varies fastest), or
``[z, y, x, c]`` with several components (``component`` picks one).  Its dtype is kept: an
int16 CT is compared as int16, as the VTK filter does.  The results are float32 arrays of
the volume's shape ``(nz, ny, nx)`` (and ``(nz, ny, nx, 3)`` for the spectral obscurance).
"""
import math
import warnings

import numpy as np

from . import _core

SUPPORTED_DTYPES = tuple(np.dtype(t) for t in (
    np.int8, np.uint8, np.int16, np.uint16, np.int32, np.uint32, np.int64, np.uint64,
    np.float32, np.float64))

DISTANCE_FUNCTIONS = tuple(_core.distance_function_name(f)
                           for f in range(_core.NUMBER_OF_DISTANCE_FUNCTIONS))
DISTANCE_FUNCTION_OPTION_NAMES = tuple(_core.distance_function_option_name(f)
                                       for f in range(_core.NUMBER_OF_DISTANCE_FUNCTIONS))
DENSITY_MODES = ("Intensity", "Opacity")


def distance_function_index(function):
    """The distance function's number, from its number or its name (any case)."""
    if isinstance(function, str):
        index = _core.distance_function_from_name(function)
        if index < 0:
            raise ValueError(f"distance_function must be one of {', '.join(DISTANCE_FUNCTIONS)}"
                             f", not {function!r}")
        return index
    if isinstance(function, (int, np.integer)) and 0 <= int(function) < len(DISTANCE_FUNCTIONS):
        return int(function)
    raise ValueError(f"distance_function must be 0 to 3 or one of {', '.join(DISTANCE_FUNCTIONS)}"
                     f", not {function!r}")


def density_mode_index(mode):
    """The density mode's number (0 Intensity, 1 Opacity), from its number or name."""
    if isinstance(mode, str):
        for index, name in enumerate(DENSITY_MODES):
            if mode.lower() == name.lower():
                return index
    elif isinstance(mode, (int, np.integer)) and int(mode) in (0, 1):
        return int(mode)
    raise ValueError(f"density_mode must be 'Intensity' or 'Opacity' (0 or 1), not {mode!r}")


def opacity_nodes(opacity):
    """(nodes (n, 4) float64, clamping, log_scale) of an opacity function.

    ``opacity`` is a vtkPiecewiseFunction (pip's vtk or any object with GetSize and
    GetNodeValue), or a sequence of nodes ``(x, y)`` or ``(x, y, midpoint, sharpness)``,
    added as vtkPiecewiseFunction.AddPoint adds them (sorted by x, a node at the same x
    replacing the earlier one).
    """
    if hasattr(opacity, "GetNodeValue") and hasattr(opacity, "GetSize"):
        nodes = []
        for i in range(opacity.GetSize()):
            node = [0.0, 0.0, 0.0, 0.0]
            opacity.GetNodeValue(i, node)
            nodes.append(node)
        clamping = bool(opacity.GetClamping()) if hasattr(opacity, "GetClamping") else True
        log_scale = bool(opacity.GetUseLogScale()) if hasattr(opacity, "GetUseLogScale") else False
        return np.array(nodes, dtype=np.float64).reshape(-1, 4), clamping, log_scale
    try:
        given = [tuple(float(v) for v in node) for node in opacity]
    except TypeError as error:
        raise TypeError("opacity must be a vtkPiecewiseFunction or a sequence of nodes "
                        "(x, y) or (x, y, midpoint, sharpness)") from error
    by_x = {}
    for node in given:
        if len(node) == 2:
            node = node + (0.5, 0.0)
        if len(node) != 4:
            raise ValueError("an opacity node is (x, y) or (x, y, midpoint, sharpness), "
                             f"not {node!r}")
        x, y, midpoint, sharpness = node
        if not (math.isfinite(x) and math.isfinite(y)):
            raise ValueError(f"opacity node {node!r} is not finite")
        if not (0.0 <= midpoint <= 1.0 and 0.0 <= sharpness <= 1.0):
            raise ValueError(f"opacity node {node!r}: midpoint and sharpness must be in [0, 1]")
        by_x[x] = node
    nodes = [by_x[x] for x in sorted(by_x)]
    return np.array(nodes, dtype=np.float64).reshape(-1, 4), True, False


def colour_table(colour, scalars):
    """(values, rgb) of a colour function at every value the core asks for.

    ``colour`` is a vtkColorTransferFunction (anything with GetColor(x) -> (r, g, b)) or a
    callable value -> (r, g, b).  The core tabulates 8 and 16-bit inputs over every value of
    their type, and wider inputs per voxel: the table holds those values, evaluated once each.
    """
    if hasattr(colour, "GetColor"):
        evaluate = colour.GetColor
    elif callable(colour):
        evaluate = colour
    else:
        raise TypeError("colour must be a vtkColorTransferFunction or a callable value -> rgb")
    if scalars.dtype.kind in "iu" and scalars.dtype.itemsize <= 2:
        info = np.iinfo(scalars.dtype)
        values = np.arange(info.min, info.max + 1, dtype=np.float64)
    else:
        values = np.unique(scalars.astype(np.float64, copy=False))
        values = values[~np.isnan(values)]
    rgb = np.empty((values.size, 3), dtype=np.float64)
    for i, value in enumerate(values.tolist()):
        rgb[i] = evaluate(value)
    return values, rgb


def _volume(density, component):
    """(flat scalars, offset, stride, extent) of a numpy volume, checked."""
    if not isinstance(density, np.ndarray):
        raise TypeError(f"density must be a numpy array, not {type(density).__name__}")
    if density.dtype not in SUPPORTED_DTYPES:
        raise TypeError(f"unsupported dtype {density.dtype}: the scalars must be "
                        + ", ".join(str(t) for t in SUPPORTED_DTYPES))
    if density.ndim not in (3, 4):
        raise ValueError("density must be 3D [z, y, x], or 4D [z, y, x, component], not "
                         f"{density.ndim}D")
    components = density.shape[3] if density.ndim == 4 else 1
    if not 0 <= component < components:
        raise ValueError(f"component {component} does not exist: the volume has {components}")
    if min(density.shape[:3]) == 0:
        raise ValueError(f"density has no voxels (shape {density.shape})")
    # The core reads x-fastest memory: a strided view is copied first (never misread).
    flat = np.ascontiguousarray(density).reshape(-1)
    nz, ny, nx = density.shape[:3]
    return flat, component, components, (0, nx - 1, 0, ny - 1, 0, nz - 1)


def _triple(value, name):
    try:
        triple = tuple(float(v) for v in value)
    except TypeError:
        triple = (float(value),) * 3
    if len(triple) != 3:
        raise ValueError(f"{name} must be one number or three, not {value!r}")
    return triple


def compute(density, spacing=(1.0, 1.0, 1.0), directions=_core.DEFAULT_NUMBER_OF_DIRECTIONS,
            max_distance=None, distance_function=_core.DEFAULT_DISTANCE_FUNCTION,
            density_mode="Intensity", opacity=None, colour=None, ambient=(1.0, 1.0, 1.0),
            visible_voxels_only=False, component=0, threads=None, progress=None,
            extent=None, out_extent=None, data_range=None):
    """The core's obscurance; returns (obscurance, spectral or None, NaN voxels, dmax).

    The flat results cover ``out_extent`` (default: the whole volume).  ``extent`` gives
    the volume's own index ranges (default: from 0).  None when ``progress`` stopped it.
    """
    flat, offset, stride, whole = _volume(density, int(component))
    if extent is None:
        extent = whole
    extent = tuple(int(e) for e in extent)
    if len(extent) != 6 or any(extent[2 * j + 1] - extent[2 * j] != whole[2 * j + 1]
                               for j in range(3)):
        raise ValueError(f"extent {extent} does not match the volume's shape {density.shape}")
    out_extent = extent if out_extent is None else tuple(int(e) for e in out_extent)
    if isinstance(directions, bool) or not isinstance(directions, (int, np.integer)):
        raise TypeError(f"directions must be an integer ({_core.direction_counts_text()})")
    automatic = max_distance is None
    if not automatic:
        max_distance = float(max_distance)
        if not (max_distance > 0 and math.isfinite(max_distance)):
            raise ValueError(f"max_distance must be positive and finite, got {max_distance}")
    nodes, clamping, log_scale = (None, True, False)
    if opacity is not None:
        nodes, clamping, log_scale = opacity_nodes(opacity)
    values = rgb = None
    if colour is not None:
        scalars = flat[offset::stride]
        values, rgb = colour_table(colour, scalars)
    if threads is None:
        threads = 0
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 0:
        raise ValueError("threads must be a non-negative integer (0: one per core), "
                         f"not {threads!r}")
    result = _core.obscurance(
        flat, offset, stride, extent, _triple(spacing, "spacing"), out_extent, int(directions),
        automatic, 0.0 if automatic else max_distance, distance_function_index(distance_function),
        density_mode_index(density_mode), nodes, clamping, log_scale, values, rgb,
        _triple(ambient, "ambient"), bool(visible_voxels_only),
        None if data_range is None else tuple(float(v) for v in data_range), int(threads),
        progress)
    obscurance_values, spectral_values, nan_voxels, dmax, aborted = result
    if aborted:
        return None
    return obscurance_values, spectral_values, nan_voxels, dmax


def _shaped(values, density, width=1):
    shape = density.shape[:3] + ((width,) if width > 1 else ())
    return values.reshape(shape)


def _warn_nan(nan_voxels):
    if nan_voxels:
        warnings.warn(f"{nan_voxels} NaN voxels: they never occlude and get obscurance 1",
                      RuntimeWarning, stacklevel=3)


def obscurance(density, spacing=(1.0, 1.0, 1.0), directions=_core.DEFAULT_NUMBER_OF_DIRECTIONS,
               max_distance=None, distance_function="SquareRoot", density_mode="Intensity",
               opacity=None, visible_voxels_only=False, component=0, threads=None,
               progress=None):
    """The exact obscurance of a volume (Ruiz et al. 2008, eq. 1), as vtkImageObscurance.

    density: numpy array [z, y, x] (or [z, y, x, c] with ``component``), any integer or
        float dtype; compared in its own type in Intensity mode.
    spacing: the world distance between voxels along x, y, z.
    directions: 12, 42 (default), 162, 642 or 2562.
    max_distance: dmax in world units; None (default): 64 times the smallest spacing.
    distance_function: "AllOrNothing", "Linear", "Exponential" or "SquareRoot" (default).
    density_mode: "Intensity" (the scalar) or "Opacity" (``opacity`` of the scalar).
    opacity: a vtkPiecewiseFunction or nodes [(x, y), ...] or [(x, y, midpoint, sharpness)].
    visible_voxels_only: exact only where a rendering through ``opacity`` can see.
    threads: threads to use (None: one per core).
    progress: called with the fraction done; returning False stops (the result is None).

    Returns a float32 array of the volume's shape [z, y, x]; NaN voxels are reported with
    a RuntimeWarning (they never occlude and get obscurance 1).
    """
    result = compute(density, spacing, directions, max_distance, distance_function,
                     density_mode, opacity, None, (1.0, 1.0, 1.0), visible_voxels_only,
                     component, threads, progress)
    if result is None:
        return None
    values, _, nan_voxels, _ = result
    _warn_nan(nan_voxels)
    return _shaped(values, density)


def spectral_obscurance(density, colour, spacing=(1.0, 1.0, 1.0),
                        directions=_core.DEFAULT_NUMBER_OF_DIRECTIONS, max_distance=None,
                        distance_function="SquareRoot", density_mode="Intensity", opacity=None,
                        ambient=(1.0, 1.0, 1.0), visible_voxels_only=False, component=0,
                        threads=None, progress=None):
    """The obscurance and the spectral obscurance (eq. 4, colour bleeding) of a volume.

    ``colour`` is a vtkColorTransferFunction (or a callable value -> (r, g, b)); ``ambient``
    the ambient colour.  Returns (obscurance [z, y, x], spectral [z, y, x, 3]), float32.
    The other arguments are those of obscurance().
    """
    if colour is None:
        raise ValueError("spectral_obscurance needs a colour function")
    result = compute(density, spacing, directions, max_distance, distance_function,
                     density_mode, opacity, colour, ambient, visible_voxels_only, component,
                     threads, progress)
    if result is None:
        return None
    values, spectral, nan_voxels, _ = result
    _warn_nan(nan_voxels)
    return _shaped(values, density), _shaped(spectral, density, 3)


def directions(count):
    """The unit directions of a valid count, as a (count, 3) float64 array in antipodal
    pairs (row 2j+1 is minus row 2j)."""
    if not _core.is_valid_direction_count(int(count)):
        raise ValueError(f"count must be {_core.direction_counts_text()}, not {count}")
    return np.array(_core.directions(int(count)), dtype=np.float64)


def obscurance_preview(density, spacing=(1.0, 1.0, 1.0),
                       shrink_factor=_core.DEFAULT_SHRINK_FACTOR,
                       directions=_core.DEFAULT_PREVIEW_DIRECTIONS, max_distance=None,
                       distance_function="SquareRoot", density_mode="Intensity", opacity=None,
                       component=0, threads=None, progress=None, return_density=False):
    """APPROXIMATE obscurance for interaction, as vtkImageObscurancePreview: the exact
    obscurance of the volume averaged in blocks of ``shrink_factor``^3 (2 to 8).

    The result is on the coarse grid, shape ceil(n / f) per axis [z, y, x], spacing f times
    the volume's (its first point at the centre of the first block).  ``max_distance`` (None:
    64 times the smallest spacing of the volume) and ``directions`` (default 12) are those of
    obscurance(); in Opacity mode the blocks average the voxels' opacities.  With
    ``return_density``, returns (obscurance, coarse density).
    """
    flat, offset, stride, extent = _volume(density, int(component))
    automatic = max_distance is None
    if not automatic:
        max_distance = float(max_distance)
        if not (max_distance > 0 and math.isfinite(max_distance)):
            raise ValueError(f"max_distance must be positive and finite, got {max_distance}")
    if isinstance(shrink_factor, bool) or not isinstance(shrink_factor, (int, np.integer)):
        raise TypeError("shrink_factor must be an integer, 2 to 8")
    nodes, clamping, log_scale = (None, True, False)
    if opacity is not None:
        nodes, clamping, log_scale = opacity_nodes(opacity)
    if threads is None:
        threads = 0
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 0:
        raise ValueError("threads must be a non-negative integer (0: one per core), "
                         f"not {threads!r}")
    values, coarse_density, dims, _, aborted = _core.preview(
        flat, offset, stride, extent, _triple(spacing, "spacing"), int(shrink_factor),
        int(directions), automatic, 0.0 if automatic else max_distance,
        distance_function_index(distance_function), density_mode_index(density_mode), nodes,
        clamping, log_scale, int(threads), progress)
    if aborted:
        return None
    shape = (dims[2], dims[1], dims[0])
    if return_density:
        return values.reshape(shape), coarse_density.reshape(shape)
    return values.reshape(shape)
