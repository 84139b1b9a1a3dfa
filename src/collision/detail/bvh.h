// tvplan — descent of two FCL bounding-volume trees with a safety distance (section 7.2).
//
// FCL 0.7 has no security margin and its mesh distance is slow (API-NOTES), so the test
// "free with safety distance d" descends FCL's OBBRSS trees itself: the separating-axis test
// of Gottschalk et al. on the oriented boxes, with d added to the projected radii, stopping at
// the first axis whose gap exceeds d; at the leaves an exact triangle distance > d.
#pragma once

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/math/bv/OBBRSS.h>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "collision/collision.h"
#include "collision/detail/triangle.h"
#include "model/model.h"

namespace tvplan::detail {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

/// The geometry of one link or obstacle: all its shapes merged into one mesh in the body frame.
struct MeshGeometry {
  std::shared_ptr<Bvh> bvh;                          ///< FCL tree, shared read-only by every query
  std::vector<Vec3> vertices;                        ///< [m], body frame (same order as the tree's)
  std::vector<Eigen::Vector3i> triangles;            ///< same order as the tree's primitives
  std::vector<int> triangle_shape;                   ///< shape index of each triangle (for messages)
  std::vector<Eigen::AlignedBox3d> triangle_boxes;   ///< box of each triangle, body frame
  std::vector<PreparedTriangle> prepared;            ///< each triangle with its normal etc., body frame
  Vec3 sphere_centre = Vec3::Zero();                 ///< bounding sphere of all vertices, body frame [m]
  double sphere_radius = 0;                          ///< [m]
  /// A body of several shapes also has one geometry per shape (its triangles are those from
  /// `first` on, in the body frame): the safety-distance test descends their trees one by one.
  /// A merged tree's upper boxes enclose several shapes (the walls of a room, the five boxes of
  /// puma-trap's horseshoe) and rarely separate from a link between them; each shape's own
  /// box does. Empty for a body of one shape.
  struct Part {
    std::shared_ptr<const MeshGeometry> geometry;
    int first = 0;
  };
  std::vector<Part> parts;
  /// A body (or part) of one box shape: its pose in the body frame and half-extents [m], and
  /// FCL's box for GJK. Two boxes are decided by their exact distance (box_pair_answer), not
  /// triangle by triangle. (Cylinders and spheres are convex too, but GJK on their many
  /// vertices costs more than their triangles.)
  struct BoxShape {
    Pose X_BS;
    Pose X_SB;     ///< X_BS⁻¹
    bool aligned;  ///< X_BS does not rotate: the box's axes are the body's
    Vec3 half;
    std::shared_ptr<const fcl::Boxd> fcl_box;
  };
  std::optional<BoxShape> box;
  /// A body (or part) of one box, cylinder or sphere shape: a convex solid that contains all
  /// its triangles (the tessellations are circumscribed, model/tessellate.cpp; the sizes here
  /// are measured from the vertices, so they hold whatever the tessellation), in the body
  /// frame. convex_bounds_apart uses it.
  struct ConvexBound {
    Shape::Kind kind = Shape::Kind::Box;  ///< Box, Cylinder or Sphere
    Pose X_BS;
    Vec3 half;  ///< [m] Box: half-extents; Cylinder: (radius, radius, half length); Sphere: radius ×3
  };
  std::optional<ConvexBound> convex;
  Triangle triangle(int i) const {
    const Eigen::Vector3i& t = triangles[static_cast<size_t>(i)];
    return {vertices[static_cast<size_t>(t[0])], vertices[static_cast<size_t>(t[1])],
            vertices[static_cast<size_t>(t[2])]};
  }
};

/// True if the bounding spheres of a (at X_WA) and b (at X_WB) are farther apart than d [m].
inline bool spheres_apart(const MeshGeometry& a, const Pose& X_WA, const MeshGeometry& b, const Pose& X_WB, double d) {
  return ((X_WA * a.sphere_centre) - (X_WB * b.sphere_centre)).norm() - a.sphere_radius - b.sphere_radius > d;
}

/// Builds the tree of the merged shapes (vertices transformed by each shape's X_FS).
/// Returns null if the shapes hold no triangle. Throws InputError on malformed meshes.
std::shared_ptr<const MeshGeometry> build_geometry(const std::vector<Shape>& shapes, const std::string& owner);

/// Triangle i of B placed in A's frame by X_AB = (R0, T0), as every descent places its leaves
/// (the same operations, so the same rounding wherever a pair is looked at).
inline Triangle placed_triangle(const MeshGeometry& B, int i, const Eigen::Matrix3d& R0, const Vec3& T0) {
  Triangle t = B.triangle(i);
  t.v0 = R0 * t.v0 + T0;
  t.v1 = R0 * t.v1 + T0;
  t.v2 = R0 * t.v2 + T0;
  return t;
}

/// The axis-aligned box of a triangle.
Eigen::AlignedBox3d triangle_box(const Triangle& t);

/// Triangle ib of B placed in A's frame by X_AB = (R0, T0) and prepared, with its box: made
/// once per descent (TraversalScratch::PlacedLeaf; to be called within a descent of B).
inline const TraversalScratch::PlacedLeaf& placed_leaf(const MeshGeometry& B, int ib, const Eigen::Matrix3d& R0,
                                                       const Vec3& T0, TraversalScratch& scratch) {
  TraversalScratch::PlacedLeaf& leaf = scratch.placed_leaves[static_cast<size_t>(ib)];
  if (scratch.leaf_stamp[static_cast<size_t>(ib)] != scratch.descent) {
    leaf.triangle = prepare(placed_triangle(B, ib, R0, T0));
    leaf.box = triangle_box(leaf.triangle.t);
    scratch.leaf_stamp[static_cast<size_t>(ib)] = scratch.descent;
  }
  return leaf;
}

/// The triangles of a witness pair w = (index in A, index in B), both in A's frame; false if w
/// names no pair of these meshes (none recorded yet: (−1, −1)).
inline bool witness_triangles(const MeshGeometry& A, const MeshGeometry& B, std::pair<int, int> w,
                              const Eigen::Matrix3d& R0, const Vec3& T0, Triangle& ta, Triangle& tb) {
  if (w.first < 0 || w.second < 0 || w.first >= static_cast<int>(A.triangles.size()) ||
      w.second >= static_cast<int>(B.triangles.size()))
    return false;
  ta = A.triangle(w.first);
  tb = placed_triangle(B, w.second, R0, T0);
  return true;
}

/// Counters of one descent (for benchmarks and tests).
struct TraversalCounters {
  long long triangle_tests = 0; ///< leaf pairs whose boxes were not separated
  long long descents = 0;       ///< tree descents begun (free_with_distance)
  void add(const TraversalCounters& o) {
    triangle_tests += o.triangle_tests;
    descents += o.descents;
  }
};

/// Pairs of meshes with at most this many triangle pairs are searched pair by pair (with box
/// tests per triangle) rather than by descending their trees: for a box against a box (144
/// pairs) the node tests cost more than the triangle tests they spare.
constexpr size_t kPairwiseLimit = 4096;
inline bool pairwise(const MeshGeometry& A, const MeshGeometry& B) {
  return A.triangles.size() * B.triangles.size() <= kPairwiseLimit;
}

/// Pairs of meshes searched pair by pair also for the first intersection and the nearest pair
/// (C_l's steps 1 and 2a): at most a box against a box. Larger pairs, such as a sphere against
/// a box, are cheaper by their trees there.
constexpr size_t kSmallPairLimit = 144;
inline bool small_pair(const MeshGeometry& A, const MeshGeometry& B) {
  return A.triangles.size() * B.triangles.size() <= kSmallPairLimit;
}

/// The largest gap between two boxes along an axis: a lower bound on the distance of anything
/// inside them (0 if they overlap).
inline double box_gap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return std::max(0.0, ((a.min() - b.max()).cwiseMax(b.min() - a.max())).maxCoeff());
}

