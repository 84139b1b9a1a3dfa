// `tvplan check scene.xml`: what the scene holds, and whether each task can start at all. For
// start and goal it says whether resting there is free by the rating's clearance criterion
// (check_task_end in check/check.h: valid exactly where `plan` accepts the start and
// goal), names the nearest body and the effort needed to hold the robot there at
// rest; what is not free comes with the XML that excludes the pair. Pairs within the
// precision p at both ends are noted: the rating bisects finer than p where they stay that
// close (schemas/FORMAT.md, "Clearance"), which costs time but is not a collision.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "check/check.h"
#include "cli/commands.h"
#include "cli/outputs.h"
#include "collision/collision.h"
#include "io/io.h"

namespace tvplan::cli {

namespace {
size_t triangle_count(const std::vector<Shape>& shapes) {
  size_t n = 0;
  for (const auto& s : shapes) n += s.mesh.triangles.size();
  return n;
}

/// Every link's mass and centre of mass (link frame), as given or computed from a density.
void print_masses(const RobotModel& robot) {
  for (const Link& l : robot.links) {
    if (l.mass.mass == 0) continue;
    const Eigen::Vector3d& c = l.mass.centre_of_mass;
    std::cout << "  link '" << l.name << "': mass " << l.mass.mass << " kg, centre of mass (" << c.x() << ", " << c.y()
              << ", " << c.z() << ") m in the link frame\n";
  }
}

/// The nearest body of the placed robot and its distance (0 when touching).
void print_nearest(const CollisionWorld& world, CollisionData& data) {
  CollisionPair closest;
  const double d = minimum_distance(world, data, &closest);
  if (closest.link < 0) {
    std::cout << "    nearest: no body to measure against\n";
    return;
  }
  std::cout << "    nearest: " << body_name(world, closest.other) << " at " << d << " m from "
            << body_name(world, BodyId::link(closest.link)) << "\n";
}

/// The effort of holding the configuration at rest against the worst joint's limit, as
/// check_configuration found it.
void print_holding_effort(const RobotModel& robot, const ConfigurationCheck& found) {
  if (found.holding_joint < 0) return;
  const Joint& j = robot.joints[static_cast<size_t>(found.holding_joint)];
  const char* unit = effort_unit_name(j.type);
  const bool held = found.holding_ratio <= 1;
  std::cout << "    held at rest: " << (held ? "" : "EXCEEDS THE LIMIT: ") << "joint '" << j.name << "' needs |tau| "
            << found.holding_effort << " " << unit << " of its " << j.max_effort << " " << unit << " (|tau|/limit "
            << found.holding_ratio << ")\n";
}

/// The XML that excludes `pair` from every test, as it goes inside the robot's element.
std::string exclusion_xml(const CollisionWorld& world, const CollisionPair& pair) {
  const std::string link = world.links[static_cast<size_t>(pair.link)].name;
  const bool urdf = !world.robot_model().urdf_file.empty();  // a URDF robot's elements (FORMAT.md)
  switch (pair.other.kind) {
    case BodyId::Kind::Link:
      if (urdf)
        return "<disable_collisions link1=\"" + link + "\" link2=\"" + world.links[static_cast<size_t>(pair.other.index)].name + "\"/>";
      return "<self_collision><exclude link1=\"" + link + "\" link2=\"" +
             world.links[static_cast<size_t>(pair.other.index)].name + "\"/></self_collision>";
    case BodyId::Kind::Obstacle:
      if (urdf)
        return "<disable_obstacle_collisions link=\"" + link + "\" obstacle=\"" +
               world.obstacles[static_cast<size_t>(pair.other.index)].name + "\"/>";
      return "<exclude_obstacle link=\"" + link + "\" obstacle=\"" +
             world.obstacles[static_cast<size_t>(pair.other.index)].name + "\"/>";
  }
  return "";
}

bool same_pair(const CollisionPair& a, const CollisionPair& b) {
  const bool self = a.other.kind == BodyId::Kind::Link && b.other.kind == BodyId::Kind::Link;
  return (a.link == b.link && a.other == b.other) ||
         (self && a.link == b.other.index && a.other.index == b.link);
}

/// Notes the pairs within p at both start and goal, with the XML that excludes them.
void print_close_pairs(const CollisionWorld& world, const std::vector<CollisionPair>& at_start,
                       const std::vector<CollisionPair>& at_goal, double p) {
  for (const CollisionPair& a : at_start) {
    if (std::none_of(at_goal.begin(), at_goal.end(), [&](const CollisionPair& b) { return same_pair(a, b); })) continue;
    std::cout << "  note: " << body_name(world, BodyId::link(a.link)) << " and " << body_name(world, a.other)
              << " are within p = " << p << " m at both start and goal; the rating bisects finer than p where "
              << "they stay this close, which costs time. If they may touch, exclude the pair in <robot name=\""
              << world.robot_model().name << "\">:\n    " << exclusion_xml(world, a) << "\n";
  }
}

/// Prints why resting at a task's end is not free (if it is not), with the XML that excludes
/// the pair.
void print_rest(const CollisionWorld& world, const SectionCollision& rest) {
  switch (rest.status) {
    case SectionCollision::Status::Free: return;
    case SectionCollision::Status::Collision:
    case SectionCollision::Status::TooClose: break;
  }
  std::cout << "    NOT FREE AT REST (plan refuses it): " << rest.message << "; if the pair may touch, exclude it in "
            << "<robot name=\"" << world.robot_model().name << "\">:\n      " << exclusion_xml(world, rest.pair) << "\n";
}

/// Prints one line about configuration q of `task` at time t, then its nearest body and holding
/// effort; returns whether it is usable (check_configuration, the one criterion). `close`
/// receives the pairs within p there.
bool check_time_configuration(const Scene& scene, const Task& task, const CollisionWorld& world, CollisionData& data,
                              bool at_start, std::vector<CollisionPair>& close) {
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  std::cout << "  " << (at_start ? "start" : "goal ") << " (t = " << (at_start ? task.t_start : task.t_goal) << " s): ";
  const ConfigurationCheck found = check_task_end(scene, task, world, data, at_start);
  if (!found.outside_limits.empty()) {
    std::cout << "OUTSIDE LIMITS: " << found.outside_limits << "\n";
    return false;
  }
  close = found.within_precision;
  if (!found.colliding.empty()) {
    std::cout << "IN COLLISION:";
    for (const auto& p : found.colliding) std::cout << " " << describe(world, p) << ";";
    std::cout << "\n";
  } else {
    std::cout << "within limits, collision-free\n";
    print_nearest(world, data);
  }
  print_rest(world, found.rest);
  print_holding_effort(robot, found);
  return found.usable();
}

void print_contents(const Scene& scene, const std::string& path) {
  std::cout << "scene '" << scene.name << "' (" << path << "), written in " << scene.units.length_name << " and "
            << scene.units.angle_name << "; gravity (" << scene.gravity.transpose() << ") m/s^2\n";
  for (const auto& r : scene.robots) {
    size_t tris = 0;
    for (const auto& l : r.links) tris += triangle_count(l.shapes);
    std::cout << "robot '" << r.name << "': " << r.num_dofs() << " degrees of freedom, " << r.num_joints() << " joints, "
              << r.num_links() << " links, " << tris << " triangles\n";
    print_masses(r);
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
}
}  // namespace

int run_check(const std::string& path) {
  signal_termination();  // SIGINT/SIGTERM end the check between its steps (Interrupted)
  set_phase("reading the scene");
  Scene scene = load_scene(path);
  throw_if_interrupted();
  set_phase("checking the scene");
  print_contents(scene, path);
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
    std::vector<CollisionPair> close_start, close_goal;
    ok &= check_time_configuration(scene, task, world, data, true, close_start);
    throw_if_interrupted();
    ok &= check_time_configuration(scene, task, world, data, false, close_goal);
    throw_if_interrupted();
    print_close_pairs(world, close_start, close_goal, scene.parameters.precision);
  }
  if (scene.tasks.empty()) {
    std::cout << "no tasks\n";
  }
  std::cout << (ok ? "valid\n" : "invalid: a start or goal cannot be used\n");
  return ok ? kExitOk : kExitBadInput;
}

}  // namespace tvplan::cli
