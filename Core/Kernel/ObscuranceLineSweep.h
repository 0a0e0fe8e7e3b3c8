// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceLineSweep.h
 * @brief  The paper's algorithm on one line: every voxel's nearest occluder in both directions.
 *
 * Private to Obscurance::Filters.  Ruiz et al. 2008, section 3.1: "voxel v_i occludes
 * v_i-1 if the density of v_i is greater than that of v_i-1.  To process the voxels we use a
 * stack which stores the previously visited and yet unoccluded voxels in a density-based
 * decreasing order. [...] we start to check if the current voxel v_i occludes the one on the
 * top of the stack v_s.  If v_s is occluded then we can remove it from the stack [...] and
 * continue applying the same procedure to v_s-1.  If v_s is unoccluded, the rest of the
 * stack voxels do not need to be processed since v_s is the voxel of the stack with lower
 * density."
 *
 * That sweep finds the nearest occluder *ahead* of every voxel (the voxel that pops it).
 * One pass also gives the nearest occluder *behind*: once the lighter entries are popped,
 * the entry below a voxel is denser or equal, and an equal entry passes on its own nearest
 * occluder behind (nothing between two equal voxels can be denser than both, or it would
 * have popped the first).  So one sweep serves a direction and its opposite: the lines of u
 * and -u are the same lines, swept in opposite orders.
 *
 * The sweeps report what they find to an `Occlusion`, in window positions 0 .. n-1:
 * - `Voxel(at, by)`: `by` is the nearest occluder of `at` in one direction (SweepVoxels);
 * - `Run(first, last, behind, ahead)`: the voxels [first, last], all of one density, share
 *   their nearest occluders `behind` and `ahead` (-1: none) (SweepRuns).
 *
 * NaN densities never occlude and are never occluded: they are skipped, and they end runs.
 * The densities are read through a `Line`, passed by value (a pointer-sized view: a copy
 * the compiler keeps in registers, where a reference would be reloaded after every store it
 * cannot prove unrelated): `line[k]` is the density at position k (StridedLine for a column
 * of a buffer, a plain pointer for a line alone).
 */
#ifndef ObscuranceLineSweep_h
#define ObscuranceLineSweep_h

#include "ObscurancePlatform.h"

#include <cstddef>
#include <limits>
#include <vector>

namespace ObscuranceLineSweep
{
/// False for integers (folded away by the compiler).
template <typename T>
inline bool IsNaN(T value)
{
  return value != value;
}

/// Position k of a line stored every `Stride` elements (a column of a row-major buffer).
template <typename D, std::size_t Stride>
struct StridedLine
{
  const D* Data;
  D operator[](int k) const { return this->Data[static_cast<std::size_t>(k) * Stride]; }
};

/**
 * The stack of a sweep: entries of one density each, densities non-increasing from bottom
 * to top.  Owned by the caller so that one allocation serves many lines; a line of n
 * positions needs n + 2 entries.  Entry 0 is a sentinel denser than any voxel, with no
 * position and no occluder: the pop loops need no test for an empty stack.
 */
template <typename D>
struct Stack
{
  std::vector<D> Value;
  std::vector<int> Start;  // first position of the entry's run
  std::vector<int> End;    // last position (SweepVoxels: the voxel's position)
  std::vector<int> Behind; // nearest occluder behind the entry, -1 for none

  /// Puts the sentinel at the bottom; the sweep's first entry is at index 1.
  void Clear()
  {
    this->Value[0] = Highest();
    this->Start[0] = this->End[0] = this->Behind[0] = -1;
  }

  /// No density is above it (NaN is never pushed; +infinity and the largest integer tie).
  static D Highest()
  {
    return std::numeric_limits<D>::has_infinity ? std::numeric_limits<D>::infinity()
                                                : std::numeric_limits<D>::max();
  }

