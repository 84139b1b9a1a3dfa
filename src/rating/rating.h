// tvplan — rating exact trajectories section by section (chapters 6 and 7).
//
// The planner sees ratings only through this header. A rating is ≥ 0 and zero exactly when
// the section satisfies the constraint (collision-free with the safety distances in use;
// every sampled torque within its limit; every velocity and acceleration within its limit). Ratings are graded: small improvements show.
#pragma once

#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "model/model.h"
#include "termination/termination.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// Which safety distances the dynamic collision test uses (section 3.3, 7.3).
enum class SafetyDistances {
  Approximate, ///< reference-point movement: smaller, right most of the time; used while searching
  Exact,       ///< link-chain bound and σ bound: sound; final validation, and from then on if it fails
};

struct CollisionRecord;  // rating/collision_rating.h: what a collision rating's tests found

/// The mandatory ratings of one section (section 8.1).
struct SectionRating {
  double collision = 0; ///< r_c ≥ 0 (sum over links of the per-link collision value Ĉ_l, ch. 7)
  double torque = 0;    ///< r_t ≥ 0 (sum over joints of max relative overload, eq. 6.9/6.10)
  double limits = 0;    ///< r_l ≥ 0 (sum over dimensions of the relative velocity and acceleration excess, limit_rating.h)
  /// [s] the rated instant with the largest collision value (the earliest on ties); NaN when
  /// r_c = 0. Where the section is worst: the planner adds base points there.
  double worst_time = std::numeric_limits<double>::quiet_NaN();
  /// The rating stopped early because its lower bound on r_c is one RatingBound::rejects (or it
  /// was cancelled, or cut by RatingBound::termination): `collision` and `torque` are then
  /// only lower bounds (`torque` is 0 when it was not rated); `limits`, cheap and rated
  /// first, is exact.
  bool exceeded = false;
  /// The outcomes of the collision rating's tests, for rating a moved copy of the section
  /// (RatingBound::precedent); null if the rater keeps none.
  std::shared_ptr<const CollisionRecord> record = nullptr;
};
/// The memory a rating's record holds [bytes] (0 without one).
size_t record_bytes(const SectionRating& rating);

