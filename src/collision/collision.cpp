#include "collision/collision.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cstring>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "collision/detail/bvh.h"
#include "collision/detail/link_value.h"

namespace tvplan {

namespace {

using detail::MeshGeometry;
using detail::spheres_apart;
using detail::Vec3;

std::array<Eigen::Vector3d, 3> reference_points(const MeshGeometry* mesh) {
  // Section 6.3: x = origin, y = (max|v_x|, max|v_y|, max|v_z|), z = (−y_1, −y_2, y_3); the
  // triangle they span stands in for the body when measuring how far it moves.
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  if (mesh)
    for (const Vec3& v : mesh->vertices) y = y.cwiseMax(v.cwiseAbs());
  return {Eigen::Vector3d::Zero(), y, Eigen::Vector3d(-y.x(), -y.y(), y.z())};
}

void check_fcl_type(const MeshGeometry* mesh, const std::string& owner) {
  // The only pair type in the world is OBBRSS mesh against OBBRSS mesh, which FCL supports for
  // collision and distance. Anything else would be silently "no collision" in FCL: refuse it.
  if (mesh && (mesh->bvh->getObjectType() != fcl::OT_BVH || mesh->bvh->getNodeType() != fcl::BV_OBBRSS))
    throw InputError(owner + ": unsupported collision geometry type (only OBBRSS meshes are supported)");
}

bool is_active(const std::vector<char>* active, int l) { return !active || (*active)[static_cast<size_t>(l)]; }

}  // namespace

SelfPairs::SelfPairs(std::vector<char> has_mesh, std::vector<std::pair<int, int>> excluded)
    : from_(has_mesh.size() + 1), excluded_(std::move(excluded)) {
  const int n = static_cast<int>(has_mesh.size());
  from_[static_cast<size_t>(n)] = n;
  size_t with_mesh = 0;
  for (int i = n - 1; i >= 0; --i) {
    const bool m = has_mesh[static_cast<size_t>(i)];
    from_[static_cast<size_t>(i)] = m ? i : from_[static_cast<size_t>(i) + 1];
    with_mesh += m;
  }
  size_ = with_mesh * (with_mesh - (with_mesh > 0)) / 2;
  for (auto [a, b] : excluded_)
    if (a >= 0 && b < n && has_mesh[static_cast<size_t>(a)] && has_mesh[static_cast<size_t>(b)]) --size_;
}

SelfPairs::Iterator SelfPairs::begin() const {
  const int n = num_links(), a = from_[0];
  Iterator it(this, a, a < n ? from_[static_cast<size_t>(a) + 1] : n);
  it.skip_excluded();
  return it;
}

SelfPairs::Iterator& SelfPairs::Iterator::operator++() {
  b_ = pairs_->from_[static_cast<size_t>(b_) + 1];
  skip_excluded();
  return *this;
}

void SelfPairs::Iterator::skip_excluded() {
  const std::vector<int>& from = pairs_->from_;
  const std::vector<std::pair<int, int>>& ex = pairs_->excluded_;
  const int n = pairs_->num_links();
  for (;;) {
    while (a_ < n && b_ >= n) {  // row a done: the next link with triangles and its first partner
      a_ = from[static_cast<size_t>(a_) + 1];
      b_ = a_ < n ? from[static_cast<size_t>(a_) + 1] : n;
    }
    if (a_ >= n) {
      a_ = b_ = n;
      return;
    }
    while (excluded_ < ex.size() && ex[excluded_] < std::make_pair(a_, b_)) ++excluded_;
    if (excluded_ == ex.size() || ex[excluded_] != std::make_pair(a_, b_)) return;
    b_ = from[static_cast<size_t>(b_) + 1];
  }
}

void list_self_pairs(const CollisionWorld& world, std::vector<std::pair<int, int>>& list) {
  list.clear();
  if (world.self_pairs.size() > kListedSelfPairs) return;
  list.reserve(world.self_pairs.size());
  for (const auto& pair : world.self_pairs) list.push_back(pair);
}

bool SelfPairs::excluded(int a, int b) const {
  return std::binary_search(excluded_.begin(), excluded_.end(), std::make_pair(std::min(a, b), std::max(a, b)));
}

bool SelfPairs::contains(int a, int b) const {
  const int n = num_links();
  if (a == b || a < 0 || b < 0 || a >= n || b >= n) return false;
  return from_[static_cast<size_t>(a)] == a && from_[static_cast<size_t>(b)] == b && !excluded(a, b);
}

namespace {

LinkCollisionGeometry link_geometry(const Link& link) {
  LinkCollisionGeometry g;
  g.name = link.name;
  g.mesh = detail::build_geometry(link.shapes, "link '" + link.name + "'");
  check_fcl_type(g.mesh.get(), "link '" + link.name + "'");
  g.collision_centre = link.collision_centre;
  if (g.mesh)
    for (const Vec3& v : g.mesh->vertices) {
      g.extension = std::max(g.extension, (v - g.collision_centre).norm());
      g.vertex_radius = std::max(g.vertex_radius, v.norm());
    }
  g.reference_points = reference_points(g.mesh.get());
  if (g.mesh) {
    const auto& boxes = g.mesh->triangle_boxes;
    g.triangles_near_centre.resize(boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i) g.triangles_near_centre[i] = static_cast<int>(i);
    std::stable_sort(g.triangles_near_centre.begin(), g.triangles_near_centre.end(), [&](int x, int y) {
      return boxes[static_cast<size_t>(x)].exteriorDistance(g.collision_centre) <
             boxes[static_cast<size_t>(y)].exteriorDistance(g.collision_centre);
    });
    for (int i : g.triangles_near_centre)
      g.centre_distances.push_back(boxes[static_cast<size_t>(i)].exteriorDistance(g.collision_centre));
  }
  return g;
}

/// The parents of the links (from the joints) and the order base → tips; refuses links not
/// connected to the base.
void link_tree(const RobotModel& r, CollisionWorld& w) {
  const int n = r.num_links();
  for (const Joint& j : r.joints) {
    if (j.child_link < 0 || j.child_link >= n || j.parent_link < 0 || j.parent_link >= n)
      throw InputError("", j.source_line, "joint '" + j.name + "': parent or child link outside the robot");
    w.links[static_cast<size_t>(j.child_link)].parent = j.parent_link;
  }
  // Depth of every link (steps to the base): orders links base → tips; a cycle is refused.
  std::vector<int> depth(static_cast<size_t>(n), -1);
  for (int l = 0; l < n; ++l) {
    int k = l, steps = 0;
    while (k > 0 && w.links[static_cast<size_t>(k)].parent >= 0 && steps <= n) {
      k = w.links[static_cast<size_t>(k)].parent;
      ++steps;
    }
    if (steps > n || (k != 0 && l != 0))
      throw InputError("", r.links[static_cast<size_t>(l)].source_line,
                       "link '" + r.links[static_cast<size_t>(l)].name + "' is not connected to the base link");
    depth[static_cast<size_t>(l)] = steps;
  }
  w.link_order.resize(static_cast<size_t>(n));
  for (int l = 0; l < n; ++l) w.link_order[static_cast<size_t>(l)] = l;
  std::stable_sort(w.link_order.begin(), w.link_order.end(),
                   [&](int a, int b) { return depth[static_cast<size_t>(a)] < depth[static_cast<size_t>(b)]; });
}

/// Every link's subtree interval in the pre-order of the link tree (for rates_against).
void link_subtrees(CollisionWorld& w) {
  const size_t n = w.links.size();
  std::vector<std::vector<int>> children(n);
  for (size_t l = 1; l < n; ++l) children[static_cast<size_t>(w.links[l].parent)].push_back(static_cast<int>(l));
  // Iterative depth-first walk: a chain of 10^4 links would overflow a recursive one.
  std::vector<std::pair<int, size_t>> stack{{0, 0}};
  int next = 0;
  w.links[0].subtree_begin = next++;
  while (!stack.empty()) {
    auto& [l, child] = stack.back();
    const std::vector<int>& c = children[static_cast<size_t>(l)];
    if (child == c.size()) {
      w.links[static_cast<size_t>(l)].subtree_end = next;
      stack.pop_back();
      continue;
    }
    const int k = c[child++];
    w.links[static_cast<size_t>(k)].subtree_begin = next++;
    stack.emplace_back(k, 0);
  }
}

/// The self-collision pairs: links with triangles, minus the robot's excluded pairs.
void link_pairs(const RobotModel& r, CollisionWorld& w) {
  std::vector<char> has_mesh;
  for (const LinkCollisionGeometry& l : w.links) has_mesh.push_back(l.mesh != nullptr);
  std::vector<std::pair<int, int>> excluded;
  for (auto [a, b] : r.self_collision_excluded)
    if (a != b) excluded.emplace_back(std::min(a, b), std::max(a, b));
  std::sort(excluded.begin(), excluded.end());
  excluded.erase(std::unique(excluded.begin(), excluded.end()), excluded.end());
  w.self_pairs = SelfPairs(std::move(has_mesh), std::move(excluded));
}

/// `what` names the kind of body in messages ("obstacle", "moving body").
ObstacleCollisionGeometry obstacle_geometry(const Obstacle& ob, const std::string& what) {
  ObstacleCollisionGeometry g;
  g.name = ob.name;
  if (!ob.motion) throw InputError("", ob.source_line, what + " '" + ob.name + "' has no motion");
  g.motion = ob.motion;
  g.mesh = detail::build_geometry(ob.shapes, what + " '" + ob.name + "'");
  check_fcl_type(g.mesh.get(), what + " '" + ob.name + "'");
  if (g.mesh)
    for (const Vec3& v : g.mesh->vertices) g.radius = std::max(g.radius, v.norm());
  g.reference_points = reference_points(g.mesh.get());
  g.is_static = ob.is_static();
  g.sigma = ob.sigma;
  return g;
}

/// Every link's tested_obstacles: the obstacles with triangles, minus the robot's excluded
/// (link, obstacle) pairs. The one place that decides which link–obstacle pairs exist.
void obstacle_pairs(const RobotModel& r, CollisionWorld& w) {
  std::set<std::pair<int, int>> excluded;
  for (auto [l, o] : r.obstacle_collision_excluded) {
    if (l < 0 || l >= w.num_links() || o < 0 || o >= w.num_scene_obstacles)
      throw InputError("", r.source_line,
                       "robot '" + r.name + "': excluded link–obstacle pair (" + std::to_string(l) + ", " +
                           std::to_string(o) + ") outside the robot's links or the scene's obstacles");
    excluded.insert({l, o});
  }
  for (int l = 0; l < w.num_links(); ++l) {
    LinkCollisionGeometry& L = w.links[static_cast<size_t>(l)];
    if (!L.mesh) continue;
    for (int o = 0; o < w.num_obstacles(); ++o)
      if (w.obstacles[static_cast<size_t>(o)].mesh && !excluded.count({l, o})) L.tested_obstacles.push_back(o);
  }
}

}  // namespace

CollisionWorld make_collision_world(const Scene& scene, int robot, std::vector<Obstacle> moving_bodies) {
  if (robot < 0 || robot >= static_cast<int>(scene.robots.size()))
    throw InputError("robot index " + std::to_string(robot) + " outside [0, " + std::to_string(scene.robots.size()) +
                     ")");
  CollisionWorld w;
  w.scene = &scene;
  w.robot = robot;
  const RobotModel& r = scene.robots[static_cast<size_t>(robot)];
  for (const Link& link : r.links) w.links.push_back(link_geometry(link));
  link_tree(r, w);
  if (!w.links.empty()) link_subtrees(w);
  link_pairs(r, w);
  for (const Obstacle& ob : scene.obstacles) w.obstacles.push_back(obstacle_geometry(ob, "obstacle"));
  w.num_scene_obstacles = w.num_obstacles();
  for (const Obstacle& ob : moving_bodies) w.obstacles.push_back(obstacle_geometry(ob, "moving body"));
  obstacle_pairs(r, w);
  return w;
}

CollisionData make_collision_data(const CollisionWorld& world) {
  CollisionData d;
  d.X_WL.assign(world.links.size(), Pose::Identity());
  d.X_WO.assign(world.obstacles.size(), Pose::Identity());
  for (const LinkCollisionGeometry& g : world.links)
    d.link_objects.push_back(g.mesh ? std::make_unique<fcl::CollisionObjectd>(g.mesh->bvh) : nullptr);
  for (const ObstacleCollisionGeometry& g : world.obstacles)
    d.obstacle_objects.push_back(g.mesh ? std::make_unique<fcl::CollisionObjectd>(g.mesh->bvh) : nullptr);
  d.collision_request = fcl::CollisionRequestd(1, false);
  return d;
}

void place_bodies(const CollisionWorld& world, CollisionData& data, const std::vector<Pose>& X_WL, double t) {
  if (X_WL.size() != world.links.size())
    throw InputError("place_bodies: " + std::to_string(X_WL.size()) + " link poses for " +
                     std::to_string(world.links.size()) + " links");
  data.t = t;
  data.X_WL = X_WL;
  const size_t n = world.obstacles.size();
  data.fcl_objects_placed = false;  // FCL's objects are placed when an FCL query needs them
  if (n == 0) return;
  // The obstacles' poses at t: from the cache when t was placed before, else from their motions.
  const size_t slots = data.pose_slot_t.size();
  const bool may_grow = 2 * slots <= CollisionData::kObstaclePoseSlots &&
                        2 * slots * n * sizeof(Pose) <= CollisionData::kObstaclePoseCacheBytes;
  if (slots == 0 || (may_grow && ++data.pose_placements > 4 * static_cast<long long>(slots))) {
    const size_t grown = slots == 0 ? CollisionData::kObstaclePoseFirstSlots : 2 * slots;
    data.pose_slot_t.assign(grown, std::numeric_limits<double>::quiet_NaN());
    data.pose_slots.resize(grown * n);
    data.pose_placements = 0;
  }
  std::uint64_t bits = 0;
  std::memcpy(&bits, &t, sizeof bits);
  const size_t slot = static_cast<size_t>((bits * 0x9E3779B97F4A7C15ull) >> 32) & (data.pose_slot_t.size() - 1);
  const auto block = data.pose_slots.begin() + static_cast<std::ptrdiff_t>(slot * n);
  if (data.pose_slot_t[slot] == t) {
    std::copy(block, block + static_cast<std::ptrdiff_t>(n), data.X_WO.begin());
    return;
  }
  for (size_t o = 0; o < n; ++o) data.X_WO[o] = world.obstacles[o].motion->pose(t);
  std::copy(data.X_WO.begin(), data.X_WO.end(), block);
  data.pose_slot_t[slot] = t;
}

namespace {

/// Puts FCL's collision objects at the current poses (for the queries that use FCL itself).
void place_fcl_objects(CollisionData& data) {
  if (data.fcl_objects_placed) return;
  for (size_t l = 0; l < data.X_WL.size(); ++l)
    if (data.link_objects[l]) {
      data.link_objects[l]->setTransform(data.X_WL[l]);
      data.link_objects[l]->computeAABB();
    }
  for (size_t o = 0; o < data.X_WO.size(); ++o)
    if (data.obstacle_objects[o]) {
      data.obstacle_objects[o]->setTransform(data.X_WO[o]);
      data.obstacle_objects[o]->computeAABB();
    }
  data.fcl_objects_placed = true;
}

}  // namespace

namespace {

bool fcl_pair_collides(CollisionData& data, const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  data.collision_result.clear();
  fcl::collide(&a, &b, data.collision_request, data.collision_result);
  return data.collision_result.isCollision();
}

// Visits every tested pair (with triangles on both sides, not excluded): links base → tips
// against their tested obstacles, then the self pairs. f(pair) returns true to stop; returns
// whether it stopped.
template <class F>
bool for_each_pair(const CollisionWorld& world, F&& f) {
  for (int l : world.link_order)
    for (int o : world.links[static_cast<size_t>(l)].tested_obstacles)
      if (f(CollisionPair{l, BodyId::obstacle(o)})) return true;
  for (auto [a, b] : world.self_pairs)
    if (f(CollisionPair{a, BodyId::link(b)})) return true;
  return false;
}

const MeshGeometry* mesh_of(const CollisionWorld& world, BodyId b) {
  switch (b.kind) {
    case BodyId::Kind::Link: return world.links[static_cast<size_t>(b.index)].mesh.get();
    case BodyId::Kind::Obstacle: return world.obstacles[static_cast<size_t>(b.index)].mesh.get();
  }
  throw std::logic_error("mesh_of: unknown body kind");
}
const MeshGeometry& other_mesh(const CollisionWorld& world, BodyId b) { return *mesh_of(world, b); }
bool has_mesh(const CollisionWorld& world, BodyId b) { return mesh_of(world, b) != nullptr; }
const Pose& other_pose(const CollisionData& data, BodyId b) {
  switch (b.kind) {
    case BodyId::Kind::Link: return data.X_WL[static_cast<size_t>(b.index)];
    case BodyId::Kind::Obstacle: return data.X_WO[static_cast<size_t>(b.index)];
  }
  throw std::logic_error("other_pose: unknown body kind");
}
const fcl::CollisionObjectd& other_object(const CollisionData& data, BodyId b) {
  switch (b.kind) {
    case BodyId::Kind::Link: return *data.link_objects[static_cast<size_t>(b.index)];
    case BodyId::Kind::Obstacle: return *data.obstacle_objects[static_cast<size_t>(b.index)];
  }
  throw std::logic_error("other_object: unknown body kind");
}

bool pair_collides(const CollisionWorld& world, CollisionData& data, const CollisionPair& p) {
  const MeshGeometry& A = *world.links[static_cast<size_t>(p.link)].mesh;
  if (spheres_apart(A, data.X_WL[static_cast<size_t>(p.link)], other_mesh(world, p.other), other_pose(data, p.other), 0))
    return false;
  place_fcl_objects(data);
  return fcl_pair_collides(data, *data.link_objects[static_cast<size_t>(p.link)], other_object(data, p.other));
}

}  // namespace

namespace {

/// A body's world bounding box for the broad phase: an FCL object on the body's tree at its
/// placed pose, its box grown by a margin on every side [m].
class BodyBox : public fcl::CollisionObjectd {
 public:
  BodyBox(const MeshGeometry& mesh, const Pose& X_WB, double margin, BodyId id)
      : fcl::CollisionObjectd(mesh.bvh, X_WB), body(id) {
    aabb.min_.array() -= margin;
    aabb.max_.array() += margin;
  }
  const BodyId body;
};

BodyId body_of(const fcl::CollisionObjectd* o) { return static_cast<const BodyBox*>(o)->body; }

/// The links' and the obstacles' boxes in two FCL dynamic AABB trees: links against links and
/// links against obstacles are the only pairs of the world (obstacle pairs are never tested).
struct BroadPhase {
  std::vector<std::unique_ptr<BodyBox>> boxes;
  fcl::DynamicAABBTreeCollisionManagerd links, obstacles;

