// tools/bench-dkp: seed 002's simulation study (section VI, Table II, Fig. 9), reproduced.
//
// Worlds of 24 m × 24 m with N = 0, 10, …, 100 non-overlapping static disks; a random start
// (position and velocity) and goal in the central 20 m × 20 m, 5–10 m apart, both clear; a disk
// robot with |a| ≤ 1 m/s², |v| ≤ 1 m/s; at most 500 propagations; the goal is a position (its
// velocity free, as in the paper). Each world is planned in the three modes; every solution is
// sampled and checked by `verify_trajectory` (exact safety distances). The obstacle radius was
// lost in the OCR: it is an option (default 0.5 m, stated in the report), as is the robot's
// radius (default 0.2 m; the paper's robot is a point grown by its clearance).
// Optional: a series with moving disks crossing the world at up to 1 m/s (--moving).
#include <cairo.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <map>
#include <queue>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dkp/detail/planar_world.h"
#include "dkp/detail/wavefront.h"
#include "dkp/dkp.h"
#include "initial_path/initial_path.h"
#include "io/io.h"
#include "planner/solve.h"
#include "verify/verify.h"

using namespace tvplan;

namespace {

struct Disk {
  double x, y, r;
  double vx = 0, vy = 0;  ///< [m/s] moving series
};

struct World {
  std::vector<Disk> disks;
  double sx, sy, svx, svy, gx, gy;
};

double uniform(std::mt19937_64& g, double lo, double hi) {
  // Our own mapping of the generator's bits, so that worlds are the same with every library.
  return lo + (hi - lo) * static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0);
}

/// World `index` of series N: obstacles by rejection (non-overlapping), then start and goal,
/// each at least robot + clearance + 0.05 m from every disk (so both are clear).
World make_world(int n, int index, double radius, double robot, double clearance, std::uint64_t seed, bool moving,
                 double moving_speed) {
  std::mt19937_64 g(seed * 1000003ull + static_cast<std::uint64_t>(n) * 1009ull + static_cast<std::uint64_t>(index));
  World w;
  const double half = 12;
  for (int tries = 0; static_cast<int>(w.disks.size()) < n && tries < 100000; ++tries) {
    Disk d{uniform(g, -half + radius, half - radius), uniform(g, -half + radius, half - radius), radius};
    bool ok = true;
    for (const Disk& o : w.disks) ok = ok && std::hypot(d.x - o.x, d.y - o.y) >= 2 * radius;
    if (moving) {
      const double a = uniform(g, 0, 2 * M_PI), s = uniform(g, 0.2, moving_speed);
      d.vx = s * std::cos(a), d.vy = s * std::sin(a);
    }
    if (ok) w.disks.push_back(d);
  }
  const double margin = robot / std::cos(M_PI / 16) + clearance + 0.05;
  auto clear = [&](double x, double y) {
    for (const Disk& o : w.disks)
      if (std::hypot(x - o.x, y - o.y) < o.r / std::cos(M_PI / 16) + margin) return false;
    return true;
  };
  for (;;) {
    w.sx = uniform(g, -10, 10), w.sy = uniform(g, -10, 10);
    if (!clear(w.sx, w.sy)) continue;
    const double a = uniform(g, 0, 2 * M_PI), s = uniform(g, 0, 1);
    w.svx = s * std::cos(a), w.svy = s * std::sin(a);
    int goal_tries = 0;
    for (; goal_tries < 1000; ++goal_tries) {
      w.gx = uniform(g, -10, 10), w.gy = uniform(g, -10, 10);
      const double d = std::hypot(w.gx - w.sx, w.gy - w.sy);
      if (d >= 5 && d <= 10 && clear(w.gx, w.gy)) break;
    }
    if (goal_tries < 1000) return w;
  }
}

/// The goal time the base-point planner is given (it plans to a fixed time, from rest to rest):
/// 1.5 × the rest-to-rest time along the straight line at the bounds (d/S+ + S+/A+), rounded up
/// to a whole second: room for a detour of about half the distance.
double base_point_goal_time(const World& w) { return std::ceil(1.5 * (std::hypot(w.gx - w.sx, w.gy - w.sy) / 1.0 + 1.0)); }

