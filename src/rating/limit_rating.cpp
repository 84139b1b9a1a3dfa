// The velocity and acceleration limit rating (limit_rating.h).
#include "rating/limit_rating.h"

#include <cmath>
#include <string>

namespace tvplan {

double limit_excess(double value, double limit) {
  if (!std::isfinite(limit)) return 0;  // no limit declared (also keeps ∞/∞ out)
  const double ratio = std::abs(value) / limit;
  return ratio > 1 + kLimitTolerance ? ratio - 1 : 0;
}

LimitRating rate_limits(const std::vector<Dof>& dofs, const Trajectory& trajectory, int section) {
  if (section < 0 || section >= trajectory.num_sections())
    throw InputError("rate_limits: section " + std::to_string(section) + " outside [0, " +
                     std::to_string(trajectory.num_sections() - 1) + "]");
  const Eigen::VectorXd v = trajectory.section_max_speed(section);
  const Eigen::VectorXd a = trajectory.section_max_acceleration(section);
  const Eigen::Index n = static_cast<Eigen::Index>(dofs.size());
  if (v.size() != n || a.size() != n)
    throw InputError("rate_limits: the trajectory has " + std::to_string(v.size()) + " dimensions, the robot " +
                     std::to_string(n));
  LimitRating r;
  r.velocity_excess = Eigen::VectorXd::Zero(n);
  r.acceleration_excess = Eigen::VectorXd::Zero(n);
  for (Eigen::Index d = 0; d < n; ++d) {
    const Dof& dof = dofs[static_cast<size_t>(d)];
    r.velocity_excess[d] = limit_excess(v[d], dof.max_velocity);
    r.acceleration_excess[d] = limit_excess(a[d], dof.max_acceleration);
  }
  r.rating = r.velocity_excess.sum() + r.acceleration_excess.sum();
  return r;
}

}  // namespace tvplan
