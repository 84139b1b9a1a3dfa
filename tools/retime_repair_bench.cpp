// Issue 17: a solved trajectory retimed to earlier goal times and repaired (arrival/
// retime_repair.h), to see whether the limits allow the earlier arrival. For each goal time:
// the rating of the uniformly retimed base points, after the repair, the ratings spent and CPU
// time; the repaired base points go to DIR/retimed-T.csv for `tvplan plan --initial-basepoints`
// at that goal time (which validates and verifies them). Not part of ctest.
// Usage: retime_repair_bench SCENE BASEPOINTS --times 12.5,12,11 [--max-ratings N]
//        [--time-step-factor F] [--configuration-step-factor F] [--out DIR]
#include <CLI/CLI.hpp>

#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>

#include "arrival/retime_repair.h"
#include "io/io.h"

int main(int argc, char** argv) {
  CLI::App app{"retime a solved trajectory earlier and repair it"};
  std::string scene_file, bp_file, times_text, out_dir = ".";
  tvplan::RetimeRepairOptions ro;
  app.add_option("scene", scene_file)->required()->check(CLI::ExistingFile);
  app.add_option("basepoints", bp_file, "the solved base points (plan's .basepoints.csv)")->required()->check(CLI::ExistingFile);
  app.add_option("--times", times_text, "goal times [s], comma separated")->required();
  app.add_option("--max-ratings", ro.max_ratings);
  app.add_option("--time-step-factor", ro.time_step_factor, "first time step: this × λ_t");
  app.add_option("--configuration-step-factor", ro.configuration_step_factor, "first configuration steps: this × λ");
  app.add_option("--out", out_dir);
  CLI11_PARSE(app, argc, argv);
  tvplan::Scene scene = tvplan::load_scene(scene_file);
  tvplan::Task& task = scene.tasks.at(0);
  const tvplan::RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  const tvplan::BasePointTrajectory solved = tvplan::read_basepoints_csv(bp_file, robot);
  std::cout << "| goal time [s] | retimed Σ rating | repaired Σ rating | ratings | CPU [s] |\n|---:|---:|---:|---:|---:|\n";
  std::stringstream list(times_text);
  for (std::string item; std::getline(list, item, ',');) {
    const double t_goal = std::stod(item);
    task.t_goal = t_goal;
    tvplan::BasePointTrajectory bp = solved;
    const double t0 = bp.points.front().t, f = (t_goal - t0) / (bp.points.back().t - t0);
    for (tvplan::BasePoint& p : bp.points) p.t = t0 + (p.t - t0) * f;
    bp.points.front() = tvplan::BasePoint{task.q_start, task.t_start};
    bp.points.back() = tvplan::BasePoint{task.q_goal, task.t_goal};
    const std::clock_t c0 = std::clock();
    const tvplan::RetimeRepair r = tvplan::repair_retimed(scene, 0, scene.parameters, bp, ro);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    std::cout << "| " << t_goal << " | " << r.rating_before << " | " << r.rating << " | " << r.ratings << " | " << cpu << " |\n";
    std::ofstream out(out_dir + "/retimed-" + item + ".csv");
    tvplan::write_basepoints_csv(out, robot, r.candidate);
  }
}
