// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   Parallel.h
 * @brief  The core's parallel loop and per-thread storage (no VTK, no TBB).
 *
 * The core runs its loops on a pool of its own, so that it builds where no VTK is installed
 * (the pip package).  The VTK adapters set the thread count from vtkSMPTools before each
 * call (SetNumberOfThreads), so that the filters follow VTK's settings as before.
 *
 * A loop is split into about 200 chunks taken in turn by the threads, the caller included
 * (the split vtkSMPTools uses with TBB).  A loop started inside another loop, or while
 * another thread's loop holds the pool, runs on the calling thread alone: no deadlock, the
 * same results.  Every kernel of the core gives results that do not depend on the order of
 * the chunks (integer sums, disjoint writes).
 */
#ifndef obscurance_Parallel_h
#define obscurance_Parallel_h

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>

namespace obscurance
{
/// Voxel counts and indices (64-bit, like vtkIdType).
using Index = std::int64_t;

/// The threads a loop may use, the caller included; 0 (the default) means one per core.
void SetNumberOfThreads(int threads);

/// The threads a loop uses now (at least 1).
int GetNumberOfThreads();

namespace detail
{
using ChunkFunction = void (*)(void* functor, Index begin, Index end);
void RunParallel(Index first, Index last, ChunkFunction call, void* functor);
}

/**
 * Calls `functor(begin, end)` on disjoint chunks that cover [first, last), from several
 * threads at once.  The functor is shared (taken by reference), as vtkSMPTools::For does.
 */
template <typename Functor>
void ParallelFor(Index first, Index last, Functor&& functor)
{
  using F = std::remove_reference_t<Functor>;
  detail::RunParallel(
    first, last, [](void* f, Index begin, Index end) { (*static_cast<F*>(f))(begin, end); },
    const_cast<void*>(static_cast<const void*>(&functor)));
}

/// One T for each thread that asks for it (vtkSMPThreadLocal's role): Local() is the
/// calling thread's, default-constructed on its first call.
template <typename T>
class ThreadLocal
{
public:
  T& Local()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    std::unique_ptr<T>& slot = this->Slots[std::this_thread::get_id()];
    if (!slot)
    {
      slot.reset(new T());
    }
    return *slot;
  }

  /// Calls `visit(T&)` for every thread's value (after the loops that filled them).
  template <typename Visit>
  void ForEach(Visit&& visit)
  {
    for (auto& slot : this->Slots)
    {
      visit(*slot.second);
    }
  }

private:
  std::mutex Mutex;
  std::map<std::thread::id, std::unique_ptr<T>> Slots;
};
} // namespace obscurance

#endif
