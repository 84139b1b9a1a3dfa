// Phase-space reachability from rest (verify/phase_reach.h).
//
// The set. The grid splits configuration space into q-cells [q_rest + X·h, q_rest + (X+1)·h]
// per dimension; each live q-cell holds a box of velocities [v_lo, v_hi] (per dimension). The
// set at step k (time t_k = t_rest ± k·Δt) contains the state (q(t_k), q̇(t_k)) of every motion
// within the limits that is free at t_1 … t_k — so no such motion is lost:
// - k = 0: the rest (q_rest, 0) lies in cell 0 with the velocity box [0, 0].
// - Step. A state in cell X with q̇_d ∈ [v_lo, v_hi] and |q̈_d| ≤ a_d throughout the step has, Δt
//   later, q'_d ∈ q_d + q̇_d·Δt ± ½a_dΔt² and q̇'_d ∈ q̇_d ± a_dΔt (integrate |q̈| ≤ a twice). For
//   each target cell X' that interval meets, only the q̇_d with (X' − X − 1)h − ½a_dΔt² ≤ q̇_dΔt ≤
//   (X' − X + 1)h + ½a_dΔt² can land there, so the target's velocity box is that subinterval
//   ± a_dΔt, clipped to the speed limit |q̇_d| ≤ v_d. Dimensions are independent (each has its
//   own bounds), so a source cell's images are the products of the per-dimension (X'_d, box)
//   lists. Images landing in the same target cell are merged by their hull (only ever larger).
//   Rounding: every bound is widened by 1e-9 of h (resp. of h/Δt) before it is snapped.
// - Removal. A target cell is removed when every configuration of it collides with an obstacle
//   at t_{k+1}: the blocked-cell test (verify/blocked_cell.h) at the cell's centre with the half
//   width h/2 as its margin, on the robot boxes' central axes AND their twelve edges (segments
//   inside the box as well, so the test fires once a box's surface, not only its axis, is deep in
//   the obstacle by the margin). A motion in that cell at t_{k+1} collides then. Testing at the
//   times t_k alone (not over the interval) is enough: a motion is removed only at an instant at
//   which it collides; what it does between the steps is over-approximated by the step above.
// - If no cell is left after some step, every motion within the limits collides at or before
//   that step's time: doomed.
//
// The limits, and what the planner enforces. The speed and acceleration limits of a dimension
// (Dof::max_velocity, max_acceleration) are checked exactly by the planner's limit rating (the
// exact section maxima), so |q̈_d| ≤ a_d and |q̇_d| ≤ v_d hold at every instant of a solution.
// Where a dimension has no finite acceleration limit (the rotating cube's arm has torque limits
// only), a_d is the torque bound of verify/doomed.h (torque_acceleration_bound) over the region
// one step from the source cell can sweep: |q − q_c| ≤ h/2 + |q̇|Δt + ½aΔt², |q̇_d| ≤ |q̇_d| + a_dΔt
// (cell_acceleration: a fixed point, the bound over the region a spans being at most a). While
// the motion is in that region its |q̈| ≤ a, so it cannot leave the region within the step (at
// the first exit it would lie strictly inside), and the bound holds for the whole step. That
// bound assumes |τ_j| ≤ θ_j at every instant, where the planner checks the torque at its
// samples (as doomed.h's energy bound does): a motion over the torque limit between samples is
// not covered. A cell with no such bound ends the run without a proof.
//
// - Position limits. A target cell that lies wholly outside a dimension's position limits
//   (Dof::lower, upper) is not kept: a solution keeps them at every instant (the planner clamps
//   its base points to them and verify checks every sample), so no solution is there at t_{k+1}.
//   A cell that straddles a limit is kept whole (issue 21 item 1: 33's goal has j2 0.021 rad
//   below its 160°).
//
// Bounded: the live cells of a step (max_cells) and the cell updates (max_cell_updates) are
// counted; `stopped` says which bound ended it. Left out (they can only make the proof rarer):
// self-collision, shapes that are not boxes, other robots, safety distances.
// Not tried: robots on a planar base, and robots of more than 7 dimensions (the cell key).
#include "verify/phase_reach.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <unordered_map>
#include <vector>

