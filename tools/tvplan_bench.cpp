// tvplan_bench — the planner benchmark of the dissertation's chapter 9 (not run by ctest).
//
// For every scene of scenes/thesis (one task each) it plans the task with --seeds seeds and
// reports: solved k/N, the median planning wall time, base points and the time shares of the
// torque rating, the collision rating and the collision tests (Table 9.2's split), next to the
// time the dissertation reported for that task and the ratio between the two.
//
// Then three random-task series like the dissertation's:
//  - 2-dof robot in the rotating cube, Table 9.5 (lines 6918–7078): start and goal
//    configurations "free", start time in [0, 20] s, goal time in [40, 60] s, precision 10 mm
//    and step 10 (the text's parameters for this series, not the scene's best cell).
//  - sliding door, Table 9.14 (lines 7917–7962): start time in [0, 30] s, goal time in
//    [50, 80] s, step 50 (the scene's parameters; the table also has step 20).
//  - DLR 26-joint space robot in the asteroid field, section 9.2.6 (lines 8004–8013): start
//    t = 0, goal t = 60 s, precision and step 20 (mm, degrees). Target (issue 21): ≥ 95 %
//    solved and a median planning time under 10 s.
// Each series reports solved %, solved % of the tasks whose straight trajectory was not
// already free (the table's right-hand column), and mean and median planning time.
//
// A run counts as solved only if the planner says Solved AND verify_trajectory (the independent
// re-check from samples) passes on the trajectory sampled every --dt seconds.
//
// Random tasks are generated deterministically from --task-seed: every configuration dimension
// uniform within its limits, resampled until the configuration is collision-free at its time
// and resting there over δ is rated zero with the exact safety distances (the admissibility
// check the planner itself makes: a configuration that touches a body while resting, or comes
// closer than the rating resolves (schemas/FORMAT.md, Clearance), or whose joints cannot hold
// it, is not "free").
// The uniform numbers come straight from std::mt19937_64 (whose output the standard fixes),
// not from std::uniform_real_distribution (whose algorithm it does not), so the tasks are the
// same with every standard library.
//
// Then two random-task series on new arms (issue 19 item 8) in the cells of --cells: a 7-joint
// Franka Emika Panda beside a conveyor (panda_cell.xml) and a 6-joint UR5e with a parallel
// gripper under a swinging hook (ur5e_gripper_cell.xml), with the robots' published limits.
// Their tasks are picked by the rule of cell_series.h: start and goal accepted by the
// criterion of `tvplan check` (check_configuration), a goal time from the speed and
// acceleration limits. Each is planned with the scene's parameters, --cell-time-limit per task,
// and verified at --cell-dt; the series reports solved %, the refusals after check (split into
// those with a pair within the precision p and the others), the runs the planner called solved
// that verification rejected, and mean and median planning time. Target: >= 95 % solved.
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cell_series.h"
#include "check/check.h"
#include "collision/collision.h"
#include "io/io.h"
#include "kinematics/kinematics.h"
#include "planner/planner.h"
#include "planner/solve.h"
#include "rating/rating.h"
#include "stats.h"
#include "trajectory/trajectory.h"
#include "verify/verify.h"

namespace fs = std::filesystem;
using namespace tvplan;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

// ---------------------------------------------------------------------------------------------
// What the dissertation reported (500 MHz Pentium III). For each scene the figure we compare
// against and where it comes from. Where shared/GUIDE.md gives one figure for the task it is
// used; where the dissertation gives a range over parameter cells, the cell with the scene's
// own parameters (trajectory type, search, precision, step) is used.

struct SceneReference {
  const char* scene;
  double seconds;  ///< [s]
  const char* source;
};

const SceneReference kSceneReferences[] = {
    {"industrial-loading", 1.75, "9.2.2 text: bang-bang, p 5, step 10, bottom-up (Table 9.6/9.8 cell 1.74-1.75)"},
    {"industrial-unloading", 1.86, "9.2.2 text: unloading 'computation time was 1.86 seconds'"},
    {"puma-simple", 1.80, "9.2.3: mean over all cells, bottom-up (Table 9.9; the p 10/step 10 bang-bang cell is 2.38)"},
    {"puma-star", 5.70, "9.2.3: mean over all cells, bottom-up (Table 9.10; the p 10/step 10 bang-bang cell is 3.47)"},
    {"puma-detour", 23.27, "Table 9.11: bang-bang, bottom-up, p 10, step 20 (range 2-115)"},
    {"puma-bottleneck", 109.88, "Table 9.12: bang-bang, bottom-up, p 5, step 10 (range 25-482)"},
    {"puma-trap", 38.57, "Table 9.13: bang-bang, bottom-up, p 10, step 20, 10 random moves (range 8.6-5150)"},
    {"rotating-cube", 1.67, "Table 9.3: bang-bang path, bottom-up, p 20, step 20 (its best cell; range 1.67-151)"},
    {"rx90-heavy-hand", 3.0, "9.2.4: mean over the 25 cells, bang-bang"},
    {"sliding-door", 20.0, "9.2.5: 'about 20 s', p 10, step 50, epsilon 1e-8"},
    {"dlr-asteroids", 1800.0, "9.2.6: the one task took '30 min'"},
};

const SceneReference* find_reference(const std::string& scene) {
  for (const auto& r : kSceneReferences)
    if (scene == r.scene) return &r;
  return nullptr;
}

/// One random-task series and what the dissertation reported for it.
struct SeriesSpec {
  std::string name;        ///< e.g. "rotating-cube-random"
  std::string scene_file;  ///< stem of the scene in --scenes
  double t_start_lo, t_start_hi;  ///< [s]
  double t_goal_lo, t_goal_hi;    ///< [s]
  double precision;        ///< [m], ≤ 0: the scene's
  double step_revolute;    ///< [rad], ≤ 0: the scene's
  double thesis_solved;    ///< [%] of all tasks
  double thesis_solved_nontrivial;  ///< [%] of the tasks whose straight trajectory was not free
  double thesis_mean;      ///< [s] mean planning time over all tasks
  std::string source;
  double step_prismatic = -1;  ///< [m], ≤ 0: the scene's
  double target_solved = -1;   ///< [%] the target, ≤ 0: the thesis's solved %
  double target_median = -1;   ///< [s] the target on the median planning time, ≤ 0: none
};

std::vector<SeriesSpec> series_specs() {
  // Table 9.5: six blocks = {bottom-up, top-down, best} × {polynomial p2p, bang-bang path}
  // (read from the text after the table: bang-bang solves more, p2p is faster, bottom-up is
  // best). Our scene is bang-bang path, bottom-up: the second block, 93 % of all / 90 % of
  // the non-trivial tasks, mean 4.07 s over all tasks.
  // Table 9.14, step 50: 1000 tasks, 89 % / 89 % solved, mean 31.71 s over all tasks.
  return {
      {"rotating-cube-random", "rotating-cube", 0, 20, 40, 60, 0.010, 10 * kDeg, 93, 90, 4.07,
       "Table 9.5: bang-bang path, bottom-up, p 10, step 10, 100 tasks"},
      {"sliding-door-random", "sliding-door", 0, 30, 50, 80, -1, -1, 89, 89, 31.71,
       "Table 9.14: step 50, 1000 tasks"},
      // 9.2.6 (lines 8004–8013): 100 random tasks in the asteroid field, start t = 0, goal t =
      // 60 s, "epsilon 0.001, step size and precision 20" (mm and degrees, the scene's units);
      // none had a free straight trajectory; 63 % solved, mean 5.3 min. Issue 21's target:
      // ≥ 95 % solved with a median under 10 s.
      {"dlr-asteroids-random", "dlr-asteroids", 0, 0, 60, 60, 0.020, 20 * kDeg, 63, 63, 318,
       "9.2.6: p 20, step 20, epsilon 0.001, 100 tasks", 0.020, 95, 10},
  };
}

