#include "rating/collision_rating.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tvplan {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// 2·sin(min(δ, π)/2): the largest chord of a circle of radius 1 swept by an angle δ ≥ 0
/// (the thesis writes √(2(1 − cos δ)) with cos δ = −1 beyond π, the same value).
double chord(double delta) { return 2 * std::sin(std::min(std::abs(delta), kPi) / 2); }

/// Bisection depth after which an interval is rated whatever its safety distances (with
/// d = max(p, largest pair distance), so still sound). 2⁻⁴⁰ of a section is far below any
/// time step that matters; it only guards against a trajectory whose speeds do not shrink.
constexpr int kMaxDepth = 40;

/// Below the precision p (issue 19 item 2) an interval that is not proven free is bisected at
/// most kFinerLevels levels further, and not once its safety distances are at most
/// p/2^kFinerLevels (Section::floor): the clearance the rating resolves for a moving robot.
constexpr int kFinerLevels = kClearanceFinerLevels;
static_assert(kVerifyFinerLevels > kFinerLevels && kVerifyFinerLevels < 30, "the floor p/2^levels stays a normal number");

/// What the clearance criterion (Section::decide) makes of one interval of the bisection.
enum class Verdict {
  Free,    ///< the test with the interval's own safety distances proved it free
  Bisect,  ///< not proven free; halving may prove it, or find where it collides
  Rate,    ///< rated with safety distance p (section 7.2): a collision or a near-collision
};

/// RatingBound::termination is asked at every this many-th interval (a power of two): often
/// enough to stop within microseconds, rarely enough that the clock reads cost nothing.
constexpr long long kTerminationPeriod = 32;

/// A counter read in a few nanoseconds: x86's time-stamp counter (constant-rate on the
/// machines tvplan targets), elsewhere steady_clock's ticks. The tests are timed with it, not
/// with steady_clock: two clock reads per test cost 4 % of an easy plan (rotating cube, a box
/// test takes well under a microsecond), and the counter is converted to seconds per section by
/// the section's own steady_clock time (rate_collision), so its rate need not be known.
std::uint64_t ticks() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_ia32_rdtsc();
#else
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

/// Adds the ticks of a scope to `sink`.
class TickWatch {
 public:
  explicit TickWatch(std::uint64_t& sink) : sink_(sink), start_(ticks()) {}
  ~TickWatch() { sink_ += ticks() - start_; }
  TickWatch(const TickWatch&) = delete;
  TickWatch& operator=(const TickWatch&) = delete;

 private:
  std::uint64_t& sink_;
  std::uint64_t start_;
};


void check_section(const Trajectory& trajectory, int section, double precision) {
  if (section < 0 || section >= trajectory.num_sections())
    throw InputError("collision rating: section " + std::to_string(section) + " outside [0, " +
                     std::to_string(trajectory.num_sections()) + ")");
  if (!(precision > 0) || !std::isfinite(precision))
    throw InputError("collision rating: precision must be a positive number of metres, not " + std::to_string(precision));
}

std::string format_time(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", t);
  return buf;
}

/// One section's bisection: its inputs, the scratch of the exact bounds, and the statistics.
struct Section {
  const CollisionWorld& world;
  CollisionRatingData& data;
  const Trajectory& trajectory;
  double p;
  SafetyDistances mode;
  double t0 = 0, t1 = 0;
  SectionBounds bounds;
  Eigen::VectorXd speed, q_lo, q_hi;
  TrajectoryState& ref_state;       ///< data.ref_state
  KinematicsData& ref_kinematics;   ///< data.ref_kinematics
  CollisionRatingStatistics stats;
  std::uint64_t test_ticks = 0;  ///< ticks() inside the static tests
  RatingBound bound;
  /// The record being made (data.record, emptied), and the precedent's with which test
  /// outcomes it may take (per outcome entry: the link, or both links of the self pair, move
  /// alike).
  CollisionRecord& record;
  const CollisionRecord* precedent = nullptr;
  std::vector<char> alike;
  /// An earlier rating's record of this section's own motion (RatingBound::own_record), or null.
  const CollisionRecord* own = nullptr;
  /// Per link: it and every body it is rated against (its rating partners) move alike.
  std::vector<char> value_alike;
  std::vector<double> values;         ///< scratch of one rated instant
  /// Levels the clearance criterion bisects below the first within p, and the floor p/2^levels
  /// of safety distances (Section::decide): kFinerLevels, or more for verify's finer re-check.
  int finer_levels = kFinerLevels;
  double floor = 0;
  std::vector<char> can_rate;  ///< scratch of largest_possible: per link, whether it may be nonzero
  double worst = 0;  ///< largest rated value so far
  double worst_time = std::numeric_limits<double>::quiet_NaN();
  bool exceeded = false;  ///< bound.rejects(worst): stop

