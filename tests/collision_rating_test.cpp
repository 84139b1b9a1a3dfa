// Tests of the collision rating of trajectory sections (src/rating/collision_rating.h):
// the safety distances of section 7.3 against measured motion, rateCollision (7.4) on sweeps
// into and past static and moving obstacles, grading, statistics, first-collision messages.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/io.h"
#include "kinematics/kinematics.h"
#include "model/build.h"
#include "rating/collision_rating.h"
#include "sample_robots.h"

namespace tvplan {
namespace {

using sample::translation;

Shape box_at(const Eigen::Vector3d& size, const Pose& X_FS = Pose::Identity()) {
  return sample::box_shape_at(size, X_FS);
}

Obstacle static_box(const std::string& name, const Eigen::Vector3d& size, const Pose& X_WO) {
  Obstacle o;
  o.name = name;
  o.shapes = {box_at(size)};
  o.motion = make_static_motion(X_WO);
  return o;
}

/// A box moving through keyframes (piecewise linear pose coordinates), σ exact.
Obstacle moving_box(const std::string& name, const Eigen::Vector3d& size, std::vector<Keyframe> keys) {
  Obstacle o;
  o.name = name;
  o.shapes = {box_at(size)};
  o.sigma = keyframe_max_speed(keys);
  o.motion = make_keyframe_motion(std::move(keys), 0);
  return o;
}

Keyframe key(double t, double x, double y, double z, double yaw = 0) {
  Keyframe k;
  k.t = t;
  k.pose.x = x;
  k.pose.y = y;
  k.pose.z = z;
  k.pose.yaw = yaw;
  return k;
}

/// Scene with the planar 2-link arm (link 1: 0.7 m, link 2: 0.6 m along x, 5 cm square).
struct ArmScene {
  Scene scene;
  std::unique_ptr<CollisionWorld> world;
  std::unique_ptr<CollisionRatingData> data;
  /// `base_box`: the base link gets a 10 cm cube at its origin (it has no shape otherwise).
  explicit ArmScene(std::vector<Obstacle> obstacles, bool base_box = false) {
    scene.robots.push_back(sample::planar_two_link_arm());
    if (base_box) scene.robots[0].links[0].shapes.push_back(sample::box_shape({0.1, 0.1, 0.1}, {0, 0, 0}));
    scene.obstacles = std::move(obstacles);
    world = std::make_unique<CollisionWorld>(make_collision_world(scene, 0));
    data = std::make_unique<CollisionRatingData>(make_collision_rating_data(*world));
  }
  std::unique_ptr<Trajectory> straight(const Eigen::Vector2d& q0, double t0, const Eigen::Vector2d& q1, double t1,
                                       TrajectoryType type = TrajectoryType::CubicPointToPoint) const {
    BasePointTrajectory bp;
    bp.points = {{q0, t0}, {q1, t1}};
    return make_trajectory(type, bp, scene.robots[0].dofs);
  }
  /// Dense plain-FCL check of section 0: does any sample collide?
  bool dense_collides(const Trajectory& tr, int samples) {
    KinematicsData kin = make_kinematics_data(scene.robots[0]);
    TrajectoryState st;
    for (int i = 0; i <= samples; ++i) {
      const double t = tr.start_time() + (tr.end_time() - tr.start_time()) * i / samples;
      tr.evaluate(t, st);
      forward_kinematics(scene.robots[0], st.q, kin);
      place_bodies(*world, data->collision, kin.X_WL, t);
      if (in_collision(*world, data->collision)) return true;
    }
    return false;
  }
};

// ---- safety distances (section 7.3) ---------------------------------------------------------

/// Largest displacement of any vertex of link l between the configurations of two FK results.
double vertex_displacement(const CollisionWorld& w, int l, const KinematicsData& a, const KinematicsData& b) {
  double m = 0;
  for (const Shape& s : w.scene->robots[0].links[static_cast<size_t>(l)].shapes)
    for (const Eigen::Vector3d& v : s.mesh.vertices) {
      const Eigen::Vector3d p = s.X_FS * v;
      m = std::max(m, (a.X_WL[static_cast<size_t>(l)] * p - b.X_WL[static_cast<size_t>(l)] * p).norm());
    }
  return m;
}

void check_link_chain_bound(const RobotModel& robot, uint64_t seed) {
  Scene scene;
  scene.robots.push_back(robot);
  const CollisionWorld w = make_collision_world(scene, 0);
  const CollisionRatingData data = make_collision_rating_data(w);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const RobotModel& r = scene.robots[0];
  const int n = r.num_dofs();
  KinematicsData mid = make_kinematics_data(r), other = make_kinematics_data(r);
  int binding = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Eigen::VectorXd qm(n), lo(n), hi(n), q(n);
    const double scale = trial % 3 == 0 ? 2.0 : 0.3;  // some boxes wider than π for revolute joints
    for (int k = 0; k < n; ++k) {
      const Dof& d = r.dofs[static_cast<size_t>(k)];
      const double a = std::isfinite(d.lower) ? d.lower : -3, b = std::isfinite(d.upper) ? d.upper : 3;
      qm[k] = a + (b - a) * u(rng);
      lo[k] = std::max(a, qm[k] - scale * (b - a) * u(rng) / 2);
      hi[k] = std::min(b, qm[k] + scale * (b - a) * u(rng) / 2);
    }
    std::vector<double> D;
    link_chain_safety_distances(w, data, qm, lo, hi, D);
    forward_kinematics(r, qm, mid);
    for (int sample = 0; sample < 40; ++sample) {
      for (int k = 0; k < n; ++k) {
        // corners of the box half the time: the extremes are where the bound is tightest
        const double x = u(rng);
        q[k] = sample % 2 ? (x < 0.5 ? lo[k] : hi[k]) : lo[k] + (hi[k] - lo[k]) * x;
      }
      forward_kinematics(r, q, other);
      for (int l = 0; l < r.num_links(); ++l) {
        const double moved = vertex_displacement(w, l, mid, other);
        EXPECT_LE(moved, D[static_cast<size_t>(l)] + 1e-12) << "link " << l << " trial " << trial;  // rounding
        if (moved > 0.5 * D[static_cast<size_t>(l)]) ++binding;
      }
    }
  }
  // The bound is not vacuous: a fair share of samples move by more than half of it.
  EXPECT_GT(binding, 50) << "seed " << seed;
}

TEST(CollisionSafetyDistance, LinkChainBoundCoversEveryMotionPuma) {
  const uint64_t seed = 11;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  check_link_chain_bound(sample::puma560(), seed);
}

TEST(CollisionSafetyDistance, LinkChainBoundCoversPrismaticAndDependentJoints) {
  const uint64_t seed = 12;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  check_link_chain_bound(sample::branched_gripper_robot(), seed);
}

TEST(CollisionSafetyDistance, LinkChainBoundOfThePlanarArmInClosedForm) {
  // Section 7.3, Figure 7.10: D_1 = √(2(1 − cos Δυ_1))·e_1, D_2 = √(2(1 − cos Δυ_1))·(e_1 + e_2) +
  // √(2(1 − cos Δυ_2))·e_2. Here e_1 is link 1's vertex radius for D_1, and the joint-2 offset
  // 0.7 m plus link 2's vertex radius for D_2.
  ArmScene s({});
  const double d1 = 30 * M_PI / 180, d2 = 20 * M_PI / 180;
  Eigen::VectorXd qm(2), lo(2), hi(2);
  qm << 0.1, -0.2;
  lo << qm[0] - d1, qm[1] - d2 / 2;
  hi << qm[0] + d1 / 2, qm[1] + d2;
  std::vector<double> D;
  link_chain_safety_distances(*s.world, *s.data, qm, lo, hi, D);
  const double e1 = std::sqrt(0.7 * 0.7 + 2 * 0.025 * 0.025), e2 = std::sqrt(0.6 * 0.6 + 2 * 0.025 * 0.025);
  const double c1 = std::sqrt(2 * (1 - std::cos(d1))), c2 = std::sqrt(2 * (1 - std::cos(d2)));
  EXPECT_EQ(D[0], 0);  // the base does not move
  EXPECT_NEAR(D[1], c1 * e1, 1e-12);
  EXPECT_NEAR(D[2], c1 * (0.7 + e2) + c2 * e2, 1e-12);
}

TEST(CollisionSafetyDistance, ObstacleBoundCoversKeyframeMotion) {
  // A box turning (yaw) and translating between keyframes; its vertices may not move from
  // their place at the middle of any interval by more than the σ bound of section 7.3.
  std::vector<Keyframe> keys = {key(0, 0, 0, 0, 0), key(1, 0.3, -0.2, 0.1, 1.0), key(2, 0.1, 0.4, 0.0, -0.5),
                                key(4, 0.0, 0.0, 0.5, 2.5)};
  Obstacle ob = moving_box("spinner", {0.4, 0.2, 0.1}, keys);
  ob.shapes[0].X_FS = translation(0.3, 0, 0);  // off the origin: rotation moves it most
  Scene scene;
  scene.robots.push_back(sample::planar_two_link_arm());
  scene.obstacles = {ob};
  const CollisionWorld w = make_collision_world(scene, 0);
  const uint64_t seed = 13;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  int binding = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double tm = 4 * u(rng), h = 0.5 * u(rng) * u(rng);
    const double bound = obstacle_safety_distance(w.obstacles[0], h);
    const Pose X_m = ob.motion->pose(tm);
    for (int k = 0; k <= 10; ++k) {
      const Pose X = ob.motion->pose(tm - h + 2 * h * k / 10);
      double moved = 0;
      for (const Eigen::Vector3d& v : ob.shapes[0].mesh.vertices) {
        const Eigen::Vector3d p = ob.shapes[0].X_FS * v;
        moved = std::max(moved, (X * p - X_m * p).norm());
      }
      EXPECT_LE(moved, bound + 1e-12) << "tm " << tm << " h " << h;  // rounding
      if (moved > 0.5 * bound) ++binding;
    }
  }
  EXPECT_GT(binding, 100);
}

