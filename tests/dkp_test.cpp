// Tests of DKP (seed 002; src/dkp): the parameter space against brute force, bounds at dense
// samples, the exact collision check and verify, determinism, the braking check.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "dkp/detail/parameter_space.h"
#include "dkp/detail/wavefront.h"
#include "dkp/dkp.h"
#include "io/io.h"
#include "verify/verify.h"

using namespace tvplan;
using namespace tvplan::dkp_detail;

namespace {

/// A disk robot (vertical cylinder, radius 0.3 m) on x, y in [-5, 5] m with |v|, |a| ≤ 1, among
/// `obstacles` (XML), with the task's start and goal elements as given.
Scene disk_scene(const std::string& obstacles, const std::string& start, const std::string& goal,
                 double radius = 0.3) {
  std::ostringstream s;
  s << R"(<scene><units length="m" angle="deg"/><parameters planner="dkp"/>
  <robot name="disk"><origin xyz="0 0 0.2"/><link name="base"/><link name="carriage"/>
    <link name="body"><cylinder radius=")" << radius << R"(" length="0.4" rpy="0 90 0"/><inertial mass="20" inertia="0.5 0 0 0.5 0 0.9"/></link>
    <joint name="x" type="prismatic" parent="base" child="carriage"><origin rpy="0 90 0"/>
      <limit lower="-5" upper="5" effort="1000" velocity="1" acceleration="1"/></joint>
    <joint name="y" type="prismatic" parent="carriage" child="body"><origin rpy="-90 0 0"/>
      <limit lower="-5" upper="5" effort="1000" velocity="1" acceleration="1"/></joint>
  </robot>)"
    << obstacles << "<task name=\"t\">" << start << goal << "</task></scene>";
  return parse_scene(s.str(), "dkp_test.xml");
}

const char* kPosts = R"(
  <obstacle name="post"><cylinder radius="0.4" length="1"/><pose x="0" y="0.2" z="0.5"/></obstacle>
  <obstacle name="crate"><box size="0.6 1.2 1"/><pose x="-1.5" y="-1" z="0.5" yaw="30"/></obstacle>
  <obstacle name="walker"><cylinder radius="0.3" length="1"/>
    <formula x="1.5" y="-3 + 0.8*t" z="0.5"><max_speed translational="0.8" rotational="0"/></formula></obstacle>)";

// --- tvplan's additions (issue 16): the wavefront fallback and the shortcut ---

/// A pocket open to −x: a back wall at x = 0.6 from y = −2.2 to 2.2 and two arms along x from
/// −2 to 0.6 at y = ±2.1. A start inside moving towards the goal beyond the back wall.
const char* kPocket = R"(
  <obstacle name="back"><box size="0.2 4.4 1"/><pose x="0.6" y="0" z="0.5"/></obstacle>
  <obstacle name="upper"><box size="2.6 0.2 1"/><pose x="-0.7" y="2.1" z="0.5"/></obstacle>
  <obstacle name="lower"><box size="2.6 0.2 1"/><pose x="-0.7" y="-2.1" z="0.5"/></obstacle>)";

DkpResult plan_with(const Scene& scene, DkpMode mode, bool fallback, bool shortcut) {
  DkpOptions o;
  o.parameters = dkp_parameters(mode);
  o.parameters.fallback = fallback, o.parameters.shortcut = shortcut;
  o.precision = scene.parameters.precision;
  return plan_dkp(scene, 0, o);
}

/// With the defaults (fallback and shortcut on).
DkpResult plan(const Scene& scene, DkpMode mode) { return plan_with(scene, mode, true, true); }