// ---------------------------------------------------------------------------------------------
// Machine and clocks.

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      auto colon = line.find(':');
      if (colon != std::string::npos) {
        std::string s = line.substr(colon + 1);
        s.erase(0, s.find_first_not_of(" \t"));
        return s;
      }
    }
  }
  return "unknown CPU";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if (!(in >> a >> b >> c)) return "?";
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << a << " " << b << " " << c;
  return s.str();
}

std::string utc_now() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}


// ---------------------------------------------------------------------------------------------
// One planning run.

struct RunOutcome {
  PlanStatus status = PlanStatus::NotSolved;
  std::string message;        ///< planner message (invalid start/goal)
  bool verify_ran = false;    ///< a trajectory was returned and re-checked
  bool verified = false;      ///< verify_trajectory passed
  std::string violations;     ///< kinds of violations found by verification
  std::string violation_messages;  ///< their sentences (what, where, by how much)
  bool solved = false;        ///< Solved and verified
  bool trivial = false;       ///< the straight start→goal trajectory was already a solution
  BasePointTrajectory returned;  ///< the planner's base points (for --dump-dir)
  double wall = 0;            ///< [s] planning wall time (PlanStatistics::wall_seconds)
  double cpu = 0;             ///< [s] planning thread CPU time
  double verify_wall = 0;     ///< [s] sampling, efforts and the re-check (Solution::verify_seconds)
  double setup_wall = 0;      ///< [s] solve() outside the search and the re-check (raters, collision worlds)
  double write_wall = 0;      ///< [s] the trajectory and base-point CSV text, written into memory
  int base_points = 0;
  double share_torque = 0, share_collision = 0, share_tests = 0;  ///< of the planning wall time
  double worst_collision = 0, worst_torque = 0;  ///< largest section ratings of the result
  int worst_section = -1;
  double worst_t0 = 0, worst_t1 = 0;  ///< [s] time span of the worst section
  long long moves = 0, adds = 0, iterations = 0;
  bool budget_spent = false;     ///< PlanStatistics::iteration_budget_spent: stopped by PlanOptions::max_iterations
  long long move_attempts = 0;   ///< moved trajectories generated and rated
  long long explorations = 0, explorations_found = 0;  ///< PlanStatistics: space-time trees grown, and reaching the goal
  long long explorations_proposed = 0;  ///< PlanStatistics: trees that proposed base points instead
  long long sections_rated = 0;  ///< SectionRater::rate_section calls
  long long collision_tests = 0; ///< RatingStatistics::collision_tests
  bool exact_safety_needed = false;
  std::string infeasible;        ///< Solution::doomed's message: proven to have no solution (verify/doomed.h); "" if not
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// [s] to write a solution's trajectory and base-point CSV text as `tvplan plan` does, into
/// memory (the disk's share is left out: it depends on the file system, not on tvplan).
double csv_write_seconds(const RobotModel& robot, const Solution& solution) {
  if (solution.samples.t.empty()) return 0;
  const auto t0 = std::chrono::steady_clock::now();
  std::ostringstream csv, base_points;
  write_trajectory_csv(csv, robot, solution.samples);
  write_basepoints_csv(base_points, robot, solution.plan.base_points);
  return seconds_since(t0);
}

RunOutcome run_once(const Scene& scene, int task, const PlannerParameters& parameters, PlanOptions options,
                    int threads, double dt, InitialTrajectory initial) {
  RunOutcome o;
  SolveOptions solve_options;
  solve_options.initial = initial;
  solve_options.parameters = parameters;
  solve_options.search = std::move(options);
  solve_options.threads = threads;
  solve_options.sample_dt = dt;
  const auto t0 = std::chrono::steady_clock::now();
  const Solution solution = solve(PlanningProblem{&scene, task, {}}, solve_options);
  const double solve_wall = seconds_since(t0);
  const PlanResult& r = solution.plan;
  if (initial == InitialTrajectory::SpaceTimePath)
    std::cerr << "tvplan_bench: space-time warm start: " << solution.space_time_path.base_points << " base points, "
              << solution.space_time_path.steps << " steps of " << solution.space_time_path.time_step << " s, "
              << solution.space_time_path.waits << " waits, " << solution.space_time_path.expansions << " expansions\n";
  o.cpu = solution.plan_cpu_seconds;
  o.setup_wall = std::max(0.0, solve_wall - r.statistics.wall_seconds - solution.verify_seconds);
  o.write_wall = csv_write_seconds(scene.robots[static_cast<size_t>(scene.tasks[static_cast<size_t>(task)].robot)], solution);
  o.status = r.status;
  o.message = r.message;
  if (solution.doomed.proof.proven) o.infeasible = solution.doomed.message;
  o.wall = r.statistics.wall_seconds;
  o.base_points = static_cast<int>(r.base_points.points.size());
  o.returned = r.base_points;
  o.moves = r.statistics.moves;
  o.adds = r.statistics.adds;
  o.iterations = r.statistics.iterations;
  o.budget_spent = r.statistics.iteration_budget_spent;
  o.move_attempts = r.statistics.move_attempts;
  o.explorations = r.statistics.explorations;
  o.explorations_found = r.statistics.explorations_found;
  o.explorations_proposed = r.statistics.explorations_proposed;
  o.sections_rated = r.statistics.sections_rated;
  o.exact_safety_needed = r.exact_safety_needed;
  o.trivial = r.status == PlanStatus::Solved && r.statistics.moves == 0 && o.base_points == 2;
  const RatingStatistics& rs = solution.rating;
  o.collision_tests = rs.collision_tests;
  if (o.wall > 0) {  // of the time of all planning threads together
    const double thread_seconds = o.wall * threads;
    o.share_torque = rs.torque_rating_seconds / thread_seconds;
    o.share_collision = rs.collision_rating_seconds / thread_seconds;
    o.share_tests = rs.collision_test_seconds / thread_seconds;
  }
  double worst = -1;
  for (size_t i = 0; i < r.section_ratings.size(); ++i) {
    const SectionRating& s = r.section_ratings[i];
    o.worst_collision = std::max(o.worst_collision, s.collision);
    o.worst_torque = std::max(o.worst_torque, s.torque);
    const double v = i < r.section_values.size() ? r.section_values[i] : s.collision + s.torque;
    if (v > worst && (s.collision > 0 || s.torque > 0 || s.limits > 0)) {
      worst = v;
      o.worst_section = static_cast<int>(i);
      o.worst_t0 = r.base_points.points[i].t;
      o.worst_t1 = r.base_points.points[i + 1].t;
    }
  }
  if (!solution.verified) return o;

  // The independent re-check, from samples alone, as `tvplan plan` does it (solve()).
  const VerifyResult& check = solution.verification;
  o.verify_wall = solution.verify_seconds;
  o.verify_ran = true;
  o.verified = check.ok;
  for (const auto& v : check.violations) {
    if (!o.violations.empty()) o.violations += ", ";
    std::ostringstream s;
    s << to_string(v.kind) << " at t=" << std::setprecision(3) << v.t << " s";
    o.violations += s.str();
    if (!o.violation_messages.empty()) o.violation_messages += " ";
    o.violation_messages += v.message;
  }
  o.solved = solution.solved();
  return o;
}

std::string outcome_word(const RunOutcome& o) {
  if (o.solved) return o.trivial ? "solved (straight trajectory)" : "solved";
  if (o.status == PlanStatus::Solved) return "verification failed";
  return to_string(o.status);
}

std::string fmt(double x, int digits = 2) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

/// A rating in a short readable form (ratings span many orders of magnitude).
std::string fmt_rating(double x) {
  std::ostringstream s;
  s << std::setprecision(3) << x;
  return s.str();
}

/// What ended an unsolved run (issue 21 item 5): the deterministic round budget, the wall-clock
/// cap, or the search itself (moves, restarts and explorations spent: the same on any machine).
enum class StopCause { Solved, SearchGaveUp, IterationBudget, WallClockCap, VerificationFailed, Refused };
StopCause stop_cause(const RunOutcome& o) {
  if (o.solved) return StopCause::Solved;
  switch (o.status) {
    case PlanStatus::TimeLimit: return StopCause::WallClockCap;
    case PlanStatus::NotSolved: return o.budget_spent ? StopCause::IterationBudget : StopCause::SearchGaveUp;
    case PlanStatus::Solved: return StopCause::VerificationFailed;
    case PlanStatus::InvalidStart:
    case PlanStatus::InvalidGoal: return StopCause::Refused;
  }
  return StopCause::Refused;
}
const char* stop_cause_text(StopCause c) {
  switch (c) {
    case StopCause::Solved: return "solved";
    case StopCause::SearchGaveUp: return "the search gave up";
    case StopCause::IterationBudget: return "the round budget";
    case StopCause::WallClockCap: return "the wall-clock cap";
    case StopCause::VerificationFailed: return "the verification";
    case StopCause::Refused: return "the refusal of its start or goal";
  }
  return "?";
}

std::string progress_line(const RunOutcome& o) {
  std::ostringstream s;
  s << outcome_word(o) << ", " << fmt(o.wall) << " s wall (" << fmt(o.cpu) << " s CPU), " << o.base_points
    << " base points, " << o.moves << " moves, " << o.iterations << " rounds";
  if (!o.solved) s << ", stopped by " << stop_cause_text(stop_cause(o));
  if (o.explorations > 0)
    s << ", " << o.explorations << " explorations (" << o.explorations_found << " reaching the goal, "
      << o.explorations_proposed << " proposing)";
  if (!o.solved)
    s << " (" << o.move_attempts << " attempts, " << o.sections_rated << " sections rated, " << o.collision_tests
      << " collision tests)";
  if (!o.solved) {
    s << "; worst ratings collision " << fmt_rating(o.worst_collision) << " torque " << fmt_rating(o.worst_torque);
    if (o.worst_section >= 0)
      s << " (worst section " << o.worst_section << ", t " << fmt(o.worst_t0) << "-" << fmt(o.worst_t1) << " s)";
    if (!o.message.empty()) s << "; " << o.message;
    if (!o.infeasible.empty()) s << "; proven infeasible: " << o.infeasible;
  }
  if (o.verify_ran)
    s << "; verify " << (o.verified ? "ok" : "FAILED: " + o.violations) << " (" << fmt(o.verify_wall) << " s)";
  if (o.exact_safety_needed) s << "; exact safety distances needed";
  return s.str();
}

using bench::mean;
using bench::median;

/// "×12.3 faster" (thesis/ours ≥ 1) or "×2.1 slower" (ours/thesis > 1).
std::string ratio_text(double thesis, double ours) {
  if (!(ours > 0) || !std::isfinite(ours)) return "-";
  const double r = thesis / ours;
  return r >= 1 ? "×" + fmt(r, r >= 100 ? 0 : 1) + " faster" : "×" + fmt(1 / r, 1) + " slower";
}

// ---------------------------------------------------------------------------------------------
// Scene rows.

struct SceneRow {
  std::string scene;
  std::string error;  ///< the scene could not be loaded or planned (bad input)
  std::vector<RunOutcome> runs;
  const SceneReference* reference = nullptr;
  double read_wall = 0;  ///< [s] load_scene (parsing, meshes, σ checks), once per scene
};

struct SeriesRow {
  SeriesSpec spec;
  std::string error;
  std::vector<Task> tasks;
  std::vector<RunOutcome> runs;
  std::vector<int> task_numbers;   ///< per run: its task's 1-based number in `tasks` (--series-tasks plans some)
  long long rejected_samples = 0;  ///< configurations resampled because they were not free
};

// ---------------------------------------------------------------------------------------------
// Random tasks.

using bench::uniform;

/// Generates admissible random time configurations for the robot of task 0 of `scene`.
class TaskGenerator {
 public:
  TaskGenerator(const Scene& scene, std::uint64_t seed)
      : scene_(scene),
        robot_(scene.robots[static_cast<size_t>(scene.tasks.at(0).robot)]),
        world_(make_collision_world(scene, scene.tasks[0].robot)),
        data_(make_collision_data(world_)),
        kin_(make_kinematics_data(robot_)),
        rater_(make_section_rater(scene, 0, scene.parameters)),
        rng_(seed) {}

