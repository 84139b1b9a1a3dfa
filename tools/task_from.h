// The task of a tool run: task `index` of the scene, with its start and goal (q and t) taken from
// the first and last rows of a base-point CSV when one is given (tvplan_bench --dump-dir writes
// one per random-series task). Throws what load_scene / read_basepoints_csv throw.
#pragma once

#include <iostream>
#include <string>

#include "io/io.h"

namespace tvplan::bench {

inline Task task_from(const Scene& scene, int index, const std::string& basepoints_csv) {
  Task task = scene.tasks.at(static_cast<size_t>(index));
  if (!basepoints_csv.empty()) {
    const BasePointTrajectory b = read_basepoints_csv(basepoints_csv, scene.robots.at(static_cast<size_t>(task.robot)));
    task.q_start = b.points.front().q, task.t_start = b.points.front().t;
    task.q_goal = b.points.back().q, task.t_goal = b.points.back().t;
  }
  return task;
}

/// The scene and task_from(); false after one message "TOOL: what" on stderr where either fails.
/// precision > 0 replaces the scene's p.
inline bool load_task(const char* tool, const std::string& scene_file, int index, const std::string& basepoints_csv,
                      double precision, Scene& scene, Task& task) {
  try {
    scene = load_scene(scene_file);
    if (precision > 0) scene.parameters.precision = precision;
    task = task_from(scene, index, basepoints_csv);
    return true;
  } catch (const std::exception& e) {
    std::cerr << tool << ": " << e.what() << "\n";
    return false;
  }
}

}  // namespace tvplan::bench
