// tools/bench-teams: seed 001's experiments (section 4), reproduced on the corridor scenes of
// scenes/teams/ (not part of ctest).
//
// For each environment (a team scene: its first robot is the disk every robot of an instance
// copies, its obstacles the walls) and each team size, random instances: starts and goals drawn
// from the free cells of the corridors, at least the conflict distance apart (seed 001: 1.2 m
// between centres); every robot starts at t = 0 s, and its goal time is 2·d/v + 4 s rounded up
// to 0.5 s (d the shortest corridor path, v the slower axis's speed limit), generous so that a
// robot can wait in a room or go round. With --goal-time common (the default) every robot of an instance gets the
// latest of these (GoalTimeRule::common). Each instance runs the four strategies of section 4.2
// with maxTries = maxFlips = 3, all with one plan cache (a plan another strategy already made
// for the same robot after the same plans is taken, not made again: the results are those of
// separate runs, the time is not), except the constrained randomized search, run first with a
// cache of its own, whose time and plans made are those of a run alone. Every solved team is checked again by verify_team at a finer
// precision than the planner's. Every robot's plan starts where TeamOptions::initial says
// (--initial: the static-path warm start of initial_path.h by default, or the straight line).
//
// Reports (stdout, Markdown): % solved per team size and strategy (Figs. 8, 9), the robots on
// cycles (Fig. 10), the iterations the unconstrained search needs to solve as often as the
// constrained one (section 4.3), medians of one robot's plan and of a team's search, where the
// time goes, and the hill climb's path-length reduction (section 4.4, Fig. 12); a cairo PNG
// with one panel per environment like Figs. 8/9.
//
// Every robot is planned by --planner: the base-point planner (default) or DKP (seed 002; the
// disks are flat robots). Each plan's budget is counted, not timed (--plan-iterations for the
// base-point planner, DKP's propagations), so that a cell's result does not depend on the load;
// --plan-time-limit stays as a safety cap, and plans that reach it are counted ("time limit").
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <queue>
#include <random>
#include <sstream>

#include <CLI/CLI.hpp>
#include <cairo.h>

#include "check/check.h"
#include "collision/collision.h"
#include "io/io.h"
#include "moving_bodies/moving_bodies.h"
#include "rating/collision_rating.h"
#include "stats.h"
#include "teams/teams.h"

using namespace tvplan;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
/// [s] processor time of this process (one planning thread: the time a run would take on an idle
/// core; the wall times of a shared machine are not).
double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

using bench::mean;
using bench::median;

// ---- the environment: free cells and corridor distances ---------------------------------------

/// The free cells of an environment on a square grid over the disk's joint limits: a cell is free
/// when the disk resting at its centre is usable (check_configuration) and no obstacle is within
/// `margin` of it (before session 19 the margin was not read: ends were drawn as close as usable).
struct FreeGrid {
  double x0 = 0, y0 = 0, h = 0.1;  ///< [m] the first cell's centre, the spacing
  int nx = 0, ny = 0;
  std::vector<char> free;
  int index(int ix, int iy) const { return iy * nx + ix; }
  Eigen::Vector2d centre(int c) const { return {x0 + h * (c % nx), y0 + h * (c / nx)}; }
  int cell_of(const Eigen::Vector2d& p) const {
    const int ix = static_cast<int>(std::lround((p.x() - x0) / h)), iy = static_cast<int>(std::lround((p.y() - y0) / h));
    return ix < 0 || iy < 0 || ix >= nx || iy >= ny ? -1 : index(ix, iy);
  }
};

FreeGrid free_grid(const Scene& env, double h, double margin) {
  const RobotModel& disk = env.robots.front();
  FreeGrid g;
  g.h = h;
  const double lx = disk.joints[0].lower, ux = disk.joints[0].upper, ly = disk.joints[1].lower, uy = disk.joints[1].upper;
  g.x0 = lx + h, g.y0 = ly + h;
  g.nx = static_cast<int>((ux - lx) / h) - 1, g.ny = static_cast<int>((uy - ly) / h) - 1;
  g.free.assign(static_cast<size_t>(g.nx * g.ny), 0);
  const CollisionWorld world = make_collision_world(env, 0);
  CollisionData data = make_collision_data(world);
  for (int c = 0; c < g.nx * g.ny; ++c) {
    const Eigen::Vector2d p = g.centre(c);
    // usable() alone does not read within_precision: the margin is that list being empty.
    const ConfigurationCheck check = check_configuration(env, 0, world, data, Eigen::Vector2d(p), 0, margin);
    g.free[static_cast<size_t>(c)] = check.usable() && check.within_precision.empty();
  }
  return g;
}

/// Shortest-path distances [m] from cell `from` over the free cells (8-neighbours; Dijkstra).
std::vector<double> corridor_distances(const FreeGrid& g, int from) {
  std::vector<double> d(g.free.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  d[static_cast<size_t>(from)] = 0;
  open.push({0, from});
  while (!open.empty()) {
    const auto [dc, c] = open.top();
    open.pop();
    if (dc > d[static_cast<size_t>(c)]) continue;
    const int ix = c % g.nx, iy = c / g.nx;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const int jx = ix + dx, jy = iy + dy;
        if ((dx == 0 && dy == 0) || jx < 0 || jy < 0 || jx >= g.nx || jy >= g.ny) continue;
        const int n = g.index(jx, jy);
        if (!g.free[static_cast<size_t>(n)]) continue;
        const double nd = dc + g.h * std::hypot(dx, dy);
        if (nd < d[static_cast<size_t>(n)]) d[static_cast<size_t>(n)] = nd, open.push({nd, n});
      }
  }
  return d;
}

/// The goal-time rule: factor·d/v + slack, rounded up to 0.5 s (by default 2·d/v + 4 s; seed
/// 001's robots have no goal time, A* in configuration time-space arrives when it can).
struct GoalTimeRule {
  double factor = 2, slack = 4;  ///< [1], [s]
  /// Every robot of an instance gets the latest of the team's goal times (the paper's robots have
  /// none: A* arrives when it can and the robot rests there; with a goal time of its own, a robot
  /// whose goal lies on the later path of a robot of higher priority, which section 3.2's goal
  /// constraint p_i > p_j makes the rule, cannot wait for it to pass and fails).
  bool common = true;
};
double goal_time(double d, double v, const GoalTimeRule& rule = {}) {
  return std::ceil((rule.factor * d / v + rule.slack) * 2) / 2;
}

// ---- instances ----------------------------------------------------------------------------------

