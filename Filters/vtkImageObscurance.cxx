#include "vtkImageObscurance.h"

#include "vtkObscurancePassPointData.h"

#include "vtkObscuranceDirections.h"
#include "vtkObscuranceDistanceFunction.h"
#include "vtkObscuranceLineGeometry.h"
#include "vtkObscurancePieceRequest.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <glm/geometric.hpp>

#include <sys/mman.h> // madvise (where available)

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

// The sweep's run handler is called from three places; out of line it costs about 10% on
// CT volumes (many short runs), and GCC's inliner gives it up once the handler grows.
#if defined(__GNUC__)
#define OBSCURANCE_INLINE_LAMBDA __attribute__((always_inline))
#else
#define OBSCURANCE_INLINE_LAMBDA
#endif

vtkStandardNewMacro(vtkImageObscurance);
vtkCxxSetObjectMacro(vtkImageObscurance, OpacityTransferFunction, vtkPiecewiseFunction);
vtkCxxSetObjectMacro(vtkImageObscurance, ColorTransferFunction, vtkColorTransferFunction);

namespace
{
// 8 and 16-bit integers index lookup tables; wider types get per-voxel arrays.
template <typename T>
constexpr bool UsesLookupTable()
{
  return std::is_integral<T>::value && sizeof(T) <= 2;
}

template <typename T>
bool IsNaN(T value)
{
  return value != value; // false for integers, folded away by the compiler
}

/// Density of a voxel: the input scalar itself.
template <typename T>
struct IntensityDensity
{
  using Type = T;
  const T* Scalars;
  int Stride;
  T operator()(vtkIdType voxel) const { return this->Scalars[voxel * this->Stride]; }
  const void* Address(vtkIdType voxel) const { return this->Scalars + voxel * this->Stride; }
};

/// Density of a voxel: a per-value opacity table (8/16-bit inputs).
template <typename T>
struct TableDensity
{
  using Type = float;
  const T* Scalars;
  int Stride;
  const float* Table; // indexed by value - lowest value of T
  float operator()(vtkIdType voxel) const
  {
    return this->Table[static_cast<long>(this->Scalars[voxel * this->Stride]) -
      static_cast<long>(std::numeric_limits<T>::lowest())];
  }
  const void* Address(vtkIdType voxel) const { return this->Scalars + voxel * this->Stride; }
};

/// Density of a voxel: a precomputed per-voxel float (opacity of wide types).
struct ArrayDensity
{
  using Type = float;
  const float* Values;
  float operator()(vtkIdType voxel) const { return this->Values[voxel]; }
  const void* Address(vtkIdType voxel) const { return this->Values + voxel; }
};

/// Where a voxel's colour is found: a per-value table (8/16-bit) or a per-voxel array.
template <typename T, bool ByValue = UsesLookupTable<T>()>
struct ColourIndex
{
  const T* Scalars;
  int Stride;
  vtkIdType operator()(vtkIdType voxel) const
  {
    return static_cast<vtkIdType>(this->Scalars[voxel * this->Stride]) -
      static_cast<vtkIdType>(std::numeric_limits<T>::lowest());
  }
};
template <typename T>
struct ColourIndex<T, false>
{
  const T* Scalars;
  int Stride;
  vtkIdType operator()(vtkIdType voxel) const { return voxel; }
};

/**
 * Tabulated contributions for one direction pair.  Two voxels of a line `steps` apart along
 * the major axis differ by floor(steps |slope_c|) or one more on each minor axis, so four
 * entries per step cover every distance; rounding corner cases fall back to direct
 * evaluation.  An entry holds the fixed-point deficit 1 - rho (exact integer sums, no
 * float-to-integer conversion per voxel) and, for colour bleeding, rho and whether the
 * occluder counts at all: beyond dmax the direction is open and contributes nothing.
 */
class RhoTable
{
public:
  struct Entry
  {
    std::uint32_t Deficit; // round((1 - rho) * scale), 0 beyond dmax
    float Rho;             // 0 beyond dmax
    float Occluded;        // 1 within dmax, 0 beyond
  };

  void Build(const vtkObscuranceLineGeometry& line, const double spacing[3], double dmax,
    int function, int maxSteps, double scale)
  {
    this->Line = &line;
    this->DMax = dmax;
    this->Function = function;
    this->Scale = scale;
    for (int c = 0; c < 3; ++c)
    {
      this->Spacing[c] = spacing[c];
    }
    this->MaxSteps = maxSteps;
    // One extra step, all open, for every distance beyond maxSteps.
    const std::size_t steps = static_cast<std::size_t>(maxSteps) + 2;
    this->Base[0].resize(steps);
    this->Base[1].resize(steps);
    this->Entries.resize(4 * steps);
    for (int s = 0; s <= maxSteps + 1; ++s)
    {
      for (int c = 0; c < 2; ++c)
      {
        this->Base[c][s] = static_cast<int>(std::floor(s * std::abs(line.Slope[c])));
      }
      for (int e = 0; e < 4; ++e)
      {
        this->Entries[4 * s + e] = s > maxSteps
          ? Entry{ 0, 0.0f, 0.0f }
          : this->Evaluate(s, this->Base[0][s] + (e >> 1), this->Base[1][s] + (e & 1));
      }
    }
  }

  int GetMaxSteps() const { return this->MaxSteps; }

  /**
   * The tables, for the innermost loop: with s = min(steps, maxSteps + 1), ea = da -
   * Base(0)[s] and eb = db - Base(1)[s], the entry is Entries()[4 s + 2 ea + eb] when ea and
   * eb are 0 or 1 or s > maxSteps (then ea = eb = 0 is used); otherwise call Evaluate.
   */
  const int* GetBase(int c) const { return this->Base[c].data(); }
  const Entry* GetEntries() const { return this->Entries.data(); }

  /// The entry of an occluder `steps` positions away and (da, db) off the line's axis.
  Entry Lookup(int steps, int da, int db) const
  {
    const int s = std::min(steps, this->MaxSteps + 1);
    const int ea = da - this->Base[0][s];
    const int eb = db - this->Base[1][s];
    if (((ea | eb) & ~1) == 0 || s > this->MaxSteps)
    {
      return this->Entries[4 * s + (s > this->MaxSteps ? 0 : 2 * ea + eb)];
    }
    return this->Evaluate(steps, da, db);
  }

  /// Direct evaluation, for table building and the rare rounding corner cases.
  __attribute__((noinline)) Entry Evaluate(int steps, int da, int db) const
  {
    const double d = vtkObscuranceOccluderDistance(this->Spacing[this->Line->Major],
      this->Spacing[this->Line->Minor[0]], this->Spacing[this->Line->Minor[1]], steps, da, db);
    if (!(d <= this->DMax))
    {
      return Entry{ 0, 0.0f, 0.0f };
    }
    const double rho = vtkObscuranceRho(this->Function, d, this->DMax);
    return Entry{ static_cast<std::uint32_t>((1.0 - rho) * this->Scale + 0.5),
      static_cast<float>(rho), 1.0f };
  }

private:
  const vtkObscuranceLineGeometry* Line = nullptr;
  double Spacing[3] = { 1, 1, 1 };
  double DMax = 1;
  double Scale = 1;
  int Function = vtkImageObscurance::SquareRoot;
  int MaxSteps = 0;
  std::vector<int> Base[2];
  std::vector<Entry> Entries;
};

/**
 * The contribution between every two positions P and Q of a direction pair's lines, by
 * major-axis index.  The offsets of a line, and so the occluder distance, depend on P and Q
 * only, not on the line: one table serves all lines.  A sweep then finds an occlusion with
 * one load, and a run of equal voxels occluded by one voxel reads a contiguous row.
 */
class OcclusionMatrix
{
public:
  /// Largest table: beyond it (lines of over about 2000 voxels) sweeps use the RhoTable.
  static constexpr std::size_t MaxBytes = std::size_t(16) << 20;

  /// Tabulates positions [line.Lo, line.Lo + n); leaves the table empty when too large.
  void Build(const RhoTable& rho, const vtkObscuranceLineGeometry& line, int n, bool colour)
  {
    const std::size_t cells = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
    const std::size_t bytes = cells * (sizeof(std::uint32_t) + (colour ? 2 * sizeof(float) : 0));
    if (bytes > MaxBytes)
    {
      this->Size = 0;
      return;
    }
    this->Size = n;
    this->Deficit.resize(cells);
    this->Rho.resize(colour ? cells : 0);
    this->Occluded.resize(colour ? cells : 0);
    const int* offsetA = line.Offset[0].data();
    const int* offsetB = line.Offset[1].data();
    vtkSMPTools::For(0, n, [&](vtkIdType p0, vtkIdType p1) {
      for (vtkIdType p = p0; p < p1; ++p)
      {
        const std::size_t row = static_cast<std::size_t>(p) * n;
        for (int q = 0; q < n; ++q)
        {
          const int steps = std::abs(q - static_cast<int>(p));
          const RhoTable::Entry e = steps == 0 ? RhoTable::Entry{ 0, 0.0f, 0.0f }
                                               : rho.Lookup(steps, std::abs(offsetA[q] - offsetA[p]),
                                                   std::abs(offsetB[q] - offsetB[p]));
          this->Deficit[row + q] = e.Deficit;
          if (colour)
          {
            this->Rho[row + q] = e.Rho;
            this->Occluded[row + q] = e.Occluded;
          }
        }
      }
    });
  }

  int GetSize() const { return this->Size; }
  const std::uint32_t* GetDeficit() const { return this->Deficit.data(); }
  const float* GetRho() const { return this->Rho.data(); }
  const float* GetOccluded() const { return this->Occluded.data(); }

private:
  int Size = 0;
  std::vector<std::uint32_t> Deficit; // [P][Q]: fixed-point 1 - rho, 0 beyond dmax
  std::vector<float> Rho, Occluded;   // [P][Q], for colour bleeding only
};

/// Extents and strides shared by every line of a direction.
struct SweepBox
{
  int Extent[6];
  vtkIdType Stride[3];

