// Goal time windows, moving goals and via points (arrival/arrival.h, issue 17).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "arrival/arrival.h"
#include "io/io.h"
#include "test_files.h"

namespace tvplan {
namespace {

Scene gate_scene() { return load_scene(std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/gate_slider.xml"); }

SolveOptions options_of(const Scene& scene) {
  SolveOptions o;
  o.parameters = scene.parameters;
  o.sample_dt = 0.02;
  o.search.max_restarts = 0;  // a failing attempt gives up after one search: the test stays fast
  o.search.restart_other_order = false;
  return o;
}

// The speed-limit bound: 1 m at 1 m/s and 2 m/s² from rest to rest is 1 s cruise + 0.5 s of
// acceleration and braking; 0.1 m is triangular, 2·√(0.1/2).
TEST(Arrival, RestToRestTimeIsTheTrapezoidOrTheTriangle) {
  EXPECT_DOUBLE_EQ(rest_to_rest_time(1, 1, 2), 1.5);
  EXPECT_DOUBLE_EQ(rest_to_rest_time(-0.1, 1, 2), 2 * std::sqrt(0.05));
  EXPECT_DOUBLE_EQ(rest_to_rest_time(0, 1, 2), 0);
}

// Brute force on the 1-dof gate: plan the task with the goal time fixed at every 0.25 s from the
// speed limits' bound on, take the first that is solved. The free-time search must find an
// arrival no later than that (it may find one between the grid times, never one the grid
// shows impossible), and its answer must be a verified solution. Fails if the search stops at
// a later solved time, or returns an arrival that a fixed-time plan cannot reach.
TEST(Arrival, EarliestArrivalMatchesBruteForceOnAOneDofGate) {
  const Scene scene = gate_scene();
  const SolveOptions options = options_of(scene);
  const TimedSolution timed = solve_timed(PlanningProblem{&scene, 0, {}}, options);
  ASSERT_TRUE(timed.solution.solved()) << status_text(timed.solution);
  const double arrival = timed.task.t_goal;
  EXPECT_NEAR(timed.lower_bound, 1.5, 1e-12);
  EXPECT_GE(arrival, timed.lower_bound);
  EXPECT_GE(timed.path_bound, 1.5 - 1e-9);
  EXPECT_DOUBLE_EQ(timed.solution.samples.t.back(), arrival);
  // The proven bound along the path (path_bound.h): the gate covers the goal until about 4.2 s
  // (below), which the goal's occupancy proves to within its margins; never above the arrival.
  ASSERT_TRUE(timed.path_limits_computed) << timed.path_limits_note;
  EXPECT_GE(timed.path_limits_bound, timed.lower_bound - 0.05);
  EXPECT_LE(timed.path_limits_bound, arrival);
  EXPECT_GT(timed.proven_path_bound, 4.0);
  EXPECT_LE(timed.proven_path_bound, arrival);

  Scene fixed = scene;
  fixed.tasks[0].timing = TaskTiming{};
  double first_solved = kInfinity;
  for (double t = 1.5; t <= 8.0 + 1e-9; t += 0.25) {
    fixed.tasks[0].t_goal = t;
    if (solve(PlanningProblem{&fixed, 0, {}}, options).solved()) {
      first_solved = t;
      break;
    }
  }
  ASSERT_TRUE(std::isfinite(first_solved));
  EXPECT_GT(first_solved, 4.0);  // the gate stands until t = 4 s: the case is not trivial
  EXPECT_LE(arrival, first_solved + 1e-9);
  EXPECT_GT(arrival, first_solved - 0.25 - options.parameters.step_size_time);
  // The gate (half-width 0.15 m) clears the carriage (half-width 0.05 m) at x = clamp(t − 4, 0, 1)
  // > 0.2 m: no arrival at z = 1 m before t = 4.2 s (the scene's comment: about 4.3 s). The
  // search finds 4.5 s since explorations propose base points (issue 21), 4.6 s before.
  EXPECT_GT(arrival, 4.2);
  // The schedule bound (arrival/schedule_bound.h) sees the gate: above the speed limits' 1.5 s,
  // never above the arrival found.
  ASSERT_TRUE(timed.schedule.computed) << timed.schedule.why_not;
  EXPECT_LE(timed.schedule_duration(), arrival + 1e-12);
  EXPECT_GT(timed.schedule_duration(), 4.0);
  // The torque bound (arrival/torque_bound.h) is computed for a fixed goal at rest, never above
  // the arrival nor below the speed limits' bound.
  ASSERT_TRUE(timed.torque.computed) << timed.torque.why_not;
  EXPECT_LE(timed.torque_duration(), arrival + 1e-12);
  EXPECT_GE(timed.torque_duration(), timed.lower_bound);
}

}  // namespace
}  // namespace tvplan

namespace tvplan {
namespace {

std::string binary() { return TVPLAN_BINARY; }
std::string source(const std::string& p) { return std::string(TVPLAN_SOURCE_DIR) + "/" + p; }

// Vias are passed: plan the pick-and-place scene with the command line, read the CSV it wrote
// and look, sample by sample, for the via's configuration at rest inside its window [10, 20] s;
// `tvplan verify` must accept the file (it checks the vias too). The same check on a
// trajectory planned without the via finds it missed, so the check can fail. Fails if the
// search moves the via, the segments do not rest there, or the CSV loses the sample.
TEST(Arrival, ViaPointsArePassedInTheWrittenTrajectory) {
  const auto dir = test::fresh_test_dir("tvplan-arrival");
  const std::string scene = source("scenes/examples/pick_and_place.xml");
  ASSERT_EQ(std::system((binary() + " plan " + scene + " -q --no-render -o " + dir.string() + " > /dev/null").c_str()), 0);
  const Scene s = load_scene(scene);
  const Task& task = s.tasks[0];
  ASSERT_EQ(task.timing.vias.size(), 1u);
  const SampledTrajectory written = read_trajectory_csv((dir / "pick_and_place.csv").string(), s.robots[0]);
  EXPECT_TRUE(vias_missed(task, written).empty());
  int at_via = 0;
  for (size_t i = 0; i < written.t.size(); ++i)
    if (written.t[i] >= 10 - 1e-9 && written.t[i] <= 20 + 1e-9 &&
        (written.states[i].q - task.timing.vias[0].q).lpNorm<Eigen::Infinity>() < 1e-9 &&
        written.states[i].qd.lpNorm<Eigen::Infinity>() < 1e-9)
      ++at_via;
  EXPECT_GE(at_via, 1);
  EXPECT_NEAR(written.t.back(), 45, 1e-9);
  EXPECT_EQ(std::system((binary() + " verify " + scene + " " + (dir / "pick_and_place.csv").string() + " > /dev/null").c_str()), 0);

  Scene without = s;
  without.tasks[0].timing.vias.clear();
  SolveOptions o;
  o.parameters = s.parameters;
  o.sample_dt = 0.05;
  const Solution direct = solve(PlanningProblem{&without, 0, {}}, o);
  ASSERT_TRUE(direct.solved());
  EXPECT_EQ(vias_missed(task, direct.samples).size(), 1u);
}

// Bad input: an empty window, a via outside the task's time and a goal formula faster than the
// robot can follow are refused by `tvplan plan` with file:line, exit status 2 and no output.
TEST(Arrival, BadTimingIsBadInputWithNoOutput) {
  for (const char* name : {"goal_window_empty", "via_outside_task_time", "goal_formula_too_fast"}) {
    const auto dir = test::fresh_test_dir("tvplan-arrival") / name;
    const std::string scene = source(std::string("tests/bad_scenes/") + name + ".xml");
    const std::string err = (dir.parent_path() / (std::string(name) + ".err")).string();
    const int rc = std::system((binary() + " plan " + scene + " -q -o " + dir.string() + " 2> " + err).c_str());
    EXPECT_EQ(WEXITSTATUS(rc), 2) << name;
    EXPECT_FALSE(std::filesystem::exists(dir)) << name;
    EXPECT_NE(test::slurp(err).find(std::string(name) + ".xml:16: "), std::string::npos) << test::slurp(err);
  }
}

}  // namespace
}  // namespace tvplan

namespace tvplan {
namespace {

// A moving goal: the conveyor pick's goal follows the part along the belt. The arrival lies in
// the window and the trajectory ends exactly at the goal formula's value at that time, moving
// with the goal's velocity there (the formulas' derivative, FORMAT.md, Boundary velocities); the
// arrival is no earlier than the speed limits allow towards the moving goal at that time. Fails
// if q_goal is taken at another time than the arrival, the arrival leaves the window, or the
// robot arrives at rest.
TEST(Arrival, MovingGoalPositionIsMetAtArrival) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/examples/conveyor_pick.xml");
  SolveOptions o;
  o.parameters = scene.parameters;
  o.sample_dt = 0.02;
  const TimedSolution timed = solve_timed(PlanningProblem{&scene, 0, {}}, o);
  ASSERT_TRUE(timed.solution.solved()) << status_text(timed.solution);
  const double t = timed.solution.samples.t.back();
  EXPECT_DOUBLE_EQ(t, timed.task.t_goal);
  EXPECT_GE(t, 1.0);
  EXPECT_LE(t, 8.0);
  const Eigen::VectorXd goal = scene.tasks[0].timing.moving_goal->position(t);
  EXPECT_NEAR(goal[0], -0.8 + 0.2 * t, 1e-12);
  EXPECT_LT((timed.solution.samples.states.back().q - goal).lpNorm<Eigen::Infinity>(), 1e-9);
  const Eigen::VectorXd goal_velocity = scene.tasks[0].timing.moving_goal->velocity(t);
  EXPECT_NEAR(goal_velocity[0], 0.2, 1e-6);
  EXPECT_LT((timed.solution.samples.states.back().qd - goal_velocity).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LT((timed.task.v_goal - goal_velocity).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_FALSE(timed.torque.computed);  // rest to rest only
  EXPECT_EQ(timed.torque.why_not, "a moving goal");
  const RobotModel& robot = scene.robots[0];
  EXPECT_GE(t - scene.tasks[0].t_start + 1e-9,
            arrival_lower_bound(robot, scene.tasks[0].q_start, goal, Eigen::VectorXd(), goal_velocity));
}

// The same through the command line, checked on the written CSV at fine sampling (--dt 0.005):
// the last row is the goal's position and velocity at its time; over the last 0.1 s the rows'
// positions change as their velocities say (no jump into the goal: the difference quotient of
// consecutive rows agrees with their mean velocity to the acceleration bound's h/2·a_max); and
// `tvplan verify` accepts the file and refuses it with the last row's velocity set to rest.
TEST(Arrival, MovingGoalPositionAndVelocityAreMetInTheWrittenCsv) {
  const auto dir = test::fresh_test_dir("tvplan-arrival-moving");
  const std::string scene = source("scenes/examples/conveyor_pick.xml");
  ASSERT_EQ(std::system((binary() + " plan " + scene + " -q --no-render --dt 0.005 -o " + dir.string() + " > /dev/null").c_str()), 0);
  const Scene s = load_scene(scene);
  const std::string csv = (dir / "conveyor_pick.csv").string();
  const SampledTrajectory written = read_trajectory_csv(csv, s.robots[0]);
  const double t = written.t.back();
  const GoalMotion& goal = *s.tasks[0].timing.moving_goal;
  EXPECT_LT((written.states.back().q - goal.position(t)).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LT((written.states.back().qd - goal.velocity(t)).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_GT(written.states.back().qd[0], 0.19);  // moving with the belt, not at rest
  const double a_max = 2;                         // both joints' acceleration limit
  for (size_t i = written.t.size() - 50; i < written.t.size(); ++i) {
    const double h = written.t[i] - written.t[i - 1];
    const Eigen::VectorXd quotient = (written.states[i].q - written.states[i - 1].q) / h;
    const Eigen::VectorXd mean = 0.5 * (written.states[i].qd + written.states[i - 1].qd);
    EXPECT_LT((quotient - mean).lpNorm<Eigen::Infinity>(), 0.5 * h * a_max + 1e-6) << written.t[i];
  }
  EXPECT_EQ(std::system((binary() + " verify " + scene + " " + csv + " > /dev/null").c_str()), 0);
  // verify checks the velocity at arrival: the same file ending at rest is refused.
  SampledTrajectory at_rest = written;
  at_rest.states.back().qd.setZero();
  const std::string bad = (dir / "at_rest.csv").string();
  write_file_atomically(bad, [&](std::ostream& out) { write_trajectory_csv(out, s.robots[0], at_rest); });
  EXPECT_EQ(WEXITSTATUS(std::system((binary() + " verify " + scene + " " + bad + " > /dev/null").c_str())), 1);
}

// A via with a velocity is passed with it: tests/scenes/via_velocity.xml hands over at t = 2 s
// moving at −0.3 m/s along x. The written CSV has a row at t = 2 s at the via's configuration
// and velocity, `tvplan verify` accepts it; a plan of the same task whose via rests is refused
// by vias_missed against the via with velocity, so the check can fail.
TEST(Arrival, ViaWithVelocityIsPassedWithIt) {
  const auto dir = test::fresh_test_dir("tvplan-arrival-via-velocity");
  const std::string scene = source("tests/scenes/via_velocity.xml");
  ASSERT_EQ(std::system((binary() + " plan " + scene + " -q --no-render --dt 0.01 -o " + dir.string() + " > /dev/null").c_str()), 0);
  const Scene s = load_scene(scene);
  const Via& via = s.tasks[0].timing.vias.at(0);
  ASSERT_EQ(via.v.size(), 2);
  EXPECT_DOUBLE_EQ(via.v[0], -0.3);
  const std::string csv = (dir / "via_velocity.csv").string();
  const SampledTrajectory written = read_trajectory_csv(csv, s.robots[0]);
  EXPECT_TRUE(vias_missed(s.tasks[0], written).empty());
  int passed = 0;
  for (size_t i = 0; i < written.t.size(); ++i)
    if (std::abs(written.t[i] - 2) < 1e-9 && (written.states[i].q - via.q).lpNorm<Eigen::Infinity>() < 1e-9 &&
        (written.states[i].qd - via.v).lpNorm<Eigen::Infinity>() < 1e-9)
      ++passed;
  EXPECT_EQ(passed, 1);
  EXPECT_EQ(std::system((binary() + " verify " + scene + " " + csv + " > /dev/null").c_str()), 0);

  Scene resting = s;
  resting.tasks[0].timing.vias[0].v = Eigen::VectorXd();
  const TimedSolution r = solve_timed(PlanningProblem{&resting, 0, {}}, options_of(resting));
  ASSERT_TRUE(r.solution.solved()) << status_text(r.solution);
  EXPECT_TRUE(vias_missed(resting.tasks[0], r.solution.samples).empty());
  EXPECT_EQ(vias_missed(s.tasks[0], r.solution.samples).size(), 1u);
}

}  // namespace
}  // namespace tvplan

namespace tvplan {
namespace {

// A fixed task that starts moving (issue 16's tasks with a start velocity, for the base-point
// planner): the via_velocity scene without its via, starting at x = 0.6 m moving at −0.3 m/s.
// The solution starts with that velocity and is verified against it (solve() re-checks it; the
// same samples checked against a task at rest are refused, so the check can fail).
TEST(Arrival, AStartVelocityIsMetByTheBasePointPlanner) {
  Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/via_velocity.xml");
  scene.tasks[0].timing.vias.clear();
  scene.tasks[0].v_start = Eigen::Vector2d(-0.3, 0);
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, options_of(scene));
  ASSERT_TRUE(s.solved()) << status_text(s);
  EXPECT_LT((s.samples.states.front().qd - scene.tasks[0].v_start).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_LT(s.samples.states.back().qd.lpNorm<Eigen::Infinity>(), 1e-12);
  Scene at_rest = scene;
  at_rest.tasks[0].v_start = Eigen::VectorXd();
  VerifyOptions verify;
  verify.precision = scene.parameters.precision;
  EXPECT_FALSE(verify_trajectory(at_rest, 0, s.samples, verify).ok);
}

}  // namespace
}  // namespace tvplan

#include "arrival/schedule_bound.h"
#include "collision/collision.h"
#include "kinematics/kinematics.h"

namespace tvplan {
namespace {

/// Position along a rest-to-rest trapezoid from a to b (speed v, acceleration acc) at time s
/// after its start.
double trapezoid(double a, double b, double v, double acc, double s) {
  const double d = std::abs(b - a), dir = b > a ? 1 : -1;
  const double ta = std::min(v / acc, std::sqrt(d / acc)), vp = acc * ta, tc = (d - acc * ta * ta) / vp;
  const double total = 2 * ta + tc;
  s = std::clamp(s, 0.0, total);
  double x = 0;
  if (s < ta) x = 0.5 * acc * s * s;
  else if (s < ta + tc) x = 0.5 * acc * ta * ta + vp * (s - ta);
  else x = d - 0.5 * acc * (total - s) * (total - s);
  return a + dir * x;
}

// The schedule bound against brute force on a 1-dof arm with a moving block (swing_gate.xml).
// Brute force: trajectories that move at the limits to q_w, wait there until t_w and move on to
// the goal, for q_w every 5° up to the block and t_w every 0.02 s, each checked for collision
// every 2 ms with the exact geometry (FCL): the earliest free one is an arrival some trajectory
// reaches, so no valid lower bound may lie above it. Fails if the bound is unsound (above the
// brute force), or ignores the block (not above the 1.25 s of the speed limits), or is far too
// loose (more than 0.3 s below the brute force).
TEST(ScheduleBound, NeverAboveABruteForceArrivalOnAOneDofArm) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/swing_gate.xml");
  const RobotModel& robot = scene.robots[0];
  const Task& task = scene.tasks[0];
  const double v = robot.dofs[0].max_velocity, acc = robot.dofs[0].max_acceleration;
  const double q0 = task.q_start[0], q1 = task.q_goal[0];
  const CollisionWorld world = make_collision_world(scene, 0);
  CollisionData data = make_collision_data(world);
  KinematicsData kin = make_kinematics_data(robot);
  auto collides = [&](double q, double t) {
    forward_kinematics(robot, Eigen::VectorXd::Constant(1, q), kin);
    place_bodies(world, data, kin.X_WL, t);
    return in_collision(world, data);
  };
  const double t_move = rest_to_rest_time(q1 - q0, v, acc);
  double brute = kInfinity;
  for (double qw = q0; qw <= q0 + 0.5 * (q1 - q0); qw += 5 * 3.14159265358979323846 / 180) {
    const double t_first = rest_to_rest_time(qw - q0, v, acc), t_last = rest_to_rest_time(q1 - qw, v, acc);
    for (double tw = t_first; tw + t_last < brute && tw < 6; tw += 0.02) {
      bool free = true;
      for (double t = 0; t <= tw + t_last + 1e-12 && free; t += 0.002) {
        const double q = t < tw ? trapezoid(q0, qw, v, acc, t) : trapezoid(qw, q1, v, acc, t - tw);
        free = !collides(q, t);
      }
      if (free) {
        brute = tw + t_last;
        break;
      }
    }
  }
  ASSERT_TRUE(std::isfinite(brute));
  const ScheduleBound bound = schedule_lower_bound(scene, 0, task.q_start, task.t_start, task.q_goal, 10);
  ASSERT_TRUE(bound.computed) << bound.why_not;
  EXPECT_LE(bound.t_arrival, brute) << "brute force " << brute << " s";
  EXPECT_GT(bound.t_arrival, t_move + 1.0) << "speed bound " << t_move << " s";
  EXPECT_GT(bound.t_arrival, brute - 0.3) << "brute force " << brute << " s";
  // Stopped early, it never exceeds where it stopped.
  EXPECT_LE(schedule_lower_bound(scene, 0, task.q_start, task.t_start, task.q_goal, 1.0).t_arrival, 1.0);
}

// More than max_dofs dimensions: no bound, and the reason.
TEST(ScheduleBound, NotComputedForManyDimensions) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/swing_gate.xml");
  ScheduleBoundOptions o;
  o.max_dofs = 0;
  const ScheduleBound b = schedule_lower_bound(scene, 0, scene.tasks[0].q_start, 0, scene.tasks[0].q_goal, 10, o);
  EXPECT_FALSE(b.computed);
  EXPECT_NE(b.why_not.find("1 configuration dimensions"), std::string::npos) << b.why_not;
}

}  // namespace
}  // namespace tvplan
