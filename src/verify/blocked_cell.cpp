#include "verify/blocked_cell.h"

#include <algorithm>
#include <cmath>

namespace tvplan::blocked {

namespace {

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

}  // namespace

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

void box_segments(const KinematicsData& kin, const LinkBoxes& boxes, std::vector<std::array<Segment, 3>>& out) {
  for (const auto& [link, half] : boxes.boxes) {
    const Pose X = kin.X_WL[static_cast<size_t>(link)] * half;
    std::array<Segment, 3> axes;
    for (int a = 0; a < 3; ++a) axes[static_cast<size_t>(a)] = {X.translation(), X.linear().col(a)};
    out.push_back(axes);
  }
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

std::optional<BlockingPair> blocking_pair(const RobotModel& robot, const LinkBoxes& boxes, const std::array<Segment, 3>* segments,
                                          const std::vector<std::pair<int, PlacedBox>>& obstacles) {
  const auto& ex = robot.obstacle_collision_excluded;
  for (size_t b = 0; b < boxes.boxes.size(); ++b) {
    const int link = boxes.boxes[b].first;
    const double m = boxes.margin[static_cast<size_t>(link)];
    if (!std::isfinite(m)) continue;
    for (const auto& [o, box] : obstacles) {
      if (std::find(ex.begin(), ex.end(), std::make_pair(link, o)) != ex.end()) continue;
      for (const Segment& s : segments[b])
        if (crosses(s, box, m)) return BlockingPair{link, o};
    }
  }
  return std::nullopt;
}

}  // namespace tvplan::blocked
