// Issue 17 item 5: the proven lower bound along a path found (arrival/path_bound.h), computed on
// a written plan without planning again. Not part of ctest.
// Usage: path_bound SCENE BASEPOINTS.csv TRAJECTORY.csv [--task N] [--segments 1000,4000] [--goal-step 0.01]
// The path is made again from the base points with the scene's trajectory type (the planner's
// exact trajectory; the largest |q| difference to the trajectory CSV's samples is printed), its
// bound computed for each segment count, then the goal's occupancy from the bound on.
#include <CLI/CLI.hpp>

#include <ctime>
#include <iostream>
#include <sstream>

#include "arrival/arrival.h"
#include "arrival/path_bound.h"
#include "io/io.h"
#include "trajectory/trajectory.h"

int main(int argc, char** argv) {
  CLI::App app{"proven lower bound on the arrival along a path found (speed, acceleration, torque, the goal's occupancy)"};
  std::string scene_file, bp_file, csv_file, segments_text = "1000,4000";
  int task_index = 0;
  double goal_step = 0.01;
  app.add_option("scene", scene_file)->required()->check(CLI::ExistingFile);
  app.add_option("basepoints", bp_file)->required()->check(CLI::ExistingFile);
  app.add_option("trajectory", csv_file)->required()->check(CLI::ExistingFile);
  app.add_option("--task", task_index);
  app.add_option("--segments", segments_text, "segment counts, comma separated");
  app.add_option("--goal-step", goal_step, "[s] time step of the goal's occupancy");
  CLI11_PARSE(app, argc, argv);
  try {
    const tvplan::Scene scene = tvplan::load_scene(scene_file);
    const tvplan::Task& task = scene.tasks.at(static_cast<size_t>(task_index));
    const tvplan::RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
    const tvplan::BasePointTrajectory bp = tvplan::read_basepoints_csv(bp_file, robot);
    const auto path = tvplan::make_trajectory(scene.parameters.trajectory_type, bp, robot.dofs);
    const tvplan::SampledTrajectory samples = tvplan::read_trajectory_csv(csv_file, robot);
    double diff = 0;
    tvplan::TrajectoryState s;
    for (size_t i = 0; i < samples.t.size(); ++i) {
      path->evaluate(samples.t[i], s);
      diff = std::max(diff, (s.q - samples.states[i].q).cwiseAbs().maxCoeff());
    }
    const double arrival = samples.t.back() - samples.t.front();
    std::cout << "path " << path->start_time() << " .. " << path->end_time() << " s, " << path->num_sections()
              << " sections; largest |q| difference to the CSV " << diff << "; arrival " << arrival << " s\n";
    std::cout << "speed-only path bound (path_lower_bound) " << tvplan::path_lower_bound(robot, samples) << " s\n";
    std::cout << "| segments | path limits bound [s] | arrival / bound | goal blocked [s] | with the goal's occupancy [s] | arrival / bound | CPU [s] |\n"
                 "|---:|---:|---:|---|---:|---:|---:|\n";
    std::stringstream list(segments_text);
    for (std::string item; std::getline(list, item, ',');) {
      tvplan::PathBoundOptions o;
      o.segments = std::stoi(item);
      o.goal_step = goal_step;
      const std::clock_t c0 = std::clock();
      const tvplan::PathLimitsBound b = tvplan::path_limits_lower_bound(scene, task.robot, *path, o);
      const double t_c = task.t_start + std::max(b.duration, tvplan::arrival_lower_bound(robot, task.q_start, task.q_goal));
      const tvplan::GoalBlocked g =
          tvplan::goal_blocked_until(scene, task.robot, task.q_goal, task.t_start, t_c, samples.t.back() + 1, o);
      const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      const double with = g.t - task.t_start;
      std::cout << "| " << b.segments << " | " << b.duration << " | " << arrival / b.duration << " | ";
      if (g.obstacle >= 0) std::cout << "[" << g.blocked_from << ", " << g.t << "] by " << scene.obstacles[static_cast<size_t>(g.obstacle)].name;
      else std::cout << "none at " << t_c;
      std::cout << " | " << with << " | " << arrival / with << " | " << cpu << " |"
                << (b.torque_note.empty() ? "" : " (torque not counted: " + b.torque_note + ")") << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