  /// A configuration uniform within the limits that is free at time t: no collision at t, and
  /// resting there over δ (towards the inside of the task: [t, t+δ] for a start, [t−δ, t] for a
  /// goal) is rated zero, the planner's own admissibility test (planner.cpp, rest_violates).
  Eigen::VectorXd free_configuration(double t, bool is_start) {
    const int n = robot_.num_dofs();
    for (;;) {
      Eigen::VectorXd q(n);
      for (int j = 0; j < n; ++j) {
        const Dof& d = robot_.dofs[static_cast<size_t>(j)];
        // Every scene the series use has finite limits; an unbounded dimension would have no
        // uniform distribution, so it falls back to one turn.
        const double lo = std::isfinite(d.lower) ? d.lower : -kPi, hi = std::isfinite(d.upper) ? d.upper : kPi;
        q[j] = uniform(rng_, lo, hi);
      }
      if (admissible(q, t, is_start)) return q;
      ++rejected_;
    }
  }

  Task random_task(double ts_lo, double ts_hi, double tg_lo, double tg_hi, int index) {
    Task task = scene_.tasks[0];
    task.name = "random-" + std::to_string(index);
    task.t_start = uniform(rng_, ts_lo, ts_hi);
    task.t_goal = uniform(rng_, tg_lo, tg_hi);
    task.q_start = free_configuration(task.t_start, true);
    task.q_goal = free_configuration(task.t_goal, false);
    return task;
  }

  long long rejected() const { return rejected_; }