/// The solution keeps |v| ≤ 1 and |a| ≤ 1 at samples 1 ms apart, is continuous, ends at the
/// goal and passes verify (exact safety distances between samples).
void expect_sound(const Scene& scene, const DkpResult& r, const Eigen::Vector2d& goal) {
  const auto trajectory = make_dkp_trajectory(scene.robots[0], scene.tasks[0], r.robot, r.pieces);
  const SampledTrajectory s = sample_trajectory(*trajectory, 0.001);
  for (const TrajectoryState& st : s.states) {
    EXPECT_LE(st.qd.head<2>().norm(), 1 + 1e-9);
    EXPECT_LE(st.qdd.head<2>().norm(), 1 + 1e-9);
  }
  for (size_t i = 1; i < r.pieces.size(); ++i) {
    const QuadraticPiece &a = r.pieces[i - 1], &b = r.pieces[i];
    EXPECT_NEAR(a.t0 + a.duration, b.t0, 1e-9);
    EXPECT_LT((a.position(a.duration) - b.p0).norm(), 1e-9);
    EXPECT_LT((a.velocity(a.duration) - b.v0).norm(), 1e-9);
  }
  EXPECT_LT((s.states.back().q.head<2>() - goal).norm(), 1e-9);
  EXPECT_NEAR(r.pieces.back().t0 + r.pieces.back().duration, r.arrival, 1e-9);
  const VerifyResult v = verify_trajectory(scene, 0, sample_trajectory(*trajectory, 0.01), scene.parameters.precision);
  EXPECT_TRUE(v.ok) << (v.violations.empty() ? "" : v.violations.front().message);
}

/// The same pieces, bit for bit, after the same counts of propagations and exact checks.
void expect_same_plan(const DkpResult& a, const DkpResult& b) {
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (size_t i = 0; i < a.pieces.size(); ++i) {
    EXPECT_EQ(a.pieces[i].t0, b.pieces[i].t0);
    EXPECT_EQ(a.pieces[i].duration, b.pieces[i].duration);
    EXPECT_EQ(a.pieces[i].a, b.pieces[i].a);
    EXPECT_EQ(a.pieces[i].p0, b.pieces[i].p0);
  }
  EXPECT_EQ(a.statistics.iterations, b.statistics.iterations);
  EXPECT_EQ(a.statistics.collision_checks, b.statistics.collision_checks);
}

}  // namespace

// The robot as DKP sees it: the cylinder's radius inside, its 16-gon's corner radius around.
TEST(Dkp, PlanarRobotFromTwoPrismaticDimensions) {
  const Scene scene = disk_scene("", R"(<start t="0" q="0 0"/>)", R"(<goal t="10" q="1 1"/>)");
  const PlanarRobot r = planar_robot(scene, 0);
  EXPECT_EQ(r.dof_x, 0);
  EXPECT_EQ(r.dof_y, 1);
  EXPECT_DOUBLE_EQ(r.max_speed, 1);
  EXPECT_DOUBLE_EQ(r.max_acceleration, 1);
  EXPECT_DOUBLE_EQ(r.inner_radius, 0.3);
  EXPECT_NEAR(r.radius, 0.3 / std::cos(M_PI / 16), 1e-9);
  EXPECT_NEAR(r.e_x.x(), 1, 1e-12);
  EXPECT_NEAR(r.e_y.y(), 1, 1e-12);
}

// Brute force on small cases: every acceleration of a cell the quadtree calls Inside is
// admissible and none of an Outside cell is (a 9×9 grid of points in each of a 32×32 grid of
// cells, corners included),
// and the point nearest the target it finds is admissible and no farther than the best of a
// 151×151 grid over [−A, A]² plus one finest cell's diagonal (the quadtree's resolution).
TEST(Dkp, ParameterSpaceAgreesWithBruteForce) {
  const Scene scene = disk_scene(kPosts, R"(<start t="0" q="-1 0.5" velocity="0.6 -0.3"/>)", R"(<goal t="20" q="3 0"/>)");
  const PlanarRobot robot = planar_robot(scene, 0);
  const PlanarWorld world = make_planar_world(scene, 0, robot, {});
  const DkpParameters p = dkp_parameters(DkpMode::Optimal);
  struct Case {
    NodeState state;
    Eigen::Vector2d target;
  };
  const std::vector<Case> cases = {{{0, {-1, 0.5}, {0.6, -0.3}}, {1, 0}},
                                   {{1.0, {-0.9, -0.2}, {0.9, 0.1}}, {0, 1}},
                                   {{2.0, {1.0, -1.2}, {0.0, 0.0}}, {-1, -1}},
                                   {{0.5, {0.5, 1.1}, {-0.7, -0.7}}, {0.2, -0.9}}};
  long long inside_cells = 0, outside_cells = 0;
  for (const Case& k : cases) {
    const Constraints c = make_constraints(world, k.state, 2.0, p, {});
    for (double T : p.durations) {
      // The classification, on a 32×32 grid of cells.
      const double A = c.A, h = 2 * A / 32;
      for (int i = 0; i < 32; ++i)
        for (int j = 0; j < 32; ++j) {
          const Eigen::Vector2d lo(-A + i * h, -A + j * h), hi = lo + Eigen::Vector2d(h, h);
          const CellClass cls = classify(c, T, lo, hi);
          if (cls == CellClass::Partial) continue;
          (cls == CellClass::Inside ? inside_cells : outside_cells)++;
          for (int u = 0; u <= 8; ++u)
            for (int v = 0; v <= 8; ++v) {
              const Eigen::Vector2d a = lo + Eigen::Vector2d(u * h / 8, v * h / 8);
              EXPECT_EQ(admissible(c, T, a), cls == CellClass::Inside) << "T " << T << " a " << a.transpose();
            }
        }
      // The nearest point.
      double brute = kInfinity;
      for (int u = 0; u <= 150; ++u)
        for (int v = 0; v <= 150; ++v) {
          const Eigen::Vector2d a(-A + u * 2 * A / 150, -A + v * 2 * A / 150);
          if (admissible(c, T, a)) brute = std::min(brute, (a - k.target).norm());
        }
      const auto found = nearest_admissible(c, T, k.target, p.quadtree_depth);
      if (!std::isfinite(brute)) {
        EXPECT_FALSE(found) << "T " << T;
        continue;
      }
      ASSERT_TRUE(found) << "T " << T;
      EXPECT_TRUE(admissible(c, T, *found));
      EXPECT_LE((*found - k.target).norm(), brute + std::sqrt(2.0) * 2 * A / (1 << p.quadtree_depth)) << "T " << T;
    }
  }
  EXPECT_GT(inside_cells, 20);
  EXPECT_GT(outside_cells, 20);
}