/// The world as a scene: for DKP (goal_time < 0: the start velocity, the goal velocity free), or
/// for the base-point planner (from rest, at rest at goal_time, the same bounds as norms on a
/// <planar_base>).
std::string world_xml(const World& w, double robot, bool moving, double goal_time = -1) {
  std::ostringstream s;
  s << std::setprecision(17);
  const double lim = 12 - robot / std::cos(M_PI / 16) - 1e-3;
  s << (goal_time < 0 ? R"(<scene><units length="m" angle="deg"/><parameters planner="dkp"/>)"
                      : R"(<scene><units length="m" angle="deg"/><parameters precision="0.05" step_size_prismatic="0.1"/>)") << R"(
  <robot name="disk"><origin xyz="0 0 0.2"/><link name="base"/><link name="carriage"/>
    <link name="body"><cylinder radius=")"
    << robot << R"(" length="0.4" rpy="0 90 0"/><inertial mass="20" inertia="0.5 0 0 0.5 0 0.9"/></link>
    <joint name="x" type="prismatic" parent="base" child="carriage"><origin rpy="0 90 0"/>
      <limit lower=")" << -lim << "\" upper=\"" << lim << R"(" effort="1000" velocity="1" acceleration="1"/></joint>
    <joint name="y" type="prismatic" parent="carriage" child="body"><origin rpy="-90 0 0"/>
      <limit lower=")" << -lim << "\" upper=\"" << lim << R"(" effort="1000" velocity="1" acceleration="1"/></joint>)"
    << (goal_time < 0 ? "" : R"(<planar_base x="x" y="y" max_speed="1" max_acceleration="1"/>)") << "</robot>";
  for (size_t i = 0; i < w.disks.size(); ++i) {
    const Disk& d = w.disks[i];
    s << "<obstacle name=\"disk" << i << "\"><cylinder radius=\"" << d.r << "\" length=\"1\"/>";
    if (moving) {
      // Crossing the world and bouncing off its walls: per axis −12 + r + tri(u), tri the
      // triangle wave of period 2L over [0, L], L = 24 − 2r (continuous, speed constant).
      const double speed = std::hypot(d.vx, d.vy), L = 24 - 2 * d.r;
      auto axis = [&](double p, double v) {
        std::ostringstream a;
        a << std::setprecision(17) << (-12 + d.r) << " + " << L << " - abs(mod(" << (p + 12 - d.r) << " + " << v << "*t, "
          << 2 * L << ") - " << L << ")";
        return a.str();
      };
      s << "<formula x=\"" << axis(d.x, d.vx) << "\" y=\"" << axis(d.y, d.vy) << "\" z=\"0.5\"><max_speed translational=\""
        << speed * (1 + 1e-9) << "\" rotational=\"0\"/></formula>";
    } else {
      s << "<pose x=\"" << d.x << "\" y=\"" << d.y << "\" z=\"0.5\"/>";
    }
    s << "</obstacle>";
  }
  if (goal_time >= 0) {
    s << "<task name=\"t\"><start t=\"0\" q=\"" << w.sx << " " << w.sy << "\"/><goal t=\"" << goal_time << "\" q=\"" << w.gx
      << " " << w.gy << "\"/></task></scene>";
    return s.str();
  }
  s << "<task name=\"t\"><start t=\"0\" q=\"" << w.sx << " " << w.sy << "\" velocity=\"" << w.svx << " " << w.svy
    << "\"/><goal t=\"1000\" q=\"" << w.gx << " " << w.gy << "\" velocity=\"free\"/></task></scene>";
  return s.str();
}

/// Why a world is hard for a planner that must rest at a fixed goal time, from DKP's own
/// wavefront (dkp/detail/wavefront.h: an 8-connected grid of 0.05 m over the plane, static
/// obstacles grown by the robot's radius + clearance): "enclosed" if start and goal are not
/// connected, "detour too long" if the grid's shortest path, divided by 1.0824 (the most an
/// 8-connected path overestimates a straight one) and driven rest to rest at the bounds
/// (L/S+ + S+/A+), does not fit in the goal time. Both are estimates of the grid.
std::string grid_reason(const Scene& scene, double clearance, double goal_time) {
  const PlanarRobot robot = planar_robot(scene, 0);
  const dkp_detail::PlanarWorld world = dkp_detail::make_planar_world(scene, 0, robot, {});
  const Task& task = scene.tasks[0];
  const Eigen::Vector2d start(task.q_start[robot.dof_x], task.q_start[robot.dof_y]);
  const Eigen::Vector2d goal(task.q_goal[robot.dof_x], task.q_goal[robot.dof_y]);
  const double L = dkp_detail::make_wavefront(world, start, goal, robot.radius + clearance, 0.05).distance_at(start);
  if (!std::isfinite(L)) return "enclosed";
  if (L / 1.0824 / robot.max_speed + robot.max_speed / robot.max_acceleration > goal_time) return "detour too long";
  return "";
}

/// How a moving world is read. The scene reader's σ check (section 4.2) samples each formula
/// obstacle once per millisecond over the tasks' span, up to 10⁶/(n/10 + 1) samples: over the DKP
/// task's 1000 s horizon (500 propagations of up to 2 s) that was 1.2 s of CPU per world of 20
/// moving disks (perf: muparser and sampled_max_speed, 60 % of the process), while planning
/// took 0.14 s and verify 0.01 s. The bench's motions are exact by construction (make_world: a
/// constant speed, the triangle wave's bounces keep it, σ declared as that speed·(1 + 10⁻⁹)), so
/// the check only re-confirms them; 10⁴ samples (one per 0.1 s, the triangle wave's period is at
/// least 46 s) still would catch a wrong σ of the generator. verify's guarantee between samples
/// rests on σ, which stays exact.
ReadOptions world_read_options(bool moving, bool full_sigma_check) {
  ReadOptions r;
  if (moving && !full_sigma_check) r.max_sigma_samples = 10000;
  return r;
}

