// `tvplan plan` (and the bare `tvplan scene.xml`), `tvplan rate`, `tvplan verify`, `tvplan render`.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "arrival/arrival.h"
#include "cli/commands.h"
#include "cli/outputs.h"
#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "io/io.h"
#include "optimise/optimise.h"
#include "planner/planner.h"
#include "planner/solve.h"
#include "rating/collision_rating.h"
#include "rating/rating.h"
#include "render/render.h"
#include "trajectory/differential_drive.h"
#include "verify/verify.h"

namespace tvplan::cli {
namespace fs = std::filesystem;

namespace {

const char* type_name(TrajectoryType t) {
  switch (t) {
    case TrajectoryType::CubicPointToPoint: return "cubic_point_to_point";
    case TrajectoryType::BangBangPointToPoint: return "bang_bang_point_to_point";
    case TrajectoryType::BangBangPath: return "bang_bang_path";
  }
  return "?";
}
const char* search_name(SearchStrategy s) {
  switch (s) {
    case SearchStrategy::BottomUp: return "bottom_up";
    case SearchStrategy::TopDown: return "top_down";
    case SearchStrategy::Best: return "best";
  }
  return "?";
}

/// Loads the scene, applies the command line's parameter overrides (so the whole run, raters
/// included, sees one set of parameters) and checks the task index.
Scene load_for_task(const std::string& path, int task, const ParameterOverrides& overrides) {
  Scene scene = load_scene(path);
  apply_overrides(overrides, scene.parameters, scene.extent);
  validate_parameters(scene.parameters);
  if (task < 0 || task >= static_cast<int>(scene.tasks.size()))
    throw InputError(path, 0, "--task " + std::to_string(task) + ": the scene has " + std::to_string(scene.tasks.size()) +
                                  " task(s)");
  return scene;
}

const RobotModel& task_robot(const Scene& scene, int task) {
  return scene.robots[static_cast<size_t>(scene.tasks[static_cast<size_t>(task)].robot)];
}

nlohmann::json parameters_json(const PlannerParameters& p) {
  return {{"trajectory_type", type_name(p.trajectory_type)},
          {"precision_m", p.precision},
          {"collision_factor", p.collision_factor},
          {"collision_exponent", p.collision_exponent},
          {"torque_factor", p.torque_factor},
          {"torque_exponent", p.torque_exponent},
          {"epsilon", p.epsilon},
          {"zero", p.zero},
          {"step_size_revolute_rad", p.step_size_revolute},
          {"step_size_prismatic_m", p.step_size_prismatic},
          {"step_size_time_s", p.step_size_time},
          {"time_distance_s", p.time_distance},
          {"search", search_name(p.search)},
          {"random_start", p.random_start},
          {"max_random", p.max_random},
          {"random_set", p.random_set},
          {"time_limit_s", std::isfinite(p.time_limit) ? nlohmann::json(p.time_limit) : nlohmann::json(nullptr)},
          {"seed", p.seed}};
}

nlohmann::json verify_json(const VerifyResult& v) {
  nlohmann::json violations = nlohmann::json::array();
  for (const auto& x : v.violations)
    violations.push_back({{"kind", to_string(x.kind)},
                          {"t", x.t},
                          {"count", x.count},
                          {"worst", x.worst},
                          {"excess", x.excess},
                          {"message", x.message}});
  return {{"ok", v.ok},
          {"samples", v.samples},
          {"intervals_checked", v.intervals_checked},
          {"max_relative_effort", v.max_relative_effort},
          {"max_effort_joint", v.max_effort_joint},
          {"violations", violations}};
}

void print_violations(const VerifyResult& v) {
  for (const auto& x : v.violations)
    std::cout << "  VIOLATION (" << to_string(x.kind) << ") at t = " << x.t << " s: " << x.message << "\n";
}

/// The collision rating of a configuration at a time with safety distance d [m], for the
/// c-space pictures (figure 7.7); `world` and `data` must outlive it.
ConfigurationRating configuration_rating(const CollisionWorld& world, CollisionRatingData& data, double d) {
  return [w = &world, r = &data, d](const Eigen::VectorXd& q, double t) { return rate_collision_at(*w, *r, q, t, d); };
}

/// The stem of a run's file names: the scene's name, and for a scene with several tasks a dot
/// and the task's name (its index if unnamed), so that no task overwrites another's files.
/// Characters other than letters, digits, '-', '_' and '.' become '_'.
std::string output_stem(const Scene& scene, int task) {
  if (scene.tasks.size() <= 1) return scene.name;
  const std::string& name = scene.tasks[static_cast<size_t>(task)].name;
  std::string label = name.empty() ? std::to_string(task) : name;
  for (char& c : label)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return scene.name + "." + label;
}

}  // namespace

StripOptions strip_options(const Scene& scene, const RenderOptions& r) {
  StripOptions strip;
  strip.frames = r.frames;
  if (r.width > 0) strip.frame_width = r.width;
  if (r.height > 0) strip.frame_height = r.height;
  if (r.camera_eye || r.camera_target || r.camera_up || r.camera_fov_deg) {
    CameraSettings c = scene.camera;
    auto vec = [](const std::vector<double>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); };
    if (r.camera_eye) c.eye = vec(*r.camera_eye);
    if (r.camera_target) c.target = vec(*r.camera_target);
    if (r.camera_up) c.up = vec(*r.camera_up);
    if (r.camera_fov_deg) c.fov_deg = *r.camera_fov_deg;
    c.automatic = !(r.camera_eye && r.camera_target);
    strip.camera = c;
  }
  return strip;
}

