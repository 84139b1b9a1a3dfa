// tvplan — a proven lower bound on the arrival along the path found, counting every limit the
// scene declares (issue 17, item 1: "how close to the earliest possible arrival it is, with a
// lower bound from the speed limits along the trajectory found"; item 5's target compares the
// free-time arrival with it).
//
// The path is the solved exact trajectory q(τ), τ ∈ [τ_0, τ_1], parametrised by its own time as
// in fastest_timing.h (q' = q̇, q'' = q̈ of that trajectory). A retiming τ(t), non-decreasing,
// moves the robot along the same path with q̇ = q'·τ̇, q̈ = q'·u + q''·x, x = τ̇², u = τ̈ = x'/2
// (the derivative in τ), and joint torque M(q)q̈ + C(q, q̇)q̇ + g(q). path_limits_lower_bound()
// bounds from below the duration of *every* retiming that keeps the limits at every instant:
//
// 1. Segments. [τ_0, τ_1] is cut at the trajectory's piece starts (Trajectory::switching_times:
//    tvplan's pieces are polynomials of degree ≤ 3, so q'' is affine and q' quadratic inside one)
//    and into `segments` pieces of about equal length. On a segment the ranges of q'_d and q''_d
//    are exact (q'' at the two ends, q' at the ends and at the quadratic's vertex), padded by a
//    rounding allowance; the configurations lie within q(τ_m) ± max|q'|·Δτ/2 (τ_m the middle).
// 2. Rows. Each limit becomes a row |P·u + C·x + r| ≤ θ that holds at every τ of the segment for
//    some P ∈ [P_lo, P_hi], C ∈ [C_lo, C_hi] and |r| ≤ e_u·|u| + e_x·x:
//    - acceleration of dimension d: P = q'_d, C = q''_d, θ = a_d, r = 0;
//    - torque of joint j (robots of revolute joints on a fixed base, verify/doomed.h's model):
//      with M_c = M(q(τ_m)) from Newton–Euler, P = (M_c q')_j and C = (M_c q'')_j + Γ_j(q_c; q')
//      (the Coriolis form at the centre, Γ's entries bounding its change over the q' range), and r
//      what the centre leaves out: ‖M(q) − M_c‖·‖q̈‖ ≤ δ_M(‖q'‖|u| + ‖q''‖x), δ_M = Σ_k r_k·L_k, the
//      Coriolis change x·ΔC (doomed.cpp's D_k and ΔC) and gravity ‖g‖ ≤ G (moved into θ_j + G).
//    A row with P_lo > e_u (or, negated, P_hi < −e_u) gives u ≤ f(x) = R(x)/(P_lo − e_u) where
//    R(x) = θ + (e_x − C_lo)·x ≥ 0, and R(x)/(P_hi + e_u) where R < 0 (then u < 0); a row whose P
//    range holds 0 gives nothing. Speed: x ≤ v_d²/max|q'_d|² on the segment (the cap). Pairs:
//    an x at which one row's lower bound of u exceeds another's upper bound is no τ̇² at all
//    (TOPP's maximum velocity curve, relaxed): the largest x where they meet caps x too.
// 3. Envelope. x' = 2u ≤ 2f(x) with f Lipschitz, so x ≤ y, the solution of y' = 2f(y) from any
//    y(τ_a) ≥ x(τ_a) (the comparison theorem). R is affine, its zero an equilibrium neither side
//    crosses, so y is the closed form of a linear ODE with one slope per side; every row bounds
//    x on its own, the envelope takes the least of them and the cap. Forward from τ_0 (x there
//    at most the pointwise caps: v_d²/q'_d(τ_0)², and a_d/|q''_d(τ_0)| for a dimension at rest
//    there), and backward from τ_1 the same with P negated (the reversed retiming, dx/ds = −2u).
//    Each row's y is monotone on a segment, so x ≤ X_k = min(cap, max of the forward envelope at
//    the two ends, max of the backward one) on all of segment k. A second envelope, per
//    dimension, runs beside it: w_d = q̇_d² = q'_d²·x has dw_d/dτ = 2·q'_d·q̈_d, so it grows by at
//    most 2·a_d·∫|q'_d| over a segment and stays ≤ v_d², from q̇_d² at the end (0 at a rest);
//    where q'_d ≠ 0 the two bound each other (x ≤ w_d/q'_d², w_d ≤ q'_d²·x). Near a rest, where
//    every row's P range holds 0 and the cap is huge, w keeps x at about a_d/|q''_d|.
// 4. The bound. T ≥ Σ_k Δτ_k/√X_k: it never overestimates. Where the path rests (q' = 0 on a
//    segment: a wait) no row and no cap apply and the segment costs 0, as a retiming may pass it
//    at any τ̇; the robot, at rest there, may also move on faster than the path did.
//    A retiming (τ̇ finite) is at rest wherever the path is, and so is any motion along the same
//    curve where the path turns there (a corner, or a reversal). Only a wait between two
//    stretches in the same direction could be passed without stopping by a motion that is not
//    a retiming; such a motion is not bounded here. (The measured cube and door paths have no
//    rest between their ends: every inner 10 ms sample moves.)
//
// Weaker than path_topp (fastest_timing.h, checked at nodes only, converging from above): every
// quantity is a range over a segment instead of a value at a node; the torque rows take gravity
// as a bound G of ‖g‖ over all configurations (loose for robots that gravity loads) and the
// mass matrix's change as the global Lipschitz bounds L_k; rows whose P range holds 0 (near the
// path's rests and where P changes sign) are dropped. The bound is one for the path found, not
// for every path (arrival_lower_bound, torque_lower_bound and schedule_lower_bound are global).
// It assumes the limits hold at every instant of a retiming; `verify` checks the trajectory
// found at its samples.
//
// goal_blocked_until(): the robot must rest at the goal configuration at its arrival. A time
// step [t_k, t_k + h] during which that configuration is proven to collide with an obstacle
// (verify/blocked_cell.h's test at the step's middle, each obstacle's box margins widened by how
// far its σ bound, section 4.2, lets any point near it move in h/2, see path_bound.cpp) holds no
// arrival: a lower bound inside it moves to its end. A step not proven is taken as free.
#pragma once