/// An environment's scene with `n` copies of its disk robot ("r1" … "rn") and one task each.
Scene make_instance(const Scene& env, const FreeGrid& g, int n, double min_centre_distance, std::mt19937_64& rng,
                    const GoalTimeRule& goal_rule) {
  std::vector<int> cells;
  for (int c = 0; c < static_cast<int>(g.free.size()); ++c)
    if (g.free[static_cast<size_t>(c)]) cells.push_back(c);
  auto draw = [&](int count) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      std::vector<Eigen::Vector2d> out;
      for (int k = 0; k < 100 * count && static_cast<int>(out.size()) < count; ++k) {
        const Eigen::Vector2d p = g.centre(cells[static_cast<size_t>(rng() % cells.size())]);
        bool apart = true;
        for (const auto& q : out) apart = apart && (p - q).norm() >= min_centre_distance;
        if (apart) out.push_back(p);
      }
      if (static_cast<int>(out.size()) == count) return out;
    }
    throw InputError(env.source_file, 0, "bench-teams: cannot place " + std::to_string(count) + " robots apart");
  };
  const std::vector<Eigen::Vector2d> starts = draw(n), goals = draw(n);
  Scene s = env;
  s.name = env.name + "-n" + std::to_string(n);
  const RobotModel disk = env.robots.front();
  const double v = std::min(disk.joints[0].max_velocity, disk.joints[1].max_velocity);
  s.robots.clear();
  s.tasks.clear();
  for (int i = 0; i < n; ++i) {
    RobotModel r = disk;
    r.name = "r" + std::to_string(i + 1);
    s.robots.push_back(r);
    Task t;
    t.name = "task" + std::to_string(i + 1);
    t.robot = i;
    t.q_start = starts[static_cast<size_t>(i)];
    t.q_goal = goals[static_cast<size_t>(i)];
    const double d = corridor_distances(g, g.cell_of(starts[static_cast<size_t>(i)]))[static_cast<size_t>(g.cell_of(goals[static_cast<size_t>(i)]))];
    t.t_start = 0;
    t.t_goal = goal_time(d, v, goal_rule);
    s.tasks.push_back(t);
  }
  if (goal_rule.common) {
    double latest = 0;
    for (const Task& t : s.tasks) latest = std::max(latest, t.t_goal);
    for (Task& t : s.tasks) t.t_goal = latest;
  }
  return s;
}

// ---- the runs -----------------------------------------------------------------------------------

constexpr PrioritySearch kStrategies[] = {PrioritySearch::Random, PrioritySearch::ConstrainedSingle,
                                          PrioritySearch::Randomized, PrioritySearch::ConstrainedRandomized};
constexpr int kNumStrategies = 4;

struct Run {
  bool found = false, reverified = true;
  int iterations = 0, plans_made = 0, on_cycle = 0;
  double seconds = 0, plan_seconds = 0;  ///< [s] wall: the search, the plans made in it
  double cpu = 0;                        ///< [s] processor time of the search
  std::vector<double> plan_cpu;          ///< [s] processor time of each plan made in the search (its planner's search)
  /// Why the plans made in the search that failed failed, by status ("invalid goal", "time limit", …;
  /// "verification" for a search that was solved but failed the re-check): counts.
  std::map<std::string, int> failures;
  /// --initial space-time-path: plans whose space-time search gave the warm start, and the
  /// states it expanded over all plans made in the search (SpaceTimePathStatistics).
  int space_time_starts = 0;
  long long space_time_expansions = 0;
};

struct Cell {  // one environment, one team size, one rule
  std::vector<Run> runs[kNumStrategies];
  std::vector<double> independent_plan_cpu;  ///< [s] processor time of each robot planned alone (its search)
  int unsolved_alone = 0;                    ///< robots not solved even alone
  std::vector<int> match_iterations;             ///< unconstrained search: iterations to solve (−1 never)
};

struct Options {
  std::vector<std::string> scenes;
  std::vector<int> sizes;
  int instances = 100, max_tries = 3, max_flips = 3, match_tries = 0;
  /// Of the `instances` drawn per cell, only these run (1-based; empty: all). The instances are
  /// drawn as without it, so instance k is the same team either way (to look at one again).
  std::vector<int> only_instances;
  int improve_robots = 0, improve_iterations = 100;
  /// seed 001's rule by default: the paper's setting (section 2.2: a robot ignores those of lower
  /// priority), under which the constraints are section 3.2's (priority_constraints).
  std::string rule = "seed001", plot, markdown;
  std::string improve_scene;  ///< the environment of the hill climb (Fig. 11); default the first of --scenes
  double conflict_distance = 0.6, verify_precision = 0.02;
  /// [s] wall, per robot's plan: a safety cap only; the per-plan budget is counted (below), so
  /// that a cell's result does not depend on the machine's load unless a plan reaches the cap.
  double plan_time_limit = 120;
  /// Which planner plans every robot (issue 15): the base-point planner, or DKP (seed 002).
  PlannerKind planner = PlannerKind::BasePoints;
  /// Base-point planner: PlanOptions::max_iterations of each plan (0: none). DKP: its own counted
  /// budgets, DkpParameters::max_iterations propagations (then the fallback's and the escape's).
  long long plan_iterations = 100;
  /// Base-point planner: PlanOptions::max_section_ratings of each plan (0: none).
  long long plan_section_ratings = 0;
  int dkp_iterations = DkpParameters{}.max_iterations;
  /// DKP among moving bodies: time in the duplicate filter and the "stop and stay" pieces
  /// (DkpParameters::time_resolution, wait_durations); off: DKP as it was before them (the A/B).
  bool dkp_wait = true;
  int dkp_directions = -1;  ///< DkpParameters::directions (−1: the mode's default)
  /// Which of the four strategies run (indices into kStrategies; --strategies): all by default.
  std::vector<int> strategies{3, 0, 1, 2};
  /// [s] wall per plan of a second look at each failed constrained search: its best order planned
  /// again with this limit (0: none). Tells a plan cut by the limit from one that cannot succeed.
  double diagnose_time_limit = 0;
  /// Why the first member not solved in each failed constrained search's best order failed, in
  /// counts (diagnose_member).
  bool diagnose_members = false;
  /// [s] CPU: every plan of the constrained search at least this long is described on stderr
  /// (slow_plan: its place in the order, why it took long, what its warm start met; 0: none).
  double slow_plans = 0;
  /// The constrained randomized search's flips learn from failures (PrioritySearchOptions::learn_from_failures).
  bool learn_from_failures = true;
  /// TeamOptions::refuse_without_space_time_path (with --initial space-time-path).
  bool refuse_without_space_time_path = true;
  /// TeamOptions::space_time_where_blocked (with --initial static-path).
  bool space_time_where_blocked = true;
  std::uint64_t seed = 1;
  int threads = 1;
  GoalTimeRule goal_rule;
  InitialTrajectory initial = InitialTrajectory::StaticPath;  ///< of every robot's plan (TeamOptions::initial)
};

TeamOptions team_options(const Scene& s, TeamRule rule, const Options& bench) {
  TeamOptions o;
  o.rule = rule;
  o.solve.parameters = s.parameters;
  o.solve.parameters.time_limit = std::min(s.parameters.time_limit, bench.plan_time_limit);
  o.solve.parameters.planner = bench.planner;
  o.solve.threads = bench.threads;
  o.solve.search.max_iterations = bench.plan_iterations;
  o.solve.search.max_section_ratings = bench.plan_section_ratings;
  o.initial = bench.initial;
  o.refuse_without_space_time_path = bench.refuse_without_space_time_path;
  o.space_time_where_blocked = bench.space_time_where_blocked;
  o.dkp = dkp_parameters(s.parameters.dkp_mode);
  o.dkp.max_iterations = bench.dkp_iterations;
  if (bench.dkp_directions >= 0) o.dkp.directions = bench.dkp_directions;
  if (!bench.dkp_wait) o.dkp.time_resolution = kInfinity, o.dkp.wait_durations.clear();
  return o;
}

