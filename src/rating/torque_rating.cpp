// tvplan — torque and force rating (section 6.3, algorithm rateTorqueAndForce and its embedded
// recursion rateTorqueAndForceEmbedded).
//
//   rateTorqueAndForce(T, t_s, t_g):  τ ← overloads at t_s;  embedded(T, t_s, t_g, τ);  return Σ τ_j
//   embedded(T, t_s, t_g, τ):  if getMaxMovement(T, t_s, t_g) > p: recurse on both halves
//                              else τ_j ← max(τ_j, overload_j at t_g)
//
// The recursion visits every interval end once; the states and link poses of the two ends are
// passed down, so each time is evaluated once for the movement test and at most once for
// Newton–Euler. The thesis notes that the recursion terminates only if reference points move
// continuously; a bisection depth limit (kMaxDepth) makes it terminate for any trajectory.
#include "rating/torque_rating.h"

#include <algorithm>
#include <cmath>

namespace tvplan {
namespace {

// 2^-48 of a section is far below any meaningful time step (a 100 s section gives 0.4 ps);
// deeper bisection only happens when a trajectory jumps, and then the sample is accepted.
constexpr int kMaxDepth = 48;

/// The termination condition is asked at every this many-th sample (a power of two).
constexpr long long kTerminationPeriod = 32;

/// δ(|τ| − θ)/θ of eq. 6.9 for one joint. θ = ∞ never overloads. θ = 0 (a joint that can exert
/// nothing) has no relative overload; |τ| itself keeps the rating graded and finite there.
double relative_overload(double tau, double theta) {
  const double a = std::fabs(tau);
  if (!(a > theta)) return 0;  // also 0 for θ = ∞
  return theta > 0 ? (a - theta) / theta : a;
}

struct Rater {
  const RobotModel& robot;
  TorqueRatingData& d;
  const Trajectory& T;
  double p;
  const Eigen::Vector3d& g;
  const TerminationCondition* termination;
  const std::function<bool(double)>* rejects;
  TorqueRating result;
  long long samples = 0;

  /// Whether to stop: the termination condition, asked every kTerminationPeriod samples.
  bool cut() {
    if (!result.cut && termination && (samples & (kTerminationPeriod - 1)) == 0) result.cut = (*termination)();
    return result.cut;
  }

  /// State, placed reference points and the joints' sines and cosines at time t.
  void sample(double t, TrajectoryState& s, std::vector<LinkReferencePoints>& points, JointTrig& trig) {
    ++samples;
    T.evaluate(t, s);
    if (s.q.size() != robot.num_dofs() || s.qd.size() != robot.num_dofs() || s.qdd.size() != robot.num_dofs())
      throw InputError("rate_torque: trajectory has " + std::to_string(s.q.size()) + " dimensions, robot '" + robot.name + "' has " +
                       std::to_string(robot.num_dofs()));
    forward_kinematics(robot, s.q, d.kinematics);
    place_reference_points(d.reference_points, d.kinematics.X_WL, points);
    trig.sin_theta = d.kinematics.sin_theta;
    trig.cos_theta = d.kinematics.cos_theta;
  }

  /// Newton–Euler at one sample and the per-joint maxima of eq. 6.9; `trig`: the sample's
  /// sines and cosines if sample() made it.
  void rate(const TrajectoryState& s, const JointTrig* trig = nullptr) {
    if (trig)
      inverse_dynamics(robot, d.dynamics, s.q, s.qd, s.qdd, g, trig->sin_theta, trig->cos_theta);
    else
      inverse_dynamics(robot, d.dynamics, s.q, s.qd, s.qdd, g);
    ++result.evaluations;
    bool grown = false;
    for (int j = 0; j < robot.num_joints(); ++j) {
      const double o = relative_overload(d.dynamics.tau[j], robot.joints[j].max_effort);
      if (o > result.joint_overload[j]) {
        result.joint_overload[j] = o;
        grown = true;
      }
    }
    // The per-joint maxima only grow, so their sum is a lower bound of r_t: once the bound
    // rejects it, the remaining samples cannot change the answer.
    if (grown && rejects && (*rejects)(result.joint_overload.sum())) result.cut = true;
  }

  /// Both sides of every switching time b in (t_s, t_g]: b itself (evaluate() takes the piece
  /// that starts there; t_g is rated already) and the last representable time before it, which
  /// the piece that ends at b gives (q and q̇ are continuous, so that is the left limit at b to
  /// the rounding of one ulp of time).
  void switching_times(double t_s, double t_g) {
    T.switching_times(t_s, t_g, d.switches);
    TrajectoryState& S = d.end_state[0];
    for (const double b : d.switches) {
      if (cut()) return;
      const double before = std::nextafter(b, t_s);
      if (before > t_s) {
        ++samples;
        T.evaluate(before, S);
        rate(S);
      }
      if (b < t_g) {
        ++samples;
        T.evaluate(b, S);
        rate(S);
      }
    }
  }

