# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The pip package against the C++ VTK modules: the same inputs give the same bits.

Two runs of this script, one per front end:

    python3 compare_front_ends.py --write DIR   # Debian's python, the build's vtkobscurance
                                                # (C++ modules): inputs and results to DIR
    python compare_front_ends.py --check DIR    # a venv with pip's vtk and the pip package:
                                                # the same cases, compared (max difference 0)

Each case runs vtkImageObscurance or vtkImageObscurancePreview (classes both packages have)
on a volume, or a phantom source; --check also runs the numpy functions where the case
allows.  The saliency pipelines of compare_saliency_cases.py (obscurance -> saliency ->
saliency opacity and viewpoint saliency) are compared the same way.  With
--data DIR (../shared/data), a real CT is among the cases.
"""
import argparse
import json
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction

import vtkobscurance


def cases(data_dir):
    """name -> (volume [z, y, x] or [z, y, x, c], spacing, parameters)."""
    rng = np.random.default_rng(2026)
    found = {}
    blobs = rng.integers(0, 200, size=(18, 21, 24))
    found["int16 intensity sqrt 42"] = (blobs.astype(np.int16), (1.0, 1.0, 1.0), {})
    found["uint8 opacity linear 12 spacing"] = (
        blobs.astype(np.uint8), (0.7, 1.0, 1.6),
        {"NumberOfDirections": 12, "DensityMode": 1, "DistanceFunction": 1,
         "Opacity": [(0, 0.0), (60, 0.0, 0.4, 0.3), (140, 0.9), (199, 0.2, 0.5, 1.0)]})
    found["float32 exponential 162 dmax"] = (
        rng.random((12, 13, 14)).astype(np.float32), (1.0, 1.0, 1.0),
        {"NumberOfDirections": 162, "DistanceFunction": 2, "MaxDistance": 5.5})
    noisy = rng.normal(0, 1, size=(16, 16, 16))
    noisy[3, 4, 5] = np.nan
    found["float64 with NaN, all-or-nothing"] = (noisy, (1.0, 2.0, 1.0),
                                                 {"DistanceFunction": 0})
    found["uint16 opacity visible-only spectral"] = (
        (blobs * 200).astype(np.uint16), (1.0, 1.0, 1.0),
        {"DensityMode": 1, "VisibleVoxelsOnly": True,
         "Opacity": [(0, 0.0), (20000, 0.0), (30000, 0.8), (40000, 1.0)],
         "Colour": [(0, 1, 0, 0), (20000, 0, 1, 0), (40000, 0, 0, 1)],
         "AmbientColor": (0.9, 0.8, 0.7)})
    found["int32 two components, the second"] = (
        rng.integers(-5, 5, size=(10, 11, 12, 2)).astype(np.int32), (1.0, 1.0, 1.0),
        {"InputComponent": 1})
    found["float32 intensity spectral"] = (
        rng.integers(0, 50, size=(14, 12, 10)).astype(np.float32), (1.0, 1.0, 1.0),
        {"Colour": [(0, 0.2, 0.3, 0.9), (25, 1, 1, 1), (49, 0.8, 0.1, 0.1)]})
    found["preview: uint8 opacity, blocks of 3"] = (
        blobs.astype(np.uint8), (0.7, 1.0, 1.6),
        {"Class": "vtkImageObscurancePreview", "ShrinkFactor": 3, "DensityMode": 1,
         "Opacity": [(0, 0.0), (60, 0.0, 0.4, 0.3), (140, 0.9)]})
    found["preview: float32 intensity, 42 directions"] = (
        rng.random((13, 12, 11)).astype(np.float32), (1.0, 1.0, 1.0),
        {"Class": "vtkImageObscurancePreview", "NumberOfDirections": 42, "MaxDistance": 6.0})
    found["phantom: cube, wall 3"] = (None, None,
                                      {"Source": "vtkImageCubePhantomSource", "Size": 37,
                                       "WallThickness": 3})
    found["phantom: concentric spheres"] = (None, None,
                                            {"Source": "vtkImageConcentricSpheresSource",
                                             "Size": 45, "Radii": (0.95, 0.5, 0.2),
                                             "Densities": (10, 90, 250)})
    found["phantom: vessel tree, noise, seed 7"] = (None, None,
                                                    {"Source": "vtkImageVesselTreeSource",
                                                     "Size": 80, "Seed": 7,
                                                     "BackgroundNoise": 9,
                                                     "NumberOfGenerations": 4})
    ct = os.path.join(data_dir or "", "headsq_quarter_ct.vti")
    if data_dir and os.path.exists(ct):
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader
        reader = vtkXMLImageDataReader()
        reader.SetFileName(ct)
        reader.Update()
        image = reader.GetOutput()
        nx, ny, nz = image.GetDimensions()
        values = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
        found["CT head, ct-bone-like opacity, visible only"] = (
            np.ascontiguousarray(values), image.GetSpacing(),
            {"DensityMode": 1, "VisibleVoxelsOnly": True,
             "Opacity": [(0, 0.0), (1100, 0.0), (1400, 0.6), (4000, 0.9)]})
        found["CT head, preview of the opacity"] = (
            np.ascontiguousarray(values), image.GetSpacing(),
            {"Class": "vtkImageObscurancePreview", "DensityMode": 1,
             "Opacity": [(0, 0.0), (1100, 0.0), (1400, 0.6), (4000, 0.9)]})
    return found


def make_image(volume, spacing):
    image = vtkImageData()
    image.SetDimensions(volume.shape[2], volume.shape[1], volume.shape[0])
    image.SetSpacing(*spacing)
    components = volume.shape[3] if volume.ndim == 4 else 1
    scalars = numpy_to_vtk(np.ascontiguousarray(volume).reshape(-1, components), deep=True)
    scalars.SetName("density")
    image.GetPointData().SetScalars(scalars)
    return image


def run_source(parameters):
    """A phantom source of whichever package is imported: its uint8 scalars."""
    source = getattr(vtkobscurance, parameters["Source"])()
    for name, value in parameters.items():
        if name != "Source":
            setter = getattr(source, "Set" + name)
            setter(*value) if isinstance(value, tuple) else setter(value)
    source.Update()
    return vtk_to_numpy(source.GetOutputDataObject(0).GetPointData().GetScalars()).copy()


def run_filter(volume, spacing, parameters):
    """vtkImageObscurance of whichever package is imported: (obscurance, spectral)."""
    f = getattr(vtkobscurance, parameters.get("Class", "vtkImageObscurance"))()
    f.SetInputData(make_image(volume, spacing))
    for name, value in parameters.items():
        if name == "Class":
            continue
        if name == "Opacity":
            opacity = vtkPiecewiseFunction()
            for node in value:
                opacity.AddPoint(*node)
            f.SetOpacityTransferFunction(opacity)
        elif name == "Colour":
            colour = vtkColorTransferFunction()
            for x, r, g, b in value:
                colour.AddRGBPoint(x, r, g, b)
            f.SetColorTransferFunction(colour)
        elif name == "AmbientColor":
            f.SetAmbientColor(*value)
        else:
            getattr(f, "Set" + name)(value)
    f.Update()
    data = f.GetOutput().GetPointData()
    obscurance = data.GetArray("Obscurance")
    spectral = data.GetArray("SpectralObscurance")
    return (vtk_to_numpy(obscurance).copy(),
            None if spectral is None else vtk_to_numpy(spectral).copy())


def write_pipelines(folder, data_dir):
    """The saliency pipelines (compare_saliency_cases.py): every array they give, saved."""
    import compare_saliency_cases
    folder = os.path.join(folder, "pipelines")
    os.makedirs(folder, exist_ok=True)
    index = {}
    for i, (name, run) in enumerate(compare_saliency_cases.cases(data_dir).items()):
        for j, (key, value) in enumerate(run(vtkobscurance).items()):
            np.save(os.path.join(folder, f"{i}-{j}.npy"), value)
            index[f"{name} | {key}"] = f"{i}-{j}.npy"
        print(f"wrote: {name}")
    with open(os.path.join(folder, "index.json"), "w", encoding="utf-8") as out:
        json.dump(index, out, indent=1)


def check_pipelines(folder, data_dir):
    """The saliency pipelines against the written arrays: the failures."""
    import compare_saliency_cases
    folder = os.path.join(folder, "pipelines")
    with open(os.path.join(folder, "index.json"), encoding="utf-8") as index_file:
        index = json.load(index_file)
    failures = 0
    compared = set()
    for name, run in compare_saliency_cases.cases(data_dir).items():
        for key, got in run(vtkobscurance).items():
            entry = f"{name} | {key}"
            if entry not in index:
                print(f"FAILED: {entry}: not written by the C++ modules' run")
                failures += 1
                continue
            compared.add(entry)
            want = np.load(os.path.join(folder, index[entry]))
            same = got.shape == want.shape and got.dtype == want.dtype and \
                got.tobytes() == want.tobytes()
            difference = float(np.max(np.abs(got.astype(np.float64) - want))) \
                if got.shape == want.shape and got.size else float("inf") if not same else 0.0
            failures += 0 if same else 1
            print(f"{'ok' if same else 'FAILED'}: {entry}: {got.size} values, "
                  f"max difference {difference:g}")
    for entry in sorted(set(index) - compared):
        print(f"FAILED: {entry}: not computed here")
        failures += 1
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", metavar="DIR")
    mode.add_argument("--check", metavar="DIR")
    parser.add_argument("--data", help="the real volumes' folder (../shared/data)")
    args = parser.parse_args()
    found = cases(args.data)
    if args.write:
        os.makedirs(args.write, exist_ok=True)
        names = {}
        for i, (name, (volume, spacing, parameters)) in enumerate(found.items()):
            if "Source" in parameters:
                np.save(os.path.join(args.write, f"{i}-labels.npy"), run_source(parameters))
                names[name] = i
                print(f"wrote: {name}")
                continue
            obscurance, spectral = run_filter(volume, spacing, parameters)
            np.save(os.path.join(args.write, f"{i}-obscurance.npy"), obscurance)
            if spectral is not None:
                np.save(os.path.join(args.write, f"{i}-spectral.npy"), spectral)
            names[name] = i
            print(f"wrote: {name}")
        with open(os.path.join(args.write, "cases.json"), "w", encoding="utf-8") as out:
            json.dump(names, out, indent=1)
        write_pipelines(args.write, args.data)
        return 0
    with open(os.path.join(args.check, "cases.json"), encoding="utf-8") as cases_file:
        written = json.load(cases_file)
    failures = 0
    if set(written) != set(found):
        print(f"FAILED: the cases differ: written {sorted(written)}, here {sorted(found)}")
        return 1
    for name, (volume, spacing, parameters) in found.items():
        i = written[name]
        if "Source" in parameters:
            want = np.load(os.path.join(args.check, f"{i}-labels.npy"))
            got = run_source(parameters)
            same = got.dtype == want.dtype and np.array_equal(got, want)
            function = {"vtkImageCubePhantomSource": "cube_phantom",
                        "vtkImageConcentricSpheresSource": "concentric_spheres",
                        "vtkImageVesselTreeSource": "vessel_tree"}[parameters["Source"]]
            arguments = {"Size": "size", "WallThickness": "wall_thickness", "Radii": "radii",
                         "Densities": "densities", "Seed": "seed", "BackgroundNoise": "noise",
                         "NumberOfGenerations": "generations"}
            array = getattr(vtkobscurance, function)(
                **{arguments[k]: v for k, v in parameters.items() if k != "Source"})
            same_array = np.array_equal(array.reshape(-1), want)
            for what, ok in ((parameters["Source"], same), (function + "()", same_array)):
                print(f"{'ok' if ok else 'FAILED'}: {name}, {what}: {want.size} labels"
                      f"{'' if ok else ' differ'}")
                failures += 0 if ok else 1
            continue
        expected = np.load(os.path.join(args.check, f"{i}-obscurance.npy"))
        obscurance, spectral = run_filter(volume, spacing, parameters)
        results = [(parameters.get("Class", "vtkImageObscurance"), obscurance, expected)]
        spectral_file = os.path.join(args.check, f"{i}-spectral.npy")
        if os.path.exists(spectral_file) or spectral is not None:
            if spectral is None or not os.path.exists(spectral_file):
                print(f"FAILED {name}: spectral obscurance on one side only")
                failures += 1
                continue
            results.append(("vtkImageObscurance spectral", spectral, np.load(spectral_file)))
        if parameters.get("Class") == "vtkImageObscurancePreview":
            array = vtkobscurance.obscurance_preview(
                volume, spacing=spacing, shrink_factor=parameters.get("ShrinkFactor", 2),
                directions=parameters.get("NumberOfDirections", 12),
                max_distance=parameters.get("MaxDistance"),
                density_mode=parameters.get("DensityMode", 0), opacity=parameters.get("Opacity"))
            results.append(("obscurance_preview()", array.reshape(-1), expected))
        elif not any(k in parameters for k in ("Colour", "AmbientColor")):
            numpy_parameters = {
                "directions": parameters.get("NumberOfDirections", 42),
                "max_distance": parameters.get("MaxDistance"),
                "distance_function": parameters.get("DistanceFunction", 3),
                "density_mode": parameters.get("DensityMode", 0),
                "opacity": parameters.get("Opacity"),
                "visible_voxels_only": parameters.get("VisibleVoxelsOnly", False),
                "component": parameters.get("InputComponent", 0)}
            import warnings
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)  # the NaN case says so
                array = vtkobscurance.obscurance(volume, spacing=spacing, **numpy_parameters)
            results.append(("obscurance()", array.reshape(-1), expected))
        for what, got, want in results:
            same = got.shape == want.shape and got.dtype == want.dtype and \
                np.array_equal(got.view(np.uint32), want.view(np.uint32))
            difference = float(np.max(np.abs(got.astype(np.float64) - want))) \
                if got.shape == want.shape else float("inf")
            status = "ok" if same else "FAILED"
            failures += 0 if same else 1
            print(f"{status}: {name}, {what}: {got.size} values, max difference {difference:g}"
                  f"{'' if same else ' (not the same bits)'}")
    pipeline_failures = check_pipelines(args.check, args.data)
    print(f"{len(found)} cases, {failures + pipeline_failures} failures")
    return 1 if failures or pipeline_failures else 0


if __name__ == "__main__":
    sys.exit(main())