// Every mode reaches the goal among static and moving obstacles; the trajectory keeps |v| ≤ S+
// and |a| ≤ A+ at samples 1 ms apart, starts with the task's velocity, ends at rest at the goal
// and passes verify (exact safety distances between samples).
TEST(Dkp, TrajectoriesKeepTheBoundsAndPassVerify) {
  const Scene scene = disk_scene(kPosts, R"(<start t="0" q="-3 0" velocity="0.8 0.2"/>)", R"(<goal t="30" q="3 0.5"/>)");
  for (DkpMode mode : {DkpMode::Optimal, DkpMode::Greedy, DkpMode::Backtracking}) {
    const DkpResult r = plan(scene, mode);
    ASSERT_EQ(r.status, DkpStatus::Solved) << to_string(mode) << ": " << r.message;
    const Task& task = scene.tasks[0];
    const auto trajectory = make_dkp_trajectory(scene.robots[0], task, r.robot, r.pieces);
    const SampledTrajectory s = sample_trajectory(*trajectory, 0.001);
    for (const TrajectoryState& st : s.states) {
      EXPECT_LE(st.qd.head<2>().norm(), 1 + 1e-9);
      EXPECT_LE(st.qdd.head<2>().norm(), 1 + 1e-9);
    }
    EXPECT_NEAR(s.states.front().qd[0], 0.8, 1e-12);
    EXPECT_NEAR(s.states.back().q[0], 3, 1e-9);
    EXPECT_NEAR(s.states.back().qd.norm(), 0, 1e-9);
    // Continuity between subtrajectories.
    for (size_t i = 1; i < r.pieces.size(); ++i) {
      const QuadraticPiece &a = r.pieces[i - 1], &b = r.pieces[i];
      EXPECT_NEAR(a.t0 + a.duration, b.t0, 1e-12);
      EXPECT_LT((a.position(a.duration) - b.p0).norm(), 1e-12);
      EXPECT_LT((a.velocity(a.duration) - b.v0).norm(), 1e-12);
    }
    const VerifyResult v = verify_trajectory(scene, 0, sample_trajectory(*trajectory, 0.01), scene.parameters.precision);
    EXPECT_TRUE(v.ok) << to_string(mode) << ": " << (v.violations.empty() ? "" : v.violations.front().message);
  }
}

