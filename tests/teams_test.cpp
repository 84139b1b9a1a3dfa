// Teams of robots (seed 001): prioritised planning, the team's verification, the priority
// constraints and search, and `tvplan` on team scenes (outputs, determinism, bad input).
#include <cairo.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "check/check.h"
#include "collision/collision.h"
#include "io/io.h"
#include "kinematics/kinematics.h"
#include "render/render.h"
#include "teams/teams.h"
#include "test_files.h"

namespace fs = std::filesystem;
using namespace tvplan;

namespace {

std::string source_path(const std::string& rel) { return std::string(TVPLAN_SOURCE_DIR) + "/" + rel; }

struct Exec {
  int status = -1;
  std::string output;  ///< stdout and stderr together
};
Exec run(const std::string& args) {
  Exec r;
  FILE* p = popen((std::string(TVPLAN_BINARY) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

fs::path out_dir() { return tvplan::test::fresh_test_dir("tvplan-teams-test"); }
using tvplan::test::slurp;

/// Options for the tests: the scene's parameters, no restarts, and a time limit [s]: short (1 s)
/// only where a plan cannot succeed (the robot blocked in Fig. 1's wrong order); elsewhere one
/// that the sanitizer build (several times slower) stays well within.
TeamOptions quick(const Scene& scene, TeamRule rule, double time_limit = 60) {
  TeamOptions o;
  o.rule = rule;
  o.solve.parameters = scene.parameters;
  o.solve.parameters.time_limit = time_limit;
  o.solve.search.max_restarts = 0;
  return o;
}

/// quick() with a budget of iterations per plan instead of a short wall-clock limit: the same
/// plans on any machine and build (a 1 s limit failed the solvable orders under ASan).
TeamOptions quick_iterations(const Scene& scene, TeamRule rule, int iterations = 30) {
  TeamOptions o = quick(scene, rule);
  o.solve.search.max_iterations = iterations;
  return o;
}

TeamProblem whole_team(const Scene& scene) { return TeamProblem{&scene, {0, 1}}; }

/// q of a sampled trajectory at the sample nearest t.
Eigen::VectorXd q_at(const SampledTrajectory& s, double t) {
  size_t best = 0;
  for (size_t i = 0; i < s.t.size(); ++i)
    if (std::abs(s.t[i] - t) < std::abs(s.t[best] - t)) best = i;
  return s.states[best].q;
}

/// The team's verification of the members planned independently (each alone among the
/// obstacles), which must both be solved.
TeamVerification independent_pair(const Scene& scene, const TeamOptions& options, PlanCache& cache) {
  const auto independent = plan_independently(whole_team(scene), options, cache);
  EXPECT_TRUE(independent[0]->solved() && independent[1]->solved());
  tvplan::VerifyOptions verify;
  verify.precision = scene.parameters.precision;
  return verify_team(scene, {0, 1}, {&independent[0]->samples, &independent[1]->samples}, verify);
}

}  // namespace

// Fails if team planning ignores the robot planned first (b would drive through a), or if the
// team's verification does not test one robot against the other (the independent pair, which
// meets at the centre at t = 5 s, would pass).
TEST(Teams, PlanningSeparatesRobotsWhoseIndependentTrajectoriesCollide) {
  const Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  const TeamOptions options = quick(scene, TeamRule::Revised);
  PlanCache cache;
  const TeamVerification alone = independent_pair(scene, options, cache);
  EXPECT_FALSE(alone.ok);
  ASSERT_GE(alone.first_member, 0);
  EXPECT_EQ(alone.first.kind, Violation::Kind::Collision);
  EXPECT_NE(alone.first.message.find("b.disk"), std::string::npos) << alone.first.message;

  const TeamSolution team = plan_team(whole_team(scene), {0, 1}, options, cache);
  EXPECT_TRUE(team.solved()) << (team.verification.first_member >= 0 ? team.verification.first.message : "");
}

// Fails if the robot of lower priority does not wait: when a is at the centre of the crossing,
// b must still be outside it (more than one disk diameter from the centre).
TEST(Teams, TheRobotOfLowerPriorityWaitsForTheOther) {
  const Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  PlanCache cache;
  const TeamSolution team = plan_team(whole_team(scene), {0, 1}, quick(scene, TeamRule::Seed001), cache);
  ASSERT_TRUE(team.solved());
  const SampledTrajectory& a = team.plans[0].solution->samples;
  const SampledTrajectory& b = team.plans[1].solution->samples;
  size_t centre = 0;
  for (size_t i = 0; i < a.t.size(); ++i)
    if (std::abs(a.states[i].q[0]) < std::abs(a.states[centre].q[0])) centre = i;
  EXPECT_GT(q_at(b, a.t[centre]).norm(), 0.5) << "t = " << a.t[centre];
  // Planned alone (seed 001's rule: a is planned as if b did not exist), a is b's obstacle only.
  EXPECT_EQ(cache.plans_made(), 2);
}

// Fails if a goal that a robot planned earlier passes after the goal time is not refused at once
// (goal_blocked_after_arrival, team_plan.cpp): b must arrive at the crossing's centre at 4 s and
// rest there, a (planned first, goal time 10 s) crosses the centre later. b's plan alone sees
// a only until 4 s, so without the check it is "solved" and only the team's verification fails.
TEST(Teams, AGoalARobotOfHigherPriorityPassesLaterIsRefusedWithoutASearch) {
  Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  scene.tasks[1].q_goal = Eigen::Vector2d(0, 0);
  scene.tasks[1].t_goal = 4;
  PlanCache cache;
  const TeamSolution team = plan_team(whole_team(scene), {0, 1}, quick(scene, TeamRule::Seed001), cache);
  EXPECT_FALSE(team.solved());
  ASSERT_TRUE(team.plans[1].solution);
  const PlanResult& b = team.plans[1].solution->plan;
  EXPECT_EQ(b.status, PlanStatus::InvalidGoal);
  EXPECT_NE(b.message.find("after the goal time"), std::string::npos) << b.message;
  EXPECT_NE(b.message.find("a.disk"), std::string::npos) << b.message;
  EXPECT_EQ(b.statistics.iterations, 0);
}

// Fails if a start that a robot planned earlier drives through before the start time is not
// refused at once (start_blocked_before_start, team_plan.cpp): b rests at the crossing's centre
// until its start time 7 s, a (planned first, from 0 s to 10 s) crosses the centre at about 5 s.
// b's plan begins at 7 s and cannot see it; no plan of b can repair it. The failed order must
// also name a as the member that blocked b (TeamSolution::blocked_by).
TEST(Teams, AStartARobotOfHigherPriorityPassesEarlierIsRefusedWithoutASearch) {
  Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  scene.tasks[1].q_start = Eigen::Vector2d(0, 0);
  scene.tasks[1].t_start = 7;
  scene.tasks[1].t_goal = 12;
  PlanCache cache;
  const TeamSolution team = plan_team(whole_team(scene), {0, 1}, quick(scene, TeamRule::Seed001), cache);
  EXPECT_FALSE(team.solved());
  ASSERT_TRUE(team.plans[1].solution);
  const PlanResult& b = team.plans[1].solution->plan;
  EXPECT_EQ(b.status, PlanStatus::InvalidStart);
  EXPECT_NE(b.message.find("before the start time"), std::string::npos) << b.message;
  EXPECT_NE(b.message.find("a.disk"), std::string::npos) << b.message;
  EXPECT_NE(b.message.find("t = "), std::string::npos) << b.message;
  EXPECT_EQ(b.statistics.iterations, 0);
  EXPECT_EQ(team.failed_member, 1);
  EXPECT_EQ(team.blocked_by, 0);
  EXPECT_LT(team.blocked_at, 7);
}

// Fails if a member seed 001's A* finds no way for is still searched by the base-point planner
// (TeamOptions::refuse_without_space_time_path): in Fig. 1's wrong order r3 sits in the hallway
// r1 must pass; among r3's body the space-time A* exhausts its grid, so r1 is not solved without
// a search (0 iterations), and with the rule off the planner searches (and fails too).
TEST(Teams, AMemberTheSpaceTimeSearchFindsNoWayForIsNotSearched) {
  const Scene scene = load_scene(source_path("scenes/teams/dead-end.xml"));
  TeamOptions options = quick_iterations(scene, TeamRule::Seed001);
  options.initial = InitialTrajectory::SpaceTimePath;
  PlanCache cache;
  const TeamSolution refused = plan_team(whole_team(scene), {0, 1}, options, cache);
  ASSERT_TRUE(refused.plans[1].solution);
  const Solution& r1 = *refused.plans[1].solution;
  EXPECT_FALSE(r1.solved());
  EXPECT_EQ(r1.plan.statistics.iterations, 0);
  EXPECT_EQ(r1.space_time_path.outcome, SpaceTimeOutcome::Exhausted);
  EXPECT_NE(r1.plan.message.find("configuration time-space"), std::string::npos) << r1.plan.message;
  EXPECT_EQ(refused.blocked_by, 0);  // r3 in the way of r1's static path
  options.refuse_without_space_time_path = false;
  PlanCache again;
  const TeamSolution searched = plan_team(whole_team(scene), {0, 1}, options, again);
  EXPECT_FALSE(searched.solved());
  EXPECT_GT(searched.plans[1].solution->plan.statistics.iterations, 0);
  // In the right order the A* finds r1's way and the team is solved.
  options.refuse_without_space_time_path = true;
  EXPECT_TRUE(plan_team(whole_team(scene), {1, 0}, options, again).solved());
}

// Fails if a one-order strategy lets the A*'s grid refuse a member without a search: with no
// other order to move on to, the verdict (a heuristic) would end the run. Fig. 1's wrong order,
// as in the test above: the fixed order searches r1 (iterations > 0), a search over orders may
// refuse it.
TEST(Teams, AOneOrderStrategySearchesAMemberTheSpaceTimeSearchFindsNoWayFor) {
  const Scene scene = load_scene(source_path("scenes/teams/dead-end.xml"));
  TeamOptions options = quick_iterations(scene, TeamRule::Seed001);
  options.initial = InitialTrajectory::SpaceTimePath;
  PrioritySearchOptions search;
  search.strategy = PrioritySearch::Fixed;
  search.initial_order = {0, 1};
  PlanCache cache;
  const PrioritySearchResult r = search_priorities(whole_team(scene), search, options, cache);
  ASSERT_TRUE(r.best.plans[1].solution);
  const Solution& r1 = *r.best.plans[1].solution;
  EXPECT_GT(r1.plan.statistics.iterations, 0);
  EXPECT_EQ(r1.plan.message.find("configuration time-space"), std::string::npos) << r1.plan.message;
  EXPECT_EQ(r1.space_time_path.outcome, SpaceTimeOutcome::Exhausted);  // the A* ran and found no way
}

// Fails if a search over orders that solved no order ends on the A*'s verdict alone: its best
// order must be planned once more with the refused member searched. Dead end, the A* start for
// every member, one constraint putting r3 before r1 (the wrong order, Fig. 1) and a budget of one
// order: r1 is refused in it (AMemberWhoseStaticPathIsBlockedStartsFromTheSpaceTimePath), and then
// searched.
TEST(Teams, ASearchOverOrdersThatSolvedNoneSearchesTheRefusedMemberOfItsBestOrder) {
  const Scene scene = load_scene(source_path("scenes/teams/dead-end.xml"));
  TeamOptions options = quick_iterations(scene, TeamRule::Seed001);
  options.initial = InitialTrajectory::SpaceTimePath;
  ASSERT_TRUE(options.refuse_without_space_time_path);  // the default
  PrioritySearchOptions search;
  search.strategy = PrioritySearch::ConstrainedRandomized;
  search.max_tries = 1, search.max_flips = 0;
  search.constraints = std::vector<PriorityConstraint>{PriorityConstraint{0, 1}};
  PlanCache cache;
  const PrioritySearchResult r = search_priorities(whole_team(scene), search, options, cache);
  EXPECT_EQ(r.best.order, (std::vector<int>{0, 1}));
  EXPECT_TRUE(r.replanned_without_refusal);
  ASSERT_TRUE(r.best.plans[1].solution);
  const Solution& r1 = *r.best.plans[1].solution;
  EXPECT_EQ(r1.space_time_path.outcome, SpaceTimeOutcome::Exhausted);  // the A* found no way
  EXPECT_GT(r1.plan.statistics.iterations, 0);                          // and r1 was searched
}

// Fails if a member whose static path meets a robot planned before it does not start from seed
// 001's space-time A* path (TeamOptions::space_time_where_blocked; session 20: such members were
// the teams' tail plans, 6-20 s at the iteration budget), or if a member with nothing in its way
// runs the A* at all. Fig. 1's right order: r1 is planned first (nothing moves: static path);
// r3's static path runs into r1 on its way out of the dead end, so r3 starts from the A*'s path
// and the team is solved; in the wrong order r1 is refused without a search (the A* finds no way
// past r3); with the option off r3 starts from the static path (no A*).
TEST(Teams, AMemberWhoseStaticPathIsBlockedStartsFromTheSpaceTimePath) {
  const Scene scene = load_scene(source_path("scenes/teams/dead-end.xml"));
  TeamOptions options = quick_iterations(scene, TeamRule::Seed001);
  ASSERT_EQ(options.initial, InitialTrajectory::StaticPath);
  ASSERT_TRUE(options.space_time_where_blocked);  // the default
  PlanCache cache;
  const TeamSolution team = plan_team(whole_team(scene), {1, 0}, options, cache);
  EXPECT_TRUE(team.solved());
  ASSERT_TRUE(team.plans[0].solution && team.plans[1].solution);
  EXPECT_EQ(team.plans[1].solution->space_time_path.outcome, SpaceTimeOutcome::NotRun);  // planned first
  const Solution& r3 = *team.plans[0].solution;
  EXPECT_EQ(r3.space_time_path.outcome, SpaceTimeOutcome::Found);
  EXPECT_GT(r3.space_time_path.base_points, 0);
  // Fig. 1's wrong order: r1's static path runs into r3, among whose body the A* exhausts its
  // grid: r1 is refused without a search (refuse_without_space_time_path, the default).
  const TeamSolution wrong = plan_team(whole_team(scene), {0, 1}, options, cache);
  ASSERT_TRUE(wrong.plans[1].solution);
  EXPECT_FALSE(wrong.plans[1].solution->solved());
  EXPECT_EQ(wrong.plans[1].solution->space_time_path.outcome, SpaceTimeOutcome::Exhausted);
  EXPECT_EQ(wrong.plans[1].solution->plan.statistics.iterations, 0);
  options.space_time_where_blocked = false;
  PlanCache off;
  const TeamSolution static_only = plan_team(whole_team(scene), {1, 0}, options, off);
  ASSERT_TRUE(static_only.plans[0].solution);
  EXPECT_EQ(static_only.plans[0].solution->space_time_path.outcome, SpaceTimeOutcome::NotRun);
}

// Fails if the same order planned again is planned anew instead of taken from the cache.
TEST(Teams, APlanNeededAgainIsReused) {
  const Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  PlanCache cache;
  const TeamOptions options = quick(scene, TeamRule::Seed001);
  plan_team(whole_team(scene), {1, 0}, options, cache);
  const TeamSolution again = plan_team(whole_team(scene), {1, 0}, options, cache);
  EXPECT_EQ(cache.plans_made(), 2);
  EXPECT_EQ(cache.plans_reused(), 2);
  EXPECT_TRUE(again.plans[0].reused && again.plans[1].reused);
}

// Seed 001, Fig. 1: with r3 first r1 cannot pass; with r1 first r3 waits in its corridor. Fails if
// the constraint p_r1 > p_r3 (r3's goal on r1's trajectory) is not found, or if the searches do
// not reach the solvable order.
TEST(Teams, TheSearchFindsTheOnlySolvableOrderOfFigure1) {
  const Scene scene = load_scene(source_path("scenes/teams/dead-end.xml"));
  const TeamOptions options = quick_iterations(scene, TeamRule::Seed001);
  PlanCache cache;
  PrioritySearchOptions search;
  search.conflict_distance = 0.2;
  search.initial_order = {0, 1};  // the file's: r3 first
  EXPECT_FALSE(search_priorities(whole_team(scene), search, options, cache).found);

  search.strategy = PrioritySearch::ConstrainedSingle;
  const PrioritySearchResult constrained = search_priorities(whole_team(scene), search, options, cache);
  EXPECT_TRUE(constrained.found);
  EXPECT_EQ(constrained.iterations, 1);
  EXPECT_EQ(constrained.best.order, (std::vector<int>{1, 0}));
  EXPECT_NE(std::find(constrained.constraints.begin(), constrained.constraints.end(), PriorityConstraint{1, 0}),
            constrained.constraints.end());

  search.strategy = PrioritySearch::Randomized;
  search.seed = 3;
  const PrioritySearchResult randomized = search_priorities(whole_team(scene), search, options, cache);
  EXPECT_TRUE(randomized.found);
  EXPECT_EQ(randomized.best.order, (std::vector<int>{1, 0}));
}

// Fails without the constrained search's fallback (search_priorities: a deviation from section
// 4.2): given no constraints, R1 holds both robots in member order, r3 first, Fig. 1's unsolvable
// order, and section 4.2's search would try that order only; the rest of Table 1's budget on the
// unconstrained search must reach r1 first, within the randomized search's maxTries·(1 + maxFlips).
TEST(Teams, TheConstrainedSearchGoesOnWhenItsConstraintsMissTheConflict) {
  const Scene scene = load_scene(source_path("scenes/teams/dead-end.xml"));
  const TeamOptions options = quick_iterations(scene, TeamRule::Seed001);
  PlanCache cache;
  PrioritySearchOptions search;
  search.strategy = PrioritySearch::ConstrainedRandomized;
  search.constraints = std::vector<PriorityConstraint>{};
  search.seed = 3;
  const PrioritySearchResult r = search_priorities(whole_team(scene), search, options, cache);
  EXPECT_EQ(r.split.r1, (std::vector<int>{0, 1}));
  EXPECT_TRUE(r.split.r2.empty());
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.best.order, (std::vector<int>{1, 0}));
  EXPECT_GE(r.iterations, 2);
  EXPECT_LE(r.iterations, search.max_tries * (1 + search.max_flips));
  search.constraints = std::vector<PriorityConstraint>{{0, 2}};
  EXPECT_THROW(search_priorities(whole_team(scene), search, options, cache), InputError);
}

namespace {
/// Fig. 1's dead end with a third robot r9 outside the hallway, in nobody's way.
Scene dead_end_with_r9() {
  Scene scene = load_scene(source_path("scenes/teams/dead-end.xml"));
  RobotModel r9 = scene.robots[1];
  r9.name = "r9";
  scene.robots.push_back(r9);
  Task t = scene.tasks[1];
  t.name = "aside";
  t.robot = 2;
  t.t_start = 0;
  t.q_start = Eigen::Vector2d(2.5, -2.5);
  t.q_goal = Eigen::Vector2d(1.5, -2.5);
  scene.tasks.push_back(t);
  return scene;
}
}  // namespace

// Fails if the constrained search keeps drawing orders of R2 once it has tried them all: a third
// robot r9, outside the hallway and in nobody's way, is put on a cycle with r1 by the given
// constraints, so R1 = {r3} (Fig. 1's robot that must not go first) and R2 = {r1, r9} has two
// orders, both failing; Table 1 within R2 would repeat them for the whole budget of 12, the
// fallback must reach an order with r1 before r3.
TEST(Teams, TheConstrainedSearchGoesOnOnceItHasTriedEveryOrderOfR2) {
  const Scene scene = dead_end_with_r9();
  const TeamProblem team{&scene, {0, 1, 2}};
  const TeamOptions options = quick_iterations(scene, TeamRule::Seed001);
  PlanCache cache;
  PrioritySearchOptions search;
  search.strategy = PrioritySearch::ConstrainedRandomized;
  search.constraints = std::vector<PriorityConstraint>{{1, 2}, {2, 1}};
  search.seed = 3;
  const PrioritySearchResult r = search_priorities(team, search, options, cache);
  EXPECT_EQ(r.split.r1, (std::vector<int>{0}));
  EXPECT_EQ(r.split.on_cycle, (std::vector<int>{1, 2}));
  ASSERT_TRUE(r.found);
  const auto& order = r.best.order;
  EXPECT_LT(std::find(order.begin(), order.end(), 1) - order.begin(), std::find(order.begin(), order.end(), 0) - order.begin());
  EXPECT_LE(r.iterations, search.max_tries * (1 + search.max_flips));
}

// Fails if the constrained search does not learn from a failure (Search::directed_flip): given no
// constraints, R1 holds the three robots in member order, r3 first (Fig. 1's unsolvable order);
// r1's plan fails where r3's body blocks it, so the failed order must name r3 as the blocker, and
// the first flip must move r1 before r3 (within R1: learned constraints override R1's order),
// which solves the team in the second order. Without learning, R2 is empty and the fallback's
// random swaps of two of the three robots miss it one time in three (r3 and r9 swapped), for
// some of the seeds below.
TEST(Teams, TheConstrainedSearchMovesAFailedRobotBeforeTheRobotThatBlockedIt) {
  const Scene scene = dead_end_with_r9();
  const TeamProblem team{&scene, {0, 1, 2}};
  const TeamOptions options = quick_iterations(scene, TeamRule::Seed001);
  PlanCache cache;
  const TeamSolution wrong = plan_team(team, {0, 1, 2}, options, cache);
  EXPECT_FALSE(wrong.solved());
  EXPECT_EQ(wrong.failed_member, 1);
  EXPECT_EQ(wrong.blocked_by, 0);
  PrioritySearchOptions search;
  search.strategy = PrioritySearch::ConstrainedRandomized;
  search.constraints = std::vector<PriorityConstraint>{};
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    search.seed = seed;
    const PrioritySearchResult r = search_priorities(team, search, options, cache);
    ASSERT_TRUE(r.found) << "seed " << seed;
    EXPECT_EQ(r.best.order, (std::vector<int>{1, 0, 2})) << "seed " << seed;
    EXPECT_EQ(r.iterations, 2) << "seed " << seed;
  }
  search.learn_from_failures = false;  // Table 1's random swaps: more orders for some seed
  int most = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    search.seed = seed;
    most = std::max(most, search_priorities(team, search, options, cache).iterations);
  }
  EXPECT_GT(most, 3);
}

