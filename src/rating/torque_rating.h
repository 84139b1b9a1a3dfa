// tvplan — the torque and force rating of trajectory sections (section 6.3, eqs. 6.9/6.10,
// algorithm rateTorqueAndForce).
//
// r_t of a section is found from the efforts at sample times chosen by reference-point
// movement: no reference point of the robot moves more than the precision p between two
// consecutive samples (intervals are bisected until that holds). For each joint the largest
// relative overload δ(|τ_j| − θ_j)/θ_j over the samples is kept, and r_t is their sum over the
// joints — as rateTorqueAndForce computes it (eq. 6.10 writes the maximum over time of the sum;
// the algorithm sums the per-joint maxima, which is never smaller and stays graded when two
// joints peak at different times). r_t is zero exactly when no sample exceeds any limit.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "dynamics/dynamics.h"
#include "kinematics/kinematics.h"
#include "model/model.h"
#include "termination/termination.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// The three reference points x_l, y_l, z_l of a link (section 6.3), in its link frame [m]:
/// the origin, y = (max |v_x|, max |v_y|, max |v_z|) over the vertices v of all its shapes,
/// and z = (−y_x, −y_y, y_z). A link without shapes has all three at its origin. They stand
/// for the link's size and orientation; section 7.3 reuses them for the approximate safety
/// distances.
using LinkReferencePoints = std::array<Eigen::Vector3d, 3>;
std::vector<LinkReferencePoints> link_reference_points(const RobotModel& robot);

/// getMaxMovement: the largest distance [m] any reference point of any moving link travels
/// between the link poses X_WL_a and X_WL_b (per link, as forward_kinematics leaves them).
double max_reference_movement(const std::vector<LinkReferencePoints>& points, const std::vector<Pose>& X_WL_a,
                              const std::vector<Pose>& X_WL_b);
/// The reference points placed at the link poses X_WL (world frame), into `out`.
void place_reference_points(const std::vector<LinkReferencePoints>& points, const std::vector<Pose>& X_WL,
                            std::vector<LinkReferencePoints>& out);
/// getMaxMovement between two placements of the reference points (place_reference_points):
/// the same value as max_reference_movement of the poses they were placed at.
double max_reference_movement(const std::vector<LinkReferencePoints>& placed_a,
                              const std::vector<LinkReferencePoints>& placed_b);

/// Outcome of rating one section (or interval).
struct TorqueRating {
  double rating = 0;              ///< r_t ≥ 0: Σ_j of joint_overload
  Eigen::VectorXd joint_overload; ///< per joint: max over the samples of δ(|τ_j| − θ_j)/θ_j (θ_j = 0: of |τ_j| per N·m or N)
  long long evaluations = 0;      ///< Newton–Euler evaluations (= samples) used
  bool cut = false;               ///< stopped by the termination condition: `rating` is a lower bound
};

/// Per-thread scratch for rate_torque, sized for one robot by make_torque_rating_data().
/// sin υ_j, cos υ_j per joint at one configuration.
struct JointTrig {
  Eigen::VectorXd sin_theta, cos_theta;
};

struct TorqueRatingData {
  std::vector<LinkReferencePoints> reference_points; ///< of the robot, fixed
  DynamicsData dynamics;
  KinematicsData kinematics;
  /// One bisection level each: the state and the placed reference points at that level's
  /// midpoint; end_state and end_points hold the interval's start [0] and end [1]. Every time
  /// is evaluated once, and its points placed once.
  std::vector<TrajectoryState> level_state;
  std::vector<std::vector<LinkReferencePoints>> level_points;
  std::array<TrajectoryState, 2> end_state;
  std::array<std::vector<LinkReferencePoints>, 2> end_points;
  /// sin υ_j and cos υ_j at each level's and each end's state (KinematicsData::sin_theta,
  /// cos_theta, as placed): the state's Newton–Euler takes them instead of computing them again.
  std::vector<JointTrig> level_trig;
  std::array<JointTrig, 2> end_trig;
  std::vector<double> switches;  ///< the interval's switching times (Trajectory::switching_times)
};
TorqueRatingData make_torque_rating_data(const RobotModel& robot);

/// Besides the samples of 6.3, the efforts on both sides of every time where q̈ may jump
/// (Trajectory::switching_times; issue 21): a bang-bang blend ends at full speed, where the
/// effort of an arm that speeds up peaks, and the samples chosen by reference-point movement
/// alone pass it by up to one sample interval (sliding-door-random task 16: 0.9 % over there,
/// rated 0).
///
/// Rates section `section` of `trajectory` (from base point section to section+1) with
/// precision p [m] under gravity_W [m/s²] (world frame). `termination` (optional) is asked every
/// few dozen samples; once it says stop the rating returns at once, marked cut. Throws
/// InputError for a section out of range, p ≤ 0, or a trajectory whose size does not match the
/// robot. `rejects` (optional, monotone: true for a value, true for every larger one) is asked
/// whenever the sum of the per-joint maxima so far — a lower bound of r_t — has grown; once it
/// says true the rating returns at once, marked cut (branch and bound, RatingBound).
TorqueRating rate_torque(const RobotModel& robot, TorqueRatingData& data, const Trajectory& trajectory, int section,
                         double precision, const Eigen::Vector3d& gravity_W,
                         const TerminationCondition* termination = nullptr,
                         const std::function<bool(double)>* rejects = nullptr);

/// The same over any interval [t_s, t_g] (t_s < t_g) of the trajectory.
TorqueRating rate_torque_interval(const RobotModel& robot, TorqueRatingData& data, const Trajectory& trajectory, double t_s,
                                  double t_g, double precision, const Eigen::Vector3d& gravity_W,
                                  const TerminationCondition* termination = nullptr,
                                  const std::function<bool(double)>* rejects = nullptr);

}  // namespace tvplan
