// The search for solvable priority schemes (seed 001, section 3): constraints from the
// independently planned trajectories (3.2), the split into R1 and R2, and Table 1's randomised
// search with the four strategies of section 4.2.
#include <algorithm>
#include <functional>
#include <random>
#include <set>

#include "collision/collision.h"
#include "kinematics/kinematics.h"
#include "moving_bodies/moving_bodies.h"
#include "teams/teams.h"

namespace tvplan {

const char* to_string(PrioritySearch search) {
  switch (search) {
    case PrioritySearch::Fixed: return "fixed";
    case PrioritySearch::Random: return "random";
    case PrioritySearch::ConstrainedSingle: return "constrained-single";
    case PrioritySearch::Randomized: return "randomized";
    case PrioritySearch::ConstrainedRandomized: return "constrained-randomized";
  }
  return "?";
}

namespace {

/// At most this many samples of a trajectory are tested against a resting robot; the conflict
/// distance is a coarse margin (section 2.2), so a coarser look at the path is enough.
constexpr size_t kConflictSamples = 400;

/// Whether robot `robot` following `s` comes within d of `resting` (bodies of another robot) at a
/// sample before time `until`.
bool comes_near(const Scene& scene, int robot, const SampledTrajectory& s, std::vector<Obstacle> resting, double d,
                double until = kInfinity) {
  const CollisionWorld world = make_collision_world(scene, robot, std::move(resting));
  CollisionData data = make_collision_data(world);
  const RobotModel& model = scene.robots[static_cast<size_t>(robot)];
  KinematicsData kinematics = make_kinematics_data(model);
  const size_t stride = std::max<size_t>(1, s.t.size() / kConflictSamples);
  const size_t last = s.t.size() - 1;
  for (size_t i = 0;; i = std::min(i + stride, last)) {
    if (!(s.t[i] < until)) break;
    forward_kinematics(model, s.states[i].q, kinematics);
    place_bodies(world, data, kinematics.X_WL, s.t[i]);
    for (int l = 0; l < world.num_links(); ++l)
      for (int o = world.num_scene_obstacles; o < world.num_obstacles(); ++o) {
        const CollisionPair pair{l, BodyId::obstacle(o)};
        if (is_tested(world, pair) && !pair_free_with_distance(world, data, pair, d)) return true;
      }
    if (i == last) break;
  }
  return false;
}

/// A random permutation of `v` (Fisher–Yates on the engine's raw output, the same on every
/// standard library, unlike std::shuffle).
void shuffle(std::vector<int>& v, std::mt19937_64& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<size_t>(rng() % i)]);
}

/// Tarjan's strongly connected components of the constraint graph (edge higher → lower).
std::vector<int> components(int n, const std::vector<std::vector<int>>& next) {
  std::vector<int> index(static_cast<size_t>(n), -1), low(static_cast<size_t>(n)), comp(static_cast<size_t>(n), -1);
  std::vector<int> stack;
  std::vector<char> on_stack(static_cast<size_t>(n), 0);
  int counter = 0, count = 0;
  std::function<void(int)> visit = [&](int v) {
    index[static_cast<size_t>(v)] = low[static_cast<size_t>(v)] = counter++;
    stack.push_back(v);
    on_stack[static_cast<size_t>(v)] = 1;
    for (int w : next[static_cast<size_t>(v)]) {
      if (index[static_cast<size_t>(w)] < 0) {
        visit(w);
        low[static_cast<size_t>(v)] = std::min(low[static_cast<size_t>(v)], low[static_cast<size_t>(w)]);
      } else if (on_stack[static_cast<size_t>(w)]) {
        low[static_cast<size_t>(v)] = std::min(low[static_cast<size_t>(v)], index[static_cast<size_t>(w)]);
      }
    }
    if (low[static_cast<size_t>(v)] != index[static_cast<size_t>(v)]) return;
    for (int w = -1; w != v;) {
      w = stack.back();
      stack.pop_back();
      on_stack[static_cast<size_t>(w)] = 0;
      comp[static_cast<size_t>(w)] = count;
    }
    ++count;
  };
  for (int v = 0; v < n; ++v)
    if (index[static_cast<size_t>(v)] < 0) visit(v);
  return comp;
}

}  // namespace