// ---- rateCollision (section 7.4) ------------------------------------------------------------

TEST(CollisionSectionRating, SweepThroughObstacleRatesAboveZeroAndPastItZero) {
  // The straight arm (reach 1.3 m) turns about the base; a cube at radius 1.08 m, angle 0.59 rad.
  ArmScene s({static_box("cube", {0.2, 0.2, 0.2}, translation(0.9, 0.6, 0))});
  const double p = 0.01;
  for (SafetyDistances mode : {SafetyDistances::Exact, SafetyDistances::Approximate}) {
    auto through = s.straight({-0.5, 0}, 0, {1.2, 0}, 2);
    const CollisionRatingResult hit = rate_collision(*s.world, *s.data, *through, 0, p, mode);
    EXPECT_GT(hit.rating, 0);
    EXPECT_GT(hit.statistics.rated_tests, 0);
    EXPECT_GT(hit.statistics.max_depth, 3);  // found only after bisection
    // Turning the other way never comes near the cube.
    auto away = s.straight({-0.5, 0}, 0, {-2.0, 0.5}, 2);
    const CollisionRatingResult miss = rate_collision(*s.world, *s.data, *away, 0, p, mode);
    EXPECT_EQ(miss.rating, 0);
    EXPECT_FALSE(s.dense_collides(*away, 400));
    EXPECT_TRUE(s.dense_collides(*through, 400));
  }
}