  Section(const CollisionWorld& w, CollisionRatingData& d, const Trajectory& tr, int section, double precision,
          SafetyDistances m)
      : world(w), data(d), trajectory(tr), p(precision), mode(m), ref_state(d.ref_state),
        ref_kinematics(d.ref_kinematics), record(d.record), floor(precision / (1 << kFinerLevels)) {
    check_section(tr, section, precision);
    const RobotModel& robot = w.robot_model();
    const auto& points = tr.base_points().points;
    if (points.front().q.size() != robot.num_dofs())
      throw InputError("collision rating: the trajectory has " + std::to_string(points.front().q.size()) +
                       " configuration dimensions, the robot " + std::to_string(robot.num_dofs()));
    t0 = points[static_cast<size_t>(section)].t;
    t1 = points[static_cast<size_t>(section) + 1].t;
    switch (m) {
      case SafetyDistances::Exact:
        bounds = tr.section_bounds(section);
        speed = tr.section_max_speed(section);
        break;
      case SafetyDistances::Approximate:
        if (static_cast<int>(ref_kinematics.X_WL.size()) != robot.num_links()) ref_kinematics = make_kinematics_data(robot);
        break;
    }
    d.test.distances.link.assign(w.links.size(), 0.0);
    d.test.distances.obstacle.assign(w.obstacles.size(), 0.0);
    record.mode = m;
    record.precision = precision;
    record.entries = num_test_outcomes(w);
    record.intervals.clear();
    record.outcomes.clear();
    record.rated.clear();
    record.active.clear();
    record.values.clear();
    record.touches.clear();
  }

  /// Takes the precedent's record if it was made in the same mode with the same precision for
  /// the same time span (an interval's name then means the same times, so the obstacles and
  /// their safety distances are as there) and the dimensions of some link's chain move alike
  /// (and else none). The base moves alike with any trajectory of the same span.
  void take_precedent(const RatingBound& bound, int section) {
    const CollisionRecord* r = bound.precedent_record.get();
    if (!bound.precedent || !r || r->mode != mode || r->precision != p || r->entries != record.entries) return;
    const auto& other = bound.precedent->base_points().points;
    if (section + 1 >= static_cast<int>(other.size()) || other[static_cast<size_t>(section)].t != t0 ||
        other[static_cast<size_t>(section) + 1].t != t1)
      return;
    const std::vector<char> dims = trajectory.dimensions_alike(section, *bound.precedent);
    const RobotModel& robot = world.robot_model();
    alike.assign(record.entries, 0);
    bool any = false;
    for (size_t l = 0; l < world.links.size(); ++l) {
      bool same = true;
      for (int j : data.chains[l]) {
        const int dof = robot.joints[static_cast<size_t>(j)].dof;
        same = same && dof >= 0 && dof < static_cast<int>(dims.size()) && dims[static_cast<size_t>(dof)];
      }
      alike[l] = same;
      any = any || same;
    }
    size_t k = world.links.size();
    for_each_self_pair(world, data.self_pairs, [&](int a, int b) {
      alike[k++] = alike[static_cast<size_t>(a)] && alike[static_cast<size_t>(b)];
      return true;
    });
    value_alike.assign(world.links.size(), 0);
    for (size_t l = 0; l < world.links.size(); ++l) {
      bool same = alike[l];
      for (int k = 0; k < world.num_links() && same; ++k)
        same = !rates_against(world, static_cast<int>(l), k) || alike[static_cast<size_t>(k)];
      value_alike[l] = same;
    }
    if (any) precedent = r;
  }

  /// Takes the earlier record of the section's own motion if it was made in the same mode with
  /// the same precision (the caller vouches for the motion: RatingBound::own_record).
  void take_own(const RatingBound& bound) {
    const CollisionRecord* r = bound.own_record.get();
    if (r && r->mode == mode && r->precision == p && r->entries == record.entries) own = r;
  }

