#include "verify/verify.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "kinematics/kinematics.h"
#include "rating/collision_rating.h"
#include "rating/limit_rating.h"
#include "rating/planar_base_rating.h"

namespace tvplan {

const char* to_string(Violation::Kind kind) {
  switch (kind) {
    case Violation::Kind::Limits: return "joint limits";
    case Violation::Kind::Velocity: return "velocity limits";
    case Violation::Kind::Acceleration: return "acceleration limits";
    case Violation::Kind::Rest: return "rest at start and goal";
    case Violation::Kind::Continuity: return "continuity";
    case Violation::Kind::Collision: return "collision";
    case Violation::Kind::Torque: return "torque/force limits";
    case Violation::Kind::Effort: return "effort column limits";
    case Violation::Kind::EffortMismatch: return "effort column vs. dynamics";
    case Violation::Kind::Budget: return "not verified";
  }
  return "?";
}

namespace {

constexpr int kKinds = static_cast<int>(Violation::Kind::Budget) + 1;

/// The file's effort may differ from Newton–Euler recomputed from its q, q̇, q̈ by
/// kEffortTolerance·(1 + |τ|) [N·m | N]. The CSV holds 17 significant digits, so the same model
/// reproduces the effort to the rounding of Newton–Euler itself (about 1e-13 relative to the
/// largest term); 1e-6 leaves room for another implementation's summation order and for a
/// tiny effort next to large gravity terms, while a wrong payload, a wrong model or a made-up
/// value (1e308) is far outside it.
constexpr double kEffortTolerance = 1e-6;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

bool counts_intervals(Violation::Kind k) {
  return k == Violation::Kind::Continuity || k == Violation::Kind::Collision || k == Violation::Kind::Budget;
}

/// One Violation per kind: the instance with the largest excess (the earliest on ties) and how
/// many samples or intervals had that kind. Messages are built only for a new worst.
class Recorder {
 public:
  explicit Recorder(VerifyResult& r) : r_(r), slots_(kKinds) {}
  template <class Message>
  void add(Violation::Kind k, double t, double value, double excess, Message&& message) {
    r_.ok = false;
    Violation& v = slots_[static_cast<size_t>(k)];
    if (!(excess == excess)) excess = kInfinity;  // NaN (a NaN effort) counts as the worst
    if (v.count++ == 0 || excess > v.excess) {
      v.kind = k;
      v.t = t;
      v.worst = value;
      v.excess = excess;
      v.message = message();
    }
  }
  /// Moves the kinds found into the result, the count appended to each message.
  void finish() {
    for (Violation& v : slots_) {
      if (v.count == 0) continue;
      if (v.count > 1)
        v.message += " (the worst of " + std::to_string(v.count) + (counts_intervals(v.kind) ? " intervals)" : " samples)");
      r_.violations.push_back(std::move(v));
    }
  }
  VerifyResult& result() { return r_; }