TEST(CollisionSectionRating, RatingGrowsWithPenetration) {
  // The arm turns from −0.5 rad to θ_g; the cube's near face is reached at about 0.44 rad.
  // A farther θ_g pushes the arm deeper into the cube: the rating must grow (graded), and a
  // θ_g short of the cube by more than p rates 0. The rating is a maximum over instants at
  // most p of movement apart, so it may lag the true maximum by about that: tolerance 2p.
  ArmScene s({static_box("cube", {0.2, 0.2, 0.2}, translation(0.9, 0.6, 0))});
  const double p = 0.005;
  double last = -1;
  std::vector<double> ratings;
  for (double goal = 0.30; goal <= 0.80; goal += 0.05) {
    auto tr = s.straight({-0.5, 0}, 0, {goal, 0}, 2);
    const double r = rate_collision(*s.world, *s.data, *tr, 0, p, SafetyDistances::Exact).rating;
    ratings.push_back(r);
    EXPECT_GE(r, last - 2 * p) << "goal " << goal;
    last = std::max(last, r);
  }
  EXPECT_EQ(ratings.front(), 0);          // 0.30 rad: well short of the cube
  EXPECT_GT(ratings.back(), ratings[4]);  // deeper at 0.80 than at 0.50
}

TEST(CollisionSectionRating, MovingObstacleAcrossTheRestingArm) {
  // The arm rests straight along x (start = goal). A cube slides along y through x = 1.0 at
  // 0.5 m/s, from y = −1 at t = 0 to y = 1 at t = 4: it crosses the arm's link 2 around t = 2.
  ArmScene s({moving_box("slider", {0.2, 0.2, 0.2}, {key(0, 1.0, -1, 0), key(4, 1.0, 1, 0)})});
  const double p = 0.01;
  auto crossing = s.straight({0, 0}, 0, {0, 0}, 4);
  const CollisionRatingResult r = rate_collision(*s.world, *s.data, *crossing, 0, p, SafetyDistances::Exact);
  EXPECT_GT(r.rating, 0);
  // Rated at a time when the cube is elsewhere (the arm lifted out of its path: a straight arm
  // at 1.2 rad points away), the section is free; the σ bound alone lets it be proven.
  auto lifted = s.straight({1.2, 0}, 0, {1.2, 0}, 4);
  EXPECT_EQ(rate_collision(*s.world, *s.data, *lifted, 0, p, SafetyDistances::Exact).rating, 0);
  // Passing 3 cm in front of the arm's tip (the tip reaches x = 1.3): free, only provable after
  // bisection (the first interval's σ bound is 1 m).
  ArmScene near({moving_box("slider", {0.2, 0.2, 0.2}, {key(0, 1.43, -1, 0), key(4, 1.43, 1, 0)})});
  auto rest = near.straight({0, 0}, 0, {0, 0}, 4);
  const CollisionRatingResult n = rate_collision(*near.world, *near.data, *rest, 0, p, SafetyDistances::Exact);
  EXPECT_EQ(n.rating, 0);
  EXPECT_GT(n.statistics.max_depth, 2);
  EXPECT_FALSE(near.dense_collides(*rest, 2000));
}

TEST(CollisionSectionRating, StatisticsCountTestsAndStopAtTheFirstFreeTest) {
  // Far from the cube: one safety-distance test over the whole section proves it free.
  ArmScene s({static_box("cube", {0.2, 0.2, 0.2}, translation(3, 3, 0))});
  auto tr = s.straight({-0.5, 0}, 0, {1.2, 0.3}, 2);
  const CollisionRatingResult r = rate_collision(*s.world, *s.data, *tr, 0, 0.01, SafetyDistances::Exact);
  EXPECT_EQ(r.rating, 0);
  EXPECT_EQ(r.statistics.tests, 1);
  EXPECT_EQ(r.statistics.rated_tests, 0);
  EXPECT_EQ(r.statistics.intervals, 1);
  EXPECT_GE(r.statistics.test_seconds, 0);
  // A coarse precision rates earlier than a fine one on a colliding sweep: fewer intervals.
  ArmScene c({static_box("cube", {0.2, 0.2, 0.2}, translation(0.9, 0.6, 0))});
  auto hit = c.straight({-0.5, 0}, 0, {1.2, 0}, 2);
  const auto coarse = rate_collision(*c.world, *c.data, *hit, 0, 0.1, SafetyDistances::Exact);
  const auto fine = rate_collision(*c.world, *c.data, *hit, 0, 0.002, SafetyDistances::Exact);
  EXPECT_LT(coarse.statistics.intervals, fine.statistics.intervals);
  EXPECT_GT(coarse.rating, 0);
  EXPECT_GT(fine.rating, 0);
}

