// tvplan — TerminationCondition (see termination.h).
#include "termination/termination.h"

#include <algorithm>
#include <cmath>

namespace tvplan {

namespace {

/// Beyond this many seconds from now a deadline is treated as none: steady_clock's time_point
/// (nanoseconds in 64 bits) overflows a few centuries from its epoch.
constexpr double kMaxSeconds = 1e9;

}  // namespace

TerminationCondition::TerminationCondition() : flags_{std::make_shared<std::atomic<bool>>(false)} {}

TerminationCondition TerminationCondition::never() { return TerminationCondition(); }

TerminationCondition TerminationCondition::after(double seconds, Clock::time_point from) {
  TerminationCondition c;
  if (std::isnan(seconds) || seconds >= kMaxSeconds) return c;
  // Rounded up, so that the time elapsed when it stops is never below `seconds`.
  const auto span = std::chrono::ceil<Clock::duration>(std::chrono::duration<double>(std::max(seconds, 0.0)));
  c.deadline_ = from + span;
  return c;
}

TerminationCondition TerminationCondition::at(Clock::time_point deadline) {
  TerminationCondition c;
  c.deadline_ = deadline;
  return c;
}

TerminationCondition TerminationCondition::flag(std::shared_ptr<std::atomic<bool>> flag) {
  TerminationCondition c;
  if (flag) c.flags_.front() = std::move(flag);
  return c;
}

TerminationCondition TerminationCondition::either(const TerminationCondition& a, const TerminationCondition& b) {
  TerminationCondition c = a;
  c.deadline_ = std::min(a.deadline_, b.deadline_);
  c.flags_.insert(c.flags_.end(), b.flags_.begin(), b.flags_.end());
  return c;
}

bool TerminationCondition::flagged() const {
  for (const auto& f : flags_)
    if (f->load(std::memory_order_relaxed)) return true;
  return false;
}

bool TerminationCondition::operator()() const {
  if (flagged()) return true;
  return deadline_ != Clock::time_point::max() && Clock::now() >= deadline_;
}

void TerminationCondition::terminate() const { flags_.front()->store(true, std::memory_order_relaxed); }

}  // namespace tvplan
