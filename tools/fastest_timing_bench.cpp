// Issue 17 (items 1 and 5): the fastest timing of a solved path (arrival/fastest_timing.h). For
// the base points given (plan's .basepoints.csv, its trajectory type the scene's): the
// time-optimal duration along the path without obstacles (path_topp) at several node counts,
// against the analytic bounds (the straight line's arrival_lower_bound and the sampled path's
// path_lower_bound), and the fastest timing among the moving obstacles with its counts and CPU
// time. `--samples FILE` writes the timed path every 10 ms for `tvplan verify`. Not part of ctest.
// Usage: fastest_timing_bench SCENE BASEPOINTS [--nodes 100,200,400] [--levels V] [--time-step H]
//        [--clearance M] [--samples FILE]
#include <CLI/CLI.hpp>

#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>

#include "arrival/arrival.h"
#include "arrival/fastest_timing.h"
#include "io/io.h"

int main(int argc, char** argv) {
  CLI::App app{"the fastest timing of a solved path"};
  std::string scene_file, bp_file, nodes_text = "100,200,400", samples_file;
  tvplan::FastestTimingOptions fo;
  app.add_option("scene", scene_file)->required()->check(CLI::ExistingFile);
  app.add_option("basepoints", bp_file, "the solved base points (plan's .basepoints.csv)")->required()->check(CLI::ExistingFile);
  app.add_option("--nodes", nodes_text, "path nodes N, comma separated");
  app.add_option("--levels", fo.velocity_levels);
  app.add_option("--time-step", fo.time_step, "[s]");
  app.add_option("--clearance", fo.clearance, "[m] added to every link's safety distance (default 0, as solve_timed)");
  app.add_option("--depth", fo.max_depth, "bisection levels of a cell");
  app.add_option("--torque-margin", fo.torque_margin, "fraction of the torque limits kept free");
  double latest = 0;
  app.add_option("--latest", latest, "[s] arrivals searched up to this; default the path's own end");
  app.add_option("--samples", samples_file, "write the timed path of the last N here (CSV)");
  bool no_obstacles = false, no_torque = false;
  app.add_flag("--no-obstacles", no_obstacles, "the timing without the scene's obstacles");
  app.add_flag("--no-torque", no_torque, "the search without the torque limits");
  std::string bp_out;
  double spacing = 0, goal_time = 0;
  app.add_option("--basepoints-out", bp_out, "write timed_base_points of the last N here");
  app.add_option("--spacing", spacing, "[s] of those base points (0: the path's own)");
  app.add_option("--goal-time", goal_time, "[s] of the last base point (default the arrival rounded up to λ_t)");
  CLI11_PARSE(app, argc, argv);
  fo.torque_limits = !no_torque;
  tvplan::Scene scene = tvplan::load_scene(scene_file);
  if (no_obstacles) scene.obstacles.clear();
  const tvplan::Task& task = scene.tasks.at(0);
  const tvplan::RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  const tvplan::BasePointTrajectory bp = tvplan::read_basepoints_csv(bp_file, robot);
  const auto path = tvplan::make_trajectory(scene.parameters.trajectory_type, bp, robot.dofs);
  const tvplan::SampledTrajectory samples = tvplan::sample_trajectory(*path, 0.01);
  const double t0 = bp.points.front().t;
  fo.t_latest = latest > 0 ? latest : bp.points.back().t;
  std::cout << "path: " << bp.points.size() << " base points, " << t0 << " → " << bp.points.back().t << " s ("
            << bp.points.back().t - t0 << " s)\n"
            << "straight line's bound (arrival_lower_bound): " << tvplan::arrival_lower_bound(robot, task.q_start, task.q_goal)
            << " s; path bound (path_lower_bound, speed only): " << tvplan::path_lower_bound(robot, samples) << " s\n\n"
            << "| nodes | TOPP, v and a [s] | TOPP, v, a and torque [s] | TOPP CPU [s] | fastest timing [s] | / TOPP | states | cells | not free | cell tests | CPU [s] |\n"
            << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::stringstream list(nodes_text);
  tvplan::FastestTiming last;
  for (std::string item; std::getline(list, item, ',');) {
    fo.nodes = std::stoi(item);
    std::clock_t c = std::clock();
    tvplan::FastestTimingOptions va = fo;
    va.torque_limits = false;
    const tvplan::PathTopp topp_va = tvplan::path_topp(robot, scene.gravity, *path, va);
    const tvplan::PathTopp topp = tvplan::path_topp(robot, scene.gravity, *path, fo);
    const double topp_cpu = static_cast<double>(std::clock() - c) / CLOCKS_PER_SEC;
    c = std::clock();
    last = tvplan::fastest_timing(*path, scene, 0, t0, fo);
    const double cpu = static_cast<double>(std::clock() - c) / CLOCKS_PER_SEC;
    std::cout << "| " << fo.nodes << " | " << topp_va.duration << " | " << topp.duration << " | " << topp_cpu << " | "
              << (last.found ? std::to_string(last.duration()) : "none (" + last.why_not + ")") << " | "
              << (last.found ? last.duration() / topp.duration : 0.0) << " | " << last.states << " | " << last.cells << " | "
              << last.cells_not_free << " | " << last.cell_tests << " | " << cpu << " |\n";
  }
  if (!samples_file.empty() && last.found) {
    tvplan::SampledTrajectory timed = tvplan::timed_samples(*path, last, 0.01);
    std::ofstream file(samples_file);
    tvplan::write_trajectory_csv(file, robot, timed);
    std::cout << "\nwrote " << samples_file << " (" << timed.t.size() << " samples, arrival " << last.t_arrival << " s)\n";
  }
  if (!bp_out.empty() && last.found) {
    const double step = scene.parameters.step_size_time;
    const double tg = goal_time > 0 ? goal_time : t0 + std::ceil((last.t_arrival - t0) / step - 1e-9) * step;
    const tvplan::BasePointTrajectory timed = tvplan::timed_base_points(*path, last, tg, scene.parameters.time_distance, spacing);
    std::ofstream file(bp_out);
    tvplan::write_basepoints_csv(file, robot, timed);
    std::cout << "wrote " << bp_out << " (" << timed.points.size() << " base points, goal at " << tg << " s)\n";
  }
}