// Fails if the static-path warm start (initial_path.h) runs through a wall, misses the task's
// ends or δ, or is not given to the search: r1 of rooms.xml goes from a northern room down the
// hallway into a southern room, round two corners where the straight line crosses the walls.
TEST(InitialPath, TheStaticPathGoesRoundTheCornersAndTheTeamPlanStartsFromIt) {
  const Scene scene = load_scene(source_path("scenes/teams/rooms.xml"));
  const Task& task = scene.tasks[0];
  StaticPathStatistics stats;
  const BasePointTrajectory bp = static_path_initial(scene, 0, scene.parameters, &stats);
  ASSERT_GE(bp.points.size(), 4u);
  EXPECT_EQ(stats.base_points, static_cast<int>(bp.points.size()));
  EXPECT_GT(stats.points_tested, 0);
  EXPECT_EQ(bp.points.front().q, task.q_start);
  EXPECT_EQ(bp.points.back().q, task.q_goal);
  EXPECT_EQ(bp.points.front().t, task.t_start);
  EXPECT_EQ(bp.points.back().t, task.t_goal);
  const CollisionWorld world = make_collision_world(scene, task.robot);
  CollisionData data = make_collision_data(world);
  auto collides = [&](const Eigen::VectorXd& q) {
    return !check_configuration(scene, task.robot, world, data, q, 0, scene.parameters.precision).colliding.empty();
  };
  double length = 0;
  for (size_t k = 1; k < bp.points.size(); ++k) {
    const Eigen::VectorXd &a = bp.points[k - 1].q, &b = bp.points[k].q;
    EXPECT_GE(bp.points[k].t - bp.points[k - 1].t, scene.parameters.time_distance);
    length += (b - a).norm();
    for (double u = 0; u <= 1; u += 0.01) EXPECT_FALSE(collides(a + u * (b - a))) << "section " << k << " at " << u;
  }
  bool straight_collides = false;
  for (double u = 0; u <= 1; u += 0.01) straight_collides |= collides(task.q_start + u * (task.q_goal - task.q_start));
  EXPECT_TRUE(straight_collides);
  EXPECT_GT(length, (task.q_goal - task.q_start).norm() + 1);
  // A task with a via point gets none (its plan then starts from the straight line).
  Scene other = scene;
  other.tasks[0].timing.vias.push_back({});
  EXPECT_TRUE(static_path_initial(other, 0, scene.parameters).points.empty());

  // The team's plans start from it by default: r1 alone is solved, on a path as long as the warm
  // start's at least (it cannot cut the corners the walls make).
  TeamOptions options = quick(scene, TeamRule::Revised);
  ASSERT_EQ(options.initial, InitialTrajectory::StaticPath);
  PlanCache cache;
  const auto alone = plan_independently(TeamProblem{&scene, {0}}, options, cache);
  ASSERT_TRUE(alone[0]->solved()) << status_text(*alone[0]);
  TeamSolution one;
  one.plans.push_back(MemberPlan{alone[0], 0, false});
  EXPECT_GT(team_path_length(one), (task.q_goal - task.q_start).norm() + 1);
}

