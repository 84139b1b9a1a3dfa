// DKP's plane: the flat robot and the obstacles' footprints (seed 002, III-B).
#include <algorithm>
#include <cmath>

#include "dkp/detail/planar_world.h"
#include "kinematics/kinematics.h"

namespace tvplan {

namespace {

std::string task_label(const Scene& scene, int task) {
  const Task& t = scene.tasks[static_cast<size_t>(task)];
  return "task" + (t.name.empty() ? " " + std::to_string(task) : " '" + t.name + "'");
}

/// The world translation of every link with geometry when dimension d grows by 1, if it is one
/// and the same horizontal unit vector for all of them with no rotation.
std::optional<Eigen::Vector3d> translation_of(const RobotModel& robot, const Eigen::VectorXd& q, int d) {
  KinematicsData a = make_kinematics_data(robot), b = make_kinematics_data(robot);
  Eigen::VectorXd q1 = q;
  q1[d] += 1;
  forward_kinematics(robot, q, a);
  forward_kinematics(robot, q1, b);
  std::optional<Eigen::Vector3d> move;
  for (int l = 0; l < robot.num_links(); ++l) {
    if (robot.links[static_cast<size_t>(l)].shapes.empty()) continue;
    const Pose& A = a.X_WL[static_cast<size_t>(l)];
    const Pose& B = b.X_WL[static_cast<size_t>(l)];
    if (!(A.linear() - B.linear()).isZero(1e-9)) return std::nullopt;
    const Eigen::Vector3d m = B.translation() - A.translation();
    if (move && !(m - *move).isZero(1e-9)) return std::nullopt;
    move = m;
  }
  if (!move || std::abs((*move).z()) > 1e-9 || std::abs((*move).norm() - 1) > 1e-9) return std::nullopt;
  return move;
}

}  // namespace

PlanarRobot planar_robot(const Scene& scene, int task_index) {
  const Task& task = scene.tasks[static_cast<size_t>(task_index)];
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  auto fail = [&](const std::string& why) {
    return InputError(scene.source_file, task.source_line,
                      task_label(scene, task_index) + ": DKP plans flat robots only: robot '" + robot.name + "' " + why);
  };
  PlanarRobot p;
  std::optional<Eigen::Vector3d> ex, ey;
  if (robot.planar_base && robot.planar_base->differential_drive)
    // Seed 002's subtrajectories have constant planar acceleration in any direction: a
    // differential drive would have to turn at θ̇ = (v × a)/|v|², unbounded as it passes
    // through rest, which DKP's parameter space E(T) cannot bound (section III).
    throw fail("has a differential drive, which DKP's holonomic quadratic subtrajectories cannot drive "
               "(the heading would turn without bound near rest); plan it with the base-point planner");
  if (robot.planar_base) {
    p.dof_x = robot.planar_base->dof_x, p.dof_y = robot.planar_base->dof_y, p.dof_heading = robot.planar_base->dof_heading;
    ex = translation_of(robot, task.q_start, p.dof_x);
    ey = translation_of(robot, task.q_start, p.dof_y);
    if (!ex || !ey) throw fail("has a planar base that does not translate all its links with geometry");
    p.max_speed = robot.planar_base->max_speed;
    p.max_acceleration = robot.planar_base->max_acceleration;
  } else {
    for (int d = 0; d < robot.num_dofs() && p.dof_y < 0; ++d) {
      const Joint& j = robot.joints[static_cast<size_t>(robot.dofs[static_cast<size_t>(d)].primary_joint)];
      if (j.type != JointType::Prismatic) continue;
      const auto m = translation_of(robot, task.q_start, d);
      if (!m) continue;
      if (p.dof_x < 0) {
        p.dof_x = d, ex = m;
      } else if (std::abs(m->dot(*ex)) < 1e-9) {
        p.dof_y = d, ey = m;
      }
    }
    if (p.dof_y < 0)
      throw fail("has no two prismatic dimensions that move all its links with geometry along orthogonal horizontal "
                 "directions (or a planar base)");
    const Dof& dx = robot.dofs[static_cast<size_t>(p.dof_x)];
    const Dof& dy = robot.dofs[static_cast<size_t>(p.dof_y)];
    // A norm bound implies the per-axis bound of the same value, so the smaller axis bound is one
    // that keeps both dimensions within their limits.
    p.max_speed = std::min(dx.max_velocity, dy.max_velocity);
    p.max_acceleration = std::min(dx.max_acceleration, dy.max_acceleration);
  }
  if (!std::isfinite(p.max_speed) || !std::isfinite(p.max_acceleration) || p.max_speed <= 0 || p.max_acceleration <= 0)
    throw fail("needs finite positive speed and acceleration bounds on its planar motion");
  p.e_x = *ex, p.e_y = *ey;
  for (int d = 0; d < robot.num_dofs(); ++d)
    if (d != p.dof_x && d != p.dof_y && task.q_goal[d] != task.q_start[d])
      throw fail("would have to move dimension '" + robot.dofs[static_cast<size_t>(d)].name +
                 "', which DKP holds at its start value");

  // The footprint at the start: every vertex of every link, in the world.
  KinematicsData k = make_kinematics_data(robot);
  forward_kinematics(robot, task.q_start, k);
  std::vector<Eigen::Vector3d> vertices;
  const Shape* only = nullptr;
  Pose X_W_only = Pose::Identity();
  int shapes = 0;
  for (int l = 0; l < robot.num_links(); ++l)
    for (const Shape& s : robot.links[static_cast<size_t>(l)].shapes) {
      const Pose X_WS = k.X_WL[static_cast<size_t>(l)] * s.X_FS;
      for (const auto& v : s.mesh.vertices) vertices.push_back(X_WS * v);
      only = &s, X_W_only = X_WS, ++shapes;
    }
  if (vertices.empty()) throw fail("has no geometry");
  const bool round = shapes == 1 && (only->kind == Shape::Kind::Sphere ||
                                     (only->kind == Shape::Kind::Cylinder && std::abs(X_W_only.linear()(2, 2)) > 1 - 1e-9));
  Eigen::Vector3d lo = vertices.front(), hi = vertices.front();
  for (const auto& v : vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  p.reference_W = round ? X_W_only.translation() : Eigen::Vector3d(0.5 * (lo + hi));
  // The meshes circumscribe the solids the scene declares (model/build.h), so the declared
  // radius is inside the mesh solid.
  p.inner_radius = round ? only->radius : 0;
  for (const auto& v : vertices) {
    const Eigen::Vector3d d = v - p.reference_W;
    p.radius = std::max(p.radius, std::hypot(d.dot(p.e_x), d.dot(p.e_y)));
  }
  p.z_lo = lo.z(), p.z_hi = hi.z();
  return p;
}

namespace dkp_detail {

namespace {
/// `polygon` with its vertices' bounding box.
Polygon with_bounding_box(Polygon polygon) {
  if (polygon.vertices.empty()) return polygon;
  polygon.box_lo = polygon.box_hi = polygon.vertices.front();
  for (const auto& v : polygon.vertices) polygon.box_lo = polygon.box_lo.cwiseMin(v), polygon.box_hi = polygon.box_hi.cwiseMax(v);
  return polygon;
}
}  // namespace

Polygon convex_hull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return with_bounding_box(Polygon{pts});
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return with_bounding_box(Polygon{h});
}

namespace {
double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& x) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double s = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + s * ab - x).norm();
}
}  // namespace

