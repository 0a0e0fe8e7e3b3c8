// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkobscurance._core: the core (Core/, no VTK) for numpy arrays.  The Python package
// (vtkobscurance/__init__.py) checks and converts the arguments; this module only moves
// arrays in and out, releases the GIL while the core works, and turns the core's messages
// into ValueError.
#include "Bindings.h"

#include "obscurance/Directions.h"
#include "obscurance/Obscurance.h"
#include "obscurance/Parallel.h"
#include "obscurance/PiecewiseFunction.h"
#include "obscurance/Preview.h"
#include "obscurance/Settings.h"

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

namespace nb = nanobind;

namespace
{
using Values = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using Colours = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;

/// A colour function given as a table: ascending scalar values and their RGB.  The core only
/// asks for values of the input (and, for 8/16-bit inputs, every value of the type, which
/// the table then holds).
struct ColourTable
{
  std::vector<double> Values;
  std::vector<double> Rgb;

  void operator()(double value, double* rgb) const
  {
    const auto at = std::lower_bound(this->Values.begin(), this->Values.end(), value);
    if (at == this->Values.end() || *at != value)
    {
      rgb[0] = rgb[1] = rgb[2] = 0.0; // not asked for by the core
      return;
    }
    const std::size_t i = static_cast<std::size_t>(at - this->Values.begin());
    std::copy(this->Rgb.begin() + 3 * i, this->Rgb.begin() + 3 * i + 3, rgb);
  }
};

nb::tuple Obscurance(ReadOnlyArray scalars, int offset, int stride, std::array<int, 6> extent,
  std::array<double, 3> spacing, std::array<int, 6> outExtent, int directions,
  bool automaticMaxDistance, double maxDistance, int distanceFunction, int densityMode,
  std::optional<Nodes> opacityNodes, bool clamping, bool logScale,
  std::optional<Values> colourValues, std::optional<Colours> colourRgb,
  std::array<double, 3> ambient, bool visibleVoxelsOnly,
  std::optional<std::array<double, 2>> dataRange, int threads, nb::object progress)
{
  const obscurance::ImageView view = ViewOf(scalars, offset, stride, extent, spacing, "scalars");
  obscurance::PiecewiseFunction opacity;
  obscurance::ObscuranceOptions options;
  options.NumberOfDirections = directions;
  options.AutomaticMaxDistance = automaticMaxDistance;
  options.MaxDistance = maxDistance;
  options.DistanceFunction = distanceFunction;
  options.DensityMode = densityMode;
  if (opacityNodes)
  {
    opacity = FunctionOf(*opacityNodes, clamping, logScale);
    options.Opacity = &opacity;
  }
  if (colourValues && colourRgb)
  {
    if (colourValues->shape(0) != colourRgb->shape(0))
    {
      throw nb::value_error("the colour table's values and colours differ in length");
    }
    ColourTable table;
    table.Values.assign(colourValues->data(), colourValues->data() + colourValues->shape(0));
    table.Rgb.assign(colourRgb->data(), colourRgb->data() + 3 * colourRgb->shape(0));
    if (!std::is_sorted(table.Values.begin(), table.Values.end()))
    {
      throw nb::value_error("the colour table's values must be ascending");
    }
    options.Colour = std::move(table);
  }
  std::copy(ambient.begin(), ambient.end(), options.Ambient);
  options.VisibleVoxelsOnly = visibleVoxelsOnly;
  if (dataRange)
  {
    options.DataRange = dataRange->data();
  }
  bool interrupted = false;
  options.Progress = ProgressOf(progress, interrupted);

  obscurance::SetNumberOfThreads(threads);
  obscurance::ObscuranceResult result;
  {
    nb::gil_scoped_release released;
    result = obscurance::ComputeObscurance(view, outExtent.data(), options);
  }
  if (interrupted)
  {
    throw nb::python_error();
  }
  if (!result.Error.empty())
  {
    throw nb::value_error(result.Error.c_str());
  }
  const std::size_t outVoxels =
    static_cast<std::size_t>(obscurance::NumberOfVoxels(outExtent.data()));
  nb::object obscuranceArray = nb::none(), spectralArray = nb::none();
  if (!result.Aborted)
  {
    obscuranceArray = AdoptFloats(std::move(result.Obscurance), outVoxels, 1);
    if (result.Spectral)
    {
      spectralArray = AdoptFloats(std::move(result.Spectral), outVoxels, 3);
    }
  }
  return nb::make_tuple(
    obscuranceArray, spectralArray, result.NumberOfNaNVoxels, result.MaxDistance, result.Aborted);
}

nb::tuple Preview(ReadOnlyArray scalars, int offset, int stride, std::array<int, 6> extent,
  std::array<double, 3> spacing, int shrinkFactor, int directions, bool automaticMaxDistance,
  double maxDistance, int distanceFunction, int densityMode, std::optional<Nodes> opacityNodes,
  bool clamping, bool logScale, int threads, nb::object progress)
{
  const obscurance::ImageView view = ViewOf(scalars, offset, stride, extent, spacing, "scalars");
  obscurance::PiecewiseFunction opacity;
  obscurance::PreviewOptions options;
  options.ShrinkFactor = shrinkFactor;
  options.NumberOfDirections = directions;
  options.AutomaticMaxDistance = automaticMaxDistance;
  options.MaxDistance = maxDistance;
  options.DistanceFunction = distanceFunction;
  options.DensityMode = densityMode;
  if (opacityNodes)
  {
    opacity = FunctionOf(*opacityNodes, clamping, logScale);
    options.Opacity = &opacity;
  }
  bool interrupted = false;
  options.Progress = ProgressOf(progress, interrupted);
  obscurance::SetNumberOfThreads(threads);
  obscurance::PreviewResult result;
  {
    nb::gil_scoped_release released;
    result = obscurance::ComputePreview(view, options);
  }
  if (interrupted)
  {
    throw nb::python_error();
  }
  if (!result.Obscurance.Error.empty())
  {
    throw nb::value_error(result.Obscurance.Error.c_str());
  }
  const std::size_t voxels = static_cast<std::size_t>(result.CoarseDimensions[0]) *
    result.CoarseDimensions[1] * result.CoarseDimensions[2];
  nb::object obscuranceArray = nb::none(), density = nb::none();
  if (!result.Obscurance.Aborted)
  {
    obscuranceArray = AdoptFloats(std::move(result.Obscurance.Obscurance), voxels, 1);
    density = AdoptFloats(std::move(result.CoarseDensity), voxels, 1);
  }
  return nb::make_tuple(obscuranceArray, density,
    nb::make_tuple(
      result.CoarseDimensions[0], result.CoarseDimensions[1], result.CoarseDimensions[2]),
    result.Obscurance.MaxDistance, result.Obscurance.Aborted);
}

double PiecewiseValue(Nodes nodes, bool clamping, bool logScale, double x)
{
  return FunctionOf(nodes, clamping, logScale).GetValue(x);
}

std::vector<std::array<double, 3>> Directions(int count)
{
  std::vector<std::array<double, 3>> out;
  for (const obscurance::Vector3& u : obscurance::GenerateDirections(count))
  {
    out.push_back({ u.x, u.y, u.z });
  }
  return out;
}
} // namespace

