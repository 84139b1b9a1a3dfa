// Tests of the planner (chapter 8) and of the global rating (section 8.1).
//
// The planner is tested against an analytic SectionRater: a point robot with two prismatic
// configuration dimensions x, y ∈ [−2, 2] m, whose "collision rating" of a section is the mean
// penetration depth of the trajectory into forbidden regions of configuration space (discs,
// possibly moving with t, and annuli), sampled densely along the section, and whose
// "torque rating" is the mean excess of the speed |q̇| over a limit. Exact safety distances are
// modelled by growing every region by a margin.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <thread>
#include <random>
#include <vector>

#include "collision/collision.h"
#include "io/io.h"
#include "planner/global_rating.h"
#include "planner/add_section.h"
#include "planner/move.h"
#include "planner/move_section.h"
#include "planner/planner.h"
#include "planner/rating_cache.h"
#include "planner/random_section.h"
#include "planner/search_context.h"
#include "planner/section_share.h"
#include "planner/termination.h"
#include "rating/collision_rating.h"
#include "verify/verify.h"

namespace tvplan {
namespace {

// ---------------------------------------------------------------------------------------------
// The global rating (Def. 8.2–8.5)

TEST(PlannerGlobalRating, MandatoryRatingCombinesFactorsAndExponents) {
  PlannerParameters p;
  p.collision_factor = 2;
  p.collision_exponent = 2;
  p.torque_factor = 3;
  p.torque_exponent = 1;
  EXPECT_DOUBLE_EQ(mandatory_rating(SectionRating{0.5, 0.25}, p), 2 * 0.25 + 3 * 0.25);
  // A fulfilled constraint stays zero even with exponent 0 (0^0 would be 1).
  p.collision_exponent = 0;
  EXPECT_EQ(mandatory_rating(SectionRating{0, 0}, p), 0.0);
}

TEST(PlannerGlobalRating, ExtendedRatingSwitchesToOptimisationOnceMandatoryIsZero) {
  // Mandatory phase: optimisation ignored.
  std::vector<double> ext = extended_section_ratings({0, 0.3, 0}, {5, 5, 5}, -1.0);
  EXPECT_EQ(ext, (std::vector<double>{0, 0.3, 0}));
  // Optimisation phase: −optimisation, raised to the bound c_o = −1.
  ext = extended_section_ratings({0, 0, 0}, {0.5, 2, 0}, -1.0);
  EXPECT_EQ(ext, (std::vector<double>{-0.5, -1.0, 0}));
  EXPECT_EQ(rating_sequence(ext, -1.0), (std::vector<double>{0, -0.5}));
  // c_o = 0 and no optimisation ratings: a free trajectory is zero.
  EXPECT_TRUE(rating_sequence(extended_section_ratings({0, 0}, {}, 0), 0).empty());
}

TEST(PlannerGlobalRating, RatingSequenceIsSortedWorstFirstWithoutZeros) {
  EXPECT_EQ(rating_sequence({0.1, 0, 3, 0.5, 0}, 0), (std::vector<double>{3, 0.5, 0.1}));
}

TEST(PlannerGlobalRating, EpsilonSmallerNeedsTheWorstToDecreaseByMoreThanEpsilon) {
  const double eps = 1e-3;
  // (8.1) fails: the worst rating grows.
  EXPECT_FALSE(epsilon_smaller({5.1, 0}, {5, 1}, eps));
  // (8.1) fails: the worst stays, the others improve.
  EXPECT_FALSE(epsilon_smaller({5, 0.1}, {5, 1}, eps));
  // (8.2) fails: improvement 5e-4 < ε at j = 1 and < 2ε at j = 2.
  EXPECT_FALSE(epsilon_smaller({4.9995, 1}, {5, 1}, eps));
  // (8.2) holds at j = 1.
  EXPECT_TRUE(epsilon_smaller({4.99, 1}, {5, 1}, eps));
  // (8.2) holds at j = 2 only: 5e-4 + 2e-3 > 2ε.
  EXPECT_TRUE(epsilon_smaller({4.9995, 0.998}, {5, 1}, eps));
  // Ties of the worst: one of them decreasing is enough for (8.1).
  EXPECT_TRUE(epsilon_smaller({5, 4}, {5, 5}, eps));
  // A section vanished and none grew: accepted however small the change (n = l < m).
  EXPECT_TRUE(epsilon_smaller({5 - 1e-9}, {5, 1e-6}, eps));
  // Nothing is smaller than the empty (zero) rating; the empty rating is smaller than any other.
  EXPECT_FALSE(epsilon_smaller({1}, {}, eps));
  EXPECT_TRUE(epsilon_smaller({}, {1}, eps));
  // Equal ratings are never ε-smaller.
  EXPECT_FALSE(epsilon_smaller({2, 1}, {2, 1}, eps));
}

TEST(PlannerGlobalRating, SmallerFollowsSection81) {
  EXPECT_FALSE(smaller({}, true, {}, true, 1e-3));      // T2 zero already
  EXPECT_TRUE(smaller({}, true, {1}, false, 1e-3));     // T1 zero
  EXPECT_TRUE(smaller({0.5}, false, {1}, false, 1e-3)); // ε-smaller
  EXPECT_FALSE(smaller({1}, false, {1}, false, 1e-3));
}

TEST(PlannerGlobalRating, LexicographicOrderPutsTheWorstSectionFirst) {
  EXPECT_TRUE(lexicographically_better({2, 2, 2}, {3}));
  EXPECT_TRUE(lexicographically_better({3, 1}, {3, 2}));
  EXPECT_TRUE(lexicographically_better({3}, {3, 1}));
  EXPECT_FALSE(lexicographically_better({3, 1}, {3, 1}));
}

std::vector<double> sorted_descending(std::vector<double> v) {
  std::sort(v.begin(), v.end(), std::greater<double>());
  return v;
}

RC_GTEST_PROP(PlannerGlobalRating, EpsilonSmallerIsIrreflexiveAndAsymmetric, ()) {
  const auto a = sorted_descending(*rc::gen::container<std::vector<double>>(rc::gen::map(
      rc::gen::inRange(1, 1000), [](int i) { return i / 100.0; })));
  const auto b = sorted_descending(*rc::gen::container<std::vector<double>>(rc::gen::map(
      rc::gen::inRange(1, 1000), [](int i) { return i / 100.0; })));
  const double eps = *rc::gen::element(0.0, 1e-3, 0.1);
  RC_ASSERT(!epsilon_smaller(a, a, eps));
  RC_ASSERT(!(epsilon_smaller(a, b, eps) && epsilon_smaller(b, a, eps)));
}

RC_GTEST_PROP(PlannerGlobalRating, ScalingEveryRatingDownIsEpsilonSmaller, ()) {
  // R1 = (1 − α)·R2 decreases every element; the worst by α·R2,1, so R1 <ε R2 iff … at least
  // when α·R2,1 > ε (j = 1 in (8.2)).
  const auto r2 = sorted_descending(*rc::gen::nonEmpty(rc::gen::container<std::vector<double>>(
      rc::gen::map(rc::gen::inRange(1, 1000), [](int i) { return i / 100.0; }))));
  const double alpha = *rc::gen::inRange(1, 101) / 100.0;
  const double eps = 1e-3;
  std::vector<double> r1;
  for (double v : r2)
    if ((1 - alpha) * v > 0) r1.push_back((1 - alpha) * v);
  RC_PRE(alpha * r2.front() > eps);
  RC_ASSERT(epsilon_smaller(r1, r2, eps));
  RC_ASSERT(!epsilon_smaller(r2, r1, eps));
}

// ---------------------------------------------------------------------------------------------
// A point robot in a 2-D configuration space with an analytic rating.

/// A forbidden region of configuration space: a disc (r_inner = 0) or an annulus, whose centre
/// moves as c(t) = centre + velocity·t while t ∈ [t_from, t_to].
struct Region {
  Eigen::Vector2d centre{0, 0};
  Eigen::Vector2d velocity{0, 0};
  double r_inner = 0;
  double r_outer = 0;
  double t_from = -kInfinity;
  double t_to = kInfinity;
};

/// Penetration depth of q into the region at time t, grown by `margin`.
double depth(const Region& g, const Eigen::Vector2d& q, double t, double margin) {
  if (t < g.t_from || t > g.t_to) return 0;
  const double d = (q - (g.centre + g.velocity * t)).norm();
  const double inner = std::max(0.0, g.r_inner - margin), outer = g.r_outer + margin;
  if (d < inner || d > outer) return 0;
  return g.r_inner > 0 ? std::min(d - inner, outer - d) : outer - d;
}

class AnalyticRater : public SectionRater {
 public:
  std::vector<Region> regions;
  double exact_margin = 0;            ///< [m] how much larger the regions are with exact safety distances
  double speed_limit = kInfinity;     ///< [m/s]
  double spacing = 0.01;              ///< [m] sample spacing along the section
  long long calls = 0;