/// The arm's straight sweep through a cube (its one section collides), rated fully in both
/// safety-distance modes; f(scene, trajectory, mode, full rating) checks bounded ratings of it.
template <class F>
void sweep_through_cube(F&& f) {
  ArmScene s({static_box("cube", {0.2, 0.2, 0.2}, translation(0.9, 0.6, 0))});
  auto tr = s.straight({-0.5, 0}, 0, {1.2, 0}, 2);
  for (SafetyDistances mode : {SafetyDistances::Exact, SafetyDistances::Approximate}) {
    const CollisionRatingResult full = rate_collision(*s.world, *s.data, *tr, 0, 0.01, mode);
    ASSERT_GT(full.rating, 0);
    f(s, *tr, mode, full);
  }
}

TEST(CollisionSectionRating, CeilingStopsAboveItOrAtItWhenInclusive) {
  // RatingBound: the bisection stops once a rated instant is above the ceiling, or (inclusive)
  // at least at it; otherwise the bounded rating is the full one. A ceiling equal to the full
  // rating is the case of a move that leaves the worst instant as it was.
  sweep_through_cube([](ArmScene& s, const Trajectory& tr, SafetyDistances mode, const CollisionRatingResult& full) {
    auto bounded = [&](double ceiling, bool inclusive) {
      RatingBound b = RatingBound::ceiling(ceiling, inclusive);
      b.hint_time = full.worst_time;
      return rate_collision(*s.world, *s.data, tr, 0, 0.01, mode, b);
    };
    const CollisionRatingResult strict = bounded(full.rating, false);
    EXPECT_FALSE(strict.exceeded);
    EXPECT_EQ(strict.rating, full.rating);
    EXPECT_EQ(strict.worst_time, full.worst_time);
    const CollisionRatingResult inclusive = bounded(full.rating, true);
    EXPECT_TRUE(inclusive.exceeded);
    EXPECT_GE(inclusive.rating, full.rating);
    // Visiting the worst instant first, the inclusive bound stops after a fraction of the work.
    EXPECT_LT(inclusive.statistics.tests, full.statistics.tests);
    // Just above the full rating neither bound stops.
    for (bool incl : {false, true}) {
      const CollisionRatingResult above = bounded(std::nextafter(full.rating, 1.0), incl);
      EXPECT_FALSE(above.exceeded);
      EXPECT_EQ(above.rating, full.rating);
    }
  });
}

TEST(CollisionSectionRating, HintPathAloneIsALowerBound) {
  // RatingBound::hint_path_only rates only the intervals that contain hint_time: at the worst
  // instant it finds the full rating in a fraction of the tests; elsewhere it gives at most the
  // full rating. Either way the result is marked a lower bound (exceeded).
  sweep_through_cube([](ArmScene& s, const Trajectory& tr, SafetyDistances mode, const CollisionRatingResult& full) {
    auto probe = [&](double hint) {
      RatingBound b;
      b.hint_path_only = true;
      b.hint_time = hint;
      return rate_collision(*s.world, *s.data, tr, 0, 0.01, mode, b);
    };
    const CollisionRatingResult at_worst = probe(full.worst_time);
    EXPECT_TRUE(at_worst.exceeded);
    EXPECT_EQ(at_worst.rating, full.rating);
    EXPECT_LT(at_worst.statistics.tests * 4, full.statistics.tests);
    for (double t : {0.05, 0.5, 1.0, 1.5, 1.95}) {
      const CollisionRatingResult elsewhere = probe(t);
      EXPECT_TRUE(elsewhere.exceeded);
      EXPECT_LE(elsewhere.rating, full.rating) << "hint " << t;
      EXPECT_LT(elsewhere.statistics.tests, full.statistics.tests) << "hint " << t;
    }
  });
}

