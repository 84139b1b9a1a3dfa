// `tvplan plan` for a team of robots (seed 001: prioritised planning and the search for
// priority schemes, teams/teams.h) and `tvplan verify` with one trajectory per robot.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/outputs.h"
#include "dkp/dkp.h"
#include "io/io.h"
#include "moving_bodies/moving_bodies.h"
#include "render/render.h"
#include "teams/teams.h"

namespace tvplan::cli {
namespace fs = std::filesystem;

namespace {

const Task& task_of(const Scene& scene, int task) { return scene.tasks[static_cast<size_t>(task)]; }
const RobotModel& robot_of(const Scene& scene, int task) {
  return scene.robots[static_cast<size_t>(task_of(scene, task).robot)];
}

/// The file-name label of a robot: characters other than letters, digits, '-', '_', '.' as '_'.
std::string label(std::string name) {
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return name;
}

/// The order from --priorities (robot names, highest first).
std::vector<int> order_from_names(const Scene& scene, const std::vector<int>& tasks, const std::vector<std::string>& names) {
  std::vector<int> order;
  for (const std::string& name : names) {
    int member = -1;
    for (size_t m = 0; m < tasks.size(); ++m)
      if (robot_of(scene, tasks[m]).name == name) member = static_cast<int>(m);
    if (member < 0) throw InputError("--priorities: '" + name + "' is not a robot of the team");
    if (std::find(order.begin(), order.end(), member) != order.end())
      throw InputError("--priorities: robot '" + name + "' is named twice (an order cannot put it before itself)");
    order.push_back(member);
  }
  if (order.size() != tasks.size())
    throw InputError("--priorities: names " + std::to_string(order.size()) + " of the team's " +
                     std::to_string(tasks.size()) + " robots; name every robot once");
  return order;
}

/// The order from the tasks' `priority` attributes (higher first), or file order without them.
std::vector<int> order_from_file(const Scene& scene, const std::vector<int>& tasks) {
  std::vector<int> order(tasks.size());
  for (size_t m = 0; m < tasks.size(); ++m) order[m] = static_cast<int>(m);
  int with = 0;
  for (int t : tasks) with += task_of(scene, t).priority.has_value();
  if (with == 0) return order;
  std::map<int, int> seen;  // priority → line
  for (int t : tasks) {
    const Task& task = task_of(scene, t);
    if (!task.priority)
      throw InputError(scene.source_file, task.source_line,
                       "task '" + task.name + "' has no priority while others of the team have one: give every task one");
    const auto [it, fresh] = seen.emplace(*task.priority, task.source_line);
    if (!fresh)
      throw InputError(scene.source_file, task.source_line,
                       "priority=\"" + std::to_string(*task.priority) + "\" is also the priority of the task on line " +
                           std::to_string(it->second) + ": the order would be cyclic (each before the other)");
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return *task_of(scene, tasks[static_cast<size_t>(a)]).priority > *task_of(scene, tasks[static_cast<size_t>(b)]).priority;
  });
  return order;
}

PrioritySearch parse_search(const std::optional<std::string>& s) {
  if (!s || *s == "fixed") return PrioritySearch::Fixed;
  if (*s == "random") return PrioritySearch::Random;
  if (*s == "constrained-single") return PrioritySearch::ConstrainedSingle;
  if (*s == "randomized") return PrioritySearch::Randomized;
  return PrioritySearch::ConstrainedRandomized;
}

/// `stop` bounds the team run as a whole (--time-limit, counted from the start of the run, and
/// the signals): every robot's plan, the search and the pictures end at one deadline, so each
/// plan gets what the robots planned before it have left.
TeamOptions team_options(const PlanCommandOptions& o, const Scene& scene, const TerminationCondition& stop) {
  TeamOptions options;
  options.rule = o.team.rule && *o.team.rule == "seed001" ? TeamRule::Seed001 : TeamRule::Revised;
  options.solve.parameters = scene.parameters;
  options.solve.threads = o.threads > 0 ? o.threads : default_threads();
  options.solve.sample_dt = o.dt;
  options.solve.search.max_restarts = o.restarts;
  options.solve.search.restart_other_order = o.restarts > 0;
  options.solve.search.explore_on_stall = o.explore;
  if (o.initial) parse_initial_trajectory(*o.initial, options.initial);  // checked by the option's IsMember
  options.space_time_where_blocked = o.team.space_time_start;
  options.solve.search.termination = stop;
  options.dkp = dkp_parameters(scene.parameters.dkp_mode);  // used with --planner dkp (issue 15)
  return options;
}

nlohmann::json violation_json(const Violation& v) {
  return {{"kind", to_string(v.kind)}, {"t", v.t}, {"message", v.message}};
}

/// One robot's entry of the summary.
nlohmann::json member_json(const Scene& scene, const std::vector<int>& tasks, const TeamSolution& best, size_t m,
                           const std::string& csv, const std::string& bp) {
  const MemberPlan& plan = best.plans[m];
  const int rank = static_cast<int>(std::find(best.order.begin(), best.order.end(), static_cast<int>(m)) - best.order.begin());
  nlohmann::json j = {{"robot", robot_of(scene, tasks[m]).name}, {"task", task_of(scene, tasks[m]).name},
                      {"rank", rank}, {"planned", plan.solution != nullptr}};
  if (!plan.solution) return j;
  const Solution& s = *plan.solution;
  double c = 0, t = 0, l = 0;
  for (const auto& r : s.plan.section_ratings) c = std::max(c, r.collision), t = std::max(t, r.torque), l = std::max(l, r.limits);
  j.update({{"status", status_text(s)}, {"solved", s.solved()}, {"plan_seconds", plan.seconds}, {"reused", plan.reused},
            {"base_points", s.plan.base_points.points.size()},
            {"ratings", {{"collision", c}, {"torque", t}, {"limits", l}, {"worst_section", s.plan.worst_rating}}},
            {"outputs", {{"trajectory", csv}, {"base_points", bp}}}});
  if (!s.plan.message.empty()) j["message"] = s.plan.message;  // why a start or goal was refused
  if (!s.samples.t.empty()) j["arrival_s"] = s.samples.t.back();  // DKP: its earliest arrival (issue 15)
  if (!best.verification.members.empty()) {
    nlohmann::json v = nlohmann::json::array();
    for (const Violation& x : best.verification.members[m].violations) v.push_back(violation_json(x));
    j["team_verification"] = {{"ok", best.verification.members[m].ok}, {"violations", v}};
  }
  return j;
}

nlohmann::json search_json(const Scene& scene, const std::vector<int>& tasks, const PrioritySearchResult& r,
                           const PlanCache& cache) {
  auto name = [&](int m) { return robot_of(scene, tasks[static_cast<size_t>(m)]).name; };
  auto names = [&](const std::vector<int>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (int m : v) a.push_back(name(m));
    return a;
  };
  nlohmann::json constraints = nlohmann::json::array();
  for (const PriorityConstraint& c : r.constraints) constraints.push_back({name(c.higher), name(c.lower)});
  const double cost = team_path_length(r.best);
  return {{"order", names(r.best.order)}, {"iterations", r.iterations}, {"found", r.found},
          {"replanned_without_refusal", r.replanned_without_refusal},
          {"plans_made", cache.plans_made()}, {"plans_reused", cache.plans_reused()},
          {"team_cost", std::isfinite(cost) ? nlohmann::json(cost) : nlohmann::json(nullptr)},
          {"team_cost_is", "sum of the robots' path lengths in configuration space"},
          {"constraints", constraints}, {"r1", names(r.split.r1)}, {"r2", names(r.split.r2)},
          {"on_cycle", names(r.split.on_cycle)}};
}

/// The hill climb of section 4.4 on a solved search result (replacing its best), as JSON; null
/// when not asked for or nothing was solved.
nlohmann::json improve(const TeamProblem& problem, int iterations, std::uint64_t seed, const TeamOptions& options,
                       PlanCache& cache, PrioritySearchResult& r) {
  if (iterations <= 0 || !r.best.solved()) return nullptr;
  ImproveOptions improve;
  improve.iterations = iterations;
  improve.seed = seed;
  const double start = team_path_length(r.best);
  ImproveResult climbed = improve_priorities(problem, r.best, improve, options, cache);
  r.best = std::move(climbed.best);
  return {{"iterations", iterations}, {"start_cost", start}, {"best_cost", climbed.best_cost},
          {"best_costs", climbed.best_costs}};
}

void print_team_outcome(const Scene& scene, const std::vector<int>& tasks, const PrioritySearchResult& r,
                        const PlanCache& cache, const fs::path& summary) {
  std::cout << scene.name << ": team of " << tasks.size() << " " << (r.best.solved() ? "solved" : "NOT solved")
            << " with order";
  for (int m : r.best.order) std::cout << " " << robot_of(scene, tasks[static_cast<size_t>(m)]).name;
  std::cout << " (" << r.iterations << " order(s) tried, " << cache.plans_made() << " plans made, "
            << cache.plans_reused() << " reused)\n";
  for (size_t m = 0; m < tasks.size(); ++m) {
    const MemberPlan& p = r.best.plans[m];
    std::cout << "  " << robot_of(scene, tasks[m]).name << ": " << (p.solution ? status_text(*p.solution) : "not planned")
              << (p.solution ? " in " + std::to_string(p.seconds) + " s" : "") << "\n";
  }
  const TeamVerification& v = r.best.verification;
  if (v.first_member >= 0)
    std::cout << "  VIOLATION (" << to_string(v.first.kind) << ") of "
              << robot_of(scene, tasks[static_cast<size_t>(v.first_member)]).name << " at t = " << v.first.t
              << " s: " << v.first.message << "\n";
  std::cout << "  wrote " << summary.string() << " and the robots' trajectories\n";
}

/// Per member, the trajectory the pictures show: its plan's samples, else (not planned, or no
/// samples) resting at its start from its start time.
std::vector<SampledTrajectory> picture_trajectories(const Scene& scene, const std::vector<int>& tasks, const TeamSolution& best) {
  std::vector<SampledTrajectory> out(tasks.size());
  for (size_t m = 0; m < tasks.size(); ++m) {
    const MemberPlan& plan = best.plans[m];
    if (plan.solution && !plan.solution->samples.t.empty()) {
      out[m] = plan.solution->samples;
      continue;
    }
    const Task& task = task_of(scene, tasks[m]);
    out[m].t = {task.t_start};
    TrajectoryState rest;
    rest.q = task.q_start;
    rest.qd = Eigen::VectorXd::Zero(task.q_start.size());
    rest.qdd = rest.qd;
    out[m].states = {rest};
  }
  return out;
}

/// The constraint graph's content: the search's constraints, or for strategies that need none,
/// those of the robots planned alone (plans made in a copy of the cache, so that the summary's
/// counts stay the search's).
ConstraintGraphView constraint_view(const TeamProblem& problem, const PrioritySearchResult& r, double conflict_distance,
                                    const TeamOptions& options, const PlanCache& cache) {
  std::vector<PriorityConstraint> constraints = r.constraints;
  ConstraintSplit split = r.split;
  std::string note = "from the search's robots planned alone";
  if (r.constraints.empty() && r.split.r1.empty() && r.split.on_cycle.empty()) {
    PlanCache scratch = cache;
    constraints = priority_constraints(problem, plan_independently(problem, options, scratch), conflict_distance,
                                       options.rule);
    split = split_constraints(static_cast<int>(problem.tasks.size()), constraints);
    note = "from the robots planned alone (the search used none)";
  }
  std::ostringstream d;
  d << conflict_distance;
  ConstraintGraphView g;
  for (int t : problem.tasks) g.names.push_back(robot_of(*problem.scene, t).name);
  for (const PriorityConstraint& c : constraints) g.constraints.push_back({c.higher, c.lower});
  g.on_cycle = split.on_cycle;
  g.order = r.best.order;
  g.note = note + ", conflict distance " + d.str() + " m";
  return g;
}

const char* const kTeamPictures[] = {"-scene.png", "-paths.png", "-constraints.png"};

/// <scene>-scene.png (every robot in its colour), and for a team of planar robots
/// <scene>-paths.png (top view, time as colour) and <scene>-constraints.png (seed 001, section
/// 3.2); returns their final paths. Stops (Terminated) once `stop` says so.
std::vector<std::string> write_team_pictures(const TeamProblem& problem, const PrioritySearchResult& r,
                                             double conflict_distance, const TeamOptions& options, const PlanCache& cache,
                                             const RenderOptions& render, StagedOutputs& out, const TerminationCondition& stop) {
  const Scene& scene = *problem.scene;
  const std::vector<SampledTrajectory> trajectories = picture_trajectories(scene, problem.tasks, r.best);
  std::vector<RobotMotionView> views;
  bool planar = true;
  for (size_t m = 0; m < problem.tasks.size(); ++m) {
    views.push_back({&robot_of(scene, problem.tasks[m]), &trajectories[m]});
    planar = planar && is_planar_robot(*views.back().robot);
  }
  std::vector<std::string> written;
  StripOptions strip = strip_options(scene, render);
  strip.termination = &stop;
  strip.title = scene.name + " — the team's motion";
  render_scene_strip(scene, views, strip, out.path(scene.name + kTeamPictures[0]).string());
  written.push_back(out.final_path(scene.name + kTeamPictures[0]).string());
  if (!planar) return written;
  TeamPathsOptions paths;
  paths.termination = &stop;
  render_team_paths(scene, views, paths, out.path(scene.name + kTeamPictures[1]).string());
  written.push_back(out.final_path(scene.name + kTeamPictures[1]).string());
  const ConstraintGraphView graph = constraint_view(problem, r, conflict_distance, options, cache);
  if (stop()) throw Terminated();
  ConstraintGraphOptions graph_options;
  graph_options.title = scene.name + " \u2014 priority constraints";
  render_constraint_graph(graph, graph_options, out.path(scene.name + kTeamPictures[2]).string());
  written.push_back(out.final_path(scene.name + kTeamPictures[2]).string());
  return written;
}

/// The team's pictures, or none with a note when the time limit cut them (the set is complete
/// or absent, as for a single run); a signal throws Interrupted.
std::vector<std::string> team_pictures(const TeamProblem& problem, const PrioritySearchResult& r, double conflict_distance,
                                       const TeamOptions& options, const PlanCache& cache, const RenderOptions& render,
                                       StagedOutputs& out, const TerminationCondition& stop, std::string& note) {
  try {
    if (stop()) throw Terminated();
    return write_team_pictures(problem, r, conflict_distance, options, cache, render, out, stop);
  } catch (const Terminated&) {
    throw_if_interrupted();
    std::error_code ec;
    for (const char* suffix : kTeamPictures) fs::remove(out.path(problem.scene->name + suffix), ec);
    note = "pictures skipped: the time limit was reached";
    return {};
  }
}

/// A file named as tvplan names another robot's trajectory (<scene>.<robot>.csv) in a robot's
/// place is bad input: robots of one model would read it without complaint.
void check_file_names(const Scene& scene, const std::vector<int>& tasks, const std::vector<std::string>& files) {
  for (size_t m = 0; m < tasks.size(); ++m) {
    const std::string stem = fs::path(files[m]).stem().string();
    for (size_t k = 0; k < tasks.size(); ++k) {
      const std::string suffix = "." + label(robot_of(scene, tasks[k]).name);
      const bool named = stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0;
      if (k != m && named)
        throw InputError(files[m], 0, "named as robot '" + robot_of(scene, tasks[k]).name +
                                          "'s trajectory, but given in the place of robot '" +
                                          robot_of(scene, tasks[m]).name + "' (give one CSV per robot in the scene's order)");
    }
  }
}

/// A team planned by DKP: member task `t`'s robot must be flat (planar_robot), else the
/// InputError names the robot and the task's line.
void refuse_non_flat_member(const Scene& scene, int t) {
  try {
    (void)planar_robot(scene, t);
  } catch (const InputError& e) {
    const Task& task = task_of(scene, t);
    throw InputError(scene.source_file, task.source_line,
                     "team plan with --planner dkp: robot '" + robot_of(scene, t).name + "' of task '" + task.name +
                         "' is not a flat robot DKP can plan: " + e.message());
  }
}

}  // namespace

