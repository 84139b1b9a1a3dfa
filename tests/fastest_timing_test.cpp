// The fastest timing of a path among moving obstacles (arrival/fastest_timing.h, issue 17).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "arrival/arrival.h"
#include "arrival/fastest_timing.h"
#include "io/io.h"
#include "planner/solve.h"
#include "verify/verify.h"

namespace tvplan {
namespace {

constexpr double kDeg = M_PI / 180;

Scene swing_gate() { return load_scene(std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/swing_gate.xml"); }

/// The straight path of the swing gate's arm from 0 to 90° (a slow bang-bang motion over
/// [0, duration]; its timing is what the tests replace).
std::unique_ptr<Trajectory> straight_path(const Scene& scene, double duration) {
  BasePointTrajectory bp;
  bp.points.push_back({Eigen::VectorXd::Constant(1, 0.0), 0.0});
  bp.points.push_back({Eigen::VectorXd::Constant(1, 90 * kDeg), duration});
  return make_trajectory(TrajectoryType::BangBangPointToPoint, bp, scene.robots[0].dofs);
}

/// The samples re-checked by verify against the task as they plan it (arrival at their end).
VerifyResult verify_timed(const Scene& scene, const SampledTrajectory& samples) {
  Scene s = scene;
  s.tasks[0] = task_as_planned(scene.tasks[0], samples);
  return verify_trajectory(s, 0, samples, scene.parameters.precision);
}

// Without obstacles, the fastest timing of a straight 90° swing at 90°/s and 360°/s² is the
// trapezoid: 90/90 + 90/360 = 1.25 s (rest_to_rest_time). The TOPP pass must find it to within
// the node discretisation (3 % on 200 nodes, its excess at most a third on 800), never below
// it; the search must follow it where nothing is in the way; and the
// timed samples must keep the limits by verify. Fails if the path's parametrisation (τ̇² and τ̈
// against q' and q'') is wrong, if the forward or backward pass loses the speed limit, or if
// the search cannot follow the TOPP profile.
TEST(FastestTiming, OneDofStraightPathWithoutObstaclesIsTheTrapezoid) {
  Scene scene = swing_gate();
  scene.obstacles.clear();
  const auto path = straight_path(scene, 4.0);
  const double trapezoid = rest_to_rest_time(90 * kDeg, 90 * kDeg, 360 * kDeg);
  ASSERT_NEAR(trapezoid, 1.25, 1e-12);
  FastestTimingOptions o;
  const PathTopp topp = path_topp(scene.robots[0], scene.gravity, *path, o);
  ASSERT_TRUE(topp.feasible);
  // The limits are checked on the nodes with conservative speeds between them: above the
  // trapezoid by a discretisation error that shrinks with the node spacing.
  EXPECT_GE(topp.duration, trapezoid);
  EXPECT_NEAR(topp.duration, trapezoid, 0.03 * trapezoid);
  FastestTimingOptions fine = o;
  fine.nodes = 4 * o.nodes;
  const PathTopp finer = path_topp(scene.robots[0], scene.gravity, *path, fine);
  EXPECT_GE(finer.duration, trapezoid);
  EXPECT_LT(finer.duration - trapezoid, 0.35 * (topp.duration - trapezoid));
  const FastestTiming f = fastest_timing(*path, scene, 0, 0.0, o);
  ASSERT_TRUE(f.found) << f.why_not;
  EXPECT_GE(f.duration(), f.topp.duration - 1e-12);
  EXPECT_NEAR(f.duration(), topp.duration, 1e-9) << "the search follows the TOPP profile where nothing is in the way";
  EXPECT_EQ(f.cells, 0) << "no moving obstacle: no cell to decide";
  const SampledTrajectory samples = timed_samples(*path, f, 0.002);
  const VerifyResult v = verify_timed(scene, samples);
  for (const Violation& x : v.violations) ADD_FAILURE() << x.message;
  // Each dimension's limits are nearly reached (a timing that is merely slow would pass the rest).
  double vmax = 0;
  for (const TrajectoryState& s : samples.states) vmax = std::max(vmax, std::abs(s.qd[0]));
  EXPECT_GT(vmax, 0.98 * 90 * kDeg);
}

// The block stands in the arm's way until it rises clear of it at about t = 2.3 s: the timing
// of the same path must swing up to it, wait at rest, and go on when it is clear. The timed
// samples, re-checked densely by verify (collision over every 2 ms interval, the limits, rest
// at both ends), must be valid; the arrival lies above 2.3 s (the arm's centre line meets the
// block before) and well below the 4 s of the path's own timing; the timing never beats the
// TOPP bound; and the same input gives the same timing. Fails if a cell is used that is not
// free (verify finds the collision), if waiting is not searched (no timing, or one after 4 s),
// or if the search is not deterministic.
TEST(FastestTiming, WaitsForAMovingObstacleAndIsFreeByVerify) {
  const Scene scene = swing_gate();
  const auto path = straight_path(scene, 4.0);
  FastestTimingOptions o;
  o.t_latest = 4.0;  // as the goal-time search asks: earlier than the path's own timing
  const FastestTiming f = fastest_timing(*path, scene, 0, 0.0, o);
  ASSERT_TRUE(f.found) << f.why_not;
  EXPECT_GT(f.t_arrival, 2.3);
  EXPECT_LT(f.t_arrival, 3.6);
  EXPECT_GE(f.duration(), f.topp.duration);
  EXPECT_GT(f.cells_not_free, 0) << "the block must block cells for the test to mean anything";
  bool waits = false;
  for (size_t j = 1; j < f.timing.size(); ++j) waits = waits || f.timing[j].node == f.timing[j - 1].node;
  EXPECT_TRUE(waits);
  const SampledTrajectory samples = timed_samples(*path, f, 0.002);
  const VerifyResult v = verify_timed(scene, samples);
  EXPECT_TRUE(v.ok);
  for (const Violation& x : v.violations) ADD_FAILURE() << x.message;
  EXPECT_GT(v.intervals_checked, 1000);

  const FastestTiming g = fastest_timing(*path, scene, 0, 0.0, o);
  ASSERT_EQ(g.timing.size(), f.timing.size());
  for (size_t j = 0; j < f.timing.size(); ++j) {
    EXPECT_EQ(g.timing[j].node, f.timing[j].node);
    EXPECT_EQ(g.timing[j].t, f.timing[j].t);
    EXPECT_EQ(g.timing[j].x, f.timing[j].x);
  }
  EXPECT_EQ(g.cell_tests, f.cell_tests);

  // An arrival bound below what the block allows: no timing, said so.
  FastestTimingOptions early = o;
  early.t_latest = 2.2;
  const FastestTiming none = fastest_timing(*path, scene, 0, 0.0, early);
  EXPECT_FALSE(none.found);
  EXPECT_FALSE(none.why_not.empty());

  // The base points of the timing: start and goal kept, the goal at the time asked, δ apart.
  const BasePointTrajectory bp = timed_base_points(*path, f, f.t_arrival + 0.05, scene.parameters.time_distance);
  ASSERT_GE(bp.points.size(), 3u) << "the wait's start and end";
  EXPECT_EQ(bp.points.front().t, 0.0);
  EXPECT_EQ(bp.points.back().t, f.t_arrival + 0.05);
  EXPECT_EQ(bp.points.back().q, path->base_points().points.back().q);
  for (size_t k = 1; k < bp.points.size(); ++k) EXPECT_GE(bp.points[k].t - bp.points[k - 1].t, scene.parameters.time_distance);
}

// In the free-time search (solve_timed) on the swing gate: every solved attempt's path is
// retimed; each retiming says what it proposed; the arrival is a verified solution never below
// the TOPP path bound (velocity and acceleration limits along the path found); and the same
// scene and seed give the same arrival, attempts and samples. Fails if a retiming is not
// recorded, if an attempt the retiming proposed is taken unverified, or if the search depends
// on anything but the scene and the seed.
TEST(FastestTiming, TheFreeTimeSearchRetimesItsSolutionsDeterministically) {
  const Scene scene = swing_gate();
  SolveOptions o;
  o.parameters = scene.parameters;
  TimedSolveOptions t;
  t.retiming.nodes = 100, t.retiming.velocity_levels = 24;  // a test's budget (the 1-dof path is simple)
  t.max_attempts = 4;  // the first (2.80 s, fails), 5.61 s (solved), the retimed one, one more
  const TimedSolution a = solve_timed(PlanningProblem{&scene, 0, {}}, o, t);
  ASSERT_TRUE(a.solution.solved()) << status_text(a.solution);
  ASSERT_FALSE(a.retimings.empty());
  bool proposed_and_solved = false;
  for (const ArrivalRetiming& r : a.retimings) {
    EXPECT_TRUE(r.found || !r.why_not.empty());
    if (r.t_attempt > 0) {
      EXPECT_GE(r.t_attempt, r.t_timing - 1e-9);
    }
    if (r.found) {
      EXPECT_LT(r.t_timing, r.from_t_goal);
    }
    proposed_and_solved = proposed_and_solved || (r.t_attempt > 0 && r.solved);
  }
  EXPECT_TRUE(proposed_and_solved) << "a retimed attempt must be solved for the test to mean anything";
  EXPECT_GT(a.topp_bound, 0);
  EXPECT_GE(a.task.t_goal - a.task.t_start, a.topp_bound - 1e-9);
  EXPECT_TRUE(a.solution.verification.ok);
  const TimedSolution b = solve_timed(PlanningProblem{&scene, 0, {}}, o, t);
  EXPECT_EQ(b.task.t_goal, a.task.t_goal);
  ASSERT_EQ(b.attempts.size(), a.attempts.size());
  for (size_t k = 0; k < a.attempts.size(); ++k) EXPECT_EQ(b.attempts[k].t_goal, a.attempts[k].t_goal);
  ASSERT_EQ(b.solution.samples.t.size(), a.solution.samples.t.size());
  for (size_t k = 0; k < a.solution.samples.t.size(); ++k) EXPECT_EQ(b.solution.samples.states[k].q, a.solution.samples.states[k].q);
}

}  // namespace
}  // namespace tvplan
