// solve(): one call from a task to a verified trajectory (planner/solve.h).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "io/io.h"
#include "planner/solve.h"

namespace tvplan {
namespace {

Scene demo_scene() { return load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/demo.xml"); }

SolveOptions options_of(const Scene& scene) {
  SolveOptions o;
  o.parameters = scene.parameters;
  o.sample_dt = 0.02;
  return o;
}

// The whole pipeline: a solution comes back planned, sampled with efforts and verified.
// Fails if solve() skips the samples, the efforts or the independent re-check.
TEST(Solve, DemoIsSolvedSampledAndVerified) {
  const Scene scene = demo_scene();
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, options_of(scene));
  ASSERT_EQ(s.plan.status, PlanStatus::Solved);
  EXPECT_TRUE(s.verified);
  EXPECT_TRUE(s.verification.ok);
  EXPECT_TRUE(s.solved());
  EXPECT_EQ(status_text(s), "solved");
  ASSERT_GT(s.samples.t.size(), 2u);
  ASSERT_EQ(s.samples.effort.size(), s.samples.t.size());
  EXPECT_EQ(s.samples.effort.front().size(), scene.robots[0].num_joints());
  EXPECT_EQ(s.verification.samples, static_cast<long long>(s.samples.t.size()));
  EXPECT_GT(s.rating.collision_tests, 0);
}

// One source of truth for the parameters: the raters take the precision from
// SolveOptions::parameters, never from Scene::parameters. Changing the scene's copy changes
// nothing; changing the options' changes the number of collision tests. Fails if a rater (or
// the verification) reads scene.parameters.
TEST(Solve, RatersTakeThePrecisionFromTheOptionsOnly) {
  Scene scene = demo_scene();
  const SolveOptions options = options_of(scene);
  const Solution reference = solve(PlanningProblem{&scene, 0, {}}, options);

  scene.parameters.precision *= 4;
  const Solution scene_changed = solve(PlanningProblem{&scene, 0, {}}, options);
  EXPECT_EQ(scene_changed.rating.collision_tests, reference.rating.collision_tests);
  EXPECT_EQ(scene_changed.verification.intervals_checked, reference.verification.intervals_checked);
  EXPECT_EQ(scene_changed.plan.base_points.points.size(), reference.plan.base_points.points.size());

  SolveOptions finer = options;
  finer.parameters.precision /= 4;
  const Solution options_changed = solve(PlanningProblem{&scene, 0, {}}, finer);
  EXPECT_NE(options_changed.rating.collision_tests, reference.rating.collision_tests);
}

// Threads change the wall time, not the answer.
TEST(Solve, ThreadsGiveTheSameSolution) {
  const Scene scene = demo_scene();
  SolveOptions one = options_of(scene), two = options_of(scene);
  two.threads = 2;
  const Solution a = solve(PlanningProblem{&scene, 0, {}}, one);
  const Solution b = solve(PlanningProblem{&scene, 0, {}}, two);
  EXPECT_EQ(b.threads, 2);
  ASSERT_EQ(a.plan.base_points.points.size(), b.plan.base_points.points.size());
  for (size_t i = 0; i < a.plan.base_points.points.size(); ++i) {
    EXPECT_EQ(a.plan.base_points.points[i].t, b.plan.base_points.points[i].t);
    EXPECT_EQ(a.plan.base_points.points[i].q, b.plan.base_points.points[i].q);
  }
}

// The example of planner.h's header, as written there (output to a string instead of stdout).
// Fails to compile or fails if the documented call stops working.
TEST(Solve, TheHeaderExampleWorks) {
  std::ostringstream out, err;
  Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/demo.xml");
  PlanningProblem problem{&scene, /*task=*/0, /*moving_bodies=*/{}};
  SolveOptions options;
  options.parameters = scene.parameters;
  options.threads = 2;
  options.search.termination = TerminationCondition::after(10.0);
  Solution s = solve(problem, options);
  if (s.solved()) write_trajectory_csv(out, scene.robots[0], s.samples);
  else err << status_text(s) << " " << s.plan.message << "\n";
  EXPECT_EQ(err.str(), "");
  EXPECT_EQ(out.str().rfind("t,", 0), 0u) << out.str().substr(0, 80);
}

// Misuse is an InputError, not a crash: a task index out of range, a missing scene.
TEST(Solve, BadProblemsRaiseInputError) {
  const Scene scene = demo_scene();
  EXPECT_THROW(solve(PlanningProblem{&scene, 7, {}}, options_of(scene)), InputError);
  EXPECT_THROW(solve(PlanningProblem{nullptr, 0, {}}, options_of(scene)), InputError);
  SolveOptions bad = options_of(scene);
  bad.parameters.epsilon = -1;
  EXPECT_THROW(solve(PlanningProblem{&scene, 0, {}}, bad), InputError);
}

}  // namespace
}  // namespace tvplan
