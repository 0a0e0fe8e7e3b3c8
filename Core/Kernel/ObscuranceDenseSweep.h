// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceDenseSweep.h
 * @brief  vtkImageObscurance's sweep of every direction pair, for the input's type and mode.
 *
 * Private to Obscurance::Filters.  Dispatcher picks the density and colour sources for the
 * scalar type and the density mode (tabulating opacities and colours where needed) and
 * SweepAll runs the PairSweep of every direction pair over the lines that meet the output
 * extent, adding to the accumulators; with VisibleVoxelsOnly and no colour, SweepVisibleAll
 * runs the VisibleSweep of the active voxels instead, where they are few enough.
 */
#ifndef ObscuranceDenseSweep_h
#define ObscuranceDenseSweep_h

#include "ObscuranceAccumulators.h"
#include "ObscuranceBundleLayout.h"
#include "ObscuranceBundleSweep.h"
#include "ObscuranceConstantLines.h"
#include "ObscuranceDensitySources.h"
#include "ObscuranceLineGeometry.h"
#include "ObscuranceLineSweep.h"
#include "ObscuranceVisibleSweep.h"
#include "ObscuranceVisibleVoxels.h"

#include "obscurance/Parallel.h"
#include "obscurance/PiecewiseFunction.h"
#include "obscurance/Settings.h"
#include "obscurance/Vector3.h"

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <type_traits>
#include <vector>