/// Where a failed search's best order stopped: how many members it solved, the first member
/// not solved (its task, status and message, the plan's CPU), for the progress log.
std::string first_failure(const TeamProblem& problem, const TeamSolution& best) {
  int solved = 0;
  std::string first;
  for (int m : best.order) {
    const MemberPlan& p = best.plans[static_cast<size_t>(m)];
    if (p.solution && p.solution->solved()) {
      ++solved;
    } else if (p.solution && first.empty()) {
      const Task& task = problem.scene->tasks[static_cast<size_t>(problem.tasks[static_cast<size_t>(m)])];
      first = "task '" + task.name + "' (" + std::to_string(solved + 1) + "th in its order): " +
              to_string(p.solution->plan.status) + ", " + p.solution->plan.message + ", " +
              bench::fixed(p.solution->plan_cpu_seconds, 2) + " s CPU";
    }
  }
  return std::to_string(solved) + " of " + std::to_string(best.order.size()) + " members solved in its best order" +
         (first.empty() ? "" : "; first not solved: " + first);
}

/// The first collision of `robot` resting at q over [ta, tb] among `bodies` ("free" if none).
std::string rest_text(const Scene& s, int robot, const std::vector<Obstacle>& bodies, const Eigen::VectorXd& q, double ta,
                      double tb) {
  const CollisionWorld world = make_collision_world(s, robot, bodies);
  CollisionRatingData data = make_collision_rating_data(world);
  const SectionCollision c = rest_collision(world, data, q, ta, tb, s.parameters.precision);
  switch (c.status) {
    case SectionCollision::Status::Free: return "free";
    case SectionCollision::Status::Collision: return "swept at t = " + bench::fixed(c.t, 2) + " s (" + c.message + ")";
    case SectionCollision::Status::TooClose: return "too close at t = " + bench::fixed(c.t, 2) + " s";
  }
  return "?";
}

/// The sections of `bp` (task `task_index`'s trajectory) that the rating among `bodies` gives a
/// collision or a limit value, and the first collision's time (NaN if none).
void rate_sections(const Scene& s, int task_index, const std::vector<Obstacle>& bodies, const BasePointTrajectory& bp,
                   int& collision, int& limits, double& first_collision) {
  collision = limits = 0;
  first_collision = std::nan("");
  if (bp.points.size() < 2) return;
  const PlannerParameters& par = s.parameters;
  const Task& task = s.tasks[static_cast<size_t>(task_index)];
  const auto traj = make_trajectory(par.trajectory_type, bp, s.robots[static_cast<size_t>(task.robot)].dofs);
  const auto rater = make_section_rater(s, task_index, par, bodies);
  for (int i = 0; i < traj->num_sections(); ++i) {
    const SectionRating r = rater->rate_section(*traj, i, SafetyDistances::Approximate);
    if (r.collision > 0 && collision++ == 0) first_collision = r.worst_time;
    limits += r.limits > 0;
  }
}

/// --diagnose-members: why the first member not solved in a failed search's best order failed,
/// in counts (issue 15, item 6): whether its start or goal rest is swept by a robot planned
/// before it, what the space-time A* did among their bodies, and the planner's rating of the
/// A* start and of its own best trajectory (sections with collision / limit ratings).
void diagnose_member(const TeamProblem& problem, const TeamSolution& best, const TeamOptions& options, TeamRule rule) {
  const Scene& s = *problem.scene;
  std::vector<Obstacle> bodies;
  int m = -1, position = 0;
  for (int k : best.order) {
    const MemberPlan& p = best.plans[static_cast<size_t>(k)];
    if (!p.solution || !p.solution->solved()) {
      m = k;
      break;
    }
    ++position;
  }
  if (m < 0 || !best.plans[static_cast<size_t>(m)].solution) return;
  for (int k = 0; k < static_cast<int>(problem.tasks.size()); ++k) {
    if (k == m) continue;
    const Task& t = s.tasks[static_cast<size_t>(problem.tasks[static_cast<size_t>(k)])];
    const MemberPlan& p = best.plans[static_cast<size_t>(k)];
    std::vector<Obstacle> b;
    if (p.solution && p.solution->solved()) b = robot_as_moving_bodies(s, t.robot, p.solution->plan.trajectory);
    else if (rule == TeamRule::Revised) b = robot_at_rest_bodies(s, t.robot, t.q_start);
    bodies.insert(bodies.end(), b.begin(), b.end());
  }
  const int task_index = problem.tasks[static_cast<size_t>(m)];
  const Task& task = s.tasks[static_cast<size_t>(task_index)];
  const Solution& sol = *best.plans[static_cast<size_t>(m)].solution;
  const PlannerParameters& par = options.solve.parameters;
  auto rate = [&](const BasePointTrajectory& bp, int& collision, int& limits, double& worst_t) {
    rate_sections(s, task_index, bodies, bp, collision, limits, worst_t);
  };
  SpaceTimePathStatistics st;
  const BasePointTrajectory initial = space_time_path_initial(s, task_index, par, bodies, &st);
  int ic = 0, il = 0, bc = 0, bl = 0;
  double it = 0, bt = 0;
  rate(initial, ic, il, it);
  rate(sol.plan.base_points, bc, bl, bt);
  std::cerr << "bench-teams: diagnose: member " << task.name << " (" << position + 1 << "th of " << best.order.size()
            << "): " << status_text(sol) << (sol.plan.message.empty() ? "" : " (" + sol.plan.message + ")")
            << "; start rest " << rest_text(s, task.robot, bodies, task.q_start, task.t_start, task.t_goal)
            << "; goal rest " << rest_text(s, task.robot, bodies, task.q_goal, task.t_start, task.t_goal)
            << "; A*: " << to_string(st.outcome) << ", " << st.expansions << " expansions, step " << bench::fixed(st.time_step, 3)
            << " s, " << st.steps << " steps, " << st.waits << " waits, " << st.base_points << " base points, sections with collision "
            << ic << " / limits " << il << " of " << std::max(0, static_cast<int>(initial.points.size()) - 1)
            << (ic > 0 ? " (first at t = " + bench::fixed(it, 2) + " s)" : "") << "; planner: " << sol.plan.statistics.iterations
            << " iterations" << (sol.plan.statistics.iteration_budget_spent ? " (budget spent)" : "") << ", "
            << sol.plan.statistics.sections_rated << " sections rated, best trajectory's sections with collision " << bc
            << " / limits " << bl << " of " << sol.plan.base_points.num_sections()
            << (bc > 0 ? " (first at t = " + bench::fixed(bt, 2) + " s)" : "")
            << (sol.plan.initial_refused.empty() ? "" : "; initial refused: " + sol.plan.initial_refused) << ", "
            << bench::fixed(sol.plan_cpu_seconds, 2) << " s CPU\n";
}

