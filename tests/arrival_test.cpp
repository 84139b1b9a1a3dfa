// Goal time windows, moving goals and via points (arrival/arrival.h, issue 17).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "arrival/arrival.h"
#include "io/io.h"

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
  EXPECT_GT(arrival, 4.5);  // the analysis in the scene's comment: no arrival before about 4.6 s
}

}  // namespace
}  // namespace tvplan