// A free goal velocity: the goal is a position (the paper's study); the arrival is no later
// than with rest at the goal.
TEST(Dkp, FreeGoalVelocityArrivesNoLater) {
  const Scene rest = disk_scene(kPosts, R"(<start t="0" q="-3 0" velocity="0.8 0.2"/>)", R"(<goal t="30" q="3 0.5"/>)");
  const Scene free = disk_scene(kPosts, R"(<start t="0" q="-3 0" velocity="0.8 0.2"/>)",
                                R"(<goal t="30" q="3 0.5" velocity="free"/>)");
  const DkpResult a = plan(rest, DkpMode::Optimal), b = plan(free, DkpMode::Optimal);
  ASSERT_EQ(a.status, DkpStatus::Solved);
  ASSERT_EQ(b.status, DkpStatus::Solved);
  EXPECT_LE(b.arrival, a.arrival + 1e-9);
  // Not slower than the straight line at full speed allows (6.02 m at 1 m/s).
  EXPECT_GE(b.arrival, std::hypot(6, 0.5) - 1e-9);
}

// The same scene twice: the same pieces, bit for bit.
TEST(Dkp, IsDeterministic) {
  const Scene scene = disk_scene(kPosts, R"(<start t="0" q="-3 0" velocity="0.8 0.2"/>)", R"(<goal t="30" q="3 0.5"/>)");
  for (DkpMode mode : {DkpMode::Optimal, DkpMode::Backtracking}) {
    const DkpResult a = plan(scene, mode), b = plan(scene, mode);
    ASSERT_EQ(a.pieces.size(), b.pieces.size());
    for (size_t i = 0; i < a.pieces.size(); ++i) {
      EXPECT_EQ(a.pieces[i].t0, b.pieces[i].t0);
      EXPECT_EQ(a.pieces[i].a, b.pieces[i].a);
      EXPECT_EQ(a.pieces[i].p0, b.pieces[i].p0);
    }
    EXPECT_EQ(a.statistics.iterations, b.statistics.iterations);
  }
}

// A start at 1 m/s towards a wall 0.3 m ahead of the disk's surface, where braking at 1 m/s²
// needs 0.5 m: proven infeasible before any propagation, naming the wall. The same start at
// 0.5 m/s (0.125 m of braking) is solved.
TEST(Dkp, BrakingCheckProvesAStartInfeasible) {
  const char* wall = R"(<obstacle name="wall"><box size="0.2 4 1"/><pose x="0.7" y="0" z="0.5"/></obstacle>)";
  const Scene fast = disk_scene(wall, R"(<start t="0" q="0 0" velocity="1 0"/>)", R"(<goal t="30" q="-3 0"/>)");
  const DkpResult r = plan(fast, DkpMode::Optimal);
  EXPECT_EQ(r.status, DkpStatus::ProvenInfeasible);
  EXPECT_EQ(r.statistics.iterations, 0);
  EXPECT_NE(r.message.find("'wall'"), std::string::npos) << r.message;
  const Scene slow = disk_scene(wall, R"(<start t="0" q="0 0" velocity="0.5 0"/>)", R"(<goal t="30" q="-3 0"/>)");
  EXPECT_EQ(plan(slow, DkpMode::Optimal).status, DkpStatus::Solved);
}

// Robots DKP cannot plan, and bad velocities, are input errors naming the task's line.
TEST(Dkp, RefusesWhatItCannotPlan) {
  Scene scene = disk_scene("", R"(<start t="0" q="0 0"/>)", R"(<goal t="10" q="1 1"/>)");
  for (Dof& d : scene.robots[0].dofs) d.max_acceleration = kInfinity;
  EXPECT_THROW(planar_robot(scene, 0), InputError);
  try {
    disk_scene("", R"(<start t="0" q="0 0" velocity="1.5 0"/>)", R"(<goal t="10" q="1 1"/>)");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("above its limit"), std::string::npos) << e.what();
  }
}

// A planar base (<planar_base>) carrying an arm: DKP plans the base within its own norm bounds
// (0.8 m/s, 0.8 m/s², below the joints' 1) and holds heading and arm at their start values.
TEST(Dkp, PlanarBaseCarryingAnArm) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/mobile/mobile-manipulator-dkp.xml");
  ASSERT_TRUE(scene.robots[0].planar_base);
  const DkpResult r = plan(scene, DkpMode::Optimal);
  ASSERT_EQ(r.status, DkpStatus::Solved) << r.message;
  EXPECT_DOUBLE_EQ(r.robot.max_speed, 0.8);
  const auto trajectory = make_dkp_trajectory(scene.robots[0], scene.tasks[0], r.robot, r.pieces);
  const SampledTrajectory s = sample_trajectory(*trajectory, 0.001);
  for (const TrajectoryState& st : s.states) {
    EXPECT_LE(st.qd.head<2>().norm(), 0.8 + 1e-9);
    EXPECT_LE(st.qdd.head<2>().norm(), 0.8 + 1e-9);
    EXPECT_EQ(st.q.tail<4>(), scene.tasks[0].q_start.tail<4>());
  }
  EXPECT_TRUE(verify_trajectory(scene, 0, sample_trajectory(*trajectory, 0.01), scene.parameters.precision).ok);
}


