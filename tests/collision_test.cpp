// Tests of the collision world (src/collision/): FCL yes/no and distance against closed forms,
// the safety-distance descent against FCL distance, triangle geometry, intersection segments,
// self-collision, moving obstacles, and the graded static rating of section 7.2.
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "collision/collision.h"
#include "io/io.h"
#include "collision/detail/bvh.h"
#include "collision/detail/triangle.h"
#include "model/build.h"
#include "sample_robots.h"

namespace tvplan {
namespace {

using detail::Triangle;
using detail::Vec3;

constexpr double kPi = 3.14159265358979323846;

Pose translation(double x, double y, double z) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Pose random_pose(std::mt19937_64& rng, double extent) {
  std::uniform_real_distribution<double> u(-extent, extent);
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  Pose X = Pose::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

/// Obstacle motion for tests: fixed, or translating with constant velocity from p0.
class TestMotion : public ObstacleMotion {
 public:
  TestMotion(const Pose& X0, const Eigen::Vector3d& velocity) : X0_(X0), v_(velocity) {}
  Pose pose(double t) const override {
    Pose X = X0_;
    X.translation() += v_ * t;
    return X;
  }
  bool is_static() const override { return v_.isZero(); }

 private:
  Pose X0_;
  Eigen::Vector3d v_;
};

Shape box(const Eigen::Vector3d& size, const Pose& X_FS = Pose::Identity()) {
  return sample::box_shape_at(size, X_FS);
}

Shape sphere(double r, int segments, const Pose& X_FS = Pose::Identity()) {
  Shape s;
  s.kind = Shape::Kind::Sphere;
  s.radius = r;
  s.X_FS = X_FS;
  s.mesh = tessellate_sphere(r, segments);
  return s;
}

Obstacle obstacle(const std::string& name, std::vector<Shape> shapes, const Pose& X0,
                  const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
  Obstacle o;
  o.name = name;
  o.shapes = std::move(shapes);
  o.motion = std::make_shared<TestMotion>(X0, v);
  o.sigma.translational = v.norm();
  return o;
}

/// A non-convex link: two boxes in an L (the shapes of several tests below).
std::vector<Shape> l_link() {
  return {box({0.6, 0.1, 0.1}, translation(0.3, 0, 0)), box({0.1, 0.5, 0.1}, translation(0.55, 0.25, 0))};
}

/// A robot of `links.size()` links in a chain (link i+1 hangs from link i by a revolute joint
/// at the link frame origin); poses are given to the collision world directly, so the joints
/// only define the tree. Adjacent links are excluded from self-collision, as finalize_robot does.
RobotModel chain_robot(std::vector<std::vector<Shape>> links) {
  RobotModel r;
  r.name = "chain";
  for (size_t i = 0; i < links.size(); ++i) {
    Link l;
    l.name = "link" + std::to_string(i);
    l.shapes = std::move(links[i]);
    r.links.push_back(l);
  }
  for (size_t i = 1; i < r.links.size(); ++i) {
    Joint j;
    j.name = "joint" + std::to_string(i);
    j.parent_link = static_cast<int>(i) - 1;
    j.child_link = static_cast<int>(i);
    j.dof = static_cast<int>(i) - 1;
    r.joints.push_back(j);
    r.links[i - 1].child_joints.push_back(static_cast<int>(i) - 1);
    r.links[i].parent_joint = static_cast<int>(i) - 1;
    r.self_collision_excluded.emplace_back(static_cast<int>(i) - 1, static_cast<int>(i));
  }
  return r;
}

struct World {
  Scene scene;
  CollisionWorld world;
  CollisionData data;
  World(RobotModel robot, std::vector<Obstacle> obstacles) {
    scene.robots.push_back(std::move(robot));
    scene.obstacles = std::move(obstacles);
    world = make_collision_world(scene, 0);
    data = make_collision_data(world);
  }
  World(const World&) = delete;
  void place(const std::vector<Pose>& X_WL, double t = 0) { place_bodies(world, data, X_WL, t); }
};

/// The rating tests' world: a base and the L-shaped link with its collision centre, among a
/// tessellated ball and a box.
RobotModel rated_l_link() {
  RobotModel robot = chain_robot({{}, l_link()});
  robot.links[1].collision_centre = Eigen::Vector3d(0.1, 0.05, 0);
  return robot;
}
std::vector<Obstacle> ball_and_slab() {
  return {obstacle("ball", {sphere(0.25, 16)}, translation(0.5, 0, 0)),
          obstacle("slab", {box({0.2, 0.7, 0.3})}, translation(-0.3, 0.2, 0.1))};
}

// ---- triangle geometry ----------------------------------------------------------------------

TEST(CollisionTriangles, IntersectionSegmentOfKnownPair) {
  // a lies in z = 0; b stands in the plane x = 0.5 and crosses z = 0 for y ∈ [0, 2].
  // a meets x = 0.5 for y ∈ [0, 1.5] (x + y ≤ 2), so the segment is (0.5, 0, 0)–(0.5, 1.5, 0).
  const Triangle a{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  const Triangle b{{0.5, -1, -1}, {0.5, 3, -1}, {0.5, 1, 1}};
  const detail::TriangleIntersection x = detail::intersect_triangles(a, b);
  ASSERT_EQ(x.num_points, 2);
  EXPECT_FALSE(x.coplanar);
  Vec3 p0 = x.p[0], p1 = x.p[1];
  if (p0.y() > p1.y()) std::swap(p0, p1);
  // 1e-12: the end points come from one division each; rounding only.
  EXPECT_LT((p0 - Vec3(0.5, 0, 0)).norm(), 1e-12);
  EXPECT_LT((p1 - Vec3(0.5, 1.5, 0)).norm(), 1e-12);
  EXPECT_EQ(detail::triangle_distance(a, b), 0);
  // Distance of a point to the segment: (0.5, 3, 0) is 1.5 beyond its far end.
  EXPECT_NEAR(detail::distance_to_intersection(Vec3(0.5, 3, 0), x), 1.5, 1e-12);
}

TEST(CollisionTriangles, CoplanarOverlapIsAPolygon) {
  const Triangle a{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  const Triangle b{{0.5, 0.5, 0}, {3, 0.5, 0}, {0.5, 3, 0}};
  const detail::TriangleIntersection x = detail::intersect_triangles(a, b);
  ASSERT_GE(x.num_points, 3);
  EXPECT_TRUE(x.coplanar);
  // The overlap is the triangle (0.5,0.5), (1.5,0.5), (0.5,1.5): every corner satisfies both.
  for (int i = 0; i < x.num_points; ++i) {
    const Vec3& p = x.p[static_cast<size_t>(i)];
    EXPECT_GE(p.x(), 0.5 - 1e-12);  // 1e-12: rounding of the clipping
    EXPECT_GE(p.y(), 0.5 - 1e-12);
    EXPECT_LE(p.x() + p.y(), 2 + 1e-12);
  }
  // A point above the overlap's interior is at its height from it.
  EXPECT_NEAR(detail::distance_to_intersection(Vec3(0.7, 0.7, 3), x), 3, 1e-12);
  // Shifted off the plane by 1e-3 the pair no longer meets, and the distance is that shift.
  Triangle c = b;
  c.v0.z() = c.v1.z() = c.v2.z() = 1e-3;
  EXPECT_EQ(detail::intersect_triangles(a, c).num_points, 0);
  EXPECT_NEAR(detail::triangle_distance(a, c), 1e-3, 1e-15);
}

TEST(CollisionTriangles, DistanceMatchesDenseSampling) {
  // The exact distance may never exceed the distance of any two sampled points of the
  // triangles, and must come within the sampling resolution of the sampled minimum.
  const uint64_t seed = 20240611;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  auto random_triangle = [&](double shift) {
    return Triangle{{u(rng) + shift, u(rng), u(rng)}, {u(rng) + shift, u(rng), u(rng)}, {u(rng) + shift, u(rng), u(rng)}};
  };
  const int n = 24;  // barycentric grid resolution
  for (int trial = 0; trial < 200; ++trial) {
    const Triangle a = random_triangle(0), b = random_triangle(trial % 2 ? 1.5 : 0.3);
    Vec3 pa, pb;
    const double d = detail::triangle_distance(a, b, &pa, &pb);
    EXPECT_NEAR((pa - pb).norm(), d, 1e-12);  // the reported points realise the distance
    double sampled = kInfinity;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Vec3 p = a.v0 + (a.v1 - a.v0) * (double(i) / n) + (a.v2 - a.v0) * (double(j) / n);
        Vec3 q;
        sampled = std::min(sampled, std::sqrt(detail::point_triangle_closest(p, b, q)));
      }
    EXPECT_LE(d, sampled + 1e-12);  // rounding only
    // A grid of spacing h on a (edges ≤ 2√3) leaves every point of a within h·2√3 of a sample.
    EXPECT_GE(d, sampled - 2 * std::sqrt(3.0) * 2 / n * 1.01);
    // triangles_farther_than (box gap, planes, edge-pair axes, then the exact distance) agrees
    // with the exact distance away from it.
    for (double f : {0.0, 0.5, 0.9, 0.99})
      EXPECT_EQ(detail::triangles_farther_than(a, b, d * f), d > 0) << "trial " << trial << ", " << f << " d";
    for (double f : {1.01, 1.1, 2.0})
      EXPECT_FALSE(detail::triangles_farther_than(a, b, d * f + 1e-12)) << "trial " << trial << ", " << f << " d";
    // triangles_within stops at the first pair within d: exactly triangle_distance ≤ d, also at
    // the distance itself and one ulp below it.
    const detail::PreparedTriangle qa = detail::prepare(a), qb = detail::prepare(b);
    EXPECT_TRUE(detail::triangles_within(qa, qb, d)) << "trial " << trial;
    if (d > 0) {
      EXPECT_FALSE(detail::triangles_within(qa, qb, std::nextafter(d, 0.0))) << "trial " << trial;
    }
    EXPECT_EQ(detail::triangles_within(qa, qb, 0.5), d <= 0.5) << "trial " << trial;
  }
}

TEST(CollisionTriangles, PlaneTestAndIntersectionFromSharedDistances) {
  // separated_by_planes_else_intersect (C_l's leaves) computes the two plane tests and the
  // intersection from one set of signed distances: the same answers and the same points as
  // separated_by_planes then intersect_triangles, on random pairs (a third intersecting, some
  // with a degenerate triangle) and safety distances 0 and 0.2.
  const uint64_t seed = 20261224;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  int separated = 0, intersecting = 0, neither = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const double shift = trial % 3 == 0 ? 0.2 : 1.2;
    Triangle a{{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
    const Triangle b{{u(rng) + shift, u(rng), u(rng)}, {u(rng) + shift, u(rng), u(rng)}, {u(rng) + shift, u(rng), u(rng)}};
    if (trial % 50 == 7) a.v2 = a.v1;  // a sliver
    const detail::PreparedTriangle pa = detail::prepare(a), pb = detail::prepare(b);
    for (double d : {0.0, 0.2}) {
      detail::TriangleIntersection x;
      const bool sep = detail::separated_by_planes_else_intersect(pa, pb, d, x);
      ASSERT_EQ(sep, detail::separated_by_planes(pa, pb, d)) << "trial " << trial;
      if (sep) {
        ++separated;
        continue;
      }
      const detail::TriangleIntersection y = detail::intersect_triangles(pa, pb);
      ASSERT_EQ(x.num_points, y.num_points) << "trial " << trial;
      ASSERT_EQ(x.coplanar, y.coplanar) << "trial " << trial;
      for (int i = 0; i < x.num_points; ++i) EXPECT_EQ(x.p[i], y.p[i]) << "trial " << trial;
      x.num_points > 0 ? ++intersecting : ++neither;
    }
  }
  std::printf("separated %d, intersecting %d, neither %d\n", separated, intersecting, neither);
  EXPECT_GT(separated, 100);
  EXPECT_GT(intersecting, 50);
  EXPECT_GT(neither, 50);
}

TEST(CollisionTriangles, BoxSeparationWithSafetyDistance) {
  // Two unit cubes (half-extent 0.5), b shifted by 1.3 along x: gap 0.3.
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  const Vec3 e(0.5, 0.5, 0.5);
  EXPECT_TRUE(detail::boxes_separated(R, Vec3(1.3, 0, 0), e, e, 0.29));
  EXPECT_FALSE(detail::boxes_separated(R, Vec3(1.3, 0, 0), e, e, 0.31));
  // Rotated 45° about z: its corner reaches 0.5·√2 along x, gap 1.3 − 0.5 − 0.7071 = 0.0929.
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double gap = 1.3 - 0.5 - 0.5 * std::sqrt(2.0);
  EXPECT_TRUE(detail::boxes_separated(Rz, Vec3(1.3, 0, 0), e, e, gap - 1e-3));
  EXPECT_FALSE(detail::boxes_separated(Rz, Vec3(1.3, 0, 0), e, e, gap + 1e-3));
}

// ---- the world: yes/no, distance, safety distance -------------------------------------------

TEST(CollisionWorld, BoxAgainstBoxMatchesClosedForm) {
  World w(chain_robot({{box({1, 1, 1})}}), {obstacle("cube", {box({1, 1, 1})}, translation(1.3, 0, 0))});
  for (double x : {-0.4, 0.0, 0.2, 0.29, 0.31, 0.5, 1.0}) {
    w.place({translation(x, 0, 0)});
    const double gap = 1.3 - 1 - x;  // faces at 0.5 + x and 0.8
    EXPECT_EQ(in_collision(w.world, w.data), gap < 0) << "x = " << x;
    // FCL's mesh distance is exact up to rounding; 1e-9 [m] covers it.
    EXPECT_NEAR(minimum_distance(w.world, w.data), std::max(0.0, gap), 1e-9) << "x = " << x;
    if (gap > 0) {
      EXPECT_TRUE(free_with_safety_distance(w.world, w.data, gap - 1e-6));
      EXPECT_FALSE(free_with_safety_distance(w.world, w.data, gap + 1e-6));
    } else {
      EXPECT_FALSE(free_with_safety_distance(w.world, w.data, 0));
    }
  }
  // Rotated by 45° about z, the link's edge is 0.5·√2 from its centre.
  Pose X = translation(0, 0, 0);
  X.linear() = Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w.place({X});
  EXPECT_NEAR(minimum_distance(w.world, w.data), 0.8 - 0.5 * std::sqrt(2.0), 1e-9);
  EXPECT_FALSE(in_collision(w.world, w.data));
}

TEST(CollisionWorld, SphereAgainstSphereMatchesClosedForm) {
  // Tessellated spheres circumscribe the sphere, with their vertices at one radius R > r from
  // the centre. With an even number of meridians both have a vertex on the x axis at the
  // equator, the extreme points along x, so the mesh distance of two spheres side by side along
  // x is the gap of spheres of radius R: at most, and less than 2(R − r) below, the true gap.
  const double r = 0.3;
  const Shape ball = sphere(r, 32);
  const double R = ball.mesh.vertices.front().norm();
  ASSERT_GT(R, r);
  ASSERT_LT(R, 1.02 * r);
  World w(chain_robot({{ball}}), {obstacle("ball", {ball}, translation(1, 0, 0))});
  for (double x : {0.0, 0.2, 0.39, 0.41, 0.6}) {
    w.place({translation(x, 0, 0)});
    const double gap = 1 - x - 2 * R;
    EXPECT_NEAR(minimum_distance(w.world, w.data), std::max(0.0, gap), 1e-9) << x;  // rounding
    EXPECT_EQ(in_collision(w.world, w.data), gap < 0) << x;
    if (gap > 0) {
      EXPECT_TRUE(free_with_safety_distance(w.world, w.data, gap * 0.999)) << x;
      EXPECT_FALSE(free_with_safety_distance(w.world, w.data, gap * 1.001)) << x;
    }
  }
}

TEST(CollisionWorld, SafetyDistanceAgreesWithFclDistance) {
  // Random poses of a non-convex link (two boxes in an L) against a tessellated sphere, a
  // rotated box and a U of three boxes (bodies of several shapes are tested shape by shape,
  // MeshGeometry::parts). free-with-d must hold exactly when the FCL distance exceeds d; both
  // compute exact triangle distances, so they may disagree only within rounding: 1e-9 [m].
  const uint64_t seed = 7001;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ud(0, 0.4);
  Pose X_S = Pose::Identity();
  X_S.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  World w(chain_robot({l_link()}),
          {obstacle("ball", {sphere(0.25, 16)}, translation(0.5, 0, 0)),
           obstacle("slab", {box({0.2, 0.7, 0.3}, X_S)}, translation(-0.4, 0.2, 0.1)),
           obstacle("u",
                    {box({0.1, 0.5, 0.3}, translation(-0.2, 0, 0)), box({0.1, 0.5, 0.3}, translation(0.2, 0, 0)),
                     box({0.5, 0.1, 0.3}, translation(0, -0.25, 0))},
                    translation(0, -0.5, -0.2))});
  int free_count = 0, near_count = 0, colliding = 0;
  const double tol = 1e-9;
  for (int trial = 0; trial < 400; ++trial) {
    w.place({random_pose(rng, 0.7)});
    const double d = ud(rng);
    for (int o = 0; o < 3; ++o) {
      const double dist = pair_distance(w.world, w.data, {0, BodyId::obstacle(o)});
      const bool free = pair_free_with_distance(w.world, w.data, {0, BodyId::obstacle(o)}, d);
      if (dist > d + tol) {
        EXPECT_TRUE(free) << "trial " << trial << " obstacle " << o << " distance " << dist << " d " << d;
        ++free_count;
      } else if (dist < d - tol) {
        EXPECT_FALSE(free) << "trial " << trial << " obstacle " << o << " distance " << dist << " d " << d;
        dist == 0 ? ++colliding : ++near_count;
      }
    }
  }
  std::printf("free %d, within d %d, colliding %d\n", free_count, near_count, colliding);
  EXPECT_GT(free_count, 50);  // the sample covers both outcomes
  EXPECT_GT(near_count, 50);
  EXPECT_GT(colliding, 20);
}

TEST(CollisionWorld, BoxPairsAnswerAsTheirTriangles) {
  // Two boxes are decided by their exact distance (detail::box_pair_answer: separating axes,
  // then GJK with certificates). Against the triangle descent of the same boxes without that
  // path, on random boxes, poses and distances d — a third of them within 1e-6 m or 1e-9 m of
  // the boxes' FCL distance, where only the certificates' margins keep the answers equal — every
  // answer box_pair_answer gives must be the triangles' answer, and the undecided ones are
  // left to the triangles. Each kind of answer occurs.
  const uint64_t seed = 7003;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> size(0.02, 0.6), ud(0, 0.3), near(-1e-6, 1e-6);
  detail::TraversalScratch scratch;
  int by_axes = 0, by_gjk = 0, too_close = 0, too_close_by_corner = 0, unknown = 0, inside_free = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    // Every tenth pair: B a small cube inside A, its surface apart from A's (meshes are
    // surfaces: the triangles find such a pair free beyond d, which the solids' overlap must
    // not contradict).
    const bool inside = trial % 10 == 5;
    const auto A = detail::build_geometry({box({size(rng), size(rng), size(rng)}, random_pose(rng, 0.2))}, "a");
    const auto B = inside ? detail::build_geometry({box({0.01, 0.01, 0.01})}, "b")
                          : detail::build_geometry({box({size(rng), size(rng), size(rng)}, random_pose(rng, 0.2))}, "b");
    ASSERT_TRUE(A->box && B->box);
    auto plain_a = std::make_shared<detail::MeshGeometry>(*A), plain_b = std::make_shared<detail::MeshGeometry>(*B);
    plain_a->box.reset();
    plain_b->box.reset();
    Pose X_AB = random_pose(rng, 0.7);
    if (inside) X_AB.translation() = A->box->X_BS.translation();
    double d = inside ? 0.001 : ud(rng);
    if (trial % 3 == 0) {
      fcl::CollisionObjectd oa(A->bvh), ob(B->bvh, X_AB);
      fcl::DistanceRequestd request;
      request.enable_nearest_points = false;
      fcl::DistanceResultd result;
      fcl::distance(&oa, &ob, request, result);
      d = std::max(0.0, result.min_distance + near(rng) * (trial % 2 ? 1 : 1e-3));
    }
    const bool triangles = detail::free_with_distance(*plain_a, *plain_b, X_AB, d, scratch);
    const detail::BoxPairAnswer answer = detail::box_pair_answer(*A, *B, X_AB, d);
    EXPECT_EQ(triangles, detail::free_with_distance(*A, *B, X_AB, d, scratch)) << "trial " << trial;
    if (inside && triangles) ++inside_free;
    if (answer == detail::BoxPairAnswer::Unknown) {
      ++unknown;
      continue;
    }
    EXPECT_EQ(answer == detail::BoxPairAnswer::Free, triangles) << "trial " << trial << " d " << d;
    if (answer == detail::BoxPairAnswer::TooClose) {
      ++too_close;
      if (detail::box_corner_within(*A, *B, X_AB, d)) ++too_close_by_corner;  // else by GJK's points
    } else {
      const Pose X_ab = A->box->X_BS.inverse() * X_AB * B->box->X_BS;
      detail::boxes_separated(X_ab.linear(), X_ab.translation(), A->box->half, B->box->half, d + 1e-12) ? ++by_axes
                                                                                                      : ++by_gjk;
    }
  }
  std::printf("free by the axes %d, free by GJK %d, too close %d (by a corner %d), left to the triangles %d; "
              "inside and free %d\n",
              by_axes, by_gjk, too_close, too_close_by_corner, unknown, inside_free);
  EXPECT_GT(by_axes, 100);
  EXPECT_GT(by_gjk, 20);
  EXPECT_GT(too_close, 100);
  EXPECT_GT(too_close_by_corner, 50);               // the corner certificate (box_corner_within)
  EXPECT_GT(too_close - too_close_by_corner, 20);   // and GJK's points where no corner is near
  EXPECT_GT(unknown, 100);
  EXPECT_GT(inside_free, 100);
}

TEST(CollisionWorld, ConvexBoundsProveOnlyWhatTheTrianglesShow) {
  // detail::convex_bounds_apart certifies "farther apart than d" for bodies of one box,
  // cylinder or sphere from the solids that contain their triangles. On random shapes, poses
  // and distances d (a third of them within 1e-6 m of the meshes' FCL distance), every pair it
  // certifies must be free by the triangle descent without it; it must certify often, and the
  // answer of free_with_distance must be the triangles' either way.
  const uint64_t seed = 7011;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> size(0.02, 0.4), ud(0, 0.3), near(-1e-6, 1e-6);
  std::uniform_int_distribution<int> kind(0, 2), segments(3, 20);
  auto shape = [&]() {
    const Pose X = random_pose(rng, 0.2);
    switch (kind(rng)) {
      case 0: return box({size(rng), size(rng), size(rng)}, X);
      case 1: return sphere(size(rng), segments(rng), X);
      default: {
        Shape c;
        c.kind = Shape::Kind::Cylinder;
        c.radius = size(rng);
        c.length = 2 * size(rng);
        c.X_FS = X;
        c.mesh = tessellate_cylinder(c.radius, c.length, segments(rng));
        return c;
      }
    }
  };
  detail::TraversalScratch scratch;
  int certified = 0, tight = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const auto A = detail::build_geometry({shape()}, "a");
    const auto B = detail::build_geometry({shape()}, "b");
    ASSERT_TRUE(A->convex && B->convex);
    auto plain_a = std::make_shared<detail::MeshGeometry>(*A), plain_b = std::make_shared<detail::MeshGeometry>(*B);
    plain_a->convex.reset();
    plain_b->convex.reset();
    plain_a->box.reset();
    plain_b->box.reset();
    const Pose X_AB = random_pose(rng, 0.7);
    double d = ud(rng);
    if (trial % 3 == 0) {
      fcl::CollisionObjectd oa(A->bvh), ob(B->bvh, X_AB);
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      fcl::distance(&oa, &ob, request, result);
      d = std::max(0.0, result.min_distance + near(rng));
    }
    const bool triangles = detail::free_with_distance(*plain_a, *plain_b, X_AB, d, scratch);
    EXPECT_EQ(triangles, detail::free_with_distance(*A, *B, X_AB, d, scratch)) << "trial " << trial;
    if (!detail::convex_bounds_apart(*A, *B, X_AB, d)) continue;
    ++certified;
    if (trial % 3 == 0) ++tight;
    EXPECT_TRUE(triangles) << "trial " << trial << " d " << d;
  }
  std::printf("certified free %d of 3000 (%d within 1e-6 m of the distance)\n", certified, tight);
  EXPECT_GT(certified, 300);
}

TEST(CollisionWorld, WitnessPairsChangeNoAnswer) {
  // free_with_safety_distances tries first the triangle pair that last proved a pair too close
  // (CollisionData::witness). Along a random walk of small steps (as a bisection or a move
  // sees them) the answers, per link and overall, must equal those of a fresh scratch without
  // any history, while fewer tree descents are begun. (Fewer leaf pairs too, until the
  // descent went nearer children first: it now meets a pair too close within a few leaf
  // pairs, about what the witnesses that miss cost on this walk. In the planner they still
  // pay: puma-star's plan takes 875 M instructions with them, 1,050 M without, bench/RESULTS.md.)
  const uint64_t seed = 7002;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step(0, 0.02);
  World w(chain_robot({l_link(),
                       {box({0.4, 0.1, 0.1})},
                       {sphere(0.12, 12)}}),
          {obstacle("ball", {sphere(0.25, 16)}, translation(0.5, 0, 0)),
           obstacle("slab", {box({0.2, 0.7, 0.3})}, translation(-0.2, 0.2, 0.1))});
  std::vector<Pose> X = {random_pose(rng, 0.6), random_pose(rng, 0.6), random_pose(rng, 0.6)};
  std::vector<double> margin = {0.05, 0.05, 0.05};
  long long with_history = 0, fresh_tests = 0, descents_with_history = 0, fresh_descents = 0;
  int too_close = 0, free_count = 0;
  for (int trial = 0; trial < 600; ++trial) {
    for (Pose& x : X) {
      x.translation() += Eigen::Vector3d(step(rng), step(rng), step(rng));
      x.translation() = x.translation().cwiseMax(-0.9).cwiseMin(0.9);
      x.linear() = (Eigen::AngleAxisd(step(rng), Eigen::Vector3d::UnitZ()) * x.linear()).eval();
    }
    for (double& m : margin) m = std::clamp(m + 0.2 * step(rng), 0.0, 0.15);
    SafetyDistanceRequest request;
    request.distances.link = margin;
    request.distances.obstacle = {0, 0};
    request.decide_every_link = true;
    w.place(X);
    SafetyDistanceResult result_a, result_b;
    const long long before = w.data.triangle_tests, descents_before = w.data.descents;
    const bool a = free_with_safety_distances(w.world, w.data, request, result_a);
    with_history += w.data.triangle_tests - before;
    descents_with_history += w.data.descents - descents_before;
    CollisionData fresh = make_collision_data(w.world);
    place_bodies(w.world, fresh, X, 0);
    const bool b = free_with_safety_distances(w.world, fresh, request, result_b);
    fresh_tests += fresh.triangle_tests;
    fresh_descents += fresh.descents;
    ASSERT_EQ(a, b) << "trial " << trial;
    ASSERT_EQ(result_a.link_free, result_b.link_free) << "trial " << trial;
    a ? ++free_count : ++too_close;
  }
  std::printf("free %d, too close %d; leaf pairs %lld with witnesses, %lld without; descents %lld, %lld\n",
              free_count, too_close, with_history, fresh_tests, descents_with_history, fresh_descents);
  EXPECT_GT(free_count, 50);  // the walk sees both outcomes
  EXPECT_GT(too_close, 50);
  EXPECT_LT(descents_with_history, fresh_descents);
}

TEST(CollisionWorld, TriangleContactsGiveSegmentsOnBothSurfaces) {
  // Two unit cubes, the obstacle shifted by (0.6, 0.3, 0.2) and turned 10° about x: their
  // surfaces cross; every intersection segment end point lies on both cube surfaces.
  Pose X_O = translation(0.6, 0.3, 0.2);
  X_O.linear() = Eigen::AngleAxisd(10 * kPi / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  World w(chain_robot({{box({1, 1, 1})}}), {obstacle("cube", {box({1, 1, 1})}, X_O)});
  w.place({Pose::Identity()});
  const auto contacts = triangle_contacts(w.world, w.data, 0, BodyId::obstacle(0), 0);
  ASSERT_FALSE(contacts.empty());
  double length = 0;
  auto on_surface = [](const Vec3& p) { return std::abs(p.cwiseAbs().maxCoeff() - 0.5) < 1e-9; };  // rounding
  for (const TriangleContact& c : contacts) {
    ASSERT_TRUE(c.intersecting);
    ASSERT_FALSE(c.intersection.coplanar);
    for (int k = 0; k < 2; ++k) {
      const Vec3& p = c.intersection.p[static_cast<size_t>(k)];
      EXPECT_TRUE(on_surface(p)) << p.transpose();
      EXPECT_TRUE(on_surface(X_O.inverse() * p)) << p.transpose();
    }
    length += (c.intersection.p[1] - c.intersection.p[0]).norm();
  }
  EXPECT_GT(length, 0.5);  // the crossing curve runs around the overlapping corner region
  // Near pairs without intersection appear only with d > 0, each with its exact distance.
  w.place({translation(-0.15 - 0.45, 0, 0)});  // now apart
  ASSERT_FALSE(in_collision(w.world, w.data));
  const double dist = minimum_distance(w.world, w.data);
  EXPECT_TRUE(triangle_contacts(w.world, w.data, 0, BodyId::obstacle(0), dist * 0.999).empty());
  const auto near = triangle_contacts(w.world, w.data, 0, BodyId::obstacle(0), dist + 0.01);
  ASSERT_FALSE(near.empty());
  double closest = kInfinity;
  for (const auto& c : near) {
    EXPECT_FALSE(c.intersecting);
    closest = std::min(closest, c.distance);
  }
  EXPECT_NEAR(closest, dist, 1e-9);  // both exact triangle distances; rounding
}

// Fails if the walk of SelfPairs misses, repeats or misorders a pair of the definition (both
// links with triangles, a < b, not excluded), or if size() or contains() disagree with it.
TEST(SelfPairs, WalkIsEveryPairOfTheDefinitionInOrder) {
  const uint64_t seed = 20261218;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  for (int round = 0; round < 300; ++round) {
    const int n = static_cast<int>(rng() % 13);
    std::vector<char> mesh(static_cast<size_t>(n));
    for (char& m : mesh) m = rng() % 4 != 0;
    std::vector<std::pair<int, int>> excluded;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (rng() % 3 == 0) excluded.emplace_back(a, b);
    std::vector<std::pair<int, int>> expected;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (mesh[static_cast<size_t>(a)] && mesh[static_cast<size_t>(b)] &&
            !std::binary_search(excluded.begin(), excluded.end(), std::make_pair(a, b)))
          expected.emplace_back(a, b);
    const SelfPairs pairs(mesh, excluded);
    std::vector<std::pair<int, int>> walked;
    for (auto ab : pairs) walked.push_back(ab);
    ASSERT_EQ(walked, expected) << "round " << round << ", " << n << " links";
    EXPECT_EQ(pairs.size(), expected.size()) << "round " << round;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const auto ab = std::make_pair(std::min(a, b), std::max(a, b));
        EXPECT_EQ(pairs.contains(a, b), std::find(expected.begin(), expected.end(), ab) != expected.end());
      }
  }
}

// Fails if the broad phase of colliding_pairs, pairs_within_distance or minimum_distance drops
// a pair (or misorders them): each must equal the same query over every tested pair.
TEST(CollisionWorld, BroadPhaseQueriesMatchEveryPair) {
  const uint64_t seed = 20261219;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::vector<std::vector<Shape>> shapes;
  for (int l = 0; l < 30; ++l) shapes.push_back(l % 7 == 3 ? std::vector<Shape>{} : std::vector<Shape>{box({0.3, 0.2, 0.1})});
  std::vector<Obstacle> obstacles;
  for (int o = 0; o < 4; ++o) obstacles.push_back(obstacle("o" + std::to_string(o), {box({0.5, 0.3, 0.2})}, random_pose(rng, 1)));
  obstacles.push_back(obstacle("empty", {}, Pose::Identity()));
  World w(chain_robot(shapes), obstacles);
  for (int round = 0; round < 20; ++round) {
    std::vector<Pose> X_WL;
    for (int l = 0; l < 30; ++l) X_WL.push_back(random_pose(rng, 1.2));
    w.place(X_WL);
    std::vector<CollisionPair> every;  // in for-each-pair order: links base → tips, then self pairs
    for (int l : w.world.link_order)
      for (int o = 0; o < w.world.num_obstacles(); ++o)
        if (is_tested(w.world, {l, BodyId::obstacle(o)})) every.push_back({l, BodyId::obstacle(o)});
    for (auto [a, b] : w.world.self_pairs) every.push_back({a, BodyId::link(b)});
    const double d = 0.05;
    std::vector<std::string> near, touching, near_broad, touching_broad;
    double nearest = kInfinity;
    for (const CollisionPair& p : every) {
      if (!pair_free_with_distance(w.world, w.data, p, d)) near.push_back(describe(w.world, p));
      nearest = std::min(nearest, pair_distance(w.world, w.data, p));
    }
    for (const CollisionPair& p : pairs_within_distance(w.world, w.data, d)) near_broad.push_back(describe(w.world, p));
    EXPECT_EQ(near_broad, near) << "round " << round;
    for (const CollisionPair& p : colliding_pairs(w.world, w.data)) touching_broad.push_back(describe(w.world, p));
    for (const CollisionPair& p : every)
      if (std::find(near_broad.begin(), near_broad.end(), describe(w.world, p)) != near_broad.end() &&
          !triangle_contacts(w.world, w.data, p.link, p.other, 0).empty())
        touching.push_back(describe(w.world, p));
    EXPECT_EQ(touching_broad, touching) << "round " << round;
    CollisionPair closest;
    EXPECT_EQ(minimum_distance(w.world, w.data, &closest), nearest) << "round " << round;
    EXPECT_EQ(pair_distance(w.world, w.data, closest), nearest) << "round " << round;
  }
}

TEST(CollisionWorld, SelfCollisionSkipsExcludedPairs) {
  // Three boxes; link 1 and 2 are adjacent (excluded), link 0 and 2 are not.
  World w(chain_robot({{box({0.4, 0.4, 0.4})}, {box({0.4, 0.4, 0.4})}, {box({0.4, 0.4, 0.4})}}), {});
  ASSERT_EQ(w.world.self_pairs.size(), 1u);
  // All three overlap each other: only (0, 2) counts.
  w.place({Pose::Identity(), translation(0.1, 0, 0), translation(0.2, 0, 0)});
  CollisionPair p;
  ASSERT_TRUE(in_collision(w.world, w.data, &p));
  EXPECT_EQ(describe(w.world, p), "link 'link0' collides with link 'link2'");
  // Links 0 and 1 overlap, 2 far away: adjacent overlap is ignored.
  w.place({Pose::Identity(), translation(0.1, 0, 0), translation(2, 0, 0)});
  EXPECT_FALSE(in_collision(w.world, w.data));
  // Link 2 is 2 − 0.2 − 0.2 = 1.6 from link 0 (its only tested partner).
  EXPECT_TRUE(free_with_safety_distance(w.world, w.data, 1.59));
  EXPECT_FALSE(free_with_safety_distance(w.world, w.data, 1.61));
  // The rating charges the self-collision to the link farther out (section 7.2).
  w.place({Pose::Identity(), translation(0, 2, 0), translation(0.2, 0, 0)});
  std::vector<double> per_link;
  EXPECT_GT(rate_configuration(w.world, w.data, 0, &per_link), 0);
  EXPECT_EQ(per_link[0], 0);
  EXPECT_EQ(per_link[1], 0);
  EXPECT_GT(per_link[2], 0);
}

TEST(CollisionWorld, MovingObstacleCollidesOnlyWhileItPasses) {
  // A cube moving along x at 1 m/s from x = −3 crosses a unit-cube link at the origin while
  // −1 < −3 + t < 1, i.e. for t ∈ (2, 4).
  World w(chain_robot({{box({1, 1, 1})}}),
          {obstacle("pusher", {box({1, 1, 1})}, translation(-3, 0, 0), Eigen::Vector3d(1, 0, 0))});
  for (double t : {0.0, 1.5, 1.99, 2.01, 3.0, 3.99, 4.01, 5.0}) {
    w.place({Pose::Identity()}, t);
    const bool expected = t > 2 && t < 4;
    CollisionPair p;
    EXPECT_EQ(in_collision(w.world, w.data, &p), expected) << "t = " << t;
    if (expected) {
      EXPECT_EQ(describe(w.world, p), "link 'link0' collides with obstacle 'pusher'");
      EXPECT_EQ(colliding_pairs(w.world, w.data).size(), 1u);
    }
    EXPECT_NEAR(minimum_distance(w.world, w.data), std::max(0.0, std::abs(-3 + t) - 1), 1e-9) << t;
  }
}

TEST(CollisionWorld, MalformedMeshIsAnInputError) {
  Shape s = box({1, 1, 1});
  s.source_line = 17;
  s.mesh.triangles[3] = Eigen::Vector3i(0, 1, 99);
  Scene scene;
  scene.robots.push_back(chain_robot({{s}}));
  try {
    make_collision_world(scene, 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 17);
    EXPECT_NE(std::string(e.what()).find("link 'link0'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_collision_world(scene, 1), InputError);
}

// ---- the static rating (section 7.2) --------------------------------------------------------

/// A link box spanning x ∈ [0, 1] of its frame (collision centre at the origin) pulled out of a
/// big box obstacle whose face is at world x = 0.6; `shift` moves the link by −shift along x.
TEST(CollisionStaticRating, StaticRatingFallsMonotonicallyToZero) {
  const Eigen::Vector3d size(1, 0.1, 0.1);
  RobotModel robot = chain_robot({{}, {box(size, translation(0.5, 0, 0))}});
  World w(std::move(robot), {obstacle("wall", {box({2, 2, 2})}, translation(1.6, 0, 0))});
  const double d = 0.05;
  double last = kInfinity;
  int zero_from = -1;
  for (int i = 0; i <= 60; ++i) {
    const double shift = 0.01 * i + 0.005;  // odd half-centimetres: never face-to-face with the wall
    w.place({Pose::Identity(), translation(-shift, 0, 0)});
    std::vector<double> per_link;
    const double r = rate_configuration(w.world, w.data, d, &per_link);
    EXPECT_EQ(r, per_link[1]);
    // While the link pierces the wall (shift < 0.4) the intersection is the outline of the link's
    // cross-section at link-frame x = 0.6 + shift, nearest to the centre at (0.6 + shift, 0.05, 0);
    // the rating is r_l + d − |that point|, r_l the distance of a far corner (1, ±0.05, ±0.05).
    const double r_l = std::sqrt(1 + 2 * 0.05 * 0.05);
    if (shift < 0.4) {
      EXPECT_NEAR(r, r_l + d - std::hypot(0.6 + shift, 0.05), 1e-9) << shift;  // exact geometry; rounding
      EXPECT_TRUE(in_collision(w.world, w.data));
    } else if (shift < 0.4 + d) {
      EXPECT_NEAR(r, d - (shift - 0.4), 1e-9) << shift;  // within d: the violated part of d
    } else {
      EXPECT_EQ(r, 0) << shift;
      EXPECT_TRUE(free_with_safety_distance(w.world, w.data, d));
      if (zero_from < 0) zero_from = i;
    }
    EXPECT_LT(r, last + 1e-12) << "rating must not rise as the link leaves, shift " << shift;
    if (r > 0) {
      EXPECT_LT(r, last) << shift;  // strictly graded while in contact
    }
    last = r;
  }
  EXPECT_GT(zero_from, 0);
}

TEST(CollisionStaticRating, RatingFallsAsMovingObstacleLeaves) {
  // The same link held still; the wall moves away along +x at 0.1 m/s.
  RobotModel robot = chain_robot({{}, {box({1, 0.1, 0.1}, translation(0.5, 0, 0))}});
  World w(std::move(robot), {obstacle("wall", {box({2, 2, 2})}, translation(1.6, 0, 0), Eigen::Vector3d(0.1, 0, 0))});
  const double d = 0.02;
  double last = kInfinity;
  bool reached_zero = false;
  for (int i = 0; i <= 50; ++i) {
    const double t = 0.1 * i + 0.05;
    w.place({Pose::Identity(), Pose::Identity()}, t);
    const double r = rate_configuration(w.world, w.data, d);
    EXPECT_LE(r, last) << "t = " << t;
    if (r > 0) {
      EXPECT_LT(r, last) << t;
    }
    if (r == 0) reached_zero = true;
    last = r;
  }
  EXPECT_TRUE(reached_zero);
}

/// C_l of link 1 of `robot` at random poses among `obstacles` (rate_configuration) against every
/// triangle pair within d (triangle_contacts: no pruning); returns (intersecting, near only).
std::pair<int, int> check_best_first_search(RobotModel robot, std::vector<Obstacle> obstacles, uint64_t seed) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  World w(std::move(robot), std::move(obstacles));
  const double d = 0.05;
  int intersecting = 0, near_only = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Pose X = random_pose(rng, 0.6);
    w.place({Pose::Identity(), X});
    std::vector<double> per_link;
    rate_configuration(w.world, w.data, d, &per_link);
    const auto& L = w.world.links[1];
    const Vec3 o_W = X * L.collision_centre;
    bool any_x = false;
    double min_c = kInfinity, min_dr = kInfinity;
    for (int ob = 0; ob < w.world.num_obstacles(); ++ob)
      for (const TriangleContact& c : triangle_contacts(w.world, w.data, 1, BodyId::obstacle(ob), d)) {
        if (c.intersecting) {
          any_x = true;
          min_c = std::min(min_c, detail::distance_to_intersection(o_W, c.intersection));
        } else {
          const Triangle t = L.mesh->triangle(c.link_triangle);
          const double far = std::max({(X * t.v0 - o_W).norm(), (X * t.v1 - o_W).norm(), (X * t.v2 - o_W).norm()});
          min_c = std::min(min_c, far + c.distance);
          min_dr = std::min(min_dr, c.distance);
        }
      }
    const double expected = any_x ? L.extension + d - min_c : (min_dr < kInfinity ? d - min_dr : 0.0);
    EXPECT_NEAR(per_link[1], expected, 1e-12) << "trial " << trial;
    any_x ? ++intersecting : (min_dr < kInfinity ? ++near_only : 0);
  }
  return {intersecting, near_only};
}

std::vector<Obstacle> ball_slab_and_u() {
  std::vector<Obstacle> obstacles = ball_and_slab();
  obstacles.push_back(obstacle("u",
                               {box({0.1, 0.5, 0.3}, translation(-0.2, 0, 0)), box({0.1, 0.5, 0.3}, translation(0.2, 0, 0)),
                                box({0.5, 0.1, 0.3}, translation(0, -0.25, 0))},
                               translation(0, -0.45, -0.1)));
  return obstacles;
}

TEST(CollisionStaticRating, BestFirstSearchEqualsBruteForce) {
  // C_l from every triangle pair within d against the pruned best-first search of
  // rate_configuration, on random poses of a non-convex link among a sphere, a box and a U of
  // three boxes. Both evaluate the same exact formulas: agreement to rounding, 1e-12. The link
  // and the box are searched pair by pair, the link and the sphere through the trees, the U
  // shape by shape (MeshGeometry::parts).
  World w(rated_l_link(), ball_slab_and_u());
  ASSERT_FALSE(detail::pairwise(*w.world.links[1].mesh, *w.world.obstacles[0].mesh));
  ASSERT_TRUE(detail::pairwise(*w.world.links[1].mesh, *w.world.obstacles[1].mesh));
  ASSERT_FALSE(detail::small_pair(*w.world.links[1].mesh, *w.world.obstacles[1].mesh));
  ASSERT_EQ(w.world.obstacles[2].mesh->parts.size(), 3u);
  const auto [intersecting, near_only] = check_best_first_search(rated_l_link(), ball_slab_and_u(), 7002);
  EXPECT_GT(intersecting, 50);  // both cases of C_l occur in the sample
  EXPECT_GT(near_only, 10);
}

TEST(CollisionStaticRating, BestFirstSearchOfABoxEqualsBruteForce) {
  // The same for a link of one box (the sliding door's): against the slab and the U's boxes it
  // is searched pair by pair in every step (detail::small_pair), nearest its collision centre
  // first, and shapes its boxes' separating axes put farther than d away are not partners.
  RobotModel robot = chain_robot({{}, {box({0.4, 0.08, 0.06}, translation(0.15, 0, 0))}});
  robot.links[1].collision_centre = Eigen::Vector3d(0.02, 0, 0);
  World w(robot, ball_slab_and_u());
  ASSERT_TRUE(w.world.links[1].mesh->box && w.world.obstacles[1].mesh->box);
  ASSERT_TRUE(detail::small_pair(*w.world.links[1].mesh, *w.world.obstacles[1].mesh));
  const auto [intersecting, near_only] = check_best_first_search(robot, ball_slab_and_u(), 7004);
  EXPECT_GT(intersecting, 30);
  EXPECT_GT(near_only, 10);
}

TEST(CollisionStaticRating, WitnessPairsChangeNoRating) {
  // rate_configuration starts its searches from the pairs last found intersecting or nearest
  // (CollisionData::rating_witness). Along a random walk of small steps the ratings must be
  // bit for bit those of a fresh scratch without history, in both cases of C_l, while fewer
  // leaf pairs are examined.
  const uint64_t seed = 7003;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step(0, 0.01);
  World w(rated_l_link(), ball_and_slab());
  const double d = 0.05;
  Pose X = random_pose(rng, 0.5);
  int intersecting = 0, near_only = 0;
  long long with_history = 0, fresh_tests = 0;
  for (int trial = 0; trial < 600; ++trial) {
    X.translation() = (X.translation() + Eigen::Vector3d(step(rng), step(rng), step(rng))).cwiseMax(-0.7).cwiseMin(0.7);
    X.linear() = (Eigen::AngleAxisd(step(rng), Eigen::Vector3d(1, 2, 3).normalized()) * X.linear()).eval();
    w.place({Pose::Identity(), X});
    std::vector<double> a, b;
    const long long before = w.data.triangle_tests;
    const double ra = rate_configuration(w.world, w.data, d, &a);
    with_history += w.data.triangle_tests - before;
    CollisionData fresh = make_collision_data(w.world);
    place_bodies(w.world, fresh, {Pose::Identity(), X}, 0);
    const double rb = rate_configuration(w.world, fresh, d, &b);
    fresh_tests += fresh.triangle_tests;
    ASSERT_EQ(ra, rb) << "trial " << trial;
    ASSERT_EQ(a, b) << "trial " << trial;
    if (a[1] >= d) ++intersecting;
    else if (a[1] > 0) ++near_only;
  }
  std::printf("intersecting %d, near only %d; leaf pairs %lld with witnesses, %lld without\n", intersecting,
              near_only, with_history, fresh_tests);
  EXPECT_GT(intersecting, 50);  // both cases of C_l occur along the walk
  EXPECT_GT(near_only, 10);
  EXPECT_LT(with_history, fresh_tests);
}

TEST(CollisionStaticRating, ParentCollisionPropagatesToChildren) {
  // Link 1 pierces the obstacle; link 2, hanging from it, is far from everything but counts as
  // colliding completely: Ĉ_2 = r_2 + d (section 7.2).
  RobotModel robot = chain_robot({{}, {box({0.2, 0.2, 0.2})}, {box({0.2, 0.2, 0.2}, translation(0.3, 0, 0))}});
  World w(std::move(robot), {obstacle("post", {box({0.3, 0.3, 2})}, translation(0.1, 0, 0))});
  w.place({Pose::Identity(), Pose::Identity(), translation(0, 3, 0)});
  std::vector<double> per_link;
  const double d = 0.01;
  rate_configuration(w.world, w.data, d, &per_link);
  EXPECT_GT(per_link[1], 0);
  EXPECT_DOUBLE_EQ(per_link[2], w.world.links[2].extension + d);
  // Once link 1 is free, link 2 is rated on its own: free.
  w.place({Pose::Identity(), translation(0, -3, 0), translation(0, 3, 0)});
  EXPECT_EQ(rate_configuration(w.world, w.data, d, &per_link), 0);
}


// ---- link–obstacle exclusions ----------------------------------------------------------------

/// A base box sunk 1 cm into a table, and a second link 0.8 m from a post (and 0.99 m above the
/// table): with (base, table) excluded nothing collides, and every query must say so.
World bolted_base(bool exclude) {
  RobotModel robot = chain_robot({{box({0.2, 0.2, 0.2})}, {box({0.2, 0.2, 0.2})}});
  if (exclude) robot.obstacle_collision_excluded = {{0, 0}};
  return World(std::move(robot), {obstacle("table", {box({1, 1, 0.1})}, translation(0, 0, -0.14)),
                                  obstacle("post", {box({0.2, 0.2, 0.2})}, translation(1, 0, 1))});
}

TEST(CollisionExclusions, EveryQuerySkipsAnExcludedLinkObstaclePair) {
  // Fails if any query still tests (base, table): it would see the 1 cm overlap.
  const std::vector<Pose> X_WL = {Pose::Identity(), translation(0, 0, 1)};
  for (bool exclude : {false, true}) {
    SCOPED_TRACE(exclude ? "excluded" : "tested");
    World w = bolted_base(exclude);
    w.place(X_WL);
    EXPECT_EQ(is_tested(w.world, {0, BodyId::obstacle(0)}), !exclude);
    EXPECT_TRUE(is_tested(w.world, {0, BodyId::obstacle(1)}));
    EXPECT_TRUE(is_tested(w.world, {1, BodyId::obstacle(0)}));
    EXPECT_EQ(w.world.links[0].tested_obstacles, exclude ? std::vector<int>{1} : std::vector<int>({0, 1}));
    CollisionPair first;
    EXPECT_EQ(in_collision(w.world, w.data, &first), !exclude);
    EXPECT_EQ(colliding_pairs(w.world, w.data).size(), exclude ? 0u : 1u);
    CollisionPair closest;
    const double nearest = minimum_distance(w.world, w.data, &closest);
    if (exclude) {
      EXPECT_NEAR(nearest, 0.8, 1e-9);  // link 1 to the post
      EXPECT_EQ(describe(w.world, closest), "link 'link1' collides with obstacle 'post'");
    } else {
      EXPECT_EQ(nearest, 0);
      EXPECT_EQ(describe(w.world, first), "link 'link0' collides with obstacle 'table'");
    }
    EXPECT_EQ(free_with_safety_distance(w.world, w.data, 0.5), exclude);
    SafetyDistanceRequest request;
    request.distances.link.assign(2, 0.25);
    request.distances.obstacle.assign(2, 0.0);
    request.decide_every_link = true;
    request.record_outcomes = true;
    SafetyDistanceResult result;
    EXPECT_EQ(free_with_safety_distances(w.world, w.data, request, result), exclude);
    EXPECT_EQ(result.outcomes[0], exclude ? kFreeOutcome : TestOutcome{0});
    std::vector<double> per_link;
    const double rating = rate_configuration(w.world, w.data, 0.01, &per_link);
    EXPECT_EQ(rating == 0, exclude);
    EXPECT_EQ(per_link[0] == 0, exclude);
    EXPECT_EQ(pairs_within_distance(w.world, w.data, 0.01).size(), exclude ? 0u : 1u);
    // The pair queries measure the pair they are given, excluded or not.
    EXPECT_FALSE(pair_free_with_distance(w.world, w.data, {0, BodyId::obstacle(0)}, 0.01));
  }
}

TEST(CollisionExclusions, AnExclusionOutsideTheSceneIsAnInputError) {
  // Fails if make_collision_world accepts an obstacle index the scene does not have.
  RobotModel robot = chain_robot({{box({0.2, 0.2, 0.2})}});
  robot.obstacle_collision_excluded = {{0, 1}};
  Scene scene;
  scene.robots.push_back(robot);
  scene.obstacles.push_back(obstacle("table", {box({1, 1, 0.1})}, translation(0, 0, -0.14)));
  EXPECT_THROW(make_collision_world(scene, 0), InputError);
}

}  // namespace
}  // namespace tvplan

namespace tvplan {
namespace {

// place_bodies' pose cache (CollisionData::pose_slot_t) is direct-mapped: a new time overwrites
// its slot. Fails if a placement ever returns poses other than the motions give at its time:
// 200,000 placements at 150,000 distinct times of the sliding door (more than the cache's
// slots, so slots are overwritten), every 7th revisiting a time placed long before.
TEST(Collision, PlacedObstaclesAreThoseOfTheirMotionsWhateverTheCacheHolds) {
  const Scene scene = load_scene(std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis/sliding-door.xml");
  const CollisionWorld world = make_collision_world(scene, 0);
  CollisionData data = make_collision_data(world);
  const std::vector<Pose> X_WL(world.links.size(), Pose::Identity());
  std::mt19937_64 rng(7);
  std::vector<double> times;
  for (int k = 0; k < 150000; ++k) times.push_back(20.0 * k / 150000.0);
  int checked = 0;
  for (int k = 0; k < 200000; ++k) {
    const double t = k % 7 == 0 ? times[rng() % times.size()] : times[static_cast<size_t>(k) % times.size()];
    place_bodies(world, data, X_WL, t);
    for (size_t o = 0; o < world.obstacles.size(); ++o) {
      const Pose expected = world.obstacles[o].motion->pose(t);
      ASSERT_TRUE(data.X_WO[o].matrix() == expected.matrix()) << "obstacle " << o << " at t = " << t;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_LT(data.pose_slot_t.size(), times.size());  // the cache is smaller than the times placed
}

}  // namespace
}  // namespace tvplan