#include "kinematics/kinematics.h"
#include "verify/blocked_cell.h"
#include "verify/doomed.h"

namespace tvplan {

namespace {

/// The link boxes of blocked::link_boxes with, per box, its twelve edges as further entries
/// (each an entry with one non-zero half axis: its central axis is the edge).
blocked::LinkBoxes with_edges(const RobotModel& robot, double half_width) {
  blocked::LinkBoxes boxes = blocked::link_boxes(robot, Eigen::VectorXd::Constant(robot.num_dofs(), half_width));
  const size_t count = boxes.boxes.size();
  for (size_t b = 0; b < count; ++b) {
    const auto [link, half] = boxes.boxes[b];
    for (int a = 0; a < 3; ++a) {
      const int i = (a + 1) % 3, j = (a + 2) % 3;
      for (int s = 0; s < 4; ++s) {
        Pose edge = half;
        edge.linear().setZero();
        edge.linear().col(a) = half.linear().col(a);
        edge.translation() += (s & 1 ? 1.0 : -1.0) * half.linear().col(i) + (s & 2 ? 1.0 : -1.0) * half.linear().col(j);
        boxes.boxes.push_back({link, edge});
      }
    }
  }
  return boxes;
}

/// One target of a source cell in one dimension: its cell index and velocity box.
struct Image {
  int cell;
  double v_lo, v_hi;
};

/// The per-dimension bound a of |q̈| over one step from a cell (centre qc, half width h/2,
/// velocity box [vlo, vhi]) (file comment): the declared limits, or where one is missing the torque
/// bound over the step's swept region |q − qc| ≤ h/2 + |q̇|Δt + ½aΔt², ‖q̇‖ ≤ ‖|q̇| + aΔt‖, found
/// as a fixed point (a guess a, the bound over the region a spans, accepted when it is ≤ a).
bool cell_acceleration(const TorqueAccelerationModel* model, double h, const double* vlo, const double* vhi,
                       const Eigen::VectorXd& declared, double dt, Eigen::VectorXd& a) {
  if (!model) {
    a = declared;
    return true;
  }
  const int n = static_cast<int>(declared.size());
  Eigen::VectorXd v(n);
  for (int d = 0; d < n; ++d) v[d] = std::max(std::abs(vlo[d]), std::abs(vhi[d]));
  Eigen::VectorXd guess = Eigen::VectorXd::Zero(n);
  for (int it = 0; it < 12; ++it) {
    const Eigen::VectorXd radius = (0.5 * h + 1e-9 * h + (v * dt).array() + (0.5 * dt * dt) * guess.array()).matrix();
    const Eigen::VectorXd speed = (v + guess * dt) * (1 + 1e-9);
    const AccelerationBound b = torque_acceleration_bound(*model, radius, speed);
    if (!b.why_not.empty()) return false;
    const Eigen::VectorXd bound = b.a.cwiseMin(declared);
    if (it > 0 && (bound.array() <= guess.array()).all()) {
      a = bound;
      return true;
    }
    guess = (bound * 1.25).cwiseMin(declared);
  }
  return false;
}

/// One dimension's step (file comment): cell width h, time step dt, |q̈| ≤ a, |q̇| ≤ v_limit, and
/// the rounding widths of q and q̇.
struct OneStep {
  double h, dt, a, v_limit, eps_q, eps_v;
  double q_lo, q_hi;  ///< the dimension's position limits relative to q_rest (±∞ where none)
};

/// The target cells and velocity boxes, in one dimension, of source cell X with velocities
/// [vlo, vhi] after one step (file comment, "Step"); false if a target lies outside the
/// ±half_range cells the keys can hold.
bool images_of(const OneStep& o, int X, double vlo, double vhi, long long half_range, std::vector<Image>& images) {
  const double drift = 0.5 * o.a * o.dt * o.dt;
  const double q_lo = X * o.h + vlo * o.dt - drift - o.eps_q, q_hi = (X + 1) * o.h + vhi * o.dt + drift + o.eps_q;
  images.clear();
  const double first = std::floor(q_lo / o.h), last = std::floor(q_hi / o.h);
  if (first <= static_cast<double>(-half_range) || last >= static_cast<double>(half_range - 1)) return false;
  for (int c = static_cast<int>(first); c <= static_cast<int>(last); ++c) {
    if ((c + 1) * o.h < o.q_lo - o.eps_q || c * o.h > o.q_hi + o.eps_q) continue;  // wholly outside the position limits
    const double v0 = std::max(vlo, ((c - X - 1) * o.h - drift) / o.dt - o.eps_v);
    const double v1 = std::min(vhi, ((c - X + 1) * o.h + drift) / o.dt + o.eps_v);
    if (v0 > v1) continue;
    const double w0 = std::max(v0 - o.a * o.dt, -o.v_limit), w1 = std::min(v1 + o.a * o.dt, o.v_limit);
    if (w0 > w1) continue;
    images.push_back({c, w0, w1});
  }
  return true;
}

/// The set at one step (file comment, "The set"): per live q-cell its indices X and its velocity
/// box, N values each in lo and hi, and the cells by key.
struct PhaseCells {
  std::vector<std::vector<int>> X;
  std::vector<double> lo, hi;
  std::unordered_map<unsigned long long, size_t> where;
  void clear() { X.clear(), lo.clear(), hi.clear(), where.clear(); }
};

/// The fixed description of one run: the robot, the grid and the limits (per-query data of
/// phase_reach_rest, built once by make_phase_grid).
struct PhaseGrid {
  const Scene* scene = nullptr;
  int robot_index = -1;
  const RobotModel* robot = nullptr;
  Eigen::VectorXd q;  // the rest configuration, the corner of cell 0
  size_t N = 0;
  int bits = 0;                 // a cell's key: its indices X_d + 2^(bits−1) packed into 63 bits
  long long half_range = 0;
  double h = 0, dt = 0, eps_q = 0, eps_v = 0;
  Eigen::VectorXd declared;     // the declared acceleration limits (∞ where torque decides)
  bool torque = false;          // some dimension has no acceleration limit
  std::vector<double> vlimit;   // the speed limits
  std::vector<double> q_lo, q_hi;  // the position limits relative to q (±∞ where none)
  blocked::LinkBoxes boxes;     // the link boxes and their edges (with_edges)

