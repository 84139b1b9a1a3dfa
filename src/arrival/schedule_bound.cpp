#include "arrival/schedule_bound.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "verify/blocked_cell.h"
#include "kinematics/kinematics.h"

namespace tvplan {

namespace {

/// The grid over the configuration space: per dimension the cell count, width and stride.
struct Grid {
  double dt = 0;  ///< [s] the time step Δt: a cell is as wide as the speed limit allows in one step
  std::vector<int> n;
  std::vector<double> lower, width;
  std::vector<long long> stride;
  long long size = 1;
  Eigen::VectorXd centre(long long cell) const {
    Eigen::VectorXd q(static_cast<Eigen::Index>(n.size()));
    for (size_t d = 0; d < n.size(); ++d) q[static_cast<Eigen::Index>(d)] = lower[d] + (static_cast<double>((cell / stride[d]) % n[d]) + 0.5) * width[d];
    return q;
  }
  /// The cells whose closed interval contains x in dimension d (one, or two on a boundary).
  std::vector<int> cells_of(size_t d, double x) const {
    const double g = (x - lower[d]) / width[d];
    const int i = std::clamp(static_cast<int>(std::floor(g)), 0, n[d] - 1);
    std::vector<int> out{i};
    if (g == std::floor(g) && i > 0) out.push_back(i - 1);
    return out;
  }
};

/// Grows `set` by one cell along every dimension (a box of 3^dofs cells about each).
void grow(const Grid& g, std::vector<char>& set, std::vector<char>& scratch) {
  for (size_t d = 0; d < g.n.size(); ++d) {
    scratch = set;
    for (long long c = 0; c < g.size; ++c) {
      if (!scratch[static_cast<size_t>(c)]) continue;
      const int i = static_cast<int>((c / g.stride[d]) % g.n[d]);
      if (i > 0) set[static_cast<size_t>(c - g.stride[d])] = 1;
      if (i + 1 < g.n[d]) set[static_cast<size_t>(c + g.stride[d])] = 1;
    }
  }
}

/// Whether `set` contains a cell whose closed box contains q.
bool contains(const Grid& g, const std::vector<char>& set, const Eigen::VectorXd& q) {
  std::vector<long long> cells{0};
  for (size_t d = 0; d < g.n.size(); ++d) {
    std::vector<long long> next;
    for (long long c : cells)
      for (int i : g.cells_of(d, q[static_cast<Eigen::Index>(d)])) next.push_back(c + i * g.stride[d]);
    cells = std::move(next);
  }
  return std::any_of(cells.begin(), cells.end(), [&](long long c) { return set[static_cast<size_t>(c)] != 0; });
}


/// The grid of Δt from the dimension that needs the most cells of width v_d·Δt; `why_not` set
/// (and the grid empty) if a dimension has no finite limits or speed limit.
Grid make_grid(const RobotModel& robot, int cells_per_dof, std::string& why_not) {
  Grid g;
  for (const Dof& d : robot.dofs) {
    if (!std::isfinite(d.lower) || !std::isfinite(d.upper) || !std::isfinite(d.max_velocity) || d.max_velocity <= 0) {
      why_not = "dimension " + d.name + " has no finite limits or speed limit";
      return g;
    }
    g.dt = std::max(g.dt, (d.upper - d.lower) / (d.max_velocity * cells_per_dof));
  }
  for (const Dof& d : robot.dofs) {
    g.lower.push_back(d.lower);
    g.width.push_back(d.max_velocity * g.dt);
    g.n.push_back(std::max(1, static_cast<int>(std::ceil((d.upper - d.lower) / g.width.back() - 1e-9))));
    g.stride.push_back(g.size);
    g.size *= g.n.back();
  }
  return g;
}

/// Each cell's box segments at its centre: per (cell, box) the box's centre and three half axes.
std::vector<std::array<blocked::Segment, 3>> cell_segments(const RobotModel& robot, const Grid& g, const blocked::LinkBoxes& boxes) {
  std::vector<std::array<blocked::Segment, 3>> segments;
  segments.reserve(static_cast<size_t>(g.size) * boxes.boxes.size());
  KinematicsData kin = make_kinematics_data(robot);
  for (long long c = 0; c < g.size; ++c) {
    forward_kinematics(robot, g.centre(c), kin);
    blocked::box_segments(kin, boxes, segments);
  }
  return segments;
}

}  // namespace

ScheduleBound schedule_lower_bound(const Scene& scene, int robot_index, const Eigen::VectorXd& q_start, double t_start,
                                   const Eigen::VectorXd& q_goal, double t_until, const ScheduleBoundOptions& options) {
  ScheduleBound out;
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  const int dofs = robot.num_dofs();
  if (dofs > options.max_dofs) {
    out.why_not = std::to_string(dofs) + " configuration dimensions (at most " + std::to_string(options.max_dofs) + ")";
    return out;
  }
  const Grid g = make_grid(robot, options.cells_per_dof, out.why_not);
  if (!out.why_not.empty()) return out;
  const double dt = g.dt;
  Eigen::VectorXd half(dofs);
  for (int k = 0; k < dofs; ++k) half[k] = 0.5 * g.width[static_cast<size_t>(k)];
  out.dt = dt, out.cells = g.size;

  const blocked::LinkBoxes boxes = blocked::link_boxes(robot, half);
  const std::vector<std::array<blocked::Segment, 3>> segments = cell_segments(robot, g, boxes);
  std::vector<std::pair<int, blocked::PlacedBox>> obstacle_boxes;  // (obstacle, box) at the step's time
  // Whether every configuration of cell c collides with an obstacle box (the header's proof).
  auto is_blocked = [&](long long c) {
    return blocked::blocking_pair(robot, boxes, &segments[static_cast<size_t>(c) * boxes.boxes.size()], obstacle_boxes).has_value();
  };

  std::vector<char> reach(static_cast<size_t>(g.size), 0), scratch;
  {
    long long start = 0;
    for (size_t d = 0; d < g.n.size(); ++d) start += g.cells_of(d, q_start[static_cast<Eigen::Index>(d)]).front() * g.stride[d];
    reach[static_cast<size_t>(start)] = 1;
  }
  for (long long k = 0;; ++k) {
    const double t = t_start + static_cast<double>(k) * dt;
    if (t >= t_until || k >= options.max_steps || options.termination()) {
      out.t_arrival = std::min(t, t_until);
      break;
    }
    std::vector<char> grown = reach;
    grow(g, grown, scratch);
    if (contains(g, grown, q_goal)) {
      out.t_arrival = t;
      break;
    }
    // R_{k+1}: grown minus the cells blocked at t + Δt.
    blocked::obstacle_boxes_at(scene, t + dt, obstacle_boxes);
    for (long long c = 0; c < g.size; ++c) {
      if (!grown[static_cast<size_t>(c)]) continue;
      ++out.blocked_tests;
      if (is_blocked(c)) grown[static_cast<size_t>(c)] = 0;
    }
    reach = std::move(grown);
    out.steps = k + 1;
  }
  out.computed = true;
  return out;
}

}  // namespace tvplan