// Fails if the static path gives up on an end closer than p to an obstacle (a start or goal the
// planner accepts): the bench drew this goal 0.02 m clear of a block's corner in the twice-size
// cyclic corridor, no segment from it to a grid point was free at p, the robot's plan started
// from the straight line through the block and was not solved even alone (100 iterations).
TEST(InitialPath, TheStaticPathLeavesAnEndCloserThanPToAnObstacle) {
  Scene scene = load_scene(source_path("scenes/teams/cyclic-corridor-2x.xml"));
  Task& task = scene.tasks[0];
  task.q_start = Eigen::Vector2d(6.3, -6.6);
  task.q_goal = Eigen::Vector2d(-10.1, 6.3);  // block1's corner is at (-10, 6): 0.016 m to spare
  task.t_goal = 61;
  const CollisionWorld world = make_collision_world(scene, task.robot);
  CollisionData data = make_collision_data(world);
  ASSERT_TRUE(check_task_end(scene, task, world, data, false).usable());
  ASSERT_FALSE(check_configuration(scene, task.robot, world, data, task.q_goal, 0, scene.parameters.precision)
                   .within_precision.empty());
  const BasePointTrajectory bp = static_path_initial(scene, 0, scene.parameters);
  ASSERT_GE(bp.points.size(), 3u);
  EXPECT_EQ(bp.points.back().q, task.q_goal);
  TeamOptions options = quick(scene, TeamRule::Seed001);
  options.solve.search.max_iterations = 100;
  PlanCache cache;
  EXPECT_TRUE(plan_independently(TeamProblem{&scene, {0}}, options, cache)[0]->solved());
}