  unsigned long long key_of(const std::vector<int>& X) const {
    unsigned long long key = 0;
    for (size_t d = 0; d < N; ++d) key = (key << bits) | static_cast<unsigned long long>(X[d] + half_range);
    return key;
  }
  void centre(const std::vector<int>& X, Eigen::VectorXd& qc) const {
    for (size_t d = 0; d < N; ++d) qc[static_cast<Eigen::Index>(d)] = q[static_cast<Eigen::Index>(d)] + (X[d] + 0.5) * h;
  }
};

/// The grid of a run, or in why_not why the method does not apply to this robot.
PhaseGrid make_phase_grid(const Scene& scene, int robot_index, const Eigen::VectorXd& q, const PhaseReachOptions& options,
                          std::string& why_not) {
  PhaseGrid g;
  g.scene = &scene, g.robot_index = robot_index, g.q = q;
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  g.robot = &robot;
  const int n = robot.num_dofs();
  g.N = static_cast<size_t>(n);
  g.h = options.cell_width, g.dt = options.dt;
  if (robot.planar_base) {  // its dimensions need not be joints the link margins account for
    why_not = "a planar base";
    return g;
  }
  g.bits = n > 0 ? 63 / n : 0;
  if (g.bits < 8) {
    why_not = "more than 7 dimensions";
    return g;
  }
  g.half_range = 1LL << (g.bits - 1);
  g.declared.resize(n);
  for (int d = 0; d < n; ++d) {
    g.declared[d] = robot.dofs[g.N > 0 ? static_cast<size_t>(d) : 0].max_acceleration;
    g.torque = g.torque || !std::isfinite(g.declared[d]);
  }
  if (g.torque) {
    const AccelerationBound b = torque_acceleration_bound(scene, robot_index, q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    if (!b.why_not.empty()) {
      why_not = "a dimension has no acceleration limit and there is no torque bound (" + b.why_not + ")";
      return g;
    }
  }
  g.boxes = with_edges(robot, 0.5 * g.h);
  if (g.boxes.boxes.empty()) {
    why_not = "the robot has no box shapes";
    return g;
  }
  g.vlimit.resize(g.N);
  for (size_t d = 0; d < g.N; ++d) g.vlimit[d] = robot.dofs[d].max_velocity;
  g.q_lo.resize(g.N), g.q_hi.resize(g.N);
  for (size_t d = 0; d < g.N; ++d) {
    g.q_lo[d] = robot.dofs[d].lower - q[static_cast<Eigen::Index>(d)];
    g.q_hi[d] = robot.dofs[d].upper - q[static_cast<Eigen::Index>(d)];
  }
  g.eps_q = 1e-9 * g.h, g.eps_v = 1e-9 * g.h / g.dt;
  return g;
}

/// The step (file comment, "Step"): every live cell's images into `next`, merged by their hull.
/// False, with out.stopped set, where the step cannot be made within the bounds.
bool step_images(const PhaseGrid& g, const PhaseCells& live, const PhaseReachOptions& options,
                 std::unordered_map<unsigned long long, TorqueAccelerationModel>& models, PhaseCells& next,
                 PhaseReachProof& out) {
  const size_t N = g.N;
  std::vector<std::vector<Image>> images(N);
  std::vector<size_t> pick(N);
  std::vector<int> target(N);
  Eigen::VectorXd qc(static_cast<Eigen::Index>(N)), a(static_cast<Eigen::Index>(N));
  for (size_t i = 0; i < live.X.size(); ++i) {
    const std::vector<int>& X = live.X[i];
    const TorqueAccelerationModel* model = nullptr;
    if (g.torque) {  // the centre's model, once per q-cell (it depends on q alone)
      auto [it, fresh] = models.try_emplace(g.key_of(X));
      if (fresh) {
        g.centre(X, qc);
        it->second = torque_acceleration_model(*g.scene, g.robot_index, qc);
      }
      model = &it->second;
    }
    if (!cell_acceleration(model, g.h, &live.lo[i * N], &live.hi[i * N], g.declared, g.dt, a)) {
      out.stopped = "no acceleration bound for a cell";
      return false;
    }
    out.acceleration = out.acceleration.cwiseMax(a);
    bool empty = false;
    for (size_t d = 0; d < N && !empty; ++d) {
      const OneStep one{g.h, g.dt, a[static_cast<Eigen::Index>(d)], g.vlimit[d], g.eps_q, g.eps_v, g.q_lo[d], g.q_hi[d]};
      if (!images_of(one, X[d], live.lo[i * N + d], live.hi[i * N + d], g.half_range, images[d])) {
        out.stopped = "left the grid";
        return false;
      }
      empty = images[d].empty();
    }
    if (empty) continue;
    // The product of the per-dimension lists (an odometer over pick).
    std::fill(pick.begin(), pick.end(), 0);
    for (;;) {
      for (size_t d = 0; d < N; ++d) target[d] = images[d][pick[d]].cell;
      const auto [it, fresh] = next.where.try_emplace(g.key_of(target), next.X.size());
      if (fresh) {
        next.X.push_back(target);
        for (size_t d = 0; d < N; ++d) next.lo.push_back(images[d][pick[d]].v_lo), next.hi.push_back(images[d][pick[d]].v_hi);
      } else {
        const size_t t = it->second;
        for (size_t d = 0; d < N; ++d) {
          next.lo[t * N + d] = std::min(next.lo[t * N + d], images[d][pick[d]].v_lo);
          next.hi[t * N + d] = std::max(next.hi[t * N + d], images[d][pick[d]].v_hi);
        }
      }
      if (++out.cell_updates > options.max_cell_updates) {
        out.stopped = "work limit";
        return false;
      }
      size_t d = 0;
      while (d < N && ++pick[d] == images[d].size()) pick[d++] = 0;
      if (d == N) break;
    }
  }
  if (static_cast<long long>(next.X.size()) > options.max_cells) {
    out.stopped = "cell limit";
    return false;
  }
  return true;
}

/// Removal (file comment): the cells of `next` not blocked at time t become `live`; `reach` gets
/// per dimension the largest |q − q_rest| of a kept cell.
void remove_blocked(const PhaseGrid& g, double t, const PhaseCells& next, KinematicsData& kin, PhaseCells& live,
                    Eigen::VectorXd& reach, PhaseReachProof& out) {
  const size_t N = g.N;
  std::vector<std::pair<int, blocked::PlacedBox>> obstacles;
  blocked::obstacle_boxes_at(*g.scene, t, obstacles);
  std::vector<std::array<blocked::Segment, 3>> segments;
  Eigen::VectorXd qc(static_cast<Eigen::Index>(N));
  live.clear();
  reach = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(N));
  for (size_t i = 0; i < next.X.size(); ++i) {
    g.centre(next.X[i], qc);
    forward_kinematics(*g.robot, qc, kin);
    segments.clear();
    blocked::box_segments(kin, g.boxes, segments);
    if (const auto pair = blocked::blocking_pair(*g.robot, g.boxes, segments.data(), obstacles)) {
      ++out.cells_blocked;
      out.link = pair->link, out.obstacle = pair->obstacle;
      continue;
    }
    live.X.push_back(next.X[i]);
    live.lo.insert(live.lo.end(), next.lo.begin() + static_cast<std::ptrdiff_t>(i * N),
                   next.lo.begin() + static_cast<std::ptrdiff_t>((i + 1) * N));
    live.hi.insert(live.hi.end(), next.hi.begin() + static_cast<std::ptrdiff_t>(i * N),
                   next.hi.begin() + static_cast<std::ptrdiff_t>((i + 1) * N));
    for (size_t d = 0; d < N; ++d)
      reach[static_cast<Eigen::Index>(d)] =
          std::max({reach[static_cast<Eigen::Index>(d)], std::abs(next.X[i][d] * g.h), std::abs((next.X[i][d] + 1) * g.h)});
  }
}

}  // namespace

PhaseReachProof phase_reach_rest(const Scene& scene, int robot_index, const Eigen::VectorXd& q, double t_rest, double t_other,
                                 RestEnd end, const PhaseReachOptions& options) {
  PhaseReachProof out;
  out.robot = robot_index;
  const double T = std::min(options.horizon, std::abs(t_other - t_rest));
  if (T < options.dt) {
    out.why_not = "the task is shorter than one time step";
    return out;
  }
  const PhaseGrid g = make_phase_grid(scene, robot_index, q, options, out.why_not);
  if (!out.why_not.empty()) return out;
  const Eigen::Index n = static_cast<Eigen::Index>(g.N);
  PhaseCells live, next;
  live.X.push_back(std::vector<int>(g.N, 0));
  live.lo.assign(g.N, 0), live.hi.assign(g.N, 0);
  const double sign = end == RestEnd::Start ? 1 : -1;
  KinematicsData kin = make_kinematics_data(*g.robot);
  out.reach = Eigen::VectorXd::Zero(n);
  out.acceleration = Eigen::VectorXd::Zero(n);
  std::unordered_map<unsigned long long, TorqueAccelerationModel> models;
  Eigen::VectorXd reach;
  for (int k = 0;; ++k) {
    const double t_next = static_cast<double>(k + 1) * g.dt;
    if (t_next > T + 1e-12) {
      out.stopped = "horizon";
      return out;
    }
    next.clear();
    if (!step_images(g, live, options, models, next, out)) return out;
    remove_blocked(g, t_rest + sign * t_next, next, kin, live, reach, out);
    out.steps = k + 1;
    out.cells_max = std::max(out.cells_max, static_cast<long long>(live.X.size()));
    if (live.X.empty()) {
      out.proven = true;
      out.t = t_rest + sign * t_next;
      return out;
    }
    out.reach = reach;
  }
}

}  // namespace tvplan
