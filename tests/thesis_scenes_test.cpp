// Tests of the scenes rebuilt from the dissertation's chapter 9 (scenes/thesis/*.xml).
//
// Each scene must be an honest planning problem: it loads; start and goal lie within the joint
// limits, are collision-free at their times and can be held against gravity (section 4.5:
// the robot rests there); the straight trajectory from start to goal, of the scene's own
// trajectory type, is no solution (it collides, or for the RX90 of section 9.2.4 it is
// collision-free but needs more torque than the joints have); and a solution exists, shown by
// a witness: a piecewise-linear time-configuration path, checked here for collisions (and for
// the RX90 for the torque to hold it). The witnesses were found off-line with conservative
// checks (RRT-Connect against the obstacles at every time of a window, grid searches); they
// are data here, not planner output, so these tests do not depend on the planner.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "io/io.h"
#include "kinematics/kinematics.h"
#include "trajectory/trajectory.h"

namespace tvplan {
namespace {

enum class Straight { Collides, FreeButOverTorque };

/// One time configuration of a witness, in the scene file's units (deg, mm/cm/m).
struct Waypoint {
  double t;               ///< [s]
  std::vector<double> q;  ///< per configuration dimension, file units
};

struct ThesisScene {
  const char* name;
  Straight straight;
  std::vector<Waypoint> witness;
};

std::string scene_path(const std::string& name) { return std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/" + name + ".xml"; }

std::vector<ThesisScene> thesis_scenes() {
  return {
      {"rotating-cube", Straight::Collides,
       // the arm turns towards the corner coming round at t = 14..17 s and stretches there (a path found on a 2 deg x 0.25 s grid)
       {
        {0, {-63.61, 133.01}}, {0.25, {-68, 130}}, {0.5, {-72, 126}}, {0.75, {-76, 122}},
        {1, {-80, 118}}, {1.25, {-84, 114}}, {1.5, {-88, 110}}, {1.75, {-92, 106}},
        {2, {-96, 102}}, {2.25, {-100, 98}}, {2.5, {-104, 94}}, {2.75, {-108, 96}},
        {3, {-106, 94}}, {3.25, {-104, 94}}, {3.5, {-104, 94}}, {3.75, {-102, 92}},
        {4, {-102, 92}}, {4.25, {-100, 90}}, {4.5, {-100, 90}}, {4.75, {-98, 88}},
        {5, {-98, 88}}, {5.25, {-96, 88}}, {5.5, {-96, 86}}, {5.75, {-94, 86}},
        {6, {-94, 84}}, {6.25, {-94, 84}}, {6.5, {-92, 84}}, {6.75, {-92, 82}},
        {7, {-90, 82}}, {7.25, {-90, 80}}, {7.5, {-90, 78}}, {7.75, {-88, 78}},
        {8, {-88, 76}}, {8.25, {-88, 74}}, {8.5, {-86, 74}}, {8.75, {-86, 72}},
        {9, {-86, 68}}, {9.25, {-86, 64}}, {9.5, {-84, 62}}, {9.75, {-84, 58}},
        {10, {-84, 54}}, {10.25, {-84, 50}}, {10.5, {-84, 52}}, {10.75, {-84, 52}},
        {11, {-82, 52}}, {11.25, {-82, 52}}, {11.5, {-82, 54}}, {11.75, {-82, 56}},
        {12, {-84, 60}}, {12.25, {-84, 60}}, {12.5, {-80, 56}}, {12.75, {-78, 54}},
        {13, {-74, 50}}, {13.25, {-70, 46}}, {13.5, {-66, 42}}, {13.75, {-62, 38}},
        {14, {-60, 34}}, {14.25, {-56, 30}}, {14.5, {-52, 26}}, {14.75, {-50, 22}},
        {15, {-46, 18}}, {15.25, {-44, 14}}, {15.5, {-40, 10}}, {15.75, {-38, 6}},
        {16, {-34, 2}}, {16.25, {-32, -2}}, {16.5, {-28, -6}}, {16.75, {-26, -10}},
        {17, {-22, -14}}, {17.25, {-20, -18}}, {17.5, {-18, -22}}, {17.75, {-16, -26}},
        {18, {-12, -30}}, {18.25, {-10, -34}}, {18.5, {-8, -38}}, {18.75, {-6, -42}},
        {19, {-4, -46}}, {19.25, {-2, -50}}, {19.5, {-2, -54}}, {19.75, {0, -58}},
        {20, {2, -62}}, {20.25, {2, -66}}, {20.5, {2, -70}}, {20.75, {2, -74}},
        {21, {0, -78}}, {21.25, {-2, -82}}, {21.5, {-6, -86}}, {21.75, {-10, -90}},
        {22, {-14, -94}}, {22.25, {-18, -98}}, {22.5, {-22, -102}}, {22.75, {-26, -106}},
        {23, {-30, -110}}, {23.25, {-32, -114}}, {23.5, {-32, -118}}, {23.75, {-34, -122}},
        {24, {-36, -126}}, {24.25, {-40, -130}}, {24.5, {-44, -134}}, {24.75, {-48, -138}},
        {25, {-52.05, -138.8}},
       }},
      {"industrial-loading", Straight::Collides,
       // over guard panel one
       {
        {0, {-76.2, -71.7, -5.8, 0, 77.5, 90}},
        {11.25, {-70.68, -75.19, -15.78, 10.82, 43.26, 41.05}},
        {22.5, {-33.74, -87.56, -23.36, 17.37, 52.8, -16.06}},
        {33.75, {-13.6, -88.6, 9.33, 3.46, 57.27, 72.92}},
        {45, {-18.7, -104.8, 20.3, 0, 84.5, 90}},
       }},
      {"industrial-unloading", Straight::Collides,
       // over guard panel two
       {
        {110, {-18.7, -104.8, 20.3, 0, 84.5, 90}},
        {121.25, {-15, -88.47, 4.7, 8.81, 63.6, 61.25}},
        {132.5, {-19.76, -77.1, -39.3, -52.73, 17.94, 52.45}},
        {143.75, {54.88, -70.83, -10.67, -10.23, 73.03, 81.19}},
        {155, {46.6, -71.7, -5.8, 0, 77.5, 90}},
       }},
      {"puma-simple", Straight::Collides,
       // the hand lifted a little over the post
       {
        {0, {-60, 20, -45, 0, 25, 0}},
        {20, {-21.3, 29.17, -35.58, 4.22, 13.06, 2.64}},
        {40, {21.01, 23.59, -33.15, 11.96, 18.86, 0.09}},
        {60, {60, 20, -45, 0, 25, 0}},
       }},
      {"puma-star", Straight::Collides,
       // out of box A, past the star, into box B
       {
        {0, {-60, 20, -45, 0, 25, 0}},
        {10, {-54.17, -12.7, 5.4, -39.46, -8.09, -2.2}},
        {20, {-6.46, -29.54, 3.43, -25.15, -2.05, 34.31}},
        {30, {2.58, -7.87, -43.19, -36.87, 39.34, 82.47}},
        {40, {76.03, -16.07, -24.48, -37.97, 15.28, 66.78}},
        {50, {63.05, 2.59, -14.88, -9.31, -2.26, 42.01}},
        {60, {60, 20, -45, 0, 25, 0}},
       }},
      {"puma-detour", Straight::Collides,
       // over the wall with the upper arm raised
       {
        {0, {-70, 30, -60, 0, 30, 0}},
        {30, {4.29, -39.97, -24.6, -37.48, -6.78, 18.74}},
        {60, {70, 30, -60, 0, 30, 0}},
       }},
      {"puma-bottleneck", Straight::Collides,
       // into the window from above
       {
        {0, {-60, 20, -45, 0, 25, 0}},
        {10, {-11.94, -48.98, 41.5, 94.74, 36.58, -111.6}},
        {20, {-0.85, -46.86, 12.26, 41.91, -7.29, -88.06}},
        {30, {2.47, -39.52, 10.15, 28.23, -12.3, -91.82}},
        {40, {5.25, -13.94, -24.85, 18.25, -7.14, -63.14}},
        {50, {1.43, 23.08, -91.05, -33.79, -7.71, -34.1}},
        {60, {0, 29.5, -119.5, 0, 0, 0}},
       }},
      {"puma-trap", Straight::Collides,
       // back out of the horseshoe first, then round
       {
        {0, {0, 29.5, -119.5, 0, 0, 0}},
        {12, {6.92, -16.91, -19.4, 17.98, -45.57, 125.28}},
        {24, {1.21, -39.2, 4.45, -1.01, -21.68, 127.28}},
        {36, {4.49, -48.4, 10.5, -1.61, -8.94, 128.24}},
        {48, {5.82, -39.58, 21.54, 1.15, 0.04, 130.62}},
        {60, {60, 20, -45, 0, 25, 0}},
       }},
      {"rx90-heavy-hand", Straight::FreeButOverTorque,
       // the upper arm leans back while the forearm swings up (a path found on a 2 deg grid with gravity torques within 90 % of the limits)
       {
        {0, {0, 30, 140, 0, 0, 0}},
        {1.33, {0, 20, 134, 0, 0, 0}},
        {2.67, {0, 10, 128, 0, 0, 0}},
        {4, {0, 0, 118, 0, 0, 0}},
        {5.33, {0, -10, 108, 0, 0, 0}},
        {6.67, {0, -20, 98, 0, 0, 0}},
        {8, {0, -30, 88, 0, 0, 0}},
        {9.33, {0, -40, 78, 0, 0, 0}},
        {10.67, {0, -50, 68, 0, 0, 0}},
        {12, {0, -48, 58, 0, 0, 0}},
        {13.33, {0, -44, 48, 0, 0, 0}},
        {14.67, {0, -38, 38, 0, 0, 0}},
        {16, {0, -28, 28, 0, 0, 0}},
        {17.33, {0, -18, 18, 0, 0, 0}},
        {18.67, {0, -8, 8, 0, 0, 0}},
        {20, {0, 0, 0, 0, 0, 0}},
       }},
      {"sliding-door", Straight::Collides,
       // hold until 20 s, fold below the lower bar while it is up (t = 20..32 s), unfold into the right gap
       {
        {0, {13, 73, -65, 11, -30, 30}},
        {20, {13, 73, -65, 11, -30, 30}},
        {22.4, {68.68, 31.43, -20.09, -91.76, -116.91, 103.36}},
        {24.8, {81.96, 10.83, -78.56, -93.37, -46.76, 74.45}},
        {27.2, {84.34, -14.5, -98.01, -97.25, 2.57, 40.85}},
        {29.6, {53.42, -88.32, -102.19, 4.59, 127.11, 10.89}},
        {32, {0, -90, -90, 90, 90, -90}},
        {34.67, {5.32, -80.59, -81.37, 99.73, 71.6, -81.18}},
        {37.33, {-0.16, -66.56, -12.13, 44.88, 50.97, -59.23}},
        {40, {-13, -73, 65, -11, 30, -30}},
       }},
      {"dlr-asteroids", Straight::Collides,
       // wait at the start until the asteroids have swung out (44 s), then reach
       {
        {0, {0, 0, 0, -90, -30, 0, -95, 0, -50, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}},
        {44, {0, 0, 0, -90, -30, 0, -95, 0, -50, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}},
        {52, {23.59, 20.53, -10.59, -77.68, -31.58, -1.67, -91.77, 2.74, -42.67, 5.59, -0.35, -1.53, -2.17, -3.18, 0.07, 0.5, -2.1, -2.23, 0.83, -0.21, -0.87, -0.46, -0.77, -1.57, -0.17, -0.34}},
        // the fingers' last two joints close in the last second: the straight line from t = 52
        // grazes the white ball within a fraction of a millimetre (inside the declared sphere,
        // which the circumscribed mesh shows and the old inscribed one did not)
        {59, {300, 100, -100, -90, 70, 0, -60, 0, -40, 0, 0, 20, -30, -15, 0, 20, -30, -15, 0, 20, -30, -15, 0, 20, -30, -15}},
        {60, {300, 100, -100, -90, 70, 0, -60, 0, -40, 0, 0, 20, -40, -25, 0, 20, -40, -25, 0, 20, -40, -25, 0, 20, -40, -25}},
       }},
  };
}

/// Converts a waypoint from file units to SI (each dimension in the unit of its primary joint).
Eigen::VectorXd to_si(const Scene& scene, const RobotModel& robot, const std::vector<double>& q) {
  Eigen::VectorXd v(robot.num_dofs());
  for (int d = 0; d < robot.num_dofs(); ++d) {
    const bool revolute = is_rotational(robot.joints[static_cast<size_t>(robot.dofs[static_cast<size_t>(d)].primary_joint)].type);
    v[d] = q[static_cast<size_t>(d)] * (revolute ? scene.units.angle : scene.units.length);
  }
  return v;
}

/// Collision queries for one robot of a scene.
struct Probe {
  const Scene& scene;
  const RobotModel& robot;
  CollisionWorld world;
  CollisionData data;
  KinematicsData kinematics;
  explicit Probe(const Scene& s)
      : scene(s), robot(s.robots[0]), world(make_collision_world(s, 0)), data(make_collision_data(world)),
        kinematics(make_kinematics_data(robot)) {}
  /// True if q collides at time t; `what` names the first pair found.
  bool collides(const Eigen::VectorXd& q, double t, std::string* what = nullptr) {
    forward_kinematics(robot, q, kinematics);
    place_bodies(world, data, kinematics.X_WL, t);
    CollisionPair pair;
    if (!in_collision(world, data, &pair)) return false;
    if (what) {
      const std::string other = pair.other.kind == BodyId::Kind::Link ? robot.links[static_cast<size_t>(pair.other.index)].name
                                                                       : scene.obstacles[static_cast<size_t>(pair.other.index)].name;
      *what = robot.links[static_cast<size_t>(pair.link)].name + " against " + other;
    }
    return true;
  }
};

/// Largest |τ_j| / θ_j over the joints for state (q, qd, qdd), by Newton–Euler (eqs. 6.1–6.8).
double torque_ratio(const Scene& scene, const RobotModel& robot, DynamicsData& dyn, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, int* joint = nullptr) {
  inverse_dynamics(robot, dyn, q, qd, qdd, scene.gravity);
  double worst = 0;
  for (int j = 0; j < robot.num_joints(); ++j) {
    const double r = std::abs(dyn.tau[j]) / robot.joints[static_cast<size_t>(j)].max_effort;
    if (r > worst) {
      worst = r;
      if (joint) *joint = j;
    }
  }
  return worst;
}

TEST(ThesisScenes, EveryFileInTheFolderIsListedHere) {
  std::set<std::string> on_disk, listed;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis"))
    if (entry.path().extension() == ".xml") on_disk.insert(entry.path().stem().string());
  for (const ThesisScene& s : thesis_scenes()) listed.insert(s.name);
  EXPECT_EQ(on_disk, listed);
}

TEST(ThesisScenes, StartAndGoalAreWithinLimitsFreeAndHeldAtRest) {
  for (const ThesisScene& ts : thesis_scenes()) {
    SCOPED_TRACE(ts.name);
    const Scene scene = load_scene(scene_path(ts.name));
    ASSERT_EQ(scene.robots.size(), 1u);
    ASSERT_EQ(scene.tasks.size(), 1u);
    const Task& task = scene.tasks[0];
    Probe probe(scene);
    DynamicsData dyn = make_dynamics_data(probe.robot);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(probe.robot.num_dofs());
    for (const auto& [what, q, t] : {std::make_tuple("start", task.q_start, task.t_start), std::make_tuple("goal", task.q_goal, task.t_goal)}) {
      SCOPED_TRACE(what);
      std::string why;
      EXPECT_TRUE(within_limits(probe.robot, q, &why)) << why;
      EXPECT_FALSE(probe.collides(q, t, &why)) << why;
      // At rest (q̇ = q̈ = 0) the joints must hold the robot against gravity.
      int joint = -1;
      EXPECT_LE(torque_ratio(scene, probe.robot, dyn, q, zero, zero, &joint), 1.0)
          << (joint >= 0 ? probe.robot.joints[static_cast<size_t>(joint)].name : "");
    }
  }
}

TEST(ThesisScenes, StraightTrajectoryIsNoSolution) {
  for (const ThesisScene& ts : thesis_scenes()) {
    SCOPED_TRACE(ts.name);
    const Scene scene = load_scene(scene_path(ts.name));
    const Task& task = scene.tasks[0];
    Probe probe(scene);
    DynamicsData dyn = make_dynamics_data(probe.robot);
    BasePointTrajectory straight;
    straight.points = {{task.q_start, task.t_start}, {task.q_goal, task.t_goal}};
    const auto trajectory = make_trajectory(scene.parameters.trajectory_type, straight, probe.robot.dofs);
    // 2000 samples, 12.5-30 ms apart. A colliding straight trajectory must collide at 20 or
    // more of them (a quarter second or longer): an obstacle really in the way, not a graze
    // that a planner's safety distance would pass anyway. For the RX90 "collision-free" holds
    // at these samples.
    const SampledTrajectory samples = sample_trajectory(*trajectory, (task.t_goal - task.t_start) / 2000);
    int first_collision = -1, colliding = 0;
    double worst_torque = 0;
    for (size_t i = 0; i < samples.t.size(); ++i) {
      const TrajectoryState& s = samples.states[i];
      if (probe.collides(s.q, samples.t[i])) {
        ++colliding;
        if (first_collision < 0) first_collision = static_cast<int>(i);
      }
      worst_torque = std::max(worst_torque, torque_ratio(scene, probe.robot, dyn, s.q, s.qd, s.qdd));
    }
    if (ts.straight == Straight::Collides) {
      EXPECT_GE(colliding, 20) << "the straight trajectory collides at " << colliding << " of " << samples.t.size() << " samples";
    } else {
      EXPECT_LT(first_collision, 0) << "the straight trajectory collides at t = " << samples.t[static_cast<size_t>(first_collision)];
      // Section 9.2.4: only the torque limits make it unfree, and clearly so (the design
      // needs 1.37 times joint 2's limit just to hold the arm; 1.2 leaves room for the
      // trajectory type's time law).
      EXPECT_GT(worst_torque, 1.2);
    }
  }
}

TEST(ThesisScenes, AWitnessTrajectoryIsCollisionFree) {
  for (const ThesisScene& ts : thesis_scenes()) {
    SCOPED_TRACE(ts.name);
    const Scene scene = load_scene(scene_path(ts.name));
    const Task& task = scene.tasks[0];
    Probe probe(scene);
    DynamicsData dyn = make_dynamics_data(probe.robot);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(probe.robot.num_dofs());
    ASSERT_GE(ts.witness.size(), 2u);
    std::vector<BasePoint> path;
    for (const Waypoint& w : ts.witness) {
      ASSERT_EQ(static_cast<int>(w.q.size()), probe.robot.num_dofs());
      path.push_back({to_si(scene, probe.robot, w.q), w.t});
    }
    // The witness joins the task's start and goal; its data are rounded to 0.01 file units,
    // so the ends are compared with that rounding (0.005 of a unit, plus float slack) and
    // then replaced by the exact start and goal.
    const double rounding = 0.0051;
    const Eigen::VectorXd unit = to_si(scene, probe.robot, std::vector<double>(static_cast<size_t>(probe.robot.num_dofs()), 1.0));
    EXPECT_NEAR(path.front().t, task.t_start, 1e-9);
    EXPECT_NEAR(path.back().t, task.t_goal, 1e-9);
    EXPECT_TRUE(((path.front().q - task.q_start).cwiseAbs().array() <= rounding * unit.array()).all());
    EXPECT_TRUE(((path.back().q - task.q_goal).cwiseAbs().array() <= rounding * unit.array()).all());
    path.front().q = task.q_start;
    path.back().q = task.q_goal;
    // Dense sampling: at most 10 ms (obstacles here move at most about 60 mm/s, so 0.6 mm),
    // 0.1 deg for a revolute and 0.5 mm for a prismatic dimension between samples (about 2 mm
    // at the tip of the longest arm). A thinner collision could slip between samples; the
    // witnesses were found with conservative checks, so this only re-checks them.
    const double max_angle = 0.1 * 3.14159265358979323846 / 180, max_length = 0.0005;
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      const BasePoint& a = path[k];
      const BasePoint& b = path[k + 1];
      ASSERT_GE(b.t, a.t);
      int n = std::max(1, static_cast<int>(std::ceil((b.t - a.t) / 0.01)));
      for (int d = 0; d < probe.robot.num_dofs(); ++d) {
        const bool revolute = is_rotational(probe.robot.joints[static_cast<size_t>(probe.robot.dofs[static_cast<size_t>(d)].primary_joint)].type);
        n = std::max(n, static_cast<int>(std::ceil(std::abs(b.q[d] - a.q[d]) / (revolute ? max_angle : max_length))));
      }
      for (int i = (k == 0 ? 0 : 1); i <= n; ++i) {
        const double s = static_cast<double>(i) / n;
        const Eigen::VectorXd q = a.q + s * (b.q - a.q);
        const double t = a.t + s * (b.t - a.t);
        std::string why;
        ASSERT_TRUE(within_limits(probe.robot, q, &why)) << "t = " << t << ": " << why;
        ASSERT_FALSE(probe.collides(q, t, &why)) << "waypoint " << k << ", t = " << t << " s: " << why;
        if (ts.straight == Straight::FreeButOverTorque) {
          // Section 9.2.4: the witness also keeps the arm holdable. The check is quasi-static;
          // the path was found with 10 % of every limit left over for the dynamic terms of a
          // slow (20 s) motion.
          int joint = -1;
          ASSERT_LE(torque_ratio(scene, probe.robot, dyn, q, zero, zero, &joint), 1.0)
              << "t = " << t << " s, joint " << probe.robot.joints[static_cast<size_t>(joint)].name;
        }
      }
    }
  }
}

}  // namespace
}  // namespace tvplan