TEST(CollisionSectionRating, PrecedentGivesTheSameRatingWithFewerTests) {
  // RatingBound::precedent: a section rated after a move in link 2's joint takes link 1's
  // test outcomes and values C_l from the rating before the move; its rating, worst instant
  // and record must be the ones it gets alone. The moves change what link 2 meets (the
  // records differ, and with the cube alone the ratings too), so taking link 2's outcomes or
  // values as well would change the result. With the small cube, link 1 is rated too.
  const Obstacle cube = static_box("cube", {0.2, 0.2, 0.2}, translation(0.9, 0.6, 0));
  const Obstacle small = static_box("small", {0.1, 0.1, 0.1}, translation(0.35, 0.2, 0));
  auto same_values = [](const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
    return true;
  };
  long long values_taken = 0;
  for (bool with_small : {false, true}) {
    ArmScene s(with_small ? std::vector<Obstacle>{cube, small} : std::vector<Obstacle>{cube});
    auto before = s.straight({-0.5, 0}, 0, {1.2, 0}, 2, TrajectoryType::BangBangPath);
    for (SafetyDistances mode : {SafetyDistances::Exact, SafetyDistances::Approximate}) {
      const CollisionRatingResult anchor = rate_collision(*s.world, *s.data, *before, 0, 0.01, mode);
      ASSERT_GT(anchor.rating, 0);
      ASSERT_TRUE(anchor.record);
      for (double bend : {-1.5, -0.4, 0.3}) {
        SCOPED_TRACE(testing::Message() << "small cube " << with_small << ", bend " << bend);
        auto after = s.straight({-0.5, 0}, 0, {1.2, bend}, 2, TrajectoryType::BangBangPath);
        const CollisionRatingResult alone = rate_collision(*s.world, *s.data, *after, 0, 0.01, mode);
        RatingBound b;
        b.precedent = before.get();
        b.precedent_record = anchor.record;
        const CollisionRatingResult taken = rate_collision(*s.world, *s.data, *after, 0, 0.01, mode, b);
        if (!with_small) {
          EXPECT_NE(alone.rating, anchor.rating);
        }
        EXPECT_FALSE(alone.record->outcomes == anchor.record->outcomes &&
                     same_values(alone.record->values, anchor.record->values));
        EXPECT_EQ(taken.rating, alone.rating);
        EXPECT_EQ(taken.worst_time, alone.worst_time);
        EXPECT_EQ(taken.record->intervals, alone.record->intervals);
        EXPECT_EQ(taken.record->outcomes, alone.record->outcomes);
        ASSERT_EQ(taken.record->rated.size(), alone.record->rated.size());
        ASSERT_FALSE(alone.record->rated.empty());
        for (size_t i = 0; i < alone.record->rated.size(); ++i) {
          EXPECT_EQ(taken.record->rated[i].name, alone.record->rated[i].name);
          EXPECT_EQ(taken.record->rated[i].d, alone.record->rated[i].d);
        }
        EXPECT_EQ(taken.record->active, alone.record->active);
        EXPECT_TRUE(same_values(taken.record->values, alone.record->values));
        EXPECT_EQ(alone.statistics.reused_outcomes + alone.statistics.reused_values, 0);
        EXPECT_GT(taken.statistics.reused_outcomes, 0);
        values_taken += taken.statistics.reused_values;
      }
      // A move of both joints leaves no link alike (the fixed base has no triangles): nothing is taken.
      auto both = s.straight({-0.5, 0}, 0, {1.0, 0.2}, 2, TrajectoryType::BangBangPath);
      RatingBound b;
      b.precedent = before.get();
      b.precedent_record = anchor.record;
      const CollisionRatingStatistics none = rate_collision(*s.world, *s.data, *both, 0, 0.01, mode, b).statistics;
      EXPECT_EQ(none.reused_outcomes + none.reused_values, 0);
    }
  }
  EXPECT_GT(values_taken, 0);
}

/// Calls f(world, data, trajectory, base points, s, mode) for every section s of the sliding
/// door's task on one to four sections, in both safety-distance modes: the straight line from
/// start to goal, its inner base points moved by up to 1.5 in every dimension (random, from
/// `seed`), which sweeps the six-link arm through the bar and the door.
template <class F>
void for_each_door_section(std::uint64_t seed, F&& f) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/sliding-door.xml");
  const Task& task = scene.tasks[0];
  const CollisionWorld world = make_collision_world(scene, task.robot);
  CollisionRatingData data = make_collision_rating_data(world);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  for (int sections = 1; sections <= 4; ++sections) {
    BasePointTrajectory bp;
    bp.points.push_back({task.q_start, task.t_start});
    for (int k = 1; k < sections; ++k) {
      Eigen::VectorXd q = task.q_start + (task.q_goal - task.q_start) * k / sections;
      for (Eigen::Index j = 0; j < q.size(); ++j) q[j] += angle(random);
      bp.points.push_back({q, task.t_start + (task.t_goal - task.t_start) * k / sections});
    }
    bp.points.push_back({task.q_goal, task.t_goal});
    const auto trajectory = make_trajectory(TrajectoryType::BangBangPath, bp, scene.robots[0].dofs);
    for (SafetyDistances mode : {SafetyDistances::Approximate, SafetyDistances::Exact})
      for (int s = 0; s < sections; ++s) {
        SCOPED_TRACE(testing::Message() << sections << " sections, section " << s << ", mode " << static_cast<int>(mode));
        f(world, data, *trajectory, bp, s, mode);
      }
  }
}