  BroadPhase(const CollisionWorld& world, const CollisionData& data, double margin) {
    std::vector<fcl::CollisionObjectd*> link_boxes, obstacle_boxes;
    for (int l = 0; l < world.num_links(); ++l)
      if (const MeshGeometry* m = world.links[static_cast<size_t>(l)].mesh.get())
        link_boxes.push_back(add(*m, data.X_WL[static_cast<size_t>(l)], margin, BodyId::link(l)));
    for (int o = 0; o < world.num_obstacles(); ++o)
      if (const MeshGeometry* m = world.obstacles[static_cast<size_t>(o)].mesh.get())
        obstacle_boxes.push_back(add(*m, data.X_WO[static_cast<size_t>(o)], margin, BodyId::obstacle(o)));
    links.registerObjects(link_boxes);
    obstacles.registerObjects(obstacle_boxes);
    links.setup();
    obstacles.setup();
  }
  fcl::CollisionObjectd* add(const MeshGeometry& mesh, const Pose& X_WB, double margin, BodyId id) {
    boxes.push_back(std::make_unique<BodyBox>(mesh, X_WB, margin, id));
    return boxes.back().get();
  }
};

/// The pair of two bodies of the broad phase as for_each_pair names it (a self pair by its
/// lower link first); link −1 for two obstacles.
CollisionPair as_pair(BodyId a, BodyId b) {
  if (a.kind == BodyId::Kind::Obstacle) std::swap(a, b);
  if (a.kind == BodyId::Kind::Obstacle) return {};
  if (b.kind == BodyId::Kind::Link && b.index < a.index) std::swap(a, b);
  return {a.index, b};
}

/// for_each_pair's order as a sort key: links base → tips against obstacles, then self pairs.
class PairOrder {
 public:
  explicit PairOrder(const CollisionWorld& world) : rank_(world.links.size()) {
    for (size_t i = 0; i < world.link_order.size(); ++i) rank_[static_cast<size_t>(world.link_order[i])] = static_cast<int>(i);
  }
  std::array<int, 3> key(const CollisionPair& p) const {
    switch (p.other.kind) {
      case BodyId::Kind::Obstacle: return {0, rank_[static_cast<size_t>(p.link)], p.other.index};
      case BodyId::Kind::Link: return {1, p.link, p.other.index};
    }
    throw std::logic_error("PairOrder: unknown body kind");
  }
  bool operator()(const CollisionPair& a, const CollisionPair& b) const { return key(a) < key(b); }

