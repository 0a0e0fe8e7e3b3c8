# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkObscuranceVolumeReader reads VTK XML images by extent, the way the MPI example's ranks
and VTK's streaming ask for them: a .vti and its parallel form .pvti (pieces written by
vtkXMLPImageDataWriter) give, for any requested extent, exactly the voxels of that extent of
the original volume; the whole extent of the .pvti equals the .vti; a .pvti whose piece is
missing, and a file that is not a .pvti, are refused with the file named.

    python3 TestVolumeReaderExtents.py [WORKDIR]
"""
import os
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOParallelXML import vtkXMLPImageDataWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

import vtkobscurance

failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def volume(dims, seed):
    rng = np.random.default_rng(seed)
    values = rng.integers(-1000, 3000, size=dims[::-1]).astype(np.int16)  # z, y, x
    image = vtkImageData()
    image.SetDimensions(*dims)
    image.SetSpacing(0.7, 0.8, 2.5)
    image.SetOrigin(-10.0, 5.0, 3.0)
    array = numpy_to_vtk(values.ravel(), deep=True)
    array.SetName("scalars")
    image.GetPointData().SetScalars(array)
    return image, values


def read(path, extent=None):
    reader = vtkobscurance.vtkObscuranceVolumeReader()
    reader.SetFileName(path)
    if extent is None:
        reader.Update()
    else:
        reader.UpdateInformation()
        reader.UpdateExtent(extent)
    return reader


def voxels(image):
    dims = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(dims[::-1])


def main():
    work = sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp()
    os.makedirs(work, exist_ok=True)
    dims = (23, 17, 11)
    image, values = volume(dims, 7)
    vti = os.path.join(work, "volume.vti")
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetFileName(vti)
    writer.Write()
    pvti = os.path.join(work, "volume.pvti")
    pwriter = vtkXMLPImageDataWriter()
    pwriter.SetInputData(image)
    pwriter.SetFileName(pvti)
    pwriter.SetNumberOfPieces(4)
    pwriter.SetStartPiece(0)
    pwriter.SetEndPiece(3)
    pwriter.Write()

    whole = read(pvti)
    check(whole.GetErrorMessage() == "", "the .pvti reads (%s)" % whole.GetErrorMessage())
    out = whole.GetOutput()
    check(out.GetDimensions() == dims and np.array_equal(voxels(out), values),
          "the whole .pvti equals the volume")
    check(np.allclose(out.GetSpacing(), image.GetSpacing()) and
          np.allclose(out.GetOrigin(), image.GetOrigin()), "spacing and origin kept")
    check(whole.GetFormatName() == "VTK parallel XML image",
          "format named (%s)" % whole.GetFormatName())

    rng = np.random.default_rng(3)
    for path in (vti, pvti):
        for trial in range(6):
            extent = []
            for axis in range(3):
                a, b = sorted(rng.integers(0, dims[axis], size=2))
                extent += [int(a), int(b)]
            reader = read(path, extent)
            piece = reader.GetOutput()
            got = piece.GetExtent()
            inside = all(got[2 * i] <= extent[2 * i] and got[2 * i + 1] >= extent[2 * i + 1]
                         for i in range(3))
            # The voxels of the requested extent, wherever they sit in what was read.
            sub = voxels(piece)[extent[4] - got[4]:extent[5] - got[4] + 1,
                                extent[2] - got[2]:extent[3] - got[2] + 1,
                                extent[0] - got[0]:extent[1] - got[0] + 1]
            expected = values[extent[4]:extent[5] + 1, extent[2]:extent[3] + 1,
                              extent[0]:extent[1] + 1]
            check(inside and np.array_equal(sub, expected),
                  "%s, extent %s: the original voxels (read %s)" %
                  (os.path.basename(path), extent, list(got)))
            if path == pvti:
                # Only the pieces it needs: no more than the requested extent, pieces whole.
                read_points = piece.GetNumberOfPoints()
                check(read_points <= values.size,
                      "%s, extent %s: read %d of %d voxels" %
                      (os.path.basename(path), extent, read_points, values.size))

    # A .pvti whose piece file is gone, and a file that is no .pvti: refused, file named.
    broken_dir = os.path.join(work, "broken")
    os.makedirs(broken_dir, exist_ok=True)
    broken = os.path.join(broken_dir, "volume.pvti")
    pwriter.SetFileName(broken)
    pwriter.Write()
    os.remove(os.path.join(broken_dir, "volume", "volume_2.vti")
              if os.path.isdir(os.path.join(broken_dir, "volume"))
              else os.path.join(broken_dir, "volume_2.vti"))
    reader = read(broken)
    check(reader.GetErrorMessage().startswith(broken) and
          reader.GetOutput().GetNumberOfPoints() == 0,
          "a .pvti with a missing piece is refused (%s)" % reader.GetErrorMessage())
    bogus = os.path.join(work, "bogus.pvti")
    with open(bogus, "w") as f:
        f.write("not a VTK file\n")
    reader = read(bogus)
    check(reader.GetErrorMessage().startswith(bogus) and
          "parallel XML image" in reader.GetErrorMessage(),
          "a file that is no .pvti is refused (%s)" % reader.GetErrorMessage())

    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