  void Reserve(std::size_t positions)
  {
    if (this->Value.size() < positions + 2)
    {
      this->Value.resize(positions + 2);
      this->Start.resize(positions + 2);
      this->End.resize(positions + 2);
      this->Behind.resize(positions + 2);
    }
  }
};

/**
 * The sweep voxel by voxel: each voxel its own stack entry.  Faster than SweepRuns where
 * runs of equal voxels are short (noisy volumes).  Reports every occlusion through
 * `occlusion.Voxel(at, by)`: the nearest occluder behind when `at` is pushed, the nearest
 * occluder ahead when it is popped.
 */
template <typename D, typename Line, typename Occlusion>
void SweepVoxels(Line density, int n, Stack<D>& stack, const Occlusion& occlusion)
{
  stack.Clear();
  D* stackValue = stack.Value.data();
  int* stackPosition = stack.End.data();
  int* stackBehind = stack.Behind.data();
  int top = 1; // above the sentinel
  for (int k = 0; k < n; ++k)
  {
    const D value = density[k];
    if (IsNaN(value))
    {
      continue;
    }
    // The paper's step: k occludes the lighter voxels on top of the stack, nearest first.
    while (stackValue[top - 1] < value)
    {
      --top;
      occlusion.Voxel(stackPosition[top], k);
    }
    // What is left below is denser (the nearest occluder behind k) or equal (k shares its);
    // the sentinel gives -1 either way.
    const int behind = stackValue[top - 1] > value ? stackPosition[top - 1] : stackBehind[top - 1];
    if (behind >= 0)
    {
      occlusion.Voxel(k, behind);
    }
    stackValue[top] = value;
    stackPosition[top] = k;
    stackBehind[top++] = behind;
  }
}

/**
 * The sweep run by run: a run of equal voxels is one stack entry, pushed and popped once,
 * and all its voxels share their nearest occluders (`occlusion.Run` then adds their
 * contributions in one branch-free loop; most of a sparse volume is long runs of empty
 * voxels).  The unpredictable pop branches are most of the cost on noisy volumes, and one
 * pass for both directions halves them.
 *
 * Positions before `gathered0` and after `gathered1` are known to hold `common`: each is
 * pushed as one run without reading it (only the first and last positions, the possible
 * occluders of the voxels within, need to be readable through `density`).
 */
template <typename D, typename Line, typename Occlusion>
void SweepRuns(Line density, int n, int gathered0, int gathered1, D common, Stack<D>& stack,
  const Occlusion& occlusion)
{
  stack.Clear();
  D* stackValue = stack.Value.data();
  int* stackStart = stack.Start.data();
  int* stackEnd = stack.End.data();
  int* stackBehind = stack.Behind.data();
  int top = 1; // above the sentinel
  // Run [start, end] of `value`: pops the lighter entries (it is their nearest occluder
  // ahead), then waits on the stack with its nearest occluder behind.
  auto push = [&](D value, int start, int end) OBSCURANCE_ALWAYS_INLINE
  {
    while (stackValue[top - 1] < value)
    {
      --top;
      occlusion.Run(stackStart[top], stackEnd[top], stackBehind[top], start);
    }
    const int behind = stackValue[top - 1] > value ? stackEnd[top - 1] : stackBehind[top - 1];
    stackValue[top] = value;
    stackStart[top] = start;
    stackEnd[top] = end;
    stackBehind[top++] = behind;
  };
  if (gathered0 > 0)
  {
    push(common, 0, gathered0 - 1); // not gathered: the common value
  }
  int k = gathered0;
  const int end = gathered1 + 1;
  while (k < end)
  {
    const D value = density[k];
    if (IsNaN(value))
    {
      ++k;
      continue;
    }
    const int start = k++;
    while (k < end && density[k] == value)
    {
      ++k;
    }
    push(value, start, k - 1);
  }
  if (end < n)
  {
    push(common, end, n - 1);
  }
  // What is left is open ahead.
  while (top > 1)
  {
    --top;
    if (stackBehind[top] >= 0)
    {
      occlusion.Run(stackStart[top], stackEnd[top], stackBehind[top], -1);
    }
  }
}
}

#endif