// Fails if the warm start's timing asks more than the acceleration limit: this task of a
// 20-robot bench instance on rooms-5-2x leaves a room round the corner of its door on a staircase
// of short grid steps and goes 22 m along the hallway; timed at the corners' caps alone, the
// speed jumped between sections of different caps and at the end sections' steeper lines (up to
// 1.2 m/s² of the disk's 1 m/s²), and the search of 100 iterations gave up on it even alone
// (every order of the team failed there). Now the warm start is within every limit and free.
TEST(InitialPath, TheStaticPathIsTimedWithinTheAccelerationLimit) {
  Scene scene = load_scene(source_path("scenes/teams/rooms-5-2x.xml"));
  Task& task = scene.tasks[0];
  task.q_start = Eigen::Vector2d(-12.3, -3.5);
  task.q_goal = Eigen::Vector2d(12.3, -5.4);
  task.t_goal = 62;
  const BasePointTrajectory bp = static_path_initial(scene, 0, scene.parameters);
  ASSERT_GE(bp.points.size(), 3u);
  const std::unique_ptr<Trajectory> trajectory =
      make_trajectory(scene.parameters.trajectory_type, bp, scene.robots[0].dofs);
  for (int s = 0; s < trajectory->num_sections(); ++s) {
    EXPECT_GE(bp.points[static_cast<size_t>(s) + 1].t - bp.points[static_cast<size_t>(s)].t, scene.parameters.time_distance);
    const Eigen::VectorXd a = trajectory->section_max_acceleration(s);
    for (int j = 0; j < 2; ++j) EXPECT_LE(a[j], scene.robots[0].dofs[static_cast<size_t>(j)].max_acceleration) << "section " << s;
  }
  TeamOptions options = quick(scene, TeamRule::Seed001);
  options.solve.search.max_iterations = 100;
  PlanCache cache;
  const auto alone = plan_independently(TeamProblem{&scene, {0}}, options, cache);
  EXPECT_TRUE(alone[0]->solved()) << status_text(*alone[0]);
}

// Fails if --initial is not read: a team run says in its summary where its plans started (the
// static path by default, the straight line when asked), and a single task takes it too.
TEST(InitialPath, TheCommandLineChoosesWhereThePlansStart) {
  const fs::path d = out_dir();
  const std::string scene = source_path("scenes/teams/crossing.xml");
  ASSERT_EQ(run(scene + " -q --no-render -o " + (d / "team").string()).status, 0);
  EXPECT_NE(slurp(d / "team" / "crossing.summary.json").find("\"initial\": \"static-path\""), std::string::npos);
  // The default team run also starts blocked members from the space-time A* (--no-space-time-start
  // turns it off: Teams.TheSpaceTimeStartCanBeSwitchedOff).
  EXPECT_NE(slurp(d / "team" / "crossing.summary.json").find("\"space_time_start\": true"), std::string::npos);
  ASSERT_EQ(run(scene + " -q --no-render --initial straight -o " + (d / "straight").string()).status, 0);
  EXPECT_NE(slurp(d / "straight" / "crossing.summary.json").find("\"initial\": \"straight\""), std::string::npos);
  EXPECT_EQ(run(scene + " -q --no-render --task 0 --initial static-path -o " + (d / "one").string()).status, 0);
  ASSERT_EQ(run(scene + " -q --no-render --initial space-time-path -o " + (d / "space-time").string()).status, 0);
  EXPECT_NE(slurp(d / "space-time" / "crossing.summary.json").find("\"initial\": \"space-time-path\""), std::string::npos);
  EXPECT_NE(run(scene + " -q --no-render --initial sideways -o " + (d / "bad").string()).status, 0);
}

// Fails if the hill climb (section 4.4) does not keep the cheapest solved order it meets, or
// ignores the cost function it is given: here a cost that prefers b planned first.
TEST(Teams, HillClimbingKeepsTheCheapestSolvedOrder) {
  const Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  TeamOptions options = quick(scene, TeamRule::Seed001);
  // The static path for both, so that b waits on its straight line (the path length below): from
  // the space-time A* start (b's static path meets a) b steps aside, 10.015 m in all.
  options.space_time_where_blocked = false;
  PlanCache cache;
  const TeamSolution start = plan_team(whole_team(scene), {0, 1}, options, cache);
  ASSERT_TRUE(start.solved());
  ImproveOptions improve;
  improve.iterations = 3;
  improve.cost = [](const TeamSolution& s) { return s.order.front() == 1 ? 1.0 : 2.0; };
  const ImproveResult climbed = improve_priorities(whole_team(scene), start, improve, options, cache);
  EXPECT_EQ(climbed.best.order, (std::vector<int>{1, 0}));
  EXPECT_EQ(climbed.best_cost, 1.0);
  EXPECT_EQ(climbed.best_costs.size(), 3u);
  EXPECT_DOUBLE_EQ(team_path_length(start), 10.0);  // two straight 5 m paths, b waiting on its own
}

