// The space-time warm start (initial_path.h, space_time_path.cpp): seed 001's A* in the
// configuration time-space among moving obstacles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "collision/collision.h"
#include "initial_path/initial_path.h"
#include "io/io.h"
#include "kinematics/kinematics.h"
#include "moving_bodies/moving_bodies.h"
#include "planner/solve.h"

using namespace tvplan;

namespace {

/// The warm start's base points begin at the task's start, end at its goal at the goal time and
/// keep the planner's least time distance δ between base points.
void expect_keeps_task(const BasePointTrajectory& bp, const Task& task, double time_distance) {
  ASSERT_FALSE(bp.points.empty());
  EXPECT_EQ(bp.points.front().q, task.q_start);
  EXPECT_EQ(bp.points.back().q, task.q_goal);
  EXPECT_EQ(bp.points.back().t, task.t_goal);
  for (size_t k = 1; k < bp.points.size(); ++k) EXPECT_GE(bp.points[k].t - bp.points[k - 1].t, time_distance);
}

/// A scene of p = 0.05 m with a disk robot (radius 0.3 m, 1 m/s, 1 m/s² per axis) on two
/// prismatic joints, x in [−3, 3] and y in [y_lower, 1], the given obstacles (XML) and the task
/// from (−2, 0) to (2, 0) in 20 s.
Scene disk_scene(double y_lower, const std::string& obstacles) {
  std::ostringstream s;
  s << R"X(<scene><units length="m" angle="deg"/><parameters precision="0.05" step_size_prismatic="0.25" step_size_time="0.5"/>
  <robot name="disk"><origin xyz="0 0 0.3"/><link name="base"/><link name="carriage"/>
    <link name="body"><sphere radius="0.3"/><inertial mass="10" inertia="0.36 0 0 0.36 0 0.36"/></link>
    <joint name="x" type="prismatic" parent="base" child="carriage"><origin rpy="0 90 0"/>
      <limit lower="-3" upper="3" effort="100" velocity="1" acceleration="1"/></joint>
    <joint name="y" type="prismatic" parent="carriage" child="body"><origin rpy="-90 0 0"/>
      <limit lower=")X" << y_lower << R"X(" upper="1" effort="100" velocity="1" acceleration="1"/></joint>
  </robot>)X" << obstacles << R"X(
  <task name="t"><start t="0" q="-2 0"/><goal t="20" q="2 0"/></task></scene>)X";
  return parse_scene(s.str(), "space_time_path_test.xml");
}

/// A disk robot (radius 0.3 m, 1 m/s, 1 m/s² per axis) in a corridor along x, 1 m wide (walls'
/// faces at y = ±0.5), from (−2, 0) to (2, 0) in 20 s. A niche opens south at x = 0 (from
/// x = −0.6 to 0.6, 1.2 m deep). A disk of radius 0.3 m comes the other way along the corridor
/// at 0.5 m/s (x = 4 − 0.5·t): it passes x = 0 at 8 s and the robot's start at 12 s, so the
/// robot must step aside into the niche and wait there until the disk has passed.
Scene waiting_scene() {
  return disk_scene(-2, R"X(
  <obstacle name="north"><box size="7 0.2 1"/><pose x="0" y="0.6" z="0.5"/></obstacle>
  <obstacle name="south-west"><box size="2.9 0.2 1"/><pose x="-2.05" y="-0.6" z="0.5"/></obstacle>
  <obstacle name="south-east"><box size="2.9 0.2 1"/><pose x="2.05" y="-0.6" z="0.5"/></obstacle>
  <obstacle name="niche-west"><box size="0.2 1.2 1"/><pose x="-0.7" y="-1.1" z="0.5"/></obstacle>
  <obstacle name="niche-east"><box size="0.2 1.2 1"/><pose x="0.7" y="-1.1" z="0.5"/></obstacle>
  <obstacle name="niche-back"><box size="1.6 0.2 1"/><pose x="0" y="-1.8" z="0.5"/></obstacle>
  <obstacle name="passer"><cylinder radius="0.3" length="1"/>
    <formula x="4 - 0.5*t" y="0" z="0.5"><max_speed translational="0.5" rotational="0"/></formula></obstacle>)X");
}

