// The planar-base rating (planar_base_rating.h).
#include "rating/planar_base_rating.h"

#include <algorithm>
#include <cmath>

#include "rating/limit_rating.h"
#include "trajectory/differential_drive.h"

namespace tvplan {

double rate_planar_base(const RobotModel& robot, const Trajectory& trajectory, int section) {
  if (!robot.planar_base) return 0;
  const PlanarBase& base = *robot.planar_base;
  const Eigen::VectorXd v = trajectory.section_max_speed(section);
  const Eigen::VectorXd a = trajectory.section_max_acceleration(section);
  const double speed = std::hypot(v[base.dof_x], v[base.dof_y]);
  double r = limit_excess(speed, base.max_speed) + limit_excess(std::hypot(a[base.dof_x], a[base.dof_y]), base.max_acceleration);
  if (base.dof_heading >= 0) r += limit_excess(v[base.dof_heading], base.max_turn_rate);
  if (!base.differential_drive) return r;
  const PlanarBase::DifferentialDrive& drive = *base.differential_drive;
  WheelMaxima wheels;
  if (differential_drive_wheel_maxima(trajectory, section, wheels)) {
    const SectionBounds b = trajectory.section_bounds(section);  // the turns may leave the base points' hull
    const Dof& h = robot.dofs[static_cast<size_t>(base.dof_heading)];
    const double span = std::isfinite(h.upper - h.lower) ? h.upper - h.lower : 1.0;
    r += std::max(0.0, h.lower - b.q_min[base.dof_heading]) / span + std::max(0.0, b.q_max[base.dof_heading] - h.upper) / span;
  } else {
    // wheel speeds v ± θ̇·b/2 and accelerations bounded from the per-dimension maxima; the
    // lateral speed only by the planar speed
    const double turn_rate = v[base.dof_heading], turn_acceleration = a[base.dof_heading];
    wheels.speed = speed + turn_rate * drive.wheel_separation / 2;
    // d/dt (ẋ cos θ + ẏ sin θ ± θ̇·b/2) = ẍ cos θ + ÿ sin θ + θ̇·(−ẋ sin θ + ẏ cos θ) ± θ̈·b/2
    wheels.acceleration = std::hypot(a[base.dof_x], a[base.dof_y]) + turn_rate * speed + turn_acceleration * drive.wheel_separation / 2;
    r += speed / base.max_speed;
  }
  return r + limit_excess(wheels.speed, drive.max_wheel_speed) + limit_excess(wheels.acceleration, drive.max_wheel_acceleration);
}

}  // namespace tvplan
