// tvplan — a lower bound on the earliest arrival that accounts for the obstacles' schedule
// (issue 17, item 1: "how close to the earliest possible arrival it is").
//
// arrival_lower_bound() counts only the speed and acceleration limits. When a moving obstacle
// stands in the way, the earliest possible arrival can be much later. schedule_lower_bound()
// proves a later bound by a relaxation: a conservative space-time reachability over a grid of
// the configuration space, for robots with few configuration dimensions.
//
// - Grid. Each dimension d is cut into closed cells of width w_d = v_d·Δt over [lower_d, upper_d],
//   with v_d its speed limit. In one time step Δt a configuration moves at most one cell.
// - Blocked cells. A cell is blocked at time t only if *every* configuration in it collides with
//   an obstacle at t. The proof uses segments inside the robot's box shapes (the three central
//   axes of each box) and the obstacles' boxes. Moving from the cell's centre q_c to any q of the
//   cell moves each point of a link by at most m_l (the link-chain bound: Σ over the joints up to
//   the link of |a_j|·h_d·r_j, where r_j bounds the point's distance from the joint's axis).
//   Suppose a segment at q_c crosses an obstacle box B in one of B's axes a. That is, on the
//   part of the segment that lies at least m_l inside B's other two faces, x_a reaches from ≤ e_a − m_l
//   to ≥ −e_a + m_l. The displaced segment is a continuous curve whose points move by at most m_l.
//   By the intermediate value theorem it meets B, so the link meets the obstacle. This also holds
//   for walls thinner than 2·m_l, where eroding B would leave nothing.
// - Reachability. R_0 is the start's cell. R_{k+1} is R_k grown by one cell in every dimension
//   (speed limits), minus the cells blocked at t_{k+1}. A trajectory that respects the speed
//   limits and is free at every sample time t_k lies in R_k at t_k, and it comes within one
//   cell of the goal only after q_goal first lies in R_k grown by one cell. That time t_k is the bound.
//
// What the relaxation leaves out, so the bound stays valid and can only get looser: the
// acceleration limits, collisions between sample times, self-collision, every shape that is
// not a box (robot or obstacle), the moving bodies of other robots, and (link, obstacle) pairs
// the scene excludes. The bound is a proof, not an estimate: no trajectory free of collisions
// within the speed limits arrives earlier.
#pragma once

#include <string>

#include "model/model.h"
#include "termination/termination.h"

namespace tvplan {

struct ScheduleBoundOptions {
  int max_dofs = 2;               ///< larger robots are not bounded (the grid has cells^dofs cells)
  int cells_per_dof = 160;        ///< cells along the dimension that needs the most (the others follow v_d·Δt)
  long long max_steps = 3000;     ///< time steps at most (the bound is then the time reached)
  /// Asked every step; when it fires the bound is the time reached (still a proof, only lower).
  TerminationCondition termination = TerminationCondition::never();
};

struct ScheduleBound {
  bool computed = false;          ///< false: see `why_not`; t_arrival is then meaningless
  std::string why_not;            ///< e.g. "3 configuration dimensions (at most 2)"
  double t_arrival = 0;           ///< [s] no trajectory within the speed limits and free of collisions arrives earlier
  double dt = 0;                  ///< [s] the time step Δt
  long long cells = 0;            ///< cells of the grid
  long long steps = 0;            ///< time steps propagated
  long long blocked_tests = 0;    ///< cell-and-time tests whether a cell is blocked
};

/// The bound for robot `robot` of `scene` from q_start at t_start to the fixed configuration
/// q_goal. The propagation stops at t_until [s] (e.g. an arrival already found, which the bound
/// never exceeds): t_arrival is then at most t_until.
ScheduleBound schedule_lower_bound(const Scene& scene, int robot, const Eigen::VectorXd& q_start, double t_start,
                                   const Eigen::VectorXd& q_goal, double t_until, const ScheduleBoundOptions& options = {});

}  // namespace tvplan