  /// Rates the placed configuration of interval `name` with safety distance d (rate_configuration),
  /// taking from the precedent the values of links that move alike with their partners where d
  /// and the activity of the link and its partners are as there; records the values.
  double rate_instant(std::uint64_t name, double d, const std::vector<char>& active) {
    const size_t n = world.links.size();
    values.assign(n, std::numeric_limits<double>::quiet_NaN());
    const CollisionRecord::RatedInstant* mine = own ? own->find_rated(name) : nullptr;
    if (mine && mine->d != d) mine = nullptr;
    if (mine) {
      // The same configuration, d and active links: every value computed there (the others
      // were not needed there, nor are they here).
      std::copy_n(&own->values[mine->offset], n, values.begin());
      ++stats.own_tests;
    } else {
      ++stats.tests;
      ++stats.rated_tests;
    }
    if (!mine && precedent)
      if (const CollisionRecord::RatedInstant* known = precedent->find_rated(name); known && known->d == d) {
        const char* was_active = &precedent->active[known->offset];
        const double* was = &precedent->values[known->offset];
        for (size_t l = 0; l < n; ++l) {
          if (!value_alike[l] || std::isnan(was[l]) || was_active[l] != active[l]) continue;
          bool same = true;
          for (int k = 0; k < static_cast<int>(n) && same; ++k)
            same = !rates_against(world, static_cast<int>(l), k) || was_active[k] == active[static_cast<size_t>(k)];
          if (!same) continue;
          values[l] = was[l];
          ++stats.reused_values;
        }
      }
    const double value = rate_configuration(world, data.collision, d, nullptr, &active, &values);
    record.rated.push_back({name, d, static_cast<std::uint32_t>(record.values.size())});
    record.active.insert(record.active.end(), active.begin(), active.end());
    record.values.insert(record.values.end(), values.begin(), values.end());
    return value;
  }

  /// The safety-distance test of interval `name` for the active links (its distances placed
  /// in data.test), deciding every link and taking the outcomes the precedent knows; records
  /// the outcomes. True if free.
  bool test_interval(std::uint64_t name, const std::vector<char>& active, SafetyDistanceResult& result) {
    TickWatch w(test_ticks);
    SafetyDistanceRequest& request = data.test;
    request.active = active;
    request.decide_every_link = true;
    request.record_outcomes = true;
    std::vector<TestOutcome>& known = request.known_outcomes;
    known.assign(record.entries, kUnknownOutcome);
    const TestOutcome* mine = own ? own->find(name) : nullptr;
    if (mine) {
      // Every test the earlier rating made here; those it did not make (inactive links, pairs
      // of links already not free) are not made here either.
      std::copy_n(mine, record.entries, known.begin());
      ++stats.own_tests;
    } else {
      ++stats.tests;
    }
    if (!mine && precedent)
      if (const TestOutcome* was = precedent->find(name))
        for (size_t e = 0; e < known.size(); ++e)
          if (alike[e] && was[e] != kUnknownOutcome) {
            known[e] = was[e];
            ++stats.reused_outcomes;
          }
    const bool free = free_with_safety_distances(world, data.collision, request, result);
    record.intervals.emplace_back(name, static_cast<std::uint32_t>(record.outcomes.size()));
    record.outcomes.insert(record.outcomes.end(), result.outcomes.begin(), result.outcomes.end());
    return free;
  }

  /// Whether some active link of the placed configuration touches what it is tested against
  /// (the test with safety distance 0).
  bool touching(const std::vector<char>& active) {
    TickWatch w(test_ticks);
    ++stats.tests;
    data.contact.active = active;
    return !free_with_safety_distances(world, data.collision, data.contact, data.contact_result);
  }
  /// touching() of interval `name`, taken from the own record where it was made there; recorded.
  bool touching(std::uint64_t name, const std::vector<char>& active) {
    const int known = own ? own->find_touch(name) : -1;
    if (known >= 0) ++stats.own_tests;
    const bool touches = known >= 0 ? known == 1 : touching(active);
    record.touches.emplace_back(name, static_cast<char>(touches));
    return touches;
  }

  /// The one clearance criterion of rate_collision and first_collision (so of `tvplan rate`,
  /// `plan`, its refusals, `check` and `verify`) for the placed interval `name`, whose largest
  /// pair safety distance is `largest`, `finer` levels below the first one within p.
  /// Section 7.4 rates an interval as soon as its safety distances are within p, with safety
  /// distance p, so a robot resting 2 mm from a table at p = 10 mm is "colliding". Here the
  /// safety distances are what the motion between the rated instants needs (7.3): an interval
  /// is free when the test with its own distances proves it free (a body at rest needs 0).
  /// Within p, one that is not is bisected further while its midpoint touches nothing, for at
  /// most finer_levels levels and down to the floor; then it is rated as 7.4 rates it
  /// (safety distance p), which keeps the search's gradient at a real (near-)collision.
  Verdict decide(std::uint64_t name, int depth, int finer, double largest, const std::vector<char>& active,
                 SafetyDistanceResult& result) {
    if (test_interval(name, active, result)) return Verdict::Free;
    if (depth >= kMaxDepth) return Verdict::Rate;
    if (largest > p) return Verdict::Bisect;
    if (finer >= finer_levels || largest <= floor || touching(name, active)) return Verdict::Rate;
    return Verdict::Bisect;
  }

