#include "arrival/path_bound.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "dynamics/dynamics.h"
#include "kinematics/kinematics.h"
#include "verify/blocked_cell.h"
#include "verify/doomed.h"

namespace tvplan {

namespace {

/// Relative allowance for the rounding of the polynomials, of Newton–Euler and of the sums.
constexpr double kRounding = 1e-9;

/// One limit on a segment (path_bound.h, step 2): |P·u + C·x + r| ≤ θ for some P ∈ [P_lo, P_hi],
/// C ∈ [C_lo, C_hi], |r| ≤ e_u·|u| + e_x·x.
struct Row {
  double P_lo, P_hi, C_lo, C_hi, theta, e_u, e_x;
};

/// u ≤ f(x) = (α + β·x)/D, D = D_up where α + β·x ≥ 0, else D_down.
struct Growth {
  double D_up, D_down, alpha, beta;
};

/// The growth bound of a row (step 2), or none when its P range (widened by e_u) holds 0.
std::optional<Growth> growth(double P_lo, double P_hi, const Row& r) {
  if (P_lo > r.e_u) return Growth{P_lo - r.e_u, P_hi + r.e_u, r.theta, r.e_x - r.C_lo};
  // The row negated: P ∈ [−P_hi, −P_lo], C ∈ [−C_hi, −C_lo].
  if (P_hi < -r.e_u) return Growth{-P_hi - r.e_u, -P_lo + r.e_u, r.theta, r.e_x + r.C_hi};
  return std::nullopt;
}

/// y(h) of y' = 2·f(y), y(0) = y0 (step 3): the zero of α + β·y is an equilibrium, so the side
/// of y0 decides D for the whole step.
double grow(const Growth& g, double y0, double h) {
  if (!std::isfinite(y0)) return kInfinity;
  const double R0 = g.alpha + g.beta * y0;
  const double D = R0 >= 0 ? g.D_up : g.D_down;
  double y;
  if (g.beta == 0) {
    y = y0 + 2 * g.alpha * h / D;
  } else {
    const double k = 2 * g.beta / D, equilibrium = -g.alpha / g.beta;
    y = y0 + (y0 - equilibrium) * std::expm1(k * h);
  }
  return std::max(0.0, y) * (1 + kRounding) + 1e-300;
}

double rate(const Growth& g, double x) {
  const double R = g.alpha + g.beta * x;
  return R / (R >= 0 ? g.D_up : g.D_down);
}

/// The largest x at which u ≤ up(x) and u ≥ −down(x) can both hold (step 2's pair cap): with
/// h = up + down, piecewise linear with its kinks at the zeros of the two numerators and h(0) > 0,
/// sup{x : h(x) ≥ 0} when h < 0 beyond it; +∞ when h does not stay negative.
double pair_cap(const Growth& up, const Growth& down) {
  auto h = [&](double x) { return rate(up, x) + rate(down, x); };
  std::vector<double> p{0.0};
  for (const Growth* g : {&up, &down})
    if (g->beta < 0) p.push_back(-g->alpha / g->beta);
  std::sort(p.begin(), p.end());
  const double last = p.back();
  const double slope = h(last + 1) - h(last);
  if (!(slope < 0)) return kInfinity;
  for (size_t j = p.size(); j-- > 0;) {
    const double hj = h(p[j]);
    if (hj < 0) continue;
    if (j + 1 == p.size()) return p[j] + hj / -slope;
    const double hn = h(p[j + 1]);  // < 0: the zero lies inside the piece, h linear on it
    return p[j] + (p[j + 1] - p[j]) * hj / (hj - hn);
  }
  return 0;  // h < 0 everywhere: no x (not for a path that keeps the limits)
}

struct Segment {
  double tau_a = 0, length = 0;
  double cap = kInfinity;  ///< speed: x ≤ cap on the segment
  std::vector<Row> rows;
  /// Per dimension: q' at the two ends, and the least and the largest |q'| on the segment.
  Eigen::VectorXd qd_a, qd_b, speed_lo, speed_hi;
};

/// The segments' ends (step 1): the piece starts, and equal parts of about (τ_1 − τ_0)/n between.
std::vector<double> segment_ends(const Trajectory& path, int n) {
  const double t0 = path.start_time(), t1 = path.end_time();
  std::vector<double> cuts{t0};
  std::vector<double> starts;
  path.switching_times(t0, t1, starts);
  for (double s : starts)
    if (s > cuts.back() && s < t1) cuts.push_back(s);
  cuts.push_back(t1);
  const double target = (t1 - t0) / std::max(1, n);
  std::vector<double> out{t0};
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double len = cuts[i + 1] - cuts[i];
    const int parts = std::max(1, static_cast<int>(std::ceil(len / target - 1e-9)));
    for (int k = 1; k < parts; ++k) out.push_back(cuts[i] + len * k / parts);
    out.push_back(cuts[i + 1]);
  }
  return out;
}

/// Newton–Euler per configuration dimension (one revolute joint per dimension: the torque
/// model's robots), without gravity.
Eigen::VectorXd torque_of(const RobotModel& robot, DynamicsData& dyn, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd) {
  inverse_dynamics(robot, dyn, q, qd, qdd, Eigen::Vector3d::Zero());
  Eigen::VectorXd t(robot.num_dofs());
  for (int j = 0; j < robot.num_joints(); ++j) t[robot.joints[static_cast<size_t>(j)].dof] = dyn.tau[j];
  return t;
}

/// The torque rows of a segment (step 2) about its middle q_c, for q' and q'' in their ranges.
void add_torque_rows(const RobotModel& robot, const TorqueAccelerationModel& m, DynamicsData& dyn, const Eigen::VectorXd& q_c,
                     const SegmentRanges& r, double length, std::vector<Row>& rows) {
  const int n = robot.num_dofs();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd M(n, n);
  const Eigen::VectorXd bias = torque_of(robot, dyn, q_c, zero, zero);  // 0 without gravity, kept for rounding
  for (int k = 0; k < n; ++k) M.col(k) = torque_of(robot, dyn, q_c, zero, Eigen::VectorXd::Unit(n, k)) - bias;
  const Eigen::VectorXd v_mid = 0.5 * (r.qd_lo + r.qd_hi), v_rad = 0.5 * (r.qd_hi - r.qd_lo);
  const Eigen::VectorXd a_mid = 0.5 * (r.qdd_lo + r.qdd_hi), a_rad = 0.5 * (r.qdd_hi - r.qdd_lo);
  const Eigen::VectorXd s = v_mid.cwiseAbs() + v_rad, s2 = a_mid.cwiseAbs() + a_rad;  // max |q'|, |q''|
  // The box of configurations: |q − q_c| ≤ max|q'|·Δτ/2.
  const Eigen::VectorXd radius = s * (0.5 * length) * (1 + kRounding);
  const double delta_M = radius.dot(m.L);
  Eigen::VectorXd D = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < n; ++l) D[k] += 2 * radius[l] * std::min(m.L[k], m.L[l]);
  const double delta_C = s.norm() * (D.dot(s) + 0.5 * D.norm() * s.norm());
  // Γ(q_c; q') over the q' range: its value at the middle, and what Γ's entries let it change.
  const Eigen::VectorXd gamma_mid = torque_of(robot, dyn, q_c, v_mid, zero) - bias;
  Eigen::VectorXd gamma_rad = Eigen::VectorXd::Constant(n, m.rounding * s.squaredNorm());
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b)
      gamma_rad += m.gamma[static_cast<size_t>(a * n + b)] * (s[a] * s[b] - std::abs(v_mid[a]) * std::abs(v_mid[b]));
  const Eigen::VectorXd P_mid = M * v_mid, P_rad = M.cwiseAbs() * v_rad;
  const Eigen::VectorXd C_mid = M * a_mid + gamma_mid, C_rad = M.cwiseAbs() * a_rad + gamma_rad;
  const double e_u = delta_M * s.norm(), e_x = delta_M * s2.norm() + delta_C;
  for (int j = 0; j < n; ++j) {
    const double pad_P = kRounding * (std::abs(P_mid[j]) + P_rad[j]) + 1e-15;
    const double pad_C = kRounding * (std::abs(C_mid[j]) + C_rad[j]) + 1e-15;
    rows.push_back({P_mid[j] - P_rad[j] - pad_P, P_mid[j] + P_rad[j] + pad_P, C_mid[j] - C_rad[j] - pad_C,
                    C_mid[j] + C_rad[j] + pad_C, (m.theta[j] + m.G) * (1 + kRounding), e_u * (1 + kRounding),
                    e_x * (1 + kRounding)});
  }
}

}  // namespace