/// Calls f(t, q, data) every 0.05 s along `bp` joined linearly (the search's own pieces), with
/// robot 0 of `scene` placed at q in `world` at time t.
template <class F>
void for_each_linear_state(const Scene& scene, const CollisionWorld& world, const BasePointTrajectory& bp, F&& f) {
  CollisionData data = make_collision_data(world);
  KinematicsData kin = make_kinematics_data(scene.robots[0]);
  for (size_t k = 1; k < bp.points.size(); ++k) {
    const BasePoint &a = bp.points[k - 1], &b = bp.points[k];
    for (double t = a.t; t <= b.t; t += 0.05) {
      const Eigen::VectorXd q = a.q + (b.q - a.q) * ((t - a.t) / (b.t - a.t));
      forward_kinematics(scene.robots[0], q, kin);
      place_bodies(world, data, kin.X_WL, t);
      f(t, q, data);
    }
  }
}

SolveOptions options_of(const Scene& scene, InitialTrajectory initial) {
  SolveOptions o;
  o.parameters = scene.parameters;
  o.parameters.time_limit = 120;  // a safety cap only: the budget is the count below
  o.search.max_iterations = 200;
  o.search.max_restarts = 0;
  o.initial = initial;
  return o;
}

}  // namespace

// Fails if the search does not step aside and wait for the disk: its states are free when tested again with the project's collision test
// (static obstacles at p, the disk at its time), it is in the niche while the disk passes, and the base points keep their own
// times from the task's start to its goal.
TEST(SpaceTimePath, WaitsForTheMovingDiskAndItsStatesAreFree) {
  const Scene scene = waiting_scene();
  const Task& task = scene.tasks[0];
  SpaceTimePathStatistics stats;
  const BasePointTrajectory bp = space_time_path_initial(scene, 0, scene.parameters, {}, &stats);
  ASSERT_GE(bp.points.size(), 3u);
  EXPECT_EQ(stats.base_points, static_cast<int>(bp.points.size()));
  EXPECT_GT(stats.expansions, 0);
  EXPECT_GT(stats.waits, 0);
  EXPECT_LE(stats.expansions, 1000000);
  expect_keeps_task(bp, task, scene.parameters.time_distance);
  EXPECT_EQ(bp.points.front().t, task.t_start);
  // Linear between base points (the search's own pieces): every 0.05 s free of the walls and of
  // the disk at that time, and in the niche while the disk passes it (around 8 s).
  const CollisionWorld world = make_collision_world(scene, 0);
  for_each_linear_state(scene, world, bp, [&](double t, const Eigen::VectorXd& q, CollisionData& data) {
    EXPECT_TRUE(free_with_safety_distance(world, data, 0)) << "at t = " << t << ", q = " << q.transpose();
    if (t > 7.5 && t < 8.5) {
      EXPECT_LT(q[1], -0.5) << "not in the niche at t = " << t;
    }
  });
}

// Fails if the space-time start is not where the search starts, or does not help: with the
// same counted budget the planner solves the task from it, and from the static path it does not
// (or only with several times the iterations).
TEST(SpaceTimePath, ThePlannerSolvesFromItWhereTheStaticPathFails) {
  const Scene scene = waiting_scene();
  const PlanningProblem problem{&scene, 0, {}};
  const Solution from_space_time = solve(problem, options_of(scene, InitialTrajectory::SpaceTimePath));
  const Solution from_static = solve(problem, options_of(scene, InitialTrajectory::StaticPath));
  ASSERT_TRUE(from_space_time.solved()) << status_text(from_space_time);
  EXPECT_GT(from_space_time.space_time_path.base_points, 0);
  EXPECT_EQ(from_static.space_time_path.base_points, 0);
  if (from_static.solved()) {
    EXPECT_GT(from_static.plan.statistics.iterations, 3 * from_space_time.plan.statistics.iterations);
  }
  std::cout << "iterations from the space-time path " << from_space_time.plan.statistics.iterations
            << ", from the static path " << from_static.plan.statistics.iterations
            << (from_static.solved() ? " (solved)" : " (not solved)") << "; sections rated "
            << from_space_time.plan.statistics.sections_rated << " / " << from_static.plan.statistics.sections_rated << "\n";
}

