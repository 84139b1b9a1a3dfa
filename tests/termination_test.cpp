// The termination condition inside the work that can take long: a rating (collision bisection,
// torque samples), solve()'s re-check and the pictures (issue 20: runs with p = 1e-12 hung).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include "collision/collision.h"
#include "io/io.h"
#include "planner/solve.h"
#include "rating/collision_rating.h"
#include "rating/torque_rating.h"
#include "render/render.h"
#include "termination/termination.h"

namespace tvplan {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Scene puma_simple() { return load_scene(TVPLAN_SOURCE_DIR "/scenes/thesis/puma-simple.xml"); }

/// The straight start-to-goal trajectory of the scene's task 0.
std::unique_ptr<Trajectory> straight(const Scene& scene) {
  const Task& task = scene.tasks[0];
  BasePointTrajectory bp;
  bp.points = {{task.q_start, task.t_start}, {task.q_goal, task.t_goal}};
  return make_trajectory(scene.parameters.trajectory_type, bp, scene.robots[0].dofs);
}

// Fails if the collision rating does not ask RatingBound::termination: p = 1e-12 bisects to
// 2⁴⁰ intervals, so without it the call does not return for hours.
TEST(Termination, ACollisionRatingStopsAndComesBackExceeded) {
  const Scene scene = puma_simple();
  const CollisionWorld world = make_collision_world(scene, 0);
  CollisionRatingData data = make_collision_rating_data(world);
  const auto trajectory = straight(scene);
  const TerminationCondition stop = TerminationCondition::after(0.2);
  RatingBound bound;
  bound.termination = &stop;
  const auto t0 = Clock::now();
  const CollisionRatingResult r = rate_collision(world, data, *trajectory, 0, 1e-12, SafetyDistances::Exact, bound);
  EXPECT_TRUE(r.exceeded);
  EXPECT_LT(seconds_since(t0), 0.2 + 0.3);
}

// Fails if the torque rating's bisection does not ask its termination condition.
TEST(Termination, ATorqueRatingStopsAndIsMarkedCut) {
  const Scene scene = puma_simple();
  TorqueRatingData data = make_torque_rating_data(scene.robots[0]);
  const auto trajectory = straight(scene);
  const TerminationCondition stop = TerminationCondition::after(0.2);
  const auto t0 = Clock::now();
  const TorqueRating r = rate_torque(scene.robots[0], data, *trajectory, 0, 1e-12, scene.gravity, &stop);
  EXPECT_TRUE(r.cut);
  EXPECT_LT(seconds_since(t0), 0.2 + 0.3);
  // Without a condition the rating is the plain one (and not cut).
  const TorqueRating full = rate_torque(scene.robots[0], data, *trajectory, 0, 0.01, scene.gravity);
  EXPECT_FALSE(full.cut);
}

// Fails if solve() does not pass the time limit into the ratings or runs the re-check after
// the limit: the search's first rating alone would take hours at p = 1e-12.
TEST(Termination, TheTimeLimitStopsARatingThatWouldTakeHours) {
  const Scene scene = puma_simple();
  SolveOptions options;
  options.parameters = scene.parameters;
  options.parameters.precision = 1e-12;  // set in code: the scene reader would refuse it
  options.parameters.time_limit = 1;
  const auto t0 = Clock::now();
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, options);
  EXPECT_LT(seconds_since(t0), 1 + 0.5);
  EXPECT_EQ(s.plan.status, PlanStatus::TimeLimit);
  EXPECT_TRUE(s.verification_skipped);
  EXPECT_FALSE(s.solved());
  EXPECT_EQ(status_text(s), "time limit (not verified)");
}

// Fails if a set flag (a signal) does not stop solve() at once, samples included.
TEST(Termination, ASetFlagSkipsTheSamplesToo) {
  const Scene scene = puma_simple();
  SolveOptions options;
  options.parameters = scene.parameters;
  options.search.termination.terminate();
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, options);
  EXPECT_EQ(s.plan.status, PlanStatus::TimeLimit);
  EXPECT_TRUE(s.samples.t.empty());
}

// Fails if solve() accepts a sample spacing that gives more than kMaxSolutionSamples samples.
TEST(Termination, TooManySamplesAreRefusedBeforePlanning) {
  const Scene scene = puma_simple();
  SolveOptions options;
  options.parameters = scene.parameters;
  options.sample_dt = 1e-9;
  EXPECT_THROW(solve(PlanningProblem{&scene, 0, {}}, options), InputError);
}

// Fails if the pictures do not ask their termination condition: an expired one must throw
// Terminated before any frame or cell, and write nothing.
TEST(Termination, PicturesStopAndWriteNothing) {
  const Scene scene = puma_simple();
  SolveOptions options;
  options.parameters = scene.parameters;
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, options);
  ASSERT_FALSE(s.samples.t.empty());
  const TerminationCondition expired = TerminationCondition::after(0);
  const std::filesystem::path png = std::filesystem::temp_directory_path() / "tvplan-termination-test.png";
  std::filesystem::remove(png);
  StripOptions strip;
  strip.termination = &expired;
  EXPECT_THROW(render_scene_strip(scene, scene.robots[0], s.samples, strip, png.string()), Terminated);
  CspaceOptions cspace;
  cspace.kind = CspaceOptions::Kind::TimeJoint;
  cspace.termination = &expired;
  const ConfigurationRating zero = [](const Eigen::VectorXd&, double) { return 0.0; };
  EXPECT_THROW(render_cspace(scene.robots[0], s.samples, nullptr, zero, cspace, png.string()), Terminated);
  EXPECT_FALSE(std::filesystem::exists(png));
}

}  // namespace
}  // namespace tvplan
