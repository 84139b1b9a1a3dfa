// Issue 17: the torque lower bound (arrival/torque_bound.h) of a scene's task for several time
// steps and sub-box half widths, with the CPU time. Not part of ctest.
// Usage: torque_bound_bench SCENE [--dt 0.004,0.002,0.001] [--width 0.04,0.01,0.0025] [--task N]
// Then the straight line's TOPP with torque (no obstacles) at N = 200, 400, 800 nodes, a timing above the bound.
#include <CLI/CLI.hpp>

#include <ctime>
#include <iostream>
#include <sstream>
#include <vector>

#include "arrival/arrival.h"
#include "arrival/fastest_timing.h"
#include "arrival/torque_bound.h"
#include "io/io.h"
#include "trajectory/trajectory.h"

namespace {
std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) out.push_back(std::stod(item));
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"torque lower bound of a task's arrival (rest to rest, no obstacles)"};
  std::string scene_file, dt_text = "0.004,0.002,0.001", width_text = "0.04,0.01,0.0025";
  int task_index = 0;
  app.add_option("scene", scene_file)->required()->check(CLI::ExistingFile);
  app.add_option("--dt", dt_text, "envelope time steps [s], comma separated");
  app.add_option("--width", width_text, "sub-box half widths [rad], comma separated");
  app.add_option("--task", task_index);
  CLI11_PARSE(app, argc, argv);
  const tvplan::Scene scene = tvplan::load_scene(scene_file);
  const tvplan::Task& task = scene.tasks.at(static_cast<size_t>(task_index));
  const double speed = tvplan::arrival_lower_bound(scene.robots[static_cast<size_t>(task.robot)], task.q_start, task.q_goal);
  std::cout << "| Δt [s] | half width [rad] | bound [s] | per dimension [s] | |q̈| bound at the start | at the goal | torque "
               "bound held, start / goal [s] | speed bound [s] | CPU [s] |\n|---:|---:|---:|---|---|---|---|---:|---:|\n";
  for (double dt : numbers(dt_text))
    for (double w : numbers(width_text)) {
      tvplan::TorqueBoundOptions o;
      o.dt = dt, o.cell_half_width = w;
      const std::clock_t c0 = std::clock();
      const tvplan::TorqueBound b = tvplan::torque_lower_bound(scene, task.robot, task.q_start, task.q_goal, o);
      const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      if (!b.computed) {
        std::cout << "not computed: " << b.why_not << "\n";
        return 1;
      }
      const Eigen::IOFormat row(6, 0, " ", " ");
      std::cout << "| " << dt << " | " << w << " | " << b.duration << " | " << b.per_dimension.format(row) << " | "
                << b.start_acceleration.format(row) << " | " << b.goal_acceleration.format(row) << " | " << b.start_torque_time
                << " / " << b.goal_torque_time << " | " << speed << " | " << cpu << " |"
                << (b.torque_note.empty() ? "" : " (" + b.torque_note + ")") << "\n";
    }
  // Above the bound: the straight line's TOPP with the torque limits (no obstacles), a timing
  // that keeps every limit at its nodes, so the free-space optimum lies between the two.
  const tvplan::RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  tvplan::BasePointTrajectory line;
  line.points = {{task.q_start, 0.0}, {task.q_goal, 100.0}};
  const auto path = tvplan::make_trajectory(tvplan::TrajectoryType::BangBangPointToPoint, line, robot.dofs);
  for (int nodes : {200, 400, 800}) {
    tvplan::FastestTimingOptions o;
    o.nodes = nodes;
    const tvplan::PathTopp topp = tvplan::path_topp(robot, scene.gravity, *path, o);
    std::cout << "straight line, TOPP with torque, N = " << nodes << ": " << (topp.feasible ? std::to_string(topp.duration) : "infeasible")
              << " s\n";
  }
  return 0;
}