// Fails if robots on a cycle of the constraint graph land in R1, or R1 breaks a constraint.
TEST(Teams, RobotsOnACycleAreSearchedTheRestKeepTheirOrder) {
  // 3 > 0 > 1, 1 > 2 > 1 (a cycle), 4 > 3.
  const std::vector<PriorityConstraint> c{{3, 0}, {0, 1}, {1, 2}, {2, 1}, {4, 3}};
  const ConstraintSplit split = split_constraints(5, c);
  EXPECT_EQ(split.r1, (std::vector<int>{4, 3, 0}));
  EXPECT_EQ(split.r2, (std::vector<int>{1, 2}));
  EXPECT_EQ(split.on_cycle, (std::vector<int>{1, 2}));
  const ConstraintSplit none = split_constraints(3, {});
  EXPECT_EQ(none.r1, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(none.r2.empty());
}

// Fails if a start constrains the order where the team rule makes it no obstacle, or misses where
// it does (priority_constraints). In cyclic-corridor.xml r1 (member 0) starts at the north end of
// the middle corridor, where r3 (member 2) passes: under the revised rule r3 planned first must go
// round the resting r1, so r1 > r3; under seed 001's rule, with every start time at 0 s, a start
// blocks no one (section 3.2's goal constraints only), until r1 is given a start time after r3
// has passed it.
TEST(Teams, AStartConstrainsTheOrderOnlyWhereTheTeamRuleMakesItBlock) {
  Scene scene = load_scene(source_path("scenes/teams/cyclic-corridor.xml"));
  const TeamProblem problem{&scene, {0, 1, 2, 3}};
  PlanCache cache;
  const auto alone = plan_independently(problem, quick(scene, TeamRule::Seed001), cache);
  for (const auto& plan : alone) ASSERT_TRUE(plan->solved()) << status_text(*plan);
  auto has = [](const std::vector<PriorityConstraint>& c, PriorityConstraint x) {
    return std::find(c.begin(), c.end(), x) != c.end();
  };
  const auto revised = priority_constraints(problem, alone, 0.6, TeamRule::Revised);
  const auto seed001 = priority_constraints(problem, alone, 0.6, TeamRule::Seed001);
  EXPECT_TRUE(has(revised, {0, 2}));
  EXPECT_FALSE(has(seed001, {0, 2}));
  EXPECT_FALSE(seed001.empty());  // the goal constraints stay
  EXPECT_LT(seed001.size(), revised.size());
  for (const PriorityConstraint& c : seed001) EXPECT_TRUE(has(revised, c)) << c.higher << " > " << c.lower;
  // r1 waits at its start until just before r3's goal time: r3 passes it while it rests there.
  scene.tasks[0].t_start = scene.tasks[2].t_goal - 0.1;
  scene.tasks[0].t_goal = scene.tasks[0].t_start + 20;
  EXPECT_TRUE(has(priority_constraints(problem, alone, 0.6, TeamRule::Seed001), {0, 2}));
}

// Fails if the search or the plans depend on anything but the seed: two runs of the randomised
// search write the same bytes for every robot.
TEST(Teams, TheSameSeedGivesByteIdenticalFilesForEveryRobot) {
  const fs::path d = out_dir();
  for (const char* run_name : {"1", "2"}) {
    const Exec r = run(source_path("scenes/teams/crossing.xml") + " -q --no-render --threads 2 --seed 7" +
                       " --priority-search randomized -o " + (d / run_name).string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  for (const char* f : {"crossing.a.csv", "crossing.a.basepoints.csv", "crossing.b.csv", "crossing.b.basepoints.csv"}) {
    ASSERT_TRUE(fs::exists(d / "1" / f)) << f;
    EXPECT_EQ(slurp(d / "1" / f), slurp(d / "2" / f)) << f;
  }
  EXPECT_NE(slurp(d / "1" / "crossing.summary.json").find("\"plans_made\""), std::string::npos);
  const Exec ok = run("verify " + source_path("scenes/teams/crossing.xml") + " " + (d / "1" / "crossing.a.csv").string() +
                      " " + (d / "1" / "crossing.b.csv").string());
  EXPECT_EQ(ok.status, 0) << ok.output;
}

// Fails if the order does not come from the tasks' priority attribute (higher first) or from
// --priorities, which overrides it.
TEST(Teams, TheOrderComesFromPriorityOrTheCommandLine) {
  const fs::path d = out_dir();
  std::string xml = slurp(source_path("scenes/teams/crossing.xml"));
  xml.replace(xml.find("robot=\"a\">"), 10, "robot=\"a\" priority=\"1\">");
  xml.replace(xml.find("robot=\"b\">"), 10, "robot=\"b\" priority=\"2\">");
  std::ofstream(d / "team.xml") << xml;
  ASSERT_EQ(run((d / "team.xml").string() + " -q --no-render -o " + (d / "1").string()).status, 0);
  EXPECT_NE(slurp(d / "1" / "team.summary.json").find("\"order\": [\n    \"b\",\n    \"a\"\n  ]"), std::string::npos)
      << slurp(d / "1" / "team.summary.json");
  ASSERT_EQ(run((d / "team.xml").string() + " -q --no-render --priorities a,b -o " + (d / "2").string()).status, 0);
  EXPECT_NE(slurp(d / "2" / "team.summary.json").find("\"order\": [\n    \"a\",\n    \"b\"\n  ]"), std::string::npos);
}

// Fails if --no-space-time-start does not reach the team's options (its summary; the default's
// true is checked in InitialPath.TheCommandLineChoosesWhereThePlansStart) or is taken for a
// one-robot scene, where it means nothing (bad input, exit 2).
TEST(Teams, TheSpaceTimeStartCanBeSwitchedOff) {
  const fs::path d = out_dir();
  const std::string scene = source_path("scenes/teams/crossing.xml");
  ASSERT_EQ(run(scene + " -q --no-render --no-space-time-start -o " + (d / "off").string()).status, 0);
  EXPECT_NE(slurp(d / "off" / "crossing.summary.json").find("\"space_time_start\": false"), std::string::npos);
  const Exec one = run(source_path("scenes/thesis/rotating-cube.xml") + " -q --no-render --no-space-time-start -o " +
                       (d / "one").string());
  EXPECT_EQ(one.status, 2) << one.output;
  EXPECT_NE(one.output.find("team options"), std::string::npos) << one.output;
}

namespace {

/// crossing.xml with each `from` replaced by its `to`, written into `d`; returns the path.
std::string edited_crossing(const fs::path& d, const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string xml = slurp(source_path("scenes/teams/crossing.xml"));
  for (const auto& [from, to] : edits) {
    const size_t at = xml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) xml.replace(at, from.size(), to);
  }
  const fs::path p = d / "team.xml";
  std::ofstream(p) << xml;
  return p.string();
}

/// The line of the first occurrence of `text` in file `path`.
int line_of(const std::string& path, const std::string& text) {
  const std::string s = slurp(path);
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<long>(s.find(text)), '\n'));
}

}  // namespace

// Fails if bad team input is not refused with exit 2 and the file:line of the offending task.
TEST(Teams, BadTeamInputNamesFileAndLine) {
  const fs::path d = out_dir();
  const std::string b_task = "<task name=\"south_north\" robot=\"b\">";
  std::string scene = edited_crossing(d, {{b_task, "<task name=\"south_north\" robot=\"c\">"}});
  Exec r = run(scene + " -q --no-render -o " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(scene + ":" + std::to_string(line_of(scene, "robot=\"c\""))), std::string::npos) << r.output;

  scene = edited_crossing(d, {{b_task, "<task name=\"twice\" robot=\"a\">"}});
  r = run(scene + " -q --no-render --priorities a -o " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(scene + ":" + std::to_string(line_of(scene, "name=\"twice\"")) + ": team plan: robot 'a' has a second task"),
            std::string::npos) << r.output;

  // Two tasks of one priority: each would have to be planned before the other.
  scene = edited_crossing(d, {{"<task name=\"west_east\" robot=\"a\">", "<task name=\"west_east\" robot=\"a\" priority=\"1\">"},
                              {b_task, "<task name=\"south_north\" robot=\"b\" priority=\"1\">"}});
  r = run(scene + " -q --no-render -o " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(scene + ":" + std::to_string(line_of(scene, "robot=\"b\" priority")) + ": priority=\"1\""),
            std::string::npos) << r.output;

  // What a team plan does not support is refused, not planned as something else: a via point, a
  // goal window, a start velocity.
  for (const auto& [edit, words] : std::vector<std::pair<std::string, std::string>>{
           {"<start t=\"0\" q=\"0 -2.5\"/>\n    <via t=\"5\" q=\"0 0\"/>", "via points"},
           {"<goal t=\"10\" q=\"0 2.5\"/>", "goal window"},
           {"<start t=\"0\" q=\"0 -2.5\" velocity=\"0 0.1\"/>", "start or goal velocity"}}) {
    const std::string from = edit.rfind("<goal", 0) == 0 ? edit : "<start t=\"0\" q=\"0 -2.5\"/>";
    const std::string to = edit.rfind("<goal", 0) == 0 ? "<goal t_min=\"8\" t_max=\"10\" q=\"0 2.5\"/>" : edit;
    scene = edited_crossing(d, {{from, to}});
    r = run(scene + " -q --no-render -o " + (d / "out").string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(scene + ":" + std::to_string(line_of(scene, b_task)) + ": team plan: task 'south_north'"),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out")) << words;
  }

  r = run(source_path("scenes/teams/crossing.xml") + " -q --no-render --priorities a,a -o " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("named twice"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out"));
}

// Fails if the constrained search's learned flip moves a member blocked by the START of a
// robot planned after it (the revised rule) anywhere but after that robot: on the 1 m rooms
// floor r3 is blocked by r4's start in every order with r3 before r4, and the flips kept
// moving r3 earlier (12 orders, none solved, before the fix).
TEST(Teams, ALearnedFlipPutsAMemberBlockedByALaterStartAfterIt) {
  const fs::path d = out_dir();
  const Exec r = run("plan " + source_path("scenes/teams/rooms.xml") +
                     " --planner dkp --priority-search constrained-randomized --conflict-distance 0.6 -q --no-render -o " +
                     d.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "rooms.r3.csv")) << r.output;
}

// Fails if `verify` accepts trajectory files that are not the team's: too many, or a robot's
// file in another robot's place.
TEST(Teams, VerifyRefusesFilesThatDoNotMatchTheTeam) {
  const fs::path d = out_dir();
  ASSERT_EQ(run(source_path("scenes/teams/crossing.xml") + " -q --no-render -o " + d.string()).status, 0);
  const std::string a = (d / "crossing.a.csv").string(), b = (d / "crossing.b.csv").string();
  const std::string scene = source_path("scenes/teams/crossing.xml");
  Exec r = run("verify " + scene + " " + a + " " + b + " " + b);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("3 trajectory files for a team of 2 robots"), std::string::npos) << r.output;
  r = run("verify " + scene + " " + b + " " + a);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(b + ": named as robot 'b'"), std::string::npos) << r.output;
  const std::string gripper_csv = (d / "other.csv").string();
  std::ofstream(gripper_csv) << "t,wrist.position\n0,0\n";
  r = run("verify " + scene + " " + gripper_csv + " " + b);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(gripper_csv + ":1:"), std::string::npos) << r.output;
  // A one-robot scene with a second file (say the base points written beside the CSV).
  const std::string single = source_path("scenes/thesis/rotating-cube.xml");
  r = run("verify " + single + " " + a + " " + b);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(single + ":" + std::to_string(line_of(single, "<robot")) + ": 2 trajectory files for a scene with one robot"), std::string::npos) << r.output;
}

