// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceDensitySources.h
 * @brief  Where vtkImageObscurance reads a voxel's density and finds its colour.
 *
 * Private to Obscurance::Filters.  A density source is a small value type with `Type` (the
 * compared type), `operator()(voxel)` (the density of a voxel of the input extent) and
 * `Address(voxel)` (for prefetching).  Intensity compares the scalars in their own type;
 * Opacity compares floats, from a per-value table (8 and 16-bit inputs) or a per-voxel
 * array (wider types).  A colour index names the voxel's entry of the colour table the same
 * two ways.
 */
#ifndef ObscuranceDensitySources_h
#define ObscuranceDensitySources_h

#include "ObscuranceLineSweep.h" // IsNaN

#include <limits>
#include <type_traits>

// Internal linkage, like the rest of the kernel: these headers are included into one
// translation unit each, and the inliner then treats the kernel as that unit's own code.
namespace
{
// 8 and 16-bit integers index lookup tables; wider types get per-voxel arrays.
template <typename T>
constexpr bool UsesLookupTable()
{
  return std::is_integral<T>::value && sizeof(T) <= 2;
}

using ObscuranceLineSweep::IsNaN;

/// Density of a voxel: the input scalar itself.
template <typename T>
struct IntensityDensity
{
  using Type = T;
  const T* Scalars;
  int Stride;
  T operator()(std::int64_t voxel) const { return this->Scalars[voxel * this->Stride]; }
  const void* Address(std::int64_t voxel) const { return this->Scalars + voxel * this->Stride; }
};

/// Density of a voxel: a per-value opacity table (8/16-bit inputs).
template <typename T>
struct TableDensity
{
  using Type = float;
  const T* Scalars;
  int Stride;
  const float* Table; // indexed by value - lowest value of T
  float operator()(std::int64_t voxel) const
  {
    return this->Table[static_cast<long>(this->Scalars[voxel * this->Stride]) -
      static_cast<long>(std::numeric_limits<T>::lowest())];
  }
  const void* Address(std::int64_t voxel) const { return this->Scalars + voxel * this->Stride; }
};

/// Density of a voxel: a precomputed per-voxel float (opacity of wide types).
struct ArrayDensity
{
  using Type = float;
  const float* Values;
  float operator()(std::int64_t voxel) const { return this->Values[voxel]; }
  const void* Address(std::int64_t voxel) const { return this->Values + voxel; }
};

/// Where a voxel's colour is found: a per-value table (8/16-bit) or a per-voxel array.
template <typename T, bool ByValue = UsesLookupTable<T>()>
struct ColourIndex
{
  const T* Scalars;
  int Stride;
  std::int64_t operator()(std::int64_t voxel) const
  {
    return static_cast<std::int64_t>(this->Scalars[voxel * this->Stride]) -
      static_cast<std::int64_t>(std::numeric_limits<T>::lowest());
  }
};
template <typename T>
struct ColourIndex<T, false>
{
  const T* Scalars;
  int Stride;
  std::int64_t operator()(std::int64_t voxel) const { return voxel; }
};
} // namespace

#endif
