// The torque lower bound on the arrival (arrival/torque_bound.h).
//
// What it assumes, as verify/phase_reach.cpp does: every solution keeps |q̇_d| ≤ v_d and |q̈_d| ≤
// a_d (the declared limits, which the planner's limit rating checks exactly) and |τ_j| ≤ θ_j at
// every instant (the planner checks the torque at its samples: a motion over the torque limit
// between samples is not covered); it is at rest at q_start at t = 0 and at q_goal at t = T, and
// q̇ is continuous (|q̈| is bounded).
//
// 1. The speed envelope from rest at a centre q_E (the start, or the goal). Steps of Δt: τ_k = k·Δt,
//    with r_k, s_k ≥ 0 per dimension such that every motion has |q(τ_k) − q_E| ≤ r_k and |q̇(τ_k)|
//    ≤ s_k (r_0 = s_0 = 0: rest). For the step to τ_{k+1}, a guess a ≥ 0 spans the region
//    |q − q_E| ≤ R = r_k + s_k·Δt + ½·a·Δt², |q̇| ≤ S = min(v, s_k + a·Δt), both widened by 1e-9
//    relative (and 1e-12 absolute). b is the torque bound of |q̈| over that region (2., capped by
//    the declared a_d). If b ≤ a in every dimension it is accepted: while the motion is in the
//    region |q̈| ≤ b ≤ a, so its |q − q_E| and |q̇| stay below the unwidened R and S; at a first
//    exit from the widened region within the step it would lie strictly inside, so it never
//    leaves, and |q̈| ≤ b holds throughout the step (the fixed-point argument of phase_reach.cpp's
//    cell_acceleration). Then |q̇_d(τ)| ≤ min(v_d, s_k + b_d(τ − τ_k)) on the step, s_{k+1} = min(v,
//    s_k + b·Δt), r_{k+1} = r_k + min(s_k·Δt + ½·b·Δt², v·Δt). Where no guess is accepted (12 tries,
//    the next guess 1.25·b), or b equals the declared limits in every dimension (the region only
//    grows and the bound with it, so it stays there), or the horizon is reached, the envelope goes
//    on with the declared limits alone: min(v, s_K + a_d(τ − τ_K)), or v where a_d is infinite.
//    The envelope U(τ) is non-decreasing.
// 2. The torque bound of |q̈| over a region: torque_acceleration_bound (verify/doomed.h: M(q)⁻¹,
//    the Coriolis form with |q̇| ≤ S, gravity, Weyl and Bernstein for the region about a centre).
//    Its slack grows with the region's radius, so the region is split into sub-boxes: in each
//    dimension d on which M depends (L_d > 0), the lattice of cells of half width w centred at
//    q_E,d + 2iw, i = −m … m with (2m + 1)·w ≥ R_d, covers [q_E,d − R_d, q_E,d + R_d] (a single
//    box of radius R_d where R_d ≤ w). A dimension with L_d = 0 (‖∂M/∂q_d‖ = 0 everywhere: the
//    first joint of a chain, which turns the whole robot) changes neither M nor the Coriolis form
//    nor the gravity bound, so it keeps its whole radius. The bound over the region is the largest
//    over the sub-boxes, each from the model at its centre.
// 3. Ends. A motion from rest at q_start obeys the start's envelope τ after t = 0. A motion that
//    arrives at rest at q_goal at T, reversed in time, is a motion from rest at q_goal within the
//    same limits (M q̈ + C(q, q̇)q̇ + g is even in q̇, so its torque is the same), so |q̇_d(t)| ≤
//    U_goal,d(T − t). Hence |q_goal,d − q_start,d| ≤ ∫_0^T |q̇_d| ≤ D_d(T) = ∫_0^T min(U_start,d(t),
//    U_goal,d(T − t)) dt. D_d is non-decreasing in T.
// 4. The integral is bounded from above on steps of Δt: on [t_i, t_i + ℓ], U_start,d(t) ≤
//    U_start,d(t_i + ℓ) and U_goal,d(T − t) ≤ U_goal,d(T − t_i) (U non-decreasing); the sum is
//    widened by 1e-9 relative for rounding. Bisection keeps a T_lo whose bound of D_d is below the
//    distance: no motion is that short, nor shorter (D_d non-decreasing). The reported bound is the
//    largest T_lo over the dimensions.
// Left out, which can only make the bound lower: the obstacles, the joint position limits,
// the coupling between dimensions beyond the torque bound's region.
#include "arrival/torque_bound.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "verify/doomed.h"

