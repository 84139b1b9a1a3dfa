// An earlier arrival from a later one (arrival/retime_repair.h, issue 17).
#include <gtest/gtest.h>

#include <string>

#include "arrival/retime_repair.h"
#include "io/io.h"
#include "planner/solve.h"

namespace tvplan {
namespace {

Scene demo() { return load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/demo.xml"); }

// The demo's solved base points with an inner point pushed into the cube's way (its shoulder
// 0.5 rad back; `tvplan rate` rates the pushed trajectory 0.056, collision only): the repair must bring every section's ratings
// back to zero, keep the start and the goal, and lower the rating it starts from; a solved
// trajectory must come back unchanged after one rating. Fails if a move is rated on the wrong
// trajectory, if the halving never reaches a step that undoes the push, or if it keeps a worse one.
TEST(RetimeRepair, RepairsAPushedBasePointAndKeepsAFreeTrajectory) {
  const Scene scene = demo();
  SolveOptions o;
  o.parameters = scene.parameters;
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, o);
  ASSERT_TRUE(s.solved());
  const BasePointTrajectory& solved = s.plan.base_points;
  ASSERT_GE(solved.points.size(), 3u);

  const RetimeRepair same = repair_retimed(scene, 0, scene.parameters, solved);
  EXPECT_TRUE(same.free());
  EXPECT_EQ(same.ratings, 1);

  BasePointTrajectory pushed = solved;
  pushed.points[1].q[0] -= 0.5;
  RetimeRepairOptions ro;
  ro.max_ratings = 400;
  const RetimeRepair r = repair_retimed(scene, 0, scene.parameters, pushed, ro);
  ASSERT_GT(r.rating_before, 0) << "the push must break the trajectory for the test to mean anything";
  EXPECT_TRUE(r.free()) << r.rating << " after " << r.ratings << " ratings";
  EXPECT_LE(r.ratings, ro.max_ratings);
  ASSERT_EQ(r.candidate.points.size(), pushed.points.size());
  EXPECT_EQ(r.candidate.points.front().q, pushed.points.front().q);
  EXPECT_EQ(r.candidate.points.back().q, pushed.points.back().q);
  EXPECT_EQ(r.candidate.points.back().t, pushed.points.back().t);

  // What the repair calls free, the planner validates from there without a move.
  SolveOptions from = o;
  from.search.initial = r.candidate;
  const Solution v = solve(PlanningProblem{&scene, 0, {}}, from);
  EXPECT_TRUE(v.solved());
}

}  // namespace
}  // namespace tvplan