std::vector<PriorityConstraint> priority_constraints(const TeamProblem& problem,
                                                     const std::vector<std::shared_ptr<const Solution>>& independent,
                                                     double conflict_distance, TeamRule rule) {
  const Scene& scene = *problem.scene;
  const int n = static_cast<int>(problem.tasks.size());
  std::vector<PriorityConstraint> out;
  auto add = [&](int higher, int lower) {
    const PriorityConstraint c{higher, lower};
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  };
  for (int i = 0; i < n; ++i) {
    const auto& plan = independent[static_cast<size_t>(i)];
    if (!plan || plan->samples.t.size() < 2) continue;
    const int robot_i = scene.tasks[static_cast<size_t>(problem.tasks[static_cast<size_t>(i)])].robot;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const Task& tj = scene.tasks[static_cast<size_t>(problem.tasks[static_cast<size_t>(j)])];
      if (comes_near(scene, robot_i, plan->samples, robot_at_rest_bodies(scene, tj.robot, tj.q_goal), conflict_distance))
        add(i, j);
      // Robot j at its start blocks robot i planned before it for the whole run under the revised
      // rule (i avoids j's start), under seed 001's only before j's start time (j, planned first,
      // rests there until then; planned after i, it is ignored by i). Section 3.2 has the goal
      // constraint only: with every start time at 0 s, seed 001's rule adds none.
      const double until = rule == TeamRule::Revised ? kInfinity : tj.t_start;
      if (comes_near(scene, robot_i, plan->samples, robot_at_rest_bodies(scene, tj.robot, tj.q_start), conflict_distance,
                     until))
        add(j, i);
    }
  }
  return out;
}

ConstraintSplit split_constraints(int n, const std::vector<PriorityConstraint>& constraints) {
  std::vector<std::vector<int>> next(static_cast<size_t>(n));
  for (const PriorityConstraint& c : constraints) next[static_cast<size_t>(c.higher)].push_back(c.lower);
  const std::vector<int> comp = components(n, next);
  const int count = n == 0 ? 0 : *std::max_element(comp.begin(), comp.end()) + 1;
  std::vector<std::vector<int>> members(static_cast<size_t>(count));
  for (int v = 0; v < n; ++v) members[static_cast<size_t>(comp[static_cast<size_t>(v)])].push_back(v);
  std::vector<int> indegree(static_cast<size_t>(count), 0);
  for (const PriorityConstraint& c : constraints)
    if (comp[static_cast<size_t>(c.higher)] != comp[static_cast<size_t>(c.lower)]) ++indegree[static_cast<size_t>(comp[static_cast<size_t>(c.lower)])];
  ConstraintSplit split;
  for (const auto& m : members)
    if (m.size() > 1) split.on_cycle.insert(split.on_cycle.end(), m.begin(), m.end());
  std::sort(split.on_cycle.begin(), split.on_cycle.end());
  // Kahn's order of the components, a robot off every cycle first (lowest index first), so that
  // R1 is as long as the constraints allow; R1 ends where only cycles are left to take.
  std::vector<char> done(static_cast<size_t>(count), 0);
  bool in_r1 = true;
  for (int taken = 0; taken < count; ++taken) {
    int pick = -1;
    for (int c = 0; c < count; ++c) {
      if (done[static_cast<size_t>(c)] || indegree[static_cast<size_t>(c)] > 0) continue;
      const bool single = members[static_cast<size_t>(c)].size() == 1;
      const int key = members[static_cast<size_t>(c)].front(), best = pick < 0 ? 0 : members[static_cast<size_t>(pick)].front();
      const bool pick_single = pick >= 0 && members[static_cast<size_t>(pick)].size() == 1;
      if (pick < 0 || (single && !pick_single) || (single == pick_single && key < best)) pick = c;
    }
    done[static_cast<size_t>(pick)] = 1;
    if (members[static_cast<size_t>(pick)].size() > 1) in_r1 = false;
    auto& target = in_r1 ? split.r1 : split.r2;
    target.insert(target.end(), members[static_cast<size_t>(pick)].begin(), members[static_cast<size_t>(pick)].end());
    for (int v : members[static_cast<size_t>(pick)])
      for (int w : next[static_cast<size_t>(v)])
        if (comp[static_cast<size_t>(w)] != pick) --indegree[static_cast<size_t>(comp[static_cast<size_t>(w)])];
  }
  return split;
}

namespace {

/// Members solved in a team solution (to keep the best of failed orders).
int solved_members(const TeamSolution& s) {
  int n = 0;
  for (const MemberPlan& p : s.plans) n += p.solution && p.solution->solved();
  return n;
}

/// One run of Table 1: plans `order` and keeps it as the best when it is solved or solves more.
struct Search {
  const TeamProblem& problem;
  const TeamOptions& options;
  PlanCache& cache;
  PrioritySearchResult& result;
  /// The constrained search's flips learn from failures (directed_flip).
  bool directed = false;
  /// Constraints learned from failures: (higher, lower) = the member that failed, the member
  /// whose body blocked it.
  std::set<std::pair<int, int>> learned;
  int last_failed = -1, last_blocked_by = -1, last_solved = 0;  ///< of the order tried last

