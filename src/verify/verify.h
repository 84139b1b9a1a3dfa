// tvplan — re-checking a sampled trajectory without trusting the planner (`tvplan verify`).
//
// The check starts from the samples alone (what a trajectory CSV holds): joint limits and
// velocity limits at every sample, rest at start and goal, continuity between samples,
// collision over every sample interval with the exact safety distances of section 7.3, and
// torque/force limits from Newton–Euler at every sample. It shares the collision test and the
// dynamics with the planner (they are the model of the world), not the planner's bookkeeping.
#pragma once

#include <string>
#include <vector>

#include "model/model.h"
#include "trajectory/trajectory.h"

namespace tvplan {

struct Violation {
  enum class Kind { Limits, Velocity, Rest, Continuity, Collision, Torque };
  Kind kind = Kind::Limits;
  double t = 0;          ///< [s]
  std::string message;   ///< one sentence naming what, where and by how much
};
const char* to_string(Violation::Kind kind);

struct VerifyResult {
  bool ok = true;
  std::vector<Violation> violations;  ///< the first violation of each kind, in time order
  long long samples = 0;
  long long intervals_checked = 0;    ///< sample intervals proven collision-free
  double max_relative_effort = 0;     ///< max over samples and joints of |τ_j| / θ_j
  std::string max_effort_joint;
};

/// Verifies `trajectory` (q, q̇, q̈ per dimension at every sample) for task `task` of `scene`
/// with precision p [m] for the interval collision test. Accelerations between samples are
/// assumed bounded by each dimension's max_acceleration when the scene gives one, else by
/// 1.5× the largest |q̈| among the samples (tvplan's trajectory types have piecewise
/// constant or linear accelerations, whose extremes the samples approach within one dt).
/// The collision check is among the scene's obstacles and `moving_bodies` (for instance the
/// links of a robot planned before: moving_bodies/moving_bodies.h).
VerifyResult verify_trajectory(const Scene& scene, int task, const SampledTrajectory& trajectory, double precision,
                               const std::vector<Obstacle>& moving_bodies = {});

}  // namespace tvplan
