// tvplan — rating exact trajectories section by section (chapters 6 and 7).
//
// The planner sees ratings only through this header. A rating is ≥ 0 and zero exactly when
// the section satisfies the constraint (collision-free with the safety distances in use;
// every sampled torque within its limit). Ratings are graded: small improvements show.
#pragma once

#include <memory>

#include "model/model.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// Which safety distances the dynamic collision test uses (section 3.3, 7.3).
enum class SafetyDistances {
  Approximate, ///< reference-point movement: smaller, right most of the time; used while searching
  Exact,       ///< link-chain bound and σ bound: sound; final validation, and from then on if it fails
};

/// The mandatory ratings of one section (section 8.1).
struct SectionRating {
  double collision = 0; ///< r_c ≥ 0 (sum over links of the per-link collision value Ĉ_l, ch. 7)
  double torque = 0;    ///< r_t ≥ 0 (sum over joints of max relative overload, eq. 6.9/6.10)
};

/// Time spent in each rating since construction (Table 9.2's shares) and call counts.
struct RatingStatistics {
  double torque_rating_seconds = 0;
  double collision_rating_seconds = 0;  ///< whole collision rating, tests included
  double collision_test_seconds = 0;    ///< of which yes/no/safety-distance tests
  long long collision_tests = 0;
  long long torque_evaluations = 0;
};

/// Rates sections of trajectories of one robot in one scene. Holds per-query scratch (link
/// poses, FCL objects), so one instance serves one thread.
class SectionRater {
 public:
  virtual ~SectionRater() = default;
  virtual SectionRating rate_section(const Trajectory& trajectory, int section, SafetyDistances mode) = 0;
  virtual const RatingStatistics& statistics() const = 0;
};

/// The rater for task `task` of `scene` with the scene's precision p. `scene` must outlive it.
std::unique_ptr<SectionRater> make_section_rater(const Scene& scene, int task);

}  // namespace tvplan
