// verify (verify.h) and the limit rating (limit_rating.h) on a prismatic track with velocity
// 1 m/s and acceleration 2 m/s² limits: every kind of violation with its worst instance and a
// count, the effort column against the limits and against Newton–Euler, bounded on hostile
// samples, and the planner keeping the limits by rating them.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "dynamics/dynamics.h"
#include "io/io.h"
#include "planner/solve.h"
#include "rating/limit_rating.h"
#include "verify/verify.h"

namespace tvplan {
namespace {

/// A carriage on a 4 m vertical track (the joint's z axis) (v ≤ 1 m/s, a ≤ 2 m/s², 100 N), moving 0 → `goal` m in [0, t_goal] s.
Scene track_scene(const std::string& type, double goal, double t_goal) {
  const std::string xml = R"(<scene>
  <parameters trajectory_type=")" + type + R"(" precision="0.01" step_size_prismatic="0.05"/>
  <robot name="track">
    <link name="rail"><box size="0.05 0.05 4.2" xyz="0 0.2 2"/></link>
    <link name="carriage"><box size="0.2 0.2 0.1" xyz="0 0 0.05"/><inertial mass="5"/></link>
    <joint name="z" type="prismatic" parent="rail" child="carriage">
      <limit lower="0" upper="4" effort="100" velocity="1.0" acceleration="2.0"/>
    </joint>
  </robot>
  <obstacle name="wall"><box size="0.1 2 2" xyz="0 0 0"/><pose x="-1" y="0" z="1" yaw="0"/></obstacle>
  <task name="move" robot="track">
    <start t="0" q="0"/>
    <goal t=")" + std::to_string(t_goal) + R"(" q=")" + std::to_string(goal) + R"("/>
  </task>
</scene>)";
  return parse_scene(xml, "track.xml");
}

SampledTrajectory straight(const Scene& scene, TrajectoryType type, double dt) {
  const Task& task = scene.tasks[0];
  BasePointTrajectory bp{{{task.q_start, task.t_start}, {task.q_goal, task.t_goal}}};
  return sample_trajectory(*make_trajectory(type, bp, scene.robots[0].dofs), dt);
}

/// Two samples at rest, 0 m at t = 0 and 1 m at t = 10⁹ s: no motion within the bounds joins
/// them, and their interval is far longer than any collision check could bisect.
SampledTrajectory resting_samples_far_apart() {
  SampledTrajectory s;
  s.t = {0, 1e9};
  for (double q : {0.0, 1.0}) {
    TrajectoryState st;
    st.q = st.qd = st.qdd = Eigen::VectorXd::Zero(1);
    st.q[0] = q;
    s.states.push_back(st);
  }
  return s;
}

const Violation* find(const VerifyResult& r, Violation::Kind k) {
  for (const Violation& v : r.violations)
    if (v.kind == k) return &v;
  return nullptr;
}

// The cubic moving 1.5 m in 1.6 s peaks at 1.5·1.5/1.6 = 1.41 m/s and 6·1.5/1.6² = 3.52 m/s².
// Fails if verify ignores accelerations, reports only the first violation, or counts wrongly.
TEST(Verify, ReportsEveryKindWithItsWorstInstantAndCount) {
  const Scene scene = track_scene("cubic_point_to_point", 1.5, 1.6);
  const SampledTrajectory s = straight(scene, TrajectoryType::CubicPointToPoint, 0.01);
  const VerifyResult r = verify_trajectory(scene, 0, s, 0.01);
  EXPECT_FALSE(r.ok);
  long long fast = 0, hard = 0;
  double vmax = 0, amax = 0, t_vmax = 0;
  for (size_t i = 0; i < s.t.size(); ++i) {
    const double v = std::abs(s.states[i].qd[0]), a = std::abs(s.states[i].qdd[0]);
    fast += v > 1.0 * (1 + kLimitTolerance);
    hard += a > 2.0 * (1 + kLimitTolerance);
    if (v > vmax) vmax = v, t_vmax = s.t[i];
    amax = std::max(amax, a);
  }
  const Violation* vel = find(r, Violation::Kind::Velocity);
  const Violation* acc = find(r, Violation::Kind::Acceleration);
  ASSERT_TRUE(vel && acc);
  EXPECT_EQ(vel->count, fast);
  EXPECT_EQ(acc->count, hard);
  EXPECT_GT(fast, 1);
  EXPECT_DOUBLE_EQ(std::abs(vel->worst), vmax);
  EXPECT_DOUBLE_EQ(vel->t, t_vmax);
  EXPECT_NEAR(vel->excess, vmax / 1.0 - 1, 1e-12);
  EXPECT_DOUBLE_EQ(std::abs(acc->worst), amax);
  EXPECT_NE(vel->message.find("worst of"), std::string::npos) << vel->message;
}

// Fails if the effort column is ignored (1e308 "valid") or compared with a loose tolerance.
TEST(Verify, ChecksTheEffortColumnAgainstLimitsAndDynamics) {
  const Scene scene = track_scene("bang_bang_point_to_point", 1.0, 3.0);
  SampledTrajectory s = straight(scene, TrajectoryType::BangBangPointToPoint, 0.01);
  add_efforts(scene.robots[0], scene.gravity, s);
  const VerifyResult good = verify_trajectory(scene, 0, s, 0.01);
  EXPECT_TRUE(good.ok) << (good.violations.empty() ? "" : good.violations[0].message);
  s.effort[100][0] = 1e308;
  s.effort[200][0] *= 1.001;  // within the limit, but not what the motion needs
  const VerifyResult bad = verify_trajectory(scene, 0, s, 0.01);
  const Violation* over = find(bad, Violation::Kind::Effort);
  const Violation* mismatch = find(bad, Violation::Kind::EffortMismatch);
  ASSERT_TRUE(over && mismatch);
  EXPECT_EQ(over->count, 1);
  EXPECT_DOUBLE_EQ(over->t, s.t[100]);
  EXPECT_EQ(mismatch->count, 2);
  EXPECT_DOUBLE_EQ(mismatch->t, s.t[100]);  // the worst of the two
}

// Fails (hangs, or takes seconds) if a 1e308 speed feeds the collision bisection.
TEST(Verify, AHugeVelocityIsReportedQuickly) {
  const Scene scene = track_scene("bang_bang_point_to_point", 1.0, 3.0);
  SampledTrajectory s = straight(scene, TrajectoryType::BangBangPointToPoint, 0.01);
  s.states[150].qd[0] = 1e308;
  const auto t0 = std::chrono::steady_clock::now();
  const VerifyResult r = verify_trajectory(scene, 0, s, 0.01);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  EXPECT_TRUE(find(r, Violation::Kind::Velocity));
  const Violation* jump = find(r, Violation::Kind::Continuity);
  ASSERT_TRUE(jump);
  EXPECT_EQ(jump->count, 2);  // the intervals before and after the sample
  EXPECT_FALSE(find(r, Violation::Kind::Budget));
}

// Fails if verify hangs on an interval of 10⁹ s: it must stop at the budget and say so.
TEST(Verify, AHugeIntervalStopsAtTheBudget) {
  const Scene scene = track_scene("bang_bang_point_to_point", 1.0, 3.0);
  const SampledTrajectory s = resting_samples_far_apart();
  const auto t0 = std::chrono::steady_clock::now();
  const VerifyResult r = verify_trajectory(scene, 0, s, 0.01);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_FALSE(r.ok);
  EXPECT_LE(r.bisection_steps, kVerifyBisectionBudget + kVerifyStepsPerInterval);
}

// A termination condition that says stop ends the collision check with a "not verified"
// violation at once, instead of running the whole budget. Fails if verify ignores
// VerifyOptions::termination (it would then spend the budget of the test above).
TEST(Verify, AStopConditionEndsTheCollisionCheck) {
  const Scene scene = track_scene("bang_bang_point_to_point", 1.0, 3.0);
  const SampledTrajectory s = resting_samples_far_apart();
  VerifyOptions options;
  options.precision = 0.01;
  options.trajectory_type = TrajectoryType::BangBangPointToPoint;
  options.termination = TerminationCondition::after(0);
  const VerifyResult r = verify_trajectory(scene, 0, s, options);
  EXPECT_FALSE(r.ok);
  const Violation* stopped = find(r, Violation::Kind::Budget);
  ASSERT_NE(stopped, nullptr);
  EXPECT_NE(stopped->message.find("stopped"), std::string::npos) << stopped->message;
  EXPECT_LE(r.bisection_steps, 64);
}

// Fails if a denormal time step gets through (it gave a false collision at t = 5e-321).
TEST(Verify, ADenormalTimeStepIsAnInputError) {
  const Scene scene = track_scene("bang_bang_point_to_point", 1.0, 3.0);
  SampledTrajectory s = straight(scene, TrajectoryType::BangBangPointToPoint, 0.01);
  s.t.insert(s.t.begin() + 1, 5e-321);
  s.states.insert(s.states.begin() + 1, s.states.front());
  try {
    verify_trajectory(scene, 0, s, 0.01);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1 at t = "), std::string::npos) << e.what();
  }
}

// The issue's case: the straight bang-bang path profile moving 2 m in 3 s peaks at 4/3 m/s on
// a 1 m/s track. The planner must find a trajectory that keeps both limits, checked here by
// sampling every 1 ms apart from the rating. Fails if the limit rating is not mandatory.
TEST(LimitRating, ThePlannerKeepsVelocityAndAccelerationLimits) {
  const Scene scene = track_scene("bang_bang_path", 2.0, 3.0);
  const SampledTrajectory before = straight(scene, TrajectoryType::BangBangPath, 0.001);
  double v_before = 0;
  for (const auto& st : before.states) v_before = std::max(v_before, std::abs(st.qd[0]));
  ASSERT_GT(v_before, 1.2);  // the straight trajectory needs more than the limit
  SolveOptions options;
  options.parameters = scene.parameters;
  options.search.termination = TerminationCondition::after(20.0);
  const Solution solution = solve(PlanningProblem{&scene, 0, {}}, options);
  ASSERT_TRUE(solution.solved()) << status_text(solution) << " " << solution.plan.message;
  const SampledTrajectory dense = sample_trajectory(*solution.plan.trajectory, 0.001);
  for (size_t i = 0; i < dense.t.size(); ++i) {
    EXPECT_LE(std::abs(dense.states[i].qd[0]), 1.0 * (1 + kLimitTolerance)) << "t = " << dense.t[i];
    EXPECT_LE(std::abs(dense.states[i].qdd[0]), 2.0 * (1 + kLimitTolerance)) << "t = " << dense.t[i];
  }
}

}  // namespace
}  // namespace tvplan