/// Pair-by-pair search nearest a point first: f(ia, ib, ta, tb) (prepared triangles in A's frame) for
/// the triangle pairs of A and B whose boxes are at most `d` apart, A's triangles taken in
/// `order_a` (increasing `bound_a`, a lower bound of what a pair with that triangle can give)
/// until the bound reaches `limit`, and B's skipped where their placed box — or, when `limit`
/// is finite at the start, the placed triangle itself, less 10⁻⁹ of the scale for rounding —
/// lies at least `limit` from the point p (in A's frame); f returns false to stop. `limit` is
/// read for every pair, so f may lower it.
template <class F>
void for_each_pair_nearest(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d,
                           const std::vector<int>& order_a, const std::vector<double>& bound_a, const Vec3& p,
                           const double& limit, TraversalScratch& scratch, F&& f);

/// True if A and B are both boxes (MeshGeometry::box) and the separating-axis test of the true
/// boxes shows them farther apart than d + 10⁻¹² m (B placed in A's frame by X_AB): then no
/// triangle pair of theirs is within d, whatever the rounding of the triangle tests.
bool boxes_apart(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d);

/// True if A and B both have convex bounds (MeshGeometry::convex) and some direction shows the
/// bounds' projections more than d + 10⁻¹² m apart (B placed in A's frame by X_AB): then every
/// triangle pair of theirs is farther apart than d (a certificate in the manner of
/// box_pair_answer's Free). The directions tried are the line of the centres and the axes of
/// the boxes and cylinders (a face normal separates a link from a wall): a few dot products,
/// where descending a cylinder's tree along a wall it keeps clear of visits many node pairs.
/// (GJK's direction was tried too and cost more than the descents it spared on puma-trap.)
bool convex_bounds_apart(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d);