SegmentRanges segment_ranges(const Trajectory& path, double tau_a, double tau_b) {
  TrajectoryState a, mid;
  const double h = tau_b - tau_a;
  path.evaluate(tau_a, a);
  path.evaluate(tau_a + 0.5 * h, mid);
  SegmentRanges r;
  const Eigen::Index n = a.qd.size();
  r.qd_lo.resize(n), r.qd_hi.resize(n), r.qdd_lo.resize(n), r.qdd_hi.resize(n);
  for (Eigen::Index d = 0; d < n; ++d) {
    // Inside one piece q'' is affine: q''(σ) = q''_a + c·σ, and q'(σ) = q'_a + q''_a·σ + c·σ²/2.
    const double c = h > 0 ? (mid.qdd[d] - a.qdd[d]) / (0.5 * h) : 0.0;
    const double acc_b = a.qdd[d] + c * h;
    auto speed = [&](double sigma) { return a.qd[d] + a.qdd[d] * sigma + 0.5 * c * sigma * sigma; };
    double lo = std::min(speed(0), speed(h)), hi = std::max(speed(0), speed(h));
    if (c != 0) {
      const double vertex = -a.qdd[d] / c;  // where q'' = 0: q' has its extremum there
      if (vertex > 0 && vertex < h) lo = std::min(lo, speed(vertex)), hi = std::max(hi, speed(vertex));
    }
    const double pad = kRounding * (std::abs(lo) + std::abs(hi) + (std::abs(a.qdd[d]) + std::abs(acc_b)) * h) + 1e-15;
    r.qd_lo[d] = lo - pad, r.qd_hi[d] = hi + pad;
    const double pad2 = kRounding * (std::abs(a.qdd[d]) + std::abs(acc_b)) + 1e-15;
    r.qdd_lo[d] = std::min(a.qdd[d], acc_b) - pad2, r.qdd_hi[d] = std::max(a.qdd[d], acc_b) + pad2;
  }
  return r;
}