  void embedded(int depth, double ts, double tg, const std::vector<LinkReferencePoints>& Ps,
                const std::vector<LinkReferencePoints>& Pg, const TrajectoryState& Sg, const JointTrig& Tg) {
    if (cut()) return;
    if (depth < kMaxDepth && max_reference_movement(Ps, Pg) > p) {
      const double tm = 0.5 * (ts + tg);
      TrajectoryState& Sm = d.level_state[depth];
      std::vector<LinkReferencePoints>& Pm = d.level_points[depth];
      JointTrig& Tm = d.level_trig[depth];
      sample(tm, Sm, Pm, Tm);
      embedded(depth + 1, ts, tm, Ps, Pm, Sm, Tm);
      embedded(depth + 1, tm, tg, Pm, Pg, Sg, Tg);
    } else {
      rate(Sg, &Tg);
    }
  }
};

}  // namespace

std::vector<LinkReferencePoints> link_reference_points(const RobotModel& robot) {
  std::vector<LinkReferencePoints> out(robot.num_links());
  for (int l = 0; l < robot.num_links(); ++l) {
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (const Shape& s : robot.links[l].shapes)
      for (const Eigen::Vector3d& v : s.mesh.vertices) y = y.cwiseMax((s.X_FS * v).cwiseAbs());
    out[l] = {Eigen::Vector3d::Zero(), y, Eigen::Vector3d(-y.x(), -y.y(), y.z())};
  }
  return out;
}

double max_reference_movement(const std::vector<LinkReferencePoints>& points, const std::vector<Pose>& X_WL_a,
                              const std::vector<Pose>& X_WL_b) {
  std::vector<LinkReferencePoints> a, b;
  place_reference_points(points, X_WL_a, a);
  place_reference_points(points, X_WL_b, b);
  return max_reference_movement(a, b);
}

void place_reference_points(const std::vector<LinkReferencePoints>& points, const std::vector<Pose>& X_WL,
                            std::vector<LinkReferencePoints>& out) {
  out.resize(points.size());
  for (size_t l = 0; l < points.size(); ++l)
    for (size_t k = 0; k < 3; ++k) out[l][k] = X_WL[l] * points[l][k];
}

double max_reference_movement(const std::vector<LinkReferencePoints>& placed_a,
                              const std::vector<LinkReferencePoints>& placed_b) {
  double m = 0;
  // Link 0 is the fixed base: it never moves.
  for (size_t l = 1; l < placed_a.size(); ++l)
    for (size_t k = 0; k < 3; ++k) m = std::max(m, (placed_b[l][k] - placed_a[l][k]).norm());
  return m;
}

TorqueRatingData make_torque_rating_data(const RobotModel& robot) {
  TorqueRatingData d;
  d.reference_points = link_reference_points(robot);
  d.dynamics = make_dynamics_data(robot);
  d.kinematics = make_kinematics_data(robot);
  d.level_state.resize(kMaxDepth);
  d.level_points.resize(kMaxDepth);
  d.level_trig.resize(kMaxDepth);
  return d;
}

TorqueRating rate_torque_interval(const RobotModel& robot, TorqueRatingData& data, const Trajectory& trajectory, double t_s,
                                  double t_g, double precision, const Eigen::Vector3d& gravity_W,
                                  const TerminationCondition* termination, const std::function<bool(double)>* rejects) {
  if (!(precision > 0) || !std::isfinite(precision)) throw InputError("rate_torque: precision p must be a positive length");
  if (!(t_g > t_s)) throw InputError("rate_torque: needs t_s < t_g");
  if (static_cast<int>(data.reference_points.size()) != robot.num_links()) data = make_torque_rating_data(robot);
  Rater r{robot, data, trajectory, precision, gravity_W, termination, rejects, {}};
  r.result.joint_overload = Eigen::VectorXd::Zero(robot.num_joints());
  r.sample(t_s, data.end_state[0], data.end_points[0], data.end_trig[0]);
  r.rate(data.end_state[0], &data.end_trig[0]);
  r.sample(t_g, data.end_state[1], data.end_points[1], data.end_trig[1]);
  r.embedded(0, t_s, t_g, data.end_points[0], data.end_points[1], data.end_state[1], data.end_trig[1]);
  r.switching_times(t_s, t_g);
  r.result.rating = r.result.joint_overload.sum();
  return r.result;
}

TorqueRating rate_torque(const RobotModel& robot, TorqueRatingData& data, const Trajectory& trajectory, int section,
                         double precision, const Eigen::Vector3d& gravity_W,
                         const TerminationCondition* termination, const std::function<bool(double)>* rejects) {
  const BasePointTrajectory& bp = trajectory.base_points();
  if (section < 0 || section >= bp.num_sections())
    throw InputError("rate_torque: section " + std::to_string(section) + " of a trajectory with " + std::to_string(bp.num_sections()) +
                     " sections");
  return rate_torque_interval(robot, data, trajectory, bp.points[section].t, bp.points[section + 1].t, precision, gravity_W,
                              termination, rejects);
}

}  // namespace tvplan
