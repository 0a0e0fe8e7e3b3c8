# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkobscurance: obscurance-based volume rendering (Ruiz et al. 2008) for pip's vtk.

The pip package of the project: the same computation as the C++ VTK modules (a core with
no VTK inside, compiled), offered two ways:

* numpy functions: ``obscurance(density, spacing=..., directions=42, ...)``,
  ``spectral_obscurance(...)`` and ``obscurance_preview(...)`` on arrays indexed [z, y, x],
  their dtype kept;
* VTK classes with the C++ classes' names and methods, on pip's ``vtk``:
  ``vtkImageObscurance`` and ``vtkImageObscurancePreview`` (VTK algorithms: SetInputConnection
  from a reader, GetOutputPort into a vtkGPUVolumeRayCastMapper), the phantom sources, and
  ``vtkObscuranceVolumeShading`` (the GPU shading).

docs/python.md has the guide; ``vtkobscurance.pyvista`` the PyVista helpers.
"""
from . import _core
from . import arrays as _arrays
from .arrays import directions, obscurance, obscurance_preview, spectral_obscurance
from .filters import vtkImageObscurance
from .phantoms import (concentric_spheres, cube_phantom, vessel_tree,
                       vtkImageConcentricSpheresSource, vtkImageCubePhantomSource,
                       vtkImageVesselTreeSource)
from .preview import vtkImageObscurancePreview
from .saliency import (saliency, saliency_opacity, viewpoint_saliency, vtkImageSaliency,
                       vtkImageSaliencyOpacity, vtkViewpointSaliency)

try:
    from importlib.metadata import version as _version
    __version__ = _version("vtkobscurance")  # pyproject.toml's, the one place it is written
except Exception:  # not installed (a source tree on sys.path)
    __version__ = "unknown"

#: The valid numbers of directions (icosphere levels 0 to 4).
DIRECTION_COUNTS = tuple(_core.DIRECTION_COUNTS)
#: The default number of directions.
DEFAULT_NUMBER_OF_DIRECTIONS = _core.DEFAULT_NUMBER_OF_DIRECTIONS
#: The distance functions' names ("AllOrNothing", ...), in the order of their numbers, and
#: their command-line names ("all-or-nothing", "linear", "exponential", "sqrt").
DISTANCE_FUNCTIONS = _arrays.DISTANCE_FUNCTIONS
DISTANCE_FUNCTION_OPTION_NAMES = _arrays.DISTANCE_FUNCTION_OPTION_NAMES


def distance_function_from_name(name):
    """The distance function's number for either of its names (any case), or ValueError."""
    function = _core.distance_function_from_name(str(name))
    if function < 0:
        raise ValueError("distance function must be one of %s, not %r"
                         % (", ".join(DISTANCE_FUNCTION_OPTION_NAMES), name))
    return function

#: The output arrays' names.
OBSCURANCE_ARRAY_NAME = _core.OBSCURANCE_ARRAY_NAME
SPECTRAL_OBSCURANCE_ARRAY_NAME = _core.SPECTRAL_OBSCURANCE_ARRAY_NAME
SALIENCY_ARRAY_NAME = _core.SALIENCY_ARRAY_NAME


def __getattr__(name):
    # The shading imports vtk's OpenGL modules: only when asked for.
    if name in ("vtkObscuranceVolumeShading", "ObscuranceShadingWarning"):
        from . import shading
        return getattr(shading, name)
    raise AttributeError(f"module 'vtkobscurance' has no attribute {name!r}")


__all__ = ["obscurance", "spectral_obscurance", "obscurance_preview", "directions",
           "cube_phantom", "concentric_spheres", "vessel_tree",
           "vtkImageObscurance", "vtkImageObscurancePreview", "vtkImageCubePhantomSource",
           "vtkImageConcentricSpheresSource", "vtkImageVesselTreeSource",
           "saliency", "saliency_opacity", "viewpoint_saliency", "vtkImageSaliency",
           "vtkImageSaliencyOpacity", "vtkViewpointSaliency",
           "vtkObscuranceVolumeShading", "ObscuranceShadingWarning", "DIRECTION_COUNTS",
           "DEFAULT_NUMBER_OF_DIRECTIONS", "OBSCURANCE_ARRAY_NAME",
           "SPECTRAL_OBSCURANCE_ARRAY_NAME", "DISTANCE_FUNCTIONS", "DISTANCE_FUNCTION_OPTION_NAMES",
           "SALIENCY_ARRAY_NAME",
           "distance_function_from_name", "__version__"]