namespace {

/// The segments of step 1 with their rows and caps (step 2); `torque_note` says why the torque
/// rows were left out, if they were.
std::vector<Segment> make_segments(const Scene& scene, int robot_index, const Trajectory& path, int segments,
                                  std::string& torque_note) {
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  const int n = robot.num_dofs();
  const std::vector<double> ends = segment_ends(path, segments);
  std::vector<Segment> segs(ends.size() - 1);
  DynamicsData dyn = make_dynamics_data(robot);
  TrajectoryState centre;
  for (size_t k = 0; k + 1 < ends.size(); ++k) {
    Segment& g = segs[k];
    g.tau_a = ends[k], g.length = ends[k + 1] - ends[k];
    const SegmentRanges r = segment_ranges(path, ends[k], ends[k + 1]);
    path.evaluate(ends[k], centre);
    g.qd_a = centre.qd;
    path.evaluate(ends[k + 1], centre);  // q' is continuous across pieces
    g.qd_b = centre.qd;
    g.speed_hi = r.qd_lo.cwiseAbs().cwiseMax(r.qd_hi.cwiseAbs());
    g.speed_lo = Eigen::VectorXd::Zero(n);
    for (int d = 0; d < n; ++d)
      if (r.qd_lo[d] > 0 || r.qd_hi[d] < 0) g.speed_lo[d] = std::min(std::abs(r.qd_lo[d]), std::abs(r.qd_hi[d]));
    for (int d = 0; d < n; ++d) {
      const Dof& dof = robot.dofs[static_cast<size_t>(d)];
      const double s = std::max(std::abs(r.qd_lo[d]), std::abs(r.qd_hi[d]));
      if (std::isfinite(dof.max_velocity) && s > 0) g.cap = std::min(g.cap, std::pow(dof.max_velocity / s, 2) * (1 + kRounding));
      if (std::isfinite(dof.max_acceleration))
        g.rows.push_back({r.qd_lo[d], r.qd_hi[d], r.qdd_lo[d], r.qdd_hi[d], dof.max_acceleration, 0, 0});
    }
    path.evaluate(ends[k] + 0.5 * g.length, centre);
    const TorqueAccelerationModel m = torque_acceleration_model(scene, robot_index, centre.q);
    if (!m.why_not.empty()) torque_note = m.why_not;
    else add_torque_rows(robot, m, dyn, centre.q, r, g.length, g.rows);
    // Every row bounds u from above and below at each x; an x at which some row's lower bound
    // exceeds another's upper bound is no τ̇² of a retiming (the maximum velocity curve of
    // TOPP's acceleration and torque constraints, relaxed to the segment's ranges).
    std::vector<Growth> ups, downs;
    for (const Row& row : g.rows) {
      if (const auto u = growth(row.P_lo, row.P_hi, row)) ups.push_back(*u);
      if (const auto d = growth(-row.P_hi, -row.P_lo, row)) downs.push_back(*d);
    }
    for (const Growth& u : ups)
      for (const Growth& d : downs) g.cap = std::min(g.cap, pair_cap(u, d) * (1 + kRounding));
  }
  return segs;
}

// The pointwise caps at an end (step 3): speed, and the acceleration of a dimension at rest
// there (q̈_d = q''_d·x when q'_d = 0).
double end_cap(const RobotModel& robot, const Trajectory& path, double tau) {
  const int n = robot.num_dofs();
  TrajectoryState s;
  path.evaluate(tau, s);
  double cap = kInfinity;
  for (int d = 0; d < n; ++d) {
    const Dof& dof = robot.dofs[static_cast<size_t>(d)];
    if (s.qd[d] != 0 && std::isfinite(dof.max_velocity)) cap = std::min(cap, std::pow(dof.max_velocity / s.qd[d], 2));
    if (s.qd[d] == 0 && s.qdd[d] != 0 && std::isfinite(dof.max_acceleration))
      cap = std::min(cap, dof.max_acceleration / std::abs(s.qdd[d]));
  }
  return cap * (1 + kRounding);
}

// The largest x on each segment, forward from the start or backward from the end (step 3).
// Beside the rows' envelope y of x, per dimension w_d = q̇_d² = q'_d²·x: its derivative in τ is
// 2·q'_d·q̈_d, so w_d grows by at most 2·a_d·∫|q'_d| dτ over a segment, and w_d ≤ v_d² (step 3's
// second envelope: each dimension a double integrator along its own path, from its speed at
// the end). Each bounds the other where q'_d ≠ 0: x ≤ w_d/q'_d², w_d ≤ q'_d²·x. Near a rest,
// where the rows' P ranges hold 0, it is w that keeps x down (x ≤ a_d/|q''_d| there).
std::vector<double> envelope_peaks(const RobotModel& robot, const Trajectory& path, const std::vector<Segment>& segs,
                                   bool forward) {
  const int n = robot.num_dofs();
  const size_t K = segs.size();
  std::vector<double> peak(K);
  double y = end_cap(robot, path, forward ? path.start_time() : path.end_time());
  Eigen::VectorXd w(n);
  const Segment& first = forward ? segs.front() : segs.back();
  for (int d = 0; d < n; ++d) {
    const double qd = forward ? first.qd_a[d] : first.qd_b[d];
    w[d] = qd == 0 ? 0.0 : qd * qd * y;
  }
  for (size_t i = 0; i < K; ++i) {
    const size_t k = forward ? i : K - 1 - i;
    const Segment& g = segs[k];
    const Eigen::VectorXd& q_in = forward ? g.qd_a : g.qd_b;
    const Eigen::VectorXd& q_out = forward ? g.qd_b : g.qd_a;
    for (int d = 0; d < n; ++d)
      if (q_in[d] != 0) y = std::min(y, w[d] / (q_in[d] * q_in[d]) * (1 + kRounding));
    for (int d = 0; d < n; ++d)
      if (std::isfinite(y)) w[d] = std::min(w[d], q_in[d] * q_in[d] * y * (1 + kRounding));
    double next = kInfinity;
    for (const Row& r : g.rows)
      if (const auto gr = forward ? growth(r.P_lo, r.P_hi, r) : growth(-r.P_hi, -r.P_lo, r)) next = std::min(next, grow(*gr, y, g.length));
    double p = std::max(y, next);
    for (int d = 0; d < n; ++d) {
      const Dof& dof = robot.dofs[static_cast<size_t>(d)];
      const double v2 = dof.max_velocity * dof.max_velocity;
      const double gain = g.speed_hi[d] > 0 ? 2 * dof.max_acceleration * g.speed_hi[d] * g.length : 0.0;
      w[d] = std::min(v2, w[d] + gain) * (1 + kRounding);
      if (g.speed_lo[d] > 0) p = std::min(p, w[d] / (g.speed_lo[d] * g.speed_lo[d]));
    }
    peak[k] = p;
    y = std::min(next, g.cap);
    for (int d = 0; d < n; ++d)
      if (q_out[d] != 0) y = std::min(y, w[d] / (q_out[d] * q_out[d]) * (1 + kRounding));
  }
  return peak;
}

}  // namespace