  SectionRating rate_section(const Trajectory& trajectory, int section, SafetyDistances mode) override {
    ++calls;
    const auto& pts = trajectory.base_points().points;
    const double t0 = pts[section].t, t1 = pts[section + 1].t;
    // Sample count from a coarse estimate of the section's path length, so that consecutive
    // samples are at most ~`spacing` apart in configuration space. The estimate needs many
    // points: without speed limits the planner's large steps can make a short section swing
    // metres out and back (a bang-bang path overshoots between close base points).
    TrajectoryState st;
    double length = 0;
    Eigen::Vector2d prev;
    const int coarse = 256;
    for (int k = 0; k <= coarse; ++k) {
      trajectory.evaluate(t0 + (t1 - t0) * k / coarse, st);
      const Eigen::Vector2d q = st.q.head<2>();
      if (k > 0) length += (q - prev).norm();
      prev = q;
    }
    const int n = std::clamp(static_cast<int>(std::ceil(length / spacing)), coarse, 4000);
    const double margin = mode == SafetyDistances::Exact ? exact_margin : 0.0;
    SectionRating r;
    for (int k = 0; k <= n; ++k) {
      const double t = t0 + (t1 - t0) * k / n;
      trajectory.evaluate(t, st);
      const Eigen::Vector2d q = st.q.head<2>();
      for (const Region& g : regions) r.collision += depth(g, q, t, margin);
      if (std::isfinite(speed_limit)) r.torque += std::max(0.0, st.qd.head<2>().norm() - speed_limit);
    }
    r.collision /= (n + 1);
    r.torque /= (n + 1);
    return r;
  }
  const RatingStatistics& statistics() const override { return stats_; }