std::vector<int> team_tasks(const Scene& scene, const PlanCommandOptions& o) {
  std::vector<int> tasks, first(scene.robots.size(), -1);
  if (scene.robots.size() < 2 || o.task_given) {
    if (o.team.requested())
      throw InputError(scene.source_file, 0,
                       o.task_given ? "team options with --task: a single task is planned alone"
                                    : "team options need a scene with several robots");
    return {};
  }
  for (int t = 0; t < static_cast<int>(scene.tasks.size()); ++t) {
    const Task& task = task_of(scene, t);
    int& f = first[static_cast<size_t>(task.robot)];
    if (f < 0) {
      f = t;
      tasks.push_back(t);
      continue;
    }
    if (!o.team.requested()) return {};  // several tasks per robot: task by task
    throw InputError(scene.source_file, task.source_line,
                     "team plan: robot '" + scene.robots[static_cast<size_t>(task.robot)].name +
                         "' has a second task '" + task.name + "' (the first on line " +
                         std::to_string(task_of(scene, f).source_line) + "); a team plan takes one task per robot");
  }
  if (tasks.size() < 2) {
    if (o.team.requested()) throw InputError(scene.source_file, 0, "team options need tasks for at least two robots");
    return {};
  }
  // A team is planned by the base-point planner with fixed goal times and rest at both ends
  // (seed 001's scheme over chapter 8's search); a task it would silently plan as something else
  // is refused, so that a team trajectory never misses a via or a window it was given.
  for (int t : tasks) {
    const Task& task = task_of(scene, t);
    const std::string at = "team plan: task '" + task.name + "' ";
    if (!task.timing.fixed())
      throw InputError(scene.source_file, task.source_line,
                       at + "has a goal window, a moving goal or via points, which team planning does not support yet; "
                            "give it a fixed goal time, or plan it alone with --task");
    if (!task.at_rest_at_both_ends())
      throw InputError(scene.source_file, task.source_line,
                       at + "gives a start or goal velocity; a team is planned from rest to rest");
  }
  // Issue 15: with --planner dkp every member is planned by DKP, which takes flat robots only.
  if (scene.parameters.planner == PlannerKind::Dkp)
    for (int t : tasks) refuse_non_flat_member(scene, t);
  return tasks;
}