 private:
  std::vector<int> rank_;
};

/// Collects the tested pairs the broad phase reports (FCL collision callback).
struct CandidatePairs {
  const CollisionWorld& world;
  std::vector<CollisionPair> pairs;
  static bool visit(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* self) {
    auto& c = *static_cast<CandidatePairs*>(self);
    const CollisionPair p = as_pair(body_of(a), body_of(b));
    if (p.link >= 0 && is_tested(c.world, p)) c.pairs.push_back(p);
    return false;  // every pair
  }
};

/// The tested pairs whose world boxes, grown by d, overlap (a superset of the pairs within d),
/// in for-each-pair order.
std::vector<CollisionPair> candidate_pairs(const CollisionWorld& world, const CollisionData& data, double d) {
  BroadPhase broad(world, data, d);
  CandidatePairs found{world, {}};
  broad.links.collide(&found, CandidatePairs::visit);
  broad.links.collide(&broad.obstacles, &found, CandidatePairs::visit);
  std::sort(found.pairs.begin(), found.pairs.end(), PairOrder(world));
  return std::move(found.pairs);
}

/// The nearest tested pair so far (FCL distance callback): FCL skips the boxes farther apart
/// than `best`, which the callback hands back as the bound. Ties go to the pair first in
/// for-each-pair order.
struct NearestPair {
  const CollisionWorld& world;
  CollisionData& data;
  PairOrder order;
  double best;
  CollisionPair pair;
  static bool visit(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* self, double& bound) {
    auto& n = *static_cast<NearestPair*>(self);
    const CollisionPair p = as_pair(body_of(a), body_of(b));
    if (p.link >= 0 && is_tested(n.world, p)) {
      const double d = pair_distance(n.world, n.data, p);
      if (d < n.best || (d == n.best && n.pair.link >= 0 && n.order(p, n.pair))) n.best = d, n.pair = p;
    }
    // Boxes up to a hair beyond the best are still measured: a box's distance may round above
    // its pair's, and a pair as near as the best may come first in for-each-pair order.
    bound = n.best + 1e-9 * (1 + n.best);
    return n.best == 0;  // touching: nothing is nearer
  }
};

}  // namespace

bool in_collision(const CollisionWorld& world, CollisionData& data, CollisionPair* first) {
  return for_each_pair(world, [&](const CollisionPair& p) {
    if (!pair_collides(world, data, p)) return false;
    if (first) *first = p;
    return true;
  });
}

std::vector<CollisionPair> colliding_pairs(const CollisionWorld& world, CollisionData& data) {
  std::vector<CollisionPair> out;
  for (const CollisionPair& p : candidate_pairs(world, data, 0))
    if (pair_collides(world, data, p)) out.push_back(p);
  return out;
}

namespace {

bool is_active(const SafetyDistanceRequest& request, int l) {
  return request.active.empty() || request.active[static_cast<size_t>(l)];
}

void check_request(const CollisionWorld& world, const SafetyDistanceRequest& request) {
  const SafetyDistanceSet& s = request.distances;
  if (s.link.size() != world.links.size() || s.obstacle.size() != world.obstacles.size())
    throw InputError("free_with_safety_distances: safety distances sized for another world");
  if (!request.active.empty() && request.active.size() != world.links.size())
    throw InputError("free_with_safety_distances: active links sized for another world");
  if (request.record_outcomes && !request.decide_every_link)
    throw InputError("free_with_safety_distances: outcomes need decide_every_link");
  if (!request.known_outcomes.empty() &&
      (!request.record_outcomes || request.known_outcomes.size() != num_test_outcomes(world)))
    throw InputError("free_with_safety_distances: known outcomes need record_outcomes and one entry per test");
}

/// One free_with_safety_distances call: its request, result and counters.
struct SafetyTest {
  const CollisionWorld& world;
  CollisionData& data;
  const SafetyDistanceRequest& request;
  SafetyDistanceResult& result;
  detail::TraversalCounters counters;

