// The proven lower bound along a path found (arrival/path_bound.h, issue 17 items 1 and 5).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "arrival/arrival.h"
#include "arrival/fastest_timing.h"
#include "arrival/path_bound.h"
#include "dynamics/dynamics.h"
#include "io/io.h"
#include "edited_scene.h"
#include "verify/verify.h"

namespace tvplan {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

using test::edited_scene;
using test::inertia_of;

/// The straight path of a 1-dof arm from 0 to 90° over [0, duration] (slow: its timing is replaced).
std::unique_ptr<Trajectory> swing_path(const Scene& scene, double duration, TrajectoryType type) {
  BasePointTrajectory bp;
  bp.points.push_back({Eigen::VectorXd::Constant(1, 0.0), 0.0});
  bp.points.push_back({Eigen::VectorXd::Constant(1, 90 * kDeg), duration});
  return make_trajectory(type, bp, scene.robots[0].dofs);
}

// The swing gate's 90° at 90°/s and 360°/s² (torque 100 N·m: not binding): the time-optimal
// retiming of the straight path is the trapezoid, 1.25 s. The bound never exceeds it and loses
// little (the segments next to the rests, where no row applies). Fails if a row or the cap is
// too strong (above the optimum) or lost (a bound near the speed-only 1.0 s).
TEST(PathBound, SwingGateStraightPathIsBelowTheTrapezoidAndClose) {
  Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/swing_gate.xml");
  scene.obstacles.clear();
  for (TrajectoryType type : {TrajectoryType::BangBangPointToPoint, TrajectoryType::CubicPointToPoint}) {
    const auto path = swing_path(scene, 4.0, type);
    const double trapezoid = rest_to_rest_time(90 * kDeg, 90 * kDeg, 360 * kDeg);
    const PathLimitsBound b = path_limits_lower_bound(scene, 0, *path);
    ASSERT_TRUE(b.computed) << b.why_not;
    EXPECT_EQ(b.torque_note, "");
    EXPECT_LE(b.duration, trapezoid);
    EXPECT_GT(b.duration, trapezoid - 0.02) << "trajectory type " << static_cast<int>(type);
  }
}


// Torque only: with 1 N·m the swing gate's arm accelerates at 1/I ≈ 3 rad/s² at most (no
// gravity, τ = I·q̈ exactly), well below the declared 360°/s². The optimum is the trapezoid at
// 1/I; the bound lies at most a little below it and never above. Fails if the torque rows are
// left out (the declared limits' 1.25 s) or overstated.
TEST(PathBound, TorqueOnlyArmMeetsItsTrapezoid) {
  Scene scene = edited_scene("tests/scenes/swing_gate.xml", {{"effort=\"100\"", "effort=\"1\""}});
  scene.obstacles.clear();
  const double a = 1 / inertia_of(scene.robots[0]);
  ASSERT_LT(a, 0.6 * scene.robots[0].dofs[0].max_acceleration);
  const double optimum = rest_to_rest_time(90 * kDeg, 90 * kDeg, a);
  const auto path = swing_path(scene, 4.0, TrajectoryType::BangBangPath);
  const PathLimitsBound b = path_limits_lower_bound(scene, 0, *path);
  ASSERT_TRUE(b.computed);
  EXPECT_EQ(b.torque_note, "");
  EXPECT_LE(b.duration, optimum);
  EXPECT_GT(b.duration, optimum - 0.02) << "optimum " << optimum;
}

// Step 1's ranges hold every value of q' and q'' on the segment, also where q' has its
// extremum inside (a cubic's vertex; its ends alone would miss it). Fails without the vertex.
TEST(PathBound, SegmentRangesHoldTheSpeedsBetweenTheEnds) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/swing_gate.xml");
  const auto path = swing_path(scene, 2.0, TrajectoryType::CubicPointToPoint);  // q' peaks at τ = 1
  const SegmentRanges r = segment_ranges(*path, 0.6, 1.3);
  TrajectoryState s;
  double peak = 0;
  for (int k = 0; k <= 1000; ++k) {
    path->evaluate(0.6 + 0.7 * k / 1000, s);
    peak = std::max(peak, s.qd[0]);
    EXPECT_GE(s.qd[0], r.qd_lo[0]);
    EXPECT_LE(s.qd[0], r.qd_hi[0]);
    EXPECT_GE(s.qdd[0], r.qdd_lo[0]);
    EXPECT_LE(s.qdd[0], r.qdd_hi[0]);
  }
  TrajectoryState a, b;
  path->evaluate(0.6, a), path->evaluate(1.3, b);
  ASSERT_GT(peak, std::max(a.qd[0], b.qd[0]) + 1e-3) << "the case is not trivial: the peak is inside";
}

/// The rotating cube's arm freed (30°/s, 60°/s², as tools/bench-time makes it), no cube.
Scene cube_arm() {
  const std::string limits = "effort=\"0.1\" velocity=\"30\" acceleration=\"60\"/>";
  Scene s = edited_scene("scenes/thesis/rotating-cube.xml", {{"effort=\"0.1\"/>", limits}, {"effort=\"0.1\"/>", limits}});
  s.obstacles.clear();
  return s;
}

VerifyResult verify_timed(const Scene& scene, const SampledTrajectory& samples) {
  Scene s = scene;
  s.tasks[0] = task_as_planned(scene.tasks[0], samples);
  s.tasks[0].q_start = samples.states.front().q, s.tasks[0].q_goal = samples.states.back().q;
  s.tasks[0].t_start = samples.t.front(), s.tasks[0].t_goal = samples.t.back();
  return verify_trajectory(s, 0, samples, scene.parameters.precision);
}