  void Set(const int extent[6])
  {
    std::copy(extent, extent + 6, this->Extent);
    this->Stride[0] = 1;
    this->Stride[1] = extent[1] - extent[0] + 1;
    this->Stride[2] = this->Stride[1] * (extent[3] - extent[2] + 1);
  }
  int Lo(int axis) const { return this->Extent[2 * axis]; }
  int Hi(int axis) const { return this->Extent[2 * axis + 1]; }
};

/// Everything one direction pair needs, shared read-only by the threads.
struct DirectionPair
{
  vtkObscuranceLineGeometry Line;
  RhoTable Rho;
  OcclusionMatrix Matrix;
  SweepBox In, Out;
  std::vector<vtkIdType> InDelta, OutDelta; // per major-axis position (from In.Lo(m))
};

/**
 * Lines are processed in bundles of adjacent keys along the first minor axis.  At each
 * major-axis position (a row) the voxels of a bundle are adjacent when that axis is x, so
 * the gather and the scatter move whole cache lines per row, instead of one voxel per line
 * at the stride of a slice, which aliases in the caches (power-of-two strides).  Lines
 * along x are themselves nearly contiguous and are copied line by line.  The bundle
 * buffers are row-major (position, then line): a row where every line is inside the
 * volume is one branch-free copy.
 */
constexpr int BundleSize = 32;

/// Rows to prefetch ahead in a bundle's gather and scatter (rows are up to a slice apart).
constexpr int PrefetchDistance = 8;

/// Largest |index| of an input extent: keys, windows and bundle ends (sums of up to three
/// indices) then stay within int.
constexpr int MaxIndex = 1 << 29;

/**
 * Which lines of a bundle can be skipped: a bit per voxel, set where the voxel differs from
 * the volume's most common value, packed along the first minor axis.  At each major-axis
 * position the 32 lines of a bundle are 32 adjacent voxels along that axis, so one 32-bit
 * extract per position tells which lines touch a differing voxel; the others hold a single
 * value, where nothing occludes anything, and are neither gathered nor swept (most lines of
 * a sparse volume).  Two layouts: bits along x (major axis y or z) and along y (x).
 */
template <typename D>
class ConstantLines
{
public:
  template <typename Density>
  void Build(const SweepBox& box, const Density& density)
  {
    for (int j = 0; j < 3; ++j)
    {
      this->Lo[j] = box.Lo(j);
      this->Size[j] = box.Hi(j) - box.Lo(j) + 1;
    }
    const vtkIdType voxels = box.Stride[2] * this->Size[2];
    const D common = this->FindCommonValue(density, voxels);
    this->Common = common;
    const int nz = this->Size[2];
    Layout& alongX = this->Layouts[0];
    Layout& alongY = this->Layouts[1];
    alongX.Allocate(this->Size[0], static_cast<std::size_t>(this->Size[1]) * nz);
    alongY.Allocate(this->Size[1], static_cast<std::size_t>(this->Size[0]) * nz);
    std::atomic<long long> equal(0);
    vtkSMPTools::For(0, nz, [&](vtkIdType z0, vtkIdType z1) {
      // Row by row: the voxels, whether each differs (one byte each, vectorised), packed
      // into the x bits of the row, and into 64 rows' worth of y bits per x.
      // Locals: the byte stores below could otherwise alias every captured value.
      const Density at = density;
      const D value = common;
      const int nx = this->Size[0], ny = this->Size[1];
      const vtkIdType strideY = box.Stride[1], strideZ = box.Stride[2];
      const std::size_t perRowX = alongX.PerRow, perRowY = alongY.PerRow;
      std::uint64_t* const allX = alongX.Words.data();
      std::uint64_t* const allY = alongY.Words.data();
      std::vector<D> voxelsOfRow(static_cast<std::size_t>(nx));
      std::vector<std::uint8_t> differs(static_cast<std::size_t>(nx + 63) / 64 * 64, 0);
      std::vector<std::uint64_t> bitsY(static_cast<std::size_t>(nx));
      long long localEqual = 0;
      for (int z = static_cast<int>(z0); z < z1; ++z)
      {
        std::uint64_t* wordsY = allY + static_cast<std::size_t>(nx) * z * perRowY;
        std::fill(bitsY.begin(), bitsY.end(), 0);
        for (int y = 0; y < ny; ++y)
        {
          const vtkIdType row = z * strideZ + y * strideY;
          D* v = voxelsOfRow.data();
          std::uint8_t* d = differs.data();
          for (int x = 0; x < nx; ++x)
          {
            v[x] = at(row + x);
          }
          int rowEqual = 0;
          for (int x = 1; x < nx; ++x)
          {
            rowEqual += v[x] == v[x - 1];
          }
          localEqual += rowEqual;
          for (int x = 0; x < nx; ++x)
          {
            d[x] = !(v[x] == value); // NaN differs
          }
          std::uint64_t* wordsX =
            allX + (y + static_cast<std::size_t>(ny) * z) * perRowX + 1;
          for (int x0 = 0; x0 < nx; x0 += 64)
          {
            std::uint64_t word = 0;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
            for (int k = 0; k < 8; ++k)
            {
              std::uint64_t bytes; // eight 0/1 bytes -> eight bits, the first one lowest
              std::memcpy(&bytes, d + x0 + 8 * k, 8);
              word |= ((bytes * 0x0102040810204080ull) >> 56) << (8 * k);
            }
#else
            for (int k = 0; k < 64; ++k)
            {
              word |= static_cast<std::uint64_t>(d[x0 + k]) << k;
            }
#endif
            if (nx - x0 < 64)
            {
              word &= (std::uint64_t(1) << (nx - x0)) - 1;
            }
            wordsX[x0 >> 6] = word;
          }
          const int bit = y & 63;
          std::uint64_t* by = bitsY.data();
          for (int x = 0; x < nx; ++x)
          {
            by[x] |= static_cast<std::uint64_t>(d[x]) << bit;
          }
          if (bit == 63 || y == ny - 1)
          {
            for (int x = 0; x < nx; ++x)
            {
              wordsY[x * perRowY + 1 + (y >> 6)] = by[x];
              by[x] = 0;
            }
          }
        }
      }
      equal += localEqual;
    });
    this->EqualNeighbours = static_cast<double>(equal.load()) / static_cast<double>(voxels);
  }

  /// Fraction of voxels equal to their neighbour along x: long runs of equal voxels where
  /// it is large.
  double GetEqualNeighbours() const { return this->EqualNeighbours; }

  /// The value whose voxels have no bit.
  D GetCommonValue() const { return this->Common; }

  /// Lines of the bundle of keys keyA0 + j (bit j), keyB, that hold a voxel of another value
  /// than the most common one in positions [t0, t1]: the only ones that can be occluded.
  std::uint32_t CandidateLines(const vtkObscuranceLineGeometry& line, int keyA0, int keyB,
    int t0, int t1, std::uint32_t* rowLines) const
  {
    const int m = line.Major, a = line.Minor[0], b = line.Minor[1];
    const Layout& layout = this->Layouts[m == 0 ? 1 : 0];
    // Row of (t, vb) in the layout: x + nx z along y; y + ny z along x.
    const std::size_t strideT = m == 2 ? static_cast<std::size_t>(this->Size[1]) : 1;
    const std::size_t strideB = m == 2 ? 1 : static_cast<std::size_t>(this->Size[m]);
    const int lastA = this->Size[a] - 1, lastB = this->Size[b] - 1;
    std::uint32_t lines = 0;
    for (int t = t0; t <= t1; ++t)
    {
      const int vb = keyB + line.OffsetAt(1, t) - this->Lo[b];
      const int va = keyA0 + line.OffsetAt(0, t) - this->Lo[a]; // voxel of line 0
      if (vb < 0 || vb > lastB || va <= -32 || va > lastA)
      {
        rowLines[t - t0] = 0;
        continue;
      }
      const std::size_t row =
        static_cast<std::size_t>(t - this->Lo[m]) * strideT + static_cast<std::size_t>(vb) * strideB;
      const std::uint64_t* words = layout.Words.data() + row * layout.PerRow;
      const int q = va + 64;
      const int w = q >> 6, s = q & 63;
      std::uint64_t bits = words[w] >> s;
      if (s != 0)
      {
        bits |= words[w + 1] << (64 - s);
      }
      rowLines[t - t0] = static_cast<std::uint32_t>(bits);
      lines |= static_cast<std::uint32_t>(bits);
    }
    return lines;
  }

private:
  /// Bits of voxels along one axis, row by row, with a zero word before and after each row.
  struct Layout
  {
    std::vector<std::uint64_t> Words;
    std::size_t PerRow = 0;
    void Allocate(int voxels, std::size_t rows)
    {
      this->PerRow = static_cast<std::size_t>(voxels + 63) / 64 + 2;
      this->Words.assign(this->PerRow * rows, 0);
    }
  };

  /// The most frequent value of a sample of voxels.
  template <typename Density>
  static D FindCommonValue(const Density& density, vtkIdType voxels)
  {
    const vtkIdType samples = std::min<vtkIdType>(voxels, 1 << 16);
    std::vector<D> values;
    values.reserve(static_cast<std::size_t>(samples));
    for (vtkIdType i = 0; i < samples; ++i)
    {
      const D v = density(i * (voxels / samples));
      if (!IsNaN(v))
      {
        values.push_back(v);
      }
    }
    std::sort(values.begin(), values.end());
    D common = D();
    std::size_t best = 0;
    for (std::size_t i = 0; i < values.size();)
    {
      std::size_t j = i + 1;
      while (j < values.size() && values[j] == values[i])
      {
        ++j;
      }
      if (j - i > best)
      {
        best = j - i;
        common = values[i];
      }
      i = j;
    }
    return common;
  }

