// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The conversions every part of vtkobscurance._core uses (Bindings.h declares them).
#include "Bindings.h"

#include "obscurance/Obscurance.h"

#include <nanobind/ndarray.h>

#include <algorithm>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

namespace nb = nanobind;

obscurance::ScalarType TypeOf(const nb::dlpack::dtype& dtype)
{
  using T = obscurance::ScalarType;
  const auto code = static_cast<nb::dlpack::dtype_code>(dtype.code);
  if (dtype.lanes == 1 &&
    (code == nb::dlpack::dtype_code::Int || code == nb::dlpack::dtype_code::UInt))
  {
    const bool sign = code == nb::dlpack::dtype_code::Int;
    switch (dtype.bits)
    {
      case 8:
        return sign ? T::Int8 : T::UInt8;
      case 16:
        return sign ? T::Int16 : T::UInt16;
      case 32:
        return sign ? T::Int32 : T::UInt32;
      case 64:
        return sign ? T::Int64 : T::UInt64;
    }
  }
  if (dtype.lanes == 1 && code == nb::dlpack::dtype_code::Float)
  {
    if (dtype.bits == 32)
    {
      return T::Float32;
    }
    if (dtype.bits == 64)
    {
      return T::Float64;
    }
  }
  throw nb::type_error("unsupported dtype: the scalars must be int8, uint8, int16, uint16, "
                       "int32, uint32, int64, uint64, float32 or float64");
}

/// The view of component `offset` of flat `values` holding `stride` values per voxel.
obscurance::ImageView ViewOf(const ReadOnlyArray& values, int offset, int stride,
  const std::array<int, 6>& extent, const std::array<double, 3>& spacing, const char* what)
{
  obscurance::ImageView view;
  view.Type = TypeOf(values.dtype());
  const obscurance::Index voxels = obscurance::NumberOfVoxels(extent.data());
  if (stride < 1 || offset < 0 || offset >= stride ||
    static_cast<std::size_t>(voxels) * static_cast<std::size_t>(stride) != values.size())
  {
    throw nb::value_error(
      (std::string("the ") + what + " do not hold one tuple per voxel of the extent").c_str());
  }
  view.Scalars = static_cast<const char*>(values.data()) + (values.dtype().bits / 8) * offset;
  view.Stride = stride;
  std::copy(extent.begin(), extent.end(), view.Extent);
  std::copy(spacing.begin(), spacing.end(), view.Spacing);
  return view;
}

obscurance::PiecewiseFunction FunctionOf(const Nodes& nodes, bool clamping, bool logScale)
{
  obscurance::PiecewiseFunction f;
  std::vector<obscurance::PiecewiseFunction::Node> list(nodes.shape(0));
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    list[i] = { nodes(i, 0), nodes(i, 1), nodes(i, 2), nodes(i, 3) };
  }
  f.SetNodes(std::move(list));
  f.Clamping = clamping;
  f.UseLogScale = logScale;
  return f;
}

nb::object AdoptFloats(obscurance::FloatBuffer buffer, std::size_t rows, std::size_t columns)
{
  float* data = buffer.release();
  nb::capsule owner(data, [](void* p) noexcept { std::free(p); });
  if (columns == 1)
  {
    return nb::cast(nb::ndarray<nb::numpy, float, nb::ndim<1>>(data, { rows }, owner));
  }
  return nb::cast(nb::ndarray<nb::numpy, float, nb::ndim<2>>(data, { rows, columns }, owner));
}

nb::object Doubles(const std::vector<double>& values, std::size_t columns)
{
  const std::size_t rows = values.size() / columns;
  auto* data = static_cast<double*>(std::malloc(std::max<std::size_t>(1, values.size()) * 8));
  if (!data)
  {
    throw std::bad_alloc();
  }
  std::copy(values.begin(), values.end(), data);
  nb::capsule owner(data, [](void* p) noexcept { std::free(p); });
  if (columns == 1)
  {
    return nb::cast(nb::ndarray<nb::numpy, double, nb::ndim<1>>(data, { rows }, owner));
  }
  return nb::cast(nb::ndarray<nb::numpy, double, nb::ndim<2>>(data, { rows, columns }, owner));
}

/// The core's progress callback: Ctrl-C and the caller's `progress` (False stops), on the
/// calling thread; `interrupted` tells a Python exception to raise afterwards.
std::function<bool(double)> ProgressOf(const nb::object& progress, bool& interrupted)
{
  // By reference: the callable is the caller's argument, alive for the whole call, and an
  // nb::object must not be copied without the GIL.
  return [&progress, &interrupted](double fraction)
  {
    nb::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0)
    {
      interrupted = true;
      return false;
    }
    if (!progress.is_none())
    {
      try
      {
        nb::object keepGoing = progress(fraction);
        return keepGoing.is_none() || nb::cast<bool>(keepGoing);
      }
      catch (nb::python_error& e)
      {
        e.restore();
        interrupted = true;
        return false;
      }
    }
    return true;
  };
}
