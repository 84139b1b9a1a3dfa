// `tvplan plan --planner dkp`: DKP (seed 002) through the same outputs as the base-point planner.
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/outputs.h"
#include "dkp/dkp.h"
#include "io/io.h"
#include "planner/solve.h"
#include "render/render.h"
#include "verify/verify.h"

namespace tvplan::cli {
namespace fs = std::filesystem;

namespace {

nlohmann::json dkp_verification_json(const VerifyResult& v) {
  nlohmann::json violations = nlohmann::json::array();
  for (const auto& x : v.violations)
    violations.push_back({{"kind", to_string(x.kind)}, {"t", x.t}, {"count", x.count}, {"message", x.message}});
  return {{"ok", v.ok}, {"samples", v.samples}, {"intervals_checked", v.intervals_checked},
          {"max_relative_effort", v.max_relative_effort}, {"violations", violations}};
}

nlohmann::json dkp_parameters_json(const DkpParameters& p, double precision) {
  return {{"mode", to_string(p.mode)},        {"bias", p.bias},
          {"durations_s", p.durations},       {"step_s", p.step},
          {"max_iterations", p.max_iterations}, {"clearance_m", p.clearance},
          {"quadtree_depth", p.quadtree_depth}, {"directions", p.directions},
          {"virtual_obstacle_size", p.size},  {"trigger", p.trigger},
          {"precision_m", precision},
          // tvplan's additions (issue 16): the wavefront fallback pass, the escape pass and the shortcut
          {"fallback", p.fallback}, {"fallback_iterations", p.fallback_iterations},
          {"fallback_clearance_m", p.fallback_clearance}, {"fallback_bias", p.fallback_bias},
          {"wavefront_cell_m", p.wavefront_cell}, {"escape", p.escape},
          {"escape_directions", p.escape_directions}, {"shortcut", p.shortcut}};
}

/// The summary's head: the task, DKP's parameters and statistics, which pass solved (1: the
/// paper's, 2: the wavefront fallback, 3: the escape pass), what the paper's pass did, and the straight line's time.
nlohmann::json dkp_summary_head(const PlanCommandOptions& o, const Task& task, const RobotModel& robot,
                                const DkpOptions& options, const DkpResult& result) {
  nlohmann::json summary = {{"tvplan_version", TVPLAN_VERSION},
                            {"scene", o.scene},
                            {"task", o.task},
                            {"robot", robot.name},
                            {"planner", "dkp"},
                            {"planner_status", to_string(result.status)},
                            {"message", result.message},
                            {"parameters", dkp_parameters_json(options.parameters, options.precision)},
                            {"statistics",
                             {{"wall_time_s", result.statistics.wall_seconds},
                              {"iterations", result.statistics.iterations},
                              {"nodes", result.statistics.nodes},
                              {"duplicates", result.statistics.duplicates},
                              {"collision_checks", result.statistics.collision_checks},
                              {"collision_rejected", result.statistics.collision_rejected},
                              {"backtracks", result.statistics.backtracks},
                              {"point_tests", result.statistics.point_tests},
                              {"shortcuts", result.statistics.shortcuts}, {"escapes", result.statistics.escapes}}}};
  summary["pass"] = result.pass;
  summary["paper_pass_status"] = to_string(result.paper_status);
  const Eigen::Vector2d from(task.q_start[result.robot.dof_x], task.q_start[result.robot.dof_y]);
  const Eigen::Vector2d to(task.q_goal[result.robot.dof_x], task.q_goal[result.robot.dof_y]);
  summary["straight_line_duration_s"] = (to - from).norm() / result.robot.max_speed;
  return summary;
}

/// A solved DKP result verified as the base-point planner's are (dkp_solution), then written (CSV,
/// base points, pictures) into `out`; the summary gets the verification and arrival. True if verify accepts it.
bool verify_and_write_dkp(const PlanCommandOptions& o, const Scene& scene, const DkpOptions& options,
                          const DkpResult& result, const std::string& stem, StagedOutputs& out,
                          nlohmann::json& summary, std::vector<std::string>& written) {
  const Task& task = scene.tasks[static_cast<size_t>(o.task)];
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  set_phase("verifying the trajectory");
  const Solution solution = dkp_solution(scene, o.task, options, result, o.dt);
  const SampledTrajectory& samples = solution.samples;
  const VerifyResult& verification = solution.verification;
  throw_if_interrupted();
  summary["verification"] = dkp_verification_json(verification);
  summary["arrival_s"] = result.arrival;
  summary["duration_s"] = result.arrival - task.t_start;
  summary["subtrajectories"] = result.pieces.size();
  set_phase("writing the trajectory");
  write_file_atomically(out.path(stem + ".csv").string(), [&](std::ostream& f) { write_trajectory_csv(f, robot, samples); });
  write_file_atomically(out.path(stem + ".basepoints.csv").string(),
                        [&](std::ostream& f) { write_basepoints_csv(f, robot, solution.plan.base_points); });
  written = {out.final_path(stem + ".csv").string(), out.final_path(stem + ".basepoints.csv").string()};
  if (o.render.enabled) {
    set_phase("drawing the pictures");
    std::string note;
    for (auto& p : write_run_pictures(scene, o.task, samples, &solution.plan.base_points, o.render, out, options.termination, note))
      written.push_back(p);
    // The top view (-path.png) of a planar robot or a <planar_base> is one of write_run_pictures'.
    if (!note.empty()) summary["pictures_note"] = note;
  }
  for (const auto& x : verification.violations)
    std::cout << "  VIOLATION (" << to_string(x.kind) << ") at t = " << x.t << " s: " << x.message << "\n";
  return verification.ok;
}

}  // namespace

int run_dkp_plan(const PlanCommandOptions& o, const Scene& scene) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const TerminationCondition stop =
      TerminationCondition::either(signal_termination(), TerminationCondition::after(scene.parameters.time_limit));
  const Task& task = scene.tasks[static_cast<size_t>(o.task)];
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  StagedOutputs out(o.out_dir.empty() ? fs::path("out") / scene.name : fs::path(o.out_dir));

