// tvplan — the command-line front end. It parses arguments (CLI11) and dispatches to the
// sub-commands in commands.h; all work happens in the tvplan_core library.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstring>
#include <iostream>
#include <new>

#include "cli/commands.h"
#include "cli/outputs.h"
#include "model/error.h"

namespace {

using namespace tvplan::cli;

// Option values use the scene file's spelling (bang_bang_path); dashes are accepted too.
const CLI::Validator dashes_to_underscores(
    [](std::string& v) {
      std::replace(v.begin(), v.end(), '-', '_');
      return std::string();
    },
    "", "dashes_to_underscores");

// Issue 16: DKP, the second planner (seed 002).
void add_dkp_options(CLI::App& app, ParameterOverrides& o) {
  const char* g = "Planner choice (seed 002: DKP for flat robots)";
  app.add_option("--planner", o.planner, "base_points (default: the dissertation's search) | dkp")
      ->group(g)->transform(dashes_to_underscores)->check(CLI::IsMember({"base_points", "dkp"}));
  app.add_option("--dkp-mode", o.dkp_mode, "optimal (default, bias 1) | greedy (bias 10) | backtracking")
      ->group(g)->check(CLI::IsMember({"optimal", "greedy", "backtracking"}));
}

void add_parameter_options(CLI::App& app, ParameterOverrides& o) {
  const char* g = "Planner parameters (Table 8.1; override the scene's <parameters>)";
  app.add_option("--trajectory-type", o.trajectory_type,
                 "bang_bang_path (default) | bang_bang_point_to_point | cubic_point_to_point (as in the scene file)")
      ->group(g)->transform(dashes_to_underscores)
      ->check(CLI::IsMember({"bang_bang_path", "bang_bang_point_to_point", "cubic_point_to_point"}));
  app.add_option("--precision", o.precision, "rating precision p [m]: max movement of any point between rated instants")->group(g);
  app.add_option("--epsilon", o.epsilon, "epsilon of the epsilon-smaller relation (Def. 8.4)")->group(g);
  app.add_option("--zero", o.zero, "optimisation bound c_o of the zero relation (Def. 8.5)")->group(g);
  app.add_option("--step-revolute", o.step_revolute_deg, "initial step size for revolute dimensions [deg]")->group(g);
  app.add_option("--step-prismatic", o.step_prismatic, "initial step size for prismatic dimensions [m]")->group(g);
  app.add_option("--step-time", o.step_time, "initial step size for base-point times [s]")->group(g);
  app.add_option("--time-distance", o.time_distance, "minimal time between base points delta [s]")->group(g);
  app.add_option("--search", o.search, "bottom_up (default) | top_down | best")
      ->group(g)->transform(dashes_to_underscores)->check(CLI::IsMember({"bottom_up", "top_down", "best"}));
  app.add_flag("--random-start{true},--fixed-start{false}", o.random_start, "start the move list at a random dimension")->group(g);
  app.add_option("--max-random", o.max_random, "random moves allowed before giving up")->group(g);
  app.add_option("--random-set", o.random_set, "random trajectories generated before the best is taken")->group(g);
  app.add_option("--time-limit", o.time_limit, "wall-clock limit [s] of the whole run (search, check, pictures); stops with the best trajectory found. A team run: one limit for the team, each robot's plan gets what is left")->group(g);
  app.add_option("--seed", o.seed, "random seed; same scene and seed give byte-identical outputs")->group(g);
  add_dkp_options(app, o);
}

void add_render_options(CLI::App& app, RenderOptions& r) {
  const char* g = "Pictures";
  app.add_option("--frames", r.frames, "frames in the scene strip (default 8)")->group(g)->check(CLI::Range(1, 64));
  app.add_option("--width", r.width, "frame width [px]")->group(g)->check(CLI::Range(16, 8192));
  app.add_option("--height", r.height, "frame height [px]")->group(g)->check(CLI::Range(16, 8192));
  app.add_option("--camera-eye", r.camera_eye, "camera position x y z [m] (default: frames the scene)")->group(g)->expected(3);
  app.add_option("--camera-target", r.camera_target, "point looked at x y z [m]")->group(g)->expected(3);
  app.add_option("--camera-up", r.camera_up, "up direction x y z")->group(g)->expected(3);
  app.add_option("--camera-fov", r.camera_fov_deg, "vertical field of view [deg]")->group(g);
}

bool is_subcommand(const char* s) {
  for (const char* c : {"plan", "check", "rate", "verify", "render", "batch", "help"})
    if (std::strcmp(s, c) == 0) return true;
  return false;
}

void add_team_options(CLI::App& app, TeamCommandOptions& t) {
  const char* g = "Teams (several robots, one task each: seed 001, prioritised planning)";
  app.add_option("--priorities", t.priorities, "robot names, highest priority first (default: <task priority>, else file order)")
      ->group(g)->delimiter(',');
  app.add_option("--team-rule", t.rule, "revised (default: also avoid the starts of robots planned later) | seed001 (ignore them)")
      ->group(g)->check(CLI::IsMember({"seed001", "revised"}));
  app.add_option("--priority-search", t.search,
                 "fixed (default) | random | constrained-single | randomized | constrained-randomized (seed 001, 4.2)")
      ->group(g)->transform(CLI::IsMember({"fixed", "random", "constrained-single", "randomized", "constrained-randomized"}));
  app.add_option("--max-tries", t.max_tries, "restarts of the randomised search (Table 1, default 3)")->group(g)->check(CLI::Range(1, 10000));
  app.add_option("--max-flips", t.max_flips, "swaps per restart (Table 1, default 3)")->group(g)->check(CLI::Range(0, 10000));
  app.add_option("--conflict-distance", t.conflict_distance,
                 "distance between two robots' bodies below which a start or goal constrains the order [m] (default 0.2)")
      ->group(g)->check(CLI::NonNegativeNumber);
  app.add_option("--improve", t.improve,
                 "hill-climbing iterations lowering the sum of path lengths once an order is solved (seed 001, 4.4)")
      ->group(g)->check(CLI::Range(0, 100000));
  app.add_flag("--space-time-start,!--no-space-time-start", t.space_time_start,
               "a robot whose static path meets a robot planned before it starts from seed 001's space-time A* path, "
               "and fails in that order without a search where the A* finds no way (default on; the A*'s grid "
               "is a heuristic: off, every robot is searched from the static path)")
      ->group(g);
}

CLI::App* add_plan_command(CLI::App& app, PlanCommandOptions& plan) {
  auto* cmd = app.add_subcommand("plan", "Plan the scene's task; write trajectory CSV, base points, summary and pictures");
  cmd->add_option("scene", plan.scene, "scene file (XML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", plan.out_dir, "output folder (default: out/<scene>)");
  cmd->add_option("--task", plan.task, "index of the task to plan (default 0)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--dt", plan.dt, "sample spacing of the trajectory CSV [s] (default 0.01)")->check(CLI::PositiveNumber);
  cmd->add_flag("-q,--quiet", plan.quiet, "no progress on stderr");
  cmd->add_flag("--timings", plan.timings,
                "print where the process time went (read, setup, plan, verify, write, render [s]); always in the summary");
  cmd->add_option("--threads", plan.threads,
                  "threads rating moves at once (default: the machine's, at most 8); results do not depend on it")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--restarts", plan.restarts,
                  "searches started again from the straight trajectory when one gives up, first in the other "
                  "order of the move list (default 7 with random moves, 1 without; 0: the dissertation's single search)")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--explore", plan.explore,
                  "when the search and its restarts give up, grow space-time trees over (q, t) whose paths give it "
                  "new base points (on|off, default on)");
  cmd->add_option("--initial", plan.initial,
                  "where each search starts: straight (the dissertation's start-goal line; default for one task) | "
                  "static-path (a shortest path among the static obstacles, for robots of two dimensions; default "
                  "for a team) | space-time-path (seed 001's A* in time-space among the moving obstacles and "
                  "the robots planned before, else static-path)")
      ->check(CLI::IsMember({"straight", "static-path", "space-time-path"}));
  cmd->add_option("--initial-basepoints", plan.initial_basepoints,
                  "base-point CSV the search starts from (t, one column per dimension, as written by plan); its "
                  "first and last rows must be the task's start and goal, its times spaced by delta")
      ->check(CLI::ExistingFile);
  cmd->add_flag("!--no-render", plan.render.enabled, "skip the PNG pictures");
  cmd->add_option("--optimise", plan.optimise,
                  "once feasible, optimise energy|time|length|even-load|clearance, several as energy:2,length:1");
  cmd->add_option("--optimise-budget", plan.optimise_budget,
                  "wall time of the optimisation [s] (default: as long as planning took, at least 1 s)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--optimise-cpu-budget", plan.optimise_cpu_budget,
                  "processor time of the optimisation's search [s] as well (default: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--clearance", plan.clearance, "distance the clearance criterion asks for [m] (default 0.05)")
      ->check(CLI::PositiveNumber);
  add_team_options(*cmd, plan.team);
  add_parameter_options(*cmd, plan.overrides);
  add_render_options(*cmd, plan.render);
  return cmd;
}

