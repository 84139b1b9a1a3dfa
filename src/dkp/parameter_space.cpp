// The parameter space E(T) and its quadtree (seed 002, III-A to III-F).
#include <algorithm>
#include <array>
#include <cmath>

#include "dkp/detail/parameter_space.h"

namespace tvplan::dkp_detail {

namespace {
constexpr double kRelative = 1e-12;  // bounds hold to rounding: |a| ≤ A(1 + 1e-12)

double rect_distance(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Eigen::Vector2d& x) {
  return (x.cwiseMax(lo).cwiseMin(hi) - x).norm();
}
double rect_farthest(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Eigen::Vector2d& x) {
  const Eigen::Vector2d d = (lo - x).cwiseAbs().cwiseMax((hi - x).cwiseAbs());
  return d.norm();
}
std::array<Eigen::Vector2d, 4> corners(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())};
}

/// Per axis: p0 + v0·τ + a·τ²/2 within [lower, upper] for all τ ∈ [0, T] (its extremes: the
/// ends and the vertex of the parabola).
bool within_limits(const Constraints& c, double T, const Eigen::Vector2d& a) {
  const QuadraticPiece piece{c.state.t0, T, c.state.p0, c.state.v0, a};
  for (int i = 0; i < 2; ++i) {
    const auto [lo, hi] = piece.extent(i);
    if (lo < c.lower[i] - 1e-12 || hi > c.upper[i] + 1e-12) return false;
  }
  return true;
}
}  // namespace

