// tvplan — ProgressReporter (see progress.h).
#include "planner/progress.h"

namespace tvplan {

ProgressReporter::ProgressReporter(const PlanOptions& options, Clock::time_point start)
    : callback_(options.progress), interval_(options.progress_interval), start_(start) {}

double ProgressReporter::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

void ProgressReporter::tick() {
  if (!source_ || !enabled()) return;
  const double now = elapsed();
  if (now - last_ < interval_) return;
  last_ = now;
  PlanProgress progress = source_();
  progress.elapsed = now;
  (*callback_)(progress);
}

void ProgressReporter::report(const PlanProgress& progress) const {
  if (enabled()) (*callback_)(progress);
}

}  // namespace tvplan
