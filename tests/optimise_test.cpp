// Optimisation after feasibility (optimise/optimise.h, issue 17 item 4).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dynamics/dynamics.h"
#include "io/io.h"
#include "kinematics/kinematics.h"
#include "optimise/optimise.h"
#include "verify/verify.h"

namespace tvplan {
namespace {

/// The demo's own parameters, sampled every 0.02 s (the tests' re-checks stay short).
SolveOptions demo_options(const Scene& scene) {
  SolveOptions so;
  so.parameters = scene.parameters;
  so.sample_dt = 0.02;
  return so;
}

TEST(Optimise, ParsesCriteriaWithWeights) {
  const std::vector<WeightedCriterion> c = parse_criteria("energy:2,length,even-load:0.5");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].criterion, Criterion::Energy);
  EXPECT_DOUBLE_EQ(c[0].weight, 2);
  EXPECT_EQ(c[1].criterion, Criterion::Length);
  EXPECT_DOUBLE_EQ(c[1].weight, 1);
  EXPECT_EQ(c[2].criterion, Criterion::EvenLoad);
  EXPECT_THROW(parse_criteria("speed"), InputError);
  EXPECT_THROW(parse_criteria("energy:-1"), InputError);
  EXPECT_THROW(parse_criteria(""), InputError);
}

// The demo's solution goes around the obstacle; shortening it in configuration space pulls it
// back into the obstacle, so the search meets candidates whose mandatory ratings are not zero.
// Every trajectory it accepts is re-checked here independently (samples, Newton–Euler efforts,
// verify_trajectory with exact safety distances) and must be valid; the criterion never rises.
// Bounded by a count of candidates, not a time. Fails if an infeasible candidate is accepted,
// or if none was ever refused (then the test would prove nothing).
TEST(Optimise, NeverAcceptsAnInfeasibleTrajectory) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/demo.xml");
  SolveOptions so = demo_options(scene);
  const PlanningProblem problem{&scene, 0, {}};
  const Solution feasible = solve(problem, so);
  ASSERT_TRUE(feasible.solved());
  OptimiseOptions o;
  o.criteria = parse_criteria("length");
  o.budget = 1e6;  // the candidate count bounds it
  o.max_candidates = 400;
  o.keep_history = true;
  const OptimiseResult r = optimise(problem, so, feasible, o);
  EXPECT_GT(r.infeasible, 0);
  EXPECT_GT(r.accepted, 0);
  EXPECT_LE(r.after[0], r.before[0]);
  EXPECT_LE(r.weighted_after, r.weighted_before);
  ASSERT_EQ(static_cast<long long>(r.history.size()), r.accepted);
  const RobotModel& robot = scene.robots[0];
  VerifyOptions vo;
  vo.precision = so.parameters.precision;
  vo.trajectory_type = so.parameters.trajectory_type;
  for (const BasePointTrajectory& bp : r.history) {
    SampledTrajectory s = sample_trajectory(*make_trajectory(so.parameters.trajectory_type, bp, robot.dofs), 0.02);
    add_efforts(robot, scene.gravity, s);
    const VerifyResult v = verify_trajectory(scene, 0, s, vo);
    EXPECT_TRUE(v.ok) << bp.points.size() << " base points";
  }
  EXPECT_TRUE(r.solution.solved());
  EXPECT_FALSE(r.reverted);
}

/// industrial-loading planned with its own parameters, and energy optimisation from that plan
/// bounded by a count of candidates, not a time.
class OptimiseIndustrial : public ::testing::Test {
 protected:
  void SetUp() override {
    so.parameters = scene.parameters;
    feasible = solve(problem(), so);
    ASSERT_TRUE(feasible.solved());
  }
  PlanningProblem problem() const { return {&scene, 0, {}}; }
  OptimiseResult optimise_energy(long long max_candidates, bool keep_history) {
    OptimiseOptions o;
    o.criteria = parse_criteria("energy");
    o.budget = 1e6;  // the candidate count bounds it
    o.max_candidates = max_candidates;
    o.keep_history = keep_history;
    return optimise(problem(), so, feasible, o);
  }
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/industrial-loading.xml");
  SolveOptions so;
  Solution feasible;
};

// The global moves (corner paths from start to goal) reach a path the local steps do not: on
// industrial-loading the planned path's 13.45 J of joint work falls by more than 15 % with the
// 75 corner paths and a few local candidates (bounded by count, not time); the result verifies.
TEST_F(OptimiseIndustrial, GlobalMovesLowerTheIndustrialEnergy) {
  const OptimiseResult r = optimise_energy(80, false);
  EXPECT_GE(r.global_accepted, 1);
  EXPECT_GT(r.infeasible, 0);  // the best-ranked corner paths run into the guard panels
  EXPECT_LT(r.after[0], 0.85 * r.before[0]) << r.before[0] << " -> " << r.after[0];
  EXPECT_TRUE(r.solution.solved());
  EXPECT_TRUE(r.solution.verification.ok);
  EXPECT_FALSE(r.reverted);
}

