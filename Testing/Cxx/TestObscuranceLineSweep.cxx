// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The nearest-occluder stack sweep of one line (ObscuranceLineSweep.h, the paper's
// section 3.1) against the brute-force search of ObscuranceReference::NearestOccluders, on
// plain std::vector lines: random lines with ties and NaN, both sweeps, both directions.
#include "ObscuranceReference.h"

#include "ObscuranceLineSweep.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace
{
/// Records what a sweep reports, per position.
struct RecordingOcclusion
{
  mutable std::vector<int> Behind, Ahead;               // -1 until reported
  mutable std::vector<int> Reports;                     // Run reports per position
  mutable std::vector<int> BehindReports, AheadReports; // Voxel reports per position
  mutable std::vector<int> Marked;                      // 1 where a report named an occluder
  mutable int BadReports = 0;                           // an occluder on the wrong side, or itself

  explicit RecordingOcclusion(std::size_t n)
    : Behind(n, -1)
    , Ahead(n, -1)
    , Reports(n, 0)
    , BehindReports(n, 0)
    , AheadReports(n, 0)
    , Marked(n, 0)
  {
  }

  void Voxel(int at, int by) const
  {
    this->Marked[at] = 1;
    if (by < at)
    {
      this->Behind[at] = by;
      ++this->BehindReports[at];
    }
    else if (by > at)
    {
      this->Ahead[at] = by;
      ++this->AheadReports[at];
    }
    else
    {
      ++this->BadReports;
    }
  }

  void Run(int first, int last, int behind, int ahead) const
  {
    for (int i = first; i <= last; ++i)
    {
      this->Behind[i] = behind;
      this->Ahead[i] = ahead;
      ++this->Reports[i];
      this->Marked[i] |= behind >= 0 || ahead >= 0;
      if ((behind >= 0 && behind >= i) || (ahead >= 0 && ahead <= i))
      {
        ++this->BadReports;
      }
    }
  }
};

/// A line that counts reads outside [Lo, Hi] (in *OutsideReads: the sweeps copy the line).
template <typename D>
struct CheckedLine
{
  const std::vector<D>* Values;
  int Lo, Hi;
  int* OutsideReads;
  D operator[](int k) const
  {
    if (k < this->Lo || k > this->Hi)
    {
      ++*this->OutsideReads;
    }
    return (*this->Values)[static_cast<std::size_t>(k)];
  }
};

template <typename D>
std::vector<double> AsDoubles(const std::vector<D>& line)
{
  return std::vector<double>(line.begin(), line.end());
}

/// Random densities of `levels` values (many ties); a NaN now and then for floats.
template <typename D>
std::vector<D> RandomLine(std::mt19937& engine, int n, int levels, bool withNaN)
{
  std::uniform_int_distribution<int> level(0, levels - 1);
  std::uniform_int_distribution<int> percent(0, 99);
  std::vector<D> line(static_cast<std::size_t>(n));
  for (D& v : line)
  {
    v = static_cast<D>(level(engine));
    if (withNaN && percent(engine) < 8)
    {
      v = std::numeric_limits<D>::quiet_NaN();
    }
  }
  return line;
}

template <typename D>
void CheckSweeps(const std::vector<D>& line)
{
  const int n = static_cast<int>(line.size());
  const ObscuranceReference::LineOccluders expected =
    ObscuranceReference::NearestOccluders(AsDoubles(line));
  std::vector<int> occluded(line.size(), 0);
  for (int k = 0; k < n; ++k)
  {
    occluded[k] = expected.Behind[k] >= 0 || expected.Ahead[k] >= 0;
  }
  ObscuranceLineSweep::Stack<D> stack;
  stack.Reserve(line.size());
  {
    RecordingOcclusion occlusion(line.size());
    ObscuranceLineSweep::SweepVoxels(line.data(), n, stack, occlusion);
    CHECK(occlusion.Behind == expected.Behind);
    CHECK(occlusion.Ahead == expected.Ahead);
    CHECK(occlusion.BadReports == 0);
    for (int k = 0; k < n; ++k)
    {
      CHECK(occlusion.BehindReports[k] == (expected.Behind[k] >= 0 ? 1 : 0));
      CHECK(occlusion.AheadReports[k] == (expected.Ahead[k] >= 0 ? 1 : 0));
    }
    CHECK(occlusion.Marked == occluded); // every occluded voxel reported, no other
  }
  {
    RecordingOcclusion occlusion(line.size());
    ObscuranceLineSweep::SweepRuns(line.data(), n, 0, n - 1, D(), stack, occlusion);
    CHECK(occlusion.Behind == expected.Behind);
    CHECK(occlusion.Ahead == expected.Ahead);
    CHECK(occlusion.BadReports == 0);
    for (int k = 0; k < n; ++k)
    {
      CHECK(occlusion.Reports[k] == (occluded[k] ? 1 : 0)); // once a run, and only if occluded
    }
    CHECK(occlusion.Marked == occluded); // every occluded voxel reported, no other
  }
}
}

