// Boundary velocities of the trajectory types (issue 17, item 2: a moving goal met with its
// velocity, a via passed at speed, a start in motion): trajectory/trajectory.h, BasePoint::qd.
//
// Property tests (rapidcheck, fixed seed, 300 cases per type): random base points as in
// trajectory_test.cpp, with random velocities at the first and last base point. Each checks what
// the planner and the collision test rely on: the ends are met with their velocities, the motion
// is continuous in q and q̇, and the section bounds, maximal speeds and accelerations are never
// below what dense samples show (the guarantee of chapter 7 must hold with moving ends too).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>

#include "arrival/arrival.h"
#include "rc_require.h"
#include "trajectory/trajectory.h"

namespace tvplan {
namespace {

constexpr TrajectoryType kAllTypes[] = {TrajectoryType::CubicPointToPoint, TrajectoryType::BangBangPointToPoint,
                                        TrajectoryType::BangBangPath};

struct Case {
  BasePointTrajectory bp;
  std::vector<Dof> dofs;
};

std::string describe(const Case& c) {
  std::ostringstream ss;
  ss.precision(17);
  for (const BasePoint& p : c.bp.points) ss << " (t " << p.t << ", q " << p.q.transpose() << ", qd " << p.qd.transpose() << ")";
  return ss.str();
}

Case random_case() {
  Case c;
  const int n = *rc::gen::inRange(1, 5);
  const int num_points = *rc::gen::inRange(2, 8);
  double t = uniform(-5, 5);
  for (int i = 0; i < num_points; ++i) {
    BasePoint p;
    p.q.resize(n);
    if (i > 0) t += uniform(0.05, 3);
    p.t = t;
    for (int j = 0; j < n; ++j) p.q[j] = uniform(-3, 3);
    c.bp.points.push_back(p);
  }
  // Velocities at one end, the other or both; some dimensions at rest.
  const int which = *rc::gen::inRange(1, 4);
  for (int end = 0; end < 2; ++end) {
    if (!(which & (1 << end))) continue;
    BasePoint& p = end == 0 ? c.bp.points.front() : c.bp.points.back();
    p.qd.resize(n);
    for (int j = 0; j < n; ++j) p.qd[j] = *rc::gen::inRange(0, 4) == 0 ? 0.0 : uniform(-3, 3);
  }
  c.dofs.resize(n);
  for (Dof& d : c.dofs) d.max_velocity = uniform(0.5, 10), d.max_acceleration = uniform(1, 100);
  return c;
}

void check(TrajectoryType type) {
  const Case c = random_case();
  const auto tr = make_trajectory(type, c.bp, c.dofs);
  const int n = static_cast<int>(c.dofs.size());
  TrajectoryState s;
  // The ends: position exact, velocity the given one (zero where none is given).
  for (int end = 0; end < 2; ++end) {
    const BasePoint& p = end == 0 ? c.bp.points.front() : c.bp.points.back();
    tr->evaluate(p.t, s);
    for (int j = 0; j < n; ++j) {
      const double v = p.qd.size() ? p.qd[j] : 0.0;
      REQUIRE(std::abs(s.q[j] - p.q[j]) <= 1e-12 * (1 + std::abs(p.q[j])), "end " << end << " dim " << j << describe(c));
      REQUIRE(std::abs(s.qd[j] - v) <= 1e-9 * (1 + std::abs(v)), "end " << end << " dim " << j << " qd " << s.qd[j] << describe(c));
    }
  }
  // Dense samples: within the section bounds, speeds and accelerations; q and q̇ continuous
  // (a jump would show as a step much larger than max speed · h, resp. max acceleration · h).
  for (int sec = 0; sec < tr->num_sections(); ++sec) {
    const double t0 = c.bp.points[sec].t, t1 = c.bp.points[sec + 1].t;
    const SectionBounds b = tr->section_bounds(sec);
    const Eigen::VectorXd v = tr->section_max_speed(sec), a = tr->section_max_acceleration(sec);
    constexpr int kSteps = 400;
    const double h = (t1 - t0) / kSteps;
    TrajectoryState prev;
    tr->evaluate(t0, prev);
    for (int i = 0; i <= kSteps; ++i) {
      const double t = i == kSteps ? t1 : t0 + (t1 - t0) * i / kSteps;
      tr->evaluate(t, s);
      for (int j = 0; j < n; ++j) {
        REQUIRE(s.q[j] >= b.q_min[j] && s.q[j] <= b.q_max[j], "section " << sec << " t " << t << describe(c));
        REQUIRE(std::abs(s.qd[j]) <= v[j], "speed, section " << sec << " t " << t << describe(c));
        // At t_{i+1} evaluate() reads the next section, whose acceleration may jump (as at rest).
        if (i < kSteps) REQUIRE(std::abs(s.qdd[j]) <= a[j], "acceleration, section " << sec << " t " << t << describe(c));
        REQUIRE(std::abs(s.q[j] - prev.q[j]) <= v[j] * h * (1 + 1e-9) + 1e-12, "q jumps at " << t << describe(c));
        REQUIRE(std::abs(s.qd[j] - prev.qd[j]) <= a[j] * h * (1 + 1e-9) + 1e-12, "q̇ jumps at " << t << describe(c));
      }
      prev = s;
    }
  }
}

void run(TrajectoryType type) {
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  params.maxSuccess = 300;
  params.seed = 20261224;
  rc::detail::TestMetadata metadata;
  metadata.id = "BoundaryVelocity";
  const auto result = rc::detail::checkTestable([type] { check(type); }, metadata, params);
  if (!result.is<rc::detail::SuccessResult>()) {
    std::ostringstream ss;
    rc::detail::printResultMessage(result, ss);
    FAIL() << ss.str();
  }
}

TEST(BoundaryVelocity, CubicMeetsEndVelocitiesWithinItsBounds) { run(TrajectoryType::CubicPointToPoint); }
TEST(BoundaryVelocity, BangBangPointToPointMeetsEndVelocitiesWithinItsBounds) { run(TrajectoryType::BangBangPointToPoint); }
TEST(BoundaryVelocity, BangBangPathMeetsEndVelocitiesWithinItsBounds) { run(TrajectoryType::BangBangPath); }

// Zero end velocities give the rest-to-rest trajectory bit for bit (the snapshot relies on it).
TEST(BoundaryVelocity, ZeroVelocitiesAreRestBitForBit) {
  BasePointTrajectory rest;
  rest.points = {{Eigen::Vector2d(0, 1), 0}, {Eigen::Vector2d(1, -1), 1.5}, {Eigen::Vector2d(2, 0.5), 4}};
  BasePointTrajectory zero = rest;
  zero.points.front().qd = Eigen::Vector2d::Zero();
  zero.points.back().qd = Eigen::Vector2d::Zero();
  std::vector<Dof> dofs(2);
  for (Dof& d : dofs) d.max_velocity = 2, d.max_acceleration = 4;
  for (TrajectoryType type : kAllTypes) {
    const auto a = make_trajectory(type, rest, dofs), b = make_trajectory(type, zero, dofs);
    TrajectoryState sa, sb;
    for (int i = 0; i <= 100; ++i) {
      a->evaluate(0.04 * i, sa);
      b->evaluate(0.04 * i, sb);
      EXPECT_EQ(sa.q, sb.q);
      EXPECT_EQ(sa.qd, sb.qd);
      EXPECT_EQ(sa.qdd, sb.qdd);
    }
  }
}

// The time-optimal bound from one velocity to another: known values, rest-to-rest as its special
// case, and never above the duration of a profile that does the motion (so it is a lower bound).
TEST(BoundaryVelocity, StateToStateTimeIsTheTimeOptimalProfile) {
  EXPECT_DOUBLE_EQ(state_to_state_time(1, 0, 0, 1, 2), rest_to_rest_time(1, 1, 2));
  // 0 → 1 m/s over 0.25 m at 2 m/s²: accelerating all the way covers exactly 0.25 m in 0.5 s.
  EXPECT_NEAR(state_to_state_time(0.25, 0, 1, 10, 2), 0.5, 1e-12);
  // Arriving at speed 1 m/s within 0.1 m from rest needs a run-up backwards: back 0.15 m (rest to
  // rest 2·√(0.15/2)), then 0.5 s forwards.
  EXPECT_NEAR(state_to_state_time(0.1, 0, 1, 10, 2), 2 * std::sqrt(0.075) + 0.5, 1e-12);
  // Cruise: 0 → 0.5 m/s over 2 m with v_max 1, a 2: ramps 0.25 + 0.1875 m, cruise the rest.
  EXPECT_NEAR(state_to_state_time(2, 0, 0.5, 1, 2), 0.5 + 0.25 + (2 - 0.4375), 1e-12);
  // Mirror symmetry.
  EXPECT_DOUBLE_EQ(state_to_state_time(-0.7, 0.3, -0.2, 1, 2), state_to_state_time(0.7, -0.3, 0.2, 1, 2));
  // Against a brute force over one-switch bang-bang profiles (cases where no cruise is needed):
  // the bound is never above any profile found that reaches the target state, and is the best one.
  for (const auto& [d, v0, v1] : {std::tuple{0.3, 0.4, -0.3}, std::tuple{-0.1, 0.8, 0.8}, std::tuple{0.05, -0.5, 0.5}}) {
    const double bound = state_to_state_time(d, v0, v1, 1, 2);
    // Accelerate with ±2 for t1, then ∓2 for t2: check which (t1, t2) land on (d, v1).
    double best = kInfinity;
    for (int sign : {1, -1})
      for (int i = 0; i <= 20000; ++i) {
        const double t1 = 0.0002 * i, vp = v0 + sign * 2 * t1;
        if (std::abs(vp) > 1) continue;
        const double t2 = (vp - v1) / (sign * 2);
        if (t2 < 0) continue;
        const double x = v0 * t1 + sign * t1 * t1 + vp * t2 - sign * t2 * t2;
        if (std::abs(x - d) < 1e-3) best = std::min(best, t1 + t2);
      }
    EXPECT_LE(bound, best + 5e-3) << d << " " << v0 << " " << v1;
    EXPECT_GE(bound, best - 5e-3) << d << " " << v0 << " " << v1;  // the switching profile is the optimum here
  }
}

}  // namespace
}  // namespace tvplan