std::vector<Obstacle> other_robots_at_rest(const Scene& scene, int task) {
  std::vector<Obstacle> bodies;
  std::vector<char> placed(scene.robots.size(), 0);
  placed[static_cast<size_t>(task_of(scene, task).robot)] = 1;
  for (const Task& t : scene.tasks) {
    if (placed[static_cast<size_t>(t.robot)]) continue;
    placed[static_cast<size_t>(t.robot)] = 1;
    const std::vector<Obstacle> b = robot_at_rest_bodies(scene, t.robot, t.q_start);
    bodies.insert(bodies.end(), b.begin(), b.end());
  }
  return bodies;
}

int run_team_plan(const PlanCommandOptions& o, const Scene& scene, const std::vector<int>& tasks) {
  const TeamProblem problem{&scene, tasks};
  PrioritySearchOptions search;
  search.strategy = parse_search(o.team.search);
  search.initial_order = o.team.priorities.empty() ? order_from_file(scene, tasks) : order_from_names(scene, tasks, o.team.priorities);
  search.max_tries = o.team.max_tries;
  search.max_flips = o.team.max_flips;
  search.seed = scene.parameters.seed;
  search.conflict_distance = o.team.conflict_distance;
  // --time-limit bounds the whole team run, from here: the search, the hill climb, the
  // verification and the pictures.
  const TerminationCondition stop =
      TerminationCondition::either(signal_termination(), TerminationCondition::after(scene.parameters.time_limit));
  const TeamOptions options = team_options(o, scene, stop);
  StagedOutputs out(o.out_dir.empty() ? fs::path("out") / scene.name : fs::path(o.out_dir));
  set_phase("planning the team");
  PlanCache cache;
  PrioritySearchResult r = search_priorities(problem, search, options, cache);
  throw_if_interrupted();
  nlohmann::json improvement = improve(problem, o.team.improve, search.seed, options, cache, r);
  set_phase("writing the trajectories");
  nlohmann::json robots = nlohmann::json::array();
  for (size_t m = 0; m < tasks.size(); ++m) {
    const RobotModel& robot = robot_of(scene, tasks[m]);
    const std::string stem = scene.name + "." + label(robot.name);
    const MemberPlan& plan = r.best.plans[m];
    if (plan.solution) {
      write_file_atomically(out.path(stem + ".csv").string(),
                            [&](std::ostream& f) { write_trajectory_csv(f, robot, plan.solution->samples); });
      write_file_atomically(out.path(stem + ".basepoints.csv").string(),
                            [&](std::ostream& f) { write_basepoints_csv(f, robot, plan.solution->plan.base_points); });
    }
    robots.push_back(member_json(scene, tasks, r.best, m, out.final_path(stem + ".csv").string(),
                                 out.final_path(stem + ".basepoints.csv").string()));
  }
  nlohmann::json search_summary = search_json(scene, tasks, r, cache);  // before the pictures' plans
  set_phase("drawing the pictures");
  std::string note;
  std::vector<std::string> pictures;
  if (o.render.enabled)
    pictures = team_pictures(problem, r, search.conflict_distance, options, cache, o.render, out, stop, note);
  nlohmann::json summary = {{"tvplan_version", TVPLAN_VERSION}, {"scene", o.scene}, {"team", true},
                            {"planner", scene.parameters.planner == PlannerKind::Dkp ? "dkp" : "base_points"},
                            {"rule", to_string(options.rule)}, {"strategy", to_string(search.strategy)},
                            {"max_tries", search.max_tries}, {"max_flips", search.max_flips},
                            {"conflict_distance_m", search.conflict_distance}, {"seed", search.seed},
                            {"initial", to_string(options.initial)},
                            {"space_time_start", options.space_time_where_blocked},
                            {"solved", r.best.solved()}, {"robots", robots},
                            {"time_limit_s", std::isfinite(scene.parameters.time_limit) ? nlohmann::json(scene.parameters.time_limit)
                                                                                         : nlohmann::json(nullptr)},
                            {"time_limit_is", "for the whole team run; each robot's plan gets what is left"},
                            {"pictures", pictures}};
  if (!note.empty()) summary["pictures_note"] = note;
  summary.update(search_summary);
  if (!improvement.is_null()) summary["improvement"] = improvement;
  summary["verification"] = {{"ok", r.best.verification.ok}, {"ran", r.best.all_planned_solved}};
  if (r.best.verification.first_member >= 0)
    summary["verification"]["first"] = violation_json(r.best.verification.first);
  const fs::path summary_path = out.final_path(scene.name + ".summary.json");
  write_file_atomically(out.path(scene.name + ".summary.json").string(), [&](std::ostream& f) { f << summary.dump(2) << "\n"; });
  throw_if_interrupted();
  out.commit();
  print_team_outcome(scene, tasks, r, cache, summary_path);
  for (const std::string& p : pictures) std::cout << "  wrote " << p << "\n";
  if (!note.empty()) std::cout << "  " << note << "\n";
  return r.best.solved() ? kExitOk : kExitNotSolved;
}