 private:
  bool admissible(const Eigen::VectorXd& q, double t, bool is_start) {
    if (!within_limits(robot_, q)) return false;
    forward_kinematics(robot_, q, kin_);
    place_bodies(world_, data_, kin_.X_WL, t);
    if (in_collision(world_, data_)) return false;
    const double delta = scene_.parameters.time_distance;
    BasePointTrajectory rest;
    rest.points = {BasePoint{q, is_start ? t : t - delta}, BasePoint{q, is_start ? t + delta : t}};
    auto trajectory = make_trajectory(scene_.parameters.trajectory_type, rest, robot_.dofs);
    // Exact safety distances, as the planner rates a rest (rest_violates) and `check` tests it.
    SectionRating r = rater_->rate_section(*trajectory, 0, SafetyDistances::Exact);
    return r.collision == 0 && r.torque == 0 && r.limits == 0;
  }

  const Scene& scene_;
  const RobotModel& robot_;
  CollisionWorld world_;
  CollisionData data_;
  KinematicsData kin_;
  std::unique_ptr<SectionRater> rater_;
  std::mt19937_64 rng_;
  long long rejected_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Random-task series on new arms (issue 19 item 8).

/// One cell series: a scene of --cells and the rule its tasks are picked by.
struct CellSeriesSpec {
  std::string name;        ///< e.g. "panda-cell-random"
  std::string scene_file;  ///< stem of the scene in --cells
  bench::CellTaskRule rule;
  double target_solved = 95;  ///< [%] issue 19 item 8
};

std::vector<CellSeriesSpec> cell_series_specs() {
  // Start times over two of the conveyor's part intervals (4 s) and two of the hook's periods
  // (5 s); every motion at a quarter of the speed and acceleration limits.
  const bench::CellTaskRule rule{0, 10, 0.25, 1};
  return {{"panda-cell-random", "panda_cell", rule}, {"ur5e-gripper-cell-random", "ur5e_gripper_cell", rule}};
}

struct CellSeriesRow {
  CellSeriesSpec spec;
  std::string error;
  std::vector<Task> tasks;
  std::vector<RunOutcome> runs;
  long long rejected_samples = 0;  ///< configurations `check` refused while picking the tasks
  int refused_within_p = 0;   ///< refused by plan although check accepted: a pair within p there
  int refused_other = 0;      ///< refused by plan for another reason (torque, limits over δ)
  int solved_unverified = 0;  ///< the planner said Solved, verification at --cell-dt did not agree
};

/// Whether the refused end of `task` (start for InvalidStart) has a pair within the precision p
/// by check_configuration: the refusals issue 19 item 2 is about.
bool refused_within_p(const Scene& scene, const Task& task, PlanStatus status) {
  const bool start = status == PlanStatus::InvalidStart;
  const CollisionWorld world = make_collision_world(scene, task.robot);
  CollisionData data = make_collision_data(world);
  const ConfigurationCheck c = check_configuration(scene, task.robot, world, data, start ? task.q_start : task.q_goal,
                                                   start ? task.t_start : task.t_goal, scene.parameters.precision);
  return !c.within_precision.empty();
}

// ---------------------------------------------------------------------------------------------
// Output.

constexpr long long kSeriesRounds = 200;

struct Options {
  /// Where each search starts (SolveOptions::initial; --initial): the straight line by default.
  InitialTrajectory initial = InitialTrajectory::Straight;
  int seeds = 5;
  int random = 100;
  std::vector<int> series_tasks;  ///< plan only these tasks (1-based) of each random series; empty: all
  double time_limit = 120;
  double dt = 0.01;
  std::string scenes_dir;
  std::string cells_dir;         ///< the cells of the new-arm series (scenes/examples)
  double cell_time_limit = 10;   ///< [s] per task of a cell series
  double cell_dt = 1e-3;         ///< [s] sampling of a cell series' verification
  std::vector<std::string> only;
  std::string markdown;
  int series_seeds = 1;  ///< --series-seeds: planner seeds tried per series task until one solves it
  std::string dump_dir;  ///< --dump-dir: each series run's base points, to re-rate or verify a task alone
  std::uint64_t task_seed = 20021;
  bool series_scene_parameters = false;
  std::vector<std::string> without;  ///< planner extensions switched off (ablation)
  int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
  /// Rounds per random-series task (PlanOptions::max_iterations; issue 21 item 5): the budget
  /// that decides a series' outcome on any machine and load; --time-limit is then a safety cap.
  /// The default is four times the most rounds any task of the rotating-cube and sliding-door
  /// series took, solved or given up (51, bench/RESULTS.md): it reproduces their results.
  long long series_rounds = kSeriesRounds;
  PlanOptions plan_options;
};

/// The planner's extensions beyond the dissertation (PlanOptions), by the names --without takes.
const std::vector<std::string>& extension_names() {
  static const std::vector<std::string> names = {"step-escalation", "reduce-epsilon", "bounded-ratings",
                                                 "precedent", "add-at-worst-instant", "switch-order",
                                                 "restart", "more-restarts", "explore", "rejection-instants", "step-memory",
                                                 "share-sections"};
  return names;
}
void switch_off(PlanOptions& o, const std::string& name) {
  if (name == "step-escalation") o.step_escalations = 0;
  if (name == "reduce-epsilon") o.reduce_epsilon = false;
  if (name == "bounded-ratings") o.bounded_ratings = false;
  if (name == "precedent") o.take_from_precedent = false;
  if (name == "add-at-worst-instant") o.add_at_worst_instant = false;
  if (name == "switch-order") o.switch_order_on_stall = false;
  if (name == "restart") o.restart_other_order = false;
  if (name == "more-restarts") o.max_restarts = 1;  // the one restart in the other order only
  if (name == "explore") o.explore_on_stall = false;
  if (name == "rejection-instants") o.probe_rejection_instants = false;
  if (name == "step-memory") o.step_memory = false;
  if (name == "share-sections") o.share_sections = false;
}

bool selected(const Options& o, const std::string& name) {
  return o.only.empty() || std::find(o.only.begin(), o.only.end(), name) != o.only.end();
}

/// Picks opt.random tasks by the series' rule and plans each with the scene's parameters.
CellSeriesRow run_cell_series(const Options& opt, const CellSeriesSpec& spec, std::uint64_t stream) {
  CellSeriesRow row;
  row.spec = spec;
  try {
    Scene scene = load_scene((fs::path(opt.cells_dir) / (spec.scene_file + ".xml")).string());
    scene.parameters.time_limit = opt.cell_time_limit;
    validate_parameters(scene.parameters);
    bench::CheckedTaskGenerator gen(scene, opt.task_seed + 1000003ULL * stream, spec.rule);
    for (int i = 0; i < opt.random; ++i) row.tasks.push_back(gen.random_task(i));
    row.rejected_samples = gen.rejected();
    for (int i = 0; i < opt.random; ++i) {
      Scene task_scene = scene;
      task_scene.tasks = {row.tasks[static_cast<size_t>(i)]};
      RunOutcome o = run_once(task_scene, 0, task_scene.parameters, opt.plan_options, opt.threads, opt.cell_dt, opt.initial);
      if (o.status == PlanStatus::InvalidStart || o.status == PlanStatus::InvalidGoal)
        (refused_within_p(task_scene, task_scene.tasks[0], o.status) ? row.refused_within_p : row.refused_other)++;
      if (o.status == PlanStatus::Solved && !o.solved) ++row.solved_unverified;
      std::cerr << "[" << spec.name << " " << (i + 1) << "/" << opt.random << " t " << fmt(task_scene.tasks[0].t_start, 1)
                << " -> " << fmt(task_scene.tasks[0].t_goal, 1) << " s] " << progress_line(o) << std::endl;
      row.runs.push_back(std::move(o));
    }
  } catch (const InputError& e) {
    row.error = e.what();
    std::cerr << "[" << spec.name << "] bad input: " << e.what() << std::endl;
  }
  return row;
}

/// "3 time limit, 1 not solved": the runs not solved, by outcome.
std::string unsolved_causes(const std::vector<RunOutcome>& runs) {
  std::map<std::string, int> by_word;
  for (const RunOutcome& r : runs)
    if (!r.solved) ++by_word[outcome_word(r)];
  std::string s;
  for (const auto& [word, n] : by_word) s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + word;
  return s.empty() ? "-" : s;
}

struct Report {
  std::string machine;
  std::string command;
  std::vector<SceneRow> scenes;
  std::vector<SeriesRow> series;
  std::vector<CellSeriesRow> cells;
  bool all_targets_met = true;
};

constexpr double kTargetSpeedup = 30;  ///< the issue's target: at most 1/30 of the thesis's time

/// The table of the cell series (issue 19 item 8) and their runs not solved.
void write_cell_report(std::ostream& out, Report& rep, const Options& opt) {
  if (rep.cells.empty()) return;
  out << "\n| cell series | tasks | solved | refused after check (within p / other) | solved by the planner, rejected "
         "by verify | not solved, by outcome | mean wall [s] | median wall [s] | target |\n";
  out << "|---|---|---|---|---|---|---|---|---|\n";
  for (const CellSeriesRow& row : rep.cells) {
    if (!row.error.empty()) {
      out << "| " << row.spec.name << " | bad input | - | - | - | - | - | - | missed |\n";
      rep.all_targets_met = false;
      continue;
    }
    int solved = 0;
    std::vector<double> walls;
    for (const RunOutcome& r : row.runs) {
      solved += r.solved ? 1 : 0;
      walls.push_back(r.wall);
    }
    const double n = static_cast<double>(row.runs.size());
    const double pct = n > 0 ? 100.0 * solved / n : 0;
    const int refused = row.refused_within_p + row.refused_other;
    const bool met = n > 0 && pct >= row.spec.target_solved && refused == 0 && row.solved_unverified == 0;
    rep.all_targets_met = rep.all_targets_met && met;
    out << "| " << row.spec.name << " | " << row.runs.size() << " | " << fmt(pct, 0) << " % | " << refused << " ("
        << row.refused_within_p << " / " << row.refused_other << ") | " << row.solved_unverified << " | "
        << unsolved_causes(row.runs) << " | " << fmt(mean(walls), 3) << " | " << fmt(median(walls), 3) << " | "
        << (met ? "met" : "missed") << " |\n";
  }
  out << "\nCell series: tasks picked by tools/cell_series.h (start and goal accepted by `tvplan check`'s "
         "criterion, check_configuration; goal time from the limits), planned with the scene's parameters, "
      << fmt(opt.cell_time_limit, 0) << " s per task, verified every " << opt.cell_dt
      << " s. Target: >= 95 % solved, no refusal after check, no trajectory the planner calls solved rejected by "
         "verify.\n\n";
  for (const CellSeriesRow& row : rep.cells) {
    const bench::CellTaskRule& r = row.spec.rule;
    out << "- " << row.spec.name << ": scenes/examples/" << row.spec.scene_file << ".xml; start t in ["
        << fmt(r.t_start_lo, 0) << ", " << fmt(r.t_start_hi, 0) << "] s, goal time from " << fmt(100 * r.speed_fraction, 0)
        << " % of the speed and acceleration limits (at least " << fmt(r.min_duration, 0) << " s); "
        << row.rejected_samples << " random configurations refused by check while picking\n";
  }
  bool header = false;
  for (const CellSeriesRow& row : rep.cells)
    for (size_t i = 0; i < row.runs.size(); ++i) {
      if (row.runs[i].solved) continue;
      if (!header) out << "\nCell-series runs not solved:\n\n";
      header = true;
      const Task& t = row.tasks[i];
      out << "- " << row.spec.name << " " << (i + 1) << "/" << row.runs.size() << " (t " << fmt(t.t_start, 1) << " -> "
          << fmt(t.t_goal, 1) << " s): " << progress_line(row.runs[i]) << "\n";
      if (!row.runs[i].violation_messages.empty())
        out << "  - verification of the returned trajectory: " << row.runs[i].violation_messages << "\n";
    }
}

/// Where a scene's process time goes (issue 21 item 5): medians over its runs of each phase of
/// `tvplan plan --no-render` (summary.json's timings_s), the scene read once.
void write_phase_table(std::ostream& out, const Report& rep) {
  out << "\nProcess-time breakdown, wall [s] (medians over the runs; read once per scene; write = the CSV text "
         "into memory; no pictures):\n\n| scene | read | setup | plan | verify | write | sum |\n|---|---|---|---|---|---|---|\n";
  for (const SceneRow& row : rep.scenes) {
    if (!row.error.empty() || row.runs.empty()) continue;
    std::vector<double> setup, plan, verify, write;
    for (const RunOutcome& r : row.runs) {
      setup.push_back(r.setup_wall);
      plan.push_back(r.wall);
      verify.push_back(r.verify_wall);
      write.push_back(r.write_wall);
    }
    const double sum = row.read_wall + median(setup) + median(plan) + median(verify) + median(write);
    out << "| " << row.scene << " | " << fmt(row.read_wall, 4) << " | " << fmt(median(setup), 4) << " | "
        << fmt(median(plan), 4) << " | " << fmt(median(verify), 4) << " | " << fmt(median(write), 4) << " | "
        << fmt(sum, 4) << " |\n";
  }
}

/// Which limit stopped a series' unsolved tasks, and the rounds its solved ones took (the
/// round budget must stay above them for the series to mean the same on any machine).
void write_stop_causes(std::ostream& out, const SeriesRow& row, const Options& opt) {
  int by_search = 0, by_budget = 0, by_wall = 0, by_verify = 0, refused = 0;
  std::vector<double> rounds;
  for (const RunOutcome& r : row.runs) {
    switch (stop_cause(r)) {
      case StopCause::Solved: rounds.push_back(static_cast<double>(r.iterations)); break;
      case StopCause::SearchGaveUp: ++by_search; break;
      case StopCause::IterationBudget: ++by_budget; break;
      case StopCause::WallClockCap: ++by_wall; break;
      case StopCause::VerificationFailed: ++by_verify; break;
      case StopCause::Refused: ++refused; break;
    }
  }
  const double most = rounds.empty() ? 0 : *std::max_element(rounds.begin(), rounds.end());
  out << "  - budget " << (opt.series_rounds > 0 ? std::to_string(opt.series_rounds) + " rounds" : std::string("none"))
      << " per task, wall-clock cap " << fmt(opt.time_limit, 0) << " s; solved tasks took median "
      << fmt(rounds.empty() ? 0 : median(rounds), 0) << ", most " << fmt(most, 0) << " rounds; unsolved: "
      << by_search << " the search gave up, " << by_budget << " the round budget, " << by_wall
      << " the wall-clock cap, " << by_verify << " failed verification, " << refused << " refused (invalid start or goal)\n";
}

/// Issue 21 item 1: solved, not solved, and proven infeasible (a doomed start or goal,
/// verify/doomed.h), and the share of the tasks not proven infeasible that were solved.
void write_feasibility(std::ostream& out, const SeriesRow& row) {
  int solved = 0, infeasible = 0;
  std::string which;
  for (size_t i = 0; i < row.runs.size(); ++i) {
    solved += row.runs[i].solved ? 1 : 0;
    if (row.runs[i].infeasible.empty()) continue;
    ++infeasible;
    which += (which.empty() ? "" : ", ") + std::to_string(row.task_numbers[i]);
  }
  const int open = static_cast<int>(row.runs.size()) - infeasible;
  out << "  - " << solved << " solved, " << open - solved << " not solved, " << infeasible << " proven infeasible"
      << (which.empty() ? "" : " (tasks " + which + ")") << "; solved " << fmt(open > 0 ? 100.0 * solved / open : 0, 1)
      << " % of the " << open << " not proven infeasible\n";
}

void write_report(std::ostream& out, Report& rep, const Options& opt) {
  out << "Machine: " << rep.machine << "\n\n";
  out << "Command: `" << rep.command << "`\n\n";
  out << "Each scene's task planned with seeds 1.." << opt.seeds << " (PlannerParameters::seed), time limit "
      << fmt(opt.time_limit, 0) << " s per run. A run is solved only if the planner returns Solved and "
      << "verify_trajectory passes on the trajectory sampled every " << opt.dt << " s. Times are planning wall "
      << "time (PlanStatistics::wall_seconds; CPU time of all " << opt.threads << " planning threads in brackets), median over all runs "
      << "of the scene, solved or not. Base points: of the median run. Shares: mean over the runs, of the "
      << "planning threads' time (wall × threads; collision tests are part of the collision rating). Ratio = thesis time / our "
      << "median wall time; target ≥ ×" << fmt(kTargetSpeedup, 0) << " faster and every run solved.\n\n";

  if (!rep.scenes.empty()) {
    out << "| scene | solved | median wall [s] (CPU) | base points | shares torque / collision / tests | thesis [s] "
           "| ratio thesis/ours (wall) | ratio thesis/ours (CPU) | target ×" << fmt(kTargetSpeedup, 0) << " (wall; CPU) |\n";
    out << "|---|---|---|---|---|---|---|---|---|\n";
    for (SceneRow& row : rep.scenes) {
      if (!row.error.empty()) {
        out << "| " << row.scene << " | bad input | - | - | - | - | - | - | missed |\n";
        rep.all_targets_met = false;
        continue;
      }
      int solved = 0;
      std::vector<double> walls, cpus;
      double st = 0, sc = 0, sx = 0;
      for (const auto& r : row.runs) {
        solved += r.solved ? 1 : 0;
        walls.push_back(r.wall);
        cpus.push_back(r.cpu);
        st += r.share_torque;
        sc += r.share_collision;
        sx += r.share_tests;
      }
      const double n = static_cast<double>(row.runs.size());
      const double med = median(walls);
      // Base points of the run whose wall time is closest to the median.
      size_t mi = 0;
      for (size_t i = 0; i < row.runs.size(); ++i)
        if (std::abs(row.runs[i].wall - med) < std::abs(row.runs[mi].wall - med)) mi = i;
      const bool all_solved = solved == static_cast<int>(row.runs.size());
      const double med_cpu = median(cpus);
      std::string thesis = "-", ratio = "-", ratio_cpu = "-";
      bool fast = false, fast_cpu = false;
      if (row.reference) {
        thesis = fmt(row.reference->seconds);
        ratio = ratio_text(row.reference->seconds, med);
        ratio_cpu = ratio_text(row.reference->seconds, med_cpu);
        fast = med > 0 && row.reference->seconds / med >= kTargetSpeedup;
        fast_cpu = med_cpu > 0 && row.reference->seconds / med_cpu >= kTargetSpeedup;
      }
      // The target is on wall time; the CPU-time verdict is shown beside it because on a
      // shared machine wall time also counts the time other processes held the cores.
      const bool met = all_solved && fast;
      rep.all_targets_met = rep.all_targets_met && met;
      auto verdict = [&](bool quick) { return all_solved ? (quick ? "met" : "missed (speed)") : "missed (unsolved)"; };
      out << "| " << row.scene << " | " << solved << "/" << row.runs.size() << " | " << fmt(med, 3) << " ("
          << fmt(med_cpu, 3) << ") | " << row.runs[mi].base_points << " | " << fmt(100 * st / n, 0) << " / "
          << fmt(100 * sc / n, 0) << " / " << fmt(100 * sx / n, 0) << " % | " << thesis << " | " << ratio
          << (all_solved ? "" : " *") << " | "
          << ratio_cpu << (all_solved ? "" : " *") << " | " << verdict(fast) << "; " << verdict(fast_cpu) << " |\n";
    }
    out << "\n\\* Not every run solved: the median includes the time the planner took to give up (or the time limit), "
           "so the ratio is no speed figure.\n";
    out << "\nThesis figures (500 MHz Pentium III):\n\n";
    for (const SceneRow& row : rep.scenes)
      if (row.reference) out << "- " << row.scene << ": " << fmt(row.reference->seconds) << " s — " << row.reference->source << "\n";
    write_phase_table(out, rep);
  }

  if (!rep.series.empty()) {
    out << "\n| random series | tasks | solved | solved (non-trivial) | straight already free | mean wall [s] | "
           "median wall [s] | mean wall, solved [s] | thesis solved | thesis mean [s] | time ratio (thesis/ours, means) "
           "| target |\n";
    out << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (SeriesRow& row : rep.series) {
      if (!row.error.empty()) {
        out << "| " << row.spec.name << " | bad input | - | - | - | - | - | - | - | - | - | missed |\n";
        rep.all_targets_met = false;
        continue;
      }
      int solved = 0, trivial = 0, nontrivial_solved = 0;
      std::vector<double> walls, solved_walls;
      for (const auto& r : row.runs) {
        solved += r.solved ? 1 : 0;
        trivial += r.trivial && r.solved ? 1 : 0;
        walls.push_back(r.wall);
        if (r.solved) solved_walls.push_back(r.wall);
      }
      nontrivial_solved = solved - trivial;
      const double n = static_cast<double>(row.runs.size());
      const double pct = n > 0 ? 100.0 * solved / n : 0;
      const double nt = n - trivial;
      const double pct_nt = nt > 0 ? 100.0 * nontrivial_solved / nt : 0;
      const bool met = n > 0 && pct >= (row.spec.target_solved > 0 ? row.spec.target_solved : row.spec.thesis_solved) &&
                       (row.spec.target_median <= 0 || median(walls) < row.spec.target_median);
      rep.all_targets_met = rep.all_targets_met && met;
      out << "| " << row.spec.name << " | " << row.runs.size() << " | " << fmt(pct, 0) << " % | " << fmt(pct_nt, 0)
          << " % | " << trivial << " | " << fmt(mean(walls), 3) << " | " << fmt(median(walls), 3) << " | "
          << fmt(mean(solved_walls), 3) << " | " << fmt(row.spec.thesis_solved, 0) << " % ("
          << fmt(row.spec.thesis_solved_nontrivial, 0) << " %) | " << fmt(row.spec.thesis_mean) << " | "
          << ratio_text(row.spec.thesis_mean, mean(walls)) << " | " << (met ? "met" : "missed") << " |\n";
    }
    out << "\nSeries (thesis figures: solved % of all tasks, in brackets of the tasks whose straight trajectory was "
           "not free; mean planning time over all tasks):\n\n";
    for (const SeriesRow& row : rep.series) {
      out << "- " << row.spec.name << ": " << row.spec.source << "; start t in [" << fmt(row.spec.t_start_lo, 0) << ", "
          << fmt(row.spec.t_start_hi, 0) << "] s, goal t in [" << fmt(row.spec.t_goal_lo, 0) << ", "
          << fmt(row.spec.t_goal_hi, 0) << "] s";
      if (row.spec.precision > 0 && !opt.series_scene_parameters)
        out << "; precision " << row.spec.precision * 1000 << " mm, step " << fmt(row.spec.step_revolute / kDeg, 0)
            << "° (the thesis's parameters for the series)";
      out << "; " << row.rejected_samples << " random configurations resampled because they were not free\n";
      write_stop_causes(out, row, opt);
      write_feasibility(out, row);
    }
  }

  // Every run that was not solved, with what the planner was left with.
  bool header = false;
  auto failure = [&](const std::string& what, const RunOutcome& r) {
    if (r.solved) return;
    if (!header) {
      out << "\nRuns not solved (status; worst section ratings of the trajectory returned; where):\n\n";
      header = true;
    }
    out << "- " << what << ": " << progress_line(r) << "\n";
    if (!r.violation_messages.empty()) out << "  - verification of the returned trajectory: " << r.violation_messages << "\n";
  };
  for (const SceneRow& row : rep.scenes)
    for (size_t i = 0; i < row.runs.size(); ++i) failure(row.scene + " seed " + std::to_string(i + 1), row.runs[i]);
  for (const SeriesRow& row : rep.series)
    for (size_t i = 0; i < row.runs.size(); ++i) {
      const int number = row.task_numbers[i];
      const Task& t = row.tasks[static_cast<size_t>(number - 1)];
      std::ostringstream w;
      w << row.spec.name << " " << number << "/" << row.tasks.size() << " (t " << fmt(t.t_start, 1) << " -> " << fmt(t.t_goal, 1) << " s)";
      failure(w.str(), row.runs[i]);
    }
  write_cell_report(out, rep, opt);
  out << "\nAll targets " << (rep.all_targets_met ? "met" : "NOT met") << ".\n";
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  opt.scenes_dir = (fs::path(TVPLAN_SOURCE_DIR) / "scenes" / "thesis").string();
  opt.cells_dir = (fs::path(TVPLAN_SOURCE_DIR) / "scenes" / "examples").string();
  CLI::App app{"tvplan_bench: the chapter-9 scenes and random-task series of the dissertation, against its figures"};
  // tools/bench passes defaults first and the user's arguments after them: the last one wins.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--seeds", opt.seeds, "planner seeds per scene (1..N)")->check(CLI::Range(1, 1000));
  app.add_option("--random", opt.random, "random tasks per series (0 skips the series)")->check(CLI::Range(0, 100000));
  app.add_option("--explore-edges", opt.plan_options.explore_edges,
                 "edges one exploration may rate (PlanOptions::explore_edges)")
      ->check(CLI::Range(1, 100000000));
  app.add_option("--explorations", opt.plan_options.max_explorations,
                 "explorations per plan (PlanOptions::max_explorations)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--series-tasks", opt.series_tasks,
                 "plan only these tasks (1-based, comma-separated) of each random series, e.g. to re-run the unsolved ones")
      ->delimiter(',');
  app.add_option("--time-limit", opt.time_limit, "wall-clock limit per planning run [s]")->check(CLI::PositiveNumber);
  app.add_option("--series-rounds", opt.series_rounds,
                 "rounds of the search per random-series task (PlanOptions::max_iterations; 0: none, the wall-clock "
                 "limit alone); default " + std::to_string(kSeriesRounds))
      ->check(CLI::Range(0LL, 1000000000LL));
  app.add_option("--series-seeds", opt.series_seeds,
                 "try planner seeds 1..N on each random-series task until one solves it (an oracle of solvability; "
                 "default 1)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--dump-dir", opt.dump_dir,
                 "write each random-series run's base points to DIR/SERIES-TASK.basepoints.csv (the folder must exist)");
  app.add_option("--dt", opt.dt, "sampling interval for verification [s]")->check(CLI::PositiveNumber);
  app.add_option("--scenes", opt.scenes_dir, "folder of the chapter-9 scenes");
  app.add_option("--only", opt.only,
                 "run only these (scene stems, or rotating-cube-random / sliding-door-random / dlr-asteroids-random / panda-cell-random / "
                 "ur5e-gripper-cell-random); repeatable or comma-separated")
      ->delimiter(',')
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--cells", opt.cells_dir, "folder of the cells of the new-arm series (panda_cell.xml, ur5e_gripper_cell.xml)");
  app.add_option("--cell-time-limit", opt.cell_time_limit, "wall-clock limit per task of a cell series [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--cell-dt", opt.cell_dt, "sampling interval of a cell series' verification [s]")->check(CLI::PositiveNumber);
  app.add_option("--markdown", opt.markdown, "also write the report as Markdown to FILE");
  app.add_option("--task-seed", opt.task_seed, "seed of the random-task generator");
  std::string initial = to_string(opt.initial);
  app.add_option("--initial", initial, "where each search starts: straight, static-path or space-time-path")
      ->check(CLI::IsMember({to_string(InitialTrajectory::Straight), to_string(InitialTrajectory::StaticPath),
                             to_string(InitialTrajectory::SpaceTimePath)}))
      ->capture_default_str();
  app.add_flag("--series-scene-parameters", opt.series_scene_parameters,
               "plan the random series with the scene's own precision and step instead of the thesis's for the series");
  app.add_option("--threads", opt.threads, "threads per planning run (PlanOptions::helper_raters; default the machine's, at most 8)")
      ->check(CLI::Range(1, 256));
  app.add_option("--without", opt.without,
                 "switch off planner extensions beyond the dissertation (ablation): step-escalation, reduce-epsilon, "
                 "bounded-ratings, precedent, add-at-worst-instant, switch-order, restart, more-restarts, explore, "
                 "rejection-instants, step-memory, share-sections, or all")
      ->delimiter(',');
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  parse_initial_trajectory(initial, opt.initial);  // checked by the option's IsMember
  for (const std::string& name : opt.without) {
    const auto& names = extension_names();
    if (name == "all") {
      for (const std::string& n : names) switch_off(opt.plan_options, n);
    } else if (std::find(names.begin(), names.end(), name) != names.end()) {
      switch_off(opt.plan_options, name);
    } else {
      std::cerr << "tvplan_bench: --without: unknown extension '" << name << "'\n";
      return 2;
    }
  }

  Report rep;
  {
    std::ostringstream m;
    m << cpu_model() << ", " << std::thread::hardware_concurrency() << " logical cores, load average " << load_average()
      << " at start, " << utc_now();
    rep.machine = m.str();
    std::ostringstream c;
    for (int i = 0; i < argc; ++i) c << (i ? " " : "") << (i == 0 ? fs::path(argv[0]).filename().string() : argv[i]);
    rep.command = c.str();
  }
  std::cerr << "tvplan_bench: " << rep.machine << "\n";

  // Scenes.
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(opt.scenes_dir, ec))
    if (e.path().extension() == ".xml") files.push_back(e.path());
  if (ec) {
    std::cerr << "tvplan_bench: cannot read " << opt.scenes_dir << ": " << ec.message() << "\n";
    return 2;
  }
  std::sort(files.begin(), files.end());
  for (const std::string& name : opt.only) {
    bool known = false;
    for (const fs::path& f : files) known = known || f.stem().string() == name;
    for (const SeriesSpec& spec : series_specs()) known = known || spec.name == name;
    for (const CellSeriesSpec& spec : cell_series_specs()) known = known || spec.name == name;
    if (!known) {
      std::cerr << "tvplan_bench: --only " << name << ": no such scene in " << opt.scenes_dir << " and no such series\n";
      return 2;
    }
  }
  for (const fs::path& f : files) {
    const std::string name = f.stem().string();
    if (!selected(opt, name)) continue;
    SceneRow row;
    row.scene = name;
    row.reference = find_reference(name);
    try {
      const auto read_start = std::chrono::steady_clock::now();
      Scene scene = load_scene(f.string());
      row.read_wall = seconds_since(read_start);
      for (int s = 1; s <= opt.seeds; ++s) {
        PlannerParameters p = scene.parameters;
        p.seed = static_cast<std::uint64_t>(s);
        p.time_limit = opt.time_limit;
        RunOutcome o = run_once(scene, 0, p, opt.plan_options, opt.threads, opt.dt, opt.initial);
        std::cerr << "[" << name << " seed " << s << "/" << opt.seeds << "] " << progress_line(o) << std::endl;
        row.runs.push_back(std::move(o));
      }
    } catch (const InputError& e) {
      row.error = e.what();
      std::cerr << "[" << name << "] bad input: " << e.what() << std::endl;
    }
    rep.scenes.push_back(std::move(row));
  }