  int Lo[3] = { 0, 0, 0 };
  int Size[3] = { 1, 1, 1 };
  Layout Layouts[2];
  D Common = D();
  double EqualNeighbours = 0;
};

/// Per-thread buffers for one bundle.
template <typename D>
struct BundleBuffers
{
  std::size_t Rows = 0;
  std::vector<D> Density;           // [row][line]
  std::vector<std::uint32_t> Deficit; // [row][line]: fixed-point sum of (1 - rho), both ways
  std::vector<float> ColourDeficit; // [row][line][rgb] ([line][row][rgb] along x): sum of
                                    // (ambient - rho C)
  std::vector<vtkIdType> Colour;    // [row][line]: where the voxel's colour is
  std::vector<D> StackValue;        // the stack: densities and positions
  std::vector<int> StackStart;      // first and last voxel of a run
  std::vector<int> StackEnd;
  std::vector<int> StackBehind;
  std::vector<std::uint32_t> RowLines; // [row]: lines with a voxel of another value there
  /// `colour`: spectral output; `colourIndices`: colours looked up by voxel, not by density.
  void Reserve(std::size_t rows, bool colour, bool colourIndices)
  {
    if (this->Rows < rows)
    {
      this->Rows = rows;
      const std::size_t n = rows * BundleSize;
      this->Density.resize(n);
      this->Deficit.resize(n);
      this->Colour.resize(colourIndices ? n : 0);
      this->ColourDeficit.resize(colour ? 3 * n : 0);
      this->StackValue.resize(rows + 2); // and two sentinels
      this->StackStart.resize(rows + 2);
      this->StackEnd.resize(rows + 2);
      this->StackBehind.resize(rows + 2);
      this->RowLines.resize(rows);
    }
  }
};

/// The part of one line of a bundle that matters: its window and its output positions.
struct LineSpan
{
  int W0, W1; // swept window (global major-axis indices); empty when W0 > W1
  int O0, O1; // output positions within the window
  int R0, R1; // from the first to the last voxel of another value than the common one
  int G0, G1; // gathered positions: those and their two neighbours (occluders' colours)
  int S0, S1; // scattered output positions: those that can have an occluder within reach
  int D0, D1; // positions whose deficits the sweep wrote (zeroed after the scatter)
};

/**
 * The parts of a run [first, last] within `reach` steps of its occluders `behind` and `ahead`
 * (-1: none): behind occludes [first, BehindTo], ahead [AheadFrom, last], each empty when its
 * occluder is missing or too far.  Beyond the reach no voxel gets a deficit.
 */
struct ReachedParts
{
  int BehindTo, AheadFrom;

  ReachedParts(int first, int last, int behind, int ahead, int reach)
    : BehindTo(behind >= 0 ? std::min(last, behind + reach) : first - 1)
    , AheadFrom(ahead >= 0 ? std::max(first, ahead - reach) : last + 1)
  {
  }
};

/// Window positions that can have a deficit: voxels with an occluder within `Reach` steps.
struct OccludedRange
{
  int Reach;
  int Lo = std::numeric_limits<int>::max();
  int Hi = std::numeric_limits<int>::min();

  /// Voxels [first, last] occluded by `behind` and `ahead` (-1: none): the ReachedParts,
  /// spelled out with the missing occluder tested first.  Voxel-by-voxel sweeps call this
  /// twice a voxel, with one occluder missing, and through ReachedParts the CT head took
  /// 9% longer.
  void Add(int first, int last, int behind, int ahead)
  {
    if (behind >= 0 && behind + this->Reach >= first)
    {
      this->Lo = std::min(this->Lo, first);
      this->Hi = std::max(this->Hi, std::min(last, behind + this->Reach));
    }
    if (ahead >= 0 && ahead - this->Reach <= last)
    {
      this->Lo = std::min(this->Lo, std::max(first, ahead - this->Reach));
      this->Hi = std::max(this->Hi, last);
    }
  }
};

/**
 * Sweeps every line of one direction pair that meets the output extent, for a range of
 * keys along the second minor axis.  Lines with different keys share no voxel, so
 * threads write disjoint accumulator entries.
 */
template <typename Density, typename Colours, bool WithColour, bool ColourByDensity>
class PairSweep
{
public:
  using D = typename Density::Type;

  const DirectionPair* Pair;
  Density GetDensity;
  Colours GetColour;
  const float* ColourTable; // RGB per colour index
  float AmbientF[3];
  std::uint32_t* Obscurance; // fixed-point deficit sums, output extent
  std::int32_t* Spectral;    // fixed-point colour deficit sums, 3 per voxel
  double ObscuranceScale;    // fixed-point units per unit of deficit
  double SpectralScale;
  int KeyRange[2]; // first minor axis keys
  const ConstantLines<D>* Constant;
  D Common; // the most common value
  bool ByRuns; // sweep run by run (most neighbours equal), else voxel by voxel
  // Colour deficits of line j at bundle row r: ColourDeficit[j * LineStride + r * RowStride].
  // Row-major like the others, except along x where lines are scattered line by line.
  std::size_t ColourLineStride = 3, ColourRowStride = 3 * BundleSize;
  vtkSMPThreadLocal<BundleBuffers<D>> Buffers;

