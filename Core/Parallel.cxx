#include "obscurance/Parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h> // getpid: a forked child has none of its parent's workers
#endif

namespace obscurance
{
namespace
{
// What vtkSMPTools does with TBB when no grain is given: 200 chunks (40 threads x 5), or one
// index per chunk below that.
constexpr Index Chunks = 200;

thread_local bool InsideLoop = false;

/// Workers that sleep between loops; the thread that starts a loop works on it too.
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
    this->First = first;
    this->Last = last;
    this->Grain = range >= Chunks ? (range - 1) / Chunks + 1 : 1;
    this->Call = call;
    this->Functor = functor;
    this->Next.store(first);
    this->Failure = nullptr;
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Pending = static_cast<int>(this->Workers.size());
      ++this->Generation;
    }
    this->Wake.notify_all();
    this->Work();
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Done.wait(lock, [this] { return this->Pending == 0; });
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

  void Serve()
  {
    std::uint64_t seen = 0;
    for (;;)
    {
      {
        std::unique_lock<std::mutex> lock(this->Mutex);
        this->Wake.wait(lock, [&] { return this->Stop || this->Generation != seen; });
        if (this->Stop)
        {
          return;
        }
        seen = this->Generation;
      }
      this->Work();
      std::lock_guard<std::mutex> lock(this->Mutex);
      if (--this->Pending == 0)
      {
        this->Done.notify_one();
      }
    }
  }

  void Resize(int workers)
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Stop = true;
    }
    this->Wake.notify_all();
    for (std::thread& worker : this->Workers)
    {
      worker.join();
    }
    this->Workers.clear();
    this->Stop = false;
    for (int i = 0; i < workers; ++i)
    {
      this->Workers.emplace_back([this] { this->Serve(); });
    }
  }

  std::mutex Busy; // held by the thread whose loop runs
  std::mutex Mutex;
  std::condition_variable Wake, Done;
  std::vector<std::thread> Workers;
  std::uint64_t Generation = 0;
  int Pending = 0;
  bool Stop = false;
  long Owner = -1; // the process whose workers these are
  std::exception_ptr Failure;

  Index First = 0, Last = 0, Grain = 1;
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
