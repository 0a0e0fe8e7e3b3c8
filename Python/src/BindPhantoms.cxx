// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkobscurance._core's phantoms: the phantom sources' generators (Core/Phantoms.cxx) as
// uint8 numpy arrays of a piece of the cubic volume.
#include "Bindings.h"

#include "obscurance/Obscurance.h" // NumberOfVoxels
#include "obscurance/Parallel.h"
#include "obscurance/Phantoms.h"

#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/string.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <string>

namespace nb = nanobind;

namespace
{
/// A uint8 array of the voxels of `extent`, filled by `fill(pointer)` without the GIL.
template <typename Fill>
nb::object Labels(const std::array<int, 6>& extent, Fill&& fill)
{
  const obscurance::Index voxels = obscurance::NumberOfVoxels(extent.data());
  if (voxels <= 0)
  {
    throw nb::value_error("the extent has no voxels");
  }
  auto* data = static_cast<std::uint8_t*>(std::malloc(static_cast<std::size_t>(voxels)));
  if (!data)
  {
    throw std::bad_alloc();
  }
  {
    nb::gil_scoped_release released;
    fill(data);
  }
  nb::capsule owner(data, [](void* p) noexcept { std::free(p); });
  return nb::cast(nb::ndarray<nb::numpy, std::uint8_t, nb::ndim<1>>(
    data, { static_cast<std::size_t>(voxels) }, owner));
}

/// The extent must lie in the cubic volume [0, size - 1]^3.
void CheckPiece(int size, const std::array<int, 6>& extent)
{
  for (int j = 0; j < 3; ++j)
  {
    if (extent[2 * j] < 0 || extent[2 * j + 1] > size - 1 || extent[2 * j] > extent[2 * j + 1])
    {
      throw nb::value_error("the extent must lie within [0, size - 1] on every axis");
    }
  }
}

} // namespace

void BindPhantoms(nb::module_& m)
{
  m.def("cube_wall_thickness", &obscurance::CubeWallThickness);
  m.def("cube_phantom",
    [](int size, int wall, std::array<int, 6> extent, int threads)
    {
      CheckPiece(size, extent);
      obscurance::SetNumberOfThreads(threads);
      return Labels(extent,
        [&](std::uint8_t* out) { obscurance::FillCubePhantom(size, wall, extent.data(), out); });
    });
  m.def("concentric_spheres_problem",
    [](std::array<double, 3> radii, std::array<int, 3> d)
    { return obscurance::ConcentricSpheresProblem(radii.data(), d.data()); });
  m.def("concentric_spheres",
    [](int size, std::array<double, 3> radii, std::array<int, 3> densities,
      std::array<int, 6> extent, int threads)
    {
      CheckPiece(size, extent);
      const std::string problem =
        obscurance::ConcentricSpheresProblem(radii.data(), densities.data());
      if (!problem.empty())
      {
        throw nb::value_error(problem.c_str());
      }
      obscurance::SetNumberOfThreads(threads);
      return Labels(extent,
        [&](std::uint8_t* out) {
          obscurance::FillConcentricSpheres(
            size, radii.data(), densities.data(), extent.data(), out);
        });
    });
  nb::class_<obscurance::VesselTree>(m, "VesselTree")
    .def(nb::init<>())
    .def("build", &obscurance::VesselTree::Build, nb::arg("size"), nb::arg("seed"),
      nb::arg("generations"))
    .def("number_of_vessels", &obscurance::VesselTree::GetNumberOfVessels)
    .def("aneurysm_center",
      [](const obscurance::VesselTree& tree)
      {
        std::array<double, 3> c;
        tree.GetAneurysmCenter(c.data());
        return c;
      })
    .def("aneurysm_radius", &obscurance::VesselTree::GetAneurysmRadius)
    .def("aneurysm_vessel_radius", &obscurance::VesselTree::GetAneurysmVesselRadius)
    .def("fill",
      [](const obscurance::VesselTree& tree, int size, int seed, int noise, int intensity,
        bool aneurysm, std::array<int, 6> extent, int threads)
      {
        CheckPiece(size, extent);
        obscurance::SetNumberOfThreads(threads);
        return Labels(extent,
          [&](std::uint8_t* out)
          { tree.Fill(seed, noise, intensity, aneurysm, extent.data(), out); });
      });
}
