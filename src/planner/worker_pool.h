// tvplan — a fork–join pool for the planner's speculative move evaluation (move_section.cpp, evaluator.cpp).
//
// The planner rates the next few moved trajectories of the move list at once, one per thread,
// then consumes them in list order as the sequential search would (PlanOptions::helper_raters).
// This pool runs one job per worker and the caller's own job at the same time, and returns
// when all are done. It holds no planning state; one pool belongs to one plan() call.
//
// A search hands the pool hundreds of short runs a second (puma-trap: ~600 in 0.4 s), each a
// few hundred microseconds of rating. Waking a sleeping thread through the condition variable
// takes tens of microseconds on a virtual machine (the futex, the host waking the idle vCPU),
// which the instruction counts never show. So both sides first spin briefly on atomics —
// a worker for the next run, the caller for the last job — and only then sleep. Which thread
// runs what is unchanged, so the results are too.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tvplan {

class WorkerPool {
 public:
  /// Starts `workers` ≥ 0 threads, idle until run().
  explicit WorkerPool(int workers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(threads_.size()); }

  /// Runs jobs[i] on worker i (jobs.size() ≤ size(); empty entries are skipped) while the
  /// calling thread runs `mine`; returns once every job has finished. If any job threw, the
  /// first exception (the caller's own first, then by worker index) is rethrown here — after
  /// all jobs have ended, so nothing they reference is destroyed while they run.
  void run(const std::function<void()>& mine, const std::vector<std::function<void()>>& jobs);

 private:
  void loop(size_t index);
  /// Waits for `ready()` by spinning for at most kSpinMicroseconds, then under the mutex on
  /// `cv` (the caller's predicate is read again under the lock, so no wake-up is lost).
  template <class Ready>
  void wait_for(std::condition_variable& cv, Ready&& ready);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  std::vector<std::function<void()>> jobs_;
  std::vector<std::exception_ptr> errors_;
  /// Bumped by each run() (under the mutex; read by spinning workers without it); a worker runs
  /// its job once per generation.
  std::atomic<long long> generation_{0};
  std::atomic<size_t> pending_{0};  ///< jobs of the current generation not yet finished (written under the mutex)
  std::atomic<bool> stop_{false};
};

}  // namespace tvplan
