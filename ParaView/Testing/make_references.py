# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The library's own results, computed outside ParaView, for the plugin's tests.

Run with Debian's python3 and the VTK 9.1 build of the vtkobscurance package:

    PYTHONPATH=<build>/lib/python3.11/dist-packages python3 make_references.py OUTDIR

Writes OUTDIR/vessels.vti (the input), obscurance-*.vti, preview-opacity.vti and
saliency.vti (the filters' outputs for the parameters in SCENES and PREVIEW, which the
pvbatch test sets on the plugin's filters)
and views.json (the viewpoint saliency's best views and PlaceCamera's cameras).  The test
then requires ParaView's results to equal these exactly.
"""
import json
import os
import sys

# The scenes, shared with TestObscurancePlugin.py (it imports this module for them).
PHANTOM = {"Size": 40, "Seed": 3, "NumberOfGenerations": 3, "BackgroundNoise": 4}
OPACITY_POINTS = [(0.0, 0.0), (60.0, 0.0), (200.0, 0.8), (255.0, 1.0)]
EDITED_OPACITY_POINTS = [(0.0, 0.0), (120.0, 0.0), (230.0, 0.5), (255.0, 1.0)]
COLOR_POINTS = [(0.0, 0.2, 0.2, 0.9), (128.0, 0.9, 0.3, 0.2), (255.0, 1.0, 1.0, 0.8)]
SCENES = {
    "intensity": {"NumberOfDirections": 42, "MaxDistance": 8.0, "DistanceFunction": 3,
                  "DensityMode": 0},
    "opacity": {"NumberOfDirections": 12, "MaxDistance": 10.0, "DistanceFunction": 1,
                "DensityMode": 1, "opacity": OPACITY_POINTS},
    "opacity-edited": {"NumberOfDirections": 12, "MaxDistance": 10.0, "DistanceFunction": 1,
                       "DensityMode": 1, "opacity": EDITED_OPACITY_POINTS},
    "spectral": {"NumberOfDirections": 12, "MaxDistance": 6.0, "DistanceFunction": 2,
                 "DensityMode": 0, "color": COLOR_POINTS, "AmbientColor": (0.9, 0.8, 0.7)},
    # VisibleVoxelsOnly: the opacity function says what is visible, in both density modes.
    "opacity-visible": {"NumberOfDirections": 12, "MaxDistance": 10.0, "DistanceFunction": 1,
                        "DensityMode": 1, "opacity": OPACITY_POINTS, "VisibleVoxelsOnly": 1},
    "intensity-visible": {"NumberOfDirections": 12, "MaxDistance": 8.0, "DistanceFunction": 3,
                          "DensityMode": 0, "opacity": OPACITY_POINTS, "VisibleVoxelsOnly": 1},
}
# vtkImageObscurancePreview's parameters (blocks of 3: 40 voxels make 13 blocks and a thin one).
PREVIEW = {"ShrinkFactor": 3, "NumberOfDirections": 12, "MaxDistance": 10.0,
           "DistanceFunction": 1, "DensityMode": 1, "opacity": OPACITY_POINTS}
SALIENCY = {"NeighborhoodRadius": 2}
VIEWPOINTS = 42


def opacity_function(points):
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    function = vtkPiecewiseFunction()
    for x, y in points:
        function.AddPoint(x, y)
    return function


def color_function(points):
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction
    function = vtkColorTransferFunction()
    function.SetColorSpaceToRGB()
    for x, r, g, b in points:
        function.AddRGBPoint(x, r, g, b)
    return function


def write(image, path):
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    if not writer.Write():
        raise RuntimeError("could not write " + path)


def main(outdir):
    # Imported here: pvbatch imports this module for the scene definitions only, and must
    # never load the VTK 9.1 library.
    from vtkmodules.vtkRenderingCore import vtkCamera
    import vtkobscurance as vo

    os.makedirs(outdir, exist_ok=True)
    phantom = vo.vtkImageVesselTreeSource()
    for name, value in PHANTOM.items():
        getattr(phantom, "Set" + name)(value)
    phantom.Update()
    write(phantom.GetOutput(), os.path.join(outdir, "vessels.vti"))

    outputs = {}
    for scene, parameters in SCENES.items():
        obscurance = vo.vtkImageObscurance()
        obscurance.SetInputConnection(phantom.GetOutputPort())
        obscurance.AutomaticMaxDistanceOff()
        obscurance.PassInputArraysOn()
        for name, value in parameters.items():
            if name == "opacity":
                obscurance.SetOpacityTransferFunction(opacity_function(value))
            elif name == "color":
                obscurance.SetColorTransferFunction(color_function(value))
            else:
                getattr(obscurance, "Set" + name)(value)
        obscurance.Update()
        outputs[scene] = obscurance
        write(obscurance.GetOutput(), os.path.join(outdir, "obscurance-%s.vti" % scene))

    preview = vo.vtkImageObscurancePreview()
    preview.SetInputConnection(phantom.GetOutputPort())
    for name, value in PREVIEW.items():
        if name == "opacity":
            preview.SetOpacityTransferFunction(opacity_function(value))
        else:
            getattr(preview, "Set" + name)(value)
    preview.Update()
    write(preview.GetOutput(), os.path.join(outdir, "preview-opacity.vti"))

    saliency = vo.vtkImageSaliency()
    saliency.SetInputConnection(outputs["intensity"].GetOutputPort())
    saliency.SetInputArrayToProcess(0, 0, 0, 0, "Obscurance")
    saliency.PassInputArraysOn()
    for name, value in SALIENCY.items():
        getattr(saliency, "Set" + name)(value)
    saliency.Update()
    write(saliency.GetOutput(), os.path.join(outdir, "saliency.vti"))

    views = vo.vtkViewpointSaliency()
    views.SetInputConnection(saliency.GetOutputPort())
    views.SetInputArrayToProcess(0, 0, 0, 0, "scalars")
    views.SetOpacityTransferFunction(opacity_function(OPACITY_POINTS))
    views.SetNumberOfViewpoints(VIEWPOINTS)
    views.Update()
    result = {}
    for which, index in (("most", views.GetMostSalientView()),
                         ("least", views.GetLeastSalientView()),
                         ("most-per-area", views.GetMostSalientPerUnitAreaView())):
        camera = vtkCamera()
        views.PlaceCamera(camera, index)
        result[which] = {"row": index, "position": camera.GetPosition(),
                         "focal_point": camera.GetFocalPoint(), "view_up": camera.GetViewUp(),
                         "parallel_scale": camera.GetParallelScale()}
    with open(os.path.join(outdir, "views.json"), "w") as f:
        json.dump(result, f, indent=1)
    print("references written to", outdir)


if __name__ == "__main__":
    main(sys.argv[1])
