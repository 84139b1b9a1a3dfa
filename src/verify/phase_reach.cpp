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
// Bounded: the live cells of a step (max_cells) and the cell updates (max_cell_updates) are
// counted; `stopped` says which bound ended it. Left out (they can only make the proof rarer): the joint
// position limits, self-collision, shapes that are not boxes, other robots, safety distances.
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
    const double v0 = std::max(vlo, ((c - X - 1) * o.h - drift) / o.dt - o.eps_v);
    const double v1 = std::min(vhi, ((c - X + 1) * o.h + drift) / o.dt + o.eps_v);
    if (v0 > v1) continue;
    const double w0 = std::max(v0 - o.a * o.dt, -o.v_limit), w1 = std::min(v1 + o.a * o.dt, o.v_limit);
    if (w0 > w1) continue;
    images.push_back({c, w0, w1});
  }
  return true;
}

}  // namespace

PhaseReachProof phase_reach_rest(const Scene& scene, int robot_index, const Eigen::VectorXd& q, double t_rest, double t_other,
                                 RestEnd end, const PhaseReachOptions& options) {
  PhaseReachProof out;
  out.robot = robot_index;
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  const int n = robot.num_dofs();
  const size_t N = static_cast<size_t>(n);
  const double h = options.cell_width, dt = options.dt;
  const double T = std::min(options.horizon, std::abs(t_other - t_rest));
  if (T < dt) {
    out.why_not = "the task is shorter than one time step";
    return out;
  }
  if (robot.planar_base) {  // its dimensions need not be joints the link margins account for
    out.why_not = "a planar base";
    return out;
  }
  // A cell's key: its indices X_d + 2^(bits−1) packed into 63 bits.
  const int bits = n > 0 ? 63 / n : 0;
  if (bits < 8) {
    out.why_not = "more than 7 dimensions";
    return out;
  }
  const long long half_range = 1LL << (bits - 1);
  Eigen::VectorXd declared(n);
  bool torque = false;
  for (int d = 0; d < n; ++d) {
    declared[d] = robot.dofs[N > 0 ? static_cast<size_t>(d) : 0].max_acceleration;
    torque = torque || !std::isfinite(declared[d]);
  }
  if (torque) {
    const AccelerationBound b = torque_acceleration_bound(scene, robot_index, q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    if (!b.why_not.empty()) {
      out.why_not = "a dimension has no acceleration limit and there is no torque bound (" + b.why_not + ")";
      return out;
    }
  }
  const blocked::LinkBoxes boxes = with_edges(robot, 0.5 * h);
  if (boxes.boxes.empty()) {
    out.why_not = "the robot has no box shapes";
    return out;
  }
  struct Cells {
    std::vector<std::vector<int>> X;
    std::vector<double> lo, hi;  // velocity boxes, N per cell
    std::unordered_map<unsigned long long, size_t> where;
    void clear() { X.clear(), lo.clear(), hi.clear(), where.clear(); }
  };
  Cells live, next;
  live.X.push_back(std::vector<int>(N, 0));
  live.lo.assign(N, 0), live.hi.assign(N, 0);
  std::vector<double> vlimit(N);
  for (size_t d = 0; d < N; ++d) vlimit[d] = robot.dofs[d].max_velocity;
  const double sign = end == RestEnd::Start ? 1 : -1;
  KinematicsData kin = make_kinematics_data(robot);
  std::vector<std::array<blocked::Segment, 3>> segments;
  std::vector<std::pair<int, blocked::PlacedBox>> obstacles;
  std::vector<std::vector<Image>> images(N);
  std::vector<size_t> pick(N);
  std::vector<int> target(N);
  Eigen::VectorXd qc(n), a(n);
  out.reach = Eigen::VectorXd::Zero(n);
  out.acceleration = Eigen::VectorXd::Zero(n);
  const double eps_q = 1e-9 * h, eps_v = 1e-9 * h / dt;
  auto key_of = [&](const std::vector<int>& X) {
    unsigned long long key = 0;
    for (size_t d = 0; d < N; ++d) key = (key << bits) | static_cast<unsigned long long>(X[d] + half_range);
    return key;
  };
  std::unordered_map<unsigned long long, TorqueAccelerationModel> models;
  auto centre = [&](const std::vector<int>& X) {
    for (size_t d = 0; d < N; ++d) qc[static_cast<Eigen::Index>(d)] = q[static_cast<Eigen::Index>(d)] + (X[d] + 0.5) * h;
  };
  for (int k = 0;; ++k) {
    const double t_next = static_cast<double>(k + 1) * dt;
    if (t_next > T + 1e-12) {
      out.stopped = "horizon";
      return out;
    }
    next.clear();
    // The step (file comment): every live cell's images, merged by their hull.
    for (size_t i = 0; i < live.X.size(); ++i) {
      const std::vector<int>& X = live.X[i];
      const TorqueAccelerationModel* model = nullptr;
      if (torque) {  // the centre's model, once per q-cell (it depends on q alone)
        auto [it, fresh] = models.try_emplace(key_of(X));
        if (fresh) {
          centre(X);
          it->second = torque_acceleration_model(scene, robot_index, qc);
        }
        model = &it->second;
      }
      if (!cell_acceleration(model, h, &live.lo[i * N], &live.hi[i * N], declared, dt, a)) {
        out.stopped = "no acceleration bound for a cell";
        return out;
      }
      out.acceleration = out.acceleration.cwiseMax(a);
      bool empty = false;
      for (size_t d = 0; d < N && !empty; ++d) {
        const OneStep one{h, dt, a[static_cast<Eigen::Index>(d)], vlimit[d], eps_q, eps_v};
        if (!images_of(one, X[d], live.lo[i * N + d], live.hi[i * N + d], half_range, images[d])) {
          out.stopped = "left the grid";
          return out;
        }
        empty = images[d].empty();
      }
      if (empty) continue;
      // The product of the per-dimension lists (an odometer over pick).
      std::fill(pick.begin(), pick.end(), 0);
      for (;;) {
        for (size_t d = 0; d < N; ++d) target[d] = images[d][pick[d]].cell;
        const auto [it, fresh] = next.where.try_emplace(key_of(target), next.X.size());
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
          return out;
        }
        size_t d = 0;
        while (d < N && ++pick[d] == images[d].size()) pick[d++] = 0;
        if (d == N) break;
      }
    }
    if (static_cast<long long>(next.X.size()) > options.max_cells) {
      out.stopped = "cell limit";
      return out;
    }
    // Removal (file comment): cells every configuration of which collides at t_{k+1}.
    const double t = t_rest + sign * t_next;
    blocked::obstacle_boxes_at(scene, t, obstacles);
    live.clear();
    Eigen::VectorXd reach = Eigen::VectorXd::Zero(n);
    for (size_t i = 0; i < next.X.size(); ++i) {
      centre(next.X[i]);
      forward_kinematics(robot, qc, kin);
      segments.clear();
      blocked::box_segments(kin, boxes, segments);
      if (const auto pair = blocked::blocking_pair(robot, boxes, segments.data(), obstacles)) {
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
            std::max({reach[static_cast<Eigen::Index>(d)], std::abs(next.X[i][d] * h), std::abs((next.X[i][d] + 1) * h)});
    }
    out.steps = k + 1;
    out.cells_max = std::max(out.cells_max, static_cast<long long>(live.X.size()));
    if (live.X.empty()) {
      out.proven = true;
      out.t = t;
      return out;
    }
    out.reach = reach;
  }
}

}  // namespace tvplan
