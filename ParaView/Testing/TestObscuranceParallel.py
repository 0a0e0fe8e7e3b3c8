# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin under MPI: `mpirun -np 2 pvbatch` gives the serial results (ctest label paraview).

    python3 TestObscuranceParallel.py --pvbatch pvbatch --mpiexec mpiexec \
        --plugin Obscurance.so --output DIR [--input CT.vti] [--ranks 2]

Run by plain python3, the script is the driver: it runs itself twice under pvbatch, first as
`mpiexec -n RANKS pvbatch ... --stage parallel`, then as `pvbatch ... --stage serial`, and the
serial stage checks the parallel one against its own results:

- the Obscurance filter's output, written with SaveData as a .pvti, has one piece per rank
  and is equal to the serial output over the whole volume (maximum difference 0);
- the Obscurance Volume representation, rendered by every rank and composited, darkens the
  image by the same factor as the serial rendering (mean ratio shading on / off, over the
  volume's pixels, equal within 0.01, and below 0.9).

Without --input (no data folder) the input is the plugin's Vessel Tree Phantom.  pvbatch runs
the script on rank 0 only; the other ranks execute the pipeline it builds.
"""
import argparse
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

RATIO_TOLERANCE = 0.01
SIZE = [256, 256]


# --- The driver (plain python3: no ParaView import) ---------------------------------------------

def run_stage(command, timeout):
    print("+", " ".join(command), flush=True)
    try:
        return subprocess.run(command, timeout=timeout).returncode
    except subprocess.TimeoutExpired:
        print("timed out after %d s" % timeout)
        return 1


def drive(args, forwarded):
    script = os.path.abspath(__file__)
    pvbatch = [args.pvbatch, "--force-offscreen-rendering", script] + forwarded
    parallel = [args.mpiexec, args.numproc_flag, str(args.ranks)] + pvbatch + [
        "--stage", "parallel", "--ranks", str(args.ranks)]
    if run_stage(parallel, args.stage_timeout) != 0:
        print("FAILED: the parallel run")
        return 1
    if run_stage(pvbatch + ["--stage", "serial", "--ranks", str(args.ranks)],
                 args.stage_timeout) != 0:
        print("FAILED: the serial run or its comparison with the parallel one")
        return 1
    return 0


# --- The stages (inside pvbatch) ----------------------------------------------------------------

def pvti_pieces(path):
    """The pieces a .pvti lists (one per rank that wrote data)."""
    return len(ElementTree.parse(path).getroot().findall("./PImageData/Piece"))


def read_pvti(path, name):
    """The whole volume of a .pvti, its pieces assembled, as a numpy array."""
    from vtkmodules.vtkIOXML import vtkXMLPImageDataReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkXMLPImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    array = image.GetPointData().GetArray(name)
    if array is None:
        raise AssertionError("%s has no point array %r" % (path, name))
    return image.GetExtent(), vtk_to_numpy(array).copy()


def source_and_density(simple, args):
    """The CT or, without one, the plugin's Vessel Tree Phantom, and an opacity function that
    hides the lowest quarter of the scalar range (air, background)."""
    if args.input:
        source = simple.XMLImageDataReader(FileName=[args.input])
        source.PointArrayStatus = ["scalars"]
        source.UpdatePipeline()
        low, high = source.PointData["scalars"].GetRange()
    else:
        # Vessels occlude each other from most directions: the shading darkens clearly.
        source = simple.VesselTreePhantom(Size=48)
        low, high = 0.0, 255.0
    source.UpdatePipeline()
    name = source.PointData.keys()[0]
    span = high - low
    opacity = simple.GetOpacityTransferFunction(name)
    opacity.Points = [low, 0.0, 0.5, 0.0, low + 0.25 * span, 0.0, 0.5, 0.0,
                      low + 0.35 * span, 0.5, 0.5, 0.0, high, 0.9, 0.5, 0.0]
    lut = simple.GetColorTransferFunction(name)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = [low, 0.9, 0.4, 0.3, high, 1.0, 0.9, 0.8]
    return source, name, opacity, lut


def ratio_on_off(simple, obscurance, name, opacity, lut, output):
    """Mean of the shaded image over the volume's pixels, divided by the unshaded one's."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    view = simple.CreateRenderView(ViewSize=SIZE)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    display = simple.Show(obscurance, view)
    display.SetRepresentationType("Obscurance Volume")
    simple.ColorBy(display, ("POINTS", name))
    display.LookupTable = lut
    display.ScalarOpacityFunction = opacity
    simple.ResetCamera(view)  # the whole volume's bounds, on every rank count
    camera = view.GetActiveCamera()
    camera.Azimuth(35.0)  # an oblique view, the same in both runs
    camera.Elevation(25.0)
    images = {}
    for shading in (0, 1):
        display.ObscuranceShading = shading
        path = os.path.join(output, "%s.png" % ("on" if shading else "off"))
        simple.SaveScreenshot(path, view, ImageResolution=SIZE)
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
        images[shading] = pixels[:, :3].astype(np.float64)
    display.UpdatePropertyInformation()
    active = display.SMProxy.GetProperty("ShadingActive").GetElement(0)
    reason = display.SMProxy.GetProperty("ShadingRefusalReason").GetElement(0)
    if active != 1:
        raise AssertionError("obscurance shading refused: %s" % reason)
    covered = images[0].max(axis=1) > 8
    if covered.sum() < 1000:
        raise AssertionError("the volume covers %d pixels only" % covered.sum())
    simple.Delete(display)
    simple.Delete(view)
    return float(images[1][covered].mean() / images[0][covered].mean()), int(covered.sum())


def stage(args):
    from paraview import servermanager, simple
    module = servermanager.vtkProcessModule.GetProcessModule()
    ranks = module.GetNumberOfLocalPartitions()
    expected = args.ranks if args.stage == "parallel" else 1
    if ranks != expected:
        print("FAILED: %d ranks in the %s run, expected %d" % (ranks, args.stage, expected))
        return 1
    output = os.path.join(args.output, args.stage)
    os.makedirs(output, exist_ok=True)
    # As in a serial script: pvbatch's session loads it on the other ranks too.
    simple.LoadPlugin(args.plugin, remote=False)

    source, name, opacity, lut = source_and_density(simple, args)
    obscurance = simple.Obscurance(Input=source, NumberOfDirections=12, AutomaticMaxDistance=0,
                                   MaxDistance=args.max_distance)
    obscurance.DensityArray = ["POINTS", name]
    obscurance.DensityMode = "Opacity"
    obscurance.OpacityFunction = opacity
    obscurance.UpdatePipeline()
    pvti = os.path.join(output, "obscurance.pvti")
    simple.SaveData(pvti, proxy=obscurance, PointDataArrays=["Obscurance", name])
    ratio, pixels = ratio_on_off(simple, obscurance, name, opacity, lut, output)
    result = {"ranks": ranks, "pieces": pvti_pieces(pvti), "ratio_on_off": ratio,
              "volume_pixels": pixels, "input": args.input or "Vessel Tree Phantom"}
    print(json.dumps(result), flush=True)
    with open(os.path.join(output, "result.json"), "w") as f:
        json.dump(result, f, indent=1)
    if args.stage == "parallel":
        return 0
    return compare(args, result, pvti)


def compare(args, serial, serial_pvti):
    import numpy as np
    failures = []
    parallel_dir = os.path.join(args.output, "parallel")
    with open(os.path.join(parallel_dir, "result.json")) as f:
        parallel = json.load(f)
    parallel_pvti = os.path.join(parallel_dir, "obscurance.pvti")
    if parallel["pieces"] != args.ranks:
        failures.append("the parallel .pvti has %d pieces, expected %d"
                        % (parallel["pieces"], args.ranks))
    if serial["pieces"] != 1:
        failures.append("the serial .pvti has %d pieces, expected 1" % serial["pieces"])
    serial_extent, serial_values = read_pvti(serial_pvti, "Obscurance")
    parallel_extent, parallel_values = read_pvti(parallel_pvti, "Obscurance")
    difference = None
    if serial_extent != parallel_extent:
        failures.append("extents differ: %s serial, %s parallel" % (serial_extent, parallel_extent))
    else:
        difference = float(np.abs(serial_values.astype(np.float64) - parallel_values).max())
        if difference != 0.0:
            failures.append("max |parallel - serial| obscurance = %g" % difference)
        if np.abs(serial_values - 1.0).max() < 0.05:
            failures.append("a trivial case: nothing is occluded")
    gap = abs(parallel["ratio_on_off"] - serial["ratio_on_off"])
    if gap > RATIO_TOLERANCE:
        failures.append("ratio on/off %.4f in parallel, %.4f serial"
                        % (parallel["ratio_on_off"], serial["ratio_on_off"]))
    for run in (parallel, serial):
        if run["ratio_on_off"] >= 0.9:
            failures.append("the shading hardly darkens: ratio %.4f with %d ranks"
                            % (run["ratio_on_off"], run["ranks"]))
    summary = {"ranks": args.ranks, "pieces": parallel["pieces"], "extent": serial_extent,
               "max_difference": difference, "ratio_on_off_parallel": parallel["ratio_on_off"],
               "ratio_on_off_serial": serial["ratio_on_off"], "input": serial["input"]}
    print("comparison:", json.dumps(summary))
    with open(os.path.join(args.output, "comparison.json"), "w") as f:
        json.dump(summary, f, indent=1)
    for failure in failures:
        print("FAILED:", failure)
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--output", required=True)
    parser.add_argument("--input", default=None,
                        help="a CT (.vti); default: the Vessel Tree Phantom")
    parser.add_argument("--max-distance", type=float, default=16.0,
                        help="dmax in world units (default 16: a short run)")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--stage", choices=("parallel", "serial"), default=None)
    parser.add_argument("--pvbatch", default="pvbatch")
    parser.add_argument("--mpiexec", default="mpiexec")
    parser.add_argument("--numproc-flag", default="-n")
    parser.add_argument("--stage-timeout", type=int, default=120)
    args = parser.parse_args()
    if args.stage:
        # No sys.exit inside pvbatch: under MPI it ends rank 0 before MPI_Finalize and mpiexec
        # aborts the job.  An exception makes pvbatch exit with a non-zero status.
        if stage(args) != 0:
            raise RuntimeError("the %s stage failed" % args.stage)
        return 0
    forwarded = ["--plugin", args.plugin, "--output", args.output,
                 "--max-distance", repr(args.max_distance)]
    if args.input:
        forwarded += ["--input", args.input]
    return drive(args, forwarded)


if __name__ == "__main__":
    if "--stage" in sys.argv:
        main()
    else:
        sys.exit(main())