// Issue 17 item 5's energy target: the held corner paths (the wrist holding the gripper down
// while the lifting joints move) reach −20 % in the global phase alone; counted, not timed.
TEST_F(OptimiseIndustrial, HeldCornerPathsKeepTheGripperDownAndSaveAFifth) {
  const OptimiseResult r = optimise_energy(40, true);  // the 31 held corner paths and a few local steps
  ASSERT_GE(r.global_accepted, 1);
  EXPECT_LT(r.after[0], 0.8 * r.before[0]) << r.before[0] << " -> " << r.after[0];
  EXPECT_TRUE(r.solution.verification.ok);
  EXPECT_FALSE(r.reverted);
  // The corner path taken (the first accepted): at its inner base points the gripper's axis
  // that points down at the start points down within a degree.
  const RobotModel& robot = scene.robots[0];
  const BasePointTrajectory& held = r.history.front();
  ASSERT_GE(held.points.size(), 3u);
  KinematicsData kin = make_kinematics_data(robot);
  forward_kinematics(robot, held.points.front().q, kin);
  int axis = 0;
  (kin.X_WL.back().linear().transpose() * Eigen::Vector3d::UnitZ()).cwiseAbs().maxCoeff(&axis);
  const Eigen::Vector3d start_axis = kin.X_WL.back().linear().col(axis);
  EXPECT_GT(std::abs(start_axis.z()), 0.99);
  for (size_t k = 1; k + 1 < held.points.size(); ++k) {
    forward_kinematics(robot, held.points[k].q, kin);
    EXPECT_GT(kin.X_WL.back().linear().col(axis).dot(start_axis), std::cos(M_PI / 180)) << "base point " << k;
  }
}

// A corner path is taken on its coarse samples' criterion and rated on the output's samples only
// by the re-check (the global phase alone: the 31 held corner paths, then the count ends it).
// What the result reports must be the criterion of the samples it returns, below the input's;
// fails if the coarse value were reported, or if a path not lower were returned.
TEST_F(OptimiseIndustrial, ACornerPathTakenOnCoarseSamplesIsRatedOnTheReturnedSamples) {
  const OptimiseResult r = optimise_energy(31, false);
  ASSERT_EQ(r.global_accepted, 1);
  EXPECT_EQ(r.stopped_by, "candidates");
  EXPECT_FALSE(r.not_lower);
  ASSERT_TRUE(r.solution.solved());
  const std::vector<double> returned = criterion_values(scene, 0, {}, r.solution.samples, r.solution.plan.base_points,
                                                        parse_criteria("energy"), 0.05);
  EXPECT_DOUBLE_EQ(r.after[0], returned[0]);
  EXPECT_LT(r.after[0], 0.8 * r.before[0]);
  // The samples are those of the returned base points (made once, for the re-check).
  SampledTrajectory again = sample_trajectory(*r.solution.plan.trajectory, so.sample_dt);
  ASSERT_EQ(again.t, r.solution.samples.t);
}

// A budget that cannot cover a rating on the output's samples (it costs about what sampling the
// plan did, Solution::sample_cpu_seconds) ends the search before one is started; the corner
// path found in the budget is still returned, rated by the re-check.
TEST_F(OptimiseIndustrial, AShortBudgetStartsNoRatingOnTheOutputsSamples) {
  ASSERT_GT(feasible.sample_cpu_seconds, 0);
  Solution costly = feasible;
  costly.sample_cpu_seconds = 1e3;  // no budget covers it
  OptimiseOptions o;
  o.criteria = parse_criteria("energy");
  o.budget = 100;  // less than the sampling is said to cost
  const OptimiseResult r = optimise(problem(), so, costly, o);
  EXPECT_EQ(r.stopped_by, "budget");
  EXPECT_EQ(r.accepted, 1);  // the corner path, taken on coarse samples
  EXPECT_LT(r.search_seconds, 10.0);
  EXPECT_TRUE(r.solution.solved());
  EXPECT_LT(r.after[0], 0.8 * r.before[0]);
}