  void operator()(vtkIdType keyB0, vtkIdType keyB1)
  {
    const DirectionPair& p = *this->Pair;
    const int m = p.Line.Major;
    BundleBuffers<D>& buf = this->Buffers.Local();
    buf.Reserve(static_cast<std::size_t>(p.In.Hi(m) - p.In.Lo(m) + 1), WithColour,
      WithColour && !ColourByDensity);

    if (m == 0)
    {
      // Lines along x with neighbouring keys along z share the cache lines of their voxels
      // (a line changes slice every few voxels): sweep those one after the other.
      for (int keyA = this->KeyRange[0]; keyA <= this->KeyRange[1]; keyA += BundleSize)
      {
        for (int keyB = static_cast<int>(keyB0); keyB < keyB1; ++keyB)
        {
          this->SweepBundle(buf, keyA, keyB, std::min(BundleSize, this->KeyRange[1] - keyA + 1));
        }
      }
      return;
    }
    for (int keyB = static_cast<int>(keyB0); keyB < keyB1; ++keyB)
    {
      for (int keyA = this->KeyRange[0]; keyA <= this->KeyRange[1]; keyA += BundleSize)
      {
        this->SweepBundle(buf, keyA, keyB, std::min(BundleSize, this->KeyRange[1] - keyA + 1));
      }
    }
  }

private:
  void SweepBundle(BundleBuffers<D>& buf, int keyA0, int keyB, int count)
  {
    const DirectionPair& p = *this->Pair;
    const vtkObscuranceLineGeometry& line = p.Line;
    const int m = line.Major;
    const int a = line.Minor[0];
    const int b = line.Minor[1];
    const int maxSteps = p.Rho.GetMaxSteps();

    // Windows of the bundle's lines; only occluders within maxSteps of an output voxel
    // matter.  Rows where every line is inside are "full" rows.
    LineSpan spans[BundleSize];
    int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
    int fullLo = std::numeric_limits<int>::min(), fullHi = std::numeric_limits<int>::max();
    int fullOutLo = fullLo, fullOutHi = fullHi;
    for (int j = 0; j < count; ++j)
    {
      LineSpan& span = spans[j];
      span.R0 = span.G0 = 1; // nothing gathered until it is a candidate line
      span.R1 = span.G1 = 0;
      span.S0 = span.D0 = 1; // nothing written or scattered until swept
      span.S1 = span.D1 = 0;
      span.O0 = p.Out.Lo(m);
      span.O1 = p.Out.Hi(m);
      line.Clip(0, keyA0 + j, p.Out.Lo(a), p.Out.Hi(a), span.O0, span.O1);
      line.Clip(1, keyB, p.Out.Lo(b), p.Out.Hi(b), span.O0, span.O1);
      if (span.O0 > span.O1)
      {
        span.W0 = 1;
        span.W1 = 0;
        fullLo = std::numeric_limits<int>::max(); // no full rows in this bundle
        fullOutLo = std::numeric_limits<int>::max();
        continue;
      }
      span.W0 = std::max(p.In.Lo(m), span.O0 - maxSteps);
      span.W1 = std::min(p.In.Hi(m), span.O1 + maxSteps);
      line.Clip(0, keyA0 + j, p.In.Lo(a), p.In.Hi(a), span.W0, span.W1);
      line.Clip(1, keyB, p.In.Lo(b), p.In.Hi(b), span.W0, span.W1);
      lo = std::min(lo, span.W0);
      hi = std::max(hi, span.W1);
      fullLo = std::max(fullLo, span.W0);
      fullHi = std::min(fullHi, span.W1);
      fullOutLo = std::max(fullOutLo, span.O0);
      fullOutHi = std::min(fullOutHi, span.O1);
    }
    if (lo > hi)
    {
      return;
    }
    const std::uint32_t* rowLines = buf.RowLines.data(); // from row lo
    std::uint32_t candidates =
      this->Constant->CandidateLines(line, keyA0, keyB, lo, hi, buf.RowLines.data());
    if (count < BundleSize)
    {
      candidates &= (std::uint32_t(1) << count) - 1;
    }
    if (candidates == 0)
    {
      return;
    }
    // Where run by run, only the voxels from each line's first to its last of another
    // value are read: the ends are runs of the common value, known without reading them.
    int gatherLo = std::numeric_limits<int>::max(), gatherHi = std::numeric_limits<int>::min();
    int fullGatherLo = std::numeric_limits<int>::min();
    int fullGatherHi = std::numeric_limits<int>::max();
    {
      int first[BundleSize] = {}, last[BundleSize] = {}; // of another value, where run by run
      if (this->ByRuns)
      {
        std::uint32_t pending = candidates;
        for (int t = lo; pending != 0; ++t)
        {
          for (std::uint32_t now = rowLines[t - lo] & pending; now != 0; now &= now - 1)
          {
            first[__builtin_ctz(now)] = t;
          }
          pending &= ~rowLines[t - lo];
        }
        pending = candidates;
        for (int t = hi; pending != 0; --t)
        {
          for (std::uint32_t now = rowLines[t - lo] & pending; now != 0; now &= now - 1)
          {
            last[__builtin_ctz(now)] = t;
          }
          pending &= ~rowLines[t - lo];
        }
      }
      for (std::uint32_t lines = candidates; lines != 0; lines &= lines - 1)
      {
        const int j = __builtin_ctz(lines);
        LineSpan& span = spans[j];
        span.R0 = span.W0;
        span.R1 = span.W1;
        if (this->ByRuns)
        {
          span.R0 = std::max(span.R0, first[j]);
          span.R1 = std::min(span.R1, last[j]);
        }
        if (span.R0 > span.R1)
        {
          candidates &= ~(std::uint32_t(1) << j); // only the common value in its window
          continue;
        }
        span.G0 = std::max(span.W0, span.R0 - 1);
        span.G1 = std::min(span.W1, span.R1 + 1);
        gatherLo = std::min(gatherLo, span.G0);
        gatherHi = std::max(gatherHi, span.G1);
        fullGatherLo = std::max(fullGatherLo, span.G0);
        fullGatherHi = std::min(fullGatherHi, span.G1);
      }
    }
    if (candidates == 0)
    {
      return;
    }
    const int candidateLo = __builtin_ctz(candidates), candidateHi = 31 - __builtin_clz(candidates);

    // Gather.
    const vtkIdType inBase = static_cast<vtkIdType>(keyA0 - p.In.Lo(a)) * p.In.Stride[a] +
      static_cast<vtkIdType>(keyB - p.In.Lo(b)) * p.In.Stride[b];
    const vtkIdType inStep = p.In.Stride[a];
    if (m == 0)
    {
      // Along x a line is nearly contiguous in memory: copy line by line, a stream the
      // hardware prefetchers follow (row by row, the bundle's lines are 32 streams a row
      // apart, which they do not).
      const vtkIdType* delta = p.InDelta.data() - p.In.Lo(m);
      for (std::uint32_t lines = candidates; lines != 0; lines &= lines - 1)
      {
        const int j = __builtin_ctz(lines);
        const vtkIdType first = inBase + j * inStep;
        for (int t = spans[j].G0; t <= spans[j].G1; ++t)
        {
          const std::size_t slot = static_cast<std::size_t>(t - lo) * BundleSize + j;
          buf.Density[slot] = this->GetDensity(first + delta[t]);
          if (WithColour && !ColourByDensity)
          {
            buf.Colour[slot] = this->GetColour(first + delta[t]);
          }
        }
      }
    }
    else
    {
      // Across x the lines of a row are adjacent voxels: copy row by row.
      for (int t = gatherLo; t <= gatherHi; ++t)
      {
        const vtkIdType row = inBase + p.InDelta[t - p.In.Lo(m)];
        if (t + PrefetchDistance <= gatherHi)
        {
          const vtkIdType ahead = inBase + p.InDelta[t + PrefetchDistance - p.In.Lo(m)];
          __builtin_prefetch(this->GetDensity.Address(ahead + candidateLo * inStep));
          __builtin_prefetch(this->GetDensity.Address(ahead + candidateHi * inStep));
        }
        const std::size_t slot = static_cast<std::size_t>(t - lo) * BundleSize;
        D* density = buf.Density.data() + slot;
        vtkIdType* colour = WithColour && !ColourByDensity ? buf.Colour.data() + slot : nullptr;
        const bool full = t >= fullLo && t <= fullHi && t >= fullGatherLo && t <= fullGatherHi;
        for (int j = candidateLo; j <= candidateHi; ++j)
        {
          if (full || (t >= spans[j].G0 && t <= spans[j].G1))
          {
            density[j] = this->GetDensity(row + j * inStep);
            if (WithColour && !ColourByDensity)
            {
              colour[j] = this->GetColour(row + j * inStep);
            }
          }
        }
      }
    }

    // Sweep the lines.
    int touchedLo = std::numeric_limits<int>::max();
    int touchedHi = std::numeric_limits<int>::min();
    for (int j = 0; j < count; ++j)
    {
      LineSpan& span = spans[j];
      const int n = span.W1 - span.W0 + 1;
      if (n <= 0 || !((candidates >> j) & 1))
      {
        continue;
      }
      OccludedRange range{ maxSteps };
      if (p.Matrix.GetSize() == 0)
      {
        this->SweepRuns(buf, TabledOcclusion(this, buf, span, lo, j), n, span.R0 - span.W0,
          span.R1 - span.W0, range);
      }
      else if (this->ByRuns)
      {
        this->SweepRuns(buf, MatrixOcclusion(this, buf, span, lo, j), n, span.R0 - span.W0,
          span.R1 - span.W0, range);
      }
      else
      {
        const D* density = buf.Density.data() + Slot(span, lo, j, 0);
        int k = 1;
        while (k < n && density[static_cast<std::size_t>(k) * BundleSize] == density[0])
        {
          ++k;
        }
        if (k < n)
        {
          this->SweepVoxels(buf, MatrixOcclusion(this, buf, span, lo, j), n, range);
        }
      }
      if (range.Lo <= range.Hi)
      {
        // Only voxels with an occluder within reach can have a deficit.
        span.D0 = span.W0 + range.Lo;
        span.D1 = span.W0 + range.Hi;
        span.S0 = std::max(span.O0, span.D0);
        span.S1 = std::min(span.O1, span.D1);
        touchedLo = std::min(touchedLo, span.S0);
        touchedHi = std::max(touchedHi, span.S1);
      }
    }
    if (touchedLo <= touchedHi)
    {
      this->ScatterBundle(buf, spans, count, lo, keyA0, keyB, touchedLo, touchedHi, fullOutLo,
        fullOutHi);
    }
    this->ResetDeficits(buf, spans, count, lo);
  }

  /**
   * Adds the deficits of the bundle's lines at output positions [touchedLo, touchedHi] to
   * the accumulators; every line holds all its output positions in [fullOutLo, fullOutHi].
   */
  void ScatterBundle(const BundleBuffers<D>& buf, const LineSpan* spans, int count, int lo,
    int keyA0, int keyB, int touchedLo, int touchedHi, int fullOutLo, int fullOutHi)
  {
    const DirectionPair& p = *this->Pair;
    const int m = p.Line.Major;
    const int a = p.Line.Minor[0];
    const int b = p.Line.Minor[1];
    const vtkIdType outBase = static_cast<vtkIdType>(keyA0 - p.Out.Lo(a)) * p.Out.Stride[a] +
      static_cast<vtkIdType>(keyB - p.Out.Lo(b)) * p.Out.Stride[b];
    const vtkIdType outStep = p.Out.Stride[a];
    if (m == 0)
    {
      // Line by line, as gathered; lines never occluded add nothing.
      const vtkIdType* delta = p.OutDelta.data() - p.Out.Lo(m);
      for (int j = 0; j < count; ++j)
      {
        const vtkIdType first = outBase + j * outStep;
        const int o1 = spans[j].S1;
        for (int t = spans[j].S0; t <= o1; ++t)
        {
          if (t + 16 <= o1) // the line changes slice every few voxels: ask early
          {
            __builtin_prefetch(this->Obscurance + first + delta[t + 16], 1);
            if (WithColour)
            {
              __builtin_prefetch(this->Spectral + 3 * (first + delta[t + 16]), 1);
            }
          }
          this->Scatter(buf, static_cast<std::size_t>(t - lo) * BundleSize + j,
            this->ColourSlot(j, t - lo), first + delta[t]);
        }
      }
      return;
    }
    // Row by row: the lines of a row are adjacent voxels (lines never occluded add zeros).
    const float colourScale = static_cast<float>(this->SpectralScale);
    for (int t = touchedLo; t <= touchedHi; ++t)
    {
      const vtkIdType row = outBase + p.OutDelta[t - p.Out.Lo(m)];
      if (t + PrefetchDistance <= touchedHi)
      {
        const vtkIdType ahead = outBase + p.OutDelta[t + PrefetchDistance - p.Out.Lo(m)];
        for (int j = 0; j < count; j += 16)
        {
          __builtin_prefetch(this->Obscurance + ahead + j * outStep, 1);
        }
        __builtin_prefetch(this->Obscurance + ahead + (count - 1) * outStep, 1);
        if (WithColour)
        {
          for (int j = 0; j < count; j += 5)
          {
            __builtin_prefetch(this->Spectral + 3 * (ahead + j * outStep), 1);
          }
          __builtin_prefetch(this->Spectral + 3 * (ahead + (count - 1) * outStep) + 2, 1);
        }
      }
      const std::size_t slot = static_cast<std::size_t>(t - lo) * BundleSize;
      const std::uint32_t* deficit = buf.Deficit.data() + slot;
      const bool full = t >= fullOutLo && t <= fullOutHi;
      if (full && outStep == 1)
      {
        std::uint32_t* out = this->Obscurance + row;
        for (int j = 0; j < count; ++j) // contiguous: vectorised
        {
          out[j] += deficit[j];
        }
        if (WithColour)
        {
          // Lines never occluded hold zero deficits: the whole row is one contiguous run.
          const float* colourDeficit = buf.ColourDeficit.data() + 3 * slot;
          std::int32_t* spectral = this->Spectral + 3 * row;
          for (int i = 0; i < 3 * count; ++i)
          {
            spectral[i] += Round(colourDeficit[i] * colourScale);
          }
        }
        continue;
      }
      for (int j = 0; j < count; ++j)
      {
        if (t >= spans[j].S0 && t <= spans[j].S1)
        {
          this->Scatter(buf, slot + j, this->ColourSlot(j, t - lo), row + j * outStep);
        }
      }
    }
  }

