#include "vtkSparseImageObscurance.h"

#include "vtkObscuranceDirections.h"
#include "vtkObscuranceDistanceFunction.h"
#include "vtkObscuranceLineGeometry.h"
#include "vtkSparseObscuranceVDB.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkSparseImageObscurance);
vtkCxxSetObjectMacro(vtkSparseImageObscurance, OpacityTransferFunction, vtkPiecewiseFunction);

namespace
{
/// A malloc'd buffer that can grow in place (realloc) and be handed to a VTK array.
class RawBuffer
{
public:
  RawBuffer() = default;
  RawBuffer(const RawBuffer&) = delete;
  RawBuffer& operator=(const RawBuffer&) = delete;
  ~RawBuffer() { std::free(this->Data); }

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

template <typename T>
bool IsNaN(T value)
{
  return value != value; // false for integers
}

template <typename T>
constexpr bool UsesLookupTable()
{
  return std::is_integral<T>::value && sizeof(T) <= 2;
}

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

/**
 * Contributions for one direction pair, tabulated as in vtkImageObscurance: a voxel pair
 * `steps` apart along the major axis differs by floor(steps |slope_c|) or one more on each
 * minor axis, so four entries per step cover almost every case; the rest is evaluated.
 * The evaluation is the definition's, in the same operations as the dense filter's, so
 * both give the same doubles.  Negative: beyond dmax (the direction counts as open).
 */
class ContributionTable
{
public:
  void Build(const vtkObscuranceLineGeometry& line, const double spacing[3], double dmax,
    int function, int maxSteps)
  {
    this->SpacingM = spacing[line.Major];
    this->SpacingA = spacing[line.Minor[0]];
    this->SpacingB = spacing[line.Minor[1]];
    this->DMax = dmax;
    this->Function = function;
    this->MaxSteps = maxSteps;
    this->Base[0].resize(static_cast<std::size_t>(maxSteps) + 1);
    this->Base[1].resize(static_cast<std::size_t>(maxSteps) + 1);
    this->Rho.resize(4 * (static_cast<std::size_t>(maxSteps) + 1));
    for (int steps = 0; steps <= maxSteps; ++steps)
    {
      for (int c = 0; c < 2; ++c)
      {
        this->Base[c][steps] = static_cast<int>(std::floor(steps * std::abs(line.Slope[c])));
      }
      for (int e = 0; e < 4; ++e)
      {
        this->Rho[4 * steps + e] =
          this->Evaluate(steps, this->Base[0][steps] + (e >> 1), this->Base[1][steps] + (e & 1));
      }
    }
  }

  double Lookup(int steps, int da, int db) const
  {
    if (steps > this->MaxSteps)
    {
      return -1.0;
    }
    const int ea = da - this->Base[0][steps];
    const int eb = db - this->Base[1][steps];
    if (((ea | eb) & ~1) == 0)
    {
      return this->Rho[4 * steps + 2 * ea + eb];
    }
    return this->Evaluate(steps, da, db);
  }

private:
  double Evaluate(int steps, int da, int db) const
  {
    const double d = vtkObscuranceOccluderDistance(
      this->SpacingM, this->SpacingA, this->SpacingB, steps, da, db);
    return d <= this->DMax ? vtkObscuranceRho(this->Function, d, this->DMax) : -1.0;
  }