  /// An upper bound of the value of every instant of an interval whose links not proven free
  /// are `active`, rated with safety distance p (section 7.2): C_l = max(0, r_l + d − c) ≤
  /// r_l + d for an active link, r_l + d for a link whose parent (not the base) is not 0, and 0
  /// for any other link (rate_configuration). So Σ (r_l + p) over the active links and their
  /// descendants bounds the instants below it. (Their d is p; only the depth guard, at 2⁻⁴⁰ of
  /// a section, rates with max(p, the pair distance), where this could fall short.)
  double largest_possible(const std::vector<char>& active) {
    can_rate.assign(world.links.size(), 0);
    double sum = 0;
    for (int l : world.link_order) {
      const LinkCollisionGeometry& L = world.links[static_cast<size_t>(l)];
      const bool may = active[static_cast<size_t>(l)] || (L.parent > 0 && can_rate[static_cast<size_t>(L.parent)]);
      can_rate[static_cast<size_t>(l)] = may;
      if (may) sum += L.extension + p;
    }
    return sum;
  }

  /// Rates the placed instant tm of interval `name` with safety distance d and keeps the
  /// section's maximum (and its time) in worst; asks the bound when the maximum grows.
  void rate_leaf(std::uint64_t name, double tm, double d, const std::vector<char>& active) {
    TickWatch w(test_ticks);
    const double value = rate_instant(name, d, active);
    // The earliest instant on ties, so that worst_time does not depend on the visiting order.
    if (value > worst || (value > 0 && value == worst && tm < worst_time)) {
      // The bound is asked only when the maximum grows (it is monotone, and may cost more
      // than a comparison: the planner's looks at the other sections of the move).
      if (value > worst && bound.rejects(value)) exceeded = true;
      worst = value;
      worst_time = tm;
    }
  }
};

/// Reference points of links and moving obstacles at time t, from their poses X_WL and X_WO
/// (X_WO: the obstacles' poses at t; null to evaluate them here).
void reference_sample(const Section& s, double t, const std::vector<Pose>& X_WL, const std::vector<Pose>* X_WO,
                      ReferenceSample& r) {
  r.t = t;
  r.links.resize(s.world.links.size());
  for (size_t l = 0; l < s.world.links.size(); ++l)
    for (size_t k = 0; k < 3; ++k) r.links[l][k] = X_WL[l] * s.world.links[l].reference_points[k];
  r.obstacles.resize(s.world.obstacles.size());
  for (size_t o = 0; o < s.world.obstacles.size(); ++o) {
    if (s.world.obstacles[o].is_static) continue;
    const Pose X = X_WO ? (*X_WO)[o] : s.world.obstacles[o].motion->pose(t);
    for (size_t k = 0; k < 3; ++k) r.obstacles[o][k] = X * s.world.obstacles[o].reference_points[k];
  }
}

/// Reference points at time t, evaluating the trajectory into the section's own scratch.
void reference_sample_at(Section& s, double t, ReferenceSample& r) {
  s.trajectory.evaluate(t, s.ref_state);
  forward_kinematics(s.world.robot_model(), s.ref_state.q, s.ref_kinematics);
  reference_sample(s, t, s.ref_kinematics.X_WL, nullptr, r);
}

double movement(const std::array<Eigen::Vector3d, 3>& x, const std::array<Eigen::Vector3d, 3>& y) {
  double d = 0;
  for (size_t k = 0; k < 3; ++k) d = std::max(d, (x[k] - y[k]).norm());
  return d;
}

/// The largest safety distance of a pair among the active links (robot–obstacle, self).
double largest_pair_distance(const Section& s, const std::vector<char>& active) {
  const SafetyDistanceSet& d = s.data.test.distances;
  double obstacle_max = -1;  // stays −1 when no obstacle has triangles
  for (size_t o = 0; o < s.world.obstacles.size(); ++o)
    if (s.world.obstacles[o].mesh) obstacle_max = std::max(obstacle_max, d.obstacle[o]);
  double m = 0;
  if (obstacle_max >= 0)
    for (size_t l = 0; l < s.world.links.size(); ++l)
      if (active[l] && s.world.links[l].mesh) m = std::max(m, d.link[l] + obstacle_max);
  for_each_self_pair(s.world, s.data.self_pairs, [&](int a, int b) {
    if (active[static_cast<size_t>(a)] && active[static_cast<size_t>(b)])
      m = std::max(m, d.link[static_cast<size_t>(a)] + d.link[static_cast<size_t>(b)]);
    return true;
  });
  return m;
}