 private:
  RatingStatistics stats_;
};

/// A scene with one point robot (two prismatic dimensions x, y ∈ [−2, 2] m) and one task.
Scene point_robot_scene(Eigen::Vector2d q_start, double t_start, Eigen::Vector2d q_goal, double t_goal) {
  Scene scene;
  scene.name = "point";
  RobotModel robot;
  robot.name = "point";
  robot.links.resize(3);
  robot.links[0].name = "base";
  robot.links[1].name = "carriage_x";
  robot.links[2].name = "carriage_y";
  for (int j = 0; j < 2; ++j) {
    Joint joint;
    joint.name = j == 0 ? "x" : "y";
    joint.type = JointType::Prismatic;
    joint.parent_link = j;
    joint.child_link = j + 1;
    joint.lower = -2;
    joint.upper = 2;
    joint.max_velocity = 10;
    joint.max_acceleration = 50;
    joint.dof = j;
    robot.joints.push_back(joint);
    robot.links[j].child_joints.push_back(j);
    robot.links[j + 1].parent_joint = j;
    Dof dof;
    dof.name = joint.name;
    dof.primary_joint = j;
    dof.lower = -2;
    dof.upper = 2;
    dof.max_velocity = 10;
    dof.max_acceleration = 50;
    robot.dofs.push_back(dof);
  }
  robot.topology.joint_order = {0, 1};
  robot.topology.dof_order_bottom_up = {0, 1};
  robot.topology.previous = {{false, false}, {true, false}};
  robot.topology.next = {{false, true}, {false, false}};
  robot.topology.dof_previous = robot.topology.previous;
  scene.robots.push_back(robot);
  Task task;
  task.name = "task";
  task.q_start = q_start;
  task.t_start = t_start;
  task.q_goal = q_goal;
  task.t_goal = t_goal;
  scene.tasks.push_back(task);
  return scene;
}

/// Parameters suited to the point robot: steps of 0.1 m, 0.2 s, δ = 0.1 s, 30 s at most (the
/// tests finish far sooner; the limit only keeps a broken planner from hanging the suite).
PlannerParameters point_parameters() {
  PlannerParameters p;
  p.step_size_prismatic = 0.1;
  p.step_size_time = 0.2;
  p.time_distance = 0.1;
  p.epsilon = 1e-4;
  p.max_random = 5;
  p.random_set = 10;
  p.time_limit = 30;
  return p;
}

/// The largest penetration of the exact trajectory into any region (grown by margin), sampled
/// every 0.1 ms — an independent check of what the planner claims.
/// Bit-identical base points (times and configurations) of two plans.
void expect_same_base_points(const PlanResult& a, const PlanResult& b) {
  ASSERT_EQ(a.base_points.points.size(), b.base_points.points.size());
  for (size_t k = 0; k < a.base_points.points.size(); ++k) {
    EXPECT_EQ(a.base_points.points[k].t, b.base_points.points[k].t);
    EXPECT_EQ(a.base_points.points[k].q, b.base_points.points[k].q);
  }
}

double max_penetration(const PlanResult& res, const std::vector<Region>& regions, double margin) {
  const Trajectory& tr = *res.trajectory;
  TrajectoryState st;
  double worst = 0;
  const int n = static_cast<int>((tr.end_time() - tr.start_time()) / 1e-4);
  for (int k = 0; k <= n; ++k) {
    const double t = tr.start_time() + (tr.end_time() - tr.start_time()) * k / n;
    tr.evaluate(t, st);
    for (const Region& g : regions) worst = std::max(worst, depth(g, st.q.head<2>(), t, margin));
  }
  return worst;
}

double max_speed(const PlanResult& res) {
  const Trajectory& tr = *res.trajectory;
  TrajectoryState st;
  double worst = 0;
  const int n = static_cast<int>((tr.end_time() - tr.start_time()) / 1e-3);
  for (int k = 0; k <= n; ++k) {
    tr.evaluate(tr.start_time() + (tr.end_time() - tr.start_time()) * k / n, st);
    worst = std::max(worst, st.qd.head<2>().norm());
  }
  return worst;
}

// The ratings sample every ~1 cm, the check every 0.1 ms (≤ 1 cm up to 100 m/s; unlimited
// trajectories of the random scenes reach ~15 m/s): between two
// rating samples a straight chord can dip into a disc of radius R by at most s²/(8R)
// = (0.01 m)²/(8·0.2 m) ≈ 6e-5 m (the smallest random disc), so we allow 1e-4 m of penetration in the independent check.
constexpr double kSamplingTolerance = 1e-4;

/// A disc of radius 0.4 m in the middle of the straight line from (−1.5, 0) to (1.5, 0).
Region static_disc() {
  Region g;
  g.centre = {0, 0.05};  // slightly off the line, so that neither side is a tie
  g.r_outer = 0.4;
  return g;
}

/// Collision rating of the straight (trivial) trajectory of the scene's task.
double straight_line_collision(const Scene& scene, AnalyticRater& rater) {
  BasePointTrajectory straight;
  const Task& task = scene.tasks[0];
  straight.points = {BasePoint{task.q_start, task.t_start}, BasePoint{task.q_goal, task.t_goal}};
  const auto tr = make_trajectory(point_parameters().trajectory_type, straight, scene.robots[0].dofs);
  return rater.rate_section(*tr, 0, SafetyDistances::Approximate).collision;
}

TEST(Planner, FreeStraightLineNeedsNoSearch) {
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  const PlanResult res = plan(scene, 0, rater, point_parameters());
  EXPECT_EQ(res.status, PlanStatus::Solved);
  EXPECT_EQ(res.base_points.points.size(), 2u);
  EXPECT_TRUE(res.rating.empty());
  EXPECT_EQ(res.statistics.iterations, 0);
  EXPECT_EQ(res.safety_distances, SafetyDistances::Exact);  // validated
}

// PlanOptions::initial that does not meet the task is refused out loud (PlanResult::initial_refused)
// and the search starts from the trivial trajectory; a usable one is taken without a word. Fails
// if the fallback is silent again or a usable initial is called refused.
TEST(Planner, AnInitialTrajectoryThatMissesTheTaskIsRefusedOutLoud) {
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  PlanOptions options;
  const Task& task = scene.tasks[0];
  options.initial.points = {BasePoint{task.q_start, task.t_start}, BasePoint{Eigen::Vector2d(0, 1), 2},
                            BasePoint{task.q_goal, task.t_goal}};
  const PlanResult used = plan(scene, 0, rater, point_parameters(), options);
  EXPECT_EQ(used.status, PlanStatus::Solved);
  EXPECT_TRUE(used.initial_refused.empty()) << used.initial_refused;
  EXPECT_EQ(used.base_points.points.size(), 3u);  // the free initial is taken as it is

  options.initial.points.back().q = Eigen::Vector2d(1.4, 0);  // not the task's goal
  const PlanResult refused = plan(scene, 0, rater, point_parameters(), options);
  EXPECT_NE(refused.initial_refused.find("does not end at the task's goal"), std::string::npos)
      << refused.initial_refused;
  EXPECT_EQ(refused.status, PlanStatus::Solved);
  EXPECT_EQ(refused.base_points.points.size(), 2u);  // from the straight trajectory instead

  options.initial.points.back().q = task.q_goal;
  options.initial.points[1].t = 0.05;  // less than δ = 0.1 s after the start
  EXPECT_NE(plan(scene, 0, rater, point_parameters(), options).initial_refused.find("time distance"), std::string::npos);
}

TEST(Planner, DetoursAroundStaticDisc) {
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  rater.regions = {static_disc()};
  EXPECT_GT(straight_line_collision(scene, rater), 0);
  const PlanResult res = plan(scene, 0, rater, point_parameters());
  ASSERT_EQ(res.status, PlanStatus::Solved) << res.message;
  EXPECT_GT(res.base_points.points.size(), 2u);
  EXPECT_TRUE(res.rating.empty());
  EXPECT_EQ(res.worst_rating, 0.0);
  EXPECT_LE(max_penetration(res, rater.regions, 0), kSamplingTolerance);
  // Start and goal are fixed.
  EXPECT_EQ(res.base_points.points.front().q, scene.tasks[0].q_start);
  EXPECT_EQ(res.base_points.points.back().t, scene.tasks[0].t_goal);
  // Base points stay inside the limits and at least δ apart.
  for (size_t k = 0; k < res.base_points.points.size(); ++k) {
    const BasePoint& b = res.base_points.points[k];
    EXPECT_TRUE((b.q.array() >= -2).all() && (b.q.array() <= 2).all());
    if (k > 0) {
      EXPECT_GE(b.t - res.base_points.points[k - 1].t, point_parameters().time_distance - 1e-12);
    }
  }
  EXPECT_GT(res.statistics.moves, 0);
}

TEST(Planner, CachedSectionRatingsEqualFreshRatings) {
  // The planner re-rates only the sections a change affects; the ratings it reports must equal
  // those of a fresh rating of every section (bit for bit: the rater is deterministic).
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  rater.regions = {static_disc()};
  PlannerParameters p = point_parameters();
  for (TrajectoryType type :
       {TrajectoryType::CubicPointToPoint, TrajectoryType::BangBangPointToPoint, TrajectoryType::BangBangPath}) {
    p.trajectory_type = type;
    // Short limits stop mid-search with an unsolved trajectory of several sections.
    for (double limit : {0.02, 0.05, 30.0}) {
      p.time_limit = limit;
      const PlanResult res = plan(scene, 0, rater, p);
      ASSERT_EQ(res.section_ratings.size(), static_cast<size_t>(res.base_points.num_sections()));
      for (int s = 0; s < res.base_points.num_sections(); ++s) {
        const SectionRating fresh = rater.rate_section(*res.trajectory, s, res.safety_distances);
        EXPECT_EQ(fresh.collision, res.section_ratings[s].collision) << "section " << s;
        EXPECT_EQ(fresh.torque, res.section_ratings[s].torque) << "section " << s;
      }
    }
  }
}

TEST(Planner, DodgesMovingDisc) {
  // A disc crossing the straight line at the time the straight trajectory passes: the planner
  // must change where or when the robot goes (the rating depends on t).
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  Region g;
  g.centre = {0.05, -3.0};
  g.velocity = {0, 1.5};  // crosses y = 0 at t = 2 s, when the straight line is at x = 0
  g.r_outer = 0.4;
  rater.regions = {g};
  const PlanResult res = plan(scene, 0, rater, point_parameters());
  ASSERT_EQ(res.status, PlanStatus::Solved) << res.message;
  EXPECT_LE(max_penetration(res, rater.regions, 0), kSamplingTolerance);
  // The straight line itself collides (so the test cannot pass trivially).
  EXPECT_GT(straight_line_collision(scene, rater), 0);
  EXPECT_GT(res.statistics.iterations, 0);
}

TEST(Planner, RespectsTorqueLikeSpeedRating) {
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 3);
  AnalyticRater rater;
  rater.regions = {static_disc()};
  rater.speed_limit = 1.9;  // the straight line's cubic peak is 1.5·3 m / 3 s = 1.5 m/s
  const PlanResult res = plan(scene, 0, rater, point_parameters());
  ASSERT_EQ(res.status, PlanStatus::Solved) << res.message;
  EXPECT_LE(max_penetration(res, rater.regions, 0), kSamplingTolerance);
  // Rated speeds sample every ~1 cm; the 1 ms check can see a peak between two of them, at most
  // |q̈|·Δt/2 higher: 50 m/s²·(1 cm / 1.9 m/s)/2 ≈ 0.13 m/s for the accelerations allowed here.
  EXPECT_LE(max_speed(res), rater.speed_limit + 0.13);
  for (const SectionRating& r : res.section_ratings) EXPECT_EQ(r.torque, 0.0);
}

TEST(Planner, ContinuesWithExactSafetyDistancesWhenValidationFails) {
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  rater.regions = {static_disc()};
  rater.exact_margin = 0.1;  // exact safety distances: the disc is 0.1 m larger
  const PlanResult res = plan(scene, 0, rater, point_parameters());
  ASSERT_EQ(res.status, PlanStatus::Solved) << res.message;
  // The approximate search stops as soon as it clears the disc, which is inside the margin.
  EXPECT_TRUE(res.exact_safety_needed);
  EXPECT_GE(res.statistics.validations, 1);
  EXPECT_EQ(res.safety_distances, SafetyDistances::Exact);
  EXPECT_LE(max_penetration(res, rater.regions, rater.exact_margin), kSamplingTolerance);
}

TEST(Planner, EverySearchOptionSolvesTheDisc) {
  struct Option {
    SearchStrategy search;
    bool random_start;
  };
  for (Option o : {Option{SearchStrategy::BottomUp, false}, Option{SearchStrategy::TopDown, false},
                   Option{SearchStrategy::Best, false}, Option{SearchStrategy::BottomUp, true},
                   Option{SearchStrategy::TopDown, true}}) {
    for (TrajectoryType type :
         {TrajectoryType::CubicPointToPoint, TrajectoryType::BangBangPointToPoint, TrajectoryType::BangBangPath}) {
      Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
      AnalyticRater rater;
      rater.regions = {static_disc()};
      PlannerParameters p = point_parameters();
      p.search = o.search;
      p.random_start = o.random_start;
      p.trajectory_type = type;
      const PlanResult res = plan(scene, 0, rater, p);
      const std::string what = "search " + std::to_string(static_cast<int>(o.search)) + " random " +
                               std::to_string(o.random_start) + " type " + std::to_string(static_cast<int>(type));
      ASSERT_EQ(res.status, PlanStatus::Solved) << what;
      EXPECT_LE(max_penetration(res, rater.regions, 0), kSamplingTolerance) << what;
    }
  }
}

/// The goal (1.5, 0) enclosed by an annulus 0.3–0.6 m around it for the whole task: no
/// trajectory can reach it without crossing the ring.
Region ring_around_goal() {
  Region g;
  g.centre = {1.5, 0};
  g.r_inner = 0.3;
  g.r_outer = 0.6;
  return g;
}

TEST(Planner, EnclosedGoalEndsNotSolved) {
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  rater.regions = {ring_around_goal()};
  PlannerParameters p = point_parameters();
  p.time_distance = 0.5;  // few base points, so that the search runs out quickly
  p.max_random = 2;
  p.random_set = 3;
  const PlanResult res = plan(scene, 0, rater, p);
  EXPECT_EQ(res.status, PlanStatus::NotSolved);
  EXPECT_FALSE(res.rating.empty());
  EXPECT_GT(res.worst_rating, 0);
  // Every search, the first, each restart (PlanOptions::max_restarts, alternating the order)
  // and each from an exploration's proposed base points (the ring stops every tree), used its
  // random moves.
  const PlanOptions defaults;
  EXPECT_EQ(res.statistics.restarts, defaults.max_restarts);
  EXPECT_EQ(res.statistics.explorations_found, 0);
  EXPECT_EQ(res.statistics.random_moves,
            (defaults.max_restarts + 1 + res.statistics.explorations_proposed) * p.max_random);
  ASSERT_TRUE(res.trajectory);
  EXPECT_EQ(res.section_ratings.size(), static_cast<size_t>(res.base_points.num_sections()));
  // Without random moves a further restart would repeat a search already made: one restart,
  // in the other order, and no random move.
  p.max_random = 0;
  const PlanResult fixed = plan(scene, 0, rater, p);
  EXPECT_EQ(fixed.status, PlanStatus::NotSolved);
  EXPECT_EQ(fixed.statistics.restarts, 1);
  EXPECT_EQ(fixed.statistics.random_moves, 0);
}

/// A plan of the point robot that runs until `time_limit` [s] (a ring around the goal and
/// practically unlimited random moves) or until `options.termination` stops it.
PlanResult long_plan(const PlanOptions& options, double time_limit = 60) {
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  rater.regions = {ring_around_goal()};
  PlannerParameters p = point_parameters();
  p.time_distance = 0.01;
  p.max_random = 1000000;
  p.time_limit = time_limit;
  return plan(scene, 0, rater, p, options);
}

TEST(Planner, TimeLimitStopsWithTheBestTrajectory) {
  PlannerParameters p;
  p.time_limit = 0.3;
  const PlanResult res = long_plan(PlanOptions{}, p.time_limit);
  EXPECT_EQ(res.status, PlanStatus::TimeLimit);
  // The limit is checked before every section rating; one rating here takes well under 10 ms,
  // so 0.3 s + 0.2 s leaves room for a loaded machine.
  EXPECT_LT(res.statistics.wall_seconds, p.time_limit + 0.2);
  EXPECT_GE(res.statistics.wall_seconds, p.time_limit);
  ASSERT_TRUE(res.trajectory);
  EXPECT_FALSE(res.rating.empty());
}

/// A long wall across the straight line and a ring around the goal: local minima, hence random
/// moves (with the parameters of random_wall_parameters()).
AnalyticRater wall_rater() {
  AnalyticRater rater;
  Region wall;
  wall.centre = {0, 0};
  wall.r_outer = 0.8;
  rater.regions = {wall, ring_around_goal()};
  rater.regions[1].r_inner = 0.3;
  rater.regions[1].r_outer = 0.35;
  return rater;
}
PlannerParameters random_wall_parameters() {
  PlannerParameters p = point_parameters();
  p.random_start = true;
  p.max_random = 3;
  p.random_set = 4;
  p.time_distance = 0.3;
  p.seed = 42;
  return p;
}

TEST(Planner, SameSeedGivesBitIdenticalBasePoints) {
  // Random start and random moves both draw from the seeded generator.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater = wall_rater();
  const PlannerParameters p = random_wall_parameters();
  const PlanResult a = plan(scene, 0, rater, p);
  const PlanResult b = plan(scene, 0, rater, p);
  EXPECT_EQ(a.status, b.status);
  expect_same_base_points(a, b);
  EXPECT_EQ(a.statistics.moves, b.statistics.moves);
  EXPECT_EQ(a.statistics.random_moves, b.statistics.random_moves);
  EXPECT_GT(a.statistics.random_moves, 0);  // the generator was used
}

TEST(Planner, StartOrGoalInsideARegionIsInvalid) {
  AnalyticRater rater;
  Region g = static_disc();
  g.centre = {-1.5, 0};
  rater.regions = {g};
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  PlanResult res = plan(scene, 0, rater, point_parameters());
  EXPECT_EQ(res.status, PlanStatus::InvalidStart);
  EXPECT_FALSE(res.message.empty());
  rater.regions[0].centre = {1.5, 0};
  res = plan(scene, 0, rater, point_parameters());
  EXPECT_EQ(res.status, PlanStatus::InvalidGoal);
  // A region passing the goal only in the middle of the task does not make it invalid.
  rater.regions[0].t_from = 1;
  rater.regions[0].t_to = 2;
  res = plan(scene, 0, rater, point_parameters());
  EXPECT_EQ(res.status, PlanStatus::Solved);
}

TEST(Planner, StartOutsideTheLimitsIsInvalid) {
  AnalyticRater rater;
  Scene scene = point_robot_scene({-2.5, 0}, 0, {1.5, 0}, 4);
  PlanResult res = plan(scene, 0, rater, point_parameters());
  EXPECT_EQ(res.status, PlanStatus::InvalidStart);
  EXPECT_NE(res.message.find("'x'"), std::string::npos) << res.message;
  scene = point_robot_scene({-1.5, 0}, 0, {1.5, 3}, 4);
  res = plan(scene, 0, rater, point_parameters());
  EXPECT_EQ(res.status, PlanStatus::InvalidGoal);
}

TEST(Planner, BadInputRaisesInputError) {
  AnalyticRater rater;
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  PlannerParameters p = point_parameters();
  p.epsilon = 0;
  EXPECT_THROW(plan(scene, 0, rater, p), InputError);
  p = point_parameters();
  p.time_distance = -1;
  EXPECT_THROW(plan(scene, 0, rater, p), InputError);
  EXPECT_THROW(plan(scene, 1, rater, point_parameters()), InputError);  // no such task
  Scene bad = scene;
  bad.tasks[0].q_goal = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(plan(bad, 0, rater, point_parameters()), InputError);
  bad = scene;
  bad.tasks[0].t_goal = bad.tasks[0].t_start;
  EXPECT_THROW(plan(bad, 0, rater, point_parameters()), InputError);
}

TEST(Planner, ProgressIsReported) {
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  rater.regions = {static_disc()};
  std::vector<PlanProgress> seen;
  ProgressCallback callback = [&](const PlanProgress& p) { seen.push_back(p); };
  PlanOptions options;
  options.progress = &callback;
  options.progress_interval = 0;  // every rating
  const PlanResult res = plan(scene, 0, rater, point_parameters(), options);
  ASSERT_EQ(res.status, PlanStatus::Solved);
  ASSERT_GT(seen.size(), 2u);
  for (size_t k = 1; k < seen.size(); ++k) {
    EXPECT_GE(seen[k].elapsed, seen[k - 1].elapsed);
    EXPECT_GE(seen[k].moves, seen[k - 1].moves);
  }
  EXPECT_GT(seen.front().worst_rating, 0);  // the straight line collides
  EXPECT_EQ(seen.back().worst_rating, 0);
  EXPECT_EQ(seen.back().base_points, static_cast<int>(res.base_points.points.size()));
  EXPECT_EQ(seen.back().moves, res.statistics.moves);
}

/// Optimisation rating: min(1, distance of the section from a point P), sampled like the rater.
class DistanceFromPoint : public OptimisationRater {
 public:
  Eigen::Vector2d point{0, 0};
  double rate_section(const Trajectory& trajectory, int section) override {
    const auto& pts = trajectory.base_points().points;
    const double t0 = pts[section].t, t1 = pts[section + 1].t;
    TrajectoryState st;
    double d = 1;
    for (int k = 0; k <= 400; ++k) {
      trajectory.evaluate(t0 + (t1 - t0) * k / 400, st);
      d = std::min(d, (st.q.head<2>() - point).norm());
    }
    return d;
  }
};

TEST(Planner, OptimisationRatingCountsOnceMandatoryRatingsAreZero) {
  // No obstacle: the straight line is free at once, but passes through P = (0, 0). With
  // c_o = −0.3 the planner must keep optimising until every section stays 0.3 m from P.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  DistanceFromPoint distance;
  PlanOptions options;
  options.optimisation = {OptimisationTerm{&distance, 1, 1}};
  PlannerParameters p = point_parameters();
  p.zero = -0.3;
  const PlanResult res = plan(scene, 0, rater, p, options);
  ASSERT_EQ(res.status, PlanStatus::Solved) << res.message;
  EXPECT_GT(res.statistics.iterations, 0);
  for (int s = 0; s < res.base_points.num_sections(); ++s)
    EXPECT_GE(distance.rate_section(*res.trajectory, s), 0.3) << "section " << s;
  for (const SectionRating& r : res.section_ratings) EXPECT_EQ(r.collision, 0.0);
}

}  // namespace
}  // namespace tvplan