// Fails if the same scene gives another start (the search must not depend on addresses, clocks
// or hash order).
TEST(SpaceTimePath, IsDeterministic) {
  const Scene scene = waiting_scene();
  const BasePointTrajectory a = space_time_path_initial(scene, 0, scene.parameters, {});
  const BasePointTrajectory b = space_time_path_initial(scene, 0, scene.parameters, {});
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t k = 0; k < a.points.size(); ++k) {
    EXPECT_EQ(a.points[k].t, b.points[k].t);
    EXPECT_EQ(a.points[k].q, b.points[k].q);
  }
}

// Fails if a robot of other than two dimensions, or a world where nothing moves, gets a
// space-time start (the static path is the better start without moving obstacles).
TEST(SpaceTimePath, NoStartForOtherRobotsOrAStaticWorld) {
  Scene scene = waiting_scene();
  Scene still = scene;
  still.obstacles.pop_back();  // the passer
  EXPECT_TRUE(space_time_path_initial(still, 0, still.parameters, {}).points.empty());
  EXPECT_FALSE(static_path_initial(still, 0, still.parameters).points.empty());
  const Scene arm = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/teams/two-arms.xml");
  ASSERT_NE(arm.robots[0].num_dofs(), 2);
  EXPECT_TRUE(space_time_path_initial(arm, 0, arm.parameters, {}).points.empty());
  SpaceTimePathStatistics stats;
  stats.expansions = 7;
  space_time_path_initial(arm, 0, arm.parameters, {}, &stats);
  EXPECT_EQ(stats.expansions, 0);
}

// Fails if a robot without speed limits (the rotating cube's arm has torque limits only) gets a
// step of 0 s: h / ∞ once made τ = 0 and the number of steps T / τ infinite (undefined in the
// cast to int). Without a limit, τ comes from the task's time, so the disk still waits in the
// niche for the passer.
TEST(SpaceTimePath, ARobotWithoutASpeedLimitGetsAStepFromTheTasksTime) {
  Scene scene = waiting_scene();
  for (Dof& dof : scene.robots[0].dofs) dof.max_velocity = kInfinity;
  SpaceTimePathStatistics stats;
  const BasePointTrajectory bp = space_time_path_initial(scene, 0, scene.parameters, {}, &stats);
  EXPECT_GT(stats.time_step, 0);
  EXPECT_LT(stats.time_step, scene.tasks[0].t_goal - scene.tasks[0].t_start);
  EXPECT_GT(stats.expansions, 0);
  ASSERT_GE(bp.points.size(), 3u);
  EXPECT_EQ(bp.points.back().t, scene.tasks[0].t_goal);
}

namespace {

/// The rotating cube (scenes/thesis/rotating-cube.xml) with task 31 of its random series
/// (tvplan_bench --only rotating-cube-random --series-tasks 31 --dump-dir: the start 16.41 s
/// after the cube's zero, the goal 35.9 s later), at the series' precision of 10 mm, and the
/// arm's torque limits set to `effort` [N·m] (the scene's 0.1 or stronger). The arm has no speed
/// or acceleration limits.
Scene cube_task_31(double effort) {
  Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/rotating-cube.xml");
  scene.parameters.precision = 0.01;
  for (Joint& j : scene.robots[0].joints)
    if (std::isfinite(j.max_effort)) j.max_effort = effort;
  Task& task = scene.tasks[0];
  task.t_start = 16.407319466549023, task.t_goal = 52.318595411242796;
  task.q_start = Eigen::Vector2d(1.919467586764506, -1.8180589531251334);
  task.q_goal = Eigen::Vector2d(0.8682086389015748, 2.654789431863757);
  return scene;
}

}  // namespace