namespace {

/// Writes <stem>-scene.png, <stem>-cspace.png (time × most moving joint), <stem>-cspace-joints.png
/// (the two most moving joints at the middle time, for robots with ≥ 2 dimensions) and
/// <stem>-torque.png into `out`; returns their final paths. Stops (Terminated) once `stop` says so.
std::vector<std::string> write_pictures(const Scene& scene, int task, const SampledTrajectory& s,
                                        const BasePointTrajectory* bp, const RenderOptions& r, StagedOutputs& out,
                                        const TerminationCondition& stop) {
  const RobotModel& robot = task_robot(scene, task);
  const std::string stem = output_stem(scene, task);
  std::vector<std::string> written;
  StripOptions strip = strip_options(scene, r);
  strip.termination = &stop;
  const StripLayout strip_layout = render_scene_strip(scene, robot, s, strip, out.path(stem + "-scene.png").string());
  written.push_back(out.final_path(stem + "-scene.png").string());
  if (has_top_view(robot)) {
    // Issue 16: a top view of the (base's) path with the footprint at the strip's frame times.
    const RobotMotionView view{&robot, &s};
    TeamPathsOptions top;
    top.title = scene.name + " \u2014 top view of the path (colour: time)";
    top.frame_times = strip_layout.times;
    top.termination = &stop;
    render_team_paths(scene, {view}, top, out.path(stem + "-path.png").string());
    written.push_back(out.final_path(stem + "-path.png").string());
  }

  // Cells are classed as the planner's criterion reads them (section 7.2): collision where
  // the configuration intersects a body (safety distance 0), near where it is within p.
  const CollisionWorld world = make_collision_world(scene, scene.tasks[static_cast<size_t>(task)].robot);
  CollisionRatingData data = make_collision_rating_data(world);
  const double p = scene.parameters.precision;
  const ConfigurationRating rating = configuration_rating(world, data, 0);
  CspaceOptions time_slice;
  time_slice.kind = CspaceOptions::Kind::TimeJoint;
  time_slice.termination = &stop;
  time_slice.near_rating = configuration_rating(world, data, p);
  time_slice.precision = p;
  render_cspace(robot, s, bp, rating, time_slice, out.path(stem + "-cspace.png").string());
  written.push_back(out.final_path(stem + "-cspace.png").string());
  if (robot.num_dofs() >= 2) {
    CspaceOptions joints = time_slice;
    joints.kind = CspaceOptions::Kind::JointJoint;
    render_cspace(robot, s, bp, rating, joints, out.path(stem + "-cspace-joints.png").string());
    written.push_back(out.final_path(stem + "-cspace-joints.png").string());
  }
  if (stop()) throw Terminated();
  render_plots(robot, s, PlotOptions{}, out.path(stem + "-torque.png").string());
  written.push_back(out.final_path(stem + "-torque.png").string());
  return written;
}

/// The pictures of a planning run. A cut by the time limit drops them all (the set is complete
/// or absent) and says so in `note`; a signal throws Interrupted.
std::vector<std::string> write_plan_pictures(const Scene& scene, int task, const SampledTrajectory& s,
                                             const BasePointTrajectory* bp, const RenderOptions& r,
                                             StagedOutputs& out, const TerminationCondition& stop, std::string& note) {
  const std::string stem = output_stem(scene, task);
  try {
    if (stop()) throw Terminated();
    return write_pictures(scene, task, s, bp, r, out, stop);
  } catch (const Terminated&) {
    throw_if_interrupted();
    std::error_code ec;
    for (const char* suffix : {"-scene.png", "-path.png", "-cspace.png", "-cspace-joints.png", "-torque.png"})
      fs::remove(out.path(stem + suffix), ec);
    note = "pictures skipped: the time limit was reached";
    return {};
  }
}

/// Progress on stderr, rewritten in place, only when stderr is a terminal.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}
  void operator()(const PlanProgress& p) {
    if (!enabled_) return;
    std::fprintf(stderr, "\r  %7.1f s  base points %3d  worst section rating %-11.4g moves %-8lld%s%s", p.elapsed,
                 p.base_points, p.worst_rating, p.moves, p.restarts > 0 ? (" (restart " + std::to_string(p.restarts) + ")").c_str() : "",
                 p.exact_safety ? " (exact safety distances)" : "");
    std::fflush(stderr);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  bool shown_ = false;
};

}  // namespace

std::string plan_output_stem(const Scene& scene, int task) { return output_stem(scene, task); }
std::vector<std::string> write_run_pictures(const Scene& scene, int task, const SampledTrajectory& s,
                                            const BasePointTrajectory* bp, const RenderOptions& r, StagedOutputs& out,
                                            const TerminationCondition& stop, std::string& note) {
  return write_plan_pictures(scene, task, s, bp, r, out, stop, note);
}

int default_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(n, 1u, 8u));
}