/// True if A and B are both boxes, d > 10⁻¹² m, and a corner of one box lies within
/// d − 10⁻¹² m of the other box (B placed in A's frame by X_AB): a pair of points of the two
/// solids closer than d, which with the solids shown disjoint is box_pair_answer's TooClose.
bool box_corner_within(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d);

/// What the exact distance of two boxes decides about "farther apart than d".
enum class BoxPairAnswer { Free, TooClose, Unknown };

/// Two boxes (A.box and B.box set), B placed in A's frame by X_AB: Free if they are certainly
/// farther apart than d ≥ 0, TooClose if certainly not, Unknown near the threshold, when they
/// overlap, or when GJK fails (the caller then descends their trees). Certificates, not GJK's
/// word: Free needs an axis along which the boxes' projections are more than d apart (the
/// fifteen of the separating-axis test, then the direction between GJK's nearest points) — a
/// lower bound on the distance; TooClose needs two points (in the boxes) closer than d — a
/// corner of one and its nearest point of the other (box_corner_within), else GJK's — and
/// such an axis proving the solids disjoint. Solids the fifteen axes do not show disjoint are
/// Unknown without GJK. The distance of disjoint solids is that of
/// their surfaces, which the triangle test measures; a margin of 10⁻¹² m either side of d
/// leaves the rounding to the triangle test, so the answer is the triangle test's.
BoxPairAnswer box_pair_answer(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d);

/// True if the distance between A and B is greater than d ≥ 0 [m], B placed in A's frame by
/// X_AB. Sound: "true" is only returned when every triangle pair is farther apart than d.
/// `witness` (optional): a triangle pair (index in A, index in B) tried before the descent;
/// if it is within d the answer is false at once. It receives the pair that decided "false"
/// and is left as it was when the answer is true; (−1, −1) for none.
bool free_with_distance(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d,
                        TraversalScratch& scratch, TraversalCounters* counters = nullptr,
                        std::pair<int, int>* witness = nullptr);

/// Calls f(ia, ib, ta, tb) for every triangle pair whose boxes are not separated by d, with
/// both triangles expressed in A's frame. f returns false to stop the descent early.
/// `test_leaf_pairs` false: every pair of leaves whose parents are not separated (see descend).
template <bool test_leaf_pairs = true, class F>
void for_each_near_pair(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d,
                        TraversalScratch& scratch, F&& f);

/// The general descent: node pairs for which skip(obb_a, Rb, cb, eb) is true are not
/// entered (node b placed in A's frame: axes Rb = R0·axis, centre cb = R0·centre + T0,
/// half-extents eb; R0, T0 = X_AB); leaf pairs go to leaf(ia, ib) (triangle indices), which
/// returns false to stop. `skip` may read state that `leaf` changes.
/// `test_leaf_pairs` false: a pair of two leaves goes to `leaf` without `skip` — for a leaf
/// test that is exact and starts with bounds as cheap as the boxes' (for_each_near_pair).
/// `nearer_first`: of the two children of the node split, the one whose box centre is nearer
/// the other node's is entered first (else child 0 first). A search that stops at the first
/// leaf pair too close meets one sooner; a search that visits every pair not separated visits
/// the same pairs either way.
template <bool test_leaf_pairs = true, bool nearer_first = false, class Skip, class Leaf>
void descend(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, TraversalScratch& scratch, Skip&& skip,
             Leaf&& leaf);