/// --slow-plans: one line per plan of the constrained search's cache that took at least
/// `threshold` s CPU (the tails that decide a team's time, issue 15 item 6): the member, how
/// many robots were planned before it, the plan's outcome and search, and what its static-path
/// warm start meets among those robots' bodies (sections in collision, the first one's time
/// and owner) and what seed 001's space-time A* does among them (outcome, expansions, CPU).
void slow_plans(const TeamProblem& problem, const PlanCache& cache, TeamRule rule, double threshold) {
  const Scene& s = *problem.scene;
  std::map<int, const MemberPlan*> by_id;
  for (const auto& [key, plan] : cache.plans()) by_id[cache.id(key)] = &plan;
  for (const auto& [key, plan] : cache.plans()) {
    const Solution& sol = *plan.solution;
    if (sol.plan_cpu_seconds < threshold) continue;
    // The key: "m<member>;<k>#<id>,…" (plan_key, team_plan.cpp): the members planned before.
    const int m = std::stoi(key.substr(1, key.find(';') - 1));
    std::vector<Obstacle> bodies;
    std::vector<int> planned;
    std::stringstream ss(key.substr(key.find(';') + 1));
    for (std::string item; std::getline(ss, item, ',');) {
      const auto hash = item.find('#');
      if (hash == std::string::npos) continue;
      const int k = std::stoi(item.substr(0, hash)), id = std::stoi(item.substr(hash + 1));
      const Task& t = s.tasks[static_cast<size_t>(problem.tasks[static_cast<size_t>(k)])];
      const auto b = robot_as_moving_bodies(s, t.robot, by_id.at(id)->solution->plan.trajectory);
      bodies.insert(bodies.end(), b.begin(), b.end());
      planned.push_back(k);
    }
    if (rule == TeamRule::Revised)
      for (int k = 0; k < static_cast<int>(problem.tasks.size()); ++k) {
        if (k == m || std::find(planned.begin(), planned.end(), k) != planned.end()) continue;
        const Task& t = s.tasks[static_cast<size_t>(problem.tasks[static_cast<size_t>(k)])];
        const auto b = robot_at_rest_bodies(s, t.robot, t.q_start);
        bodies.insert(bodies.end(), b.begin(), b.end());
      }
    const int task_index = problem.tasks[static_cast<size_t>(m)];
    const Task& task = s.tasks[static_cast<size_t>(task_index)];
    const PlannerParameters& par = s.parameters;
    const BasePointTrajectory warm = static_path_initial(s, task_index, par);
    int collision = 0, limits = 0;
    double first_t = 0;
    rate_sections(s, task_index, bodies, warm, collision, limits, first_t);
    const std::string first = collision > 0 ? " (first at t = " + bench::fixed(first_t, 2) + " s)" : "";
    SpaceTimePathStatistics st;
    const double c0 = cpu_now();
    const BasePointTrajectory around = space_time_path_initial(s, task_index, par, bodies, &st);
    const double st_cpu = cpu_now() - c0;
    int st_collision = 0, st_limits = 0;
    double st_first = 0;
    rate_sections(s, task_index, bodies, around, st_collision, st_limits, st_first);
    const PlanStatistics& ps = sol.plan.statistics;
    std::cerr << "bench-teams: slow plan: " << task.name << " after " << planned.size() << " robots: " << status_text(sol)
              << (sol.plan.message.empty() ? "" : " (" + sol.plan.message + ")") << ", " << bench::fixed(sol.plan_cpu_seconds, 2)
              << " s CPU, " << ps.iterations << " iterations" << (ps.iteration_budget_spent ? " (budget spent)" : "") << ", "
              << ps.restarts << " restarts, " << ps.explorations << " explorations (" << ps.explorations_found << " found), "
              << ps.sections_rated << " sections rated, " << sol.plan.base_points.points.size() << " base points"
              << (sol.plan.initial_refused.empty() ? "" : "; initial refused: " + sol.plan.initial_refused)
              << "; started from the " << (sol.space_time_path.base_points > 0 ? "space-time" : "static")
              << " path; static path: " << warm.points.size() << " base points, sections with collision " << collision << first
              << " / limits " << limits << "; space-time A*: " << to_string(st.outcome) << ", " << st.expansions
              << " expansions, " << bench::fixed(st_cpu, 2) << " s CPU"
              << (around.points.empty() ? std::string()
                                        : ", its start " + std::to_string(around.points.size()) + " base points, sections with collision " +
                                              std::to_string(st_collision) + " / limits " + std::to_string(st_limits))
              << "\n";
  }
}

/// Every solved team checked again at a finer precision (verify_team).
bool reverify(const TeamProblem& problem, const TeamSolution& s, double precision) {
  std::vector<const SampledTrajectory*> samples;
  for (const MemberPlan& p : s.plans) samples.push_back(&p.solution->samples);
  VerifyOptions v;
  v.precision = precision;
  v.trajectory_type = problem.scene->parameters.trajectory_type;
  return verify_team(*problem.scene, problem.tasks, samples, v).ok;
}

std::string fmt(double x, int digits = 1) { return bench::fixed(x, digits); }