  /// Fixed-point value of a colour deficit (rounded half away from zero).
  static std::int32_t Round(float q) { return static_cast<std::int32_t>(q + (q < 0 ? -0.5f : 0.5f)); }

  /// Adds the deficits of bundle slot `slot` (colour at `colourSlot`) to the accumulators
  /// of output voxel `voxel`.
  void Scatter(
    const BundleBuffers<D>& buf, std::size_t slot, std::size_t colourSlot, vtkIdType voxel)
  {
    this->Obscurance[voxel] += buf.Deficit[slot];
    if (WithColour)
    {
      const float colourScale = static_cast<float>(this->SpectralScale);
      const float* colourDeficit = buf.ColourDeficit.data() + colourSlot;
      for (int c = 0; c < 3; ++c)
      {
        this->Spectral[3 * voxel + c] += Round(colourDeficit[c] * colourScale);
      }
    }
  }

  /**
   * Zeroes what the sweeps of a bundle wrote, so that every bundle starts from zero
   * deficits (and a row scattered whole adds zeros for the lines not swept).
   */
  void ResetDeficits(BundleBuffers<D>& buf, const LineSpan* spans, int count, int lo)
  {
    const bool alongX = this->Pair->Line.Major == 0;
    int from = std::numeric_limits<int>::max(), to = std::numeric_limits<int>::min();
    for (int j = 0; j < count; ++j)
    {
      const LineSpan& span = spans[j];
      if (span.D0 > span.D1)
      {
        continue;
      }
      from = std::min(from, span.D0);
      to = std::max(to, span.D1);
      if (WithColour && alongX) // line by line
      {
        float* colour = buf.ColourDeficit.data() + this->ColourSlot(j, span.D0 - lo);
        std::fill(colour, colour + 3 * static_cast<std::size_t>(span.D1 - span.D0 + 1), 0.0f);
      }
    }
    if (from > to)
    {
      return;
    }
    const std::size_t first = static_cast<std::size_t>(from - lo) * BundleSize;
    const std::size_t last = static_cast<std::size_t>(to - lo + 1) * BundleSize;
    std::fill(buf.Deficit.begin() + first, buf.Deficit.begin() + last, 0u);
    if (WithColour && !alongX)
    {
      std::fill(buf.ColourDeficit.begin() + 3 * first, buf.ColourDeficit.begin() + 3 * last, 0.0f);
    }
  }

  /// Where the colour deficits of line j at bundle row `row` are.
  std::size_t ColourSlot(int j, int row) const
  {
    return static_cast<std::size_t>(j) * this->ColourLineStride +
      static_cast<std::size_t>(row) * this->ColourRowStride;
  }

  /// Where line j's voxel at window position k is, in the bundle buffers.
  static std::size_t Slot(const LineSpan& span, int lo, int j, int k)
  {
    return static_cast<std::size_t>(span.W0 - lo + k) * BundleSize + j;
  }

  /// Index of the colour of the voxel at `slot` in the colour table.
  vtkIdType ColourAt(const BundleBuffers<D>& buf, std::size_t slot) const
  {
    if constexpr (ColourByDensity)
    {
      return static_cast<vtkIdType>(buf.Density[slot]) -
        static_cast<vtkIdType>(std::numeric_limits<D>::lowest());
    }
    else
    {
      return buf.Colour[slot];
    }
  }

  /// What the occlusion functors share: line j's buffers, from its first window position.
  struct LineBuffers
  {
    const PairSweep* Sweep;
    const BundleBuffers<D>* Buffers;
    std::size_t Base;       // slot of window position 0
    std::uint32_t* Deficit; // at Base, stride BundleSize
    float* ColourDeficit;   // of window position 0, stride ColourStride; null without colour
    std::size_t ColourStride;

    LineBuffers(const PairSweep* sweep, BundleBuffers<D>& buf, const LineSpan& span, int lo, int j)
      : Sweep(sweep)
      , Buffers(&buf)
      , Base(Slot(span, lo, j, 0))
      , Deficit(buf.Deficit.data() + Base)
      , ColourDeficit(
          WithColour ? buf.ColourDeficit.data() + sweep->ColourSlot(j, span.W0 - lo) : nullptr)
      , ColourStride(sweep->ColourRowStride)
    {
    }

    /// Colour table entry of the voxel at window position k.
    const float* ColourOf(int k) const
    {
      return this->Sweep->ColourTable +
        3 * this->Sweep->ColourAt(*this->Buffers, this->Base + static_cast<std::size_t>(k) * BundleSize);
    }

    void Colour(int at, int by, float rho, float occluded) const
    {
      const float* rgb = this->ColourOf(by);
      float* colourDeficit =
        this->ColourDeficit + static_cast<std::size_t>(at) * this->ColourStride;
      for (int c = 0; c < 3; ++c)
      {
        colourDeficit[c] += this->Sweep->AmbientF[c] * occluded - rho * rgb[c];
      }
    }
  };

  /// Occlusions by the RhoTable, for lines too long for an OcclusionMatrix.
  struct TabledOcclusion : LineBuffers
  {
    const int* OffsetA; // by window position
    const int* OffsetB;

    TabledOcclusion(const PairSweep* sweep, BundleBuffers<D>& buf, const LineSpan& span, int lo, int j)
      : LineBuffers(sweep, buf, span, lo, j)
      , OffsetA(sweep->Pair->Line.Offset[0].data() + (span.W0 - sweep->Pair->Line.Lo))
      , OffsetB(sweep->Pair->Line.Offset[1].data() + (span.W0 - sweep->Pair->Line.Lo))
    {
    }

    /// Voxels [first, last] (window positions) occluded by `behind` and `ahead` (-1: none);
    /// behind first, as MatrixOcclusion, so that the colour sums round alike.
    void Run(int first, int last, int behind, int ahead) const
    {
      const ReachedParts parts(first, last, behind, ahead, this->Sweep->Pair->Rho.GetMaxSteps());
      this->AddPart(first, parts.BehindTo, behind); // each part empty without its occluder
      this->AddPart(parts.AheadFrom, last, ahead);
    }

    /// Voxels [first, last] occluded by `by`.
    void AddPart(int first, int last, int by) const
    {
      for (int i = first; i <= last; ++i)
      {
        const RhoTable::Entry e = this->Sweep->Pair->Rho.Lookup(std::abs(by - i),
          std::abs(this->OffsetA[by] - this->OffsetA[i]),
          std::abs(this->OffsetB[by] - this->OffsetB[i]));
        this->Deficit[static_cast<std::size_t>(i) * BundleSize] += e.Deficit;
        if (WithColour)
        {
          this->Colour(i, by, e.Rho, e.Occluded);
        }
      }
    }
  };

  /// Occlusions by the OcclusionMatrix: a run occluded by one voxel reads a contiguous row.
  struct MatrixOcclusion : LineBuffers
  {
    std::size_t Size;   // of the matrix
    std::size_t Origin; // cell of window positions (0, 0)

    MatrixOcclusion(const PairSweep* sweep, BundleBuffers<D>& buf, const LineSpan& span, int lo, int j)
      : LineBuffers(sweep, buf, span, lo, j)
      , Size(static_cast<std::size_t>(sweep->Pair->Matrix.GetSize()))
    {
      const std::size_t w =
        static_cast<std::size_t>(span.W0 - sweep->Pair->In.Lo(sweep->Pair->Line.Major));
      this->Origin = w * this->Size + w;
    }

    /// Row of occluder `by` (a window position), indexed by window position.
    std::size_t Row(int by) const
    {
      return this->Origin + static_cast<std::size_t>(by) * this->Size;
    }

    /// Voxel `at` occluded by voxel `by`.
    void Voxel(int at, int by) const
    {
      const OcclusionMatrix& matrix = this->Sweep->Pair->Matrix;
      const std::size_t cell = this->Row(by) + static_cast<std::size_t>(at);
      this->Deficit[static_cast<std::size_t>(at) * BundleSize] += matrix.GetDeficit()[cell];
      if (WithColour)
      {
        this->Colour(at, by, matrix.GetRho()[cell], matrix.GetOccluded()[cell]);
      }
    }

    /// Voxels [first, last] occluded by `behind` and `ahead` (-1: none).  The colour sums
    /// add behind first, then ahead, like the TabledOcclusion, so that floats round alike.
    void Run(int first, int last, int behind, int ahead) const
    {
      // Only voxels within reach of an occluder get a deficit (the table is zero beyond).
      const ReachedParts parts(first, last, behind, ahead, this->Sweep->Pair->Rho.GetMaxSteps());
      const int behindTo = parts.BehindTo, aheadFrom = parts.AheadFrom;
      if (behind >= 0 && ahead >= 0 && aheadFrom <= behindTo + 1) // together, all of the run
      {
        const std::uint32_t* table = this->Sweep->Pair->Matrix.GetDeficit();
        const std::uint32_t* __restrict fromBehind = table + this->Row(behind);
        const std::uint32_t* __restrict fromAhead = table + this->Row(ahead);
        std::uint32_t* __restrict deficit = this->Deficit;
        for (int i = first; i <= last; ++i)
        {
          deficit[static_cast<std::size_t>(i) * BundleSize] += fromBehind[i] + fromAhead[i];
        }
      }
      else
      {
        if (behind >= 0)
        {
          this->AddRow(first, behindTo, behind);
        }
        if (ahead >= 0)
        {
          this->AddRow(aheadFrom, last, ahead);
        }
      }
      if (WithColour)
      {
        if (behind >= 0)
        {
          this->ColourRun(first, behindTo, behind);
        }
        if (ahead >= 0)
        {
          this->ColourRun(aheadFrom, last, ahead);
        }
      }
    }

