// tvplan — the planar-base rating of trajectory sections (issue 16).
//
// A planar base (model.h, PlanarBase) bounds the norms of its planar velocity and acceleration
// and its turn rate; a differential drive also its wheel speeds and accelerations and forbids
// lateral velocity. These are mandatory like the per-dimension limits (limit_rating.h) and
// graded the same way, the relative excess of each maximum over its bound:
//     r_b = e(|v|, S+) + e(|a|, A+) + e(|θ̇|, θ̇+) + e(wheel speed, w+) + e(wheel acceleration, ẇ+)
//           + the heading's excess over its joint limits + lateral speed / S+
// where e(x, b) = max(0, x/b − 1) (limit_excess). The maxima are conservative:
// |v| ≤ √(max|ẋ|² + max|ẏ|²) from the per-dimension maxima, exact on a straight segment; the
// wheel maxima are the differential-drive trajectory's own (differential_drive.h), whose
// lateral speed is zero by construction. Any other trajectory of a differential drive is rated
// with its planar speed as lateral speed (a bound on it), so r_b = 0 proves every bound kept.
#pragma once

#include <string>

#include "model/model.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// r_b of section `section` of `trajectory` (0 for a robot without a planar base).
double rate_planar_base(const RobotModel& robot, const Trajectory& trajectory, int section);

/// The worst planar-base bound one sample breaks (for `verify`, which re-checks samples alone):
/// excess as in limit_excess (lateral speed: |−ẋ sin θ + ẏ cos θ|/S+, counted above
/// kLimitTolerance), 0 and an empty text when every bound holds or there is no planar base.
struct PlanarBaseSampleExcess {
  double excess = 0;
  bool acceleration = false;  ///< an acceleration bound (else a speed bound)
  std::string what;           ///< e.g. "the planar base moves at 1.2 m/s, max_speed 1 m/s"
};
PlanarBaseSampleExcess planar_base_sample_excess(const RobotModel& robot, const TrajectoryState& state);

}  // namespace tvplan
