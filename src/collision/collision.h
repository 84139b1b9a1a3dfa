// tvplan — the collision world of one robot among the obstacles of a scene (chapter 7).
//
// CollisionWorld is immutable, built once from a Scene and a robot index: one FCL
// BVHModel<OBBRSSd> per link (all shapes of a link merged, in the link frame) and per obstacle
// (in the obstacle frame), shared read-only. CollisionData is the per-query scratch (FCL
// collision objects, requests, results, traversal stack); one per thread.
//
// A query starts with place_bodies(world, data, X_WL, t), which puts the links at the poses
// X_WL (KinematicsData::X_WL) and every obstacle at its pose X_WO(t); the queries then read
// `data`.
//
// The obstacles of the world are the scene's obstacles followed by the moving bodies given to
// make_collision_world(): bodies whose pose comes from code (an ObstacleMotion with its speed
// bound σ), such as the links of another robot following its planned trajectory
// (moving_bodies/moving_bodies.h). Every query treats them exactly like obstacles moving by
// formula. Frames: X_AB is the pose of B in A (FCL's monogram notation); W is the world.
//
// Only mesh–mesh pairs exist here (every shape is a TriangleMesh), and FCL supports mesh–mesh
// OBBRSS collision and distance; make_collision_world() refuses any other geometry type, so
// an unsupported pair can never be reported as "no collision".
//
// Meshes are surfaces: a body wholly inside another is not a collision (FCL does the same).
// The planner relies on free start and goal configurations for this (section 7.2).
#pragma once

#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>
#include <fcl/narrowphase/distance_request.h>
#include <fcl/narrowphase/distance_result.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "collision/detail/triangle.h"
#include "model/model.h"

