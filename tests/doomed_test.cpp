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
#include "test_files.h"
#include "verify/doomed.h"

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
  const DoomedTask d = doomed_task(scene, scene.tasks[0]);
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
    const DoomedTask d = doomed_task(scene, scene.tasks[0]);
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
  const DoomedTask d = doomed_task(scene, scene.tasks[0]);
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

/// Forward dynamics q̈ = M⁻¹(τ − C q̇ − g) of a robot with one joint per dimension, from
/// Newton–Euler (M column by column, the rest at q̈ = 0).
Eigen::VectorXd forward_dynamics(const Scene& scene, DynamicsData& dyn, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& tau) {
  const RobotModel& robot = scene.robots[0];
  const int n = robot.num_dofs();
  Eigen::MatrixXd M(n, n);
  for (int k = 0; k < n; ++k) {
    inverse_dynamics(robot, dyn, q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Unit(n, k), Eigen::Vector3d::Zero());
    M.col(k) = dyn.tau;
  }
  inverse_dynamics(robot, dyn, q, qd, Eigen::VectorXd::Zero(n), scene.gravity);
  return M.ldlt().solve(tau - dyn.tau);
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
      auto f = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& v) { return forward_dynamics(scene, dyn, x, v, tau); };
      const Eigen::VectorXd a1 = f(q, qd), v1 = qd;
      const Eigen::VectorXd a2 = f(q + 0.5 * step * v1, qd + 0.5 * step * a1), v2 = qd + 0.5 * step * a1;
      const Eigen::VectorXd a3 = f(q + 0.5 * step * v2, qd + 0.5 * step * a2), v3 = qd + 0.5 * step * a2;
      const Eigen::VectorXd a4 = f(q + step * v3, qd + step * a3), v4 = qd + step * a3;
      q += step / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
      qd += step / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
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

}  // namespace
}  // namespace tvplan
