// The planar-base rating (planar_base_rating.h).
#include "rating/planar_base_rating.h"

#include <algorithm>
#include <cmath>
#include <sstream>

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

PlanarBaseSampleExcess planar_base_sample_excess(const RobotModel& robot, const TrajectoryState& state) {
  PlanarBaseSampleExcess worst;
  if (!robot.planar_base) return worst;
  const PlanarBase& base = *robot.planar_base;
  auto consider = [&](double value, double bound, double excess, bool acceleration, const char* what, const char* unit) {
    if (excess <= worst.excess) return;
    std::ostringstream s;
    s << "the planar base's " << what << " is " << value << " " << unit << ", bound " << bound << " " << unit;
    worst = {excess, acceleration, s.str()};
  };
  const double vx = state.qd[base.dof_x], vy = state.qd[base.dof_y];
  const double speed = std::hypot(vx, vy), acceleration = std::hypot(state.qdd[base.dof_x], state.qdd[base.dof_y]);
  consider(speed, base.max_speed, limit_excess(speed, base.max_speed), false, "speed", "m/s");
  consider(acceleration, base.max_acceleration, limit_excess(acceleration, base.max_acceleration), true, "acceleration", "m/s^2");
  if (base.dof_heading < 0) return worst;
  const double turn = state.qd[base.dof_heading];
  consider(std::abs(turn), base.max_turn_rate, limit_excess(turn, base.max_turn_rate), false, "turn rate", "rad/s");
  if (!base.differential_drive) return worst;
  const PlanarBase::DifferentialDrive& drive = *base.differential_drive;
  const double th = state.q[base.dof_heading];
  const double forward = vx * std::cos(th) + vy * std::sin(th), lateral = -vx * std::sin(th) + vy * std::cos(th);
  const double lateral_excess = std::abs(lateral) / base.max_speed;
  consider(std::abs(lateral), 0, lateral_excess > kLimitTolerance ? lateral_excess : 0, false, "lateral speed", "m/s");
  const double wheel = std::abs(forward) + std::abs(turn) * drive.wheel_separation / 2;
  consider(wheel, drive.max_wheel_speed, limit_excess(wheel, drive.max_wheel_speed), false, "faster wheel's speed", "m/s");
  return worst;
}

}  // namespace tvplan
