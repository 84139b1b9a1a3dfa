// tvplan — the velocity and acceleration limit rating of trajectory sections.
//
// The dissertation rates collisions (ch. 7) and torques (ch. 6); the scene's velocity and
// acceleration limits per configuration dimension (Dof::max_velocity, max_acceleration: the
// limits implied by every joint following the dimension) are kept the same way, as a mandatory
// rating r_l graded like the torque rating: the sum over the dimensions of the relative excess
//     r_l = Σ_d max(0, max|q̇_d|/v_d − 1) + max(0, max|q̈_d|/a_d − 1)
// over the section. The maxima are the trajectory's own section_max_speed and
// section_max_acceleration, exact for the piecewise polynomial types (found from their pieces)
// and never below the true maxima, so r_l = 0 proves the section keeps the limits.
#pragma once

#include <vector>

#include "model/model.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// Relative excess a limit may have and still count as kept: the same 1e-9 that `verify`
/// allows. It absorbs the rounding padding of the analytic maxima, so that a bang-bang profile
/// shaped to meet a limit exactly (trajectory.cpp, acceleration_duration) rates zero.
constexpr double kLimitTolerance = 1e-9;

/// The relative excess of `value` over `limit` (≥ 0; 0 for an infinite limit, or when value ≤
/// limit·(1 + kLimitTolerance)).
double limit_excess(double value, double limit);

/// Outcome of rating one section.
struct LimitRating {
  double rating = 0;              ///< r_l ≥ 0: Σ_d of velocity_excess + acceleration_excess
  Eigen::VectorXd velocity_excess;      ///< per dimension: max(0, max|q̇_d|/v_d − 1)
  Eigen::VectorXd acceleration_excess;  ///< per dimension: max(0, max|q̈_d|/a_d − 1)
};

/// Rates section `section` of `trajectory` against the limits of `dofs` (one per configuration
/// dimension). Throws InputError for a section out of range or sizes that disagree.
LimitRating rate_limits(const std::vector<Dof>& dofs, const Trajectory& trajectory, int section);

}  // namespace tvplan