/// The exact safety distances (section 7.3) of the interval [t_m − h, t_m + h], the robot placed
/// at q(t_m) (data.state.q): over it every dimension stays within the section's bounds and
/// within (max speed)·h of q(t_m).
void exact_distances(Section& s, double h) {
  CollisionRatingData& data = s.data;
  const Eigen::VectorXd& qm = data.state.q;
  s.q_lo.resize(qm.size());
  s.q_hi.resize(qm.size());
  for (Eigen::Index k = 0; k < qm.size(); ++k) {
    const double reach = s.speed[k] * h;
    s.q_lo[k] = std::min(qm[k], std::max(s.bounds.q_min[k], qm[k] - reach));
    s.q_hi[k] = std::max(qm[k], std::min(s.bounds.q_max[k], qm[k] + reach));
  }
  link_chain_safety_distances(s.world, data, qm, s.q_lo, s.q_hi, data.test.distances.link);
  for (size_t o = 0; o < s.world.obstacles.size(); ++o) {
    const auto& O = s.world.obstacles[o];
    data.test.distances.obstacle[o] = O.is_static ? 0.0 : obstacle_safety_distance(O, h);
  }
}

/// The approximate safety distances: getSafetyDist = getMaxMovement / 2 (section 7.4). tvplan
/// tests at q(t_m) rather than at the mean of the end configurations, so it measures from the
/// middle to either end: `a` and `b` are the reference samples at the interval's ends, `m`
/// receives the one at t_m (the bodies as placed there).
void approximate_distances(Section& s, double tm, const ReferenceSample& a, const ReferenceSample& b,
                           ReferenceSample& m) {
  CollisionRatingData& data = s.data;
  reference_sample(s, tm, data.kinematics.X_WL, &data.collision.X_WO, m);  // the obstacles as just placed at tm
  for (size_t l = 0; l < s.world.links.size(); ++l)
    data.test.distances.link[l] = std::max(movement(a.links[l], m.links[l]), movement(b.links[l], m.links[l]));
  for (size_t o = 0; o < s.world.obstacles.size(); ++o)
    data.test.distances.obstacle[o] =
        s.world.obstacles[o].is_static
            ? 0.0
            : std::max(movement(a.obstacles[o], m.obstacles[o]), movement(b.obstacles[o], m.obstacles[o]));
}

/// Places robot and obstacles at the middle t_m of [ta, tb] (the test configuration q(t_m) of
/// the exact trajectory), fills data.test.distances for the interval and returns the largest
/// pair safety distance. In approximate mode, `a` and `b` are the reference samples at ta and
/// tb and `m` receives the one at t_m.
double place_interval(Section& s, double ta, double tb, const std::vector<char>& active, const ReferenceSample* a,
                      const ReferenceSample* b, ReferenceSample* m) {
  const double tm = (ta + tb) / 2, h = (tb - ta) / 2;
  CollisionRatingData& data = s.data;
  s.trajectory.evaluate(tm, data.state);
  forward_kinematics(s.world.robot_model(), data.state.q, data.kinematics);
  place_bodies(s.world, data.collision, data.kinematics.X_WL, tm);
  switch (s.mode) {
    case SafetyDistances::Exact: exact_distances(s, h); break;
    case SafetyDistances::Approximate: approximate_distances(s, tm, *a, *b, *m); break;
  }
  ++s.stats.intervals;
  return largest_pair_distance(s, active);
}

