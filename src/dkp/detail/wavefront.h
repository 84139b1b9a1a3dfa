// tvplan DKP internals — the free plane's wavefront (tvplan's addition to seed 002, issue 16).
//
// Seed 002's selection (IV-A) and propagation (III-E) aim at the goal along the straight line:
// behind a row of disks every subtrajectory nearest the goal runs into them and the duplicate
// filter lets the tree die out, or the A*-like selection spends its 500 propagations in the
// pocket. The wavefront is a grid over the robot's position limits (cells of `cell` metres) with
// the static obstacles' polygons grown by R (robot radius + clearance) blocked, and, per free
// cell, the length of the shortest 8-connected path to the goal (Dijkstra from the goal) with
// the next cell along it. The fallback pass of plan_dkp takes its distance as the heuristic and
// aims its subtrajectories at a point further along the path (the "carrot"). Moving obstacles
// are not in the grid (their footprints change); E(T) and the exact check still avoid them.
#pragma once

#include <vector>

#include "dkp/detail/planar_world.h"

namespace tvplan::dkp_detail {

struct Wavefront {
  Eigen::Vector2d origin{0, 0};  ///< lower corner of cell (0, 0) [m]
  double cell = 0.05;            ///< [m]
  int nx = 0, ny = 0;
  std::vector<char> free;        ///< per cell: its centre is at least R from every static polygon
  std::vector<double> distance;  ///< per cell: the grid path's length to the goal [m], kInfinity if none
  std::vector<int> next;         ///< per cell: the next cell towards the goal, −1 at the goal's cells
  Eigen::Vector2d goal{0, 0};

  Eigen::Vector2d centre(int c) const {
    return origin + cell * Eigen::Vector2d(c / ny + 0.5, c % ny + 0.5);
  }
  /// The distance to the goal from x [m]: min over the 3 × 3 cells about x of the cell's
  /// distance + |x − its centre| (kInfinity if none reaches the goal); `via` the cell taken.
  double distance_at(const Eigen::Vector2d& x, int* via = nullptr) const;
  /// The point `lookahead` metres along the grid path from x (its cell centre), or the goal if
  /// the path is shorter; x itself if no path leaves x.
  Eigen::Vector2d ahead(const Eigen::Vector2d& x, double lookahead) const;
};

/// The wavefront of `world` to `goal` with obstacles grown by R [m], cells of about `cell` [m]
/// (larger if the limits would need more than 4·10⁶ cells). The grid spans the position limits,
/// or where they are unbounded the box of start, goal and static obstacles grown by 2R + 1 m.
Wavefront make_wavefront(const PlanarWorld& world, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double R,
                         double cell);

}  // namespace tvplan::dkp_detail