double signed_distance(const Polygon& polygon, const Eigen::Vector2d& x) {
  const auto& v = polygon.vertices;
  const size_t n = v.size();
  if (n == 0) return kInfinity;
  if (n == 1) return (v[0] - x).norm();
  if (n == 2) return segment_distance(v[0], v[1], x);
  double outside = -kInfinity;  // max over edges of the outward distance to the edge's line
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = v[(i + 1) % n] - v[i];
    const Eigen::Vector2d normal = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward for counter-clockwise
    outside = std::max(outside, normal.dot(x - v[i]));
  }
  if (outside <= 0) return outside;  // inside: minus the distance to the nearest edge's line, exact for convex
  double d = kInfinity;
  for (size_t i = 0; i < n; ++i) d = std::min(d, segment_distance(v[i], v[(i + 1) % n], x));
  return d;
}

Eigen::Vector2d PlanarWorld::to_planar(const Eigen::Vector3d& W) const {
  const Eigen::Vector3d d = W - robot.reference_W;
  return q0 + Eigen::Vector2d(d.dot(robot.e_x), d.dot(robot.e_y));
}

PlanarWorld make_planar_world(const Scene& scene, int task_index, const PlanarRobot& robot,
                              const std::vector<Obstacle>& moving_bodies) {
  const Task& task = scene.tasks[static_cast<size_t>(task_index)];
  const RobotModel& model = scene.robots[static_cast<size_t>(task.robot)];
  PlanarWorld w;
  w.robot = robot;
  w.q0 = Eigen::Vector2d(task.q_start[robot.dof_x], task.q_start[robot.dof_y]);
  const Dof& dx = model.dofs[static_cast<size_t>(robot.dof_x)];
  const Dof& dy = model.dofs[static_cast<size_t>(robot.dof_y)];
  w.lower = Eigen::Vector2d(dx.lower, dy.lower), w.upper = Eigen::Vector2d(dx.upper, dy.upper);
  for (const Obstacle& o : scene.obstacles) w.obstacles.push_back(&o);
  for (const Obstacle& o : moving_bodies) w.obstacles.push_back(&o);
  auto excluded = [&](int o) {
    if (o >= static_cast<int>(scene.obstacles.size())) return false;
    for (const auto& [link, obstacle] : model.obstacle_collision_excluded)
      if (obstacle == o && !model.links[static_cast<size_t>(link)].shapes.empty()) return true;
    return false;
  };
  for (int o = 0; o < static_cast<int>(w.obstacles.size()); ++o) {
    const Obstacle& ob = *w.obstacles[static_cast<size_t>(o)];
    if (excluded(o)) continue;
    for (const Shape& s : ob.shapes) {
      if (s.mesh.vertices.empty()) continue;
      PlanarShape ps;
      ps.obstacle = o;
      for (const auto& v : s.mesh.vertices) ps.vertices_O.push_back(s.X_FS * v);
      Eigen::Vector3d lo = ps.vertices_O.front(), hi = lo;
      for (const auto& v : ps.vertices_O) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
      ps.centre_O = 0.5 * (lo + hi);
      for (const auto& v : ps.vertices_O) ps.reach = std::max(ps.reach, (v - ps.centre_O).norm());
      ps.prism = (s.kind == Shape::Kind::Box || s.kind == Shape::Kind::Cylinder) && std::abs(s.X_FS.linear()(2, 2)) > 1 - 1e-9;
      if (ob.is_static()) {
        ShapeAt at;
        shape_at(w, ps, 0, at);
        if (!at.meets) continue;
        ps.fixed = at.polygon;
        const Pose X_WO = ob.motion->pose(0);
        ps.z_lo = kInfinity, ps.z_hi = -kInfinity;
        for (const auto& v : ps.vertices_O) ps.z_lo = std::min(ps.z_lo, (X_WO * v).z()), ps.z_hi = std::max(ps.z_hi, (X_WO * v).z());
      }
      w.shapes.push_back(std::move(ps));
    }
  }
  return w;
}