/// Distance from point p to box b (0 inside), both in the same frame [m].
inline double point_box_distance(const Vec3& p, const fcl::OBBd& b) {
  const Vec3 local = b.axis.transpose() * (p - b.To);
  return (local.cwiseAbs() - b.extent).cwiseMax(0.0).norm();
}

/// The separating-axis test of two oriented boxes with safety distance d (section 7.2):
/// true if some one of the fifteen axes shows a gap greater than d. R, T place box b in the
/// frame of box a (rotation and centre offset); ea, eb are half-extents.
bool boxes_separated(const Eigen::Matrix3d& R, const Vec3& T, const Vec3& ea, const Vec3& eb, double d);

// ---- implementation of the template --------------------------------------------------------

/// Relative placement of node b in node a, b already placed in A's model frame (Rb = R0·axis,
/// cb = R0·centre + T0).
inline bool placed_nodes_separated(const fcl::OBBd& a, const Eigen::Matrix3d& Rb, const Vec3& cb, const Vec3& eb,
                                   double d) {
  const Vec3 t = cb - a.To;
  return boxes_separated(a.axis.transpose() * Rb, a.axis.transpose() * t, a.extent, eb, d);
}

/// Relative placement of node b in node a, given X_AB of the models (as FCL's OBB overlap does).
inline bool nodes_separated(const fcl::OBBd& a, const fcl::OBBd& b, const Eigen::Matrix3d& R0, const Vec3& T0,
                            double d) {
  const Eigen::Matrix3d Rb = R0 * b.axis;
  const Vec3 cb = R0 * b.To + T0;
  return placed_nodes_separated(a, Rb, cb, b.extent, d);
}

template <bool test_leaf_pairs, bool nearer_first, class Skip, class Leaf>
void descend(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, TraversalScratch& scratch, Skip&& skip,
             Leaf&& leaf) {
  const Eigen::Matrix3d R0 = X_AB.linear();
  const Vec3 T0 = X_AB.translation();
  const Bvh& a = *A.bvh;
  const Bvh& b = *B.bvh;
  // B's nodes placed in A's frame once per descent (TraversalScratch::PlacedNode).
  const size_t nodes_b = static_cast<size_t>(b.getNumBVs());
  if (scratch.node_stamp.size() < nodes_b) {
    scratch.node_stamp.resize(nodes_b, 0);
    scratch.placed_nodes.resize(nodes_b);
  }
  if (scratch.leaf_stamp.size() < B.triangles.size()) {
    scratch.leaf_stamp.resize(B.triangles.size(), 0);
    scratch.placed_leaves.resize(B.triangles.size());
  }
  if (++scratch.descent == 0) {  // the stamps wrapped round: start afresh
    std::fill(scratch.node_stamp.begin(), scratch.node_stamp.end(), 0u);
    std::fill(scratch.leaf_stamp.begin(), scratch.leaf_stamp.end(), 0u);
    scratch.descent = 1;
  }
  const unsigned descent = scratch.descent;
  auto place = [&](int j) -> const TraversalScratch::PlacedNode& {
    TraversalScratch::PlacedNode& placed = scratch.placed_nodes[static_cast<size_t>(j)];
    if (scratch.node_stamp[static_cast<size_t>(j)] != descent) {
      const fcl::OBBd& obb = b.getBV(j).bv.obb;
      placed.axis = R0 * obb.axis;
      placed.centre = R0 * obb.To + T0;
      scratch.node_stamp[static_cast<size_t>(j)] = descent;
    }
    return placed;
  };
  std::vector<std::pair<int, int>>& stack = scratch.stack;
  stack.clear();
  stack.emplace_back(0, 0);
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const auto& na = a.getBV(i);
    const auto& nb = b.getBV(j);
    // BVNodeBase: first_child < 0 marks a leaf holding primitive −(first_child + 1); inner
    // nodes have children first_child and first_child + 1 (isLeaf / primitiveId / leftChild).
    const bool leaf_a = na.first_child < 0, leaf_b = nb.first_child < 0;
    if (test_leaf_pairs || !leaf_a || !leaf_b) {
      const TraversalScratch::PlacedNode& placed = place(j);
      if (skip(na.bv.obb, placed.axis, placed.centre, nb.bv.obb.extent)) continue;
    }
    if (leaf_a && leaf_b) {
      const int ia = -(na.first_child + 1), ib = -(nb.first_child + 1);
      if (!leaf(ia, ib)) return;
      continue;
    }
    // Split the larger box (section 7.2: "each child of the larger box is tested against the
    // smaller box"); a leaf cannot be split. The stack is last-in first-out.
    const bool split_a = !leaf_a && (leaf_b || na.bv.obb.extent.squaredNorm() > nb.bv.obb.extent.squaredNorm());
    // The two node pairs of the split, entered `first` then `second`.
    std::pair<int, int> first{i, nb.first_child}, second{i, nb.first_child + 1};
    if (split_a) {
      first = {na.first_child, j};
      second = {na.first_child + 1, j};
    }
    if constexpr (nearer_first) {
      const bool swap =
          split_a ? (a.getBV(second.first).bv.obb.To - place(j).centre).squaredNorm() <
                        (a.getBV(first.first).bv.obb.To - place(j).centre).squaredNorm()
                  : (place(second.second).centre - na.bv.obb.To).squaredNorm() <
                        (place(first.second).centre - na.bv.obb.To).squaredNorm();
      if (swap) std::swap(first, second);
    }
    stack.push_back(second);
    stack.push_back(first);
  }
}