namespace tvplan {
namespace {

TEST(Planner, RandomDiscScenesAreSolvedOrReportedHonestly) {
  // Random scenes of one to three discs (some moving) between start and goal. Whatever the
  // outcome, a Solved trajectory must really be free (checked independently every 0.1 ms) and the
  // reported ratings must be the rater's; start/goal verdicts must match the regions.
  std::mt19937_64 rng(20240607);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  int solved = 0, invalid = 0, total = 40;
  for (int i = 0; i < total; ++i) {
    Scene scene = point_robot_scene({-1.5, uniform(-1, 1)}, 0, {1.5, uniform(-1, 1)}, 4);
    AnalyticRater rater;
    const int count = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < count; ++k) {
      Region g;
      g.centre = {uniform(-1, 1), uniform(-1, 1)};
      g.r_outer = uniform(0.2, 0.5);
      if (rng() % 2) g.velocity = {uniform(-0.3, 0.3), uniform(-0.3, 0.3)};
      rater.regions.push_back(g);
    }
    PlannerParameters p = point_parameters();
    p.seed = static_cast<std::uint64_t>(i);
    p.max_random = 2;
    p.random_set = 5;
    p.time_distance = 0.2;
    const PlanResult res = plan(scene, 0, rater, p);
    SCOPED_TRACE("scene " + std::to_string(i) + ": " + to_string(res.status));
    ASSERT_NE(res.status, PlanStatus::TimeLimit);
    const Task& task = scene.tasks[0];
    double start_depth = 0, goal_depth = 0;
    for (const Region& g : rater.regions) {
      start_depth += depth(g, task.q_start.head<2>(), task.t_start, 0);
      goal_depth += depth(g, task.q_goal.head<2>(), task.t_goal, 0);
    }
    if (res.status == PlanStatus::InvalidStart || res.status == PlanStatus::InvalidGoal) {
      ++invalid;
      // The planner rates a rest of δ at the start (goal): some region must reach it then.
      const bool at_start = res.status == PlanStatus::InvalidStart;
      const Eigen::Vector2d q = (at_start ? task.q_start : task.q_goal).head<2>();
      double worst = 0;
      for (int k = 0; k <= 100; ++k) {
        const double t = at_start ? task.t_start + p.time_distance * k / 100 : task.t_goal - p.time_distance * k / 100;
        for (const Region& g : rater.regions) worst = std::max(worst, depth(g, q, t, 0));
      }
      EXPECT_GT(worst, 0.0);
      continue;
    }
    EXPECT_EQ(start_depth, 0.0);
    EXPECT_EQ(goal_depth, 0.0);
    if (res.status == PlanStatus::Solved) {
      ++solved;
      EXPECT_LE(max_penetration(res, rater.regions, 0), kSamplingTolerance);
    } else {
      EXPECT_FALSE(res.rating.empty());
    }
    for (int s = 0; s < res.base_points.num_sections(); ++s) {
      const SectionRating fresh = rater.rate_section(*res.trajectory, s, res.safety_distances);
      EXPECT_EQ(fresh.collision, res.section_ratings[s].collision);
    }
  }
  std::printf("random disc scenes: %d solved, %d invalid start/goal, %d not solved of %d\n", solved, invalid,
              total - solved - invalid, total);
}

}  // namespace
}  // namespace tvplan

