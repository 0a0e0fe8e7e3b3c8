# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkImageObscurancePreview for pip's vtk: the C++ class's API, in Python, on the core.

APPROXIMATE obscurance for interaction (editing a transfer function on a large volume): the
exact obscurance of the input averaged in blocks of ShrinkFactor^3, on the coarse grid.
The same core as the C++ class (vtkobscurance._core.preview), so the same bits.
"""
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import VTK_FLOAT
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkDataSetAttributes, vtkImageData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP

from . import _core
from .arrays import opacity_nodes
from .filters import (OBSCURANCE, _Algorithm, _ObscuranceParameters, adopt, input_array,
                      number_of_threads, progress_of, scalars_view)


def _coarse_grid(extent, spacing, origin, direction, f):
    return _core.coarse_grid(tuple(extent), tuple(spacing), tuple(origin), tuple(direction), f)


class vtkImageObscurancePreview(_ObscuranceParameters, _Algorithm):
    """APPROXIMATE obscurance: the exact obscurance of a coarser density (C++ class's API).

    Output: the coarse grid (extent 0 .. ceil(n / f) - 1, spacing f times the input's,
    origin at the centre of the first block) with the float array "Obscurance".
    GetCoarseDensity() is what it is the exact obscurance of.
    """

    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, inputType="vtkImageData",
                                        nOutputPorts=1, outputType="vtkImageData")
        self.ShrinkFactor = _core.DEFAULT_SHRINK_FACTOR
        self.NumberOfDirections = _core.DEFAULT_PREVIEW_DIRECTIONS
        self.MaxDistance = 64.0
        self.AutomaticMaxDistance = True
        self.DistanceFunction = _core.DEFAULT_DISTANCE_FUNCTION
        self.DensityMode = 0
        self.InputComponent = 0
        self.NumberOfThreads = 0
        self.OpacityTransferFunction = None
        self.CoarseDensity = None
        self.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS,
                                    vtkDataSetAttributes.SCALARS)

    def SetShrinkFactor(self, f):
        self._set("ShrinkFactor", min(max(int(f), _core.MINIMUM_SHRINK_FACTOR),
                                      _core.MAXIMUM_SHRINK_FACTOR))

    def GetShrinkFactor(self):
        return self.ShrinkFactor

    def GetCoarseDensity(self):
        """The coarse density of the last execution ("CoarseDensity" point scalars on the
        output's grid), or None before the first."""
        return self.CoarseDensity

    def RequestInformation(self, request, inInfo, outInfo):
        info = inInfo[0].GetInformationObject(0)
        out = outInfo.GetInformationObject(0)
        spacing = info.Get(vtkDataObject.SPACING()) if info.Has(vtkDataObject.SPACING()) \
            else (1.0, 1.0, 1.0)
        origin = info.Get(vtkDataObject.ORIGIN()) if info.Has(vtkDataObject.ORIGIN()) \
            else (0.0, 0.0, 0.0)
        direction = info.Get(vtkDataObject.DIRECTION()) if info.Has(vtkDataObject.DIRECTION()) \
            else (1, 0, 0, 0, 1, 0, 0, 0, 1)
        extent, coarse_spacing, coarse_origin = _coarse_grid(
            info.Get(SDDP.WHOLE_EXTENT()), spacing, origin, direction, self.ShrinkFactor)
        out.Set(SDDP.WHOLE_EXTENT(), extent, 6)
        out.Set(vtkDataObject.SPACING(), coarse_spacing, 3)
        out.Set(vtkDataObject.ORIGIN(), coarse_origin, 3)
        vtkDataObject.SetPointDataActiveScalarInfo(out, VTK_FLOAT, 1)
        return 1

    def RequestUpdateExtent(self, request, inInfo, outInfo):
        # Blocks and occluders span the volume: the preview always needs the whole input.
        info = inInfo[0].GetInformationObject(0)
        info.Set(SDDP.UPDATE_EXTENT(), info.Get(SDDP.WHOLE_EXTENT()), 6)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        image = vtkImageData.GetData(inInfo[0])
        output = vtkImageData.GetData(outInfo)
        output.Initialize()
        self.CoarseDensity = None
        array = input_array(self, image)
        if array is None or array.GetNumberOfTuples() != image.GetNumberOfPoints() or \
                image.GetNumberOfPoints() == 0:
            self._error("No point array with one value per voxel to process")
            return 0
        if not 0 <= self.InputComponent < array.GetNumberOfComponents():
            self._error(f"InputComponent {self.InputComponent} does not exist in "
                        f"'{array.GetName() or ''}' ({array.GetNumberOfComponents()} components)")
            return 0
        view = scalars_view(self, array, self.InputComponent)
        if view is None:
            return 0
        scalars, offset, stride = view
        nodes, clamping, log_scale = None, True, False
        if self.OpacityTransferFunction is not None:
            nodes, clamping, log_scale = opacity_nodes(self.OpacityTransferFunction)

        try:
            values, density, _, dmax, aborted = _core.preview(
                scalars, offset, stride, image.GetExtent(), image.GetSpacing(),
                self.ShrinkFactor, self.NumberOfDirections, self.AutomaticMaxDistance,
                self.MaxDistance, self.DistanceFunction, self.DensityMode, nodes, clamping,
                log_scale, number_of_threads(self.NumberOfThreads), progress_of(self))
        except ValueError as error:
            self._error(str(error))
            return 0
        if self.AutomaticMaxDistance:
            self.MaxDistance = dmax  # the value used, without a Modified()
        if aborted:
            return 1
        matrix = image.GetDirectionMatrix()
        direction = [matrix.GetElement(r, c) for r in range(3) for c in range(3)]
        extent, spacing, origin = _coarse_grid(image.GetExtent(), image.GetSpacing(),
                                               image.GetOrigin(), direction, self.ShrinkFactor)
        coarse = vtkImageData()
        for grid in (coarse, output):
            grid.SetExtent(extent)
            grid.SetSpacing(spacing)
            grid.SetOrigin(origin)
            grid.SetDirectionMatrix(matrix)
        coarse.GetPointData().SetScalars(adopt(density, "CoarseDensity"))
        output.GetPointData().SetScalars(adopt(values, OBSCURANCE))
        self.CoarseDensity = coarse
        return 1

    def PrintSelf(self, stream=None, indent=None):
        return "\n".join([f"ShrinkFactor: {self.ShrinkFactor}",
                          f"NumberOfDirections: {self.NumberOfDirections}",
                          f"MaxDistance: {self.MaxDistance}",
                          f"AutomaticMaxDistance: {'On' if self.AutomaticMaxDistance else 'Off'}",
                          f"DistanceFunction: {self.DistanceFunction}",
                          f"DensityMode: {self.DensityMode}",
                          f"OpacityTransferFunction: {self.OpacityTransferFunction}",
                          f"InputComponent: {self.InputComponent}",
                          f"NumberOfThreads: {self.NumberOfThreads}"])
