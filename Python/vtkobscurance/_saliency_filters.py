# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The saliency filters for pip's vtk: the C++ classes' API and pipelines, on the core.

vtkImageSaliency and vtkImageSaliencyOpacity as VTKPythonAlgorithmBase subclasses (PyPI's vtk
ships no C++ headers), and what vtkViewpointSaliency (_viewpoint_saliency.py) shares with
them, calling the core functions the C++ filters call: the same results, bit for bit, the
same messages.  Imported by saliency.py.
"""
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import (VTK_DOUBLE_MAX, VTK_FLOAT, VTK_INT_MAX, vtkDataArray,
                                      vtkDoubleArray)
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkDataSetAttributes, vtkImageData
from vtkmodules.vtkCommonExecutionModel import (vtkAlgorithm,
                                                vtkStreamingDemandDrivenPipeline as SDDP)

from . import _core
from .arrays import SUPPORTED_DTYPES, opacity_nodes
from .filters import _Algorithm, _watch, adopt, number_of_threads, output_extent, progress_of, \
    pass_point_data

WEIGHT_FUNCTIONS = ("Distance", "InverseDistance", "Uniform")
MODES = ("Multiply", "ThresholdGain")
SALIENCY = _core.SALIENCY_ARRAY_NAME
GRADIENT = _core.OBSCURANCE_GRADIENT_ARRAY_NAME
SALIENCY_MAXIMUM = _core.SALIENCY_MAXIMUM_ARRAY_NAME
MODULATED_OPACITY = _core.MODULATED_OPACITY_ARRAY_NAME


def _input_array(algorithm, index, data):
    """The array SetInputArrayToProcess(index, ...) names on ``data``, or None."""
    info = algorithm.GetInputArrayInformation(index)
    association = info.Get(vtkDataObject.FIELD_ASSOCIATION()) \
        if info.Has(vtkDataObject.FIELD_ASSOCIATION()) else vtkDataObject.FIELD_ASSOCIATION_POINTS
    fields = data.GetCellData() if association == vtkDataObject.FIELD_ASSOCIATION_CELLS \
        else data.GetPointData()
    if info.Has(vtkDataObject.FIELD_NAME()):
        array = fields.GetAbstractArray(info.Get(vtkDataObject.FIELD_NAME()))
    elif info.Has(vtkDataObject.FIELD_ATTRIBUTE_TYPE()):
        array = fields.GetAbstractAttribute(info.Get(vtkDataObject.FIELD_ATTRIBUTE_TYPE()))
    else:
        array = None
    return array if isinstance(array, vtkDataArray) else None


def _values(array):
    """The flat numpy values of a VTK array; a type numpy cannot view (vtkBitArray...) is
    read as doubles, as the C++ filters do."""
    try:
        values = vtk_to_numpy(array)
    except (AssertionError, KeyError, TypeError, ValueError):
        values = None
    if values is None or values.dtype not in SUPPORTED_DTYPES:
        copy = vtkDoubleArray()
        copy.DeepCopy(array)
        values = vtk_to_numpy(copy).copy()
    return np.ascontiguousarray(values).reshape(-1)


def _request_input_extent(in_info, extent):
    in_info.Set(SDDP.UPDATE_EXTENT(), list(extent), 6)
    in_info.Set(SDDP.UPDATE_PIECE_NUMBER(), 0)
    in_info.Set(SDDP.UPDATE_NUMBER_OF_PIECES(), 1)
    in_info.Set(SDDP.UPDATE_NUMBER_OF_GHOST_LEVELS(), 0)


class vtkImageSaliency(_Algorithm):
    """Voxel saliency, the magnitude of the obscurance gradient: C++ vtkImageSaliency's API.

    Input: vtkImageData with the point array "Obscurance" (or SetInputArrayToProcess; 3
    components are reduced to their luminance).  Output: the same grid with "Saliency"
    (active scalars), optionally "ObscuranceGradient", and the field array
    "SaliencyMaximum" when scaled.  Streams with a halo of R voxels unless the scale is the
    whole volume's maximum.
    """

    Distance, InverseDistance, Uniform = 0, 1, 2

    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, inputType="vtkImageData",
                                        nOutputPorts=1, outputType="vtkImageData")
        self.NeighborhoodRadius = _core.DEFAULT_SALIENCY_RADIUS
        self.WeightFunction = self.Distance
        self.NormalizeGradient = True
        self.ScaleToUnitRange = True
        self.ScaleMaximum = 0.0
        self.OutputGradient = False
        self.PassInputArrays = False
        self.SaliencyMaximum = 0.0
        self.NumberOfNonFiniteVoxels = 0
        self.NumberOfThreads = 0
        self.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS,
                                    _core.OBSCURANCE_ARRAY_NAME)

    def SetNeighborhoodRadius(self, radius):
        self._set("NeighborhoodRadius", int(radius))

    def GetNeighborhoodRadius(self):
        return self.NeighborhoodRadius

    def SetWeightFunction(self, function):
        self._set("WeightFunction", min(max(int(function), self.Distance), self.Uniform))

    def GetWeightFunction(self):
        return self.WeightFunction

    def SetWeightFunctionToDistance(self):
        self.SetWeightFunction(self.Distance)

    def SetWeightFunctionToInverseDistance(self):
        self.SetWeightFunction(self.InverseDistance)

    def SetWeightFunctionToUniform(self):
        self.SetWeightFunction(self.Uniform)

    def GetWeightFunctionAsString(self):
        return _core.saliency_weight_function_name(self.WeightFunction)

    def SetScaleMaximum(self, maximum):
        self._set("ScaleMaximum", min(max(float(maximum), 0.0), VTK_DOUBLE_MAX))

    def GetScaleMaximum(self):
        return self.ScaleMaximum

    def GetSaliencyMaximum(self):
        return self.SaliencyMaximum

    def GetNumberOfNonFiniteVoxels(self):
        return self.NumberOfNonFiniteVoxels

    @staticmethod
    def GetSaliencyArrayName():
        return SALIENCY

    @staticmethod
    def ComputeNormalization(radius, weight_function, spacing, normalization):
        """Fills ``normalization`` with M_jj; False for a radius other than 1 or 2 or a
        spacing that is not positive and finite."""
        try:
            values = _core.saliency_normalization(int(radius), int(weight_function),
                                                  tuple(float(s) for s in spacing))
        except ValueError:
            return False
        normalization[:] = values
        return True

    def _needs_whole_volume(self):
        return self.ScaleToUnitRange and not self.ScaleMaximum > 0.0

    def RequestInformation(self, request, inInfo, outInfo):
        vtkDataObject.SetPointDataActiveScalarInfo(outInfo.GetInformationObject(0), VTK_FLOAT, 1)
        return 1

    def RequestUpdateExtent(self, request, inInfo, outInfo):
        # The [0, 1] scale is the maximum over the whole volume; otherwise the neighbourhood.
        info = inInfo[0].GetInformationObject(0)
        whole = info.Get(SDDP.WHOLE_EXTENT())
        extent = output_extent(outInfo.GetInformationObject(0), whole)
        halo = min(2, max(0, self.NeighborhoodRadius))
        for j in range(3):
            if self._needs_whole_volume():
                extent[2 * j], extent[2 * j + 1] = whole[2 * j], whole[2 * j + 1]
            else:
                extent[2 * j] = max(whole[2 * j], extent[2 * j] - halo)
                extent[2 * j + 1] = min(whole[2 * j + 1], extent[2 * j + 1] + halo)
        _request_input_extent(info, extent)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        image = vtkImageData.GetData(inInfo[0])
        output = vtkImageData.GetData(outInfo)
        self.SaliencyMaximum = 0.0
        self.NumberOfNonFiniteVoxels = 0
        output.Initialize()
        extent = list(outInfo.GetInformationObject(0).Get(SDDP.UPDATE_EXTENT()))
        whole = list(inInfo[0].GetInformationObject(0).Get(SDDP.WHOLE_EXTENT()))
        spacing = image.GetSpacing()
        problem = _core.check_saliency(image.GetExtent(), spacing, extent, whole,
                                       self.NeighborhoodRadius, self.WeightFunction,
                                       self.ScaleToUnitRange, self.ScaleMaximum)
        if problem:
            self._error(problem)
            return 0
        array = _input_array(self, 0, image)
        if array is None:
            info = self.GetInputArrayInformation(0)
            name = info.Get(vtkDataObject.FIELD_NAME()) \
                if info.Has(vtkDataObject.FIELD_NAME()) else ""
            self._error(f"No obscurance array: the input has no point array '{name}' (run "
                        "vtkImageObscurance first, or choose the array with "
                        "SetInputArrayToProcess)")
            return 0
        components = array.GetNumberOfComponents()
        if components not in (1, 3):
            self._error(f"The obscurance array '{array.GetName() or ''}' has {components} "
                        "components: expected 1 (Obscurance) or 3 (SpectralObscurance, "
                        "reduced by luminance)")
            return 0
        if array.GetNumberOfTuples() != image.GetNumberOfPoints():
            self._error("The obscurance array must have one tuple per point")
            return 0
        try:
            result = _core.saliency(
                _values(array), 0, components, image.GetExtent(), spacing, extent, whole,
                self.NeighborhoodRadius, self.WeightFunction, self.NormalizeGradient,
                self.ScaleToUnitRange, self.ScaleMaximum, self.OutputGradient,
                components == 3, number_of_threads(self.NumberOfThreads), progress_of(self))
        except ValueError as error:
            self._error(str(error))
            return 0
        values, gradient, maximum, scale, non_finite, aborted = result
        if aborted:
            return 1
        self.SaliencyMaximum = maximum
        self.NumberOfNonFiniteVoxels = non_finite
        if non_finite:
            self._warning(f"{non_finite} voxels have a non-finite obscurance gradient: their "
                          "saliency is 0")
        output.SetExtent(extent)
        output.SetOrigin(image.GetOrigin())
        output.SetSpacing(spacing)
        output.SetDirectionMatrix(image.GetDirectionMatrix())
        if self.ScaleToUnitRange:
            field = vtkDoubleArray()
            field.SetName(SALIENCY_MAXIMUM)
            field.SetNumberOfTuples(1)
            field.SetValue(0, scale)
            output.GetFieldData().AddArray(field)
        if self.PassInputArrays:
            pass_point_data(image, extent, output)
        output.GetPointData().AddArray(adopt(values, SALIENCY))
        output.GetPointData().SetActiveScalars(SALIENCY)
        if gradient is not None:
            output.GetPointData().AddArray(adopt(gradient, GRADIENT, 3))
        return 1

    def PrintSelf(self, stream=None, indent=None):
        """The parameters, one per line, as the C++ PrintSelf lists them."""
        on = {True: "On", False: "Off"}
        return "\n".join([
            f"NeighborhoodRadius: {self.NeighborhoodRadius}",
            f"WeightFunction: {self.GetWeightFunctionAsString()}",
            f"NormalizeGradient: {on[bool(self.NormalizeGradient)]}",
            f"ScaleToUnitRange: {on[bool(self.ScaleToUnitRange)]}",
            f"ScaleMaximum: {self.ScaleMaximum}",
            f"OutputGradient: {on[bool(self.OutputGradient)]}",
            f"PassInputArrays: {on[bool(self.PassInputArrays)]}",
            f"SaliencyMaximum: {self.SaliencyMaximum}",
            f"NumberOfNonFiniteVoxels: {self.NumberOfNonFiniteVoxels}",
            f"NumberOfThreads: {self.NumberOfThreads}"])


def _boolean(cls, name):
    """Set<name>, Get<name>, <name>On and <name>Off, as vtkSetMacro/vtkBooleanMacro."""
    setattr(cls, "Set" + name, lambda self, on: self._set(name, bool(on)))
    setattr(cls, "Get" + name, lambda self: getattr(self, name))
    setattr(cls, name + "On", lambda self: self._set(name, True))
    setattr(cls, name + "Off", lambda self: self._set(name, False))


for _name in ("NormalizeGradient", "ScaleToUnitRange", "OutputGradient", "PassInputArrays"):
    _boolean(vtkImageSaliency, _name)


class _SaliencyInputs(_Algorithm):
    """The inputs vtkImageSaliencyOpacity and vtkViewpointSaliency share
    (vtkSaliencyInputMacros.h): the volume on port 0 (its point scalars, InputComponent,
    through OpacityTransferFunction) and the saliency on port 1, optional (the point array
    "Saliency", else looked up on the volume)."""

    def _init_inputs(self):
        self.OpacityTransferFunction = None
        self.InputComponent = 0
        self.NumberOfThreads = 0
        self.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS,
                                    vtkDataSetAttributes.SCALARS)
        self.SetInputArrayToProcess(1, 1, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, SALIENCY)

    def FillInputPortInformation(self, port, info):
        info.Set(vtkAlgorithm.INPUT_REQUIRED_DATA_TYPE(), "vtkImageData")
        if port == 1:
            info.Set(vtkAlgorithm.INPUT_IS_OPTIONAL(), 1)
        return 1

    def SetOpacityTransferFunction(self, function):
        if function is not self.OpacityTransferFunction:
            _watch(self, function, "OpacityTransferFunction")

    def GetOpacityTransferFunction(self):
        return self.OpacityTransferFunction

    def SetInputComponent(self, component):
        self._set("InputComponent", min(max(int(component), 0), VTK_INT_MAX))

    def GetInputComponent(self):
        return self.InputComponent

    def SetSaliencyInputConnection(self, output):
        self.SetInputConnection(1, output)

    def SetSaliencyInputData(self, data):
        self.SetInputDataObject(1, data)

    def _inputs(self, inInfo):
        """(volume, saliency image), the saliency image being the volume without port 1;
        None (reported) when one is not an image."""
        volume = vtkImageData.GetData(inInfo[0])
        saliency = vtkImageData.GetData(inInfo[1]) \
            if inInfo[1].GetNumberOfInformationObjects() > 0 else volume
        if volume is None or saliency is None:
            self._error("The inputs must be vtkImageData (the volume, and optionally the "
                        "saliency)")
            return None
        return volume, saliency

    def _arrays(self, volume, saliency_image):
        """(scalars, saliency) after vtkSaliencyInputs::ValidateArrays' checks, or None."""
        scalars = _input_array(self, 0, volume)
        saliency = _input_array(self, 1, saliency_image)
        if scalars is None:
            self._error("No volume scalars (set point scalars or SetInputArrayToProcess(0, ...))")
            return None
        if self.InputComponent >= scalars.GetNumberOfComponents():
            self._error(f"InputComponent {self.InputComponent} does not exist: the array has "
                        f"{scalars.GetNumberOfComponents()} components")
            return None
        if saliency is None:
            info = self.GetInputArrayInformation(1)
            name = info.Get(vtkDataObject.FIELD_NAME()) \
                if info.Has(vtkDataObject.FIELD_NAME()) else ""
            self._error(f"No saliency array '{name}' (connect vtkImageSaliency's output with "
                        "SetSaliencyInputConnection)")
            return None
        if saliency.GetNumberOfComponents() != 1:
            self._error("The saliency array must have 1 component, not "
                        f"{saliency.GetNumberOfComponents()}")
            return None
        if scalars.GetNumberOfTuples() != volume.GetNumberOfPoints() or \
                saliency.GetNumberOfTuples() != saliency_image.GetNumberOfPoints():
            self._error("The scalars and the saliency must have one tuple per voxel")
            return None
        return scalars, saliency

    def _input_lines(self):
        return [f"OpacityTransferFunction: {self.OpacityTransferFunction}",
                f"InputComponent: {self.InputComponent}"]