/// CPU time [s] of each stage over all worlds (std::clock, one thread).
struct StageCpu {
  double read = 0, plan = 0, verify = 0;
  static double now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
};

void report_stage_cpu(const StageCpu& c, bool moving) {
  std::cout << std::fixed << std::setprecision(2) << "\nCPU time over all worlds and DKP modes [s] (std::clock): reading the "
            << (moving ? "moving" : "static") << " worlds " << c.read << ", planning " << c.plan << ", verify " << c.verify
            << "\n";
}

struct Run {
  int n = 0;
  DkpStatus status = DkpStatus::Exhausted;
  double seconds = 0, duration = 0, line = 0;
  bool verified = false;
  int iterations = 0;
  DkpStatus paper_status = DkpStatus::Exhausted;  ///< the paper's pass alone (DkpResult::paper_status)
  double paper_duration = 0;  ///< its arrival, before the shortcut (paper_status Solved)
  double search_duration = 0; ///< the solving pass's arrival, before the shortcut
  int pass = 0;
  int index = 0;
  std::string message;  ///< DkpResult::message and counts, for the unsolved list
  bool enclosed = false;  ///< not solved, and the grid (grid_reason) finds no free path at all
};

struct Stats {
  double mean = 0, sd = 0, median = 0, lo = 0, hi = 0, p15 = 0, p85 = 0;
};
Stats stats(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  for (double x : v) s.mean += x;
  s.mean /= v.size();
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / (v.size() - 1)) : 0;
  auto q = [&](double f) { return v[static_cast<size_t>(std::min<double>(v.size() - 1, std::floor(f * (v.size() - 1) + 0.5)))]; };
  s.median = q(0.5), s.lo = v.front(), s.hi = v.back(), s.p15 = q(0.15), s.p85 = q(0.85);
  return s;
}

/// Fig. 9: per mode a panel, time against N (min–max whiskers, 15th–85th percentile box, mean dot).
void plot(const std::vector<std::vector<Run>>& runs, const std::vector<std::string>& modes, const std::vector<int>& ns,
          const std::string& title, const std::string& path) {
  const int pw = 360, ph = 260, left = 60, top = 50, gap = 40;
  const int W = left + static_cast<int>(modes.size()) * (pw + gap), H = top + ph + 60;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double ymax = 0;
  for (const auto& m : runs)
    for (const Run& r : m) ymax = std::max(ymax, r.seconds);
  ymax = ymax > 0 ? ymax * 1.05 : 1;
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 15);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, 10, 22);
  cairo_show_text(cr, title.c_str());
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  for (size_t m = 0; m < modes.size(); ++m) {
    const double x0 = left + m * (pw + gap), y0 = top;
    auto X = [&](double n) { return x0 + 20 + (pw - 40) * n / std::max(1, ns.back()); };
    auto Y = [&](double t) { return y0 + ph - ph * t / ymax; };
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, x0, y0, pw, ph);
    cairo_stroke(cr);
    cairo_set_font_size(cr, 13);
    cairo_move_to(cr, x0 + 5, y0 - 6);
    cairo_show_text(cr, ("(" + std::string(1, static_cast<char>('a' + m)) + ") " + modes[m]).c_str());
    cairo_set_font_size(cr, 10);
    for (int k = 0; k <= 4; ++k) {
      const double t = ymax * k / 4;
      char label[32];
      std::snprintf(label, sizeof label, "%.2f", t);
      cairo_move_to(cr, x0 - 34, Y(t) + 3);
      cairo_show_text(cr, label);
    }
    for (int n : ns) {
      std::vector<double> t;
      for (const Run& r : runs[m])
        if (r.n == n && r.status == DkpStatus::Solved) t.push_back(r.seconds);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_move_to(cr, X(n) - 8, y0 + ph + 14);
      cairo_show_text(cr, std::to_string(n).c_str());
      if (t.empty()) continue;
      const Stats s = stats(t);
      cairo_set_source_rgb(cr, 0.2, 0.3, 0.7);
      cairo_move_to(cr, X(n), Y(s.lo));
      cairo_line_to(cr, X(n), Y(s.hi));
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.6, 0.7, 0.95);
      cairo_rectangle(cr, X(n) - 6, Y(s.p85), 12, Y(s.p15) - Y(s.p85));
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
      cairo_arc(cr, X(n), Y(s.mean), 2.5, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x0 + pw / 2 - 60, y0 + ph + 32);
    cairo_show_text(cr, "number of obstacles N");
  }
  cairo_move_to(cr, 8, top + ph / 2);
  cairo_save(cr);
  cairo_rotate(cr, -M_PI / 2);
  cairo_restore(cr);
  cairo_set_font_size(cr, 10);
  cairo_move_to(cr, 10, H - 8);
  cairo_show_text(cr, "computation time [s] of solved runs: min-max line, 15th-85th percentile box, mean dot");
  cairo_surface_write_to_png(surface, path.c_str());
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
}

