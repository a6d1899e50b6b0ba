// The process-wide thread pool behind cairn::parallel_for and cairn::ordered_parallel_for.
//
// One pool per process, created on first use with hardware_threads() − 1 workers (CAIRN_MAX_THREADS overrides the
// hardware's count) (the calling thread is the
// remaining participant). Workers sleep on a condition variable while no job is posted. A job is a function
// run(context, participant) that the caller runs as participant 0 and that up to `helpers` idle workers join as
// participants 1, 2, …; the caller never waits for a worker to wake up, only for the workers that did join to
// leave, so a job completes even when every worker is busy with another job or slow to wake.
// The pool is never destroyed: its sleeping workers end with the process, so cairn may be called from static
// destructors and at exit.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <cstdlib>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace cairn::detail {

class ThreadPool {
 public:
  using Function = void (*)(void* context, int participant) noexcept;

  /// The pool, created on the first call (thread-safe).
  static ThreadPool& instance() {
    static ThreadPool* const pool = new ThreadPool(hardware_threads());
    return *pool;
  }

  /// The most threads cairn runs on: the environment variable CAIRN_MAX_THREADS when it holds an integer ≥ 1,
  /// else std::thread::hardware_concurrency(); at least 1 and at most max_pool_threads. Read once per process
  /// (the call reads a system file on Linux).
  static int hardware_threads() noexcept {
    static const int threads = [] {
      long count = static_cast<long>(std::thread::hardware_concurrency());
      if (const char* text = std::getenv("CAIRN_MAX_THREADS"); text != nullptr && *text != '\0') {
        char* end = nullptr;
        const long requested = std::strtol(text, &end, 10);
        if (*end == '\0' && requested >= 1) count = requested;
      }
      return static_cast<int>(std::clamp<long>(count, 1, max_pool_threads));
    }();
    return threads;
  }

  /// A fixed upper bound on the pool's size, whatever the hardware or CAIRN_MAX_THREADS says.
  static constexpr int max_pool_threads = 256;

  /// Threads the pool can run a job on: its workers plus the calling thread.
  [[nodiscard]] int size() const noexcept { return workers_ + 1; }

  /// True on a pool worker, and on a thread while it takes part in a job: nested jobs run inline there.
  [[nodiscard]] static bool inside_job() noexcept { return inside(); }

  /// Runs run(context, 0) on the calling thread while up to `helpers` idle workers run run(context, p) for
  /// distinct p in 1 … helpers; returns once every participant has returned. run must not throw.
  void run(int helpers, Function function, void* context) {
    helpers = std::min(helpers, workers_);
    Job job{function, context, helpers};
    if (helpers > 0) {
      {
        std::lock_guard lock(mutex_);
        jobs_.push_back(&job);
      }
      if (helpers == 1) {
        work_posted_.notify_one();
      } else {
        work_posted_.notify_all();
      }
    }
    const bool was_inside = inside();
    inside() = true;
    function(context, 0);
    inside() = was_inside;
    if (helpers > 0) {
      std::unique_lock lock(mutex_);
      jobs_.erase(std::find(jobs_.begin(), jobs_.end(), &job));  // no worker joins it from here on
      job_left_.wait(lock, [&] { return job.active == 0; });
    }
  }

  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

 private:
  struct Job {
    Function function;
    void* context;
    int open;             // helpers that may still join
    int active = 0;       // helpers running it now
    int participant = 1;  // the next helper's participant number
  };

  explicit ThreadPool(int threads) {
    for (int i = 1; i < threads; ++i) {
      try {
        std::thread([this] { work(); }).detach();
      } catch (const std::system_error&) {
        break;  // the system refused another thread: run with the workers we have
      }
      ++workers_;
    }
  }

  static bool& inside() noexcept {
    thread_local bool value = false;
    return value;
  }

  void work() noexcept {
    inside() = true;
    std::unique_lock lock(mutex_);
    for (;;) {
      Job* job = nullptr;
      for (Job* posted : jobs_) {
        if (posted->open > 0) {
          job = posted;
          break;
        }
      }
      if (job == nullptr) {
        work_posted_.wait(lock);
        continue;
      }
      --job->open;
      ++job->active;
      const int participant = job->participant++;
      lock.unlock();
      job->function(job->context, participant);
      lock.lock();
      if (--job->active == 0) job_left_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable work_posted_;
  std::condition_variable job_left_;
  std::vector<Job*> jobs_;  // posted jobs, oldest first
  int workers_ = 0;         // detached; they sleep in work() while no job is posted
};

}  // namespace cairn::detail