TEST(CollisionSectionRating, IntervalsThatCannotRaiseTheRatingAreNotVisited) {
  // RatingBound::prune_below_worst: an interval whose links not proven free (and their
  // descendants, which count r_l + d once their parent collides) cannot reach the largest
  // value rated so far is skipped. The sliding door's six-link arm swept through the bar and
  // the door, on sections of one to four base-point spans: each section's rating, its time
  // and, with a bound, whether it is exceeded must be those of the unpruned bisection, with
  // fewer tests. Fails if the bound leaves out the descendants (checked: the ratings of the
  // arm in the bar then come out too low).
  long long tests_pruned = 0, tests_full = 0, pruned = 0;
  int nonzero = 0;
  for_each_door_section(21, [&](const CollisionWorld& world, CollisionRatingData& data, const Trajectory& trajectory,
                                 const BasePointTrajectory&, int s, SafetyDistances mode) {
    RatingBound all;
    all.prune_below_worst = false;
    const CollisionRatingResult full = rate_collision(world, data, trajectory, s, 0.01, mode, all);
    const CollisionRatingResult fewer = rate_collision(world, data, trajectory, s, 0.01, mode);
    EXPECT_EQ(fewer.rating, full.rating);
    EXPECT_TRUE(fewer.worst_time == full.worst_time || (std::isnan(fewer.worst_time) && std::isnan(full.worst_time)));
    EXPECT_EQ(full.statistics.pruned_intervals, 0);
    EXPECT_LE(fewer.statistics.tests, full.statistics.tests);
    tests_pruned += fewer.statistics.tests;
    tests_full += full.statistics.tests;
    pruned += fewer.statistics.pruned_intervals;
    if (full.rating > 0) ++nonzero;
    // A ceiling between 0 and the rating: exceeded either way, a lower bound above it.
    if (full.rating > 0) {
      RatingBound c = RatingBound::ceiling(full.rating / 2);
      const CollisionRatingResult cut = rate_collision(world, data, trajectory, s, 0.01, mode, c);
      EXPECT_TRUE(cut.exceeded);
      EXPECT_GT(cut.rating, full.rating / 2);
    }
  });
  EXPECT_GT(nonzero, 4);
  EXPECT_GT(pruned, 0);
  EXPECT_LT(tests_pruned, tests_full);
}

TEST(CollisionSectionRating, AnEarlierCutRatingOfTheSameMotionGivesItsTestsWhole) {
  // RatingBound::own_record: the record of a cut rating of the same section (a hint-path probe,
  // or a rating stopped at its ceiling) gives the full rating every test and rated instant it
  // made. The sliding door's arm on one to four sections: the rating, its time and the record
  // (every interval's outcomes, every rated instant's values, every contact test) must be
  // those of the rating made alone, with the taken tests counted in own_tests instead of
  // tests. A link value C_l agrees to the rounding only: its search starts from the last
  // witness pair, which depends on what the scratch rated before, so the same instant rated
  // twice may differ in the last bit (1 ulp here). Fails if a taken outcome or value is not the
  // one the test would give (checked: the records then differ, and the ratings of the arm in
  // the bar too).
  long long taken = 0, tests_alone = 0, tests_after = 0;
  int nonzero = 0;
  for_each_door_section(22, [&](const CollisionWorld& world, CollisionRatingData& data, const Trajectory& trajectory,
                                 const BasePointTrajectory& bp, int s, SafetyDistances mode) {
    const CollisionRatingResult alone = rate_collision(world, data, trajectory, s, 0.01, mode);
    if (alone.rating > 0) ++nonzero;
    // The earlier cut ratings: the hint path to the worst instant and to the section's first
    // quarter, and (if it collides) a rating stopped by a ceiling at half its value.
    std::vector<RatingBound> earlier(2);
    const double t0 = bp.points[static_cast<size_t>(s)].t, t1 = bp.points[static_cast<size_t>(s) + 1].t;
    earlier[0].hint_time = std::isnan(alone.worst_time) ? (t0 + t1) / 2 : alone.worst_time;
    earlier[1].hint_time = t0 + (t1 - t0) / 4;
    for (RatingBound& b : earlier) b.hint_path_only = true;
    if (alone.rating > 0) earlier.push_back(RatingBound::ceiling(alone.rating / 2));
    for (const RatingBound& b : earlier) {
      const CollisionRatingResult cut = rate_collision(world, data, trajectory, s, 0.01, mode, b);
      ASSERT_TRUE(cut.exceeded);
      RatingBound with;
      with.own_record = cut.record;
      const CollisionRatingResult after = rate_collision(world, data, trajectory, s, 0.01, mode, with);
      EXPECT_EQ(after.rating, alone.rating);
      EXPECT_TRUE(after.worst_time == alone.worst_time || (std::isnan(after.worst_time) && std::isnan(alone.worst_time)));
      EXPECT_FALSE(after.exceeded);
      EXPECT_EQ(after.statistics.tests + after.statistics.own_tests, alone.statistics.tests);
      EXPECT_GT(after.statistics.own_tests, 0);
      const CollisionRecord &x = *after.record, &y = *alone.record;
      EXPECT_EQ(x.intervals, y.intervals);
      EXPECT_EQ(x.outcomes, y.outcomes);
      EXPECT_EQ(x.active, y.active);
      EXPECT_EQ(x.touches, y.touches);
      ASSERT_EQ(x.rated.size(), y.rated.size());
      for (size_t k = 0; k < x.rated.size(); ++k) EXPECT_TRUE(x.rated[k].name == y.rated[k].name && x.rated[k].d == y.rated[k].d);
      ASSERT_EQ(x.values.size(), y.values.size());
      for (size_t k = 0; k < x.values.size(); ++k)
        EXPECT_TRUE(std::abs(x.values[k] - y.values[k]) <= 1e-12 * std::abs(y.values[k]) ||
                    (std::isnan(x.values[k]) && std::isnan(y.values[k])))
            << k << ": " << x.values[k] << " against " << y.values[k];
      taken += after.statistics.own_tests;
      tests_alone += alone.statistics.tests;
      tests_after += after.statistics.tests;
      // A record of another mode is not taken.
      RatingBound other;
      other.own_record = cut.record;
      const SafetyDistances other_mode =
          mode == SafetyDistances::Exact ? SafetyDistances::Approximate : SafetyDistances::Exact;
      EXPECT_EQ(rate_collision(world, data, trajectory, s, 0.01, other_mode, other).statistics.own_tests, 0);
    }
  });
  EXPECT_GT(nonzero, 4);
  EXPECT_GT(taken, 0);
  EXPECT_LT(tests_after, tests_alone);
}

