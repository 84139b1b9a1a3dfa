// C_l of section 7.2 for one link with safety distance d. The OCR'd equations are garbled;
// reconstructed as follows (o = collision centre o_l, r_l = extension, d_r = triangle distance):
//   c_o(a, b) = min over the intersection segment of |s − o|      if a and b intersect
//             = max_i |v_{a,i} − o| + d_r(a, b)                   if 0 < d_r(a, b) < d
//             = ∞                                                 otherwise
//   C_l = r_l + d − min_{a,b} c_o(a, b)   if some triangle pair of l intersects
//       = d − min_{a,b} d_r(a, b)         else, if some pair is closer than d
//       = 0                               else.
// The "+ d_r" sign is the one that makes a near pair rate lower the farther apart it is; we take
// the closest point of the segment to o rather than its nearer end point (the same for the
// usual segment, and continuous as the segment slides). Intersections rate ≥ d (c ≤ r_l), near
// misses in (0, d): deeper collisions rate higher.
#include "collision/detail/link_value.h"

#include <algorithm>

#include "collision/detail/bvh.h"

namespace tvplan::detail {

namespace {

/// A body whose triangles count for C_l: an obstacle or a rating partner. A body of several
/// shapes is a partner per shape (MeshGeometry::parts, as in the safety-distance test): each
/// shape's own spheres and boxes. The minima are the same.
struct Partner {
  const MeshGeometry* mesh;      ///< the body, or one of its shapes
  const MeshGeometry* body;      ///< the whole body: the witness's triangle indices are its
  int first;                     ///< index in `body` of mesh's first triangle
  Pose X_LB;
  std::pair<int, int>* witness;  ///< in data.rating_witness
  bool tries_witness;            ///< the first partner of its body (the witness is tried once)
};

bool intersection(const PreparedTriangle& a, const PreparedTriangle& b, TriangleIntersection& x) {
  return !separated_by_planes_else_intersect(a, b, 0, x) && x.num_points > 0;
}

/// The search for C_l of one link: its partners, then the steps of section 7.2.
class LinkValue {
 public:
  LinkValue(const CollisionWorld& world, CollisionData& data, int l, double d, const std::vector<char>* active)
      : world_(world), data_(data), L_(world.links[static_cast<size_t>(l)]), d_(d), o_(L_.collision_centre),
        X_WL_(data.X_WL[static_cast<size_t>(l)]), X_LW_(X_WL_.inverse()) {
    collect_partners(l, active);
  }

  double value() {
    if (partners_.empty()) return 0;
    if (!find_intersection()) return near_miss_value();
    return intersection_value();
  }

 private:
  void collect_partners(int l, const std::vector<char>* active);
  void add_partner(const MeshGeometry* B, const Pose& X_WB, std::pair<int, int>* witness);
  template <class F>
  void for_each_witness(F&& f);
  template <class Leaf>
  void for_each_candidate_pair(const Partner& P, const double& distance, Leaf&& leaf);
  bool find_intersection();
  double near_miss_value();
  double intersection_value();
  double node_bound(int p, int i, int j) const;
  void push(int p, int i, int j);
  void rate_leaf(const Partner& P, int ia, int ib, const PreparedTriangle& pa, const PreparedTriangle& pb);

