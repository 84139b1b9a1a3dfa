// tvplan — the exact trajectory of a differential-drive base (issue 16).
//
// A differential drive moves only along its heading. Between two base points (x₀, y₀, θ₀, t₀)
// and (x₁, y₁, θ₁, t₁) its base therefore turns on the spot to face the segment (forwards or
// backwards, whichever needs less wheel travel), drives the straight segment, and turns on the
// spot to θ₁, resting at every base point like the dissertation's point-to-point types
// (section 5.3). Each of the three phases is a modified bang-bang profile (section 5.5) under
// the wheel, norm and turn-rate bounds; the section's duration is shared among the phases in
// proportion to their minimal durations under those bounds, so a section long enough for the
// three keeps every bound. The other dimensions (an arm on the base) follow the scene's
// trajectory type. Lateral velocity is zero by construction, the heading follows the motion.
#pragma once

#include <memory>

#include "trajectory/trajectory.h"

namespace tvplan {

/// Wheel ground speed and acceleration maxima of one section [m/s, m/s²] (exact for the profile).
struct WheelMaxima {
  double speed = 0;
  double acceleration = 0;
};

/// The exact trajectory of `robot` through `bp`: the trajectory of `type`, with the base's
/// dimensions replaced by the differential-drive motion when the robot has one (`robot` must
/// then outlive the result).
std::unique_ptr<Trajectory> make_robot_trajectory(TrajectoryType type, const BasePointTrajectory& bp,
                                                  const RobotModel& robot);

/// The wheel maxima of section `section` if `trajectory` is a differential-drive trajectory
/// (else false, and `out` is unchanged).
bool differential_drive_wheel_maxima(const Trajectory& trajectory, int section, WheelMaxima& out);

}  // namespace tvplan
