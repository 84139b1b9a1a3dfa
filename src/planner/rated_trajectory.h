// tvplan — what the search operations of chapter 8 pass around: a base-point trajectory with
// its exact trajectory and cached section ratings, and the bound a rating may stop at.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "rating/rating.h"
#include "trajectory/trajectory.h"

namespace tvplan {

class SectionShare;

/// A base-point trajectory with its exact trajectory and its section ratings.
struct RatedTrajectory {
  BasePointTrajectory bp;
  std::shared_ptr<const Trajectory> exact;
  std::vector<SectionRating> ratings;   ///< per section, made with `mode`
  std::vector<double> mandatory;        ///< f_c·r_c^e_c + f_t·r_t^e_t per section
  std::vector<double> optimisation;     ///< Σ f_j r_j^e_j per section; empty without optimisation ratings
  SafetyDistances mode = SafetyDistances::Approximate;
  /// Some ratings are lower bounds or missing: the rating stopped at its bound (Ceiling) or at
  /// the termination condition. Such a trajectory is only ever rejected, never kept.
  bool partial = false;
  int num_sections() const { return bp.num_sections(); }
};

/// What a moved trajectory must be ε-smaller than (Def. 8.4): ts's rating sequence on the
/// compared range, with the ε of the comparison (RatingOrder::smaller_than).
struct Target {
  std::pair<int, int> range{0, -1};  ///< the sections compared
  std::vector<double> sequence;      ///< sequence(ts, range)
  double epsilon = 0;                ///< epsilon_for(ts)
};

/// Rating with a bound (branch and bound): `possible(m)` says whether a trajectory whose
/// mandatory section ratings are at least m — its ratings so far while it is rated, 0 where not
/// yet — may still be kept. It must be monotone: raising ratings never turns false into true,
/// so a trajectory is dropped exactly when its full ratings would drop it. Without `possible`
/// every section is rated fully.
struct Ceiling {
  std::function<bool(const std::vector<double>& mandatory)> possible;
  /// RatingBound::cancel of every section: set by the caller when the rating is no longer
  /// needed, and by rate_bounded once the move is rejected (which stops its sections on the
  /// threads it shares them with).
  std::atomic<bool>* cancel = nullptr;
  /// Where rate_bounded offers the sections of its full phase to other threads (SectionShare);
  /// null: the sections are rated on the rating's own thread, or with the helper threads when
  /// it is the planning thread's and they are idle.
  SectionShare* share = nullptr;
  bool bounded() const { return static_cast<bool>(possible); }
};

/// Which thread rates: the planning thread (with the planner's own rater, reporting progress)
/// or helper `helper` of PlanOptions::helper_raters.
struct Worker {
  bool main = true;
  int helper = -1;
};
constexpr Worker kMainThread{};

}  // namespace tvplan