// The property: on random bang-bang paths of the cube's arm (torque the binding limit), the
// bound never exceeds the duration of a timing of the path that verify accepts: the path's own
// (slow) timing and its fastest timing (fastest_timing.h, torque at nodes with a 3 % margin; a
// slower retiming of it would only be longer); and it is close (above 0.9 of the fastest). Fails if
// any row or cap is stronger than the limits. Seeded: the same paths every run.
TEST(PathBound, NeverAboveATimingThatVerifyAccepts) {
  const Scene scene = cube_arm();
  const RobotModel& robot = scene.robots[0];
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> q1(-1.4, 1.4), q2(-2.4, 2.4);
  int fast_checked = 0;
  for (int trial = 0; trial < 8; ++trial) {
    BasePointTrajectory bp;
    const int points = 2 + trial % 3;
    for (int k = 0; k < points; ++k) {
      Eigen::VectorXd q(2);
      q << q1(rng), q2(rng);
      bp.points.push_back({q, 8.0 * k});
    }
    const auto path = make_trajectory(TrajectoryType::BangBangPath, bp, robot.dofs);
    PathBoundOptions po;
    po.segments = 1000;
    const PathLimitsBound b = path_limits_lower_bound(scene, 0, *path, po);
    ASSERT_TRUE(b.computed);
    ASSERT_EQ(b.torque_note, "");
    const SampledTrajectory own = sample_trajectory(*path, 0.01);
    if (verify_timed(scene, own).ok) {
      EXPECT_LE(b.duration, path->end_time() - path->start_time()) << "trial " << trial;
    }
    FastestTimingOptions fo;
    fo.nodes = 200;
    const FastestTiming f = fastest_timing(*path, scene, 0, path->start_time(), fo);
    if (!f.found) continue;
    const SampledTrajectory fast = timed_samples(*path, f, 0.005);
    if (!verify_timed(scene, fast).ok) continue;
    ++fast_checked;
    EXPECT_LE(b.duration, f.duration()) << "trial " << trial;
    EXPECT_GT(b.duration, 0.9 * f.duration()) << "trial " << trial;
  }
  EXPECT_GE(fast_checked, 4) << "too few fastest timings verified: the property was hardly tested";
}

// The goal covered by a moving box over a known window: the swing gate's block moved onto the
// arm at 90° (x = 0, y = 0.7 m). It overlaps the arm (z ∈ [−0.05, 0.05] m) while its centre
// z = 0.5·clamp(t − 2, 0, 1) m is below 0.15 m: t < 2.3 s. The test needs the arm's axis inside
// the block by the block's motion in half a step (0.5 m/s · 5 ms), so steps up to about 2.19 s
// are proven: the arrival bound moves from 1.25 s into (2.1, 2.3] s, never past 2.3 s, and from
// 3 s nothing is blocked. Fails if a step not proven is taken as blocked (the bound would run
// on to t_latest and the step at 3 s would move).
TEST(PathBound, GoalCoveredByAMovingBoxOverAKnownWindow) {
  const Scene scene = edited_scene("tests/scenes/swing_gate.xml", {{"x=\"0.494975\" y=\"0.494975\"", "x=\"0\" y=\"0.7\""}});
  const Task& task = scene.tasks[0];
  PathBoundOptions o;
  o.goal_step = 0.01;
  const GoalBlocked g = goal_blocked_until(scene, 0, task.q_goal, 0.0, 1.25, 10.0, o);
  EXPECT_EQ(g.obstacle, 0);
  EXPECT_GT(g.t, 2.1);
  EXPECT_LE(g.t, 2.3 + 1e-12);
  EXPECT_LE(g.blocked_from, 1.25);
  const GoalBlocked later = goal_blocked_until(scene, 0, task.q_goal, 0.0, 3.0, 10.0, o);
  EXPECT_EQ(later.obstacle, -1);
  EXPECT_DOUBLE_EQ(later.t, 3.0);
}

// A block that passes through the resting arm at 10 m/s: z = 10·clamp(t − 2, −1, 1) m overlaps
// the arm only for t in (1.985, 2.015) s. On steps of 0.04 s from 0.02 s the step [1.98, 2.02] has the block
// on the arm's axis at its middle, but the block is gone before its end: only the σ bound's
// widening (10 m/s · 0.02 s = 0.2 m, more than the overlap) keeps it from being claimed. Fails
// without the widening (the arrival would move to 2.02 s, when the goal is free from 2.015 s).
TEST(PathBound, GoalOccupancyCountsTheObstaclesMotionWithinAStep) {
  const Scene scene = edited_scene("tests/scenes/swing_gate.xml", {{"x=\"0.494975\" y=\"0.494975\" z=\"0.5*clamp(t-2, 0, 1)\"",
                                                                     "x=\"0\" y=\"0.7\" z=\"10*clamp(t-2, -1, 1)\""},
                                                                    {"translational=\"0.5\"", "translational=\"10\""}});
  PathBoundOptions o;
  o.goal_step = 0.04;
  const GoalBlocked g = goal_blocked_until(scene, 0, scene.tasks[0].q_goal, 0.02, 1.99, 10.0, o);  // steps from 0.02 s
  EXPECT_LE(g.t, 2.015);
  EXPECT_EQ(g.obstacle, -1);
}

}  // namespace
}  // namespace tvplan