// --- The base-point planner on the same worlds (issue 16, item 4) ---

/// How the base-point planner is run on the worlds: a deterministic budget of planTrajectory
/// rounds (PlanOptions::max_iterations) rather than wall time, so that its counts repeat on a
/// loaded machine; the wall-clock limit stays only as a guard (infinite by default).
struct BaseSettings {
  double time_limit = kInfinity;            ///< [s] wall clock per world
  long long max_iterations = 20000;         ///< rounds per world (0: none)
  InitialTrajectory initial = InitialTrajectory::StaticPath;  ///< the A* warm start (initial_path.h) or the straight line
  bool fallback = true;  ///< if the first attempt fails, try once more from the other initial trajectory
  /// Run the third attempt alone (a measurement shortcut for worlds whose first two attempts,
  /// deterministic under the round budget, are known to fail; their counts are not included).
  bool third_only = false;
  /// Where both fail, a third attempt from DKP's path (off by default: on session 13's first four
  /// such worlds, 60:92, 60:93, 70:43 and 80:98, it solved none in 40 rounds, while 400 rounds per
  /// attempt from the first two initial trajectories solved 60:93; bench/dkp-study-base-points.md).
  bool third = false;
};

struct BaseRun {
  int n = 0;
  PlanStatus status = PlanStatus::NotSolved;
  bool solved = false;      ///< search solved and verify agrees
  bool budget = false;      ///< gave up at BaseSettings::max_iterations
  bool fallback = false;    ///< the first attempt failed and the other initial trajectory was tried (BaseSettings::fallback)
  bool third = false;       ///< both failed and a third attempt started from DKP's path (dkp_path_initial)
  long long iterations = 0; ///< PlanStatistics::iterations
  double seconds = 0, cpu = 0, goal_time = 0, line = 0;
  std::string reason;       ///< grid_reason for an unsolved world
  std::string rejected;     ///< the search said solved and verify disagreed: the world and verify's first violation
};

/// The third attempt's warm start: DKP's path (optimal mode, the same world from rest, goal
/// velocity free) through the ends and middles of its pieces, timed from rest to rest at the
/// base-point task's goal time by timed_path_initial. Empty if DKP does not solve the world.
BasePointTrajectory dkp_path_initial(const World& w, double robot, bool moving, const Scene& scene,
                                     const PlannerParameters& parameters, bool full_sigma_check) {
  World rest = w;
  rest.svx = rest.svy = 0;
  const Scene dkp_scene = parse_scene(world_xml(rest, robot, moving), "dkp-rest-" + scene.source_file,
                                      world_read_options(moving, full_sigma_check));
  DkpOptions o;
  o.parameters = dkp_parameters(DkpMode::Optimal);
  o.precision = dkp_scene.parameters.precision;
  const DkpResult d = plan_dkp(dkp_scene, 0, o);
  if (d.status != DkpStatus::Solved) return {};
  std::vector<Eigen::VectorXd> path;
  for (const QuadraticPiece& piece : d.pieces)
    for (double f : {0.0, 0.5}) path.push_back(piece.position(f * piece.duration));
  path.push_back(d.pieces.back().position(d.pieces.back().duration));
  return timed_path_initial(scene, 0, parameters, path);
}

