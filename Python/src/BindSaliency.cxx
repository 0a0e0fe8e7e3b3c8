// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkobscurance._core's saliency functions: the core's voxel saliency, saliency opacity and
// viewpoint saliency for numpy arrays.  As in CoreModule.cxx, the Python package
// (vtkobscurance/saliency.py) checks and converts the arguments; these only move arrays in
// and out, release the GIL while the core works, and turn the core's messages into
// ValueError.
#include "Bindings.h"

#include "obscurance/Obscurance.h"
#include "obscurance/Parallel.h"
#include "obscurance/PiecewiseFunction.h"
#include "obscurance/Saliency.h"
#include "obscurance/ViewpointSaliency.h"

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <new>
#include <optional>
#include <string>
#include <vector>

namespace nb = nanobind;

namespace
{
/// Runs `compute` without the GIL on `threads` threads, then raises what it reported.
template <typename Result, typename Compute>
Result Run(int threads, const bool& interrupted, Compute&& compute)
{
  obscurance::SetNumberOfThreads(threads);
  Result result;
  {
    nb::gil_scoped_release released;
    result = compute();
  }
  if (interrupted)
  {
    throw nb::python_error();
  }
  if (!result.Error.empty())
  {
    throw nb::value_error(result.Error.c_str());
  }
  return result;
}

nb::tuple Saliency(ReadOnlyArray obscurance, int offset, int stride, std::array<int, 6> extent,
  std::array<double, 3> spacing, std::array<int, 6> outExtent,
  std::optional<std::array<int, 6>> wholeExtent, int radius, int weightFunction,
  bool normalizeGradient, bool scaleToUnitRange, double scaleMaximum, bool outputGradient,
  bool luminance, int threads, nb::object progress)
{
  const obscurance::ImageView view =
    ViewOf(obscurance, offset, stride, extent, spacing, "obscurance values");
  obscurance::SaliencyOptions options;
  options.NeighborhoodRadius = radius;
  options.WeightFunction = weightFunction;
  options.NormalizeGradient = normalizeGradient;
  options.ScaleToUnitRange = scaleToUnitRange;
  options.ScaleMaximum = scaleMaximum;
  options.OutputGradient = outputGradient;
  options.Luminance = luminance;
  options.WholeExtent = wholeExtent ? wholeExtent->data() : nullptr;
  bool interrupted = false;
  options.Progress = ProgressOf(progress, interrupted);
  obscurance::SaliencyResult result = Run<obscurance::SaliencyResult>(threads, interrupted,
    [&] { return obscurance::ComputeSaliency(view, outExtent.data(), options); });
  const auto outVoxels = static_cast<std::size_t>(obscurance::NumberOfVoxels(outExtent.data()));
  nb::object saliency = nb::none(), gradient = nb::none();
  if (!result.Aborted)
  {
    saliency = AdoptFloats(std::move(result.Saliency), outVoxels, 1);
    if (result.Gradient)
    {
      gradient = AdoptFloats(std::move(result.Gradient), outVoxels, 3);
    }
  }
  return nb::make_tuple(saliency, gradient, result.SaliencyMaximum, result.ScaleMaximum,
    result.NumberOfNonFiniteVoxels, result.Aborted);
}

nb::tuple SaliencyOpacity(ReadOnlyArray scalars, int offset, int stride, std::array<int, 6> extent,
  ReadOnlyArray saliency, int saliencyOffset, int saliencyStride, std::array<int, 6> saliencyExtent,
  std::array<int, 6> outExtent, Nodes opacityNodes, bool clamping, bool logScale, int mode,
  double threshold, double gain, int threads, nb::object progress)
{
  const std::array<double, 3> unit = { 1.0, 1.0, 1.0 };
  const obscurance::ImageView volume = ViewOf(scalars, offset, stride, extent, unit, "scalars");
  const obscurance::ImageView saliencyView =
    ViewOf(saliency, saliencyOffset, saliencyStride, saliencyExtent, unit, "saliency values");
  const obscurance::PiecewiseFunction opacity = FunctionOf(opacityNodes, clamping, logScale);
  obscurance::SaliencyOpacityOptions options;
  options.Mode = mode;
  options.Threshold = threshold;
  options.Gain = gain;
  options.Opacity = &opacity;
  bool interrupted = false;
  options.Progress = ProgressOf(progress, interrupted);
  obscurance::SaliencyOpacityResult result =
    Run<obscurance::SaliencyOpacityResult>(threads, interrupted,
      [&] {
        return obscurance::ComputeSaliencyOpacity(volume, saliencyView, outExtent.data(), options);
      });
  nb::object modulated = nb::none();
  if (!result.Aborted)
  {
    modulated = AdoptFloats(std::move(result.ModulatedOpacity),
      static_cast<std::size_t>(obscurance::NumberOfVoxels(outExtent.data())), 1);
  }
  return nb::make_tuple(modulated, result.Aborted);
}

nb::tuple ViewpointSaliency(ReadOnlyArray scalars, int offset, int stride,
  std::array<int, 6> extent, std::array<double, 3> spacing, ReadOnlyArray saliency,
  int saliencyOffset, int saliencyStride, Nodes opacityNodes, bool clamping, bool logScale,
  int viewpoints, double areaOpacityThreshold, int threads, nb::object progress)
{
  const obscurance::ImageView volume = ViewOf(scalars, offset, stride, extent, spacing, "scalars");
  const obscurance::ImageView saliencyView =
    ViewOf(saliency, saliencyOffset, saliencyStride, extent, spacing, "saliency values");
  const obscurance::PiecewiseFunction opacity = FunctionOf(opacityNodes, clamping, logScale);
  obscurance::ViewpointSaliencyOptions options;
  options.NumberOfViewpoints = viewpoints;
  options.AreaOpacityThreshold = areaOpacityThreshold;
  options.Opacity = &opacity;
  bool interrupted = false;
  options.Progress = ProgressOf(progress, interrupted);
  const obscurance::ViewpointSaliencyResult result =
    Run<obscurance::ViewpointSaliencyResult>(threads, interrupted,
      [&] { return obscurance::ComputeViewpointSaliency(volume, saliencyView, options); });
  if (result.Aborted)
  {
    return nb::make_tuple(nb::none(), true);
  }
  nb::dict columns;
  columns["ViewpointDirection"] = Doubles(result.Directions, 3);
  columns["Saliency"] = Doubles(result.Saliency, 1);
  columns["VoxelSaliency"] = Doubles(result.VoxelSaliency, 1);
  columns["ProjectedArea"] = Doubles(result.ProjectedArea, 1);
  columns["SaliencyPerUnitArea"] = Doubles(result.SaliencyPerUnitArea, 1);
  columns["MostSalientView"] = nb::int_(result.MostSalientView);
  columns["LeastSalientView"] = nb::int_(result.LeastSalientView);
  columns["MostSalientPerUnitAreaView"] = nb::int_(result.MostSalientPerUnitAreaView);
  return nb::make_tuple(columns, false);
}
std::string CheckSaliency(std::array<int, 6> extent, std::array<double, 3> spacing,
  std::array<int, 6> outExtent, std::optional<std::array<int, 6>> wholeExtent, int radius,
  int weightFunction, bool scaleToUnitRange, double scaleMaximum)
{
  obscurance::SaliencyOptions options;
  options.NeighborhoodRadius = radius;
  options.WeightFunction = weightFunction;
  options.ScaleToUnitRange = scaleToUnitRange;
  options.ScaleMaximum = scaleMaximum;
  options.WholeExtent = wholeExtent ? wholeExtent->data() : nullptr;
  return obscurance::CheckSaliencyRequest(extent.data(), spacing.data(), outExtent.data(), options);
}

std::string CheckSaliencyOpacity(std::array<int, 6> extent, std::array<int, 6> saliencyExtent,
  std::array<int, 6> outExtent, bool hasOpacity, int mode)
{
  const obscurance::PiecewiseFunction none;
  obscurance::SaliencyOpacityOptions options;
  options.Opacity = hasOpacity ? &none : nullptr;
  options.Mode = mode;
  return obscurance::CheckSaliencyOpacityRequest(
    extent.data(), saliencyExtent.data(), outExtent.data(), options);
}

std::string CheckViewpointSaliency(std::array<int, 6> extent, std::array<int, 6> saliencyExtent,
  std::array<double, 3> spacing, bool hasOpacity, int viewpoints, double areaOpacityThreshold)
{
  const obscurance::PiecewiseFunction none;
  obscurance::ViewpointSaliencyOptions options;
  options.Opacity = hasOpacity ? &none : nullptr;
  options.NumberOfViewpoints = viewpoints;
  options.AreaOpacityThreshold = areaOpacityThreshold;
  return obscurance::CheckViewpointSaliencyRequest(
    extent.data(), saliencyExtent.data(), spacing.data(), options);
}
} // namespace

