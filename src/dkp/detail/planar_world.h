// tvplan DKP internals — the plane DKP builds its parameter spaces in (seed 002, III-B).
//
// Obstacles are seen as the convex hulls of their shapes' vertices projected onto the robot's
// planar coordinates (one polygon per shape whose height range meets the robot's), so a
// position clear of every polygon by the robot's radius is clear of the obstacle's geometry.
// The hull of a non-convex shape is larger than it: conservative, as DKP's geometric
// constraints must be (the paper's "semialgebraic shapes", grown by the robot's clearance).
#pragma once

#include <vector>

#include "dkp/dkp.h"

namespace tvplan::dkp_detail {

/// A convex polygon, counter-clockwise, in planar coordinates [m].
struct Polygon {
  std::vector<Eigen::Vector2d> vertices;
  /// The vertices' bounding box [m] (convex_hull sets it; by default unbounded): what clear_of
  /// tests before the exact distance.
  Eigen::Vector2d box_lo{-kInfinity, -kInfinity}, box_hi{kInfinity, kInfinity};
};
/// Convex hull (Andrew's monotone chain) of points; collinear points dropped.
Polygon convex_hull(std::vector<Eigen::Vector2d> points);
/// Signed distance from x to the polygon: > 0 outside (the Euclidean distance), < 0 inside
/// (minus the distance to the boundary). A polygon of one or two vertices is a point or segment.
double signed_distance(const Polygon& polygon, const Eigen::Vector2d& x);
/// signed_distance(polygon, x) >= d, decided by the bounding box where it can (the distance to
/// the box bounds the distance to the polygon from below; 1e-9 m to spare, so that it never
/// decides otherwise than the exact distance would), else by the exact distance.
inline bool clear_of(const Polygon& polygon, const Eigen::Vector2d& x, double d) {
  const Eigen::Vector2d gap = (polygon.box_lo - x).cwiseMax(x - polygon.box_hi).cwiseMax(0.0);
  if (gap.norm() >= d + 1e-9) return true;
  return signed_distance(polygon, x) >= d;
}

struct PlanarShape {
  int obstacle = 0;                 ///< index into PlanarWorld::obstacles
  std::vector<Eigen::Vector3d> vertices_O;  ///< the shape's vertices in its obstacle frame [m]
  double z_lo = 0, z_hi = 0;        ///< height range in the obstacle frame (static: world) [m]
  bool prism = false;               ///< a Box or Cylinder whose axis is the obstacle frame's z
  Eigen::Vector3d centre_O{0, 0, 0};  ///< for culling: centre of the vertices, obstacle frame
  double reach = 0;                 ///< max horizontal distance of a vertex from centre_O [m]
  Polygon fixed;                    ///< static obstacles: the polygon, computed once
};

struct PlanarWorld {
  PlanarRobot robot;
  std::vector<const Obstacle*> obstacles;  ///< the scene's, then the moving bodies
  std::vector<PlanarShape> shapes;         ///< those whose height range can meet the robot's
  Eigen::Vector2d lower{-kInfinity, -kInfinity}, upper{kInfinity, kInfinity};  ///< position limits [m]
  Eigen::Vector2d q0{0, 0};                ///< the robot's (x, y) at the reference pose [m]
  /// Planar coordinates of a world point: q0 + ((W − reference)·e_x, (W − reference)·e_y).
  Eigen::Vector2d to_planar(const Eigen::Vector3d& W) const;
};
/// The world of task `task`; `moving_bodies` must outlive it.
PlanarWorld make_planar_world(const Scene& scene, int task, const PlanarRobot& robot,
                              const std::vector<Obstacle>& moving_bodies);

/// A shape's polygon at time t [s], and whether its height range meets the robot's then;
/// `prism_at_centre` says whether it is a vertical prism across the robot's reference height
/// (what the braking proof may use).
struct ShapeAt {
  Polygon polygon;
  bool meets = false;
  bool prism_at_centre = false;
  Eigen::Vector2d centre{0, 0};  ///< planar centre for culling
  double reach = 0;
};
void shape_at(const PlanarWorld& world, const PlanarShape& shape, double t, ShapeAt& out);
/// The same at the obstacle's pose X_WO (its pose at some t), for callers that cull by the
/// shape's centre (X_WO·centre_O, within `reach`) before paying for the polygon.
void shape_at(const PlanarWorld& world, const PlanarShape& shape, const Pose& X_WO, ShapeAt& out);

}  // namespace tvplan::dkp_detail