// Internal linkage, like the rest of the kernel: these headers are included into one
// translation unit each, and the inliner then treats the kernel as that unit's own code.
namespace
{
/// Runs all direction pairs for one density/colour source.
struct SweepSettings
{
  const std::vector<obscurance::Vector3>* Directions;
  double Spacing[3];
  double MaxDistance;
  int Function;
  int InExtent[6];
  int OutExtent[6];
  const float* ColourTable;
  const double* Ambient;
  std::uint32_t* Obscurance;
  std::int32_t* Spectral;
  double ObscuranceScale;
  double SpectralScale;
  const ConstantLines<std::uint8_t>* Visible = nullptr; // null: every voxel is computed
  /// Told the fraction done after each direction pair; returning false aborts.
  const std::function<bool(double)>* Progress = nullptr;
};

/// The lines, tables and index offsets of the direction pair of u.
inline void PreparePair(
  DirectionPair& pair, const SweepSettings& s, const obscurance::Vector3& u, bool spectral)
{
  const obscurance::Vector3 spacing(s.Spacing[0], s.Spacing[1], s.Spacing[2]);
  const int m = ObscuranceLineGeometry::MajorAxis(u / spacing);
  pair.Line.Build(u, spacing, pair.In.Lo(m), pair.In.Hi(m));
  const ObscuranceLineGeometry& line = pair.Line;
  const int a = line.Minor[0];
  const int b = line.Minor[1];

  const double stepsLimit = std::floor(s.MaxDistance / s.Spacing[m]);
  const int maxSteps =
    static_cast<int>(std::min<double>(stepsLimit, pair.In.Hi(m) - pair.In.Lo(m)));
  pair.Rho.Build(line, s.Spacing, s.MaxDistance, s.Function, maxSteps, s.ObscuranceScale);
  pair.Matrix.Build(pair.Rho, line, pair.In.Hi(m) - pair.In.Lo(m) + 1, spectral);

  pair.InDelta.resize(pair.In.Hi(m) - pair.In.Lo(m) + 1);
  for (int t = pair.In.Lo(m); t <= pair.In.Hi(m); ++t)
  {
    pair.InDelta[t - pair.In.Lo(m)] = (t - pair.In.Lo(m)) * pair.In.Stride[m] +
      static_cast<std::int64_t>(line.OffsetAt(0, t)) * pair.In.Stride[a] +
      static_cast<std::int64_t>(line.OffsetAt(1, t)) * pair.In.Stride[b];
  }
  pair.OutDelta.resize(pair.Out.Hi(m) - pair.Out.Lo(m) + 1);
  for (int t = pair.Out.Lo(m); t <= pair.Out.Hi(m); ++t)
  {
    pair.OutDelta[t - pair.Out.Lo(m)] = (t - pair.Out.Lo(m)) * pair.Out.Stride[m] +
      static_cast<std::int64_t>(line.OffsetAt(0, t)) * pair.Out.Stride[a] +
      static_cast<std::int64_t>(line.OffsetAt(1, t)) * pair.Out.Stride[b];
  }
}

template <bool SpectralOn, bool ColourByDensity, typename Density, typename Colours>
bool SweepAll(const SweepSettings& s, Density density, Colours colours)
{
  const auto& directions = *s.Directions;
  const std::size_t pairs = directions.size() / 2;
  DirectionPair pair;
  pair.In.Set(s.InExtent);
  pair.Out.Set(s.OutExtent);
  ConstantLines<typename Density::Type> constant;
  constant.Build(pair.In, density);
  for (std::size_t d = 0; d < pairs; ++d)
  {
    PreparePair(pair, s, directions[2 * d], SpectralOn);
    const ObscuranceLineGeometry& line = pair.Line;
    const int m = line.Major;
    const int a = line.Minor[0];
    const int b = line.Minor[1];

    // Keys of the lines that meet the output extent.
    int minA, maxA, minB, maxB;
    line.OffsetRange(0, pair.Out.Lo(m), pair.Out.Hi(m), minA, maxA);
    line.OffsetRange(1, pair.Out.Lo(m), pair.Out.Hi(m), minB, maxB);

    PairSweep<Density, Colours, SpectralOn, ColourByDensity> sweep;
    sweep.Pair = &pair;
    sweep.GetDensity = density;
    sweep.GetColour = colours;
    sweep.ColourTable = s.ColourTable;
    for (int c = 0; c < 3; ++c)
    {
      sweep.AmbientF[c] = static_cast<float>(s.Ambient[c]);
    }
    sweep.Obscurance = s.Obscurance;
    sweep.Spectral = s.Spectral;
    sweep.ObscuranceScale = s.ObscuranceScale;
    sweep.SpectralScale = s.SpectralScale;
    sweep.KeyRange[0] = pair.Out.Lo(a) - maxA;
    sweep.KeyRange[1] = pair.Out.Hi(a) - minA;
    sweep.Constant = &constant;
    sweep.Visible = s.Visible;
    if (m == 0)
    {
      sweep.ColourLineStride = 3 * static_cast<std::size_t>(pair.In.Hi(m) - pair.In.Lo(m) + 1);
      sweep.ColourRowStride = 3;
    }
    sweep.Common = constant.GetCommonValue();
    // Runs of equal voxels as stack entries pay where they are long: 4 voxels on average.
    sweep.ByRuns = constant.GetEqualNeighbours() >= 0.75;
    obscurance::ParallelFor(pair.Out.Lo(b) - maxB, pair.Out.Hi(b) - minB + 1, sweep);

    if (s.Progress && *s.Progress && !(*s.Progress)(static_cast<double>(d + 1) / pairs))
    {
      return false;
    }
  }
  return true;
}

/**
 * Runs every direction pair over the active voxels only (VisibleVoxelsOnly without colour,
 * ObscuranceVisibleSweep.h): `visible` marks the seen voxels, `active` those and the ones
 * that can occlude them.
 */
template <typename Density>
bool SweepVisibleAll(const SweepSettings& s, Density density,
  const ConstantLines<std::uint8_t>& visible, const ConstantLines<std::uint8_t>& active)
{
  const auto& directions = *s.Directions;
  const std::size_t pairs = directions.size() / 2;
  DirectionPair pair;
  pair.In.Set(s.InExtent);
  pair.Out.Set(s.OutExtent);
  for (std::size_t d = 0; d < pairs; ++d)
  {
    PreparePair(pair, s, directions[2 * d], false);
    const ObscuranceLineGeometry& line = pair.Line;
    const int a = line.Minor[0], b = line.Minor[1];
    const int reach = pair.Rho.GetMaxSteps();
    std::size_t capacity = 1;
    while (capacity < static_cast<std::size_t>(reach) + 1)
    {
      capacity *= 2;
    }
    const int keyA0 = pair.In.Lo(a) - line.MaxOffset[0];
    const int keyA1 = pair.In.Hi(a) - line.MinOffset[0];
    const int keyB0 = pair.In.Lo(b) - line.MaxOffset[1];
    const int keyB1 = pair.In.Hi(b) - line.MinOffset[1];
    // Sheets of at most 4 MiB of stacks per thread (whole rows unless dmax is very long).
    using Entry = WaitingVoxel<typename Density::Type>;
    const int chunkLines = static_cast<int>(
      std::max<std::size_t>(64, (std::size_t(4) << 20) / (capacity * sizeof(Entry))));
    const int chunks = (keyA1 - keyA0 + chunkLines) / chunkLines;
    const std::int64_t items = static_cast<std::int64_t>(keyB1 - keyB0 + 1) * chunks;
    auto run = [&](auto deficits)
    {
      VisibleSweep<Density, decltype(deficits)> sweep;
      sweep.Pair = &pair;
      sweep.GetDensity = density;
      sweep.Deficit = deficits;
      sweep.Active = &active;
      sweep.Visible = &visible;
      sweep.Obscurance = s.Obscurance;
      sweep.Reach = reach;
      sweep.Capacity = capacity;
      sweep.KeyA0 = keyA0;
      sweep.KeyA1 = keyA1;
      sweep.ChunkLines = chunkLines;
      sweep.Chunks = chunks;
      sweep.KeyB0 = keyB0;
      obscurance::ParallelFor(0, items, sweep);
    };
    if (pair.Matrix.GetSize() > 0)
    {
      run(MatrixDeficits{
        pair.Matrix.GetDeficit(), static_cast<std::size_t>(pair.Matrix.GetSize()) });
    }
    else
    {
      run(TableDeficits{ &pair.Rho, line.Offset[0].data(), line.Offset[1].data() });
    }
    if (s.Progress && *s.Progress && !(*s.Progress)(static_cast<double>(d + 1) / pairs))
    {
      return false;
    }
  }
  return true;
}

/// Picks density and colour sources for the scalar type and mode, then sweeps.
struct Dispatcher
{
  SweepSettings Settings;
  int Mode;
  const obscurance::PiecewiseFunction* Opacity;
  /// The colour of a scalar (RGB); null: no spectral obscurance.
  const std::function<void(double, double*)>* Colour;
  int Stride;
  std::vector<float> OpacityValues; // per voxel or per value
  std::vector<float> ColourValues;  // RGB per voxel or per value
  std::int64_t NaNCount = 0;