// ---------------------------------------------------------------------------------------------
// Pictures of a team run (issue 15, item 3) and the time limit of the whole team.

namespace {

/// Pixels of an image as (r, g, b).
struct Pixels {
  int width = 0, height = 0;
  std::vector<std::array<int, 3>> rgb;
  std::array<int, 3> at(double x, double y) const {
    const int ix = std::clamp(static_cast<int>(x), 0, width - 1), iy = std::clamp(static_cast<int>(y), 0, height - 1);
    return rgb[static_cast<size_t>(iy) * width + ix];
  }
};
Pixels read_png(const std::string& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  Pixels p;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    p.width = cairo_image_surface_get_width(s), p.height = cairo_image_surface_get_height(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width; ++x) {
        const std::uint32_t v = reinterpret_cast<const std::uint32_t*>(data + static_cast<size_t>(y) * cairo_image_surface_get_stride(s))[x];
        p.rgb.push_back({static_cast<int>((v >> 16) & 0xFF), static_cast<int>((v >> 8) & 0xFF), static_cast<int>(v & 0xFF)});
      }
  }
  cairo_surface_destroy(s);
  return p;
}
Pixels from_rgba(const RgbaImage& img) {
  Pixels p;
  p.width = img.width, p.height = img.height;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) p.rgb.push_back({img.at(x, y)[0], img.at(x, y)[1], img.at(x, y)[2]});
  return p;
}
/// Saturation in 0…255: max − min channel (grey, white and black are 0).
int chroma(const std::array<int, 3>& c) { return std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]}); }
/// Pixels whose hue is that of team_colour(0) (blue) or team_colour(1) (red), lit or shaded.
int bluish(const Pixels& p) {
  return static_cast<int>(std::count_if(p.rgb.begin(), p.rgb.end(), [](const auto& c) { return c[2] > c[0] + 60 && c[2] > c[1] + 20; }));
}
int reddish(const Pixels& p) {
  return static_cast<int>(std::count_if(p.rgb.begin(), p.rgb.end(), [](const auto& c) { return c[0] > c[1] + 80 && c[0] > c[2] + 80; }));
}

TeamSolution crossing_team(const Scene& scene) {
  PlanCache cache;
  return plan_team(whole_team(scene), {0, 1}, quick(scene, TeamRule::Revised), cache);
}

}  // namespace

// Fails if a frame of a team strip leaves out a robot, or draws the robots in one colour, or a
// robot vanishes outside its own time span instead of resting at its start (before) or goal
// (after).
TEST(TeamPictures, EveryRobotIsInEveryFrameInItsOwnColour) {
  const Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  const TeamSolution team = crossing_team(scene);
  ASSERT_TRUE(team.solved());
  const std::vector<RobotMotionView> views{{&scene.robots[0], &team.plans[0].solution->samples},
                                           {&scene.robots[1], &team.plans[1].solution->samples}};
  auto renderer = make_osmesa_renderer(240, 180);
  StripOptions strip;
  strip.choose_side = false;
  const RenderView view = strip_view(scene, views, strip, 240.0 / 180);
  for (double t : {-1.0, 5.0, 11.0}) {
    const Pixels frame = from_rgba(render_frame(*renderer, scene, views, t, view));
    EXPECT_GT(bluish(frame), 20) << "robot a at t = " << t;
    EXPECT_GT(reddish(frame), 20) << "robot b at t = " << t;
  }
}

// Fails if the top view leaves a robot's path out, draws it without the time colours (the
// colour near the start must differ from the colour near the goal), or leaves out the blocks.
TEST(TeamPictures, ThePathsPictureShowsEachPathInTimeColoursAndTheObstacles) {
  const Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  const TeamSolution team = crossing_team(scene);
  ASSERT_TRUE(team.solved());
  const std::vector<RobotMotionView> views{{&scene.robots[0], &team.plans[0].solution->samples},
                                           {&scene.robots[1], &team.plans[1].solution->samples}};
  const std::string png = (out_dir() / "paths.png").string();
  const TeamPathsLayout L = render_team_paths(scene, views, TeamPathsOptions{}, png);
  const Pixels pic = read_png(png);
  ASSERT_EQ(pic.width, L.width);
  for (size_t r = 0; r < 2; ++r) {
    // Points of the path away from the start and goal bodies (their footprints and the label).
    const Eigen::Vector2d a = L.paths[r].front(), b = L.paths[r].back();
    // The time dots' white rims cross the path's centre line: most points, not all, are coloured.
    std::vector<std::array<int, 3>> seen;
    size_t coloured = 0;
    for (const Eigen::Vector2d& p : L.paths[r]) {
      if ((p - a).norm() < 0.6 || (p - b).norm() < 0.6) continue;
      const auto px = L.to_px(p.x(), p.y());
      seen.push_back(pic.at(px[0], px[1]));
      coloured += chroma(seen.back()) > 40;
    }
    ASSERT_GT(seen.size(), 10u);
    EXPECT_GT(coloured, seen.size() * 9 / 10) << "robot " << r;
    const auto &first = seen.front(), &last = seen.back();
    EXPECT_GT(std::abs(first[0] - last[0]) + std::abs(first[1] - last[1]) + std::abs(first[2] - last[2]), 60) << "robot " << r;
  }
  const auto block = L.to_px(1.95, 1.95);
  EXPECT_EQ(chroma(pic.at(block[0], block[1])), 0);
  EXPECT_LT(pic.at(block[0], block[1])[0], 230);  // grey, not the white background
}