/// rateCollision (section 7.4) on [ta, tb] for the active links, `finer` levels below the
/// first within p (Section::decide). The section's rating is the maximum over the rated
/// instants, collected in s.worst (with its time); the recursion stops once s.bound rejects it.
void rate_interval(Section& s, double ta, double tb, int depth, int finer, std::uint64_t name,
                   const std::vector<char>& active, const ReferenceSample* a, const ReferenceSample* b) {
  s.stats.max_depth = std::max(s.stats.max_depth, depth);
  if (s.bound.cancelled() || ((s.stats.intervals & (kTerminationPeriod - 1)) == 0 && s.bound.terminated())) {
    s.exceeded = true;  // s.worst is still a lower bound
    return;
  }
  // The section's rating is the largest value of its rated instants: an interval none of whose
  // instants can exceed the largest found so far cannot change it (nor its time, the earliest
  // of the largest: strictly below). It is not visited.
  if (s.bound.prune_below_worst && s.worst > 0 && s.largest_possible(active) < s.worst) {
    ++s.stats.pruned_intervals;
    return;
  }
  BisectionLevel& level = s.data.levels[static_cast<size_t>(depth)];  // this frame's until it returns
  ReferenceSample& m = level.sample;
  const double largest = place_interval(s, ta, tb, active, a, b, &m);
  const double tm = (ta + tb) / 2;
  switch (s.decide(name, depth, finer, largest, active, level.result)) {
    case Verdict::Free: return;
    case Verdict::Rate:
      // d = p covers every pair's own distance (max(p, …) only matters at the depth guard).
      s.rate_leaf(name, tm, std::max(s.p, largest), active);
      return;
    case Verdict::Bisect: break;
  }
  // Links found free here are free over the whole interval: not tested again below (7.4).
  const std::vector<char>& link_free = level.result.link_free;
  std::vector<char>& still = level.still;
  still.resize(active.size());
  for (size_t l = 0; l < active.size(); ++l) still[l] = active[l] && !link_free[l];
  const int f = largest <= s.p ? finer + 1 : 0;
  // The half with the hint first: the maximum is the same in either order.
  const std::uint64_t left = 2 * name, right = 2 * name + 1;
  if (s.bound.hint_path_only) {
    if (s.bound.hint_time >= tm)
      rate_interval(s, tm, tb, depth + 1, f, right, still, &m, b);
    else
      rate_interval(s, ta, tm, depth + 1, f, left, still, a, &m);
  } else if (s.bound.hint_time >= tm) {
    rate_interval(s, tm, tb, depth + 1, f, right, still, &m, b);
    if (!s.exceeded) rate_interval(s, ta, tm, depth + 1, f, left, still, a, &m);
  } else {
    rate_interval(s, ta, tm, depth + 1, f, left, still, a, &m);
    if (!s.exceeded) rate_interval(s, tm, tb, depth + 1, f, right, still, &m, b);
  }
}

}  // namespace

void CollisionRatingStatistics::add(const CollisionRatingStatistics& o) {
  tests += o.tests;
  rated_tests += o.rated_tests;
  intervals += o.intervals;
  max_depth = std::max(max_depth, o.max_depth);
  test_seconds += o.test_seconds;
  reused_outcomes += o.reused_outcomes;
  reused_values += o.reused_values;
  pruned_intervals += o.pruned_intervals;
  own_tests += o.own_tests;
}

size_t record_bytes(const SectionRating& rating) { return rating.record ? rating.record->bytes() : 0; }

const CollisionRecord::RatedInstant* CollisionRecord::find_rated(std::uint64_t name) const {
  const auto it = std::lower_bound(rated.begin(), rated.end(), RatedInstant{name, 0, 0});
  return it != rated.end() && it->name == name ? &*it : nullptr;
}

int CollisionRecord::find_touch(std::uint64_t name) const {
  const auto it = std::lower_bound(touches.begin(), touches.end(), std::make_pair(name, char{0}));
  return it != touches.end() && it->first == name ? it->second : -1;
}

const TestOutcome* CollisionRecord::find(std::uint64_t name) const {
  const auto it = std::lower_bound(intervals.begin(), intervals.end(), std::make_pair(name, std::uint32_t{0}));
  return it != intervals.end() && it->first == name ? &outcomes[it->second] : nullptr;
}

CollisionRatingData make_collision_rating_data(const CollisionWorld& world) {
  const RobotModel& robot = world.robot_model();
  CollisionRatingData d;
  d.kinematics = make_kinematics_data(robot);
  d.collision = make_collision_data(world);
  d.test.distances.link.assign(world.links.size(), 0.0);
  d.test.distances.obstacle.assign(world.obstacles.size(), 0.0);
  d.levels.resize(kMaxDepth + 1);
  d.contact.distances = d.test.distances;  // all 0
  list_self_pairs(world, d.self_pairs);
  // The joint whose child each link is, then each link's chain of joints from the base.
  std::vector<int> joint_of(world.links.size(), -1);
  for (int j = 0; j < robot.num_joints(); ++j) joint_of[static_cast<size_t>(robot.joints[static_cast<size_t>(j)].child_link)] = j;
  d.chains.resize(world.links.size());
  for (size_t l = 0; l < world.links.size(); ++l) {
    for (int k = static_cast<int>(l); joint_of[static_cast<size_t>(k)] >= 0;) {
      const int j = joint_of[static_cast<size_t>(k)];
      d.chains[l].push_back(j);
      k = robot.joints[static_cast<size_t>(j)].parent_link;
      if (d.chains[l].size() > world.links.size()) throw InputError("collision rating: the robot's joints form a cycle");
    }
    std::reverse(d.chains[l].begin(), d.chains[l].end());
  }
  return d;
}