    /// Deficits of voxels [first, last] occluded by `by` alone.
    void AddRow(int first, int last, int by) const
    {
      const std::uint32_t* __restrict from = this->Sweep->Pair->Matrix.GetDeficit() + this->Row(by);
      std::uint32_t* __restrict deficit = this->Deficit;
      for (int i = first; i <= last; ++i)
      {
        deficit[static_cast<std::size_t>(i) * BundleSize] += from[i];
      }
    }

    void ColourRun(int first, int last, int by) const
    {
      const OcclusionMatrix& matrix = this->Sweep->Pair->Matrix;
      const float* __restrict rho = matrix.GetRho() + this->Row(by);
      const float* __restrict occluded = matrix.GetOccluded() + this->Row(by);
      const float* rgb = this->ColourOf(by);
      const float ambient[3] = { this->Sweep->AmbientF[0], this->Sweep->AmbientF[1],
        this->Sweep->AmbientF[2] };
      const float colour[3] = { rgb[0], rgb[1], rgb[2] };
      float* __restrict colourDeficit = this->ColourDeficit;
      const std::size_t stride = this->ColourStride;
      for (int i = first; i <= last; ++i)
      {
        float* cd = colourDeficit + static_cast<std::size_t>(i) * stride;
        for (int c = 0; c < 3; ++c)
        {
          cd[c] += ambient[c] * occluded[i] - rho[i] * colour[c];
        }
      }
    }
  };

  /**
   * The sweep of SweepRuns with every voxel its own stack entry: faster where runs are
   * short (noisy volumes).
   */
  void SweepVoxels(
    BundleBuffers<D>& buf, const MatrixOcclusion& occlusion, int n, OccludedRange& range)
  {
    const D* density = buf.Density.data() + occlusion.Base;
    D* stackValue = buf.StackValue.data();
    int* stackPosition = buf.StackEnd.data();
    int* stackBehind = buf.StackBehind.data();
    int top = 0;
    for (int k = 0; k < n; ++k)
    {
      const D value = density[static_cast<std::size_t>(k) * BundleSize];
      if (IsNaN(value))
      {
        continue;
      }
      while (top > 0 && stackValue[top - 1] < value)
      {
        --top;
        occlusion.Voxel(stackPosition[top], k);
        range.Add(stackPosition[top], stackPosition[top], -1, k);
      }
      int behind = -1;
      if (top > 0)
      {
        behind = stackValue[top - 1] > value ? stackPosition[top - 1] : stackBehind[top - 1];
      }
      if (behind >= 0)
      {
        occlusion.Voxel(k, behind);
        range.Add(k, k, behind, -1);
      }
      stackValue[top] = value;
      stackPosition[top] = k;
      stackBehind[top++] = behind;
    }
  }

  /**
   * One stack sweep of a line serves both directions.  The stack holds runs of equal voxels
   * still waiting for an occluder ahead, densities non-increasing from bottom to top: a
   * denser voxel is the nearest occluder ahead of every voxel of the runs it pops, and once
   * they are popped, the entry below is the nearest occluder behind it (an equal entry
   * passes on its own).  Every voxel of a run has the same nearest occluders, so a run is
   * pushed and popped once and its voxels get their contributions in one branch-free loop
   * (most of a sparse volume is long runs of empty voxels).  One pass instead of two halves
   * the unpredictable pop branches, which are most of the cost on noisy volumes.
   *
   * Window positions before `gathered0` and after `gathered1` hold the common value: two
   * runs, pushed without reading them (only their ends, which can be the occluders of
   * the voxels within, were gathered, for their colour).  `range` gathers the voxels that
   * can have a deficit, the only ones scattered.
   */
  template <typename Occlusion>
  void SweepRuns(BundleBuffers<D>& buf, const Occlusion& occlusion, int n, int gathered0,
    int gathered1, OccludedRange& range)
  {
    const D* density = buf.Density.data() + occlusion.Base;
    D* stackValue = buf.StackValue.data();
    int* stackStart = buf.StackStart.data();
    int* stackEnd = buf.StackEnd.data();
    int* stackBehind = buf.StackBehind.data(); // nearest occluder behind, -1 for none
    int top = 0;
    // Run [start, end] of `value`: pops the lighter entries (it occludes them ahead), then
    // waits on the stack.
    auto push = [&](D value, int start, int end) OBSCURANCE_INLINE_LAMBDA {
      while (top > 0 && stackValue[top - 1] < value)
      {
        --top;
        occlusion.Run(stackStart[top], stackEnd[top], stackBehind[top], start);
        range.Add(stackStart[top], stackEnd[top], stackBehind[top], start);
      }
      int behind = -1;
      if (top > 0)
      {
        behind = stackValue[top - 1] > value ? stackEnd[top - 1] : stackBehind[top - 1];
      }
      stackValue[top] = value;
      stackStart[top] = start;
      stackEnd[top] = end;
      stackBehind[top++] = behind;
    };
    if (gathered0 > 0)
    {
      push(this->Common, 0, gathered0 - 1); // not gathered: the common value
    }
    int k = gathered0;
    const int end = gathered1 + 1;
    while (k < end)
    {
      const D value = density[static_cast<std::size_t>(k) * BundleSize];
      if (IsNaN(value)) // NaN never occludes and is never occluded (and ends runs)
      {
        ++k;
        continue;
      }
      const int start = k++;
      while (k < end && density[static_cast<std::size_t>(k) * BundleSize] == value)
      {
        ++k;
      }
      push(value, start, k - 1);
    }
    if (end < n)
    {
      push(this->Common, end, n - 1);
    }
    // What is left is open ahead.
    while (top > 0)
    {
      --top;
      if (stackBehind[top] >= 0)
      {
        occlusion.Run(stackStart[top], stackEnd[top], stackBehind[top], -1);
        range.Add(stackStart[top], stackEnd[top], stackBehind[top], -1);
      }
    }
  }
};

/// Runs all direction pairs for one density/colour source.
struct SweepSettings
{
  const std::vector<glm::dvec3>* Directions;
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
  vtkImageObscurance* Filter;
};

template <bool SpectralOn, bool ColourByDensity, typename Density, typename Colours>
bool SweepAll(const SweepSettings& s, Density density, Colours colours)
{
  const auto& directions = *s.Directions;
  const std::size_t pairs = directions.size() / 2;
  const glm::dvec3 spacing(s.Spacing[0], s.Spacing[1], s.Spacing[2]);
  DirectionPair pair;
  pair.In.Set(s.InExtent);
  pair.Out.Set(s.OutExtent);
  ConstantLines<typename Density::Type> constant;
  constant.Build(pair.In, density);
  for (std::size_t d = 0; d < pairs; ++d)
  {
    const glm::dvec3 u = directions[2 * d];
    const int m = vtkObscuranceLineGeometry::MajorAxis(u / spacing);
    pair.Line.Build(u, spacing, pair.In.Lo(m), pair.In.Hi(m));
    const vtkObscuranceLineGeometry& line = pair.Line;
    const int a = line.Minor[0];
    const int b = line.Minor[1];

    const double stepsLimit = std::floor(s.MaxDistance / s.Spacing[m]);
    const int maxSteps = static_cast<int>(
      std::min<double>(stepsLimit, pair.In.Hi(m) - pair.In.Lo(m)));
    pair.Rho.Build(line, s.Spacing, s.MaxDistance, s.Function, maxSteps, s.ObscuranceScale);
    pair.Matrix.Build(pair.Rho, line, pair.In.Hi(m) - pair.In.Lo(m) + 1, SpectralOn);

    pair.InDelta.resize(pair.In.Hi(m) - pair.In.Lo(m) + 1);
    for (int t = pair.In.Lo(m); t <= pair.In.Hi(m); ++t)
    {
      pair.InDelta[t - pair.In.Lo(m)] = (t - pair.In.Lo(m)) * pair.In.Stride[m] +
        static_cast<vtkIdType>(line.OffsetAt(0, t)) * pair.In.Stride[a] +
        static_cast<vtkIdType>(line.OffsetAt(1, t)) * pair.In.Stride[b];
    }
    pair.OutDelta.resize(pair.Out.Hi(m) - pair.Out.Lo(m) + 1);
    for (int t = pair.Out.Lo(m); t <= pair.Out.Hi(m); ++t)
    {
      pair.OutDelta[t - pair.Out.Lo(m)] = (t - pair.Out.Lo(m)) * pair.Out.Stride[m] +
        static_cast<vtkIdType>(line.OffsetAt(0, t)) * pair.Out.Stride[a] +
        static_cast<vtkIdType>(line.OffsetAt(1, t)) * pair.Out.Stride[b];
    }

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
    if (m == 0)
    {
      sweep.ColourLineStride = 3 * static_cast<std::size_t>(pair.In.Hi(m) - pair.In.Lo(m) + 1);
      sweep.ColourRowStride = 3;
    }
    sweep.Common = constant.GetCommonValue();
    // Runs of equal voxels as stack entries pay where they are long: 4 voxels on average.
    sweep.ByRuns = constant.GetEqualNeighbours() >= 0.75;
    vtkSMPTools::For(pair.Out.Lo(b) - maxB, pair.Out.Hi(b) - minB + 1, sweep);

    s.Filter->UpdateProgress(static_cast<double>(d + 1) / pairs);
    if (s.Filter->GetAbortExecute())
    {
      return false;
    }
  }
  return true;
}

/**
 * The accumulators are fixed point: integer sums are exact and do not depend on the order
 * of the directions.  The scale spends the whole 32-bit range on the largest possible sum,
 * so that even 2562 directions keep the mean within about 1e-9 of the exact value.
 */
double ObscuranceScaleFor(std::size_t directions)
{
  const double n = static_cast<double>(directions);
  // Each direction adds at most round(scale) (the tabulated 1 - rho is at most 1); the
  // margin covers that rounding for any number of directions.
  return 4294967295.0 * (1.0 - 1e-5) / n;
}

double SpectralScaleFor(
  const std::vector<float>& colours, const double* ambient, std::size_t directions)
{
  double largest = 0.0;
  for (float c : colours)
  {
    largest = std::max(largest, static_cast<double>(std::abs(c)));
  }
  double bound = 0.0; // |ambient - rho C| for one direction
  for (int c = 0; c < 3; ++c)
  {
    bound = std::max(bound, std::abs(ambient[c]) + largest);
  }
  const double n = static_cast<double>(directions);
  return bound > 0.0 ? 2147483647.0 * (1.0 - 1e-5) / (n * bound) : 1.0;
}

/// A zero-filled buffer that becomes a vtkFloatArray's storage once the sums are converted.
/// Large buffers are aligned to and advised for 2 MiB pages: sweeps along z touch a new 4 KiB
/// page every voxel, which overflows the TLB.
void* AllocateAccumulators(vtkIdType values)
{
  const std::size_t bytes = static_cast<std::size_t>(values) * sizeof(float);
#ifdef MADV_HUGEPAGE
  constexpr std::size_t HugePage = std::size_t(2) << 20;
  if (bytes >= HugePage)
  {
    const std::size_t rounded = (bytes + HugePage - 1) / HugePage * HugePage;
    if (void* buffer = std::aligned_alloc(HugePage, rounded))
    {
      madvise(buffer, rounded, MADV_HUGEPAGE); // only advice: failure leaves small pages
      std::memset(buffer, 0, bytes);
      return buffer;
    }
  }
#endif
  return std::calloc(bytes / sizeof(float), sizeof(float));
}

/// Picks density and colour sources for the scalar type and mode, then sweeps.
struct Dispatcher
{
  SweepSettings Settings;
  int Mode;
  vtkPiecewiseFunction* Opacity;
  vtkColorTransferFunction* Colour;
  int Stride;
  std::vector<float> OpacityValues; // per voxel or per value
  std::vector<float> ColourValues;  // RGB per voxel or per value
  vtkIdType NaNCount = 0;