// Issue 16: a robot of more than two dimensions on a <planar_base> gets the top view too. Fails
// if the path is not the base's (the reference point must be the platform, not the forearm), if
// the footprint at a frame time leaves out the arm (its forearm stretches 0.5–0.65 m from the
// base, off the path's band), or if a moving obstacle is not drawn at the frame times (the person
// at t = 7 s stands where none of the six default instants puts it).
TEST(TopView, AMobileManipulatorShowsItsFootprintAtTheFrameTimes) {
  const Scene scene = load_scene(source_path("scenes/mobile/mobile-manipulator.xml"));
  const RobotModel& robot = scene.robots[0];
  ASSERT_EQ(robot.num_dofs(), 6);
  ASSERT_TRUE(has_top_view(robot));
  ASSERT_FALSE(is_planar_robot(robot));
  // The base drives east along y = 0.3 from x = −3.5 to 0 in 14 s; the arm stretched level
  // across the lane (turret, shoulder and elbow 0) all the way.
  SampledTrajectory s;
  for (int i = 0; i <= 140; ++i) {
    const double t = 0.1 * i;
    Eigen::VectorXd q(6);
    q << -3.5 + 3.5 * t / 14, 0.3, 0, 0, 0, 0;
    s.t.push_back(t);
    s.states.push_back(TrajectoryState{q, Eigen::VectorXd(), Eigen::VectorXd()});
  }
  const RobotMotionView view{&robot, &s};
  TeamPathsOptions with, without;
  with.frame_times = {0, 7, 14};
  const std::string a = (out_dir() / "top-frames.png").string(), b = (out_dir() / "top-plain.png").string();
  const TeamPathsLayout La = render_team_paths(scene, {view}, with, a);
  const TeamPathsLayout Lb = render_team_paths(scene, {view}, without, b);
  ASSERT_EQ(La.frame_positions.size(), 1u);
  ASSERT_EQ(La.frame_positions[0].size(), 3u);
  EXPECT_NEAR(La.frame_positions[0][1].x(), -1.75, 1e-9);
  EXPECT_NEAR(La.frame_positions[0][1].y(), 0.3, 1e-9);
  EXPECT_NEAR(La.paths[0].front().x(), -3.5, 1e-9);
  const Pixels pa = read_png(a), pb = read_png(b);
  auto background = [](const std::array<int, 3>& c) { return c[0] > 245 && c[1] > 245 && c[2] > 245; };
  // The forearm's centre at t = 7 s, by forward kinematics (0.15 m along the link's x).
  KinematicsData data = make_kinematics_data(robot);
  forward_kinematics(robot, configuration_at(s, 7), data);
  const Eigen::Vector3d arm = data.X_WL[static_cast<size_t>(robot.num_links() - 1)] * Eigen::Vector3d(0.15, 0, 0);
  ASSERT_GT(std::hypot(arm.x() + 1.75, arm.y() - 0.3), 0.45);  // off the base's disk (0.35 m)
  ASSERT_GT(std::abs(arm.y() - 0.3), 0.1);                       // and off the path's band
  const auto arm_a = La.to_px(arm.x(), arm.y()), arm_b = Lb.to_px(arm.x(), arm.y());
  EXPECT_FALSE(background(pa.at(arm_a[0], arm_a[1]))) << "the forearm at t = 7 s";
  EXPECT_TRUE(background(pb.at(arm_b[0], arm_b[1]))) << "no footprint without frame times";
  const auto person_a = La.to_px(-2.2, -3 + 0.7 * 7), person_b = Lb.to_px(-2.2, -3 + 0.7 * 7);
  EXPECT_FALSE(background(pa.at(person_a[0], person_a[1]))) << "the person at t = 7 s";
  EXPECT_TRUE(background(pb.at(person_b[0], person_b[1]))) << "the person at the six default instants";
}

// Fails if the constraint graph does not ring the robots on a cycle (and only them) or does
// not draw the nodes in the robots' colours.
TEST(TeamPictures, TheConstraintGraphRingsTheRobotsOnACycle) {
  ConstraintGraphView g;
  g.names = {"a", "b", "c"};
  g.constraints = {{0, 1}, {1, 0}, {1, 2}};
  g.on_cycle = {0, 1};
  g.order = {1, 0, 2};
  const std::string png = (out_dir() / "graph.png").string();
  const ConstraintGraphLayout L = render_constraint_graph(g, ConstraintGraphOptions{}, png);
  const Pixels pic = read_png(png);
  for (int m = 0; m < 3; ++m) {
    const auto [x, y] = L.centre[static_cast<size_t>(m)];
    const std::array<int, 3> node = pic.at(x, y + 0.7 * L.radius);
    const Rgb c = team_colour(m);
    EXPECT_NEAR(node[0], c.r * 255, 2) << m;
    EXPECT_NEAR(node[2], c.b * 255, 2) << m;
    // The ring, 5 px outside the node, on the side away from the picture's centre is clear of arrows.
    const std::array<int, 3> ring = pic.at(x, y - L.radius - 5);
    const bool red = ring[0] > 150 && ring[1] < 90 && ring[2] < 90;
    EXPECT_EQ(red, m != 2) << m << ": " << ring[0] << "," << ring[1] << "," << ring[2];
  }
}

// Fails if a team run draws no pictures, names them otherwise, or draws them with --no-render.
TEST(TeamPictures, ATeamRunWritesItsPicturesThroughItsOutputs) {
  const fs::path d = out_dir();
  const std::string scene = source_path("scenes/teams/crossing.xml");
  const Exec r = run(scene + " -q --threads 1 --frames 2 --width 160 --height 120 -o " + (d / "with").string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"crossing-scene.png", "crossing-paths.png", "crossing-constraints.png"}) {
    EXPECT_TRUE(fs::exists(d / "with" / f)) << f;
    EXPECT_NE(slurp(d / "with" / "crossing.summary.json").find(f), std::string::npos) << f;
  }
  ASSERT_EQ(run(scene + " -q --threads 1 --no-render -o " + (d / "without").string()).status, 0);
  for (const auto& e : fs::directory_iterator(d / "without")) EXPECT_NE(e.path().extension(), ".png") << e.path();
}

// Fails if the time limit bounds each robot's plan on its own instead of the team run: with the
// team's deadline passed, the randomised search must plan no order after its first.
TEST(TeamPictures, TheTimeLimitBoundsTheWholeTeam) {
  const Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  TeamOptions options = quick(scene, TeamRule::Revised);
  options.solve.search.termination = TerminationCondition::after(0);
  PrioritySearchOptions search;
  search.strategy = PrioritySearch::Randomized;
  PlanCache cache;
  const PrioritySearchResult r = search_priorities(whole_team(scene), search, options, cache);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_FALSE(r.found);
  // tvplan: the run ends not solved, its pictures skipped, and says why.
  const fs::path d = out_dir();
  const Exec cli = run(source_path("scenes/teams/crossing.xml") + " -q --time-limit 0.001 -o " + d.string());
  EXPECT_EQ(cli.status, 1) << cli.output;
  EXPECT_NE(cli.output.find("pictures skipped: the time limit was reached"), std::string::npos) << cli.output;
  EXPECT_FALSE(fs::exists(d / "crossing-scene.png"));
}

// Fails if the two-arm cell no longer shows what it is for: the arms planned alone collide over
// the table (their trajectories cross), and planned as a team they do not.
TEST(TeamScenes, TheTwoArmsCollideAloneAndNotAsATeam) {
  const Scene scene = load_scene(source_path("scenes/teams/two-arms.xml"));
  const TeamOptions options = quick(scene, TeamRule::Revised);
  PlanCache cache;
  const auto alone = plan_independently(whole_team(scene), options, cache);
  ASSERT_TRUE(alone[0]->solved() && alone[1]->solved());
  VerifyOptions verify;
  verify.precision = scene.parameters.precision;
  verify.trajectory_type = scene.parameters.trajectory_type;
  EXPECT_FALSE(verify_team(scene, {0, 1}, {&alone[0]->samples, &alone[1]->samples}, verify).ok);
  EXPECT_TRUE(plan_team(whole_team(scene), {0, 1}, options, cache).solved());
}

/// Every task's start and goal of a team scene usable (free, within limits, free at rest); at
/// least four tasks.
void expect_team_ends_usable(const Scene& scene) {
  ASSERT_GE(scene.tasks.size(), 4u);
  for (const Task& task : scene.tasks) {
    const CollisionWorld world = make_collision_world(scene, task.robot);
    CollisionData data = make_collision_data(world);
    EXPECT_TRUE(check_task_end(scene, task, world, data, true).usable()) << task.name;
    EXPECT_TRUE(check_task_end(scene, task, world, data, false).usable()) << task.name;
  }
}