BaseRun run_base_points(const World& w, int n, int index, double robot, double clearance, bool moving,
                        const BaseSettings& settings, bool full_sigma_check) {
  BaseRun r;
  r.n = n, r.goal_time = base_point_goal_time(w), r.line = std::hypot(w.gx - w.sx, w.gy - w.sy);
  const Scene scene = parse_scene(world_xml(w, robot, moving, r.goal_time),
                                  "bp-world-" + std::to_string(n) + "-" + std::to_string(index) + ".xml", world_read_options(moving, full_sigma_check));
  SolveOptions o;
  o.parameters = scene.parameters;
  o.parameters.time_limit = settings.time_limit;
  o.search.max_iterations = settings.max_iterations;
  o.initial = settings.initial;
  PlanningProblem problem;
  problem.scene = &scene;
  std::clock_t c0 = std::clock();
  Solution s;
  if (!settings.third_only) s = solve(problem, o);
  r.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  r.seconds = s.plan.statistics.wall_seconds;
  r.iterations = s.plan.statistics.iterations;
  if (!s.solved() && settings.fallback && !settings.third_only) {
    // The second attempt from the other initial trajectory, with the same budget: the A* warm
    // start can lead the search into a detour it does not finish where the straight line does,
    // and the other way round. Deterministic as the first; counts and CPU add up.
    o.initial = o.initial == InitialTrajectory::StaticPath ? InitialTrajectory::Straight : InitialTrajectory::StaticPath;
    c0 = std::clock();
    s = solve(problem, o);
    r.cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    r.seconds += s.plan.statistics.wall_seconds;
    r.iterations += s.plan.statistics.iterations;
    r.fallback = true;
  }
  if (!s.solved() && (settings.third || settings.third_only)) {
    // The third attempt (issue 16), only where both fail: from DKP's path, retimed to rest at
    // both ends, the same budget; DKP's CPU counts as the attempt's. The first two unchanged.
    c0 = std::clock();
    o.search.initial = dkp_path_initial(w, robot, moving, scene, o.parameters, full_sigma_check);
    if (!o.search.initial.points.empty()) {
      s = solve(problem, o);
      r.seconds += s.plan.statistics.wall_seconds;
      r.iterations += s.plan.statistics.iterations;
      r.third = true;
    }
    r.cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  }
  r.status = s.plan.status;
  r.solved = s.solved();
  r.budget = s.plan.statistics.iteration_budget_spent;
  if (!r.solved && !moving) r.reason = grid_reason(scene, clearance, r.goal_time);
  // (a re-check cut by the time limit also ends "not verified", PlanStatus still Solved)
  if (r.status == PlanStatus::Solved && !r.solved && !s.verification.violations.empty())
    r.rejected = scene.source_file + ": " + s.verification.violations.front().message;
  return r;
}

/// One line per world on stderr, so that a long run shows where its time goes.
void log_base_run(const BaseRun& r, int index) {
  std::fprintf(stderr, "\nbase points N = %d world %d: %s%s%s, %lld rounds, %.3f s CPU", r.n, index,
               r.solved ? "solved" : to_string(r.status), r.budget ? " (budget)" : "",
               r.third      ? " (third attempt, DKP's path)"
               : r.fallback ? " (second attempt, other initial trajectory)"
                            : "",
               r.iterations, r.cpu);
}

