// tvplan — periodic progress reports of a plan (PlanOptions::progress).
#pragma once

#include <chrono>
#include <functional>

#include "planner/planner.h"

namespace tvplan {

class ProgressReporter {
 public:
  using Clock = std::chrono::steady_clock;

  /// Reports through options.progress (if set) every options.progress_interval, timed from `start`.
  ProgressReporter(const PlanOptions& options, Clock::time_point start);

  /// [s] since start.
  double elapsed() const;
  /// What tick() reports (elapsed is filled in); until set, tick() reports nothing.
  void set_source(std::function<PlanProgress()> source) { source_ = std::move(source); }
  /// Reports if the interval has passed since the last report. Planning thread only.
  void tick();
  /// Reports `progress` now (the final report).
  void report(const PlanProgress& progress) const;

 private:
  bool enabled() const { return callback_ && *callback_; }

  const ProgressCallback* callback_;
  double interval_;
  Clock::time_point start_;
  double last_ = 0;
  std::function<PlanProgress()> source_;
};

}  // namespace tvplan