namespace tvplan {

namespace detail {
struct MeshGeometry;
/// A node pair waiting in the best-first search of the rating, with its lower bound [m].
struct QueuedPair {
  double bound;
  int partner, node_a, node_b;
};
/// Scratch of the descents (one per thread): the stack of node pairs, and B's triangles placed
/// in A's frame with their boxes for the pair-by-pair search of small meshes.
struct TraversalScratch {
  std::vector<std::pair<int, int>> stack;
  std::vector<PreparedTriangle> placed;
  std::vector<Eigen::AlignedBox3d> placed_boxes;
  std::vector<double> placed_bounds;
  /// B's tree nodes placed in A's frame by one descent (R0·axis, R0·centre + T0), each computed
  /// when first met: a node of B meets many of A's. `node_stamp[j] == descent` marks node j as
  /// placed by the current descent, so nothing is cleared between descents.
  struct PlacedNode {
    Eigen::Matrix3d axis;
    Eigen::Vector3d centre;
  };
  std::vector<PlacedNode> placed_nodes;
  std::vector<unsigned> node_stamp;
  unsigned descent = 0;
  /// B's triangles placed in A's frame and prepared by one descent, with their boxes, each
  /// made when first met (stamped as the nodes): a triangle of B meets many of A's.
  struct PlacedLeaf {
    PreparedTriangle triangle;
    Eigen::AlignedBox3d box;
  };
  std::vector<PlacedLeaf> placed_leaves;
  std::vector<unsigned> leaf_stamp;
};
}  // namespace detail

/// A body of the collision world: a link of the robot or an obstacle of the scene.
struct BodyId {
  enum class Kind { Link, Obstacle };
  Kind kind = Kind::Link;
  int index = -1;  ///< into RobotModel::links or CollisionWorld::obstacles
  static BodyId link(int i) { return {Kind::Link, i}; }
  static BodyId obstacle(int i) { return {Kind::Obstacle, i}; }
  bool operator==(const BodyId& o) const { return kind == o.kind && index == o.index; }
  bool operator!=(const BodyId& o) const { return !(*this == o); }
};

/// A link of the robot against another body (an obstacle or another link).
struct CollisionPair {
  int link = -1;
  BodyId other;
};

/// Collision data of one link, fixed at construction.
struct LinkCollisionGeometry {
  std::string name;
  std::shared_ptr<const detail::MeshGeometry> mesh; ///< null if the link has no triangles
  Eigen::Vector3d collision_centre = Eigen::Vector3d::Zero(); ///< o_l [m], link frame (section 7.2)
  double extension = 0;      ///< r_l = max |v − o_l| over the link's vertices [m] (section 7.2)
  double vertex_radius = 0;  ///< max |v| about the link frame origin [m] (link-chain bound, 7.3)
  /// Reference points x_l, y_l, z_l in the link frame (section 6.3 / 7.3): the origin, the
  /// per-axis extension (max |v_x|, max |v_y|, max |v_z|) and its mirror (−, −, +).
  std::array<Eigen::Vector3d, 3> reference_points;
  /// The link's triangles by increasing distance of their boxes from o_l (ties by index), and
  /// those distances: the pair-by-pair search of C_l visits them nearest o_l first and stops
  /// where they cannot improve on the best value (section 7.2's best-first search).
  std::vector<int> triangles_near_centre;
  std::vector<double> centre_distances;
  int parent = -1;  ///< parent link, −1 for the base
  /// The link's subtree in the pre-order of the link tree: link k is l or a descendant of l
  /// exactly when subtree_begin ≤ preorder(k) < subtree_end, preorder(k) being k's subtree_begin.
  int subtree_begin = 0, subtree_end = 0;
  /// The obstacles this link is tested against, ascending: those with triangles that
  /// RobotModel::obstacle_collision_excluded does not exclude (empty for a link without
  /// triangles). Every query over link × obstacle pairs goes through this list.
  std::vector<int> tested_obstacles;
};

/// Collision data of one obstacle (of the scene, or a moving body), fixed at construction.
struct ObstacleCollisionGeometry {
  std::string name;
  std::shared_ptr<const ObstacleMotion> motion; ///< X_WO(t), never null
  std::shared_ptr<const detail::MeshGeometry> mesh; ///< null if the obstacle has no triangles
  double radius = 0;          ///< e_O: max distance of a vertex from the obstacle frame origin [m] (section 7.3)
  std::array<Eigen::Vector3d, 3> reference_points; ///< as for links, obstacle frame [m]
  bool is_static = true;
  MaxSpeed sigma;             ///< σ of section 4.2
};

/// The self-collision pairs of a robot: link pairs (a < b), both with triangles, not excluded,
/// in increasing (a, b). Kept as the links with triangles and the sorted exclusions, not as a
/// list: a robot of n links has up to n²/2 pairs, and `tvplan check` never walks them all.
/// Pair k of the walk is self test k (num_test_outcomes).
class SelfPairs {
 public:
  SelfPairs() = default;
  /// has_mesh: per link; excluded: pairs (a < b), sorted, without repeats.
  SelfPairs(std::vector<char> has_mesh, std::vector<std::pair<int, int>> excluded);
  /// Forward walk over the pairs, as (a, b).
  class Iterator {
   public:
    std::pair<int, int> operator*() const { return {a_, b_}; }
    Iterator& operator++();
    bool operator!=(const Iterator& o) const { return a_ != o.a_ || b_ != o.b_; }

