// tvplan — the planner of chapter 8 (functions move, moveSection, moveInterval, addSection,
// deleteSection, randomSection and planTrajectory of sections 8.2–8.3).
//
// The pseudo-code in the OCR text is garbled in places; where we had to reconstruct its intent
// the comment next to the code says so. Indices here are 0-based: section s runs from base
// point s to base point s+1 (the dissertation's S_i runs from b_{i-1} to b_i).
#include "planner/planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>

#include "planner/global_rating.h"
#include "planner/worker_pool.h"

namespace tvplan {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::NotSolved: return "not solved";
    case PlanStatus::TimeLimit: return "time limit";
    case PlanStatus::InvalidStart: return "invalid start";
    case PlanStatus::InvalidGoal: return "invalid goal";
  }
  return "unknown";
}

namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw InputError("planner parameters: " + message);
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void validate_parameters(const PlannerParameters& p) {
  auto positive = [](double v) { return v > 0 && !std::isnan(v); };
  auto finite_positive = [](double v) { return v > 0 && std::isfinite(v); };
  auto non_negative = [](double v) { return v >= 0 && std::isfinite(v); };
  require(finite_positive(p.precision), "precision must be > 0, got " + number(p.precision));
  require(non_negative(p.collision_factor), "collision factor must be ≥ 0, got " + number(p.collision_factor));
  require(non_negative(p.collision_exponent), "collision exponent must be ≥ 0, got " + number(p.collision_exponent));
  require(non_negative(p.torque_factor), "torque factor must be ≥ 0, got " + number(p.torque_factor));
  require(non_negative(p.torque_exponent), "torque exponent must be ≥ 0, got " + number(p.torque_exponent));
  // Section 8.1: "The condition for value ε is that it is greater than 0" — it is what makes
  // every accepted change a real improvement and the search finite.
  require(finite_positive(p.epsilon), "epsilon must be > 0, got " + number(p.epsilon));
  require(std::isfinite(p.zero), "zero (optimisation bound c_o) must be finite, got " + number(p.zero));
  require(finite_positive(p.step_size_revolute), "revolute step size must be > 0, got " + number(p.step_size_revolute));
  require(finite_positive(p.step_size_prismatic), "prismatic step size must be > 0, got " + number(p.step_size_prismatic));
  require(finite_positive(p.step_size_time), "time step size must be > 0, got " + number(p.step_size_time));
  require(finite_positive(p.time_distance), "time distance δ must be > 0, got " + number(p.time_distance));
  require(p.max_random >= 0, "number random must be ≥ 0, got " + std::to_string(p.max_random));
  require(p.random_set >= 1, "random set must be ≥ 1, got " + std::to_string(p.random_set));
  require(positive(p.time_limit), "time limit must be > 0, got " + number(p.time_limit));
}

namespace {

using Clock = std::chrono::steady_clock;

/// Thrown inside the search when the time limit has elapsed; caught in Planner::run, never
/// leaves plan().
struct TimeLimitReached {};

/// A base-point trajectory with its exact trajectory and cached section ratings.
struct Rated {
  BasePointTrajectory bp;
  std::shared_ptr<const Trajectory> exact;
  std::vector<SectionRating> ratings;   ///< per section, made with `mode`
  std::vector<double> mandatory;        ///< f_c·r_c^e_c + f_t·r_t^e_t per section
  std::vector<double> optimisation;     ///< Σ f_j r_j^e_j per section; empty without optimisation ratings
  SafetyDistances mode = SafetyDistances::Approximate;
  /// Rejected from lower bounds of its ratings (rate_bounded): some ratings are lower bounds or
  /// stale. Such a trajectory is only ever rejected, never kept.
  bool partial = false;
  int num_sections() const { return bp.num_sections(); }
};

/// What a moved trajectory must be ε-smaller than (Def. 8.4): ts's rating sequence on the
/// compared range, with the ε of the comparison (Planner::smaller_than).
struct Target {
  std::pair<int, int> range{0, -1};  ///< the sections compared
  std::vector<double> sequence;      ///< sequence(ts, range)
  double epsilon = 0;                ///< epsilon_for(ts)
};

/// Rating with a bound (branch and bound, rate_bounded): `possible(m)` says whether a
/// trajectory whose mandatory section ratings are at least m — its ratings so far while it is
/// rated, 0 where not yet — may still be kept. It must be monotone: raising ratings never turns
/// false into true, so a trajectory is dropped exactly when its full ratings would drop it.
/// Without `possible` every section is rated fully.
struct Ceiling {
  std::function<bool(const std::vector<double>& mandatory)> possible;
  const std::atomic<bool>* cancel = nullptr;  ///< RatingBound::cancel of every section
  bool bounded() const { return static_cast<bool>(possible); }
};

/// Which thread rates: the planning thread (with the planner's own rater, reporting progress)
/// or helper `helper` of PlanOptions::helper_raters.
struct Worker {
  bool main = true;
  int helper = -1;
};
constexpr Worker kMainThread{};

/// One element of the move list l of section 8.2.1: move dimension `dim` (num_dofs = time)
/// of the section's previous base point by dp·λ and of its next base point by dn·λ.
struct MoveTuple {
  int dim = 0;
  int dp = 0;
  int dn = 0;
};

bool same_point(const BasePoint& a, const BasePoint& b) { return a.t == b.t && a.q == b.q; }

class Planner {
 public:
  Planner(const Scene& scene, int task, SectionRater& rater, const PlannerParameters& parameters,
          const PlanOptions& options)
      : scene_(scene), rater_(rater), p_(parameters), options_(options), rng_(parameters.seed) {
    if (task < 0 || task >= static_cast<int>(scene.tasks.size()))
      throw InputError(scene.source_file, 0,
                       "task " + std::to_string(task) + " does not exist (the scene has " +
                           std::to_string(scene.tasks.size()) + ")");
    task_ = &scene.tasks[task];
    if (task_->robot < 0 || task_->robot >= static_cast<int>(scene.robots.size()))
      throw InputError(scene.source_file, task_->source_line,
                       "task '" + task_->name + "' names robot " + std::to_string(task_->robot) + ", which does not exist");
    robot_ = &scene.robots[task_->robot];
    n_ = robot_->num_dofs();
    validate_parameters(p_);
    for (const SectionRater* helper : options_.helper_raters)
      require(helper != nullptr && helper != &rater_, "a helper rater is missing or is the planner's own rater");
    if (!options_.helper_raters.empty())
      pool_ = std::make_unique<WorkerPool>(static_cast<int>(options_.helper_raters.size()));
    for (const OptimisationTerm& term : options_.optimisation) {
      require(term.rater != nullptr, "an optimisation term has no rater");
      require(term.factor >= 0 && std::isfinite(term.factor), "optimisation factor must be ≥ 0");
      require(term.exponent >= 0 && std::isfinite(term.exponent), "optimisation exponent must be ≥ 0");
    }
    require(options_.step_reduction_threshold >= 0 && std::isfinite(options_.step_reduction_threshold),
            "step reduction threshold must be ≥ 0");
    require(options_.step_escalations >= 0 && options_.step_escalations <= 30, "step escalations must be in [0, 30]");
    auto task_error = [&](const std::string& what) {
      return InputError(scene.source_file, task_->source_line, "task '" + task_->name + "': " + what);
    };
    if (task_->q_start.size() != n_ || task_->q_goal.size() != n_)
      throw task_error("start and goal need " + std::to_string(n_) + " values (one per configuration dimension)");
    if (!(task_->t_goal > task_->t_start) || !std::isfinite(task_->t_start) || !std::isfinite(task_->t_goal))
      throw task_error("goal time must be after start time");
    if (!task_->q_start.allFinite() || !task_->q_goal.allFinite()) throw task_error("start and goal must be finite");

    // Step sizes λ per configuration dimension, by the type of its primary joint (Table 8.1,
    // Table 9.1: degrees for revolute, the scene's length unit for prismatic dimensions).
    step_.resize(n_ + 1);
    revolute_.resize(n_);
    for (int j = 0; j < n_; ++j) {
      const int pj = robot_->dofs[j].primary_joint;
      const bool prismatic = pj >= 0 && pj < robot_->num_joints() && robot_->joints[pj].type == JointType::Prismatic;
      revolute_[j] = !prismatic;
      step_[j] = prismatic ? p_.step_size_prismatic : p_.step_size_revolute;
    }
    step_[n_] = p_.step_size_time;
    first_ = p_.search != SearchStrategy::Best;
    search_ = p_.search;
  }