  const CollisionWorld& world_;
  CollisionData& data_;
  const LinkCollisionGeometry& L_;
  const double d_;
  const Vec3& o_;
  const Pose& X_WL_;
  const Pose X_LW_;
  std::vector<Partner> partners_;
  double min_c_ = kInfinity;  ///< min c_o so far (steps 1 and 2b)
  std::vector<Vec3> o_B_;     ///< o in each partner's frame (step 2b)
};

void LinkValue::collect_partners(int l, const std::vector<char>* active) {
  const size_t num_bodies = world_.obstacles.size() + world_.links.size();
  if (data_.rating_witness.size() != world_.links.size() * num_bodies)
    data_.rating_witness.assign(world_.links.size() * num_bodies, {-1, -1});
  std::pair<int, int>* witness_of_l = &data_.rating_witness[static_cast<size_t>(l) * num_bodies];
  for (int o : L_.tested_obstacles) {
    const size_t ob = static_cast<size_t>(o);
    add_partner(world_.obstacles[ob].mesh.get(), data_.X_WO[ob], witness_of_l + ob);
  }
  for (int k = 0; k < world_.num_links(); ++k)
    if (rates_against(world_, l, k) && (!active || (*active)[static_cast<size_t>(k)]))
      add_partner(world_.links[static_cast<size_t>(k)].mesh.get(), data_.X_WL[static_cast<size_t>(k)],
                  witness_of_l + world_.obstacles.size() + static_cast<size_t>(k));
}

/// A shape farther than d from l (its bounding sphere; or, two boxes, their separating axes)
/// gives no triangle pair within d: not a partner.
void LinkValue::add_partner(const MeshGeometry* B, const Pose& X_WB, std::pair<int, int>* witness) {
  if (!B || spheres_apart(*L_.mesh, X_WL_, *B, X_WB, d_)) return;
  const Pose X_LB = X_LW_ * X_WB;
  if (B->parts.empty()) {
    if (!boxes_apart(*L_.mesh, *B, X_LB, d_)) partners_.push_back({B, B, 0, X_LB, witness, true});
    return;
  }
  bool first_of_body = true;
  for (const MeshGeometry::Part& part : B->parts) {
    if (spheres_apart(*L_.mesh, X_WL_, *part.geometry, X_WB, d_) || boxes_apart(*L_.mesh, *part.geometry, X_LB, d_))
      continue;
    partners_.push_back({part.geometry.get(), B, part.first, X_LB, witness, first_of_body});
    first_of_body = false;
  }
}

/// f(pa, pb) for the recorded witness pair of every partner that tries one (l's triangle and
/// the partner's placed in l's frame).
template <class F>
void LinkValue::for_each_witness(F&& f) {
  for (const Partner& P : partners_) {
    Triangle ta, tb;
    if (!P.tries_witness ||
        !witness_triangles(*L_.mesh, *P.body, *P.witness, P.X_LB.linear(), P.X_LB.translation(), ta, tb))
      continue;
    ++data_.triangle_tests;
    const PreparedTriangle pb = prepare(tb);
    f(L_.mesh->prepared[static_cast<size_t>(P.witness->first)], pb);
  }
}

/// leaf(ia, ib, pa, pb) for the triangle pairs of l and P whose boxes are within `distance`
/// (read as the search goes: the leaf may lower it): small pairs of meshes pair by pair
/// (small_pair), l's triangles nearest o first, larger ones by descending their trees. The
/// leaf returns false to stop.
template <class Leaf>
void LinkValue::for_each_candidate_pair(const Partner& P, const double& distance, Leaf&& leaf) {
  static const double unbounded = kInfinity;
  if (small_pair(*L_.mesh, *P.mesh)) {
    for_each_pair_nearest(*L_.mesh, *P.mesh, P.X_LB, distance, L_.triangles_near_centre, L_.centre_distances, o_,
                          unbounded, data_.stack, leaf);
    return;
  }
  const Eigen::Matrix3d R0 = P.X_LB.linear();
  const Vec3 T0 = P.X_LB.translation();
  descend</*test_leaf_pairs=*/true, /*nearer_first=*/true>(
      *L_.mesh, *P.mesh, P.X_LB, data_.stack,
      [&](const fcl::OBBd& a, const Eigen::Matrix3d& Rb, const Vec3& cb, const Vec3& eb) {
        return placed_nodes_separated(a, Rb, cb, eb, distance);
      },
      [&](int ia, int ib) {
        const PreparedTriangle pb = placed_leaf(*P.mesh, ib, R0, T0, data_.stack).triangle;
        return leaf(ia, ib, L_.mesh->prepared[static_cast<size_t>(ia)], pb);
      });
}

/// Step 1: does any triangle of l intersect? (early exit) This decides which case of C_l
/// applies; the intersections found also bound min c_o for step 2b. Every partner's witness
/// is tried: step 2b leaves there the pair nearest o, so the smallest of them is usually
/// min c_o itself, and the best-first search then only has to confirm it. Small pairs of
/// meshes go l's triangles nearest o first: the first intersection found then also bounds
/// step 2b's search well.
bool LinkValue::find_intersection() {
  bool any = false;
  for_each_witness([&](const PreparedTriangle& pa, const PreparedTriangle& pb) {
    TriangleIntersection x;
    if (!intersection(pa, pb, x)) return;
    any = true;
    min_c_ = std::min(min_c_, distance_to_intersection(o_, x));
  });
  static const double touching = 0;
  for (const Partner& P : partners_) {
    if (any) break;
    if (boxes_apart(*L_.mesh, *P.mesh, P.X_LB, 0)) continue;  // apart: no intersection
    for_each_candidate_pair(P, touching, [&](int ia, int ib, const PreparedTriangle& pa, const PreparedTriangle& pb) {
      ++data_.triangle_tests;
      TriangleIntersection x;
      if (!intersection(pa, pb, x)) return true;
      any = true;
      min_c_ = distance_to_intersection(o_, x);
      *P.witness = {ia, ib + P.first};
      return false;
    });
  }
  return any;
}

/// Step 2a, near misses only: C_l = d − min d_r, a distance search whose bound shrinks as
/// closer pairs turn up (node pairs separated by the current minimum cannot improve it). The
/// witnesses' distances first: the smaller the bound, the less the descents visit.
double LinkValue::near_miss_value() {
  double min_dr = d_;
  bool any_near = false;
  for_each_witness([&](const PreparedTriangle& pa, const PreparedTriangle& pb) {
    if (separated_by_planes(pa, pb, min_dr)) return;
    const double dr = triangle_distance(pa, pb);
    if (dr < min_dr) {
      min_dr = dr;
      any_near = true;
    }
  });
  for (const Partner& P : partners_) {
    if (boxes_apart(*L_.mesh, *P.mesh, P.X_LB, min_dr)) continue;  // nothing nearer than min_dr
    for_each_candidate_pair(P, min_dr, [&](int ia, int ib, const PreparedTriangle& pa, const PreparedTriangle& pb) {
      ++data_.triangle_tests;
      if (separated_by_planes(pa, pb, min_dr)) return true;
      const double dr = triangle_distance(pa, pb);
      if (dr < min_dr) {
        min_dr = dr;
        any_near = true;
        *P.witness = {ia, ib + P.first};
      }
      return true;
    });
  }
  return any_near ? d_ - min_dr : 0;
}

/// The lower bound of node pair (i of l, j of partner p) in step 2b: whatever it can
/// contribute, an intersection point or a near pair's far + d_r, lies no nearer o than both
/// boxes, so the larger of the two box distances from o bounds its c.
double LinkValue::node_bound(int p, int i, int j) const {
  const auto& a = L_.mesh->bvh->getBV(i).bv.obb;
  const auto& b = partners_[static_cast<size_t>(p)].mesh->bvh->getBV(j).bv.obb;
  return std::max(point_box_distance(o_, a), point_box_distance(o_B_[static_cast<size_t>(p)], b));
}

bool later(const QueuedPair& x, const QueuedPair& y) { return x.bound > y.bound; }

/// Queues a node pair of step 2b. Node pairs are tested for separation (with d) when found,
/// so only live pairs are queued.
void LinkValue::push(int p, int i, int j) {
  const double lb = node_bound(p, i, j);
  if (lb >= min_c_) return;
  const Partner& P = partners_[static_cast<size_t>(p)];
  if (nodes_separated(L_.mesh->bvh->getBV(i).bv.obb, P.mesh->bvh->getBV(j).bv.obb, P.X_LB.linear(),
                      P.X_LB.translation(), d_))
    return;
  data_.queue.push_back({lb, p, i, j});
  std::push_heap(data_.queue.begin(), data_.queue.end(), later);
}

/// A triangle pair's contribution in step 2b (the leaves of the search): an intersection's
/// nearest point, or a near pair's far + d_r (no better than the best so far if far ≥ min_c).
void LinkValue::rate_leaf(const Partner& P, int ia, int ib, const PreparedTriangle& pa, const PreparedTriangle& pb) {
  ++data_.triangle_tests;
  TriangleIntersection x;
  if (separated_by_planes_else_intersect(pa, pb, d_, x)) return;
  if (x.num_points > 0) {
    const double c = distance_to_intersection(o_, x);
    if (c < min_c_) {
      min_c_ = c;
      *P.witness = {ia, ib + P.first};  // the intersecting pair nearest o so far: tried first next time
    }
    return;
  }
  const Triangle& ta = pa.t;
  const double far = std::max({(ta.v0 - o_).norm(), (ta.v1 - o_).norm(), (ta.v2 - o_).norm()});
  if (far >= min_c_) return;
  const double dr = triangle_distance(pa, pb);
  if (dr < d_) min_c_ = std::min(min_c_, far + dr);
}

/// Step 2b, intersections: C_l = r_l + d − min c_o(a, b), by best-first search (section 7.2:
/// "select the box with the worst possible collision value first … stop if the triangles in
/// a box cannot worsen the rating"). Node pairs are taken in increasing bound, and the search
/// ends when the smallest bound is no better than the best c found. Small pairs of meshes
/// (pairwise) are searched pair by pair, l's triangles nearest o first, skipping the
/// triangles of either body that lie no nearer o than the best c so far: an intersection
/// point lies in both triangles, and a near pair's far + d_r is at least the distance from o
/// of the other triangle's nearest point. The minimum is the same either way.
double LinkValue::intersection_value() {
  std::vector<QueuedPair>& queue = data_.queue;
  queue.clear();
  o_B_.resize(partners_.size());
  for (size_t p = 0; p < partners_.size(); ++p) {
    const Partner& P = partners_[p];
    o_B_[p] = P.X_LB.inverse() * o_;
    if (!pairwise(*L_.mesh, *P.mesh)) {
      push(static_cast<int>(p), 0, 0);
      continue;
    }
    for_each_pair_nearest(*L_.mesh, *P.mesh, P.X_LB, d_, L_.triangles_near_centre, L_.centre_distances, o_, min_c_,
                          data_.stack, [&](int ia, int ib, const PreparedTriangle& ta, const PreparedTriangle& tb) {
                            rate_leaf(P, ia, ib, ta, tb);
                            return true;
                          });
  }
  const Bvh& a = *L_.mesh->bvh;
  while (!queue.empty()) {
    std::pop_heap(queue.begin(), queue.end(), later);
    const QueuedPair q = queue.back();
    queue.pop_back();
    if (q.bound >= min_c_) break;  // every remaining pair has a bound at least this large
    const Partner& P = partners_[static_cast<size_t>(q.partner)];
    const auto& na = a.getBV(q.node_a);
    const auto& nb = P.mesh->bvh->getBV(q.node_b);
    const bool leaf_a = na.first_child < 0, leaf_b = nb.first_child < 0;
    if (leaf_a && leaf_b) {
      const int ia = -(na.first_child + 1), ib = -(nb.first_child + 1);
      rate_leaf(P, ia, ib, L_.mesh->prepared[static_cast<size_t>(ia)],
                prepare(placed_triangle(*P.mesh, ib, P.X_LB.linear(), P.X_LB.translation())));
      continue;
    }
    const bool split_a = !leaf_a && (leaf_b || na.bv.obb.extent.squaredNorm() > nb.bv.obb.extent.squaredNorm());
    if (split_a) {
      push(q.partner, na.first_child, q.node_b);
      push(q.partner, na.first_child + 1, q.node_b);
    } else {
      push(q.partner, q.node_a, nb.first_child);
      push(q.partner, q.node_a, nb.first_child + 1);
    }
  }
  return std::max(0.0, L_.extension + d_ - min_c_);
}

}  // namespace

double link_collision_value(const CollisionWorld& world, CollisionData& data, int l, double d,
                            const std::vector<char>* active) {
  if (!world.links[static_cast<size_t>(l)].mesh) return 0;
  return LinkValue(world, data, l, d, active).value();
}

}  // namespace tvplan::detail
