// The torque lower bound on the arrival (arrival/torque_bound.h, issue 17 item 1).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <string>

#include "arrival/arrival.h"
#include "arrival/fastest_timing.h"
#include "arrival/torque_bound.h"
#include "dynamics/dynamics.h"
#include "io/io.h"
#include "rc_require.h"
#include "simulate.h"
#include "edited_scene.h"
#include "trajectory/trajectory.h"

namespace tvplan {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

using test::edited_scene;
using test::inertia_of;


// The swing gate's arm (1 dof, no gravity, so τ = I·q̈ exactly) with 1 N·m: the torque allows
// 1/I ≈ 3 rad/s², below the declared 360°/s². The time-optimal motion from rest to rest is then
// the trapezoid at 1/I (a brute force of every timing could do no better); the bound must not
// exceed it, and lies within 0.01 s of it. With the original 100 N·m it is the declared limits'
// trapezoid, and never above the obstacles' brute-force arrival (ScheduleBound's test: ≥ 2.7 s).
TEST(TorqueBound, OneDofArmMeetsTheTimeOptimalMotionAndNeverExceedsIt) {
  const Scene weak = edited_scene("tests/scenes/swing_gate.xml", {{"effort=\"100\"", "effort=\"1\""}});
  const RobotModel& robot = weak.robots[0];
  const Task& task = weak.tasks[0];
  const double v = robot.dofs[0].max_velocity, declared = robot.dofs[0].max_acceleration;
  const double a = 1 / inertia_of(robot);
  ASSERT_LT(a, 0.6 * declared);
  const double optimum = rest_to_rest_time(task.q_goal[0] - task.q_start[0], v, a);
  const TorqueBound b = torque_lower_bound(weak, 0, task.q_start, task.q_goal);
  ASSERT_TRUE(b.computed) << b.why_not;
  EXPECT_EQ(b.torque_note, "");
  EXPECT_LE(b.duration, optimum);
  EXPECT_GT(b.duration, optimum - 0.01) << "optimum " << optimum << " s";
  EXPECT_NEAR(b.start_acceleration[0], a, 1e-6 * a);
  EXPECT_GT(b.duration, arrival_lower_bound(robot, task.q_start, task.q_goal) + 0.2);

  const Scene strong = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/swing_gate.xml");
  const TorqueBound s = torque_lower_bound(strong, 0, task.q_start, task.q_goal);
  const double declared_optimum = arrival_lower_bound(strong.robots[0], task.q_start, task.q_goal);
  EXPECT_LE(s.duration, declared_optimum);
  EXPECT_GT(s.duration, declared_optimum - 0.01);
  EXPECT_LT(s.duration, 2.7);  // the brute-force arrival among the block is later still
}

Scene cube_freed() {
  const std::string limits = "effort=\"0.1\" velocity=\"30\" acceleration=\"60\"/>";
  return edited_scene("scenes/thesis/rotating-cube.xml", {{"effort=\"0.1\"/>", limits}, {"effort=\"0.1\"/>", limits}});
}

// The rotating cube's arm freed (30°/s, 60°/s², as tools/bench-time makes it): J2's 0.1 N·m
// allows less than 60°/s² near the folded ends, so the bound lies above the declared limits'
// 9.56 s; and never above a timing that keeps every limit: the TOPP with torque of the straight
// line (N = 400, whose excess over the exact TOPP is positive).
TEST(TorqueBound, CubeArmAboveTheSpeedBoundAndBelowATimingThatKeepsTheLimits) {
  const Scene scene = cube_freed();
  const RobotModel& robot = scene.robots[0];
  ASSERT_NEAR(robot.dofs[1].max_acceleration, 60 * kDeg, 1e-12);
  const Task& task = scene.tasks[0];
  const TorqueBound b = torque_lower_bound(scene, 0, task.q_start, task.q_goal);
  ASSERT_TRUE(b.computed) << b.why_not;
  const double speed_bound = arrival_lower_bound(robot, task.q_start, task.q_goal);
  EXPECT_GT(b.duration, speed_bound + 0.05) << "speed bound " << speed_bound;
  EXPECT_EQ(b.dimension, 1);
  EXPECT_LT(b.start_acceleration[1], 0.9 * robot.dofs[1].max_acceleration);
  BasePointTrajectory bp;
  bp.points = {{task.q_start, 0}, {task.q_goal, 20}};
  const std::unique_ptr<Trajectory> line = make_trajectory(TrajectoryType::BangBangPointToPoint, bp, robot.dofs);
  FastestTimingOptions o;
  o.nodes = 400;
  const PathTopp topp = path_topp(robot, scene.gravity, *line, o);
  ASSERT_TRUE(topp.feasible);
  EXPECT_LE(b.duration, topp.duration);
}

// No torque model (the arm without torque limits): the declared limits alone, the trapezoid.
TEST(TorqueBound, WithoutTorqueLimitsTheDeclaredLimitsDecide) {
  Scene scene = cube_freed();
  for (Joint& j : scene.robots[0].joints) j.max_effort = kInfinity;
  const Task& task = scene.tasks[0];
  const TorqueBound b = torque_lower_bound(scene, 0, task.q_start, task.q_goal);
  ASSERT_TRUE(b.computed);
  EXPECT_NE(b.torque_note, "");
  const double speed_bound = arrival_lower_bound(scene.robots[0], task.q_start, task.q_goal);
  EXPECT_LE(b.duration, speed_bound);
  EXPECT_GT(b.duration, speed_bound - 0.01);
}

// Soundness of the speed envelope against simulation: the rotating cube's arm with its torque
// limits only (no speed or acceleration limit, so the torque bound alone decides), from rest at
// a random configuration, bang-bang torques (each joint at ±θ or 0, switched every 0.02–0.3 s),
// RK4 at 1 ms: every |q̇_d(τ)| must stay within speed(d, τ) for 2 s.
RC_GTEST_PROP(TorqueBound, SpeedEnvelopeHoldsForSimulatedMotions, ()) {
  static const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/rotating-cube.xml");
  const RobotModel& robot = scene.robots[0];
  Eigen::VectorXd q(2);
  q << uniform(-2.79, 2.79), uniform(-2.79, 2.79);
  TorqueBoundOptions o;
  o.horizon = 2;
  const SpeedEnvelope env = speed_envelope(scene, 0, q, o);
  RC_PRE(env.note.empty());
  RC_CLASSIFY(env.b.size() * o.dt >= 1, "torque bound over 1 s or more");
  DynamicsData dyn = make_dynamics_data(robot);
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(2), tau(2);
  const double step = 1e-3;
  double next_switch = 0;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * step;
    if (t >= next_switch) {
      for (int j = 0; j < 2; ++j) tau[j] = robot.joints[static_cast<size_t>(j)].max_effort * *rc::gen::inRange(-1, 2);
      next_switch = t + uniform(0.02, 0.3);
    }
    test::rk4_step(scene, dyn, tau, step, q, qd);
    for (Eigen::Index d = 0; d < 2; ++d)
      REQUIRE(std::abs(qd[d]) <= env.speed(d, t + step) + 1e-9,
              "dimension " << d << " at " << t + step << " s: |q̇| " << std::abs(qd[d]) << " above " << env.speed(d, t + step));
  }
}

}  // namespace
}  // namespace tvplan