void link_chain_safety_distances(const CollisionWorld& world, const CollisionRatingData& data,
                                 const Eigen::VectorXd& q_mid, const Eigen::VectorXd& q_lo,
                                 const Eigen::VectorXd& q_hi, std::vector<double>& D) {
  // Section 7.3, D_l = Σ_{i ∈ chain(l)} [λ_i·√(2(1 − cos Δυ_i))·Σ e + (1 − λ_i)·Δυ_i] with
  // λ_i = 1 for revolute joints. The thesis's Σ e (link extensions out to l) is made a proof
  // here: R_i = Σ_{joints j after i} (|offset of j| + max |θ_j| if prismatic) + vertex radius of l,
  // which bounds the distance of every point of l from joint i's origin over the whole box
  // q_lo ≤ q ≤ q_hi. Moving the joints one at a time from θ(q_mid) to θ(q) (the triangle
  // inequality over the steps) shows that the sum bounds the total displacement.
  const RobotModel& robot = world.robot_model();
  D.assign(world.links.size(), 0.0);
  for (size_t l = 0; l < world.links.size(); ++l) {
    const std::vector<int>& chain = data.chains[l];
    double R = world.links[l].vertex_radius;
    double total = 0;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const Joint& j = robot.joints[static_cast<size_t>(*it)];
      if (j.dof < 0 || j.dof >= q_mid.size())
        throw InputError("", j.source_line, "joint '" + j.name + "' follows no configuration dimension");
      const auto k = static_cast<Eigen::Index>(j.dof);
      const double a = std::abs(j.dep_a);
      const double delta = a * std::max(q_mid[k] - q_lo[k], q_hi[k] - q_mid[k]);  // max |θ − θ(q_mid)|
      switch (j.type) {
        case JointType::Revolute:
          total += chord(delta) * R;
          R += j.X_PJ.translation().norm();
          break;
        case JointType::Prismatic: {
          total += delta;
          const double travel = std::max(std::abs(j.dep_a * q_lo[k] + j.dep_b), std::abs(j.dep_a * q_hi[k] + j.dep_b));
          R += j.X_PJ.translation().norm() + travel;
          break;
        }
      }
    }
    D[l] = total;
  }
}

double obstacle_safety_distance(const ObstacleCollisionGeometry& obstacle, double h) {
  // Section 7.3: d ≥ Δp + Δo = σ_t·Δt + √(2(1 − cos(σ_r·Δt)))·e_O, Δt = h the half-interval: the
  // origin moves at most σ_t·h, and a rotation by at most σ_r·h moves a point at distance ≤ e_O
  // from the origin by at most that chord.
  return obstacle.sigma.translational * h + chord(obstacle.sigma.rotational * h) * obstacle.radius;
}

CollisionRatingResult rate_collision(const CollisionWorld& world, CollisionRatingData& data, const Trajectory& trajectory,
                                     int section, double precision, SafetyDistances mode, const RatingBound& bound) {
  const auto wall0 = std::chrono::steady_clock::now();
  const std::uint64_t ticks0 = ticks();
  Section s(world, data, trajectory, section, precision, mode);
  s.bound = bound;
  s.take_precedent(bound, section);
  s.take_own(bound);
  const std::vector<char> active(world.links.size(), 1);
  CollisionRatingResult result;
  switch (mode) {
    case SafetyDistances::Approximate: {
      ReferenceSample& a = data.ends[0];
      ReferenceSample& b = data.ends[1];
      reference_sample_at(s, s.t0, a);
      reference_sample_at(s, s.t1, b);
      rate_interval(s, s.t0, s.t1, 0, 0, 1, active, &a, &b);
      break;
    }
    case SafetyDistances::Exact:
      rate_interval(s, s.t0, s.t1, 0, 0, 1, active, nullptr, nullptr);
      break;
  }
  // Kept with the rating (and in the planner's cache): a copy of the scratch record, with no
  // more memory than it needs (the scratch's vectors keep their capacity for the next rating,
  // so building a record grows no vector).
  CollisionRecord& record = s.record;
  std::sort(record.intervals.begin(), record.intervals.end());
  std::sort(record.rated.begin(), record.rated.end());
  std::sort(record.touches.begin(), record.touches.end());
  result.record = std::make_shared<const CollisionRecord>(record);
  result.rating = s.worst;
  result.worst_time = s.worst_time;
  result.exceeded = s.exceeded || bound.hint_path_only;  // the path's maximum is a lower bound
  result.statistics = s.stats;
  // The tests' share of the section's ticks, in the section's seconds.
  const std::uint64_t section_ticks = ticks() - ticks0;
  if (section_ticks > 0)
    result.statistics.test_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() *
        (static_cast<double>(s.test_ticks) / static_cast<double>(section_ticks));
  return result;
}