namespace {

/// The largest collision and torque section ratings of a result.
struct WorstRatings {
  double collision = 0, torque = 0, limits = 0;
};
WorstRatings worst_ratings(const PlanResult& result) {
  WorstRatings w;
  for (const auto& r : result.section_ratings) {
    w.collision = std::max(w.collision, r.collision);
    w.torque = std::max(w.torque, r.torque);
    w.limits = std::max(w.limits, r.limits);
  }
  return w;
}

/// Where a planning run's wall time went, so users and tools see what outside the search costs
/// (issue 21: the whole process on an easy scene should be a small multiple of the planning).
struct PhaseTimes {
  double read = 0;    ///< [s] reading and checking the scene (load_scene, σ checks included)
  double setup = 0;   ///< [s] solve() outside the search and the re-check: raters, collision worlds
  double plan = 0;    ///< [s] the search (PlanStatistics::wall_seconds)
  double verify = 0;  ///< [s] sampling, efforts and the re-check (Solution::verify_seconds)
  double optimise = 0;  ///< [s] the optimisation's search (--optimise; its re-check is in verify)
  double write = 0;   ///< [s] the trajectory and base-point files (the summary's own write excluded)
  double render = 0;  ///< [s] the pictures
  double total = 0;   ///< [s] run_plan up to the summary
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

nlohmann::json timings_json(const PhaseTimes& t) {
  return {{"read", t.read},   {"setup", t.setup},   {"plan", t.plan},   {"verify", t.verify},
          {"optimise", t.optimise}, {"write", t.write}, {"render", t.render}, {"total", t.total}};
}

/// The files one planning run writes.
struct PlanOutputs {
  fs::path csv, base_points, summary;
  std::vector<std::string> pictures;
  std::string note;  ///< why pictures are missing, or ""
};

nlohmann::json statistics_json(const Solution& solution) {
  const PlanStatistics& ps = solution.plan.statistics;
  const RatingStatistics& rs = solution.rating;
  // Table 9.2's shares, of the time of all planning threads together (wall time × threads).
  auto share = [&](double s) { return ps.wall_seconds > 0 ? s / (ps.wall_seconds * solution.threads) : 0.0; };
  return {{"wall_time_s", ps.wall_seconds},
          {"iterations", ps.iterations},
          {"moves", ps.moves},
          {"move_attempts", ps.move_attempts},
          {"adds", ps.adds},
          {"deletes", ps.deletes},
          {"random_moves", ps.random_moves},
          {"order_switches", ps.order_switches},
          {"restarts", ps.restarts},
          {"explorations", ps.explorations},
          {"explorations_found", ps.explorations_found},
          {"explorations_proposed", ps.explorations_proposed},
          {"exploration_edges", ps.exploration_edges},
          {"sections_rated", ps.sections_rated},
          {"sections_rated_bounded", ps.ratings_cut},
          {"rating_cache_hits", ps.rating_cache_hits},
          {"instant_probes", ps.instant_probes},
          {"instant_rejections", ps.instant_rejections},
          {"threads", solution.threads},
          {"speculative_ratings", ps.speculative_ratings},
          {"speculative_dropped", ps.speculative_dropped},
          {"shared_sections", ps.shared_sections},
          {"bounded_rating_tests",
           {{"probes", ps.bounded_tests.probes},
            {"instant_probes", ps.bounded_tests.instant_probes},
            {"rejected", ps.bounded_tests.rejected},
            {"complete", ps.bounded_tests.complete}}},
          {"validations", ps.validations},
          {"time_shares",
           {{"torque_rating", share(rs.torque_rating_seconds)},
            {"collision_rating", share(rs.collision_rating_seconds)},
            {"collision_tests", share(rs.collision_test_seconds)}}},
          {"collision_tests", rs.collision_tests},
          {"torque_evaluations", rs.torque_evaluations}};
}

nlohmann::json summary_json(const PlanCommandOptions& o, const Scene& scene, const Solution& solution,
                            const PlanOutputs& files, const PhaseTimes& times) {
  const PlanResult& result = solution.plan;
  const WorstRatings worst = worst_ratings(result);
  nlohmann::json j = {
      {"tvplan_version", TVPLAN_VERSION},
      {"scene", o.scene},
      {"task", o.task},
      {"robot", task_robot(scene, o.task).name},
      {"status", status_text(solution)},
      {"planner_status", to_string(result.status)},
      {"solved", solution.solved()},
      {"exact_safety_needed", result.exact_safety_needed},
      {"base_points", result.base_points.points.size()},
      {"ratings",
       {{"collision", worst.collision},
        {"torque", worst.torque},
        {"limits", worst.limits},
        {"worst_section", result.worst_rating}}},
      {"verification", verify_json(solution.verification)},
      {"verification_skipped", solution.verification_skipped},
      {"parameters", parameters_json(scene.parameters)},
      {"seed", scene.parameters.seed},
      {"outputs",
       {{"trajectory", files.csv.string()}, {"base_points", files.base_points.string()}, {"pictures", files.pictures}}},
  };
  if (!files.note.empty()) j["outputs"]["note"] = files.note;
  if (!result.initial_refused.empty()) j["initial_refused"] = result.initial_refused;
  if (solution.doomed.proof.proven) {  // issue 21 item 1: a proof that no trajectory exists (verify/doomed.h)
    const DoomedProof& p = solution.doomed.proof;
    j["infeasible"] = {{"end", solution.doomed.end == RestEnd::Start ? "start" : "goal"},
                       {"t", p.t},
                       {"obstacle", scene.obstacles[static_cast<size_t>(p.obstacle)].name},
                       {"link", scene.robots[static_cast<size_t>(p.robot)].links[static_cast<size_t>(p.link)].name},
                       {"reach", std::vector<double>(p.reach.data(), p.reach.data() + p.reach.size())},
                       {"message", solution.doomed.message},
                       {"method", solution.doomed.method}};
  }
  j.update(statistics_json(solution));
  j["timings_s"] = timings_json(times);
  return j;
}

/// The pairs at the worst rated instant t [s] of a section that is not free (the colliding ones,
/// else those within p there), e.g. "section 2 worst at t = 3.1 s, colliding: link 'a' and
/// obstacle 'b';": what `rate` and an unsolved `plan` name (issue 19 item 3).
std::string describe_worst_instant(const CollisionWorld& world, CollisionRatingData& data, const RobotModel& robot,
                                   const Trajectory& trajectory, int section, double t, double precision) {
  TrajectoryState state;
  trajectory.evaluate(t, state);
  forward_kinematics(robot, state.q, data.kinematics);
  place_bodies(world, data.collision, data.kinematics.X_WL, t);
  std::vector<CollisionPair> pairs = colliding_pairs(world, data.collision);
  const char* how = " colliding:";
  if (pairs.empty()) pairs = pairs_within_distance(world, data.collision, precision), how = " within p:";
  std::ostringstream s;
  s << "section " << section << " worst at t = " << t << " s," << how;
  for (const CollisionPair& p : pairs)
    s << " " << body_name(world, BodyId::link(p.link)) << " and " << body_name(world, p.other) << ";";
  return s.str();
}

/// For a plan that is not solved, its section with the largest collision rating named by
/// describe_worst_instant ("" when solved or no section's collision rating has an instant).
/// Only placements at one instant: cheap after a time limit, whatever p is.
std::string describe_unsolved(const Scene& scene, int task, const Solution& solution) {
  const PlanResult& r = solution.plan;
  if (solution.solved() || !r.trajectory) return "";
  int worst = -1;
  for (size_t i = 0; i < r.section_ratings.size(); ++i) {
    const SectionRating& c = r.section_ratings[i];
    if (c.collision > 0 && std::isfinite(c.worst_time) &&
        (worst < 0 || c.collision > r.section_ratings[static_cast<size_t>(worst)].collision))
      worst = static_cast<int>(i);
  }
  if (worst < 0) return "";
  const CollisionWorld world = make_collision_world(scene, scene.tasks[static_cast<size_t>(task)].robot);
  CollisionRatingData data = make_collision_rating_data(world);
  return describe_worst_instant(world, data, task_robot(scene, task), *r.trajectory, worst,
                                r.section_ratings[static_cast<size_t>(worst)].worst_time, scene.parameters.precision);
}

/// The run's outcome on stdout: one line, restarts, violations, the files written.
void print_outcome(const Scene& scene, const Solution& solution, const PlanOutputs& files, const std::string& not_free) {
  const PlanStatistics& ps = solution.plan.statistics;
  const WorstRatings worst = worst_ratings(solution.plan);
  std::cout << scene.name << ": " << status_text(solution) << " in " << std::fixed << std::setprecision(2)
            << ps.wall_seconds << std::defaultfloat << " s, " << solution.plan.base_points.points.size()
            << " base points, collision rating " << worst.collision << ", torque rating " << worst.torque
            << (worst.limits > 0 ? ", limit rating " + std::to_string(worst.limits) : std::string()) << "\n";
  if (ps.restarts > 0)
    std::cout << "  the first search gave up; it was run again from the straight trajectory " << ps.restarts
              << (ps.restarts == 1 ? " time" : " times") << ", first with the move list in the other order (bottom-up / top-down)\n";
  if (ps.explorations > 0)
    std::cout << "  the search and its restarts gave up; " << ps.explorations << " space-time exploration"
              << (ps.explorations == 1 ? "" : "s") << " (" << ps.exploration_edges << " edges rated), "
              << ps.explorations_found << " reaching the goal and giving the search new base points, "
              << ps.explorations_proposed << " proposing the branch nearest the goal\n";
  if (!not_free.empty()) std::cout << "  not free: " << not_free << "\n";
  print_violations(solution.verification);
  std::cout << "  wrote " << files.csv.string() << ", " << files.base_points.string() << ", " << files.summary.string();
  for (const auto& p : files.pictures) std::cout << ", " << p;
  std::cout << "\n";
  if (!files.note.empty()) std::cout << "  " << files.note << "\n";
}

/// Issue 17: the path–velocity retimings of the goal-time search (arrival/fastest_timing.h).
nlohmann::json retimings_json(const TimedSolution& timed) {
  nlohmann::json out = nlohmann::json::array();
  for (const ArrivalRetiming& r : timed.retimings)
    out.push_back({{"segment", r.segment}, {"from_t_goal_s", r.from_t_goal}, {"found", r.found}, {"note", r.why_not},
                   {"timing_arrival_s", r.found ? nlohmann::json(r.t_timing) : nlohmann::json()},
                   {"topp_with_torque_s", r.topp_s}, {"attempt_t_goal_s", r.t_attempt > 0 ? nlohmann::json(r.t_attempt) : nlohmann::json()},
                   {"solved", r.solved}, {"states", r.states}, {"cells", r.cells}, {"cells_not_free", r.cells_not_free},
                   {"cell_tests", r.cell_tests}, {"cpu_time_s", r.cpu_seconds}});
  return out;
}

/// Issue 17: the goal-time search's outcome — the arrival, its lower bounds, every attempt.
nlohmann::json arrival_json(const TimedSolution& timed) {
  const double duration = timed.task.t_goal - timed.task.t_start;
  nlohmann::json attempts = nlohmann::json::array();
  for (const ArrivalAttempt& a : timed.attempts)
    attempts.push_back({{"segment", a.segment}, {"t_goal_s", a.t_goal}, {"solved", a.solved}, {"status", a.status},
                        {"wall_time_s", a.wall_seconds}});
  return {{"t_arrival_s", timed.task.t_goal},
          {"duration_s", duration},
          {"lower_bound_s", timed.lower_bound},
          {"path_lower_bound_s", timed.path_bound},
          {"ratio_to_lower_bound", timed.lower_bound > 0 ? duration / timed.lower_bound : 0.0},
          {"ratio_to_path_bound", timed.path_bound > 0 ? duration / timed.path_bound : 0.0},
          {"schedule_lower_bound_s", timed.schedule.computed ? nlohmann::json(timed.schedule_duration()) : nlohmann::json()},
          {"schedule_lower_bound_note", timed.schedule.computed ? "" : timed.schedule.why_not},
          {"schedule_bound", {{"t_arrival_s", timed.schedule.t_arrival}, {"dt_s", timed.schedule.dt}, {"cells", timed.schedule.cells},
                              {"steps", timed.schedule.steps}, {"blocked_tests", timed.schedule.blocked_tests}}},
          {"ratio_to_schedule_bound", timed.schedule.computed && timed.schedule_duration() > 0 ? duration / timed.schedule_duration() : 0.0},
          {"torque_lower_bound_s", timed.torque.computed ? nlohmann::json(timed.torque_duration()) : nlohmann::json()},
          {"torque_lower_bound_note", timed.torque.computed ? timed.torque.torque_note : timed.torque.why_not},
          {"torque_bound", {{"duration_s", timed.torque.duration}, {"dimension", timed.torque.dimension},
                            {"start_torque_time_s", timed.torque.start_torque_time}, {"goal_torque_time_s", timed.torque.goal_torque_time}}},
          {"ratio_to_torque_bound", timed.torque.computed && timed.torque_duration() > 0 ? duration / timed.torque_duration() : 0.0},
          {"via_times_s", timed.via_times},
          {"search_wall_time_s", timed.seconds},
          {"retime_repair", {{"ratings", timed.repair_ratings}, {"reached_zero", timed.repairs_free}}},
          {"topp_path_bound_s", timed.topp_bound},
          {"ratio_to_topp_path_bound", timed.topp_bound > 0 ? duration / timed.topp_bound : 0.0},
          {"retimings", retimings_json(timed)},
          {"path_limits_lower_bound_s", timed.path_limits_computed ? nlohmann::json(timed.path_limits_bound) : nlohmann::json()},
          {"path_limits_lower_bound_note", timed.path_limits_note},
          {"ratio_to_path_limits_bound", timed.path_limits_computed && timed.path_limits_bound > 0 ? duration / timed.path_limits_bound : 0.0},
          {"goal_blocked", timed.goal_blocked_tested && timed.goal_blocked.obstacle >= 0
                               ? nlohmann::json{{"from_s", timed.goal_blocked.blocked_from}, {"until_s", timed.goal_blocked.t},
                                                {"steps_tested", timed.goal_blocked.steps_tested}}
                               : nlohmann::json()},
          {"proven_path_lower_bound_s", timed.path_limits_computed ? nlohmann::json(timed.proven_path_bound) : nlohmann::json()},
          {"ratio_to_proven_path_bound", timed.path_limits_computed && timed.proven_path_bound > 0 ? duration / timed.proven_path_bound : 0.0},
          {"attempts", attempts}};
}

/// Issue 17: the optimisation the command line or <parameters> asks for, once the plan is
/// solved (the mandatory ratings zero); none for a task with vias (each segment rests at its
/// via, which one trajectory through all would not keep).
std::optional<OptimiseResult> optimise_if_asked(const PlanCommandOptions& o, const Scene& scene, const TimedSolution& timed,
                                                const PlanningProblem& problem, const SolveOptions& solve_options,
                                                const TerminationCondition& stop) {
  const std::string criteria = o.optimise ? *o.optimise : scene.optimisation.criteria;
  if (criteria.empty()) return std::nullopt;
  OptimiseOptions options;
  try {
    options.criteria = parse_criteria(criteria);
  } catch (const InputError& e) {
    if (o.optimise) throw InputError(std::string("--optimise: ") + e.what());
    throw InputError(scene.source_file, scene.optimisation.source_line, std::string("<parameters> optimise: ") + e.what());
  }
  const Solution& plan = timed.solution;
  if (!(plan.solved() || (plan.verification_pending && plan.plan.status == PlanStatus::Solved)) ||
      !timed.via_times.empty())
    return std::nullopt;
  const double budget = o.optimise_budget ? *o.optimise_budget : scene.optimisation.budget;
  options.budget = budget >= 0 ? budget : std::max(1.0, timed.solution.plan.statistics.wall_seconds);
  options.clearance = o.clearance ? *o.clearance : scene.optimisation.clearance;
  if (o.optimise_cpu_budget) options.cpu_budget = *o.optimise_cpu_budget;
  options.termination = stop;
  return optimise(problem, solve_options, timed.solution, options);
}

nlohmann::json optimisation_json(const OptimiseResult& r, const PlanCommandOptions& o, const Scene& scene) {
  nlohmann::json criteria = nlohmann::json::object();
  const std::vector<WeightedCriterion> asked = parse_criteria(o.optimise ? *o.optimise : scene.optimisation.criteria);
  for (size_t k = 0; k < asked.size(); ++k)
    criteria[to_string(asked[k].criterion)] = {{"weight", asked[k].weight}, {"before", r.before[k]}, {"after", r.after[k]},
                                               {"change", r.before[k] != 0 ? r.after[k] / r.before[k] - 1 : 0.0}};
  return {{"criteria", criteria},           {"weighted_before", r.weighted_before}, {"weighted_after", r.weighted_after},
          {"candidates", r.candidates},     {"rated", r.rated},                     {"infeasible", r.infeasible},
          {"accepted", r.accepted},         {"stopped_by", r.stopped_by},           {"reverted", r.reverted},
          {"not_lower", r.not_lower},       {"probed_out", r.probed_out},
          {"wall_time_s", r.seconds}, {"search_wall_time_s", r.search_seconds},
          {"search_cpu_time_s", r.search_cpu_seconds}, {"cpu_time_s", r.cpu_seconds},
          {"plan_cpu_time_s", r.solution.plan_cpu_seconds}};
}

/// The --timings line on stdout.
void print_timings(const PhaseTimes& t) {
  std::cout << std::fixed << std::setprecision(4) << "  timings [s]: read " << t.read << ", setup " << t.setup
            << ", plan " << t.plan << ", verify " << t.verify;
  if (t.optimise > 0) std::cout << ", optimise " << t.optimise;
  std::cout << ", write " << t.write << ", render " << t.render
            << ", total " << t.total << std::defaultfloat << "\n";
}

}  // namespace

namespace {

// Issue 17: the base-point planner meets given start and goal velocities (the trajectory types
// take boundary velocities, FORMAT.md); a goal of any velocity and a planar base's norm bounds
// are DKP's: such a task is refused with its line.
void refuse_boundary_velocities_of_dkp(const Scene& scene, int task) {
  const Task& t = scene.tasks[static_cast<size_t>(task)];
  if (!t.at_rest_at_both_ends() && (t.goal_velocity_free || task_robot(scene, task).planar_base))
    throw InputError(scene.source_file, t.source_line,
                     t.goal_velocity_free
                         ? "the base-point planner needs the goal velocity given (default rest), not \"free\": plan it with --planner dkp"
                         : "the base-point planner needs the robot at rest at the start and the goal of a planar base (its "
                           "speed bounds are on norms, which only DKP rates): plan it with --planner dkp");
}

/// --initial-basepoints: the file's base points as the search's first trajectory (PlanOptions::
/// initial). Its first and last rows must be the task's start and goal (time and configuration,
/// to 10⁻⁹ of their scale: the CSV's round trip) and its times spaced by δ; else one message
/// naming the file and row (exit 2). The boundary velocities are the task's.
BasePointTrajectory initial_basepoints_of(const std::string& path, const Scene& scene, int task_index) {
  const Task& task = scene.tasks[static_cast<size_t>(task_index)];
  BasePointTrajectory bp = read_basepoints_csv(path, task_robot(scene, task_index));
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-9 * (1 + std::abs(a) + std::abs(b)); };
  auto is = [&](const BasePoint& p, const Eigen::VectorXd& q, double t) {
    bool same = near(p.t, t);
    for (Eigen::Index d = 0; d < q.size(); ++d) same = same && near(p.q[d], q[d]);
    return same;
  };
  const int last_line = static_cast<int>(bp.points.size()) + 1;  // line 1 is the header
  if (task.timing.goal_window || task.timing.moving_goal || !task.timing.vias.empty())
    throw InputError(path, 0, "an initial trajectory is for a task with a fixed goal time and no vias");
  if (!is(bp.points.front(), task.q_start, task.t_start))
    throw InputError(path, 2, "the first base point is not the task's start (t and q in the scene's SI units)");
  if (!is(bp.points.back(), task.q_goal, task.t_goal))
    throw InputError(path, last_line, "the last base point is not the task's goal (t and q in the scene's SI units)");
  for (size_t i = 1; i < bp.points.size(); ++i)
    if (!spaced(bp.points[i - 1].t, bp.points[i].t, scene.parameters.time_distance))
      throw InputError(path, static_cast<int>(i) + 2, "base point closer in time than delta to the one before");
  // The planner takes an initial trajectory only from exactly the task's start to its goal.
  bp.points.front() = BasePoint{task.q_start, task.t_start, task.v_start};
  bp.points.back() = BasePoint{task.q_goal, task.t_goal, task.v_goal};
  return bp;
}

/// The planner's options from the scene's parameters (the file's values with the command line's
/// overrides) and the command's threads, sampling, restarts, explorations and initial trajectory.
SolveOptions solve_options_of(const PlanCommandOptions& o, const Scene& scene, const TerminationCondition& interrupted) {
  SolveOptions options;
  options.parameters = scene.parameters;
  options.threads = o.threads > 0 ? o.threads : default_threads();
  options.sample_dt = o.dt;
  options.search.max_restarts = o.restarts;
  options.search.restart_other_order = o.restarts > 0;
  options.search.explore_on_stall = o.explore;
  if (o.initial) parse_initial_trajectory(*o.initial, options.initial);  // checked by the option's IsMember
  if (!o.initial_basepoints.empty()) options.search.initial = initial_basepoints_of(o.initial_basepoints, scene, o.task);
  options.search.termination = interrupted;
  return options;
}

}  // namespace

