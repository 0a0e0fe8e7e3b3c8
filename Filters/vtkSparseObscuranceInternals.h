// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkSparseObscuranceInternals.h
 * @brief  vtkSparseImageObscurance's state: the active voxels collected slab by slab, and
 *         the sweep of every direction pair over them.
 *
 * Private to Obscurance::Filters, included by vtkSparseImageObscurance.cxx only.
 */
#ifndef vtkSparseObscuranceInternals_h
#define vtkSparseObscuranceInternals_h

#include "vtkSparseImageObscurance.h"

#include "ObscuranceAccumulators.h"   // ObscuranceScaleFor
#include "ObscuranceDensitySources.h" // UsesLookupTable
#include "ObscuranceLineGeometry.h"
#include "ObscuranceLineSweep.h" // IsNaN
#include "ObscuranceOcclusionTables.h"
#include "vtkSparseObscuranceSweep.h"

#include "vtkPiecewiseFunction.h"
#include "vtkSMPTools.h"
#include "vtkType.h"

#include "obscurance/Vector3.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

/// (Named, not in the anonymous namespace: vtkInternals holds two.)
/// A malloc'd buffer that can grow in place (realloc) and be handed to a VTK array.
class vtkSparseObscuranceRawBuffer
{
public:
  vtkSparseObscuranceRawBuffer() = default;
  vtkSparseObscuranceRawBuffer(const vtkSparseObscuranceRawBuffer&) = delete;
  vtkSparseObscuranceRawBuffer& operator=(const vtkSparseObscuranceRawBuffer&) = delete;
  ~vtkSparseObscuranceRawBuffer() { std::free(this->Data); }

  bool Resize(std::size_t bytes)
  {
    if (bytes == 0)
    {
      this->Reset();
      return true;
    }
    void* data = std::realloc(this->Data, bytes);
    if (!data)
    {
      return false;
    }
    this->Data = data;
    this->Bytes = bytes;
    return true;
  }
  void Reset()
  {
    std::free(this->Data);
    this->Data = nullptr;
    this->Bytes = 0;
  }
  /// Gives up ownership (the caller frees with free()).
  void* Release()
  {
    void* data = this->Data;
    this->Data = nullptr;
    this->Bytes = 0;
    return data;
  }
  template <typename T>
  T* As() const
  {
    return static_cast<T*>(this->Data);
  }
  std::size_t Size() const { return this->Bytes; }

private:
  void* Data = nullptr;
  std::size_t Bytes = 0;
};

class vtkSparseImageObscurance::vtkInternals
{
public:
  // Active voxels collected so far (across the slabs of one streamed execution).
  vtkSparseObscuranceRawBuffer Index;   // int ijk, 3 per voxel
  vtkSparseObscuranceRawBuffer Density; // DensityType, one per voxel
  int DensityType = VTK_VOID;
  int ScalarType = VTK_VOID;
  vtkIdType Count = 0;

  // Streaming state (not part of the filter's MTime).
  int CurrentSlab = 0;
  int NumberOfSlabs = 1;

  // Geometry of the input of the last (or current) execution.
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  bool HasResult = false;

  vtkTypeInt64 Bytes = 0; // held now by the buffers above and the ones of the sweep
  vtkTypeInt64 Peak = 0;

  void Account(vtkTypeInt64 delta)
  {
    this->Bytes += delta;
    this->Peak = std::max(this->Peak, this->Bytes);
  }

  void Clear()
  {
    this->Index.Reset();
    this->Density.Reset();
    this->Count = 0;
    this->DensityType = VTK_VOID;
    this->ScalarType = VTK_VOID;
    this->Bytes = 0;
  }