Constraints make_constraints(const PlanarWorld& world, const NodeState& state, double t_max,
                             const DkpParameters& parameters, std::vector<VirtualObstacle> virtual_obstacles,
                             double max_acceleration) {
  Constraints c;
  c.state = state;
  c.step = parameters.step;
  c.A = max_acceleration >= 0 ? max_acceleration : world.robot.max_acceleration, c.S = world.robot.max_speed;
  c.R = world.robot.radius + parameters.clearance;
  c.lower = world.lower, c.upper = world.upper;
  c.virtual_obstacles = std::move(virtual_obstacles);
  // The instants k·step and every duration (so that E(T) is tested at its end τ = T).
  for (int k = 1; k * parameters.step < t_max - 1e-9; ++k) c.tau.push_back(k * parameters.step);
  for (double T : parameters.durations)
    if (T <= t_max + 1e-12) c.tau.push_back(T);
  std::sort(c.tau.begin(), c.tau.end());
  c.tau.erase(std::unique(c.tau.begin(), c.tau.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
              c.tau.end());
  c.polygons.resize(c.tau.size());
  ShapeAt at;
  for (size_t k = 0; k < c.tau.size(); ++k) {
    const double tau = c.tau[k];
    const Eigen::Vector2d centre = state.p0 + state.v0 * tau;
    const double rho = 0.5 * c.A * tau * tau + c.R, rho_speed = c.S * tau + c.R;
    auto far = [&](const Eigen::Vector2d& o, double reach) {
      return (o - centre).norm() > rho + reach || (o - state.p0).norm() > rho_speed + reach;
    };
    for (const PlanarShape& s : world.shapes) {
      if (!s.fixed.vertices.empty()) {
        const Eigen::Vector2d o = world.to_planar(world.obstacles[static_cast<size_t>(s.obstacle)]->motion->pose(0) * s.centre_O);
        if (!far(o, s.reach)) c.polygons[k].push_back(&s.fixed);
        continue;
      }
      // Culled by its centre before the polygon is made (the same test as after it: the
      // polygon's hull is the costly part, issue 15's teams of moving bodies).
      const Pose X_WO = world.obstacles[static_cast<size_t>(s.obstacle)]->motion->pose(state.t0 + tau);
      if (far(world.to_planar(X_WO * s.centre_O), s.reach)) continue;
      shape_at(world, s, X_WO, at);
      if (!at.meets) continue;
      c.storage.push_back(at.polygon);
      c.polygons[k].push_back(&c.storage.back());
    }
  }
  return c;
}

bool admissible(const Constraints& c, double T, const Eigen::Vector2d& a) {
  ++c.point_tests;
  if (a.norm() > c.A * (1 + kRelative)) return false;
  if ((c.state.v0 + a * T).norm() > c.S * (1 + kRelative)) return false;  // |v| convex in τ: its end bounds it
  if (!within_limits(c, T, a)) return false;
  for (size_t k = 0; k < c.tau.size() && c.tau[k] <= T + 1e-9; ++k) {
    const double tau = c.tau[k];
    const Eigen::Vector2d x = c.state.p0 + c.state.v0 * tau + 0.5 * a * tau * tau;
    for (const Polygon* p : c.polygons[k])
      if (!clear_of(*p, x, c.R)) return false;
    for (const VirtualObstacle& v : c.virtual_obstacles)
      if ((x - v.centre).norm() < v.radius) return false;
  }
  return true;
}

CellClass classify(const Constraints& c, double T, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  bool partial = false;
  // Disks that must contain a: the acceleration bound and the speed bound at τ = T.
  const std::array<std::pair<Eigen::Vector2d, double>, 2> disks{
      {{Eigen::Vector2d::Zero(), c.A * (1 + kRelative)}, {-c.state.v0 / T, c.S * (1 + kRelative) / T}}};
  for (const auto& [centre, radius] : disks) {
    if (rect_distance(lo, hi, centre) > radius) return CellClass::Outside;
    if (rect_farthest(lo, hi, centre) > radius) partial = true;
  }
  const auto cs = corners(lo, hi);
  // The position limits are an intersection of half-planes in a (one per τ): convex, so the
  // corners decide "inside"; "outside" is left to the point tests.
  if (!partial)
    for (const auto& q : cs)
      if (!within_limits(c, T, q)) {
        partial = true;
        break;
      }
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  for (size_t k = 0; k < c.tau.size() && c.tau[k] <= T + 1e-9; ++k) {
    const double tau = c.tau[k], s = 0.5 * tau * tau;
    const Eigen::Vector2d base = c.state.p0 + c.state.v0 * tau;
    const Eigen::Vector2d x = base + s * mid;
    const double half_diagonal = s * 0.5 * (hi - lo).norm();
    // The positions of the cell's accelerations at τ form the square base + s·[lo, hi]: clear
    // of a grown convex set if its centre is by half its diagonal, inside it if its corners are.
    auto corners_inside = [&](auto distance_below) {
      for (const auto& q : cs)
        if (!distance_below(base + s * q)) return false;
      return true;
    };
    for (const Polygon* p : c.polygons[k]) {
      if (clear_of(*p, x, c.R + half_diagonal)) continue;
      if (corners_inside([&](const Eigen::Vector2d& y) { return !clear_of(*p, y, c.R); })) return CellClass::Outside;
      partial = true;
    }
    for (const VirtualObstacle& v : c.virtual_obstacles) {
      if ((x - v.centre).norm() >= v.radius + half_diagonal) continue;
      if (corners_inside([&](const Eigen::Vector2d& y) { return (y - v.centre).norm() < v.radius; })) return CellClass::Outside;
      partial = true;
    }
  }
  return partial ? CellClass::Partial : CellClass::Inside;
}

namespace {
struct Search {
  const Constraints& c;
  double T;
  Eigen::Vector2d target;
  int depth;
  std::optional<Eigen::Vector2d> best;
  double best_distance = kInfinity;

  void offer(const Eigen::Vector2d& a, bool known_admissible) {
    const double d = (a - target).norm();
    if (d < best_distance && (known_admissible || admissible(c, T, a))) best = a, best_distance = d;
  }
  void visit(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int level) {
    if (rect_distance(lo, hi, target) >= best_distance) return;
    switch (classify(c, T, lo, hi)) {
      case CellClass::Outside: return;
      case CellClass::Inside: offer(target.cwiseMax(lo).cwiseMin(hi), true); return;
      case CellClass::Partial: break;
    }
    const Eigen::Vector2d mid = 0.5 * (lo + hi);
    if (level >= depth) {  // the remarkable points of the cell (III-E): centre and corners
      offer(mid, false);
      for (const auto& q : corners(lo, hi)) offer(q, false);
      return;
    }
    std::array<std::pair<Eigen::Vector2d, Eigen::Vector2d>, 4> children{
        {{lo, mid}, {Eigen::Vector2d(mid.x(), lo.y()), Eigen::Vector2d(hi.x(), mid.y())}, {mid, hi},
         {Eigen::Vector2d(lo.x(), mid.y()), Eigen::Vector2d(mid.x(), hi.y())}}};
    std::stable_sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return rect_distance(a.first, a.second, target) < rect_distance(b.first, b.second, target);
    });
    for (const auto& [l, h] : children) visit(l, h, level + 1);
  }
};
}  // namespace

std::optional<Eigen::Vector2d> nearest_admissible(const Constraints& c, double T, const Eigen::Vector2d& target,
                                                  int depth) {
  Search s{c, T, target, depth, std::nullopt, kInfinity};
  s.offer(target, false);
  if (s.best_distance == 0) return s.best;
  s.visit(Eigen::Vector2d(-c.A, -c.A), Eigen::Vector2d(c.A, c.A), 0);
  return s.best;
}

}  // namespace tvplan::dkp_detail