  bool VisibleOnly = false;
  double DataRange[2] = { 0.0, 0.0 }; // of the input scalars, for the visible voxels' margin
  ConstantLines<std::uint8_t> Visible;

  template <typename T>
  bool Run(const T* scalars, std::int64_t voxels)
  {
    this->CountNaN(scalars, voxels);
    this->Settings.Visible = nullptr;
    if (this->VisibleOnly && this->Colour)
    {
      SweepBox box;
      box.Set(this->Settings.InExtent);
      FindVisibleVoxels(box, scalars, this->Stride, this->Opacity, this->DataRange, this->Visible);
      this->Settings.Visible = &this->Visible;
    }
    bool completed;
    if (this->Colour)
    {
      this->BuildColours(scalars, voxels);
      this->Settings.ColourTable = this->ColourValues.data();
      this->Settings.SpectralScale = SpectralScaleFor(
        this->ColourValues, this->Settings.Ambient, this->Settings.Directions->size());
      completed = this->RunWithColours<true>(scalars, voxels);
    }
    else
    {
      completed = this->RunWithColours<false>(scalars, voxels);
    }
    if (completed && this->VisibleOnly && this->Colour)
    {
      this->ClearInvisible(); // the sweep without colour writes only the seen voxels
    }
    return completed;
  }

private:
  /// Invisible output voxels get no deficit (obscurance 1, the ambient colour), whatever the
  /// lines swept through them for their visible neighbours left there.
  void ClearInvisible()
  {
    const int* in = this->Settings.InExtent;
    const int* out = this->Settings.OutExtent;
    const int nx = out[1] - out[0] + 1, ny = out[3] - out[2] + 1;
    std::uint32_t* sums = this->Settings.Obscurance;
    std::int32_t* colours = this->Settings.Spectral;
    const ConstantLines<std::uint8_t>& visible = this->Visible;
    obscurance::ParallelFor(0, out[5] - out[4] + 1,
      [&](std::int64_t z0, std::int64_t z1)
      {
        for (std::int64_t z = z0; z < z1; ++z)
        {
          for (int y = 0; y < ny; ++y)
          {
            const std::int64_t row = (z * ny + y) * static_cast<std::int64_t>(nx);
            for (int x = 0; x < nx; ++x)
            {
              if (!visible.IsSet(
                    x + out[0] - in[0], y + out[2] - in[2], static_cast<int>(z) + out[4] - in[4]))
              {
                sums[row + x] = 0;
                if (colours)
                {
                  std::fill(colours + 3 * (row + x), colours + 3 * (row + x) + 3, 0);
                }
              }
            }
          }
        }
      });
  }