PathLimitsBound path_limits_lower_bound(const Scene& scene, int robot_index, const Trajectory& path,
                                        const PathBoundOptions& options) {
  PathLimitsBound out;
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  if (!(path.end_time() > path.start_time())) {
    out.computed = true;
    return out;
  }
  const std::vector<Segment> segs = make_segments(scene, robot_index, path, options.segments, out.torque_note);
  const size_t K = segs.size();
  const std::vector<double> peak_f = envelope_peaks(robot, path, segs, true);
  const std::vector<double> peak_b = envelope_peaks(robot, path, segs, false);
  // Step 4: each segment lasts at least its length over the largest τ̇ the envelope allows there.
  double T = 0;
  for (size_t k = 0; k < K; ++k) {
    const double X = std::min({segs[k].cap, peak_f[k], peak_b[k]});
    if (std::isfinite(X)) T += segs[k].length / std::sqrt(X);
  }
  out.computed = true;
  out.duration = T * (1 - kRounding);
  out.segments = static_cast<int>(K);
  return out;
}

namespace {

/// Whether q (its link boxes' axes `segments`) is proven to collide with obstacle o at every
/// time of [t_m − half, t_m + half]: blocked_cell.h's test at t_m with the margins widened by
/// e_o. The obstacle's rigid motion g from t_m to such a t moves each point x of its frame by at
/// most σ_t·half + σ_r·half·|x − c_o| (c_o its origin at t_m; a turn by ≤ σ_r·half about it moves
/// x along an arc). The box meets the resting link at t iff g⁻¹ of the link's axis meets the box
/// at t_m; y = g(x) on the axis gives |x − y| ≤ σ_t·half + σ_r·half·(|y − c_o| + |x − y|), so
/// |x − y| ≤ e_o = (σ_t·half + σ_r·half·ρ)/(1 − σ_r·half), ρ the farthest axis end from c_o:
/// g⁻¹ moves every point of the axis continuously by at most e_o, which crosses() allows for.
std::optional<int> blocked_over(const Scene& scene, const RobotModel& robot, const blocked::LinkBoxes& boxes,
                                const std::vector<std::array<blocked::Segment, 3>>& segments, double t_m, double half,
                                std::vector<std::pair<int, blocked::PlacedBox>>& placed) {
  blocked::obstacle_boxes_at(scene, t_m, placed);
  std::vector<std::pair<int, blocked::PlacedBox>> one;
  for (size_t o = 0; o < scene.obstacles.size(); ++o) {
    const Obstacle& ob = scene.obstacles[o];
    one.clear();
    for (const auto& p : placed)
      if (p.first == static_cast<int>(o)) one.push_back(p);
    if (one.empty()) continue;
    const double turn = ob.sigma.rotational * half;
    if (!(turn < 1)) continue;
    const Eigen::Vector3d c_o = ob.motion->pose(t_m).translation();
    double rho = 0;
    for (const auto& axes : segments)
      for (const blocked::Segment& s : axes) rho = std::max({rho, (s.c + s.u - c_o).norm(), (s.c - s.u - c_o).norm()});
    const double e = ob.is_static() ? 0.0 : (ob.sigma.translational * half + turn * rho) / (1 - turn) * (1 + kRounding) + 1e-12;
    blocked::LinkBoxes widened = boxes;
    for (double& m : widened.margin) m += e;
    if (blocked::blocking_pair(robot, widened, segments.data(), one)) return static_cast<int>(o);
  }
  return std::nullopt;
}

}  // namespace