int run_team_verify(const VerifyOptions& o) {
  set_phase("verifying the team");
  Scene scene = load_scene(o.scene);
  if (o.overrides.precision) scene.parameters.precision = *o.overrides.precision;
  if (o.overrides.planner) scene.parameters.planner = *o.overrides.planner == "dkp" ? PlannerKind::Dkp : PlannerKind::BasePoints;
  if (scene.robots.size() < 2)
    throw InputError(scene.source_file, scene.robots.empty() ? 0 : scene.robots[0].source_line,
                     std::to_string(1 + o.team_trajectories.size()) +
                         " trajectory files for a scene with one robot (verify takes one CSV per robot; the "
                         "base-point file is not a trajectory)");
  PlanCommandOptions team_request;
  team_request.team.search = "fixed";  // bad input if the scene is no team
  const std::vector<int> tasks = team_tasks(scene, team_request);
  std::vector<std::string> files{o.trajectory};
  files.insert(files.end(), o.team_trajectories.begin(), o.team_trajectories.end());
  if (files.size() != tasks.size())
    throw InputError(scene.source_file, 0, std::to_string(files.size()) + " trajectory files for a team of " +
                                               std::to_string(tasks.size()) + " robots (one CSV per robot, in the scene's order)");
  check_file_names(scene, tasks, files);
  std::vector<SampledTrajectory> samples;
  for (size_t m = 0; m < tasks.size(); ++m) samples.push_back(read_trajectory_csv(files[m], robot_of(scene, tasks[m])));
  std::vector<const SampledTrajectory*> pointers;
  for (const auto& s : samples) pointers.push_back(&s);
  tvplan::VerifyOptions options;
  options.precision = scene.parameters.precision;
  options.trajectory_type = scene.parameters.trajectory_type;
  const TeamVerification v = verify_team(scene, tasks, pointers, options);
  for (size_t m = 0; m < tasks.size(); ++m) {
    const VerifyResult& r = v.members[m];
    std::cout << files[m] << " (robot '" << robot_of(scene, tasks[m]).name << "'): " << r.samples << " samples, "
              << r.intervals_checked << " intervals proven free of the obstacles and the other robots"
              << (r.ok ? "" : ", " + std::to_string(r.violations.size()) + " kind(s) of violation") << "\n";
    for (const Violation& x : r.violations)
      std::cout << "  VIOLATION (" << to_string(x.kind) << ") at t = " << x.t << " s: " << x.message << "\n";
  }
  if (v.first_member >= 0)
    std::cout << "first violation: robot '" << robot_of(scene, tasks[static_cast<size_t>(v.first_member)]).name
              << "' at t = " << v.first.t << " s: " << v.first.message << "\n";
  std::cout << (v.ok ? "team valid\n" : "team INVALID\n");
  return v.ok ? kExitOk : kExitNotSolved;
}

}  // namespace tvplan::cli
