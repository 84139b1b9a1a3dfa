#include "moving_bodies/moving_bodies.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "kinematics/kinematics.h"
#include "model/build.h"

namespace tvplan {

namespace {

const RobotModel& robot_of(const Scene& scene, int robot) {
  if (robot < 0 || robot >= static_cast<int>(scene.robots.size()))
    throw InputError("robot index " + std::to_string(robot) + " outside [0, " + std::to_string(scene.robots.size()) +
                     ")");
  return scene.robots[static_cast<size_t>(robot)];
}

/// The joints from the base to link l, base first.
std::vector<Joint> chain_to(const RobotModel& robot, int l) {
  std::vector<Joint> chain;
  for (int k = l; robot.links.at(static_cast<size_t>(k)).parent_joint >= 0;) {
    const Joint& j = robot.joints.at(static_cast<size_t>(robot.links[static_cast<size_t>(k)].parent_joint));
    chain.push_back(j);
    k = j.parent_link;
    if (chain.size() > robot.joints.size())
      throw InputError("", robot.source_line, "robot '" + robot.name + "': the joints form a cycle");
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

/// Per configuration dimension over some time of a trajectory: the largest |q̇| and the range of q.
struct DimensionBounds {
  Eigen::VectorXd speed, q_lo, q_hi;
};

/// DimensionBounds over sections first … last (first ≤ last), from their section bounds and speeds.
DimensionBounds section_range_bounds(const Trajectory& trajectory, int first, int last) {
  DimensionBounds d;
  for (int s = first; s <= last; ++s) {
    const Eigen::VectorXd v = trajectory.section_max_speed(s).cwiseAbs();
    const SectionBounds b = trajectory.section_bounds(s);
    d.speed = s == first ? v : d.speed.cwiseMax(v);
    d.q_lo = s == first ? b.q_min : d.q_lo.cwiseMin(b.q_min);
    d.q_hi = s == first ? b.q_max : d.q_hi.cwiseMax(b.q_max);
  }
  return d;
}

/// σ of the link at the end of `chain` (its joints from the base, each following a dimension
/// that `d` bounds) while the dimensions keep to `d` (see the header comment).
MaxSpeed chain_max_speed(const std::vector<Joint>& chain, const DimensionBounds& d) {
  MaxSpeed sigma;
  double R = 0;  // bound on |p_L − p_J| for the joint frame J being looked at
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Joint& j = *it;
    const double rate = std::abs(j.dep_a) * d.speed[j.dof];  // max |θ̇_j|
    switch (j.type) {
      case JointType::Revolute:
        sigma.translational += rate * R;
        sigma.rotational += rate;
        R += j.X_PJ.translation().norm();
        break;
      case JointType::Prismatic: {
        sigma.translational += rate;
        const double travel =
            std::max(std::abs(j.dep_a * d.q_lo[j.dof] + j.dep_b), std::abs(j.dep_a * d.q_hi[j.dof] + j.dep_b));
        R += travel + j.X_PJ.translation().norm();
        break;
      }
    }
  }
  return sigma;
}

/// X_WL(t) of one link of a robot following a trajectory: forward kinematics along the link's
/// chain only, with the same operations as forward_kinematics (so the same poses bit for bit).
class LinkMotion final : public ObstacleMotion {
 public:
  LinkMotion(const Pose& X_WB, std::vector<Joint> chain, std::shared_ptr<const Trajectory> trajectory, bool fixed)
      : X_WB_(X_WB), chain_(std::move(chain)), trajectory_(std::move(trajectory)), fixed_(fixed) {}
  Pose pose(double t) const override {
    TrajectoryState state;
    trajectory_->evaluate(std::clamp(t, trajectory_->start_time(), trajectory_->end_time()), state);
    Pose X = X_WB_, next = Pose::Identity();
    for (const Joint& j : chain_) {
      const Pose X_WJ = X * j.X_PJ;
      apply_joint_motion(j.type, X_WJ, j.dep_a * state.q[j.dof] + j.dep_b, next);
      X = next;
    }
    return X;
  }
  bool is_static() const override { return fixed_; }
  /// σ over [t0, t1] (max_speed_within, moving_bodies.h).
  MaxSpeed max_speed_within(double t0, double t1) const {
    const Trajectory& trajectory = *trajectory_;
    const double a = std::max(t0, trajectory.start_time()), b = std::min(t1, trajectory.end_time());
    if (fixed_ || !(a <= b)) return MaxSpeed{};
    const int first = trajectory.section_of(a), last = trajectory.section_of(b);
    DimensionBounds d = section_range_bounds(trajectory, first, last);
    // Within [a, b], |q̇| is at most its value at the middle plus max |q̈| times half the length
    // (q̇ is continuous for every trajectory type of chapter 5).
    Eigen::VectorXd acceleration = trajectory.section_max_acceleration(first).cwiseAbs();
    for (int s = first + 1; s <= last; ++s) acceleration = acceleration.cwiseMax(trajectory.section_max_acceleration(s).cwiseAbs());
    TrajectoryState middle;
    trajectory.evaluate((a + b) / 2, middle);
    for (Eigen::Index k = 0; k < d.speed.size(); ++k)
      if (std::isfinite(acceleration[k]))
        d.speed[k] = std::min(d.speed[k], std::abs(middle.qd[k]) + acceleration[k] * ((b - a) / 2));
    return chain_max_speed(chain_, d);
  }

 private:
  Pose X_WB_;
  std::vector<Joint> chain_;
  std::shared_ptr<const Trajectory> trajectory_;
  bool fixed_;
};

Obstacle link_body(const RobotModel& robot, int l, std::shared_ptr<const ObstacleMotion> motion, MaxSpeed sigma) {
  const Link& link = robot.links[static_cast<size_t>(l)];
  Obstacle o;
  o.name = robot.name + "." + link.name;
  o.shapes = link.shapes;
  o.motion = std::move(motion);
  o.sigma = sigma;
  o.source_line = link.source_line;
  return o;
}

}  // namespace

MaxSpeed link_max_speed(const RobotModel& robot, int link, const Trajectory& trajectory) {
  const Eigen::Index n = robot.num_dofs();
  if (trajectory.base_points().points.front().q.size() != n)
    throw InputError("moving bodies: the trajectory has " +
                     std::to_string(trajectory.base_points().points.front().q.size()) +
                     " configuration dimensions, robot '" + robot.name + "' " + std::to_string(n));
  const std::vector<Joint> chain = chain_to(robot, link);
  for (const Joint& j : chain)
    if (j.dof < 0 || j.dof >= n) throw InputError("", j.source_line, "joint '" + j.name + "' follows no configuration dimension");
  return chain_max_speed(chain, section_range_bounds(trajectory, 0, trajectory.num_sections() - 1));
}

MaxSpeed max_speed_within(const ObstacleMotion& motion, const MaxSpeed& sigma, double t0, double t1) {
  const auto* link = dynamic_cast<const LinkMotion*>(&motion);
  return link ? link->max_speed_within(t0, t1) : sigma;
}

std::vector<Obstacle> robot_as_moving_bodies(const Scene& scene, int robot, std::shared_ptr<const Trajectory> trajectory) {
  const RobotModel& r = robot_of(scene, robot);
  if (!trajectory) throw InputError("moving bodies: no trajectory for robot '" + r.name + "'");
  std::vector<Obstacle> bodies;
  for (int l = 0; l < r.num_links(); ++l) {
    const MaxSpeed sigma = link_max_speed(r, l, *trajectory);
    const bool fixed = sigma.translational == 0 && sigma.rotational == 0;
    bodies.push_back(link_body(r, l, std::make_shared<LinkMotion>(r.X_WB, chain_to(r, l), trajectory, fixed), sigma));
  }
  return bodies;
}

std::vector<Obstacle> robot_at_rest_bodies(const Scene& scene, int robot, const Eigen::VectorXd& q) {
  const RobotModel& r = robot_of(scene, robot);
  KinematicsData kinematics = make_kinematics_data(r);
  forward_kinematics(r, q, kinematics);
  std::vector<Obstacle> bodies;
  for (int l = 0; l < r.num_links(); ++l)
    bodies.push_back(link_body(r, l, make_static_motion(kinematics.X_WL[static_cast<size_t>(l)]), MaxSpeed{}));
  return bodies;
}

}  // namespace tvplan