// ---------------------------------------------------------------------------------------------
// End to end with the real ratings (collision ch. 7, torque ch. 6) on the demo scene.

namespace tvplan {
namespace {

TEST(Planner, SolvesTheDemoSceneWithTheRealRatings) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/demo.xml");
  auto rater = make_section_rater(scene, 0, scene.parameters);
  const PlanResult a = plan(scene, 0, *rater, scene.parameters);
  ASSERT_EQ(a.status, PlanStatus::Solved) << a.message;
  EXPECT_EQ(a.safety_distances, SafetyDistances::Exact);
  for (const SectionRating& r : a.section_ratings) {
    EXPECT_EQ(r.collision, 0.0);
    EXPECT_EQ(r.torque, 0.0);
  }
  // An independent check of every section: the exact dynamic collision test finds nothing.
  const CollisionWorld world = make_collision_world(scene, scene.tasks[0].robot);
  CollisionRatingData data = make_collision_rating_data(world);
  for (int s = 0; s < a.base_points.num_sections(); ++s) {
    const SectionCollision c = first_collision(world, data, *a.trajectory, s, scene.parameters.precision);
    EXPECT_EQ(c.status, SectionCollision::Status::Free) << "section " << s << ": " << c.message;
  }
  // Deterministic with the real rater too.
  auto rater2 = make_section_rater(scene, 0, scene.parameters);
  const PlanResult b = plan(scene, 0, *rater2, scene.parameters);
  expect_same_base_points(a, b);
}

/// Two runs took the same search path: the same status, accepted operations and base points.
void expect_same_search_path(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.statistics.moves, b.statistics.moves);
  EXPECT_EQ(a.statistics.move_attempts, b.statistics.move_attempts);
  EXPECT_EQ(a.statistics.adds, b.statistics.adds);
  EXPECT_EQ(a.statistics.deletes, b.statistics.deletes);
  EXPECT_EQ(a.statistics.random_moves, b.statistics.random_moves);
  expect_same_base_points(a, b);
}

// Issue 16: PlanOptions::max_iterations, the deterministic budget of the base-point study.
// Fails if the search goes on past the budget, does not say that the budget ended it, takes
// another path on a second run, or if a budget the search does not reach changes the result.
TEST(Planner, AnIterationBudgetEndsTheSearchDeterministically) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/puma-bottleneck.xml");
  auto run = [&](long long budget) {
    auto rater = make_section_rater(scene, 0, scene.parameters);
    PlanOptions o;
    o.max_iterations = budget;
    return plan(scene, 0, *rater, scene.parameters, o);
  };
  const PlanResult free = run(0);
  ASSERT_EQ(free.status, PlanStatus::Solved) << free.message;
  ASSERT_GE(free.statistics.iterations, 3) << "puma-bottleneck needs several rounds for this test";
  EXPECT_FALSE(free.statistics.iteration_budget_spent);
  const PlanResult a = run(2), b = run(2);
  EXPECT_EQ(a.status, PlanStatus::NotSolved);
  EXPECT_TRUE(a.statistics.iteration_budget_spent);
  EXPECT_EQ(a.statistics.iterations, 2);
  expect_same_search_path(a, b);
  const PlanResult enough = run(free.statistics.iterations);
  EXPECT_FALSE(enough.statistics.iteration_budget_spent);
  expect_same_search_path(free, enough);
}

/// Puma-star planned with `without` (an extension switched off) and with the default options:
/// the two results and their raters' statistics.
struct PumaStarRuns {
  PlanResult without, with;
  RatingStatistics rated_without, rated_with;
};
PumaStarRuns plan_puma_star_with_and_without(const PlanOptions& without) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/puma-star.xml");
  PumaStarRuns runs;
  auto rater_a = make_section_rater(scene, 0, scene.parameters);
  runs.without = plan(scene, 0, *rater_a, scene.parameters, without);
  runs.rated_without = rater_a->statistics();
  auto rater_b = make_section_rater(scene, 0, scene.parameters);
  runs.with = plan(scene, 0, *rater_b, scene.parameters, PlanOptions{});
  runs.rated_with = rater_b->statistics();
  return runs;
}

TEST(Planner, BoundedRatingsChangeNoDecision) {
  // Branch and bound (PlanOptions::bounded_ratings) only stops ratings whose section would be
  // rejected anyway, so the search must take exactly the same path with and without it: same
  // base points, same accepted moves, adds and deletes; only the work differs. Puma-star
  // rejects thousands of moves and runs in about a second.
  PlanOptions full;
  full.bounded_ratings = false;
  const PumaStarRuns r = plan_puma_star_with_and_without(full);
  expect_same_search_path(r.without, r.with);
  EXPECT_EQ(r.without.statistics.ratings_cut, 0);
  EXPECT_GT(r.with.statistics.ratings_cut, 0);  // the bound did stop ratings
  EXPECT_LT(r.rated_with.collision_tests, r.rated_without.collision_tests);
}

TEST(Planner, BoundedRatingTestsAreCountedByPhase) {
  // PlanStatistics::bounded_tests: the collision tests of bounded ratings by phase. Without
  // bounds there are none; with them every phase has tests on puma-star (it rejects thousands
  // of moves, by probes and in full ratings, and accepts some), and together they are the
  // tests of the bounded ratings, a part of all the rater made (the unbounded ratings of the
  // first trajectory, addSection and validation are the rest).
  PlanOptions full;
  full.bounded_ratings = false;
  const PumaStarRuns r = plan_puma_star_with_and_without(full);
  const BoundedRatingTests& none = r.without.statistics.bounded_tests;
  EXPECT_EQ(none.probes + none.instant_probes + none.rejected + none.complete, 0);
  const BoundedRatingTests& t = r.with.statistics.bounded_tests;
  EXPECT_GT(t.probes, 0);
  EXPECT_GT(t.instant_probes, 0);
  EXPECT_GT(t.rejected, 0);
  EXPECT_GT(t.complete, 0);
  EXPECT_LT(t.probes + t.instant_probes + t.rejected + t.complete, r.rated_with.collision_tests);
}

TEST(Planner, TakingFromPrecedentsChangesNoDecision) {
  // PlanOptions::take_from_precedent: a moved section takes the outcomes of links the move
  // leaves where they were from the rating before the move. Same answers, so the same search.
  PlanOptions own;
  own.take_from_precedent = false;
  const PumaStarRuns r = plan_puma_star_with_and_without(own);
  expect_same_search_path(r.without, r.with);
  EXPECT_EQ(r.rated_without.outcomes_taken, 0);
  EXPECT_GT(r.rated_with.outcomes_taken, 0);
}

TEST(Planner, ProbingRejectionInstantsChangesNoDecision) {
  // PlanOptions::probe_rejection_instants: a moved section is probed where ratings of it were
  // last cut (RejectionInstants). A probe gives only a lower bound, so the same moves are
  // rejected and the same search path taken; the probes must have run and rejected moves.
  PlanOptions plain;
  plain.probe_rejection_instants = false;
  const PumaStarRuns r = plan_puma_star_with_and_without(plain);
  expect_same_search_path(r.without, r.with);
  EXPECT_EQ(r.without.statistics.instant_probes, 0);
  EXPECT_GT(r.with.statistics.instant_probes, 0);
  EXPECT_GT(r.with.statistics.instant_rejections, 0);
  EXPECT_LE(r.with.statistics.instant_rejections, r.with.statistics.instant_probes);
}

