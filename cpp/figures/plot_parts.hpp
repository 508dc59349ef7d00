#pragma once
// Private to cpp/figures: the pieces every figure draws the same way (text, a
// time axis with round ticks), so that the pictures read alike.
#include <cairo.h>

#include <string>

namespace dancevo::figures {

void draw_text(cairo_t* cr, double x, double y, const std::string& text, double size = 12);

// A white page with `title` in bold black at the top left; the pen stays black
// and bold.
void start_page(cairo_t* cr, double left, const std::string& title);

// Ticks every 1, 2 or 5 times a power of ten, about ten across the plot from
// `left` to `left + width`, labelled in seconds from `t0` to `t1`, under `y`.
void draw_time_axis(cairo_t* cr, double y, double left, double width, double t0, double t1);

}  // namespace dancevo::figures
