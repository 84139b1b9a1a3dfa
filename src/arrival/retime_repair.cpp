#include "arrival/retime_repair.h"

#include <algorithm>

#include "rating/rating.h"
#include "trajectory/differential_drive.h"

namespace tvplan {

namespace {

/// Σ over the sections of r_c + r_t + r_l with exact safety distances (what validation demands).
double total_rating(SectionRater& rater, const PlannerParameters& parameters, const BasePointTrajectory& bp,
                    const RobotModel& robot) {
  const auto trajectory = make_robot_trajectory(parameters.trajectory_type, bp, robot);
  double sum = 0;
  for (int i = 0; i < trajectory->num_sections(); ++i) {
    const SectionRating r = rater.rate_section(*trajectory, i, SafetyDistances::Exact);
    sum += r.collision + r.torque + r.limits;
  }
  return sum;
}

/// Whether the inner base points keep their order, δ apart, within the start and goal times.
bool times_spaced(const BasePointTrajectory& bp, double delta) {
  for (size_t i = 1; i < bp.points.size(); ++i)
    if (!spaced(bp.points[i - 1].t, bp.points[i].t, delta)) return false;
  return true;
}

}  // namespace

RetimeRepair repair_retimed(const Scene& scene, int task_index, const PlannerParameters& parameters,
                            const BasePointTrajectory& bp, const RetimeRepairOptions& options,
                            std::vector<Obstacle> moving_bodies) {
  const Task& task = scene.tasks[static_cast<size_t>(task_index)];
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  const auto rater = make_section_rater(scene, task_index, parameters, std::move(moving_bodies));
  RetimeRepair out;
  out.candidate = bp;
  out.rating = out.rating_before = total_rating(*rater, parameters, bp, robot);
  out.ratings = 1;
  const int dims = robot.num_dofs();
  // Coordinate k of an inner base point: 0 its time, 1 … dims its configuration dimensions.
  std::vector<double> step(static_cast<size_t>(dims) + 1);
  step[0] = options.time_step_factor * parameters.step_size_time;
  for (int d = 0; d < dims; ++d)
    step[static_cast<size_t>(d) + 1] =
        options.configuration_step_factor *
        (is_rotational(robot.joints[static_cast<size_t>(robot.dofs[static_cast<size_t>(d)].primary_joint)].type)
             ? parameters.step_size_revolute
             : parameters.step_size_prismatic);
  auto more = [&] { return out.rating > 0 && out.ratings < options.max_ratings && !options.termination(); };
  const double smallest = 1e-3;  // steps below a thousandth of their start are not worth a rating
  const double first_time_step = step[0];
  while (more() && step[0] >= smallest * first_time_step) {
    bool improved = false;
    for (size_t i = 1; i + 1 < out.candidate.points.size() && more(); ++i) {
      for (size_t k = 0; k < step.size() && more(); ++k) {
        for (const double sign : {+1.0, -1.0}) {
          BasePointTrajectory moved = out.candidate;
          BasePoint& p = moved.points[i];
          if (k == 0) {
            p.t += sign * step[0];
          } else {
            const Dof& dof = robot.dofs[k - 1];
            p.q[static_cast<Eigen::Index>(k - 1)] =
                std::clamp(p.q[static_cast<Eigen::Index>(k - 1)] + sign * step[k], dof.lower, dof.upper);
          }
          if (!times_spaced(moved, parameters.time_distance)) continue;
          const double r = total_rating(*rater, parameters, moved, robot);
          ++out.ratings;
          if (r < out.rating) {
            out.candidate = std::move(moved), out.rating = r, improved = true;
            break;  // first improvement: on to the next coordinate
          }
          if (!more()) break;
        }
      }
    }
    if (!improved)
      for (double& s : step) s *= 0.5;
  }
  return out;
}

}  // namespace tvplan
