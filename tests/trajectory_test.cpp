// Tests of base-point trajectories and exact trajectories (dissertation chapter 5).
//
// Property tests (rapidcheck) run 1000 random base-point trajectories per property and per
// trajectory type: 1–7 configuration dimensions, 2–12 base points, times strictly increasing
// with spacing ≥ δ (some gaps exactly δ, others up to 50·δ), configurations in [−3, 3] with
// repeated values (dimensions that do not move), and a mix of finite and infinite Dof limits.
// The seed is fixed so ctest is deterministic; RC_PARAMS="seed=..." overrides it (the seed is
// printed with any failure).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <random>
#include <string>

#include "trajectory/detail/allowed_area.h"
#include "rc_require.h"
#include "trajectory/trajectory.h"

namespace tvplan {
namespace {

using trajectory_detail::epsilon_area;
using trajectory_detail::section_allowed_area;

constexpr TrajectoryType kAllTypes[] = {TrajectoryType::CubicPointToPoint, TrajectoryType::BangBangPointToPoint,
                                        TrajectoryType::BangBangPath};

const char* name(TrajectoryType type) {
  switch (type) {
    case TrajectoryType::CubicPointToPoint: return "cubic point-to-point";
    case TrajectoryType::BangBangPointToPoint: return "bang-bang point-to-point";
    case TrajectoryType::BangBangPath: return "bang-bang path";
  }
  return "?";
}

bool point_to_point(TrajectoryType type) { return type != TrajectoryType::BangBangPath; }

// ---------------------------------------------------------------------------------------
// Running a property 1000 times with a fixed seed.

constexpr int kCases = 1000;
constexpr std::uint64_t kDefaultSeed = 20240917;

template <typename Property>
void check_property(Property&& property) {
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  params.maxSuccess = std::max(params.maxSuccess, kCases);
  const char* env = std::getenv("RC_PARAMS");
  if (env == nullptr || std::string(env).find("seed") == std::string::npos) params.seed = kDefaultSeed;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  rc::detail::TestMetadata metadata;
  metadata.id = std::string(info->test_suite_name()) + "/" + info->name();
  metadata.description = info->name();
  const auto result = rc::detail::checkTestable(std::forward<Property>(property), metadata, params);
  if (!result.template is<rc::detail::SuccessResult>()) {
    std::ostringstream ss;
    rc::detail::printResultMessage(result, ss);
    FAIL() << ss.str() << "\n(seed " << params.seed << ")";
  } else {
    EXPECT_GE(result.template get<rc::detail::SuccessResult>().numSuccess, kCases);
  }
}

// One gtest per property and trajectory type.
#define TRAJECTORY_PROPERTY(Name, function)                                                         \
  TEST(TrajectoryProperty, Name##_Cubic) {                                                          \
    check_property([] { function(TrajectoryType::CubicPointToPoint); });                           \
  }                                                                                                 \
  TEST(TrajectoryProperty, Name##_BangBangPointToPoint) {                                           \
    check_property([] { function(TrajectoryType::BangBangPointToPoint); });                        \
  }                                                                                                 \
  TEST(TrajectoryProperty, Name##_BangBangPath) { check_property([] { function(TrajectoryType::BangBangPath); }); }

// ---------------------------------------------------------------------------------------
// Random base-point trajectories.

struct Case {
  BasePointTrajectory bp;
  std::vector<Dof> dofs;
  double delta = 0;  ///< [s] minimal time between base points
};

std::string describe(const Case& c) {
  std::ostringstream ss;
  ss.precision(17);
  ss << "delta " << c.delta << "; base points:";
  for (const BasePoint& p : c.bp.points) ss << " (t " << p.t << ", q " << p.q.transpose() << ")";
  ss << "; limits:";
  for (const Dof& d : c.dofs) ss << " (v " << d.max_velocity << ", a " << d.max_acceleration << ")";
  return ss.str();
}

Case random_case() {
  Case c;
  c.delta = *rc::gen::element(0.01, 0.032, 0.25);
  const int n = *rc::gen::inRange(1, 8);
  const int num_points = *rc::gen::inRange(2, 13);
  double t = uniform(-5, 5);
  for (int i = 0; i < num_points; ++i) {
    BasePoint p;
    p.q.resize(n);
    if (i > 0) t += *rc::gen::inRange(0, 6) == 0 ? c.delta : c.delta * uniform(1, 50);
    p.t = t;
    for (int j = 0; j < n; ++j)
      p.q[j] = (i > 0 && *rc::gen::inRange(0, 5) == 0) ? c.bp.points.back().q[j] : uniform(-3, 3);
    c.bp.points.push_back(p);
  }
  // A gap of exactly δ may come out an ulp short after the rounding of t += δ: harmless for
  // make_trajectory (it needs increasing times only); the editing test allows for it.
  c.dofs.resize(n);
  for (Dof& d : c.dofs) {
    d.max_velocity = *rc::gen::inRange(0, 3) == 0 ? kInfinity : uniform(0.2, 20);
    d.max_acceleration = *rc::gen::inRange(0, 3) == 0 ? kInfinity : uniform(0.5, 200);
  }
  return c;
}

// ---------------------------------------------------------------------------------------
// Sampling and tolerances.

/// Grid step of the dense samples: δ/20. Every piece of an exact trajectory with non-zero
/// acceleration lasts at least δ/10 = 2 steps (cubic halves: Δt/2; bang-bang point-to-point
/// phases: ≥ Δt/10; path blends: half-durations ≥ δ/2), so a window of one step meets at
/// most one change of acceleration other than zero-acceleration linear phases.
double grid_step(const Case& c) { return c.delta / 20; }

/// Samples of section s: a uniform grid of step ≤ h from t_s to t_{s+1}, both included.
std::vector<double> section_samples(const BasePointTrajectory& bp, int s, double h) {
  const double t0 = bp.points[s].t, t1 = bp.points[s + 1].t;
  const int k = std::max(1, static_cast<int>(std::ceil((t1 - t0) / h)));
  std::vector<double> t;
  for (int i = 0; i < k; ++i) t.push_back(t0 + (t1 - t0) * i / k);
  t.push_back(t1);
  return t;
}

/// Samples of the whole trajectory, in order, each base point once.
std::vector<double> all_samples(const BasePointTrajectory& bp, double h) {
  std::vector<double> t;
  for (int s = 0; s < bp.num_sections(); ++s) {
    std::vector<double> ts = section_samples(bp, s, h);
    t.insert(t.end(), ts.begin(), ts.end() - 1);
  }
  t.push_back(bp.points.back().t);
  return t;
}

/// Rounding tolerance for positions: the configurations are ≤ 3 in magnitude and each
/// polynomial term of an exact trajectory is bounded by about |Δω| ≤ 6, so one evaluation
/// errs by ~10·ε·10 ≈ 2e-14; 1e-12 is fifty times that.
constexpr double kPositionRounding = 1e-12;

/// The same for velocities and accelerations, relative to their largest magnitude in the
/// case (their terms scale with it).
double rounding(double magnitude) { return 1e-12 * (1 + magnitude); }

/// Largest third derivative |q⃛| of a case: 12|Δω|/Δt³ on cubic sections (q⃛ = 6ǎ, eq. 5.5),
/// zero for bang-bang types (piecewise constant acceleration, section 5.4).
double jerk_bound(TrajectoryType type, const BasePointTrajectory& bp) {
  if (type != TrajectoryType::CubicPointToPoint) return 0;
  double j = 0;
  for (int s = 0; s < bp.num_sections(); ++s) {
    const double dt = bp.points[s + 1].t - bp.points[s].t;
    j = std::max(j, 12 * (bp.points[s + 1].q - bp.points[s].q).cwiseAbs().maxCoeff() / (dt * dt * dt));
  }
  return j;
}

std::vector<TrajectoryState> evaluate_all(const Trajectory& tr, const std::vector<double>& ts) {
  std::vector<TrajectoryState> states(ts.size());
  for (size_t i = 0; i < ts.size(); ++i) tr.evaluate(ts[i], states[i]);
  return states;
}

double max_abs(const std::vector<TrajectoryState>& states, Eigen::VectorXd TrajectoryState::*member) {
  double m = 0;
  for (const TrajectoryState& s : states) m = std::max(m, (s.*member).cwiseAbs().maxCoeff());
  return m;
}

// ---------------------------------------------------------------------------------------
// Properties.

// Eqs. 5.1–5.3: on section s the exact trajectory stays in the δ-area (hull of base points
// s-1 .. s+2); at base point k it lies in the ε-area; the contract's allowed_area(k) contains
// both adjacent sections. Point-to-point types even stay between their section's two base
// points (sections 5.3.1, 5.4.1).
void stays_in_allowed_areas(TrajectoryType type) {
  const Case c = random_case();
  const auto tr = make_trajectory(type, c.bp, c.dofs);
  const double tol = kPositionRounding;
  TrajectoryState st;
  for (int s = 0; s < c.bp.num_sections(); ++s) {
    const SectionBounds area = section_allowed_area(c.bp, s);
    const AllowedArea before = allowed_area(c.bp, s, c.delta), after = allowed_area(c.bp, s + 1, c.delta);
    const Eigen::VectorXd lo = c.bp.points[s].q.cwiseMin(c.bp.points[s + 1].q);
    const Eigen::VectorXd hi = c.bp.points[s].q.cwiseMax(c.bp.points[s + 1].q);
    for (double t : section_samples(c.bp, s, grid_step(c))) {
      tr->evaluate(t, st);
      for (int j = 0; j < st.q.size(); ++j) {
        REQUIRE(st.q[j] >= area.q_min[j] - tol && st.q[j] <= area.q_max[j] + tol,
                "section " << s << " t " << t << " dim " << j << " q " << st.q[j] << " outside δ-area ["
                           << area.q_min[j] << ", " << area.q_max[j] << "]; " << describe(c));
        for (const AllowedArea* a : {&before, &after})
          REQUIRE(st.q[j] >= a->q_lo[j] - tol && st.q[j] <= a->q_hi[j] + tol,
                  "allowed_area of an adjacent base point misses section " << s << " at t " << t);
        if (point_to_point(type))
          REQUIRE(st.q[j] >= lo[j] - tol && st.q[j] <= hi[j] + tol,
                  "point-to-point section " << s << " leaves its base points at t " << t << ": " << st.q[j]);
      }
    }
  }
  for (int k = 0; k < static_cast<int>(c.bp.points.size()); ++k) {
    const SectionBounds eps = epsilon_area(c.bp, k);
    tr->evaluate(c.bp.points[k].t, st);
    for (int j = 0; j < st.q.size(); ++j)
      REQUIRE(st.q[j] >= eps.q_min[j] - tol && st.q[j] <= eps.q_max[j] + tol,
              "base point " << k << " dim " << j << ": q " << st.q[j] << " outside ε-area [" << eps.q_min[j] << ", "
                            << eps.q_max[j] << "]; " << describe(c));
  }
}
TRAJECTORY_PROPERTY(StaysInAllowedAreas, stays_in_allowed_areas)

// Section 4.4 / 5.1: position and velocity are continuous (the trajectory is differentiable
// and q̇ is continuous; q̈ may jump).
//  * At every inner base point t_k the state just before (the previous double) agrees with
//    the state at t_k up to what one ulp of time moves it, plus rounding.
//  * On the dense grid (step h), with A the larger |q̈| at the two ends of a step (plus the
//    jerk bound J·h for cubic pieces, whose q̈ is linear): |q̇(t+h) − q̇(t)| ≤ A·h, and the
//    trapezoid rule |q(t+h) − q(t) − h·(q̇(t) + q̇(t+h))/2| ≤ A·h²/2 — a jump in q or q̇, or a
//    q̇ that does not integrate to q, would break these by far more than the bound.
void position_and_velocity_continuous(TrajectoryType type) {
  const Case c = random_case();
  const auto tr = make_trajectory(type, c.bp, c.dofs);
  const std::vector<double> ts = all_samples(c.bp, grid_step(c));
  const std::vector<TrajectoryState> st = evaluate_all(*tr, ts);
  const double vmax = max_abs(st, &TrajectoryState::qd), amax = max_abs(st, &TrajectoryState::qdd);
  const double jerk = jerk_bound(type, c.bp);

  TrajectoryState at, before;
  for (int k = 1; k + 1 < static_cast<int>(c.bp.points.size()); ++k) {
    const double t = c.bp.points[k].t, t_before = std::nextafter(t, -kInfinity);
    tr->evaluate(t, at);
    tr->evaluate(t_before, before);
    const double dt = t - t_before;
    REQUIRE((at.q - before.q).cwiseAbs().maxCoeff() <= vmax * dt + kPositionRounding,
            "position jumps at base point " << k << " by " << (at.q - before.q).transpose() << "; " << describe(c));
    REQUIRE((at.qd - before.qd).cwiseAbs().maxCoeff() <= amax * dt + rounding(vmax),
            "velocity jumps at base point " << k << " by " << (at.qd - before.qd).transpose() << "; " << describe(c));
  }
  for (size_t i = 0; i + 1 < ts.size(); ++i) {
    const double h = ts[i + 1] - ts[i];
    const TrajectoryState &a = st[i], &b = st[i + 1];
    for (int j = 0; j < a.q.size(); ++j) {
      const double A = std::max(std::abs(a.qdd[j]), std::abs(b.qdd[j])) + jerk * h;
      const double dv = std::abs(b.qd[j] - a.qd[j]);
      REQUIRE(dv <= A * h + rounding(vmax),
              "velocity jumps by " << dv << " in [" << ts[i] << ", " << ts[i + 1] << "] dim " << j << "; " << describe(c));
      const double trapezoid = std::abs(b.q[j] - a.q[j] - h * (a.qd[j] + b.qd[j]) / 2);
      REQUIRE(trapezoid <= A * h * h / 2 + kPositionRounding,
              "q does not integrate q̇ (error " << trapezoid << ") in [" << ts[i] << ", " << ts[i + 1] << "] dim " << j
                                                << "; " << describe(c));
    }
  }
}
TRAJECTORY_PROPERTY(PositionAndVelocityContinuous, position_and_velocity_continuous)

// Section 4.5: the robot stands still in the start configuration until t_s and comes to a
// complete stop in the goal configuration at t_g. By construction (the pieces there are
// expanded about the start and goal times) these hold exactly. Point-to-point types also stop
// exactly at every base point (sections 5.3.1, 5.4.1).
void rests_at_start_and_goal(TrajectoryType type) {
  const Case c = random_case();
  const auto tr = make_trajectory(type, c.bp, c.dofs);
  const BasePoint &start = c.bp.points.front(), &goal = c.bp.points.back();
  TrajectoryState st;
  for (double t : {start.t, start.t - 1, start.t - 1e6}) {
    tr->evaluate(t, st);
    REQUIRE(st.q == start.q && st.qd.isZero(0), "not at rest at the start at t " << t << "; " << describe(c));
    if (t < start.t) REQUIRE(st.qdd.isZero(0), "accelerating before the start");
  }
  for (double t : {goal.t, goal.t + 1, goal.t + 1e6}) {
    tr->evaluate(t, st);
    REQUIRE(st.q == goal.q && st.qd.isZero(0), "not at rest at the goal at t " << t << "; " << describe(c));
    if (t > goal.t) REQUIRE(st.qdd.isZero(0), "accelerating after the goal");
  }
  if (point_to_point(type)) {
    for (const BasePoint& p : c.bp.points) {
      tr->evaluate(p.t, st);
      REQUIRE(st.q == p.q && st.qd.isZero(0), "point-to-point motion does not stop at the base point at t " << p.t);
    }
  }
  REQUIRE(tr->start_time() == start.t && tr->end_time() == goal.t, "start or end time differs from the base points");
}
TRAJECTORY_PROPERTY(RestsAtStartAndGoal, rests_at_start_and_goal)

// q̇ and q̈ agree with q by central differences at random times, with step e = δ·1e-4
// (far shorter than any piece, see grid_step):
//  * |(q(t+e) − q(t−e))/2e − q̇(t)| ≤ A·e/2 + rounding/e, A the largest |q̈| at t−e, t, t+e
//    plus the jerk bound J·e (Taylor with q̈ bounded by A on the window);
//  * (q̇(t+e) − q̇(t−e))/2e is the mean of q̈ over the window, so it lies within the values of
//    q̈ at t−e, t, t+e (q̈ is piecewise constant, or linear for cubic, with at most one jump
//    in the window), widened by J·2e and rounding/e.
void derivatives_consistent(TrajectoryType type) {
  const Case c = random_case();
  const auto tr = make_trajectory(type, c.bp, c.dofs);
  const std::vector<TrajectoryState> grid = evaluate_all(*tr, all_samples(c.bp, grid_step(c)));
  const double vmax = max_abs(grid, &TrajectoryState::qd), amax = max_abs(grid, &TrajectoryState::qdd);
  const double jerk = jerk_bound(type, c.bp);
  const double e = c.delta * 1e-4;
  const double t0 = c.bp.points.front().t, t1 = c.bp.points.back().t;
  TrajectoryState lo, mid, hi;
  for (int i = 0; i < 100; ++i) {
    const double t = uniform(t0 + e, t1 - e);
    // t ± e rounds; the differences below are exact (Sterbenz), so divide by the true span.
    const double t_lo = t - e, t_hi = t + e, span = t_hi - t_lo;
    tr->evaluate(t_lo, lo);
    tr->evaluate(t, mid);
    tr->evaluate(t_hi, hi);
    for (int j = 0; j < mid.q.size(); ++j) {
      const double A = std::max({std::abs(lo.qdd[j]), std::abs(mid.qdd[j]), std::abs(hi.qdd[j])}) + jerk * e;
      // With unequal half-steps e1, e2 ≤ 1.01·e the Taylor bound is A·max(e1, e2)/2.
      const double v_fd = (hi.q[j] - lo.q[j]) / span;
      REQUIRE(std::abs(v_fd - mid.qd[j]) <= A * 1.01 * e / 2 + kPositionRounding / e,
              "q̇ " << mid.qd[j] << " vs difference quotient " << v_fd << " at t " << t << " dim " << j << "; "
                   << describe(c));
      const double a_fd = (hi.qd[j] - lo.qd[j]) / span;
      const double slack = jerk * 2 * e + rounding(vmax) / e + rounding(amax);
      const double a_lo = std::min({lo.qdd[j], mid.qdd[j], hi.qdd[j]}) - slack;
      const double a_hi = std::max({lo.qdd[j], mid.qdd[j], hi.qdd[j]}) + slack;
      REQUIRE(a_fd >= a_lo && a_fd <= a_hi,
              "q̈ " << mid.qdd[j] << " vs difference quotient " << a_fd << " at t " << t << " dim " << j << "; "
                   << describe(c));
    }
  }
}
TRAJECTORY_PROPERTY(DerivativesConsistent, derivatives_consistent)

/// Where q̇_j changes sign between grid samples, bisects to the extremum of q_j and adds the
/// times within 32 ulps of it: there the rounding of evaluate() is most likely to step past a
/// bound computed at the exact extremum.
void add_extremum_samples(const Trajectory& tr, std::vector<double>& ts) {
  const std::vector<double> grid = ts;
  const std::vector<TrajectoryState> st = evaluate_all(tr, grid);
  TrajectoryState m;
  for (size_t i = 0; i + 1 < grid.size(); ++i) {
    for (int j = 0; j < st[i].qd.size(); ++j) {
      if (!(st[i].qd[j] * st[i + 1].qd[j] < 0)) continue;
      double lo = grid[i], hi = grid[i + 1];
      const bool rising = st[i].qd[j] > 0;
      while (std::nextafter(lo, hi) < hi) {
        const double mid = lo + (hi - lo) / 2;
        if (mid <= lo || mid >= hi) break;
        tr.evaluate(mid, m);
        ((m.qd[j] > 0) == rising ? lo : hi) = mid;
      }
      double t = lo;
      for (int k = 0; k < 32; ++k) t = std::nextafter(t, -kInfinity);
      for (int k = 0; k < 64; ++k, t = std::nextafter(t, kInfinity))
        if (t >= grid[i] && t <= grid[i + 1]) ts.push_back(t);
    }
  }
}

// section_bounds and section_max_speed truly bound the samples, with no tolerance (the
// collision test relies on them), and are tight: the bounds lie inside the section's δ-area
// (up to the rounding pad) and exceed the sampled extremes by no more than sampling can miss
// (an extremum between samples is at most h/2 from one: A·h²/8 for q, A·h/2 for |q̇|; we
// allow A·h²/2 and A·h plus rounding).
void section_bounds_bound_samples(TrajectoryType type) {
  const Case c = random_case();
  const auto tr = make_trajectory(type, c.bp, c.dofs);
  const double h = grid_step(c), jerk = jerk_bound(type, c.bp);
  for (int s = 0; s < tr->num_sections(); ++s) {
    const SectionBounds b = tr->section_bounds(s);
    const Eigen::VectorXd vbound = tr->section_max_speed(s);
    std::vector<double> ts = section_samples(c.bp, s, h);
    for (int i = 0; i < 50; ++i) ts.push_back(uniform(c.bp.points[s].t, c.bp.points[s + 1].t));
    add_extremum_samples(*tr, ts);
    const std::vector<TrajectoryState> st = evaluate_all(*tr, ts);
    const double amax = max_abs(st, &TrajectoryState::qdd) + jerk * h;
    const double vmax = max_abs(st, &TrajectoryState::qd);
    const int n = static_cast<int>(b.q_min.size());
    Eigen::VectorXd q_lo = Eigen::VectorXd::Constant(n, kInfinity), q_hi = -q_lo, v_hi = Eigen::VectorXd::Zero(n);
    for (size_t i = 0; i < ts.size(); ++i) {
      for (int j = 0; j < n; ++j) {
        REQUIRE(st[i].q[j] >= b.q_min[j] && st[i].q[j] <= b.q_max[j],
                "section " << s << " t " << ts[i] << " dim " << j << ": q " << st[i].q[j] << " outside bounds ["
                           << b.q_min[j] << ", " << b.q_max[j] << "]; " << describe(c));
        REQUIRE(std::abs(st[i].qd[j]) <= vbound[j],
                "section " << s << " t " << ts[i] << " dim " << j << ": |q̇| " << std::abs(st[i].qd[j])
                           << " above section_max_speed " << vbound[j] << "; " << describe(c));
      }
      q_lo = q_lo.cwiseMin(st[i].q);
      q_hi = q_hi.cwiseMax(st[i].q);
      v_hi = v_hi.cwiseMax(st[i].qd.cwiseAbs());
    }
    const SectionBounds area = section_allowed_area(c.bp, s);
    for (int j = 0; j < n; ++j) {
      REQUIRE(b.q_min[j] >= area.q_min[j] - kPositionRounding && b.q_max[j] <= area.q_max[j] + kPositionRounding,
              "bounds of section " << s << " leave its δ-area");
      REQUIRE(q_lo[j] - b.q_min[j] <= amax * h * h / 2 + kPositionRounding &&
                  b.q_max[j] - q_hi[j] <= amax * h * h / 2 + kPositionRounding,
              "bounds of section " << s << " dim " << j << " [" << b.q_min[j] << ", " << b.q_max[j]
                                   << "] are loose; samples span [" << q_lo[j] << ", " << q_hi[j] << "]");
      REQUIRE(vbound[j] - v_hi[j] <= amax * h + rounding(vmax),
              "section_max_speed of section " << s << " dim " << j << " " << vbound[j] << " is loose; samples reach "
                                              << v_hi[j]);
    }
  }
}
TRAJECTORY_PROPERTY(SectionBoundsBoundSamples, section_bounds_bound_samples)

/// The largest |q̇_j| near t (within ±h, inside [lo, hi]) by ternary search: |q̇| of these
/// types is continuous and, near its maximum, unimodal or flat (a vertex, a cruise, a line).
double refined_max_speed(const Trajectory& tr, int j, double t, double h, double lo, double hi) {
  double a = std::max(lo, t - h), b = std::min(hi, t + h);
  TrajectoryState m;
  auto speed = [&](double x) { tr.evaluate(x, m); return std::abs(m.qd[j]); };
  for (int i = 0; i < 200 && b - a > 0; ++i) {
    const double x1 = a + (b - a) / 3, x2 = b - (b - a) / 3;
    (speed(x1) < speed(x2) ? a : b) = speed(x1) < speed(x2) ? x1 : x2;
  }
  return std::max(speed(t), speed(0.5 * (a + b)));
}

// section_max_speed and section_max_acceleration (the limit rating's maxima) are never below a
// densely sampled |q̇|, |q̈| (no tolerance) and within 1e-9 (relative to 1 + the value) of the
// sampled maximum: the acceleration's is attained in every type (piecewise constant, or linear
// with its peak at a section's start), the speed's is found by refining the best sample. Fails
// if a maximum is computed too small (a missed piece end or vertex) or needlessly loose.
void section_maxima_are_exact(TrajectoryType type) {
  const Case c = random_case();
  const auto tr = make_trajectory(type, c.bp, c.dofs);
  const double h = grid_step(c);
  for (int s = 0; s < tr->num_sections(); ++s) {
    const double t0 = c.bp.points[s].t, t1 = c.bp.points[s + 1].t;
    const Eigen::VectorXd vbound = tr->section_max_speed(s), abound = tr->section_max_acceleration(s);
    std::vector<double> ts = section_samples(c.bp, s, h);
    ts.push_back(t0 + 0.5 * (t1 - t0));
    for (int i = 0; i < 50; ++i) ts.push_back(uniform(t0, t1));
    const std::vector<TrajectoryState> st = evaluate_all(*tr, ts);
    const bool last = s + 1 == tr->num_sections();
    for (int j = 0; j < vbound.size(); ++j) {
      double v = 0, a = 0, t_v = t0;
      for (size_t i = 0; i < ts.size(); ++i) {
        if (std::abs(st[i].qd[j]) > v) v = std::abs(st[i].qd[j]), t_v = ts[i];
        // q̈ jumps at t1, where evaluate() gives the next section's value.
        if (ts[i] < t1 || last) a = std::max(a, std::abs(st[i].qdd[j]));
      }
      v = std::max(v, refined_max_speed(*tr, j, t_v, h, t0, t1));
      REQUIRE(v <= vbound[j], "section " << s << " dim " << j << ": |q̇| " << v << " above " << vbound[j] << "; " << describe(c));
      REQUIRE(a <= abound[j], "section " << s << " dim " << j << ": |q̈| " << a << " above " << abound[j] << "; " << describe(c));
      REQUIRE(vbound[j] - v <= 1e-9 * (1 + v), "section " << s << " dim " << j << ": max speed " << vbound[j]
                                                            << " loose, samples reach " << v << "; " << describe(c));
      REQUIRE(abound[j] - a <= 1e-9 * (1 + a), "section " << s << " dim " << j << ": max acceleration " << abound[j]
                                                            << " loose, samples reach " << a << "; " << describe(c));
    }
  }
}
TRAJECTORY_PROPERTY(SectionMaximaAreExact, section_maxima_are_exact)

// Sections 5.3.3 / 5.4.3: changing one base point (configuration, and for inner points or
// with room also time) changes only the sections affected_sections declares; every other
// section is bit-for-bit the same at dense samples. And the declaration is not wider than
// needed: moving every dimension of the base point by ≥ 0.1 changes each declared section.
/// A random time for base point k of c that keeps δ to its neighbours (start and goal may move
/// by up to 1 s).
double random_time_for(const Case& c, int k) {
  const int N = static_cast<int>(c.bp.points.size());
  const double t = c.bp.points[static_cast<size_t>(k)].t;
  const double lo = k == 0 ? t - 1 : c.bp.points[static_cast<size_t>(k) - 1].t + c.delta;
  const double hi = k == N - 1 ? t + 1 : c.bp.points[static_cast<size_t>(k) + 1].t - c.delta;
  return uniform(lo, hi);
}

void changes_stay_local(TrajectoryType type) {
  const Case c = random_case();
  const int N = static_cast<int>(c.bp.points.size());
  const int k = *rc::gen::inRange(0, N);
  BasePointTrajectory changed = c.bp;
  BasePoint& p = changed.points[k];
  for (int j = 0; j < p.q.size(); ++j) p.q[j] += (*rc::gen::inRange(0, 2) ? 1 : -1) * uniform(0.1, 2);
  const bool move_time = *rc::gen::inRange(0, 2) == 1;
  if (move_time) p.t = random_time_for(c, k);
  const auto old_tr = make_trajectory(type, c.bp, c.dofs);
  const auto new_tr = make_trajectory(type, changed, c.dofs);
  const auto [first, last] = old_tr->affected_sections(k);
  REQUIRE(new_tr->affected_sections(k) == old_tr->affected_sections(k), "declaration depends on the change");
  REQUIRE(first >= 0 && last < old_tr->num_sections() && first <= last, "bad range " << first << ".." << last);
  TrajectoryState a, b;
  for (int s = 0; s < old_tr->num_sections(); ++s) {
    const bool declared = s >= first && s <= last;
    bool differs = false;
    // Unaffected sections keep their base times, so the same samples serve both.
    for (double t : section_samples(declared ? changed : c.bp, s, grid_step(c))) {
      old_tr->evaluate(t, a);
      new_tr->evaluate(t, b);
      // q̈ may jump at a base point; there it is the right-hand limit, i.e. it belongs to the
      // section section_of(t) names (the next one at t_{s+1}), which may be affected.
      const bool own_time = old_tr->section_of(t) == s;
      if (!declared)
        REQUIRE(a.q == b.q && a.qd == b.qd && (a.qdd == b.qdd || !own_time),
                "changing base point " << k << " changed section " << s << " (declared " << first << ".." << last
                                       << ") at t " << t << "; " << describe(c));
      else
        differs = differs || (a.q - b.q).cwiseAbs().maxCoeff() > 1e-6;
    }
    // 1e-6: a 0.1 move of the base point changes the affected motion by orders more.
    if (declared && !move_time)
      REQUIRE(differs, "section " << s << " declared affected by base point " << k << " did not change; " << describe(c));
  }
}
TRAJECTORY_PROPERTY(ChangesStayLocal, changes_stay_local)

// Trajectory::dimensions_alike, which lets the collision rating reuse what it found for links
// a move does not move: a dimension called alike must evaluate bit for bit the same over the
// whole section, ends included, with the same bounds and speeds; and a move of one value of
// one dimension must leave the others alike where the construction is per dimension.
void alike_dimensions_move_alike(TrajectoryType type) {
  const Case c = random_case();
  const int N = static_cast<int>(c.bp.points.size());
  const int n = static_cast<int>(c.bp.points.front().q.size());
  const int k = *rc::gen::inRange(0, N);
  const int j = *rc::gen::inRange(0, n);
  BasePointTrajectory changed = c.bp;
  BasePoint& p = changed.points[k];
  p.q[j] += (*rc::gen::inRange(0, 2) ? 1 : -1) * uniform(0.1, 2);
  const bool move_time = *rc::gen::inRange(0, 3) == 0;
  if (move_time) p.t = random_time_for(c, k);
  const auto old_tr = make_trajectory(type, c.bp, c.dofs);
  const auto new_tr = make_trajectory(type, changed, c.dofs);
  const auto [first, last] = old_tr->affected_sections(k);
  TrajectoryState a, b;
  for (int s = 0; s < old_tr->num_sections(); ++s) {
    REQUIRE(old_tr->dimensions_alike(s, *old_tr) == std::vector<char>(static_cast<size_t>(n), 1),
            "section " << s << " not alike itself");
    const std::vector<char> alike = new_tr->dimensions_alike(s, *old_tr);
    REQUIRE(alike == old_tr->dimensions_alike(s, *new_tr), "not symmetric in section " << s);
    const bool affected = s >= first && s <= last;
    for (int d = 0; d < n; ++d) {
      const bool expected = !affected || (!move_time && d != j && type != TrajectoryType::BangBangPointToPoint);
      // Bang-bang point-to-point shapes its phases by every dimension's velocity limit.
      if (expected) REQUIRE(alike[static_cast<size_t>(d)], "dimension " << d << " of section " << s << " not alike; " << describe(c));
      if (!alike[static_cast<size_t>(d)]) continue;
      REQUIRE(old_tr->section_bounds(s).q_min[d] == new_tr->section_bounds(s).q_min[d] &&
                  old_tr->section_bounds(s).q_max[d] == new_tr->section_bounds(s).q_max[d] &&
                  old_tr->section_max_speed(s)[d] == new_tr->section_max_speed(s)[d],
              "bounds of alike dimension " << d << " differ in section " << s);
      for (double t : section_samples(changed, s, grid_step(c))) {
        old_tr->evaluate(t, a);
        new_tr->evaluate(t, b);
        REQUIRE(a.q[d] == b.q[d] && a.qd[d] == b.qd[d],
                "alike dimension " << d << " of section " << s << " differs at t " << t << "; " << describe(c));
      }
    }
    // The changed value itself moves its dimension (by 0.1 or more) wherever it has effect.
    if (affected && !move_time && type == TrajectoryType::BangBangPath) REQUIRE(!alike[static_cast<size_t>(j)], "moved dimension alike");
  }
}
TRAJECTORY_PROPERTY(AlikeDimensionsMoveAlike, alike_dimensions_move_alike)

// ---------------------------------------------------------------------------------------
// Editing operations (section 5.1, 5.2) on random base-point trajectories.

bool valid_spacing(const BasePointTrajectory& bp, double delta) {
  for (size_t i = 0; i + 1 < bp.points.size(); ++i) {
    const double gap = bp.points[i + 1].t - bp.points[i].t;
    if (!(gap > 0) || gap < delta) return false;
  }
  return true;
}

bool same(const BasePointTrajectory& a, const BasePointTrajectory& b) {
  if (a.points.size() != b.points.size()) return false;
  for (size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].t != b.points[i].t || a.points[i].q != b.points[i].q) return false;
  return true;
}

// Insert, delete and move succeed exactly when the result keeps strictly increasing times
// with spacing ≥ δ and leaves start and goal alone; a refused operation changes nothing; an
// insertion undone by a deletion restores the trajectory; and allowed_area's time interval is
// exactly where move_base_point accepts the base point.
TEST(TrajectoryBasePoints, EditingKeepsTheRules) {
  check_property([] {
    Case c = random_case();
    // Gaps of exactly δ are produced by floating sums; widen δ's check by the rounding of t
    // (≤ 1e-14 s here) by validating against the generator's δ minus that.
    const double delta = c.delta * (1 - 1e-9);
    BasePointTrajectory bp = c.bp;
    RC_ASSERT(valid_spacing(bp, delta));
    for (int step = 0; step < 20; ++step) {
      const BasePointTrajectory before = bp;
      const int N = static_cast<int>(bp.points.size());
      const int op = *rc::gen::inRange(0, 3);
      BasePoint p;
      p.q = Eigen::VectorXd::Constant(bp.points[0].q.size(), uniform(-3, 3));
      if (op == 0) {
        const int at = *rc::gen::inRange(0, N + 1);
        const double t_prev = at > 0 ? bp.points[at - 1].t : bp.points[0].t - 1;
        const double t_next = at < N ? bp.points[at].t : bp.points[N - 1].t + 1;
        p.t = uniform(t_prev - delta, t_next + delta);
        const bool legal = at > 0 && at < N && p.t >= t_prev + delta && p.t <= t_next - delta;
        RC_ASSERT(insert_base_point(bp, at, p, delta) == legal);
        if (legal) {
          BasePointTrajectory undo = bp;
          RC_ASSERT(delete_base_point(undo, at));
          RC_ASSERT(same(undo, before));
        }
      } else if (op == 1) {
        const int at = *rc::gen::inRange(0, N);
        RC_ASSERT(delete_base_point(bp, at) == (at > 0 && at < N - 1));
      } else {
        const int at = *rc::gen::inRange(0, N);
        const AllowedArea area = allowed_area(bp, at, delta);
        p.t = uniform(area.t_lo - 2 * delta, area.t_hi + 2 * delta);
        const bool legal = at > 0 && at < N - 1 && p.t >= area.t_lo && p.t <= area.t_hi;
        RC_ASSERT(move_base_point(bp, at, p, delta) == legal);
        if (at == 0 || at == N - 1) RC_ASSERT(move_base_point(bp, at, bp.points[at], delta));
      }
      if (same(bp, before)) continue;
      RC_ASSERT(valid_spacing(bp, delta));
      RC_ASSERT(bp.points.front().t == before.points.front().t && bp.points.front().q == before.points.front().q);
      RC_ASSERT(bp.points.back().t == before.points.back().t && bp.points.back().q == before.points.back().q);
    }
  });
}

// ---------------------------------------------------------------------------------------
// Hand-computed trajectories.

std::vector<Dof> unlimited(int n) { return std::vector<Dof>(n); }

BasePointTrajectory two_points(double q0, double t0, double q1, double t1) {
  BasePointTrajectory bp;
  bp.points.push_back({Eigen::VectorXd::Constant(1, q0), t0});
  bp.points.push_back({Eigen::VectorXd::Constant(1, q1), t1});
  return bp;
}

// Values a closed form gives are compared to 1e-12: a few roundings of numbers of order 1.
constexpr double kHandTolerance = 1e-12;

void expect_state(const Trajectory& tr, double t, double q, double qd, double qdd) {
  TrajectoryState s;
  tr.evaluate(t, s);
  EXPECT_NEAR(s.q[0], q, kHandTolerance) << "q at t " << t;
  EXPECT_NEAR(s.qd[0], qd, kHandTolerance) << "q̇ at t " << t;
  EXPECT_NEAR(s.qdd[0], qdd, kHandTolerance) << "q̈ at t " << t;
}

// Eq. 5.5 with ω 1 → 3 over [0, 2]: o(t) = 1 + 2(3s² − 2s³), s = t/2.
TEST(TrajectoryUnit, CubicTwoPoints) {
  const auto tr = make_trajectory(TrajectoryType::CubicPointToPoint, two_points(1, 0, 3, 2), unlimited(1));
  expect_state(*tr, 0, 1, 0, 3);       // q̈(0) = 2b̌ = 6·2/4
  expect_state(*tr, 0.5, 1.3125, 1.125, 1.5);
  expect_state(*tr, 1, 2, 1.5, 0);     // midpoint: peak speed 3/2·Δω/Δt
  expect_state(*tr, 2, 3, 0, -3);
  EXPECT_EQ(tr->affected_sections(0), std::make_pair(0, 0));
  EXPECT_EQ(tr->affected_sections(1), std::make_pair(0, 0));
  EXPECT_NEAR(tr->section_max_speed(0)[0], 1.5, kHandTolerance);
  EXPECT_NEAR(tr->section_bounds(0).q_min[0], 1, kHandTolerance);
  EXPECT_NEAR(tr->section_bounds(0).q_max[0], 3, kHandTolerance);
}

// Eqs. 5.7–5.9, ω 1 → 3 over [0, 2]. Without limits t_a = Δt/2 = 1: ǎ = 2/(1·1) = 2, a
// triangular speed profile peaking at 2. With v_max = 1.5: t_a = Δt − Δω/v_max = 2/3,
// ǎ = 2/((2/3)(4/3)) = 9/4, cruising at 3/2 through the midpoint.
TEST(TrajectoryUnit, BangBangPointToPointTwoPoints) {
  const auto tri = make_trajectory(TrajectoryType::BangBangPointToPoint, two_points(1, 0, 3, 2), unlimited(1));
  expect_state(*tri, 0.5, 1.25, 1, 2);
  expect_state(*tri, 1, 2, 2, -2);     // the deceleration phase starts at t_a
  expect_state(*tri, 1.5, 2.75, 1, -2);
  EXPECT_NEAR(tri->section_max_speed(0)[0], 2, kHandTolerance);

  std::vector<Dof> dofs(1);
  dofs[0].max_velocity = 1.5;
  const auto trap = make_trajectory(TrajectoryType::BangBangPointToPoint, two_points(1, 0, 3, 2), dofs);
  expect_state(*trap, 1.0 / 3, 1 + 0.5 * 2.25 / 9, 0.75, 2.25);
  expect_state(*trap, 1, 2, 1.5, 0);
  expect_state(*trap, 2, 3, 0, -2.25);
  EXPECT_NEAR(trap->section_max_speed(0)[0], 1.5, kHandTolerance);

  // An acceleration limit of 2.2 needs t_a(2 − t_a) ≥ 2/2.2, t_a ≥ 1 − 1/√11 ≈ 0.699, longer
  // than the speed limit's 2/3: the acceleration limit wins, ǎ = 2.2 exactly, and the cruise
  // speed 2.2·t_a ≈ 1.54 exceeds v_max (both cannot hold in this section).
  dofs[0].max_acceleration = 2.2;
  const auto both = make_trajectory(TrajectoryType::BangBangPointToPoint, two_points(1, 0, 3, 2), dofs);
  const double t_a = 1 - 1 / std::sqrt(11.0);
  expect_state(*both, 0.5 * t_a, 1 + 0.5 * 2.2 * 0.25 * t_a * t_a, 1.1 * t_a, 2.2);
  expect_state(*both, 1, 2, 2.2 * t_a, 0);
}

// Every type stays within the hull of its base points (chapter 5), and evaluate() holds it
// there exactly: a dimension whose base points sit at its limit (the planner clamps moves to
// the limits) must never come out one rounding step beyond it, or verify refuses a trajectory
// the planner called solved (dlr-asteroids random task 31: 'f4-spread' = 0.349066 outside
// [-0.349066, 0.349066]). Values at ±20°, ±90° and random ones, base points every k·0.5 s (main before the clamp: 5 samples out).
TEST(TrajectoryUnit, PositionsNeverLeaveTheBasePointsHullByRounding) {
  std::mt19937_64 random(31);
  const double limits[] = {20 * M_PI / 180, M_PI / 2, 0.1, 2.0 / 3};
  std::uniform_real_distribution<double> unit(0, 1);
  long outside = 0;
  for (TrajectoryType type : kAllTypes)
    for (int trial = 0; trial < 3000; ++trial) {
      const double lim = limits[trial % 4];
      BasePointTrajectory bp;
      double t = 0;
      const int points = 3 + trial % 5;
      for (int i = 0; i < points; ++i) {
        const double u = unit(random);
        const double q = i == 0 || i == points - 1 ? lim * (2 * unit(random) - 1) : u < 0.4 ? lim : u < 0.6 ? -lim : lim * (2 * unit(random) - 1);
        bp.points.push_back({Eigen::VectorXd::Constant(1, q), t});
        t += 0.5 * (1 + static_cast<int>(20 * unit(random)));
      }
      const auto tr = make_trajectory(type, bp, unlimited(1));
      double lo = bp.points[0].q[0], hi = lo;
      for (const BasePoint& p : bp.points) lo = std::min(lo, p.q[0]), hi = std::max(hi, p.q[0]);
      TrajectoryState s;
      for (int k = 0; k <= 200; ++k) {
        tr->evaluate(bp.points.back().t * k / 200.0, s);
        if (s.q[0] < lo || s.q[0] > hi) ++outside;
      }
      for (const BasePoint& p : bp.points) {  // at the base point times themselves
        tr->evaluate(p.t, s);
        if (s.q[0] < lo || s.q[0] > hi) ++outside;
      }
    }
  EXPECT_EQ(outside, 0) << "samples outside the base points' hull";
}

// Section 5.4.2: with two base points the path motion is the point-to-point profile with
// t_a = Δt/2, whatever the limits.
TEST(TrajectoryUnit, BangBangPathTwoPoints) {
  std::vector<Dof> dofs(1);
  dofs[0].max_velocity = 1.5;
  const auto tr = make_trajectory(TrajectoryType::BangBangPath, two_points(1, 0, 3, 2), dofs);
  expect_state(*tr, 0.5, 1.25, 1, 2);
  expect_state(*tr, 1.5, 2.75, 1, -2);
}

// Eqs. 5.10–5.12 on b0 = (0, t 0), b1 = (1, t 1), b2 = (1, t 2): T_0 = T_1 = T_2 = 1/2,
// g_0 = 1/(1 − 1/4) = 4/3, g_1 = 0. The start blend accelerates at g_0/T_0 = 8/3 and reaches
// (2ω_0 + ω_1)/3 = 1/3 at t = 1/2; the blend about b_1 has q̈ = (g_1 − g_0)/(2T_1) = −4/3 and
// q(1) = ω_1 + (g_1 − g_0)T_1/4 = 5/6, q̇(1) = (g_0 + g_1)/2 = 2/3; it ends on the level line
// q = 1 at t = 3/2, where the goal blend (g = 0) keeps it.
TEST(TrajectoryUnit, BangBangPathThreePoints) {
  BasePointTrajectory bp;
  bp.points.push_back({Eigen::VectorXd::Constant(1, 0.0), 0});
  bp.points.push_back({Eigen::VectorXd::Constant(1, 1.0), 1});
  bp.points.push_back({Eigen::VectorXd::Constant(1, 1.0), 2});
  const auto tr = make_trajectory(TrajectoryType::BangBangPath, bp, unlimited(1));
  expect_state(*tr, 0.25, 0.5 * (8.0 / 3) / 16, 8.0 / 3 / 4, 8.0 / 3);
  expect_state(*tr, 0.75, 5.0 / 6 - 2.0 / 3 / 4 - 2.0 / 3 / 16, 2.0 / 3 + 4.0 / 3 / 4, -4.0 / 3);
  expect_state(*tr, 1, 5.0 / 6, 2.0 / 3, -4.0 / 3);
  expect_state(*tr, 1.75, 1, 0, 0);
  expect_state(*tr, 2, 1, 0, 0);
  // The blend about b_1 misses it by 1/6 (inside its ε-area [0, 1]); section 0 peaks there.
  EXPECT_NEAR(tr->section_bounds(0).q_max[0], 5.0 / 6, kHandTolerance);
  EXPECT_NEAR(tr->section_bounds(0).q_min[0], 0, kHandTolerance);
  EXPECT_EQ(tr->affected_sections(2), std::make_pair(0, 1));
  EXPECT_EQ(tr->section_of(1), 1);
  EXPECT_EQ(tr->section_of(2), 1);
  EXPECT_EQ(tr->section_of(0.999), 0);
  EXPECT_EQ(tr->section_of(-5), 0);
}

// A longer path motion has linear phases: b = (0,0), (2,2), (4,3), (4,5). T = 1, 1/2, 1/2, 1;
// g_0 = 2/(2 − 1/2) = 4/3, g_1 = 2, g_2 = 0/(2 − 1/2) = 0. Section 0 is linear on [1, 1.5]
// with slope 4/3 through b_1: q(1.25) = 2 − 4/3·3/4 = 1.
TEST(TrajectoryUnit, BangBangPathLinearPhase) {
  BasePointTrajectory bp;
  for (auto [q, t] : {std::pair{0.0, 0.0}, {2.0, 2.0}, {4.0, 3.0}, {4.0, 5.0}})
    bp.points.push_back({Eigen::VectorXd::Constant(1, q), t});
  const auto tr = make_trajectory(TrajectoryType::BangBangPath, bp, unlimited(1));
  expect_state(*tr, 1.25, 1, 4.0 / 3, 0);
  // Blend about b_1 on [1.5, 2.5]: q̈ = (2 − 4/3)/(2·0.5) = 2/3.
  expect_state(*tr, 2, 2 + (2 - 4.0 / 3) * 0.5 / 4, (4.0 / 3 + 2) / 2, 2.0 / 3);
  // Blend about b_2 on [2.5, 3.5] from slope 2 to 0: q̈ = −2; then the goal blend from rest.
  expect_state(*tr, 3, 4 - 2 * 0.5 / 4, 1, -2);
  expect_state(*tr, 4.5, 4, 0, 0);
}

// The dissertation's example of eq. 5.3 (Figure 5.2): base points (ω, t) = (2, 2), (6, 6),
// (10, 11), (4, 14), (12, 18), (14, 20) and its extended base points (ε_min, ε_max, δ_min,
// δ_max) = b1 (4, 4, 4, 4), b2 (6, 0, 8, 0), b3 (0, 8, 0, 8), b4 (8, 2, 8, 2), b5 (0, 0, 10, 0).
// The dissertation's δ_i belongs to the section ending at b_i (tvplan section i−1).
TEST(TrajectoryBasePoints, DissertationExampleOfEquation53) {
  BasePointTrajectory bp;
  for (auto [q, t] : {std::pair{2.0, 2.0}, {6.0, 6.0}, {10.0, 11.0}, {4.0, 14.0}, {12.0, 18.0}, {14.0, 20.0}})
    bp.points.push_back({Eigen::VectorXd::Constant(1, q), t});
  const double expected[6][4] = {{0, 0, 0, 0}, {4, 4, 4, 4}, {6, 0, 8, 0}, {0, 8, 0, 8}, {8, 2, 8, 2}, {0, 0, 10, 0}};
  for (int i = 1; i <= 5; ++i) {
    const double w = bp.points[i].q[0];
    const SectionBounds eps = epsilon_area(bp, i), area = section_allowed_area(bp, i - 1);
    EXPECT_EQ(w - eps.q_min[0], expected[i][0]) << "ε_min of b" << i;
    EXPECT_EQ(eps.q_max[0] - w, expected[i][1]) << "ε_max of b" << i;
    EXPECT_EQ(w - area.q_min[0], expected[i][2]) << "δ_min of b" << i;
    EXPECT_EQ(area.q_max[0] - w, expected[i][3]) << "δ_max of b" << i;
  }
  // allowed_area(3): times keep δ = 1 to b2, b4; q covers sections 2 and 3: hull of b1..b5.
  const AllowedArea a = allowed_area(bp, 3, 1);
  EXPECT_EQ(a.t_lo, 12);
  EXPECT_EQ(a.t_hi, 17);
  EXPECT_EQ(a.q_lo[0], 4);
  EXPECT_EQ(a.q_hi[0], 14);
  const AllowedArea start = allowed_area(bp, 0, 1);
  EXPECT_EQ(start.t_lo, 2);
  EXPECT_EQ(start.t_hi, 2);
  EXPECT_EQ(start.q_lo[0], 2);
  EXPECT_EQ(start.q_hi[0], 10);
}

TEST(TrajectoryBasePoints, StartAndGoalAreFixed) {
  BasePointTrajectory bp = two_points(0, 0, 1, 1);
  const BasePoint mid{Eigen::VectorXd::Constant(1, 0.5), 0.5};
  EXPECT_FALSE(insert_base_point(bp, 0, {Eigen::VectorXd::Constant(1, 0.5), -1}, 0.1));
  EXPECT_FALSE(insert_base_point(bp, 2, {Eigen::VectorXd::Constant(1, 0.5), 2}, 0.1));
  EXPECT_FALSE(insert_base_point(bp, 1, {Eigen::VectorXd::Constant(1, 0.5), 0.95}, 0.1));  // too close to the goal
  EXPECT_TRUE(insert_base_point(bp, 1, mid, 0.1));
  EXPECT_FALSE(delete_base_point(bp, 0));
  EXPECT_FALSE(delete_base_point(bp, 2));
  EXPECT_FALSE(move_base_point(bp, 0, {Eigen::VectorXd::Constant(1, 0.2), 0}, 0.1));
  EXPECT_FALSE(move_base_point(bp, 2, {Eigen::VectorXd::Constant(1, 1), 1.01}, 0.1));
  EXPECT_TRUE(move_base_point(bp, 1, {Eigen::VectorXd::Constant(1, 0.7), 0.85}, 0.1));
  EXPECT_FALSE(move_base_point(bp, 1, {Eigen::VectorXd::Constant(1, 0.7), 0.95}, 0.1));
  EXPECT_FALSE(move_base_point(bp, 1, {Eigen::VectorXd::Constant(1, 0.7), 0.05}, 0.1));
  EXPECT_TRUE(delete_base_point(bp, 1));
  EXPECT_EQ(bp.points.size(), 2u);
}

// ---------------------------------------------------------------------------------------
// Bad input raises InputError.

TEST(TrajectoryUnit, BadInputRaisesInputError) {
  BasePointTrajectory one;
  one.points.push_back({Eigen::VectorXd::Zero(1), 0});
  for (TrajectoryType type : kAllTypes) {
    SCOPED_TRACE(name(type));
    EXPECT_THROW(make_trajectory(type, one, unlimited(1)), InputError);
    EXPECT_THROW(make_trajectory(type, two_points(0, 1, 1, 1), unlimited(1)), InputError);   // equal times
    EXPECT_THROW(make_trajectory(type, two_points(0, 1, 1, 0.5), unlimited(1)), InputError); // decreasing
    EXPECT_THROW(make_trajectory(type, two_points(0, 0, NAN, 1), unlimited(1)), InputError);
    EXPECT_THROW(make_trajectory(type, two_points(0, 0, 1, INFINITY), unlimited(1)), InputError);
    EXPECT_THROW(make_trajectory(type, two_points(0, 0, 1, 1), unlimited(2)), InputError);   // dofs size
    BasePointTrajectory sizes = two_points(0, 0, 1, 1);
    sizes.points[1].q = Eigen::VectorXd::Zero(2);
    EXPECT_THROW(make_trajectory(type, sizes, unlimited(1)), InputError);
    std::vector<Dof> bad(1);
    bad[0].max_velocity = 0;
    EXPECT_THROW(make_trajectory(type, two_points(0, 0, 1, 1), bad), InputError);
    bad[0].max_velocity = 1;
    bad[0].max_acceleration = NAN;
    EXPECT_THROW(make_trajectory(type, two_points(0, 0, 1, 1), bad), InputError);

    const auto tr = make_trajectory(type, two_points(0, 0, 1, 1), unlimited(1));
    EXPECT_THROW(tr->section_bounds(1), InputError);
    EXPECT_THROW(tr->section_max_speed(-1), InputError);
    EXPECT_THROW(tr->affected_sections(2), InputError);
  }
  BasePointTrajectory bp = two_points(0, 0, 1, 1);
  EXPECT_THROW(insert_base_point(bp, 3, {Eigen::VectorXd::Zero(1), 0.5}, 0.1), InputError);
  EXPECT_THROW(insert_base_point(bp, 1, {Eigen::VectorXd::Zero(2), 0.5}, 0.1), InputError);
  EXPECT_THROW(insert_base_point(bp, 1, {Eigen::VectorXd::Zero(1), 0.5}, -1), InputError);
  EXPECT_THROW(delete_base_point(bp, 2), InputError);
  EXPECT_THROW(move_base_point(bp, -1, {Eigen::VectorXd::Zero(1), 0.5}, 0.1), InputError);
  EXPECT_THROW(allowed_area(bp, 2, 0.1), InputError);
  EXPECT_THROW(section_allowed_area(bp, 1), InputError);
  EXPECT_EQ(bp.points.size(), 2u);
}


TEST(BasePoints, ShiftSectionTimesKeepsDelta) {
  // The planner's time move: fails if a shift may bring a point within δ of a neighbour or of
  // the other end of its section, moves the start, or changes bp when it refuses.
  BasePointTrajectory bp;
  for (double t : {0.0, 1.0, 2.0, 3.0}) bp.points.push_back(BasePoint{Eigen::VectorXd::Zero(1), t});
  const BasePointTrajectory before = bp;
  EXPECT_FALSE(shift_section_times(bp, 0, 0.1, 0, 0.1));    // the start
  EXPECT_FALSE(shift_section_times(bp, 1, -0.95, 0, 0.1));  // 0.05 < 0 + δ
  EXPECT_FALSE(shift_section_times(bp, 1, 0, 0.95, 0.1));   // 2.95 > 3 − δ
  EXPECT_FALSE(shift_section_times(bp, 1, 0.5, -0.45, 0.1)); // 1.55 − 1.5 < δ
  for (size_t k = 0; k < bp.points.size(); ++k) EXPECT_EQ(bp.points[k].t, before.points[k].t);
  EXPECT_TRUE(shift_section_times(bp, 1, -0.85, 0.85, 0.1));
  EXPECT_DOUBLE_EQ(bp.points[1].t, 0.15);
  EXPECT_DOUBLE_EQ(bp.points[2].t, 2.85);
  EXPECT_TRUE(shift_section_times(bp, 0, 0, 0.1, 0.1));     // only the first section's end
}

}  // namespace
}  // namespace tvplan