CLI::App* add_rate_command(CLI::App& app, RateOptions& rate) {
  auto* cmd = app.add_subcommand("rate", "Rate the straight start-to-goal trajectory (or given base points) section by section");
  cmd->add_option("scene", rate.scene, "scene file (XML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--basepoints", rate.basepoints, "base-point CSV (t, one column per dimension)")->check(CLI::ExistingFile);
  cmd->add_option("--task", rate.task, "task index")->check(CLI::NonNegativeNumber);
  add_parameter_options(*cmd, rate.overrides);
  return cmd;
}

CLI::App* add_verify_command(CLI::App& app, VerifyOptions& verify) {
  auto* cmd = app.add_subcommand("verify", "Re-check a trajectory CSV independently of the planner");
  cmd->add_option("scene", verify.scene, "scene file (XML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("trajectory", verify.team_trajectories,
                  "trajectory CSV written by tvplan; several: one per robot of a team (in the scene's order), checked as one")
      ->required()->check(CLI::ExistingFile);
  cmd->add_option("--task", verify.task, "task index")->check(CLI::NonNegativeNumber);
  cmd->add_option("--precision", verify.overrides.precision, "precision p [m] of the interval collision test");
  cmd->add_option("--planner", verify.overrides.planner, "dkp: the trajectory may arrive before the goal time (DKP's earliest arrival)")
      ->transform(dashes_to_underscores)->check(CLI::IsMember({"base_points", "dkp"}));
  return cmd;
}