  template <typename T>
  bool Run(const T* scalars, vtkIdType voxels)
  {
    this->CountNaN(scalars, voxels);
    if (this->Colour)
    {
      this->BuildColours(scalars, voxels);
      this->Settings.ColourTable = this->ColourValues.data();
      this->Settings.SpectralScale = SpectralScaleFor(this->ColourValues,
        this->Settings.Ambient, this->Settings.Directions->size());
      return this->RunWithColours<true>(scalars, voxels);
    }
    return this->RunWithColours<false>(scalars, voxels);
  }

private:
  template <bool SpectralOn, typename T>
  bool RunWithColours(const T* scalars, vtkIdType voxels)
  {
    const ColourIndex<T> colours{ scalars, this->Stride };
    if (this->Mode == vtkImageObscurance::Intensity)
    {
      // An 8/16-bit intensity is its own colour-table index: no colour gather.
      return SweepAll<SpectralOn, UsesLookupTable<T>()>(
        this->Settings, IntensityDensity<T>{ scalars, this->Stride }, colours);
    }
    this->BuildOpacities(scalars, voxels);
    if constexpr (UsesLookupTable<T>())
    {
      return SweepAll<SpectralOn, false>(this->Settings,
        TableDensity<T>{ scalars, this->Stride, this->OpacityValues.data() }, colours);
    }
    else
    {
      return SweepAll<SpectralOn, false>(
        this->Settings, ArrayDensity{ this->OpacityValues.data() }, colours);
    }
  }

  template <typename T>
  void CountNaN(const T* scalars, vtkIdType voxels)
  {
    if constexpr (std::is_integral<T>::value)
    {
      return;
    }
    std::atomic<vtkIdType> count(0);
    const int stride = this->Stride;
    vtkSMPTools::For(0, voxels, [&](vtkIdType begin, vtkIdType end) {
      vtkIdType local = 0;
      for (vtkIdType i = begin; i < end; ++i)
      {
        local += IsNaN(scalars[i * stride]) ? 1 : 0;
      }
      count += local;
    });
    this->NaNCount = count;
  }

  /// Evaluates `value -> out[0..width)` for every value (8/16-bit) or every voxel.
  template <typename T, typename Evaluate>
  void Tabulate(const T* scalars, vtkIdType voxels, int width, std::vector<float>& out,
    Evaluate evaluate)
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
    vtkSMPTools::For(0, voxels, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        evaluate(static_cast<double>(scalars[i * stride]), out.data() + i * width);
      }
    });
  }

  template <typename T>
  void BuildOpacities(const T* scalars, vtkIdType voxels)
  {
    // In VTK 9.1 GetValue and GetColor only read the nodes, so the threads may share them.
    vtkPiecewiseFunction* opacity = this->Opacity;
    this->Tabulate(scalars, voxels, 1, this->OpacityValues, [opacity](double value, float* out) {
      *out = std::isnan(value) ? std::numeric_limits<float>::quiet_NaN()
                               : static_cast<float>(opacity->GetValue(value));
    });
  }

  template <typename T>
  void BuildColours(const T* scalars, vtkIdType voxels)
  {
    vtkColorTransferFunction* colour = this->Colour;
    this->Tabulate(scalars, voxels, 3, this->ColourValues, [colour](double value, float* out) {
      double c[3] = { 0, 0, 0 };
      if (!std::isnan(value))
      {
        colour->GetColor(value, c);
      }
      for (int j = 0; j < 3; ++j)
      {
        out[j] = static_cast<float>(c[j]);
      }
    });
  }
};

bool IsFinite(double value)
{
  return std::isfinite(value);
}
} // namespace

