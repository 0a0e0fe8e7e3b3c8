// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkSparseObscuranceSweep.h
 * @brief  vtkSparseImageObscurance's kernel: the active voxels bucketed by line and swept.
 *
 * Private to Obscurance::Filters.  The line sweep is the paper's, shared with the dense
 * filter (ObscuranceLineSweep.h), and rho comes from the same RhoTable
 * (ObscuranceOcclusionTables.h) in double precision, so that both filters evaluate the
 * definition with the same operations.
 */
#ifndef vtkSparseObscuranceSweep_h
#define vtkSparseObscuranceSweep_h

#include "ObscuranceLineGeometry.h"
#include "ObscuranceLineSweep.h"
#include "ObscuranceOcclusionTables.h"

#include "vtkSMPThreadLocal.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <type_traits>
#include <vector>

// Internal linkage, like the dense filter's kernel (included into one translation unit).
namespace
{
/// Intensity activity test, value > threshold: in double for floating-point scalars (NaN
/// never passes), exactly in the scalar's own type for integers (v > t <=> v > floor(t)).
template <typename T, bool Integral = std::is_integral<T>::value>
struct IntensityTest
{
  explicit IntensityTest(double threshold)
    : Threshold(threshold)
  {
  }
  bool operator()(T value) const { return static_cast<double>(value) > this->Threshold; }
  double Threshold;
  bool None = false;
};

template <typename T>
struct IntensityTest<T, true>
{
  explicit IntensityTest(double threshold)
  {
    const double f = std::floor(threshold);
    this->All = f < static_cast<double>(std::numeric_limits<T>::lowest());
    this->None = !this->All && !(f < static_cast<double>(std::numeric_limits<T>::max()));
    this->Limit = this->All || this->None ? T() : static_cast<T>(f);
  }
  bool operator()(T value) const { return !this->None && (this->All || value > this->Limit); }
  T Limit;
  bool All = false;
  bool None = false;
};

/// An active voxel on a line: (line key along the first minor axis, position) and its id.
struct LineEntry
{
  std::uint64_t Key; // (key_a - lowest key_a) << 32 | (t - lowest t)
  std::uint32_t Id;
};

/// Per-thread buffers of the line sweeps.
template <typename D>
struct SweepBuffers
{
  std::vector<D> Value;
  std::vector<int> Position;
  std::vector<float> Deficit;
  ObscuranceLineSweep::Stack<D> Stack;
  void Reserve(std::size_t n)
  {
    if (this->Value.size() < n)
    {
      this->Value.resize(n);
      this->Position.resize(n);
      this->Deficit.resize(n);
    }
    this->Stack.Reserve(n);
  }
};

/// Everything the direction pairs share: the active set and the accumulators.
template <typename D>
struct ActiveSet
{
  vtkIdType Count;
  const int* Index;    // global ijk, 3 per voxel
  const D* Density;    // one per voxel
  std::uint32_t* Sums; // fixed-point sums of (1 - rho), one per voxel
};

/**
 * One direction pair.  Active voxels are bucketed by their line's key (counting sort on
 * key_b and the high bits of key_a, about 32 active voxels per bucket),
 * each bucket is sorted by (key_a, position), which lays out every line's active voxels
 * in line order, and every line is swept with the nearest-occluder stack in both
 * directions.
 * Lines with different keys share no voxel, so buckets run in parallel and never write the
 * same accumulator.
 */
template <typename D>
class PairSweep
{
public:
  const ActiveSet<D>* Set = nullptr;
  const ObscuranceLineGeometry* Line = nullptr;
  const RhoTable* Rho = nullptr;
  int Lo[3] = { 0, 0, 0 }; // lowest global index per axis
  int KeyALo = 0, KeyBLo = 0;
  int KeyAShift = 0;        // a bucket spans 2^KeyAShift keys along the first minor axis
  vtkIdType KeyABlocks = 1; // buckets per key_b
  vtkIdType BucketCount = 0;
  float Scale = 1.0f; // fixed-point units per unit of deficit
  LineEntry* Entries = nullptr;
  std::vector<std::uint32_t> BucketStart; // BucketCount + 1
  vtkSMPThreadLocal<SweepBuffers<D>> Buffers;

