// tvplan — rating trajectories for the search: every section, or only those a change affects
// (section 8.1), through the rating cache, on the helper threads when there are any, and with
// a bound a rating may stop at (branch and bound, PlanOptions::bounded_ratings).
//
// The evaluator also owns the search's view of time: before every section rating it asks the
// termination condition, and once that says stop it rates nothing more — every trajectory
// rated from then on comes back partial, which the search only ever rejects.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "planner/planner.h"
#include "planner/progress.h"
#include "planner/rated_trajectory.h"
#include "planner/rating_cache.h"
#include "planner/rejection_instants.h"
#include "planner/termination.h"
#include "planner/worker_pool.h"

namespace tvplan {

class Evaluator {
 public:
  /// `rater` and options.helper_raters rate sections of trajectories of `robot`; `progress`
  /// (optional) is ticked by the planning thread before each of its ratings.
  Evaluator(const RobotModel& robot, SectionRater& rater, const PlannerParameters& parameters,
            const PlanOptions& options, TerminationCondition termination, ProgressReporter* progress = nullptr);

  /// The safety distances ratings are made with from now on (section 3.3).
  SafetyDistances mode() const { return mode_; }
  void set_mode(SafetyDistances mode) { mode_ = mode; }
  /// Whether the termination condition has said stop (it is not asked again).
  bool stopped() const { return stopped_; }
  RatingCounts counts() const { return cache_.counts(); }
  int helpers() const { return pool_ ? pool_->size() : 0; }

  std::shared_ptr<const Trajectory> generate(const BasePointTrajectory& bp) const;

  /// Every section of bp rated; with a bounded ceiling the rating may stop early and mark the
  /// result partial.
  RatedTrajectory rate_all(BasePointTrajectory bp, const Worker& worker = kMainThread,
                           const Ceiling& ceiling = Ceiling{});
  /// rate_all of each trajectory, on the helper threads too; the results are in input order
  /// whatever thread rated them. ceiling_of(i) (optional) gives trajectory i's ceiling when its
  /// rating starts; on_rated(i, r) is called as soon as trajectory i is rated.
  std::vector<RatedTrajectory> rate_all(std::vector<BasePointTrajectory> bps,
                                        const std::function<Ceiling(size_t)>& ceiling_of = nullptr,
                                        const std::function<void(size_t, const RatedTrajectory&)>& on_rated = nullptr);
  /// A trajectory equal to `base` except for base points `changed` (same number of points):
  /// re-rates only the sections the changed points affect. With a bounded ceiling the rating
  /// may stop early and mark it partial; helper threads may call it only so. `near` (optional,
  /// for the bounded rating): a trajectory closer to bp than base, whose sections' worst
  /// instants are visited first and whose worst sections are rated first.
  RatedTrajectory derive(const RatedTrajectory& base, BasePointTrajectory bp, const std::vector<int>& changed,
                         const Ceiling& ceiling = Ceiling{}, const Worker& worker = kMainThread,
                         const RatedTrajectory* near = nullptr);
  /// A trajectory made from `base` by inserting `delta` > 0 base points starting at index p, or
  /// (delta = −1) by deleting base point p. Sections away from the change keep their ratings.
  RatedTrajectory derive_structural(const RatedTrajectory& base, BasePointTrajectory bp, int p, int delta);

  /// Runs body(i, worker) for i = 0 … n−1 until `stop` is set (an index taken before is still
  /// run; indices are taken in increasing order). Called on the planning thread while the
  /// helper threads are idle, the indices are shared among all threads; otherwise they run in
  /// order on `worker`. Not with optimisation ratings: their raters are shared.
  void for_each_index(size_t n, const Worker& worker, const std::atomic<bool>& stop,
                      const std::function<void(size_t, const Worker&)>& body);

