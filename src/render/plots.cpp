// Joint plots over time: position, velocity and torque/force per joint with the joint's limits
// (dissertation figure 9.11 plots torque over time; the torque rating of section 6.2 compares
// it with the limit θ_j, eq. 6.9/6.10, so the plot draws ±θ_j and marks the overload).
#include <algorithm>
#include <cmath>
#include <tuple>

#include "kinematics/kinematics.h"
#include "render/canvas.h"
#include "render/render.h"

namespace tvplan {
namespace {

using render_detail::Axes;
using render_detail::Canvas;
using render_detail::DisplayUnit;
using render_detail::HAlign;
using render_detail::VAlign;
using render_detail::draw_text;
using render_detail::hex_colour;
using render_detail::set_colour;

const Rgb kCurve = hex_colour(0x1F3B73);
const Rgb kLimit = hex_colour(0x9A9A9A);
const Rgb kTorqueLimit = hex_colour(0xC62828);
const Rgb kOver = hex_colour(0xE53935);

struct Series {
  std::vector<double> v;  ///< display units, one per sample
  double lower = -kInfinity, upper = kInfinity;  ///< limits (display units)
  bool is_torque = false;
};

/// The y range: the data, and each finite limit that is not far outside it (a limit ten
/// times the data would flatten the curve into a line). Torque limits always count: the
/// point of the torque panel is the distance to ±θ_j.
std::pair<double, double> y_range(const Series& s) {
  double lo = *std::min_element(s.v.begin(), s.v.end()), hi = *std::max_element(s.v.begin(), s.v.end());
  const double span = std::max(hi - lo, 1e-9);
  for (double lim : {s.lower, s.upper}) {
    if (!std::isfinite(lim)) continue;
    const bool near = lim >= lo - 1.0 * span && lim <= hi + 1.0 * span;
    if (s.is_torque || near) {
      lo = std::min(lo, lim);
      hi = std::max(hi, lim);
    }
  }
  if (!(hi - lo > 1e-9 * std::max(1.0, std::abs(hi)))) {
    const double pad = std::max(std::abs(hi) * 0.1, 1.0);
    return {lo - pad, hi + pad};
  }
  const double pad = 0.08 * (hi - lo);
  return {lo - pad, hi + pad};
}

void curve_path(cairo_t* cr, const Axes& ax, const std::vector<double>& t, const std::vector<double>& v) {
  cairo_new_path(cr);
  for (size_t i = 0; i < t.size(); ++i) {
    if (i == 0) cairo_move_to(cr, ax.sx(t[i]), ax.sy(v[i]));
    else cairo_line_to(cr, ax.sx(t[i]), ax.sy(v[i]));
  }
}

void dashed_line(cairo_t* cr, const Axes& ax, double y, const Rgb& c) {
  if (!(y > ax.y0 && y < ax.y1)) return;
  const double dash[2] = {6, 4};
  cairo_save(cr);
  cairo_set_dash(cr, dash, 2, 0);
  set_colour(cr, c);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, ax.px, std::round(ax.sy(y)) + 0.5);
  cairo_line_to(cr, ax.px + ax.pw, std::round(ax.sy(y)) + 0.5);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void draw_panel(cairo_t* cr, const Axes& ax, const std::vector<double>& t, const Series& s, const std::string& y_label,
                bool x_label) {
  render_detail::AxisStyle style;
  style.font_size = 12;
  style.x_ticks = std::max(3, static_cast<int>(ax.pw / 70));
  style.y_ticks = std::max(2, static_cast<int>(ax.ph / 32));
  render_detail::draw_axes(cr, ax, x_label ? "time [s]" : "", y_label, style);
  cairo_save(cr);
  cairo_rectangle(cr, ax.px, ax.py, ax.pw, ax.ph);
  cairo_clip(cr);
  if (s.is_torque && ax.y0 < 0 && ax.y1 > 0) {
    // Zero line: torque changes sign as gravity and inertia trade places.
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, ax.px, std::round(ax.sy(0)) + 0.5);
    cairo_line_to(cr, ax.px + ax.pw, std::round(ax.sy(0)) + 0.5);
    cairo_stroke(cr);
  }
  const Rgb lim = s.is_torque ? kTorqueLimit : kLimit;
  dashed_line(cr, ax, s.lower, lim);
  dashed_line(cr, ax, s.upper, lim);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  curve_path(cr, ax, t, s.v);
  set_colour(cr, kCurve);
  cairo_set_line_width(cr, 1.8);
  cairo_stroke(cr);
  if (s.is_torque) {
    // Redraw the parts beyond ±θ_j in red: clip to the regions outside the limits.
    cairo_new_path(cr);
    if (std::isfinite(s.upper) && s.upper < ax.y1) cairo_rectangle(cr, ax.px, ax.py, ax.pw, ax.sy(s.upper) - ax.py);
    if (std::isfinite(s.lower) && s.lower > ax.y0)
      cairo_rectangle(cr, ax.px, ax.sy(s.lower), ax.pw, ax.py + ax.ph - ax.sy(s.lower));
    cairo_clip(cr);
    curve_path(cr, ax, t, s.v);
    set_colour(cr, kOver);
    cairo_set_line_width(cr, 2.4);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

void check_plot_input(const RobotModel& robot, const SampledTrajectory& tr, const PlotOptions& o) {
  render_detail::check_trajectory(tr, robot.num_dofs(), "plots");
  if (robot.num_joints() < 1) throw InputError("plots: the robot has no joints");
  if (o.panel_width < 80 || o.panel_height < 50 || o.panel_width > 4000 || o.panel_height > 2000)
    throw InputError("plots: panel size must lie in 80…4000 × 50…2000 px");
  for (const Joint& j : robot.joints)
    if (j.dof < 0 || j.dof >= robot.num_dofs())
      throw InputError("plots: joint '" + j.name + "' follows no configuration dimension");
}

/// Position, velocity and effort of every joint over the samples, with their limits, in
/// display units; effort empty if the trajectory carries none.
struct JointSeries {
  std::vector<Series> pos, vel, eff;
  bool have_effort = false;
};

JointSeries joint_series(const RobotModel& robot, const SampledTrajectory& tr) {
  const int nj = robot.num_joints();
  const size_t ns = tr.t.size();
  // Velocities: the trajectory's own where present, else finite differences of q.
  bool have_qd = true;
  for (const auto& s : tr.states) have_qd = have_qd && s.qd.size() == robot.num_dofs();
  auto qd_at = [&](size_t i) -> Eigen::VectorXd {
    if (have_qd) return tr.states[i].qd;
    if (ns < 2) return Eigen::VectorXd::Zero(robot.num_dofs());
    const size_t a = i == 0 ? 0 : i - 1, b = i + 1 < ns ? i + 1 : i;
    return (tr.states[b].q - tr.states[a].q) / (tr.t[b] - tr.t[a]);
  };
  JointSeries js;
  js.have_effort = tr.effort.size() == ns;
  for (size_t i = 0; js.have_effort && i < ns; ++i) js.have_effort = tr.effort[i].size() == nj;

  // Joint values θ_j = a·q + b and θ̇_j = a·q̇ (Def. 4.6), per joint in display units.
  js.pos.resize(nj);
  js.vel.resize(nj);
  js.eff.resize(nj);
  Eigen::VectorXd theta(nj);
  for (size_t i = 0; i < ns; ++i) {
    joint_values(robot, tr.states[i].q, theta);
    const Eigen::VectorXd qd = qd_at(i);
    for (int j = 0; j < nj; ++j) {
      const Joint& J = robot.joints[j];
      js.pos[j].v.push_back(theta[j] * render_detail::position_unit(J.type).factor);
      js.vel[j].v.push_back(J.dep_a * qd[J.dof] * render_detail::velocity_unit(J.type).factor);
      if (js.have_effort) js.eff[j].v.push_back(tr.effort[i][j] * render_detail::effort_unit(J.type).factor);
    }
  }
  for (int j = 0; j < nj; ++j) {
    const Joint& J = robot.joints[j];
    const double pf = render_detail::position_unit(J.type).factor, vf = render_detail::velocity_unit(J.type).factor;
    js.pos[j].lower = J.lower * pf;
    js.pos[j].upper = J.upper * pf;
    js.vel[j].lower = -J.max_velocity * vf;
    js.vel[j].upper = J.max_velocity * vf;
    js.eff[j].lower = -J.max_effort;
    js.eff[j].upper = J.max_effort;
    js.eff[j].is_torque = true;
  }
  return js;
}

void draw_plot_legend(cairo_t* cr, const JointSeries& js) {
  double lx = 20;
  const double ly = 52;
  auto legend = [&](const Rgb& c, bool dashed, double w, const std::string& s) {
    cairo_save(cr);
    if (dashed) {
      const double d[2] = {6, 4};
      cairo_set_dash(cr, d, 2, 0);
    }
    set_colour(cr, c);
    cairo_set_line_width(cr, w);
    cairo_move_to(cr, lx, ly);
    cairo_line_to(cr, lx + 26, ly);
    cairo_stroke(cr);
    cairo_restore(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    draw_text(cr, s, lx + 32, ly, 13, HAlign::Left, VAlign::Middle);
    lx += 32 + render_detail::text_width(cr, s, 13) + 24;
  };
  legend(kCurve, false, 1.8, "planned");
  legend(kLimit, true, 1.5, "position / velocity limit");
  if (js.have_effort) {
    legend(kTorqueLimit, true, 1.5, "torque limit \u00b1\u03b8");
    // Shown only when some torque does exceed its limit, so its presence alone tells.
    bool over = false;
    for (const Series& e : js.eff)
      for (double v : e.v) over = over || v > e.upper || v < e.lower;
    if (over) legend(kOver, false, 2.4, "over the limit");
  }
}

/// The grid of panels: one row per joint (base → tips), columns position, velocity (, effort).
struct PanelGrid {
  int cols = 2, pw = 0, ph = 0;
  int left = 128, top = 104, hgap = 92, vgap = 34, bottom = 58, right = 24;
};

void draw_panels(cairo_t* cr, const RobotModel& robot, const SampledTrajectory& tr, const JointSeries& js, const PanelGrid& g) {
  const int nj = robot.num_joints();
  std::vector<int> order;
  if (static_cast<int>(robot.topology.joint_order.size()) == nj) order = robot.topology.joint_order;
  else
    for (int j = 0; j < nj; ++j) order.push_back(j);
  const char* headers[3] = {"position", "velocity", "torque / force"};
  for (int c = 0; c < g.cols; ++c) {
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    draw_text(cr, headers[c], g.left + c * (g.pw + g.hgap) + g.pw / 2.0, g.top - 14, 15, HAlign::Centre, VAlign::Baseline, true);
  }
  for (int r = 0; r < nj; ++r) {
    const int j = order[r];
    const Joint& J = robot.joints[j];
    const double y = g.top + r * (g.ph + g.vgap);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    draw_text(cr, J.name.empty() ? "joint " + std::to_string(j + 1) : J.name, 18, y + g.ph / 2.0, 14, HAlign::Centre,
              VAlign::Middle, true, -M_PI / 2);
    const Series* series[3] = {&js.pos[j], &js.vel[j], &js.eff[j]};
    const std::string units[3] = {render_detail::position_unit(J.type).name, render_detail::velocity_unit(J.type).name,
                                  render_detail::effort_unit(J.type).name};
    for (int c = 0; c < g.cols; ++c) {
      Axes ax;
      ax.px = g.left + c * (g.pw + g.hgap);
      ax.py = y;
      ax.pw = g.pw;
      ax.ph = g.ph;
      ax.x0 = tr.t.front();
      ax.x1 = tr.t.back() > tr.t.front() ? tr.t.back() : tr.t.front() + 1;
      std::tie(ax.y0, ax.y1) = y_range(*series[c]);
      draw_panel(cr, ax, tr.t, *series[c], units[c], r == nj - 1);
    }
  }
}

}  // namespace

void render_plots(const RobotModel& robot, const SampledTrajectory& tr, const PlotOptions& o, const std::string& path) {
  check_plot_input(robot, tr, o);
  const JointSeries js = joint_series(robot, tr);
  const int nj = robot.num_joints();
  PanelGrid g;
  g.cols = js.have_effort ? 3 : 2;
  g.pw = o.panel_width;
  g.ph = o.panel_height;
  const int width = g.left + g.cols * g.pw + (g.cols - 1) * g.hgap + g.right;
  const int height = g.top + nj * g.ph + (nj - 1) * g.vgap + g.bottom;
  Canvas canvas(width, height);
  cairo_t* cr = canvas.cr();

  std::string title = o.title;
  if (title.empty())
    title = (robot.name.empty() ? std::string("robot") : robot.name) +
            (js.have_effort ? " \u2014 joint positions, velocities and torques" : " \u2014 joint positions and velocities");
  cairo_set_source_rgb(cr, 0, 0, 0);
  draw_text(cr, title, 20, 30, 19, HAlign::Left, VAlign::Baseline, true);
  draw_plot_legend(cr, js);
  draw_panels(cr, robot, tr, js, g);
  canvas.write_png(path);
}

}  // namespace tvplan
