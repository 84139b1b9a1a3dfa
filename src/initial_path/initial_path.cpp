// The static-path warm start (initial_path.h): A* on a grid over the two joint limits, shortcuts,
// corner points and timing along the path.
#include "initial_path/initial_path.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <queue>

#include "initial_path/internal.h"

namespace tvplan {

const char* to_string(InitialTrajectory initial) {
  switch (initial) {
    case InitialTrajectory::Straight: return "straight";
    case InitialTrajectory::StaticPath: return "static-path";
    case InitialTrajectory::SpaceTimePath: return "space-time-path";
  }
  return "?";
}

bool parse_initial_trajectory(const std::string& name, InitialTrajectory& out) {
  for (InitialTrajectory i : {InitialTrajectory::Straight, InitialTrajectory::StaticPath,
                              InitialTrajectory::SpaceTimePath})
    if (name == to_string(i)) return out = i, true;
  return false;
}

namespace initial_path_detail {

/// The grid over the two dimensions' limits and the half-cell step of the shortcut; false if a
/// range is not finite and positive.
bool make_grid(const RobotModel& model, const PlannerParameters& parameters, Grid& g, Eigen::VectorXd& step,
               int max_cells) {
  step.resize(2);
  for (int j = 0; j < 2; ++j) {
    const Dof& dof = model.dofs[j];
    const double range = dof.upper - dof.lower;
    if (!std::isfinite(range) || range <= 0) return false;
    // Prismatic: the precision p, the distance the rating counts as touching; revolute: 1/200 of
    // the range (no length to compare with p). At most max_cells points.
    const bool prismatic = model.joints[static_cast<size_t>(dof.primary_joint)].type == JointType::Prismatic;
    g.h[j] = std::max(prismatic ? parameters.precision : range / 200, range / (max_cells - 1));
    g.lower[j] = dof.lower;
    g.n[j] = static_cast<int>(std::floor(range / g.h[j] + 1e-9)) + 1;
    step[j] = g.h[j] / 2;
  }
  return true;
}

std::vector<int> attached_grid_points(StaticWorld& world, const Grid& g, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& step, double d, const std::function<bool(int)>& is_free) {
  std::vector<std::pair<double, int>> near;
  const int i0 = static_cast<int>(std::floor((q[0] - g.lower[0]) / g.h[0]));
  const int j0 = static_cast<int>(std::floor((q[1] - g.lower[1]) / g.h[1]));
  for (int i = i0 - 1; i <= i0 + 2; ++i)
    for (int j = j0 - 1; j <= j0 + 2; ++j)
      if (i >= 0 && j >= 0 && i < g.n[0] && j < g.n[1]) near.push_back({(g.point(g.index(i, j)) - q).norm(), g.index(i, j)});
  std::sort(near.begin(), near.end());
  // An end closer than d to an obstacle (a start or goal the planner accepts: usable at its own
  // safety distance, which may be below p; e.g. a bench goal 0.02 m clear of a block's corner)
  // reaches no grid point by a segment free at d, and the warm start fell back to the straight
  // line through the walls. The segment from it is tested at the largest of d, d/2, …, d/16 (or 0)
  // at which the end itself is free; the grid points keep d. The planner proves everything.
  double d_end = d;
  while (d_end > d / 16 && !world.free(q, d_end)) d_end /= 2;
  if (!world.free(q, d_end)) d_end = 0;
  std::vector<int> out;
  for (const auto& [dist, c] : near)
    if (is_free(c) && world.free_segment(q, g.point(c), step, d_end)) out.push_back(c);
  return out;
}

std::vector<size_t> shortcut_indices(size_t n, const std::function<bool(size_t, size_t)>& free) {
  std::vector<size_t> out{0};
  const size_t last = n - 1;
  for (size_t i = 0; i < last;) {
    size_t good = i + 1, bad = last + 1;
    for (size_t s = 2; i + s <= last; s *= 2) {
      if (!free(i, i + s)) {
        bad = i + s;
        break;
      }
      good = i + s;
    }
    if (bad == last + 1 && good != last && free(i, last)) good = last;
    else if (bad == last + 1) bad = last;
    while (bad - good > 1) {
      const size_t mid = (good + bad) / 2;
      (free(i, mid) ? good : bad) = mid;
    }
    out.push_back(good);
    i = good;
  }
  return out;
}

}  // namespace initial_path_detail

namespace {

using namespace initial_path_detail;

/// At most this many configurations are tested before the search gives up (the straight line
/// then): a bound on the warm start's cost, a few per cent of a corridor plan.
constexpr long long kMaxTests = 60000;

/// Grid points of a shortest grid path (8 neighbours, A* with the Euclidean distance) from a grid
/// point visible from q_start to one visible from q_goal, every point free at d; empty if none.
std::vector<Eigen::VectorXd> grid_path(StaticWorld& world, const Grid& g, const Eigen::VectorXd& q_start,
                                       const Eigen::VectorXd& q_goal, const Eigen::VectorXd& step, double d) {
  std::vector<char> state(static_cast<size_t>(g.n[0] * g.n[1]), 0);  // 0 untested, 1 free, 2 blocked
  auto is_free = [&](int c) {
    char& s = state[static_cast<size_t>(c)];
    if (s == 0) s = world.free(g.point(c), d) ? 1 : 2;
    return s == 1;
  };
  const std::vector<int> sources = attached_grid_points(world, g, q_start, step, d, is_free);
  const std::vector<int> targets = attached_grid_points(world, g, q_goal, step, d, is_free);
  if (sources.empty() || targets.empty()) return {};
  std::vector<char> target(state.size(), 0);
  for (int c : targets) target[static_cast<size_t>(c)] = 1;
  std::vector<double> cost(state.size(), kInfinity);
  std::vector<int> parent(state.size(), -1);
  using Item = std::pair<double, int>;  // (cost + heuristic, cell)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  auto heuristic = [&](int c) { return (g.point(c) - q_goal).norm(); };
  for (int c : sources) {
    cost[static_cast<size_t>(c)] = (g.point(c) - q_start).norm();
    open.push({cost[static_cast<size_t>(c)] + heuristic(c), c});
  }
  int reached = -1;
  while (!open.empty() && world.tests() < kMaxTests) {
    const auto [f, c] = open.top();
    open.pop();
    if (f > cost[static_cast<size_t>(c)] + heuristic(c) + 1e-12) continue;  // a stale entry
    if (target[static_cast<size_t>(c)]) {
      reached = c;
      break;
    }
    const int i = c % g.n[0], j = c / g.n[0];
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int ni = i + di, nj = j + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= g.n[0] || nj >= g.n[1]) continue;
        const int nc = g.index(ni, nj);
        // A diagonal step needs both its orthogonal neighbours free (no corner cut).
        if (di != 0 && dj != 0 && !(is_free(g.index(ni, j)) && is_free(g.index(i, nj)))) continue;
        if (!is_free(nc)) continue;
        const double nd = cost[static_cast<size_t>(c)] + std::hypot(di * g.h[0], dj * g.h[1]);
        if (nd < cost[static_cast<size_t>(nc)]) {
          cost[static_cast<size_t>(nc)] = nd, parent[static_cast<size_t>(nc)] = c;
          open.push({nd + heuristic(nc), nc});
        }
      }
  }
  if (reached < 0) return {};
  std::vector<Eigen::VectorXd> path;
  for (int c = reached; c >= 0; c = parent[static_cast<size_t>(c)]) path.push_back(g.point(c));
  std::reverse(path.begin(), path.end());
  return path;
}

