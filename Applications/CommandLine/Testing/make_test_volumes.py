#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the small volumes the `obscurance` program's tests read, in every input format.

    make_test_volumes.py OUTPUT_FOLDER

The same 20x18x16 volume (three overlapping blobs over a ramp, spacing 1, 1.25, 0.8) goes
into vol.vti, vol.mha, vol.mhd (+ vol.raw), vol.nrrd (written by hand: VTK has no NRRD
writer), vol-le16.raw (uint16, 16-byte header), vol-be16.raw (int16, big endian) and dicom/
(one uint16 DICOM file per slice, written by hand: VTK 9.1 has no DICOM writer).  Bad files:
truncated.vti, garbage.vti, garbage.vdb, vol.xyz, empty-dicom/; transfer-function files good.tf, bad.tf;
an empty work/ folder for the tests' outputs.
"""
import os
import struct
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkMetaImageWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

DIMS = (20, 18, 16)  # x, y, z
SPACING = (1.0, 1.25, 0.8)


def volume():
    """uint8 values, numpy indices [z, y, x]."""
    z, y, x = np.meshgrid(*(np.arange(n, dtype=np.float64) for n in DIMS[::-1]), indexing="ij")
    v = 10.0 + 2.0 * x
    for cx, cy, cz, r, level in ((6, 6, 5, 4.5, 200), (13, 10, 9, 5.0, 150), (9, 12, 11, 3.0, 250)):
        inside = (x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2 <= r * r
        v[inside] = level
    return v.astype(np.uint8)


def image(values, origin=(0.0, 0.0, 0.0)):
    result = vtkImageData()
    result.SetDimensions(*DIMS)
    result.SetSpacing(*SPACING)
    result.SetOrigin(*origin)
    array = numpy_to_vtk(values.ravel(), deep=True)
    array.SetName("density")
    result.GetPointData().SetScalars(array)
    return result


def dicom_element(group, element, vr, value):
    if len(value) % 2:
        value += b"\0" if vr == b"UI" else b" "
    head = struct.pack("<HH", group, element) + vr
    if vr in (b"OB", b"OW", b"UN", b"SQ", b"UT"):
        return head + b"\0\0" + struct.pack("<I", len(value)) + value
    return head + struct.pack("<H", len(value)) + value


def write_dicom(path, pixels, z_index):
    """A minimal explicit-VR little-endian CT slice."""
    rows, columns = pixels.shape
    sop = "1.2.826.0.1.3680043.2.1125.1.%d" % (z_index + 1)
    us = lambda v: struct.pack("<H", v)
    data = b"".join([
        dicom_element(0x0008, 0x0016, b"UI", b"1.2.840.10008.5.1.4.1.1.2"),
        dicom_element(0x0008, 0x0018, b"UI", sop.encode()),
        dicom_element(0x0008, 0x0060, b"CS", b"CT"),
        dicom_element(0x0018, 0x0050, b"DS", b"%g" % SPACING[2]),
        dicom_element(0x0020, 0x000D, b"UI", b"1.2.826.0.1.3680043.2.1125.2"),
        dicom_element(0x0020, 0x000E, b"UI", b"1.2.826.0.1.3680043.2.1125.3"),
        dicom_element(0x0020, 0x0013, b"IS", b"%d" % (z_index + 1)),
        dicom_element(0x0020, 0x0032, b"DS", b"0\\0\\%g" % (z_index * SPACING[2])),
        dicom_element(0x0020, 0x0037, b"DS", b"1\\0\\0\\0\\1\\0"),
        dicom_element(0x0028, 0x0002, b"US", us(1)),
        dicom_element(0x0028, 0x0004, b"CS", b"MONOCHROME2"),
        dicom_element(0x0028, 0x0010, b"US", us(rows)),
        dicom_element(0x0028, 0x0011, b"US", us(columns)),
        dicom_element(0x0028, 0x0030, b"DS", b"%g\\%g" % (SPACING[1], SPACING[0])),
        dicom_element(0x0028, 0x0100, b"US", us(16)),
        dicom_element(0x0028, 0x0101, b"US", us(16)),
        dicom_element(0x0028, 0x0102, b"US", us(15)),
        dicom_element(0x0028, 0x0103, b"US", us(0)),
        dicom_element(0x7FE0, 0x0010, b"OW", pixels.astype("<u2").tobytes()),
    ])
    meta = b"".join([
        dicom_element(0x0002, 0x0001, b"OB", b"\0\1"),
        dicom_element(0x0002, 0x0002, b"UI", b"1.2.840.10008.5.1.4.1.1.2"),
        dicom_element(0x0002, 0x0003, b"UI", sop.encode()),
        dicom_element(0x0002, 0x0010, b"UI", b"1.2.840.10008.1.2.1"),
        dicom_element(0x0002, 0x0012, b"UI", b"1.2.826.0.1.3680043.2.1125.9"),
    ])
    group_length = dicom_element(0x0002, 0x0000, b"UL", struct.pack("<I", len(meta)))
    with open(path, "wb") as f:
        f.write(b"\0" * 128 + b"DICM" + group_length + meta + data)


def main():
    out = sys.argv[1]
    os.makedirs(os.path.join(out, "work"), exist_ok=True)  # for the tests' outputs
    v = volume()
    np.save(os.path.join(out, "vol.npy"), v)

    writer = vtkXMLImageDataWriter()
    writer.SetInputData(image(v, origin=(1.0, 2.0, 3.0)))
    writer.SetFileName(os.path.join(out, "vol.vti"))
    writer.Write()
    with open(os.path.join(out, "vol.vti"), "rb") as f:
        whole = f.read()
    with open(os.path.join(out, "truncated.vti"), "wb") as f:
        f.write(whole[: len(whole) * 2 // 3])
    with open(os.path.join(out, "garbage.vti"), "w") as f:
        f.write("this is not a VTK file\n")
    with open(os.path.join(out, "garbage.vdb"), "w") as f:
        f.write("this is not an OpenVDB file\n")
    with open(os.path.join(out, "vol.xyz"), "w") as f:
        f.write("0 0 0\n")

    for name in ("vol.mha", "vol.mhd"):
        meta = vtkMetaImageWriter()
        meta.SetInputData(image(v))
        meta.SetFileName(os.path.join(out, name))
        meta.SetCompression(False)
        meta.Write()

    header = ("NRRD0004\ntype: uint8\ndimension: 3\nsizes: %d %d %d\nspacings: %g %g %g\n"
              "encoding: raw\nendian: little\n\n") % (DIMS + SPACING)
    with open(os.path.join(out, "vol.nrrd"), "wb") as f:
        f.write(header.encode() + v.tobytes())

    with open(os.path.join(out, "vol-le16.raw"), "wb") as f:
        f.write(b"HEADER-16-BYTES!" + (v.astype("<u2") * 10).tobytes())
    with open(os.path.join(out, "vol-be16.raw"), "wb") as f:
        f.write((v.astype(np.int16) - 100).astype(">i2").tobytes())

    os.makedirs(os.path.join(out, "dicom"), exist_ok=True)
    os.makedirs(os.path.join(out, "empty-dicom"), exist_ok=True)
    for z in range(DIMS[2]):
        write_dicom(os.path.join(out, "dicom", "slice%03d.dcm" % z), v[z].astype(np.uint16) * 4, z)

    with open(os.path.join(out, "good.tf"), "w") as f:
        f.write("obscurance-transfer-function 1\n# opacity ramp, red to white\n"
                "opacity 0 0\nopacity 100 0\nopacity 255 0.9\n"
                "color 0 0 0 1\ncolor 150 1 0 0\ncolor 255 1 1 1\n")
    with open(os.path.join(out, "bad.tf"), "w") as f:
        f.write("obscurance-transfer-function 1\nopacity 0 0\nopacity 100 seven\ncolor 0 1 1 1\n")


if __name__ == "__main__":
    main()