class vtkImageSaliencyOpacity(_SaliencyInputs):
    """Saliency-driven opacity (sec. 5.2): C++ vtkImageSaliencyOpacity's API.

    Output: the volume's grid and point arrays plus "ModulatedOpacity" (float, active
    scalars): alpha S (Multiply) or 0 below Threshold and min(1, alpha Gain) above
    (ThresholdGain), alpha = OpacityTransferFunction(scalar).  Streams, no halo.
    """

    Multiply, ThresholdGain = 0, 1

    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=2, inputType="vtkImageData",
                                        nOutputPorts=1, outputType="vtkImageData")
        self.Mode = self.Multiply
        self.Threshold = 0.2
        self.Gain = 1.0
        self._init_inputs()

    def SetMode(self, mode):
        self._set("Mode", min(max(int(mode), self.Multiply), self.ThresholdGain))

    def GetMode(self):
        return self.Mode

    def SetModeToMultiply(self):
        self.SetMode(self.Multiply)

    def SetModeToThresholdGain(self):
        self.SetMode(self.ThresholdGain)

    def GetModeAsString(self):
        return MODES[self.Mode]

    def SetThreshold(self, threshold):
        self._set("Threshold", min(max(float(threshold), 0.0), 1.0))

    def GetThreshold(self):
        return self.Threshold

    def SetGain(self, gain):
        self._set("Gain", min(max(float(gain), 0.0), 1.0e6))

    def GetGain(self):
        return self.Gain

    @staticmethod
    def ModulateOpacity(opacity, saliency, mode, threshold, gain):
        return _core.modulate_opacity(float(opacity), float(saliency), int(mode),
                                      float(threshold), float(gain))

    def RequestInformation(self, request, inInfo, outInfo):
        vtkDataObject.SetPointDataActiveScalarInfo(outInfo.GetInformationObject(0), VTK_FLOAT, 1)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        output = vtkImageData.GetData(outInfo)
        inputs = self._inputs(inInfo)
        if inputs is None:
            return 0
        volume, saliency_image = inputs
        output.Initialize()
        extent = list(outInfo.GetInformationObject(0).Get(SDDP.UPDATE_EXTENT()))
        problem = _core.check_saliency_opacity(
            volume.GetExtent(), saliency_image.GetExtent(), extent,
            self.OpacityTransferFunction is not None, self.Mode)
        if problem:
            self._error(problem)
            return 0
        arrays = self._arrays(volume, saliency_image)
        if arrays is None:
            return 0
        scalars, saliency = arrays
        nodes, clamping, log_scale = opacity_nodes(self.OpacityTransferFunction)
        try:
            values, aborted = _core.saliency_opacity(
                _values(scalars), self.InputComponent, scalars.GetNumberOfComponents(),
                volume.GetExtent(), _values(saliency), 0, 1, saliency_image.GetExtent(), extent,
                nodes, clamping, log_scale, self.Mode, self.Threshold, self.Gain,
                number_of_threads(self.NumberOfThreads), progress_of(self))
        except ValueError as error:
            self._error(str(error))
            return 0
        if aborted:
            return 1
        output.SetExtent(extent)
        output.SetOrigin(volume.GetOrigin())
        output.SetSpacing(volume.GetSpacing())
        output.SetDirectionMatrix(volume.GetDirectionMatrix())
        # The volume's arrays come along (the scalars stay available by name).
        pass_point_data(volume, extent, output)
        output.GetPointData().AddArray(adopt(values, MODULATED_OPACITY))
        output.GetPointData().SetActiveScalars(MODULATED_OPACITY)
        self.UpdateProgress(1.0)
        return 1

    def PrintSelf(self, stream=None, indent=None):
        return "\n".join([f"Mode: {self.GetModeAsString()}", f"Threshold: {self.Threshold}",
                          f"Gain: {self.Gain}"] + self._input_lines()
                         + [f"NumberOfThreads: {self.NumberOfThreads}"])
