#include "arrival/schedule_bound.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "kinematics/kinematics.h"

namespace tvplan {

namespace {

/// A segment c + s·u, s ∈ [−1, 1], in the world [m].
struct Segment {
  Eigen::Vector3d c, u;
};

/// An obstacle box at one time: centre, axes (columns of R) and half extents [m].
struct PlacedBox {
  Eigen::Matrix3d R;
  Eigen::Vector3d c, e;
};

/// The robot's box shapes as link frame boxes, and per link the displacement bound m_l [m] for a
/// move from a cell's centre to any configuration of the cell (kInfinity: the link is left out).
struct LinkBoxes {
  std::vector<std::pair<int, Pose>> boxes;  ///< (link, X_LS · half-extent scale): the box's three half axes as columns
  std::vector<double> margin;               ///< per link
};

double corner_radius(const Shape& s) {
  double r = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
    r = std::max(r, (s.X_FS * corner.cwiseProduct(s.box_size)).norm());
  }
  return r;
}

/// Σ over the joints from the base to link l of |a_j|·h_{d(j)}·r_j (revolute; r_j bounds the
/// distance of the link's box points from the joint origin, a point of its axis: the box radius
/// plus the fixed offsets of the joints between, plus the prismatic travel) or |a_j|·h_{d(j)}
/// (prismatic). Moving one dimension after another, each joint moves a point by at most that much
/// (a chord is shorter than its arc). kInfinity when a prismatic joint on the way has no finite limits.
double link_margin(const RobotModel& robot, int l, double radius, const Eigen::VectorXd& half_width) {
  double dist = radius, margin = 0;
  for (int link = l; robot.links[static_cast<size_t>(link)].parent_joint >= 0;) {
    const Joint& j = robot.joints[static_cast<size_t>(robot.links[static_cast<size_t>(link)].parent_joint)];
    const double h = std::abs(j.dep_a) * half_width[j.dof];
    switch (j.type) {
      case JointType::Revolute:
        margin += h * dist;
        dist += j.X_PJ.translation().norm();
        break;
      case JointType::Prismatic: {
        const double travel = std::max(std::abs(j.lower), std::abs(j.upper));
        if (!std::isfinite(travel)) return kInfinity;
        margin += h;
        dist += j.X_PJ.translation().norm() + travel;
        break;
      }
    }
    link = j.parent_link;
  }
  return margin;
}

LinkBoxes link_boxes(const RobotModel& robot, const Eigen::VectorXd& half_width) {
  LinkBoxes out;
  out.margin.assign(static_cast<size_t>(robot.num_links()), kInfinity);
  for (int l = 0; l < robot.num_links(); ++l) {
    double radius = 0;
    for (const Shape& s : robot.links[static_cast<size_t>(l)].shapes) {
      if (s.kind != Shape::Kind::Box) continue;
      Pose half = s.X_FS;
      half.linear() = s.X_FS.linear() * (0.5 * s.box_size).asDiagonal();
      out.boxes.push_back({l, half});
      radius = std::max(radius, corner_radius(s));
    }
    out.margin[static_cast<size_t>(l)] = link_margin(robot, l, radius, half_width);
  }
  return out;
}

/// Whether every curve within `m` of the segment (each point moved by at most m, continuously)
/// meets the box: for some axis a of the box, on the part of the segment at least m inside the
/// two other pairs of faces, x_a takes a value ≤ e_a − m and a value ≥ −e_a + m (the file
/// comment's intermediate-value argument). The comparisons are strict by 1e-12 m of rounding.
bool crosses(const Segment& s, const PlacedBox& b, double m) {
  const Eigen::Vector3d p = b.R.transpose() * (s.c - b.c), d = b.R.transpose() * s.u;
  constexpr double kRound = 1e-12;
  for (int a = 0; a < 3; ++a) {
    double s0 = -1, s1 = 1;
    for (int k = 0; k < 3 && s0 <= s1; ++k) {
      if (k == a) continue;
      const double limit = b.e[k] - m - kRound;  // |p_k + s·d_k| ≤ limit
      if (limit < 0) s0 = 1, s1 = -1;
      else if (d[k] == 0) {
        if (std::abs(p[k]) > limit) s0 = 1, s1 = -1;
      } else {
        double lo = (-limit - p[k]) / d[k], hi = (limit - p[k]) / d[k];
        if (lo > hi) std::swap(lo, hi);
        s0 = std::max(s0, lo), s1 = std::min(s1, hi);
      }
    }
    if (s0 > s1) continue;
    const double x0 = p[a] + s0 * d[a], x1 = p[a] + s1 * d[a];
    if (std::min(x0, x1) < b.e[a] - m - kRound && std::max(x0, x1) > -b.e[a] + m + kRound) return true;
  }
  return false;
}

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
std::vector<std::array<Segment, 3>> cell_segments(const RobotModel& robot, const Grid& g, const LinkBoxes& boxes) {
  std::vector<std::array<Segment, 3>> segments(static_cast<size_t>(g.size) * boxes.boxes.size());
  KinematicsData kin = make_kinematics_data(robot);
  for (long long c = 0; c < g.size; ++c) {
    forward_kinematics(robot, g.centre(c), kin);
    for (size_t b = 0; b < boxes.boxes.size(); ++b) {
      const Pose X = kin.X_WL[static_cast<size_t>(boxes.boxes[b].first)] * boxes.boxes[b].second;
      for (int a = 0; a < 3; ++a) segments[static_cast<size_t>(c) * boxes.boxes.size() + b][static_cast<size_t>(a)] = {X.translation(), X.linear().col(a)};
    }
  }
  return segments;
}

/// The obstacles' box shapes placed at time t, each with its obstacle's index.
void obstacle_boxes_at(const Scene& scene, double t, std::vector<std::pair<int, PlacedBox>>& out) {
  out.clear();
  for (size_t o = 0; o < scene.obstacles.size(); ++o) {
    const Pose X_WO = scene.obstacles[o].motion->pose(t);
    for (const Shape& s : scene.obstacles[o].shapes) {
      if (s.kind != Shape::Kind::Box) continue;
      const Pose X = X_WO * s.X_FS;
      out.push_back({static_cast<int>(o), {X.linear(), X.translation(), 0.5 * s.box_size}});
    }
  }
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

  const LinkBoxes boxes = link_boxes(robot, half);
  const std::vector<std::array<Segment, 3>> segments = cell_segments(robot, g, boxes);
  auto excluded = [&](int link, int obstacle) {
    const auto& ex = robot.obstacle_collision_excluded;
    return std::find(ex.begin(), ex.end(), std::make_pair(link, obstacle)) != ex.end();
  };
  std::vector<std::pair<int, PlacedBox>> obstacle_boxes;  // (obstacle, box) at the step's time
  // Whether every configuration of cell c collides with an obstacle box (the header's proof).
  auto blocked = [&](long long c) {
    for (size_t b = 0; b < boxes.boxes.size(); ++b) {
      const int link = boxes.boxes[b].first;
      const double m = boxes.margin[static_cast<size_t>(link)];
      if (!std::isfinite(m)) continue;
      for (const auto& [o, box] : obstacle_boxes) {
        if (excluded(link, o)) continue;
        for (const Segment& s : segments[static_cast<size_t>(c) * boxes.boxes.size() + b])
          if (crosses(s, box, m)) return true;
      }
    }
    return false;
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
    obstacle_boxes_at(scene, t + dt, obstacle_boxes);
    for (long long c = 0; c < g.size; ++c) {
      if (!grown[static_cast<size_t>(c)]) continue;
      ++out.blocked_tests;
      if (blocked(c)) grown[static_cast<size_t>(c)] = 0;
    }
    reach = std::move(grown);
    out.steps = k + 1;
  }
  out.computed = true;
  return out;
}

}  // namespace tvplan