/// The vertices of `path` where its direction changes (its ends kept).
std::vector<Eigen::VectorXd> turning_points(const std::vector<Eigen::VectorXd>& path) {
  std::vector<Eigen::VectorXd> out{path.front()};
  for (size_t k = 1; k + 1 < path.size(); ++k)
    if (((path[k] - path[k - 1]) - (path[k + 1] - path[k])).norm() > 1e-9) out.push_back(path[k]);
  out.push_back(path.back());
  return out;
}

/// Shortcuts: from each kept vertex, the farthest later vertex a free segment at d reaches.
std::vector<Eigen::VectorXd> shortcut(StaticWorld& world, const std::vector<Eigen::VectorXd>& v,
                                      const Eigen::VectorXd& step, double d) {
  std::vector<Eigen::VectorXd> out;
  for (size_t k : shortcut_indices(v.size(), [&](size_t a, size_t b) { return world.free_segment(v[a], v[b], step, d); }))
    out.push_back(v[k]);
  return out;
}

/// Around each corner of the path v, points at a short distance c (at most c0, a third of either
/// section) before and after it.
std::vector<Eigen::VectorXd> with_corner_points(const std::vector<Eigen::VectorXd>& v, double c0) {
  std::vector<Eigen::VectorXd> q{v.front()};
  for (size_t k = 1; k + 1 < v.size(); ++k) {
    const double before = (v[k] - v[k - 1]).norm(), after = (v[k + 1] - v[k]).norm();
    const double c = std::min({c0, before / 3, after / 3});
    q.push_back(v[k] + (v[k - 1] - v[k]) * (c / before));
    q.push_back(v[k]);
    q.push_back(v[k] + (v[k + 1] - v[k]) * (c / after));
  }
  q.push_back(v.back());
  return q;
}