NB_MODULE(_core, m)
{
  m.doc() = "The obscurance core (no VTK): use the functions of the vtkobscurance package.";
  m.def("obscurance", &Obscurance, nb::arg("scalars"), nb::arg("offset"), nb::arg("stride"),
    nb::arg("extent"), nb::arg("spacing"), nb::arg("out_extent"), nb::arg("directions"),
    nb::arg("automatic_max_distance"), nb::arg("max_distance"), nb::arg("distance_function"),
    nb::arg("density_mode"), nb::arg("opacity_nodes").none(), nb::arg("clamping"),
    nb::arg("log_scale"), nb::arg("colour_values").none(), nb::arg("colour_rgb").none(),
    nb::arg("ambient"), nb::arg("visible_voxels_only"), nb::arg("data_range").none(),
    nb::arg("threads"), nb::arg("progress").none());
  m.def("preview", &Preview, nb::arg("scalars"), nb::arg("offset"), nb::arg("stride"),
    nb::arg("extent"), nb::arg("spacing"), nb::arg("shrink_factor"), nb::arg("directions"),
    nb::arg("automatic_max_distance"), nb::arg("max_distance"), nb::arg("distance_function"),
    nb::arg("density_mode"), nb::arg("opacity_nodes").none(), nb::arg("clamping"),
    nb::arg("log_scale"), nb::arg("threads"), nb::arg("progress").none());
  m.def("coarse_grid",
    [](std::array<int, 6> extent, std::array<double, 3> spacing, std::array<double, 3> origin,
      std::array<double, 9> direction, int f)
    {
      const obscurance::CoarseGrid g =
        obscurance::CoarseGridOf(extent.data(), spacing.data(), origin.data(), direction.data(), f);
      const std::array<int, 6> e = { g.Extent[0], g.Extent[1], g.Extent[2], g.Extent[3],
        g.Extent[4], g.Extent[5] };
      const std::array<double, 3> s = { g.Spacing[0], g.Spacing[1], g.Spacing[2] };
      const std::array<double, 3> o = { g.Origin[0], g.Origin[1], g.Origin[2] };
      return nb::make_tuple(e, s, o);
    });
  m.attr("DEFAULT_SHRINK_FACTOR") = obscurance::DefaultShrinkFactor;
  m.attr("MINIMUM_SHRINK_FACTOR") = obscurance::MinimumShrinkFactor;
  m.attr("MAXIMUM_SHRINK_FACTOR") = obscurance::MaximumShrinkFactor;
  m.attr("DEFAULT_PREVIEW_DIRECTIONS") = obscurance::DefaultPreviewDirections;
  BindPhantoms(m);
  BindSaliency(m);
  m.def("piecewise_value", &PiecewiseValue, nb::arg("nodes"), nb::arg("clamping"),
    nb::arg("log_scale"), nb::arg("x"));
  m.def("directions", &Directions, nb::arg("count"));
  m.def("is_valid_direction_count", &obscurance::IsValidDirectionCount, nb::arg("count"));
  m.def("direction_counts_text", &obscurance::DirectionCountsText);
  m.def("automatic_max_distance",
    [](std::array<double, 3> spacing) { return obscurance::AutomaticMaxDistance(spacing.data()); });
  m.def("distance_function_name", &obscurance::DistanceFunctionName);
  m.def("distance_function_option_name", &obscurance::DistanceFunctionOptionName);
  m.def("distance_function_option_names_text", &obscurance::DistanceFunctionOptionNamesText);
  m.def("distance_function_from_name", &obscurance::DistanceFunctionFromName);
  m.attr("NUMBER_OF_DISTANCE_FUNCTIONS") = obscurance::NumberOfDistanceFunctions;
  nb::list counts;
  for (int count : obscurance::DirectionCounts)
  {
    counts.append(count);
  }
  m.attr("DIRECTION_COUNTS") = nb::tuple(counts);
  m.attr("DEFAULT_NUMBER_OF_DIRECTIONS") = obscurance::DefaultNumberOfDirections;
  m.attr("DEFAULT_DISTANCE_FUNCTION") = static_cast<int>(obscurance::DefaultDistanceFunction);
  m.attr("AUTOMATIC_MAX_DISTANCE_FACTOR") = obscurance::AutomaticMaxDistanceFactor;
  m.attr("OBSCURANCE_ARRAY_NAME") = obscurance::ObscuranceArrayName;
  m.attr("SPECTRAL_OBSCURANCE_ARRAY_NAME") = obscurance::SpectralObscuranceArrayName;
}
