#include "verify/doomed.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "verify/blocked_cell.h"
#include "verify/phase_reach.h"
#include "dynamics/dynamics.h"
#include "kinematics/kinematics.h"

namespace tvplan {

namespace {

// The energy bound (doomed.h), for a fixed-base robot of revolute joints, one per dimension.
//
// Kinetic energy E = ½ q̇ᵀM(q)q̇. With M q̈ + C q̇ + g = τ and Ṁ − 2C skew (section 6.2's
// Newton–Euler computes exactly these rigid-body terms, no friction), dE/dt = q̇ᵀ(τ − g(q)) ≤
// ‖q̇‖·(‖τ‖ + ‖g‖) ≤ ‖q̇‖·K, with ‖τ‖ ≤ (Σ θ_j²)^½ for |τ_j| ≤ θ_j and ‖g(q)‖ ≤ G. While q stays
// where λ_min(M(q)) ≥ λ > 0: u = (2E)^½ ≥ λ^½‖q̇‖, so du/dt = (dE/dt)/u ≤ K/λ^½ and, from rest,
// u(τ) ≤ K·τ/λ^½; hence ‖q̇(τ)‖ ≤ K·τ/λ and ‖q(τ) − q_s‖ ≤ ∫‖q̇‖ ≤ K·τ²/(2λ).
// λ is proven in the ball B_ρ about q_s: λ = λ_min(M(q_s)) − ρ·‖L‖, L_k ≥ ‖∂M/∂q_k‖ everywhere
// (Weyl: λ_min moves by at most ‖M(q) − M(q_s)‖ ≤ Σ_k |Δq_k|·L_k ≤ ‖Δq‖·‖L‖ along the segment).
// The bound then holds while K·τ²/(2λ) ≤ ρ: at the first time q left B_ρ it would be strictly inside.
// The smallest such ball at τ solves ρ = K·τ²/(2(λ_s − ρ‖L‖)): ρ(τ) = (λ_s − (λ_s² − 2‖L‖Kτ²)^½)/(2‖L‖)
// (K·τ²/(2λ_s) when ‖L‖ = 0), and it exists while λ_s² ≥ 2‖L‖·K·τ²: the energy bound's horizon.
//
// L_k, from ∂(xᵀMx)/∂q_k for ‖x‖ = 1 with xᵀMx = Σ_l m_l‖v_l‖² + ω_lᵀ I_l ω_l (velocity v_l of
// link l's centre of mass c_l, inertia I_l about it, angular velocity ω_l in the link frame),
// over the links l below joint k. Split x into the joints above k (the u ancestors of k,
// ‖x_up‖ = s) and the others (‖x_down‖ = c, s² + c² ≤ 1). R_lj bounds |c_l − o_j| (o_j: joint
// j's origin, on its axis).
// - v_l = A + B, A = Σ_up x_j z_j × (c_l − o_j), B the same over k and the joints below it. As q_k
//   turns, B turns rigidly with it (∂B = z_k × B) and in A only c_l moves (∂A = Σ_up x_j z_j ×
//   (z_k × (c_l − o_k))). So ∂‖v_l‖² = 2[(A + B)·∂A + A·(z_k × B)], with ‖A‖ ≤ ‖R_l,up‖·s,
//   ‖∂A‖ ≤ R_lk·√u·s, ‖B‖ ≤ ‖R_l,down‖·c: at most 2[α s² + β s c], α = ‖R_l,up‖·R_lk·√u,
//   β = (R_lk·√u + ‖R_l,up‖)·‖R_l,down‖.
// - ω_l = A' + B' in the link frame, A' = Σ_up x_j z_j: only A' turns with q_k (‖∂A'‖ ≤ ‖A'‖ ≤
//   √u·s), so ∂(ω_lᵀ I_l ω_l) = 2 ω_lᵀ I_l ∂A' ≤ 2‖I_l‖·(u s² + √(u·(n_l − u)) s c).
// With α, β summed over the links, max over s² + c² = 1 of 2(α s² + β s c) is α + (α² + β²)^½:
// L_k = α + (α² + β²)^½. The first joint of the chain has u = 0 and L_k = 0 (turning the whole
// robot about its base changes no kinetic energy).
// G: g_k = ∂V/∂q_k = −Σ_l m_l g_W·(z_k × (c_l − o_k)), |g_k| ≤ ‖g_W × z_k‖·Σ_l m_l·R_lk. z_k is
// the same in every configuration when every joint above k turns about an axis parallel to it
// (rotations about parallel axes keep them parallel); else ‖g_W‖ stands for ‖g_W × z_k‖.
struct EnergyBound {
  double K = 0;                  ///< [N·m] (Σ θ_j²)^½ + G
  double lambda_start = 0;       ///< [kg·m²] λ_min(M(q_s)), less a rounding allowance
  double lipschitz = 0;          ///< [kg·m²/rad] ‖L‖
  Eigen::VectorXd L;             ///< [kg·m²/rad] L_k per dimension (‖∂M/∂q_k‖ ≤ L_k everywhere)
  double G = 0;                  ///< [N·m] the bound of ‖g(q)‖
  Eigen::VectorXd theta;         ///< [N·m] the torque limit of each dimension's joint
  Eigen::MatrixXd M;             ///< [kg·m²] M(q_s), symmetrised
};

/// The joints from the base to link l, base first.
std::vector<int> chain_of(const RobotModel& robot, int l) {
  std::vector<int> chain;
  for (int link = l; robot.links[static_cast<size_t>(link)].parent_joint >= 0;) {
    const int j = robot.links[static_cast<size_t>(link)].parent_joint;
    chain.push_back(j);
    link = robot.joints[static_cast<size_t>(j)].parent_link;
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

/// R_lj for the joints of chain_of(l) (same order): |c_l| plus the fixed offsets of the joints between.
std::vector<double> com_reach(const RobotModel& robot, int l, const std::vector<int>& chain) {
  std::vector<double> R(chain.size());
  double dist = robot.links[static_cast<size_t>(l)].mass.centre_of_mass.norm();
  for (size_t i = chain.size(); i-- > 0;) {
    R[i] = dist;
    dist += robot.joints[static_cast<size_t>(chain[i])].X_PJ.translation().norm();
  }
  return R;
}

/// "" and the bound, or why there is none for this robot.
std::string energy_bound(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q, EnergyBound& out) {
  if (robot.planar_base) return "a planar base";
  const int n = robot.num_dofs();
  if (robot.num_joints() != n) return "joints that share a configuration dimension";
  double theta2 = 0;
  out.theta = Eigen::VectorXd::Zero(n);
  for (const Joint& j : robot.joints) {
    switch (j.type) {
      case JointType::Revolute: break;
      case JointType::Prismatic: return "a prismatic joint (" + j.name + ")";
    }
    if (j.dep_a != 1) return "a dependent joint (" + j.name + ")";
    if (!std::isfinite(j.max_effort)) return "joint " + j.name + " has no torque limit";
    theta2 += j.max_effort * j.max_effort;
    out.theta[j.dof] = j.max_effort;
  }
  KinematicsData kin = make_kinematics_data(robot);
  forward_kinematics(robot, q, kin);
  const Eigen::Vector3d& g_W = scene.gravity;
  Eigen::VectorXd L = Eigen::VectorXd::Zero(n), gload = Eigen::VectorXd::Zero(n);
  std::vector<double> gz(static_cast<size_t>(n));  // ‖g_W × z_k‖ or ‖g_W‖
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d z_k = kin.X_WJ[static_cast<size_t>(k)].linear().col(2);
    bool parallel = true;
    for (int j : chain_of(robot, robot.joints[static_cast<size_t>(k)].child_link))
      parallel = parallel && kin.X_WJ[static_cast<size_t>(j)].linear().col(2).cross(z_k).norm() <= 1e-12;
    // 1e-9·‖g‖: the axes' rounding (they are unit vectors to about 1e-16).
    gz[static_cast<size_t>(k)] = parallel ? g_W.cross(z_k).norm() + 1e-9 * g_W.norm() : g_W.norm();
  }
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(n), beta = Eigen::VectorXd::Zero(n);
  for (int l = 1; l < robot.num_links(); ++l) {
    const Link& link = robot.links[static_cast<size_t>(l)];
    const std::vector<int> chain = chain_of(robot, l);
    const std::vector<double> R = com_reach(robot, l, chain);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ie(link.mass.inertia, Eigen::EigenvaluesOnly);
    const double inertia = ie.eigenvalues().cwiseAbs().maxCoeff() * (1 + 1e-12);  // ‖I_l‖₂
    const double m = link.mass.mass;
    for (size_t i = 0; i < chain.size(); ++i) {
      const int dof = robot.joints[static_cast<size_t>(chain[i])].dof;
      double up = 0, down = 0;
      for (size_t j = 0; j < chain.size(); ++j) (j < i ? up : down) += R[j] * R[j];
      up = std::sqrt(up), down = std::sqrt(down);
      const double u = static_cast<double>(i), nl = static_cast<double>(chain.size());
      alpha[dof] += m * up * R[i] * std::sqrt(u) + inertia * u;
      beta[dof] += m * (R[i] * std::sqrt(u) + up) * down + inertia * std::sqrt(u * (nl - u));
      gload[dof] += gz[static_cast<size_t>(chain[i])] * m * R[i];
    }
  }
  for (int k = 0; k < n; ++k) L[k] = alpha[k] + std::hypot(alpha[k], beta[k]);
  // M(q_s) column by column: inverse dynamics at rest, no gravity, q̈ = e_k.
  DynamicsData dyn = make_dynamics_data(robot);
  Eigen::MatrixXd M(n, n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    inverse_dynamics(robot, dyn, q, zero, Eigen::VectorXd::Unit(n, k), Eigen::Vector3d::Zero());
    for (int j = 0; j < n; ++j) M(robot.joints[static_cast<size_t>(j)].dof, k) = dyn.tau[j];
  }
  M = 0.5 * (M + M.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M, Eigen::EigenvaluesOnly);
  out.lambda_start = eig.eigenvalues().minCoeff() - 1e-12 * M.norm();  // rounding of Newton–Euler and the solver
  out.lipschitz = L.norm();
  out.L = L;
  out.G = gload.norm();
  out.M = M;
  out.K = std::sqrt(theta2) + gload.norm();
  return "";
}

/// The joints' rotations bound the box only through a speed or acceleration limit or the energy
/// bound; "" if the robot has at least one for every dimension.
std::string dimension_bounds(const RobotModel& robot, bool energy) {
  if (energy) return "";
  for (const Dof& d : robot.dofs)
    if (!std::isfinite(d.max_velocity) && !std::isfinite(d.max_acceleration))
      return "dimension " + d.name + " has no speed or acceleration limit";
  return "";
}

}  // namespace

DoomedProof doomed_rest(const Scene& scene, int robot_index, const Eigen::VectorXd& q, double t_rest, double t_other, RestEnd end,
                        const DoomedOptions& options) {
  DoomedProof out;
  out.robot = robot_index;
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  const int n = robot.num_dofs();
  EnergyBound energy;
  const std::string no_energy = energy_bound(scene, robot, q, energy);
  if (no_energy.empty() && energy.lambda_start > 0)
    out.horizon = energy.lipschitz == 0 || energy.K == 0
                      ? kInfinity
                      : energy.lambda_start / std::sqrt(2 * energy.lipschitz * energy.K);
  out.why_not = dimension_bounds(robot, no_energy.empty());
  if (!out.why_not.empty()) {
    out.why_not += no_energy.empty() ? "" : " and no torque bound (" + no_energy + ")";
    return out;
  }
  const blocked::LinkBoxes shapes = blocked::link_boxes(robot, Eigen::VectorXd::Zero(n));
  if (shapes.boxes.empty()) {
    out.why_not = "the robot has no box shapes";
    return out;
  }
  std::vector<std::array<blocked::Segment, 3>> segments;
  {
    KinematicsData kin = make_kinematics_data(robot);
    forward_kinematics(robot, q, kin);
    blocked::box_segments(kin, shapes, segments);
  }
  std::vector<std::pair<int, blocked::PlacedBox>> obstacles;
  const double sign = end == RestEnd::Start ? 1 : -1;
  const double tau_max = std::min(options.horizon, std::abs(t_other - t_rest));
  Eigen::VectorXd r(n);
  for (long long step = 1;; ++step) {
    const double tau = static_cast<double>(step) * options.dt;
    if (tau > tau_max) break;
    // The energy bound in the smallest ball that holds at τ (file comment above).
    double lambda = 0, torque_reach = kInfinity;
    if (no_energy.empty() && energy.lambda_start > 0) {
      const double a = energy.K * tau * tau, lam = energy.lambda_start, L = energy.lipschitz;
      const double disc = lam * lam - 2 * L * a;
      if (disc >= 0) {  // ρ(τ) as a / (λ_s + √disc): the same root without cancellation, and a/(2λ_s) for L = 0
        torque_reach = a / (lam + std::sqrt(disc));
        lambda = lam - torque_reach * L;
      }
    }
    bool bounded = true;
    for (int d = 0; d < n; ++d) {
      const Dof& dof = robot.dofs[static_cast<size_t>(d)];
      r[d] = std::min({dof.max_velocity * tau, 0.5 * dof.max_acceleration * tau * tau, torque_reach});
      bounded = bounded && std::isfinite(r[d]);
    }
    if (!bounded) break;  // past the largest ball, with no limit of the dimension's own
    const blocked::LinkBoxes boxes = blocked::link_boxes(robot, r);
    const double t = t_rest + sign * tau;
    blocked::obstacle_boxes_at(scene, t, obstacles);
    ++out.times_tested;
    if (const auto pair = blocked::blocking_pair(robot, boxes, segments.data(), obstacles)) {
      out.proven = true;
      out.t = t, out.link = pair->link, out.obstacle = pair->obstacle, out.reach = r, out.lambda = lambda;
      return out;
    }
  }
  if (out.times_tested == 0 && tau_max >= options.dt) {  // e.g. a wrist's small inertia: a horizon below dt
    std::ostringstream why;
    why << "the energy bound's horizon is below " << options.dt << " s (lambda_min(M) " << energy.lambda_start << ", |dM/dq| <= "
        << energy.lipschitz << ", K " << energy.K << ") and no speed or acceleration limit bounds every dimension";
    out.why_not = why.str();
  }
  return out;
}

// The torque bound of q̈ (doomed.h, torque_acceleration_bound), about a centre q_c.
// - M: with δ = Σ_k radius_k·L_k ≥ ‖M(q) − M(q_c)‖ (the energy bound's L_k, along the straight
//   segment from q_c), Weyl gives λ_min(M(q)) ≥ λ_c − δ =: λ, and M(q)⁻¹ = M_c⁻¹ + E with
//   E = M_c⁻¹(M_c − M(q))M(q)⁻¹, ‖E‖ ≤ δ/(λ_c·λ).
// - C q̇ = Ṁ q̇ − ½∇_q(q̇ᵀM q̇) = Σ_k q̇_k ∂_kM q̇ − ½(q̇ᵀ∂_iM q̇)_i (the Christoffel form of the
//   rigid-body terms Newton–Euler computes). At q_c it is the quadratic form Γ(q_c) Newton–Euler
//   gives exactly (q̈ = 0, no gravity: τ(e_j) = Γ_·jj, τ(e_j + e_k) − τ(e_j) − τ(e_k) = 2Γ_·jk),
//   so |(C(q_c)q̇)_i| ≤ c_i = Σ_jk |Γ_ijk|·s_j·s_k for |q̇_j| ≤ s_j. Away from q_c: for fixed x,
//   xᵀM(q)x is a trigonometric polynomial of degree ≤ 2 in each revolute q_l (the link velocities
//   are linear in cos q_l, sin q_l), and so is xᵀ∂_kM x; Bernstein's inequality gives
//   ‖∂_l∂_kM‖ ≤ 2·L_k, and in q_k on xᵀ∂_lM x, ‖∂_k∂_lM‖ ≤ 2·L_l; hence ‖∂_kM(q) − ∂_kM(q_c)‖ ≤
//   D_k := 2·Σ_l radius_l·min(L_k, L_l) (a dimension with L_l = 0, on which M does not depend,
//   adds nothing however large its radius) and
//   ‖C(q)q̇ − C(q_c)q̇‖ ≤ ‖s‖·(Σ_k D_k s_k + ½‖D‖‖s‖) =: ΔC.
// - q̈ = M⁻¹(τ − C q̇ − g) with |τ_j| ≤ θ_j, ‖g‖ ≤ G:
//   |q̈_d| ≤ Σ_j |(M_c⁻¹)_dj|·(θ_j + c_j) + ‖E‖·‖θ + c‖ + (ΔC + G)/λ.
TorqueAccelerationModel torque_acceleration_model(const Scene& scene, int robot_index, const Eigen::VectorXd& q) {
  TorqueAccelerationModel out;
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  const int n = robot.num_dofs();
  EnergyBound e;
  out.why_not = energy_bound(scene, robot, q, e);
  if (!out.why_not.empty()) return out;
  out.lambda = e.lambda_start, out.L = e.L, out.lipschitz = e.lipschitz, out.G = e.G, out.theta = e.theta;
  out.M_inv_abs = e.M.inverse().cwiseAbs();
  // Γ(q_c) from Newton–Euler: tau_of(v) = C(q_c, v)·v per dimension.
  DynamicsData dyn = make_dynamics_data(robot);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  auto tau_of = [&](const Eigen::VectorXd& v) {
    inverse_dynamics(robot, dyn, q, v, zero, Eigen::Vector3d::Zero());
    Eigen::VectorXd t(n);
    for (int j = 0; j < n; ++j) t[robot.joints[static_cast<size_t>(j)].dof] = dyn.tau[j];
    return t;
  };
  std::vector<Eigen::VectorXd> diag(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) diag[static_cast<size_t>(j)] = tau_of(Eigen::VectorXd::Unit(n, j));
  out.gamma.assign(static_cast<size_t>(n * n), Eigen::VectorXd::Zero(n));
  double scale = 0;
  for (int j = 0; j < n; ++j) {
    out.gamma[static_cast<size_t>(j * n + j)] = diag[static_cast<size_t>(j)].cwiseAbs();
    scale += diag[static_cast<size_t>(j)].cwiseAbs().sum();
    for (int k = j + 1; k < n; ++k) {
      const Eigen::VectorXd both = tau_of(Eigen::VectorXd::Unit(n, j) + Eigen::VectorXd::Unit(n, k));
      out.gamma[static_cast<size_t>(j * n + k)] = (both - diag[static_cast<size_t>(j)] - diag[static_cast<size_t>(k)]).cwiseAbs();  // |2Γ_·jk|
      scale += both.cwiseAbs().sum();
    }
  }
  out.rounding = 1e-12 * (scale + 1);  // of Newton–Euler and of the differences
  return out;
}

AccelerationBound torque_acceleration_bound(const TorqueAccelerationModel& m, const Eigen::VectorXd& radius, const Eigen::VectorXd& speed) {
  AccelerationBound out;
  if (!m.why_not.empty()) {
    out.why_not = m.why_not;
    return out;
  }
  const int n = static_cast<int>(m.theta.size());
  const double delta = radius.cwiseAbs().dot(m.L);
  const double lambda = m.lambda - delta;
  if (!(lambda > 0)) {
    out.why_not = "the mass matrix is not proven positive definite within the radius";
    return out;
  }
  const Eigen::VectorXd s = speed.cwiseAbs();
  Eigen::VectorXd c = Eigen::VectorXd::Constant(n, m.rounding * s.squaredNorm());
  for (int j = 0; j < n; ++j)
    for (int k = j; k < n; ++k) c += m.gamma[static_cast<size_t>(j * n + k)] * (s[j] * s[k]);
  Eigen::VectorXd D = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < n; ++l) D[k] += 2 * std::abs(radius[l]) * std::min(m.L[k], m.L[l]);
  const double dC = s.norm() * (D.dot(s) + 0.5 * D.norm() * s.norm());
  const double E = delta / (m.lambda * lambda);
  // 1e-9 relative: the rounding of the inverse (M_c is well conditioned where λ_c > 0 is proven).
  out.a = (m.M_inv_abs * (m.theta + c)).array() * (1 + 1e-9) + E * (m.theta + c).norm() + (dC + m.G) / lambda;
  return out;
}

AccelerationBound torque_acceleration_bound(const Scene& scene, int robot_index, const Eigen::VectorXd& q,
                                            const Eigen::VectorXd& radius, const Eigen::VectorXd& speed) {
  return torque_acceleration_bound(torque_acceleration_model(scene, robot_index, q), radius, speed);
}

namespace {

std::string doomed_message(const Scene& scene, const DoomedTask& doomed) {
  const DoomedProof& p = doomed.proof;
  if (!p.proven) return "";
  const RobotModel& robot = scene.robots[static_cast<size_t>(p.robot)];
  std::ostringstream s;
  s.precision(4);
  s << "the " << (doomed.end == RestEnd::Start ? "start" : "goal") << " is doomed (every motion within the limits "
    << (doomed.end == RestEnd::Start ? "from" : "to") << " rest there collides with "
    << scene.obstacles[static_cast<size_t>(p.obstacle)].name << " (link " << robot.links[static_cast<size_t>(p.link)].name
    << ") at t = " << p.t << " s)";
  if (doomed.method == "phase space") {  // every motion collides at one of the step times, the last cells at t
    s.str("");
    s << "the " << (doomed.end == RestEnd::Start ? "start" : "goal") << " is doomed (every motion within the limits "
      << (doomed.end == RestEnd::Start ? "from" : "to") << " rest there collides by t = " << p.t
      << " s, the last ones with " << scene.obstacles[static_cast<size_t>(p.obstacle)].name << " (link "
      << robot.links[static_cast<size_t>(p.link)].name << "); phase-space reachability, no cell left after "
      << doomed.phase.steps << " steps, at most " << doomed.phase.cells_max << " cells)";
  }
  return s.str();
}

}  // namespace


DoomedTask doomed_task(const Scene& scene, const Task& task, const DoomedOptions& options) {
  DoomedTask out;
  if (task.timing.goal_window || task.timing.moving_goal) {
    out.proof.why_not = "the goal is not fixed";
    return out;
  }
  out.proof = doomed_rest(scene, task.robot, task.q_start, task.t_start, task.t_goal, RestEnd::Start, options);
  if (!out.proof.proven) {
    DoomedProof goal = doomed_rest(scene, task.robot, task.q_goal, task.t_goal, task.t_start, RestEnd::Goal, options);
    if (goal.proven) {
      out.proof = std::move(goal);
      out.end = RestEnd::Goal;
    } else if (out.proof.why_not.empty()) {
      out.proof.why_not = goal.why_not;  // why the goal had no bound, if only the start had one
    }
  }
  if (out.proof.proven) out.method = "reach box";
  if (!out.proof.proven && options.phase_space) {
    for (const RestEnd end : {RestEnd::Start, RestEnd::Goal}) {
      const bool start = end == RestEnd::Start;
      out.phase = phase_reach_rest(scene, task.robot, start ? task.q_start : task.q_goal, start ? task.t_start : task.t_goal,
                                   start ? task.t_goal : task.t_start, end, options.phase);
      if (!out.phase.proven) continue;
      DoomedProof& p = out.proof;
      p.proven = true, p.t = out.phase.t, p.robot = task.robot, p.link = out.phase.link, p.obstacle = out.phase.obstacle;
      p.reach = out.phase.reach;
      out.end = end;
      out.method = "phase space";
      break;
    }
  }
  out.message = doomed_message(scene, out);
  return out;
}

}  // namespace tvplan
