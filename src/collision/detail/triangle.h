// tvplan — exact triangle–triangle geometry for the static collision test (section 7.2).
//
// FCL reports which triangles of two meshes touch, but neither their distance nor the
// intersection segment the depth rating needs; these routines supply both. All points are
// given in one common frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace tvplan::detail {

using Vec3 = Eigen::Vector3d;

/// A triangle given by its three vertices [m].
struct Triangle {
  Vec3 v0, v1, v2;
};

/// A triangle with what the plane and intersection tests derive from it alone, computed once
/// where it meets many triangles (a leaf pair's tests, a link's triangles against every pair
/// of a search). The same expressions as the tests would evaluate, so the same answers.
struct PreparedTriangle {
  Triangle t;
  Vec3 n;                   ///< (v1 − v0) × (v2 − v0), unnormalised
  double n_norm = 0;        ///< |n|
  double max_e2 = 0;        ///< the longest edge squared
  double max_edge = 0;      ///< its square root (the scale of the plane tolerance)
  bool degenerate = false;  ///< area below 1e-12 of the longest edge squared (a sliver)
};
PreparedTriangle prepare(const Triangle& t);

/// Closest points of segments [p0, p1] and [q0, q1]; returns the squared distance [m²].
double segment_segment_closest(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, Vec3& on_p, Vec3& on_q);

/// Closest point of triangle t to point p (all seven Voronoi regions; degenerate triangles
/// fall back to their edges). Returns the squared distance [m²].
double point_triangle_closest(const Vec3& p, const Triangle& t, Vec3& on_t);
/// The same for a prepared triangle (its degenerate flag, not computed again).
double point_triangle_closest(const Vec3& p, const PreparedTriangle& t, Vec3& on_t);

/// Closest point of segment [s0, s1] to point p.
Vec3 point_segment_closest(const Vec3& p, const Vec3& s0, const Vec3& s1);

/// The intersection of two triangles: empty, a segment [p[0], p[1]] (p[0] = p[1] for a
/// single point), or — for coplanar triangles — a convex polygon p[0..n-1] (n ≤ 6).
struct TriangleIntersection {
  int num_points = 0;       ///< 0: no intersection
  bool coplanar = false;    ///< true: p[0..n-1] is a polygon in the common plane
  std::array<Vec3, 6> p;
};

/// Computes the intersection of a and b (the segment of section 7.2, fig. 7.5).
TriangleIntersection intersect_triangles(const Triangle& a, const Triangle& b);
TriangleIntersection intersect_triangles(const PreparedTriangle& a, const PreparedTriangle& b);

/// Exact Euclidean distance between two triangles (0 if they intersect) [m].
/// Optional outputs: a closest pair of points (on a, on b).
double triangle_distance(const Triangle& a, const Triangle& b, Vec3* on_a = nullptr, Vec3* on_b = nullptr);
double triangle_distance(const PreparedTriangle& a, const PreparedTriangle& b, Vec3* on_a = nullptr,
                         Vec3* on_b = nullptr);

/// True if triangle_distance(a, b) ≤ d, stopping at the first pair of points within d.
bool triangles_within(const PreparedTriangle& a, const PreparedTriangle& b, double d);

/// True if one triangle lies wholly more than d ≥ 0 beyond the plane of the other (the
/// projections on the two normals, the first two of the seventeen of section 7.2). Cheap;
/// "false" decides nothing.
bool separated_by_planes(const Triangle& a, const Triangle& b, double d);
bool separated_by_planes(const PreparedTriangle& a, const PreparedTriangle& b, double d);

/// separated_by_planes(a, b, d), and where that is false, x = intersect_triangles(a, b): the
/// signed distances to the two planes computed once for both tests (the same values, so the
/// same answers). x is left as it was when the planes separate.
bool separated_by_planes_else_intersect(const PreparedTriangle& a, const PreparedTriangle& b, double d,
                                        TriangleIntersection& x);

/// True if the distance of a and b is greater than d ≥ 0 [m]: cheap plane tests first (the
/// first two of the seventeen projections of section 7.2), the exact distance only if needed.
bool triangles_farther_than(const Triangle& a, const Triangle& b, double d);
/// The same with a already prepared (a body's own triangles: MeshGeometry::prepared).
bool triangles_farther_than(const PreparedTriangle& a, const Triangle& b, double d);
/// The same with both prepared and with their axis-aligned boxes (triangle_box), the same
/// answer: for the leaf pairs of a descent, where each triangle of B meets many of A.
bool triangles_farther_than(const PreparedTriangle& a, const Eigen::AlignedBox3d& box_a, const PreparedTriangle& b,
                            const Eigen::AlignedBox3d& box_b, double d);

/// Distance from p to the closest point of an intersection (segment or coplanar polygon) [m].
double distance_to_intersection(const Vec3& p, const TriangleIntersection& x);

}  // namespace tvplan::detail
