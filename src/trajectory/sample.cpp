#include <cmath>

#include "trajectory/trajectory.h"

namespace tvplan {

SampledTrajectory sample_trajectory(const Trajectory& trajectory, double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) throw InputError("sample spacing dt must be a positive number");
  const double t0 = trajectory.start_time(), t1 = trajectory.end_time();
  // n intervals of dt, plus a final sample at t1 when (t1 - t0) is not a multiple of dt.
  // The tolerance absorbs rounding in (t1 - t0)/dt so an exact multiple gives no extra sample.
  const double span = (t1 - t0) / dt;
  long n = static_cast<long>(std::floor(span + 1e-9));
  SampledTrajectory s;
  for (long i = 0; i <= n; ++i) s.t.push_back(std::min(t1, t0 + static_cast<double>(i) * dt));
  if (t1 - s.t.back() > 1e-9 * dt) s.t.push_back(t1);
  else s.t.back() = t1;
  s.states.resize(s.t.size());
  for (size_t i = 0; i < s.t.size(); ++i) trajectory.evaluate(s.t[i], s.states[i]);
  return s;
}

}  // namespace tvplan