// Fails if a corridor scene (seed 001's environments for disk robots) no longer holds what its
// comment says: every robot's start and goal usable (free, within limits, free at rest), and a
// 1 m corridor too narrow for two disks side by side (0.6 m each).
TEST(TeamScenes, TheCorridorScenesEndsAreUsableAndTheirCorridorsTooNarrowToPass) {
  for (const char* name : {"cyclic-corridor", "rooms", "rooms-5"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(source_path(std::string("scenes/teams/") + name + ".xml"));
    expect_team_ends_usable(scene);
    // Two disks side by side across the corridor at x = 0 (south side in the rooms, the middle
    // corridor in the cyclic one): each alone fits, the second does not fit beside the first.
    const CollisionWorld world = make_collision_world(scene, 0);
    CollisionData data = make_collision_data(world);
    const double y = std::string(name) == "cyclic-corridor" ? 2.0 : -2.5;
    EXPECT_TRUE(check_configuration(scene, 0, world, data, Eigen::Vector2d(0, y), 0, 0).colliding.empty());
    EXPECT_FALSE(check_configuration(scene, 0, world, data, Eigen::Vector2d(0.6, y), 0, 0).colliding.empty());
  }
}

// Fails if a twice-size corridor scene (scenes/teams/*-2x.xml, tools/bench-teams' floors) no
// longer holds what its comment says: every robot's start and goal usable, and two disks side by
// side in a 2 m corridor (centres 0.8 m apart across it), each clear of the walls by the planner's
// precision p, which in the 1 m corridors of the narrow files does not fit.
TEST(TeamScenes, TheTwiceSizeCorridorsLetTwoRobotsPass) {
  for (const char* name : {"cyclic-corridor", "rooms", "rooms-5"}) {
    SCOPED_TRACE(name);
    const bool cyclic = std::string(name) == "cyclic-corridor";
    // The middle corridor (cyclic) or the room at x = 0 (south side), half way along.
    const Eigen::Vector2d centre(0, cyclic ? 4.0 : -5.0), aside(0.4, 0);
    const Scene scene = load_scene(source_path(std::string("scenes/teams/") + name + "-2x.xml"));
    expect_team_ends_usable(scene);
    const double p = scene.parameters.precision;
    const CollisionWorld world = make_collision_world(scene, 0);
    CollisionData data = make_collision_data(world);
    EXPECT_TRUE(check_configuration(scene, 0, world, data, Eigen::Vector2d(centre - aside), 0, p).within_precision.empty());
    EXPECT_TRUE(check_configuration(scene, 0, world, data, Eigen::Vector2d(centre + aside), 0, p).within_precision.empty());
    EXPECT_GT(2 * aside.norm(), 2 * 0.3 + p);  // the two disks keep p from each other too
    // The narrow file's corridor at the same place, at half the scale: the same offset hits a wall.
    const Scene narrow = load_scene(source_path(std::string("scenes/teams/") + name + ".xml"));
    const CollisionWorld narrow_world = make_collision_world(narrow, 0);
    CollisionData narrow_data = make_collision_data(narrow_world);
    EXPECT_FALSE(
        check_configuration(narrow, 0, narrow_world, narrow_data, Eigen::Vector2d(centre / 2 + aside), 0, p).within_precision.empty());
  }
}

// ---- teams planned by DKP (issue 15: the corridor disks are flat robots, seed 002) ------------

namespace {

/// `scene` with every member planned by DKP (the scene's planner too: verify reads it there).
TeamOptions dkp_team(Scene& scene, TeamRule rule) {
  scene.parameters.planner = PlannerKind::Dkp;
  TeamOptions o = quick(scene, rule);
  o.solve.parameters.planner = PlannerKind::Dkp;
  return o;
}

}  // namespace

// Fails if DKP team members ignore the robots planned before them (b would drive through a), if
// the team's verification does not test one against the other (the independent DKP pair meets
// at the centre), or if a member does not arrive at DKP's earliest arrival (before its goal
// time) and rest there.
TEST(TeamsDkp, PlanningSeparatesRobotsWhoseIndependentDkpTrajectoriesCollide) {
  Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  const TeamOptions options = dkp_team(scene, TeamRule::Revised);
  PlanCache cache;
  const TeamVerification alone = independent_pair(scene, options, cache);
  EXPECT_FALSE(alone.ok);
  ASSERT_GE(alone.first_member, 0);
  EXPECT_EQ(alone.first.kind, Violation::Kind::Collision) << alone.first.message;

  const TeamSolution team = plan_team(whole_team(scene), {0, 1}, options, cache);
  ASSERT_TRUE(team.solved()) << (team.verification.first_member >= 0 ? team.verification.first.message : "");
  for (const MemberPlan& p : team.plans) {
    EXPECT_LT(p.solution->samples.t.back(), 10 - 1) << "DKP arrives well before the goal time of 10 s";
    EXPECT_EQ(p.solution->samples.states.back().qd.norm(), 0);
  }
  // b, planned second, is not at the centre when a is there.
  const SampledTrajectory& a = team.plans[0].solution->samples;
  size_t centre = 0;
  for (size_t i = 0; i < a.t.size(); ++i)
    if (std::abs(a.states[i].q[0]) < std::abs(a.states[centre].q[0])) centre = i;
  EXPECT_GT(q_at(team.plans[1].solution->samples, a.t[centre]).norm(), 0.5) << "t = " << a.t[centre];
}

// Fails without DkpOptions::goal_rest_until: b's goal is the crossing's centre, which b reaches
// at 2.5 s, before a (planned first, starting at 3 s) passes it at about 6 s; resting there from
// that arrival would collide with a, which b's plan must see, so b arrives after a has passed,
// never "solved" with a team verification that fails.
TEST(TeamsDkp, AMemberArrivesOnlyWhereItCanRestWhileHigherRobotsStillMove) {
  Scene scene = load_scene(source_path("scenes/teams/crossing.xml"));
  scene.tasks[0].t_start = 3;
  scene.tasks[1].q_start = Eigen::Vector2d(0, -1.5);
  scene.tasks[1].q_goal = Eigen::Vector2d(0, 0);
  const TeamOptions options = dkp_team(scene, TeamRule::Seed001);
  PlanCache cache;
  const auto alone = plan_independently(whole_team(scene), options, cache);
  ASSERT_TRUE(alone[0]->solved() && alone[1]->solved());
  const TeamSolution team = plan_team(whole_team(scene), {0, 1}, options, cache);
  ASSERT_TRUE(team.plans[1].solution);
  EXPECT_FALSE(team.all_planned_solved && !team.verification.ok) << team.verification.first.message;
  ASSERT_TRUE(team.solved()) << status_text(*team.plans[1].solution) << ": " << team.plans[1].solution->plan.message;
  // When b arrives, a is more than a disk diameter past the centre.
  const double arrival = team.plans[1].solution->samples.t.back();
  EXPECT_GT(arrival, alone[1]->samples.t.back());
  EXPECT_GT(q_at(team.plans[0].solution->samples, arrival)[0], 0.5) << "arrival " << arrival;
}

// Fails if a DKP team run depends on anything but the seed, or if `tvplan verify --planner dkp`
// does not accept the team's files (arrivals before the goal time) while the plain verify,
// which asks for the goal time, does not.
TEST(TeamsDkp, TheSameSeedGivesByteIdenticalFilesAndVerifyAcceptsThem) {
  const fs::path d = out_dir();
  const std::string scene = source_path("scenes/teams/crossing.xml");
  for (const char* run_name : {"1", "2"}) {
    const Exec r = run(scene + " -q --no-render --planner dkp --seed 7 --priority-search randomized -o " +
                       (d / run_name).string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  for (const char* f : {"crossing.a.csv", "crossing.a.basepoints.csv", "crossing.b.csv", "crossing.b.basepoints.csv"}) {
    ASSERT_TRUE(fs::exists(d / "1" / f)) << f;
    EXPECT_EQ(slurp(d / "1" / f), slurp(d / "2" / f)) << f;
  }
  EXPECT_NE(slurp(d / "1" / "crossing.summary.json").find("\"planner\": \"dkp\""), std::string::npos);
  const std::string files = " " + (d / "1" / "crossing.a.csv").string() + " " + (d / "1" / "crossing.b.csv").string();
  const Exec ok = run("verify " + scene + files + " --planner dkp");
  EXPECT_EQ(ok.status, 0) << ok.output;
  const Exec strict = run("verify " + scene + files);
  EXPECT_EQ(strict.status, 1) << strict.output;
  EXPECT_NE(strict.output.find("the task [0, 10] s"), std::string::npos) << strict.output;
}

// Fails if a team member DKP cannot plan (not flat) is not refused as bad input naming the
// task's file:line, with exit 2 and no output.
TEST(TeamsDkp, AMemberThatIsNotFlatIsBadInput) {
  const fs::path d = out_dir();
  const std::string scene = source_path("tests/scenes/team_dkp_not_flat.xml");
  const Exec r = run(scene + " -q --no-render -o " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(scene + ":" + std::to_string(line_of(scene, "<task name=\"south_north\"")) +
                          ": team plan with --planner dkp: robot 'b' of task 'south_north' is not a flat robot"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "out"));
}
