# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Obscurance-shaded volume rendering in ParaView, in batch (pvbatch or pvpython).

    pvbatch --force-offscreen-rendering obscurance_volume.py --plugin Obscurance.so \\
        [--input head.vti --array scalars] [--spectral] [--low 0.3 --high 0.7] \\
        [--best-view] --output picture.png

Loads the Obscurance plugin, computes the obscurance of the input (or of the vessel-tree
phantom) with the opacity function of ParaView's colour map for the array, shows it as an
"Obscurance Volume" and saves a picture.  Without --input, the phantom of --size voxels.
"""
import argparse
import os
import sys

from paraview import simple


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", default=os.environ.get("OBSCURANCE_PARAVIEW_PLUGIN"),
                        help="path of Obscurance.so (default: $OBSCURANCE_PARAVIEW_PLUGIN)")
    parser.add_argument("--input", help="an image file ParaView reads (.vti, .mha, .nrrd, ...)")
    parser.add_argument("--array", help="the point array to render (default: the first)")
    parser.add_argument("--size", type=int, default=96, help="phantom size without --input")
    parser.add_argument("--directions", type=int,
                        help="obscurance directions (default: the Obscurance filter's)")
    parser.add_argument("--spectral", action="store_true", help="colour bleeding")
    parser.add_argument("--low", type=float, default=0.0)
    parser.add_argument("--high", type=float, default=1.0)
    parser.add_argument("--best-view", action="store_true",
                        help="put the camera on the most salient view")
    parser.add_argument("--resolution", type=int, nargs=2, default=[512, 512])
    parser.add_argument("--output", required=True, help="the picture (.png)")
    arguments = parser.parse_args()
    if not arguments.plugin or not os.path.exists(arguments.plugin):
        parser.error("--plugin: the plugin file %r does not exist" % arguments.plugin)
    return arguments


def main():
    arguments = parse_arguments()
    simple.LoadPlugin(arguments.plugin, remote=False)  # adds its proxies to paraview.simple
    import obscurance_paraview as op  # shipped with the plugin

    if arguments.input:
        source = simple.OpenDataFile(arguments.input)
        if source is None:
            print("error: ParaView cannot read %s" % arguments.input, file=sys.stderr)
            return 2
    else:
        source = simple.VesselTreePhantom(Size=arguments.size, BackgroundNoise=4)
    source.UpdatePipeline()
    array = arguments.array or source.PointData.keys()[0]
    low, high = source.PointData[array].GetRange()

    # The colour map's opacity: a ramp over the upper part of the range.
    opacity = simple.GetOpacityTransferFunction(array)
    opacity.Points = [low, 0.0, 0.5, 0.0, low + 0.35 * (high - low), 0.0, 0.5, 0.0,
                      high, 0.9, 0.5, 0.0]
    obscurance = simple.Obscurance(Input=source)
    if arguments.directions is not None:
        # The filter's own list (its XML, which a test checks against the library's).
        counts = obscurance.GetProperty("NumberOfDirections").Available
        if str(arguments.directions) not in counts:
            print("error: --directions must be one of %s, not %d"
                  % (", ".join(counts), arguments.directions), file=sys.stderr)
            return 1
        obscurance.NumberOfDirections = arguments.directions
    obscurance.DensityArray = ["POINTS", array]
    op.use_color_map(obscurance, array, spectral=arguments.spectral)

    view = simple.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    display = op.show_obscurance_volume(obscurance, view, array=array)
    display.ScalarOpacityFunction = opacity
    display.ShadingMode = "Spectral" if arguments.spectral else "Modulate"
    display.Low = arguments.low
    display.High = arguments.high
    view.ResetCamera()
    if arguments.best_view:
        saliency = simple.Saliency(Input=obscurance)
        views = simple.ViewpointSaliency(Input=saliency, OpacityFunction=opacity,
                                         NumberOfViewpoints=42)
        views.Scalars = ["POINTS", array]
        row = op.place_camera(views, "most", view)
        print("most salient view: row %d" % row)
    simple.SaveScreenshot(arguments.output, view, ImageResolution=arguments.resolution)
    display.UpdatePropertyInformation()
    active = display.SMProxy.GetProperty("ShadingActive").GetElement(0)
    reason = display.SMProxy.GetProperty("ShadingRefusalReason").GetElement(0)
    # The view goes before the interpreter does: Debian's ParaView otherwise reports a GLX
    # error (GLXBadContext) while exiting, and the exit status is 1.
    simple.Delete(view)
    if not active:
        print("error: obscurance shading refused: %s" % reason, file=sys.stderr)
        return 3
    print("wrote", arguments.output)
    return 0


if __name__ == "__main__":
    status = main()
    if status:  # not sys.exit(0): under mpirun it ends rank 0 before MPI_Finalize (rc 1)
        sys.exit(status)
