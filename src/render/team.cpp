// Team pictures (seed 001): a top view of the paths of a team of planar robots, time as colour
// (the figures of seed 001, section 4, show the corridors from above), and the graph of the
// priority constraints of section 3.2.
#include <algorithm>
#include <cmath>

#include "kinematics/kinematics.h"
#include "render/canvas.h"
#include "render/render.h"

namespace tvplan {
namespace {

using render_detail::Axes;
using render_detail::Canvas;
using render_detail::HAlign;
using render_detail::VAlign;
using render_detail::draw_text;
using render_detail::hex_colour;
using render_detail::set_colour;

// Distinct hues (no orange, which moving obstacles wear in the strips, and no grey, which the
// static obstacles wear).
const unsigned kTeamPalette[] = {0x1F77B4, 0xD62728, 0x2CA02C, 0x9467BD, 0x8C564B, 0xE377C2, 0x17BECF, 0xBCBD22};
// Viridis at five stops: dark (early) to light (late), readable in grey-scale print.
const unsigned kTimeStops[] = {0x440154, 0x3B528B, 0x21918C, 0x5EC962, 0xFDE725};
const Rgb kObstacleFill = hex_colour(0xB5B5B5);

/// The time colour at s ∈ [0, 1].
Rgb time_colour(double s) {
  const int n = sizeof kTimeStops / sizeof kTimeStops[0];
  const double x = std::clamp(s, 0.0, 1.0) * (n - 1);
  const int i = std::min(static_cast<int>(x), n - 2);
  const double f = x - i;
  const Rgb a = hex_colour(kTimeStops[i]), b = hex_colour(kTimeStops[i + 1]);
  auto mix = [f](float u, float v) { return static_cast<float>(u + (v - u) * f); };
  return Rgb{mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

/// Shapes seen from above: per shape, the convex hull of its vertices projected on the floor
/// (x, y) [m], with the shape's height range. Every shape tvplan builds is convex (boxes,
/// cylinders, spheres); a mesh is drawn as its hull.
struct Footprint {
  std::vector<Eigen::Vector2d> hull;  ///< counter-clockwise
  double z_lo = 0, z_hi = 0;          ///< [m]
};
using Footprints = std::vector<Footprint>;

/// Andrew's monotone chain.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

void add_shapes(Footprints& out, const std::vector<Shape>& shapes, const Pose& X_WF) {
  for (const Shape& s : shapes) {
    const Pose X_WS = X_WF * s.X_FS;
    Footprint f;
    f.z_lo = kInfinity, f.z_hi = -kInfinity;
    std::vector<Eigen::Vector2d> pts;
    for (const Eigen::Vector3d& v : s.mesh.vertices) {
      const Eigen::Vector3d w = X_WS * v;
      pts.emplace_back(w.x(), w.y());
      f.z_lo = std::min(f.z_lo, w.z()), f.z_hi = std::max(f.z_hi, w.z());
    }
    if (pts.empty()) continue;
    f.hull = convex_hull(std::move(pts));
    out.push_back(std::move(f));
  }
}

/// The robot's link shapes at configuration q.
Footprints robot_footprints(const RobotModel& robot, const Eigen::VectorXd& q) {
  KinematicsData data = make_kinematics_data(robot);
  forward_kinematics(robot, q, data);
  Footprints out;
  for (int l = 0; l < robot.num_links(); ++l) add_shapes(out, robot.links[l].shapes, data.X_WL[l]);
  return out;
}

/// The footprints as one cairo path of counter-clockwise polygons (the non-zero rule fills
/// their union).
void footprint_path(cairo_t* cr, const Footprints& fs, const TeamPathsLayout& L) {
  cairo_new_path(cr);
  for (const Footprint& f : fs) {
    for (size_t i = 0; i < f.hull.size(); ++i) {
      const auto p = L.to_px(f.hull[i].x(), f.hull[i].y());
      if (i == 0) cairo_move_to(cr, p[0], p[1]);
      else cairo_line_to(cr, p[0], p[1]);
    }
    cairo_close_path(cr);
  }
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
}

struct Span {
  double lo = kInfinity, hi = -kInfinity;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool overlaps(const Span& o) const { return hi > o.lo + 1e-9 && lo < o.hi - 1e-9; }
};

Span z_span(const Footprints& fs) {
  Span z;
  for (const Footprint& f : fs) z.add(f.z_lo), z.add(f.z_hi);
  return z;
}

void add_extent(Span& x, Span& y, const Footprints& fs) {
  for (const Footprint& f : fs)
    for (const Eigen::Vector2d& p : f.hull) x.add(p.x()), y.add(p.y());
}

/// What the top view draws, gathered before laying it out.
struct TopView {
  std::vector<Footprints> start, goal;        ///< per robot, its bodies at its start and goal
  std::vector<std::vector<double>> times;    ///< per robot, its sample times [s]
  std::vector<std::vector<Footprints>> frames;  ///< per robot, its bodies at each TeamPathsOptions::frame_times
  std::vector<std::pair<Footprints, double>> obstacles;  ///< footprints with their time [s] (NaN: static)
  Span x, y;                                 ///< [m] of everything drawn
};

/// Each obstacle whose height range meets the robots' (a floor under them or a ceiling above them
/// hides nothing from the top view's reader), static ones once, moving ones at six instants or,
/// if given, at the frame times.
void gather_obstacles(const Scene& scene, const Span& robots_z, double t0, double t1, const std::vector<double>& frame_times,
                      TopView& v) {
  for (const Obstacle& o : scene.obstacles) {
    const int n = o.is_static() ? 1 : frame_times.empty() ? 6 : static_cast<int>(frame_times.size());
    for (int k = 0; k < n; ++k) {
      const double t = o.is_static() ? t0 : !frame_times.empty() ? frame_times[static_cast<size_t>(k)]
                                                                 : t0 + (t1 - t0) * k / (n - 1);
      Footprints tris;
      add_shapes(tris, o.shapes, o.motion->pose(t));
      if (!z_span(tris).overlaps(robots_z)) continue;
      v.obstacles.emplace_back(std::move(tris), o.is_static() ? std::nan("") : t);
    }
  }
}

TopView gather(const Scene& scene, const std::vector<RobotMotionView>& robots, const std::vector<double>& frame_times,
               TeamPathsLayout& L) {
  TopView v;
  Span robots_z;
  L.t_min = kInfinity, L.t_max = -kInfinity;
  for (const RobotMotionView& r : robots) {
    const SampledTrajectory& s = *r.trajectory;
    v.start.push_back(robot_footprints(*r.robot, s.states.front().q));
    v.goal.push_back(robot_footprints(*r.robot, s.states.back().q));
    v.times.push_back(s.t);
    L.paths.emplace_back();
    for (const TrajectoryState& st : s.states) L.paths.back().push_back(planar_position(*r.robot, st.q));
    v.frames.emplace_back();
    L.frame_positions.emplace_back();
    for (double t : frame_times) {
      const Eigen::VectorXd q = configuration_at(s, t);
      v.frames.back().push_back(robot_footprints(*r.robot, q));
      L.frame_positions.back().push_back(planar_position(*r.robot, q));
      add_extent(v.x, v.y, v.frames.back().back());
    }
    L.t_min = std::min(L.t_min, s.t.front()), L.t_max = std::max(L.t_max, s.t.back());
    for (const Footprints* f : {&v.start.back(), &v.goal.back()}) {
      const Span z = z_span(*f);
      robots_z.add(z.lo), robots_z.add(z.hi);
      add_extent(v.x, v.y, *f);
    }
    for (const Eigen::Vector2d& p : L.paths.back()) v.x.add(p.x()), v.y.add(p.y());
  }
  if (!(L.t_max > L.t_min)) L.t_max = L.t_min + 1;
  gather_obstacles(scene, robots_z, L.t_min, L.t_max, frame_times, v);
  for (const auto& o : v.obstacles) add_extent(v.x, v.y, o.first);
  return v;
}

constexpr int kLeft = 78, kTop = 104, kBarGap = 28, kBarWidth = 18, kRight = 86, kBottom = 62, kMinWidth = 1000;

/// The plot area: the drawing's extent grown by 4 %, metres equal on both axes.
void lay_out(const TopView& v, const TeamPathsOptions& o, TeamPathsLayout& L) {
  const double mx = 0.04 * std::max(v.x.hi - v.x.lo, v.y.hi - v.y.lo) + 1e-3;
  L.x_min = v.x.lo - mx, L.x_max = v.x.hi + mx, L.y_min = v.y.lo - mx, L.y_max = v.y.hi + mx;
  const double ex = L.x_max - L.x_min, ey = L.y_max - L.y_min;
  const double scale = o.plot_size / std::max(ex, ey);
  L.plot_x = kLeft, L.plot_y = kTop;
  L.plot_w = std::max(120, static_cast<int>(std::lround(ex * scale)));
  L.plot_h = std::max(120, static_cast<int>(std::lround(ey * scale)));
  // A side held at its 120 px minimum widens its range, so a metre stays a metre on both axes.
  const double s = std::min(L.plot_w / ex, L.plot_h / ey);
  const double cx = (L.x_min + L.x_max) / 2, cy = (L.y_min + L.y_max) / 2;
  L.x_min = cx - L.plot_w / s / 2, L.x_max = cx + L.plot_w / s / 2;
  L.y_min = cy - L.plot_h / s / 2, L.y_max = cy + L.plot_h / s / 2;
  // At least as wide as the legend lines (up to about 980 px at 13 px), so a narrow plot does not cut them.
  L.width = std::max(kLeft + L.plot_w + kBarGap + kBarWidth + kRight, kMinWidth);
  L.height = kTop + L.plot_h + kBottom;
}

void draw_obstacle_footprints(cairo_t* cr, const TopView& v, const TeamPathsLayout& L) {
  for (const auto& [tris, t] : v.obstacles) {
    footprint_path(cr, tris, L);
    const bool moving = !std::isnan(t);
    set_colour(cr, moving ? time_colour((t - L.t_min) / (L.t_max - L.t_min)) : kObstacleFill, moving ? 0.35 : 1);
    cairo_fill(cr);
  }
}

/// A robot's path: every sample interval in the colour of its mid time, over a wider line in
/// the robot's own colour, so that crossing paths can be told apart.
void draw_path(cairo_t* cr, const std::vector<Eigen::Vector2d>& path, const std::vector<double>& t, int member,
               const TeamPathsLayout& L) {
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_new_path(cr);
  for (size_t i = 0; i < path.size(); ++i) {
    const auto p = L.to_px(path[i].x(), path[i].y());
    if (i == 0) cairo_move_to(cr, p[0], p[1]);
    else cairo_line_to(cr, p[0], p[1]);
  }
  set_colour(cr, team_colour(member));
  cairo_set_line_width(cr, 9);
  cairo_stroke(cr);
  cairo_set_line_width(cr, 5);
  for (size_t i = 1; i < path.size(); ++i) {
    const auto a = L.to_px(path[i - 1].x(), path[i - 1].y()), b = L.to_px(path[i].x(), path[i].y());
    cairo_move_to(cr, a[0], a[1]);
    cairo_line_to(cr, b[0], b[1]);
    set_colour(cr, time_colour(((t[i - 1] + t[i]) / 2 - L.t_min) / (L.t_max - L.t_min)));
    cairo_stroke(cr);
  }
}

/// A dot at every whole step of the colour bar's ticks (about ten over the team's time span), so
/// that speed shows as the dots' spacing.
void draw_time_dots(cairo_t* cr, const std::vector<Eigen::Vector2d>& path, const std::vector<double>& t,
                    const TeamPathsLayout& L) {
  const double step = render_detail::nice_step((L.t_max - L.t_min) / 10);
  for (double tk = std::ceil(t.front() / step) * step; tk <= t.back() + 1e-9; tk += step) {
    const size_t i = static_cast<size_t>(std::lower_bound(t.begin(), t.end(), tk - 1e-9) - t.begin());
    if (i >= path.size()) break;
    const auto p = L.to_px(path[i].x(), path[i].y());
    cairo_new_path(cr);
    cairo_arc(cr, p[0], p[1], 3.6, 0, 2 * M_PI);
    set_colour(cr, time_colour((tk - L.t_min) / (L.t_max - L.t_min)));
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
  }
}

/// Rings where the robot stands still for longer than min_wait, between its first and last
/// motion, labelled with the interval; returns how many.
int draw_waits(cairo_t* cr, const std::vector<Eigen::Vector2d>& path, const std::vector<double>& t,
               const TeamPathsOptions& o, const TeamPathsLayout& L) {
  // Still: within 1 mm of where the wait began (the planner's trajectories stop exactly).
  int waits = 0;
  for (size_t i = 0; i + 1 < path.size();) {
    size_t j = i;
    while (j + 1 < path.size() && (path[j + 1] - path[i]).norm() < 1e-3) ++j;
    const bool inner = i > 0 && j + 1 < path.size();
    if (inner && t[j] - t[i] > o.min_wait) {
      const auto p = L.to_px(path[i].x(), path[i].y());
      cairo_new_path(cr);
      cairo_arc(cr, p[0], p[1], 11, 0, 2 * M_PI);
      set_colour(cr, time_colour(((t[i] + t[j]) / 2 - L.t_min) / (L.t_max - L.t_min)));
      cairo_set_line_width(cr, 3);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      draw_text(cr, "waits " + render_detail::format_fixed(t[i], 1) + "\u2013" + render_detail::format_fixed(t[j], 1) + " s",
                p[0] + 15, p[1] + 4, 12, HAlign::Left, VAlign::Middle);
      ++waits;
    }
    i = j + 1;
  }
  return waits;
}

/// A name on a white box, in the robot's colour, beside point p [px].
void name_label(cairo_t* cr, const std::string& text, std::array<double, 2> p, const Rgb& c) {
  const double w = render_detail::text_width(cr, text, 14, true);
  cairo_rectangle(cr, p[0] + 8, p[1] - 22, w + 8, 19);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_fill(cr);
  set_colour(cr, c);
  draw_text(cr, text, p[0] + 12, p[1] - 12.5, 14, HAlign::Left, VAlign::Middle, true);
}

/// Each robot's bodies at the frame times: filled lightly and outlined in the time's colour, over
/// the path, under the start and goal bodies.
void draw_frame_footprints(cairo_t* cr, const TopView& v, const std::vector<double>& frame_times, const TeamPathsLayout& L) {
  for (const std::vector<Footprints>& robot : v.frames)
    for (size_t k = 0; k < robot.size(); ++k) {
      const Rgb c = time_colour((frame_times[k] - L.t_min) / (L.t_max - L.t_min));
      footprint_path(cr, robot[k], L);
      set_colour(cr, c, 0.3);
      cairo_fill_preserve(cr);
      set_colour(cr, c);
      cairo_set_line_width(cr, 1.5);
      cairo_stroke(cr);
    }
}

/// Bodies at the start (outlined) and goal (filled), each robot named at its start.
void draw_bodies(cairo_t* cr, const TopView& v, const std::vector<RobotMotionView>& robots, const TeamPathsLayout& L) {
  for (size_t r = 0; r < robots.size(); ++r) {
    const Rgb c = team_colour(static_cast<int>(r));
    footprint_path(cr, v.goal[r], L);
    set_colour(cr, c, 0.55);
    cairo_fill_preserve(cr);
    set_colour(cr, c);
    cairo_set_line_width(cr, 2);
    cairo_stroke(cr);
    footprint_path(cr, v.start[r], L);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.6);
    cairo_fill_preserve(cr);
    set_colour(cr, c);
    const double dash[2] = {5, 3};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  for (size_t r = 0; r < robots.size(); ++r) {
    const Eigen::Vector2d& s = L.paths[r].front();
    name_label(cr, robots[r].robot->name, L.to_px(s.x(), s.y()), team_colour(static_cast<int>(r)));
  }
}

void draw_colour_bar(cairo_t* cr, const TeamPathsLayout& L) {
  const double x = L.plot_x + L.plot_w + kBarGap, y = L.plot_y, h = L.plot_h;
  const int steps = std::max(2, static_cast<int>(h));
  for (int k = 0; k < steps; ++k) {
    cairo_rectangle(cr, x, y + h - (k + 1) * h / steps, kBarWidth, h / steps + 0.5);
    set_colour(cr, time_colour((k + 0.5) / steps));
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, x + 0.5, y + 0.5, kBarWidth - 1, h - 1);
  cairo_stroke(cr);
  const render_detail::Ticks ticks = render_detail::nice_ticks(L.t_min, L.t_max, 6);
  for (double t : ticks.values) {
    const double ty = y + h - (t - L.t_min) / (L.t_max - L.t_min) * h;
    cairo_move_to(cr, x + kBarWidth, ty);
    cairo_line_to(cr, x + kBarWidth + 5, ty);
    cairo_stroke(cr);
    draw_text(cr, render_detail::format_fixed(t, ticks.decimals), x + kBarWidth + 8, ty, 12, HAlign::Left, VAlign::Middle);
  }
  draw_text(cr, "time [s]", x + kBarWidth + 48, y + h / 2, 13, HAlign::Centre, VAlign::Middle, false, -M_PI / 2);
}

/// The time dots' step, as few digits as it needs.
std::string step_text(const TeamPathsLayout& L) {
  const double step = render_detail::nice_step((L.t_max - L.t_min) / 10);
  return render_detail::format_fixed(step, std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9))));
}

void draw_paths_title(cairo_t* cr, const Scene& scene, const TeamPathsOptions& o, const TeamPathsLayout& L) {
  std::string title = o.title;
  if (title.empty()) title = (scene.name.empty() ? std::string("team") : scene.name) + " \u2014 paths of the team (colour: time)";
  cairo_set_source_rgb(cr, 0, 0, 0);
  draw_text(cr, title, 20, 30, 19, HAlign::Left, VAlign::Baseline, true);
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  const std::string frames = o.frame_times.empty() ? std::string()
                                                   : "; thin outlines: footprint at the " + std::to_string(o.frame_times.size()) +
                                                         " frame times";
  draw_text(cr, "top view; dashed outline: start, filled: goal" + frames + "; path over a band in its robot's colour, a dot every " +
                    step_text(L) + " s", 20, 54, 13);
  draw_text(cr, "grey: obstacles at the robots' height (moving ones at " +
                    (o.frame_times.empty() ? std::string("six instants") : std::string("the frame times")) +
                    ", in their time's colour)" +
                    std::string(std::count_if(L.waits.begin(), L.waits.end(), [](int w) { return w > 0; }) ? "; ring: the robot waits" : ""),
            20, 74, 13);
}

}  // namespace