//------------------------------------------------------------------------------
vtkImageObscurance::vtkImageObscurance()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkImageObscurance::~vtkImageObscurance()
{
  this->SetOpacityTransferFunction(nullptr);
  this->SetColorTransferFunction(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkImageObscurance::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->OpacityTransferFunction)
  {
    time = std::max(time, this->OpacityTransferFunction->GetMTime());
  }
  if (this->ColorTransferFunction)
  {
    time = std::max(time, this->ColorTransferFunction->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
void vtkImageObscurance::SetMaxDistance(double dmax)
{
  if (this->MaxDistance != dmax || this->AutomaticMaxDistance)
  {
    this->MaxDistance = dmax;
    this->AutomaticMaxDistance = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkImageObscurance::GetDistanceFunctionAsString()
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
bool vtkImageObscurance::GetDirections(int count, vtkDoubleArray* directions)
{
  if (!directions)
  {
    return false;
  }
  directions->SetNumberOfComponents(3);
  directions->SetNumberOfTuples(0);
  const std::vector<glm::dvec3> generated = vtkObscuranceDirections::Generate(count);
  if (generated.empty())
  {
    return false;
  }
  directions->SetNumberOfTuples(static_cast<vtkIdType>(generated.size()));
  for (std::size_t i = 0; i < generated.size(); ++i)
  {
    directions->SetTuple3(static_cast<vtkIdType>(i), generated[i].x, generated[i].y, generated[i].z);
  }
  return true;
}

//------------------------------------------------------------------------------
double vtkImageObscurance::ResolveMaxDistance(const double spacing[3]) const
{
  if (!this->AutomaticMaxDistance)
  {
    return this->MaxDistance;
  }
  return 64.0 * std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
}

//------------------------------------------------------------------------------
bool vtkImageObscurance::ValidateParameters(const double spacing[3])
{
  if (!vtkObscuranceDirections::IsValidCount(this->NumberOfDirections))
  {
    vtkErrorMacro("NumberOfDirections must be 12, 42, 162, 642 or 2562, not "
      << this->NumberOfDirections);
    return false;
  }
  for (int j = 0; j < 3; ++j)
  {
    if (!(spacing[j] > 0.0) || !IsFinite(spacing[j]))
    {
      vtkErrorMacro("Input spacing must be positive and finite, got ("
        << spacing[0] << ", " << spacing[1] << ", " << spacing[2] << ")");
      return false;
    }
  }
  const double dmax = this->ResolveMaxDistance(spacing);
  if (!(dmax > 0.0) || !IsFinite(dmax))
  {
    vtkErrorMacro("MaxDistance must be positive and finite, got " << dmax);
    return false;
  }
  if (this->DensityMode == Opacity && !this->OpacityTransferFunction)
  {
    vtkErrorMacro("DensityMode is Opacity but no OpacityTransferFunction is set");
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    if (!IsFinite(this->AmbientColor[c]))
    {
      vtkErrorMacro("AmbientColor must be finite");
      return false;
    }
  }
  if (this->InputComponent < 0)
  {
    vtkErrorMacro("InputComponent must be non-negative, got " << this->InputComponent);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkImageObscurance::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageObscurance::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int whole[6];
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  // A piece asked for by number becomes its extent (see vtkObscurancePieceRequest.h).
  vtkObscurancePieceRequest::ResolveOutputExtent(outInfo, whole, extent);
  double spacing[3] = { 1, 1, 1 };
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  // Occluders farther than dmax do not count, so a halo of dmax gives exact pieces.
  const double dmax = this->ResolveMaxDistance(spacing);
  for (int j = 0; j < 3; ++j)
  {
    // In 64 bits: a halo as long as an axis of 2^31 voxels must not overflow an int.
    const double size = static_cast<double>(whole[2 * j + 1]) - whole[2 * j];
    double halo = (spacing[j] > 0 && dmax > 0) ? std::ceil(dmax / spacing[j]) : size;
    halo = std::isfinite(halo) ? std::max(0.0, std::min(halo, size)) : std::max(0.0, size);
    const long long h = static_cast<long long>(halo);
    extent[2 * j] = static_cast<int>(std::max<long long>(whole[2 * j], extent[2 * j] - h));
    extent[2 * j + 1] =
      static_cast<int>(std::min<long long>(whole[2 * j + 1], extent[2 * j + 1] + h));
  }
  vtkObscurancePieceRequest::RequestInputExtent(inInfo, extent);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageObscurance::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  this->NumberOfNaNVoxels = 0;
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkImageData");
    return 0;
  }
  output->Initialize();

  int outExtent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outExtent);
  const int* inExtent = input->GetExtent();
  for (int j = 0; j < 3; ++j)
  {
    if (inExtent[2 * j] > inExtent[2 * j + 1] || outExtent[2 * j] > outExtent[2 * j + 1])
    {
      vtkErrorMacro("Input has no voxels (zero-length axis " << j << ")");
      return 0;
    }
    if (outExtent[2 * j] < inExtent[2 * j] || outExtent[2 * j + 1] > inExtent[2 * j + 1])
    {
      vtkErrorMacro("Input extent does not cover the requested output extent");
      return 0;
    }
    // Line keys and windows are sums of up to three indices in int: keep them in range.
    if (inExtent[2 * j] < -MaxIndex || inExtent[2 * j + 1] > MaxIndex)
    {
      vtkErrorMacro("Input extent [" << inExtent[2 * j] << ", " << inExtent[2 * j + 1]
                                     << "] on axis " << j << " exceeds the supported indices +-"
                                     << MaxIndex);
      return 0;
    }
  }

  double spacing[3];
  input->GetSpacing(spacing);
  if (!this->ValidateParameters(spacing))
  {
    return 0;
  }
  const double dmax = this->ResolveMaxDistance(spacing);
  if (this->AutomaticMaxDistance)
  {
    this->MaxDistance = dmax; // report the value used, without touching MTime
  }

  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!scalars)
  {
    vtkErrorMacro("No input array to process (set point scalars or SetInputArrayToProcess)");
    return 0;
  }
  if (this->InputComponent >= scalars->GetNumberOfComponents())
  {
    vtkErrorMacro("InputComponent " << this->InputComponent << " does not exist: the array '"
                                    << (scalars->GetName() ? scalars->GetName() : "")
                                    << "' has " << scalars->GetNumberOfComponents()
                                    << " components");
    return 0;
  }
  const vtkIdType inVoxels = input->GetNumberOfPoints();
  if (scalars->GetNumberOfTuples() != inVoxels)
  {
    vtkErrorMacro("The input array must have one tuple per point");
    return 0;
  }

  // Lines are swept over the whole input extent; each line's window is limited to dmax
  // around the output voxels it carries, so a larger input costs nothing extra.
  SweepSettings settings;
  std::copy(inExtent, inExtent + 6, settings.InExtent);
  std::copy(outExtent, outExtent + 6, settings.OutExtent);

  const vtkIdType outVoxels = static_cast<vtkIdType>(outExtent[1] - outExtent[0] + 1) *
    (outExtent[3] - outExtent[2] + 1) * (outExtent[5] - outExtent[4] + 1);
  output->SetExtent(outExtent);
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(spacing);
  output->SetDirectionMatrix(input->GetDirectionMatrix());

  // Fixed-point sums first; they become the float outputs in place (same 4 bytes a value).
  const bool colourOn = this->ColorTransferFunction != nullptr;
  std::unique_ptr<void, decltype(&std::free)> sums(AllocateAccumulators(outVoxels), &std::free);
  std::unique_ptr<void, decltype(&std::free)> colourSums(
    colourOn ? AllocateAccumulators(3 * outVoxels) : nullptr, &std::free);
  if (!sums || (colourOn && !colourSums))
  {
    vtkErrorMacro("Cannot allocate the output for " << outVoxels << " voxels");
    return 0;
  }

  const std::vector<glm::dvec3> directions =
    vtkObscuranceDirections::Generate(this->NumberOfDirections);
  settings.Directions = &directions;
  std::copy(spacing, spacing + 3, settings.Spacing);
  settings.MaxDistance = dmax;
  settings.Function = this->DistanceFunction;
  settings.ColourTable = nullptr;
  settings.Ambient = this->AmbientColor;
  settings.Obscurance = static_cast<std::uint32_t*>(sums.get());
  settings.Spectral = static_cast<std::int32_t*>(colourSums.get());
  settings.ObscuranceScale = ObscuranceScaleFor(directions.size());
  settings.SpectralScale = 1.0;
  settings.Filter = this;

  Dispatcher dispatcher;
  dispatcher.Settings = settings;
  dispatcher.Mode = this->DensityMode;
  dispatcher.Opacity = this->OpacityTransferFunction;
  dispatcher.Colour = this->ColorTransferFunction;
  dispatcher.Stride = scalars->GetNumberOfComponents();

  bool completed = false;
  try
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(completed = dispatcher.Run(
                         static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)) +
                           this->InputComponent,
                         inVoxels));
      default:
        vtkErrorMacro("Unsupported scalar type " << scalars->GetDataTypeAsString());
        return 0;
    }
  }
  catch (const std::bad_alloc&)
  {
    // Per-voxel opacities or colours of a wide-type input (see the class's memory warning).
    vtkErrorMacro("Cannot allocate the working memory for " << inVoxels << " input voxels");
    output->Initialize();
    return 0;
  }
  this->NumberOfNaNVoxels = dispatcher.NaNCount;
  if (!completed)
  {
    output->Initialize();
    return 1; // aborted: no result, no error
  }
  if (this->NumberOfNaNVoxels > 0)
  {
    vtkWarningMacro(<< this->NumberOfNaNVoxels
                    << " NaN voxels: they never occlude and get obscurance 1");
  }

  // The sums hold sum(1 - rho) (and sum(ambient - rho C)); the results are one (the
  // ambient colour) minus their means.  Converted in place, through memcpy to stay within
  // the aliasing rules.
  const double nd = static_cast<double>(directions.size());
  const double obscuranceUnit = 1.0 / (dispatcher.Settings.ObscuranceScale * nd);
  const double colourUnit = 1.0 / (dispatcher.Settings.SpectralScale * nd);
  char* o = static_cast<char*>(sums.get());
  char* w = static_cast<char*>(colourSums.get());
  const double* ambient = this->AmbientColor;
  vtkSMPTools::For(0, outVoxels, [&](vtkIdType begin, vtkIdType end) {
    // Locals: the byte stores below could otherwise alias every captured value.
    char* const out = o + 4 * begin;
    char* const colourOut = w ? w + 12 * begin : nullptr;
    const double unit = obscuranceUnit, cUnit = colourUnit;
    const double base[3] = { ambient[0], ambient[1], ambient[2] };
    const vtkIdType n = end - begin;
    // Vectorised: in chunks through local arrays, the sums converted in two signed halves,
    // and negative results (rounding) cleared by their sign bit, without a branch.
    constexpr vtkIdType Chunk = 256;
    std::uint32_t sums[Chunk];
    std::int32_t values[Chunk];
    for (vtkIdType i0 = 0; i0 < n; i0 += Chunk)
    {
      const int count = static_cast<int>(std::min(Chunk, n - i0));
      std::memcpy(sums, out + 4 * i0, 4 * count);
      for (int i = 0; i < count; ++i)
      {
        const double mean = static_cast<std::int32_t>(sums[i] >> 1) * (2 * unit) +
          static_cast<std::int32_t>(sums[i] & 1) * unit;
        const float open = static_cast<float>(1.0 - mean);
        std::int32_t bits;
        std::memcpy(&bits, &open, 4);
        values[i] = bits & ~(bits >> 31);
      }
      std::memcpy(out + 4 * i0, values, 4 * count);
    }
    for (vtkIdType i = 0; colourOut && i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        std::int32_t colourSum;
        std::memcpy(&colourSum, colourOut + 4 * (3 * i + c), 4);
        const float colour = static_cast<float>(base[c] - colourSum * cUnit);
        std::memcpy(colourOut + 4 * (3 * i + c), &colour, 4);
      }
    }
  });
  vtkNew<vtkFloatArray> obscurance;
  obscurance->SetName("Obscurance");
  obscurance->SetArray(static_cast<float*>(sums.release()), outVoxels, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  if (this->PassInputArrays)
  {
    vtkObscurancePassPointData(input, outExtent, output);
  }
  // Added, then made active: SetScalars() would replace a passed array that is active.
  output->GetPointData()->AddArray(obscurance);
  output->GetPointData()->SetActiveScalars("Obscurance");
  if (colourOn)
  {
    vtkNew<vtkFloatArray> spectral;
    spectral->SetName("SpectralObscurance");
    spectral->SetNumberOfComponents(3);
    spectral->SetArray(static_cast<float*>(colourSums.release()), 3 * outVoxels, 0,
      vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    output->GetPointData()->AddArray(spectral);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageObscurance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfDirections: " << this->NumberOfDirections << "\n";
  os << indent << "MaxDistance: " << this->MaxDistance << "\n";
  os << indent << "AutomaticMaxDistance: " << (this->AutomaticMaxDistance ? "On" : "Off") << "\n";
  os << indent << "DistanceFunction: " << this->GetDistanceFunctionAsString() << "\n";
  os << indent << "DensityMode: " << (this->DensityMode == Opacity ? "Opacity" : "Intensity")
     << "\n";
  os << indent << "OpacityTransferFunction: " << this->OpacityTransferFunction << "\n";
  os << indent << "ColorTransferFunction: " << this->ColorTransferFunction << "\n";
  os << indent << "AmbientColor: (" << this->AmbientColor[0] << ", " << this->AmbientColor[1]
     << ", " << this->AmbientColor[2] << ")\n";
  os << indent << "InputComponent: " << this->InputComponent << "\n";
  os << indent << "PassInputArrays: " << (this->PassInputArrays ? "On" : "Off") << "\n";
  os << indent << "NumberOfNaNVoxels: " << this->NumberOfNaNVoxels << "\n";
}