  DkpOptions options;
  options.parameters = dkp_parameters(scene.parameters.dkp_mode);
  options.precision = scene.parameters.precision;
  options.moving_bodies = other_robots_at_rest(scene, o.task);
  options.termination = stop;
  set_phase("planning");
  const DkpResult result = plan_dkp(scene, o.task, options);
  throw_if_interrupted();

  const std::string stem = plan_output_stem(scene, o.task);
  nlohmann::json summary = dkp_summary_head(o, task, robot, options, result);
  bool solved = false;
  std::vector<std::string> written;
  if (result.status == DkpStatus::Solved) solved = verify_and_write_dkp(o, scene, options, result, stem, out, summary, written);
  summary["status"] = solved ? "solved" : result.status == DkpStatus::Solved ? "not solved (verify rejected it)"
                                                                                : "not solved";
  summary["solved"] = solved;
  summary["outputs"] = written;
  summary["timings_s"] = {{"total", std::chrono::duration<double>(Clock::now() - start).count()}};
  write_file_atomically(out.path(stem + ".summary.json").string(), [&](std::ostream& f) { f << summary.dump(2) << "\n"; });
  throw_if_interrupted();
  out.commit();
  std::cout << scene.name << ": DKP (" << to_string(options.parameters.mode) << ") " << summary["status"].get<std::string>()
            << ": " << result.message << "; " << result.statistics.iterations << " propagations, "
            << result.statistics.collision_checks << " subtrajectories checked, " << std::fixed << std::setprecision(3)
            << result.statistics.wall_seconds << std::defaultfloat << " s\n  wrote ";
  for (const auto& p : written) std::cout << p << ", ";  // as the base-point planner lists them
  std::cout << out.final_path(stem + ".summary.json").string() << "\n";
  return solved ? kExitOk : kExitNotSolved;
}

}  // namespace tvplan::cli
