#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "dynamics/dynamics.h"
#include "rating/torque_rating.h"
#include "sample_robots.h"

namespace tvplan {
namespace {

/// Test-only exact trajectory: each section is a cubic rest-to-rest motion between its base
/// points, q(s) = q_i + (q_{i+1} − q_i)·(3s² − 2s³), s = (t − t_i)/(t_{i+1} − t_i) (the cubic
/// point-to-point type of section 5.3 with zero end velocities). With `linear` set it moves at
/// constant velocity instead (q̈ = 0 inside a section), which makes reference-point movement
/// uniform in time.
class TestTrajectory final : public Trajectory {
 public:
  TestTrajectory(BasePointTrajectory bp, bool linear) : bp_(std::move(bp)), linear_(linear) {}
  TrajectoryType type() const override { return TrajectoryType::CubicPointToPoint; }
  const BasePointTrajectory& base_points() const override { return bp_; }
  void evaluate(double t, TrajectoryState& s) const override {
    t = std::clamp(t, start_time(), end_time());
    const int i = section_of(t);
    const BasePoint &a = bp_.points[i], &b = bp_.points[i + 1];
    const double h = b.t - a.t, x = (t - a.t) / h;
    const Eigen::VectorXd dq = b.q - a.q;
    if (linear_) {
      s.q = a.q + x * dq;
      s.qd = dq / h;
      s.qdd = Eigen::VectorXd::Zero(dq.size());
    } else {
      s.q = a.q + (3 * x * x - 2 * x * x * x) * dq;
      s.qd = (6 * x - 6 * x * x) / h * dq;
      s.qdd = (6 - 12 * x) / (h * h) * dq;
    }
  }
  int section_of(double t) const override {
    for (int i = 0; i + 1 < num_sections(); ++i)
      if (t < bp_.points[i + 1].t) return i;
    return num_sections() - 1;
  }
  SectionBounds section_bounds(int i) const override {
    return {bp_.points[i].q.cwiseMin(bp_.points[i + 1].q), bp_.points[i].q.cwiseMax(bp_.points[i + 1].q)};
  }
  Eigen::VectorXd section_max_speed(int i) const override {
    const double h = bp_.points[i + 1].t - bp_.points[i].t;
    return (bp_.points[i + 1].q - bp_.points[i].q).cwiseAbs() / h * (linear_ ? 1.0 : 1.5);
  }
  std::pair<int, int> affected_sections(int k) const override { return {std::max(0, k - 1), std::min(k, num_sections() - 1)}; }