TEST(CollisionSectionRating, PrecedentOfAnotherTimeSpanGivesNothing) {
  // An interval's name means the same times only for the same section span. The base moves
  // alike in any two trajectories; a cube slides through it along y (y = −1 at t = 0 to 1 at
  // t = 4), so what the base met depends on the span: a section of another span takes nothing.
  ArmScene s({moving_box("slider", {0.2, 0.2, 0.2}, {key(0, 0, -1, 0), key(4, 0, 1, 0)})}, true);
  auto before = s.straight({1.2, 0}, 0, {1.2, 0}, 4, TrajectoryType::BangBangPath);
  auto after = s.straight({1.2, 0}, 0, {1.2, 0}, 2.5, TrajectoryType::BangBangPath);
  for (SafetyDistances mode : {SafetyDistances::Exact, SafetyDistances::Approximate}) {
    const CollisionRatingResult anchor = rate_collision(*s.world, *s.data, *before, 0, 0.01, mode);
    const CollisionRatingResult alone = rate_collision(*s.world, *s.data, *after, 0, 0.01, mode);
    ASSERT_GT(anchor.rating, 0);
    RatingBound b;
    b.precedent = before.get();
    b.precedent_record = anchor.record;
    const CollisionRatingResult taken = rate_collision(*s.world, *s.data, *after, 0, 0.01, mode, b);
    EXPECT_EQ(taken.statistics.reused_outcomes + taken.statistics.reused_values, 0);
    EXPECT_EQ(taken.rating, alone.rating);
    EXPECT_EQ(taken.record->outcomes, alone.record->outcomes);
    // The same span takes the base's outcomes.
    const CollisionRatingResult again = rate_collision(*s.world, *s.data, *before, 0, 0.01, mode, b);
    EXPECT_GT(again.statistics.reused_outcomes, 0);
    EXPECT_EQ(again.rating, anchor.rating);
  }
}

TEST(CollisionSectionRating, SectionRatingIsTheDeepestRatedInstant) {
  // Link 1 never reaches the cube, so after the first test only link 2 is examined (links
  // found free are dropped). The section rating is the largest static rating of its rated
  // instants, so it must match the deepest static rating along the sweep.
  ArmScene s({static_box("cube", {0.2, 0.2, 0.2}, translation(0.9, 0.6, 0))});
  auto tr = s.straight({-0.5, 0}, 0, {1.2, 0}, 2);
  const auto r = rate_collision(*s.world, *s.data, *tr, 0, 0.01, SafetyDistances::Exact);
  // The deepest static configuration along the sweep bounds the section rating from above
  // (every rated instant is one of them), and the rating comes within 2p of it.
  double deepest = 0;
  TrajectoryState st;
  for (int i = 0; i <= 2000; ++i) {
    tr->evaluate(2.0 * i / 2000, st);
    deepest = std::max(deepest, rate_collision_at(*s.world, *s.data, st.q, 0, 0.01));
  }
  // 2000 samples of a 1.7 rad sweep (peak speed 1.5× the mean for the cubic) are ≤ 1.3 mrad,
  // ≤ 1.7 mm of tip movement apart: the sampled maximum may miss a rated instant by about that.
  EXPECT_LE(r.rating, deepest + 0.004);
  // Around the deepest instant the rated instants are at most p of movement apart: 2p.
  EXPECT_GE(r.rating, deepest - 0.02);
}