  PlanResult run();

 private:
  // ---- trajectories and ratings -------------------------------------------------------------
  std::shared_ptr<const Trajectory> generate(const BasePointTrajectory& bp) const {
    return std::shared_ptr<const Trajectory>(make_trajectory(p_.trajectory_type, bp, robot_->dofs));
  }

  void check_clock(const Worker& worker = kMainThread) {
    const double now = elapsed();
    if (now > p_.time_limit) throw TimeLimitReached{};
    if (!worker.main) return;  // progress is reported by the planning thread only
    if (current_ && options_.progress && *options_.progress && now - last_progress_ >= options_.progress_interval) {
      last_progress_ = now;
      report_progress(now);
    }
  }

  void report_progress(double now) {
    if (!options_.progress || !*options_.progress) return;
    PlanProgress pr;
    pr.elapsed = now;
    pr.moves = stats_.moves;
    pr.exact_safety = mode_ == SafetyDistances::Exact;
    pr.restarts = stats_.restarts;
    if (current_) {
      pr.base_points = static_cast<int>(current_->bp.points.size());
      pr.worst_rating = worst_value(*current_);
    }
    (*options_.progress)(pr);
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  /// The key of the rating cache for section s of `exact`: the safety-distance mode, the base
  /// points the section's exact motion depends on (those k whose affected_sections(k) contain
  /// s), the section's place among them, and whether they include the start or the goal. Two
  /// sections with equal keys are the same motion over the same times, hence rated alike.
  std::string cache_key(const Trajectory& exact, int s) const {
    const BasePointTrajectory& bp = exact.base_points();
    const int last_point = static_cast<int>(bp.points.size()) - 1;
    int lo = last_point, hi = 0;
    for (int k = 0; k <= last_point; ++k) {
      const auto range = exact.affected_sections(k);
      if (range.first <= s && s <= range.second) {
        lo = std::min(lo, k);
        hi = std::max(hi, k);
      }
    }
    // Whatever affected_sections says, a section depends on its own two base points.
    lo = std::min(lo, s);
    hi = std::max(hi, s + 1);
    std::string key;
    auto put = [&key](const void* data, size_t size) { key.append(static_cast<const char*>(data), size); };
    const int header[4] = {static_cast<int>(mode_), s - lo, lo == 0, hi == last_point};
    put(header, sizeof header);
    for (int k = lo; k <= hi; ++k) {
      put(&bp.points[k].t, sizeof(double));
      put(bp.points[k].q.data(), sizeof(double) * static_cast<size_t>(bp.points[k].q.size()));
    }
    return key;
  }

  /// SectionRater::rate_section through a cache: the search rates the same local motion again
  /// and again (moveInterval re-scans a section whose last scan found nothing, addSection and
  /// deleteSection re-scan sections moveInterval just failed on), and a rating costs
  /// milliseconds. The cache changes no result, only the number of ratings made. A rating that
  /// stopped at its bound is kept as a lower bound: it answers later requests whose bound
  /// rejects it too, and is rated again for the others.
  /// Safe to call from the helper threads of speculative evaluation: the cache and the counters
  /// are shared under a lock, the rating itself runs outside it with the thread's own rater.
  SectionRating rate_section_cached(const Trajectory& exact, int s, const RatingBound& bound = RatingBound{},
                                    const Worker& worker = kMainThread) {
    std::string key = cache_key(exact, s);
    {
      std::lock_guard<std::mutex> lock(cache_mutex_);
      const auto hit = cache_.find(key);
      if (hit != cache_.end() && (!hit->second.exceeded || bound.rejects(hit->second.collision))) {
        ++stats_.rating_cache_hits;
        return hit->second;
      }
    }
    SectionRater& rater = worker.main ? rater_ : *options_.helper_raters[static_cast<size_t>(worker.helper)];
    const SectionRating rating = rater.rate_section(exact, s, mode_, bound);
    std::lock_guard<std::mutex> lock(cache_mutex_);
    ++stats_.sections_rated;
    if (rating.exceeded) ++stats_.ratings_cut;
    if (cache_.size() >= kCacheCapacity) {  // bounded memory; refills as needed
      cache_.clear();
      cache_record_bytes_ = 0;
    }
    // Records beyond their budget are not kept (a later move made from this rating then tests
    // its links again).
    SectionRating& kept = cache_[std::move(key)] = rating;
    if (cache_record_bytes_ + record_bytes(kept) > kCacheRecordBytes)
      kept.record.reset();
    else
      cache_record_bytes_ += record_bytes(kept);
    return rating;
  }

  void store(Rated& r, int s, const SectionRating& rating) {
    r.ratings[s] = rating;
    r.mandatory[s] = mandatory_rating(rating, p_);
  }

  /// Runs body(i, worker) for i = 0 … n−1 until `stop` is set (an index taken before is still
  /// run; indices are taken in increasing order). Called on the planning thread
  /// while the helper threads are idle, the indices are shared among all threads (each takes the
  /// next one); otherwise they run in order on `worker`. Without optimisation ratings only:
  /// their raters are shared.
  template <class Body>
  void for_each_index(size_t n, const Worker& worker, const std::atomic<bool>& stop, Body body) {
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

  /// Rates sections [first, last] of r (with the current safety-distance mode), on every
  /// thread when for_each_index can share them; the ratings are the same either way.
  void rate(Rated& r, int first, int last, const Worker& worker = kMainThread) {
    const std::atomic<bool> never{false};
    for_each_index(static_cast<size_t>(last - first + 1), worker, never, [&](size_t i, const Worker& w) {
      const int s = first + static_cast<int>(i);
      check_clock(w);
      store(r, s, rate_section_cached(*r.exact, s, RatingBound{}, w));
      if (!options_.optimisation.empty()) {
        double o = 0;
        for (const OptimisationTerm& term : options_.optimisation)
          o += weighted_rating(term.rater->rate_section(*r.exact, s), term.factor, term.exponent);
        r.optimisation[s] = o;
      }
    });
  }

  /// Whether bounded ratings may be used: not with optimisation ratings, whose phase change
  /// would need more care.
  bool bounds_allowed() const { return options_.bounded_ratings && options_.optimisation.empty(); }

  /// The ceiling of a move against ts on `range`: possible while smaller_on could still hold.
  /// None when ts is zero (nothing is smaller: move_section stops first). Monotone: raising a
  /// section's rating makes the sorted sequence R1 larger element by element; then (8.1) of
  /// Def. 8.4 can only fail more, the prefix l of (8.2) can only shrink and its sums only fall,
  /// and "R1 is R2 with sections vanished" (n = l < m) for the raised ratings holds for the
  /// lower ones too; zero as a whole likewise. So a move is dropped at the worst rating W of ts
  /// where a section reaches it (k = 1 of (8.1)), at the k-th section reaching W when k
  /// sections tie, and where the largest ratings fall by too little for ε in (8.2).
  Ceiling ceiling(const Rated& ts, std::pair<int, int> range) const {
    Ceiling c;
    if (!bounds_allowed() || zero(ts)) return c;
    auto target = std::make_shared<const Target>(Target{range, sequence(ts, range.first, range.second), epsilon_for(ts)});
    c.possible = [this, target](const std::vector<double>& mandatory) { return smaller_than(mandatory, {}, *target); };
    return c;
  }

  /// smaller_on(t1, ts, range) for t1 given by its mandatory and optimisation ratings, against
  /// a target made from ts: the one test of acceptance, for rated trajectories and for the
  /// lower bounds of rate_bounded alike. Monotone in the ratings (see ceiling()).
  bool smaller_than(const std::vector<double>& mandatory, const std::vector<double>& optimisation,
                    const Target& t) const {
    const std::vector<double> all = extended_section_ratings(mandatory, optimisation, p_.zero);
    return smaller(range_sequence(all, t.range.first, t.range.second), zero_values(all), t.sequence, false, t.epsilon);
  }

  /// Rates sections [first, last] of r against the ceiling: the sections with the largest
  /// ratings in `base` first (the likeliest to drop r), each visiting first the instant where
  /// it was worst there (without `base`: in order). Every section's rating so far, and 0 for
  /// those not yet rated, is a lower bound on its mandatory rating; once ceiling.possible says
  /// no to these bounds, r is dropped and marked partial, which the full ratings would do too
  /// (Ceiling: monotone). Otherwise r ends up rated exactly as rate() would rate it. Whether r
  /// is partial does not depend on how many threads share the sections (for_each_index).
  void rate_bounded(Rated& r, const Rated* base, int first, int last, const Ceiling& ceiling, const Worker& worker) {
    std::vector<int> order;
    for (int s = first; s <= last; ++s) order.push_back(s);
    if (base)
      std::stable_sort(order.begin(), order.end(),
                       [&](int x, int y) { return base->ratings[x].collision > base->ratings[y].collision; });
    const size_t n = order.size();
    // Lower bounds of the mandatory ratings of [first, last], shared with the other threads.
    std::unique_ptr<std::atomic<double>[]> lower(new std::atomic<double>[n]);
    for (size_t i = 0; i < n; ++i) lower[i] = 0.0;
    // Whether r can still be kept with section s at mandatory rating m (s < 0: none).
    // (The other threads write r.mandatory[first … last]: only the sections outside are read.)
    auto possible = [&](int s, double m) {
      std::vector<double> mandatory(r.mandatory.size());
      for (int k = 0; k < static_cast<int>(mandatory.size()); ++k)
        mandatory[k] = k < first || k > last ? r.mandatory[k] : k == s ? m : lower[k - first].load(std::memory_order_relaxed);
      return ceiling.possible(mandatory);
    };
    std::atomic<bool> rejected{!possible(-1, 0)};
    auto bound_of = [&](int s) {
      RatingBound bound;
      if (base) bound.hint_time = base->ratings[s].worst_time;
      if (base && options_.take_from_precedent) {
        bound.precedent = base->exact.get();
        bound.precedent_record = base->ratings[s].record;
      }
      bound.cancel = ceiling.cancel;
      bound.rejects_collision = [&possible, s, this](double rc) {
        return !possible(s, weighted_rating(rc, p_.collision_factor, p_.collision_exponent));
      };
      return bound;
    };
    std::vector<char> rated(n, 0);  // each entry written by one thread; read after the join
    // A section's rating is final: its lower bound becomes its rating.
    auto done = [&](size_t i, const SectionRating& rating) {
      const int s = order[i];
      store(r, s, rating);
      rated[i] = 1;
      lower[static_cast<size_t>(s - first)] = r.mandatory[s];
      if (!possible(-1, 0)) rejected = true;
    };
    // First each section's hint path alone — its rating where it was worst, a lower bound in
    // a few tests. A move is dropped at once if these bounds show it, and otherwise they let
    // each full rating below stop earlier: one section's bisection is cut by what the others
    // are known to reach (puma-trap: 8 % fewer collision tests, puma-bottleneck 5 %).
    if (base && n >= 2)
      for_each_index(n, worker, rejected, [&](size_t i, const Worker& w) {
        const int s = order[i];
        if (!std::isfinite(base->ratings[s].worst_time)) return;
        check_clock(w);
        RatingBound probe = bound_of(s);
        probe.hint_path_only = true;
        const SectionRating rating = rate_section_cached(*r.exact, s, probe, w);
        if (!rating.exceeded) return done(i, rating);
        lower[static_cast<size_t>(s - first)] = weighted_rating(rating.collision, p_.collision_factor, p_.collision_exponent);
        if (!possible(-1, 0)) rejected = true;
      });
    for_each_index(n, worker, rejected, [&](size_t i, const Worker& w) {
      if (rated[i]) return;
      const int s = order[i];
      check_clock(w);
      const SectionRating rating = rate_section_cached(*r.exact, s, bound_of(s), w);
      if (rating.exceeded) {
        store(r, s, rating);
        rejected = true;
        return;
      }
      done(i, rating);
    });
    r.partial = rejected;
  }

  /// Every section of bp rated; with a bounded ceiling the rating may stop early and mark the
  /// result partial (rate_bounded).
  Rated rate_all(BasePointTrajectory bp, const Worker& worker = kMainThread, const Ceiling& ceiling = Ceiling{}) {
    Rated r;
    r.bp = std::move(bp);
    r.exact = generate(r.bp);
    const int m = r.num_sections();
    r.ratings.assign(m, SectionRating{});
    r.mandatory.assign(m, 0.0);
    if (!options_.optimisation.empty()) r.optimisation.assign(m, 0.0);
    r.mode = mode_;
    if (ceiling.bounded())
      rate_bounded(r, nullptr, 0, m - 1, ceiling, worker);
    else
      rate(r, 0, m - 1, worker);
    return r;
  }

  /// rate_all of each trajectory, on the helper threads too when there are any (and no
  /// optimisation ratings); the results are in input order whatever thread rated them.
  /// ceiling_of(i) (optional) gives trajectory i's ceiling when its rating starts; on_rated(i, r)
  /// is called as soon as trajectory i is rated.
  std::vector<Rated> rate_all(std::vector<BasePointTrajectory> bps,
                              const std::function<Ceiling(size_t)>& ceiling_of = nullptr,
                              const std::function<void(size_t, const Rated&)>& on_rated = nullptr) {
    std::vector<std::optional<Rated>> out(bps.size());
    const std::atomic<bool> never{false};
    for_each_index(bps.size(), kMainThread, never, [&](size_t i, const Worker& w) {
      out[i] = rate_all(std::move(bps[i]), w, ceiling_of ? ceiling_of(i) : Ceiling{});
      if (on_rated) on_rated(i, *out[i]);
    });
    std::vector<Rated> rated;
    rated.reserve(out.size());
    for (auto& r : out) rated.push_back(std::move(*r));
    return rated;
  }

  /// A trajectory equal to `base` except for base points `changed` (same number of points):
  /// re-rates only the sections the changed points affect (section 8.1: "recalculation of a
  /// rating is only necessary for parts of the trajectory which have changed").
  /// With a bounded `ceiling` (see ceiling()) the rating may stop early and mark r partial.
  /// Helper threads (worker.main false) may call it only with a bounded ceiling and without
  /// optimisation ratings (rate_bounded is thread-safe, rate() is not).
  /// `near` (optional, for the bounded rating): a trajectory closer to bp than base, whose
  /// sections' worst instants are visited first and whose worst sections are rated first.
  Rated derive(const Rated& base, BasePointTrajectory bp, const std::vector<int>& changed,
               const Ceiling& ceiling = Ceiling{}, const Worker& worker = kMainThread, const Rated* near = nullptr) {
    Rated r;
    r.bp = std::move(bp);
    r.exact = generate(r.bp);
    r.ratings = base.ratings;
    r.mandatory = base.mandatory;
    r.optimisation = base.optimisation;
    r.mode = mode_;
    int a = r.num_sections(), b = -1;
    for (int k : changed) {
      const auto range = r.exact->affected_sections(k);
      a = std::min(a, range.first);
      b = std::max(b, range.second);
    }
    a = std::max(a, 0);
    b = std::min(b, r.num_sections() - 1);
    if (ceiling.bounded())
      rate_bounded(r, near ? near : &base, a, b, ceiling, worker);
    else
      rate(r, a, b);
    return r;
  }

  /// A trajectory made from `base` by inserting `delta` > 0 base points starting at index p, or
  /// (delta = −1) by deleting base point p. Sections away from the change keep their ratings.
  Rated derive_structural(const Rated& base, BasePointTrajectory bp, int p, int delta) {
    Rated r;
    r.bp = std::move(bp);
    r.exact = generate(r.bp);
    r.mode = mode_;
    const int m = r.num_sections();
    // The points whose neighbourhood changed: the new points and the old ones next to them
    // (new indices). Treating them as "changed base points" gives a conservative set of
    // sections to re-rate for every trajectory type (section 5.3.3 / 5.4.3 locality).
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

  // ---- the global rating (section 8.1) ------------------------------------------------------
  std::vector<double> extended(const Rated& r) const {
    return extended_section_ratings(r.mandatory, r.optimisation, p_.zero);
  }
  /// The rating sequence of the extended ratings `all` restricted to sections [first, last]
  /// (the extended ratings themselves depend on the whole trajectory: mandatory or
  /// optimisation phase).
  std::vector<double> range_sequence(const std::vector<double>& all, int first, int last) const {
    return rating_sequence(std::vector<double>(all.begin() + first, all.begin() + last + 1), p_.zero);
  }
  /// Def. 8.5 on extended ratings: none above c_o.
  bool zero_values(const std::vector<double>& all) const {
    return std::none_of(all.begin(), all.end(), [&](double v) { return v > p_.zero; });
  }
  std::vector<double> sequence(const Rated& r, int first, int last) const {
    return range_sequence(extended(r), first, last);
  }
  std::vector<double> sequence(const Rated& r) const { return sequence(r.mandatory, r.optimisation); }
  /// The rating sequence of a trajectory given by its section ratings (Def. 8.3).
  std::vector<double> sequence(const std::vector<double>& mandatory, const std::vector<double>& optimisation) const {
    return rating_sequence(extended_section_ratings(mandatory, optimisation, p_.zero), p_.zero);
  }
  /// Def. 8.5.
  bool zero(const Rated& r) const { return zero_values(extended(r)); }
  /// maxRating(T) of section 8.2.1: the worst section, the smaller index on ties; −1 if zero.
  int max_rating(const Rated& r) const {
    const std::vector<double> all = extended(r);
    int worst = -1;
    for (int s = 0; s < static_cast<int>(all.size()); ++s)
      if (all[s] > p_.zero && (worst < 0 || all[s] > all[worst])) worst = s;
    return worst;
  }
  double worst_value(const Rated& r) const {
    const std::vector<double> all = extended(r);
    return all.empty() ? p_.zero : *std::max_element(all.begin(), all.end());
  }

  /// Step-size reduction near the optimum (section 8.3). The text gives
  /// λ' = λ·log_{λ+1}(r_max − c_o + 1) below the threshold r_max − c_o < λ, and λ' = λ above it;
  /// we use the threshold ρ of PlanOptions in place of the numerical value of λ.
  double step_factor(const Rated& r) const {
    const double rho = options_.step_reduction_threshold;
    const double excess = worst_value(r) - p_.zero;
    if (rho <= 0 || excess >= rho || excess <= 0) return 1;
    return std::log1p(excess) / std::log1p(rho);
  }

  // ---- the search (section 8.2) -------------------------------------------------------------
  /// generateList() of section 8.2.1: 8 tuples (dp, dn) ∈ {−1,0,1}² \ {(0,0)} per dimension, the
  /// dimensions bottom-up or top-down through the robot's topology (time last, as dimension n of
  /// the time configuration), optionally starting at a random dimension of that cyclic order.
  std::vector<MoveTuple> generate_list() {
    std::vector<int> order = robot_->topology.dof_order_bottom_up;
    if (static_cast<int>(order.size()) != n_) {
      order.resize(n_);
      for (int j = 0; j < n_; ++j) order[j] = j;
    }
    if (search_ == SearchStrategy::TopDown) std::reverse(order.begin(), order.end());
    order.push_back(n_);
    if (p_.random_start && first_) {
      const int start = static_cast<int>(rng_() % static_cast<std::uint64_t>(order.size()));
      std::rotate(order.begin(), order.begin() + start, order.end());
    }
    // The order of the 8 tuples within a dimension is not given; we try shifting the whole
    // section first, then one end, then tilting it.
    static const int kTuples[8][2] = {{1, 1}, {-1, -1}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, -1}, {-1, 1}};
    std::vector<MoveTuple> list;
    for (int dim : order)
      for (const auto& t : kTuples) list.push_back(MoveTuple{dim, t[0], t[1]});
    return list;
  }

  /// listRemove + listInsert: the tuples of a successful dimension go to the front.
  void move_to_front(int dim) {
    std::stable_partition(list_.begin(), list_.end(), [dim](const MoveTuple& t) { return t.dim == dim; });
  }

  /// move() of section 8.2.1: section s moved in dimension mt.dim by (dp, dn)·λ·scale. Start and
  /// goal never move; configurations are clipped to the dimension's limits (a move that the
  /// clipping cancels completely is impossible); times keep δ to their neighbours.
  bool move(const BasePointTrajectory& from, int s, const MoveTuple& mt, double scale, BasePointTrajectory& to,
            std::vector<int>& changed) const {
    const int m = from.num_sections();
    if ((s == 0 && mt.dp != 0) || (s + 1 == m && mt.dn != 0)) return false;
    const double dp = mt.dp * step_[mt.dim] * scale;
    const double dn = mt.dn * step_[mt.dim] * scale;
    to = from;
    BasePoint& bp = to.points[s];
    BasePoint& bn = to.points[s + 1];
    if (mt.dim < n_) {
      const Dof& dof = robot_->dofs[mt.dim];
      if (mt.dp != 0) bp.q[mt.dim] = std::clamp(bp.q[mt.dim] + dp, dof.lower, dof.upper);
      if (mt.dn != 0) bn.q[mt.dim] = std::clamp(bn.q[mt.dim] + dn, dof.lower, dof.upper);
    } else {
      const double delta = p_.time_distance;
      bp.t += dp;
      bn.t += dn;
      if (mt.dp != 0 && bp.t < from.points[s - 1].t + delta) return false;
      if (mt.dn != 0 && bn.t > from.points[s + 2].t - delta) return false;
      if (bn.t - bp.t < delta) return false;
    }
    changed.clear();
    if (!same_point(bp, from.points[s])) changed.push_back(s);
    if (!same_point(bn, from.points[s + 1])) changed.push_back(s + 1);
    return !changed.empty();
  }

  /// The sections the ε-smaller relation is restricted to when section s is moved: those
  /// affected by its movable base points (section 8.1, end; 8.2.1).
  std::pair<int, int> compare_range(const Rated& r, int s) const {
    int a = r.num_sections(), b = -1;
    for (int k : {s, s + 1}) {
      if (k == 0 || k == r.num_sections()) continue;
      const auto range = r.exact->affected_sections(k);
      a = std::min(a, range.first);
      b = std::max(b, range.second);
    }
    return {std::max(a, 0), std::min(b, r.num_sections() - 1)};
  }

  /// ε' for comparisons against t2: ε reduced near the optimum by the factor λ'/λ of the step
  /// reduction (section 8.3), but not below 10⁻³ε. Our extension: once the worst rating is
  /// below ε itself, a move can only be accepted by reaching zero — the rating must then drop
  /// by more than its own value — so the search stalls just short of a solution. Steps shrink
  /// with λ' and rating changes shrink with them, so ε must shrink alike ("the epsilon value
  /// should reflect the steepness of the rating function … ideal if we could adjust the
  /// epsilon value on-the-fly during planning", 9.1.2). The floor keeps ε' > 0 bounded away
  /// from zero, which is what makes the sequence of ε-smaller trajectories finite (8.1).
  double epsilon_for(const Rated& t2) const {
    if (!options_.reduce_epsilon) return p_.epsilon;
    return p_.epsilon * std::max(step_factor(t2), 1e-3);
  }
  bool smaller_on(const Rated& t1, const Rated& t2, std::pair<int, int> range) const {
    if (zero(t2)) return false;
    return smaller_than(t1.mandatory, t1.optimisation, Target{range, sequence(t2, range.first, range.second), epsilon_for(t2)});
  }
  bool smaller_whole(const Rated& t1, const Rated& t2) const {
    return smaller(sequence(t1), zero(t1), sequence(t2), zero(t2), epsilon_for(t2));
  }

  /// moveSection() of section 8.2.1. For each tuple of the list, the section is moved from the
  /// anchor Ta by λ', 2λ', 4λ', … as long as every step gives an ε-smaller trajectory than the
  /// best so far Ts. "First": the first improving tuple is taken, its dimension moves to the
  /// front of the list and the scan restarts from the new trajectory. "Best": the whole list is
  /// scanned from the same anchor and the best result is taken; then the scan repeats from it.
  /// (The OCR's test "if (first ∧ moved)" must mean "this tuple improved": `moved` is always
  /// false when its loop ends.)
  ///
  /// Step escalation (our extension, see PlanOptions::step_escalations): when no tuple of the
  /// list gives an ε-smaller trajectory at λ', the whole list is tried again at 2λ', 4λ', …
  bool move_section(Rated& tn, const Rated& to, int s, bool escalate) {
    tn = to;
    if (zero(to)) return false;
    const std::pair<int, int> range = compare_range(to, s);
    if (range.first > range.second) return false;  // a single section: nothing can move
    // Zero on the range but not as a whole: a move changes only the range, so the moved
    // trajectory is not zero either, and nothing is ε-smaller than an empty rating sequence
    // (Def. 8.4). No move can be accepted; rating them would only cost time.
    if (sequence(to, range.first, range.second).empty()) return false;
    const double reduced = step_factor(to);
    const int levels = escalate ? options_.step_escalations : std::min(1, options_.step_escalations);
    for (int level = 0; level <= levels; ++level)
      if (move_section_at(tn, to, s, range, std::ldexp(reduced, level))) return true;
    tn = to;
    return false;
  }

  /// One moveSection scan of the list with initial step scale0·λ (see move_section).
  bool move_section_at(Rated& tn, const Rated& to, int s, std::pair<int, int> range, double scale0) {
    Rated ta = to;  // anchor of the moves
    Rated ts = to;  // best trajectory found so far
    bool moved_any = false;
    bool moved_one = true;
    BasePointTrajectory bp;
    std::vector<int> changed;
    Prefetch prefetch;  // first steps of later tuples, rated ahead from the anchor ta
    while (moved_one && !zero(ts)) {
      moved_one = false;
      size_t e = 0;
      prefetch.clear();
      while (e < list_.size() && !zero(ts)) {
        const MoveTuple mt = list_[e];
        bool improved = false;
        double scale = scale0;
        while (!zero(ts)) {
          std::optional<Rated> tt;
          if (!improved) {
            tt = first_step(prefetch, ta, ts, s, range, scale0, e);
            if (!tt) break;
          } else {
            if (!move(ta.bp, s, mt, scale, bp, changed)) break;
            // Clipping at a limit can make a doubled step land where the last one did.
            if (same_point(bp.points[s], ts.bp.points[s]) && same_point(bp.points[s + 1], ts.bp.points[s + 1])) break;
            // ts, the step before, is nearer the doubled step than the anchor.
            tt = derive(ta, bp, changed, ceiling(ts, range), kMainThread, &ts);
          }
          ++stats_.move_attempts;
          if (tt->partial || !smaller_on(*tt, ts, range)) break;
          ts = std::move(*tt);
          ++stats_.moves;
          improved = true;
          scale *= 2;  // "if a step in one direction was successful, the step size is doubled"
        }
        if (improved) moved_one = moved_any = true;
        if (first_ && improved) {
          ta = ts;
          move_to_front(mt.dim);
          e = 0;
          prefetch.clear();  // rated from the old anchor
          continue;
        }
        ++e;
      }
      if (!first_ && moved_one) ta = ts;
    }
    tn = std::move(ts);
    return moved_any;
  }

  /// A moved trajectory rated ahead of the scan, with stats_.moves when it was rated (which
  /// tells whether ts has changed since).
  struct Prefetched {
    Rated rated;
    long long moves;
  };
  /// Moved trajectories rated ahead of the scan, by index into the move list (speculation).
  using Prefetch = std::unordered_map<size_t, Prefetched>;

  /// The first step (scale0·λ) of tuple e of the list from anchor ta, rated against ts; nullopt
  /// if the move is impossible. With helper threads (PlanOptions::helper_raters) the first
  /// steps of the next possible tuples are rated at the same time and kept in `prefetch` for
  /// when the scan reaches them. Speculation changes no decision: a prefetched
  /// trajectory is the one the scan would generate (same anchor — the prefetch is cleared when
  /// the anchor moves), and its rating is the full one unless it was rejected against ts
  /// (partial). A partial one is used only if ts is still the one it was rejected against
  /// (with best search ts improves while the anchor stays, and "not smaller than the old ts"
  /// need not mean "not smaller than the new one"); otherwise it is rated again.
  std::optional<Rated> first_step(Prefetch& prefetch, const Rated& ta, const Rated& ts, int s,
                                  std::pair<int, int> range, double scale0, size_t e) {
    const auto hit = prefetch.find(e);
    if (hit != prefetch.end()) {
      const bool valid = !hit->second.rated.partial || hit->second.moves == stats_.moves;
      std::optional<Rated> r = std::move(hit->second.rated);
      prefetch.erase(hit);
      if (valid) return r;
    }
    BasePointTrajectory bp;
    std::vector<int> changed;
    if (!move(ta.bp, s, list_[e], scale0, bp, changed)) return std::nullopt;
    const Ceiling c = ceiling(ts, range);
    const int helpers = pool_ ? pool_->size() : 0;
    if (helpers == 0 || !c.bounded()) return derive(ta, std::move(bp), changed, c);
    // Every thread takes the next tuple of the list (in list order) whose move is possible and
    // rates its first step, until the earliest tuple whose step is accepted is known: the
    // sequential scan stops there too, and every tuple before it has been taken (indices are
    // handed out in increasing order). Only the tuples in flight at that moment are wasted;
    // the threads idle once per accepted move, not once per batch of tuples.
    std::vector<size_t> index{e};
    std::vector<BasePointTrajectory> moved{std::move(bp)};
    std::vector<std::vector<int>> moved_points{changed};
    for (size_t f = e + 1; f < list_.size(); ++f) {
      if (prefetch.count(f) || !move(ta.bp, s, list_[f], scale0, bp, changed)) continue;
      index.push_back(f);
      moved.push_back(bp);
      moved_points.push_back(changed);
    }
    const size_t n = index.size();
    std::vector<std::optional<Rated>> out(n);
    std::atomic<bool> decided{false};
    std::atomic<size_t> earliest{n};  // the earliest accepted entry found so far
    // Entries after an accepted one are not needed: their ratings in flight stop at once
    // (RatingBound::cancel) and are dropped.
    std::unique_ptr<std::atomic<bool>[]> unneeded(new std::atomic<bool>[n]);
    for (size_t i = 0; i < n; ++i) unneeded[i] = false;
    for_each_index(n, kMainThread, decided, [&](size_t i, const Worker& w) {
      if (i > earliest) return;
      Ceiling ci = c;
      ci.cancel = &unneeded[i];
      out[i] = derive(ta, moved[i], moved_points[i], ci, w);
      if (unneeded[i]) {
        out[i].reset();
        return;
      }
      if (out[i]->partial || !smaller_on(*out[i], ts, range)) return;
      for (size_t k = earliest; i < k && !earliest.compare_exchange_weak(k, i);) {
      }
      for (size_t k = i + 1; k < n; ++k) unneeded[k] = true;
      decided = true;
    });
    for (size_t i = 1; i < index.size(); ++i)
      if (out[i]) {
        prefetch.emplace(index[i], Prefetched{std::move(*out[i]), stats_.moves});
        ++stats_.speculative_ratings;
      }
    return std::move(out[0]);
  }

  /// moveInterval() of section 8.2.1: move the worst section of [first, last], then its
  /// neighbours outwards as long as they move, and repeat with the new worst section. Only the
  /// worst section escalates its steps fully (move_section); the neighbours, which readjust,
  /// escalate once (to 2λ'): a stuck neighbour would otherwise cost four scans of the list
  /// (measured: puma-star 38 s → 2.6 s; without the one level sliding-door is not solved). (The
  /// OCR's loops start at i − 1 and i + 1; the prose — "then those sections immediately to the
  /// left and to the right of the worst section" — says s − 1 and s + 1.)
  bool move_interval(Rated& tn, const Rated& to, int first, int last) {
    list_ = generate_list();
    Rated cur = to;
    Rated next;
    int s = max_rating(cur);
    bool moved_any = false;
    bool moved_one = true;
    while (moved_one && s >= first && s <= last) {
      moved_one = move_section(next, cur, s, true);
      if (moved_one) cur = next;
      bool moved = moved_one;
      for (int q = s - 1; q >= first && moved; --q) {
        moved = move_section(next, cur, q, false);
        if (moved) cur = next;
      }
      moved = moved_one;
      for (int q = s + 1; q <= last && moved; ++q) {
        moved = move_section(next, cur, q, false);
        if (moved) cur = next;
      }
      if (moved_one) {
        moved_any = true;
        s = max_rating(cur);
      }
    }
    tn = std::move(cur);
    return moved_any;
  }

  BasePoint on_trajectory(const Rated& r, double t) const {
    TrajectoryState state;
    r.exact->evaluate(t, state);
    return BasePoint{state.q, t};
  }

  /// addSection() of section 8.2.2: a base point at the middle of section s (first at its worst
  /// instant, PlanOptions::add_at_worst_instant) taken from the exact
  /// trajectory (two, at the thirds, if the trajectory has one section), then moveInterval over
  /// the whole trajectory; accepted if ε-smaller than the old trajectory (compared as a whole,
  /// as the text assumes) or zero.
  bool add_section(Rated& tn, const Rated& to, int s) {
    const double delta = p_.time_distance;
    const double t0 = to.bp.points[s].t, t1 = to.bp.points[s + 1].t;
    if (to.num_sections() == 1) {
      const double ta = t0 + (t1 - t0) / 3, tb = t0 + 2 * (t1 - t0) / 3;
      if (ta - t0 < delta || tb - ta < delta || t1 - tb < delta) return false;
      BasePointTrajectory bp = to.bp;
      bp.points.insert(bp.points.begin() + s + 1, {on_trajectory(to, ta), on_trajectory(to, tb)});
      return readjust_and_accept(tn, to, derive_structural(to, std::move(bp), s + 1, 2));
    }
    const double middle = t0 + (t1 - t0) / 2;
    if (middle - t0 < delta || t1 - middle < delta) return false;
    // Our extension (PlanOptions::add_at_worst_instant): first where the section is worst,
    // kept δ away from its ends; if that is not accepted, the dissertation's middle.
    std::vector<double> times;
    const double worst = to.ratings[s].worst_time;
    if (options_.add_at_worst_instant && std::isfinite(worst)) {
      const double t = std::clamp(worst, t0 + delta, t1 - delta);
      if (std::abs(t - middle) > delta) times.push_back(t);
    }
    times.push_back(middle);
    for (double t : times) {
      BasePointTrajectory bp = to.bp;
      bp.points.insert(bp.points.begin() + s + 1, on_trajectory(to, t));
      if (readjust_and_accept(tn, to, derive_structural(to, std::move(bp), s + 1, 1))) return true;
    }
    return false;
  }

  /// The common end of addSection and deleteSection (8.2.2, 8.2.3): re-adjust the changed
  /// trajectory by moveInterval over all sections (unless it is already zero), and accept it
  /// into `tn` if it is then smaller than `to`.
  bool readjust_and_accept(Rated& tn, const Rated& to, Rated tt) {
    Rated ts;
    if (zero(tt))
      ts = std::move(tt);
    else
      move_interval(ts, tt, 0, tt.num_sections() - 1);
    if (!smaller_whole(ts, to)) return false;
    tn = std::move(ts);
    return true;
  }

  /// deleteSection() of section 8.2.3: drop the section's later base point (the earlier one if
  /// the later is the goal), then moveInterval; accepted if ε-smaller or zero.
  bool delete_section(Rated& tn, const Rated& to, int s) {
    const int m = to.num_sections();
    if (m < 2) return false;
    const int d = (s + 1 == m) ? s : s + 1;
    BasePointTrajectory bp = to.bp;
    bp.points.erase(bp.points.begin() + d);
    Rated tt = derive_structural(to, std::move(bp), d, -1);
    return readjust_and_accept(tn, to, std::move(tt));
  }

  /// Bottom-up ⇄ top-down (best search has no order).
  static SearchStrategy other_order(SearchStrategy s) {
    return s == SearchStrategy::BottomUp ? SearchStrategy::TopDown : SearchStrategy::BottomUp;
  }

  /// At a stall (moves, add and delete all failed): whether to go on in the other order of the
  /// move list (bottom-up ⇄ top-down) before a random move or giving up. Once per stall: the
  /// flag is cleared by every accepted change, so a stall in both orders in a row is a real
  /// local minimum of the search of 8.2 and ends as the dissertation's does. Best search
  /// scans the whole list and takes the best move, so its order does not matter.
  bool switch_order() {
    if (!options_.switch_order_on_stall || order_switched_ || search_ == SearchStrategy::Best) return false;
    search_ = other_order(search_);
    order_switched_ = true;
    return true;
  }

  /// When the search gives up (8.3): whether to run it again from the trivial trajectory
  /// (PlanOptions::restart_other_order, max_restarts), first with the move list in the other
  /// order than the parameters', then alternating. Which basin first improvement descends into
  /// is decided by the first dimensions of the list (puma-bottleneck: bottom-up swings the base
  /// joint round and stalls there; top-down bends the wrist first and is solved), and a stall
  /// in both orders in a row does not leave it. Further restarts only help a randomised search:
  /// its random moves then come from further on in the stream.
  bool restart() {
    if (!options_.restart_other_order) return false;
    const bool randomised = p_.max_random > 0 || p_.random_start;
    const long long allowed = randomised ? options_.max_restarts : (p_.search == SearchStrategy::Best ? 0 : 1);
    if (stats_.restarts >= std::min<long long>(allowed, options_.max_restarts)) return false;
    ++stats_.restarts;
    search_ = stats_.restarts % 2 == 1 && p_.search != SearchStrategy::Best ? other_order(p_.search) : p_.search;
    order_switched_ = false;
    return true;
  }

  /// A uniform number in [0, 1) from the top 53 bits (deterministic for a seed on any
  /// standard library, unlike std::uniform_real_distribution).
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

  /// randomSection() of section 8.2.4: a random configuration ω_r for the middle time t_r of
  /// section s, applied to every base point with the weight of its time distance from t_r,
  /// relative to the distance of the start (before t_r) or the goal (after it):
  ///   ω_j ← (Δt_j/Δt_0)·ω_j + (1 − Δt_j/Δt_0)·ω_r   (t_j < t_r),   Δt_m in place of Δt_0 after.
  /// Times are not changed. Of random_set such trajectories the best is taken; then more are made
  /// as long as each is better than the one taken (capped at another 10·random_set).
  bool random_section(Rated& tn, const Rated& to, int s) {
    BasePointTrajectory base = to.bp;
    const double t0 = base.points[s].t, t1 = base.points[s + 1].t;
    const double tr = (t0 + t1) / 2;
    if (base.num_sections() == 1) {
      // "If the trajectory consists of only one section … we have to add a base point before
      // making the random movement."
      if (tr - t0 < p_.time_distance || t1 - tr < p_.time_distance) return false;
      base.points.insert(base.points.begin() + 1, on_trajectory(to, tr));
    }
    const double ts_ = base.points.front().t, tg = base.points.back().t;
    const Eigen::VectorXd q_mid = on_trajectory(to, tr).q;
    auto make = [&]() {
      Eigen::VectorXd qr(n_);
      for (int j = 0; j < n_; ++j) {
        const Dof& dof = robot_->dofs[j];
        double lo = dof.lower, hi = dof.upper;
        if (!std::isfinite(lo) || !std::isfinite(hi)) {
          // Unlimited dimension: half a turn either way for revolute ones, ten steps for others.
          const double half = revolute_[j] ? 3.14159265358979323846 : 10 * step_[j];
          lo = std::max(lo, q_mid[j] - half);
          hi = std::min(hi, q_mid[j] + half);
        }
        qr[j] = lo + uniform() * (hi - lo);
      }
      BasePointTrajectory bp = base;
      for (size_t k = 1; k + 1 < bp.points.size(); ++k) {
        BasePoint& b = bp.points[k];
        const double w = b.t < tr ? (tr - b.t) / (tr - ts_) : (b.t - tr) / (tg - tr);
        b.q = w * b.q + (1 - w) * qr;
        for (int j = 0; j < n_; ++j) b.q[j] = std::clamp(b.q[j], robot_->dofs[j].lower, robot_->dofs[j].upper);
      }
      return bp;
    };
    std::optional<Rated> best;
    std::vector<double> best_seq;
    // The random set is drawn first (the random numbers in the same order as one by one), then
    // rated on all threads. Of the set, trajectory i is taken iff it is lexicographically
    // better than every earlier one and no later one is better than it; so its rating stops
    // (branch and bound) once its ratings so far show it is not better than an earlier one
    // rated fully, or that a later one rated fully is better. Lexicographic order is monotone
    // as Def. 8.4 is (see ceiling()): raising ratings only makes a sequence larger. The
    // trajectories dropped are those the full ratings would not take; the rest are rated fully.
    std::vector<BasePointTrajectory> drawn;
    for (int i = 0; i < p_.random_set; ++i) drawn.push_back(make());
    std::mutex done_mutex;
    std::vector<std::pair<size_t, std::vector<double>>> done;  // fully rated: index, sequence
    auto ceiling_of = [&](size_t i) {
      Ceiling c;
      if (!bounds_allowed()) return c;
      c.possible = [&, i](const std::vector<double>& mandatory) {
        const std::vector<double> seq = sequence(mandatory, {});
        std::lock_guard<std::mutex> lock(done_mutex);
        for (const auto& [j, other] : done)
          if (j < i ? !lexicographically_better(seq, other) : lexicographically_better(other, seq)) return false;
        return true;
      };
      return c;
    };
    auto rated = [&](size_t i, const Rated& c) {
      if (c.partial) return;
      std::lock_guard<std::mutex> lock(done_mutex);
      done.emplace_back(i, sequence(c));
    };
    for (Rated& c : rate_all(std::move(drawn), ceiling_of, rated)) {
      if (c.partial) continue;
      std::vector<double> seq = sequence(c);
      if (!best || lexicographically_better(seq, best_seq)) {
        best = std::move(c);
        best_seq = std::move(seq);
      }
    }
    // Then more, one by one, as long as each is better than the one taken.
    for (int i = 0; i < 10 * p_.random_set; ++i) {
      Ceiling c;
      if (bounds_allowed())
        c.possible = [&](const std::vector<double>& mandatory) {
          return lexicographically_better(sequence(mandatory, {}), best_seq);
        };
      Rated next = rate_all(make(), kMainThread, c);
      if (next.partial) break;
      std::vector<double> seq = sequence(next);
      if (!lexicographically_better(seq, best_seq)) break;
      best = std::move(next);
      best_seq = std::move(seq);
    }
    tn = std::move(*best);
    return true;
  }

  /// The best trajectory seen (for NotSolved and TimeLimit results): lexicographic on the
  /// rating sequences; a change of safety-distance mode makes earlier ratings incomparable.
  void note_best(const Rated& r) {
    if (!best_ || best_->mode != r.mode || lexicographically_better(sequence(r), sequence(*best_))) best_ = r;
  }

  /// Whether q lies within every configuration dimension's limits; else `why` names the first
  /// dimension that does not.
  bool within_limits(const Eigen::VectorXd& q, std::string& why) const {
    for (int j = 0; j < n_; ++j) {
      const Dof& dof = robot_->dofs[j];
      if (q[j] < dof.lower || q[j] > dof.upper) {
        std::ostringstream s;
        s << "value " << q[j] << " of dimension '" << dof.name << "' is outside [" << dof.lower << ", " << dof.upper
          << "]";
        why = s.str();
        return false;
      }
    }
    return true;
  }

  /// Resting at q over [t_a, t_b]: the robot must be able to stay at its start and goal.
  bool rest_violates(const Eigen::VectorXd& q, double ta, double tb, std::string& why) {
    BasePointTrajectory rest;
    rest.points = {BasePoint{q, ta}, BasePoint{q, tb}};
    Rated r = rate_all(rest);
    if (r.mandatory[0] > 0) {
      std::ostringstream s;
      s << "resting there for " << (tb - ta) << " s is rated collision " << r.ratings[0].collision << ", torque "
        << r.ratings[0].torque << " (no trajectory starting or ending there can be rated zero; a robot closer than the "
        << "precision p = " << p_.precision << " to an obstacle counts as colliding)";
      why = s.str();
      return true;
    }
    return false;
  }

  PlanResult result(const Rated& r, PlanStatus status) const {
    PlanResult res;
    res.status = status;
    res.base_points = r.bp;
    res.trajectory = r.exact;
    res.section_ratings = r.ratings;
    res.section_values = extended(r);
    res.rating = sequence(r);
    res.worst_rating = res.rating.empty() ? p_.zero : res.rating.front();
    res.safety_distances = r.mode;
    return res;
  }

  const Scene& scene_;
  SectionRater& rater_;
  const PlannerParameters& p_;
  const PlanOptions& options_;
  const Task* task_ = nullptr;
  const RobotModel* robot_ = nullptr;
  int n_ = 0;                    ///< configuration dimensions; dimension n_ of a move is time
  std::vector<double> step_;     ///< λ per dimension (time last)
  std::vector<bool> revolute_;   ///< per configuration dimension: its primary joint is revolute
  bool first_ = true;            ///< "first" (BottomUp/TopDown) or "best" (Best) in moveSection
  SearchStrategy search_ = SearchStrategy::BottomUp;  ///< the order of the move list now (see switch_order_on_stall)
  bool order_switched_ = false;  ///< switched since the last accepted change
  std::mt19937_64 rng_;
  std::vector<MoveTuple> list_;  ///< the move list l, regenerated by each moveInterval
  SafetyDistances mode_ = SafetyDistances::Approximate;
  PlanStatistics stats_;
  bool exact_needed_ = false;
  Clock::time_point start_;
  double last_progress_ = 0;
  const Rated* current_ = nullptr;
  std::optional<Rated> best_;
  std::mutex cache_mutex_;  ///< guards cache_ and the rating counters of stats_ (speculation)
  std::unique_ptr<WorkerPool> pool_;  ///< helper threads, one per PlanOptions::helper_raters
  bool pool_busy_ = false;            ///< the planning thread is running jobs on pool_ (for_each_index)
  static constexpr size_t kCacheCapacity = 100000;  ///< entries of a few hundred bytes each (tens of MB at most)
  static constexpr size_t kCacheRecordBytes = size_t{64} << 20;  ///< the records the cache keeps
  size_t cache_record_bytes_ = 0;
  std::unordered_map<std::string, SectionRating> cache_;  ///< see rate_section_cached
};

PlanResult Planner::run() {
  start_ = Clock::now();
  BasePointTrajectory trivial;
  trivial.points = {BasePoint{task_->q_start, task_->t_start}, BasePoint{task_->q_goal, task_->t_goal}};

  auto finish = [&](PlanResult res) {
    res.exact_safety_needed = exact_needed_;
    stats_.wall_seconds = elapsed();
    res.statistics = stats_;
    if (options_.progress && *options_.progress) {
      PlanProgress pr;
      pr.elapsed = stats_.wall_seconds;
      pr.base_points = static_cast<int>(res.base_points.points.size());
      pr.worst_rating = res.worst_rating;
      pr.moves = stats_.moves;
      pr.exact_safety = mode_ == SafetyDistances::Exact;
      pr.restarts = stats_.restarts;
      (*options_.progress)(pr);
    }
    return res;
  };
  auto invalid = [&](PlanStatus status, const std::string& why) {
    PlanResult res;
    res.status = status;
    res.message = why;
    res.base_points = trivial;
    res.trajectory = generate(trivial);
    return finish(std::move(res));
  };

  std::string why;
  if (!within_limits(task_->q_start, why)) return invalid(PlanStatus::InvalidStart, "start " + why);
  if (!within_limits(task_->q_goal, why)) return invalid(PlanStatus::InvalidGoal, "goal " + why);

  try {
    // The robot rests at start and goal (section 4.5); if resting there already violates a
    // mandatory constraint no trajectory can be free. We rate the rest over δ (at most half the
    // task), the shortest interval the planner ever gives a section.
    const double rest = std::min(p_.time_distance, (task_->t_goal - task_->t_start) / 2);
    if (rest_violates(task_->q_start, task_->t_start, task_->t_start + rest, why))
      return invalid(PlanStatus::InvalidStart, "start: " + why);
    if (rest_violates(task_->q_goal, task_->t_goal - rest, task_->t_goal, why))
      return invalid(PlanStatus::InvalidGoal, "goal: " + why);

    // planTrajectory (section 8.3), with the validation of section 3.3 where the rating is zero;
    // run again from the trivial trajectory in the other order if it gives up (restart()).
    Rated t = rate_all(trivial);
    current_ = &t;
    note_best(t);
    int r = 0;  // randomised movements made so far
    while (true) {
      if (zero(t)) {
        if (mode_ == SafetyDistances::Exact) return finish(result(t, PlanStatus::Solved));
        // Searching used approximate safety distances; validate with exact ones on every section.
        ++stats_.validations;
        mode_ = SafetyDistances::Exact;
        Rated v = rate_all(t.bp);
        t = std::move(v);
        if (zero(t)) return finish(result(t, PlanStatus::Solved));
        exact_needed_ = true;  // from now on plan with exact safety distances
        note_best(t);
        continue;
      }
      // The OCR shows "while (r ? max …)"; "<" would never run with max = 0, which the
      // experiments used (Table 9.1), so it is "≤": the search fails once a random move
      // beyond max would be needed.
      if (r > p_.max_random) {
        if (!restart()) break;
        r = 0;
        t = rate_all(trivial);
        continue;
      }
      ++stats_.iterations;
      Rated tt;
      if (move_interval(tt, t, 0, t.num_sections() - 1)) {
        t = std::move(tt);
        note_best(t);
        order_switched_ = false;
      }
      if (zero(t)) continue;
      const int s = max_rating(t);
      if (add_section(tt, t, s)) {
        t = std::move(tt);
        ++stats_.adds;
        note_best(t);
        order_switched_ = false;
      } else if (delete_section(tt, t, s)) {
        t = std::move(tt);
        ++stats_.deletes;
        note_best(t);
        order_switched_ = false;
      } else if (switch_order()) {
        // Our extension (PlanOptions::switch_order_on_stall): a stall of first-improvement in
        // one order of the move list is not yet a local minimum of the other order's search.
        ++stats_.order_switches;
        continue;
      } else if (r++ < p_.max_random) {
        if (random_section(tt, t, s)) {
          t = std::move(tt);
          ++stats_.random_moves;
        }
      }
    }
    // The search gave up on the approximate ratings, which are only the search's estimate:
    // the best trajectory may still be free with the exact safety distances (a near miss
    // within p at an approximate test instant that the exact bisection does not rate). Exact
    // zero is what Solved means (3.3), so check it once before giving up.
    if (best_->mode == SafetyDistances::Approximate) {
      ++stats_.validations;
      mode_ = SafetyDistances::Exact;
      Rated v = rate_all(best_->bp);
      if (zero(v)) return finish(result(v, PlanStatus::Solved));
      mode_ = SafetyDistances::Approximate;
    }
    return finish(result(*best_, PlanStatus::NotSolved));
  } catch (const TimeLimitReached&) {
    current_ = nullptr;  // pointed into the try block
    if (best_) return finish(result(*best_, PlanStatus::TimeLimit));
    PlanResult res;
    res.status = PlanStatus::TimeLimit;
    res.base_points = trivial;
    res.trajectory = generate(trivial);
    return finish(std::move(res));
  }
}

}  // namespace

PlanResult plan(const Scene& scene, int task, SectionRater& rater, const PlannerParameters& parameters,
                const ProgressCallback* progress) {
  PlanOptions options;
  options.progress = progress;
  return plan(scene, task, rater, parameters, options);
}

PlanResult plan(const Scene& scene, int task, SectionRater& rater, const PlannerParameters& parameters,
                const PlanOptions& options) {
  Planner planner(scene, task, rater, parameters, options);
  return planner.run();
}

}  // namespace tvplan