  // Random series.
  if (opt.random > 0) {
    int index = 0;
    for (const SeriesSpec& spec : series_specs()) {
      ++index;
      if (!selected(opt, spec.name)) continue;
      SeriesRow row;
      row.spec = spec;
      try {
        Scene scene = load_scene((fs::path(opt.scenes_dir) / (spec.scene_file + ".xml")).string());
        if (!opt.series_scene_parameters) {
          if (spec.precision > 0) scene.parameters.precision = spec.precision;
          if (spec.step_revolute > 0) scene.parameters.step_size_revolute = spec.step_revolute;
          if (spec.step_prismatic > 0) scene.parameters.step_size_prismatic = spec.step_prismatic;
        }
        scene.parameters.time_limit = opt.time_limit;
        validate_parameters(scene.parameters);
        // One generator stream per series, so running one series alone gives the same tasks.
        TaskGenerator gen(scene, opt.task_seed + 1000003ULL * static_cast<std::uint64_t>(index));
        for (int i = 0; i < opt.random; ++i) row.tasks.push_back(gen.random_task(spec.t_start_lo, spec.t_start_hi, spec.t_goal_lo, spec.t_goal_hi, i));
        row.rejected_samples = gen.rejected();
        for (int i = 0; i < opt.random; ++i) {
          if (!opt.series_tasks.empty() &&
              std::find(opt.series_tasks.begin(), opt.series_tasks.end(), i + 1) == opt.series_tasks.end())
            continue;
          Scene task_scene = scene;
          task_scene.tasks = {row.tasks[static_cast<size_t>(i)]};
          PlannerParameters p = task_scene.parameters;
          p.seed = 1;
          PlanOptions budgeted = opt.plan_options;
          budgeted.max_iterations = opt.series_rounds;
          RunOutcome o = run_once(task_scene, 0, p, budgeted, opt.threads, opt.dt, opt.initial);
          std::cerr << "[" << spec.name << " " << (i + 1) << "/" << opt.random << " t " << fmt(task_scene.tasks[0].t_start, 1)
                    << " -> " << fmt(task_scene.tasks[0].t_goal, 1) << " s] " << progress_line(o) << std::endl;
          // --series-seeds N (an oracle of solvability): seeds 2..N until one solves the task.
          for (int seed = 2; seed <= opt.series_seeds && !o.solved; ++seed) {
            p.seed = static_cast<std::uint64_t>(seed);
            o = run_once(task_scene, 0, p, budgeted, opt.threads, opt.dt, opt.initial);
            std::cerr << "[" << spec.name << " " << (i + 1) << "/" << opt.random << " seed " << seed << "] "
                      << progress_line(o) << std::endl;
          }
          if (!opt.dump_dir.empty() && !o.returned.points.empty()) {
            // Start and goal are the first and last base points: the file alone gives the task.
            const RobotModel& robot = task_scene.robots[static_cast<size_t>(task_scene.tasks[0].robot)];
            write_file_atomically((fs::path(opt.dump_dir) / (spec.name + "-" + std::to_string(i + 1) + ".basepoints.csv")).string(),
                                  [&](std::ostream& out) { write_basepoints_csv(out, robot, o.returned); });
          }
          row.runs.push_back(std::move(o));
          row.task_numbers.push_back(i + 1);
        }
      } catch (const InputError& e) {
        row.error = e.what();
        std::cerr << "[" << spec.name << "] bad input: " << e.what() << std::endl;
      }
      rep.series.push_back(std::move(row));
    }
  }

  if (opt.random > 0) {
    std::uint64_t stream = 100;  // streams of their own, apart from the thesis series' 1 and 2
    for (const CellSeriesSpec& spec : cell_series_specs()) {
      ++stream;
      if (selected(opt, spec.name)) rep.cells.push_back(run_cell_series(opt, spec, stream));
    }
  }

  std::ostringstream report;
  write_report(report, rep, opt);
  std::cout << report.str();
  if (!opt.markdown.empty()) {
    try {
      write_file_atomically(opt.markdown, [&](std::ostream& out) { out << report.str(); });
    } catch (const InputError& e) {
      std::cerr << "tvplan_bench: " << e.what() << "\n";
      return 2;
    }
  }
  bool bad_input = false;
  for (const auto& r : rep.scenes) bad_input = bad_input || !r.error.empty();
  for (const auto& r : rep.series) bad_input = bad_input || !r.error.empty();
  for (const auto& r : rep.cells) bad_input = bad_input || !r.error.empty();
  if (bad_input) return 2;
  return rep.all_targets_met ? 0 : 1;
}