// The probes before a candidate's full rating (OptimiseOptions::probe) refuse only what the
// full rating would: with and without them the same candidates are refused and the same
// trajectory is returned, and they refuse most of the corner paths that collide. Fails if a
// probe refused a feasible candidate (or accepted one: the full rating follows every probe).
TEST_F(OptimiseIndustrial, ProbesRefuseOnlyWhatTheFullRatingRefuses) {
  for (const long long candidates : {31LL, 60LL}) {
    OptimiseOptions o;
    o.criteria = parse_criteria("energy");
    o.budget = 1e6;
    o.max_candidates = candidates;
    o.keep_history = true;
    const OptimiseResult probed = optimise(problem(), so, feasible, o);
    o.probe = false;
    const OptimiseResult full = optimise(problem(), so, feasible, o);
    EXPECT_EQ(full.probed_out, 0);
    EXPECT_GT(probed.probed_out, probed.infeasible / 2) << candidates;
    EXPECT_EQ(probed.infeasible, full.infeasible) << candidates;
    EXPECT_EQ(probed.accepted, full.accepted) << candidates;
    ASSERT_EQ(probed.history.size(), full.history.size());
    for (size_t k = 0; k < probed.history.size(); ++k)
      for (size_t i = 0; i < probed.history[k].points.size(); ++i)
        EXPECT_EQ(probed.history[k].points[i].q, full.history[k].points[i].q) << candidates << " " << k << " " << i;
    EXPECT_EQ(probed.after, full.after) << candidates;
  }
}

}  // namespace
// SolveOptions::defer_verification: solve() leaves a solved plan sampled but not re-checked,
// and verify_solution() finishes it to the same verdict and samples as solve()'s own re-check.
// Fails if the deferred plan counts as solved before its re-check, or if finishing it differs.
TEST(Optimise, ADeferredReCheckIsFinishedToTheSameVerdict) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/demo.xml");
  SolveOptions so = demo_options(scene);
  const PlanningProblem problem{&scene, 0, {}};
  const Solution checked = solve(problem, so);
  ASSERT_TRUE(checked.solved());
  so.defer_verification = true;
  Solution deferred = solve(problem, so);
  EXPECT_TRUE(deferred.verification_pending);
  EXPECT_FALSE(deferred.verified);
  EXPECT_FALSE(deferred.solved());
  EXPECT_EQ(status_text(deferred), "solved (re-check pending)");
  ASSERT_EQ(deferred.samples.t, checked.samples.t);
  verify_solution(problem, so, TerminationCondition::never(), deferred);
  EXPECT_FALSE(deferred.verification_pending);
  EXPECT_TRUE(deferred.solved());
  EXPECT_EQ(deferred.verification.intervals_checked, checked.verification.intervals_checked);
  EXPECT_EQ(deferred.verification.bisection_steps, checked.verification.bisection_steps);
}

// The optimisation from a plan whose re-check is pending: with no candidate accepted it returns
// the plan re-checked (solved), and with candidates accepted the best re-checked; either way
// what it returns is solved, and it is the same trajectory as from the checked plan.
TEST_F(OptimiseIndustrial, TakesOverThePlansReCheckAndReturnsASolvedTrajectory) {
  SolveOptions deferred_options = so;
  deferred_options.defer_verification = true;
  const Solution pending = solve(problem(), deferred_options);
  ASSERT_TRUE(pending.verification_pending);
  for (const long long candidates : {0LL, 40LL}) {
    OptimiseOptions o;
    o.criteria = parse_criteria("energy");
    o.budget = 1e6;
    o.max_candidates = candidates;
    const OptimiseResult from_pending = optimise(problem(), deferred_options, pending, o);
    const OptimiseResult from_checked = optimise(problem(), so, feasible, o);
    EXPECT_TRUE(from_pending.solution.solved()) << candidates;
    EXPECT_FALSE(from_pending.solution.verification_pending) << candidates;
    EXPECT_EQ(from_pending.accepted, from_checked.accepted) << candidates;
    EXPECT_EQ(from_pending.solution.samples.t, from_checked.solution.samples.t) << candidates;
    ASSERT_EQ(from_pending.solution.plan.base_points.points.size(), from_checked.solution.plan.base_points.points.size());
    for (size_t k = 0; k < from_pending.solution.plan.base_points.points.size(); ++k)
      EXPECT_EQ(from_pending.solution.plan.base_points.points[k].q, from_checked.solution.plan.base_points.points[k].q);
    if (candidates > 0) {
      EXPECT_GT(from_pending.accepted, 0);
    }
  }
  // Not solved and not pending: refused.
  Solution unsolved = pending;
  unsolved.verification_pending = false;
  OptimiseOptions o;
  o.criteria = parse_criteria("energy");
  EXPECT_THROW(optimise(problem(), so, unsolved, o), InputError);
}

}  // namespace tvplan
