// tvplan against a peer: OMPL's RRTConnect on the static Puma benchmarks of section 9.2.3.
//
// The dissertation compared its planner on these five tasks with the BB-method and a parallel
// A* search (shared/GUIDE.md); this program compares tvplan with today's usual tool for the
// same geometric question, in one run, and prints the ratio of the median times.
//
// What each side does is not the same, and the table says so:
//   tvplan  — a timed trajectory, resting at start and goal, collision-free at every instant
//             with the scene's safety distance p (chapter 7's dynamic collision test), within
//             the torque limits (Newton–Euler), exactly validated (section 3.3).
//   OMPL    — a geometric joint-space path (RRTConnect), each state free with the same safety
//             distance p, motions checked at discrete states only (OMPL's resolution, here
//             `--resolution` of the space's extent); no time, no dynamics.
// Both run on one thread with the same collision world (tvplan's FCL trees and its own
// safety-distance test), so the ratio compares the searches, not the collision code.
//
// Usage: ompl_peer [--scenes DIR] [--runs N] [--time-limit S] [--resolution F] [SCENE ...]
// Built only with -DTVPLAN_OMPL_PEER=ON (tools/bench-peer installs libompl-dev and runs it).
#include <CLI/CLI.hpp>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "collision/collision.h"
#include "io/io.h"
#include "kinematics/kinematics.h"
#include "planner/planner.h"
#include "rating/rating.h"
#include "stats.h"

namespace {

using namespace tvplan;
namespace ob = ompl::base;
namespace og = ompl::geometric;

struct Runs {
  int solved = 0;
  std::vector<double> seconds;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

/// tvplan with the scene's own parameters, seeds 1..runs, one thread.
Runs run_tvplan(const Scene& scene, int runs, double time_limit) {
  Runs r;
  for (int seed = 1; seed <= runs; ++seed) {
    PlannerParameters p = scene.parameters;
    p.seed = static_cast<std::uint64_t>(seed);
    p.time_limit = time_limit;
    auto rater = make_section_rater(scene, 0, scene.parameters);
    const PlanResult res = plan(scene, 0, *rater, p);
    r.solved += res.status == PlanStatus::Solved ? 1 : 0;
    r.seconds.push_back(res.statistics.wall_seconds);
  }
  return r;
}

/// RRTConnect in the space of the robot's configuration dimensions within their limits; a state
/// is valid if the robot is farther than p from every obstacle and itself at the task's start
/// time (the Puma scenes are static).
Runs run_ompl(const Scene& scene, int runs, double time_limit, double resolution) {
  const Task& task = scene.tasks.at(0);
  const RobotModel& robot = scene.robots.at(static_cast<size_t>(task.robot));
  const CollisionWorld world = make_collision_world(scene, task.robot);
  CollisionData collision = make_collision_data(world);
  KinematicsData kinematics = make_kinematics_data(robot);
  const int n = robot.num_dofs();
  const double p = scene.parameters.precision;

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int j = 0; j < n; ++j) {
    bounds.setLow(static_cast<unsigned>(j), robot.dofs[static_cast<size_t>(j)].lower);
    bounds.setHigh(static_cast<unsigned>(j), robot.dofs[static_cast<size_t>(j)].upper);
  }
  space->setBounds(bounds);
  Eigen::VectorXd q(n);
  auto valid = [&](const ob::State* state) {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    for (int j = 0; j < n; ++j) q[j] = v->values[j];
    forward_kinematics(robot, q, kinematics);
    place_bodies(world, collision, kinematics.X_WL, task.t_start);
    return free_with_safety_distance(world, collision, p);
  };
  Runs r;
  for (int run = 0; run < runs; ++run) {
    og::SimpleSetup setup(space);
    setup.setStateValidityChecker(valid);
    setup.getSpaceInformation()->setStateValidityCheckingResolution(resolution);
    ob::ScopedState<> start(space), goal(space);
    for (int j = 0; j < n; ++j) {
      start[static_cast<unsigned>(j)] = task.q_start[j];
      goal[static_cast<unsigned>(j)] = task.q_goal[j];
    }
    setup.setStartAndGoalStates(start, goal);
    setup.setPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
    const ob::PlannerStatus status = setup.solve(time_limit);
    r.solved += status == ob::PlannerStatus::EXACT_SOLUTION ? 1 : 0;
    r.seconds.push_back(setup.getLastPlanComputationTime());
  }
  return r;
}

std::string fmt(double v, int digits = 3) { return bench::fixed(v, digits); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ompl_peer: tvplan against OMPL RRTConnect on the static Puma benchmarks (dissertation 9.2.3)"};
  std::string dir = std::string(TVPLAN_SOURCE_DIR) + "/scenes/thesis";
  int runs = 5;
  double time_limit = 60;
  double resolution = 0.002;
  std::vector<std::string> scenes = {"puma-simple", "puma-star", "puma-detour", "puma-bottleneck", "puma-trap"};
  app.add_option("--scenes", dir, "folder of the scenes");
  app.add_option("--runs", runs, "runs per planner and scene (tvplan seeds 1..N; OMPL's generator seeded once with 1)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--time-limit", time_limit, "limit per run [s]")->check(CLI::PositiveNumber);
  app.add_option("--resolution", resolution, "OMPL's motion-check resolution, a fraction of the space's extent")
      ->check(CLI::PositiveNumber);
  app.add_option("scene", scenes, "scene stems (default: the five Puma benchmarks)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  ompl::RNG::setSeed(1);  // once per process (OMPL's rule): the runs continue one sequence
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  // Every scene is loaded and checked before the first run, so bad input ends the program
  // before any table is printed.
  std::vector<Scene> loaded;
  for (const std::string& name : scenes) {
    try {
      loaded.push_back(load_scene(dir + "/" + name + ".xml"));
    } catch (const InputError& e) {
      std::cerr << "ompl_peer: " << e.what() << "\n";
      return 2;
    }
    for (const Obstacle& o : loaded.back().obstacles)
      if (!o.is_static()) {
        std::cerr << "ompl_peer: " << name << ": obstacle '" << o.name
                  << "' moves; RRTConnect plans geometric paths without time, so only static scenes compare\n";
        return 2;
      }
  }
  std::cout << "| scene | tvplan solved | tvplan median [s] | RRTConnect solved | RRTConnect median [s] | "
               "tvplan / RRTConnect |\n|---|---|---:|---|---:|---:|\n";
  for (size_t i = 0; i < loaded.size(); ++i) {
    std::cerr << "ompl_peer: " << scenes[i] << "\n";
    const Runs t = run_tvplan(loaded[i], runs, time_limit);
    const Runs o = run_ompl(loaded[i], runs, time_limit, resolution);
    const double mt = median(t.seconds), mo = median(o.seconds);
    std::cout << "| " << scenes[i] << " | " << t.solved << "/" << runs << " | " << fmt(mt) << " | " << o.solved << "/"
              << runs << " | " << fmt(mo) << " | " << (mo > 0 ? "×" + fmt(mt / mo, 2) : "-") << " |" << std::endl;
  }
  std::cout << "\ntvplan: timed trajectory, free at every instant with safety distance p, torque limits, exact "
               "validation; RRTConnect: geometric path, states free with p, motions checked every "
            << resolution << " of the space's extent, no time or dynamics. One thread each.\n";
  return 0;
}