void report_base_points(const std::vector<BaseRun>& runs, const BaseSettings& settings) {
  std::vector<double> t, cpu, ratio, iterations;
  int solved = 0, unverified = 0;
  std::map<std::string, std::vector<int>> fails;  // class → N of each world
  for (const BaseRun& r : runs) {
    t.push_back(r.seconds), cpu.push_back(r.cpu), iterations.push_back(static_cast<double>(r.iterations));
    if (r.solved) {
      ++solved, ratio.push_back(r.goal_time / r.line);
      continue;
    }
    if (r.status == PlanStatus::Solved) ++unverified;
    fails[(r.status == PlanStatus::Solved ? std::string("solved, verify rejected")
           : r.budget                       ? "iteration budget (" + std::to_string(settings.max_iterations) + " rounds) spent"
                                            : std::string(to_string(r.status))) +
          (r.reason.empty() ? "" : ", " + r.reason)]
        .push_back(r.n);
  }
  const Stats st = stats(t), sc = stats(cpu), si = stats(iterations);
  std::cout << "\n## Base-point planner on the same worlds (from rest, at rest at t_goal = ceil(1.5·(d/S+ + S+/A+)), "
               "precision 0.05 m, prismatic step 0.1 m, initial trajectory "
            << to_string(settings.initial) << (settings.fallback ? " (a failed world once more from the other, then from DKP's path)" : "") << ", budget " << settings.max_iterations << " rounds (planTrajectory iterations), wall-clock limit "
            << settings.time_limit << " s)\n\n| runs | solved (verified) | cpu mean ± sd [s] | cpu median [s] | cpu max [s] "
               "| rounds mean / median / max | wall mean [s] | goal time / line |\n|---|---|---|---|---|---|---|---|\n"
            << std::fixed << std::setprecision(3) << "| " << runs.size() << " | " << solved << " | " << sc.mean << " ± " << sc.sd
            << " | " << sc.median << " | " << sc.hi << " | " << std::setprecision(0) << si.mean << " / " << si.median << " / "
            << si.hi << std::setprecision(3) << " | " << st.mean << " | " << (ratio.empty() ? 0.0 : stats(ratio).mean) << " |\n\n"
            << "Unsolved, by status and grid estimate (search solved but verify disagreed: " << unverified << "):\n\n"
            << "| status, grid estimate | worlds | their N |\n|---|---|---|\n";
  for (const auto& [k, v] : fails) {
    std::cout << "| " << k << " | " << v.size() << " |";
    for (size_t i = 0; i < v.size(); ++i) std::cout << (i ? ", " : " ") << v[i];
    std::cout << " |\n";
  }
  for (const BaseRun& r : runs)
    if (!r.rejected.empty()) std::cout << "\nverify rejected a solved plan: " << r.rejected << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"seed 002's DKP simulation study (Table II, Fig. 9)"};
  int worlds = 100;
  std::vector<int> ns{0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100};
  std::vector<std::string> mode_names{"optimal", "greedy", "backtracking"};
  double radius = 0.5, robot = 0.2, moving_speed = 1;
  std::uint64_t seed = 1;
  bool moving = false, verify = true;
  std::string plot_path = "bench/dkp-fig9.png";
  app.add_option("--worlds", worlds, "worlds per N (the paper: 100)");
  int first_world = 0;
  app.add_option("--first-world", first_world, "index of the first world per N (to re-run one world: --worlds 1)");
  app.add_option("--n", ns, "numbers of obstacles (default 0,10,...,100; moving series: e.g. 0,5,...,20)")->delimiter(',');
  app.add_option("--modes", mode_names, "optimal,greedy,backtracking")->delimiter(',');
  app.add_option("--radius", radius, "obstacle radius [m] (the OCR lost the paper's)");
  app.add_option("--robot-radius", robot, "robot radius [m]");
  app.add_option("--seed", seed, "world generator seed");
  app.add_flag("--moving", moving, "obstacles move (crossing the world, bouncing off its walls) at 0.2 m/s up to --moving-speed");
  app.add_option("--moving-speed", moving_speed, "largest obstacle speed [m/s] of the moving series");
  app.add_flag("--verify,!--no-verify", verify, "verify every solution (default on)");
  bool full_sigma_check = false;
  app.add_flag("--full-sigma-check", full_sigma_check, "read moving worlds with the reader's full σ check (see world_read_options)");
  auto* plot_option = app.add_option("--plot", plot_path, "Fig. 9-like PNG ('' for none; default none with --only)");
  int directions = -1;
  app.add_option("--directions", directions, "DkpParameters::directions (default: the mode's, 0 = the paper's)");
  bool paper_only = false;
  app.add_flag("--paper", paper_only, "the paper's method alone: no wavefront fallback, no shortcut (tvplan's additions)");
  std::vector<std::string> only;
  app.add_option("--only", only, "only these worlds, as N:index (e.g. 60:17,100:3)")->delimiter(',');
  std::string scenes_dir;
  app.add_option("--write-scenes", scenes_dir, "write each world's DKP scene (world-N-index.xml) into this folder, for tvplan plan");
  BaseSettings base_settings;
  bool base_points = false;
  std::string base_initial = to_string(base_settings.initial);
  app.add_flag("--base-points", base_points, "also run the base-point planner on every world (from rest; see report)");
  app.add_option("--base-time-limit", base_settings.time_limit, "the base-point planner's wall-clock guard per world [s] (default none)");
  app.add_option("--base-iterations", base_settings.max_iterations,
                 "the base-point planner's deterministic budget: planTrajectory rounds per world (0: none)");
  app.add_flag("--base-fallback,!--no-base-fallback", base_settings.fallback,
               "a world the first attempt fails is planned once more from the other initial trajectory (default on)");
  app.add_flag("--base-third", base_settings.third,
               "where both attempts fail, a third from DKP's path retimed to rest (default off)");
  app.add_flag("--base-third-only", base_settings.third_only,
               "only the base-point planner's third attempt (from DKP's path), for worlds whose first two are known to fail");
  app.add_option("--base-initial", base_initial, "the base-point planner's initial trajectory")
      ->check(CLI::IsMember({to_string(InitialTrajectory::Straight), to_string(InitialTrajectory::StaticPath)}));
  CLI11_PARSE(app, argc, argv);
  parse_initial_trajectory(base_initial, base_settings.initial);  // checked by IsMember

  std::vector<DkpMode> modes;
  for (const auto& m : mode_names)
    modes.push_back(m == "greedy" ? DkpMode::Greedy : m == "backtracking" ? DkpMode::Backtracking : DkpMode::Optimal);
  std::vector<std::vector<Run>> runs(modes.size());
  const DkpParameters reference = dkp_parameters(DkpMode::Optimal);
  std::vector<BaseRun> base_runs;
  StageCpu cpu;
  for (int n : ns)
    for (int i = first_world; i < first_world + worlds; ++i) {
      if (!only.empty() && std::find(only.begin(), only.end(), std::to_string(n) + ":" + std::to_string(i)) == only.end())
        continue;
      const World w = make_world(n, i, radius, robot, reference.clearance, seed, moving, moving_speed);
      double c0 = StageCpu::now();
      const Scene scene = parse_scene(world_xml(w, robot, moving), "world-" + std::to_string(n) + "-" + std::to_string(i) + ".xml",
                                      world_read_options(moving, full_sigma_check));
      cpu.read += StageCpu::now() - c0;
      if (!scenes_dir.empty())
        write_file_atomically(scenes_dir + "/" + scene.source_file, [&](std::ostream& f) { f << world_xml(w, robot, moving); });
      int enclosed = -1;  // grid_reason, computed once per world when a mode fails
      for (size_t m = 0; m < modes.size(); ++m) {
        DkpOptions o;
        o.parameters = dkp_parameters(modes[m]);
        if (directions >= 0) o.parameters.directions = directions;
        if (paper_only) o.parameters.fallback = false, o.parameters.shortcut = false;
        o.precision = scene.parameters.precision;
        c0 = StageCpu::now();
        const DkpResult r = plan_dkp(scene, 0, o);
        cpu.plan += StageCpu::now() - c0;
        Run run;
        run.n = n, run.status = r.status, run.seconds = r.statistics.wall_seconds, run.iterations = r.statistics.iterations;
        run.line = std::hypot(w.gx - w.sx, w.gy - w.sy) / 1.0;
        run.paper_status = r.paper_status, run.paper_duration = r.paper_arrival, run.search_duration = r.search_arrival;
        run.pass = r.pass, run.index = i;
        run.message = r.message + "; nodes " + std::to_string(r.statistics.nodes) + ", duplicates " +
                      std::to_string(r.statistics.duplicates) + ", collision-rejected " +
                      std::to_string(r.statistics.collision_rejected) + " of " + std::to_string(r.statistics.collision_checks);
        if (r.status == DkpStatus::Solved) {
          run.duration = r.arrival;
          if (verify) {
            c0 = StageCpu::now();
            const auto traj = make_dkp_trajectory(scene.robots[0], scene.tasks[0], r.robot, r.pieces);
            run.verified = verify_trajectory(scene, 0, sample_trajectory(*traj, 0.01), scene.parameters.precision).ok;
            cpu.verify += StageCpu::now() - c0;
          }
        }
        if (r.status != DkpStatus::Solved && r.status != DkpStatus::ProvenInfeasible && !moving) {
          if (enclosed < 0) enclosed = grid_reason(scene, reference.clearance, kInfinity) == "enclosed";
          run.enclosed = enclosed;
        }
        runs[m].push_back(run);
      }
      if (base_points) {
        base_runs.push_back(run_base_points(w, n, i, robot, reference.clearance, moving, base_settings, full_sigma_check));
        log_base_run(base_runs.back(), i);
      }
      std::fprintf(stderr, "\rN = %3d world %3d/%d", n, i + 1, worlds);
    }
  std::fprintf(stderr, "\n");

  std::cout << "# DKP study (seed 002, section VI): " << worlds << " worlds per N in {";
  for (size_t i = 0; i < ns.size(); ++i) std::cout << (i ? "," : "") << ns[i];
  std::cout << "}, obstacle radius " << radius << " m, robot radius " << robot << " m, clearance "
            << reference.clearance << " m, " << (moving ? "moving" : "static") << " obstacles, seed " << seed << "\n\n";
  std::cout << "| mode | bias | durations [s] | time mean ± sd [s] | median [s] | solution duration [s] | line duration [s] "
               "| runs | solved | verified | proven infeasible (braking) | DKP fails | not finished (500) |\n";
  std::cout << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (size_t m = 0; m < modes.size(); ++m) {
    const DkpParameters p = dkp_parameters(modes[m]);
    std::vector<double> t, dur, line;
    int solved = 0, verified = 0, infeasible = 0, exhausted = 0, limit = 0;
    for (const Run& r : runs[m]) {
      t.push_back(r.seconds);
      if (r.status == DkpStatus::Solved) ++solved, dur.push_back(r.duration), line.push_back(r.line);
      verified += r.verified;
      infeasible += r.status == DkpStatus::ProvenInfeasible;
      exhausted += r.status == DkpStatus::Exhausted;
      limit += r.status == DkpStatus::IterationLimit;
    }
    const Stats st = stats(t), sd = stats(dur), sl = stats(line);
    std::ostringstream durations;
    for (size_t i = 0; i < p.durations.size(); ++i) durations << (i ? ";" : "") << p.durations[i];
    std::cout << std::fixed << std::setprecision(3) << "| " << mode_names[m] << " | " << std::setprecision(0) << p.bias
              << " | " << durations.str() << std::setprecision(3) << " | " << st.mean << " ± " << st.sd << " | "
              << st.median << " | " << std::setprecision(2) << sd.mean << " ± " << sd.sd << " | " << sl.mean << " ± "
              << sl.sd << " | " << runs[m].size() << " | " << solved << " | " << (verify ? std::to_string(verified) : "-")
              << " | " << infeasible << " | " << exhausted << " | " << limit << " |\n";
  }
  std::cout << "\nThe paper's pass and tvplan's additions (DkpParameters::fallback, escape, shortcut; `--paper` runs without "
               "them): solved by the paper's pass, solved in the end (of which by the wavefront fallback and by the escape pass), and the mean "
               "durations over the worlds each solved; line: the straight line at full speed over the same worlds:\n\n"
               "| mode | solved by the paper's pass | its duration / line [s] | solved in the end | by the fallback | "
               "by the escape pass | duration before the shortcut / line [s] | after the shortcut [s] | ratio after | shortened |\n"
               "|---|---|---|---|---|---|---|---|---|---|\n";
  for (size_t m = 0; m < modes.size(); ++m) {
    std::vector<double> paper, paper_line, before, after, line;
    int by_paper = 0, solved = 0, by_fallback = 0, by_escape = 0, shortened = 0;
    for (const Run& r : runs[m]) {
      if (r.paper_status == DkpStatus::Solved) ++by_paper, paper.push_back(r.paper_duration), paper_line.push_back(r.line);
      if (r.status != DkpStatus::Solved) continue;
      ++solved, by_fallback += r.pass == 2, by_escape += r.pass == 3, shortened += r.duration < r.search_duration;
      before.push_back(r.search_duration), after.push_back(r.duration), line.push_back(r.line);
    }
    const Stats sp = stats(paper), spl = stats(paper_line), sb = stats(before), sa = stats(after), sl = stats(line);
    std::cout << std::fixed << std::setprecision(2) << "| " << mode_names[m] << " | " << by_paper << " | " << sp.mean
              << " / " << spl.mean << " = " << std::setprecision(3) << (spl.mean > 0 ? sp.mean / spl.mean : 0)
              << std::setprecision(2) << " | " << solved << " | " << by_fallback << " | " << by_escape << " | " << sb.mean << " / " << sl.mean
              << " | " << sa.mean << " | " << std::setprecision(3) << (sl.mean > 0 ? sa.mean / sl.mean : 0) << " | "
              << shortened << " |\n";
  }
  for (size_t m = 0; m < modes.size(); ++m)
    for (const Run& r : runs[m])
      if (r.status != DkpStatus::Solved && r.status != DkpStatus::ProvenInfeasible)
        std::cout << "unsolved: " << mode_names[m] << " N = " << r.n << " world " << r.index << " (" << to_string(r.status)
                  << ", " << r.iterations << " propagations: " << r.message << ")\n";
  if (!moving) {
    std::cout << "\nDKP's failures (not solved, not proven infeasible), by the grid of grid_reason: enclosed (start and "
                 "goal not connected in the free plane, so provably unsolvable up to the grid's 0.05 m) or not:\n\n"
                 "| mode | fails | enclosed | not enclosed: tree died out | not enclosed: 500 propagations |\n|---|---|---|---|---|\n";
    for (size_t m = 0; m < modes.size(); ++m) {
      int fails = 0, enclosed = 0, died = 0, unfinished = 0;
      for (const Run& r : runs[m]) {
        if (r.status == DkpStatus::Solved || r.status == DkpStatus::ProvenInfeasible) continue;
        ++fails;
        if (r.enclosed) ++enclosed;
        else if (r.status == DkpStatus::Exhausted) ++died;
        else ++unfinished;
      }
      std::cout << "| " << mode_names[m] << " | " << fails << " | " << enclosed << " | " << died << " | " << unfinished << " |\n";
    }
  }
  std::cout << "\nPaper (Table II, 2.53 GHz, 1100 runs per mode): optimal 1.54 ± 0.7 s, duration 8.79 ± 1.62 s, line "
               "7.46 ± 1.39 s, 57 fails, 59 not finished; greedy 0.4 ± 0.07 s, 12.88 ± 2.87 s, line 7.58, 57 fails; "
               "backtracking 0.5 ± 0.19 s, 9.97 ± 1.98 s, line 7.59, 61 fails.\n\n";
  std::cout << "Per N (mean / median time [s], solved of runs):\n\n| N |";
  for (const auto& m : mode_names) std::cout << " " << m << " |";
  std::cout << "\n|---|";
  for (size_t m = 0; m < modes.size(); ++m) std::cout << "---|";
  std::cout << "\n";
  for (int n : ns) {
    std::cout << "| " << n << " |";
    for (size_t m = 0; m < modes.size(); ++m) {
      std::vector<double> t;
      int solved = 0, count = 0;
      for (const Run& r : runs[m])
        if (r.n == n) ++count, t.push_back(r.seconds), solved += r.status == DkpStatus::Solved;
      const Stats s = stats(t);
      std::cout << std::setprecision(3) << " " << s.mean << " / " << s.median << " (" << solved << "/" << count << ") |";
    }
    std::cout << "\n";
  }
  report_stage_cpu(cpu, moving);
  if (base_points) report_base_points(base_runs, base_settings);
  // A run of a few worlds (--only) must not overwrite the study's figure unless asked to.
  if (!only.empty() && plot_option->count() == 0) plot_path.clear();
  if (!plot_path.empty()) {
    plot(runs, mode_names, ns,
         std::string("DKP computation time against the number of obstacles (") + (moving ? "moving" : "static") + ", cf. Fig. 9)",
         plot_path);
    std::cout << "\nplot: " << plot_path << "\n";
  }
  return 0;
}
