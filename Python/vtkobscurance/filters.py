# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkImageObscurance for pip's vtk: the C++ class's API and pipeline, in Python, on the core.

PyPI's vtk wheels ship no C++ headers, so the VTK side of the pip package is Python
(VTKPythonAlgorithmBase); the computation is the same core the C++ filter calls
(vtkobscurance._core), so both give the same results, bit for bit.
"""
import math

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import (VTK_FLOAT, vtkCommand, vtkDataArray, vtkOutputWindow,
                                      vtkSMPTools)
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkDataSetAttributes, vtkImageData
from vtkmodules.vtkCommonExecutionModel import (vtkExtentTranslator,
                                                vtkStreamingDemandDrivenPipeline as SDDP)

from . import _core
from .arrays import SUPPORTED_DTYPES, colour_table, opacity_nodes

OBSCURANCE = _core.OBSCURANCE_ARRAY_NAME
SPECTRAL_OBSCURANCE = _core.SPECTRAL_OBSCURANCE_ARRAY_NAME


class _Reporting:
    """Errors and warnings as vtkErrorMacro/vtkWarningMacro give them: an ErrorEvent
    (WarningEvent) with the message for observers, else the output window."""

    def _report(self, event, kind, message):
        if self.HasObserver(event):
            self.InvokeEvent(event, message)
        else:
            text = f"{kind}: In {__name__}, {type(self).__name__}: {message}\n"
            window = vtkOutputWindow.GetInstance()
            if kind == "ERROR":
                window.DisplayErrorText(text)
            else:
                window.DisplayWarningText(text)

    def _error(self, message):
        self._report(vtkCommand.ErrorEvent, "ERROR", message)

    def _warning(self, message):
        self._report(vtkCommand.WarningEvent, "Warning", message)


def _watch(owner, function, attribute):
    """Keeps ``function`` in ``owner.<attribute>`` and makes its changes modify ``owner``
    (the C++ filters count their transfer functions' MTime in their own)."""
    old = getattr(owner, attribute, None)
    tag = getattr(owner, attribute + "_tag", None)
    if old is not None and tag is not None:
        old.RemoveObserver(tag)
    setattr(owner, attribute, function)
    setattr(owner, attribute + "_tag",
            function.AddObserver(vtkCommand.ModifiedEvent, lambda *_: owner.Modified())
            if function is not None else None)
    owner.Modified()


def output_extent(out_info, whole):
    """The extent asked of the output: its UPDATE_EXTENT, or the piece it names."""
    pieces = out_info.Get(SDDP.UPDATE_NUMBER_OF_PIECES()) \
        if out_info.Has(SDDP.UPDATE_NUMBER_OF_PIECES()) else 1
    if pieces <= 1:
        return list(out_info.Get(SDDP.UPDATE_EXTENT()))
    piece = out_info.Get(SDDP.UPDATE_PIECE_NUMBER()) \
        if out_info.Has(SDDP.UPDATE_PIECE_NUMBER()) else 0
    ghosts = out_info.Get(SDDP.UPDATE_NUMBER_OF_GHOST_LEVELS()) \
        if out_info.Has(SDDP.UPDATE_NUMBER_OF_GHOST_LEVELS()) else 0
    extent = [0] * 6
    vtkExtentTranslator().PieceToExtentThreadSafe(
        piece, pieces, ghosts, list(whole), extent, vtkExtentTranslator.BLOCK_MODE, 0)
    out_info.Set(SDDP.UPDATE_EXTENT(), extent, 6)
    return extent


def request_halo(in_info, out_info, distance):
    """Asks the input for the output's extent grown by ceil(distance / spacing) voxels."""
    whole = in_info.Get(SDDP.WHOLE_EXTENT())
    spacing = in_info.Get(vtkDataObject.SPACING()) if in_info.Has(vtkDataObject.SPACING()) \
        else (1.0, 1.0, 1.0)
    extent = output_extent(out_info, whole)
    for j in range(3):
        size = float(whole[2 * j + 1] - whole[2 * j])
        halo = math.ceil(distance / spacing[j]) \
            if spacing[j] > 0 and distance > 0 and math.isfinite(distance / spacing[j]) else size
        halo = int(max(0.0, min(halo, size)))
        extent[2 * j] = max(whole[2 * j], extent[2 * j] - halo)
        extent[2 * j + 1] = min(whole[2 * j + 1], extent[2 * j + 1] + halo)
    in_info.Set(SDDP.UPDATE_EXTENT(), extent, 6)
    in_info.Set(SDDP.UPDATE_PIECE_NUMBER(), 0)
    in_info.Set(SDDP.UPDATE_NUMBER_OF_PIECES(), 1)
    in_info.Set(SDDP.UPDATE_NUMBER_OF_GHOST_LEVELS(), 0)


def pass_point_data(image, extent, output):
    """The input's point arrays on the output's extent (vtkObscurancePassPointData)."""
    if list(extent) == list(image.GetExtent()):
        output.GetPointData().PassData(image.GetPointData())
        return
    voxels = (extent[1] - extent[0] + 1) * (extent[3] - extent[2] + 1) * (extent[5] - extent[4] + 1)
    output.GetPointData().CopyAllocate(image.GetPointData(), voxels)
    output.GetPointData().CopyStructuredData(image.GetPointData(), image.GetExtent(), extent)


def input_array(algorithm, data):
    """The array SetInputArrayToProcess names (vtkAlgorithm::GetInputArrayToProcess, which
    Python cannot call): by name or by attribute, in point or cell data."""
    info = algorithm.GetInputArrayInformation(0)
    association = info.Get(vtkDataObject.FIELD_ASSOCIATION()) \
        if info.Has(vtkDataObject.FIELD_ASSOCIATION()) else vtkDataObject.FIELD_ASSOCIATION_POINTS
    fields = data.GetCellData() if association == vtkDataObject.FIELD_ASSOCIATION_CELLS \
        else data.GetPointData()
    if info.Has(vtkDataObject.FIELD_NAME()):
        return fields.GetAbstractArray(info.Get(vtkDataObject.FIELD_NAME()))
    if info.Has(vtkDataObject.FIELD_ATTRIBUTE_TYPE()):
        return fields.GetAbstractAttribute(info.Get(vtkDataObject.FIELD_ATTRIBUTE_TYPE()))
    return None


def scalars_view(algorithm, array, component):
    """(numpy view, offset, stride) of a VTK array for the core, or None (reported)."""
    if array is None:
        algorithm._error("No input array to process (set point scalars or SetInputArrayToProcess)")
        return None
    if not isinstance(array, vtkDataArray):
        algorithm._error(f"Unsupported scalar type {array.GetDataTypeAsString()}")
        return None
    components = array.GetNumberOfComponents()
    if component >= components:
        algorithm._error(f"InputComponent {component} does not exist: the array "
                         f"'{array.GetName() or ''}' has {components} components")
        return None
    try:
        values = vtk_to_numpy(array)
    except (AssertionError, KeyError, TypeError, ValueError):
        values = None
    if values is None or values.dtype not in SUPPORTED_DTYPES:
        algorithm._error(f"Unsupported scalar type {array.GetDataTypeAsString()}")
        return None
    return np.ascontiguousarray(values).reshape(-1), component, components


def number_of_threads(requested):
    """The threads the core uses: ``requested`` when positive; else vtkSMPTools' count,
    where pip's vtk has a parallel backend; else (its Sequential backend, the wheels'
    default) one per core, as the C++ filter gets from Debian's TBB backend."""
    if requested > 0:
        return requested
    if vtkSMPTools.GetBackend() != "Sequential":
        return vtkSMPTools.GetEstimatedNumberOfThreads()
    return 0


def adopt(values, name, components=1):
    """A vtkFloatArray over a float32 numpy array without a copy: the VTK array keeps the
    numpy array alive (numpy_to_vtk's reference, kept by VTK's Python wrapping)."""
    array = numpy_to_vtk(values.reshape(-1, components) if components > 1 else values,
                         deep=False, array_type=VTK_FLOAT)
    array.SetName(name)
    return array


def progress_of(algorithm):
    """The core's progress callback for a VTK algorithm: UpdateProgress, and AbortExecute as
    the stop."""
    def progress(fraction):
        algorithm.UpdateProgress(fraction)
        return not algorithm.GetAbortExecute()
    return progress


class _Algorithm(_Reporting, VTKPythonAlgorithmBase):
    """What every class of the pip package shares: Set/Get with Modified, SetInputData and
    GetOutput (which VTKPythonAlgorithmBase lacks), the thread count, the printout."""

    NumberOfThreads = 0

    def _set(self, name, value):
        if getattr(self, name) != value:
            setattr(self, name, value)
            self.Modified()

    def SetInputData(self, data):
        self.SetInputDataObject(0, data)

    def GetOutput(self):
        return self.GetOutputDataObject(0)

    def SetNumberOfThreads(self, threads):
        """Threads of the computation (pip package only): 0, the default, follows
        vtkSMPTools, or uses one per core where pip's vtk computes sequentially."""
        self._set("NumberOfThreads", max(0, int(threads)))

    def GetNumberOfThreads(self):
        return self.NumberOfThreads

    def __str__(self):
        return f"{type(self).__name__} (vtkobscurance, pip package)\n{self.PrintSelf()}\n"


class _ObscuranceParameters:
    """The parameters vtkImageObscurance and vtkImageObscurancePreview share (the C++
    classes' vtkObscuranceParametersMacro, and the preview's copies of them)."""

    AllOrNothing, Linear, Exponential, SquareRoot = 0, 1, 2, 3
    Intensity, Opacity = 0, 1

    def SetNumberOfDirections(self, count):
        self._set("NumberOfDirections", int(count))

    def GetNumberOfDirections(self):
        return self.NumberOfDirections

    def SetMaxDistance(self, distance):
        """An explicit dmax turns AutomaticMaxDistance off."""
        if self.MaxDistance != distance or self.AutomaticMaxDistance:
            self.MaxDistance = float(distance)
            self.AutomaticMaxDistance = False
            self.Modified()

    def GetMaxDistance(self):
        return self.MaxDistance

    def SetAutomaticMaxDistance(self, on):
        self._set("AutomaticMaxDistance", bool(on))

    def GetAutomaticMaxDistance(self):
        return self.AutomaticMaxDistance

    def AutomaticMaxDistanceOn(self):
        self.SetAutomaticMaxDistance(True)

    def AutomaticMaxDistanceOff(self):
        self.SetAutomaticMaxDistance(False)

    def SetDistanceFunction(self, function):
        self._set("DistanceFunction", min(max(int(function), self.AllOrNothing), self.SquareRoot))

    def GetDistanceFunction(self):
        return self.DistanceFunction

    def GetDistanceFunctionAsString(self):
        return _core.distance_function_name(self.DistanceFunction)

    def SetDistanceFunctionToAllOrNothing(self):
        self.SetDistanceFunction(self.AllOrNothing)

    def SetDistanceFunctionToLinear(self):
        self.SetDistanceFunction(self.Linear)

    def SetDistanceFunctionToExponential(self):
        self.SetDistanceFunction(self.Exponential)

    def SetDistanceFunctionToSquareRoot(self):
        self.SetDistanceFunction(self.SquareRoot)

    def SetDensityMode(self, mode):
        self._set("DensityMode", min(max(int(mode), self.Intensity), self.Opacity))

    def GetDensityMode(self):
        return self.DensityMode

    def SetDensityModeToIntensity(self):
        self.SetDensityMode(self.Intensity)

    def SetDensityModeToOpacity(self):
        self.SetDensityMode(self.Opacity)

    def SetOpacityTransferFunction(self, function):
        if function is not self.OpacityTransferFunction:
            _watch(self, function, "OpacityTransferFunction")

    def GetOpacityTransferFunction(self):
        return self.OpacityTransferFunction

    def SetInputComponent(self, component):
        self._set("InputComponent", int(component))

    def GetInputComponent(self):
        return self.InputComponent


class vtkImageObscurance(_ObscuranceParameters, _Algorithm):
    """The obscurance of a volume (Ruiz et al. 2008): C++ vtkImageObscurance's API.

    Input: vtkImageData with point scalars (or SetInputArrayToProcess).  Output: the same
    grid with the float arrays "Obscurance" (active scalars) and, with a
    ColorTransferFunction, "SpectralObscurance" (3 components).  Streams with the dmax
    halo as the C++ filter does.  docs/obscurance.md has the definition.
    """

    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, inputType="vtkImageData",
                                        nOutputPorts=1, outputType="vtkImageData")
        self.NumberOfDirections = _core.DEFAULT_NUMBER_OF_DIRECTIONS
        self.MaxDistance = 1.0
        self.AutomaticMaxDistance = True
        self.DistanceFunction = _core.DEFAULT_DISTANCE_FUNCTION
        self.DensityMode = self.Intensity
        self.InputComponent = 0
        self.AmbientColor = (1.0, 1.0, 1.0)
        self.PassInputArrays = False
        self.VisibleVoxelsOnly = False
        self.NumberOfNaNVoxels = 0
        self.NumberOfThreads = 0
        self.OpacityTransferFunction = None
        self.ColorTransferFunction = None
        self.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS,
                                    vtkDataSetAttributes.SCALARS)

    # --- the C++ class's own API (the shared parameters are _ObscuranceParameters') ------
    def SetColorTransferFunction(self, function):
        if function is not self.ColorTransferFunction:
            _watch(self, function, "ColorTransferFunction")

    def GetColorTransferFunction(self):
        return self.ColorTransferFunction

    def SetAmbientColor(self, r, g=None, b=None):
        color = tuple(float(c) for c in (r if g is None else (r, g, b)))
        self._set("AmbientColor", color)

    def GetAmbientColor(self):
        return self.AmbientColor

    def SetPassInputArrays(self, on):
        self._set("PassInputArrays", bool(on))

    def GetPassInputArrays(self):
        return self.PassInputArrays

    def PassInputArraysOn(self):
        self.SetPassInputArrays(True)

    def PassInputArraysOff(self):
        self.SetPassInputArrays(False)

    def SetVisibleVoxelsOnly(self, on):
        self._set("VisibleVoxelsOnly", bool(on))

    def GetVisibleVoxelsOnly(self):
        return self.VisibleVoxelsOnly

    def VisibleVoxelsOnlyOn(self):
        self.SetVisibleVoxelsOnly(True)

    def VisibleVoxelsOnlyOff(self):
        self.SetVisibleVoxelsOnly(False)

    def GetNumberOfNaNVoxels(self):
        return self.NumberOfNaNVoxels

    @staticmethod
    def GetDirections(count, directions):
        """Fills a vtkDoubleArray with the unit directions of a valid count; False (and an
        empty array) for another count."""
        directions.SetNumberOfComponents(3)
        directions.SetNumberOfTuples(0)
        if not _core.is_valid_direction_count(int(count)):
            return False
        generated = _core.directions(int(count))
        directions.SetNumberOfTuples(len(generated))
        for i, u in enumerate(generated):
            directions.SetTuple3(i, *u)
        return True

    # The shared settings, as the core defines them (the C++ class's static methods).
    @staticmethod
    def IsValidNumberOfDirections(count):
        return bool(_core.is_valid_direction_count(int(count)))

    @staticmethod
    def GetNumberOfValidDirectionCounts():
        return len(_core.DIRECTION_COUNTS)

    @staticmethod
    def GetValidDirectionCount(index):
        counts = _core.DIRECTION_COUNTS
        return counts[index] if 0 <= index < len(counts) else 0

    @staticmethod
    def GetValidDirectionCountsAsString():
        return _core.direction_counts_text()

    @staticmethod
    def GetDefaultNumberOfDirections():
        return _core.DEFAULT_NUMBER_OF_DIRECTIONS

    @staticmethod
    def GetDistanceFunctionName(function):
        return _core.distance_function_name(int(function))

    @staticmethod
    def GetDistanceFunctionOptionName(function):
        return _core.distance_function_option_name(int(function))

    @staticmethod
    def GetDistanceFunctionOptionNamesAsString():
        return _core.distance_function_option_names_text()

    @staticmethod
    def GetDistanceFunctionFromName(name):
        return _core.distance_function_from_name(str(name))

    @staticmethod
    def ComputeAutomaticMaxDistance(spacing):
        return _core.automatic_max_distance([float(s) for s in spacing])

    @staticmethod
    def GetObscuranceArrayName():
        return _core.OBSCURANCE_ARRAY_NAME

    @staticmethod
    def GetSpectralObscuranceArrayName():
        return _core.SPECTRAL_OBSCURANCE_ARRAY_NAME

    def _resolve_max_distance(self, spacing):
        return _core.automatic_max_distance(tuple(spacing)) if self.AutomaticMaxDistance \
            else self.MaxDistance

    # --- the pipeline ----------------------------------------------------------------------
    def RequestInformation(self, request, inInfo, outInfo):
        vtkDataObject.SetPointDataActiveScalarInfo(outInfo.GetInformationObject(0), VTK_FLOAT, 1)
        return 1

    def RequestUpdateExtent(self, request, inInfo, outInfo):
        info = inInfo[0].GetInformationObject(0)
        spacing = info.Get(vtkDataObject.SPACING()) if info.Has(vtkDataObject.SPACING()) \
            else (1.0, 1.0, 1.0)
        request_halo(info, outInfo.GetInformationObject(0),
                     self._resolve_max_distance(spacing))
        return 1

    def RequestData(self, request, inInfo, outInfo):
        image = vtkImageData.GetData(inInfo[0])
        output = vtkImageData.GetData(outInfo)
        self.NumberOfNaNVoxels = 0
        output.Initialize()
        extent = list(outInfo.GetInformationObject(0).Get(SDDP.UPDATE_EXTENT()))
        if self.InputComponent < 0:
            self._error(f"InputComponent must be non-negative, got {self.InputComponent}")
            return 0
        view = scalars_view(self, input_array(self, image), self.InputComponent)
        if view is None:
            return 0
        scalars, offset, stride = view
        if scalars.size != image.GetNumberOfPoints() * stride:
            self._error("The input array must have one tuple per point")
            return 0
        spacing = image.GetSpacing()
        nodes = values = rgb = None
        clamping, log_scale = True, False
        if self.OpacityTransferFunction is not None:
            nodes, clamping, log_scale = opacity_nodes(self.OpacityTransferFunction)
        if self.ColorTransferFunction is not None:
            values, rgb = colour_table(self.ColorTransferFunction, scalars[offset::stride])
        data_range = None
        if self.VisibleVoxelsOnly and self.OpacityTransferFunction is not None:
            data_range = input_array(self, image).GetRange(self.InputComponent)

        try:
            result = _core.obscurance(
                scalars, offset, stride, image.GetExtent(), spacing, extent,
                self.NumberOfDirections, self.AutomaticMaxDistance, self.MaxDistance,
                self.DistanceFunction, self.DensityMode, nodes, clamping, log_scale, values,
                rgb, self.AmbientColor, self.VisibleVoxelsOnly, data_range,
                number_of_threads(self.NumberOfThreads), progress_of(self))
        except ValueError as error:
            self._error(str(error))
            return 0
        obscurance_values, spectral_values, nan_voxels, dmax, aborted = result
        self.NumberOfNaNVoxels = nan_voxels
        if self.AutomaticMaxDistance:
            self.MaxDistance = dmax  # the value used, without a Modified()
        if aborted:
            return 1
        if nan_voxels:
            self._warning(f"{nan_voxels} NaN voxels: they never occlude and get obscurance 1")
        output.SetExtent(extent)
        output.SetOrigin(image.GetOrigin())
        output.SetSpacing(spacing)
        output.SetDirectionMatrix(image.GetDirectionMatrix())
        array = adopt(obscurance_values, OBSCURANCE)
        if self.PassInputArrays:
            pass_point_data(image, extent, output)
        output.GetPointData().AddArray(array)
        output.GetPointData().SetActiveScalars(OBSCURANCE)
        if spectral_values is not None:
            output.GetPointData().AddArray(adopt(spectral_values, SPECTRAL_OBSCURANCE, 3))
        return 1

    def PrintSelf(self, stream=None, indent=None):
        """The parameters, one per line, as the C++ PrintSelf lists them."""
        lines = [f"NumberOfDirections: {self.NumberOfDirections}",
                 f"MaxDistance: {self.MaxDistance}",
                 f"AutomaticMaxDistance: {'On' if self.AutomaticMaxDistance else 'Off'}",
                 f"DistanceFunction: {self.GetDistanceFunctionAsString()}",
                 f"DensityMode: {'Opacity' if self.DensityMode else 'Intensity'}",
                 f"OpacityTransferFunction: {self.OpacityTransferFunction}",
                 f"InputComponent: {self.InputComponent}",
                 f"ColorTransferFunction: {self.ColorTransferFunction}",
                 f"AmbientColor: {self.AmbientColor}",
                 f"PassInputArrays: {'On' if self.PassInputArrays else 'Off'}",
                 f"VisibleVoxelsOnly: {'On' if self.VisibleVoxelsOnly else 'Off'}",
                 f"NumberOfNaNVoxels: {self.NumberOfNaNVoxels}",
                 f"NumberOfThreads: {self.NumberOfThreads}"]
        return "\n".join(lines)