  bool tried(const std::vector<int>& order) {
    ++result.iterations;
    TeamSolution s = plan_team(problem, order, options, cache);
    last_failed = s.failed_member, last_blocked_by = s.blocked_by, last_solved = solved_members(s);
    if (result.iterations == 1 || s.solved() || solved_members(s) > solved_members(result.best)) result.best = std::move(s);
    result.found = result.best.solved();
    return result.found;
  }

  /// Table 1: maxTries restarts of maxFlips random swaps of the positions from `first` on (R2 for
  /// the constrained search), each try from start(tries); at most `budget` orders in all. Whether
  /// an order was solved.
  //
  // A phase ends early once it has tried every order of its free positions (free! of them, e.g.
  // 2 for two robots on a cycle): Table 1's draws would only repeat failed orders (taken from the
  // cache, but counted as iterations), so the constrained search gives the rest of the budget to
  // its fallback (a reconstruction: section 4.2 does not say what happens then).
  bool table_1(size_t first, const std::function<std::vector<int>(int)>& start, const PrioritySearchOptions& search,
               long long budget, std::mt19937_64& rng) {
    const TerminationCondition& stop = options.solve.search.termination;
    const size_t n = problem.tasks.size();
    const size_t free = n - first;
    size_t orders = 1;  // free! (n! when learned flips may move any member), capped above the budget
    for (size_t k = 2; k <= (directed ? n : free) && orders <= static_cast<size_t>(budget); ++k) orders *= k;
    std::set<std::vector<int>> seen;
    auto try_order = [&](const std::vector<int>& order) {
      seen.insert(order);
      return tried(order);
    };
    // Directed flips that solve more members than the order before them are free: they count
    // neither as a flip nor against the budget, at most n per try (see directed_flip).
    long long free_orders = 0;
    for (int tries = 0; tries < search.max_tries && (tries == 0 || !stop()) && result.iterations < budget + free_orders;
         ++tries) {
      std::vector<int> order = start(tries);
      if (directed) respect_learned(order);
      if (try_order(order)) return true;
      if (seen.size() >= orders) return false;  // every order tried (one only: nothing to swap)
      int free_flips = 0;
      for (int flips = 0; flips < search.max_flips && !stop() && result.iterations < budget + free_orders; ++flips) {
        const int solved_before = last_solved;
        const bool learned_flip = directed && directed_flip(order);
        const size_t failed_at = directed && last_failed >= 0 ? position(order, last_failed) : 0;
        if (!learned_flip && failed_at > 0 && failed_at < n) {
          // The learned move would break a constraint learned before (two members that block
          // each other after those before them): the failed member swaps with a random member
          // planned before it, so that the members before the failure change.
          std::swap(order[failed_at], order[static_cast<size_t>(rng() % failed_at)]);
        } else if (!learned_flip) {
          if (free < 2) break;  // nothing to swap at random
          const size_t i = first + static_cast<size_t>(rng() % free);
          size_t j = first + static_cast<size_t>(rng() % (free - 1));
          if (j >= i) ++j;
          std::swap(order[i], order[j]);
        }
        if (try_order(order)) return true;
        if (seen.size() >= orders) return false;
        if (learned_flip && last_solved > solved_before && free_flips < static_cast<int>(n)) ++free_flips, ++free_orders, --flips;
      }
    }
    return false;
  }

  /// Reorders `order` so that every constraint learned from failures holds (R1 too: a learned
  /// constraint is evidence, R1's order a heuristic of the independent plans), otherwise keeping its order (a topological sort of the learned constraints that
  /// takes the earliest member free to go; they are acyclic, since each was added only where
  /// an order satisfied it with all before). Members not named keep their places relative to
  /// each other.
  void respect_learned(std::vector<int>& order) const {
    if (learned.empty()) return;
    std::vector<int> rest = order, sorted;
    while (!rest.empty()) {
      size_t pick = 0;
      for (; pick < rest.size(); ++pick) {
        bool ready = true;  // no member it must come after is still waiting
        for (const auto& [higher, lower] : learned)
          ready = ready && !(lower == rest[pick] && std::find(rest.begin(), rest.end(), higher) != rest.end());
        if (ready) break;
      }
      if (pick == rest.size()) return;  // cannot happen (acyclic); leave the order as drawn
      sorted.push_back(rest[pick]);
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(pick));
    }
    order = std::move(sorted);
  }

