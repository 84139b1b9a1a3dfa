// Global exploration where the local search stalls (planner/explore.h, issue 21 item 1).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "collision/collision.h"
#include "io/io.h"
#include "kinematics/kinematics.h"
#include "planner/solve.h"

namespace tvplan {
namespace {

Scene cup_trap() { return load_scene(std::string(TVPLAN_SOURCE_DIR) + "/tests/scenes/cup_trap.xml"); }

Solution solve_cup(const Scene& scene, bool explore, int threads = 1) {
  SolveOptions o;
  o.parameters = scene.parameters;
  o.search.explore_on_stall = explore;
  o.threads = threads;
  o.sample_dt = 0.01;
  return solve(PlanningProblem{&scene, 0, {}}, o);
}

/// Dense independent re-check of a disk that only translates: FCL's distance between the robot
/// and the obstacles (minimum_distance, not the rating's safety-distance test) changes by at
/// most the disk's speed, which the joint limits bound by √2 m/s (1 m/s per axis). An interval
/// [ta, tb] whose end distances da, db satisfy da + db > √2·(tb − ta) is free; otherwise it is
/// halved, down to 1 µs. Returns false at the first time found in contact.
bool free_between(const Scene& scene, const Trajectory& trajectory, double ta, double tb, double da, double db,
                  const std::function<double(double)>& distance) {
  const double kMaxSpeed = std::sqrt(2.0);
  if (da <= 0 || db <= 0) return false;
  if (da + db > kMaxSpeed * (tb - ta)) return true;
  if (tb - ta < 1e-6) return false;
  const double tm = (ta + tb) / 2, dm = distance(tm);
  return free_between(scene, trajectory, ta, tm, da, dm, distance) &&
         free_between(scene, trajectory, tm, tb, dm, db, distance);
}

bool densely_free(const Scene& scene, const Trajectory& trajectory) {
  const RobotModel& robot = scene.robots[0];
  const CollisionWorld world = make_collision_world(scene, 0);
  CollisionData data = make_collision_data(world);
  KinematicsData kin = make_kinematics_data(robot);
  TrajectoryState state;
  auto distance = [&](double t) {
    trajectory.evaluate(t, state);
    forward_kinematics(robot, state.q, kin);
    place_bodies(world, data, kin.X_WL, t);
    return minimum_distance(world, data);
  };
  const double t0 = trajectory.start_time(), t1 = trajectory.end_time();
  const int n = 2000;
  double ta = t0, da = distance(t0);
  for (int i = 1; i <= n; ++i) {
    const double tb = t0 + (t1 - t0) * i / n, db = distance(tb);
    if (!free_between(scene, trajectory, ta, tb, da, db, distance)) return false;
    ta = tb;
    da = db;
  }
  return true;
}

// The local search alone stalls in the cup (moves, adds, deletes and the restart in the other
// order; no random moves); the exploration's detour is refined into a trajectory that solve()
// verifies and that a dense re-check with FCL distances confirms.
TEST(Explore, LeadsTheSearchOutOfADeadEnd) {
  const Scene scene = cup_trap();
  const Solution local = solve_cup(scene, false);
  EXPECT_FALSE(local.solved());
  EXPECT_EQ(local.plan.status, PlanStatus::NotSolved);
  EXPECT_EQ(local.plan.statistics.explorations, 0);

  const Solution s = solve_cup(scene, true);
  ASSERT_TRUE(s.solved()) << status_text(s);
  EXPECT_GE(s.plan.statistics.explorations_found, 1);
  EXPECT_GT(s.plan.statistics.exploration_edges, 0);
  // The trajectory leaves the cup through its opening (x < −0.7 m would clear it; the disk's
  // centre must at least pass the side walls' end at x = −0.7 + 0.2): a detour, not a way
  // through a wall.
  double x_min = 0;
  for (const TrajectoryState& st : s.samples.states) x_min = std::min(x_min, st.q[0]);
  EXPECT_LT(x_min, -0.5);
  for (const TrajectoryState& st : s.samples.states) {
    EXPECT_LE(std::abs(st.qd[0]), 1 + 1e-9);
    EXPECT_LE(std::abs(st.qd[1]), 1 + 1e-9);
  }
  ASSERT_TRUE(s.plan.trajectory);
  EXPECT_TRUE(densely_free(scene, *s.plan.trajectory));
}

// Issue 21: an exploration that does not reach the goal (here: 8 edges, too few to leave the
// cup) proposes base points — its forward branch nearest the goal, then the goal — and the
// search goes on from them: more iterations than the search alone, and whatever it returns is
// what verify accepts or the planner did not call solved. Fails if a tree that does not join
// ends the plan, as before (the search would not iterate after it).
TEST(Explore, ATreeThatDoesNotJoinProposesBasePointsTheSearchRefines) {
  const Scene scene = cup_trap();
  const Solution local = solve_cup(scene, false);
  SolveOptions o;
  o.parameters = scene.parameters;
  o.search.explore_edges = 8;
  o.threads = 1;
  o.sample_dt = 0.01;
  const Solution s = solve(PlanningProblem{&scene, 0, {}}, o);
  EXPECT_EQ(s.plan.statistics.explorations_found, 0);
  EXPECT_GE(s.plan.statistics.explorations_proposed, 1);
  EXPECT_GT(s.plan.statistics.iterations, local.plan.statistics.iterations);
  if (s.plan.status == PlanStatus::Solved) {
    EXPECT_TRUE(s.verified && s.verification.ok);
  }
}

// Same seed: the same base points bit for bit, whatever the number of planning threads (the
// exploration rates its edges in batches whose results come back in input order).
TEST(Explore, SameSeedAndAnyThreadsGiveTheSameBasePoints) {
  const Scene scene = cup_trap();
  const Solution a = solve_cup(scene, true, 1);
  const Solution b = solve_cup(scene, true, 1);
  const Solution c = solve_cup(scene, true, 2);
  ASSERT_GE(a.plan.statistics.explorations, 1);
  for (const Solution* other : {&b, &c}) {
    EXPECT_EQ(other->plan.status, a.plan.status);
    EXPECT_EQ(other->plan.statistics.exploration_edges, a.plan.statistics.exploration_edges);
    ASSERT_EQ(other->plan.base_points.points.size(), a.plan.base_points.points.size());
    for (size_t k = 0; k < a.plan.base_points.points.size(); ++k) {
      EXPECT_EQ(other->plan.base_points.points[k].t, a.plan.base_points.points[k].t);
      EXPECT_EQ(other->plan.base_points.points[k].q, a.plan.base_points.points[k].q);
    }
  }
}

}  // namespace
}  // namespace tvplan
