#include "render/canvas.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace tvplan::render_detail {

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
  // cairo's image surfaces are limited to 32767 px a side.
  if (width <= 0 || height <= 0 || width > 32767 || height > 32767)
    throw InputError("picture size " + std::to_string(width) + "×" + std::to_string(height) +
                     " px is outside 1…32767 px a side");
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    std::string why = cairo_status_to_string(cairo_surface_status(surface_));
    cairo_surface_destroy(surface_);
    throw InputError("cannot create a " + std::to_string(width) + "×" + std::to_string(height) +
                     " px picture: " + why);
  }
  cr_ = cairo_create(surface_);
  // Grey-scale anti-aliasing and no hinting: text looks the same at every position and the
  // bytes do not depend on sub-pixel (LCD) settings of the machine.
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr_, fo);
  cairo_font_options_destroy(fo);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Canvas::write_png(const std::string& path) const {
  if (path.empty()) throw InputError("no output path given for the picture");
  cairo_surface_flush(surface_);
  // Temporary file in the same folder, so rename() is atomic (same file system).
  const std::string tmp = path + ".tmp-" + std::to_string(static_cast<long>(getpid()));
  cairo_status_t st = cairo_surface_write_to_png(surface_, tmp.c_str());
  if (st != CAIRO_STATUS_SUCCESS) {
    std::remove(tmp.c_str());
    throw InputError(path, 0, std::string("cannot write PNG: ") + cairo_status_to_string(st));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(path, 0, "cannot write PNG: " + why);
  }
}

void blit(const Canvas& canvas, const RgbaImage& image, int x, int y) {
  cairo_surface_t* s = canvas.surface();
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int j = 0; j < image.height; ++j) {
    const int yy = y + j;
    if (yy < 0 || yy >= canvas.height()) continue;
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<size_t>(yy) * stride);
    for (int i = 0; i < image.width; ++i) {
      const int xx = x + i;
      if (xx < 0 || xx >= canvas.width()) continue;
      const std::uint8_t* p = image.at(i, j);
      // Opaque, so premultiplication does not change the colour.
      row[xx] = 0xFF000000u | (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | std::uint32_t(p[2]);
    }
  }
  cairo_surface_mark_dirty(s);
}

void set_colour(cairo_t* cr, const Rgb& c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

Rgb hex_colour(unsigned rgb) {
  return Rgb{((rgb >> 16) & 0xFF) / 255.0f, ((rgb >> 8) & 0xFF) / 255.0f, (rgb & 0xFF) / 255.0f};
}

static void select_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& text, double size, bool bold) {
  select_font(cr, size, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size, HAlign h, VAlign v, bool bold,
               double angle) {
  select_font(cr, size, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  double dx = 0, dy = 0;
  if (h == HAlign::Centre) dx = -e.x_advance / 2;
  if (h == HAlign::Right) dx = -e.x_advance;
  // Vertical anchors use the font's ascent (not the string's ink) so labels line up.
  const double cap = fe.ascent * 0.72;
  if (v == VAlign::Top) dy = fe.ascent * 0.8;
  if (v == VAlign::Middle) dy = cap / 2;
  if (v == VAlign::Bottom) dy = -fe.descent;
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, dx, dy);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

double nice_step(double rough) {
  if (!(rough > 0) || !std::isfinite(rough)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(rough)));
  const double m = rough / p;
  double n = 10;
  if (m <= 1.0001) n = 1;
  else if (m <= 2.0001) n = 2;
  else if (m <= 5.0001) n = 5;
  return n * p;
}

static Ticks nice_ticks_exact(double lo, double hi, int target);

Ticks nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1;
  // At least three labelled ticks, so every axis shows its scale and direction: ask for
  // more until the nice step gives them (a 1-2-5 step divides any range into ≥ 3 by target 7).
  for (int want = std::max(1, target); want < target + 8; ++want) {
    Ticks t = nice_ticks_exact(lo, hi, want);
    if (t.values.size() >= 3) return t;
  }
  return nice_ticks_exact(lo, hi, target + 8);
}

static Ticks nice_ticks_exact(double lo, double hi, int target) {
  Ticks t;
  t.step = nice_step((hi - lo) / std::max(1, target));
  const double first = std::ceil(lo / t.step - 1e-9) * t.step;
  for (int k = 0;; ++k) {
    double v = first + k * t.step;
    if (v > hi + t.step * 1e-9) break;
    if (std::abs(v) < t.step * 1e-9) v = 0;  // print 0, not -1e-17
    t.values.push_back(v);
    if (k > 1000) break;
  }
  t.decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(t.step) - 1e-9)));
  return t;
}

