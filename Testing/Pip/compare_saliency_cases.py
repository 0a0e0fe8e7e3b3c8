# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Saliency cases for compare_front_ends.py: the same pipeline through either package.

``cases(data_dir)`` returns name -> callable(vtkobscurance module) -> dict of numpy arrays.
Each callable runs obscurance -> vtkImageSaliency -> vtkImageSaliencyOpacity and
vtkViewpointSaliency with the classes of whichever vtkobscurance is imported (the C++
modules' Python package or the pip package), so that the two runs can be compared bit for
bit.  The camera columns are left out: they are VTK's vtkCamera arithmetic, which the two
packages' VTK versions do not promise to share.
"""
import os

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

from compare_front_ends import make_image  # one image maker for the cases of both files

VIEW_COLUMNS = ("ViewpointDirection", "Saliency", "VoxelSaliency", "ProjectedArea",
                "SaliencyPerUnitArea")
BEST_VIEWS = ("MostSalientView", "LeastSalientView", "MostSalientPerUnitAreaView")


def _function(nodes):
    function = vtkPiecewiseFunction()
    for node in nodes:
        function.AddPoint(*node)
    return function


def _array(algorithm, name):
    return vtk_to_numpy(algorithm.GetOutput().GetPointData().GetArray(name)).copy()


def pipeline(volume, spacing, obscurance=None, saliency=None, opacity=None, mode=None,
             viewpoints=None):
    """A callable(module) running the chain with these classes' parameters (dicts of
    Set<Name> -> value)."""
    def run(module):
        source = make_image(volume, spacing)
        results = {}
        o = module.vtkImageObscurance()
        o.SetInputData(source)
        for name, value in (obscurance or {}).items():
            getattr(o, "Set" + name)(value)
        s = module.vtkImageSaliency()
        s.SetInputConnection(o.GetOutputPort())
        s.OutputGradientOn()
        for name, value in (saliency or {}).items():
            getattr(s, "Set" + name)(value)
        s.Update()
        results["Saliency"] = _array(s, "Saliency")
        results["ObscuranceGradient"] = _array(s, "ObscuranceGradient")
        results["SaliencyMaximum"] = np.array([s.GetSaliencyMaximum()])
        if opacity is None:
            return results
        m = module.vtkImageSaliencyOpacity()
        m.SetInputData(source)
        m.SetSaliencyInputConnection(s.GetOutputPort())
        m.SetOpacityTransferFunction(_function(opacity))
        for name, value in (mode or {}).items():
            getattr(m, "Set" + name)(value)
        m.Update()
        results["ModulatedOpacity"] = _array(m, "ModulatedOpacity")
        v = module.vtkViewpointSaliency()
        v.SetInputData(source)
        v.SetSaliencyInputConnection(s.GetOutputPort())
        v.SetOpacityTransferFunction(_function(opacity))
        for name, value in (viewpoints or {}).items():
            getattr(v, "Set" + name)(value)
        v.Update()
        table = v.GetOutput()
        for name in VIEW_COLUMNS:
            results["views " + name] = vtk_to_numpy(table.GetColumnByName(name)).copy()
        results["views best"] = np.array([getattr(v, "Get" + name)() for name in BEST_VIEWS])
        return results
    return run


def cases(data_dir):
    """name -> callable(vtkobscurance module) -> dict name -> numpy array."""
    rng = np.random.default_rng(2027)
    found = {}
    blobs = rng.integers(0, 200, size=(14, 15, 16))
    found["saliency: int16 defaults, multiply, 42 views"] = pipeline(
        blobs.astype(np.int16), (1.0, 1.0, 1.0), {"NumberOfDirections": 12},
        opacity=[(0, 0.0), (80, 0.1), (199, 0.9)], viewpoints={"NumberOfViewpoints": 42})
    found["saliency: uint8 radius 1 uniform unscaled, threshold gain, anisotropic"] = pipeline(
        blobs.astype(np.uint8), (0.7, 1.0, 1.6),
        {"NumberOfDirections": 12, "MaxDistance": 6.0},
        {"NeighborhoodRadius": 1, "WeightFunction": 2, "ScaleToUnitRange": False},
        opacity=[(0, 0.0), (60, 0.0, 0.4, 0.3), (140, 0.9), (199, 0.2, 0.5, 1.0)],
        mode={"Mode": 1, "Threshold": 0.05, "Gain": 2.0},
        viewpoints={"NumberOfViewpoints": 12, "AreaOpacityThreshold": 0.3})
    found["saliency: float32 inverse distance, unnormalised, fixed scale"] = pipeline(
        rng.random((12, 13, 11)).astype(np.float32), (1.0, 1.0, 1.0),
        {"NumberOfDirections": 12, "DistanceFunction": 2},
        {"WeightFunction": 1, "NormalizeGradient": False, "ScaleMaximum": 0.05},
        opacity=[(0.0, 0.0), (0.5, 0.3), (1.0, 1.0)])
    ct = os.path.join(data_dir or "", "headsq_quarter_ct.vti")
    if data_dir and os.path.exists(ct):
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader
        reader = vtkXMLImageDataReader()
        reader.SetFileName(ct)
        reader.Update()
        image = reader.GetOutput()
        nx, ny, nz = image.GetDimensions()
        values = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
        found["saliency: CT head, bone opacity, 162 views"] = pipeline(
            np.ascontiguousarray(values), image.GetSpacing(), {"NumberOfDirections": 12},
            opacity=[(0, 0.0), (1100, 0.0), (1400, 0.6), (4000, 0.9)])
    return found