CLI::App* add_render_command(CLI::App& app, RenderCommandOptions& render) {
  auto* cmd = app.add_subcommand("render", "Draw the pictures for an existing trajectory CSV");
  cmd->add_option("scene", render.scene, "scene file (XML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("trajectory", render.trajectory, "trajectory CSV")->required()->check(CLI::ExistingFile);
  cmd->add_option("--basepoints", render.basepoints, "base-point CSV to overlay")->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", render.out_dir, "output folder (default: out/<scene>)");
  cmd->add_option("--task", render.task, "task index")->check(CLI::NonNegativeNumber);
  add_render_options(*cmd, render.render);
  return cmd;
}

CLI::App* add_batch_command(CLI::App& app, BatchOptions& batch) {
  auto* cmd = app.add_subcommand("batch", "Plan every scene under the folders, one tvplan process per scene");
  cmd->add_option("dirs", batch.dirs, "folders searched recursively for *.xml scenes")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--out", batch.out_dir, "output root: one folder per scene plus batch-summary.{csv,md}");
  cmd->add_option("-j,--jobs", batch.jobs, "scenes planned at once (default 1)")->check(CLI::Range(1, 256));
  cmd->add_option("--plan-args", batch.plan_args, "arguments passed to every `tvplan plan` (quote them)")->allow_extra_args(false);
  return cmd;
}

}  // namespace

int main(int argc, char** argv) {
  // `tvplan scene.xml ...` is short for `tvplan plan scene.xml ...`.
  std::vector<std::string> args(argv, argv + argc);
  if (argc > 1 && argv[1][0] != '-' && !is_subcommand(argv[1])) args.insert(args.begin() + 1, "plan");

  CLI::App app{"tvplan " TVPLAN_VERSION
               " - motion planning for tree robots among obstacles that move on known schedules.\n"
               "Plans a collision-free trajectory within torque limits from a start to a goal time\n"
               "configuration (Glavina-style local search over base points, after the RobS dissertation).\n\n"
               "  tvplan SCENE.xml [-o DIR]        plan (same as `tvplan plan`)\n"
               "Exit status: 0 solved / valid, 1 not solved / violation found, 2 bad input or usage.",
               "tvplan"};
  app.set_version_flag("--version", std::string(TVPLAN_VERSION));
  app.require_subcommand(1);
  app.fallthrough(false);

  PlanCommandOptions plan;
  auto* plan_cmd = add_plan_command(app, plan);
  std::string check_scene;
  auto* check_cmd = app.add_subcommand("check", "Summarise a scene; check each start and goal is within limits and collision-free");
  check_cmd->add_option("scene", check_scene, "scene file (XML)")->required()->check(CLI::ExistingFile);
  RateOptions rate;
  auto* rate_cmd = add_rate_command(app, rate);
  VerifyOptions verify;
  auto* verify_cmd = add_verify_command(app, verify);
  RenderCommandOptions render;
  auto* render_cmd = add_render_command(app, render);
  BatchOptions batch;
  batch.self = argv[0];
  auto* batch_cmd = add_batch_command(app, batch);

  try {
    std::vector<const char*> cargs;
    for (auto& a : args) cargs.push_back(a.c_str());
    app.parse(static_cast<int>(cargs.size()), cargs.data());
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }

  try {
    plan.task_given = plan_cmd->count("--task") > 0;
    verify.trajectory = verify.team_trajectories.empty() ? "" : verify.team_trajectories.front();
    if (!verify.team_trajectories.empty()) verify.team_trajectories.erase(verify.team_trajectories.begin());
    if (*plan_cmd) return run_plan(plan);
    if (*check_cmd) return run_check(check_scene);
    if (*rate_cmd) return run_rate(rate);
    if (*verify_cmd) return verify.team_trajectories.empty() ? run_verify(verify) : run_team_verify(verify);
    if (*render_cmd) return run_render(render);
    if (*batch_cmd) return run_batch(batch);
  } catch (const tvplan::InputError& e) {
    std::cerr << "tvplan: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const Interrupted& e) {
    // The staged outputs were removed while the exception left run_plan / run_render.
    std::cerr << "tvplan: " << e.what() << "; nothing written\n";
    return 128 + e.signal();
  } catch (const std::bad_alloc&) {
    // A last resort: the inputs' own limits should refuse such work before it starts.
    std::cerr << "tvplan: out of memory while " << current_phase() << "; nothing written\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "tvplan: internal error: " << e.what() << "\n";
    return 3;
  }
  return kExitBadInput;
}