Rgb team_colour(int member) {
  const int n = sizeof kTeamPalette / sizeof kTeamPalette[0];
  return hex_colour(kTeamPalette[((member % n) + n) % n]);
}

bool is_planar_robot(const RobotModel& robot) {
  if (robot.num_dofs() != 2) return false;
  for (const Joint& j : robot.joints)
    switch (j.type) {
      case JointType::Revolute: return false;
      case JointType::Prismatic: break;
    }
  return true;
}

bool has_top_view(const RobotModel& robot) { return is_planar_robot(robot) || robot.planar_base.has_value(); }

namespace {
/// The link a <planar_base>'s joints carry: the child of the last of them from the base out.
int planar_base_link(const RobotModel& robot) {
  const PlanarBase& b = *robot.planar_base;
  int link = robot.num_links() - 1;
  for (int j : robot.topology.joint_order) {
    const int d = robot.joints[static_cast<size_t>(j)].dof;
    if (d >= 0 && (d == b.dof_x || d == b.dof_y || d == b.dof_heading)) link = robot.joints[static_cast<size_t>(j)].child_link;
  }
  return link;
}
}  // namespace

Eigen::Vector2d planar_position(const RobotModel& robot, const Eigen::VectorXd& q) {
  KinematicsData data = make_kinematics_data(robot);
  forward_kinematics(robot, q, data);
  const int link = robot.planar_base && !is_planar_robot(robot) ? planar_base_link(robot) : robot.num_links() - 1;
  const Eigen::Vector3d p = data.X_WL[static_cast<size_t>(link)].translation();
  return {p.x(), p.y()};
}

