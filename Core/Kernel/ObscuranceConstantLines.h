// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceConstantLines.h
 * @brief  Finds the lines of a bundle that hold a single value, so that they are skipped.
 *
 * Private to Obscurance::Filters.  Nothing occludes anything on a line of one value; in a
 * sparse volume most lines are such lines of the most common value (empty space), and they
 * are neither gathered nor swept.
 */
#ifndef ObscuranceConstantLines_h
#define ObscuranceConstantLines_h

#include "ObscuranceBundleLayout.h"
#include "ObscuranceLineGeometry.h"
#include "ObscuranceLineSweep.h" // IsNaN
#include "ObscurancePlatform.h"

#include "obscurance/Parallel.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

// Internal linkage, like the rest of the kernel: these headers are included into one
// translation unit each, and the inliner then treats the kernel as that unit's own code.
namespace
{
using ObscuranceLineSweep::IsNaN;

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
    const std::int64_t voxels = box.Stride[2] * this->Size[2];
    const D common = this->FindCommonValue(density, voxels);
    this->Common = common;
    const int nz = this->Size[2];
    Layout& alongX = this->Layouts[0];
    Layout& alongY = this->Layouts[1];
    alongX.Allocate(this->Size[0], static_cast<std::size_t>(this->Size[1]) * nz);
    alongY.Allocate(this->Size[1], static_cast<std::size_t>(this->Size[0]) * nz);
    std::atomic<long long> equal(0);
    obscurance::ParallelFor(0, nz,
      [&](std::int64_t z0, std::int64_t z1)
      {
        // Row by row: the voxels, whether each differs (one byte each, vectorised), packed
        // into the x bits of the row, and into 64 rows' worth of y bits per x.
        // Locals: the byte stores below could otherwise alias every captured value.
        const Density at = density;
        const D value = common;
        const int nx = this->Size[0], ny = this->Size[1];
        const std::int64_t strideY = box.Stride[1], strideZ = box.Stride[2];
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
            const std::int64_t row = z * strideZ + y * strideY;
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
            PackRow(d, nx, y, allX + (y + static_cast<std::size_t>(ny) * z) * perRowX + 1,
              bitsY.data(), wordsY, perRowY, ny);
          }
        }
        equal += localEqual;
      });
    this->EqualNeighbours = static_cast<double>(equal.load()) / static_cast<double>(voxels);
  }

  /**
   * Sets the bits from a per-row function instead of a density: `rowBits(y, z, bytes)` (box
   * coordinates from 0) writes 0 or 1 for each voxel of the row (nx bytes, padded to 64).
   * The common value is then 0.  For masks such as the voxels a rendering can see.
   */
  template <typename RowBits>
  void BuildFromRows(const SweepBox& box, RowBits rowBits)
  {
    for (int j = 0; j < 3; ++j)
    {
      this->Lo[j] = box.Lo(j);
      this->Size[j] = box.Hi(j) - box.Lo(j) + 1;
    }
    this->Common = D();
    const int nx = this->Size[0], ny = this->Size[1], nz = this->Size[2];
    Layout& alongX = this->Layouts[0];
    Layout& alongY = this->Layouts[1];
    alongX.Allocate(nx, static_cast<std::size_t>(ny) * nz);
    alongY.Allocate(ny, static_cast<std::size_t>(nx) * nz);
    obscurance::ParallelFor(0, nz,
      [&](std::int64_t z0, std::int64_t z1)
      {
        std::vector<std::uint8_t> bytes(static_cast<std::size_t>(nx + 63) / 64 * 64, 0);
        std::vector<std::uint64_t> bitsY(static_cast<std::size_t>(nx), 0);
        for (int z = static_cast<int>(z0); z < z1; ++z)
        {
          std::uint64_t* wordsY =
            alongY.Words.data() + static_cast<std::size_t>(nx) * z * alongY.PerRow;
          for (int y = 0; y < ny; ++y)
          {
            rowBits(y, z, bytes.data());
            PackRow(bytes.data(), nx, y,
              alongX.Words.data() + (y + static_cast<std::size_t>(ny) * z) * alongX.PerRow + 1,
              bitsY.data(), wordsY, alongY.PerRow, ny);
          }
        }
      });
  }

  /// The bit of the voxel at box coordinates (x, y, z).
  bool IsSet(int x, int y, int z) const
  {
    const Layout& alongX = this->Layouts[0];
    const std::uint64_t* words =
      alongX.Words.data() + (y + static_cast<std::size_t>(this->Size[1]) * z) * alongX.PerRow + 1;
    return (words[x >> 6] >> (x & 63)) & 1;
  }

  /// The bits of the row (y, z) along x, box coordinates: bit x & 63 of word x >> 6.
  const std::uint64_t* RowAlongX(int y, int z) const
  {
    const Layout& alongX = this->Layouts[0];
    const std::size_t row = y + static_cast<std::size_t>(this->Size[1]) * z;
    return alongX.Words.data() + row * alongX.PerRow + 1;
  }

  /// The bits of the row (x, z) along y, box coordinates: bit y & 63 of word y >> 6.
  const std::uint64_t* RowAlongY(int x, int z) const
  {
    const Layout& alongY = this->Layouts[1];
    const std::size_t row = x + static_cast<std::size_t>(this->Size[0]) * z;
    return alongY.Words.data() + row * alongY.PerRow + 1;
  }

  /// Fraction of voxels equal to their neighbour along x: long runs of equal voxels where
  /// it is large.
  double GetEqualNeighbours() const { return this->EqualNeighbours; }

  /// The value whose voxels have no bit.
  D GetCommonValue() const { return this->Common; }

  /// Lines of the bundle of keys keyA0 + j (bit j), keyB, that hold a voxel of another value
  /// than the most common one in positions [t0, t1]: the only ones that can be occluded.
  std::uint32_t CandidateLines(const ObscuranceLineGeometry& line, int keyA0, int keyB, int t0,
    int t1, std::uint32_t* rowLines) const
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
      const std::size_t row = static_cast<std::size_t>(t - this->Lo[m]) * strideT +
        static_cast<std::size_t>(vb) * strideB;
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

  /**
   * Packs one row's 0/1 bytes into its x bits (wordsX) and into bit y & 63 of the y words
   * of each x (bitsY, flushed to wordsY every 64 rows and at the last row).
   */
  static OBSCURANCE_ALWAYS_INLINE void PackRow(const std::uint8_t* d, int nx, int y,
    std::uint64_t* wordsX, std::uint64_t* by, std::uint64_t* wordsY, std::size_t perRowY, int ny)
  {
    for (int x0 = 0; x0 < nx; x0 += 64)
    {
      std::uint64_t word = 0;
#if OBSCURANCE_LITTLE_ENDIAN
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

  /// The most frequent value of a sample of voxels.
  template <typename Density>
  static D FindCommonValue(const Density& density, std::int64_t voxels)
  {
    const std::int64_t samples = std::min<std::int64_t>(voxels, 1 << 16);
    std::vector<D> values;
    values.reserve(static_cast<std::size_t>(samples));
    for (std::int64_t i = 0; i < samples; ++i)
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
} // namespace

#endif