  void fail(const CollisionPair& p) {
    if (result.free) result.blocking = p;
    result.free = false;
  }
  /// The first obstacle link l is too close to, or −1.
  int first_blocking_obstacle(int l, const Pose& X_LW) {
    const auto& L = world.links[static_cast<size_t>(l)];
    for (int o : L.tested_obstacles) {
      const auto& O = world.obstacles[static_cast<size_t>(o)];
      const double d = request.distances.link[static_cast<size_t>(l)] + request.distances.obstacle[static_cast<size_t>(o)];
      std::pair<int, int>* witness =
          &data.witness[static_cast<size_t>(l) * world.obstacles.size() + static_cast<size_t>(o)];
      if (!detail::free_with_distance(*L.mesh, *O.mesh, X_LW * data.X_WO[static_cast<size_t>(o)], d, data.stack,
                                      &counters, witness))
        return o;
    }
    return -1;
  }
  /// Links against obstacles, base → tips; false if it stopped at the first pair too close.
  bool links_against_obstacles() {
    for (int l : world.link_order) {
      const auto& L = world.links[static_cast<size_t>(l)];
      if (!L.mesh || !is_active(request, l)) continue;
      TestOutcome* known = request.record_outcomes ? &result.outcomes[static_cast<size_t>(l)] : nullptr;
      int o;
      if (known && *known != kUnknownOutcome) {
        o = *known == kFreeOutcome ? -1 : *known;
      } else {
        o = first_blocking_obstacle(l, data.X_WL[static_cast<size_t>(l)].inverse());
        if (known && o <= std::numeric_limits<TestOutcome>::max())
          *known = o < 0 ? kFreeOutcome : static_cast<TestOutcome>(o);
      }
      if (o < 0) continue;
      fail({l, BodyId::obstacle(o)});
      if (!request.decide_every_link) return false;
      result.link_free[static_cast<size_t>(l)] = 0;
    }
    return true;
  }
  /// Is self pair k (links a, b) free?
  bool self_pair_free(size_t k, int a, int b) {
    TestOutcome* known = request.record_outcomes ? &result.outcomes[world.links.size() + k] : nullptr;
    if (known && *known != kUnknownOutcome) return *known == kFreeOutcome;
    const double d = request.distances.link[static_cast<size_t>(a)] + request.distances.link[static_cast<size_t>(b)];
    const Pose X_AB = data.X_WL[static_cast<size_t>(a)].inverse() * data.X_WL[static_cast<size_t>(b)];
    const size_t num_obstacle_pairs = world.links.size() * world.obstacles.size();
    const bool free = detail::free_with_distance(*world.links[static_cast<size_t>(a)].mesh,
                                                 *world.links[static_cast<size_t>(b)].mesh, X_AB, d, data.stack,
                                                 &counters, &data.witness[num_obstacle_pairs + k]);
    if (known) *known = free ? kFreeOutcome : 0;
    return free;
  }
  void self_pairs() {
    const bool every = request.decide_every_link;
    if (data.self_pair_list.size() != world.self_pairs.size()) list_self_pairs(world, data.self_pair_list);
    size_t k = 0;
    for_each_self_pair(world, data.self_pair_list, [&](int a, int b) {
      const size_t pair = k++;
      if (!is_active(request, a) || !is_active(request, b)) return true;
      if (every && !result.link_free[static_cast<size_t>(a)] && !result.link_free[static_cast<size_t>(b)]) return true;
      if (self_pair_free(pair, a, b)) return true;
      fail({b, BodyId::link(a)});
      if (!every) return false;
      result.link_free[static_cast<size_t>(a)] = 0;
      result.link_free[static_cast<size_t>(b)] = 0;
      return true;
    });
  }
};

}  // namespace

bool free_with_safety_distances(const CollisionWorld& world, CollisionData& data, const SafetyDistanceRequest& request,
                                SafetyDistanceResult& result) {
  check_request(world, request);
  result.free = true;
  result.blocking = CollisionPair{};
  if (request.decide_every_link)
    result.link_free.assign(world.links.size(), 1);
  else
    result.link_free.clear();
  if (!request.record_outcomes)
    result.outcomes.clear();
  else if (request.known_outcomes.empty())
    result.outcomes.assign(num_test_outcomes(world), kUnknownOutcome);
  else
    result.outcomes.assign(request.known_outcomes.begin(), request.known_outcomes.end());
  const size_t num_tests = world.links.size() * world.obstacles.size() + world.self_pairs.size();
  if (data.witness.size() != num_tests) data.witness.assign(num_tests, {-1, -1});
  SafetyTest test{world, data, request, result, {}};
  if (test.links_against_obstacles()) test.self_pairs();
  data.triangle_tests += test.counters.triangle_tests;
  data.descents += test.counters.descents;
  return result.free;
}

bool free_with_safety_distance(const CollisionWorld& world, CollisionData& data, double d) {
  // One distance d for every pair, robot–obstacle and link–link alike (the static test of
  // section 7.2, and what rate_configuration() calls free).
  for (int l : world.link_order) {
    const auto& L = world.links[static_cast<size_t>(l)];
    if (!L.mesh) continue;
    const Pose X_LW = data.X_WL[static_cast<size_t>(l)].inverse();
    for (int o : L.tested_obstacles)
      if (!detail::free_with_distance(*L.mesh, *world.obstacles[static_cast<size_t>(o)].mesh,
                                      X_LW * data.X_WO[static_cast<size_t>(o)], d, data.stack))
        return false;
  }
  for (auto [a, b] : world.self_pairs) {
    const Pose X_AB = data.X_WL[static_cast<size_t>(a)].inverse() * data.X_WL[static_cast<size_t>(b)];
    if (!detail::free_with_distance(*world.links[static_cast<size_t>(a)].mesh, *world.links[static_cast<size_t>(b)].mesh,
                                    X_AB, d, data.stack))
      return false;
  }
  return true;
}

bool rates_against(const CollisionWorld& world, int l, int k) {
  const LinkCollisionGeometry& L = world.links[static_cast<size_t>(l)];
  const LinkCollisionGeometry& K = world.links[static_cast<size_t>(k)];
  const bool descendant = L.subtree_begin <= K.subtree_begin && K.subtree_begin < L.subtree_end;
  return k != l && K.mesh && !descendant && !world.self_pairs.excluded(l, k);
}

bool is_tested(const CollisionWorld& world, const CollisionPair& pair) {
  const LinkCollisionGeometry& L = world.links[static_cast<size_t>(pair.link)];
  switch (pair.other.kind) {
    case BodyId::Kind::Obstacle:
      return std::binary_search(L.tested_obstacles.begin(), L.tested_obstacles.end(), pair.other.index);
    case BodyId::Kind::Link:
      return world.self_pairs.contains(pair.link, pair.other.index);
  }
  throw std::logic_error("is_tested: unknown body kind");
}

bool pair_free_with_distance(const CollisionWorld& world, CollisionData& data, const CollisionPair& p, double d) {
  if (!world.links[static_cast<size_t>(p.link)].mesh || !has_mesh(world, p.other)) return true;
  const Pose X_AB = data.X_WL[static_cast<size_t>(p.link)].inverse() * other_pose(data, p.other);
  return detail::free_with_distance(*world.links[static_cast<size_t>(p.link)].mesh, other_mesh(world, p.other), X_AB, d,
                                    data.stack);
}

double pair_distance(const CollisionWorld& world, CollisionData& data, const CollisionPair& p) {
  if (!world.links[static_cast<size_t>(p.link)].mesh || !has_mesh(world, p.other)) return kInfinity;
  data.distance_result.clear();
  place_fcl_objects(data);
  fcl::distance(data.link_objects[static_cast<size_t>(p.link)].get(), &other_object(data, p.other),
                data.distance_request, data.distance_result);
  return std::max(0.0, data.distance_result.min_distance);
}

std::vector<CollisionPair> pairs_within_distance(const CollisionWorld& world, CollisionData& data, double d) {
  std::vector<CollisionPair> out;
  for (const CollisionPair& p : candidate_pairs(world, data, d))
    if (!pair_free_with_distance(world, data, p, d)) out.push_back(p);
  return out;
}

double minimum_distance(const CollisionWorld& world, CollisionData& data, CollisionPair* closest) {
  BroadPhase broad(world, data, 0);
  NearestPair nearest{world, data, PairOrder(world), kInfinity, {}};
  broad.links.distance(&nearest, NearestPair::visit);
  if (nearest.best > 0) broad.links.distance(&broad.obstacles, &nearest, NearestPair::visit);
  if (closest && nearest.best < kInfinity) *closest = nearest.pair;
  return nearest.best;
}

std::vector<TriangleContact> triangle_contacts(const CollisionWorld& world, CollisionData& data, int link, BodyId other,
                                               double d) {
  std::vector<TriangleContact> out;
  const auto& L = world.links[static_cast<size_t>(link)];
  if (!L.mesh || !has_mesh(world, other)) return out;
  const Pose& X_WL = data.X_WL[static_cast<size_t>(link)];
  const Pose X_LB = X_WL.inverse() * other_pose(data, other);
  detail::for_each_near_pair(*L.mesh, other_mesh(world, other), X_LB, d, data.stack,
                             [&](int ia, int ib, const detail::Triangle& ta, const detail::Triangle& tb) {
                               if (detail::separated_by_planes(ta, tb, d)) return true;
                               TriangleContact c;
                               c.link_triangle = ia;
                               c.other_triangle = ib;
                               c.intersection = detail::intersect_triangles(ta, tb);
                               c.intersecting = c.intersection.num_points > 0;
                               c.distance = c.intersecting ? 0 : detail::triangle_distance(ta, tb);
                               if (!c.intersecting && !(c.distance < d)) return true;
                               for (int k = 0; k < c.intersection.num_points; ++k)
                                 c.intersection.p[static_cast<size_t>(k)] = X_WL * c.intersection.p[static_cast<size_t>(k)];
                               out.push_back(c);
                               return true;
                             });
  return out;
}

double rate_configuration(const CollisionWorld& world, CollisionData& data, double d, std::vector<double>* per_link,
                          const std::vector<char>* active, std::vector<double>* link_values) {
  if (link_values && link_values->size() != world.links.size())
    throw InputError("rate_configuration: link values sized for another world");
  const double not_rated = std::numeric_limits<double>::quiet_NaN();
  // Ĉ_l (section 7.2): 0 for the base in the thesis, which assumes a base that is never hit;
  // tvplan rates the base against moving obstacles too (a rating of 0 must mean free), but does
  // not propagate it: the base's collision is no fault of its children. Otherwise
  //   Ĉ_l = C_l          if Ĉ_p(l) = 0,
  //   Ĉ_l = r_l + d      if Ĉ_p(l) ≠ 0 (a link collides completely when its parent collides),
  // and the rating is C(υ, t, d) = Σ_l Ĉ_l.
  std::vector<double> local;
  std::vector<double>& hat = per_link ? *per_link : local;
  hat.assign(world.links.size(), 0.0);
  double total = 0;
  for (int l : world.link_order) {
    const auto& L = world.links[static_cast<size_t>(l)];
    double value = 0;
    const int p = L.parent;
    double* known = link_values ? &(*link_values)[static_cast<size_t>(l)] : nullptr;
    if (p > 0 && hat[static_cast<size_t>(p)] != 0) {
      value = L.extension + d;
      if (known) *known = not_rated;
    } else if (is_active(active, l)) {
      value = known && !std::isnan(*known) ? *known : detail::link_collision_value(world, data, l, d, active);
      if (known) *known = value;
    } else if (known) {
      *known = not_rated;
    }
    hat[static_cast<size_t>(l)] = value;
    total += value;
  }
  return total;
}

std::string body_name(const CollisionWorld& world, BodyId body) {
  switch (body.kind) {
    case BodyId::Kind::Link: return "link '" + world.links[static_cast<size_t>(body.index)].name + "'";
    case BodyId::Kind::Obstacle: {
      const std::string& name = world.obstacles[static_cast<size_t>(body.index)].name;
      return (body.index < world.num_scene_obstacles ? "obstacle '" : "moving body '") + name + "'";
    }
  }
  throw std::logic_error("body_name: unknown body kind");
}

std::string describe(const CollisionWorld& world, const CollisionPair& pair) {
  return body_name(world, BodyId::link(pair.link)) + " collides with " + body_name(world, pair.other);
}

}  // namespace tvplan