std::array<double, 2> TeamPathsLayout::to_px(double x, double y) const {
  return {plot_x + (x - x_min) / (x_max - x_min) * plot_w, plot_y + plot_h - (y - y_min) / (y_max - y_min) * plot_h};
}

TeamPathsLayout render_team_paths(const Scene& scene, const std::vector<RobotMotionView>& robots,
                                  const TeamPathsOptions& options, const std::string& path) {
  if (robots.empty()) throw InputError("team paths: no robot to draw");
  if (options.plot_size < 120 || options.plot_size > 8000) throw InputError("team paths: plot size must lie in 120…8000 px");
  for (const RobotMotionView& r : robots) {
    if (!r.robot || !r.trajectory) throw InputError("team paths: robot or trajectory missing");
    if (!has_top_view(*r.robot))
      throw InputError("team paths: robot '" + r.robot->name + "' is not planar (two prismatic dimensions) and has no <planar_base>");
    render_detail::check_trajectory(*r.trajectory, r.robot->num_dofs(), "team paths, robot '" + r.robot->name + "'");
  }
  TeamPathsLayout L;
  for (double t : options.frame_times)
    if (!std::isfinite(t)) throw InputError("team paths: a frame time is not finite");
  const TopView v = gather(scene, robots, options.frame_times, L);
  lay_out(v, options, L);
  Canvas canvas(L.width, L.height);
  cairo_t* cr = canvas.cr();
  Axes ax;
  ax.px = L.plot_x, ax.py = L.plot_y, ax.pw = L.plot_w, ax.ph = L.plot_h;
  ax.x0 = L.x_min, ax.x1 = L.x_max, ax.y0 = L.y_min, ax.y1 = L.y_max;
  render_detail::AxisStyle style;
  style.x_ticks = std::max(3, L.plot_w / 80), style.y_ticks = std::max(3, L.plot_h / 80);
  render_detail::draw_axes(cr, ax, "x [m]", "y [m]", style);
  cairo_save(cr);
  cairo_rectangle(cr, ax.px, ax.py, ax.pw, ax.ph);
  cairo_clip(cr);
  draw_obstacle_footprints(cr, v, L);
  for (size_t r = 0; r < robots.size(); ++r) {
    if (options.termination && (*options.termination)()) throw Terminated();
    draw_path(cr, L.paths[r], v.times[r], static_cast<int>(r), L);
  }
  for (size_t r = 0; r < robots.size(); ++r) draw_time_dots(cr, L.paths[r], v.times[r], L);
  for (size_t r = 0; r < robots.size(); ++r) L.waits.push_back(draw_waits(cr, L.paths[r], v.times[r], options, L));
  draw_frame_footprints(cr, v, options.frame_times, L);
  draw_bodies(cr, v, robots, L);
  cairo_restore(cr);
  draw_colour_bar(cr, L);
  draw_paths_title(cr, scene, options, L);
  canvas.write_png(path);
  return L;
}

}  // namespace tvplan