/// The base points of path q timed at section speeds `speed`, from the task's start to its goal
/// time; a base point less than δ after the previous one (or before the goal) is left out.
/// origin[i]: the index in q of base point i.
BasePointTrajectory timed_at(const Task& task, const std::vector<Eigen::VectorXd>& q, const std::vector<double>& length,
                             const std::vector<double>& speed, double delta, std::vector<size_t>& origin) {
  BasePointTrajectory out;
  out.points.push_back(BasePoint{task.q_start, task.t_start});
  origin = {0};
  double t = task.t_start;
  for (size_t k = 1; k + 1 < q.size(); ++k) {
    t += length[k - 1] / speed[k - 1];
    if (t - out.points.back().t >= delta && task.t_goal - t >= delta)
      out.points.push_back(BasePoint{q[k], t}), origin.push_back(k);
  }
  out.points.push_back(BasePoint{task.q_goal, task.t_goal});
  origin.push_back(q.size() - 1);
  return out;
}

/// Ramps: on each section of v longer than 4·c, points at c, 2c, 4c, … from either end (up to a
/// quarter of it), so that the speed can change from a corner's (or a rest's) to the path speed
/// over sections of growing length. on[k]: the section of v that section k of the result lies
/// on; vertex[i]: the index of v[i] in the result.
std::vector<Eigen::VectorXd> with_ramps(const std::vector<Eigen::VectorXd>& v, double c, std::vector<size_t>& on,
                                        std::vector<size_t>& vertex) {
  std::vector<Eigen::VectorXd> q{v.front()};
  on.clear(), vertex = {0};
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const double l = (v[i + 1] - v[i]).norm();
    std::vector<double> at;  // distances from v[i]
    for (double d = c; d <= l / 4; d *= 2) at.push_back(d), at.push_back(l - d);
    std::sort(at.begin(), at.end());
    for (double d : at) q.push_back(v[i] + (v[i + 1] - v[i]) * (d / l)), on.push_back(i);
    q.push_back(v[i + 1]), on.push_back(i);
    vertex.push_back(q.size() - 1);
  }
  return q;
}

