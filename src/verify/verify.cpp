#include "verify/verify.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "kinematics/kinematics.h"
#include "rating/collision_rating.h"

namespace tvplan {

const char* to_string(Violation::Kind kind) {
  switch (kind) {
    case Violation::Kind::Limits: return "joint limits";
    case Violation::Kind::Velocity: return "velocity limits";
    case Violation::Kind::Rest: return "rest at start and goal";
    case Violation::Kind::Continuity: return "continuity";
    case Violation::Kind::Collision: return "collision";
    case Violation::Kind::Torque: return "torque/force limits";
  }
  return "?";
}

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

struct Recorder {
  VerifyResult& r;
  void add(Violation::Kind k, double t, const std::string& m) {
    r.ok = false;
    for (const auto& v : r.violations)
      if (v.kind == k) return;  // keep the first of each kind
    r.violations.push_back({k, t, m});
  }
};

/// Rest at start and goal, at the task's times and configurations. Tolerances: 1e-9 of the
/// values' scale absorbs decimal round trips through the CSV (17 significant digits).
void check_rest(Recorder& rec, const Task& task, const RobotModel& robot, const SampledTrajectory& s) {
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-9 * (1 + std::abs(a) + std::abs(b)); };
  if (!near(s.t.front(), task.t_start) || !near(s.t.back(), task.t_goal))
    rec.add(Violation::Kind::Rest, s.t.front(),
            "trajectory spans [" + fmt(s.t.front()) + ", " + fmt(s.t.back()) + "] s, the task [" + fmt(task.t_start) +
                ", " + fmt(task.t_goal) + "] s");
  for (int d = 0; d < robot.num_dofs(); ++d) {
    const std::string& name = robot.dofs[static_cast<size_t>(d)].name;
    if (!near(s.states.front().q[d], task.q_start[d]))
      rec.add(Violation::Kind::Rest, s.t.front(), "'" + name + "' starts at " + fmt(s.states.front().q[d]) + ", the task at " + fmt(task.q_start[d]));
    if (!near(s.states.back().q[d], task.q_goal[d]))
      rec.add(Violation::Kind::Rest, s.t.back(), "'" + name + "' ends at " + fmt(s.states.back().q[d]) + ", the task at " + fmt(task.q_goal[d]));
    if (std::abs(s.states.front().qd[d]) > 1e-9 || std::abs(s.states.back().qd[d]) > 1e-9)
      rec.add(Violation::Kind::Rest, std::abs(s.states.front().qd[d]) > 1e-9 ? s.t.front() : s.t.back(),
              "'" + name + "' is not at rest at the start or goal");
  }
}

/// The acceleration bound between samples per dimension (see the header).
Eigen::VectorXd acceleration_bound(const RobotModel& robot, const SampledTrajectory& s) {
  Eigen::VectorXd acc = Eigen::VectorXd::Zero(robot.num_dofs());
  for (const auto& st : s.states) acc = acc.cwiseMax(st.qdd.cwiseAbs());
  for (int d = 0; d < robot.num_dofs(); ++d) {
    const double declared = robot.dofs[static_cast<size_t>(d)].max_acceleration;
    acc[d] = std::isfinite(declared) ? std::max(declared, acc[d]) : 1.5 * acc[d];
  }
  return acc;
}

/// Limits at every sample; continuity of q and q̇ between samples. For a motion with
/// |q̈| ≤ A the trapezoid rule gives |Δq − h·(q̇0 + q̇1)/2| ≤ A·h²/4 and |Δq̇| ≤ A·h.
void check_limits_and_continuity(Recorder& rec, const RobotModel& robot, const SampledTrajectory& s,
                                 const Eigen::VectorXd& acc) {
  const size_t n = s.t.size();
  for (size_t i = 0; i < n; ++i) {
    std::string why;
    if (!within_limits(robot, s.states[i].q, &why)) rec.add(Violation::Kind::Limits, s.t[i], why);
    for (int d = 0; d < robot.num_dofs(); ++d) {
      const Dof& dof = robot.dofs[static_cast<size_t>(d)];
      if (std::abs(s.states[i].qd[d]) > dof.max_velocity * (1 + 1e-9))
        rec.add(Violation::Kind::Velocity, s.t[i], "'" + dof.name + "' moves at " + fmt(s.states[i].qd[d]) + ", limit " + fmt(dof.max_velocity));
    }
    if (i + 1 == n) continue;
    const double h = s.t[i + 1] - s.t[i];
    for (int d = 0; d < robot.num_dofs(); ++d) {
      const double dq = s.states[i + 1].q[d] - s.states[i].q[d];
      const double trapezoid = h * (s.states[i].qd[d] + s.states[i + 1].qd[d]) / 2;
      const double tol = acc[d] * h * h / 4 + 1e-9 * (1 + std::abs(dq));
      const double dv = std::abs(s.states[i + 1].qd[d] - s.states[i].qd[d]);
      if (std::abs(dq - trapezoid) > tol || dv > acc[d] * h + 1e-9)
        rec.add(Violation::Kind::Continuity, s.t[i],
                "'" + robot.dofs[static_cast<size_t>(d)].name + "' jumps between t = " + fmt(s.t[i]) + " and " + fmt(s.t[i + 1]) + " s");
    }
  }
}