/// The analytic rater with its collision ratings rounded up to steps of `step` (none if 0); in
/// steps of 0.1 several sections often rate alike, and the worst rating of Def. 8.4 (8.1) is
/// then shared by k ≥ 2 sections. It honours RatingBound as the real rater does (a rating the
/// bound rejects comes back exceeded).
class TiedRater : public SectionRater {
 public:
  AnalyticRater inner;
  double step = 0.1;
  long long cut = 0;
  SectionRating rate_section(const Trajectory& trajectory, int section, SafetyDistances mode) override {
    SectionRating r = inner.rate_section(trajectory, section, mode);
    if (step > 0) r.collision = std::ceil(r.collision / step) * step;
    return r;
  }
  SectionRating rate_section(const Trajectory& trajectory, int section, SafetyDistances mode,
                             const RatingBound& bound) override {
    SectionRating r = rate_section(trajectory, section, mode);
    if (bound.rejects(r.collision)) {
      r.exceeded = true;
      r.torque = 0;
      ++cut;
    }
    return r;
  }
  const RatingStatistics& statistics() const override { return inner.statistics(); }
};

/// Plans 12 random scenes of one to three discs with and without bounded ratings, with the
/// ratings in steps of `step` and the given ε: the search must take the same path.
void expect_bounds_change_no_decision(double step, double epsilon, unsigned seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  PlanOptions full;
  full.bounded_ratings = false;
  long long cut = 0;
  for (int i = 0; i < 12; ++i) {
    Scene scene = point_robot_scene({-1.5, uniform(-0.5, 0.5)}, 0, {1.5, uniform(-0.5, 0.5)}, 4);
    TiedRater a_rater, b_rater;
    a_rater.step = b_rater.step = step;
    const int count = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < count; ++k) {
      Region g;
      g.centre = {uniform(-0.8, 0.8), uniform(-0.6, 0.6)};
      g.r_outer = uniform(0.2, 0.4);
      a_rater.inner.regions.push_back(g);
    }
    b_rater.inner.regions = a_rater.inner.regions;
    PlannerParameters p = point_parameters();
    p.time_distance = 0.2;
    p.epsilon = epsilon;
    const PlanResult a = plan(scene, 0, a_rater, p, full);
    const PlanResult b = plan(scene, 0, b_rater, p, PlanOptions{});
    SCOPED_TRACE("scene " + std::to_string(i) + ": " + to_string(a.status));
    expect_same_search_path(a, b);
    EXPECT_EQ(a_rater.cut, 0);
    cut += b_rater.cut;
  }
  EXPECT_GT(cut, 0);  // the bound did stop ratings
}

TEST(Planner, BoundedRatingsChangeNoDecisionWhenSectionsTie) {
  // With ratings in steps, the worst rating a move must beat is often shared by several
  // sections; the bounded rating then rejects once as many sections of the moved trajectory
  // reach it, and not before.
  expect_bounds_change_no_decision(0.1, 1e-4, 20261213);
}

TEST(Planner, BoundedRatingsChangeNoDecisionWithLargeEpsilon) {
  // With a large ε most rejected moves lower the worst section, but by too little for (8.2) of
  // Def. 8.4; the bounded rating rejects them from lower bounds of the ratings, before any
  // section reaches the worst rating. That must reject exactly what the full ratings reject.
  expect_bounds_change_no_decision(0, 0.05, 20261214);
  expect_bounds_change_no_decision(0.1, 0.2, 20261215);
}

TEST(Planner, BoundedRatingsChangeNoDecisionWithRandomMoves) {
  // randomSection's set is rated with bounds too: a random trajectory stops being rated once
  // it cannot be the one taken (not better than an earlier one, or a later one is better). The
  // analytic wall forces random moves; the search must take the same path as with full ratings.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  TiedRater a_rater, b_rater;
  a_rater.inner = wall_rater();
  b_rater.inner = wall_rater();
  a_rater.step = b_rater.step = 0;
  const PlannerParameters p = random_wall_parameters();
  PlanOptions full;
  full.bounded_ratings = false;
  const PlanResult a = plan(scene, 0, a_rater, p, full);
  const PlanResult b = plan(scene, 0, b_rater, p, PlanOptions{});
  expect_same_search_path(a, b);
  EXPECT_GT(b.statistics.random_moves, 0);
  EXPECT_EQ(a_rater.cut, 0);
  EXPECT_GT(b_rater.cut, 0);
}

TEST(Planner, RestartInTheOtherOrderSolvesPumaBottleneck) {
  // puma-bottleneck (bottom-up, no random moves) stalls in the basin bottom-up first
  // improvement descends into (the base joint swings round); the dissertation's search gives
  // up there. The restart from the trivial trajectory in top-down order
  // (PlanOptions::restart_other_order) is solved, and the solution passes the independent
  // re-check of `tvplan verify` (dense samples, exact interval collision test, torques).
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/puma-bottleneck.xml");
  ASSERT_EQ(scene.parameters.search, SearchStrategy::BottomUp);
  ASSERT_EQ(scene.parameters.max_random, 0);
  // One run: a restart happens only when the first search has given up (so without it the
  // result would be NotSolved), and the first search stalled although it switched its order.
  auto rater = make_section_rater(scene, 0, scene.parameters);
  const PlanResult b = plan(scene, 0, *rater, scene.parameters, PlanOptions{});
  ASSERT_EQ(b.status, PlanStatus::Solved);
  EXPECT_EQ(b.statistics.restarts, 1);
  EXPECT_GE(b.statistics.order_switches, 1);
  const VerifyResult v = verify_trajectory(scene, 0, sample_trajectory(*b.trajectory, 0.01), scene.parameters.precision);
  EXPECT_TRUE(v.ok) << (v.violations.empty() ? "" : v.violations.front().message);
}

/// Approximate ratings that never reach zero although the exact ones are zero everywhere (the
/// approximate test instants see a near miss that the exact bisection does not rate).
class ApproximateOnlyRater : public SectionRater {
 public:
  SectionRating rate_section(const Trajectory& trajectory, int section, SafetyDistances mode) override {
    // Resting is free either way (so the task is valid); moving rates 0.1 approximately.
    const auto& points = trajectory.base_points().points;
    const bool rests = points[section].q == points[section + 1].q;
    SectionRating r;
    r.collision = mode == SafetyDistances::Approximate && !rests ? 0.1 : 0.0;
    return r;
  }
  const RatingStatistics& statistics() const override { return stats; }
  RatingStatistics stats;
};

TEST(Planner, GivingUpChecksTheBestTrajectoryWithExactSafetyDistances) {
  // No move, add or delete can improve a constant rating and no random move is allowed, so
  // the search gives up; the exact ratings of its best trajectory are zero, which is Solved.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  ApproximateOnlyRater rater;
  PlannerParameters p = point_parameters();
  p.max_random = 0;
  const PlanResult res = plan(scene, 0, rater, p);
  EXPECT_EQ(res.status, PlanStatus::Solved);
  EXPECT_EQ(res.safety_distances, SafetyDistances::Exact);
  EXPECT_GE(res.statistics.validations, 1);
  for (const SectionRating& r : res.section_ratings) EXPECT_EQ(r.collision, 0.0);
}