namespace tvplan {

namespace {

/// The torque bound of |q̈| over the region |q − q_E| ≤ R, |q̇| ≤ S, split into sub-boxes (file
/// comment, 2.); the models at the sub-boxes' centres are kept for the later steps.
struct RegionBound {
  const Scene* scene = nullptr;
  int robot = -1;
  Eigen::VectorXd centre;  // q_E
  Eigen::VectorXd L;       // ‖∂M/∂q_d‖ ≤ L_d everywhere
  double w = 0;
  int max_sub_boxes = 0;
  std::map<std::vector<int>, TorqueAccelerationModel> models;

  /// False where a sub-box has no bound or there would be too many.
  bool bound(const Eigen::VectorXd& R, const Eigen::VectorXd& S, Eigen::VectorXd& a) {
    const Eigen::Index n = centre.size();
    std::vector<Eigen::Index> split;
    std::vector<int> m;
    double count = 1;
    for (Eigen::Index d = 0; d < n; ++d) {
      if (!(L[d] > 0)) continue;
      split.push_back(d);
      m.push_back(R[d] <= w ? 0 : static_cast<int>(std::ceil((R[d] - w) / (2 * w))));
      count *= 2.0 * m.back() + 1;
    }
    if (count > max_sub_boxes) return false;
    a = Eigen::VectorXd::Zero(n);
    std::vector<int> i(split.size());
    for (size_t e = 0; e < split.size(); ++e) i[e] = -m[e];
    Eigen::VectorXd radius = R;
    for (;;) {
      auto [it, fresh] = models.try_emplace(i);
      if (fresh) {
        Eigen::VectorXd q = centre;
        for (size_t e = 0; e < split.size(); ++e) q[split[e]] += 2 * i[e] * w;
        it->second = torque_acceleration_model(*scene, robot, q);
      }
      for (size_t e = 0; e < split.size(); ++e) radius[split[e]] = m[e] == 0 ? R[split[e]] : w * (1 + 1e-9);
      const AccelerationBound b = torque_acceleration_bound(it->second, radius, S);
      if (!b.why_not.empty()) return false;
      a = a.cwiseMax(b.a);
      size_t e = 0;
      while (e < split.size() && ++i[e] > m[e]) i[e] = -m[e], ++e;
      if (e == split.size()) return true;
    }
  }
};

}  // namespace

double SpeedEnvelope::speed(Eigen::Index d, double tau) const {
  const size_t K = b.size();
  const double tK = static_cast<double>(K) * dt;
  if (tau < tK) {
    const size_t k = std::min(K - 1, static_cast<size_t>(std::max(0.0, std::floor(tau / dt))));
    return std::min(v[d], s[k][d] + b[k][d] * (tau - static_cast<double>(k) * dt));
  }
  if (!std::isfinite(after[d])) return v[d];
  return std::min(v[d], s[K][d] + after[d] * (tau - tK));
}

SpeedEnvelope speed_envelope(const Scene& scene, int robot_index, const Eigen::VectorXd& q, const TorqueBoundOptions& options) {
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  const Eigen::Index n = robot.num_dofs();
  SpeedEnvelope env;
  env.dt = options.dt;
  env.v.resize(n), env.after.resize(n);
  for (Eigen::Index d = 0; d < n; ++d)
    env.v[d] = robot.dofs[static_cast<size_t>(d)].max_velocity, env.after[d] = robot.dofs[static_cast<size_t>(d)].max_acceleration;
  const Eigen::VectorXd& declared = env.after;
  Eigen::VectorXd s = Eigen::VectorXd::Zero(n), r = Eigen::VectorXd::Zero(n);
  env.s.push_back(s);
  const TorqueAccelerationModel first = torque_acceleration_model(scene, robot_index, q);
  if (!first.why_not.empty()) {
    env.note = first.why_not;
    return env;
  }
  RegionBound region;
  region.scene = &scene, region.robot = robot_index, region.centre = q, region.L = first.L;
  region.w = options.cell_half_width, region.max_sub_boxes = options.max_sub_boxes;
  Eigen::VectorXd guess = Eigen::VectorXd::Zero(n), bound(n), b(n);
  const double dt = options.dt;
  for (long long k = 0; static_cast<double>(k + 1) * dt <= options.horizon + 1e-12; ++k) {
    if ((s.array() >= env.v.array()).all()) break;  // at the speed limits: the envelope is v from here
    bool accepted = false;
    for (int it = 0; it < 12 && !accepted; ++it) {
      const Eigen::VectorXd R = ((r + s * dt).array() + 0.5 * dt * dt * guess.array()) * (1 + 1e-9) + 1e-12;
      const Eigen::VectorXd S = (((s + guess * dt).array() * (1 + 1e-9)) + 1e-12).matrix().cwiseMin(env.v);
      if (!region.bound(R, S, bound)) break;
      b = bound.cwiseMin(declared);
      if ((b.array() <= guess.array()).all()) accepted = true;
      else guess = (1.25 * b).cwiseMin(declared);
    }
    if (!accepted || (b.array() >= declared.array()).all()) break;  // the declared limits from here
    env.b.push_back(b);
    r += (s * dt + 0.5 * dt * dt * b).cwiseMin(env.v * dt);
    s = (s + b * dt).cwiseMin(env.v);
    env.s.push_back(s);
  }
  return env;
}

namespace {

/// The upper bound of D_d(T) (file comment, 3. and 4.).
double distance_bound(const SpeedEnvelope& start, const SpeedEnvelope& goal, Eigen::Index d, double T, double dt) {
  double sum = 0;
  for (double t = 0; t < T;) {
    const double next = std::min(T, t + dt);
    sum += (next - t) * std::min(start.speed(d, next), goal.speed(d, T - t));
    t = next;
  }
  return sum * (1 + 1e-9);
}

}  // namespace

TorqueBound torque_lower_bound(const Scene& scene, int robot_index, const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                               const TorqueBoundOptions& options) {
  TorqueBound out;
  if (robot_index < 0 || robot_index >= static_cast<int>(scene.robots.size())) {
    out.why_not = "no such robot";
    return out;
  }
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  const Eigen::Index n = robot.num_dofs();
  if (q_start.size() != n || q_goal.size() != n || !(options.dt > 0)) {
    out.why_not = "wrong sizes or time step";
    return out;
  }
  const SpeedEnvelope from_start = speed_envelope(scene, robot_index, q_start, options);
  const SpeedEnvelope from_goal = speed_envelope(scene, robot_index, q_goal, options);
  out.torque_note = from_start.note.empty() ? from_goal.note : from_start.note;
  out.start_acceleration = from_start.b.empty() ? from_start.after : from_start.b[0];
  out.goal_acceleration = from_goal.b.empty() ? from_goal.after : from_goal.b[0];
  out.start_torque_time = static_cast<double>(from_start.b.size()) * options.dt;
  out.goal_torque_time = static_cast<double>(from_goal.b.size()) * options.dt;
  out.per_dimension = Eigen::VectorXd::Zero(n);
  for (Eigen::Index d = 0; d < n; ++d) {
    const double distance = std::abs(q_goal[d] - q_start[d]);
    if (!(distance > 0)) continue;
    double lo = 0, hi = options.dt;
    while (distance_bound(from_start, from_goal, d, hi, options.dt) < distance && hi < 1e6) lo = hi, hi *= 2;
    for (int it = 0; it < 60 && hi - lo > 1e-9 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (distance_bound(from_start, from_goal, d, mid, options.dt) < distance ? lo : hi) = mid;
    }
    out.per_dimension[d] = lo;
    if (lo > out.duration) out.duration = lo, out.dimension = static_cast<int>(d);
  }
  out.computed = true;
  return out;
}

}  // namespace tvplan
