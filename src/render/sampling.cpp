#include <algorithm>

#include "render/render.h"

namespace tvplan {

Eigen::VectorXd configuration_at(const SampledTrajectory& tr, double t) {
  if (tr.t.empty() || tr.states.size() != tr.t.size())
    throw InputError("configuration_at: the trajectory has no samples or sizes disagree");
  if (t <= tr.t.front()) return tr.states.front().q;
  if (t >= tr.t.back()) return tr.states.back().q;
  // First sample after t; t lies in [t[i-1], t[i]).
  const size_t i = static_cast<size_t>(std::upper_bound(tr.t.begin(), tr.t.end(), t) - tr.t.begin());
  const double t0 = tr.t[i - 1], t1 = tr.t[i], h = t1 - t0;
  const TrajectoryState &a = tr.states[i - 1], &b = tr.states[i];
  const double s = (t - t0) / h;
  if (a.qd.size() == a.q.size() && b.qd.size() == b.q.size()) {
    // Cubic Hermite: matches positions and velocities at both samples, so frames between
    // samples stay on the planned (C¹) motion.
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    return h00 * a.q + h10 * h * a.qd + h01 * b.q + h11 * h * b.qd;
  }
  return (1 - s) * a.q + s * b.q;
}

}  // namespace tvplan
