// Prioritised planning of a team in one order (seed 001, section 2.2), with the plan cache.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>
#include <tuple>

#include "collision/collision.h"
#include "kinematics/kinematics.h"
#include "moving_bodies/moving_bodies.h"
#include "planner/planner.h"
#include "rating/collision_rating.h"
#include "teams/teams.h"

namespace tvplan {

const char* to_string(TeamRule rule) {
  switch (rule) {
    case TeamRule::Seed001: return "seed001";
    case TeamRule::Revised: return "revised";
  }
  return "?";
}

const MemberPlan* PlanCache::find(const std::string& key) {
  const auto it = plans_.find(key);
  if (it == plans_.end()) return nullptr;
  ++reused_;
  return &it->second;
}

int PlanCache::add(const std::string& key, MemberPlan plan) {
  ++made_;
  seconds_ += plan.seconds;
  plans_[key] = std::move(plan);
  const int id = static_cast<int>(ids_.size());
  ids_[key] = id;
  return id;
}

namespace {

const Task& member_task(const TeamProblem& problem, int member) {
  return problem.scene->tasks[static_cast<size_t>(problem.tasks[static_cast<size_t>(member)])];
}

/// Throws InputError unless the members are tasks of distinct robots and `order` a permutation.
void check_team(const TeamProblem& problem, const std::vector<int>& order) {
  const Scene& scene = *problem.scene;
  std::vector<int> first_task(scene.robots.size(), -1);
  for (int task : problem.tasks) {
    if (task < 0 || task >= static_cast<int>(scene.tasks.size()))
      throw InputError(scene.source_file, 0, "team: task index " + std::to_string(task) + " out of range");
    const Task& t = scene.tasks[static_cast<size_t>(task)];
    int& first = first_task[static_cast<size_t>(t.robot)];
    if (first >= 0)
      throw InputError(scene.source_file, t.source_line,
                       "team plan: robot '" + scene.robots[static_cast<size_t>(t.robot)].name + "' has a second task '" +
                           t.name + "' (the first: line " +
                           std::to_string(scene.tasks[static_cast<size_t>(first)].source_line) + ")");
    first = task;
  }
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  bool permutation = sorted.size() == problem.tasks.size();
  for (size_t i = 0; permutation && i < sorted.size(); ++i) permutation = sorted[i] == static_cast<int>(i);
  if (!permutation) throw InputError(scene.source_file, 0, "team: the order is not a permutation of the team's robots");
}

/// The cache key of member `m` planned after `higher` (members with their plans' ids): the plan
/// is a function of these alone, since the moving bodies are built in member order, and of the
/// rule and whether the A*'s verdict may refuse it (one-order strategies search instead).
std::string plan_key(int m, const std::vector<std::pair<int, int>>& higher, TeamRule rule, bool refuse = true) {
  std::string key = "m" + std::to_string(m) + ";";
  for (const auto& [member, id] : higher) key += std::to_string(member) + "#" + std::to_string(id) + ",";
  switch (rule) {
    case TeamRule::Seed001: break;
    case TeamRule::Revised: key += ";revised"; break;
  }
  if (!refuse) key += ";searched";
  return key;
}

/// The bodies member `m` avoids: the planned members following their trajectories and, in the
/// revised rule, the members not yet planned resting at their starts; in member order.
std::vector<Obstacle> bodies_for(const TeamProblem& problem, int m, const std::vector<MemberPlan>& plans,
                                 TeamRule rule, std::vector<int>* owners = nullptr) {
  std::vector<Obstacle> bodies;
  for (int k = 0; k < static_cast<int>(problem.tasks.size()); ++k) {
    if (k == m) continue;
    const Task& task = member_task(problem, k);
    const MemberPlan& plan = plans[static_cast<size_t>(k)];
    std::vector<Obstacle> b;
    if (plan.solution)
      b = robot_as_moving_bodies(*problem.scene, task.robot, plan.solution->plan.trajectory);
    else if (rule == TeamRule::Revised)
      b = robot_at_rest_bodies(*problem.scene, task.robot, task.q_start);
    bodies.insert(bodies.end(), b.begin(), b.end());
    if (owners) owners->insert(owners->end(), b.size(), k);
  }
  return bodies;
}

/// The member owning a collision pair's other body (a moving body of `bodies`, owned as
/// `owners` says), or −1 (a static obstacle, a link of the robot itself).
int owner_of(const CollisionWorld& world, const CollisionPair& pair, const std::vector<int>& owners) {
  if (pair.other.kind != BodyId::Kind::Obstacle) return -1;
  const int b = pair.other.index - world.num_scene_obstacles;
  return b < 0 || b >= static_cast<int>(owners.size()) ? -1 : owners[static_cast<size_t>(b)];
}

/// The first instant, every 0.05 s, at which the robot following `trajectory` comes within
/// `precision` of one of the moving bodies added to `world` (make_collision_world's
/// extra obstacles): that body's index among them, or −1 (none). FCL's broad phase keeps it
/// cheap: a small share of a plan. A sampled test, not a proof (the planner's rating is).
struct MovingContact {
  int body = -1;
  double t = 0;
};
MovingContact first_moving_contact(const CollisionWorld& world, const RobotModel& robot, const Trajectory& trajectory,
                                   double precision) {
  CollisionData data = make_collision_data(world);
  KinematicsData kinematics = make_kinematics_data(robot);
  const SampledTrajectory samples = sample_trajectory(trajectory, 0.05);
  for (size_t i = 0; i < samples.states.size(); ++i) {
    forward_kinematics(robot, samples.states[i].q, kinematics);
    place_bodies(world, data, kinematics.X_WL, samples.t[i]);
    for (const CollisionPair& pair : pairs_within_distance(world, data, precision))
      if (pair.other.kind == BodyId::Kind::Obstacle && pair.other.index >= world.num_scene_obstacles)
        return {pair.other.index - world.num_scene_obstacles, samples.t[i]};
  }
  return {};
}

/// Why member m failed, as the member whose body blocked it (TeamSolution::blocked_by): for a
/// start or goal refused, the body its rest collides with first (rest_collision over the
/// task's time); else the first sample of its best trajectory that comes within p of a moving
/// body. A heuristic for the search (which robot to plan after m), not a proof.
std::pair<int, double> blocking_member(const TeamProblem& problem, int m, const Solution& failed,
                                       const std::vector<Obstacle>& bodies, const std::vector<int>& owners,
                                       double precision) {
  if (bodies.empty()) return {-1, 0};
  const Scene& scene = *problem.scene;
  const Task& task = member_task(problem, m);
  const CollisionWorld world = make_collision_world(scene, task.robot, bodies);
  const PlanStatus status = failed.plan.status;
  if (status == PlanStatus::InvalidStart || status == PlanStatus::InvalidGoal) {
    // The rest refused: at the start from the team's first start (start_blocked_before_start) to
    // the planner's start rest; at the goal from the planner's goal rest to the team's last goal.
    double t_begin = task.t_start, t_end = task.t_goal;
    for (int k = 0; k < static_cast<int>(problem.tasks.size()); ++k)
      t_begin = std::min(t_begin, member_task(problem, k).t_start), t_end = std::max(t_end, member_task(problem, k).t_goal);
    const bool start = status == PlanStatus::InvalidStart;
    const auto [ta, tb] = rest_interval(task, scene.parameters, start);
    CollisionRatingData data = make_collision_rating_data(world);
    const SectionCollision c = start ? rest_collision(world, data, task.q_start, std::min(t_begin, ta), tb, precision)
                                     : rest_collision(world, data, task.q_goal, ta, std::max(tb, t_end), precision);
    if (c.status == SectionCollision::Status::Free) return {-1, 0};
    return {owner_of(world, c.pair, owners), c.t};
  }
  // The best trajectory's first instant within p of a moving body (first_moving_contact).
  // Without one (a member refused without a search, refuse_without_space_time_path), the path
  // among the static obstacles: the robot first in its way.
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  std::shared_ptr<const Trajectory> trajectory = failed.plan.trajectory;
  if (!trajectory) {
    const BasePointTrajectory path = static_path_initial(scene, problem.tasks[static_cast<size_t>(m)], scene.parameters);
    if (path.points.size() < 2) return {-1, 0};
    trajectory = make_trajectory(scene.parameters.trajectory_type, path, robot.dofs);
  }
  const MovingContact contact = first_moving_contact(world, robot, *trajectory, precision);
  return contact.body < 0 ? std::make_pair(-1, 0.0) : std::make_pair(owners[static_cast<size_t>(contact.body)], contact.t);
}

/// [s] when the last of the planned members reaches its goal (their bodies rest from then on).
double last_goal_time(const TeamProblem& problem, const std::vector<MemberPlan>& plans) {
  double t = -kInfinity;
  for (int k = 0; k < static_cast<int>(plans.size()); ++k)
    if (plans[static_cast<size_t>(k)].solution) t = std::max(t, member_task(problem, k).t_goal);
  return t;
}

/// A member's goal rest after its goal time (seed 001, section 2.2: a robot that has arrived
/// stays there "for as long as anyone else still moves"): its plan ends at t_goal, so a robot
/// planned before it that passes its goal later makes the order unsolvable, which the plan
/// cannot see and verify_team finds only after every later plan. Tested first, over
/// [t_goal, t_end] (t_end: the last goal time of the members planned) by rest_collision: a
/// collision there (not a mere near pass, which verify_team's finer levels may still prove free)
/// gives an InvalidGoal solution naming the bodies and the time, without a search.
std::optional<Solution> goal_blocked_after_arrival(const PlanningProblem& p, double t_end) {
  const Task& task = p.scene->tasks[static_cast<size_t>(p.task)];
  if (!(t_end > task.t_goal) || p.moving_bodies.empty()) return std::nullopt;
  const CollisionWorld world = make_collision_world(*p.scene, task.robot, p.moving_bodies);
  CollisionRatingData data = make_collision_rating_data(world);
  const SectionCollision rest = rest_collision(world, data, task.q_goal, task.t_goal, t_end, p.scene->parameters.precision);
  if (rest.status != SectionCollision::Status::Collision) return std::nullopt;
  Solution s;
  s.plan.status = PlanStatus::InvalidGoal;
  s.plan.message = "the goal is not free after the goal time, while robots planned before it still move: " + rest.message;
  return s;
}

/// [s] when the first of the planned members starts to move (before it every body rests).
double first_start_time(const TeamProblem& problem, const std::vector<MemberPlan>& plans) {
  double t = kInfinity;
  for (int k = 0; k < static_cast<int>(plans.size()); ++k)
    if (plans[static_cast<size_t>(k)].solution) t = std::min(t, member_task(problem, k).t_start);
  return t;
}

/// A member's start rest before its start time (seed 001, section 2.2: before its start time a
/// robot rests at its start): its plan begins at t_start, so a robot planned before it that
/// drives through its start earlier makes the order unsolvable, which no plan of this member can
/// repair and verify_team finds only after every later plan. Tested first, over
/// [t_begin, t_start] (t_begin: the first start time of the members planned) by rest_collision,
/// as goal_blocked_after_arrival tests the goal: a collision gives an InvalidStart solution
/// naming the bodies and the time, without a search.
std::optional<Solution> start_blocked_before_start(const PlanningProblem& p, double t_begin) {
  const Task& task = p.scene->tasks[static_cast<size_t>(p.task)];
  if (!(t_begin < task.t_start) || p.moving_bodies.empty()) return std::nullopt;
  const CollisionWorld world = make_collision_world(*p.scene, task.robot, p.moving_bodies);
  CollisionRatingData data = make_collision_rating_data(world);
  const SectionCollision rest =
      rest_collision(world, data, task.q_start, t_begin, task.t_start, p.scene->parameters.precision);
  if (rest.status != SectionCollision::Status::Collision) return std::nullopt;
  Solution s;
  s.plan.status = PlanStatus::InvalidStart;
  s.plan.message = "the start is not free before the start time, while robots planned before it already move: " + rest.message;
  return s;
}

/// Member p.task planned by DKP (TeamOptions::dkp) among p.moving_bodies, its goal rest free
/// until t_end; plan_cpu_seconds is DKP's search alone, as solve() counts the base-point search.
Solution dkp_member(const PlanningProblem& p, const TeamOptions& options, double t_end) {
  DkpOptions d;
  d.parameters = options.dkp;
  d.precision = options.solve.parameters.precision;
  d.moving_bodies = p.moving_bodies;
  d.termination = TerminationCondition::either(options.solve.search.termination,
                                               TerminationCondition::after(options.solve.parameters.time_limit));
  d.goal_rest_until = t_end;
  const std::clock_t cpu0 = std::clock();
  const DkpResult result = plan_dkp(*p.scene, p.task, d);
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  Solution s = dkp_solution(*p.scene, p.task, d, result, options.solve.sample_dt);
  s.plan_cpu_seconds = cpu;
  return s;
}

/// Seed 001's verdict (section 2.2) from the space-time A*: it searched its whole grid among the
/// robots planned before and found no way, or the start's neighbours or the goal at the goal
/// time are not free (a heuristic of the grid and its margin, not a proof).
bool no_space_time_way(SpaceTimeOutcome outcome) {
  switch (outcome) {
    case SpaceTimeOutcome::GoalNotFree:
    case SpaceTimeOutcome::StartBlocked:
    case SpaceTimeOutcome::Exhausted: return true;
    case SpaceTimeOutcome::NotRun:
    case SpaceTimeOutcome::Found:
    case SpaceTimeOutcome::ExpansionLimit: return false;
  }
  return false;
}

/// TeamOptions::space_time_where_blocked: the warm start of member p.task is the static path,
/// or, where that path comes within p of a robot planned before it (first_moving_contact), seed
/// 001's A* path in the configuration time-space among them (when the A* finds one; else the
/// static path). The A* is run only where the static path is blocked: elsewhere the static path
/// is the better start (README, "--initial space-time-path"). `st`: what the A* did (NotRun if
/// it was not needed).
BasePointTrajectory static_or_space_time_start(const PlanningProblem& p, const PlannerParameters& parameters,
                                               SpaceTimePathStatistics& st) {
  const Scene& scene = *p.scene;
  const Task& task = scene.tasks[static_cast<size_t>(p.task)];
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  BasePointTrajectory start = static_path_initial(scene, p.task, parameters);
  if (start.points.size() < 2) return start;
  const CollisionWorld world = make_collision_world(scene, task.robot, p.moving_bodies);
  const auto path = make_trajectory(parameters.trajectory_type, start, robot.dofs);
  if (first_moving_contact(world, robot, *path, parameters.precision).body < 0) return start;
  BasePointTrajectory around = space_time_path_initial(scene, p.task, parameters, p.moving_bodies, &st);
  return around.points.empty() ? start : around;
}

/// Member p.task planned by the base-point planner (solve). With the space-time warm start (or
/// the static path with TeamOptions::space_time_where_blocked, where its A* runs), the A* runs
/// here, before solve, so that its verdict can decide (TeamOptions::
/// refuse_without_space_time_path): when it has searched its whole grid among the bodies and
/// found no way (or the start's neighbours or the goal at the goal time are not free), the
/// member is not solved in this order without a base-point search, seed 001's verdict (section
/// 2.2: a robot A* finds no path for fails in that order). Otherwise solve starts from its path
/// (or, when it found none within its bound, from the static path, as solve does itself). The
/// warm starts count in plan_cpu_seconds, as in solve.
Solution base_point_member(const PlanningProblem& p, SolveOptions solve_options, const TeamOptions& options) {
  const bool given = !solve_options.search.initial.points.empty();
  const bool where_blocked = solve_options.initial == InitialTrajectory::StaticPath && options.space_time_where_blocked &&
                             !p.moving_bodies.empty();
  if (given || (solve_options.initial != InitialTrajectory::SpaceTimePath && !where_blocked)) return solve(p, solve_options);
  SpaceTimePathStatistics st;
  const std::clock_t cpu0 = std::clock();
  solve_options.search.initial =
      where_blocked ? static_or_space_time_start(p, solve_options.parameters, st)
                    : space_time_path_initial(*p.scene, p.task, solve_options.parameters, p.moving_bodies, &st);
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  Solution s;
  if (options.refuse_without_space_time_path && no_space_time_way(st.outcome)) {
    s.plan.status = PlanStatus::NotSolved;
    s.plan.message = std::string("no path in the configuration time-space among the robots planned before it (A*: ") +
                     to_string(st.outcome) + " after " + std::to_string(st.expansions) + " expansions)";
  } else {
    if (solve_options.search.initial.points.empty()) solve_options.initial = InitialTrajectory::StaticPath;
    s = solve(p, solve_options);
  }
  s.space_time_path = st;
  s.plan_cpu_seconds += cpu;
  return s;
}

/// Plans member m against `bodies` (or takes the plan from the cache). `t_end`: see
/// goal_blocked_after_arrival.
MemberPlan plan_member(const TeamProblem& problem, int m, std::vector<Obstacle> bodies, const std::string& key,
                       const TeamOptions& options, PlanCache& cache, double t_end = -kInfinity,
                       double t_begin = kInfinity) {
  if (const MemberPlan* cached = cache.find(key)) {
    MemberPlan plan = *cached;
    plan.reused = true;
    return plan;
  }
  const auto t0 = std::chrono::steady_clock::now();
  PlanningProblem p{problem.scene, problem.tasks[static_cast<size_t>(m)], std::move(bodies)};
  MemberPlan plan;
  SolveOptions solve_options = options.solve;
  solve_options.initial = options.initial;
  std::optional<Solution> blocked = start_blocked_before_start(p, t_begin);
  if (!blocked) blocked = goal_blocked_after_arrival(p, t_end);
  if (blocked)
    plan.solution = std::make_shared<const Solution>(std::move(*blocked));
  else if (options.solve.parameters.planner == PlannerKind::Dkp)
    plan.solution = std::make_shared<const Solution>(dkp_member(p, options, t_end));
  else
    plan.solution = std::make_shared<const Solution>(base_point_member(p, solve_options, options));
  plan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  cache.add(key, plan);
  return plan;
}

}  // namespace

std::vector<std::shared_ptr<const Solution>> plan_independently(const TeamProblem& problem, const TeamOptions& options,
                                                                PlanCache& cache) {
  std::vector<std::shared_ptr<const Solution>> out;
  for (int m = 0; m < static_cast<int>(problem.tasks.size()); ++m)
    out.push_back(plan_member(problem, m, {}, plan_key(m, {}, TeamRule::Seed001), options, cache).solution);
  return out;
}

TeamSolution plan_team(const TeamProblem& problem, const std::vector<int>& order, const TeamOptions& options,
                       PlanCache& cache) {
  check_team(problem, order);
  TeamSolution result;
  result.order = order;
  result.plans.resize(problem.tasks.size());
  std::vector<std::pair<int, int>> higher;  // (member, plan id), ascending by member
  for (int m : order) {
    const std::string key = plan_key(m, higher, options.rule, options.refuse_without_space_time_path);
    MemberPlan& plan = result.plans[static_cast<size_t>(m)];
    std::vector<int> owners;
    std::vector<Obstacle> bodies = bodies_for(problem, m, result.plans, options.rule, &owners);
    plan = plan_member(problem, m, bodies, key, options, cache, last_goal_time(problem, result.plans),
                       first_start_time(problem, result.plans));
    if (!plan.solution->solved()) {
      std::tie(result.blocked_by, result.blocked_at) =
          blocking_member(problem, m, *plan.solution, bodies, owners, options.solve.parameters.precision);
      result.failed_member = m;
      return result;
    }
    higher.insert(std::upper_bound(higher.begin(), higher.end(), std::make_pair(m, -1)), {m, cache.id(key)});
  }
  result.all_planned_solved = true;
  std::vector<const SampledTrajectory*> samples;
  for (const MemberPlan& plan : result.plans) samples.push_back(&plan.solution->samples);
  VerifyOptions verify;
  verify.precision = options.solve.parameters.precision;
  verify.trajectory_type = options.solve.parameters.trajectory_type;
  verify.termination = options.solve.search.termination;
  result.verification = verify_team(*problem.scene, problem.tasks, samples, verify);
  return result;
}

double team_path_length(const TeamSolution& solution) {
  double total = 0;
  for (const MemberPlan& plan : solution.plans) {
    if (!plan.solution) return std::numeric_limits<double>::infinity();
    const auto& states = plan.solution->samples.states;
    for (size_t i = 1; i < states.size(); ++i) total += (states[i].q - states[i - 1].q).norm();
  }
  return total;
}

}  // namespace tvplan