  /**
   * Counting sort of the active voxels into buckets of lines.  Serial on purpose: both
   * threads would update the same bucket cursors (neighbouring voxels lie on neighbouring
   * lines), and the cache-line traffic of atomic cursors cost more than the loop itself.
   */
  void Bucket()
  {
    const ObscuranceLineGeometry& line = *this->Line;
    const int m = line.Major, a = line.Minor[0], b = line.Minor[1];
    const int* index = this->Set->Index;
    const int* offsetB = line.Offset[1].data() - line.Lo;
    const int* offsetA = line.Offset[0].data() - line.Lo;
    const int keyALo = this->KeyALo, keyBLo = this->KeyBLo, shift = this->KeyAShift;
    const vtkIdType blocks = this->KeyABlocks;
    auto keyAOf = [&](const int* v) { return v[a] - offsetA[v[m]] - keyALo; };
    auto bucketOf = [&](const int* v, int keyA)
    { return static_cast<vtkIdType>(v[b] - offsetB[v[m]] - keyBLo) * blocks + (keyA >> shift); };
    std::vector<std::uint32_t>& start = this->BucketStart;
    start.assign(static_cast<std::size_t>(this->BucketCount) + 1, 0);
    const vtkIdType count = this->Set->Count;
    for (vtkIdType i = 0; i < count; ++i)
    {
      const int* v = index + 3 * i;
      ++start[bucketOf(v, keyAOf(v)) + 1];
    }
    for (vtkIdType k = 0; k < this->BucketCount; ++k)
    {
      start[k + 1] += start[k];
    }
    std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
    const int tLo = this->Lo[m];
    LineEntry* entries = this->Entries;
    for (vtkIdType i = 0; i < count; ++i)
    {
      const int* v = index + 3 * i;
      const int keyA = keyAOf(v);
      LineEntry& entry = entries[cursor[bucketOf(v, keyA)]++];
      entry.Key = static_cast<std::uint64_t>(static_cast<std::uint32_t>(keyA)) << 32 |
        static_cast<std::uint32_t>(v[m] - tLo);
      entry.Id = static_cast<std::uint32_t>(i);
    }
  }

  /// Sorts and sweeps the buckets [begin, end).
  void operator()(vtkIdType begin, vtkIdType end)
  {
    SweepBuffers<D>& buffers = this->Buffers.Local();
    for (vtkIdType k = begin; k < end; ++k)
    {
      LineEntry* first = this->Entries + this->BucketStart[k];
      LineEntry* last = this->Entries + this->BucketStart[k + 1];
      if (last - first < 2)
      {
        continue;
      }
      std::sort(first, last, [](const LineEntry& x, const LineEntry& y) { return x.Key < y.Key; });
      while (first != last)
      {
        const std::uint64_t keyA = first->Key >> 32;
        LineEntry* run = first + 1;
        while (run != last && (run->Key >> 32) == keyA)
        {
          ++run;
        }
        if (run - first > 1)
        {
          this->SweepLine(buffers, first, static_cast<int>(run - first));
        }
        first = run;
      }
    }
  }

private:
  /// What the line sweep reports on a line of active voxels: each voxel's deficit 1 - rho
  /// for its nearest occluder in each direction (positions are indices into the line's
  /// active voxels; the inactive voxels between them can occlude none of them).
  struct Occlusion
  {
    const int* Position; // major-axis index of each active voxel
    const int* OffsetA;  // by major-axis index
    const int* OffsetB;
    const RhoTable* Rho;
    float* Deficit;

    void Voxel(int at, int by) const
    {
      const int ta = this->Position[at], tb = this->Position[by];
      const double r =
        this->Rho->LookupRho(std::abs(tb - ta), std::abs(this->OffsetA[tb] - this->OffsetA[ta]),
          std::abs(this->OffsetB[tb] - this->OffsetB[ta]));
      if (r >= 0.0)
      {
        this->Deficit[at] += static_cast<float>(1.0 - r);
      }
    }
  };

  /// The paper's sweep of one line's n active voxels (in line order), both directions.
  void SweepLine(SweepBuffers<D>& buffers, const LineEntry* entries, int n)
  {
    buffers.Reserve(static_cast<std::size_t>(n));
    D* value = buffers.Value.data();
    int* position = buffers.Position.data();
    float* deficit = buffers.Deficit.data();
    const D* density = this->Set->Density;
    const int tLo = this->Lo[this->Line->Major];
    bool varies = false;
    for (int k = 0; k < n; ++k)
    {
      value[k] = density[entries[k].Id];
      position[k] = static_cast<int>(entries[k].Key & 0xFFFFFFFFu) + tLo;
      deficit[k] = 0.0f;
      varies = varies || !(value[k] == value[0]);
    }
    if (!varies)
    {
      return; // nothing occludes anything on a constant line
    }
    const ObscuranceLineGeometry& line = *this->Line;
    const Occlusion occlusion{ position, line.Offset[0].data() - line.Lo,
      line.Offset[1].data() - line.Lo, this->Rho, deficit };
    ObscuranceLineSweep::SweepVoxels(static_cast<const D*>(value), n, buffers.Stack, occlusion);
    std::uint32_t* sums = this->Set->Sums;
    for (int k = 0; k < n; ++k)
    {
      if (deficit[k] != 0.0f)
      {
        sums[entries[k].Id] += static_cast<std::uint32_t>(deficit[k] * this->Scale + 0.5f);
      }
    }
  }
};
} // namespace

#endif