// The wavefront sees the pocket: from inside, its path to the goal leaves by the open side, so
// its distance exceeds the straight line's by the detour; it is the straight line in the open.
TEST(Dkp, WavefrontGoesAroundThePocket) {
  const Scene scene = disk_scene(kPocket, R"(<start t="0" q="-0.5 0" velocity="0.5 0"/>)",
                                 R"(<goal t="60" q="3 0" velocity="free"/>)");
  const PlanarRobot robot = planar_robot(scene, 0);
  const std::vector<Obstacle> none;
  const PlanarWorld world = make_planar_world(scene, 0, robot, none);
  const Wavefront w = make_wavefront(world, {-0.5, 0}, {3, 0}, robot.radius + 0.1, 0.05);
  // Out past x = −2.4, along an arm and round the back wall's corner at (1.1, ±2.6), R = 0.41 m:
  // about 3.2 + 3.5 + 3.2 m, and the 8-connected grid at most 8.24 % longer.
  EXPECT_GT(w.distance_at({-0.5, 0}), 9.5);
  EXPECT_LT(w.distance_at({-0.5, 0}), 10.0 * 1.0824);
  EXPECT_NEAR(w.distance_at({3, -4}), 4, 4 * 0.0824 + 0.1);  // open: the line, up to the 8-connected grid
  const Eigen::Vector2d ahead = w.ahead({-0.5, 0}, 1.0);
  EXPECT_LT(ahead.x(), -0.5 + 0.1);  // the first metre leads away from the goal, out of the pocket
}

// Inside the pocket the paper's pass is trapped (the subtrajectories nearest the goal run into
// the back wall; it dies out or spends its 500 propagations there). The wavefront fallback
// leaves by the open side and reaches the goal, soundly, and says so.
TEST(Dkp, FallbackSolvesWhatThePapersPassIsTrappedBy) {
  const Scene scene = disk_scene(kPocket, R"(<start t="0" q="-0.5 0" velocity="0.5 0"/>)",
                                 R"(<goal t="60" q="3 0" velocity="free"/>)");
  const DkpResult paper = plan_with(scene, DkpMode::Optimal, false, false);
  EXPECT_NE(paper.status, DkpStatus::Solved) << paper.message;
  EXPECT_NE(paper.status, DkpStatus::ProvenInfeasible);
  for (DkpMode mode : {DkpMode::Optimal, DkpMode::Greedy, DkpMode::Backtracking}) {
    const DkpResult r = plan_with(scene, mode, true, true);
    ASSERT_EQ(r.status, DkpStatus::Solved) << to_string(mode) << ": " << r.message;
    EXPECT_EQ(r.pass, 2) << to_string(mode);
    EXPECT_NE(r.paper_status, DkpStatus::Solved);
    EXPECT_NE(r.message.find("wavefront fallback"), std::string::npos) << r.message;
    expect_sound(scene, r, {3, 0});
  }
}

