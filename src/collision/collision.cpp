#include "collision/collision.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "collision/detail/bvh.h"

namespace tvplan {

namespace {

using detail::MeshGeometry;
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

bool spheres_apart(const MeshGeometry& a, const Pose& X_WA, const MeshGeometry& b, const Pose& X_WB, double d) {
  return ((X_WA * a.sphere_centre) - (X_WB * b.sphere_centre)).norm() - a.sphere_radius - b.sphere_radius > d;
}

bool is_active(const std::vector<char>* active, int l) { return !active || (*active)[static_cast<size_t>(l)]; }

}  // namespace

CollisionWorld make_collision_world(const Scene& scene, int robot) {
  if (robot < 0 || robot >= static_cast<int>(scene.robots.size()))
    throw InputError("robot index " + std::to_string(robot) + " outside [0, " + std::to_string(scene.robots.size()) +
                     ")");
  CollisionWorld w;
  w.scene = &scene;
  w.robot = robot;
  const RobotModel& r = scene.robots[static_cast<size_t>(robot)];
  const int n = r.num_links();
  w.links.resize(static_cast<size_t>(n));
  for (int l = 0; l < n; ++l) {
    const Link& link = r.links[static_cast<size_t>(l)];
    LinkCollisionGeometry& g = w.links[static_cast<size_t>(l)];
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
  }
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
  auto is_ancestor = [&](int a, int b) {  // a on the path from b to the base, a ≠ b
    for (int k = w.links[static_cast<size_t>(b)].parent; k >= 0; k = w.links[static_cast<size_t>(k)].parent)
      if (k == a) return true;
    return false;
  };
  std::set<std::pair<int, int>> excluded;
  for (auto [a, b] : r.self_collision_excluded) excluded.insert({std::min(a, b), std::max(a, b)});
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (w.links[static_cast<size_t>(a)].mesh && w.links[static_cast<size_t>(b)].mesh && !excluded.count({a, b}))
        w.self_pairs.emplace_back(a, b);
  // Section 7.2: C_l counts the triangles of "the environment minus the link itself and its
  // following links"; a self-collision along a chain is charged to the link farther out.
  for (int l = 0; l < n; ++l)
    for (int k = 0; k < n; ++k)
      if (k != l && w.links[static_cast<size_t>(k)].mesh && !is_ancestor(l, k) &&
          !excluded.count({std::min(l, k), std::max(l, k)}))
        w.links[static_cast<size_t>(l)].rating_partners.push_back(k);

  w.obstacles.resize(scene.obstacles.size());
  for (size_t o = 0; o < scene.obstacles.size(); ++o) {
    const Obstacle& ob = scene.obstacles[o];
    ObstacleCollisionGeometry& g = w.obstacles[o];
    g.name = ob.name;
    if (!ob.motion) throw InputError("", ob.source_line, "obstacle '" + ob.name + "' has no motion");
    g.mesh = detail::build_geometry(ob.shapes, "obstacle '" + ob.name + "'");
    check_fcl_type(g.mesh.get(), "obstacle '" + ob.name + "'");
    if (g.mesh)
      for (const Vec3& v : g.mesh->vertices) g.radius = std::max(g.radius, v.norm());
    g.reference_points = reference_points(g.mesh.get());
    g.is_static = ob.is_static();
    g.sigma = ob.sigma;
  }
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
  d.witness.assign(world.links.size() * world.obstacles.size() + world.self_pairs.size(), {-1, -1});
  d.rating_witness.assign(world.links.size() * (world.obstacles.size() + world.links.size()), {-1, -1});
  return d;
}

void place_bodies(const CollisionWorld& world, CollisionData& data, const std::vector<Pose>& X_WL, double t) {
  if (X_WL.size() != world.links.size())
    throw InputError("place_bodies: " + std::to_string(X_WL.size()) + " link poses for " +
                     std::to_string(world.links.size()) + " links");
  data.t = t;
  data.X_WL = X_WL;
  // The obstacles' poses at t: from the cache when t was placed before (a section's bisection
  // visits the same times whenever a move leaves its span as it was), else from their motions
  // (a formula costs about a microsecond).
  const auto known = data.obstacle_poses.find(t);
  if (known != data.obstacle_poses.end()) {
    data.X_WO = known->second;
  } else {
    for (size_t o = 0; o < world.obstacles.size(); ++o) data.X_WO[o] = world.scene->obstacles[o].motion->pose(t);
    if (data.obstacle_poses.size() >= CollisionData::kObstaclePoseCache) data.obstacle_poses.clear();
    data.obstacle_poses.emplace(t, data.X_WO);
  }
  data.fcl_objects_placed = false;  // FCL's objects are placed when an FCL query needs them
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

// Visits every tested pair with triangles on both sides: links base → tips against all
// obstacles, then the self pairs. f(pair) returns true to stop; returns whether it stopped.
template <class F>
bool for_each_pair(const CollisionWorld& world, F&& f) {
  for (int l : world.link_order) {
    const auto& L = world.links[static_cast<size_t>(l)];
    if (!L.mesh) continue;
    for (int o = 0; o < world.num_obstacles(); ++o) {
      const auto& O = world.obstacles[static_cast<size_t>(o)];
      if (!O.mesh) continue;
      if (f(CollisionPair{l, BodyId::obstacle(o)})) return true;
    }
  }
  for (auto [a, b] : world.self_pairs)
    if (f(CollisionPair{a, BodyId::link(b)})) return true;
  return false;
}

const MeshGeometry& other_mesh(const CollisionWorld& world, BodyId b) {
  return b.kind == BodyId::Kind::Link ? *world.links[static_cast<size_t>(b.index)].mesh
                                      : *world.obstacles[static_cast<size_t>(b.index)].mesh;
}
const Pose& other_pose(const CollisionData& data, BodyId b) {
  return b.kind == BodyId::Kind::Link ? data.X_WL[static_cast<size_t>(b.index)] : data.X_WO[static_cast<size_t>(b.index)];
}
const fcl::CollisionObjectd& other_object(const CollisionData& data, BodyId b) {
  return b.kind == BodyId::Kind::Link ? *data.link_objects[static_cast<size_t>(b.index)]
                                      : *data.obstacle_objects[static_cast<size_t>(b.index)];
}
bool has_mesh(const CollisionWorld& world, BodyId b) {
  return b.kind == BodyId::Kind::Link ? world.links[static_cast<size_t>(b.index)].mesh != nullptr
                                      : world.obstacles[static_cast<size_t>(b.index)].mesh != nullptr;
}

bool pair_collides(const CollisionWorld& world, CollisionData& data, const CollisionPair& p) {
  const MeshGeometry& A = *world.links[static_cast<size_t>(p.link)].mesh;
  if (spheres_apart(A, data.X_WL[static_cast<size_t>(p.link)], other_mesh(world, p.other), other_pose(data, p.other), 0))
    return false;
  place_fcl_objects(data);
  return fcl_pair_collides(data, *data.link_objects[static_cast<size_t>(p.link)], other_object(data, p.other));
}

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
  for_each_pair(world, [&](const CollisionPair& p) {
    if (pair_collides(world, data, p)) out.push_back(p);
    return false;
  });
  return out;
}

bool free_with_safety_distances(const CollisionWorld& world, CollisionData& data, const SafetyDistanceSet& s,
                                const std::vector<char>* active, std::vector<char>* link_free, CollisionPair* blocking,
                                std::vector<TestOutcome>* outcomes) {
  if (s.link.size() != world.links.size() || s.obstacle.size() != world.obstacles.size())
    throw InputError("free_with_safety_distances: safety distances sized for another world");
  if (outcomes && (!link_free || outcomes->size() != num_test_outcomes(world)))
    throw InputError("free_with_safety_distances: outcomes need link_free and one entry per test");
  if (link_free) link_free->assign(world.links.size(), 1);
  const size_t num_obstacle_pairs = world.links.size() * world.obstacles.size();
  if (data.witness.size() != num_obstacle_pairs + world.self_pairs.size())
    data.witness.assign(num_obstacle_pairs + world.self_pairs.size(), {-1, -1});
  bool all_free = true;
  detail::TraversalCounters counters;
  auto fail = [&](const CollisionPair& p) {
    if (all_free && blocking) *blocking = p;
    all_free = false;
  };
  // The first obstacle link l is too close to, or −1.
  auto first_blocking_obstacle = [&](int l, const Pose& X_LW) {
    const auto& L = world.links[static_cast<size_t>(l)];
    for (int o = 0; o < world.num_obstacles(); ++o) {
      const auto& O = world.obstacles[static_cast<size_t>(o)];
      if (!O.mesh) continue;
      const double d = s.link[static_cast<size_t>(l)] + s.obstacle[static_cast<size_t>(o)];
      if (!detail::free_with_distance(*L.mesh, *O.mesh, X_LW * data.X_WO[static_cast<size_t>(o)], d, data.stack,
                                      &counters,
                                      &data.witness[static_cast<size_t>(l) * world.obstacles.size() + static_cast<size_t>(o)]))
        return o;
    }
    return -1;
  };
  for (int l : world.link_order) {
    const auto& L = world.links[static_cast<size_t>(l)];
    if (!L.mesh || !is_active(active, l)) continue;
    TestOutcome* known = outcomes ? &(*outcomes)[static_cast<size_t>(l)] : nullptr;
    int o;
    if (known && *known != kUnknownOutcome) {
      o = *known == kFreeOutcome ? -1 : *known;
    } else {
      o = first_blocking_obstacle(l, data.X_WL[static_cast<size_t>(l)].inverse());
      if (known && o <= std::numeric_limits<TestOutcome>::max()) *known = o < 0 ? kFreeOutcome : static_cast<TestOutcome>(o);
    }
    if (o < 0) continue;
    fail({l, BodyId::obstacle(o)});
    if (!link_free) {
      data.triangle_tests += counters.triangle_tests;
      return false;
    }
    (*link_free)[static_cast<size_t>(l)] = 0;
  }
  for (size_t k = 0; k < world.self_pairs.size(); ++k) {
    const auto [a, b] = world.self_pairs[k];
    if (!is_active(active, a) || !is_active(active, b)) continue;
    if (link_free && !(*link_free)[static_cast<size_t>(a)] && !(*link_free)[static_cast<size_t>(b)]) continue;
    TestOutcome* known = outcomes ? &(*outcomes)[world.links.size() + k] : nullptr;
    bool free;
    if (known && *known != kUnknownOutcome) {
      free = *known == kFreeOutcome;
    } else {
      const double d = s.link[static_cast<size_t>(a)] + s.link[static_cast<size_t>(b)];
      const Pose X_AB = data.X_WL[static_cast<size_t>(a)].inverse() * data.X_WL[static_cast<size_t>(b)];
      free = detail::free_with_distance(*world.links[static_cast<size_t>(a)].mesh,
                                        *world.links[static_cast<size_t>(b)].mesh, X_AB, d, data.stack, &counters,
                                        &data.witness[num_obstacle_pairs + k]);
      if (known) *known = free ? kFreeOutcome : 0;
    }
    if (free) continue;
    fail({b, BodyId::link(a)});
    if (!link_free) break;
    (*link_free)[static_cast<size_t>(a)] = 0;
    (*link_free)[static_cast<size_t>(b)] = 0;
  }
  data.triangle_tests += counters.triangle_tests;
  return all_free;
}

bool free_with_safety_distance(const CollisionWorld& world, CollisionData& data, double d) {
  // One distance d for every pair, robot–obstacle and link–link alike (the static test of
  // section 7.2, and what rate_configuration() calls free).
  for (int l : world.link_order) {
    const auto& L = world.links[static_cast<size_t>(l)];
    if (!L.mesh) continue;
    const Pose X_LW = data.X_WL[static_cast<size_t>(l)].inverse();
    for (int o = 0; o < world.num_obstacles(); ++o) {
      const auto& O = world.obstacles[static_cast<size_t>(o)];
      if (O.mesh && !detail::free_with_distance(*L.mesh, *O.mesh, X_LW * data.X_WO[static_cast<size_t>(o)], d,
                                                data.stack))
        return false;
    }
  }
  for (auto [a, b] : world.self_pairs) {
    const Pose X_AB = data.X_WL[static_cast<size_t>(a)].inverse() * data.X_WL[static_cast<size_t>(b)];
    if (!detail::free_with_distance(*world.links[static_cast<size_t>(a)].mesh, *world.links[static_cast<size_t>(b)].mesh,
                                    X_AB, d, data.stack))
      return false;
  }
  return true;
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

double minimum_distance(const CollisionWorld& world, CollisionData& data, CollisionPair* closest) {
  double best = kInfinity;
  for_each_pair(world, [&](const CollisionPair& p) {
    const double d = pair_distance(world, data, p);
    if (d < best) {
      best = d;
      if (closest) *closest = p;
    }
    return best == 0;
  });
  return best;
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

namespace {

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
double link_collision_value(const CollisionWorld& world, CollisionData& data, int l, double d,
                            const std::vector<char>* active) {
  const auto& L = world.links[static_cast<size_t>(l)];
  if (!L.mesh) return 0;
  const Vec3& o = L.collision_centre;
  const Pose& X_WL = data.X_WL[static_cast<size_t>(l)];
  const Pose X_LW = X_WL.inverse();
  // The bodies whose triangles count for C_l: every obstacle, and the rating partners.
  // A body of several shapes is a partner per shape (MeshGeometry::parts, as in the
  // safety-distance test): each shape's own spheres and boxes. The minima are the same.
  struct Partner {
    const MeshGeometry* mesh;      ///< the body, or one of its shapes
    const MeshGeometry* body;      ///< the whole body: the witness's triangle indices are its
    int first;                     ///< index in `body` of mesh's first triangle
    Pose X_LB;
    std::pair<int, int>* witness;  ///< in data.rating_witness
    bool tries_witness;            ///< the first partner of its body (the witness is tried once)
  };
  const size_t num_bodies = world.obstacles.size() + world.links.size();
  if (data.rating_witness.size() != world.links.size() * num_bodies)
    data.rating_witness.assign(world.links.size() * num_bodies, {-1, -1});
  std::pair<int, int>* witness_of_l = &data.rating_witness[static_cast<size_t>(l) * num_bodies];
  std::vector<Partner> partners;
  // A shape farther than d from l (its bounding sphere; or, two boxes, their separating axes)
  // gives no triangle pair within d: not a partner.
  auto add = [&](const MeshGeometry* B, const Pose& X_WB, size_t body) {
    if (!B || spheres_apart(*L.mesh, X_WL, *B, X_WB, d)) return;
    const Pose X_LB = X_LW * X_WB;
    if (B->parts.empty()) {
      if (!detail::boxes_apart(*L.mesh, *B, X_LB, d)) partners.push_back({B, B, 0, X_LB, witness_of_l + body, true});
      return;
    }
    bool first_of_body = true;
    for (const MeshGeometry::Part& part : B->parts) {
      if (spheres_apart(*L.mesh, X_WL, *part.geometry, X_WB, d) || detail::boxes_apart(*L.mesh, *part.geometry, X_LB, d))
        continue;
      partners.push_back({part.geometry.get(), B, part.first, X_LB, witness_of_l + body, first_of_body});
      first_of_body = false;
    }
  };
  for (int ob = 0; ob < world.num_obstacles(); ++ob)
    add(world.obstacles[static_cast<size_t>(ob)].mesh.get(), data.X_WO[static_cast<size_t>(ob)], static_cast<size_t>(ob));
  for (int k : L.rating_partners)
    if (is_active(active, k))
      add(world.links[static_cast<size_t>(k)].mesh.get(), data.X_WL[static_cast<size_t>(k)],
          world.obstacles.size() + static_cast<size_t>(k));
  if (partners.empty()) return 0;
  auto no_order = [](const fcl::OBBd&, const fcl::OBBd&) { return false; };
  // The witness pair of partner P in L's frame, if one is recorded.
  auto witness_pair = [&](const Partner& P, detail::Triangle& ta, detail::Triangle& tb) {
    return P.tries_witness &&
           detail::witness_triangles(*L.mesh, *P.body, *P.witness, P.X_LB.linear(), P.X_LB.translation(), ta, tb);
  };

  // 1. Does any triangle of l intersect? (early exit) This decides which case of C_l applies;
  // the intersections found also bound min c_o for step 2b. Every partner's witness is tried:
  // step 2b leaves there the pair nearest o, so the smallest of them is usually min c_o
  // itself, and the best-first search then only has to confirm it.
  bool any_intersection = false;
  double min_c = kInfinity;
  // A leaf pair (l's triangle ia, the partner's tb placed in l's frame), prepared once for the
  // tests it meets.
  auto prepared = [&](int ia, const detail::Triangle& tb) {
    return std::make_pair(&L.mesh->prepared[static_cast<size_t>(ia)], detail::prepare(tb));
  };
  auto intersection = [](const detail::PreparedTriangle& a, const detail::PreparedTriangle& b,
                         detail::TriangleIntersection& x) {
    if (detail::separated_by_planes(a, b, 0)) return false;
    x = detail::intersect_triangles(a, b);
    return x.num_points > 0;
  };
  for (const Partner& P : partners) {
    detail::Triangle ta, tb;
    if (!witness_pair(P, ta, tb)) continue;
    ++data.triangle_tests;
    const auto [pa, pb] = prepared(P.witness->first, tb);
    detail::TriangleIntersection x;
    if (!intersection(*pa, pb, x)) continue;
    any_intersection = true;
    min_c = std::min(min_c, detail::distance_to_intersection(o, x));
  }
  // Small pairs of meshes pair by pair (detail::small_pair), l's triangles nearest o first: the
  // first intersection found then also bounds step 2b's search well.
  const double unbounded = kInfinity;
  for (const Partner& P : partners) {
    if (any_intersection) break;
    if (detail::boxes_apart(*L.mesh, *P.mesh, P.X_LB, 0)) continue;  // apart: no intersection
    if (detail::small_pair(*L.mesh, *P.mesh)) {
      detail::for_each_pair_nearest(
          *L.mesh, *P.mesh, P.X_LB, 0, L.triangles_near_centre, L.centre_distances, o, unbounded, data.stack,
          [&](int ia, int ib, const detail::PreparedTriangle& pa, const detail::PreparedTriangle& pb) {
            ++data.triangle_tests;
            detail::TriangleIntersection x;
            if (!intersection(pa, pb, x)) return true;
            any_intersection = true;
            min_c = detail::distance_to_intersection(o, x);
            *P.witness = {ia, ib + P.first};
            return false;
          });
      continue;
    }
    detail::descend(
        *L.mesh, *P.mesh, P.X_LB, data.stack,
        [](const fcl::OBBd& a, const fcl::OBBd& b, const Eigen::Matrix3d& R0, const Vec3& T0) {
          return detail::nodes_separated(a, b, R0, T0, 0);
        },
        [&](int ia, int ib, const detail::Triangle&, const detail::Triangle& tb) {
          ++data.triangle_tests;
          const auto [pa, pb] = prepared(ia, tb);
          detail::TriangleIntersection x;
          if (!intersection(*pa, pb, x)) return true;
          any_intersection = true;
          min_c = detail::distance_to_intersection(o, x);
          *P.witness = {ia, ib + P.first};
          return false;
        },
        no_order);
  }

  if (!any_intersection) {
    // 2a. Near misses only: C_l = d − min d_r, a distance search whose bound shrinks as closer
    // pairs turn up (node pairs separated by the current minimum cannot improve it).
    double min_dr = d;
    bool any_near = false;
    // The witnesses' distances first: the smaller the bound, the less the descents visit.
    for (const Partner& P : partners) {
      detail::Triangle ta, tb;
      if (!witness_pair(P, ta, tb)) continue;
      ++data.triangle_tests;
      const auto [pa, pb] = prepared(P.witness->first, tb);
      if (detail::separated_by_planes(*pa, pb, min_dr)) continue;
      const double dr = detail::triangle_distance(*pa, pb);
      if (dr < min_dr) {
        min_dr = dr;
        any_near = true;
      }
    }
    for (const Partner& P : partners) {
      if (detail::boxes_apart(*L.mesh, *P.mesh, P.X_LB, min_dr)) continue;  // nothing nearer than min_dr
      if (detail::small_pair(*L.mesh, *P.mesh)) {
        detail::for_each_pair_nearest(
            *L.mesh, *P.mesh, P.X_LB, min_dr, L.triangles_near_centre, L.centre_distances, o, unbounded, data.stack,
            [&](int ia, int ib, const detail::PreparedTriangle& pa, const detail::PreparedTriangle& pb) {
              ++data.triangle_tests;
              if (detail::separated_by_planes(pa, pb, min_dr)) return true;
              const double dr = detail::triangle_distance(pa, pb);
              if (dr < min_dr) {
                min_dr = dr;
                any_near = true;
                *P.witness = {ia, ib + P.first};
              }
              return true;
            });
        continue;
      }
      detail::descend(
          *L.mesh, *P.mesh, P.X_LB, data.stack,
          [&](const fcl::OBBd& a, const fcl::OBBd& b, const Eigen::Matrix3d& R0, const Vec3& T0) {
            return detail::nodes_separated(a, b, R0, T0, min_dr);
          },
          [&](int ia, int ib, const detail::Triangle&, const detail::Triangle& tb) {
            ++data.triangle_tests;
            const auto [pa, pb] = prepared(ia, tb);
            if (detail::separated_by_planes(*pa, pb, min_dr)) return true;
            const double dr = detail::triangle_distance(*pa, pb);
            if (dr < min_dr) {
              min_dr = dr;
              any_near = true;
              *P.witness = {ia, ib + P.first};
            }
            return true;
          },
          no_order);
    }
    return any_near ? d - min_dr : 0;
  }

  // 2b. Intersections: C_l = r_l + d − min c_o(a, b), by best-first search (section 7.2:
  // "select the box with the worst possible collision value first … stop if the triangles in
  // a box cannot worsen the rating"). Whatever a node pair can contribute, an intersection
  // point or a near pair's far + d_r, lies no nearer o than both boxes: the larger of the two
  // box distances from o is a lower bound on its c. Pairs are taken in increasing bound, and
  // the search ends when the smallest bound is no better than the best c found.
  std::vector<detail::QueuedPair>& queue = data.queue;
  queue.clear();
  auto later = [](const detail::QueuedPair& x, const detail::QueuedPair& y) { return x.bound > y.bound; };
  std::vector<Vec3> o_B(partners.size());  // o in each partner's frame
  auto bound = [&](int p, int i, int j) {
    const auto& a = L.mesh->bvh->getBV(i).bv.obb;
    const auto& b = partners[static_cast<size_t>(p)].mesh->bvh->getBV(j).bv.obb;
    return std::max(detail::point_box_distance(o, a), detail::point_box_distance(o_B[static_cast<size_t>(p)], b));
  };
  // Node pairs are tested for separation (with d) when found, so only live pairs are queued.
  auto push = [&](int p, int i, int j) {
    const double lb = bound(p, i, j);
    if (lb >= min_c) return;
    const Partner& P = partners[static_cast<size_t>(p)];
    if (detail::nodes_separated(L.mesh->bvh->getBV(i).bv.obb, P.mesh->bvh->getBV(j).bv.obb, P.X_LB.linear(),
                                P.X_LB.translation(), d))
      return;
    queue.push_back({lb, p, i, j});
    std::push_heap(queue.begin(), queue.end(), later);
  };
  // A triangle pair's contribution (the leaves of the search): an intersection's nearest
  // point, or a near pair's far + d_r (no better than the best so far if far ≥ min_c).
  auto leaf = [&](const Partner& P, int ia, int ib, const detail::PreparedTriangle& pa,
                  const detail::PreparedTriangle& pb) {
    ++data.triangle_tests;
    if (detail::separated_by_planes(pa, pb, d)) return;
    const detail::TriangleIntersection x = detail::intersect_triangles(pa, pb);
    if (x.num_points > 0) {
      const double c = detail::distance_to_intersection(o, x);
      if (c < min_c) {
        min_c = c;
        *P.witness = {ia, ib + P.first};  // the intersecting pair nearest o so far: tried first next time
      }
      return;
    }
    const detail::Triangle& ta = pa.t;
    const double far = std::max({(ta.v0 - o).norm(), (ta.v1 - o).norm(), (ta.v2 - o).norm()});
    if (far >= min_c) return;
    const double dr = detail::triangle_distance(pa, pb);
    if (dr < d) min_c = std::min(min_c, far + dr);
  };
  // Small pairs of meshes (detail::pairwise) are searched pair by pair, l's triangles nearest
  // o first, skipping the triangles of either body that lie no nearer o than the best c so
  // far: an intersection point lies in both triangles, and a near pair's far + d_r is at least
  // the distance from o of the other triangle's nearest point. The minimum is the same either way.
  for (size_t p = 0; p < partners.size(); ++p) {
    const Partner& P = partners[p];
    o_B[p] = P.X_LB.inverse() * o;
    if (!detail::pairwise(*L.mesh, *P.mesh)) {
      push(static_cast<int>(p), 0, 0);
      continue;
    }
    detail::for_each_pair_nearest(
        *L.mesh, *P.mesh, P.X_LB, d, L.triangles_near_centre, L.centre_distances, o, min_c, data.stack,
        [&](int ia, int ib, const detail::PreparedTriangle& ta, const detail::PreparedTriangle& tb) {
          leaf(P, ia, ib, ta, tb);
          return true;
        });
  }
  const detail::Bvh& a = *L.mesh->bvh;
  while (!queue.empty()) {
    std::pop_heap(queue.begin(), queue.end(), later);
    const detail::QueuedPair q = queue.back();
    queue.pop_back();
    if (q.bound >= min_c) break;  // every remaining pair has a bound at least this large
    const Partner& P = partners[static_cast<size_t>(q.partner)];
    const detail::Bvh& b = *P.mesh->bvh;
    const auto& na = a.getBV(q.node_a);
    const auto& nb = b.getBV(q.node_b);
    const bool leaf_a = na.first_child < 0, leaf_b = nb.first_child < 0;
    if (leaf_a && leaf_b) {
      const int ia = -(na.first_child + 1), ib = -(nb.first_child + 1);
      leaf(P, ia, ib, L.mesh->prepared[static_cast<size_t>(ia)],
           detail::prepare(detail::placed_triangle(*P.mesh, ib, P.X_LB.linear(), P.X_LB.translation())));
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
  return std::max(0.0, L.extension + d - min_c);
}

}  // namespace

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
      value = known && !std::isnan(*known) ? *known : link_collision_value(world, data, l, d, active);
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
  if (body.kind == BodyId::Kind::Link) return "link '" + world.links[static_cast<size_t>(body.index)].name + "'";
  return "obstacle '" + world.obstacles[static_cast<size_t>(body.index)].name + "'";
}

std::string describe(const CollisionWorld& world, const CollisionPair& pair) {
  return body_name(world, BodyId::link(pair.link)) + " collides with " + body_name(world, pair.other);
}

}  // namespace tvplan
