// tvplan benchmark — the collision tests and ratings of chapter 7 on a 6-dof scene.
//
// The PUMA 560 of tests/sample_robots.h with finer link geometry (about 4700 triangles) among
// eight obstacles of 1600 triangles each (tessellated spheres and boxes, one of them moving),
// the size of scene API-NOTES measured FCL on. Configurations are random within the joint
// limits (fixed seed), so about a third collide. Cases, µs per call:
//   StaticCollide          plain FCL yes/no of all link–obstacle and self pairs (early exit)
//   StaticSafetyDistance   the same pairs free with safety distance d (own tree descent, 7.2)
//   StaticRating           the graded rating with safety distance d (7.2)
//   SectionRating*         rateCollision of one trajectory section (7.4), exact / approximate
//   InverseDynamics        one Newton–Euler call (6.2) on the same robot, random (q, q̇, q̈)
// At the end the ratio safety-distance / plain is printed (target ≤ 3).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>

#include "../tests/sample_robots.h"
#include "dynamics/dynamics.h"
#include "kinematics/kinematics.h"
#include "model/build.h"
#include "rating/collision_rating.h"

namespace {

using namespace tvplan;
using sample::translation;

constexpr double kSafety = 0.01;  // d [m]: the default precision p of PlannerParameters

Shape mesh_shape(TriangleMesh mesh, const Pose& X_FS) {
  Shape s;
  s.kind = Shape::Kind::Mesh;
  s.X_FS = X_FS;
  s.mesh = std::move(mesh);
  return s;
}

/// Subdivides every triangle of a mesh into four, n times (more triangles, same shape).
TriangleMesh subdivide(TriangleMesh m, int n) {
  for (int k = 0; k < n; ++k) {
    TriangleMesh out;
    out.vertices = m.vertices;
    for (const Eigen::Vector3i& t : m.triangles) {
      const int a = t[0], b = t[1], c = t[2];
      const int ab = static_cast<int>(out.vertices.size());
      out.vertices.push_back((m.vertices[a] + m.vertices[b]) / 2);
      out.vertices.push_back((m.vertices[b] + m.vertices[c]) / 2);
      out.vertices.push_back((m.vertices[c] + m.vertices[a]) / 2);
      const int bc = ab + 1, ca = ab + 2;
      out.triangles.emplace_back(a, ab, ca);
      out.triangles.emplace_back(ab, b, bc);
      out.triangles.emplace_back(ca, bc, c);
      out.triangles.emplace_back(ab, bc, ca);
    }
    m = std::move(out);
  }
  return m;
}

struct BenchScene {
  Scene scene;
  std::unique_ptr<CollisionWorld> world;
  std::unique_ptr<CollisionRatingData> data;
  std::vector<std::vector<Pose>> poses;  // X_WL of random configurations
  std::vector<double> times;
  std::vector<std::unique_ptr<Trajectory>> trajectories;
  int robot_triangles = 0, obstacle_triangles = 0;

