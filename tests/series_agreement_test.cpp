// Issue 21 item 1: trajectories of the random series (tools/bench) that the planner called
// solved and verify rejected, kept as their base points (tests/series/, written by
// `tvplan_bench --dump-dir`; start and goal are the first and last rows). Each test shows
// the planner's rating and verify now agree, and failed before the fix it names.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "io/io.h"
#include "rating/collision_rating.h"
#include "rating/torque_rating.h"
#include "trajectory/trajectory.h"
#include "verify/verify.h"

namespace tvplan {
namespace {

/// The scene of a series with the series' precision and step (tools/tvplan_bench.cpp,
/// series_specs) and the task of the base-point file `series_file` (tests/series/).
struct SeriesTask {
  Scene scene;
  BasePointTrajectory bp;
  std::unique_ptr<Trajectory> trajectory;
};
SeriesTask series_task(const std::string& scene_name, double precision, const std::string& series_file) {
  SeriesTask s;
  s.scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/" + scene_name + ".xml");
  if (precision > 0) s.scene.parameters.precision = precision;
  const RobotModel& robot = s.scene.robots[0];
  s.bp = read_basepoints_csv(std::string(TVPLAN_SOURCE_DIR) + "/tests/series/" + series_file, robot);
  Task& task = s.scene.tasks[0];
  task.q_start = s.bp.points.front().q;
  task.t_start = s.bp.points.front().t;
  task.q_goal = s.bp.points.back().q;
  task.t_goal = s.bp.points.back().t;
  s.trajectory = make_trajectory(s.scene.parameters.trajectory_type, s.bp, robot.dofs);
  return s;
}

/// The largest |τ_j|/θ_j − 1 over every 1e-4 s of [t_a, t_b] (below 0: within the limits).
double dense_overload(const SeriesTask& s, double t_a, double t_b) {
  const RobotModel& robot = s.scene.robots[0];
  DynamicsData dyn = make_dynamics_data(robot);
  TrajectoryState st;
  double worst = -1;
  const int n = static_cast<int>(std::ceil((t_b - t_a) / 1e-4));
  for (int i = 0; i <= n; ++i) {
    s.trajectory->evaluate(t_a + (t_b - t_a) * i / n, st);
    inverse_dynamics(robot, dyn, st.q, st.qd, st.qdd, s.scene.gravity);
    for (int j = 0; j < robot.num_joints(); ++j)
      worst = std::max(worst, std::abs(dyn.tau[j]) / robot.joints[static_cast<size_t>(j)].max_effort - 1);
  }
  return worst;
}

// sliding-door-random task 16 (`tvplan_bench --only sliding-door-random --series-tasks 16`):
// joint j1 needs 0.9 % more than its 0.07 N·m at t = 62.35 s, the end of a bang-bang blend that
// speeds it up; the rating's samples (reference points 10 mm apart) passed it by, so the
// planner called the trajectory solved and verify found the torque at its 0.01 s samples.
// Fails without the switching times in rate_torque (section 4 was rated 0).
TEST(SeriesAgreement, TorqueAtTheEndOfABlendIsRated) {
  const SeriesTask s = series_task("sliding-door", -1, "sliding-door-random-16.basepoints.csv");
  const RobotModel& robot = s.scene.robots[0];
  TorqueRatingData data = make_torque_rating_data(robot);
  for (int k = 0; k < s.trajectory->num_sections(); ++k) {
    const double t_a = s.bp.points[static_cast<size_t>(k)].t, t_b = s.bp.points[static_cast<size_t>(k) + 1].t;
    const TorqueRating r = rate_torque(robot, data, *s.trajectory, k, s.scene.parameters.precision, s.scene.gravity);
    const double dense = dense_overload(s, t_a, t_b);
    SCOPED_TRACE("section " + std::to_string(k));
    if (dense > 0) {
      // The peak itself: at least what the 1e-4 s grid finds, and no more than the effort
      // changes within one grid step there (0.12 % per ms).
      EXPECT_GE(r.rating, dense);
      EXPECT_LE(r.rating, dense + 3e-4);
    } else {
      EXPECT_EQ(r.rating, 0);
    }
  }
  // Section 4 holds the peak.
  EXPECT_GT(rate_torque(robot, data, *s.trajectory, 4, s.scene.parameters.precision, s.scene.gravity).rating, 0.005);
}

// dlr-asteroids-random tasks 34 and 42 (p = 20 mm): fingers f4-distal and f3-distal pass within
// about p/64 of each other. The planner's bisection of the section proves the pass free with
// the exact safety distances; verify's bisection of its 0.01 s sample intervals stopped at the
// same floor (p/64) and reported "not proven free by the finest bisection". Verify now bisects
// such an interval down to p/4096 (kVerifyFinerLevels) and proves it free. Fails without that.
TEST(SeriesAgreement, VerifyProvesTheFingerPassThePlannerProvedFree) {
  // The files, and a second of each trajectory around the pass verify rejected.
  const struct {
    const char* file;
    double t;
  } passes[] = {{"dlr-asteroids-random-34.basepoints.csv", 34.94}, {"dlr-asteroids-random-42.basepoints.csv", 57.4}};
  for (const auto& pass : passes) {
    SCOPED_TRACE(pass.file);
    const SeriesTask s = series_task("dlr-asteroids", 0.020, pass.file);
    const double p = s.scene.parameters.precision;
    // The planner's claim: the section of the pass free with the exact safety distances.
    CollisionWorld world = make_collision_world(s.scene, 0);
    CollisionRatingData data = make_collision_rating_data(world);
    const int k = s.trajectory->section_of(pass.t);
    EXPECT_EQ(rate_collision(world, data, *s.trajectory, k, p, SafetyDistances::Exact).rating, 0) << "section " << k;
    // Verify from samples every 0.01 s over [t − 0.5, t + 0.5] s (a whole trajectory takes
    // seconds): its collision check. The window does not rest at its ends (Rest is not asked).
    SampledTrajectory window;
    for (int i = 0; i <= 100; ++i) {
      window.t.push_back(pass.t - 0.5 + 0.01 * i);
      TrajectoryState st;
      s.trajectory->evaluate(window.t.back(), st);
      window.states.push_back(st);
    }
    const VerifyResult v = verify_trajectory(s.scene, 0, window, p);
    for (const Violation& x : v.violations)
      if (x.kind != Violation::Kind::Rest) ADD_FAILURE() << to_string(x.kind) << ": " << x.message;
    EXPECT_EQ(v.intervals_checked, 100);
  }
}

}  // namespace
}  // namespace tvplan