double rate_collision_at(const CollisionWorld& world, CollisionRatingData& data, const Eigen::VectorXd& q, double t,
                         double d, std::vector<double>* per_link) {
  if (q.size() != world.robot_model().num_dofs())
    throw InputError("collision rating: configuration of size " + std::to_string(q.size()) + " for a robot with " +
                     std::to_string(world.robot_model().num_dofs()) + " dimensions");
  forward_kinematics(world.robot_model(), q, data.kinematics);
  place_bodies(world, data.collision, data.kinematics.X_WL, t);
  return rate_configuration(world, data.collision, d, per_link);
}

namespace {

/// Left-to-right search for the first collision (exact safety distances) with the rating's
/// clearance criterion (Section::decide): a rated interval whose midpoint touches is the
/// Collision, else (the first such) TooClose, and the search goes on for a Collision.
bool search_collision(Section& s, double ta, double tb, int depth, int finer, std::uint64_t name,
                      const std::vector<char>& active, SectionCollision& out) {
  const double largest = place_interval(s, ta, tb, active, nullptr, nullptr, nullptr);
  const double tm = (ta + tb) / 2;
  SafetyDistanceResult result;
  switch (s.decide(name, depth, finer, largest, active, result)) {
    case Verdict::Free: return false;
    case Verdict::Rate: {
      CollisionPair pair;
      if (s.touching(active)) {
        pair = s.data.contact_result.blocking;
        out = SectionCollision{SectionCollision::Status::Collision, tm, pair, largest, ""};
        return true;
      }
      if (out.status == SectionCollision::Status::Free)
        out = SectionCollision{SectionCollision::Status::TooClose, tm, result.blocking, largest, ""};
      return false;
    }
    case Verdict::Bisect: break;
  }
  std::vector<char> still(active.size());
  for (size_t l = 0; l < active.size(); ++l) still[l] = active[l] && !result.link_free[l];
  const int f = largest <= s.p ? finer + 1 : 0;
  return search_collision(s, ta, tm, depth + 1, f, 2 * name, still, out) ||
         search_collision(s, tm, tb, depth + 1, f, 2 * name + 1, still, out);
}

}  // namespace

SectionCollision first_collision(const CollisionWorld& world, CollisionRatingData& data, const Trajectory& trajectory,
                                 int section, double precision, int finer_levels) {
  if (finer_levels < 0 || finer_levels > kVerifyFinerLevels)
    throw InputError("first_collision: " + std::to_string(finer_levels) + " finer levels, at most " +
                     std::to_string(kVerifyFinerLevels));
  Section s(world, data, trajectory, section, precision, SafetyDistances::Exact);
  s.finer_levels = finer_levels;
  s.floor = precision / static_cast<double>(1 << finer_levels);
  SectionCollision out;
  search_collision(s, s.t0, s.t1, 0, 0, 1, std::vector<char>(world.links.size(), 1), out);
  char p[32];
  switch (out.status) {
    case SectionCollision::Status::Free:
      out.message = "section " + std::to_string(section) + " is free";
      break;
    case SectionCollision::Status::Collision:
      out.message = describe(world, out.pair) + " at t = " + format_time(out.t) + " s";
      break;
    case SectionCollision::Status::TooClose:
      std::snprintf(p, sizeof p, "%.3g", out.distance);
      out.message = body_name(world, BodyId::link(out.pair.link)) + " comes within " + p + " m of " +
                    body_name(world, out.pair.other) + " near t = " + format_time(out.t) +
                    " s (not proven free by the finest bisection)";
      break;
  }
  return out;
}

SectionCollision rest_collision(const CollisionWorld& world, CollisionRatingData& data, const Eigen::VectorXd& q,
                                double ta, double tb, double precision) {
  BasePointTrajectory rest;
  rest.points = {BasePoint{q, ta}, BasePoint{q, tb}};
  // Every trajectory type rests between two equal base points.
  const auto trajectory = make_trajectory(TrajectoryType::BangBangPath, rest, world.robot_model().dofs);
  return first_collision(world, data, *trajectory, 0, precision);
}

}  // namespace tvplan