// The shortcut never arrives later than the search, and what it returns stays within the
// bounds and free at dense samples; it arrives strictly earlier on an open floor with posts
// (the search's pieces aim at the goal only at their ends).
TEST(Dkp, ShortcutIsNeverLaterAndStaysFree) {
  const std::vector<std::pair<std::string, std::string>> tasks{
      {R"(<start t="0" q="-3 0" velocity="0.8 0.2"/>)", R"(<goal t="30" q="3 0.5" velocity="free"/>)"},
      {R"(<start t="0" q="-3 2" velocity="0 -1"/>)", R"(<goal t="30" q="3 -2" velocity="free"/>)"},
      {R"(<start t="0" q="4 -4" velocity="-0.7 0.7"/>)", R"(<goal t="30" q="-4 3" velocity="free"/>)"},
  };
  int earlier = 0;
  for (const auto& [start, goal] : tasks) {
    const Scene scene = disk_scene(kPosts, start, goal);
    const Eigen::Vector2d g = scene.tasks[0].q_goal.head<2>();
    for (DkpMode mode : {DkpMode::Optimal, DkpMode::Greedy}) {
      const DkpResult without = plan_with(scene, mode, true, false), with = plan_with(scene, mode, true, true);
      ASSERT_EQ(without.status, DkpStatus::Solved) << without.message;
      ASSERT_EQ(with.status, DkpStatus::Solved) << with.message;
      EXPECT_EQ(with.search_arrival, without.arrival);  // the same search
      EXPECT_LE(with.arrival, without.arrival);
      earlier += with.arrival < without.arrival - 1e-6;
      expect_sound(scene, with, g);
    }
  }
  EXPECT_GE(earlier, 4);
}

// Fallback and shortcut are deterministic: the same scene twice gives the same pieces, bit for bit.
TEST(Dkp, FallbackAndShortcutAreDeterministic) {
  const Scene scene = disk_scene(kPocket, R"(<start t="0" q="-0.5 0" velocity="0.5 0"/>)",
                                 R"(<goal t="60" q="3 0" velocity="free"/>)");
  const DkpResult a = plan_with(scene, DkpMode::Optimal, true, true), b = plan_with(scene, DkpMode::Optimal, true, true);
  ASSERT_EQ(a.status, DkpStatus::Solved);
  expect_same_plan(a, b);
}

// --- The escape pass (issue 16): bench-dkp's static N = 100 world 9, its one nearby disk ---

// The start moves at 0.59 m/s almost straight at a disk (radius 0.5 m; the robot's 0.2 m). E(T)
// sees the robot as a disk of its 16-gon's corner radius (0.2039 m) about the disk's
// circumscribed 16-gon, and there braking straight stops 1.5 mm short: no piece is admissible
// and both the paper's pass and the wavefront fallback die out. The two 16-gons themselves, as
// the collision test sees them, let a full braking at 259° pass 3.4 mm clear (tvplan's own
// computation from the scene). The escape pass finds such an escape, proven free by the exact
// test, and reaches the goal; the braking check rightly proves nothing.
const char* kEscapeDisk =
    R"(<obstacle name="disk"><cylinder radius="0.5" length="1"/><pose x="-0.26429112511332775" y="1.0986687563730584" z="0.5"/></obstacle>)";
const char* kEscapeStart = R"(<start t="0" q="-0.34546710019226268 0.22227083645118739" velocity="0.052376125379932185 0.58760774455519016"/>)";
const char* kEscapeGoal = R"(<goal t="1000" q="-3 4" velocity="free"/>)";

TEST(Dkp, EscapePassSolvesAStartThatBrakesWithinMillimetres) {
  const Scene scene = disk_scene(kEscapeDisk, kEscapeStart, kEscapeGoal, 0.2);
  DkpOptions o;
  o.parameters = dkp_parameters(DkpMode::Optimal);
  o.precision = scene.parameters.precision;
  o.parameters.escape = false;
  const DkpResult without = plan_dkp(scene, 0, o);
  EXPECT_EQ(without.status, DkpStatus::Exhausted) << without.message;
  for (DkpMode mode : {DkpMode::Optimal, DkpMode::Greedy, DkpMode::Backtracking}) {
    const DkpResult r = plan(scene, mode);
    ASSERT_EQ(r.status, DkpStatus::Solved) << to_string(mode) << ": " << r.message;
    EXPECT_EQ(r.pass, 3) << to_string(mode);
    EXPECT_NE(r.paper_status, DkpStatus::Solved);
    EXPECT_GT(r.statistics.escapes, 0);
    EXPECT_NE(r.message.find("escape pass"), std::string::npos) << r.message;
    expect_sound(scene, r, {-3, 4});
  }
}

TEST(Dkp, EscapePassIsDeterministic) {
  const Scene scene = disk_scene(kEscapeDisk, kEscapeStart, kEscapeGoal, 0.2);
  const DkpResult a = plan(scene, DkpMode::Greedy), b = plan(scene, DkpMode::Greedy);
  ASSERT_EQ(a.status, DkpStatus::Solved) << a.message;
  expect_same_plan(a, b);
  EXPECT_EQ(a.statistics.escapes, b.statistics.escapes);
}

