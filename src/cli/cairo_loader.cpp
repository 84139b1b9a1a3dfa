// The cairo entry points that src/render/ calls, resolved from libcairo when a picture is first
// drawn instead of when the program starts.
//
// Why: libcairo brings fontconfig, freetype, pixman, libpng and the X11/xcb client libraries;
// mapping and relocating them cost about 4 ms of processor time at every start (a program
// linked with cairo alone: 5.3–7.3 ms task-clock, without it 1.3–2.2 ms), and `tvplan plan
// --no-render`, `check`, `rate` and `verify` draw nothing (issue 21 item 2). The tvplan executable
// links this file and drops libcairo from its needed libraries (--as-needed, CMakeLists.txt); the
// tests and tools link libcairo itself. As in osmesa_loader.cpp, the prototypes come from
// <cairo.h>, so a forwarder whose signature disagrees with the header does not compile. The list
// is every cairo function src/render/ calls; one it misses is resolved from libcairo at link
// time, and the executable then loads libcairo at start-up again (`ldd build/tvplan` shows it).
#include <cairo.h>

#include "cli/lazy_library.h"

TVPLAN_LAZY_LIBRARY(cairo_symbol, "libcairo", "the pictures", "libcairo.so.2", "libcairo.so")

#define TVPLAN_CAIRO_FORWARD(ret, name, params, args) TVPLAN_LAZY_FORWARD(cairo_symbol, ret, , name, params, args)

extern "C" {
// clang-format off
TVPLAN_CAIRO_FORWARD(void, cairo_arc, (cairo_t *cr, double xc, double yc, double radius, double angle1, double angle2), (cr, xc, yc, radius, angle1, angle2))
TVPLAN_CAIRO_FORWARD(void, cairo_clip, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(void, cairo_close_path, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(cairo_t *, cairo_create, (cairo_surface_t *target), (target))
TVPLAN_CAIRO_FORWARD(void, cairo_destroy, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(void, cairo_fill, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(void, cairo_fill_preserve, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(void, cairo_font_extents, (cairo_t *cr, cairo_font_extents_t *extents), (cr, extents))
TVPLAN_CAIRO_FORWARD(cairo_font_options_t *, cairo_font_options_create, (void), ())
TVPLAN_CAIRO_FORWARD(void, cairo_font_options_destroy, (cairo_font_options_t *options), (options))
TVPLAN_CAIRO_FORWARD(void, cairo_font_options_set_antialias, (cairo_font_options_t *options, cairo_antialias_t antialias), (options, antialias))
TVPLAN_CAIRO_FORWARD(void, cairo_font_options_set_hint_metrics, (cairo_font_options_t *options, cairo_hint_metrics_t hint_metrics), (options, hint_metrics))
TVPLAN_CAIRO_FORWARD(void, cairo_font_options_set_hint_style, (cairo_font_options_t *options, cairo_hint_style_t hint_style), (options, hint_style))
TVPLAN_CAIRO_FORWARD(cairo_pattern_t *, cairo_get_source, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(cairo_surface_t *, cairo_image_surface_create, (cairo_format_t format, int width, int height), (format, width, height))
TVPLAN_CAIRO_FORWARD(unsigned char *, cairo_image_surface_get_data, (cairo_surface_t *surface), (surface))
TVPLAN_CAIRO_FORWARD(int, cairo_image_surface_get_stride, (cairo_surface_t *surface), (surface))
TVPLAN_CAIRO_FORWARD(void, cairo_line_to, (cairo_t *cr, double x, double y), (cr, x, y))
TVPLAN_CAIRO_FORWARD(void, cairo_move_to, (cairo_t *cr, double x, double y), (cr, x, y))
TVPLAN_CAIRO_FORWARD(void, cairo_new_path, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(void, cairo_paint, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(void, cairo_pattern_set_filter, (cairo_pattern_t *pattern, cairo_filter_t filter), (pattern, filter))
TVPLAN_CAIRO_FORWARD(void, cairo_rectangle, (cairo_t *cr, double x, double y, double width, double height), (cr, x, y, width, height))
TVPLAN_CAIRO_FORWARD(void, cairo_restore, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(void, cairo_rotate, (cairo_t *cr, double angle), (cr, angle))
TVPLAN_CAIRO_FORWARD(void, cairo_save, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(void, cairo_scale, (cairo_t *cr, double sx, double sy), (cr, sx, sy))
TVPLAN_CAIRO_FORWARD(void, cairo_select_font_face, (cairo_t *cr, const char *family, cairo_font_slant_t slant, cairo_font_weight_t weight), (cr, family, slant, weight))
TVPLAN_CAIRO_FORWARD(void, cairo_set_dash, (cairo_t *cr, const double *dashes, int num_dashes, double offset), (cr, dashes, num_dashes, offset))
TVPLAN_CAIRO_FORWARD(void, cairo_set_fill_rule, (cairo_t *cr, cairo_fill_rule_t fill_rule), (cr, fill_rule))
TVPLAN_CAIRO_FORWARD(void, cairo_set_font_options, (cairo_t *cr, const cairo_font_options_t *options), (cr, options))
TVPLAN_CAIRO_FORWARD(void, cairo_set_font_size, (cairo_t *cr, double size), (cr, size))
TVPLAN_CAIRO_FORWARD(void, cairo_set_line_cap, (cairo_t *cr, cairo_line_cap_t line_cap), (cr, line_cap))
TVPLAN_CAIRO_FORWARD(void, cairo_set_line_join, (cairo_t *cr, cairo_line_join_t line_join), (cr, line_join))
TVPLAN_CAIRO_FORWARD(void, cairo_set_line_width, (cairo_t *cr, double width), (cr, width))
TVPLAN_CAIRO_FORWARD(void, cairo_set_source_rgb, (cairo_t *cr, double red, double green, double blue), (cr, red, green, blue))
TVPLAN_CAIRO_FORWARD(void, cairo_set_source_rgba, (cairo_t *cr, double red, double green, double blue, double alpha), (cr, red, green, blue, alpha))
TVPLAN_CAIRO_FORWARD(void, cairo_set_source_surface, (cairo_t *cr, cairo_surface_t *surface, double x, double y), (cr, surface, x, y))
TVPLAN_CAIRO_FORWARD(void, cairo_show_text, (cairo_t *cr, const char *utf8), (cr, utf8))
TVPLAN_CAIRO_FORWARD(const char *, cairo_status_to_string, (cairo_status_t status), (status))
TVPLAN_CAIRO_FORWARD(void, cairo_stroke, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(void, cairo_stroke_preserve, (cairo_t *cr), (cr))
TVPLAN_CAIRO_FORWARD(void, cairo_surface_destroy, (cairo_surface_t *surface), (surface))
TVPLAN_CAIRO_FORWARD(void, cairo_surface_flush, (cairo_surface_t *surface), (surface))
TVPLAN_CAIRO_FORWARD(void, cairo_surface_mark_dirty, (cairo_surface_t *surface), (surface))
TVPLAN_CAIRO_FORWARD(cairo_status_t, cairo_surface_status, (cairo_surface_t *surface), (surface))
TVPLAN_CAIRO_FORWARD(cairo_status_t, cairo_surface_write_to_png, (cairo_surface_t *surface, const char *filename), (surface, filename))
TVPLAN_CAIRO_FORWARD(void, cairo_text_extents, (cairo_t *cr, const char *utf8, cairo_text_extents_t *extents), (cr, utf8, extents))
TVPLAN_CAIRO_FORWARD(void, cairo_translate, (cairo_t *cr, double tx, double ty), (cr, tx, ty))
// clang-format on
}