int run_plan(const PlanCommandOptions& o) {
  const Clock::time_point start = Clock::now();
  PhaseTimes times;
  const TerminationCondition interrupted = signal_termination();
  set_phase("reading the scene");
  Scene scene = load_for_task(o.scene, o.task, o.overrides);
  times.read = seconds_since(start);
  if (const std::vector<int> team = team_tasks(scene, o); !team.empty()) return run_team_plan(o, scene, team);
  if (scene.parameters.planner == PlannerKind::Dkp) return run_dkp_plan(o, scene);
  refuse_boundary_velocities_of_dkp(scene, o.task);
  // The time limit bounds the whole run: the search, its re-check and the pictures.
  const TerminationCondition stop =
      TerminationCondition::either(interrupted, TerminationCondition::after(scene.parameters.time_limit));
  const Task& task = scene.tasks[static_cast<size_t>(o.task)];
  const RobotModel& robot = task_robot(scene, o.task);
  // Before planning: a folder that cannot be made or written must not cost a whole run first.
  StagedOutputs out(o.out_dir.empty() ? fs::path("out") / scene.name : fs::path(o.out_dir));

  SolveOptions options = solve_options_of(o, scene, interrupted);
  // Issue 17 item 4: the optimisation starts from the mandatory ratings at zero and the run
  // re-checks once, what it writes (optimise() finishes the plan's re-check if it keeps the plan).
  options.defer_verification = !(o.optimise ? *o.optimise : scene.optimisation.criteria).empty() && task.timing.fixed();
  ProgressLine progress(!o.quiet);
  ProgressCallback callback = [&](const PlanProgress& p) { progress(p); };
  options.search.progress = &callback;
  set_phase("planning");
  const Clock::time_point solve_start = Clock::now();
  // Issue 17: a goal window, a moving goal or vias go through the goal-time search (a fixed
  // task goes straight to solve() there); the task is then the one planned.
  TimedSolution timed = solve_timed(PlanningProblem{&scene, o.task, other_robots_at_rest(scene, o.task)}, options);
  Solution& solution = timed.solution;
  if (timed.timed && !solution.samples.t.empty()) scene.tasks[static_cast<size_t>(o.task)] = timed.task;
  const PlanningProblem problem{&scene, o.task, other_robots_at_rest(scene, o.task)};
  std::optional<OptimiseResult> optimised = optimise_if_asked(o, scene, timed, problem, options, stop);
  if (optimised) solution = std::move(optimised->solution);  // its scalars stay for the summary (plan_cpu_time_s)
  if (solution.verification_pending) verify_solution(problem, options, stop, solution);  // nothing took it over
  times.plan = solution.plan.statistics.wall_seconds;
  times.verify = solution.verify_seconds;
  times.optimise = optimised ? optimised->search_seconds : 0;
  times.setup = std::max(0.0, seconds_since(solve_start) - times.plan - times.verify - times.optimise);
  progress.finish();
  throw_if_interrupted();
  const PlanResult& result = solution.plan;
  if (result.status == PlanStatus::InvalidStart || result.status == PlanStatus::InvalidGoal)
    throw InputError(scene.source_file, task.source_line, result.message);

  set_phase("writing the trajectory");
  const Clock::time_point write_start = Clock::now();
  const std::string stem = output_stem(scene, o.task);
  PlanOutputs files{out.final_path(stem + ".csv"), out.final_path(stem + ".basepoints.csv"),
                    out.final_path(stem + ".summary.json"), {}, {}};
  write_file_atomically(out.path(stem + ".csv").string(),
                        [&](std::ostream& f) { write_trajectory_csv(f, robot, solution.samples); });
  write_file_atomically(out.path(stem + ".basepoints.csv").string(),
                        [&](std::ostream& f) { write_basepoints_csv(f, robot, result.base_points); });
  times.write = seconds_since(write_start);
  throw_if_interrupted();
  set_phase("drawing the pictures");
  const Clock::time_point render_start = Clock::now();
  if (o.render.enabled)
    files.pictures = write_plan_pictures(scene, o.task, solution.samples, &result.base_points, o.render, out, stop,
                                         files.note);
  times.render = seconds_since(render_start);
  set_phase("writing the summary");
  times.total = seconds_since(start);
  const std::string not_free = describe_unsolved(scene, o.task, solution);
  nlohmann::json summary = summary_json(o, scene, solution, files, times);
  if (!not_free.empty()) summary["not_free"] = not_free;
  if (timed.timed) summary["arrival"] = arrival_json(timed);
  if (optimised) summary["optimisation"] = optimisation_json(*optimised, o, scene);
  write_file_atomically(out.path(stem + ".summary.json").string(), [&](std::ostream& f) { f << summary.dump(2) << "\n"; });
  throw_if_interrupted();
  out.commit();
  print_outcome(scene, solution, files, not_free);
  if (o.timings) print_timings(times);
  return solution.solved() ? kExitOk : kExitNotSolved;
}

