#include "figures/plot_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dancevo::figures {

void draw_text(cairo_t* cr, double x, double y, const std::string& text, double size) {
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

void start_page(cairo_t* cr, double left, const std::string& title) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  draw_text(cr, left, 24, title, 16);
}

void draw_time_axis(cairo_t* cr, double y, double left, double width, double t0, double t1) {
  const double span = std::max(t1 - t0, 1e-3);
  const double raw = span / 10;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double tick = raw / power < 2 ? power : raw / power < 5 ? 2 * power : 5 * power;
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  for (double t = std::ceil(t0 / tick) * tick; t <= t1 + 1e-9; t += tick) {
    const double x = left + width * (t - t0) / span;
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x, y + 5);
    cairo_stroke(cr);
    char label[32];
    std::snprintf(label, sizeof(label), "%g", std::round(t * 1000) / 1000);
    draw_text(cr, x - 10, y + 18, label, 11);
  }
  draw_text(cr, left + width / 2 - 30, y + 36, "time (s)", 12);
}

}  // namespace dancevo::figures
