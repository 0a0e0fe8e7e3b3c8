# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkViewpointSaliency for pip's vtk: the C++ class's API, table and cameras, on the core.

The saliency of viewpoints (Ruiz et al. 2008, eq. 6) as a VTKPythonAlgorithmBase; the
inputs are those of vtkImageSaliencyOpacity (_saliency_filters._SaliencyInputs).  Imported
by saliency.py.
"""
import math

from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkTable
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkRenderingCore import vtkCamera

from . import _core
from ._saliency_filters import _SaliencyInputs, _values
from .arrays import opacity_nodes
from .filters import number_of_threads, progress_of

VIEW_COLUMNS = ("Saliency", "VoxelSaliency", "ProjectedArea", "SaliencyPerUnitArea")
BEST_VIEWS = ("MostSalientView", "LeastSalientView", "MostSalientPerUnitAreaView")


class vtkViewpointSaliency(_SaliencyInputs):
    """The saliency of viewpoints (eq. 6) and the most salient views: C++
    vtkViewpointSaliency's API.

    Output: a vtkTable, one row per viewpoint: "ViewpointDirection", "Saliency",
    "VoxelSaliency", "ProjectedArea", "SaliencyPerUnitArea", then PlaceCamera's camera
    ("CameraPosition", "CameraFocalPoint", "CameraViewUp", "CameraParallelScale"); its field
    data holds "MostSalientView", "LeastSalientView" and "MostSalientPerUnitAreaView".
    """

    @staticmethod
    def GetDefaultNumberOfViewpoints():
        return _core.DEFAULT_NUMBER_OF_VIEWPOINTS

    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=2, inputType="vtkImageData",
                                        nOutputPorts=1, outputType="vtkTable")
        self.NumberOfViewpoints = _core.DEFAULT_NUMBER_OF_VIEWPOINTS
        self.AreaOpacityThreshold = 0.0
        self.MostSalientView = self.LeastSalientView = self.MostSalientPerUnitAreaView = -1
        self.Directions = []
        self.Center = (0.0, 0.0, 0.0)
        self.Radius = 0.0
        self.DirectionMatrix = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
        self._init_inputs()

    def SetNumberOfViewpoints(self, count):
        self._set("NumberOfViewpoints", int(count))

    def GetNumberOfViewpoints(self):
        return self.NumberOfViewpoints

    def SetAreaOpacityThreshold(self, threshold):
        self._set("AreaOpacityThreshold", min(max(float(threshold), 0.0), 1.0))

    def GetAreaOpacityThreshold(self):
        return self.AreaOpacityThreshold

    def GetMostSalientView(self):
        return self.MostSalientView

    def GetLeastSalientView(self):
        return self.LeastSalientView

    def GetMostSalientPerUnitAreaView(self):
        return self.MostSalientPerUnitAreaView

    def GetNumberOfViews(self):
        return len(self.Directions)

    def GetViewpointDirection(self, view, direction):
        """Fills ``direction`` with u of a view of the last execution; False out of range."""
        if not 0 <= view < self.GetNumberOfViews():
            return False
        direction[:] = self.Directions[view]
        return True

    def PlaceCamera(self, camera, view):
        """The C++ PlaceCamera: focal point at the centre, position three bounding radii
        along u (through the direction matrix), parallel projection; False (camera
        untouched) for no camera or a view out of range."""
        u = [0.0, 0.0, 0.0]
        if camera is None or not self.GetViewpointDirection(view, u):
            return False
        d = self.DirectionMatrix
        w = [d[3 * i] * u[0] + d[3 * i + 1] * u[1] + d[3 * i + 2] * u[2] for i in range(3)]
        norm = math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
        w = [c / norm for c in w]
        # View up: the world axis least aligned with the view direction, made orthogonal.
        axis = 0
        for j in (1, 2):
            if abs(w[j]) < abs(w[axis]):
                axis = j
        up = [0.0, 0.0, 0.0]
        up[axis] = 1.0
        along = up[axis] * w[axis]
        up_norm = 0.0
        for j in range(3):
            up[j] -= along * w[j]
            up_norm += up[j] * up[j]
        up_norm = math.sqrt(up_norm)
        distance = 3.0 * self.Radius
        c = self.Center
        camera.SetFocalPoint(c)
        camera.SetPosition(c[0] + distance * w[0], c[1] + distance * w[1], c[2] + distance * w[2])
        camera.SetViewUp(up[0] / up_norm, up[1] / up_norm, up[2] / up_norm)
        camera.ParallelProjectionOn()
        camera.SetParallelScale(self.Radius)
        camera.SetClippingRange(distance - 1.01 * self.Radius, distance + 1.01 * self.Radius)
        return True

    def RequestInformation(self, request, inInfo, outInfo):
        return 1

    def RequestUpdateExtent(self, request, inInfo, outInfo):
        # Every view needs every voxel.
        for port in range(2):
            for c in range(inInfo[port].GetNumberOfInformationObjects()):
                info = inInfo[port].GetInformationObject(c)
                if info.Has(SDDP.WHOLE_EXTENT()):
                    info.Set(SDDP.UPDATE_EXTENT(), info.Get(SDDP.WHOLE_EXTENT()), 6)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        self.MostSalientView = self.LeastSalientView = self.MostSalientPerUnitAreaView = -1
        self.Directions = []
        output = vtkTable.GetData(outInfo)
        inputs = self._inputs(inInfo)
        if inputs is None or output is None:
            return 0
        volume, saliency_image = inputs
        output.Initialize()
        extent = volume.GetExtent()
        spacing = volume.GetSpacing()
        problem = _core.check_viewpoint_saliency(
            extent, saliency_image.GetExtent(), spacing, self.OpacityTransferFunction is not None,
            self.NumberOfViewpoints, self.AreaOpacityThreshold)
        if problem:
            self._error(problem)
            return 0
        arrays = self._arrays(volume, saliency_image)
        if arrays is None:
            return 0
        scalars, saliency = arrays
        nodes, clamping, log_scale = opacity_nodes(self.OpacityTransferFunction)
        try:
            columns, aborted = _core.viewpoint_saliency(
                _values(scalars), self.InputComponent, scalars.GetNumberOfComponents(), extent,
                spacing, _values(saliency), 0, 1, nodes, clamping, log_scale,
                self.NumberOfViewpoints, self.AreaOpacityThreshold,
                number_of_threads(self.NumberOfThreads), progress_of(self))
        except ValueError as error:
            self._error(str(error))
            return 0
        if aborted or self.GetAbortExecute():
            output.Initialize()
            return 1
        for name in ("ViewpointDirection",) + VIEW_COLUMNS:
            column = numpy_to_vtk(columns[name], deep=True)
            column.SetName(name)
            output.AddColumn(column)
        self.Directions = [tuple(u) for u in columns["ViewpointDirection"].tolist()]
        self.MostSalientView, self.LeastSalientView, self.MostSalientPerUnitAreaView = (
            columns[name] for name in BEST_VIEWS)
        # Camera placement: the centre and bounding radius in world space.
        centre = [0.5 * (extent[0] + extent[1]), 0.5 * (extent[2] + extent[3]),
                  0.5 * (extent[4] + extent[5])]
        point = [0.0, 0.0, 0.0]
        volume.TransformContinuousIndexToPhysicalPoint(centre, point)
        self.Center = tuple(point)
        diagonal = 0.0
        for j in range(3):
            length = (extent[2 * j + 1] - extent[2 * j]) * spacing[j]
            diagonal += length * length
        self.Radius = max(0.5 * math.sqrt(diagonal), 0.5 * min(spacing))
        matrix = volume.GetDirectionMatrix()
        self.DirectionMatrix = tuple(matrix.GetElement(i, j) for i in range(3) for j in range(3))
        self._add_camera_columns(output)
        self.UpdateProgress(1.0)
        return 1

    def _add_camera_columns(self, output):
        # PlaceCamera's result for each view, as the C++ class writes them (one camera).
        views = self.GetNumberOfViews()
        names = ("CameraPosition", "CameraFocalPoint", "CameraViewUp")
        columns = [vtkDoubleArray() for _ in range(4)]
        for column, name in zip(columns, names + ("CameraParallelScale",)):
            column.SetName(name)
            column.SetNumberOfComponents(3 if name in names else 1)
            column.SetNumberOfTuples(views)
        camera = vtkCamera()
        for v in range(views):
            self.PlaceCamera(camera, v)
            columns[0].SetTuple(v, camera.GetPosition())
            columns[1].SetTuple(v, camera.GetFocalPoint())
            columns[2].SetTuple(v, camera.GetViewUp())
            columns[3].SetValue(v, camera.GetParallelScale())
        for column in columns:
            output.AddColumn(column)
        for name in BEST_VIEWS:
            index = vtkIntArray()
            index.SetName(name)
            index.InsertNextValue(getattr(self, name))
            output.GetFieldData().AddArray(index)

    def PrintSelf(self, stream=None, indent=None):
        return "\n".join(
            [f"NumberOfViewpoints: {self.NumberOfViewpoints}"] + self._input_lines()
            + [f"AreaOpacityThreshold: {self.AreaOpacityThreshold}",
               f"MostSalientView: {self.MostSalientView}",
               f"LeastSalientView: {self.LeastSalientView}",
               f"MostSalientPerUnitAreaView: {self.MostSalientPerUnitAreaView}",
               f"NumberOfViews: {self.GetNumberOfViews()}", f"Center: {self.Center}",
               f"Radius: {self.Radius}", f"DirectionMatrix: {self.DirectionMatrix}",
               f"NumberOfThreads: {self.NumberOfThreads}"])