  double SpacingM = 1, SpacingA = 1, SpacingB = 1;
  double DMax = 1;
  int Function = vtkSparseImageObscurance::SquareRoot;
  int MaxSteps = 0;
  std::vector<int> Base[2];
  std::vector<double> Rho;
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
  std::vector<int> Stack;
  void Reserve(std::size_t n)
  {
    if (this->Value.size() < n)
    {
      this->Value.resize(n);
      this->Position.resize(n);
      this->Deficit.resize(n);
      this->Stack.resize(n);
    }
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
  const vtkObscuranceLineGeometry* Line = nullptr;
  const ContributionTable* Rho = nullptr;
  int Lo[3] = { 0, 0, 0 }; // lowest global index per axis
  int KeyALo = 0, KeyBLo = 0;
  int KeyAShift = 0;       // a bucket spans 2^KeyAShift keys along the first minor axis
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
    const vtkObscuranceLineGeometry& line = *this->Line;
    const int m = line.Major, a = line.Minor[0], b = line.Minor[1];
    const int* index = this->Set->Index;
    const int* offsetB = line.Offset[1].data() - line.Lo;
    const int* offsetA = line.Offset[0].data() - line.Lo;
    const int keyALo = this->KeyALo, keyBLo = this->KeyBLo, shift = this->KeyAShift;
    const vtkIdType blocks = this->KeyABlocks;
    auto keyAOf = [&](const int* v) { return v[a] - offsetA[v[m]] - keyALo; };
    auto bucketOf = [&](const int* v, int keyA) {
      return static_cast<vtkIdType>(v[b] - offsetB[v[m]] - keyBLo) * blocks + (keyA >> shift);
    };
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
  /// Forward and backward stack sweeps of one line's n active voxels (in line order).
  void SweepLine(SweepBuffers<D>& buffers, const LineEntry* entries, int n)
  {
    buffers.Reserve(static_cast<std::size_t>(n));
    D* value = buffers.Value.data();
    int* position = buffers.Position.data();
    float* deficit = buffers.Deficit.data();
    int* stack = buffers.Stack.data();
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
    const vtkObscuranceLineGeometry& line = *this->Line;
    const int* offsetA = line.Offset[0].data() - line.Lo;
    const int* offsetB = line.Offset[1].data() - line.Lo;
    const ContributionTable& rho = *this->Rho;
    // The stack holds the voxels still waiting for an occluder, densities non-increasing
    // from bottom to top; a denser voxel is the nearest occluder of all it pops.  The
    // inactive voxels in between cannot occlude any of them, so they are simply absent.
    for (int direction = 0; direction < 2; ++direction)
    {
      int top = 0;
      const int step = direction == 0 ? 1 : -1;
      for (int i = 0, k = direction == 0 ? 0 : n - 1; i < n; ++i, k += step)
      {
        const D v = value[k];
        const int tk = position[k];
        while (top > 0 && value[stack[top - 1]] < v)
        {
          const int s = stack[--top];
          const int ts = position[s];
          const double r = rho.Lookup(std::abs(tk - ts), std::abs(offsetA[tk] - offsetA[ts]),
            std::abs(offsetB[tk] - offsetB[ts]));
          if (r >= 0.0)
          {
            deficit[s] += static_cast<float>(1.0 - r);
          }
        }
        stack[top++] = k;
      }
    }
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

/// Fixed point as in vtkImageObscurance: the whole 32-bit range spans the largest sum.
double ObscuranceScaleFor(std::size_t directions)
{
  return 4294967295.0 * (1.0 - 1e-5) / static_cast<double>(directions);
}
} // namespace

//------------------------------------------------------------------------------
class vtkSparseImageObscurance::vtkInternals
{
public:
  // Active voxels collected so far (across the slabs of one streamed execution).
  RawBuffer Index;   // int ijk, 3 per voxel
  RawBuffer Density; // DensityType, one per voxel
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
    auto densityOf = [&](T value) -> float {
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
    auto voxelOf = [&](int x, int y, int z) {
      return (x - extent[0]) + (y - extent[2]) * rowStride + (z - extent[4]) * sliceStride;
    };

    // Count per row, then fill the rows that have active voxels (few, in a sparse volume),
    // each at its place: the order is the voxel order.
    const int width = slab[1] - slab[0] + 1;
    const int rows = slab[3] - slab[2] + 1;
    std::vector<std::uint32_t> perRow(static_cast<std::size_t>(slices) * rows, 0);
    auto countRows = [&](auto isActive) {
      vtkSMPTools::For(0, slices, [&](vtkIdType s0, vtkIdType s1) {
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
    this->Account(
      static_cast<vtkTypeInt64>(this->Index.Size() + this->Density.Size()) - before);
    int* index = this->Index.As<int>() + 3 * this->Count;
    unsigned char* density = this->Density.As<unsigned char>() + this->Count * densitySize;
    vtkSMPTools::For(0, slices, [&](vtkIdType s0, vtkIdType s1) {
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
  bool Sweep(vtkSparseImageObscurance* filter, const std::vector<glm::dvec3>& directions,
    double dmax, int function, std::uint32_t* sums, LineEntry* entries)
  {
    ActiveSet<D> set{ this->Count, this->Index.As<int>(), this->Density.As<D>(), sums };
    const glm::dvec3 spacing(this->Spacing[0], this->Spacing[1], this->Spacing[2]);
    const int* whole = this->WholeExtent;
    vtkObscuranceLineGeometry line;
    ContributionTable rho;
    const std::size_t pairs = directions.size() / 2;
    const float scale = static_cast<float>(ObscuranceScaleFor(directions.size()));
    vtkTypeInt64 pairBytes = 0;
    for (std::size_t d = 0; d < pairs; ++d)
    {
      const glm::dvec3 u = directions[2 * d];
      const int m = vtkObscuranceLineGeometry::MajorAxis(u / spacing);
      line.Build(u, spacing, whole[2 * m], whole[2 * m + 1]);
      const int a = line.Minor[0], b = line.Minor[1];
      const double stepsLimit = std::floor(dmax / this->Spacing[m]);
      const int maxSteps =
        static_cast<int>(std::min<double>(stepsLimit, whole[2 * m + 1] - whole[2 * m]));
      rho.Build(line, this->Spacing, dmax, function, maxSteps);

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
      const vtkTypeInt64 bytes = static_cast<vtkTypeInt64>(
        (2 * sweep.BucketCount + 1) * sizeof(std::uint32_t) +
        line.Offset[0].size() * 4 * sizeof(int) +
        (maxSteps + 1) * (2 * sizeof(int) + 4 * sizeof(double)));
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

//------------------------------------------------------------------------------
vtkSparseImageObscurance::vtkSparseImageObscurance()
  : Internals(new vtkInternals)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkSparseImageObscurance::~vtkSparseImageObscurance()
{
  this->SetOpacityTransferFunction(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
int vtkSparseImageObscurance::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSparseImageObscurance::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->OpacityTransferFunction)
  {
    time = std::max(time, this->OpacityTransferFunction->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
void vtkSparseImageObscurance::SetMaxDistance(double dmax)
{
  if (this->MaxDistance != dmax || this->AutomaticMaxDistance)
  {
    this->MaxDistance = dmax;
    this->AutomaticMaxDistance = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkSparseImageObscurance::GetDistanceFunctionAsString()
{
  switch (this->DistanceFunction)
  {
    case AllOrNothing:
      return "AllOrNothing";
    case Linear:
      return "Linear";
    case Exponential:
      return "Exponential";
    default:
      return "SquareRoot";
  }
}

//------------------------------------------------------------------------------
bool vtkSparseImageObscurance::HasVDBSupport()
{
  return vtkSparseObscuranceVDB::IsAvailable();
}

//------------------------------------------------------------------------------
double vtkSparseImageObscurance::ResolveMaxDistance(const double spacing[3]) const
{
  if (!this->AutomaticMaxDistance)
  {
    return this->MaxDistance;
  }
  return 64.0 * std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
}

//------------------------------------------------------------------------------
bool vtkSparseImageObscurance::ValidateParameters(const double spacing[3])
{
  if (std::isnan(this->Threshold))
  {
    vtkErrorMacro("Threshold must not be NaN");
    return false;
  }
  if (!vtkObscuranceDirections::IsValidCount(this->NumberOfDirections))
  {
    vtkErrorMacro("NumberOfDirections must be 12, 42, 162, 642 or 2562, not "
      << this->NumberOfDirections);
    return false;
  }
  for (int j = 0; j < 3; ++j)
  {
    if (!(spacing[j] > 0.0) || !std::isfinite(spacing[j]))
    {
      vtkErrorMacro("Input spacing must be positive and finite, got ("
        << spacing[0] << ", " << spacing[1] << ", " << spacing[2] << ")");
      return false;
    }
  }
  const double dmax = this->ResolveMaxDistance(spacing);
  if (!(dmax > 0.0) || !std::isfinite(dmax))
  {
    vtkErrorMacro("MaxDistance must be positive and finite, got " << dmax);
    return false;
  }
  if (this->DensityMode == Opacity && !this->OpacityTransferFunction)
  {
    vtkErrorMacro("DensityMode is Opacity but no OpacityTransferFunction is set");
    return false;
  }
  if (this->InputComponent < 0)
  {
    vtkErrorMacro("InputComponent must be non-negative, got " << this->InputComponent);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkSparseImageObscurance::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  int extent[6];
  std::copy(whole, whole + 6, extent);
  // Every voxel of the whole extent matters (lines cross it all); slabs split it along z.
  if (this->SlabThickness > 0 && whole[4] <= whole[5])
  {
    const long z0 =
      whole[4] + static_cast<long>(this->Internals->CurrentSlab) * this->SlabThickness;
    extent[4] = static_cast<int>(std::min<long>(z0, whole[5]));
    extent[5] = static_cast<int>(std::min<long>(z0 + this->SlabThickness - 1, whole[5]));
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSparseImageObscurance::StopStreaming(vtkInformation* request, int result)
{
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  this->Internals->CurrentSlab = 0;
  this->Internals->Clear();
  return result;
}

//------------------------------------------------------------------------------
int vtkSparseImageObscurance::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInternals& internals = *this->Internals;
  if (!input || !output)
  {
    vtkErrorMacro("The input must be vtkImageData");
    return this->StopStreaming(request, 0);
  }
  output->Initialize();

  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  double spacing[3];
  input->GetSpacing(spacing);
  if (internals.CurrentSlab == 0)
  {
    internals.Clear();
    internals.HasResult = false;
    internals.Peak = 0;
    this->NumberOfActiveVoxels = 0;
    this->NumberOfInputVoxels = 0;
    this->PeakMemoryBytes = 0;
    for (int j = 0; j < 3; ++j)
    {
      if (whole[2 * j] > whole[2 * j + 1])
      {
        vtkErrorMacro("Input has no voxels (zero-length axis " << j << ")");
        return this->StopStreaming(request, 0);
      }
    }
    if (!this->ValidateParameters(spacing))
    {
      return this->StopStreaming(request, 0);
    }
    std::copy(whole, whole + 6, internals.WholeExtent);
    input->GetOrigin(internals.Origin);
    std::copy(spacing, spacing + 3, internals.Spacing);
    std::copy(input->GetDirectionMatrix()->GetData(), input->GetDirectionMatrix()->GetData() + 9,
      internals.Direction);
    const long depth = static_cast<long>(whole[5]) - whole[4] + 1;
    internals.NumberOfSlabs = this->SlabThickness > 0
      ? static_cast<int>((depth + this->SlabThickness - 1) / this->SlabThickness)
      : 1;
    if (internals.NumberOfSlabs > 1)
    {
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    }
  }

  // This pass's slab: what RequestUpdateExtent asked for.
  int slab[6];
  std::copy(internals.WholeExtent, internals.WholeExtent + 6, slab);
  if (internals.NumberOfSlabs > 1)
  {
    slab[4] = internals.WholeExtent[4] + internals.CurrentSlab * this->SlabThickness;
    slab[5] = std::min(internals.WholeExtent[5], slab[4] + this->SlabThickness - 1);
  }
  const int* extent = input->GetExtent();
  for (int j = 0; j < 3; ++j)
  {
    if (extent[2 * j] > slab[2 * j] || extent[2 * j + 1] < slab[2 * j + 1])
    {
      vtkErrorMacro("The input's extent does not cover the requested extent");
      return this->StopStreaming(request, 0);
    }
  }

  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!scalars)
  {
    vtkErrorMacro("No input array to process (set point scalars or SetInputArrayToProcess)");
    return this->StopStreaming(request, 0);
  }
  if (this->InputComponent >= scalars->GetNumberOfComponents())
  {
    vtkErrorMacro("InputComponent " << this->InputComponent << " does not exist: the array '"
                                    << (scalars->GetName() ? scalars->GetName() : "") << "' has "
                                    << scalars->GetNumberOfComponents() << " components");
    return this->StopStreaming(request, 0);
  }
  if (scalars->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The input array must have one tuple per point");
    return this->StopStreaming(request, 0);
  }
  if (internals.ScalarType != VTK_VOID && internals.ScalarType != scalars->GetDataType())
  {
    vtkErrorMacro("The input's scalar type changed between slabs");
    return this->StopStreaming(request, 0);
  }
  internals.ScalarType = scalars->GetDataType();
  vtkPiecewiseFunction* opacity =
    this->DensityMode == Opacity ? this->OpacityTransferFunction : nullptr;
  internals.DensityType = opacity ? VTK_FLOAT : internals.ScalarType;

  bool collected = false;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(collected = internals.Collect(
                       static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)) + this->InputComponent,
                       scalars->GetNumberOfComponents(), extent, slab, this->Threshold, opacity));
    default:
      vtkErrorMacro("Unsupported scalar type " << scalars->GetDataTypeAsString());
      return this->StopStreaming(request, 0);
  }
  if (!collected)
  {
    vtkErrorMacro("Cannot store the active voxels (more than 2^32 - 1 or out of memory)");
    return this->StopStreaming(request, 0);
  }
  this->NumberOfInputVoxels += static_cast<vtkIdType>(slab[1] - slab[0] + 1) *
    (slab[3] - slab[2] + 1) * (slab[5] - slab[4] + 1);
  if (++internals.CurrentSlab < internals.NumberOfSlabs)
  {
    this->UpdateProgress(0.1 * internals.CurrentSlab / internals.NumberOfSlabs);
    return 1; // the pipeline calls again for the next slab
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  internals.CurrentSlab = 0;

  const double dmax = this->ResolveMaxDistance(internals.Spacing);
  if (this->AutomaticMaxDistance)
  {
    this->MaxDistance = dmax; // report the value used, without touching MTime
  }
  const vtkIdType count = internals.Count;
  RawBuffer sums;
  if (!sums.Resize(static_cast<std::size_t>(std::max<vtkIdType>(count, 1)) * sizeof(float)))
  {
    vtkErrorMacro("Cannot allocate the results of " << count << " active voxels");
    return this->StopStreaming(request, 0);
  }
  std::memset(sums.As<void>(), 0, sums.Size());
  internals.Account(static_cast<vtkTypeInt64>(sums.Size()));
  // Each pair lays out the active voxels by line here (16 bytes a voxel).
  RawBuffer entries;
  if (!entries.Resize(static_cast<std::size_t>(std::max<vtkIdType>(count, 1)) * sizeof(LineEntry)))
  {
    vtkErrorMacro("Cannot allocate the line buffers for " << count << " active voxels");
    return this->StopStreaming(request, 0);
  }
  internals.Account(static_cast<vtkTypeInt64>(entries.Size()));

  const std::vector<glm::dvec3> directions =
    vtkObscuranceDirections::Generate(this->NumberOfDirections);
  bool completed = false;
  switch (internals.DensityType)
  {
    vtkTemplateMacro(completed = internals.Sweep<VTK_TT>(
                       this, directions, dmax, this->DistanceFunction, sums.As<std::uint32_t>(),
                       entries.As<LineEntry>()));
  }
  internals.Account(-static_cast<vtkTypeInt64>(entries.Size()));
  entries.Reset();
  if (!completed)
  {
    this->PeakMemoryBytes = internals.Peak;
    internals.Clear();
    return 1; // aborted (or failed with an error already reported): empty output
  }

  // Fixed-point sums of (1 - rho) become obscurances in place, as in the dense filter.
  const double unit = 1.0 / (ObscuranceScaleFor(directions.size()) * directions.size());
  unsigned char* bytes = sums.As<unsigned char>();
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      std::uint32_t sum;
      std::memcpy(&sum, bytes + 4 * i, 4);
      const float value = static_cast<float>(std::max(0.0, 1.0 - sum * unit));
      std::memcpy(bytes + 4 * i, &value, 4);
    }
  });
  internals.Account(-static_cast<vtkTypeInt64>(internals.Density.Size()));
  internals.Density.Reset();

  // The output: world positions, obscurance and voxel indices.
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(count);
  internals.Account(static_cast<vtkTypeInt64>(count) * 3 * sizeof(float));
  const int* index = internals.Index.As<int>();
  const double* o = internals.Origin;
  const double* s = internals.Spacing;
  const double* m = internals.Direction; // row major
  float* xyz = coordinates->GetPointer(0);
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double p[3] = { index[3 * i] * s[0], index[3 * i + 1] * s[1], index[3 * i + 2] * s[2] };
      for (int r = 0; r < 3; ++r)
      {
        xyz[3 * i + r] =
          static_cast<float>(o[r] + m[3 * r] * p[0] + m[3 * r + 1] * p[1] + m[3 * r + 2] * p[2]);
      }
    }
  });
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->SetPoints(points);

  vtkNew<vtkFloatArray> obscurance;
  obscurance->SetName("Obscurance");
  obscurance->SetArray(static_cast<float*>(sums.Release()), count, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  output->GetPointData()->SetScalars(obscurance);
  vtkNew<vtkIntArray> voxelIndex;
  voxelIndex->SetName("VoxelIndex");
  voxelIndex->SetNumberOfComponents(3);
  voxelIndex->SetArray(static_cast<int*>(internals.Index.Release()), 3 * count, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  output->GetPointData()->AddArray(voxelIndex);

  this->NumberOfActiveVoxels = count;
  this->PeakMemoryBytes = internals.Peak;
  internals.Clear();
  internals.HasResult = true;
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkSparseImageObscurance::GetOutputMemoryBytes()
{
  vtkPolyData* output = this->GetOutput();
  if (!output)
  {
    return 0;
  }
  // vtkDataObject::GetActualMemorySize is in KiB and counts empty cell arrays; count the
  // arrays that hold the result exactly.
  vtkTypeInt64 bytes = 0;
  if (output->GetPoints())
  {
    vtkDataArray* p = output->GetPoints()->GetData();
    bytes += static_cast<vtkTypeInt64>(p->GetNumberOfValues()) * p->GetDataTypeSize();
  }
  vtkPointData* pd = output->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    bytes += a ? static_cast<vtkTypeInt64>(a->GetNumberOfValues()) * a->GetDataTypeSize() : 0;
  }
  return bytes;
}

//------------------------------------------------------------------------------
bool vtkSparseImageObscurance::CopyToImage(vtkImageData* image)
{
  vtkPolyData* output = this->GetOutput();
  vtkDataArray* values = output ? output->GetPointData()->GetArray("Obscurance") : nullptr;
  vtkIntArray* index =
    output ? vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("VoxelIndex")) : nullptr;
  if (!image)
  {
    vtkErrorMacro("CopyToImage needs an image");
    return false;
  }
  if (!this->Internals->HasResult || !values || !index)
  {
    vtkErrorMacro("CopyToImage: no result (run Update() first)");
    return false;
  }
  const int* e = image->GetExtent();
  if (e[0] > e[1] || e[2] > e[3] || e[4] > e[5])
  {
    vtkErrorMacro("CopyToImage: the image's extent is empty (set it first)");
    return false;
  }
  image->SetOrigin(this->Internals->Origin);
  image->SetSpacing(this->Internals->Spacing);
  image->SetDirectionMatrix(this->Internals->Direction);
  image->AllocateScalars(VTK_FLOAT, 1);
  vtkFloatArray* target = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  target->SetName("Obscurance");
  float* out = target->GetPointer(0);
  std::fill(out, out + target->GetNumberOfValues(), this->InactiveValue);
  const vtkIdType rowStride = e[1] - e[0] + 1;
  const vtkIdType sliceStride = rowStride * (e[3] - e[2] + 1);
  const int* ijk = index->GetPointer(0);
  const float* v = vtkFloatArray::SafeDownCast(values)->GetPointer(0);
  vtkSMPTools::For(0, index->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const int* p = ijk + 3 * i;
      if (p[0] >= e[0] && p[0] <= e[1] && p[1] >= e[2] && p[1] <= e[3] && p[2] >= e[4] &&
        p[2] <= e[5])
      {
        out[(p[0] - e[0]) + (p[1] - e[2]) * rowStride + (p[2] - e[4]) * sliceStride] = v[i];
      }
    }
  });
  return true;
}

//------------------------------------------------------------------------------
bool vtkSparseImageObscurance::WriteVDB(const char* fileName)
{
  vtkPolyData* output = this->GetOutput();
  vtkFloatArray* values = output
    ? vtkFloatArray::SafeDownCast(output->GetPointData()->GetArray("Obscurance"))
    : nullptr;
  vtkIntArray* index =
    output ? vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("VoxelIndex")) : nullptr;
  if (!fileName || !*fileName)
  {
    vtkErrorMacro("WriteVDB needs a file name");
    return false;
  }
  if (!this->Internals->HasResult || !values || !index)
  {
    vtkErrorMacro("WriteVDB: no result (run Update() first)");
    return false;
  }
  vtkSparseObscuranceVDB::Grid grid;
  grid.Count = index->GetNumberOfTuples();
  grid.Index = index->GetPointer(0);
  grid.Values = values->GetPointer(0);
  grid.Background = this->InactiveValue;
  std::copy(this->Internals->Origin, this->Internals->Origin + 3, grid.Origin);
  std::copy(this->Internals->Spacing, this->Internals->Spacing + 3, grid.Spacing);
  std::copy(this->Internals->Direction, this->Internals->Direction + 9, grid.Direction);
  grid.Threshold = this->Threshold;
  grid.NumberOfDirections = this->NumberOfDirections;
  grid.MaxDistance = this->MaxDistance;
  grid.DistanceFunction = this->GetDistanceFunctionAsString();
  std::string error;
  if (!vtkSparseObscuranceVDB::Write(fileName, grid, error))
  {
    vtkErrorMacro("WriteVDB: " << error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSparseImageObscurance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "NumberOfDirections: " << this->NumberOfDirections << "\n";
  os << indent << "MaxDistance: " << this->MaxDistance << "\n";
  os << indent << "AutomaticMaxDistance: " << (this->AutomaticMaxDistance ? "On" : "Off") << "\n";
  os << indent << "DistanceFunction: " << this->GetDistanceFunctionAsString() << "\n";
  os << indent << "DensityMode: " << (this->DensityMode == Opacity ? "Opacity" : "Intensity")
     << "\n";
  os << indent << "OpacityTransferFunction: " << this->OpacityTransferFunction << "\n";
  os << indent << "InputComponent: " << this->InputComponent << "\n";
  os << indent << "SlabThickness: " << this->SlabThickness << "\n";
  os << indent << "InactiveValue: " << this->InactiveValue << "\n";
  os << indent << "NumberOfActiveVoxels: " << this->NumberOfActiveVoxels << "\n";
  os << indent << "NumberOfInputVoxels: " << this->NumberOfInputVoxels << "\n";
  os << indent << "PeakMemoryBytes: " << this->PeakMemoryBytes << "\n";
}