  /// A flip learned from the failure of the order tried last (an addition to Table 1, for the
  /// constrained search; seed 001 section 3.2 derives constraints from the independent plans
  /// only): the member that failed moves to just before the member whose body blocked it
  /// (TeamSolution::blocked_by), i.e. the constraint p_failed > p_blocker, kept with those learned
  /// before; or, where the blocker is planned after it (its start blocked it, the revised rule),
  /// to just after the blocker (p_blocker > p_failed). The members before the blocker keep their plans (reused from the cache). Within R1
  /// too (a deviation: bench-teams, rooms-5 with 20 robots, failed in R1's own prefix or at a
  /// blocker in R1 in every order, so swaps within R2 repeated one failure 12 times). False, and
  /// `order` unchanged, when nothing is known or the move would break a constraint learned
  /// before: the caller then swaps at random (within R2).
  static size_t position(const std::vector<int>& o, int m) {
    return static_cast<size_t>(std::find(o.begin(), o.end(), m) - o.begin());
  }
  bool directed_flip(std::vector<int>& order) {
    if (last_failed < 0 || last_blocked_by < 0) return false;
    const size_t i = position(order, last_blocked_by), j = position(order, last_failed);
    if (i == j || i >= order.size() || j >= order.size()) return false;
    // A blocker planned before the failed member blocked it with its trajectory: the failed member
    // goes just before it (p_failed > p_blocker). A blocker planned after it blocked it with its
    // start (the revised rule: every robot avoids the starts of those planned after it): the
    // failed member goes just after it (p_blocker > p_failed), so that the blocker has left.
    const bool before = i < j;
    const std::pair<int, int> learn = before ? std::pair{last_failed, last_blocked_by} : std::pair{last_blocked_by, last_failed};
    if (learned.count({learn.second, learn.first})) return false;
    std::vector<int> moved = order;
    moved.erase(moved.begin() + static_cast<std::ptrdiff_t>(j));
    // At i: before the blocker, or (the erase moved the blocker to i − 1) just after it.
    moved.insert(moved.begin() + static_cast<std::ptrdiff_t>(i), last_failed);
    for (const auto& [higher, lower] : learned)
      if (position(moved, higher) > position(moved, lower)) return false;
    learned.insert(learn);
    order = std::move(moved);
    return true;
  }
};

bool is_constrained(PrioritySearch strategy) {
  switch (strategy) {
    case PrioritySearch::Fixed:
    case PrioritySearch::Random:
    case PrioritySearch::Randomized: return false;
    case PrioritySearch::ConstrainedSingle:
    case PrioritySearch::ConstrainedRandomized: return true;
  }
  return false;
}

/// The constrained search's constraints: the given ones (checked to name member pairs), or those
/// of the robots' independently planned trajectories at the conflict distance (section 4.2).
std::vector<PriorityConstraint> constraints_of(const TeamProblem& problem, const PrioritySearchOptions& search,
                                               const TeamOptions& options, PlanCache& cache) {
  const int n = static_cast<int>(problem.tasks.size());
  if (!search.constraints)
    return priority_constraints(problem, plan_independently(problem, options, cache), search.conflict_distance,
                                options.rule);
  for (const PriorityConstraint& c : *search.constraints)
    if (c.higher < 0 || c.lower < 0 || c.higher >= n || c.lower >= n || c.higher == c.lower)
      throw InputError(problem.scene->source_file, 0, "priority search: a given constraint names no member pair");
  return *search.constraints;
}

}  // namespace