 private:
  VerifyResult& r_;
  std::vector<Violation> slots_;
};

/// The inputs verify refuses: sizes that disagree, non-finite times or states, sample
/// intervals below kMinSampleInterval (a denormal step would make every bound meaningless).
void validate_samples(const RobotModel& robot, const SampledTrajectory& s) {
  const int dofs = robot.num_dofs();
  if (s.t.size() < 2) throw InputError("a trajectory needs at least two samples");
  if (s.states.size() != s.t.size()) throw InputError("trajectory samples: times and states differ in number");
  for (size_t i = 0; i < s.t.size(); ++i) {
    const TrajectoryState& st = s.states[i];
    // Formatted only for a message: a string per sample would cost more than the checks.
    auto at = [&] { return "sample " + std::to_string(i) + " at t = " + fmt(s.t[i]) + " s"; };
    if (st.q.size() != dofs || st.qd.size() != dofs || st.qdd.size() != dofs)
      throw InputError("trajectory samples do not match robot '" + robot.name + "'");
    if (!std::isfinite(s.t[i]) || !st.q.allFinite() || !st.qd.allFinite() || !st.qdd.allFinite())
      throw InputError(at() + ": time, positions, velocities and accelerations must be finite");
    if (i > 0 && !(s.t[i] - s.t[i - 1] >= kMinSampleInterval))
      throw InputError(at() + ": " + fmt(s.t[i] - s.t[i - 1]) + " s after the previous sample, at least " +
                       fmt(kMinSampleInterval) + " s needed");
    if (i < s.effort.size() && s.effort[i].size() != 0 && s.effort[i].size() != robot.num_joints())
      throw InputError(at() + ": " + std::to_string(s.effort[i].size()) + " efforts for " +
                       std::to_string(robot.num_joints()) + " joints");
  }
}

/// Rest at start and goal, at the task's times and configurations. Tolerances: 1e-9 of the
/// values' scale absorbs decimal round trips through the CSV (17 significant digits).
/// Excess: the absolute difference [s | rad | m | rad/s | m/s].
/// Issue 16: the task's start and goal velocities replace rest where given (a free goal velocity
/// is not checked), and with the DKP planner the goal time is the latest arrival: the trajectory
/// may end earlier (DKP arrives as early as it finds).
void check_rest(Recorder& rec, const Task& task, const RobotModel& robot, const SampledTrajectory& s,
                bool arrival_by_goal_time) {
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-9 * (1 + std::abs(a) + std::abs(b)); };
  const double t0 = s.t.front(), t1 = s.t.back();
  const bool end_ok = near(t1, task.t_goal) || (arrival_by_goal_time && t1 < task.t_goal);
  if (!near(t0, task.t_start) || !end_ok)
    rec.add(Violation::Kind::Rest, t0, t0, std::max(std::abs(t0 - task.t_start), std::abs(t1 - task.t_goal)), [&] {
      return "trajectory spans [" + fmt(t0) + ", " + fmt(t1) + "] s, the task [" + fmt(task.t_start) + ", " +
             fmt(task.t_goal) + "] s";
    });
  for (int d = 0; d < robot.num_dofs(); ++d) {
    const std::string& name = robot.dofs[static_cast<size_t>(d)].name;
    const double q0 = s.states.front().q[d], q1 = s.states.back().q[d];
    if (!near(q0, task.q_start[d]))
      rec.add(Violation::Kind::Rest, t0, q0, std::abs(q0 - task.q_start[d]),
              [&] { return "'" + name + "' starts at " + fmt(q0) + ", the task at " + fmt(task.q_start[d]); });
    if (!near(q1, task.q_goal[d]))
      rec.add(Violation::Kind::Rest, t1, q1, std::abs(q1 - task.q_goal[d]),
              [&] { return "'" + name + "' ends at " + fmt(q1) + ", the task at " + fmt(task.q_goal[d]); });
    const double w0 = task.v_start.size() ? task.v_start[d] : 0.0, w1 = task.v_goal.size() ? task.v_goal[d] : 0.0;
    const double v0 = s.states.front().qd[d] - w0;
    const double v1 = task.goal_velocity_free ? 0.0 : s.states.back().qd[d] - w1;
    if (std::abs(v0) > 1e-9 * (1 + std::abs(w0)) || std::abs(v1) > 1e-9 * (1 + std::abs(w1)))
      rec.add(Violation::Kind::Rest, std::abs(v0) > 1e-9 ? t0 : t1, std::max(std::abs(v0), std::abs(v1)),
              std::max(std::abs(v0), std::abs(v1)), [&] {
                return task.at_rest_at_both_ends() ? "'" + name + "' is not at rest at the start or goal"
                                                   : "'" + name + "' does not have the task's velocity at the start or goal";
              });
  }
}


/// The worst relative excess over the dimensions of one sample's |x_d| against limit(d).
template <class Limit>
std::pair<int, double> worst_dimension(const Eigen::VectorXd& x, Limit limit) {
  std::pair<int, double> worst{-1, 0.0};
  for (int d = 0; d < x.size(); ++d) {
    const double e = limit_excess(x[d], limit(d));
    if (e > worst.second) worst = {d, e};
  }
  return worst;
}

/// Joint limits, velocity and acceleration limits at sample i. Excess: outside the dimension's
/// limits [rad | m] for Limits; |x|/limit − 1 for Velocity and Acceleration (limit_excess).
void check_sample_limits(Recorder& rec, const RobotModel& robot, const SampledTrajectory& s, size_t i) {
  const TrajectoryState& st = s.states[i];
  const double t = s.t[i];
  std::string why;
  if (!within_limits(robot, st.q, &why)) {
    double outside = 0;
    for (int d = 0; d < robot.num_dofs(); ++d) {
      const Dof& dof = robot.dofs[static_cast<size_t>(d)];
      outside = std::max({outside, dof.lower - st.q[d], st.q[d] - dof.upper});
    }
    rec.add(Violation::Kind::Limits, t, outside, outside, [&] { return why + " at t = " + fmt(t) + " s"; });
  }
  const auto dof = [&](int d) -> const Dof& { return robot.dofs[static_cast<size_t>(d)]; };
  const auto [dv, ev] = worst_dimension(st.qd, [&](int d) { return dof(d).max_velocity; });
  if (dv >= 0)
    rec.add(Violation::Kind::Velocity, t, st.qd[dv], ev, [&, dv = dv] {
      return "'" + dof(dv).name + "' moves at " + fmt(st.qd[dv]) + " at t = " + fmt(t) + " s, limit " +
             fmt(dof(dv).max_velocity);
    });
  const auto [da, ea] = worst_dimension(st.qdd, [&](int d) { return dof(d).max_acceleration; });
  if (da >= 0)
    rec.add(Violation::Kind::Acceleration, t, st.qdd[da], ea, [&, da = da] {
      return "'" + dof(da).name + "' accelerates at " + fmt(st.qdd[da]) + " at t = " + fmt(t) + " s, limit " +
             fmt(dof(da).max_acceleration);
    });
  if (robot.planar_base) {  // issue 16: norm, turn-rate, wheel and lateral bounds (planar_base_rating.h)
    const PlanarBaseSampleExcess b = planar_base_sample_excess(robot, st);
    if (b.excess > 0)
      rec.add(b.acceleration ? Violation::Kind::Acceleration : Violation::Kind::Velocity, t, b.excess, b.excess,
              [&] { return b.what + " at t = " + fmt(t) + " s"; });
  }
}

/// Continuity of q and q̇ between samples i and i+1. For a motion with |q̈| ≤ A the trapezoid
/// rule gives |Δq − h·(q̇0 + q̇1)/2| ≤ A·h²/4 and |Δq̇| ≤ A·h. Excess: the jump's ratio to the
/// largest the bound allows, minus 1. Returns false when the interval breaks it.
bool check_continuity(Recorder& rec, const RobotModel& robot, const SampledTrajectory& s, const Eigen::VectorXd& acc,
                      size_t i) {
  const double h = s.t[i + 1] - s.t[i];
  const TrajectoryState &a = s.states[i], &b = s.states[i + 1];
  int worst_d = -1;
  double worst = 0;
  for (int d = 0; d < robot.num_dofs(); ++d) {
    const double dq = b.q[d] - a.q[d];
    const double tol_q = acc[d] * h * h / 4 + 1e-9 * (1 + std::abs(dq));
    const double tol_v = acc[d] * h + 1e-9;
    const double ratio = std::max(std::abs(dq - h * (a.qd[d] + b.qd[d]) / 2) / tol_q, std::abs(b.qd[d] - a.qd[d]) / tol_v);
    if (ratio > 1 && ratio - 1 > worst) worst_d = d, worst = ratio - 1;
  }
  if (worst_d < 0) return true;
  rec.add(Violation::Kind::Continuity, s.t[i], worst, worst, [&] {
    return "'" + robot.dofs[static_cast<size_t>(worst_d)].name + "' jumps between t = " + fmt(s.t[i]) + " and " +
           fmt(s.t[i + 1]) + " s (no motion within the acceleration bound " + fmt(acc[worst_d]) +
           " joins them; not checked for collision)";
  });
  return false;
}

/// Excess of effort τ over the limit θ: |τ|/θ − 1 (|τ| per N·m or N when θ = 0), 0 within
/// the 1e-9 relative tolerance.
double effort_excess(double tau, double theta) {
  if (theta > 0) return limit_excess(tau, theta);
  return std::abs(tau) > 0 ? std::abs(tau) : 0;
}

/// At sample i: the file's efforts against the limits and against Newton–Euler `tau`.
void check_file_efforts(Recorder& rec, const RobotModel& robot, const SampledTrajectory& s, size_t i,
                        const Eigen::VectorXd& tau) {
  if (i >= s.effort.size() || s.effort[i].size() == 0) return;
  const double t = s.t[i];
  for (int j = 0; j < robot.num_joints(); ++j) {
    const Joint& joint = robot.joints[static_cast<size_t>(j)];
    const double e = s.effort[i][j];
    const double over = effort_excess(e, joint.max_effort);
    if (over > 0 || !std::isfinite(e))
      rec.add(Violation::Kind::Effort, t, e, over, [&] {
        return "joint '" + joint.name + "' is given " + fmt(e) + " " + effort_unit_name(joint.type) + " at t = " + fmt(t) +
               " s, limit " + fmt(joint.max_effort);
      });
    const double diff = std::abs(e - tau[j]);
    if (!(diff <= kEffortTolerance * (1 + std::abs(tau[j]))))
      rec.add(Violation::Kind::EffortMismatch, t, e, diff, [&] {
        return "joint '" + joint.name + "' is given " + fmt(e) + " " + effort_unit_name(joint.type) + " at t = " + fmt(t) +
               " s, its positions, velocities and accelerations need " + fmt(tau[j]);
      });
  }
}

/// Whether the termination condition says stop; if so, records at time t [s] that `what` was
/// not made (a Budget violation, as the collision check does when it stops).
bool stopped_at(Recorder& rec, double t, const std::string& what, const VerifyOptions& options) {
  if (!options.termination()) return false;
  rec.add(Violation::Kind::Budget, t, 0, 0,
          [&] { return "stopped (time limit or signal) at t = " + fmt(t) + " s: " + what + " not made"; });
  return true;
}

/// Torque/force limits from Newton–Euler at every sample, and the file's effort column. Asks the
/// termination condition every 1024 samples (a long file takes seconds here); returns whether it
/// said stop.
bool check_efforts(Recorder& rec, const Scene& scene, const RobotModel& robot, const SampledTrajectory& s,
                   const VerifyOptions& options) {
  VerifyResult& result = rec.result();
  DynamicsData dyn = make_dynamics_data(robot);
  for (size_t i = 0; i < s.t.size(); ++i) {
    if (i % 1024 == 0 && stopped_at(rec, s.t[i], "the effort checks from this sample on", options)) return true;
    inverse_dynamics(robot, dyn, s.states[i].q, s.states[i].qd, s.states[i].qdd, scene.gravity);
    for (int j = 0; j < robot.num_joints(); ++j) {
      const Joint& joint = robot.joints[static_cast<size_t>(j)];
      const double tau = std::abs(dyn.tau[j]);
      if (joint.max_effort > 0 && std::isfinite(joint.max_effort) && tau / joint.max_effort > result.max_relative_effort) {
        result.max_relative_effort = tau / joint.max_effort;
        result.max_effort_joint = joint.name;
      }
      const double over = effort_excess(tau, joint.max_effort);
      if (over > 0)
        rec.add(Violation::Kind::Torque, s.t[i], dyn.tau[j], over, [&] {
          return "joint '" + joint.name + "' needs " + fmt(dyn.tau[j]) + " " + effort_unit_name(joint.type) +
                 " at t = " + fmt(s.t[i]) + " s, limit " + fmt(joint.max_effort);
        });
    }
    check_file_efforts(rec, robot, s, i, dyn.tau);
  }
  return false;
}

/// Thrown by BudgetedTrajectory when the bisection budget is spent, or when the termination
/// condition says stop (`stopped`).
struct BudgetSpent {
  bool stopped = false;
};

/// A Trajectory that counts evaluate() calls — one per bisection step of first_collision —
/// and stops the collision check (throws BudgetSpent) past the budget. Everything else passes through.
class BudgetedTrajectory final : public Trajectory {
 public:
  BudgetedTrajectory(const Trajectory& inner, long long& steps, long long budget, const TerminationCondition& stop)
      : inner_(inner), steps_(steps), budget_(budget), stop_(stop) {}
  TrajectoryType type() const override { return inner_.type(); }
  const BasePointTrajectory& base_points() const override { return inner_.base_points(); }
  void evaluate(double t, TrajectoryState& state) const override {
    if (++steps_ > budget_) throw BudgetSpent{false};
    if (steps_ % 64 == 0 && stop_()) throw BudgetSpent{true};  // a clock read every 64 steps
    inner_.evaluate(t, state);
  }
  int section_of(double t) const override { return inner_.section_of(t); }
  SectionBounds section_bounds(int section) const override { return inner_.section_bounds(section); }
  Eigen::VectorXd section_max_speed(int section) const override { return inner_.section_max_speed(section); }
  Eigen::VectorXd section_max_acceleration(int section) const override {
    return inner_.section_max_acceleration(section);
  }
  std::pair<int, int> affected_sections(int k) const override { return inner_.affected_sections(k); }

