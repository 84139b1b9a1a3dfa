// tvplan — a finer proof that a start (or a goal) is doomed: reachability over phase space
// (q, q̇) from rest, split into cells (issue 21 item 1; the second method beside doomed.h's box).
//
// doomed.h tests the whole reachable box q_s ± r(τ) as ONE cell: its blocked test needs a margin
// the size of the box, so it fires only long after contact. Here the reachable set is a union of
// small q-cells, each with a box of velocities, carried forward step by step (phase_reach.cpp):
// a cell every configuration of which collides at the step's time is removed, and a motion that
// would have passed through it is gone from every later step. If no cell is left at some step,
// every motion from rest there collides: the start is doomed. Backwards from the goal the same
// (a motion to rest at the goal, reversed in time, is a motion from rest within the same limits).
//
// What it assumes about the limits the planner enforces, and why each step is sound: the file
// comment of phase_reach.cpp.
#pragma once

#include <string>

#include "model/model.h"

namespace tvplan {

enum class RestEnd;  // verify/doomed.h

struct PhaseReachOptions {
  double dt = 0.04;                         ///< [s] the time step Δt between the tested times
  double cell_width = 0.0005;               ///< [rad | m] the width h of a q-cell in every dimension
  double horizon = 5;                       ///< [s] the latest time tested after (before) the rest
  long long max_cells = 2'000'000;          ///< live cells at one step (the bound on the set's size)
  long long max_cell_updates = 20'000'000;  ///< cell updates in all (the bound on the work)
};

struct PhaseReachProof {
  bool proven = false;      ///< no cell is left at time `t`: every motion within the limits collides by then
  std::string why_not;      ///< why the method does not apply to this robot or end ("" if it ran)
  std::string stopped;      ///< why it ended without a proof: "horizon", "work limit", "left the region", …
  double t = 0;             ///< [s] the time at which the last cells were removed
  int robot = -1;
  int link = -1;            ///< the (link, obstacle) pair of the last cell removed
  int obstacle = -1;
  int steps = 0;            ///< time steps carried out
  long long cells_max = 0;  ///< the largest set of live cells at one step
  long long cells_blocked = 0;   ///< cells removed because every configuration in them collides
  long long cell_updates = 0;    ///< image cells merged into the next step's set
  Eigen::VectorXd acceleration;  ///< [rad/s² | m/s²] the largest per-dimension bound of |q̈| used in a cell
  Eigen::VectorXd reach;    ///< [rad | m] per dimension, the largest |q − q_rest| of a live cell before `t`
};

/// Whether the robot resting at `q` at `t_rest` is doomed by phase-space reachability: every
/// motion from rest there (RestEnd::Start) or to rest there (RestEnd::Goal) within the limits
/// collides before `t_other` or within options.horizon.
PhaseReachProof phase_reach_rest(const Scene& scene, int robot, const Eigen::VectorXd& q, double t_rest, double t_other,
                                 RestEnd end, const PhaseReachOptions& options = {});

}  // namespace tvplan