// --- Waiting among moving bodies (issue 15): time in the duplicate filter, stop-and-stay pieces ---

namespace {

/// A dead-end corridor 0.9 m wide (walls' faces at y = ±0.45, a back wall's face at x = −0.45)
/// with the robot (radius 0.3 m) at rest at its closed end, (0, 0), and a disk of radius 0.3 m
/// standing just ahead (centre x = 0.75, 0.15 m from the robot) that leaves southwards at
/// 0.05 m/s: the way along the corridor is clear only after about 14 s. The robot has 0.15 m of
/// play each way, so it must wait, not go.
const char* kPasser = R"(
  <obstacle name="back"><box size="0.2 1.2 1"/><pose x="-0.55" y="0" z="0.5"/></obstacle>
  <obstacle name="north"><box size="6 0.2 1"/><pose x="2.5" y="0.55" z="0.5"/></obstacle>
  <obstacle name="south"><box size="6 0.2 1"/><pose x="2.5" y="-0.55" z="0.5"/></obstacle>
  <obstacle name="passer"><cylinder radius="0.3" length="1"/>
    <formula x="0.75" y="-0.05*t" z="0.5"><max_speed translational="0.05" rotational="0"/></formula></obstacle>)";

Scene passer_scene() { return disk_scene(kPasser, R"(<start t="0" q="0 0"/>)", R"(<goal t="40" q="4 0"/>)"); }

/// DKP as it was before waiting: no time in the duplicate key, no stop-and-stay pieces.
DkpParameters without_waiting(DkpParameters p) {
  p.time_resolution = kInfinity;
  p.wait_durations.clear();
  return p;
}

}  // namespace

// The robot must wait for the disk to pass: the paper's pass cannot, the waiting pass (the same
// pass with waits) solves it, arriving after the corridor clears, sound between samples;
// without waits (wait_durations empty) it stays unsolved.
TEST(Dkp, WaitsForAMovingBodyToPass) {
  const Scene scene = passer_scene();
  DkpOptions o;
  o.parameters = dkp_parameters(DkpMode::Optimal);
  o.parameters.fallback = false;  // the paper's pass alone, 500 propagations: a counted budget
  o.precision = scene.parameters.precision;
  const DkpResult with = plan_dkp(scene, 0, o);
  ASSERT_EQ(with.status, DkpStatus::Solved) << with.message;
  EXPECT_EQ(with.pass, 4);
  EXPECT_NE(with.paper_status, DkpStatus::Solved);
  EXPECT_GT(with.statistics.waits, 0);
  EXPECT_GT(with.arrival, 10.0);  // the disk still blocks the corridor at 10 s
  expect_sound(scene, with, {4, 0});

  o.parameters = without_waiting(o.parameters);
  const DkpResult without = plan_dkp(scene, 0, o);
  EXPECT_NE(without.status, DkpStatus::Solved) << without.message;
  EXPECT_EQ(without.statistics.waits, 0);
}

TEST(Dkp, WaitingIsDeterministic) {
  const Scene scene = passer_scene();
  DkpOptions o;
  o.parameters = dkp_parameters(DkpMode::Optimal);
  o.parameters.fallback = false;
  o.precision = scene.parameters.precision;
  expect_same_plan(plan_dkp(scene, 0, o), plan_dkp(scene, 0, o));
}

// In a static world neither time nor the stop-and-stay pieces enter: the same plan, bit for bit,
// with and without them (the pocket, through the paper's pass, the fallback and the shortcut).
TEST(Dkp, StaticWorldIgnoresWaiting) {
  const Scene scene = disk_scene(kPocket, R"(<start t="0" q="-0.5 0" velocity="0.8 0"/>)", R"(<goal t="30" q="3 0"/>)");
  DkpOptions o;
  o.parameters = dkp_parameters(DkpMode::Optimal);
  o.precision = scene.parameters.precision;
  const DkpResult with = plan_dkp(scene, 0, o);
  o.parameters = without_waiting(o.parameters);
  const DkpResult without = plan_dkp(scene, 0, o);
  EXPECT_EQ(with.status, DkpStatus::Solved) << with.message;
  EXPECT_EQ(with.statistics.waits, 0);
  expect_same_plan(with, without);
  EXPECT_EQ(with.statistics.duplicates, without.statistics.duplicates);
}