#include <string>
#include <vector>

#include "model/model.h"
#include "trajectory/trajectory.h"

namespace tvplan {

struct PathBoundOptions {
  int segments = 4000;      ///< equal pieces of the path (besides the cuts at its piece starts)
  double goal_step = 0.01;  ///< [s] h of goal_blocked_until's time steps
};

struct PathLimitsBound {
  bool computed = false;
  std::string why_not;      ///< when not computed
  std::string torque_note;  ///< "" when the torque rows applied; else why only speed and acceleration counted
  double duration = 0;      ///< [s] no retiming of the path within the limits is shorter
  int segments = 0;         ///< segments used
};

/// The bound of step 1–4 above for the path `path` of robot `robot` of `scene`.
PathLimitsBound path_limits_lower_bound(const Scene& scene, int robot, const Trajectory& path,
                                        const PathBoundOptions& options = {});

/// The range of q'_d and q''_d over [τ_a, τ_b] (a segment inside one piece of `path`), per
/// dimension, as step 1 takes it (exposed for its test).
struct SegmentRanges {
  Eigen::VectorXd qd_lo, qd_hi, qdd_lo, qdd_hi;
};
SegmentRanges segment_ranges(const Trajectory& path, double tau_a, double tau_b);

struct GoalBlocked {
  double t = 0;              ///< [s] the earliest time ≥ the time asked that is not in a proven blocked step
  double blocked_from = 0;   ///< [s] where the blocked steps crossed began (== t when none)
  int obstacle = -1;         ///< the obstacle of the last blocked step crossed (-1: none)
  long long steps_tested = 0;
};

/// From t_candidate on, the steps [t_ref + k·h, t_ref + (k+1)·h] in which q_goal is proven to
/// collide, crossed up to t_latest: the time t where the arrival may first be.
GoalBlocked goal_blocked_until(const Scene& scene, int robot, const Eigen::VectorXd& q_goal, double t_ref,
                               double t_candidate, double t_latest, const PathBoundOptions& options = {});

}  // namespace tvplan
