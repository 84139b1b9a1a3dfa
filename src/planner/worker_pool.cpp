#include "planner/worker_pool.h"

#include <chrono>

namespace tvplan {

namespace {

/// How long a thread spins before it sleeps [µs]: about the time a futex wake-up costs on a
/// virtual machine, so a wait that would have been shorter than a wake-up never sleeps, and
/// one that is longer wastes at most as much again.
constexpr long long kSpinMicroseconds = 50;

void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

}  // namespace

template <class Ready>
void WorkerPool::wait_for(std::condition_variable& cv, Ready&& ready) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(kSpinMicroseconds);
  for (int k = 1; !ready(); ++k) {
    cpu_relax();
    if (k % 64 == 0 && std::chrono::steady_clock::now() >= until) {
      std::unique_lock<std::mutex> lock(mutex_);
      cv.wait(lock, ready);
      return;
    }
  }
}

WorkerPool::WorkerPool(int workers) {
  const size_t n = workers > 0 ? static_cast<size_t>(workers) : 0;
  jobs_.resize(n);
  errors_.resize(n);
  threads_.reserve(n);
  for (size_t i = 0; i < n; ++i) threads_.emplace_back([this, i] { loop(i); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::loop(size_t index) {
  long long seen = 0;
  while (true) {
    std::function<void()> job;
    wait_for(start_, [&] { return stop_ || generation_ != seen; });
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_) return;
      seen = generation_;
      job = std::move(jobs_[index]);
      jobs_[index] = nullptr;
    }
    std::exception_ptr error;
    if (job) {
      try {
        job();
      } catch (...) {
        error = std::current_exception();
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      errors_[index] = error;
      --pending_;
    }
    done_.notify_one();
  }
}

void WorkerPool::run(const std::function<void()>& mine, const std::vector<std::function<void()>>& jobs) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (size_t i = 0; i < threads_.size(); ++i) {
      jobs_[i] = i < jobs.size() ? jobs[i] : nullptr;
      errors_[i] = nullptr;
    }
    pending_ = threads_.size();  // every worker reports once per generation, with or without a job
    ++generation_;
  }
  start_.notify_all();
  std::exception_ptr own;
  try {
    if (mine) mine();
  } catch (...) {
    own = std::current_exception();
  }
  wait_for(done_, [&] { return pending_ == 0; });
  std::lock_guard<std::mutex> lock(mutex_);  // the workers' errors_ were written under it
  if (own) std::rethrow_exception(own);
  for (const std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace tvplan
