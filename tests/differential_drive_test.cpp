// Tests of the differential-drive trajectory (src/trajectory/differential_drive.h) and the
// planar-base rating (src/rating/planar_base_rating.h), issue 16.
#include <gtest/gtest.h>

#include <cmath>

#include "io/io.h"
#include "rating/planar_base_rating.h"
#include "trajectory/differential_drive.h"
#include "verify/verify.h"

using namespace tvplan;

namespace {

Scene doorway() { return load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/mobile/doorway.xml"); }

BasePointTrajectory through(const std::vector<std::array<double, 4>>& points) {
  BasePointTrajectory bp;
  for (const auto& p : points) bp.points.push_back({Eigen::Vector3d(p[0], p[1], p[2]), p[3]});
  return bp;
}

/// Lateral speed −ẋ sin θ + ẏ cos θ and the wheel speeds v ± θ̇·b/2 [m/s] at dense samples.
struct DriveMaxima {
  double lateral = 0, wheel_speed = 0;
};
DriveMaxima maxima(const Trajectory& t, const PlanarBase& base) {
  DriveMaxima m;
  const double half = base.differential_drive->wheel_separation / 2;
  for (const TrajectoryState& s : sample_trajectory(t, 1e-3).states) {
    const double th = s.q[base.dof_heading];
    const double forward = s.qd[base.dof_x] * std::cos(th) + s.qd[base.dof_y] * std::sin(th);
    m.lateral = std::max(m.lateral, std::abs(-s.qd[base.dof_x] * std::sin(th) + s.qd[base.dof_y] * std::cos(th)));
    m.wheel_speed = std::max(m.wheel_speed, std::abs(forward) + std::abs(s.qd[base.dof_heading]) * half);
  }
  return m;
}

}  // namespace

TEST(DifferentialDrive, SceneReadsTheWheels) {
  const Scene scene = doorway();
  const auto& base = scene.robots[0].planar_base;
  ASSERT_TRUE(base && base->differential_drive);
  EXPECT_DOUBLE_EQ(base->differential_drive->wheel_separation, 0.5);
  EXPECT_DOUBLE_EQ(base->differential_drive->max_wheel_speed, 1);
  EXPECT_DOUBLE_EQ(base->differential_drive->max_wheel_acceleration, 1.5);
}

// Heading follows the motion: no lateral velocity at 1 ms samples, the ends kept, the wheel and
// norm bounds kept on sections long enough, and the rating zero exactly then.
TEST(DifferentialDrive, NoLateralVelocityAndWheelLimitsKept) {
  const Scene scene = doorway();
  const RobotModel& robot = scene.robots[0];
  const PlanarBase& base = *robot.planar_base;
  // through the doorway; the second segment is driven backwards (heading near π, travel east),
  // which needs less turning between 0.3 and π than forwards
  const BasePointTrajectory bp = through({{-2.5, -1.5, 0, 0}, {-0.6, 0, 0.3, 5}, {1.2, 0.2, M_PI, 10}, {2.5, 0.5, 0, 15}});
  const auto t = make_robot_trajectory(TrajectoryType::BangBangPath, bp, robot);
  const DriveMaxima m = maxima(*t, base);
  EXPECT_LT(m.lateral, 1e-12);
  EXPECT_LE(m.wheel_speed, base.differential_drive->max_wheel_speed * (1 + 1e-9));
  for (int s = 0; s < t->num_sections(); ++s) {
    EXPECT_EQ(rate_planar_base(robot, *t, s), 0) << "section " << s;
    WheelMaxima w;
    ASSERT_TRUE(differential_drive_wheel_maxima(*t, s, w));
    EXPECT_LE(w.speed, 1 + 1e-12);
    EXPECT_LE(w.acceleration, 1.5 + 1e-12);
  }
  TrajectoryState st;
  for (const BasePoint& p : bp.points) {  // rests at its base points, at their configurations
    t->evaluate(p.t, st);
    EXPECT_NEAR((st.q - p.q).norm(), 0, 1e-12);
    EXPECT_NEAR(st.qd.norm(), 0, 1e-12);
  }
  t->evaluate(8, st);  // driving the second segment
  EXPECT_NEAR(std::remainder(st.q[2] - std::atan2(0.2, 1.8), M_PI), 0, 1e-12);
  EXPECT_LT(std::cos(st.q[2]) * st.qd[0] + std::sin(st.q[2]) * st.qd[1], 0);  // backwards
}

// A section too short for its turns and drive breaks the wheel bounds: the rating says so, in
// proportion, and the dense samples agree.
TEST(DifferentialDrive, TooShortSectionIsRated) {
  const Scene scene = doorway();
  const RobotModel& robot = scene.robots[0];
  const auto t = make_robot_trajectory(TrajectoryType::BangBangPath, through({{-2.5, -1.5, 0, 0}, {2.5, 0.5, 0, 3}}), robot);
  EXPECT_GT(rate_planar_base(robot, *t, 0), 0.5);
  EXPECT_GT(maxima(*t, *robot.planar_base).wheel_speed, 1.5);
}

// The section bounds and speed bounds (what the collision test relies on between rated
// instants) contain the motion at dense samples.
TEST(DifferentialDrive, SectionBoundsContainTheMotion) {
  const Scene scene = doorway();
  const RobotModel& robot = scene.robots[0];
  const auto t = make_robot_trajectory(TrajectoryType::BangBangPath,
                                       through({{-2.5, -1.5, 0, 0}, {-0.6, 0, 2.5, 4}, {2.5, 0.5, 0, 9}}), robot);
  for (int s = 0; s < t->num_sections(); ++s) {
    const SectionBounds b = t->section_bounds(s);
    const Eigen::VectorXd v = t->section_max_speed(s), a = t->section_max_acceleration(s);
    const double t0 = t->base_points().points[static_cast<size_t>(s)].t, t1 = t->base_points().points[static_cast<size_t>(s) + 1].t;
    TrajectoryState st;
    for (int i = 0; i <= 2000; ++i) {
      t->evaluate(t0 + (t1 - t0) * i / 2000, st);
      for (int d = 0; d < 3; ++d) {
        EXPECT_GE(st.q[d], b.q_min[d] - 1e-12);
        EXPECT_LE(st.q[d], b.q_max[d] + 1e-12);
        EXPECT_LE(std::abs(st.qd[d]), v[d] + 1e-12);
        EXPECT_LE(std::abs(st.qdd[d]), a[d] + 1e-12);
      }
    }
  }
}

// A holonomic planar base is rated on the norms: a diagonal at 0.9 m/s per axis is 1.27 m/s.
TEST(PlanarBaseRating, NormBoundsOfAHolonomicBase) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/mobile/mobile-manipulator.xml");
  const RobotModel& robot = scene.robots[0];
  ASSERT_TRUE(robot.planar_base && !robot.planar_base->differential_drive);
  BasePointTrajectory bp;
  Eigen::VectorXd q0 = scene.tasks[0].q_start, q1 = q0;
  q1[0] += 3, q1[1] += 3;
  bp.points = {{q0, 0}, {q1, 20}};
  EXPECT_EQ(rate_planar_base(robot, *make_robot_trajectory(TrajectoryType::BangBangPointToPoint, bp, robot), 0), 0);
  bp.points[1].t = 4.5;  // 3 m per axis in 4.5 s: 1 m/s per axis (its limit), 1.41 m/s in norm
  const auto fast = make_robot_trajectory(TrajectoryType::BangBangPointToPoint, bp, robot);
  EXPECT_LE(fast->section_max_speed(0)[0], 1 + 1e-9);
  EXPECT_GT(rate_planar_base(robot, *fast, 0), 0.7);
}

// verify re-checks the samples alone: a sideways motion of the differential drive (a holonomic
// trajectory through the same base points) is reported, the drive's own trajectory is not.
TEST(DifferentialDrive, VerifyReportsLateralVelocity) {
  const Scene scene = doorway();
  const RobotModel& robot = scene.robots[0];
  const BasePointTrajectory bp = through({{-2.5, -1.5, 0, 0}, {-2.5, -0.5, 0, 7}, {-2.5, -1.5, 0, 14}});  // sideways and back
  auto lateral = [&](const Trajectory& t) {
    for (const Violation& v : verify_trajectory(scene, 0, sample_trajectory(t, 0.01), scene.parameters.precision).violations)
      if (v.message.find("lateral speed") != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(lateral(*make_trajectory(TrajectoryType::BangBangPath, bp, robot.dofs)));
  EXPECT_FALSE(lateral(*make_robot_trajectory(TrajectoryType::BangBangPath, bp, robot)));
}
