# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The phantoms for pip's vtk: numpy functions and the C++ sources' classes, on the core.

cube_phantom, concentric_spheres and vessel_tree return uint8 arrays [z, y, x] of the cubic
volume size^3; vtkImageCubePhantomSource, vtkImageConcentricSpheresSource and
vtkImageVesselTreeSource are VTK sources with the C++ classes' API (any piece can be
generated on its own and matches the whole volume).  The same generators as the C++
sources (Core/Phantoms.cxx), so the same bytes.
"""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkImageData
from vtkmodules.vtkCommonExecutionModel import (vtkAlgorithm,
                                                vtkStreamingDemandDrivenPipeline as SDDP)

from . import _core
from .filters import _Algorithm, number_of_threads


def _whole(size):
    return (0, size - 1, 0, size - 1, 0, size - 1)


def _shaped(values, size):
    return values.reshape(size, size, size)


def _size(size, lowest, highest):
    if isinstance(size, bool) or not isinstance(size, (int, np.integer)):
        raise TypeError("size must be an integer")
    if not lowest <= size <= highest:
        raise ValueError(f"size must be {lowest} to {highest}, not {size}")
    return int(size)


def cube_phantom(size=128, wall_thickness=0):
    """The paper's Fig. 6 corner: labels 0 (empty), 1 (left wall, x < t), 2 (right wall,
    y < t), 3 (floor, z < t); t = wall_thickness, or max(1, size / 16) when 0."""
    size = _size(size, 2, 4096)
    return _shaped(_core.cube_phantom(size, max(0, int(wall_thickness)), _whole(size), 0), size)


def concentric_spheres(size=64, radii=(0.9, 0.6, 0.3), densities=(64, 128, 255)):
    """Three nested spheres of sharp density steps (radii as fractions of the half-size)."""
    size = _size(size, 2, 4096)
    return _shaped(_core.concentric_spheres(size, tuple(float(r) for r in radii),
                                            tuple(int(d) for d in densities), _whole(size), 0),
                   size)


def vessel_tree(size=256, seed=1, generations=5, intensity=220, noise=0, aneurysm=True):
    """A branching vessel tree with an aneurysm, grown from ``seed``."""
    size = _size(size, 16, 2048)
    tree = _core.VesselTree()
    tree.build(size, int(seed), min(max(int(generations), 0), 10))
    return _shaped(tree.fill(size, int(seed), min(max(int(noise), 0), 20),
                             min(max(int(intensity), 0), 255), bool(aneurysm), _whole(size), 0),
                   size)


class _PhantomSource(_Algorithm):
    """A source of uint8 point scalars "scalars" on [0, Size - 1]^3, unit spacing."""

    SizeRange = (2, 4096)

    def __init__(self, size):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                        outputType="vtkImageData")
        self.Size = size

    def SetSize(self, size):
        self._set("Size", min(max(int(size), self.SizeRange[0]), self.SizeRange[1]))

    def GetSize(self):
        return self.Size

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        info.Set(SDDP.WHOLE_EXTENT(), _whole(self.Size), 6)
        info.Set(vtkDataObject.SPACING(), 1.0, 1.0, 1.0)
        info.Set(vtkDataObject.ORIGIN(), 0.0, 0.0, 0.0)
        # Any sub-extent can be generated on its own, so the executive may split requests.
        info.Set(vtkAlgorithm.CAN_PRODUCE_SUB_EXTENT(), 1)
        vtkDataObject.SetPointDataActiveScalarInfo(info, VTK_UNSIGNED_CHAR, 1)
        return 1

    def _labels(self, extent, threads):
        raise NotImplementedError

    def RequestData(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        output = vtkImageData.GetData(outInfo)
        extent = list(info.Get(SDDP.UPDATE_EXTENT()))
        output.SetExtent(extent)
        output.SetSpacing(1.0, 1.0, 1.0)
        output.SetOrigin(0.0, 0.0, 0.0)
        if extent[1] < extent[0] or extent[3] < extent[2] or extent[5] < extent[4]:
            return 1
        try:
            labels = self._labels(extent, number_of_threads(0))
        except ValueError as error:
            output.Initialize()
            self._error(str(error))
            return 0
        except MemoryError:
            self._error("Cannot allocate the phantom's scalars")
            return 0
        scalars = numpy_to_vtk(labels, deep=False, array_type=VTK_UNSIGNED_CHAR)
        scalars.SetName("scalars")
        output.GetPointData().SetScalars(scalars)
        return 1


class vtkImageCubePhantomSource(_PhantomSource):
    """The cube phantom (the C++ class's API): a floor and two walls meeting in a corner."""

    EmptyLabel, LeftWallLabel, RightWallLabel, FloorLabel = 0, 1, 2, 3

    def __init__(self):
        _PhantomSource.__init__(self, 128)
        self.WallThickness = 0

    def SetWallThickness(self, thickness):
        self._set("WallThickness", min(max(int(thickness), 0), 4096))

    def GetWallThickness(self):
        return self.WallThickness

    def GetEffectiveWallThickness(self):
        return _core.cube_wall_thickness(self.Size, self.WallThickness)

    def _labels(self, extent, threads):
        return _core.cube_phantom(self.Size, self.WallThickness, extent, threads)

    def PrintSelf(self, stream=None, indent=None):
        return (f"Size: {self.Size}\nWallThickness: {self.WallThickness}"
                f"{' (automatic)' if self.WallThickness == 0 else ''}\n"
                f"EffectiveWallThickness: {self.GetEffectiveWallThickness()}")


class vtkImageConcentricSpheresSource(_PhantomSource):
    """Three nested spheres (the C++ class's API); bad radii or densities are an error."""

    def __init__(self):
        _PhantomSource.__init__(self, 64)
        self.Radii = (0.9, 0.6, 0.3)
        self.Densities = (64, 128, 255)

    def SetRadii(self, r0, r1=None, r2=None):
        self._set("Radii", tuple(float(r) for r in (r0 if r1 is None else (r0, r1, r2))))

    def GetRadii(self):
        return self.Radii

    def SetDensities(self, d0, d1=None, d2=None):
        self._set("Densities", tuple(int(d) for d in (d0 if d1 is None else (d0, d1, d2))))

    def GetDensities(self):
        return self.Densities

    def HasValidParameters(self):
        return _core.concentric_spheres_problem(self.Radii, self.Densities) == ""

    def _labels(self, extent, threads):
        return _core.concentric_spheres(self.Size, self.Radii, self.Densities, extent, threads)

    def PrintSelf(self, stream=None, indent=None):
        return f"Size: {self.Size}\nRadii: {self.Radii}\nDensities: {self.Densities}"


class vtkImageVesselTreeSource(_PhantomSource):
    """The vessel tree with an aneurysm (the C++ class's API)."""

    SizeRange = (16, 2048)

    def __init__(self):
        _PhantomSource.__init__(self, 256)
        self.Seed = 1
        self.NumberOfGenerations = 5
        self.VesselIntensity = 220
        self.BackgroundNoise = 0
        self.Aneurysm = True
        self._tree = _core.VesselTree()

    def SetSeed(self, seed):
        self._set("Seed", int(seed))

    def GetSeed(self):
        return self.Seed

    def SetNumberOfGenerations(self, generations):
        self._set("NumberOfGenerations", min(max(int(generations), 0), 10))

    def GetNumberOfGenerations(self):
        return self.NumberOfGenerations

    def SetVesselIntensity(self, intensity):
        self._set("VesselIntensity", min(max(int(intensity), 0), 255))

    def GetVesselIntensity(self):
        return self.VesselIntensity

    def SetBackgroundNoise(self, noise):
        self._set("BackgroundNoise", min(max(int(noise), 0), 20))

    def GetBackgroundNoise(self):
        return self.BackgroundNoise

    def SetAneurysm(self, on):
        self._set("Aneurysm", bool(on))

    def GetAneurysm(self):
        return self.Aneurysm

    def AneurysmOn(self):
        self.SetAneurysm(True)

    def AneurysmOff(self):
        self.SetAneurysm(False)

    def _geometry(self):
        self._tree.build(self.Size, self.Seed, self.NumberOfGenerations)
        return self._tree

    def GetAneurysmCenter(self, center=None):
        c = self._geometry().aneurysm_center()
        if center is not None:
            center[:] = c
        return tuple(c)

    def GetAneurysmRadius(self):
        return self._geometry().aneurysm_radius()

    def GetAneurysmVesselRadius(self):
        return self._geometry().aneurysm_vessel_radius()

    def GetNumberOfVessels(self):
        return self._geometry().number_of_vessels()

    def _labels(self, extent, threads):
        return self._geometry().fill(self.Size, self.Seed, self.BackgroundNoise,
                                     self.VesselIntensity, self.Aneurysm, extent, threads)

    def PrintSelf(self, stream=None, indent=None):
        return (f"Size: {self.Size}\nSeed: {self.Seed}\n"
                f"NumberOfGenerations: {self.NumberOfGenerations}\n"
                f"VesselIntensity: {self.VesselIntensity}\n"
                f"BackgroundNoise: {self.BackgroundNoise}\n"
                f"Aneurysm: {'On' if self.Aneurysm else 'Off'}")
