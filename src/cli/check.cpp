// `tvplan check scene.xml`: what the scene holds, and whether each task can start at all.
#include <iomanip>
#include <iostream>

#include "cli/commands.h"
#include "collision/collision.h"
#include "io/io.h"
#include "kinematics/kinematics.h"

namespace tvplan::cli {

namespace {
size_t triangle_count(const std::vector<Shape>& shapes) {
  size_t n = 0;
  for (const auto& s : shapes) n += s.mesh.triangles.size();
  return n;
}

/// Prints one line about configuration q of `task` at time t; returns false if it is unusable.
bool check_time_configuration(const Scene& scene, const Task& task, const CollisionWorld& world, CollisionData& data,
                              const char* what, const Eigen::VectorXd& q, double t) {
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  std::cout << "  " << what << " (t = " << t << " s): ";
  std::string why;
  if (!within_limits(robot, q, &why)) {
    std::cout << "OUTSIDE LIMITS: " << why << "\n";
    return false;
  }
  KinematicsData kin = make_kinematics_data(robot);
  forward_kinematics(robot, q, kin);
  place_bodies(world, data, kin.X_WL, t);
  std::vector<CollisionPair> pairs = colliding_pairs(world, data);
  if (!pairs.empty()) {
    std::cout << "IN COLLISION:";
    for (const auto& p : pairs) std::cout << " " << describe(world, p) << ";";
    std::cout << "\n";
    return false;
  }
  std::cout << "within limits, collision-free\n";
  return true;
}
}  // namespace

int run_check(const std::string& path) {
  Scene scene = load_scene(path);
  std::cout << "scene '" << scene.name << "' (" << path << "), written in " << scene.units.length_name << " and "
            << scene.units.angle_name << "; gravity (" << scene.gravity.transpose() << ") m/s^2\n";
  for (const auto& r : scene.robots) {
    size_t tris = 0;
    for (const auto& l : r.links) tris += triangle_count(l.shapes);
    std::cout << "robot '" << r.name << "': " << r.num_dofs() << " degrees of freedom, " << r.num_joints() << " joints, "
              << r.num_links() << " links, " << tris << " triangles\n";
  }
  int n_static = 0, n_moving = 0;
  size_t obstacle_tris = 0;
  for (const auto& o : scene.obstacles) {
    (o.is_static() ? n_static : n_moving)++;
    obstacle_tris += triangle_count(o.shapes);
  }
  std::cout << "obstacles: " << n_static << " static, " << n_moving << " moving, " << obstacle_tris << " triangles\n";
  for (const auto& o : scene.obstacles)
    if (!o.is_static())
      std::cout << "  moving '" << o.name << "': sigma " << o.sigma.translational << " m/s, " << o.sigma.rotational
                << " rad/s\n";

  bool ok = true;
  std::vector<CollisionWorld> worlds;
  for (size_t r = 0; r < scene.robots.size(); ++r) worlds.push_back(make_collision_world(scene, static_cast<int>(r)));
  for (size_t i = 0; i < scene.tasks.size(); ++i) {
    const Task& task = scene.tasks[i];
    const CollisionWorld& world = worlds[static_cast<size_t>(task.robot)];
    CollisionData data = make_collision_data(world);
    std::cout << "task " << i << (task.name.empty() ? "" : " '" + task.name + "'") << " for robot '"
              << scene.robots[static_cast<size_t>(task.robot)].name << "': " << task.t_start << " s -> " << task.t_goal
              << " s\n";
    ok &= check_time_configuration(scene, task, world, data, "start", task.q_start, task.t_start);
    ok &= check_time_configuration(scene, task, world, data, "goal ", task.q_goal, task.t_goal);
  }
  if (scene.tasks.empty()) {
    std::cout << "no tasks\n";
  }
  std::cout << (ok ? "valid\n" : "invalid: a start or goal cannot be used\n");
  return ok ? kExitOk : kExitBadInput;
}

}  // namespace tvplan::cli