void BindSaliency(nb::module_& m)
{
  m.def("saliency", &Saliency, nb::arg("obscurance"), nb::arg("offset"), nb::arg("stride"),
    nb::arg("extent"), nb::arg("spacing"), nb::arg("out_extent"), nb::arg("whole_extent").none(),
    nb::arg("radius"), nb::arg("weight_function"), nb::arg("normalize_gradient"),
    nb::arg("scale_to_unit_range"), nb::arg("scale_maximum"), nb::arg("output_gradient"),
    nb::arg("luminance"), nb::arg("threads"), nb::arg("progress").none());
  m.def("saliency_opacity", &SaliencyOpacity, nb::arg("scalars"), nb::arg("offset"),
    nb::arg("stride"), nb::arg("extent"), nb::arg("saliency"), nb::arg("saliency_offset"),
    nb::arg("saliency_stride"), nb::arg("saliency_extent"), nb::arg("out_extent"),
    nb::arg("opacity_nodes"), nb::arg("clamping"), nb::arg("log_scale"), nb::arg("mode"),
    nb::arg("threshold"), nb::arg("gain"), nb::arg("threads"), nb::arg("progress").none());
  m.def("viewpoint_saliency", &ViewpointSaliency, nb::arg("scalars"), nb::arg("offset"),
    nb::arg("stride"), nb::arg("extent"), nb::arg("spacing"), nb::arg("saliency"),
    nb::arg("saliency_offset"), nb::arg("saliency_stride"), nb::arg("opacity_nodes"),
    nb::arg("clamping"), nb::arg("log_scale"), nb::arg("viewpoints"),
    nb::arg("area_opacity_threshold"), nb::arg("threads"), nb::arg("progress").none());
  // The requests' checks alone (the VTK classes report them before the arrays' problems).
  m.def("check_saliency", &CheckSaliency, nb::arg("extent"), nb::arg("spacing"),
    nb::arg("out_extent"), nb::arg("whole_extent").none(), nb::arg("radius"),
    nb::arg("weight_function"), nb::arg("scale_to_unit_range"), nb::arg("scale_maximum"));
  m.def("check_saliency_opacity", &CheckSaliencyOpacity, nb::arg("extent"),
    nb::arg("saliency_extent"), nb::arg("out_extent"), nb::arg("has_opacity"), nb::arg("mode"));
  m.def("check_viewpoint_saliency", &CheckViewpointSaliency, nb::arg("extent"),
    nb::arg("saliency_extent"), nb::arg("spacing"), nb::arg("has_opacity"), nb::arg("viewpoints"),
    nb::arg("area_opacity_threshold"));
  m.def("modulate_opacity", &obscurance::ModulateOpacity, nb::arg("opacity"), nb::arg("saliency"),
    nb::arg("mode"), nb::arg("threshold"), nb::arg("gain"));
  m.def(
    "saliency_normalization",
    [](int radius, int weightFunction, std::array<double, 3> spacing)
    {
      std::array<double, 3> normalization{};
      if (!obscurance::ComputeSaliencyNormalization(
            radius, weightFunction, spacing.data(), normalization.data()))
      {
        throw nb::value_error("the radius must be 1 or 2 and the spacing positive and finite");
      }
      return normalization;
    },
    nb::arg("radius"), nb::arg("weight_function"), nb::arg("spacing"));
  m.def("saliency_weight_function_name", &obscurance::SaliencyWeightFunctionName);
  m.attr("SALIENCY_ARRAY_NAME") = obscurance::SaliencyArrayName;
  m.attr("OBSCURANCE_GRADIENT_ARRAY_NAME") = obscurance::ObscuranceGradientArrayName;
  m.attr("SALIENCY_MAXIMUM_ARRAY_NAME") = obscurance::SaliencyMaximumArrayName;
  m.attr("MODULATED_OPACITY_ARRAY_NAME") = obscurance::ModulatedOpacityArrayName;
  m.attr("DEFAULT_SALIENCY_RADIUS") = obscurance::DefaultSaliencyRadius;
  m.attr("DEFAULT_NUMBER_OF_VIEWPOINTS") = obscurance::DefaultNumberOfViewpoints;
}