  BenchScene() {
    RobotModel robot = sample::puma560();
    // Finer geometry: the column, upper arm (with a shoulder ball), elbow ball, forearm, wrist
    // ball and flange, with many more facets than the sample robot's.
    robot.links[0].shapes = {mesh_shape(tessellate_cylinder(0.1, 0.6, 96), translation(0, 0, -0.42))};  // top 12 cm below the shoulder axis
    robot.links[2].shapes = {mesh_shape(subdivide(tessellate_box({0.5318, 0.1, 0.1}), 3), translation(0.2159, 0, 0)),
                             mesh_shape(tessellate_sphere(0.045, 24), Pose::Identity())};
    robot.links[3].shapes = {mesh_shape(tessellate_sphere(0.07, 24), translation(0, 0, 0))};
    robot.links[4].shapes = {mesh_shape(tessellate_cylinder(0.045, 0.3, 64), translation(0, 0, 0.2))};
    robot.links[5].shapes = {mesh_shape(tessellate_sphere(0.05, 20), Pose::Identity())};
    robot.links[6].shapes = {mesh_shape(tessellate_cylinder(0.03, 0.03, 48), translation(0, 0, 0.015))};
    scene.robots.push_back(robot);
    const double ring = 0.75;
    for (int i = 0; i < 8; ++i) {
      const double a = 2 * M_PI * i / 8;
      Obstacle o;
      o.name = "obstacle" + std::to_string(i);
      const Pose X = translation(ring * std::cos(a), ring * std::sin(a), 0.15 * (i % 3) - 0.1);
      if (i % 2 == 0) {
        o.shapes = {mesh_shape(tessellate_sphere(0.18, 40), Pose::Identity())};  // 40·20·2 = 1600
      } else {
        o.shapes = {mesh_shape(subdivide(tessellate_box({0.3, 0.2, 0.25}), 3), Pose::Identity())};  // 12·64 = 768
        o.shapes.push_back(mesh_shape(subdivide(tessellate_box({0.1, 0.1, 0.5}), 3), translation(0, 0, 0.2)));
      }
      if (i == 3) {
        std::vector<Keyframe> keys(2);
        keys[0].t = 0;
        keys[0].pose = {X.translation().x(), X.translation().y(), X.translation().z(), 0, 0, 0};
        keys[1].t = 10;
        keys[1].pose = {0.2, 0.2, 0.5, 1.0, 0, 0};
        o.sigma = keyframe_max_speed(keys);
        o.motion = make_keyframe_motion(keys, 0);
      } else {
        o.motion = make_static_motion(X);
      }
      scene.obstacles.push_back(o);
    }
    world = std::make_unique<CollisionWorld>(make_collision_world(scene, 0));
    data = std::make_unique<CollisionRatingData>(make_collision_rating_data(*world));
    for (const Link& l : scene.robots[0].links)
      for (const Shape& s : l.shapes) robot_triangles += static_cast<int>(s.mesh.triangles.size());
    for (const Obstacle& o : scene.obstacles)
      for (const Shape& s : o.shapes) obstacle_triangles += static_cast<int>(s.mesh.triangles.size());

    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0, 1);
    const RobotModel& r = scene.robots[0];
    KinematicsData kin = make_kinematics_data(r);
    auto random_q = [&] {
      Eigen::VectorXd q(r.num_dofs());
      for (int k = 0; k < r.num_dofs(); ++k) q[k] = r.dofs[k].lower + (r.dofs[k].upper - r.dofs[k].lower) * u(rng);
      return q;
    };
    for (int i = 0; i < 512; ++i) {
      forward_kinematics(r, random_q(), kin);
      poses.push_back(kin.X_WL);
      times.push_back(10 * u(rng));
    }
    // Trajectories of 0.3 rad steps per joint over 0.5–1 s sections, as the planner edits them.
    for (int i = 0; i < 64; ++i) {
      BasePointTrajectory bp;
      Eigen::VectorXd q = random_q();
      double t = 10 * u(rng);
      for (int k = 0; k < 2; ++k) {
        bp.points.push_back({q, t});
        t += 0.5 + 0.5 * u(rng);
        for (int j = 0; j < r.num_dofs(); ++j)
          q[j] = std::clamp(q[j] + 0.3 * (2 * u(rng) - 1), r.dofs[j].lower, r.dofs[j].upper);
      }
      trajectories.push_back(make_trajectory(TrajectoryType::BangBangPath, bp, r.dofs));
    }
  }
};