  /// Appends the active voxels of `slab` (within the input's data `extent`).
  template <typename T>
  bool Collect(const T* scalars, int stride, const int extent[6], const int slab[6],
    double threshold, vtkPiecewiseFunction* opacity)
  {
    // Opacity of 8/16-bit values through a table; wider types evaluate the function.
    std::vector<float> table;
    long tableLowest = 0;
    if constexpr (UsesLookupTable<T>())
    {
      tableLowest = static_cast<long>(std::numeric_limits<T>::lowest());
      const long count = static_cast<long>(std::numeric_limits<T>::max()) - tableLowest + 1;
      for (long v = 0; opacity && v < count; ++v)
      {
        const double value = static_cast<double>(v + tableLowest);
        table.push_back(static_cast<float>(opacity->GetValue(value)));
      }
    }
    const float* opacities = table.data();
    // Only called in Opacity mode; GetValue only reads the nodes (VTK 9.1), threads may share.
    auto densityOf = [&](T value) -> float
    {
      if constexpr (UsesLookupTable<T>())
      {
        return opacities[static_cast<long>(value) - tableLowest];
      }
      return IsNaN(value) ? std::numeric_limits<float>::quiet_NaN()
                          : static_cast<float>(opacity->GetValue(static_cast<double>(value)));
    };

    const vtkIdType rowStride = extent[1] - extent[0] + 1;
    const vtkIdType sliceStride = rowStride * (extent[3] - extent[2] + 1);
    const int slices = slab[5] - slab[4] + 1;
    auto voxelOf = [&](int x, int y, int z)
    { return (x - extent[0]) + (y - extent[2]) * rowStride + (z - extent[4]) * sliceStride; };

    // Count per row, then fill the rows that have active voxels (few, in a sparse volume),
    // each at its place: the order is the voxel order.
    const int width = slab[1] - slab[0] + 1;
    const int rows = slab[3] - slab[2] + 1;
    std::vector<std::uint32_t> perRow(static_cast<std::size_t>(slices) * rows, 0);
    auto countRows = [&](auto isActive)
    {
      vtkSMPTools::For(0, slices,
        [&](vtkIdType s0, vtkIdType s1)
        {
          for (vtkIdType s = s0; s < s1; ++s)
          {
            for (int y = 0; y < rows; ++y)
            {
              const int z = slab[4] + static_cast<int>(s);
              const T* row = scalars + voxelOf(slab[0], slab[2] + y, z) * stride;
              std::uint32_t count = 0;
              if (stride == 1)
              {
                for (int x = 0; x < width; ++x)
                {
                  count += isActive(row[x]) ? 1 : 0;
                }
              }
              else
              {
                for (int x = 0; x < width; ++x)
                {
                  count += isActive(row[x * stride]) ? 1 : 0;
                }
              }
              perRow[s * rows + y] = count;
            }
          }
        });
    };
    const IntensityTest<T> intensity(threshold);
    if (opacity)
    {
      countRows([&](T value) { return densityOf(value) > threshold; });
    }
    else if (!intensity.None)
    {
      countRows(intensity);
    }
    std::vector<vtkIdType> rowStart(perRow.size() + 1, 0);
    for (std::size_t r = 0; r < perRow.size(); ++r)
    {
      rowStart[r + 1] = rowStart[r] + perRow[r];
    }
    const vtkIdType added = rowStart.back();
    if (this->Count + added > static_cast<vtkIdType>(std::numeric_limits<std::uint32_t>::max()))
    {
      return false;
    }
    const std::size_t densitySize = opacity ? sizeof(float) : sizeof(T);
    const vtkIdType total = this->Count + added;
    const vtkTypeInt64 before =
      static_cast<vtkTypeInt64>(this->Index.Size() + this->Density.Size());
    if (added > 0 &&
      (!this->Index.Resize(static_cast<std::size_t>(total) * 3 * sizeof(int)) ||
        !this->Density.Resize(static_cast<std::size_t>(total) * densitySize)))
    {
      return false;
    }
    this->Account(static_cast<vtkTypeInt64>(this->Index.Size() + this->Density.Size()) - before);
    int* index = this->Index.As<int>() + 3 * this->Count;
    unsigned char* density = this->Density.As<unsigned char>() + this->Count * densitySize;
    vtkSMPTools::For(0, slices,
      [&](vtkIdType s0, vtkIdType s1)
      {
        for (vtkIdType s = s0; s < s1; ++s)
        {
          const int z = slab[4] + static_cast<int>(s);
          for (int y = 0; y < rows; ++y)
          {
            if (perRow[s * rows + y] == 0)
            {
              continue;
            }
            vtkIdType at = rowStart[s * rows + y];
            const T* row = scalars + voxelOf(slab[0], slab[2] + y, z) * stride;
            for (int x = 0; x < width; ++x)
            {
              const T value = row[x * stride];
              if (opacity)
              {
                const float d = densityOf(value);
                if (!(d > threshold))
                {
                  continue;
                }
                std::memcpy(density + at * sizeof(float), &d, sizeof(float));
              }
              else
              {
                if (!intensity(value))
                {
                  continue;
                }
                std::memcpy(density + at * sizeof(T), &value, sizeof(T));
              }
              index[3 * at] = slab[0] + x;
              index[3 * at + 1] = slab[2] + y;
              index[3 * at + 2] = z;
              ++at;
            }
          }
        }
      });
    this->Count = total;
    return true;
  }

