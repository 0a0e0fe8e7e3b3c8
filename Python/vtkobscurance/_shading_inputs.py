# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Private: the checks obscurance shading makes before a frame, and what they find.

The Python twin of Rendering/vtkObscuranceShadingInputs.cxx.  check_shading_inputs looks at
the GPU mapper that is about to render, its input and the obscurance arrays, and returns
either everything the frame needs (the renderer, the arrays, the texture map) or why the
volume must render without obscurance.  Pip's VTK wraps no access to the mapper's loaded
volume texture, so its size is computed from the input and the scalars the mapper selects,
and its partitions are those recorded by watch_partitions.
"""

import weakref

from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import vtkAbstractMapper, vtkRenderer
from vtkmodules.vtkCommonCore import reference

READY, SKIP, REFUSE = "ready", "skip", "refuse"

_PARTITIONS_ATTRIBUTE = "_obscurance_partitions"


def watch_partitions(mapper):
    """Records the mapper's SetPartitions calls made from Python from now on.

    vtkOpenGLGPUVolumeRayCastMapper has no GetPartitions (nor does its PrintSelf show them),
    so the only way to know them from Python is to see the call: the mapper's SetPartitions
    is shadowed, on this instance only, by a function that notes the values and calls VTK's.
    A call made earlier, or from C++, cannot be seen.
    """
    # Unbound (no reference cycle through the mapper).  A Python subclass of
    # vtkGPUVolumeRayCastMapper (PyVista's) has no SetPartitions to call at all.
    cls_set = getattr(type(mapper), "SetPartitions", None)
    if cls_set is None or hasattr(mapper, _PARTITIONS_ATTRIBUTE):
        return
    mapper_ref = weakref.ref(mapper)

    def SetPartitions(x, y, z):
        target = mapper_ref()
        if target is not None:
            setattr(target, _PARTITIONS_ATTRIBUTE, (int(x), int(y), int(z)))
            cls_set(target, x, y, z)

    SetPartitions.__doc__ = cls_set.__doc__
    setattr(mapper, _PARTITIONS_ATTRIBUTE, (1, 1, 1))
    mapper.SetPartitions = SetPartitions


def mapper_partitions(mapper):
    """The partitions recorded by watch_partitions, (1, 1, 1) when none were seen."""
    return getattr(mapper, _PARTITIONS_ATTRIBUTE, (1, 1, 1))


def find_renderer(volume):
    """The renderer drawing the volume now: the one among its consumers whose window is
    current (else the first one with an OpenGL window)."""
    fallback = None
    for i in range(volume.GetNumberOfConsumers()):
        ren = volume.GetConsumer(i)
        if not isinstance(ren, vtkRenderer):
            continue
        window = ren.GetRenderWindow()
        if window is None or not window.IsA("vtkOpenGLRenderWindow"):
            continue
        if window.IsCurrent():
            return ren
        if fallback is None:
            fallback = ren
    return fallback


def texture_transform(volume, volume_size, obscurance):
    """The affine map (scale, shift) from the volume texture's coordinates to those of an
    obscurance texture on another grid (a coarse preview): both are point data, texel i
    centred at (i + 0.5) / n.  None when the obscurance's texels do not cover the volume's
    points or the grids are not parallel."""
    a = volume.GetDirectionMatrix()
    b = obscurance.GetDirectionMatrix()
    for i in range(3):
        for j in range(3):
            if abs(a.GetElement(i, j) - b.GetElement(i, j)) > 1e-9:
                return None
    dims = obscurance.GetDimensions()
    scale, shift = [1.0] * 3, [0.0] * 3
    for c in range(3):
        s, sc = volume.GetSpacing()[c], obscurance.GetSpacing()[c]
        if not (s > 0.0) or not (sc > 0.0):
            return None
        first = volume.GetOrigin()[c] + volume.GetExtent()[2 * c] * s
        first_coarse = obscurance.GetOrigin()[c] + obscurance.GetExtent()[2 * c] * sc
        n, big_n = volume_size[c], dims[c]
        tolerance = 1e-6 * max(s * n, sc * big_n)
        low, high = first_coarse - 0.5 * sc, first_coarse + (big_n - 0.5) * sc
        if low > first + tolerance or high < first + (n - 1) * s - tolerance:
            return None
        scale[c] = n * s / (big_n * sc)
        shift[c] = (first - 0.5 * s - first_coarse + 0.5 * sc) / (big_n * sc)
    return scale, shift


class ShadingRequest:
    """What the user asked for (the settings that decide which arrays are read)."""

    def __init__(self, volume, renderer, obscurance_image, saliency_image, obscurance_name,
                 spectral_name, saliency_name, want_saliency):
        self.volume = volume
        self.renderer = renderer  # None: the volume's renderer whose window is current
        self.obscurance_image = obscurance_image
        self.saliency_image = saliency_image  # None: obscurance_image
        self.obscurance_name = obscurance_name
        self.spectral_name = spectral_name
        self.saliency_name = saliency_name
        self.want_saliency = want_saliency


class ShadingInputs:
    """The outcome of the checks: status READY, SKIP (render without obscurance, silently:
    the mapper reports its own problem) or REFUSE (render without obscurance, report
    reason)."""

    def __init__(self, status=SKIP, reason=""):
        self.status = status
        self.reason = reason
        self.renderer = None
        self.window = None
        self.obscurance = None
        self.spectral = None  # None: no spectral array
        self.saliency = None  # None: saliency not wanted, or no saliency array
        self.saliency_missing = False  # wanted but absent (a warning, not a refusal)
        self.dims = (0, 0, 0)
        # Volume texture coordinate to obscurance texture coordinate.
        self.texture_scale = [1.0, 1.0, 1.0]
        self.texture_shift = [0.0, 0.0, 0.0]


def _point_array(image, name):
    return image.GetPointData().GetArray(name) if image is not None and name else None


def _updated_input(mapper):
    """The mapper's input after updating its producer (the mapper would right after the
    render-start event); None without one."""
    if mapper.GetNumberOfInputConnections(0) < 1:
        return None
    connection = mapper.GetInputConnection(0, 0)
    producer = connection.GetProducer() if connection is not None else None
    if producer is None or not producer.GetExecutive().Update(connection.GetIndex()):
        return None
    return mapper.GetInput()


def check_shading_inputs(mapper, request):
    """Checks `request` against the GPU mapper `mapper` that is about to render."""
    if not mapper.IsA("vtkOpenGLGPUVolumeRayCastMapper"):
        return ShadingInputs(REFUSE, "the GPU mapper is a %s, not a "
                             "vtkOpenGLGPUVolumeRayCastMapper (import "
                             "vtkmodules.vtkRenderingVolumeOpenGL2)" % mapper.GetClassName())
    ren = request.renderer
    if ren is None:
        ren = find_renderer(request.volume)
    window = ren.GetRenderWindow() if ren is not None else None
    if window is None or not window.IsA("vtkOpenGLRenderWindow"):
        # Not in a renderer we can see (e.g. inside an assembly): nothing to bind to.
        return ShadingInputs(REFUSE, "the volume is not directly in a renderer of an OpenGL render "
                             "window (SetRenderer names the renderer of a volume drawn inside "
                             "another prop)")
    if request.volume.IsA("vtkMultiVolume") or mapper.GetInputCount() > 1:
        return ShadingInputs(REFUSE, "multi-volume rendering (vtkMultiVolume) is not supported")

    data = _updated_input(mapper)
    if data is None:
        return ShadingInputs(SKIP)  # nothing to draw; the mapper reports its own problem
    if not isinstance(data, vtkImageData):
        return ShadingInputs(REFUSE, "the mapper's input is a %s; obscurance shading needs "
                             "vtkImageData" % data.GetClassName())
    partitions = mapper_partitions(mapper)
    if max(partitions) > 1:
        return ShadingInputs(REFUSE, "the mapper splits the volume into %d x %d x %d blocks "
                             "(vtkOpenGLGPUVolumeRayCastMapper::SetPartitions); obscurance shading "
                             "samples its textures at the block's texture coordinate and needs a "
                             "single block" % partitions)
    cell_flag = reference(0)
    scalars = vtkAbstractMapper.GetScalars(
        data, mapper.GetScalarMode(), mapper.GetArrayAccessMode(), mapper.GetArrayId(),
        mapper.GetArrayName(), cell_flag)
    if scalars is None:
        return ShadingInputs(SKIP)
    is_cell_data = int(cell_flag) == 1
    # The volume texture's size: the points, or the cells for cell scalars.
    texture_size = tuple(max(d - 1, 1) if is_cell_data else d for d in data.GetDimensions())

    inputs = ShadingInputs(READY)
    image = request.obscurance_image
    inputs.dims = tuple(image.GetDimensions())
    dims = inputs.dims
    inputs.obscurance = _point_array(image, request.obscurance_name)
    if inputs.obscurance is None or inputs.obscurance.GetNumberOfComponents() != 1:
        return ShadingInputs(REFUSE, "ObscuranceImage has no one-component point array '%s'"
                             % request.obscurance_name)
    if dims != texture_size:
        transform = None if is_cell_data else texture_transform(data, texture_size, image)
        if transform is None:
            why = ("ObscuranceImage has dimensions %d x %d x %d but the volume texture has "
                   "%d x %d x %d" % (dims + texture_size))
            why += (" (cell scalars; the obscurance must be point data of the volume's dimensions)"
                    if is_cell_data else
                    ", and its grid does not cover the volume's points (an obscurance on another "
                    "grid needs the volume's direction matrix and texels that cover its bounds)")
            return ShadingInputs(REFUSE, why)
        inputs.texture_scale, inputs.texture_shift = transform
    inputs.spectral = _point_array(image, request.spectral_name)
    if inputs.spectral is not None and inputs.spectral.GetNumberOfComponents() != 3:
        return ShadingInputs(REFUSE, "the point array '%s' must have three components"
                             % request.spectral_name)
    if request.want_saliency:
        saliency_image = request.saliency_image if request.saliency_image is not None else image
        inputs.saliency = _point_array(saliency_image, request.saliency_name)
        if inputs.saliency is not None and (
                inputs.saliency.GetNumberOfComponents() != 1
                or tuple(saliency_image.GetDimensions()) != dims):
            return ShadingInputs(REFUSE, "the saliency array '%s' must have one component and the "
                                 "obscurance's dimensions" % request.saliency_name)
        inputs.saliency_missing = inputs.saliency is None
    inputs.renderer = ren
    inputs.window = ren.GetRenderWindow()
    return inputs