TEST(SectionShare, HelpRunsTheOfferUntilWithdrawnAndWithdrawWaitsForHelpers) {
  SectionShare share;
  EXPECT_FALSE(share.help(kMainThread));  // nothing offered
  std::atomic<int> taken{0}, next{0};
  std::atomic<bool> helper_inside{false}, release{false};
  const SectionShare::Help take = [&](const Worker& w) {
    if (!w.main) {  // the helper stays inside until the owner has begun to withdraw
      helper_inside = true;
      while (!release) std::this_thread::yield();
    }
    while (next++ < 8) ++taken;
  };
  share.offer(take);
  std::thread helper([&] { EXPECT_TRUE(share.help(Worker{false, 0})); });
  while (!helper_inside) std::this_thread::yield();
  std::atomic<bool> withdrawn{false};
  std::thread owner([&] {
    share.withdraw();
    withdrawn = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(withdrawn);  // the helper is still running `take`
  release = true;
  helper.join();
  owner.join();
  EXPECT_TRUE(withdrawn);
  EXPECT_FALSE(share.help(kMainThread));  // the offer has ended
  EXPECT_EQ(taken, 8);  // every item taken once, all by the helper
}

/// Plans with no helper threads and with `helpers`, and expects the same search path.
void expect_same_search(const Scene& scene, const PlannerParameters& p, SectionRater& alone, SectionRater& together,
                        const std::vector<SectionRater*>& helpers) {
  const PlanResult a = plan(scene, 0, alone, p, PlanOptions{});
  PlanOptions threaded;
  threaded.helper_raters = helpers;
  const PlanResult b = plan(scene, 0, together, p, threaded);
  expect_same_search_path(a, b);
  EXPECT_EQ(a.statistics.speculative_ratings, 0);
  EXPECT_GT(b.statistics.speculative_ratings, 0);
}

TEST(Planner, HelperThreadsChangeNoDecision) {
  // Speculative evaluation (PlanOptions::helper_raters) rates moves ahead on other threads and
  // the random set in parallel; the search must take exactly the sequential path.
  // The real ratings on puma-star (moveSection, addSection):
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/puma-star.xml");
  auto alone = make_section_rater(scene, 0, scene.parameters);
  auto together = make_section_rater(scene, 0, scene.parameters);
  auto helper = make_section_rater(scene, 0, scene.parameters);
  expect_same_search(scene, scene.parameters, *alone, *together, {helper.get()});
  EXPECT_GT(helper->statistics().collision_tests, 0);  // the helper did rate
  // The planner's own rater cannot double as a helper.
  PlanOptions self;
  self.helper_raters = {together.get()};
  EXPECT_THROW(plan(scene, 0, *together, scene.parameters, self), InputError);
}

TEST(Planner, HelperThreadsChangeNoDecisionWithRandomMoves) {
  // The analytic wall that forces random moves (randomSection rates its set in parallel), with
  // a random start of the move list, on two helper threads.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater alone = wall_rater(), together = wall_rater(), helper_1 = wall_rater(), helper_2 = wall_rater();
  const PlannerParameters p = random_wall_parameters();
  expect_same_search(scene, p, alone, together, {&helper_1, &helper_2});
  EXPECT_GT(plan(scene, 0, alone, p).statistics.random_moves, 0);
}

// ---------------------------------------------------------------------------------------------
// Regression tests for the stalls found on the Puma scenes (step escalation, ε near zero).

/// AnalyticRater with its collision rating passed through `map`.
class MappedRater : public SectionRater {
 public:
  explicit MappedRater(std::function<double(double)> f) : map(std::move(f)) {}
  AnalyticRater inner;
  std::function<double(double)> map;
  SectionRating rate_section(const Trajectory& trajectory, int section, SafetyDistances mode) override {
    SectionRating r = inner.rate_section(trajectory, section, mode);
    r.collision = map(r.collision);
    return r;
  }
  const RatingStatistics& statistics() const override { return inner.statistics(); }
};

/// A flat collision rating: a section inside a region is rated 0.25 whatever the depth (like
/// the Puma's Ĉ_l = r_l + d plateau once a parent link collides), so only a move that clears
/// the region changes the rating.
MappedRater flat_rater() {
  return MappedRater([](double c) { return c > 0 ? 0.25 : 0.0; });
}

TEST(Planner, StepEscalationLeavesAFlatRating) {
  // A disc of radius 0.5 m on the straight line from (−1.5, 0) to (1.5, 0); the rating is flat
  // inside it, so no move by λ = 0.1 m helps: the base points must move ≥ 0.5 m at once. With
  // max_random = 0 the dissertation's moveSection gives up; 2³λ = 0.8 m clears the disc.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  MappedRater rater = flat_rater();
  Region g;
  g.r_outer = 0.5;
  rater.inner.regions.push_back(g);
  PlannerParameters p = point_parameters();
  p.max_random = 0;
  PlanOptions plain;
  plain.step_escalations = 0;
  plain.explore_on_stall = false;  // the exploration (explore.h) would find a way round the disc too
  const PlanResult stuck = plan(scene, 0, rater, p, plain);
  EXPECT_EQ(stuck.status, PlanStatus::NotSolved);
  const PlanResult res = plan(scene, 0, rater, p, PlanOptions{});
  ASSERT_EQ(res.status, PlanStatus::Solved);
  EXPECT_LE(max_penetration(res, rater.inner.regions, 0), kSamplingTolerance);
  // Same seed, same base points (the cache and the escalation are deterministic).
  const PlanResult again = plan(scene, 0, rater, p, PlanOptions{});
  expect_same_base_points(again, res);
}

/// The collision rating scaled by 0.1 (ratings far below ε).
MappedRater scaled_rater() {
  return MappedRater([](double c) { return 0.1 * c; });
}

TEST(Planner, EpsilonShrinksNearZero) {
  // A disc across the straight line: mean depths of a few cm scaled by 0.1 give ratings of a
  // few 1e-3 that fall below ε = 1e-3 as the path leaves the disc (as the Puma's last
  // millimetres of collision are below the scenes' ε = 1e-3 m). With a fixed ε a move is then
  // accepted only if it zeroes the rating at once, and the search stops short; with ε reduced
  // like λ (8.3) the graded improvements keep counting.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  MappedRater rater = scaled_rater();
  Region g;
  g.centre = {0, -0.1};
  g.r_outer = 0.3;
  rater.inner.regions.push_back(g);
  PlannerParameters p = point_parameters();
  p.max_random = 0;
  p.epsilon = 1e-3;
  PlanOptions fixed;
  fixed.reduce_epsilon = false;
  fixed.step_escalations = 0;  // so that only large steps do not zero it by chance
  fixed.explore_on_stall = false;  // the search's own stop is what is measured
  PlanOptions reduced;
  reduced.step_escalations = 0;
  const PlanResult with_fixed = plan(scene, 0, rater, p, fixed);
  const PlanResult with_reduced = plan(scene, 0, rater, p, reduced);
  EXPECT_EQ(with_fixed.status, PlanStatus::NotSolved);
  // It stops within about ε of zero (1.16e-3 here; 2ε allows other float orders): where a step
  // of λ' improves the rating by less than ε.
  EXPECT_LT(with_fixed.worst_rating, 2 * p.epsilon);
  EXPECT_EQ(with_reduced.status, PlanStatus::Solved);
  EXPECT_LE(max_penetration(with_reduced, rater.inner.regions, 0), kSamplingTolerance);
}

// A rating that replaces one under the same key gives the old record's bytes back: the same
// section rated again with a 40 MB record (more than half of the 64 MB budget) keeps its record.
// Before, the budget counted both and dropped the second record.
TEST(Planner, RatingCacheGivesAReplacedRecordsBytesBack) {
  RatingCache cache;
  auto record = std::make_shared<CollisionRecord>();
  record->active.assign(size_t{40} << 20, 0);
  SectionRating rating;
  rating.record = record;
  for (int round = 0; round < 3; ++round) {
    cache.insert("section", rating);
    const std::optional<SectionRating> kept = cache.find("section", RatingBound{});
    ASSERT_TRUE(kept.has_value()) << "round " << round;
    EXPECT_NE(kept->record, nullptr) << "round " << round;
  }
}

TEST(Planner, RatingCacheAvoidsRatingTheSameMotionTwice) {
  // The planner's rating requests = real ratings + cache hits; the section ratings it reports
  // equal fresh ratings of the same trajectory (no stale entry).
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  Region g;
  g.r_outer = 0.4;
  rater.regions.push_back(g);
  PlannerParameters p = point_parameters();
  const PlanResult res = plan(scene, 0, rater, p);
  ASSERT_EQ(res.status, PlanStatus::Solved);
  EXPECT_EQ(rater.calls, res.statistics.sections_rated);
  EXPECT_GT(res.statistics.rating_cache_hits, 0);
  for (int s = 0; s < res.base_points.num_sections(); ++s)
    EXPECT_EQ(rater.rate_section(*res.trajectory, s, res.safety_distances).collision, res.section_ratings[s].collision);
}


// ---------------------------------------------------------------------------------------------
// The operations of 8.2 driven alone on a SearchContext, and the termination condition

/// A trajectory of the point robot through the given base points (x, y, t), rated fully.
RatedTrajectory rated(SearchContext& ctx, const std::vector<std::array<double, 3>>& points) {
  BasePointTrajectory bp;
  for (const auto& p : points) bp.points.push_back(BasePoint{Eigen::Vector2d(p[0], p[1]), p[2]});
  return ctx.evaluator.rate_all(bp);
}

TEST(Search, MoveSectionLowersThatSectionAndKeepsTheOthers) {
  // Fails if move_section does not move the worst section out of the disc, or touches base
  // points that do not bound it.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  rater.regions = {static_disc()};
  const PlannerParameters p = point_parameters();
  const PlanOptions options;
  SearchContext ctx(scene.robots[0], rater, p, options, TerminationCondition::never());
  const RatedTrajectory to = rated(ctx, {{-1.5, 0, 0}, {-1, 0, 1}, {0, 0, 2}, {1, 0, 3}, {1.5, 0, 4}});
  const int s = ctx.order.max_rating(to);
  ASSERT_TRUE(s == 1 || s == 2);
  ctx.list = generate_list(ctx);
  RatedTrajectory tn;
  ASSERT_TRUE(move_section(ctx, tn, to, s, true));
  EXPECT_LT(tn.mandatory[s], to.mandatory[s]);
  EXPECT_TRUE(ctx.order.smaller_whole(tn, to));
  for (int k = 0; k < 5; ++k)
    if (k != s && k != s + 1) {
      EXPECT_TRUE(same_point(tn.bp.points[k], to.bp.points[k])) << "base point " << k;
    }
  EXPECT_GT(ctx.statistics.moves, 0);
}

/// Rates every section by where base point 1 is in y: 2 − y on a slope that ends at a cliff
/// (rating 10) at y = 1.45 m.
class SlopeRater : public SectionRater {
 public:
  SectionRating rate_section(const Trajectory& trajectory, int, SafetyDistances) override {
    const double y = trajectory.base_points().points[1].q[1];
    SectionRating r;
    r.collision = y < 1.45 ? 2 - y : 10;
    return r;
  }
  const RatingStatistics& statistics() const override { return stats_; }

 private:
  RatingStatistics stats_;
};

TEST(Search, StepMemoryBisectsTowardsTheStepThatFailed) {
  // PlanOptions::step_memory. Base point 1 climbs the slope in y with λ = 0.1 m: 0.1, 0.2, 0.4,
  // 0.8 accepted, 1.6 over the cliff. The dissertation starts again at λ from 0.8 and doubles
  // (0.9, 1.0, 1.2; then 1.3, 1.4): 9 accepted steps. With the memory the next steps start at
  // half the last one (+0.4: 1.2, then +0.2: 1.4), and λ (1.5) fails: 6 steps to the same point.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  const PlannerParameters p = point_parameters();
  auto climb = [&](bool memory) {
    SlopeRater rater;
    PlanOptions options;
    options.step_memory = memory;
    options.step_escalations = 0;
    SearchContext ctx(scene.robots[0], rater, p, options, TerminationCondition::never());
    const RatedTrajectory to = rated(ctx, {{-1.5, 0, 0}, {0, 0, 2}, {1.5, 0, 4}});
    ctx.list = generate_list(ctx);
    RatedTrajectory tn;
    EXPECT_TRUE(move_section(ctx, tn, to, 0, true));
    EXPECT_NEAR(tn.bp.points[1].q[1], 1.4, 1e-9);
    return ctx.statistics.moves;
  };
  EXPECT_EQ(climb(false), 9);
  EXPECT_EQ(climb(true), 6);
}

TEST(Search, MoveKeepsTheTimeDistance) {
  // Fails if a time move may bring a base point closer than δ to a neighbour (the planner's
  // move() and trajectory/'s shift_section_times disagree) or if a move changes the start.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  const PlannerParameters p = point_parameters();  // λ_t = 0.2 s, δ = 0.1 s
  const PlanOptions options;
  SearchContext ctx(scene.robots[0], rater, p, options, TerminationCondition::never());
  const RatedTrajectory to = rated(ctx, {{-1.5, 0, 0}, {0, 0, 2}, {0.5, 0, 2.25}, {1.5, 0, 4}});
  BasePointTrajectory bp;
  std::vector<int> changed;
  EXPECT_FALSE(move(ctx, to.bp, 1, MoveTuple{2, 1, 0}, 1, bp, changed));   // 2.2 > 2.25 − δ
  EXPECT_TRUE(move(ctx, to.bp, 1, MoveTuple{2, -1, 0}, 1, bp, changed));   // 1.8
  EXPECT_EQ(changed, std::vector<int>{1});
  EXPECT_FALSE(move(ctx, to.bp, 0, MoveTuple{0, 1, 0}, 1, bp, changed));   // the start is fixed
  EXPECT_TRUE(move(ctx, to.bp, 1, MoveTuple{2, 1, 1}, 1, bp, changed));    // both: 2.2, 2.45
  EXPECT_DOUBLE_EQ(bp.points[2].t, 2.45);
}

TEST(Search, AddSectionInsertsABasePointAtTheWorstInstant) {
  // Fails if addSection does not add a base point, or adds it elsewhere than near the worst
  // instant of the section (the disc is crossed around t = 2 s, the middle would be 2 s too, so
  // the disc is put off the middle: at x = 0.6 the straight line passes it at t ≈ 2.8 s).
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  Region disc = static_disc();
  disc.centre = {0.6, 0.05};
  disc.r_outer = 0.3;
  rater.regions = {disc};
  PlannerParameters p = point_parameters();
  const PlanOptions options;
  SearchContext ctx(scene.robots[0], rater, p, options, TerminationCondition::never());
  RatedTrajectory to = rated(ctx, {{-1.5, 0, 0}, {-1.4, 0, 0.5}, {1.5, 0, 4}});
  to.ratings[1].worst_time = 2.8;  // the analytic rater reports no worst instant; set it
  RatedTrajectory tn;
  ASSERT_TRUE(add_section(ctx, tn, to, 1));
  EXPECT_GT(tn.bp.num_sections(), to.bp.num_sections());
  EXPECT_TRUE(ctx.order.smaller_whole(tn, to));
  bool near_worst = false;
  for (const BasePoint& b : tn.bp.points) near_worst |= std::abs(b.t - 2.8) < 0.45;
  EXPECT_TRUE(near_worst);
}

TEST(Search, DeleteSectionRemovesABasePointWhenTheRatingAllows) {
  // A detour point that is not needed (no obstacle) but makes the section too fast for the
  // speed limit: deleting it lowers the rating. Fails if deleteSection keeps it.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  AnalyticRater rater;
  rater.speed_limit = 1.2;
  const PlannerParameters p = point_parameters();
  const PlanOptions options;
  SearchContext ctx(scene.robots[0], rater, p, options, TerminationCondition::never());
  const RatedTrajectory to = rated(ctx, {{-1.5, 0, 0}, {0, 1.8, 2}, {1.5, 0, 4}});
  ASSERT_FALSE(ctx.order.zero(to));
  RatedTrajectory tn;
  ASSERT_TRUE(delete_section(ctx, tn, to, ctx.order.max_rating(to)));
  EXPECT_LT(tn.bp.num_sections(), to.bp.num_sections());
  EXPECT_TRUE(ctx.order.smaller_whole(tn, to));
}

TEST(Search, RandomSectionIsDeterministicForASeed) {
  // Fails if randomSection draws from anything but the seeded stream, or changes times.
  Scene scene = point_robot_scene({-1.5, 0}, 0, {1.5, 0}, 4);
  auto run = [&](std::uint64_t seed) {
    AnalyticRater rater;
    rater.regions = {static_disc()};
    PlannerParameters p = point_parameters();
    p.seed = seed;
    const PlanOptions options;
    SearchContext ctx(scene.robots[0], rater, p, options, TerminationCondition::never());
    const RatedTrajectory to = rated(ctx, {{-1.5, 0, 0}, {0, 0, 2}, {1.5, 0, 4}});
    RatedTrajectory tn;
    EXPECT_TRUE(random_section(ctx, tn, to, 0));
    for (size_t k = 0; k < to.bp.points.size(); ++k) EXPECT_EQ(tn.bp.points[k].t, to.bp.points[k].t);
    return tn.bp;
  };
  const BasePointTrajectory a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a.points[1].q, b.points[1].q);
  EXPECT_NE(a.points[1].q, c.points[1].q);
}

TEST(Termination, FactoriesAndSharedFlags) {
  // Fails if a copy does not share the flag, or a combined condition ignores either part.
  EXPECT_FALSE(TerminationCondition::never()());
  EXPECT_TRUE(TerminationCondition::after(0)());
  EXPECT_FALSE(TerminationCondition::after(std::numeric_limits<double>::infinity())());
  EXPECT_TRUE(TerminationCondition::at(TerminationCondition::Clock::now())());
  auto flag = std::make_shared<std::atomic<bool>>(false);
  const TerminationCondition by_flag = TerminationCondition::flag(flag);
  const TerminationCondition copy = by_flag;
  const TerminationCondition both = TerminationCondition::either(TerminationCondition::after(3600), by_flag);
  EXPECT_FALSE(both());
  copy.terminate();
  EXPECT_TRUE(flag->load());
  EXPECT_TRUE(by_flag());
  EXPECT_TRUE(both());
  EXPECT_TRUE(TerminationCondition::either(TerminationCondition::never(), TerminationCondition::after(0))());
}

TEST(Termination, AnExpiredConditionReturnsTimeLimitAtOnce) {
  // Fails if the condition is not asked, or the result has no valid trajectory.
  PlanOptions options;
  options.termination = TerminationCondition::at(TerminationCondition::Clock::now());
  const PlanResult res = long_plan(options);
  EXPECT_EQ(res.status, PlanStatus::TimeLimit);
  EXPECT_LT(res.statistics.wall_seconds, 1.0);
  ASSERT_TRUE(res.trajectory);
  EXPECT_EQ(res.base_points.points.size(), 2u);
}

TEST(Termination, AFlagSetFromAnotherThreadStopsTwoPlans) {
  // Two plans sharing one condition, stopped by one terminate() from a third thread after
  // 0.3 s. Fails if either plan does not stop within a second (their own limit is 60 s), or
  // returns without its best trajectory.
  PlanOptions options;
  options.termination = TerminationCondition::flag(std::make_shared<std::atomic<bool>>(false));
  PlanResult a, b;
  std::thread ta([&] { a = long_plan(options); });
  std::thread tb([&] { b = long_plan(options); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto stop = std::chrono::steady_clock::now();
  options.termination.terminate();
  ta.join();
  tb.join();
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - stop).count();
  EXPECT_LT(waited, 1.0);
  for (const PlanResult* res : {&a, &b}) {
    EXPECT_EQ(res->status, PlanStatus::TimeLimit);
    ASSERT_TRUE(res->trajectory);
    EXPECT_FALSE(res->rating.empty());
    EXPECT_EQ(res->section_ratings.size(), static_cast<size_t>(res->base_points.num_sections()));
  }
}

}  // namespace
}  // namespace tvplan
