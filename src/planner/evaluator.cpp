// tvplan — Evaluator (see evaluator.h).
#include "planner/evaluator.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "planner/global_rating.h"
#include "trajectory/differential_drive.h"

namespace tvplan {

Evaluator::Evaluator(const RobotModel& robot, SectionRater& rater, const PlannerParameters& parameters,
                     const PlanOptions& options, TerminationCondition termination, ProgressReporter* progress)
    : robot_(robot), rater_(rater), p_(parameters), options_(options), termination_(std::move(termination)),
      progress_(progress) {
  if (!options_.helper_raters.empty())
    pool_ = std::make_unique<WorkerPool>(static_cast<int>(options_.helper_raters.size()));
}

std::shared_ptr<const Trajectory> Evaluator::generate(const BasePointTrajectory& bp) const {
  return std::shared_ptr<const Trajectory>(make_robot_trajectory(p_.trajectory_type, bp, robot_));
}

bool Evaluator::stop(const Worker& worker) {
  if (stopped_) return true;
  if (termination_()) {
    stopped_ = true;
    return true;
  }
  if (worker.main && progress_) progress_->tick();  // progress is reported by the planning thread only
  return false;
}

SectionRating Evaluator::rate_section(const Trajectory& exact, int s, const RatingBound& bound, const Worker& worker,
                                      std::atomic<long long>* tests) {
  std::string key = RatingCache::key(exact, s, mode_);
  std::shared_ptr<const CollisionRecord> cut_record;
  if (std::optional<SectionRating> hit = cache_.find(key, bound, &cut_record)) return *hit;
  SectionRater& rater = worker.main ? rater_ : *options_.helper_raters[static_cast<size_t>(worker.helper)];
  RatingBound with_termination = bound;
  with_termination.termination = &termination_;  // a long rating stops within the deadline too
  // An earlier cut rating of this motion (a probe's hint path, a rating stopped at its ceiling):
  // the tests it made are not made again (equal keys: the same motion over the same times).
  with_termination.own_record = std::move(cut_record);
  const long long tests_before = rater.statistics().collision_tests;
  const SectionRating rating = rater.rate_section(exact, s, mode_, with_termination);
  if (tests) *tests += rater.statistics().collision_tests - tests_before;
  // A rating cut by the termination condition is a lower bound like a cancelled one; the
  // search stops at its next question, and the cut rating is not kept.
  if (rating.exceeded && termination_()) {
    stopped_ = true;
    return rating;
  }
  cache_.insert(std::move(key), rating);
  return rating;
}

void Evaluator::store(RatedTrajectory& r, int s, const SectionRating& rating) const {
  r.ratings[s] = rating;
  r.mandatory[s] = mandatory(rating);
}

double Evaluator::mandatory(const SectionRating& rating) const { return mandatory_rating(rating, p_); }

double Evaluator::weighted_collision(double collision) const {
  return weighted_rating(collision, p_.collision_factor, p_.collision_exponent);
}

void Evaluator::for_each_index(size_t n, const Worker& worker, const std::atomic<bool>& stop,
                               const std::function<void(size_t, const Worker&)>& body) {
  if (!pool_ || !worker.main || pool_busy_ || n < 2 || !options_.optimisation.empty()) {
    for (size_t i = 0; i < n && !stop; ++i) body(i, worker);
    return;
  }
  std::atomic<size_t> next{0};
  auto job = [&](Worker w) {
    return [&, w] {
      // `stop` is checked before an index is taken: every index taken is run.
      while (!stop) {
        const size_t i = next++;
        if (i >= n) break;
        body(i, w);
      }
    };
  };
  std::vector<std::function<void()>> jobs;
  for (int h = 0; h < pool_->size(); ++h) jobs.push_back(job(Worker{false, h}));
  struct Busy {  // the planning thread's own job must not start another run
    bool& flag;
    explicit Busy(bool& f) : flag(f) { flag = true; }
    ~Busy() { flag = false; }
  } busy(pool_busy_);
  pool_->run(job(worker), jobs);
}

void Evaluator::rate(RatedTrajectory& r, int first, int last, const Worker& worker) {
  std::atomic<bool> stopped{false};
  for_each_index(static_cast<size_t>(last - first + 1), worker, stopped, [&](size_t i, const Worker& w) {
    const int s = first + static_cast<int>(i);
    if (stop(w)) {
      stopped = true;
      return;
    }
    store(r, s, rate_section(*r.exact, s, RatingBound{}, w));
    if (stopped_) {  // the rating was cut: r is not rated fully
      stopped = true;
      return;
    }
    if (!options_.optimisation.empty()) {
      double o = 0;
      for (const OptimisationTerm& term : options_.optimisation)
        o += weighted_rating(term.rater->rate_section(*r.exact, s), term.factor, term.exponent);
      r.optimisation[s] = o;
    }
  });
  if (stopped) r.partial = true;
}

RatedTrajectory Evaluator::blank(BasePointTrajectory bp) const {
  RatedTrajectory r;
  r.bp = std::move(bp);
  r.exact = generate(r.bp);
  r.mode = mode_;
  return r;
}

RatedTrajectory Evaluator::rate_all(BasePointTrajectory bp, const Worker& worker, const Ceiling& ceiling) {
  RatedTrajectory r = blank(std::move(bp));
  const int m = r.num_sections();
  r.ratings.assign(m, SectionRating{});
  r.mandatory.assign(m, 0.0);
  if (!options_.optimisation.empty()) r.optimisation.assign(m, 0.0);
  if (ceiling.bounded())
    rate_bounded(*this, r, nullptr, 0, m - 1, ceiling, worker);
  else
    rate(r, 0, m - 1, worker);
  return r;
}

std::vector<RatedTrajectory> Evaluator::rate_all(std::vector<BasePointTrajectory> bps,
                                                 const std::function<Ceiling(size_t)>& ceiling_of,
                                                 const std::function<void(size_t, const RatedTrajectory&)>& on_rated) {
  std::vector<std::optional<RatedTrajectory>> out(bps.size());
  const std::atomic<bool> never{false};
  for_each_index(bps.size(), kMainThread, never, [&](size_t i, const Worker& w) {
    out[i] = rate_all(std::move(bps[i]), w, ceiling_of ? ceiling_of(i) : Ceiling{});
    if (on_rated) on_rated(i, *out[i]);
  });
  std::vector<RatedTrajectory> rated;
  rated.reserve(out.size());
  for (auto& r : out) rated.push_back(std::move(*r));
  return rated;
}

RatedTrajectory Evaluator::derive(const RatedTrajectory& base, BasePointTrajectory bp, const std::vector<int>& changed,
                                  const Ceiling& ceiling, const Worker& worker, const RatedTrajectory* near) {
  RatedTrajectory r = blank(std::move(bp));
  r.ratings = base.ratings;
  r.mandatory = base.mandatory;
  r.optimisation = base.optimisation;
  int a = r.num_sections(), b = -1;
  for (int k : changed) {
    const auto range = r.exact->affected_sections(k);
    a = std::min(a, range.first);
    b = std::max(b, range.second);
  }
  a = std::max(a, 0);
  b = std::min(b, r.num_sections() - 1);
  if (ceiling.bounded())
    rate_bounded(*this, r, near ? near : &base, a, b, ceiling, worker);
  else
    rate(r, a, b);
  return r;
}

RatedTrajectory Evaluator::derive_structural(const RatedTrajectory& base, BasePointTrajectory bp, int p, int delta) {
  RatedTrajectory r = blank(std::move(bp));
  const int m = r.num_sections();
  // The points whose neighbourhood changed: the new points and the old ones next to them (new
  // indices). Treating them as "changed base points" gives a conservative set of sections to
  // re-rate for every trajectory type (section 5.3.3 / 5.4.3 locality).
  const int k_first = std::max(0, p - 1);
  const int k_last = std::min(m, delta > 0 ? p + delta : p);
  int a = m, b = -1;
  for (int k = k_first; k <= k_last; ++k) {
    const auto range = r.exact->affected_sections(k);
    a = std::min(a, range.first);
    b = std::max(b, range.second);
  }
  // The split (or merged) sections themselves.
  a = std::min(a, std::max(0, p - 1));
  b = std::max(b, std::min(m - 1, delta > 0 ? p + delta - 1 : p - 1));
  a = std::max(a, 0);
  b = std::min(b, m - 1);
  r.ratings.assign(m, SectionRating{});
  r.mandatory.assign(m, 0.0);
  if (!options_.optimisation.empty()) r.optimisation.assign(m, 0.0);
  for (int s = 0; s < m; ++s) {
    if (s >= a && s <= b) continue;
    const int old = s < a ? s : s - delta;
    r.ratings[s] = base.ratings[old];
    r.mandatory[s] = base.mandatory[old];
    if (!r.optimisation.empty()) r.optimisation[s] = base.optimisation[old];
  }
  rate(r, a, b);
  return r;
}

}  // namespace tvplan
