// tvplan — explore_space_time() (see explore.h): a space-time tree whose edges are rated by the
// planner's own section rating.
#include "planner/explore.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tvplan {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Node {
  BasePoint point;
  int parent = -1;
};

/// The shortest time a rest-to-rest motion over |dq| takes with speed limit v and acceleration
/// limit a (a trapezoidal profile, 5.4.1; a triangle when the cruise speed is not reached).
/// Infinite limits add nothing.
double rest_to_rest_time(double dq, double v, double a) {
  dq = std::abs(dq);
  if (dq == 0) return 0;
  const bool v_finite = std::isfinite(v) && v > 0, a_finite = std::isfinite(a) && a > 0;
  if (!a_finite) return v_finite ? dq / v : 0;
  if (!v_finite || dq <= v * v / a) return 2 * std::sqrt(dq / a);
  return dq / v + v / a;
}

class SpaceTimeTree {
 public:
  SpaceTimeTree(SearchContext& ctx, const Task& task, RandomStream& random)
      : ctx_(ctx), task_(task), random_(random), lo_(ctx.n), hi_(ctx.n), reach_(ctx.n) {
    for (int j = 0; j < ctx.n; ++j) {
      const Dof& dof = ctx.robot.dofs[j];
      // An unlimited dimension: half a turn either way of the start for revolute ones, ten
      // steps for others (as randomSection draws it, random_section.cpp).
      const double half = ctx.revolute[j] ? kPi : 10 * ctx.step[j];
      lo_[j] = std::isfinite(dof.lower) ? dof.lower : task.q_start[j] - half;
      hi_[j] = std::isfinite(dof.upper) ? dof.upper : task.q_start[j] + half;
      // An edge moves a dimension by at most a quarter of its range: long rest-to-rest edges
      // are rarely free and costly to rate.
      reach_[j] = std::max((hi_[j] - lo_[j]) / 4, ctx.step[j]);
    }
    nodes_.push_back(Node{BasePoint{task.q_start, task.t_start}, -1});
  }

  ExploreOutcome grow(const ExploreLimits& limits) {
    ExploreOutcome out;
    const long long max_draws = 20LL * limits.max_edges;
    long long draws = 0;
    while (out.edges_rated < limits.max_edges && draws < max_draws && !ctx_.evaluator.stopped()) {
      // A batch of candidate edges from the tree as it is now.
      std::vector<Node> candidates;
      while (static_cast<int>(candidates.size()) < limits.batch && draws < max_draws) {
        ++draws;
        if (std::optional<Node> c = candidate()) candidates.push_back(*c);
      }
      if (candidates.empty()) break;
      std::vector<char> free = rate_edges(candidates, out);
      std::vector<int> added;
      for (size_t i = 0; i < candidates.size(); ++i)
        if (free[i]) {
          nodes_.push_back(candidates[i]);
          added.push_back(static_cast<int>(nodes_.size()) - 1);
        }
      // Every new node tries the edge to the goal; the first free one (in node order) ends it.
      std::vector<Node> to_goal;
      std::vector<int> from;
      for (int k : added)
        if (feasible(nodes_[k].point, goal())) {
          to_goal.push_back(Node{goal(), k});
          from.push_back(k);
        }
      const std::vector<char> reached = rate_edges(to_goal, out);
      for (size_t i = 0; i < to_goal.size(); ++i)
        if (reached[i]) {
          out.path = path_to(from[i]);
          break;
        }
      if (out.path) break;
    }
    out.nodes = static_cast<int>(nodes_.size());
    return out;
  }

 private:
  BasePoint goal() const { return BasePoint{task_.q_goal, task_.t_goal}; }

  /// Whether a rest-to-rest edge a → b keeps δ and can be driven within the speed and
  /// acceleration limits of every dimension.
  bool feasible(const BasePoint& a, const BasePoint& b) const {
    const double dt = b.t - a.t;
    if (!spaced(a.t, b.t, ctx_.parameters.time_distance)) return false;
    for (int j = 0; j < ctx_.n; ++j) {
      const Dof& dof = ctx_.robot.dofs[j];
      if (rest_to_rest_time(b.q[j] - a.q[j], dof.max_velocity, dof.max_acceleration) > dt) return false;
    }
    return true;
  }