/// The path v timed from the task's start to its goal time. Speeds: a blend of the bang-bang path
/// lasts the shorter of the sections at its base point (section 5.4.3), so the turn |Δd| of the
/// unit direction at a base point, at speed s, asks an acceleration s²·|Δd|/l of the shorter
/// section l: each section is capped at the speed that keeps that within half the limit a_max at
/// both its ends. A change of speed s → s' between two sections asks |s' − s|/Δt of the shorter:
/// on the ramps (with_ramps) a section's cap is √(s_v² + a_max/2·d), s_v the cap at the vertex
/// nearest it (for a rest at the path's ends the speed of a 3/16·a_max·d end blend, eq. 5.10's
/// end line being 4/3 of its section's mean slope) and d the distance of the section's near end
/// from it: the speed grows by half the limit over each section. The path speed u, below the
/// caps, is the one that ends the path at t_goal (bisection). Then the timed trajectory of `type`
/// is generated and, where a section's acceleration still exceeds half a dimension's limit by a
/// factor r, the caps of the sections under it and its two neighbours are lowered to their speed
/// times 0.9/√r and the path timed again, at most kTimingPasses times. Without time enough for the
/// caps, one speed for the whole path, or the last timing that had time (the planner's search
/// takes it from there). A base point less than δ after the previous one (or before the goal) is
/// left out. Empty if the path has no length or the task no time.
BasePointTrajectory timed_path(const Task& task, const std::vector<Eigen::VectorXd>& v, double c,
                               const std::vector<Dof>& dofs, TrajectoryType type, double delta) {
  constexpr int kTimingPasses = 20;
  double a_max = kInfinity;
  for (const Dof& dof : dofs) a_max = std::min(a_max, dof.max_acceleration);
  std::vector<size_t> on, vertex;
  const std::vector<Eigen::VectorXd> q = with_ramps(v, std::isfinite(a_max) ? c : kInfinity, on, vertex);
  const size_t m = q.size() - 1;  // sections
  std::vector<double> length(m), cap(m, kInfinity), turn_cap(q.size(), kInfinity);
  std::vector<Eigen::VectorXd> dir(m);
  for (size_t k = 0; k < m; ++k) length[k] = (q[k + 1] - q[k]).norm(), dir[k] = (q[k + 1] - q[k]) / length[k];
  for (size_t k = 1; k < m && std::isfinite(a_max); ++k) {
    const double turn = (dir[k] - dir[k - 1]).norm();
    if (turn < 1e-9) continue;
    turn_cap[k] = std::sqrt(0.5 * a_max * std::min(length[k - 1], length[k]) / turn);
    cap[k - 1] = std::min(cap[k - 1], turn_cap[k]), cap[k] = std::min(cap[k], turn_cap[k]);
  }
  if (std::isfinite(a_max)) {
    turn_cap.front() = std::sqrt(3.0 / 16 * a_max * length.front());
    turn_cap.back() = std::sqrt(3.0 / 16 * a_max * length.back());
    for (size_t k = 0; k < m; ++k) {
      const size_t i = on[k];
      const double s_a = turn_cap[vertex[i]], s_b = turn_cap[vertex[i + 1]];
      const double d_a = (q[k] - v[i]).norm(), d_b = (q[k + 1] - v[i + 1]).norm();
      cap[k] = std::min({cap[k], std::sqrt(s_a * s_a + 0.5 * a_max * d_a), std::sqrt(s_b * s_b + 0.5 * a_max * d_b)});
    }
  }
  const double T = task.t_goal - task.t_start;
  double total = 0;
  for (double l : length) total += l;
  if (!(total > 0) || !(T > 2 * delta)) return {};
  auto duration = [&](double u) {
    double d = 0;
    for (size_t k = 0; k < m; ++k) d += length[k] / std::min(u, cap[k]);
    return d;
  };
  std::vector<double> speed(m);
  std::vector<size_t> origin;
  BasePointTrajectory out;
  for (int pass = 0; pass < kTimingPasses; ++pass) {
    std::fill(speed.begin(), speed.end(), total / T);
    // No time for the caps: one speed (first pass), or the last timing that had it.
    if (!(duration(1e9) < T)) return pass == 0 ? timed_at(task, q, length, speed, delta, origin) : out;
    double lo = total / T, hi = 1e9;  // duration(lo) ≥ T > duration(hi)
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (duration(mid) >= T ? lo : hi) = mid;
    }
    for (size_t k = 0; k < m; ++k) speed[k] = std::min(hi, cap[k]);
    out = timed_at(task, q, length, speed, delta, origin);
    if (!std::isfinite(a_max)) return out;
    const std::unique_ptr<Trajectory> trajectory = make_trajectory(type, out, dofs);
    bool within = true;
    const int sections = out.num_sections();
    for (int i = 0; i < sections; ++i) {
      const Eigen::VectorXd a = trajectory->section_max_acceleration(i);
      double r = 0;
      for (int j = 0; j < static_cast<int>(dofs.size()); ++j) r = std::max(r, a[j] / (0.5 * dofs[j].max_acceleration));
      if (!(r > 1) || !std::isfinite(r)) continue;
      within = false;
      const size_t from = origin[static_cast<size_t>(std::max(0, i - 1))];
      const size_t to = origin[static_cast<size_t>(std::min(sections, i + 2))];
      for (size_t k = from; k < to; ++k) cap[k] = std::min(cap[k], speed[k] * 0.9 / std::sqrt(r));
    }
    if (within) return out;
  }
  return out;
}

}  // namespace