 private:
  const Trajectory& inner_;
  long long& steps_;
  long long budget_;
  const TerminationCondition& stop_;
};

/// Collision over every sample interval that passed the continuity check (`joined`), with the
/// exact safety distances (7.3), within the budget of bisection steps (verify.h). Excess: 1 for a
/// collision, 0 for an approach not proven free (TooClose; so a collision is the one reported).
void check_collisions(Recorder& rec, const Scene& scene, const Task& task, const SampledTrajectory& s,
                      const Eigen::VectorXd& acc, const std::vector<char>& joined, const VerifyOptions& options) {
  CollisionWorld world = make_collision_world(scene, task.robot, options.moving_bodies);
  CollisionRatingData data = make_collision_rating_data(world);
  auto hermite = make_sampled_trajectory(s, acc, options.trajectory_type);
  VerifyResult& r = rec.result();
  const long long budget = kVerifyBisectionBudget + kVerifyStepsPerInterval * hermite->num_sections();
  const BudgetedTrajectory budgeted(*hermite, r.bisection_steps, budget, options.termination);
  for (int i = 0; i < hermite->num_sections(); ++i) {
    if (!joined[static_cast<size_t>(i)]) continue;
    SectionCollision c;
    try {
      c = first_collision(world, data, budgeted, i, options.precision);
      // An approach the clearance criterion does not prove free at its floor (about p/64) is
      // bisected further before it is reported (issue 21: the planner's bisection of a section
      // places its intervals elsewhere and may prove the same pass free). Exact safety
      // distances at every level: what this proves free is free.
      if (c.status == SectionCollision::Status::TooClose)
        c = first_collision(world, data, budgeted, i, options.precision, kVerifyFinerLevels);
    } catch (const BudgetSpent& spent) {
      if (!spent.stopped) r.bisection_steps = budget;
      const int left = hermite->num_sections() - i;
      rec.add(Violation::Kind::Budget, s.t[static_cast<size_t>(i)], left, left, [&] {
        const std::string why = spent.stopped ? "stopped (time limit or signal): the collision check ended"
                                              : "budget exceeded: the collision check stopped after " +
                                                    std::to_string(budget) + " bisection steps";
        return why + " at t = " + fmt(s.t[static_cast<size_t>(i)]) + " s, " + std::to_string(left) + " of " +
               std::to_string(hermite->num_sections()) + " intervals unchecked";
      });
      return;
    }
    if (c.status == SectionCollision::Status::Free) {
      ++r.intervals_checked;
      continue;
    }
    const double excess = c.status == SectionCollision::Status::Collision ? 1 : 0;
    rec.add(Violation::Kind::Collision, c.t, c.t, excess, [&] { return c.message; });
  }
}


}  // namespace