// Fails if a robot with torque limits only gets its step from the task's time alone (as until
// issue 21: on this task τ = 0.167 s, one cell of 2° per step, too slow to leave the start
// before the cube's wall arrives 1.2 s later, and no path after 778 expansions): with 10 N·m
// the speeds the torque leaves stand in for speed limits, and the search finds a path that
// leaves the start within the rest-to-motion rule and keeps the base points' times.
TEST(SpaceTimePath, ATorqueLimitedArmLeavesTheStartAtTheSpeedItsTorqueAllows) {
  const Scene scene = cube_task_31(10);
  const Task& task = scene.tasks[0];
  SpaceTimePathStatistics stats;
  const BasePointTrajectory bp = space_time_path_initial(scene, 0, scene.parameters, {}, &stats);
  ASSERT_GE(bp.points.size(), 3u) << stats.expansions << " expansions, step " << stats.time_step << " s";
  EXPECT_LT(stats.time_step, 0.05);
  expect_keeps_task(bp, task, scene.parameters.time_distance);
  // The states of the path are free of the cube at their times (linear between base points,
  // tested every 0.02 s with the collision test of the rating, safety distance 0).
  const CollisionWorld world = make_collision_world(scene, 0);
  CollisionData data = make_collision_data(world);
  KinematicsData kin = make_kinematics_data(scene.robots[0]);
  int blocked = 0;
  for (size_t k = 1; k < bp.points.size(); ++k) {
    const BasePoint &a = bp.points[k - 1], &b = bp.points[k];
    for (double t = a.t; t <= b.t; t += 0.02) {
      forward_kinematics(scene.robots[0], a.q + (b.q - a.q) * ((t - a.t) / (b.t - a.t)), kin);
      place_bodies(world, data, kin.X_WL, t);
      blocked += free_with_safety_distance(world, data, 0) ? 0 : 1;
    }
  }
  EXPECT_EQ(blocked, 0);
}

// Fails if the rest-to-motion rule lets the scene's own arm (0.1 N·m, at most 0.38 and 1.07 rad/s²
// from rest at this start) leave as fast as the 10 N·m one: with 0.1 N·m every branch of the
// search is caught by the cube's wall within 4 s of the start, so there is no space-time start
// (issue 21 item 1: what the grid says of task 31 under its torque limit; not a proof).
TEST(SpaceTimePath, TheRestToMotionRuleKeepsAWeakArmNearItsStart) {
  const Scene scene = cube_task_31(0.1);
  SpaceTimePathStatistics stats;
  const BasePointTrajectory bp = space_time_path_initial(scene, 0, scene.parameters, {}, &stats);
  EXPECT_TRUE(bp.points.empty());
  EXPECT_GT(stats.expansions, 0);
  EXPECT_LT(stats.expansions, 1000000);  // the search ran out of states, not of its budget
}

namespace {

/// The disk of waiting_scene in a corridor along x only 0.14 m wider than it (walls' faces at
/// y = ±0.37: 0.07 m to spare on each side, between p = 0.05 m and p + h/2 = 0.075 m), from
/// (−2, 0) to (2, 0) in 20 s; a disk far outside the corridor moves (so that the space-time
/// search runs) without coming near it.
Scene tight_corridor_scene() {
  return disk_scene(-1, R"X(
  <obstacle name="north"><box size="7 0.2 1"/><pose x="0" y="0.47" z="0.5"/></obstacle>
  <obstacle name="south"><box size="7 0.2 1"/><pose x="0" y="-0.47" z="0.5"/></obstacle>
  <obstacle name="far"><cylinder radius="0.3" length="1"/>
    <formula x="10 + 0.1*t" y="5" z="0.5"><max_speed translational="0.1" rotational="0"/></formula></obstacle>)X");
}

}  // namespace