void run_instance(const Scene& s, const Options& o, TeamRule rule, std::uint64_t seed, Cell& cell) {
  TeamProblem problem{&s, {}};
  for (int t = 0; t < static_cast<int>(s.tasks.size()); ++t) problem.tasks.push_back(t);
  const TeamOptions options = team_options(s, rule, o);
  PlanCache shared;
  const auto alone = plan_independently(problem, options, shared);
  for (size_t m = 0; m < alone.size(); ++m) {
    const Solution& plan = *alone[m];
    cell.independent_plan_cpu.push_back(plan.plan_cpu_seconds);
    cell.unsolved_alone += !plan.solved();
    if (plan.solved()) continue;
    // A robot not solved even alone fails every order (progress log: which task, and why).
    const Task& task = s.tasks[m];
    std::cerr << "bench-teams: " << s.name << " " << task.name << " not solved alone: start (" << fmt(task.q_start[0], 2)
              << ", " << fmt(task.q_start[1], 2) << "), goal (" << fmt(task.q_goal[0], 2) << ", " << fmt(task.q_goal[1], 2)
              << ") at " << fmt(task.t_goal, 1) << " s: " << status_text(plan)
              << (plan.plan.message.empty() ? "" : " (" + plan.plan.message + ")") << ", " << plan.plan.statistics.iterations
              << " iterations" << (plan.plan.statistics.iteration_budget_spent ? " (budget spent)" : "") << ", "
              << fmt(plan.plan_cpu_seconds, 2) << " s CPU\n";
  }
  // The constrained search first, with a cache of its own, so that its time and plans are those
  // of a run alone (section 4.3's costs); the other three share `cache` (their results are those
  // of separate runs, their times are not).
  for (int k : o.strategies) {
    PlanCache fresh;
    PlanCache& cache = k == 3 ? fresh : shared;
    PrioritySearchOptions search;
    search.strategy = kStrategies[k];
    search.max_tries = o.max_tries;
    search.max_flips = o.max_flips;
    search.seed = seed;
    search.conflict_distance = o.conflict_distance;
    search.learn_from_failures = o.learn_from_failures;
    const int made0 = cache.plans_made();
    const double planning0 = cache.plan_seconds();
    const auto t0 = Clock::now();
    const double c0 = cpu_now();
    const PrioritySearchResult r = search_priorities(problem, search, options, cache);
    Run run;
    run.seconds = since(t0);
    run.cpu = cpu_now() - c0;
    run.plan_seconds = cache.plan_seconds() - planning0;
    run.found = r.found;
    run.iterations = r.iterations;
    run.plans_made = cache.plans_made() - made0;
    run.on_cycle = static_cast<int>(r.split.on_cycle.size());
    if (k == 3 && !r.found && o.diagnose_time_limit > 0) {
      Options longer = o;
      longer.plan_time_limit = o.diagnose_time_limit;
      PlanCache again;
      const double c1 = cpu_now();
      const TeamSolution t = plan_team(problem, r.best.order, team_options(s, rule, longer), again);
      int before = 0, after = 0;
      std::string why;
      for (size_t m = 0; m < t.plans.size(); ++m) {
        before += r.best.plans[m].solution && r.best.plans[m].solution->solved();
        after += t.plans[m].solution && t.plans[m].solution->solved();
        if (t.plans[m].solution && !t.plans[m].solution->solved())
          why = status_text(*t.plans[m].solution) + " after " + fmt(t.plans[m].solution->plan_cpu_seconds, 1) + " s CPU";
      }
      std::cerr << "bench-teams: diagnose: best order of a failed constrained search, " << before << " of "
                << t.plans.size() << " robots solved; with " << o.diagnose_time_limit << " s per plan " << after
                << (t.solved() ? " (team solved)" : t.all_planned_solved ? " (team verification fails)" : ", then " + why)
                << ", " << fmt(cpu_now() - c1, 1) << " s CPU\n";
    }
    if (k == 3 && !r.found) std::cerr << "bench-teams: constrained search failed: " << first_failure(problem, r.best) << "\n";
    if (k == 3 && !r.found && o.diagnose_members) diagnose_member(problem, r.best, options, rule);
    if (k == 3 && o.slow_plans > 0) slow_plans(problem, cache, rule, o.slow_plans);
    if (k == 3) {
      for (const auto& [key, plan] : cache.plans()) {
        run.plan_cpu.push_back(plan.solution->plan_cpu_seconds);
        run.space_time_starts += plan.solution->space_time_path.base_points > 0;
        run.space_time_expansions += plan.solution->space_time_path.expansions;
        const PlanResult& p = plan.solution->plan;
        if (!plan.solution->solved())
          ++run.failures[p.status == PlanStatus::Solved         ? "plan verification"
                         : p.statistics.iterations == 0 && p.status == PlanStatus::NotSolved ? "no space-time path"
                         : p.statistics.iteration_budget_spent ? "iteration budget"
                                                                : to_string(p.status)];
      }
      if (!r.found && r.best.all_planned_solved) ++run.failures["team verification of its best order"];
    }
    if (k == 3 && o.initial != InitialTrajectory::Straight)
      std::cerr << "bench-teams: constrained search: " << (r.found ? "solved" : "not solved") << ", " << run.plans_made
                << " plans, " << fmt(run.cpu, 1) << " s CPU; space-time warm start in " << run.space_time_starts
                << " plans, " << run.space_time_expansions << " expansions\n";
    if (r.found) run.reverified = reverify(problem, r.best, o.verify_precision);
    cell.runs[static_cast<size_t>(k)].push_back(run);
  }
  if (o.match_tries > 0) {  // section 4.3: the unconstrained search with a larger budget
    PrioritySearchOptions search;
    search.strategy = PrioritySearch::Randomized;
    search.max_tries = o.match_tries;
    search.max_flips = o.max_flips;
    search.seed = seed + 1000003;
    const PrioritySearchResult r = search_priorities(problem, search, options, shared);
    cell.match_iterations.push_back(r.found ? r.iterations : -1);
  }
}

double percent(const std::vector<Run>& runs) {
  int n = 0;
  for (const Run& r : runs) n += r.found;
  return runs.empty() ? std::nan("") : 100.0 * n / static_cast<double>(runs.size());
}

/// The smallest budget of iterations within which the unconstrained search solves at least as
/// many instances as the constrained search did (−1 if no budget tried does).
int matching_budget(const Cell& c) {
  int constrained = 0;
  for (const Run& r : c.runs[3]) constrained += r.found;
  for (int budget = 1; budget <= 100000; ++budget) {
    int solved = 0, beyond = 0;
    for (int it : c.match_iterations) solved += it > 0 && it <= budget, beyond += it > budget;
    if (solved >= constrained) return budget;
    if (beyond == 0) return -1;
  }
  return -1;
}

// ---- the plot (Figs. 8, 9) --------------------------------------------------------------------