VerifyResult verify_trajectory(const Scene& scene, int task_index, const SampledTrajectory& s, double precision,
                               const std::vector<Obstacle>& moving_bodies) {
  VerifyOptions options;
  options.precision = precision;
  options.trajectory_type = scene.parameters.trajectory_type;
  options.moving_bodies = moving_bodies;
  return verify_trajectory(scene, task_index, s, options);
}

VerifyResult verify_trajectory(const Scene& scene, int task_index, const SampledTrajectory& s,
                               const VerifyOptions& options) {
  if (task_index < 0 || task_index >= static_cast<int>(scene.tasks.size()))
    throw InputError(scene.source_file, 0, "task index " + std::to_string(task_index) + " out of range");
  const Task& task = scene.tasks[static_cast<size_t>(task_index)];
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  validate_samples(robot, s);

  VerifyResult result;
  Recorder rec(result);
  result.samples = static_cast<long long>(s.t.size());
  check_rest(rec, task, robot, s, scene.parameters.planner == PlannerKind::Dkp);
  const Eigen::VectorXd acc = sampled_acceleration_bound(robot, s);
  std::vector<char> joined(s.t.size() - 1, 1);
  // The termination condition is asked every 1024 samples and before each whole-trajectory
  // check (the collision check asks it itself).
  bool stopped = false;
  for (size_t i = 0; i < s.t.size() && !stopped; ++i) {
    if (i % 1024 == 0 && (stopped = stopped_at(rec, s.t[i], "the checks from this sample on", options))) break;
    check_sample_limits(rec, robot, s, i);
    if (i + 1 < s.t.size()) joined[i] = check_continuity(rec, robot, s, acc, i);
  }
  stopped = stopped || stopped_at(rec, s.t.back(), "the effort and collision checks", options);
  if (!stopped) stopped = check_efforts(rec, scene, robot, s, options);
  if (!stopped) check_collisions(rec, scene, task, s, acc, joined, options);
  rec.finish();
  std::stable_sort(result.violations.begin(), result.violations.end(),
                   [](const Violation& a, const Violation& b) { return a.t < b.t; });
  return result;
}

Eigen::VectorXd sampled_acceleration_bound(const RobotModel& robot, const SampledTrajectory& s) {
  Eigen::VectorXd acc = Eigen::VectorXd::Zero(robot.num_dofs());
  for (const auto& st : s.states) acc = acc.cwiseMax(st.qdd.cwiseAbs());
  for (int d = 0; d < robot.num_dofs(); ++d) {
    const double declared = robot.dofs[static_cast<size_t>(d)].max_acceleration;
    acc[d] = std::isfinite(declared) ? declared : 1.5 * acc[d];
  }
  return acc;
}

}  // namespace tvplan