template <bool test_leaf_pairs, class F>
void for_each_near_pair(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d,
                        TraversalScratch& scratch, F&& f) {
  const Eigen::Matrix3d R0 = X_AB.linear();
  const Vec3 T0 = X_AB.translation();
  descend<test_leaf_pairs>(
      A, B, X_AB, scratch,
      [d](const fcl::OBBd& a, const Eigen::Matrix3d& Rb, const Vec3& cb, const Vec3& eb) {
        return placed_nodes_separated(a, Rb, cb, eb, d);
      },
      [&](int ia, int ib) { return f(ia, ib, A.triangle(ia), placed_triangle(B, ib, R0, T0)); });
}

template <class F>
void for_each_pair_nearest(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d,
                           const std::vector<int>& order_a, const std::vector<double>& bound_a, const Vec3& p,
                           const double& limit, TraversalScratch& scratch, F&& f) {
  const Eigen::Matrix3d R0 = X_AB.linear();
  const Vec3 T0 = X_AB.translation();
  const int nb = static_cast<int>(B.triangles.size());
  scratch.placed.resize(static_cast<size_t>(nb));
  scratch.placed_boxes.resize(static_cast<size_t>(nb));
  scratch.placed_bounds.resize(static_cast<size_t>(nb));
  Eigen::AlignedBox3d all;  // of B's placed triangles
  // A search with a finite limit (C_l's step 2b) skips most of B's triangles by their exact
  // distance from p, which a wall's placed boxes bound loosely; the others only need the box.
  const bool exact = limit < kInfinity;
  const double rounding = 1e-9 * (1 + p.cwiseAbs().maxCoeff());
  for (int ib = 0; ib < nb; ++ib) {
    const size_t k = static_cast<size_t>(ib);
    scratch.placed[k] = prepare(placed_triangle(B, ib, R0, T0));
    scratch.placed_boxes[k] = triangle_box(scratch.placed[k].t);
    scratch.placed_bounds[k] = scratch.placed_boxes[k].exteriorDistance(p);
    if (exact) {
      Vec3 on_t;
      scratch.placed_bounds[k] = std::max(scratch.placed_bounds[k],
                                          std::sqrt(point_triangle_closest(p, scratch.placed[k], on_t)) - rounding);
    }
    all.extend(scratch.placed_boxes[k]);
  }
  for (size_t n = 0; n < order_a.size(); ++n) {
    const int ia = order_a[n];
    if (bound_a[n] >= limit) return;  // and every later triangle of A
    const Eigen::AlignedBox3d& box = A.triangle_boxes[static_cast<size_t>(ia)];
    if (box_gap(box, all) > d) continue;
    const PreparedTriangle& ta = A.prepared[static_cast<size_t>(ia)];
    for (int ib = 0; ib < nb; ++ib) {
      const size_t k = static_cast<size_t>(ib);
      if (scratch.placed_bounds[k] < limit && box_gap(box, scratch.placed_boxes[k]) <= d &&
          !f(ia, ib, ta, scratch.placed[k]))
        return;
    }
  }
}

}  // namespace tvplan::detail