int run_rate(const RateOptions& o) {
  const TerminationCondition interrupted = signal_termination();
  set_phase("rating the trajectory");
  Scene scene = load_for_task(o.scene, o.task, o.overrides);
  const Task& task = scene.tasks[static_cast<size_t>(o.task)];
  const RobotModel& robot = task_robot(scene, o.task);
  BasePointTrajectory bp;
  if (o.basepoints.empty()) {
    bp.points = {{task.q_start, task.t_start}, {task.q_goal, task.t_goal}};
  } else {
    bp = read_basepoints_csv(o.basepoints, robot);
  }
  // The task's end velocities (issue 17; empty: at rest), as the planner generates the trajectory.
  if (!bp.points.empty()) bp.points.front().qd = task.v_start, bp.points.back().qd = task.v_goal;
  auto trajectory = make_robot_trajectory(scene.parameters.trajectory_type, bp, robot);
  auto rater = make_section_rater(scene, o.task, scene.parameters);
  // What collides, for the sections not free: the pairs at the worst rated instant (colliding,
  // else within p there) and the first collision of the section (issue 19: `rate` names them).
  const CollisionWorld world = make_collision_world(scene, task.robot);
  CollisionRatingData data = make_collision_rating_data(world);
  auto name_pairs = [&](int section, double worst_time) {
    std::cout << "  "
              << describe_worst_instant(world, data, robot, *trajectory, section, worst_time, scene.parameters.precision)
              << " first: " << first_collision(world, data, *trajectory, section, scene.parameters.precision).message << "\n";
    throw_if_interrupted();
  };
  RatingBound bound;  // no ceiling: the full ratings, stopped only by a signal
  bound.termination = &interrupted;
  // Issue 17: with velocity/acceleration limits the limit rating r_l counts too (it was left out).
  std::cout << "section  t_start [s]  t_end [s]  collision (approx.)  collision (exact)  torque  limits\n";
  double total_c = 0, total_t = 0, total_l = 0;
  std::vector<std::pair<int, double>> colliding;  // (section, worst instant)
  for (int i = 0; i < trajectory->num_sections(); ++i) {
    SectionRating a = rater->rate_section(*trajectory, i, SafetyDistances::Approximate, bound);
    SectionRating e = rater->rate_section(*trajectory, i, SafetyDistances::Exact, bound);
    throw_if_interrupted();  // a rating cut by the signal is only a bound: not printed
    std::cout << std::setw(7) << i << "  " << std::setw(11) << bp.points[static_cast<size_t>(i)].t << "  " << std::setw(9)
              << bp.points[static_cast<size_t>(i) + 1].t << "  " << std::setw(19) << a.collision << "  " << std::setw(17)
              << e.collision << "  " << e.torque << "  " << e.limits << "\n";
    total_c += e.collision;
    total_t += e.torque;
    total_l += e.limits;
    if (e.collision > 0) colliding.emplace_back(i, e.worst_time);
  }
  for (auto [section, worst_time] : colliding) name_pairs(section, worst_time);
  const bool free = total_c == 0 && total_t == 0 && total_l == 0;
  std::cout << "total: collision " << total_c << ", torque " << total_t << ", limits " << total_l << " ("
            << (free ? "free" : "not free") << ")\n";
  return free ? kExitOk : kExitNotSolved;
}