TEST_CASE("line sweep: hand-made lines")
{
  using Line = std::vector<double>;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Line& line : { Line{}, Line{ 1 }, Line{ 1, 2 }, Line{ 2, 1 }, Line{ 1, 1, 1 },
         Line{ 3, 1, 2, 1, 3 }, Line{ 1, 2, 3, 4, 5 }, Line{ 5, 4, 3, 2, 1 },
         Line{ 2, 2, 1, 1, 2, 2 }, Line{ 0, 5, 0, 0, 5, 0 }, Line{ 1, nan, 2, nan, 1 },
         Line{ nan, nan }, Line{ 4, 1, 1, 3, 1, 1, 4, 0, 2 } })
  {
    INFO("line of " << line.size());
    CheckSweeps(line);
  }
  // The paper's example order: 3 occludes both 1s ahead of the 3 and behind it.
  const ObscuranceReference::LineOccluders o = ObscuranceReference::NearestOccluders({ 1, 3, 1 });
  CHECK(o.Ahead == std::vector<int>{ 1, -1, -1 });
  CHECK(o.Behind == std::vector<int>{ -1, -1, 1 });
}

TEST_CASE("line sweep equals the brute-force nearest occluders: random lines")
{
  std::mt19937 engine(31);
  for (int trial = 0; trial < 400; ++trial)
  {
    const int n = 1 + trial % 61;
    const int levels = 2 + trial % 7;
    INFO("trial " << trial << ", " << n << " positions, " << levels << " levels");
    CheckSweeps(RandomLine<float>(engine, n, levels, trial % 3 == 0));
    CheckSweeps(RandomLine<std::uint8_t>(engine, n, levels, false));
    CheckSweeps(RandomLine<double>(engine, n, levels, trial % 5 == 0));
  }
}

TEST_CASE("line sweep by runs: the common ends are never read")
{
  std::mt19937 engine(7);
  for (int trial = 0; trial < 200; ++trial)
  {
    const int n = 3 + trial % 40;
    const std::uint8_t common = static_cast<std::uint8_t>(trial % 3);
    std::vector<std::uint8_t> line = RandomLine<std::uint8_t>(engine, n, 4, false);
    std::uniform_int_distribution<int> cut(0, n / 3);
    const int head = cut(engine), tail = cut(engine);
    for (int k = 0; k < head; ++k)
    {
      line[k] = common;
    }
    for (int k = n - tail; k < n; ++k)
    {
      line[k] = common;
    }
    const int gathered0 = head, gathered1 = n - 1 - tail;
    INFO("trial " << trial << ": " << n << " positions, gathered [" << gathered0 << ", "
                  << gathered1 << "]");
    const ObscuranceReference::LineOccluders expected =
      ObscuranceReference::NearestOccluders(AsDoubles(line));
    int outsideReads = 0;
    const CheckedLine<std::uint8_t> checked{ &line, gathered0, gathered1, &outsideReads };
    ObscuranceLineSweep::Stack<std::uint8_t> stack;
    stack.Reserve(line.size());
    RecordingOcclusion occlusion(line.size());
    ObscuranceLineSweep::SweepRuns(checked, n, gathered0, gathered1, common, stack, occlusion);
    CHECK(outsideReads == 0);
    CHECK(occlusion.Behind == expected.Behind);
    CHECK(occlusion.Ahead == expected.Ahead);
  }
}

TEST_CASE("line sweep: a strided column reads the same line")
{
  // Three interleaved lines, as the bundle buffers hold them (position, then line).
  std::mt19937 engine(3);
  const std::vector<float> a = RandomLine<float>(engine, 50, 5, true);
  const std::vector<float> b = RandomLine<float>(engine, 50, 5, false);
  const std::vector<float> c = RandomLine<float>(engine, 50, 5, true);
  std::vector<float> rows;
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    rows.insert(rows.end(), { a[k], b[k], c[k] });
  }
  const ObscuranceLineSweep::StridedLine<float, 3> column{ rows.data() + 1 };
  const ObscuranceReference::LineOccluders expected =
    ObscuranceReference::NearestOccluders(AsDoubles(b));
  ObscuranceLineSweep::Stack<float> stack;
  stack.Reserve(b.size());
  RecordingOcclusion occlusion(b.size());
  ObscuranceLineSweep::SweepVoxels(column, 50, stack, occlusion);
  CHECK(occlusion.Behind == expected.Behind);
  CHECK(occlusion.Ahead == expected.Ahead);
}