PrioritySearchResult search_priorities(const TeamProblem& problem, const PrioritySearchOptions& search,
                                       const TeamOptions& options, PlanCache& cache) {
  PrioritySearchResult result;
  const int n = static_cast<int>(problem.tasks.size());
  std::mt19937_64 rng(search.seed);
  std::vector<int> all(static_cast<size_t>(n));
  for (int m = 0; m < n; ++m) all[static_cast<size_t>(m)] = m;
  if (is_constrained(search.strategy)) {
    result.constraints = constraints_of(problem, search, options, cache);
    result.split = split_constraints(n, result.constraints);
  } else {
    result.split.r2 = all;
  }
  // An order to start from: R1 as the constraints have it, then R2 at random (section 4.2, 2.).
  auto start_order = [&] {
    std::vector<int> r2 = result.split.r2;
    shuffle(r2, rng);
    std::vector<int> order = result.split.r1;
    order.insert(order.end(), r2.begin(), r2.end());
    return order;
  };
  // With one order there is no other order to move on to: a member the A*'s grid refuses (a
  // heuristic, TeamOptions::refuse_without_space_time_path) is searched instead.
  TeamOptions one_order = options;
  one_order.refuse_without_space_time_path = false;
  const bool single = search.strategy == PrioritySearch::Fixed || search.strategy == PrioritySearch::Random ||
                      search.strategy == PrioritySearch::ConstrainedSingle;
  Search s{problem, single ? one_order : options, cache, result, false, {}, -1, -1, 0};
  s.directed = search.strategy == PrioritySearch::ConstrainedRandomized && search.learn_from_failures;
  switch (search.strategy) {
    case PrioritySearch::Fixed: s.tried(search.initial_order.empty() ? all : search.initial_order); return result;
    case PrioritySearch::Random:
    case PrioritySearch::ConstrainedSingle: s.tried(start_order()); return result;
    case PrioritySearch::Randomized:
    case PrioritySearch::ConstrainedRandomized: break;
  }
  const TerminationCondition& stop = options.solve.search.termination;
  const int budget = search.max_tries * (1 + search.max_flips);
  // The searches over orders move on from a member the A*'s grid refuses; where no order was
  // solved, the best order is planned once more with that member searched (the grid's verdict is
  // a heuristic: rooms-2x's 20-robot instance 7 had every order refused at its 3rd member, and
  // the search without the refusal solves it). Its plans before the refused member come from the
  // cache.
  const auto plan_best_without_refusal = [&] {
    if (result.found || !options.refuse_without_space_time_path || stop() || result.best.order.empty()) return;
    result.replanned_without_refusal = true;
    ++result.iterations;
    TeamSolution again = plan_team(problem, result.best.order, one_order, cache);
    // Kept where it solves as many members: it then names the member searched, not refused.
    if (solved_members(again) >= solved_members(result.best)) result.best = std::move(again);
    result.found = result.best.solved();
  };
  std::vector<int> constrained_order;
  if (s.table_1(result.split.r1.size(), [&](int) { return constrained_order = start_order(); }, search, budget, rng))
    return result;
  // Reconstruction, a deviation from section 4.2: when the constrained orders fail with budget
  // left (R2 too short to swap in, e.g. no robot on a cycle, where R1 holds every robot and
  // section 4.2's search tries a single order; or every order of R2 tried), the rest of the budget goes to the unconstrained
  // search of Table 1 over every robot, its first try from the last constrained order (its plans
  // reused from the cache), later tries from random orders. The constraints come from the
  // independent plans and the conflict distance, a heuristic that may miss a conflict of timing
  // (bench-teams, rooms-5 with 2 robots: 67 % solved against the randomized search's 100 %); so
  // the constrained search spends no more orders than the randomized one and never stops early.
  if (search.strategy == PrioritySearch::ConstrainedRandomized && !stop())
    s.table_1(
        0,
        [&](int tries) {
          if (tries == 0) return constrained_order;
          std::vector<int> order = all;
          shuffle(order, rng);
          return order;
        },
        search, budget, rng);
  plan_best_without_refusal();
  return result;
}

ImproveResult improve_priorities(const TeamProblem& problem, const TeamSolution& start, const ImproveOptions& improve,
                                 const TeamOptions& options, PlanCache& cache) {
  ImproveResult result{start, improve.cost(start), {}};
  std::mt19937_64 rng(improve.seed);
  std::vector<int> current = start.order;
  double current_cost = result.best_cost;
  const size_t n = current.size();
  int stale = 0;
  for (int k = 0; k < improve.iterations && n >= 2 && !options.solve.search.termination(); ++k) {
    std::vector<int> order = current;
    if (stale >= improve.patience) {
      shuffle(order, rng);  // a random restart (section 4.4)
      current_cost = kInfinity;
      stale = 0;
    } else {
      const size_t i = static_cast<size_t>(rng() % n);
      size_t j = static_cast<size_t>(rng() % (n - 1));
      if (j >= i) ++j;
      std::swap(order[i], order[j]);
    }
    TeamSolution s = plan_team(problem, order, options, cache);
    const double cost = s.solved() ? improve.cost(s) : kInfinity;
    ++stale;
    if (cost < current_cost) current = order, current_cost = cost, stale = 0;
    if (cost < result.best_cost) result.best = std::move(s), result.best_cost = cost;
    result.best_costs.push_back(result.best_cost);
  }
  return result;
}

}  // namespace tvplan