  /**
   * Every direction pair over the collected voxels; `sums` gets the fixed-point sums.
   * Returns false when aborted.
   */
  template <typename D>
  bool Sweep(vtkSparseImageObscurance* filter, const std::vector<obscurance::Vector3>& directions,
    double dmax, int function, std::uint32_t* sums, LineEntry* entries)
  {
    ActiveSet<D> set{ this->Count, this->Index.As<int>(), this->Density.As<D>(), sums };
    const obscurance::Vector3 spacing(this->Spacing[0], this->Spacing[1], this->Spacing[2]);
    const int* whole = this->WholeExtent;
    ObscuranceLineGeometry line;
    RhoTable rho;
    const std::size_t pairs = directions.size() / 2;
    const float scale = static_cast<float>(ObscuranceScaleFor(directions.size()));
    vtkTypeInt64 pairBytes = 0;
    for (std::size_t d = 0; d < pairs; ++d)
    {
      const obscurance::Vector3 u = directions[2 * d];
      const int m = ObscuranceLineGeometry::MajorAxis(u / spacing);
      line.Build(u, spacing, whole[2 * m], whole[2 * m + 1]);
      const int a = line.Minor[0], b = line.Minor[1];
      const double stepsLimit = std::floor(dmax / this->Spacing[m]);
      const int maxSteps =
        static_cast<int>(std::min<double>(stepsLimit, whole[2 * m + 1] - whole[2 * m]));
      rho.Build(line, this->Spacing, dmax, function, maxSteps, 1.0); // only rho is read

      PairSweep<D> sweep;
      sweep.Set = &set;
      sweep.Line = &line;
      sweep.Rho = &rho;
      for (int j = 0; j < 3; ++j)
      {
        sweep.Lo[j] = whole[2 * j];
      }
      sweep.KeyALo = whole[2 * a] - line.MaxOffset[0];
      sweep.KeyBLo = whole[2 * b] - line.MaxOffset[1];
      const vtkIdType keyBCount =
        static_cast<vtkIdType>(whole[2 * b + 1] - line.MinOffset[1]) - sweep.KeyBLo + 1;
      const vtkIdType keyACount =
        static_cast<vtkIdType>(whole[2 * a + 1] - line.MinOffset[0]) - sweep.KeyALo + 1;
      // Finer buckets make shorter sorts but scatter the entries over more write streams
      // (cache misses); about 32 active voxels a bucket balances both.  At least 1024.
      const vtkIdType bucketLimit = std::max<vtkIdType>(1024, this->Count / 32);
      while (sweep.KeyAShift < 31 &&
        keyBCount * (((keyACount - 1) >> sweep.KeyAShift) + 1) > bucketLimit)
      {
        ++sweep.KeyAShift;
      }
      sweep.KeyABlocks = ((keyACount - 1) >> sweep.KeyAShift) + 1;
      sweep.BucketCount = keyBCount * sweep.KeyABlocks;
      sweep.Scale = scale;
      sweep.Entries = entries;
      // Per-pair tables: a few entries per volume side.
      const vtkTypeInt64 bytes =
        static_cast<vtkTypeInt64>((2 * sweep.BucketCount + 1) * sizeof(std::uint32_t) +
          line.Offset[0].size() * 4 * sizeof(int) +
          (maxSteps + 2) * (2 * sizeof(int) + 4 * (sizeof(RhoTable::Entry) + sizeof(double))));
      this->Account(bytes - pairBytes);
      pairBytes = bytes;
      if (this->Count > 0)
      {
        sweep.Bucket();
        vtkSMPTools::For(0, sweep.BucketCount, sweep);
      }
      filter->UpdateProgress(static_cast<double>(d + 1) / pairs);
      if (filter->GetAbortExecute())
      {
        this->Account(-pairBytes);
        return false;
      }
    }
    this->Account(-pairBytes);
    return true;
  }
};

#endif