/// Lets a rating stop as soon as the answer is known to be "not needed" (branch and bound).
/// The planner only needs to know that a moved trajectory cannot be ε-smaller than the best
/// so far (Def. 8.4 then rejects the move whatever the exact values), so the collision rating
/// may return once its maximum so far, a lower bound on r_c, is one that `rejects_collision`
/// rejects. The predicate must be monotone (true for a value, true for every larger one): the
/// rating only grows as more instants are rated, and a cached lower bound answers a later
/// request that rejects it. `hint_time` (the worst instant of the section before the move) is
/// visited first; the order of the bisection does not change the maximum, so a bounded rating
/// that is not rejected equals the full one.
/// `cancel` (optional): set by another thread when the rating is no longer needed (a move
/// rated ahead of the scan turned out to come after an accepted one); the rating then stops at
/// once and comes back exceeded with a lower bound, which the caller discards.
/// `termination` (optional): the run's deadline and stop flag (a signal). The rating asks it
/// every few dozen tests and, once it says stop, comes back exceeded like a cancelled one; the
/// caller then stops too.
/// `hint_path_only`: rate only the intervals of the bisection that contain hint_time (down to
/// one rated instant, or until the path is found free) — a quick lower bound, which comes back
/// exceeded (a rater that ignores bounds may return the full rating instead).
/// `precedent` (optional): the same section of another trajectory — the one the rated one was
/// made from by a move — with its rating's record. The rating takes from it the outcomes of
/// the tests of links whose motion the two share (Trajectory::dimensions_alike) instead of
/// making them again: same poses and safety distances give the same answers, so the rating
/// is the one it would be without (only faster).
struct RatingBound {
  std::function<bool(double)> rejects_collision;  ///< empty: never rejects
  double hint_time = std::numeric_limits<double>::quiet_NaN();
  bool hint_path_only = false;
  const std::atomic<bool>* cancel = nullptr;
  const TerminationCondition* termination = nullptr;
  const Trajectory* precedent = nullptr;
  std::shared_ptr<const CollisionRecord> precedent_record = nullptr;
  /// Optional: the record of an earlier rating of this very section's motion (the same exact
  /// motion over the same times, rated in the same mode with the same precision) that stopped
  /// at its bound — a hint-path probe, or a full rating cut by its ceiling. The bisection names
  /// the same intervals with the same active links there (they depend only on the tests above
  /// them), so every test it made, and every rated instant, has the same answer here: the
  /// rating takes them whole instead of making them again, and is the one it would be
  /// without (only faster).
  std::shared_ptr<const CollisionRecord> own_record = nullptr;
  /// The collision rating does not visit an interval none of whose instants can exceed the
  /// largest value rated so far (rate_collision: Σ r_l + p over the links not proven free and
  /// their descendants). The rating, its time and whether it is 0 stay the same; only fewer
  /// tests are made. false: every interval is visited (tests compare the two).
  bool prune_below_worst = true;
  bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
  /// Whether `termination` says stop (a clock read: ask it every few dozen tests, not every one).
  bool terminated() const { return termination && (*termination)(); }
  /// Optional, and tighter than `rejects_collision`: whether a lower bound of the section's
  /// whole rating (collision, torque and limits so far; each only grows as more instants and
  /// samples are rated) rejects it, as the planner's Def. 8.4 ceiling does for the mandatory
  /// rating f_c·r_c^e_c + f_t·r_t^e_t + r_l. Monotone in each component. With it the torque
  /// rating stops once its per-joint maxima so far reject the section (issue 21), and the
  /// collision rating counts the limit rating, made first. The rating then comes back exceeded.
  /// It must reject whatever `rejects_collision` rejects; where it is set, it is asked alone.
  std::function<bool(const SectionRating&)> rejects_rating;
  bool rejects(double collision) const { return rejects_collision && rejects_collision(collision); }
  /// Whether the lower bound `lower` of a section's rating is rejected.
  bool rejects(const SectionRating& lower) const {
    return rejects_rating ? rejects_rating(lower) : rejects(lower.collision);
  }
  /// The plain ceiling: rejects a rating above `c`, or (inclusive) at least `c`.
  static RatingBound ceiling(double c, bool inclusive = false) {
    RatingBound b;
    b.rejects_collision = [c, inclusive](double r) { return inclusive ? r >= c : r > c; };
    return b;
  }
};

/// Time spent in each rating since construction (Table 9.2's shares) and call counts.
struct RatingStatistics {
  double torque_rating_seconds = 0;
  double limit_rating_seconds = 0;
  double collision_rating_seconds = 0;  ///< whole collision rating, tests included
  double collision_test_seconds = 0;    ///< of which yes/no/safety-distance tests
  long long collision_tests = 0;
  long long outcomes_taken = 0;  ///< test outcomes and link values taken from precedents (RatingBound::precedent)
  long long torque_evaluations = 0;
  void add(const RatingStatistics& o) {
    outcomes_taken += o.outcomes_taken;
    torque_rating_seconds += o.torque_rating_seconds;
    limit_rating_seconds += o.limit_rating_seconds;
    collision_rating_seconds += o.collision_rating_seconds;
    collision_test_seconds += o.collision_test_seconds;
    collision_tests += o.collision_tests;
    torque_evaluations += o.torque_evaluations;
  }
};

/// Rates sections of trajectories of one robot in one scene. Holds per-query scratch (link
/// poses, FCL objects), so one instance serves one thread.
class SectionRater {
 public:
  virtual ~SectionRater() = default;
  virtual SectionRating rate_section(const Trajectory& trajectory, int section, SafetyDistances mode) = 0;
  /// The same rating, allowed to stop early (see RatingBound). The default rates fully.
  virtual SectionRating rate_section(const Trajectory& trajectory, int section, SafetyDistances mode,
                                     const RatingBound& bound) {
    (void)bound;
    return rate_section(trajectory, section, mode);
  }
  virtual const RatingStatistics& statistics() const = 0;
};

/// The rater for task `task` of `scene` with the precision p of `parameters` (usually
/// scene.parameters), the robot among the scene's obstacles and `moving_bodies` (see
/// make_collision_world). `scene` must outlive it.
std::unique_ptr<SectionRater> make_section_rater(const Scene& scene, int task, const PlannerParameters& parameters,
                                                 std::vector<Obstacle> moving_bodies = {});

}  // namespace tvplan