 private:
  BasePointTrajectory bp_;
  bool linear_;
};

TestTrajectory two_points(const Eigen::VectorXd& q0, double t0, const Eigen::VectorXd& q1, double t1, bool linear = false) {
  BasePointTrajectory bp;
  bp.points = {{q0, t0}, {q1, t1}};
  return TestTrajectory(bp, linear);
}

Eigen::VectorXd vec2(double a, double b) {
  Eigen::VectorXd v(2);
  v << a, b;
  return v;
}

const Eigen::Vector3d kGravity(0, 0, -9.81);

/// The planar arm in a vertical plane (joint axes horizontal), so that gravity loads it.
RobotModel vertical_arm(double max_effort, double mass2 = 1) {
  sample::PlanarArmSpec spec;
  spec.X_WB = sample::rot_x(M_PI / 2);
  spec.max_effort = max_effort;
  spec.mass2 = mass2;
  return sample::planar_two_link_arm(spec);
}

TEST(TorqueRating, ZeroForASlowMotionWithinLimits) {
  // Held out horizontally the arm needs 13.2 N·m at joint 1 and 2.9 N·m at joint 2; a slow
  // motion adds little. 20 N·m is never reached: the rating must be exactly zero.
  const RobotModel r = vertical_arm(20);
  TorqueRatingData data = make_torque_rating_data(r);
  const TestTrajectory T = two_points(vec2(0, 0), 0, vec2(1.0, -0.5), 10);
  const TorqueRating rt = rate_torque(r, data, T, 0, 0.01, kGravity);
  EXPECT_EQ(rt.rating, 0.0);
  EXPECT_EQ(rt.joint_overload, Eigen::VectorXd::Zero(2));
  EXPECT_GT(rt.evaluations, 10);
}

TEST(TorqueRating, RestingArmGivesTheClosedFormOverload) {
  // A trajectory that stays at q = 0 has the static torques τ1 = g·(m1·l1/2 + m2·(l1 + l2/2))
  // = 13.2435 N·m and τ2 = g·m2·l2/2 = 2.943 N·m at every sample. With θ = 5 N·m the rating is
  // (τ1 − 5)/5 + 0 (rounding-level tolerance). Nothing moves, so no bisection: 2 samples.
  const RobotModel r = vertical_arm(5);
  TorqueRatingData data = make_torque_rating_data(r);
  const TestTrajectory T = two_points(vec2(0, 0), 0, vec2(0, 0), 3);
  const TorqueRating rt = rate_torque(r, data, T, 0, 0.01, kGravity);
  const double tau1 = 9.81 * (0.35 + 1.0);
  EXPECT_NEAR(rt.rating, (tau1 - 5) / 5, 1e-12);
  EXPECT_EQ(rt.joint_overload[1], 0.0);
  EXPECT_EQ(rt.evaluations, 2);
}

TEST(TorqueRating, GrowsAsTheLimitShrinks) {
  // The arm swings through the horizontal (q ≈ (0.1, −0.15) half way), where joint 1 needs
  // about 13 N·m: 40 N·m is never exceeded, 8 N·m and below are, more and more.
  const TestTrajectory T = two_points(vec2(-1, 0.5), 0, vec2(1.2, -0.8), 2);
  double previous = -1;
  for (double theta : {40.0, 8.0, 6.0, 4.0, 2.0, 1.0}) {
    const RobotModel r = vertical_arm(theta);
    TorqueRatingData data = make_torque_rating_data(r);
    const TorqueRating rt = rate_torque(r, data, T, 0, 0.01, kGravity);
    if (theta == 40.0) {
      EXPECT_EQ(rt.rating, 0.0);
    } else {
      EXPECT_GT(rt.rating, 0.0) << "θ = " << theta;
      EXPECT_GT(rt.rating, previous) << "θ = " << theta;
    }
    EXPECT_DOUBLE_EQ(rt.rating, rt.joint_overload.sum());
    previous = rt.rating;
  }
}

TEST(TorqueRating, HeavyLoadIsRatedAndLightLoadIsNot) {
  // The "heavy hand" case (section 9.3.3): a 10 kg second arm needs about
  // g·(0.35 + 10·1.0) ≈ 101.5 N·m at joint 1 held horizontally, far above a 50 N·m limit that
  // the 1 kg arm (13.2 N·m) never reaches on the same motion.
  const TestTrajectory T = two_points(vec2(-0.3, 0.2), 0, vec2(0.3, -0.2), 4);
  const RobotModel light = vertical_arm(50, 1), heavy = vertical_arm(50, 10);
  TorqueRatingData dl = make_torque_rating_data(light), dh = make_torque_rating_data(heavy);
  EXPECT_EQ(rate_torque(light, dl, T, 0, 0.01, kGravity).rating, 0.0);
  const TorqueRating rh = rate_torque(heavy, dh, T, 0, 0.01, kGravity);
  // Statically ≈ 98 N·m at the ends (overload 0.96) and 101.5 N·m half way (1.03).
  EXPECT_GT(rh.joint_overload[0], 0.9);
  EXPECT_GT(rh.rating, rh.joint_overload[0] - 1e-15);
}

TEST(TorqueRating, InfiniteLimitsNeverOverload) {
  const RobotModel r = vertical_arm(kInfinity, 100);
  TorqueRatingData data = make_torque_rating_data(r);
  const TestTrajectory T = two_points(vec2(0, 0), 0, vec2(2, 2), 0.5);
  EXPECT_EQ(rate_torque(r, data, T, 0, 0.01, kGravity).rating, 0.0);
}

TEST(TorqueRating, SamplesFollowReferencePointMovement) {
  // Joint 1 alone turns at constant speed ω = Δq/T. The farthest reference point is link 2's
  // y point (l2, w/2, w/2) = (0.6, 0.025, 0.025), at radius R = √(1.3² + 0.025²) from the axis.
  // Bisection is uniform, so after k levels every interval has the chord 2R·sin(ω·T/2^(k+1));
  // the rating samples the start plus 2^k interval ends, k the first level with chord ≤ p.
  const double dq = 1.5, duration = 3, R = std::hypot(1.3, 0.025);
  const RobotModel r = vertical_arm(100);
  TorqueRatingData data = make_torque_rating_data(r);
  const TestTrajectory T = two_points(vec2(0, 0), 0, vec2(dq, 0), duration, /*linear=*/true);
  for (double p : {0.5, 0.05, 0.01, 0.003}) {
    int k = 0;
    while (2 * R * std::sin(dq / std::pow(2.0, k + 1)) > p) ++k;
    const TorqueRating rt = rate_torque(r, data, T, 0, p, kGravity);
    EXPECT_EQ(rt.evaluations, 1 + (1LL << k)) << "p = " << p;
  }
  const std::vector<LinkReferencePoints> pts = link_reference_points(r);
  EXPECT_EQ(pts[2][1], Eigen::Vector3d(0.6, 0.025, 0.025));
  EXPECT_EQ(pts[2][2], Eigen::Vector3d(-0.6, -0.025, 0.025));
}

TEST(TorqueRating, OverloadAtAnInteriorPeakIsFound) {
  // A fast cubic swing with a tight limit: efforts peak where |q̈| and the gravity load are
  // large. The per-joint maxima from the reference-point samples (p = 1 mm) must agree with
  // the maxima over a dense uniform grid of 2000 samples. Neither grid contains the exact
  // peak, so either may be the larger; the effort varies smoothly and both grids are fine
  // (≤ 0.6 ms apart), so they agree to well within 2% of the overload.
  const RobotModel r = vertical_arm(8);
  TorqueRatingData data = make_torque_rating_data(r);
  const TestTrajectory T = two_points(vec2(-1.2, 1.0), 0, vec2(1.2, -1.0), 1.2);
  const TorqueRating rt = rate_torque(r, data, T, 0, 0.001, kGravity);
  DynamicsData dyn = make_dynamics_data(r);
  TrajectoryState s;
  Eigen::Vector2d dense = Eigen::Vector2d::Zero();
  for (int i = 0; i <= 2000; ++i) {
    T.evaluate(1.2 * i / 2000, s);
    inverse_dynamics(r, dyn, s.q, s.qd, s.qdd, kGravity);
    for (int j = 0; j < 2; ++j) dense[j] = std::max(dense[j], std::max(0.0, std::fabs(dyn.tau[j]) - 8) / 8);
  }
  ASSERT_GT(dense[0], 0);
  for (int j = 0; j < 2; ++j) {
    EXPECT_LE(rt.joint_overload[j], dense[j] * 1.02 + 1e-12) << "joint " << j;
    EXPECT_GE(rt.joint_overload[j], dense[j] * 0.98 - 1e-12) << "joint " << j;
  }
}

TEST(TorqueRating, RealTrajectoriesOnThePuma) {
  // The generated trajectory types (chapter 5) on the PUMA 560 with its effort limits: a slow
  // three-point motion stays within them in every section (rating exactly 0); the same path
  // squeezed into 0.3 s overloads at least one section, and every section's rating equals the
  // sum of its per-joint overloads.
  const RobotModel r = sample::puma560();
  TorqueRatingData data = make_torque_rating_data(r);
  Eigen::VectorXd a(6), b(6), c(6);
  a << 0, -0.5, 0.5, 0, 0, 0;
  b << 0.5, -0.2, 0.8, 0.3, 0.2, 0.1;
  c << 1.0, 0.1, 1.0, 0.6, 0.4, 0.2;
  for (TrajectoryType type : {TrajectoryType::CubicPointToPoint, TrajectoryType::BangBangPointToPoint, TrajectoryType::BangBangPath}) {
    BasePointTrajectory slow;
    slow.points = {{a, 0}, {b, 5}, {c, 10}};
    const auto T = make_trajectory(type, slow, r.dofs);
    for (int i = 0; i < T->num_sections(); ++i)
      EXPECT_EQ(rate_torque(r, data, *T, i, 0.01, kGravity).rating, 0.0) << "type " << static_cast<int>(type) << " section " << i;
    BasePointTrajectory fast;
    fast.points = {{a, 0}, {b, 0.15}, {c, 0.3}};
    const auto F = make_trajectory(type, fast, r.dofs);
    double total = 0;
    for (int i = 0; i < F->num_sections(); ++i) {
      const TorqueRating rt = rate_torque(r, data, *F, i, 0.01, kGravity);
      EXPECT_DOUBLE_EQ(rt.rating, rt.joint_overload.sum());
      total += rt.rating;
    }
    EXPECT_GT(total, 0.0) << "type " << static_cast<int>(type);
  }
}

TEST(TorqueRating, ABoundStopsTheRatingAtALowerBound) {
  // Branch and bound (issue 21): the fast swing of OverloadAtAnInteriorPeakIsFound, rated with
  // a bound. One that never rejects changes nothing, bit for bit; one that rejects half the
  // full rating stops with a lower bound between the two, in fewer samples; the bound is asked
  // only when the per-joint maxima have grown.
  const RobotModel r = vertical_arm(8);
  TorqueRatingData data = make_torque_rating_data(r);
  const TestTrajectory T = two_points(vec2(-1.2, 1.0), 0, vec2(1.2, -1.0), 1.2);
  const TorqueRating full = rate_torque(r, data, T, 0, 0.001, kGravity);
  ASSERT_GT(full.rating, 0);
  int asked = 0;
  const std::function<bool(double)> never = [&](double) { return ++asked, false; };
  const TorqueRating same = rate_torque(r, data, T, 0, 0.001, kGravity, nullptr, &never);
  EXPECT_FALSE(same.cut);
  EXPECT_EQ(same.rating, full.rating);
  EXPECT_EQ(same.joint_overload, full.joint_overload);
  EXPECT_EQ(same.evaluations, full.evaluations);
  EXPECT_GT(asked, 0);
  EXPECT_LT(asked, full.evaluations);
  const double half = 0.5 * full.rating;
  const std::function<bool(double)> above_half = [half](double rt) { return rt > half; };
  const TorqueRating cut = rate_torque(r, data, T, 0, 0.001, kGravity, nullptr, &above_half);
  EXPECT_TRUE(cut.cut);
  EXPECT_GT(cut.rating, half);
  EXPECT_LE(cut.rating, full.rating);
  EXPECT_LT(cut.evaluations, full.evaluations);
}

TEST(TorqueRating, BadArgumentsAreInputErrors) {
  const RobotModel r = vertical_arm(10);
  TorqueRatingData data = make_torque_rating_data(r);
  const TestTrajectory T = two_points(vec2(0, 0), 0, vec2(1, 1), 1);
  EXPECT_THROW(rate_torque(r, data, T, 1, 0.01, kGravity), InputError);
  EXPECT_THROW(rate_torque(r, data, T, 0, 0, kGravity), InputError);
  const RobotModel puma = sample::puma560();
  TorqueRatingData pd = make_torque_rating_data(puma);
  EXPECT_THROW(rate_torque(puma, pd, T, 0, 0.01, kGravity), InputError);
}

}  // namespace
}  // namespace tvplan