   private:
    friend class SelfPairs;
    Iterator(const SelfPairs* pairs, int a, int b) : pairs_(pairs), a_(a), b_(b) {}
    void skip_excluded();  ///< moves on while (a, b) is not a pair
    const SelfPairs* pairs_ = nullptr;
    int a_ = 0, b_ = 0;
    size_t excluded_ = 0;  ///< the first exclusion not below (a, b)
  };
  Iterator begin() const;
  Iterator end() const { return {this, num_links(), num_links()}; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool contains(int a, int b) const;        ///< (a, b) in either order is a pair
  bool excluded(int a, int b) const;        ///< (a, b) in either order is excluded
  int num_links() const { return static_cast<int>(from_.size()) - 1; }

 private:
  std::vector<int> from_{0};  ///< per i in [0, n]: the first link ≥ i with triangles, else n
  std::vector<std::pair<int, int>> excluded_;
  size_t size_ = 0;
};

/// The immutable collision world of robot `robot` of `scene`. The scene must outlive it.
struct CollisionWorld {
  const Scene* scene = nullptr;
  int robot = 0;
  std::vector<LinkCollisionGeometry> links;
  /// The scene's obstacles (index o < num_scene_obstacles is Scene::obstacles[o]), then the
  /// moving bodies given to make_collision_world, in their order.
  std::vector<ObstacleCollisionGeometry> obstacles;
  int num_scene_obstacles = 0;
  SelfPairs self_pairs;  ///< link pairs tested for self-collision
  std::vector<int> link_order;                 ///< links base → tips (parents before children)
  const RobotModel& robot_model() const { return scene->robots[static_cast<size_t>(robot)]; }
  int num_links() const { return static_cast<int>(links.size()); }
  int num_obstacles() const { return static_cast<int>(obstacles.size()); }
};

/// Whether link k's triangles count for the link value C_l (section 7.2: the environment minus
/// the link itself and its following links): k ≠ l has triangles, is not a descendant of l and
/// the pair is not excluded. The planner visits the partners of l in increasing k.
bool rates_against(const CollisionWorld& world, int l, int k);

/// Builds the world of robot `robot` among the scene's obstacles and `moving_bodies` (each with
/// a motion and a σ that bounds it, as for the scene's obstacles; see moving_bodies.h for the
/// links of other robots). The robot's obstacle_collision_excluded pairs are left out of every
/// test (moving bodies are never excluded). Throws InputError (naming the shape's source line)
/// for malformed meshes, a body without motion, an exclusion outside the robot or the scene,
/// or a bad robot index.
CollisionWorld make_collision_world(const Scene& scene, int robot, std::vector<Obstacle> moving_bodies = {});

/// Per-query scratch: FCL objects, requests and results, placements of all bodies.
struct CollisionData {
  std::vector<Pose> X_WL;  ///< link poses of the current placement
  std::vector<Pose> X_WO;  ///< obstacle poses at time t
  double t = 0;            ///< [s]
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> link_objects;     ///< null for links without triangles
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacle_objects; ///< null for obstacles without triangles
  fcl::CollisionRequestd collision_request;
  fcl::CollisionResultd collision_result;
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
  detail::TraversalScratch stack;          ///< tree-descent scratch
  std::vector<detail::QueuedPair> queue;   ///< best-first scratch of the rating
  /// Temporal coherence of free_with_safety_distances: per tested pair (link × obstacle, then
  /// the self pairs) the triangle pair that last proved it too close, tried first next time.
  /// Successive tests are of nearby placements (the halves of a bisection, the next move), so
  /// a close pair usually stays close; a hit decides "too close" without a descent. Only the
  /// order of the search changes, never its answer.
  /// Sized by the first test that uses it (a world of many links that is only checked never
  /// needs it).
  std::vector<std::pair<int, int>> witness;
  /// The same for the link rating C_l (rate_configuration): per link × (obstacles, then links)
  /// the triangle pair last found intersecting or nearest. Tried first, it bounds the searches
  /// from the start; their results (the minima of 7.2) are the same. Sized by the first rating.
  std::vector<std::pair<int, int>> rating_witness;
  /// world.self_pairs as a list (list_self_pairs), for the walks of every
  /// free_with_safety_distances call. Made by the first test that needs it.
  std::vector<std::pair<int, int>> self_pair_list;
  long long triangle_tests = 0;            ///< leaf pairs examined by the safety-distance and rating descents
  long long descents = 0;                  ///< tree descents begun by the safety-distance tests
  /// Whether link_objects and obstacle_objects stand at X_WL and X_WO (place_bodies leaves that
  /// to the queries that use FCL: the safety-distance tests and the rating read the poses).
  bool fcl_objects_placed = false;
  /// The obstacles' poses by time, as place_bodies evaluated them: a direct-mapped cache (a
  /// time's slot from its bits; a new time overwrites the slot's), every slot's poses in one
  /// block, so that placing allocates nothing once the block is made. A section's bisection
  /// visits the same times whenever a move leaves its span as it was. A hit returns exactly
  /// what the motion gives at that time, so the cache changes no answer, only the work.
  /// It starts with kObstaclePoseFirstSlots slots and doubles (emptied) after four placements
  /// per slot, up to kObstaclePoseCacheBytes of poses and kObstaclePoseSlots slots: a short
  /// run touches little memory (fresh pages are dear here), a long one gets the whole cache.
  std::vector<double> pose_slot_t;       ///< the time held by each slot (NaN: none)
  std::vector<Pose> pose_slots;          ///< slot k's poses at [k·n, (k+1)·n), n obstacles
  long long pose_placements = 0;         ///< placements since the cache was last sized
  static constexpr size_t kObstaclePoseFirstSlots = 64;
  static constexpr size_t kObstaclePoseSlots = size_t{1} << 16;
  static constexpr size_t kObstaclePoseCacheBytes = size_t{1} << 20;
};
CollisionData make_collision_data(const CollisionWorld& world);

/// Places the links at X_WL (size num_links) and every obstacle at X_WO(t).
void place_bodies(const CollisionWorld& world, CollisionData& data, const std::vector<Pose>& X_WL, double t);

/// Yes/no collision of the placed bodies: every link against its tested obstacles, and the
/// self-collision pairs (FCL collide, early exit). If `first` is given it receives the first
/// colliding pair found (links base → tips).
bool in_collision(const CollisionWorld& world, CollisionData& data, CollisionPair* first = nullptr);

/// Every colliding pair of the placed bodies (for messages and tests), in for-each-pair order.
std::vector<CollisionPair> colliding_pairs(const CollisionWorld& world, CollisionData& data);

/// Safety distances of one static test (section 7.3): the pair (link l, obstacle o) must be
/// farther apart than link[l] + obstacle[o], the pair of links (a, b) farther than
/// link[a] + link[b]. Static obstacles normally carry 0.
struct SafetyDistanceSet {
  std::vector<double> link;     ///< [m], one per link
  std::vector<double> obstacle; ///< [m], one per obstacle
};

/// The outcomes of the tests one free_with_safety_distances call makes: entry l (< num_links)
/// for link l against the obstacles — the first obstacle (in index order) it is too close to,
/// or kFreeOutcome; entry num_links + k for self pair k — 0 too close, or kFreeOutcome. Entries
/// of tests not made hold kUnknownOutcome.
using TestOutcome = std::int16_t;
constexpr TestOutcome kUnknownOutcome = -2;
constexpr TestOutcome kFreeOutcome = -1;
inline size_t num_test_outcomes(const CollisionWorld& world) { return world.links.size() + world.self_pairs.size(); }

/// What free_with_safety_distances tests (in the manner of FCL's CollisionRequest). The
/// defaults test every link and stop at the first pair too close.
struct SafetyDistanceRequest {
  SafetyDistanceSet distances;  ///< required, sized for the world
  /// Per link (size num_links): 1 tests the link. Pairs of an active with an inactive link are
  /// skipped (the caller proved them free). Empty (default): every link is active.
  std::vector<char> active;
  /// false (default): stop at the first pair too close. true: decide every active link
  /// (SafetyDistanceResult::link_free).
  bool decide_every_link = false;
  /// Return the outcome of every test made or taken (SafetyDistanceResult::outcomes); needs
  /// decide_every_link. Default false.
  bool record_outcomes = false;
  /// Outcomes the caller knows (the same bodies at the same poses with the same distances):
  /// entries that are not kUnknownOutcome are taken as the results of those tests, which are
  /// then not made. Empty (default): none known; else needs record_outcomes and one entry per
  /// test (num_test_outcomes).
  std::vector<TestOutcome> known_outcomes;
};

/// What free_with_safety_distances found (in the manner of FCL's CollisionResult). Its
/// buffers keep their capacity from call to call: a result reused in a loop allocates once.
struct SafetyDistanceResult {
  bool free = true;  ///< every tested pair is farther apart than its safety distance
  /// With decide_every_link: per link, whether it is free (inactive links: 1); else empty.
  std::vector<char> link_free;
  /// The first pair found too close (link −1 when free).
  CollisionPair blocking;
  /// With record_outcomes: the outcome of every test made or taken (kUnknownOutcome for
  /// tests not made); obstacles beyond the range of TestOutcome are not recorded. Else empty.
  std::vector<TestOutcome> outcomes;
};

/// "Free with safety distances" (section 7.2) by descending the bounding-volume trees; never
/// calls fcl::distance. Fills `result` and returns result.free. Throws InputError for a
/// request sized for another world or asking for outcomes without decide_every_link.
bool free_with_safety_distances(const CollisionWorld& world, CollisionData& data, const SafetyDistanceRequest& request,
                                SafetyDistanceResult& result);

/// Same, with one safety distance d for every pair (robot against everything).
bool free_with_safety_distance(const CollisionWorld& world, CollisionData& data, double d);

/// At most this many self pairs are listed (list_self_pairs): a robot of n links has up to
/// n²/2, and a list of them all would cost more memory than walking them saves.
constexpr size_t kListedSelfPairs = size_t{1} << 16;
/// Fills `list` with world.self_pairs in order (self test k is entry k) if there are at most
/// kListedSelfPairs of them; leaves it empty otherwise.
void list_self_pairs(const CollisionWorld& world, std::vector<std::pair<int, int>>& list);
/// Calls f(a, b) for self pair k = 0, 1, … (pair (a, b)) until f returns false: from `list`
/// when it holds every pair (SelfPairs' iterator looks up the exclusions at every step), else
/// by the iterator.
template <class F>
void for_each_self_pair(const CollisionWorld& world, const std::vector<std::pair<int, int>>& list, F&& f) {
  if (list.size() == world.self_pairs.size()) {
    for (const auto& [a, b] : list)
      if (!f(a, b)) return;
    return;
  }
  for (const auto& [a, b] : world.self_pairs)
    if (!f(a, b)) return;
}

/// Whether the world tests `pair`: both bodies have triangles and the pair is not excluded
/// (a self pair in self_pairs, a link–obstacle pair in the link's tested_obstacles).
bool is_tested(const CollisionWorld& world, const CollisionPair& pair);

/// One pair: true if `pair.link` and `pair.other` are farther apart than d ≥ 0 (the same
/// descent; for tests and for naming what blocks a link). The pair queries below measure the
/// pair they are given even if the world does not test it (see is_tested).
bool pair_free_with_distance(const CollisionWorld& world, CollisionData& data, const CollisionPair& pair, double d);

/// Every tested pair of the placed bodies that is not farther apart than d ≥ 0 (colliding
/// pairs included), in for-each-pair order: links base → tips against their obstacles, then
/// the self pairs. For `tvplan check`, which names pairs that stay within p. This and
/// colliding_pairs() and minimum_distance() test only the pairs whose world bounding boxes,
/// grown by d, overlap (FCL's dynamic AABB tree as broad phase), so a robot of many links is
/// not tested pair by pair.
std::vector<CollisionPair> pairs_within_distance(const CollisionWorld& world, CollisionData& data, double d);

/// Minimum distance between the placed bodies over all tested pairs (FCL distance; 0 when
/// in collision) [m]. Slow: for tests and reports, never for planning. `closest` gets the pair.
/// Pairs whose bounding boxes are farther apart than the best distance so far are skipped.
double minimum_distance(const CollisionWorld& world, CollisionData& data, CollisionPair* closest = nullptr);

/// Minimum distance of one pair (FCL distance) [m].
double pair_distance(const CollisionWorld& world, CollisionData& data, const CollisionPair& pair);

/// A pair of triangles of a link and another body that intersect or are closer than d.
struct TriangleContact {
  int link_triangle = -1;   ///< index into the link's merged mesh
  int other_triangle = -1;  ///< index into the other body's merged mesh
  bool intersecting = false;
  detail::TriangleIntersection intersection; ///< the intersection segment (or coplanar polygon), world frame
  double distance = 0;      ///< exact triangle distance [m] (0 when intersecting)
};

/// Triangle pairs of `link` against `other` that intersect or are closer than d ≥ 0, with
/// their intersection segments (FCL gives only triangle indices; section 7.2 needs segments).
std::vector<TriangleContact> triangle_contacts(const CollisionWorld& world, CollisionData& data, int link,
                                               BodyId other, double d);

/// The collision rating of the placed configuration with safety distance d (section 7.2):
/// Σ_l Ĉ_l with the per-link value C_l measured from the collision centre o_l and parent
/// propagation. 0 exactly when every link is free with d. `per_link` (optional) receives Ĉ_l.
/// `active` (optional) rates only those links and pairs with other active links; the others
/// count as free (the caller proved them so).
/// `link_values` (optional, size num_links): the per-link values C_l before the parent
/// propagation of Ĉ_l. Entries that are not NaN on entry are taken as known (the caller knows
/// them: the link and every body it is rated against placed as before, with the same d and the
/// same active partners) and not computed; on return every value computed or taken is there
/// (NaN for links not rated: inactive, or rated r_l + d through their parent).
double rate_configuration(const CollisionWorld& world, CollisionData& data, double d,
                          std::vector<double>* per_link = nullptr, const std::vector<char>* active = nullptr,
                          std::vector<double>* link_values = nullptr);

/// "link 'forearm'", "obstacle 'cube'".
std::string body_name(const CollisionWorld& world, BodyId body);
/// "link 'forearm' collides with obstacle 'cube'".
std::string describe(const CollisionWorld& world, const CollisionPair& pair);

}  // namespace tvplan
