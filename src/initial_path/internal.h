// tvplan — what the two warm starts of initial_path.h share (static_path_initial and
// space_time_path_initial): the robot against the static obstacles, one configuration at a
// time, and the grid over the two joint limits. Internal to src/initial_path/.
#pragma once

#include <functional>
#include <vector>

#include "collision/collision.h"
#include "kinematics/kinematics.h"
#include "model/model.h"

namespace tvplan::initial_path_detail {

/// Grid points per dimension at most.
constexpr int kMaxCells = 1000;

/// The robot of one task against the scene's static obstacles: one configuration at a time.
class StaticWorld {
 public:
  StaticWorld(const Scene& scene, const Task& task, double t, long long& tests)
      : scene_(scene),
        model_(scene.robots[static_cast<size_t>(task.robot)]),
        world_(make_collision_world(scene, task.robot)),
        data_(make_collision_data(world_)),
        kinematics_(make_kinematics_data(model_)),
        t_(t),
        tests_(tests) {}

  /// Whether q is within the limits and every link farther than d from every static obstacle.
  bool free(const Eigen::VectorXd& q, double d) {
    ++tests_;
    for (int j = 0; j < model_.num_dofs(); ++j)
      if (q[j] < model_.dofs[j].lower || q[j] > model_.dofs[j].upper) return false;
    forward_kinematics(model_, q, kinematics_);
    place_bodies(world_, data_, kinematics_.X_WL, t_);
    for (const CollisionPair& p : pairs_within_distance(world_, data_, d))
      if (p.other.kind == BodyId::Kind::Obstacle && p.other.index < world_.num_scene_obstacles &&
          scene_.obstacles[static_cast<size_t>(p.other.index)].is_static())
        return false;
    return true;
  }

  /// Whether the straight segment a→b is free at d, tested every `step` (per dimension).
  bool free_segment(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& step, double d) {
    const int n = std::max(1, static_cast<int>(std::ceil(((b - a).cwiseAbs().cwiseQuotient(step)).maxCoeff())));
    for (int k = 1; k < n; ++k)
      if (!free(a + (b - a) * (static_cast<double>(k) / n), d)) return false;
    return free(b, d);
  }

  long long tests() const { return tests_; }

 private:
  const Scene& scene_;
  const RobotModel& model_;
  CollisionWorld world_;
  CollisionData data_;
  KinematicsData kinematics_;
  double t_;
  long long& tests_;
};

/// The grid over the joint limits: point (i, j) at lower + h·(i, j).
struct Grid {
  Eigen::Vector2d lower, h;
  int n[2] = {0, 0};
  int index(int i, int j) const { return j * n[0] + i; }
  Eigen::VectorXd point(int c) const {
    return Eigen::Vector2d(lower[0] + h[0] * (c % n[0]), lower[1] + h[1] * (c / n[0]));
  }
};

/// The task both warm starts are for: its robot has two dimensions, its goal time is fixed and
/// it rests at both ends; null otherwise (the planner then starts from the straight line).
inline const Task* warm_start_task(const Scene& scene, int task_index) {
  const Task& task = scene.tasks[static_cast<size_t>(task_index)];
  const RobotModel& model = scene.robots[static_cast<size_t>(task.robot)];
  return model.num_dofs() == 2 && task.timing.fixed() && task.at_rest_at_both_ends() ? &task : nullptr;
}

/// The grid over the two dimensions' limits and the half-cell step of the segment tests; false
/// if a range is not finite and positive (see initial_path.cpp).
/// At most max_cells points per dimension.
bool make_grid(const RobotModel& model, const PlannerParameters& parameters, Grid& g, Eigen::VectorXd& step,
               int max_cells = kMaxCells);

/// The grid points near q (within two cells), nearest first, that are free (`is_free`) and that
/// a segment free at d reaches from q (at less than d where q itself is not free at d).
std::vector<int> attached_grid_points(StaticWorld& world, const Grid& g, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& step, double d, const std::function<bool(int)>& is_free);

/// Shortcuts of a path of n ≥ 1 vertices: from each kept vertex (the first is), the farthest
/// later vertex that `free(a, b)` (the straight piece from vertex a to b) reaches, searched by
/// doubling, then bisection; the next vertex is always taken. The indices kept, 0 to n − 1.
std::vector<size_t> shortcut_indices(size_t n, const std::function<bool(size_t, size_t)>& free);

}  // namespace tvplan::initial_path_detail