TEST(CollisionSectionRating, FirstCollisionNamesLinkObstacleAndTime) {
  ArmScene s({static_box("cube", {0.2, 0.2, 0.2}, translation(0.9, 0.6, 0))});
  auto tr = s.straight({-0.5, 0}, 0, {1.2, 0}, 2);
  const SectionCollision c = first_collision(*s.world, *s.data, *tr, 0, 0.01);
  ASSERT_EQ(c.status, SectionCollision::Status::Collision);
  EXPECT_EQ(c.pair.other, BodyId::obstacle(0));
  EXPECT_EQ(c.message.rfind("link 'arm2' collides with obstacle 'cube' at t = ", 0), 0u) << c.message;
  // Dense scan for the first colliding time t*: the reported time collides and lies within one
  // rated interval of t* (the interval halves until its movement is ≤ p; 0.05 s is far more).
  KinematicsData kin = make_kinematics_data(s.scene.robots[0]);
  TrajectoryState st;
  double first = -1;
  for (int i = 0; i <= 4000 && first < 0; ++i) {
    const double t = 2.0 * i / 4000;
    tr->evaluate(t, st);
    forward_kinematics(s.scene.robots[0], st.q, kin);
    place_bodies(*s.world, s.data->collision, kin.X_WL, t);
    if (in_collision(*s.world, s.data->collision)) first = t;
  }
  ASSERT_GE(first, 0);
  EXPECT_GE(c.t, first - 1e-3);
  EXPECT_LE(c.t, first + 0.05);
  // Passing 0.05 mm from the cube (below p/64, the finest clearance the rating resolves; the
  // arm's reach is that of its tip's corner): no sample collides, but the section cannot be
  // proven free.
  const double reach = std::hypot(1.3, 0.025);
  ArmScene g({static_box("cube", {0.2, 0.2, 0.2}, translation(reach + 0.1 + 0.00005, 0, 0))});
  auto graze = g.straight({-0.3, 0}, 0, {0.3, 0}, 2);
  const SectionCollision n = first_collision(*g.world, *g.data, *graze, 0, 0.01);
  EXPECT_EQ(n.status, SectionCollision::Status::TooClose) << n.message;
  EXPECT_NE(n.message.find(" of obstacle 'cube' near t = "), std::string::npos) << n.message;
  EXPECT_GT(n.distance, 0.00005);
  EXPECT_LE(n.distance, 0.01);
  auto clear = g.straight({-0.3, 0}, 0, {-0.2, 0}, 2);
  EXPECT_EQ(first_collision(*g.world, *g.data, *clear, 0, 0.01).status, SectionCollision::Status::Free);
}

// The clearance criterion (FORMAT.md "Clearance", issue 19 item 2): a pass closer than p but
// farther than the finest interval's safety distances is free, for the rating and for verify
// alike; a closer one is rated as a collision by both; the finer bisection stays within
// kFinerLevels levels of where the dissertation's would have rated. Fails with the rule of
// section 7.4 alone (the 1 mm pass rated > 0), or if rate_collision and first_collision
// disagree, or if the bisection below p is unbounded.
TEST(CollisionSectionRating, APassCloserThanPIsFreeDownToTheFinestBisection) {
  const double p = 0.01;
  for (const double gap : {0.001, 0.003, 0.00005}) {  // from the reach of the tip's corner
    SCOPED_TRACE("gap " + std::to_string(gap));
    ArmScene g({static_box("cube", {0.2, 0.2, 0.2}, translation(std::hypot(1.3, 0.025) + 0.1 + gap, 0, 0))});
    auto graze = g.straight({-0.3, 0}, 0, {0.3, 0}, 2);
    const CollisionRatingResult r = rate_collision(*g.world, *g.data, *graze, 0, p, SafetyDistances::Exact);
    const SectionCollision c = first_collision(*g.world, *g.data, *graze, 0, p);
    const bool free = gap > p / 64;
    EXPECT_EQ(r.rating == 0, free) << r.rating;
    EXPECT_EQ(c.status == SectionCollision::Status::Free, free) << c.message;
    // Where 7.4 stops: the depth at which the interval's safety distances are within p.
    const CollisionRatingResult far = rate_collision(*g.world, *g.data, *graze, 0, 1.0, SafetyDistances::Exact);
    EXPECT_GT(r.statistics.max_depth, 0);
    EXPECT_LE(r.statistics.max_depth, far.statistics.max_depth + 7 + 6 + 1);  // log2(1/p) + finer levels + rounding
  }
}

TEST(CollisionSectionRating, BadArgumentsAreInputErrors) {
  ArmScene s({});
  auto tr = s.straight({0, 0}, 0, {1, 0}, 1);
  EXPECT_THROW(rate_collision(*s.world, *s.data, *tr, 1, 0.01, SafetyDistances::Exact), InputError);
  EXPECT_THROW(rate_collision(*s.world, *s.data, *tr, -1, 0.01, SafetyDistances::Exact), InputError);
  EXPECT_THROW(rate_collision(*s.world, *s.data, *tr, 0, 0, SafetyDistances::Exact), InputError);
  EXPECT_THROW(rate_collision_at(*s.world, *s.data, Eigen::VectorXd::Zero(3), 0, 0), InputError);
}

TEST(CollisionSectionRating, StaticConfigurationRatingMatchesTheWorld) {
  ArmScene s({static_box("cube", {0.2, 0.2, 0.2}, translation(0.9, 0.6, 0))});
  Eigen::VectorXd q(2);
  q << 0.59, 0;
  std::vector<double> per_link;
  const double r = rate_collision_at(*s.world, *s.data, q, 0, 0.01, &per_link);
  EXPECT_GT(r, 0);
  EXPECT_EQ(per_link[1], 0);  // link 1 ends at 0.7 m, short of the cube (entered at 0.96 m)
  EXPECT_GT(per_link[2], 0);
  EXPECT_DOUBLE_EQ(r, per_link[2]);
  q << -0.59, 0;
  EXPECT_EQ(rate_collision_at(*s.world, *s.data, q, 0, 0.01), 0);
}

}  // namespace
}  // namespace tvplan