// Fails if a run of the search's states at one velocity is not one piece: the shortcuts test
// their pieces at p + h/2 of the walls, farther than these states are, so that every state of
// the straight run through the tight corridor became a base point (about 80, one per step; rooms-5-2x's team
// members got starts of 60–138 base points, with acceleration ratings at every step, that the
// planner did not finish in 100 iterations, session 20). From its turning states the start
// is the straight run, a few base points, and the planner solves the task from it.
TEST(SpaceTimePath, ARunAtOneVelocityIsOnePiece) {
  const Scene scene = tight_corridor_scene();
  const PlanningProblem problem{&scene, 0, {}};
  const Solution s = solve(problem, options_of(scene, InitialTrajectory::SpaceTimePath));
  EXPECT_TRUE(s.solved()) << status_text(s);
  const SpaceTimePathStatistics& st = s.space_time_path;
  ASSERT_EQ(st.outcome, SpaceTimeOutcome::Found);
  EXPECT_GE(st.steps, 75);
  EXPECT_GT(st.base_points, 0);
  EXPECT_LE(st.base_points, 5);
  const BasePointTrajectory bp = space_time_path_initial(scene, 0, scene.parameters, {});
  EXPECT_EQ(static_cast<int>(bp.points.size()), st.base_points);
  expect_keeps_task(bp, scene.tasks[0], scene.parameters.time_distance);
  for (const BasePoint& b : bp.points) EXPECT_NEAR(b.q[1], 0, 1e-9);
}

// A robot planned before has arrived before the task starts and rests beside a corridor 1.45 m
// wide (walls' faces at y = −0.6 and 0.85, its disk at (0, 0.5)): the only way past it is the
// grid row y = −0.2, its surface 0.1 m from the resting disk's, more than p = 0.05 m but less than
// p plus the margin of the disk's σ for half a step (from its fast drive there). Fails if a body
// that rests gets the margin of its σ (the search then finds no way, "exhausted": session 22,
// cyclic-corridor-2x) instead of p alone, or if the search's states come within p of it.
TEST(SpaceTimePath, ABodyThatRestsTakesNoMarginForMotion) {
  const Scene scene = disk_scene(-2, R"X(
  <obstacle name="north"><box size="7 0.2 1"/><pose x="0" y="0.95" z="0.5"/></obstacle>
  <obstacle name="south"><box size="7 0.2 1"/><pose x="0" y="-0.7" z="0.5"/></obstacle>)X");
  BasePointTrajectory drive;
  drive.points = {{Eigen::Vector2d(2.5, -1.5), -10}, {Eigen::Vector2d(0, 0.5), -8}};
  const std::vector<Obstacle> parked =
      robot_as_moving_bodies(scene, 0, make_trajectory(TrajectoryType::CubicPointToPoint, drive, scene.robots[0].dofs));
  double sigma = 0;
  for (const Obstacle& o : parked) sigma = std::max(sigma, o.sigma.translational);
  SpaceTimePathStatistics stats;
  const BasePointTrajectory bp = space_time_path_initial(scene, 0, scene.parameters, parked, &stats);
  // The half step of this search: τ_½ = h / (½·1 m/s) = 0.1 s at h = p = 0.05 m (the 60 % rule
  // allows it), so the margin of σ would be σ·0.05 s.
  ASSERT_NEAR(stats.time_step, 0.1, 1e-9);
  ASSERT_GT(scene.parameters.precision + sigma * 0.05, 0.1 + 1e-3) << "σ = " << sigma << ": the test's passage would be free anyway";
  EXPECT_EQ(stats.outcome, SpaceTimeOutcome::Found) << to_string(stats.outcome) << " after " << stats.expansions;
  ASSERT_GE(bp.points.size(), 3u);
  expect_keeps_task(bp, scene.tasks[0], scene.parameters.time_distance);
  // Linear between base points: every 0.05 s at least p from the resting disk.
  const CollisionWorld world = make_collision_world(scene, 0, parked);
  double nearest = kInfinity;
  for_each_linear_state(scene, world, bp, [&](double t, const Eigen::VectorXd& q, CollisionData& data) {
    EXPECT_TRUE(free_with_safety_distance(world, data, scene.parameters.precision - 0.01))
        << "at t = " << t << ", q = " << q.transpose();
    nearest = std::min(nearest, (q - Eigen::Vector2d(0, 0.5)).norm() - 0.6);
  });
  EXPECT_LT(nearest, scene.parameters.precision + sigma * 0.05);  // it used the passage
}