  /// Every voxel's sweep, or with VisibleVoxelsOnly and no colour only the active voxels'.
  template <bool SpectralOn, bool ColourByDensity, typename T, typename Density, typename Colours>
  bool Sweep(const T* scalars, Density density, Colours colours)
  {
    if constexpr (!SpectralOn)
    {
      if (this->VisibleOnly)
      {
        return this->SweepVisible<ColourByDensity>(scalars, density, colours);
      }
    }
    return SweepAll<SpectralOn, ColourByDensity>(this->Settings, density, colours);
  }

  /// Above this fraction of active voxels the sweep of every line costs less: a step of the
  /// active voxels' sweep costs about three times what a voxel of a line costs it.
  static constexpr double MaxActiveFraction = 1.0 / 3.0;

  /// The fraction of a sample of the voxels that are active (queries or denser than `floor`).
  template <typename Density, typename D>
  double ActiveFraction(const Density& density, D floor) const
  {
    const int* in = this->Settings.InExtent;
    const int* out = this->Settings.OutExtent;
    SweepBox box;
    box.Set(in);
    const std::int64_t voxels = box.Stride[2] * (in[5] - in[4] + 1);
    const std::int64_t samples = std::min<std::int64_t>(voxels, 1 << 16);
    std::int64_t active = 0;
    for (std::int64_t s = 0; s < samples; ++s)
    {
      const std::int64_t i = s * (voxels / samples);
      const int x = static_cast<int>(i % box.Stride[1]);
      const int y = static_cast<int>((i / box.Stride[1]) % (in[3] - in[2] + 1));
      const int z = static_cast<int>(i / box.Stride[2]);
      const bool inOut = x + in[0] >= out[0] && x + in[0] <= out[1] && y + in[2] >= out[2] &&
        y + in[2] <= out[3] && z + in[4] >= out[4] && z + in[4] <= out[5];
      const D value = density(i);
      active += value > floor || (inOut && this->Visible.IsSet(x, y, z) && !IsNaN(value));
    }
    return samples > 0 ? static_cast<double>(active) / static_cast<double>(samples) : 0.0;
  }

  /**
   * The queries are the seen voxels of the output extent that are not NaN; a voxel can
   * occlude one only if it is denser than the least dense query.  Marks both (`active`) and
   * sweeps them alone.
   */
  template <bool ColourByDensity, typename T, typename Density, typename Colours>
  bool SweepVisible(const T* scalars, Density density, Colours colours)
  {
    using D = typename Density::Type;
    SweepBox box;
    box.Set(this->Settings.InExtent);
    const int* in = this->Settings.InExtent;
    const int* out = this->Settings.OutExtent;
    const int nx = in[1] - in[0] + 1, ny = in[3] - in[2] + 1;
    // The mask of seen voxels, and the least dense query on the way.
    struct Lowest
    {
      bool Any = false;
      D Value = D();
    };
    obscurance::ThreadLocal<Lowest> lowest;
    const int outX0 = out[0] - in[0], outX1 = out[1] - in[0];
    FindVisibleVoxels(box, scalars, this->Stride, this->Opacity, this->DataRange, this->Visible,
      [&](int y, int z, const std::uint8_t* bytes)
      {
        if (y + in[2] < out[2] || y + in[2] > out[3] || z + in[4] < out[4] || z + in[4] > out[5])
        {
          return;
        }
        Lowest& local = lowest.Local();
        const std::int64_t first = (static_cast<std::int64_t>(z) * ny + y) * nx;
        for (int x = outX0; x <= outX1; ++x)
        {
          if (bytes[x])
          {
            const D value = density(first + x);
            if (!IsNaN(value) && (!local.Any || value < local.Value))
            {
              local.Any = true;
              local.Value = value;
            }
          }
        }
      });
    const ConstantLines<std::uint8_t>& visible = this->Visible;
    Lowest least;
    lowest.ForEach(
      [&](const Lowest& local)
      {
        if (local.Any && (!least.Any || local.Value < least.Value))
        {
          least = local;
        }
      });
    if (!least.Any)
    {
      // Nothing is seen: every output stays at 1.
      return !(
        this->Settings.Progress && *this->Settings.Progress && !(*this->Settings.Progress)(1.0));
    }
    const D floor = least.Value;
    if (this->ActiveFraction(density, floor) > MaxActiveFraction)
    {
      this->Settings.Visible = &visible;
      const bool completed = SweepAll<false, ColourByDensity>(this->Settings, density, colours);
      if (completed)
      {
        this->ClearInvisible();
      }
      return completed;
    }
    ConstantLines<std::uint8_t> active;
    active.BuildFromRows(box,
      [&](int y, int z, std::uint8_t* bytes)
      {
        const std::uint64_t* row = visible.RowAlongX(y, z);
        const std::int64_t first = (static_cast<std::int64_t>(z) * ny + y) * nx;
        for (int x = 0; x < nx; ++x)
        {
          bytes[x] = density(first + x) > floor ? 1 : 0;
        }
        if (y + in[2] >= out[2] && y + in[2] <= out[3] && z + in[4] >= out[4] &&
          z + in[4] <= out[5])
        {
          // The queries; a NaN voxel occludes nothing and keeps obscurance 1.
          for (int x = outX0; x <= outX1; ++x)
          {
            if ((row[x >> 6] >> (x & 63)) & 1)
            {
              bytes[x] |= IsNaN(density(first + x)) ? 0 : 1;
            }
          }
        }
      });
    return SweepVisibleAll(this->Settings, density, visible, active);
  }