void plot(const std::string& path, const std::vector<std::string>& envs, const std::vector<int>& sizes,
          const std::map<std::pair<size_t, int>, Cell>& cells) {
  const int pw = 420, ph = 300, ml = 60, mr = 20, mt = 40, mb = 50;
  const int W = static_cast<int>(envs.size()) * (pw + ml + mr), H = ph + mt + mb + 40;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const double colours[4][3] = {{0.6, 0.6, 0.6}, {0.1, 0.5, 0.1}, {0.2, 0.3, 0.8}, {0.8, 0.1, 0.1}};
  const int lo = sizes.front(), hi = std::max(sizes.back(), sizes.front() + 1);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  for (size_t e = 0; e < envs.size(); ++e) {
    const double ox = static_cast<double>(e) * (pw + ml + mr) + ml, oy = mt;
    auto X = [&](double n) { return ox + pw * (n - lo) / (hi - lo); };
    auto Y = [&](double p) { return oy + ph * (1 - p / 100); };
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, ox, oy, pw, ph);
    cairo_stroke(cr);
    cairo_set_font_size(cr, 13);
    cairo_move_to(cr, ox, oy - 12);
    cairo_show_text(cr, envs[e].c_str());
    cairo_set_font_size(cr, 10);
    for (int p = 0; p <= 100; p += 20) {
      cairo_move_to(cr, ox - 28, Y(p) + 4);
      cairo_show_text(cr, std::to_string(p).c_str());
    }
    for (int n : sizes) {
      cairo_move_to(cr, X(n) - 4, oy + ph + 14);
      cairo_show_text(cr, std::to_string(n).c_str());
    }
    cairo_move_to(cr, ox + pw / 2 - 40, oy + ph + 32);
    cairo_show_text(cr, "number of robots");
    cairo_move_to(cr, ox - 50, oy - 26);
    cairo_show_text(cr, "% solved");
    for (int k = 0; k < kNumStrategies; ++k) {
      cairo_set_source_rgb(cr, colours[k][0], colours[k][1], colours[k][2]);
      cairo_set_line_width(cr, 2);
      bool first = true;
      for (int n : sizes) {
        const auto it = cells.find({e, n});
        if (it == cells.end() || it->second.runs[k].empty()) continue;
        const double x = X(n), y = Y(percent(it->second.runs[k]));
        first ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
        first = false;
      }
      cairo_stroke(cr);
      for (int n : sizes) {
        const auto it = cells.find({e, n});
        if (it == cells.end() || it->second.runs[k].empty()) continue;
        cairo_arc(cr, X(n), Y(percent(it->second.runs[k])), 3, 0, 2 * M_PI);
        cairo_fill(cr);
      }
    }
  }
  cairo_set_font_size(cr, 12);
  for (int k = 0; k < kNumStrategies; ++k) {
    const double x = ml + k * 200.0, y = H - 14;
    cairo_set_source_rgb(cr, colours[k][0], colours[k][1], colours[k][2]);
    cairo_rectangle(cr, x, y - 9, 14, 10);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x + 20, y);
    cairo_show_text(cr, to_string(kStrategies[k]));
  }
  cairo_destroy(cr);
  const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw InputError(path + ": cannot write the plot");
}


}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench-teams: seed 001's experiments on the corridor scenes (section 4)"};
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // tools/bench-teams' defaults, then the caller's
  Options o;
  std::string sizes = "2-20";
  app.add_option("--scenes", o.scenes, "environment scenes (first robot = the disk)")
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--sizes", sizes, "team sizes: a range a-b, or a list a,b,c")->capture_default_str();
  app.add_option("--instances", o.instances, "random instances per environment and team size")->capture_default_str();
  app.add_option("--only-instances", o.only_instances, "run only these of the instances drawn (1-based, a list)")
      ->delimiter(',')
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--max-tries", o.max_tries, "Table 1's maxTries")->capture_default_str();
  app.add_option("--max-flips", o.max_flips, "Table 1's maxFlips")->capture_default_str();
  app.add_option("--match-tries", o.match_tries,
                 "maxTries of an extra unconstrained search (section 4.3: iterations to match the constrained one); 0: skip")
      ->capture_default_str();
  app.add_option("--rule", o.rule, "revised, seed001 or both")->capture_default_str();
  app.add_option("--conflict-distance", o.conflict_distance, "[m] between the disks' surfaces")->capture_default_str();
  app.add_option("--verify-precision", o.verify_precision, "[m] of the re-check of solved teams")->capture_default_str();
  app.add_option("--improve-robots", o.improve_robots, "team size of the hill climb (section 4.4; 0: skip)")
      ->capture_default_str();
  app.add_option("--improve-iterations", o.improve_iterations, "iterations of the hill climb")->capture_default_str();
  app.add_option("--improve-scene", o.improve_scene, "environment of the hill climb (default: the first of --scenes)");
  app.add_option("--plan-time-limit", o.plan_time_limit,
                 "[s] wall-clock cap of each robot's plan, a safety cap only (the budget is --plan-iterations)")
      ->capture_default_str();
  std::string planner = "base_points";
  app.add_option("--planner", planner, "base_points (the dissertation's search) or dkp (seed 002)")
      ->capture_default_str()
      ->check(CLI::IsMember({"base_points", "dkp"}));
  app.add_option("--plan-section-ratings", o.plan_section_ratings,
                 "base-point planner: section ratings of each plan (PlanOptions::max_section_ratings; 0: none)")
      ->capture_default_str();
  app.add_option("--plan-iterations", o.plan_iterations,
                 "base-point planner: iterations of each plan (PlanOptions::max_iterations; 0: none)")
      ->capture_default_str();
  std::string strategies = "random,constrained-single,randomized,constrained-randomized";
  app.add_option("--strategies", strategies, "which of the four strategies to run (a list; the others' columns stay empty)")
      ->capture_default_str();
  app.add_option("--dkp-iterations", o.dkp_iterations, "DKP: propagations of the paper's pass (DkpParameters::max_iterations)")
      ->capture_default_str();
  app.add_option("--dkp-wait", o.dkp_wait,
                 "DKP: 1 waits among moving bodies (time in the duplicate filter, stop-and-stay pieces), 0 does not")
      ->capture_default_str();
  app.add_option("--dkp-directions", o.dkp_directions,
                 "DKP: extra targets per duration, A+ in evenly spread directions (DkpParameters::directions; -1: default)");
  app.add_option("--seed", o.seed, "of the instances and searches")->capture_default_str();
  app.add_flag("--learn-from-failures,!--no-learn-from-failures", o.learn_from_failures,
               "the constrained search's flips move a failed member before the member that blocked it");
  app.add_flag("--space-time-where-blocked,!--no-space-time-where-blocked", o.space_time_where_blocked,
               "static-path start: a member whose static path meets a robot planned before starts from the space-time A* path")
      ->capture_default_str();
  app.add_flag("--refuse-without-space-time-path,!--no-refuse-without-space-time-path", o.refuse_without_space_time_path,
               "with --initial space-time-path: a member the A* finds no way for is not solved in that order, without a search");
  app.add_flag("--diagnose-members", o.diagnose_members,
               "why the first member not solved in a failed constrained search's best order failed (counts)");
  app.add_option("--slow-plans", o.slow_plans, "[s] CPU: describe every plan of the constrained search at least this long (0: none)")
      ->capture_default_str();
  app.add_option("--diagnose-time-limit", o.diagnose_time_limit,
                 "[s] wall per plan: each failed constrained search's best order planned again with it (stderr)");
  app.add_option("--goal-factor", o.goal_rule.factor, "goal time = factor·d/v + slack (d the shortest corridor path)")
      ->capture_default_str();
  app.add_option("--goal-slack", o.goal_rule.slack, "[s] of the goal-time rule")->capture_default_str();
  std::string goal_times_of = o.goal_rule.common ? "common" : "own";
  app.add_option("--goal-time", goal_times_of,
                 "common: every robot gets the team's latest goal time (the paper's robots have none); own: its own")
      ->capture_default_str();
  app.add_option("--threads", o.threads, "planning threads per plan")->capture_default_str();
  app.add_option("--plot", o.plot, "PNG of % solved per team size (Figs. 8, 9)");
  app.add_option("--markdown", o.markdown, "the tables, rewritten after every team size and environment");
  std::string initial = to_string(o.initial);
  app.add_option("--initial", initial, "where each robot's plan starts: static-path, space-time-path or straight")->capture_default_str();
  bool goal_times = false, cycles_only = false;
  app.add_flag("--cycles-only", cycles_only,
               "only Fig. 10: robots on cycles per team size under both rules' constraints (plans alone only), and stop");
  app.add_flag("--goal-times", goal_times, "print the rule's goal time of each task of the scenes, and stop");
  CLI11_PARSE(app, argc, argv);
  try {
    if (const auto dash = sizes.find('-'); dash != std::string::npos) {
      for (int n = std::stoi(sizes.substr(0, dash)); n <= std::stoi(sizes.substr(dash + 1)); ++n) o.sizes.push_back(n);
    } else {
      std::stringstream ss(sizes);
      for (std::string item; std::getline(ss, item, ',');) o.sizes.push_back(std::stoi(item));
    }
  } catch (const std::exception&) {
    std::cerr << "bench-teams: --sizes '" << sizes << "': give a range a-b or a list a,b,c\n";
    return 2;
  }
  if (goal_times_of != "common" && goal_times_of != "own") {
    std::cerr << "bench-teams: --goal-time must be common or own\n";
    return 2;
  }
  o.goal_rule.common = goal_times_of == "common";
  o.planner = planner == "dkp" ? PlannerKind::Dkp : PlannerKind::BasePoints;
  {
    std::vector<int> chosen;
    std::stringstream ss(strategies);
    for (std::string item; std::getline(ss, item, ',');) {
      int k = 0;
      while (k < kNumStrategies && item != to_string(kStrategies[k])) ++k;
      if (k == kNumStrategies) {
        std::cerr << "bench-teams: --strategies: '" << item << "' is none of random, constrained-single, randomized, constrained-randomized\n";
        return 2;
      }
      chosen.push_back(k);
    }
    o.strategies.clear();  // the constrained randomized search first (its cache of its own), then the order given
    if (std::find(chosen.begin(), chosen.end(), 3) != chosen.end()) o.strategies.push_back(3);
    for (int k : chosen)
      if (k != 3 && std::find(o.strategies.begin(), o.strategies.end(), k) == o.strategies.end()) o.strategies.push_back(k);
  }
  if (!parse_initial_trajectory(initial, o.initial)) {
    std::cerr << "bench-teams: --initial must be static-path, space-time-path or straight\n";
    return 2;
  }
  std::vector<TeamRule> rules;
  if (o.rule == "revised" || o.rule == "both") rules.push_back(TeamRule::Revised);
  if (o.rule == "seed001" || o.rule == "both") rules.push_back(TeamRule::Seed001);
  if (rules.empty() || o.sizes.empty()) {
    std::cerr << "bench-teams: --rule must be revised, seed001 or both, and --sizes not empty\n";
    return 2;
  }
  try {
    std::vector<Scene> envs;
    std::vector<FreeGrid> grids;
    std::vector<std::string> names;
    for (const std::string& path : o.scenes) {
      envs.push_back(load_scene(path));
      envs.back().parameters.planner = o.planner;  // verify reads it: DKP may arrive before the goal time
      grids.push_back(free_grid(envs.back(), 0.1, 0.05));
      names.push_back(envs.back().name);
    }
    if (goal_times) {
      for (size_t e = 0; e < envs.size(); ++e)
        for (const Task& t : envs[e].tasks) {
          const FreeGrid& g = grids[e];
          const RobotModel& r = envs[e].robots[static_cast<size_t>(t.robot)];
          const double d = corridor_distances(g, g.cell_of(t.q_start))[static_cast<size_t>(g.cell_of(t.q_goal))];
          std::cout << names[e] << " " << t.name << ": d = " << fmt(d, 2) << " m, goal time "
                    << goal_time(d, std::min(r.joints[0].max_velocity, r.joints[1].max_velocity), o.goal_rule)
                    << " s (scene: "
                    << t.t_goal << " s)\n";
        }
      return 0;
    }
    const double radius = 0.3;  // the corridor scenes' disks (the conflict distance is between surfaces)
    if (cycles_only) {  // Fig. 10 for both rules from the same instances and plans alone
      std::cout << "robots on cycles of the constraint graph (mean over " << o.instances << " instances; conflict distance "
                << o.conflict_distance << " m between surfaces; seed 001's rule: goal constraints (section 3.2); revised: "
                << "goal and start constraints)\n\n| environment | robots | seed001: constraints, on cycles, R1 | "
                   "revised: constraints, on cycles, R1 |\n|---|---:|---|---|\n";
      for (size_t e = 0; e < envs.size(); ++e)
        for (int n : o.sizes) {
          std::mt19937_64 rng(o.seed * 7919 + e * 104729 + static_cast<std::uint64_t>(n));  // the instances of the runs
          std::vector<double> count[2], cycle[2], r1[2];
          for (int i = 0; i < o.instances; ++i) {
            const Scene s = make_instance(envs[e], grids[e], n, o.conflict_distance + 2 * radius, rng, o.goal_rule);
            TeamProblem problem{&s, {}};
            for (int t = 0; t < n; ++t) problem.tasks.push_back(t);
            PlanCache cache;
            const auto alone = plan_independently(problem, team_options(s, TeamRule::Seed001, o), cache);
            for (int ri = 0; ri < 2; ++ri) {
              const auto c = priority_constraints(problem, alone, o.conflict_distance, ri == 0 ? TeamRule::Seed001 : TeamRule::Revised);
              const ConstraintSplit split = split_constraints(n, c);
              count[ri].push_back(static_cast<double>(c.size()));
              cycle[ri].push_back(static_cast<double>(split.on_cycle.size()));
              r1[ri].push_back(static_cast<double>(split.r1.size()));
            }
          }
          std::cout << "| " << names[e] << " | " << n;
          for (int ri = 0; ri < 2; ++ri)
            std::cout << " | " << fmt(mean(count[ri])) << ", " << fmt(mean(cycle[ri])) << ", " << fmt(mean(r1[ri]));
          std::cout << " |" << std::endl;
        }
      return 0;
    }
    std::map<std::pair<size_t, int>, Cell> cells[2];
    const auto start = Clock::now();
    // The report so far (--markdown is rewritten after every cell, so that a run stopped early
    // keeps what it measured), and at the end on stdout.
    auto report = [&](std::ostream& out) {
    out << "planner " << (o.planner == PlannerKind::Dkp ? "dkp (" + std::to_string(o.dkp_iterations) + " propagations, then its fallback and escape passes; " +
                                                               (o.dkp_wait ? "waits" : "no waits") + ")"
                                                         : "base_points (max_iterations " + std::to_string(o.plan_iterations) + ")")
        << ", wall cap per plan " << o.plan_time_limit << " s, goal times " << o.goal_rule.factor << "·d/v + " << o.goal_rule.slack << " s ("
        << (o.goal_rule.common ? "the team's latest for every robot" : "each robot its own") << "), instances per cell: " << o.instances << ", maxTries = " << o.max_tries << ", maxFlips = " << o.max_flips
        << ", conflict distance " << o.conflict_distance << " m between surfaces (" << o.conflict_distance + 2 * radius
        << " m between centres), seed " << o.seed << ", " << fmt(since(start), 0) << " s in all\n\n";
    for (size_t ri = 0; ri < rules.size(); ++ri) {
      for (size_t e = 0; e < envs.size(); ++e) {
        out << "### " << names[e] << ", rule " << to_string(rules[ri]) << ": % solved (verified again at "
            << o.verify_precision << " m)\n\n| robots | random | constrained-single | randomized | constrained-randomized | "
               "on cycles (mean) | iterations rnd / con (mean) | plans made rnd / con (mean, shared cache) | "
               "robot alone: median / max CPU [s] (unsolved) | constrained-randomized: median CPU [s] | "
               "its plans: median / max CPU [s] | of its wall time in plans | re-check failures | its plans not solved, by status |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (int n : o.sizes) {
          if (!cells[ri].count({e, n})) continue;
          const Cell& c = cells[ri].at({e, n});
          std::vector<double> cyc, it_r, it_c, pm_r, pm_c, t_c, share, plan_cpu;
          int refail = 0;
          for (int k = 0; k < kNumStrategies; ++k)
            for (const Run& r : c.runs[k]) refail += r.found && !r.reverified;
          for (const Run& r : c.runs[3]) {
            cyc.push_back(r.on_cycle), it_c.push_back(r.iterations), pm_c.push_back(r.plans_made), t_c.push_back(r.cpu);
            share.push_back(r.seconds > 0 ? r.plan_seconds / r.seconds : 0);
            plan_cpu.insert(plan_cpu.end(), r.plan_cpu.begin(), r.plan_cpu.end());
          }
          for (const Run& r : c.runs[2]) it_r.push_back(r.iterations), pm_r.push_back(r.plans_made);
          out << "| " << n;
          for (int k = 0; k < kNumStrategies; ++k) out << " | " << fmt(percent(c.runs[k]), 0);
          out << " | " << fmt(mean(cyc)) << " | " << fmt(mean(it_r)) << " / " << fmt(mean(it_c)) << " | " << fmt(mean(pm_r))
              << " / " << fmt(mean(pm_c)) << " | " << fmt(median(c.independent_plan_cpu), 2) << " / "
              << fmt(c.independent_plan_cpu.empty() ? std::nan("")
                                                    : *std::max_element(c.independent_plan_cpu.begin(), c.independent_plan_cpu.end()),
                     2)
              << " (" << c.unsolved_alone << ") | "
              << fmt(median(t_c), 1) << " | " << fmt(median(plan_cpu), 3) << " / "
              << fmt(plan_cpu.empty() ? std::nan("") : *std::max_element(plan_cpu.begin(), plan_cpu.end()), 2) << " | "
              << fmt(100 * mean(share), 0) << " % | " << refail << " | ";
          std::map<std::string, int> failures;
          for (const Run& r : c.runs[3])
            for (const auto& [why, count] : r.failures) failures[why] += count;
          for (const auto& [why, count] : failures) out << why << " " << count << "; ";
          out << "|\n";
        }
        out << "\n";
        if (o.match_tries > 0) {
          out << "Iterations for the unconstrained search (maxTries = " << o.match_tries << ") to solve as many instances as "
              << "the constrained search (section 4.3):\n\n| robots | constrained: solved, mean iterations | "
                 "unconstrained: budget that matches | ratio |\n|---|---|---|---|\n";
          for (int n : o.sizes) {
            if (!cells[ri].count({e, n})) continue;
            const Cell& c = cells[ri].at({e, n});
            std::vector<double> it_c;
            int solved = 0;
            for (const Run& r : c.runs[3]) it_c.push_back(r.iterations), solved += r.found;
            const int budget = matching_budget(c);
            out << "| " << n << " | " << solved << ", " << fmt(mean(it_c)) << " | "
                << (budget < 0 ? std::string("not within ") + std::to_string(o.match_tries * (1 + o.max_flips))
                               : std::to_string(budget))
                << " | " << (budget < 0 ? "–" : fmt(budget / mean(it_c))) << " |\n";
          }
          out << "\n";
        }
      }
    }
    if (!o.plot.empty()) {
      plot(o.plot, names, o.sizes, cells[0]);
      out << "plot: " << o.plot << " (rule " << to_string(rules[0]) << ")\n\n";
    }
    };
    for (int n : o.sizes)
      for (size_t ri = 0; ri < rules.size(); ++ri)
        for (size_t e = 0; e < envs.size(); ++e) {
          Cell& cell = cells[ri][{e, n}];
          std::mt19937_64 rng(o.seed * 7919 + e * 104729 + static_cast<std::uint64_t>(n));
          for (int i = 0; i < o.instances; ++i) {
            const Scene s = make_instance(envs[e], grids[e], n, o.conflict_distance + 2 * radius, rng, o.goal_rule);
            if (!o.only_instances.empty() &&
                std::find(o.only_instances.begin(), o.only_instances.end(), i + 1) == o.only_instances.end())
              continue;
            run_instance(s, o, rules[ri], o.seed + static_cast<std::uint64_t>(i), cell);
            std::cerr << "bench-teams: " << names[e] << " n=" << n << " instance " << i + 1 << ":";  // progress
            for (int k = 0; k < kNumStrategies; ++k) std::cerr << " " << (cell.runs[k].empty() ? std::string("-") : std::to_string(cell.runs[k].back().found));
            std::cerr << " (" << fmt(since(start), 0) << " s so far)\n";
          }
          std::cerr << "bench-teams: " << to_string(rules[ri]) << " " << names[e] << " n=" << n << ": ";
          for (int k = 0; k < kNumStrategies; ++k) std::cerr << fmt(percent(cell.runs[k]), 0) << "% ";
          std::cerr << "(" << fmt(since(start), 0) << " s so far)\n";
          if (!o.markdown.empty()) {
            std::ofstream md(o.markdown);
            report(md);
          }
        }
    std::ostream& out = std::cout;
    report(out);
    if (o.improve_robots > 0) {  // section 4.4: hill climbing on one team of --improve-scene
      std::mt19937_64 rng(o.seed * 31337);
      Scene climb_env = o.improve_scene.empty() ? envs.front() : load_scene(o.improve_scene);
      climb_env.parameters.planner = o.planner;
      const FreeGrid climb_grid = o.improve_scene.empty() ? grids.front() : free_grid(climb_env, 0.1, 0.05);
      for (int attempt = 0; attempt < 20; ++attempt) {
        const Scene s = make_instance(climb_env, climb_grid, o.improve_robots, o.conflict_distance + 2 * radius, rng, o.goal_rule);
        TeamProblem problem{&s, {}};
        for (int t = 0; t < o.improve_robots; ++t) problem.tasks.push_back(t);
        const TeamOptions options = team_options(s, rules.front(), o);
        PlanCache cache;
        PrioritySearchOptions search;
        search.strategy = PrioritySearch::ConstrainedRandomized;
        search.seed = o.seed;
        search.conflict_distance = o.conflict_distance;
        const auto t0 = Clock::now();
        const PrioritySearchResult r = search_priorities(problem, search, options, cache);
        if (!r.found) {
          out << "hill climb: instance " << attempt + 1 << " of " << o.improve_robots << " robots not solved by the "
              << "constrained search (" << fmt(since(t0), 0) << " s); drawing another\n";
          continue;
        }
        ImproveOptions improve;
        improve.iterations = o.improve_iterations;
        improve.seed = o.seed;
        std::cerr << "bench-teams: hill climb: " << o.improve_robots << " robots solved by the constrained search after "
                  << r.iterations << " orders (" << fmt(since(t0), 0) << " s, " << cache.plans_made()
                  << " plans made); climbing\n";
        const double climb_cpu0 = cpu_now();
        const ImproveResult best = improve_priorities(problem, r.best, improve, options, cache);
        std::cerr << "bench-teams: hill climb: " << fmt(cpu_now() - climb_cpu0, 1) << " s CPU for "
                  << best.best_costs.size() << " iterations\n";
        const double before = team_path_length(r.best);
        out << "hill climb (section 4.4), " << climb_env.name << ", " << o.improve_robots << " robots, "
            << o.improve_iterations << " iterations: team path length " << fmt(before, 2) << " m → "
            << fmt(best.best_cost, 2) << " m (" << fmt(100 * (best.best_cost - before) / before, 1) << " %), "
            << cache.plans_made() << " plans made, " << cache.plans_reused() << " reused, " << fmt(since(t0), 0)
            << " s; re-check " << (reverify(problem, best.best, o.verify_precision) ? "ok" : "FAILED")
            << "\nbest cost after each iteration:";
        for (double c : best.best_costs) out << " " << fmt(c, 2);
        out << "\n";
        break;
      }
    }
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
