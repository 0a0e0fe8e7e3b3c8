// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "obscurance/Parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <thread>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h> // getpid: a forked child has none of its parent's workers
#endif
#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__)
#include <immintrin.h> // _mm_pause
#endif

namespace obscurance
{
namespace
{
// What vtkSMPTools does with TBB when no grain is given: 200 chunks (40 threads x 5), or one
// index per chunk below that.
constexpr Index Chunks = 200;
// How long a thread waits for the next loop (or for the others to finish) before it sleeps:
// a kernel runs loops back to back, and waking a sleeping thread costs tens of microseconds
// each time (TBB's workers spin too).  About 50 microseconds.
constexpr int SpinIterations = 1 << 11;

thread_local bool InsideLoop = false;

inline void Pause()
{
#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

/// Workers that wait between loops; the thread that starts a loop works on it too.
class Pool
{
public:
  ~Pool() { this->Resize(0); }

  /// Runs a loop if the pool is free; false if another thread's loop holds it.
  bool TryRun(Index first, Index last, detail::ChunkFunction call, void* functor)
  {
    std::unique_lock<std::mutex> hold(this->Busy, std::try_to_lock);
    if (!hold.owns_lock())
    {
      return false;
    }
    this->ForgetParentWorkers();
    const int threads = GetNumberOfThreads();
    if (static_cast<int>(this->Workers.size()) != threads - 1)
    {
      this->Resize(threads - 1);
    }
    const Index range = last - first;
    this->Last = last;
    this->Grain = range >= Chunks ? (range - 1) / Chunks + 1 : 1;
    this->Call = call;
    this->Functor = functor;
    this->Next.store(first);
    this->Failure = nullptr;
    std::uint64_t generation;
    {
      // The job above is published by the generation (release; the workers acquire it).
      std::lock_guard<std::mutex> lock(this->Mutex);
      generation = this->Generation.fetch_add(1, std::memory_order_release) + 1;
    }
    this->Wake.notify_all();
    this->Work();
    // Every chunk is taken: the loop is closed to workers that have not joined yet (a busy
    // machine may not have run them), and only those working on a chunk are waited for.
    this->Closed.store(generation);
    for (int spin = 0; spin < SpinIterations && this->Active.load() != 0; ++spin)
    {
      Pause();
    }
    if (this->Active.load() != 0)
    {
      std::unique_lock<std::mutex> lock(this->Mutex);
      this->Done.wait(lock, [this] { return this->Active.load() == 0; });
    }
    if (this->Failure)
    {
      std::rethrow_exception(this->Failure); // as TBB does: the caller sees the first one
    }
    return true;
  }

private:
  void Work()
  {
    InsideLoop = true;
    for (;;)
    {
      const Index begin = this->Next.fetch_add(this->Grain);
      if (begin >= this->Last)
      {
        break;
      }
      try
      {
        this->Call(this->Functor, begin, std::min(begin + this->Grain, this->Last));
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        if (!this->Failure)
        {
          this->Failure = std::current_exception();
        }
        this->Next.store(this->Last); // the other chunks are not started
      }
    }
    InsideLoop = false;
  }

  /// After fork() the child's thread objects name threads that do not exist there: they are
  /// left alone (never joined) and the child starts workers of its own.
  void ForgetParentWorkers()
  {
#if defined(__unix__) || defined(__APPLE__)
    const long pid = static_cast<long>(getpid());
    if (pid != this->Owner)
    {
      if (!this->Workers.empty())
      {
        new std::vector<std::thread>(std::move(this->Workers)); // deliberately never destroyed
        this->Workers.clear();
      }
      this->Owner = pid;
    }
#endif
  }

  /// A worker's loop; `seen` is the generation before the worker was started (a job
  /// published since is one it must take part in).
  void Serve(std::uint64_t seen)
  {
    for (;;)
    {
      std::uint64_t now = this->Generation.load(std::memory_order_acquire);
      for (int spin = 0; now == seen && spin < SpinIterations && !this->Stop.load(); ++spin)
      {
        Pause();
        now = this->Generation.load(std::memory_order_acquire);
      }
      if (now == seen)
      {
        std::unique_lock<std::mutex> lock(this->Mutex);
        this->Wake.wait(lock,
          [&] {
            return this->Stop.load() || this->Generation.load(std::memory_order_acquire) != seen;
          });
        now = this->Generation.load(std::memory_order_acquire);
      }
      if (this->Stop.load())
      {
        return;
      }
      seen = now;
      // Joins the loop unless its caller closed it already (then its job may be gone).
      this->Active.fetch_add(1);
      if (this->Closed.load() < seen)
      {
        this->Work();
      }
      if (this->Active.fetch_sub(1) == 1)
      {
        std::lock_guard<std::mutex> lock(this->Mutex); // the caller may be about to sleep
        this->Done.notify_one();
      }
    }
  }

  void Resize(int workers)
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Stop.store(true);
    }
    this->Wake.notify_all();
    for (std::thread& worker : this->Workers)
    {
      worker.join();
    }
    this->Workers.clear();
    this->Stop.store(false);
    const std::uint64_t generation = this->Generation.load();
    for (int i = 0; i < workers; ++i)
    {
      this->Workers.emplace_back([this, generation] { this->Serve(generation); });
    }
  }

  std::mutex Busy; // held by the thread whose loop runs
  std::mutex Mutex;
  std::condition_variable Wake, Done;
  std::vector<std::thread> Workers;
  std::atomic<std::uint64_t> Generation{ 0 };
  std::atomic<std::uint64_t> Closed{ 0 }; // the last generation whose chunks are all taken
  std::atomic<int> Active{ 0 };           // workers inside a loop's Work()
  std::atomic<bool> Stop{ false };
  long Owner = -1; // the process whose workers these are
  std::exception_ptr Failure;

  Index Last = 0, Grain = 1;
  std::atomic<Index> Next{ 0 };
  detail::ChunkFunction Call = nullptr;
  void* Functor = nullptr;
};

std::atomic<int> RequestedThreads{ 0 };

Pool& ThePool()
{
  static Pool pool;
  return pool;
}
} // namespace

void SetNumberOfThreads(int threads)
{
  RequestedThreads.store(std::max(0, threads));
}

int GetNumberOfThreads()
{
  const int requested = RequestedThreads.load();
  if (requested > 0)
  {
    return requested;
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

namespace detail
{
void RunParallel(Index first, Index last, ChunkFunction call, void* functor)
{
  if (last <= first)
  {
    return;
  }
  if (InsideLoop || GetNumberOfThreads() == 1 || !ThePool().TryRun(first, last, call, functor))
  {
    // Nested, single-threaded, or the pool is another thread's: this thread alone, in
    // chunks as the pool would make them.
    const Index range = last - first;
    const Index grain = range >= Chunks ? (range - 1) / Chunks + 1 : 1;
    struct Inside // restored on every way out, exceptions included
    {
      bool Before = InsideLoop;
      Inside() { InsideLoop = true; }
      ~Inside() { InsideLoop = this->Before; }
    } inside;
    for (Index begin = first; begin < last; begin += grain)
    {
      call(functor, begin, std::min(begin + grain, last));
    }
  }
}
} // namespace detail
} // namespace obscurance