int run_verify(const VerifyOptions& o) {
  const TerminationCondition interrupted = signal_termination();
  set_phase("verifying the trajectory");
  Scene scene = load_for_task(o.scene, o.task, o.overrides);
  const RobotModel& robot = task_robot(scene, o.task);
  SampledTrajectory s;
  try {
    s = read_trajectory_csv(o.trajectory, robot, interrupted);
  } catch (const Terminated&) {
    throw_if_interrupted();
    throw;
  }
  tvplan::VerifyOptions options;
  options.precision = scene.parameters.precision;
  options.trajectory_type = scene.parameters.trajectory_type;
  options.moving_bodies = other_robots_at_rest(scene, o.task);
  options.termination = interrupted;
  // Issue 17: a timed task is checked at the arrival the file shows, and its vias must be met.
  const Task as_given = scene.tasks[static_cast<size_t>(o.task)];
  if (!as_given.timing.fixed()) scene.tasks[static_cast<size_t>(o.task)] = task_as_planned(as_given, s);
  VerifyResult v = verify_trajectory(scene, o.task, s, options);
  throw_if_interrupted();  // a check the signal ended is "not verified", not an answer
  for (const std::string& missed : vias_missed(as_given, s)) {
    std::cout << "  " << missed << "\n";
    v.ok = false;
  }
  std::cout << o.trajectory << ": " << v.samples << " samples, " << v.intervals_checked
            << " intervals proven collision-free (exact safety distances, p = " << scene.parameters.precision
            << " m), max |torque|/limit " << v.max_relative_effort
            << (v.max_effort_joint.empty() ? "" : " (joint '" + v.max_effort_joint + "')") << "\n";
  print_violations(v);
  std::cout << (v.ok ? "valid\n" : "INVALID\n");
  return v.ok ? kExitOk : kExitNotSolved;
}

int run_render(const RenderCommandOptions& o) {
  const TerminationCondition interrupted = signal_termination();
  set_phase("drawing the pictures");
  Scene scene = load_for_task(o.scene, o.task, ParameterOverrides{});
  const RobotModel& robot = task_robot(scene, o.task);
  SampledTrajectory s = read_trajectory_csv(o.trajectory, robot);
  if (s.effort.empty() || s.effort.front().size() == 0) add_efforts(robot, scene.gravity, s);
  BasePointTrajectory bp;
  if (!o.basepoints.empty()) bp = read_basepoints_csv(o.basepoints, robot);
  StagedOutputs out(o.out_dir.empty() ? fs::path("out") / scene.name : fs::path(o.out_dir));
  std::vector<std::string> written;
  try {
    written = write_pictures(scene, o.task, s, o.basepoints.empty() ? nullptr : &bp, o.render, out, interrupted);
  } catch (const Terminated&) {
    throw_if_interrupted();
    throw;
  }
  out.commit();
  std::cout << "wrote";
  for (const auto& p : written) std::cout << " " << p;
  std::cout << "\n";
  return kExitOk;
}

}  // namespace tvplan::cli