void BM_StaticCollide(benchmark::State& state, BenchScene& s) {
  CollisionData& cd = s.data->collision;
  size_t i = 0, hits = 0;
  for (auto _ : state) {
    place_bodies(*s.world, cd, s.poses[i], s.times[i]);
    hits += in_collision(*s.world, cd);
    i = (i + 1) % s.poses.size();
  }
  state.counters["colliding"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}

void BM_StaticSafetyDistance(benchmark::State& state, BenchScene& s) {
  CollisionData& cd = s.data->collision;
  size_t i = 0, hits = 0;
  const double d = static_cast<double>(state.range(0)) * 1e-3;
  for (auto _ : state) {
    place_bodies(*s.world, cd, s.poses[i], s.times[i]);
    hits += !free_with_safety_distance(*s.world, cd, d);
    i = (i + 1) % s.poses.size();
  }
  state.counters["not_free"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}

void BM_StaticRating(benchmark::State& state, BenchScene& s) {
  CollisionData& cd = s.data->collision;
  size_t i = 0;
  double sum = 0;
  for (auto _ : state) {
    place_bodies(*s.world, cd, s.poses[i], s.times[i]);
    sum += rate_configuration(*s.world, cd, kSafety);
    i = (i + 1) % s.poses.size();
  }
  benchmark::DoNotOptimize(sum);
}

void BM_SectionRating(benchmark::State& state, BenchScene& s, SafetyDistances mode) {
  size_t i = 0;
  long long tests = 0, rated = 0;
  double free = 0;
  for (auto _ : state) {
    const CollisionRatingResult r = rate_collision(*s.world, *s.data, *s.trajectories[i], 0, kSafety, mode);
    tests += r.statistics.tests;
    rated += r.statistics.rated_tests;
    free += r.rating == 0;
    i = (i + 1) % s.trajectories.size();
  }
  state.counters["tests"] = static_cast<double>(tests) / static_cast<double>(state.iterations());
  state.counters["rated"] = static_cast<double>(rated) / static_cast<double>(state.iterations());
  state.counters["free"] = free / static_cast<double>(state.iterations());
}

void BM_InverseDynamics(benchmark::State& state, BenchScene& s) {
  const RobotModel& robot = s.scene.robots[0];
  DynamicsData dyn = make_dynamics_data(robot);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::VectorXd> states;
  for (int i = 0; i < 3 * 64; ++i) {
    Eigen::VectorXd v(robot.num_dofs());
    for (int d = 0; d < robot.num_dofs(); ++d) v[d] = u(rng);
    states.push_back(v);
  }
  size_t i = 0;
  for (auto _ : state) {
    inverse_dynamics(robot, dyn, states[i], states[i + 1], states[i + 2], s.scene.gravity);
    benchmark::DoNotOptimize(dyn.tau.data());
    i = (i + 3) % states.size();
  }
}

/// Console output plus the ratio of the safety-distance test to the plain test.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) times_[r.benchmark_name()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const auto plain = times_.find("BM_StaticCollide");
    if (plain == times_.end()) return;
    for (const char* name : {"BM_StaticSafetyDistance/0", "BM_StaticSafetyDistance/10", "BM_StaticSafetyDistance/50"}) {
      const auto it = times_.find(name);
      if (it != times_.end())
        std::printf("ratio %s / BM_StaticCollide = %.2f\n", name, it->second / plain->second);
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  BenchScene s;  // built once, shared by every case
  const auto us = benchmark::kMicrosecond;
  benchmark::RegisterBenchmark("BM_StaticCollide", [&s](benchmark::State& st) { BM_StaticCollide(st, s); })->Unit(us);
  benchmark::RegisterBenchmark("BM_StaticSafetyDistance", [&s](benchmark::State& st) { BM_StaticSafetyDistance(st, s); })
      ->Arg(0)
      ->Arg(10)
      ->Arg(50)
      ->Unit(us);
  benchmark::RegisterBenchmark("BM_StaticRating", [&s](benchmark::State& st) { BM_StaticRating(st, s); })->Unit(us);
  benchmark::RegisterBenchmark("BM_SectionRatingExact",
                               [&s](benchmark::State& st) { BM_SectionRating(st, s, SafetyDistances::Exact); })
      ->Unit(us);
  benchmark::RegisterBenchmark("BM_SectionRatingApproximate",
                               [&s](benchmark::State& st) { BM_SectionRating(st, s, SafetyDistances::Approximate); })
      ->Unit(us);
  benchmark::RegisterBenchmark("BM_InverseDynamics", [&s](benchmark::State& st) { BM_InverseDynamics(st, s); })
      ->Unit(us);
  std::printf("scene: PUMA 560, %d robot triangles, %d obstacle triangles in %zu obstacles; d = %g m\n",
              s.robot_triangles, s.obstacle_triangles, s.scene.obstacles.size(), kSafety);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
