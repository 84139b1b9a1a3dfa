// tvplan — global exploration where the local search of chapter 8 stalls (issue 21 item 1).
//
// When moves, adds, deletes, random moves (8.2.4) and the restarts all give up, the planner
// asks explore_space_time() for a new starting trajectory instead of returning "not solved".
// It grows two trees of time configurations (q, t), one forward in time from the start and one
// backward from the goal (space-time RRT: at least δ between a node and its parent, time
// running one way along each tree). Each edge is a rest-to-rest motion of the task's
// trajectory type, rated by the planner's own SectionRater — collision with safety distances
// (chapter 7), torque (6.3) and the velocity/acceleration limits — and kept only where that
// rating is zero. Every new node tries the edge to the nearest node of the other tree. The
// path's nodes become the base points
// the local search refines under every rating (its trajectory type blends them; the stops of
// the edges are gone), so the result is the same kind of trajectory, verified the same way.
//
// This is the dissertation's outlook in another form: "define subgoals and then try to find a
// connection between the start and goal configurations via these subgoals [Glavina, 1991]"
// (8.2.4, lines 6215–6222) — the tree's nodes are random subgoals, its edges the solved
// connections — with the time axis directed as in ST-RRT (Grothe et al., ICRA 2022).
//
// Limitation: every node is a stop. Where the robot cannot stop for long (an arm with a small
// torque limit inside the rotating cube, whose walls sweep through any configuration held still)
// few edges are free and the trees rarely join (bench/RESULTS.md: 4 tasks of
// rotating-cube-random). Edges rated as the last section of their blended branch were tried and
// solved fewer tasks.
//
// Deterministic: the samples come from `random` alone, and each batch of edges is rated with
// Evaluator::rate_all (results in input order, the same on any number of threads).
#pragma once

#include <optional>

#include "planner/search_context.h"

namespace tvplan {

/// Bounds of one exploration.
struct ExploreLimits {
  int max_edges = 1500;  ///< edges rated (tree edges and goal connections) before giving up
  int batch = 8;         ///< tree edges drawn and rated together (their order fixes the tree)
};

/// What one exploration did.
struct ExploreOutcome {
  std::optional<BasePointTrajectory> path;  ///< start … goal through the tree, if found
  /// Without a path: base points for the local search to refine (issue 21, "proposing base
  /// points"): the branch of the forward tree to its node nearest the goal, then the goal
  /// (that last section is not free; the search repairs it), if that node is not the start.
  std::optional<BasePointTrajectory> proposal;
  int nodes = 0;                            ///< tree nodes (the start included)
  int edges_rated = 0;                      ///< edges rated (free or not)
};

/// Grows a space-time tree for `task` (start and goal at rest) and returns the base points of a
/// path through free rest-to-rest edges from (q_start, t_start) to (q_goal, t_goal), or none
/// within `limits` or before the evaluator stops. Uses ctx.evaluator in its present safety-
/// distance mode; draws only from `random`.
ExploreOutcome explore_space_time(SearchContext& ctx, const Task& task, RandomStream& random,
                                  const ExploreLimits& limits = ExploreLimits{});

}  // namespace tvplan
