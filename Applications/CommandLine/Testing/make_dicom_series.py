#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Writes DICOM CT series of known geometry with pydicom, independently of VTK and vtk-dicom.

Each series is a 40 x 36 (columns x rows) int16 image per slice, 12 slices (PixelSpacing
0.6 \\ 0.8: 0.6 mm between rows, 0.8 mm between columns; 2.5 mm between slices), stored values
rescaled with slope 2 and intercept -1024, and a "bone" block at columns 22-31, rows 5-11,
slices 7-9 on a soft ramp, so that a flip, a transposition or a reversal of any axis shows.
Next to each series, NAME.json gives its geometry: the image position of every slice, the
orientation, the spacings and the rescaled value of every voxel by (slice, row, column), so
that a reader's voxel positions can be checked against it (check_dicom_geometry.py).

    make_dicom_series.py OUT      # writes OUT/<case>/*.dcm and OUT/<case>.json

Cases: axial, coronal, oblique (rotated about two axes), shuffled (axial with its files
named in random order), truncated (one slice cut short), garbage (one slice of random
bytes), gap (one slice missing), two-series (two series in one folder).
"""
import json
import os
import random
import sys

import numpy as np
import pydicom
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.uid import CTImageStorage, ExplicitVRLittleEndian

COLUMNS, ROWS, SLICES = 40, 36, 12
ROW_SPACING, COLUMN_SPACING, SLICE_SPACING = 0.6, 0.8, 2.5
SLOPE, INTERCEPT = 2.0, -1024.0
FIRST_POSITION = (-25.6, -19.2, -100.0)


def stored_volume():
    """Stored (not rescaled) values by (slice, row, column)."""
    k, j, i = np.meshgrid(np.arange(SLICES), np.arange(ROWS), np.arange(COLUMNS), indexing="ij")
    v = (300 + 5 * i + 3 * j + 7 * k).astype(np.int16)  # soft tissue, a ramp on every axis
    v[7:10, 5:12, 22:32] = 1200  # the block: (1200 * 2 - 1024) = 1376 HU
    return v


def rotation(degrees_about_z, degrees_about_x):
    a, b = np.radians(degrees_about_z), np.radians(degrees_about_x)
    rz = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    rx = np.array([[1, 0, 0], [0, np.cos(b), -np.sin(b)], [0, np.sin(b), np.cos(b)]])
    return rz @ rx


def orientations():
    axial = (np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    # Coronal: rows run left to right (+x), columns head to feet (-z); the normal is -y... +y.
    coronal = (np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, -1.0]))
    r = rotation(30.0, 20.0)
    oblique = (r @ axial[0], r @ axial[1])
    return {"axial": axial, "coronal": coronal, "oblique": oblique}


def write_series(folder, name, row_cosine, column_cosine, series_number, series_uid,
                 file_names=None, description="obscurance test"):
    os.makedirs(folder, exist_ok=True)
    normal = np.cross(row_cosine, column_cosine)
    volume = stored_volume()
    positions = []
    files = []
    study_uid = "1.2.826.0.1.3680043.8.498.1"
    for k in range(SLICES):
        position = np.array(FIRST_POSITION) + k * SLICE_SPACING * normal
        positions.append(position.tolist())
        sop_uid = "%s.%d" % (series_uid, k + 1)
        meta = FileMetaDataset()
        meta.MediaStorageSOPClassUID = CTImageStorage
        meta.MediaStorageSOPInstanceUID = sop_uid
        meta.TransferSyntaxUID = ExplicitVRLittleEndian
        ds = Dataset()
        ds.file_meta = meta
        ds.SOPClassUID = CTImageStorage
        ds.SOPInstanceUID = sop_uid
        ds.Modality = "CT"
        ds.PatientName = "Phantom^Obscurance"
        ds.PatientID = "OBS-1"
        ds.StudyInstanceUID = study_uid
        ds.SeriesInstanceUID = series_uid
        ds.SeriesNumber = series_number
        ds.SeriesDescription = description
        ds.InstanceNumber = k + 1
        ds.FrameOfReferenceUID = study_uid + ".9"
        ds.ImagePositionPatient = [round(float(x), 6) for x in position]
        ds.ImageOrientationPatient = [round(float(x), 9) for x in
                                      list(row_cosine) + list(column_cosine)]
        ds.PixelSpacing = [ROW_SPACING, COLUMN_SPACING]
        ds.SliceThickness = SLICE_SPACING
        ds.Rows, ds.Columns = ROWS, COLUMNS
        ds.SamplesPerPixel = 1
        ds.PhotometricInterpretation = "MONOCHROME2"
        ds.BitsAllocated, ds.BitsStored, ds.HighBit = 16, 16, 15
        ds.PixelRepresentation = 1
        ds.RescaleSlope, ds.RescaleIntercept = SLOPE, INTERCEPT
        ds.PixelData = volume[k].astype("<i2").tobytes()
        file_name = file_names[k] if file_names else "slice%03d.dcm" % k
        path = os.path.join(folder, file_name)
        ds.save_as(path, enforce_file_format=True)
        files.append(file_name)
    return {
        "name": name,
        "series_uid": series_uid,
        "row_cosine": list(map(float, row_cosine)),
        "column_cosine": list(map(float, column_cosine)),
        "positions": positions,
        "files": files,
        "row_spacing": ROW_SPACING,
        "column_spacing": COLUMN_SPACING,
        "slice_spacing": SLICE_SPACING,
        "dimensions": [COLUMNS, ROWS, SLICES],
        # Rescaled values by (slice, row, column).
        "values": (volume.astype(np.float64) * SLOPE + INTERCEPT).astype(int).tolist(),
    }


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    uid = "1.2.826.0.1.3680043.8.498.2"
    cases = {}
    for n, (name, (row, column)) in enumerate(sorted(orientations().items())):
        cases[name] = write_series(os.path.join(out, name), name, row, column, n + 1,
                                   "%s.%d" % (uid, n + 1))
    axial = orientations()["axial"]
    # Shuffled: file names in an order unrelated to the slices' positions.
    names = ["img%02d.dcm" % i for i in range(SLICES)]
    random.Random(20).shuffle(names)
    cases["shuffled"] = write_series(os.path.join(out, "shuffled"), "shuffled", *axial, 5,
                                     uid + ".5", file_names=names)
    # Damaged copies of the axial series.
    for name, number in (("truncated", 6), ("garbage", 7), ("gap", 8)):
        cases[name] = write_series(os.path.join(out, name), name, *axial, number,
                                   "%s.%d" % (uid, number))
    victim = os.path.join(out, "truncated", "slice005.dcm")
    size = os.path.getsize(victim)
    with open(victim, "r+b") as f:
        f.truncate(size - ROWS * COLUMNS)  # half the pixels are gone
    with open(os.path.join(out, "garbage", "slice006.dcm"), "wb") as f:
        f.write(random.Random(6).randbytes(4096))
    os.remove(os.path.join(out, "gap", "slice004.dcm"))
    # Two series in one folder: the axial and the coronal ones.
    two = os.path.join(out, "two-series")
    cases["two-series-a"] = write_series(two, "two-series-a", *axial, 11, uid + ".11",
                                         file_names=["a%02d.dcm" % i for i in range(SLICES)],
                                         description="first series")
    cases["two-series-b"] = write_series(two, "two-series-b", *orientations()["coronal"], 12,
                                         uid + ".12",
                                         file_names=["b%02d.dcm" % i for i in range(SLICES)],
                                         description="second series")
    for name, case in cases.items():
        with open(os.path.join(out, name + ".json"), "w") as f:
            json.dump(case, f)
    print("wrote %d DICOM series in %s (pydicom %s)" % (len(cases), out, pydicom.__version__))


if __name__ == "__main__":
    main()
