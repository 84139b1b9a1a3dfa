// Issue 17: the schedule lower bound (arrival/schedule_bound.h) of a scene's task at several grid
// resolutions, with its counts and CPU time. Not part of ctest.
// Usage: schedule_bound_bench SCENE [--cells 80,160,320] [--task N] [--until S]
#include <CLI/CLI.hpp>

#include <ctime>
#include <iostream>
#include <sstream>

#include "arrival/arrival.h"
#include "arrival/schedule_bound.h"
#include "io/io.h"

int main(int argc, char** argv) {
  CLI::App app{"schedule lower bound of a task's earliest arrival at several grid resolutions"};
  std::string scene_file, cells_text = "80,160,320";
  int task_index = 0;
  double until = 600;
  app.add_option("scene", scene_file)->required()->check(CLI::ExistingFile);
  app.add_option("--cells", cells_text, "cells along the widest dimension, comma separated");
  app.add_option("--task", task_index);
  app.add_option("--until", until, "propagate up to this time [s]");
  CLI11_PARSE(app, argc, argv);
  const tvplan::Scene scene = tvplan::load_scene(scene_file);
  const tvplan::Task& task = scene.tasks.at(static_cast<size_t>(task_index));
  const double speed = tvplan::arrival_lower_bound(scene.robots[static_cast<size_t>(task.robot)], task.q_start, task.q_goal);
  std::cout << "| cells per dof | Δt [s] | cells | steps | blocked tests | bound t [s] | speed bound t [s] | CPU [s] |\n"
               "|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::stringstream list(cells_text);
  for (std::string item; std::getline(list, item, ',');) {
    tvplan::ScheduleBoundOptions o;
    o.cells_per_dof = std::stoi(item);
    o.max_steps = 1'000'000;
    const std::clock_t c0 = std::clock();
    const tvplan::ScheduleBound b = tvplan::schedule_lower_bound(scene, task.robot, task.q_start, task.t_start, task.q_goal,
                                                                 task.t_start + until, o);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    if (!b.computed) {
      std::cout << "not computed: " << b.why_not << "\n";
      return 1;
    }
    std::cout << "| " << o.cells_per_dof << " | " << b.dt << " | " << b.cells << " | " << b.steps << " | " << b.blocked_tests
              << " | " << b.t_arrival << " | " << task.t_start + speed << " | " << cpu << " |\n";
  }
  return 0;
}
