// tvplan — when a search must stop: a deadline, a shared cancel flag, or both (in the spirit of
// OMPL's PlannerTerminationCondition).
//
// A TerminationCondition is cheap to copy; copies share the flag, so one condition can stop
// several plans on several threads at once. The planner asks it before every section rating
// and returns PlanStatus::TimeLimit with the best trajectory found so far once it says stop;
// the ratings (RatingBound::termination), solve() and the pictures ask it as they go, so that
// a deadline or a signal is honoured within a fraction of a second wherever the time goes.
// Asking costs a clock read: long loops ask every few dozen steps.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <vector>

namespace tvplan {

class TerminationCondition {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never stops (unless terminate() is called on it or a copy).
  static TerminationCondition never();
  /// Stops `seconds` [s] after `from`; an infinite or very large time means no deadline.
  static TerminationCondition after(double seconds, Clock::time_point from = Clock::now());
  /// Stops at `deadline`.
  static TerminationCondition at(Clock::time_point deadline);
  /// Stops once `*flag` is true (the flag is shared, not copied; null means a fresh flag).
  static TerminationCondition flag(std::shared_ptr<std::atomic<bool>> flag);
  /// Stops at the earlier of both deadlines, or once either flag is set. terminate() sets the
  /// flag of `a`.
  static TerminationCondition either(const TerminationCondition& a, const TerminationCondition& b);

  /// A condition that never stops, with a fresh flag of its own.
  TerminationCondition();

  /// True: stop now. Safe to call from several threads at once.
  bool operator()() const;
  /// Sets the shared flag: this condition and every copy of it stop.
  void terminate() const;

  Clock::time_point deadline() const { return deadline_; }
  /// Whether a flag (not the deadline) says stop: the caller asked for it (terminate(), a signal).
  bool flagged() const;

 private:
  Clock::time_point deadline_ = Clock::time_point::max();  ///< max(): none
  /// The flags that stop it; flags_[0] is the one terminate() sets, the others come from
  /// conditions combined by either(). Never empty, no entry null.
  std::vector<std::shared_ptr<std::atomic<bool>>> flags_;
};

/// Thrown by work that has no status to return (the pictures) when its TerminationCondition
/// says stop; whoever started it decides what a cut means.
class Terminated : public std::runtime_error {
 public:
  Terminated() : std::runtime_error("stopped by its termination condition") {}
};

}  // namespace tvplan
