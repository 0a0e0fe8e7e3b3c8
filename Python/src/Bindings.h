// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// What the files of vtkobscurance._core share: the conversions between numpy and the core
// (Conversions.cxx) and the parts defined in files of their own (CoreModule.cxx calls them).
#ifndef vtkobscurance_Bindings_h
#define vtkobscurance_Bindings_h

#include "obscurance/Obscurance.h"
#include "obscurance/PiecewiseFunction.h"

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

/// A read-only C-contiguous array of any dtype, and opacity nodes (x, y, midpoint, sharpness).
using ReadOnlyArray = nanobind::ndarray<nanobind::ro, nanobind::c_contig, nanobind::device::cpu>;
using Nodes = nanobind::ndarray<const double, nanobind::shape<-1, 4>, nanobind::c_contig,
  nanobind::device::cpu>;

/// The core's type of a numpy dtype; TypeError for the others.
obscurance::ScalarType TypeOf(const nanobind::dlpack::dtype& dtype);

/// The view of component `offset` of flat `values` holding `stride` values per voxel of
/// `extent`; ValueError ("the <what> do not hold one tuple per voxel ...") otherwise.
obscurance::ImageView ViewOf(const ReadOnlyArray& values, int offset, int stride,
  const std::array<int, 6>& extent, const std::array<double, 3>& spacing, const char* what);

obscurance::PiecewiseFunction FunctionOf(const Nodes& nodes, bool clamping, bool logScale);

/// A numpy array that owns a buffer the core allocated (rows, or rows x columns).
nanobind::object AdoptFloats(obscurance::FloatBuffer buffer, std::size_t rows, std::size_t columns);
nanobind::object Doubles(const std::vector<double>& values, std::size_t columns);

/// The core's progress callback: Ctrl-C and the caller's `progress` (False stops), called on
/// the calling thread with the GIL taken; `interrupted` tells a Python error is pending.
/// Holds `progress` by reference (it must outlive the call; no Python object is copied
/// while the GIL is released).
std::function<bool(double)> ProgressOf(const nanobind::object& progress, bool& interrupted);

/// cube_phantom, concentric_spheres and VesselTree (BindPhantoms.cxx).
void BindPhantoms(nanobind::module_& m);

/// saliency, saliency_opacity, viewpoint_saliency and their checks (BindSaliency.cxx).
void BindSaliency(nanobind::module_& m);

#endif