std::string format_fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, std::min(decimals, 9)), value);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    bool zero = s.find_first_not_of("-0.") == std::string::npos;
    if (zero) s.erase(0, 1);
  }
  // U+2212 MINUS SIGN reads better than a hyphen in print.
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

void draw_axes(cairo_t* cr, const Axes& a, const std::string& x_label, const std::string& y_label,
               const AxisStyle& style) {
  const Ticks xt = nice_ticks(a.x0, a.x1, style.x_ticks);
  const Ticks yt = nice_ticks(a.y0, a.y1, style.y_ticks);
  const double fs = style.font_size;
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  if (style.grid) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_set_line_width(cr, 1);
    for (double v : xt.values) {
      const double x = std::round(a.sx(v)) + 0.5;
      cairo_move_to(cr, x, a.py);
      cairo_line_to(cr, x, a.py + a.ph);
    }
    for (double v : yt.values) {
      const double y = std::round(a.sy(v)) + 0.5;
      cairo_move_to(cr, a.px, y);
      cairo_line_to(cr, a.px + a.pw, y);
    }
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, a.px + 0.5, a.py + 0.5, a.pw - 1, a.ph - 1);
  cairo_stroke(cr);
  const double tick = 5;
  double max_label_w = 0;
  for (double v : xt.values) {
    const double x = std::round(a.sx(v)) + 0.5;
    cairo_move_to(cr, x, a.py + a.ph);
    cairo_line_to(cr, x, a.py + a.ph + tick);
    cairo_stroke(cr);
    if (style.x_tick_labels)
      draw_text(cr, format_fixed(v, xt.decimals), x, a.py + a.ph + tick + 3, fs, HAlign::Centre, VAlign::Top);
  }
  for (double v : yt.values) {
    const double y = std::round(a.sy(v)) + 0.5;
    cairo_move_to(cr, a.px - tick, y);
    cairo_line_to(cr, a.px, y);
    cairo_stroke(cr);
    const std::string s = format_fixed(v, yt.decimals);
    max_label_w = std::max(max_label_w, text_width(cr, s, fs));
    draw_text(cr, s, a.px - tick - 4, y, fs, HAlign::Right, VAlign::Middle);
  }
  if (!x_label.empty())
    draw_text(cr, x_label, a.px + a.pw / 2, a.py + a.ph + tick + 6 + fs * 1.25, fs, HAlign::Centre, VAlign::Top);
  if (!y_label.empty())
    draw_text(cr, y_label, a.px - tick - 10 - max_label_w, a.py + a.ph / 2, fs, HAlign::Centre, VAlign::Bottom, false,
              -M_PI / 2);
  cairo_restore(cr);
}

DisplayUnit position_unit(JointType type) {
  switch (type) {
    case JointType::Revolute: return {180 / M_PI, "deg"};
    case JointType::Prismatic: return {1, "m"};
  }
  return {1, ""};
}
DisplayUnit velocity_unit(JointType type) {
  switch (type) {
    case JointType::Revolute: return {180 / M_PI, "deg/s"};
    case JointType::Prismatic: return {1, "m/s"};
  }
  return {1, ""};
}
DisplayUnit effort_unit(JointType type) { return {1, effort_unit_name(type)}; }

void check_trajectory(const SampledTrajectory& tr, int num_dofs, const std::string& what) {
  if (tr.t.empty()) throw InputError(what + ": the trajectory has no samples");
  if (tr.states.size() != tr.t.size())
    throw InputError(what + ": the trajectory has " + std::to_string(tr.t.size()) + " times but " +
                     std::to_string(tr.states.size()) + " states");
  for (size_t i = 0; i < tr.t.size(); ++i) {
    if (!std::isfinite(tr.t[i])) throw InputError(what + ": sample " + std::to_string(i) + " has a non-finite time");
    if (i > 0 && !(tr.t[i] > tr.t[i - 1]))
      throw InputError(what + ": sample times must increase, but t[" + std::to_string(i) + "] = " +
                       std::to_string(tr.t[i]) + " s follows " + std::to_string(tr.t[i - 1]) + " s");
    if (tr.states[i].q.size() != num_dofs)
      throw InputError(what + ": sample " + std::to_string(i) + " has " + std::to_string(tr.states[i].q.size()) +
                       " positions, the robot has " + std::to_string(num_dofs) + " configuration dimensions");
    if (!tr.states[i].q.allFinite())
      throw InputError(what + ": sample " + std::to_string(i) + " has a non-finite position");
  }
}

}  // namespace tvplan::render_detail
