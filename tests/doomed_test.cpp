// Proofs that a start or goal is doomed (verify/doomed.h, issue 21 item 1).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <string>

#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "io/io.h"
#include "kinematics/kinematics.h"
#include "planner/solve.h"
#include "rc_require.h"
#include "simulate.h"
#include "test_files.h"
#include "verify/doomed.h"
#include "verify/phase_reach.h"

namespace tvplan {
namespace {

Scene wall_scene() { return load_scene(std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/doomed_wall.xml"); }
Scene cube_scene() { return load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/rotating-cube.xml"); }

/// The wall scene with the wall at `speed` [m/s] (doomed_wall.xml has 0.4 m/s).
Scene wall_scene_at(double speed) {
  const std::string path = std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/doomed_wall.xml";
  std::string xml = test::slurp(path);
  auto replace = [&](const std::string& from, const std::string& to) { xml.replace(xml.find(from), from.size(), to); };
  const std::string v = std::to_string(speed);
  replace("y=\"1.2-0.4*t\"", "y=\"1.2-" + v + "*t\"");
  replace("translational=\"0.4\"", "translational=\"" + v + "\"");
  return parse_scene(xml, path);
}

SolveOptions quick(const Scene& scene) {
  SolveOptions o;
  o.parameters = scene.parameters;
  o.sample_dt = 0.02;
  o.search.restart_other_order = false;  // one search: an unsolvable task gives up soon
  o.search.explore_on_stall = false;
  o.doomed.phase.max_cell_updates = 300'000;  // the phase-space proof's default budget is for benchmarks
  return o;
}

// The wall of doomed_wall.xml reaches the arm's line at t = 3 s; with 0.001 N·m the arm turns
// by at most about 0.014 rad by then. Fails if the proof is missed, names another body or a
// time before the wall can touch the arm (y of its near face 1.15 − 0.4 t ≤ 0.025 from t ≈ 2.8 s),
// or if solve() does not report it in its status.
TEST(Doomed, ArmTooWeakToEscapeTheWallIsProvenDoomed) {
  const Scene scene = wall_scene();
  const DoomedTask d = doomed_task(scene, scene.tasks[0]);
  ASSERT_TRUE(d.proof.proven) << d.proof.why_not;
  EXPECT_EQ(d.end, RestEnd::Start);
  EXPECT_EQ(scene.obstacles[static_cast<size_t>(d.proof.obstacle)].name, "wall");
  EXPECT_EQ(scene.robots[0].links[static_cast<size_t>(d.proof.link)].name, "link1");
  EXPECT_GT(d.proof.t, 2.8);
  EXPECT_LE(d.proof.t, 3.2);
  EXPECT_LT(d.proof.reach[0], 0.025);
  EXPECT_GT(d.proof.lambda, 0);
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, quick(scene));
  EXPECT_FALSE(s.solved());
  EXPECT_EQ(status_text(s).rfind("infeasible: the start is doomed (", 0), 0u) << status_text(s);
}

// The same start with 10 N·m: the straight trajectory to −90° is free, the planner solves it,
// and no proof may be found (a false proof would call a solvable task infeasible).
TEST(Doomed, StrongArmIsNotDoomedAndIsSolved) {
  Scene scene = wall_scene();
  scene.robots[0].joints[0].max_effort = 10;
  const DoomedTask d = doomed_task(scene, scene.tasks[0], quick(scene).doomed);
  EXPECT_FALSE(d.proof.proven) << d.message;
  EXPECT_TRUE(d.proof.why_not.empty()) << d.proof.why_not;
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, quick(scene));
  EXPECT_TRUE(s.solved()) << status_text(s);
  EXPECT_FALSE(s.doomed.proof.proven);
}

// No false proof where the planner finds a solution: the wall scene with random torque limits,
// wall speeds and start times (seed printed). Every task solve() solves must not be called
// doomed; and the weakest arms, which the wall reaches before they can turn away, must be.
TEST(Doomed, NoTaskThePlannerSolvesIsCalledDoomed) {
  const unsigned seed = 20261224;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  int solved = 0, proven = 0;
  for (int i = 0; i < 24; ++i) {
    Scene scene = wall_scene_at(0.1 + 0.6 * unit(random));  // [m/s]
    scene.robots[0].joints[0].max_effort = std::pow(10.0, -3.5 + 4.5 * unit(random));  // 3e-4 … 10 N·m
    scene.tasks[0].t_start = 2 * unit(random);
    const DoomedTask d = doomed_task(scene, scene.tasks[0], quick(scene).doomed);
    const Solution s = solve(PlanningProblem{&scene, 0, {}}, quick(scene));
    solved += s.solved() ? 1 : 0;
    proven += d.proof.proven ? 1 : 0;
    EXPECT_FALSE(s.solved() && d.proof.proven) << "seed " << seed << " case " << i << ": " << d.message;
    // solve() tries the proof when the search ends unsolved (not for a start or goal it refuses).
    if (s.plan.status == PlanStatus::NotSolved) {
      EXPECT_EQ(s.doomed.proof.proven, d.proof.proven) << "seed " << seed << " case " << i;
    }
  }
  EXPECT_GT(solved, 3) << "seed " << seed;
  EXPECT_GT(proven, 3) << "seed " << seed;
}

// The cube's own task (Figure 9.3) is solvable: neither end may be called doomed.
TEST(Doomed, CubeThesisTaskIsNotDoomed) {
  const Scene scene = cube_scene();
  const DoomedTask d = doomed_task(scene, scene.tasks[0], quick(scene).doomed);
  EXPECT_FALSE(d.proof.proven) << d.message;
  EXPECT_TRUE(d.proof.why_not.empty()) << d.proof.why_not;
}

// Robots the energy bound does not cover, with no speed or acceleration limit: no proof, and why.
TEST(Doomed, NoBoundWithoutTorqueOrSpeedLimits) {
  Scene scene = wall_scene();
  scene.robots[0].joints[0].max_effort = kInfinity;
  const DoomedTask d = doomed_task(scene, scene.tasks[0]);
  EXPECT_FALSE(d.proof.proven);
  EXPECT_NE(d.proof.why_not.find("no torque limit"), std::string::npos) << d.proof.why_not;
}

/// Soundness against simulation, where doomed_rest() proves the start (q_s, t_s) of robot 0
/// doomed: motions from rest with bang-bang torques (each joint at ±θ throughout, or at ±θ or 0
/// switched every 0.02–0.2 s) integrated by RK4 at 1 ms must lie within the proven reach at the
/// proof's time and collide there (FCL, exact geometry). Fails if the reach bound or the blocked
/// test is unsound.
void check_against_simulation(const Scene& scene, const Eigen::VectorXd& q_s, double t_s) {
  const RobotModel& robot = scene.robots[0];
  const int n = robot.num_dofs();
  const CollisionWorld world = make_collision_world(scene, 0);
  CollisionData data = make_collision_data(world);
  KinematicsData kin = make_kinematics_data(robot);
  forward_kinematics(robot, q_s, kin);
  place_bodies(world, data, kin.X_WL, t_s);
  const bool free_at_start = !in_collision(world, data);  // the starts the search meets
  const DoomedProof p = doomed_rest(scene, 0, q_s, t_s, t_s + 10, RestEnd::Start);
  RC_CLASSIFY(p.proven && free_at_start, "proven, free at the start");
  RC_CLASSIFY(p.proven && !free_at_start, "proven, colliding at the start");
  if (!p.proven) return;
  DynamicsData dyn = make_dynamics_data(robot);
  for (int motion = 0; motion < 6; ++motion) {  // 0–3: each joint at +θ or −θ throughout; 4, 5: switching
    Eigen::VectorXd q = q_s, qd = Eigen::VectorXd::Zero(n), tau(n);
    double t = t_s, next_switch = t_s;
    const double h = 1e-3;
    while (t < p.t - 1e-12) {
      if (t >= next_switch) {
        for (int j = 0; j < n; ++j)
          tau[j] = robot.joints[static_cast<size_t>(j)].max_effort * (motion < 4 ? ((motion >> j) & 1 ? 1 : -1) : *rc::gen::inRange(-1, 2));
        next_switch = t + uniform(0.02, 0.2);
      }
      const double step = std::min(h, p.t - t);
      test::rk4_step(scene, dyn, tau, step, q, qd);
      t += step;
    }
    // 1e-9 rad: RK4's error over a few seconds at 1 ms, far below the bound's slack.
    REQUIRE(((q - q_s).cwiseAbs() - p.reach).maxCoeff() <= 1e-9, "q " << q.transpose() << " reach " << p.reach.transpose());
    forward_kinematics(robot, q, kin);
    place_bodies(world, data, kin.X_WL, p.t);
    REQUIRE(in_collision(world, data), "free at t = " << p.t << " with q " << q.transpose());
  }
}

// Random starts in the rotating cube (most proofs there are of starts already colliding: the
// cube turns slowly, and its walls must reach the links' central axes).
RC_GTEST_PROP(Doomed, CubeProofsHoldForSimulatedMotions, ()) {
  static const Scene scene = cube_scene();
  Eigen::VectorXd q_s(2);
  q_s << uniform(-2.79, 2.79), uniform(-2.79, 2.79);
  check_against_simulation(scene, q_s, uniform(0, 60));
}

// The same with the cube turning 20 times as fast (2 rad/s): proofs of free starts, up to the
// energy bound's horizon, which tests the mass matrix's bound on a 2-dof arm.
RC_GTEST_PROP(Doomed, FastCubeProofsHoldForSimulatedMotions, ()) {
  static const Scene scene = [] {
    const std::string path = std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/rotating-cube.xml";
    std::string xml = test::slurp(path);
    auto replace = [&](const std::string& from, const std::string& to) { xml.replace(xml.find(from), from.size(), to); };
    replace("yaw=\"0.1*t*180/pi\"", "yaw=\"2*t*180/pi\"");
    replace("rotational=\"5.7296\"", "rotational=\"114.6\"");
    return parse_scene(xml, path);
  }();
  const CollisionWorld world = make_collision_world(scene, 0);
  CollisionData data = make_collision_data(world);
  KinematicsData kin = make_kinematics_data(scene.robots[0]);
  Eigen::VectorXd q_s(2);
  double t_s = 0;
  for (int attempt = 0; attempt < 50; ++attempt) {  // a start free at rest, most of the time
    q_s << uniform(-2.79, 2.79), uniform(-2.79, 2.79);
    t_s = uniform(0, 60);
    forward_kinematics(scene.robots[0], q_s, kin);
    place_bodies(world, data, kin.X_WL, t_s);
    if (!in_collision(world, data)) break;
  }
  check_against_simulation(scene, q_s, t_s);
}

// The wall scene with random torque limits, wall speeds, starts and start times: free starts.
RC_GTEST_PROP(Doomed, WallProofsHoldForSimulatedMotions, ()) {
  Scene scene = wall_scene_at(uniform(0.1, 0.7));
  scene.robots[0].joints[0].max_effort = std::pow(10.0, uniform(-3.5, 0));
  check_against_simulation(scene, Eigen::VectorXd::Constant(1, uniform(-0.5, 0.5)), uniform(0, 2));
}

// --- The phase-space proof (verify/phase_reach.h) ---

/// The wall scene with a wall only 2 cm thick (doomed_wall.xml has 10 cm) and an arm of
/// 0.005 N·m (I = 0.3335 kg·m², so |q̈| ≤ 0.015 rad/s²: ±0.068 rad by t = 3 s, 3.4 cm at the
/// arm's middle). The wall sweeps across the arm's line at 0.4 m/s from t ≈ 2.9 s; at no one time
/// does it block every configuration of the reach box (the box's blocked test needs a margin of
/// about 7 cm), but it passes over each of them before the arm, at most 0.045 rad/s, can dodge.
Scene thin_wall_scene(double speed = 0.4) {
  Scene scene = wall_scene_at(speed);
  for (Shape& s : scene.obstacles[0].shapes) s.box_size.y() = 0.02;
  scene.robots[0].joints[0].max_effort = 0.005;
  return scene;
}

// Fails if the box proof fires on the thin wall (then the case shows nothing), if the phase-space
// proof misses it, names another body, a time before the wall can touch the arm (its near face
// 1.19 − 0.4 t at the tip's reach, 0.07 m, from t ≈ 2.8 s) or after it has passed the reach
// (t > 3.3 s), or if doomed_task() and solve() do not report it with its method.
TEST(PhaseReach, ThinWallTheReachBoxCannotProveIsProvenInPhaseSpace) {
  const Scene scene = thin_wall_scene();
  const Task& task = scene.tasks[0];
  const DoomedProof box = doomed_rest(scene, 0, task.q_start, task.t_start, task.t_goal, RestEnd::Start);
  EXPECT_FALSE(box.proven) << "t " << box.t << " reach " << box.reach.transpose();
  const PhaseReachProof p = phase_reach_rest(scene, 0, task.q_start, task.t_start, task.t_goal, RestEnd::Start);
  ASSERT_TRUE(p.proven) << p.why_not << p.stopped;
  EXPECT_EQ(scene.obstacles[static_cast<size_t>(p.obstacle)].name, "wall");
  EXPECT_EQ(scene.robots[0].links[static_cast<size_t>(p.link)].name, "link1");
  EXPECT_GT(p.t, 2.8);
  EXPECT_LE(p.t, 3.3);
  EXPECT_GT(p.cells_blocked, 0);
  EXPECT_GT(p.reach[0], 0.06);  // at least ½·0.015·2.9² (the grid only ever widens the reach)
  EXPECT_LT(p.reach[0], 0.1);
  const DoomedTask d = doomed_task(scene, task);
  ASSERT_TRUE(d.proof.proven);
  EXPECT_EQ(d.method, "phase space");
  EXPECT_EQ(d.end, RestEnd::Start);
  EXPECT_DOUBLE_EQ(d.proof.t, p.t);
  DoomedOptions off;
  off.phase_space = false;
  EXPECT_FALSE(doomed_task(scene, task, off).proof.proven);
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, quick(scene));
  EXPECT_FALSE(s.solved());
  EXPECT_EQ(status_text(s).rfind("infeasible: the start is doomed (", 0), 0u) << status_text(s);
  EXPECT_NE(status_text(s).find("phase-space reachability"), std::string::npos) << status_text(s);
}

// The same thin wall with 10 N·m: the arm can turn away, the planner solves the task, and
// neither method may call it doomed.
TEST(PhaseReach, StrongArmBeforeTheThinWallIsNotDoomed) {
  Scene scene = thin_wall_scene();
  scene.robots[0].joints[0].max_effort = 10;
  const Task& task = scene.tasks[0];
  const PhaseReachProof p = phase_reach_rest(scene, 0, task.q_start, task.t_start, task.t_goal, RestEnd::Start, quick(scene).doomed.phase);
  EXPECT_FALSE(p.proven);
  EXPECT_TRUE(p.why_not.empty()) << p.why_not;
  EXPECT_FALSE(p.stopped.empty());
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, quick(scene));
  EXPECT_TRUE(s.solved()) << status_text(s);
}

// The position limits bound the reach too: the strong arm before the thin wall, confined to
// ±0.05 rad about its start (which the wall sweeps across whole), is proven doomed; the same
// arm without the limits is not (StrongArmBeforeTheThinWallIsNotDoomed). Fails if the proof
// ignores the limits, or if it removes cells that straddle them (then it would also prove the
// arm confined to ±1.5 rad, where it can turn out of the wall's way).
TEST(PhaseReach, PositionLimitsConfineTheStrongArm) {
  Scene scene = thin_wall_scene();
  scene.robots[0].joints[0].max_effort = 10;
  const Task& task = scene.tasks[0];
  auto confine = [&](double half) {
    Scene s = scene;
    s.robots[0].dofs[0].lower = s.robots[0].joints[0].lower = task.q_start[0] - half;
    s.robots[0].dofs[0].upper = s.robots[0].joints[0].upper = task.q_start[0] + half;
    PhaseReachOptions o;
    o.max_cell_updates = 5'000'000;  // confined, the fast arm's images span the whole band: ~40,000 updates per step
    return phase_reach_rest(s, 0, task.q_start, task.t_start, task.t_goal, RestEnd::Start, o);
  };
  const PhaseReachProof p = confine(0.05);
  ASSERT_TRUE(p.proven) << p.why_not << p.stopped;
  EXPECT_GT(p.t, 2.8);
  EXPECT_LE(p.reach[0], 0.05 + 0.0005 + 1e-12);  // the limits and at most the cell that straddles each
  EXPECT_FALSE(confine(1.5).proven);
}

// Backwards from the goal: the thin wall sweeps across the arm's line at rest at q = 0 shortly
// before the goal time, so every motion that arrives there at rest collides (time-reversed).
TEST(PhaseReach, GoalTheWallSweepsJustBeforeIsProvenBackwards) {
  Scene scene = thin_wall_scene();
  Task& task = scene.tasks[0];
  task.q_start = Eigen::VectorXd::Constant(1, -1.5);  // far from the wall's sweep
  task.q_goal = Eigen::VectorXd::Zero(1);
  task.t_goal = 6;  // the wall crossed the arm's line at about 3 s, 3 s before
  const PhaseReachProof p = phase_reach_rest(scene, 0, task.q_goal, task.t_goal, task.t_start, RestEnd::Goal);
  ASSERT_TRUE(p.proven) << p.why_not << p.stopped;
  EXPECT_LT(p.t, 3.2);
  EXPECT_GT(p.t, 2.7);
  const DoomedTask d = doomed_task(scene, task);
  ASSERT_TRUE(d.proof.proven);
  EXPECT_EQ(d.end, RestEnd::Goal);
  EXPECT_EQ(d.method, "phase space");
}

// The declared speed and acceleration limits are used where they are given: with |q̈| ≤ 0.015
// rad/s² (and no torque limit) the arm cannot escape the thin wall either.
TEST(PhaseReach, DeclaredAccelerationLimitsBoundTheReach) {
  Scene scene = thin_wall_scene();
  scene.robots[0].joints[0].max_effort = kInfinity;
  scene.robots[0].dofs[0].max_acceleration = 0.015;
  scene.robots[0].dofs[0].max_velocity = 1;
  const Task& task = scene.tasks[0];
  EXPECT_TRUE(phase_reach_rest(scene, 0, task.q_start, task.t_start, task.t_goal, RestEnd::Start).proven);
  scene.robots[0].dofs[0].max_acceleration = kInfinity;
  const PhaseReachProof none = phase_reach_rest(scene, 0, task.q_start, task.t_start, task.t_goal, RestEnd::Start);
  EXPECT_FALSE(none.proven);
  EXPECT_NE(none.why_not.find("no torque limit"), std::string::npos) << none.why_not;
}

// The work is bounded and says so: a budget of 1000 cell updates ends the run.
TEST(PhaseReach, TheWorkLimitEndsTheRun) {
  const Scene scene = thin_wall_scene();
  PhaseReachOptions o;
  o.max_cell_updates = 1000;
  const Task& task = scene.tasks[0];
  const PhaseReachProof p = phase_reach_rest(scene, 0, task.q_start, task.t_start, task.t_goal, RestEnd::Start, o);
  EXPECT_FALSE(p.proven);
  EXPECT_EQ(p.stopped, "work limit");
}

/// Soundness of phase_reach_rest() against simulation, where it proves the start (q_s, t_s) of
/// robot 0 doomed: motions from rest with bang-bang torques (each joint at ±θ throughout, or at
/// ±θ or 0 switched every 0.02–0.2 s), RK4 at 2 ms, must collide (FCL, exact geometry) at one of
/// the proof's step times t_s + k·Δt ≤ t. Fails if the cell arithmetic, the torque bound of q̈
/// or the blocked test (with the boxes' edges) is unsound.
void check_phase_against_simulation(const Scene& scene, const Eigen::VectorXd& q_s, double t_s, const PhaseReachOptions& o) {
  const RobotModel& robot = scene.robots[0];
  const int n = robot.num_dofs();
  const CollisionWorld world = make_collision_world(scene, 0);
  CollisionData data = make_collision_data(world);
  KinematicsData kin = make_kinematics_data(robot);
  const PhaseReachProof p = phase_reach_rest(scene, 0, q_s, t_s, t_s + 10, RestEnd::Start, o);
  RC_CLASSIFY(p.proven, "proven");
  if (!p.proven) return;
  DynamicsData dyn = make_dynamics_data(robot);
  const double step = 2e-3;
  const int per_step = static_cast<int>(std::lround(o.dt / step));
  RC_PRE(std::abs(per_step * step - o.dt) < 1e-12);
  const int constant = 1 << std::min(n, 2);  // each of the first two joints at ±θ throughout; then two switching
  for (int motion = 0; motion < constant + 2; ++motion) {
    Eigen::VectorXd q = q_s, qd = Eigen::VectorXd::Zero(n), tau(n);
    double next_switch = 0;
    bool collided = false;
    for (int k = 1; k <= p.steps && !collided; ++k) {
      for (int i = 0; i < per_step; ++i) {
        const double t = ((k - 1) * per_step + i) * step;
        if (t >= next_switch) {
          for (int j = 0; j < n; ++j)
            tau[j] = robot.joints[static_cast<size_t>(j)].max_effort *
                     (motion < constant ? ((motion >> j) & 1 ? 1 : -1) : *rc::gen::inRange(-1, 2));
          next_switch = t + uniform(0.02, 0.2);
        }
        test::rk4_step(scene, dyn, tau, step, q, qd);
      }
      forward_kinematics(robot, q, kin);
      place_bodies(world, data, kin.X_WL, t_s + k * o.dt);
      // Outside the position limits at a step time is no solution either (the proof removes
      // the cells wholly outside them).
      collided = in_collision(world, data) || !within_limits(robot, q);
    }
    REQUIRE(collided, "motion " << motion << " free and within the limits at every step up to t = " << p.t
                                << ", ends at q " << q.transpose());
  }
}

PhaseReachOptions light_phase() {
  PhaseReachOptions o;
  o.max_cell_updates = 300'000;  // fast under sanitizers; proofs that need more are skipped
  return o;
}

// The thin wall with random torque limits, wall speeds, starts and start times.
RC_GTEST_PROP(PhaseReach, WallProofsHoldForSimulatedMotions, ()) {
  Scene scene = thin_wall_scene(uniform(0.1, 0.7));
  scene.robots[0].joints[0].max_effort = std::pow(10.0, uniform(-3.5, -1.5));
  check_phase_against_simulation(scene, Eigen::VectorXd::Constant(1, uniform(-0.3, 0.3)), uniform(1.5, 2.5), light_phase());
}

// The rotating cube turning 20 times as fast (2 rad/s), 2-dof: free starts, where the torque
// bound of q̈ (mass matrix, Coriolis form) is what the proof rests on.
RC_GTEST_PROP(PhaseReach, FastCubeProofsHoldForSimulatedMotions, ()) {
  static const Scene scene = [] {
    const std::string path = std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/rotating-cube.xml";
    std::string xml = test::slurp(path);
    auto replace = [&](const std::string& from, const std::string& to) { xml.replace(xml.find(from), from.size(), to); };
    replace("yaw=\"0.1*t*180/pi\"", "yaw=\"2*t*180/pi\"");
    replace("rotational=\"5.7296\"", "rotational=\"114.6\"");
    return parse_scene(xml, path);
  }();
  const CollisionWorld world = make_collision_world(scene, 0);
  CollisionData data = make_collision_data(world);
  KinematicsData kin = make_kinematics_data(scene.robots[0]);
  Eigen::VectorXd q_s(2);
  double t_s = 0;
  for (int attempt = 0; attempt < 50; ++attempt) {
    q_s << uniform(-2.79, 2.79), uniform(-2.79, 2.79);
    t_s = uniform(0, 60);
    forward_kinematics(scene.robots[0], q_s, kin);
    place_bodies(world, data, kin.X_WL, t_s);
    if (!in_collision(world, data)) break;
  }
  check_phase_against_simulation(scene, q_s, t_s, light_phase());
}

// The torque bound of q̈ (doomed.h) against Newton–Euler's forward dynamics: random states in
// the region about a random centre of the cube's arm, random torques within the limits.
RC_GTEST_PROP(PhaseReach, TorqueAccelerationBoundHoldsInItsRegion, ()) {
  static const Scene scene = cube_scene();
  const RobotModel& robot = scene.robots[0];
  Eigen::VectorXd qc(2), radius(2), speed(2);
  qc << uniform(-2.79, 2.79), uniform(-2.79, 2.79);
  radius << uniform(0, 0.05), uniform(0, 0.05);
  speed << uniform(0, 1), uniform(0, 1);
  const AccelerationBound b = torque_acceleration_bound(scene, 0, qc, radius, speed);
  RC_PRE(b.why_not.empty());
  DynamicsData dyn = make_dynamics_data(robot);
  for (int i = 0; i < 20; ++i) {
    Eigen::VectorXd q(2), qd(2), tau(2);
    for (int d = 0; d < 2; ++d) {
      q[d] = qc[d] + radius[d] * uniform(-1, 1);
      qd[d] = speed[d] * (i % 2 ? uniform(-1, 1) : (uniform(0, 1) < 0.5 ? -1 : 1));
      tau[d] = robot.joints[static_cast<size_t>(d)].max_effort * (uniform(0, 1) < 0.5 ? -1 : 1);
    }
    const Eigen::VectorXd qdd = test::forward_dynamics(scene, dyn, q, qd, tau);
    REQUIRE((qdd.cwiseAbs().array() <= b.a.array()).all(), "q̈ " << qdd.transpose() << " bound " << b.a.transpose());
  }
}

}  // namespace
}  // namespace tvplan
