// phase_reach_probe: verify/phase_reach.h's proof at one end of a task with the given cell width,
// time step and work budget (issue 21 item 1; bench/RESULTS.md quotes its runs).
//
// Usage: phase_reach_probe SCENE --task-from CSV --end start|goal [--h H] [--dt DT] [--updates N]
#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <string>

#include "io/io.h"
#include "task_from.h"
#include "verify/doomed.h"
#include "verify/phase_reach.h"

using namespace tvplan;

int main(int argc, char** argv) {
  CLI::App app{"phase_reach_probe: the phase-space proof of a doomed start or goal, with its options"};
  std::string scene_file, task_from, end = "start";
  PhaseReachOptions o;
  Scene scene;
  Task task;
  app.add_option("scene", scene_file, "scene file (XML)")->required()->check(CLI::ExistingFile);
  app.add_option("--task-from", task_from, "base-point CSV (tvplan_bench --dump-dir): start = first row, goal = last row");
  app.add_option("--end", end, "start | goal")->check(CLI::IsMember({"start", "goal"}));
  app.add_option("--h", o.cell_width, "q-cell width [rad | m]")->check(CLI::PositiveNumber);
  app.add_option("--dt", o.dt, "time step [s]")->check(CLI::PositiveNumber);
  app.add_option("--horizon", o.horizon, "horizon [s]")->check(CLI::PositiveNumber);
  app.add_option("--updates", o.max_cell_updates, "cell updates at most")->check(CLI::PositiveNumber);
  app.add_option("--cells", o.max_cells, "live cells at most")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (!bench::load_task("phase_reach_probe", scene_file, 0, task_from, 0, scene, task)) return 2;
  const bool start = end == "start";
  const auto t0 = std::chrono::steady_clock::now();
  const PhaseReachProof p = phase_reach_rest(scene, task.robot, start ? task.q_start : task.q_goal,
                                             start ? task.t_start : task.t_goal, start ? task.t_goal : task.t_start,
                                             start ? RestEnd::Start : RestEnd::Goal, o);
  const double cpu = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << end << " h " << o.cell_width << " dt " << o.dt << ": " << (p.proven ? "PROVEN" : "not proven")
            << (p.why_not.empty() ? "" : " (" + p.why_not + ")") << (p.stopped.empty() ? "" : " (" + p.stopped + ")")
            << ", t " << p.t << ", steps " << p.steps << ", cells max " << p.cells_max << ", removed " << p.cells_blocked
            << ", updates " << p.cell_updates << ", a used (" << p.acceleration.transpose() << "), reach ("
            << p.reach.transpose() << "), " << cpu << " s\n";
  return p.proven ? 0 : 1;
}