/// Torque/force limits from Newton–Euler at every sample (the file's effort column is not trusted).
void check_efforts(Recorder& rec, const Scene& scene, const RobotModel& robot, const SampledTrajectory& s) {
  VerifyResult& result = rec.r;
  DynamicsData dyn = make_dynamics_data(robot);
  for (size_t i = 0; i < s.t.size(); ++i) {
    inverse_dynamics(robot, dyn, s.states[i].q, s.states[i].qd, s.states[i].qdd, scene.gravity);
    for (int j = 0; j < robot.num_joints(); ++j) {
      const Joint& joint = robot.joints[static_cast<size_t>(j)];
      const double tau = std::abs(dyn.tau[j]);
      if (joint.max_effort > 0 && std::isfinite(joint.max_effort) && tau / joint.max_effort > result.max_relative_effort) {
        result.max_relative_effort = tau / joint.max_effort;
        result.max_effort_joint = joint.name;
      }
      if (tau > joint.max_effort * (1 + 1e-9))
        rec.add(Violation::Kind::Torque, s.t[i],
                "joint '" + joint.name + "' needs " + fmt(dyn.tau[j]) + " " + effort_unit_name(joint.type) +
                    " at t = " + fmt(s.t[i]) + " s, limit " + fmt(joint.max_effort));
    }
  }
}

/// Collision over every sample interval with the exact safety distances (7.3), up to the first.
void check_collisions(Recorder& rec, const Scene& scene, const Task& task, const SampledTrajectory& s,
                      const Eigen::VectorXd& acc, double precision, const std::vector<Obstacle>& moving_bodies) {
  CollisionWorld world = make_collision_world(scene, task.robot, moving_bodies);
  CollisionRatingData data = make_collision_rating_data(world);
  auto hermite = make_sampled_trajectory(s, acc, scene.parameters.trajectory_type);
  for (int i = 0; i < hermite->num_sections(); ++i) {
    SectionCollision c = first_collision(world, data, *hermite, i, precision);
    if (c.status == SectionCollision::Status::Free) {
      ++rec.r.intervals_checked;
      continue;
    }
    rec.add(Violation::Kind::Collision, c.t, c.message);
    break;
  }
}

}  // namespace

VerifyResult verify_trajectory(const Scene& scene, int task_index, const SampledTrajectory& s, double precision,
                               const std::vector<Obstacle>& moving_bodies) {
  if (task_index < 0 || task_index >= static_cast<int>(scene.tasks.size()))
    throw InputError(scene.source_file, 0, "task index " + std::to_string(task_index) + " out of range");
  const Task& task = scene.tasks[static_cast<size_t>(task_index)];
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  const int dofs = robot.num_dofs();
  if (s.t.size() < 2) throw InputError("a trajectory needs at least two samples");
  for (const auto& st : s.states)
    if (st.q.size() != dofs || st.qd.size() != dofs || st.qdd.size() != dofs)
      throw InputError("trajectory samples do not match robot '" + robot.name + "'");

  VerifyResult result;
  Recorder rec{result};
  result.samples = static_cast<long long>(s.t.size());
  check_rest(rec, task, robot, s);
  const Eigen::VectorXd acc = acceleration_bound(robot, s);
  check_limits_and_continuity(rec, robot, s, acc);
  check_efforts(rec, scene, robot, s);
  check_collisions(rec, scene, task, s, acc, precision, moving_bodies);
  std::sort(result.violations.begin(), result.violations.end(), [](const Violation& a, const Violation& b) { return a.t < b.t; });
  return result;
}

}  // namespace tvplan