BasePointTrajectory static_path_initial(const Scene& scene, int task_index, const PlannerParameters& parameters,
                                        StaticPathStatistics* statistics) {
  StaticPathStatistics local;
  StaticPathStatistics& stats = statistics ? *statistics : local;
  stats = {};
  const Task* const warm = warm_start_task(scene, task_index);
  if (!warm) return {};
  const Task& task = *warm;
  const RobotModel& model = scene.robots[static_cast<size_t>(task.robot)];
  Grid g;
  Eigen::VectorXd step;
  if (!make_grid(model, parameters, g, step)) return {};
  long long tests = 0;
  StaticWorld world(scene, task, task.t_start, tests);
  // Grid points free at p; segments of the shortened path at p + h/2, so that the blends round
  // the corners stay off the walls (the next grid point is taken when no longer segment is).
  const double d_point = parameters.precision, d_segment = parameters.precision + g.h.minCoeff() / 2;
  std::vector<Eigen::VectorXd> path = grid_path(world, g, task.q_start, task.q_goal, step, d_point);
  stats.points_tested = tests;
  if (path.empty()) return {};
  stats.grid_points = static_cast<int>(path.size());
  path.insert(path.begin(), task.q_start);
  path.push_back(task.q_goal);
  // An end on a grid point appears twice: no section of length zero.
  path.erase(std::unique(path.begin(), path.end(),
                         [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm() < 1e-12; }),
             path.end());
  if (path.size() < 2) return {};
  std::vector<Eigen::VectorXd> v = shortcut(world, turning_points(path), step, d_segment);
  stats.points_tested = tests;
  BasePointTrajectory out = timed_path_initial(scene, task_index, parameters, v);
  stats.base_points = static_cast<int>(out.points.size());
  return out;
}

BasePointTrajectory timed_path_initial(const Scene& scene, int task_index, const PlannerParameters& parameters,
                                       const std::vector<Eigen::VectorXd>& path) {
  const Task* const warm = warm_start_task(scene, task_index);
  if (!warm || path.size() < 2) return {};
  const Task& task = *warm;
  const RobotModel& model = scene.robots[static_cast<size_t>(task.robot)];
  Grid g;
  Eigen::VectorXd step;
  if (!make_grid(model, parameters, g, step)) return {};
  return timed_path(task, with_corner_points(path, 2 * g.h.maxCoeff()), 2 * g.h.maxCoeff(), model.dofs, parameters.trajectory_type,
                    parameters.time_distance);
}

}  // namespace tvplan