  template <bool SpectralOn, typename T>
  bool RunWithColours(const T* scalars, std::int64_t voxels)
  {
    const ColourIndex<T> colours{ scalars, this->Stride };
    if (this->Mode == obscurance::Intensity)
    {
      // An 8/16-bit intensity is its own colour-table index: no colour gather.
      return this->Sweep<SpectralOn, UsesLookupTable<T>()>(
        scalars, IntensityDensity<T>{ scalars, this->Stride }, colours);
    }
    this->BuildOpacities(scalars, voxels);
    if constexpr (UsesLookupTable<T>())
    {
      return this->Sweep<SpectralOn, false>(
        scalars, TableDensity<T>{ scalars, this->Stride, this->OpacityValues.data() }, colours);
    }
    else
    {
      return this->Sweep<SpectralOn, false>(
        scalars, ArrayDensity{ this->OpacityValues.data() }, colours);
    }
  }

  template <typename T>
  void CountNaN(const T* scalars, std::int64_t voxels)
  {
    if constexpr (std::is_integral<T>::value)
    {
      return;
    }
    std::atomic<std::int64_t> count(0);
    const int stride = this->Stride;
    obscurance::ParallelFor(0, voxels,
      [&](std::int64_t begin, std::int64_t end)
      {
        std::int64_t local = 0;
        for (std::int64_t i = begin; i < end; ++i)
        {
          local += IsNaN(scalars[i * stride]) ? 1 : 0;
        }
        count += local;
      });
    this->NaNCount = count;
  }

  /// Evaluates `value -> out[0..width)` for every value (8/16-bit) or every voxel.
  template <typename T, typename Evaluate>
  void Tabulate(
    const T* scalars, std::int64_t voxels, int width, std::vector<float>& out, Evaluate evaluate)
  {
    if constexpr (UsesLookupTable<T>())
    {
      const long lowest = static_cast<long>(std::numeric_limits<T>::lowest());
      const long count = static_cast<long>(std::numeric_limits<T>::max()) - lowest + 1;
      out.resize(static_cast<std::size_t>(count) * width);
      for (long v = 0; v < count; ++v)
      {
        evaluate(static_cast<double>(v + lowest), out.data() + v * width);
      }
      return;
    }
    out.resize(static_cast<std::size_t>(voxels) * width);
    const int stride = this->Stride;
    obscurance::ParallelFor(0, voxels,
      [&](std::int64_t begin, std::int64_t end)
      {
        for (std::int64_t i = begin; i < end; ++i)
        {
          evaluate(static_cast<double>(scalars[i * stride]), out.data() + i * width);
        }
      });
  }

  template <typename T>
  void BuildOpacities(const T* scalars, std::int64_t voxels)
  {
    // Evaluation only reads the nodes: the threads share the function.
    const obscurance::PiecewiseFunction* opacity = this->Opacity;
    this->Tabulate(scalars, voxels, 1, this->OpacityValues,
      [opacity](double value, float* out)
      {
        *out = std::isnan(value) ? std::numeric_limits<float>::quiet_NaN()
                                 : static_cast<float>(opacity->GetValue(value));
      });
  }

  template <typename T>
  void BuildColours(const T* scalars, std::int64_t voxels)
  {
    // The colour function must be safe to call from several threads at once.
    const std::function<void(double, double*)>& colour = *this->Colour;
    this->Tabulate(scalars, voxels, 3, this->ColourValues,
      [&colour](double value, float* out)
      {
        double c[3] = { 0, 0, 0 };
        if (!std::isnan(value))
        {
          colour(value, c);
        }
        for (int j = 0; j < 3; ++j)
        {
          out[j] = static_cast<float>(c[j]);
        }
      });
  }
};
} // namespace

#endif
