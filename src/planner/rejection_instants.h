// tvplan — where moved sections were last found too bad (issue 21, the sliding door): per
// section of the trajectory being planned, the last instants at which a bounded rating of it
// stopped because its lower bound rejected the move (RatingBound, rate_bounded). The moves of
// one scan differ little, and the next move that fails usually fails where the last one did —
// the same link meets the same body at about the same time — while the worst instant of the
// anchor, where the ordinary probe looks, is often one the move has improved. A probe of the
// hint path to a remembered instant (RatingBound::hint_path_only) then rejects the move in a
// few tests instead of after a full rating of the sections rated before the one that fails.
//
// Only a hint: a probe gives a lower bound, so the moves rejected and the ratings kept are
// those without it (PlanOptions::probe_rejection_instants changes no decision). Section
// indices are those of the trajectory rated; after addSection or deleteSection an entry may
// name a neighbouring section, which costs one probe that finds nothing. Per-plan scratch, like
// the rating cache; safe to use from several threads.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

namespace tvplan {

class RejectionInstants {
 public:
  /// Instants kept per section (a move often fails at one of two places; bench/RESULTS.md,
  /// "Probing where moves were rejected").
  static constexpr int kKept = 2;
  using Instants = std::array<double, kKept>;  ///< [s], the latest first; NaN where none

  /// The instants kept for `section`.
  Instants of(int section) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (section < 0 || section >= static_cast<int>(instants_.size())) return none();
    return instants_[static_cast<size_t>(section)];
  }

  /// A bounded rating of `section` was cut at instant `t` [s] (its worst rated instant).
  void note(int section, double t) {
    if (section < 0 || std::isnan(t)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (section >= static_cast<int>(instants_.size())) instants_.resize(static_cast<size_t>(section) + 1, none());
    Instants& kept = instants_[static_cast<size_t>(section)];
    if (kept[0] == t) return;
    for (int k = kKept - 1; k > 0; --k) kept[static_cast<size_t>(k)] = kept[static_cast<size_t>(k) - 1];
    kept[0] = t;
  }

 private:
  static Instants none() {
    Instants n;
    n.fill(std::numeric_limits<double>::quiet_NaN());
    return n;
  }

  mutable std::mutex mutex_;
  std::vector<Instants> instants_;
};

}  // namespace tvplan
