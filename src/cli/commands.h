// tvplan command line: the sub-commands, each a free function taking plain options.
// main.cpp only parses arguments into these structs and dispatches; every command returns
// the process exit status (0 solved/valid, 1 planned-but-not-solved/violation, 2 bad input).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/model.h"
#include "planner/planner.h"

namespace tvplan {
struct StripOptions;  // render/render.h
}

namespace tvplan::cli {

enum ExitStatus { kExitOk = 0, kExitNotSolved = 1, kExitBadInput = 2 };

/// Planner parameters given on the command line; unset ones keep the scene's values.
struct ParameterOverrides {
  std::optional<std::string> trajectory_type; ///< cubic_point_to_point | bang_bang_point_to_point | bang_bang_path
  std::optional<double> precision;            ///< [m]
  std::optional<double> epsilon;
  std::optional<double> zero;
  std::optional<double> step_revolute_deg;    ///< [deg]
  std::optional<double> step_prismatic;       ///< [m]
  std::optional<double> step_time;            ///< [s]
  std::optional<double> time_distance;        ///< [s]
  std::optional<std::string> search;          ///< bottom_up | top_down | best
  std::optional<bool> random_start;
  std::optional<int> max_random;
  std::optional<int> random_set;
  std::optional<double> time_limit;           ///< [s]
  std::optional<unsigned long long> seed;
  // Issue 16: the planner and DKP's mode.
  std::optional<std::string> planner;         ///< base_points | dkp
  std::optional<std::string> dkp_mode;        ///< optimal | greedy | backtracking
};
/// Applies overrides to `p`; throws InputError naming the option for a bad value.
/// Applies the command line's parameters to `p`, holding them to the limits a scene's own
/// parameters are held to (io/limits.h; the least precision from the scene's `extent` [m]).
void apply_overrides(const ParameterOverrides& o, PlannerParameters& p, double extent);

/// Creates an output folder (and its parents); throws InputError naming it if that fails.
void make_output_folder(const std::string& path);

/// Options of the pictures.
struct RenderOptions {
  bool enabled = true;
  int frames = 8;
  int width = 0;   ///< frame strip width [px]; 0 = default
  int height = 0;  ///< [px]; 0 = default
  std::optional<std::vector<double>> camera_eye, camera_target, camera_up; ///< [m]
  std::optional<double> camera_fov_deg;
};

/// The frame strip's options from the command line's (plan.cpp).
StripOptions strip_options(const Scene& scene, const RenderOptions& r);

/// Options of team plans (seed 001): several robots, one task each (team.cpp).
struct TeamCommandOptions {
  std::vector<std::string> priorities;  ///< robot names, highest priority first; empty = `priority` or file order
  std::optional<std::string> rule;      ///< seed001 | revised (default revised)
  std::optional<std::string> search;    ///< fixed | random | constrained-single | randomized | constrained-randomized
  int max_tries = 3;                    ///< Table 1's maxTries
  int max_flips = 3;                    ///< Table 1's maxFlips
  double conflict_distance = 0.2;       ///< δ between bodies [m] for the constraints (section 3.2)
  int improve = 0;                      ///< hill-climbing iterations after a solved order (section 4.4)
  /// --no-space-time-start: TeamOptions::space_time_where_blocked off (members always start from
  /// the static path, and seed 001's A* never refuses one).
  bool space_time_start = true;
  /// A team option was given: the scene must then be a team (bad input otherwise).
  bool requested() const { return !priorities.empty() || rule || search || improve > 0 || !space_time_start; }
};

struct PlanCommandOptions {
  std::string scene;
  std::string out_dir;          ///< "" = ./out/<scene>
  int task = 0;
  bool task_given = false;      ///< --task was given: plan that task alone, even in a team scene
  TeamCommandOptions team;
  double dt = 0.01;             ///< CSV sample spacing [s]
  bool quiet = false;
  bool timings = false;         ///< print the process-time breakdown (PhaseTimes) on stdout
  int threads = 0;              ///< threads rating moves at once; 0 = default_threads()
  int restarts = PlanOptions{}.max_restarts;  ///< PlanOptions::max_restarts; 0: the dissertation's single search
  bool explore = PlanOptions{}.explore_on_stall;  ///< PlanOptions::explore_on_stall
  /// --initial (SolveOptions::initial): none = straight for one task, static-path for a team.
  std::optional<std::string> initial;
  /// --initial-basepoints: a base-point CSV the search starts from (issue 17: a timed path from
  /// elsewhere, e.g. a slower solution retimed); its first and last rows the task's start and goal.
  std::string initial_basepoints;
  ParameterOverrides overrides;
  RenderOptions render;
  /// Issue 17: optimisation once feasible (optimise/optimise.h); override <parameters optimise=…>.
  std::optional<std::string> optimise;
  std::optional<double> optimise_budget;  ///< [s]
  std::optional<double> optimise_cpu_budget;  ///< [s] processor time (issue 17: "within 2x the planning time" on a loaded machine)
  std::optional<double> clearance;        ///< [m]
};
int run_plan(const PlanCommandOptions& o);

/// The team of a scene for `tvplan plan` (tasks, one per robot, in file order), or empty when
/// the scene is planned task by task: one robot, --task given, or a robot with several tasks
/// (then bad input if a team option was given: the second task's file:line).
std::vector<int> team_tasks(const Scene& scene, const PlanCommandOptions& o);
/// Plans the team (team.cpp): per robot <scene>.<robot>.csv and .basepoints.csv, and
/// <scene>.summary.json; 0 only when every robot is solved and the team passes verification.
int run_team_plan(const PlanCommandOptions& o, const Scene& scene, const std::vector<int>& tasks);
/// The bodies of the robots other than task `task`'s, each resting at the start of its first task.
std::vector<Obstacle> other_robots_at_rest(const Scene& scene, int task);

// --- DKP, the second planner (issue 16, seed 002; dkp.cpp) ---
/// `tvplan plan` with the DKP planner: the same CSV, base points (the subtrajectories' ends),
/// summary and pictures, plus <stem>-path.png (a top view) for a planar robot.
int run_dkp_plan(const PlanCommandOptions& o, const Scene& scene);
/// The file-name stem of a run (plan.cpp): the scene's name, ".<task>" when it has several.
std::string plan_output_stem(const Scene& scene, int task);
class StagedOutputs;
/// The pictures of a planning run (plan.cpp); a time limit drops them all and says so in `note`.
std::vector<std::string> write_run_pictures(const Scene& scene, int task, const SampledTrajectory& s,
                                            const BasePointTrajectory* bp, const RenderOptions& r, StagedOutputs& out,
                                            const TerminationCondition& stop, std::string& note);

/// The machine's hardware threads, at least 1 and at most 8 (speculation beyond a few tuples
/// of the move list is mostly wasted work).
int default_threads();

int run_check(const std::string& scene);

struct RateOptions {
  std::string scene;
  std::string basepoints;       ///< "" = the straight start→goal trajectory
  int task = 0;
  ParameterOverrides overrides;
};
int run_rate(const RateOptions& o);

struct VerifyOptions {
  std::string scene;
  std::string trajectory;
  std::vector<std::string> team_trajectories;  ///< further CSVs: verify the team (one per robot, file order)
  int task = 0;
  ParameterOverrides overrides;
};
int run_verify(const VerifyOptions& o);
/// `tvplan verify scene.xml a.csv b.csv …`: the team as one (team.cpp).
int run_team_verify(const VerifyOptions& o);

struct RenderCommandOptions {
  std::string scene;
  std::string trajectory;
  std::string basepoints;       ///< optional base points overlay
  std::string out_dir;
  int task = 0;
  RenderOptions render;
};
int run_render(const RenderCommandOptions& o);

struct BatchOptions {
  std::vector<std::string> dirs;
  std::string out_dir = "out/batch";
  int jobs = 1;
  std::vector<std::string> plan_args; ///< passed through to every `tvplan plan` child
  std::string self;                   ///< path of this executable
};
int run_batch(const BatchOptions& o);

}  // namespace tvplan::cli