GoalBlocked goal_blocked_until(const Scene& scene, int robot_index, const Eigen::VectorXd& q_goal, double t_ref,
                               double t_candidate, double t_latest, const PathBoundOptions& options) {
  GoalBlocked out;
  out.t = out.blocked_from = t_candidate;
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  const blocked::LinkBoxes boxes = blocked::link_boxes(robot, Eigen::VectorXd::Zero(robot.num_dofs()));
  if (boxes.boxes.empty() || !(options.goal_step > 0)) return out;
  std::vector<std::array<blocked::Segment, 3>> segments;
  KinematicsData kin = make_kinematics_data(robot);
  forward_kinematics(robot, q_goal, kin);
  blocked::box_segments(kin, boxes, segments);
  std::vector<std::pair<int, blocked::PlacedBox>> placed;
  const double h = options.goal_step;
  long long k = static_cast<long long>(std::floor(std::max(0.0, t_candidate - t_ref) / h));
  bool first = true;
  for (; t_ref + static_cast<double>(k) * h <= t_latest; ++k) {
    const double t_m = t_ref + (static_cast<double>(k) + 0.5) * h;
    ++out.steps_tested;
    const std::optional<int> o = blocked_over(scene, robot, boxes, segments, t_m, 0.5 * h, placed);
    if (!o) break;
    if (first) out.blocked_from = t_ref + static_cast<double>(k) * h, first = false;
    out.obstacle = *o;
    out.t = std::max(out.t, t_ref + static_cast<double>(k + 1) * h);
  }
  return out;
}

}  // namespace tvplan
