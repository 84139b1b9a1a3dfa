// Tests of moving bodies from code (src/moving_bodies/moving_bodies.h): another robot's links
// following its planned trajectory as obstacles of a robot's collision world, their σ bound,
// and the robot at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "collision/collision.h"
#include "kinematics/kinematics.h"
#include "moving_bodies/moving_bodies.h"
#include "planner/solve.h"
#include "rating/collision_rating.h"
#include "rating/rating.h"
#include "sample_robots.h"
#include "verify/verify.h"

namespace tvplan {
namespace {

using sample::deg;

std::shared_ptr<const Trajectory> through(const RobotModel& robot, std::vector<BasePoint> points) {
  BasePointTrajectory bp;
  bp.points = std::move(points);
  return make_trajectory(TrajectoryType::CubicPointToPoint, bp, robot.dofs);
}

/// Robot A (planar arm in the plane z = 0 at the origin) sweeps from −90° to +90° about z over
/// [1 s, 3 s], passing the x axis at t = 2 s. Robot B (planar arm hung at (0.5, 0, 1) with its
/// joints about −y) swings its arm from pointing up (q1 = 90°) to pointing down (q1 = −90°),
/// crossing A's plane at (0.5 … 1.33, 0, 0), where A's arm lies at t = 2 s.
struct TwoArms {
  Scene scene;
  std::shared_ptr<const Trajectory> a_motion;
  std::vector<Obstacle> bodies;
  TwoArms() {
    RobotModel a = sample::planar_two_link_arm();
    a.name = "arm_a";
    sample::PlanarArmSpec spec;
    spec.X_WB = sample::translation(0.5, 0, 1) * sample::rot_x(deg(90));
    RobotModel b = sample::planar_two_link_arm(spec);
    b.name = "arm_b";
    scene.robots = {a, b};
    Task task;
    task.robot = 1;
    task.q_start = Eigen::Vector2d(deg(90), 0);
    task.t_start = 0;
    task.q_goal = Eigen::Vector2d(deg(-90), 0);
    task.t_goal = 6;
    scene.tasks = {task};
    scene.parameters.trajectory_type = TrajectoryType::CubicPointToPoint;
    a_motion = through(a, {{Eigen::Vector2d(deg(-90), 0), 1}, {Eigen::Vector2d(deg(90), 0), 3}});
    bodies = robot_as_moving_bodies(scene, 0, a_motion);
  }
  std::shared_ptr<const Trajectory> b_motion(std::vector<BasePoint> points) const {
    return through(scene.robots[1], std::move(points));
  }
  /// B goes down at once and stands in A's way when A sweeps past (t = 2 s).
  std::shared_ptr<const Trajectory> b_in_the_way() const {
    return b_motion({{Eigen::Vector2d(deg(90), 0), 0}, {Eigen::Vector2d(deg(-90), 0), 1.5}, {Eigen::Vector2d(deg(-90), 0), 6}});
  }
  /// B waits (arm up) until A has passed, then goes down after 3 s.
  std::shared_ptr<const Trajectory> b_waiting() const {
    return b_motion({{Eigen::Vector2d(deg(90), 0), 0},
                     {Eigen::Vector2d(deg(90), 0), 3.2},
                     {Eigen::Vector2d(deg(-90), 0), 4.7},
                     {Eigen::Vector2d(deg(-90), 0), 6}});
  }
};

double worst_rating(const CollisionWorld& world, const Trajectory& tr, double p) {
  CollisionRatingData data = make_collision_rating_data(world);
  double worst = 0;
  for (int s = 0; s < tr.num_sections(); ++s)
    worst = std::max(worst, rate_collision(world, data, tr, s, p, SafetyDistances::Exact).rating);
  return worst;
}

TEST(MovingBodies, AnotherRobotsTrajectoryIsAnObstacleInTime) {
  // Fails if the world ignores the extra bodies (B in A's way would be rated free) or places
  // them at the wrong time (B waiting for A would be rated in collision).
  TwoArms s;
  const double p = s.scene.parameters.precision;
  const CollisionWorld world = make_collision_world(s.scene, 1, s.bodies);
  ASSERT_EQ(world.num_obstacles(), 3);  // A's base, arm1, arm2
  EXPECT_EQ(world.num_scene_obstacles, 0);
  EXPECT_EQ(body_name(world, BodyId::obstacle(1)), "moving body 'arm_a.arm1'");

  const auto in_the_way = s.b_in_the_way();
  EXPECT_GT(worst_rating(world, *in_the_way, p), 0);
  CollisionRatingData data = make_collision_rating_data(world);
  const SectionCollision c = first_collision(world, data, *in_the_way, 1, p);
  EXPECT_EQ(c.status, SectionCollision::Status::Collision) << c.message;
  EXPECT_NEAR(c.t, 2, 0.1) << c.message;
  EXPECT_NE(c.message.find("moving body 'arm_a."), std::string::npos) << c.message;
  const VerifyResult bad = verify_trajectory(s.scene, 0, sample_trajectory(*in_the_way, 0.01), p, s.bodies);
  EXPECT_FALSE(bad.ok);
  // The same through the planner's rater.
  auto rater = make_section_rater(s.scene, 0, s.scene.parameters, s.bodies);
  EXPECT_GT(rater->rate_section(*in_the_way, 1, SafetyDistances::Exact).collision, 0);

  const auto waiting = s.b_waiting();
  EXPECT_EQ(worst_rating(world, *waiting, p), 0);
  for (int k = 0; k < waiting->num_sections(); ++k)
    EXPECT_EQ(first_collision(world, data, *waiting, k, p).status, SectionCollision::Status::Free) << k;
  const VerifyResult good = verify_trajectory(s.scene, 0, sample_trajectory(*waiting, 0.01), p, s.bodies);
  EXPECT_TRUE(good.ok) << (good.violations.empty() ? "" : good.violations[0].message);
  EXPECT_GT(good.intervals_checked, 500);

  // Without A, B in the way is free: the collision above is A's doing.
  const CollisionWorld alone = make_collision_world(s.scene, 1);
  EXPECT_EQ(worst_rating(alone, *in_the_way, p), 0);
}

TEST(MovingBodies, SolveAvoidsAnotherRobotsPlannedMotion) {
  // The planner through the library's one call. B is to stand with its arm down in A's plane
  // from 0 to 6 s; A's arm sweeps through it at about 2 s, so resting there collides and B has
  // to lift its arm out of the way in time. With A's motion among the problem's moving bodies
  // the solution must dodge, and its independent re-check (verify, against the same bodies)
  // must agree. Fails if solve() drops the moving bodies in the search or in the verification.
  TwoArms s;
  s.scene.tasks[0].q_start = Eigen::Vector2d(deg(-90), 0);
  s.scene.tasks[0].q_goal = Eigen::Vector2d(deg(-90), 0);
  const double p = s.scene.parameters.precision;
  const CollisionWorld world = make_collision_world(s.scene, 1, s.bodies);
  const auto resting = s.b_motion({{Eigen::Vector2d(deg(-90), 0), 0}, {Eigen::Vector2d(deg(-90), 0), 6}});
  ASSERT_GT(worst_rating(world, *resting, p), 0) << "resting in A's plane must meet A";

  PlanningProblem problem{&s.scene, 0, s.bodies};
  SolveOptions options;
  options.parameters = s.scene.parameters;
  const Solution solution = solve(problem, options);
  ASSERT_TRUE(solution.solved()) << status_text(solution);
  EXPECT_EQ(worst_rating(world, *solution.plan.trajectory, p), 0);
  // A denser re-check than the solution's own (1 ms instead of 10 ms) against A's motion.
  const VerifyResult dense = verify_trajectory(s.scene, 0, sample_trajectory(*solution.plan.trajectory, 0.001), p, s.bodies);
  EXPECT_TRUE(dense.ok) << (dense.violations.empty() ? "" : dense.violations[0].message);
}

TEST(MovingBodies, RobotAtRestIsStaticAtItsConfiguration) {
  // Fails if the bodies are not placed at forward kinematics of q or are not static.
  TwoArms s;
  const Eigen::Vector2d q(deg(30), deg(-40));
  const std::vector<Obstacle> bodies = robot_at_rest_bodies(s.scene, 0, q);
  KinematicsData kin = make_kinematics_data(s.scene.robots[0]);
  forward_kinematics(s.scene.robots[0], q, kin);
  ASSERT_EQ(bodies.size(), 3u);
  for (size_t l = 0; l < bodies.size(); ++l) {
    EXPECT_TRUE(bodies[l].is_static());
    EXPECT_EQ(bodies[l].sigma.translational, 0);
    EXPECT_TRUE(bodies[l].motion->pose(7).isApprox(kin.X_WL[l], 0)) << l;
  }
}

/// The largest origin speed and angular speed of link l between poses sampled dt apart over
/// [t0, t1] (chord over time: a lower bound of the true maxima, never above them).
MaxSpeed observed_speed(const Obstacle& body, double t0, double t1, double dt) {
  MaxSpeed m;
  Pose before = body.motion->pose(t0);
  for (double t = t0 + dt; t <= t1; t += dt) {
    const Pose now = body.motion->pose(t);
    m.translational = std::max(m.translational, (now.translation() - before.translation()).norm() / dt);
    const Eigen::AngleAxisd turn(Eigen::Matrix3d(now.linear() * before.linear().transpose()));
    m.rotational = std::max(m.rotational, std::abs(turn.angle()) / dt);
    before = now;
  }
  return m;
}

void check_sigma(const RobotModel& robot, uint64_t seed, int points) {
  std::mt19937_64 rng(seed);
  Scene scene;
  scene.robots = {robot};
  std::vector<BasePoint> bp;
  for (int k = 0; k < points; ++k) {
    Eigen::VectorXd q(robot.num_dofs());
    for (int d = 0; d < robot.num_dofs(); ++d) {
      const Dof& dof = robot.dofs[static_cast<size_t>(d)];
      const double lo = std::isfinite(dof.lower) ? dof.lower : -2, hi = std::isfinite(dof.upper) ? dof.upper : 2;
      q[d] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    bp.push_back({q, 1.0 + 0.7 * k});
  }
  const auto trajectory = through(robot, bp);
  const std::vector<Obstacle> bodies = robot_as_moving_bodies(scene, 0, trajectory);
  for (size_t l = 0; l < bodies.size(); ++l) {
    // Sampled beyond both ends too: the bodies rest there.
    const MaxSpeed seen = observed_speed(bodies[l], 0, trajectory->end_time() + 1, 1e-3);
    // Chords over a step never exceed the integral of the speed: only rounding, 1e-9 relative.
    EXPECT_LE(seen.translational, bodies[l].sigma.translational * (1 + 1e-9) + 1e-12)
        << robot.name << " link " << l << " seed " << seed;
    EXPECT_LE(seen.rotational, bodies[l].sigma.rotational * (1 + 1e-9) + 1e-12)
        << robot.name << " link " << l << " seed " << seed;
  }
}

TEST(MovingBodies, SigmaBoundsTheSampledSpeedOfEveryLink) {
  // Fails if σ is computed too small: a missing lever arm, joint or prismatic speed shows as a
  // sampled speed above it (the Puma's offsets and the gripper's prismatic jaws).
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    check_sigma(sample::puma560(), seed, 4);
    check_sigma(sample::branched_gripper_robot(), seed, 4);
    check_sigma(sample::planar_two_link_arm(), seed, 3);
  }
}

TEST(MovingBodies, SigmaIsTightForThePlanarArm) {
  // The second arm's origin moves on a circle of radius 0.7 m about joint 1: when joint 2
  // stands still, σ_t = 0.7·max|q̇1| is reached at the middle of the motion. Fails if σ is
  // made needlessly loose (or the sampling above could not see a too small σ).
  TwoArms s;
  const Obstacle& arm2 = s.bodies[2];
  const MaxSpeed seen = observed_speed(arm2, 0, 4, 1e-4);
  EXPECT_GT(seen.translational, 0.95 * arm2.sigma.translational);
  EXPECT_GT(seen.rotational, 0.95 * arm2.sigma.rotational);
  EXPECT_TRUE(s.bodies[0].is_static());  // the base does not move
  EXPECT_FALSE(arm2.is_static());
}

TEST(MovingBodies, SpeedWithinAnIntervalBoundsTheMotionThereAndIsZeroAtRest) {
  // Robot A's arm sweeps over [1 s, 3 s] and rests before and after (through()), and B's arm
  // sweeps in two sections, fast over [0 s, 1 s], slowly over [1 s, 5 s]. Fails if the bound
  // over an interval is not zero where the arm rests, misses the speed sampled within it, or is
  // not tighter than σ where the arm moves slowly (what the space-time A*'s margins rely on).
  TwoArms s;
  const Obstacle& arm2 = s.bodies[2];
  auto within = [](const Obstacle& o, double t0, double t1) { return max_speed_within(*o.motion, o.sigma, t0, t1); };
  EXPECT_EQ(within(arm2, 0, 0.9).translational, 0);
  EXPECT_EQ(within(arm2, 3.1, 10).rotational, 0);
  const MaxSpeed whole = within(arm2, 0, 4);
  EXPECT_EQ(whole.translational, arm2.sigma.translational);
  EXPECT_EQ(whole.rotational, arm2.sigma.rotational);
  const std::vector<Obstacle> b = robot_as_moving_bodies(
      s.scene, 1,
      s.b_motion({{Eigen::Vector2d(deg(90), 0), 0}, {Eigen::Vector2d(deg(0), 0), 1}, {Eigen::Vector2d(deg(-10), 0), 5}}));
  const Obstacle& b2 = b[2];
  const MaxSpeed slow = within(b2, 2, 4), fast = within(b2, 0.2, 0.8);
  EXPECT_LT(slow.translational, 0.5 * b2.sigma.translational);
  // Around t = 1 s, where B's arm stops between its sections (point to point), the speed and
  // the acceleration bound there leave little.
  EXPECT_LT(within(b2, 0.98, 1.02).translational, 0.2 * b2.sigma.translational);
  EXPECT_LE(fast.translational, b2.sigma.translational);
  for (const auto& [t0, t1] : {std::pair{2.0, 4.0}, std::pair{0.2, 0.8}, std::pair{0.5, 3.0}, std::pair{0.9, 1.1}, std::pair{0.98, 1.02}}) {
    const MaxSpeed bound = within(b2, t0, t1), seen = observed_speed(b2, t0, t1, 1e-4);
    EXPECT_LE(seen.translational, bound.translational * (1 + 1e-6)) << t0 << " .. " << t1;
    EXPECT_LE(seen.rotational, bound.rotational * (1 + 1e-6)) << t0 << " .. " << t1;
  }
  // Any other motion: its σ.
  const MaxSpeed given{0.7, 0.1};
  EXPECT_EQ(max_speed_within(*make_delayed_motion(arm2.motion, 10), given, 0, 1).translational, 0.7);
}

}  // namespace
}  // namespace tvplan