void shape_at(const PlanarWorld& world, const PlanarShape& shape, double t, ShapeAt& out) {
  shape_at(world, shape, world.obstacles[static_cast<size_t>(shape.obstacle)]->motion->pose(t), out);
}

void shape_at(const PlanarWorld& world, const PlanarShape& shape, const Pose& X_WO, ShapeAt& out) {
  const Obstacle& ob = *world.obstacles[static_cast<size_t>(shape.obstacle)];
  const double zc = world.robot.reference_W.z();
  out.centre = world.to_planar(X_WO * shape.centre_O);
  out.reach = shape.reach;
  if (ob.is_static() && !shape.fixed.vertices.empty()) {  // made by make_planar_world, world heights
    out.meets = true;
    out.polygon = shape.fixed;
    out.prism_at_centre = shape.prism && std::abs(X_WO.linear()(2, 2)) > 1 - 1e-9 && shape.z_lo <= zc && zc <= shape.z_hi;
    return;
  }
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(shape.vertices_O.size());
  double z_lo = kInfinity, z_hi = -kInfinity;
  for (const auto& v : shape.vertices_O) {
    const Eigen::Vector3d W = X_WO * v;
    z_lo = std::min(z_lo, W.z()), z_hi = std::max(z_hi, W.z());
    pts.push_back(world.to_planar(W));
  }
  out.meets = z_hi >= world.robot.z_lo && z_lo <= world.robot.z_hi;
  out.polygon = convex_hull(std::move(pts));
  out.prism_at_centre = shape.prism && std::abs(X_WO.linear()(2, 2)) > 1 - 1e-9 && z_lo <= zc && zc <= z_hi;
}

}  // namespace dkp_detail
}  // namespace tvplan
