// tvplan DKP internals — the parameter space E(T) of one node (seed 002, III-A to III-F).
//
// E(T) is the set of accelerations a = (ẍ, ÿ) [m/s²] (the paper's (a2x, a2y) are a/2) whose
// subtrajectory p(τ) = p0 + v0·τ + a·τ²/2, τ ∈ [0, T], satisfies:
//   the acceleration bound   |a| ≤ A+            (a disk, III-B "annulus" with A− = 0);
//   the speed bound          |v0 + a·τ| ≤ S+     for all τ: |v| is convex along a piece, so
//                            the end τ = T suffices (a disk of centre −v0/T, radius S+/T);
//   the position limits      the (x, y) limits for all τ (exact per axis);
//   obstacle avoidance       signed_distance(polygon at t0 + τk, p(τk)) ≥ R at τk = k·step
//                            (and τ = T), R the robot's radius + clearance; for a fixed τ the
//                            forbidden set is the polygon grown by R, scaled by 2/τ² and
//                            shifted — III-B's affine maps M_c(t) into the parameter basis;
//   virtual obstacles        |p(τk) − c| ≥ r (backtracking, IV-D).
// E(T′) for T′ < T uses the same instants (III-F), so one Constraints serves every duration.
#pragma once

#include <deque>
#include <optional>
#include <vector>

#include "dkp/detail/planar_world.h"

namespace tvplan::dkp_detail {

struct NodeState {
  double t0 = 0;               ///< [s]
  Eigen::Vector2d p0{0, 0};    ///< [m]
  Eigen::Vector2d v0{0, 0};    ///< [m/s]
};

struct VirtualObstacle {
  Eigen::Vector2d centre{0, 0};  ///< [m]
  double radius = 0;             ///< [m]
};

/// What bounds the subtrajectories from one node, for every duration up to t_max.
struct Constraints {
  NodeState state;
  double step = 0.1;        ///< [s]
  double A = 0, S = 0;      ///< A+ [m/s²], S+ [m/s]
  double R = 0;             ///< robot radius + clearance [m]
  Eigen::Vector2d lower, upper;  ///< position limits [m]
  std::vector<double> tau;  ///< the instants τk [s], increasing, up to t_max
  std::vector<std::vector<const Polygon*>> polygons;  ///< per instant: the polygons that can matter
  std::deque<Polygon> storage;  ///< the moving obstacles' polygons (static ones live in the world)
  std::vector<VirtualObstacle> virtual_obstacles;
  mutable long long point_tests = 0;
};
/// The constraints of the subtrajectories from `state` up to duration t_max [s]. Polygons are
/// culled by the reachable disk (centre p0 + v0·τ, radius A·τ²/2) grown by R, A the robot's A+
/// unless `max_acceleration` ≥ 0 is given (0 for a coasting piece: only a = 0 is admissible).
Constraints make_constraints(const PlanarWorld& world, const NodeState& state, double t_max,
                             const DkpParameters& parameters, std::vector<VirtualObstacle> virtual_obstacles,
                             double max_acceleration = -1);

/// Whether a lies in E(T): every constraint above, tested exactly at the instants τk ≤ T and T.
bool admissible(const Constraints& c, double T, const Eigen::Vector2d& a);

enum class CellClass { Inside, Outside, Partial };
/// Whether the rectangle [lo, hi] of accelerations is wholly in E(T) (Inside: every point
/// admissible), wholly outside (Outside: none is), or neither / unknown (Partial). Sound both
/// ways; Partial where the conservative tests cannot decide.
CellClass classify(const Constraints& c, double T, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

/// The point of E(T) nearest `target` the quadtree finds (III-E): cells over [−A+, A+]²
/// classified, Inside cells contributing their point nearest the target, Partial cells split
/// down to `depth` levels and then tried at their remarkable points (corners and centre); cells
/// farther from the target than the best so far are skipped. Empty if none is found.
std::optional<Eigen::Vector2d> nearest_admissible(const Constraints& c, double T, const Eigen::Vector2d& target,
                                                  int depth);

}  // namespace tvplan::dkp_detail