  /// One candidate edge: a wait at a random node (the robot stays where it is until a later
  /// time: what lets it give way to a moving obstacle), or the nearest node steered towards a
  /// random time configuration (the goal configuration one time in ten).
  std::optional<Node> candidate() {
    const double tg = task_.t_goal, delta = ctx_.parameters.time_distance;
    const double u = random_.uniform();
    if (u < 0.2) {
      const int k = std::min(static_cast<int>(random_.uniform() * nodes_.size()), static_cast<int>(nodes_.size()) - 1);
      const BasePoint& a = nodes_[k].point;
      BasePoint b{a.q, a.t + delta + random_.uniform() * (tg - a.t - 2 * delta) / 4};
      if (!feasible(a, b) || !spaced(b.t, tg, delta)) return std::nullopt;
      return Node{b, k};
    }
    BasePoint r;
    r.t = task_.t_start + random_.uniform() * (tg - task_.t_start);
    if (u < 0.3) {
      r.q = task_.q_goal;
    } else {
      r.q.resize(ctx_.n);
      for (int j = 0; j < ctx_.n; ++j) r.q[j] = lo_[j] + random_.uniform() * (hi_[j] - lo_[j]);
    }
    const int k = nearest(r);
    if (k < 0) return std::nullopt;
    return steer(k, r);
  }

  /// The node nearest to r among those at least δ earlier, in the metric of configurations
  /// scaled by their ranges and time scaled by the task's duration.
  int nearest(const BasePoint& r) const {
    const double span = task_.t_goal - task_.t_start;
    int best = -1;
    double best_d = kInfinity;
    for (size_t k = 0; k < nodes_.size(); ++k) {
      const BasePoint& a = nodes_[k].point;
      if (!spaced(a.t, r.t, ctx_.parameters.time_distance)) continue;
      double d = std::pow((r.t - a.t) / span, 2);
      for (int j = 0; j < ctx_.n; ++j) d += std::pow((r.q[j] - a.q[j]) / (hi_[j] - lo_[j]), 2);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(k);
      }
    }
    return best;
  }

  /// From node k towards r, shortened to the reach in every dimension (time shortened alike,
  /// never below δ); none if that edge is infeasible or leaves no room before the goal.
  std::optional<Node> steer(int k, const BasePoint& r) const {
    const BasePoint& a = nodes_[k].point;
    double f = 1;
    for (int j = 0; j < ctx_.n; ++j) {
      const double d = std::abs(r.q[j] - a.q[j]);
      if (d > reach_[j]) f = std::min(f, reach_[j] / d);
    }
    const double delta = ctx_.parameters.time_distance;
    BasePoint b{a.q + f * (r.q - a.q), a.t + std::max(delta, f * (r.t - a.t))};
    for (int j = 0; j < ctx_.n; ++j) b.q[j] = std::clamp(b.q[j], lo_[j], hi_[j]);
    if (!feasible(a, b) || !spaced(b.t, task_.t_goal, delta)) return std::nullopt;
    return Node{b, k};
  }

  /// Rates the rest-to-rest edge parent → node of every candidate (all threads, results in
  /// input order); 1 where it is free: every mandatory rating zero.
  std::vector<char> rate_edges(const std::vector<Node>& edges, ExploreOutcome& out) {
    std::vector<BasePointTrajectory> bps;
    for (const Node& e : edges) {
      BasePointTrajectory bp;
      bp.points = {nodes_[e.parent].point, e.point};
      bps.push_back(std::move(bp));
    }
    out.edges_rated += static_cast<int>(edges.size());
    // An edge is dropped as soon as any rating is above zero (a monotone ceiling).
    auto ceiling = [this](size_t) {
      Ceiling c;
      if (ctx_.order.bounds_allowed())
        c.possible = [](const std::vector<double>& m) {
          return std::all_of(m.begin(), m.end(), [](double v) { return v <= 0; });
        };
      return c;
    };
    std::vector<char> free(edges.size(), 0);
    const std::vector<RatedTrajectory> rated = ctx_.evaluator.rate_all(std::move(bps), ceiling);
    for (size_t i = 0; i < rated.size(); ++i)
      free[i] = !rated[i].partial &&
                std::all_of(rated[i].mandatory.begin(), rated[i].mandatory.end(), [](double v) { return v <= 0; });
    return free;
  }

  BasePointTrajectory path_to(int k) const {
    BasePointTrajectory bp;
    bp.points.push_back(goal());
    for (; k >= 0; k = nodes_[k].parent) bp.points.push_back(nodes_[k].point);
    std::reverse(bp.points.begin(), bp.points.end());
    return bp;
  }

  SearchContext& ctx_;
  const Task& task_;
  RandomStream& random_;
  Eigen::VectorXd lo_, hi_;  ///< where configurations are drawn [rad | m]
  Eigen::VectorXd reach_;    ///< the most an edge moves each dimension [rad | m]
  std::vector<Node> nodes_;
};

}  // namespace

ExploreOutcome explore_space_time(SearchContext& ctx, const Task& task, RandomStream& random,
                                  const ExploreLimits& limits) {
  SpaceTimeTree tree(ctx, task, random);
  return tree.grow(limits);
}

}  // namespace tvplan