  /// Whether to stop rating: asks the termination condition (and ticks progress on the
  /// planning thread).
  bool stop(const Worker& worker);
  /// SectionRater::rate_section of the worker's rater, through the cache; adds the collision
  /// tests it made (none on a cache hit) to *tests if given.
  SectionRating rate_section(const Trajectory& exact, int s, const RatingBound& bound, const Worker& worker,
                             std::atomic<long long>* tests = nullptr);
  /// Stores a section's rating and its mandatory rating in r.
  void store(RatedTrajectory& r, int s, const SectionRating& rating) const;
  /// f_c·r_c^e_c of a collision rating.
  double weighted_collision(double collision) const;
  /// The mandatory rating of a section's rating (mandatory_rating, Def. 8.2).
  double mandatory(const SectionRating& rating) const;
  bool take_from_precedent() const { return options_.take_from_precedent; }
  /// Where bounded ratings of each section were last cut (PlanOptions::probe_rejection_instants);
  /// null when the option is off.
  RejectionInstants* rejection_instants() { return options_.probe_rejection_instants ? &rejection_instants_ : nullptr; }
  /// Probes made at remembered instants, and of those the ones that rejected their move.
  void count_instant_probe(bool rejected) {
    ++instant_probes_;
    if (rejected) ++instant_rejections_;
  }
  /// A section of a moved trajectory rated by a thread it was shared with (SectionShare).
  void count_shared_section() { ++shared_sections_; }
  long long shared_sections() const { return shared_sections_; }
  /// A bounded rating's collision tests by phase (rate_bounded); `complete`: r came out rated fully.
  void count_bounded_tests(long long probes, long long instant_probes, long long full, bool complete) {
    std::lock_guard<std::mutex> lock(bounded_tests_mutex_);
    bounded_tests_.probes += probes;
    bounded_tests_.instant_probes += instant_probes;
    (complete ? bounded_tests_.complete : bounded_tests_.rejected) += full;
  }
  BoundedRatingTests bounded_tests() const {
    std::lock_guard<std::mutex> lock(bounded_tests_mutex_);
    return bounded_tests_;
  }
  long long instant_probes() const { return instant_probes_; }
  long long instant_rejections() const { return instant_rejections_; }

 private:
  RatedTrajectory blank(BasePointTrajectory bp) const;
  /// Rates sections [first, last] of r fully; the ratings are the same on any number of threads.
  void rate(RatedTrajectory& r, int first, int last, const Worker& worker = kMainThread);

  const RobotModel& robot_;
  SectionRater& rater_;
  const PlannerParameters& p_;
  const PlanOptions& options_;
  TerminationCondition termination_;
  ProgressReporter* progress_;
  std::atomic<bool> stopped_{false};
  SafetyDistances mode_ = SafetyDistances::Approximate;
  RatingCache cache_;
  RejectionInstants rejection_instants_;
  std::atomic<long long> instant_probes_{0}, instant_rejections_{0}, shared_sections_{0};
  mutable std::mutex bounded_tests_mutex_;
  BoundedRatingTests bounded_tests_;
  std::unique_ptr<WorkerPool> pool_;  ///< helper threads, one per PlanOptions::helper_raters
  bool pool_busy_ = false;            ///< the planning thread is running jobs on pool_ (for_each_index)
};

/// Rates sections [first, last] of r against `ceiling` (bounded_rating.cpp): the sections with
/// the largest ratings in `base` first, each visiting first the instant where it was worst there
/// (without `base`: in order). Once the ceiling says no to the ratings so far (0 for sections
/// not yet rated), r is dropped and marked partial, which its full ratings would do too
/// (Ceiling: monotone); otherwise r ends up rated exactly as a full rating would rate it.
/// Whether r is partial does not depend on how many threads share the sections.
void rate_bounded(Evaluator& evaluator, RatedTrajectory& r, const RatedTrajectory* base, int first, int last,
                  const Ceiling& ceiling, const Worker& worker);

}  // namespace tvplan
