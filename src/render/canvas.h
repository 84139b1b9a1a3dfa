// tvplan — internal cairo helpers shared by the strip, c-space and plot pictures.
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "render/render.h"

namespace tvplan::render_detail {

/// An ARGB32 image surface with its drawing context, freed together.
class Canvas {
 public:
  /// Throws InputError if cairo cannot make a surface of that size.
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  cairo_t* cr() const { return cr_; }
  cairo_surface_t* surface() const { return surface_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /// Writes the PNG to a temporary file next to `path` and renames it into place, so readers
  /// never see half a file. Throws InputError(path, ...) on failure.
  void write_png(const std::string& path) const;

 private:
  int width_, height_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

/// Copies RGBA pixels (top row first) into `canvas` at (x, y), opaque.
void blit(const Canvas& canvas, const RgbaImage& image, int x, int y);

void set_colour(cairo_t* cr, const Rgb& c, double alpha = 1);
Rgb hex_colour(unsigned rgb);

enum class HAlign { Left, Centre, Right };
enum class VAlign { Top, Middle, Baseline, Bottom };
/// Text in DejaVu Sans at `size` [px], anchored at (x, y); `angle` [rad] rotates about the anchor.
void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size, HAlign h = HAlign::Left,
               VAlign v = VAlign::Baseline, bool bold = false, double angle = 0);
double text_width(cairo_t* cr, const std::string& text, double size, bool bold = false);

/// "Nice" tick positions (1, 2, 5 × 10^k steps) covering [lo, hi] with about `target` ticks.
struct Ticks {
  std::vector<double> values;
  double step = 1;
  int decimals = 0; ///< digits after the point that show every tick distinctly
};
Ticks nice_ticks(double lo, double hi, int target);
double nice_step(double rough);
std::string format_fixed(double value, int decimals);

/// A rectangular plot area [px] with linear data ranges; y grows upwards.
struct Axes {
  double px = 0, py = 0, pw = 1, ph = 1; ///< top-left and size [px]
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1; ///< data ranges (display units)
  double sx(double x) const { return px + (x - x0) / (x1 - x0) * pw; }
  double sy(double y) const { return py + ph - (y - y0) / (y1 - y0) * ph; }
};

struct AxisStyle {
  double font_size = 13;
  bool grid = true;         ///< light grid lines at the ticks
  bool x_tick_labels = true;
  int x_ticks = 6, y_ticks = 5;
};
/// Frame, ticks, tick labels and axis labels (labels may be empty).
void draw_axes(cairo_t* cr, const Axes& axes, const std::string& x_label, const std::string& y_label,
               const AxisStyle& style);

/// Display conversion of one configuration dimension: factor SI → shown unit, and its name.
struct DisplayUnit {
  double factor = 1;
  std::string name = "m";
};
DisplayUnit position_unit(JointType type);       ///< deg or m
DisplayUnit velocity_unit(JointType type);       ///< deg/s or m/s
DisplayUnit effort_unit(JointType type);         ///< N·m or N

/// Throws InputError unless the trajectory has increasing times and `num_dofs`-sized positions.
void check_trajectory(const SampledTrajectory& trajectory, int num_dofs, const std::string& what);

}  // namespace tvplan::render_detail
