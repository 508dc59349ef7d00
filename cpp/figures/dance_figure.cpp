#include "figures/dance_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "figures/cairo_canvas.hpp"
#include "figures/plot_parts.hpp"
#include "measure/dance_figures.hpp"

namespace dancevo::figures {

namespace {

constexpr double kWidth = 1400, kLeft = 110, kRight = 20, kTop = 50;
constexpr double kRowHeight = 90, kRowGap = 26;
constexpr double kQuietestDb = -70.0;  // the loudness row's floor

struct Frame {
  double t0, t1;  // seconds
  double x(double t) const { return kLeft + (kWidth - kLeft - kRight) * (t - t0) / (t1 - t0); }
};

void draw_row_back(cairo_t* cr, double top, const std::string& label, const std::string& scale) {
  cairo_set_source_rgb(cr, 0.95, 0.95, 0.96);
  cairo_rectangle(cr, kLeft, top, kWidth - kLeft - kRight, kRowHeight);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  draw_text(cr, 8, top + 18, label, 12);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  draw_text(cr, 8, top + 36, scale, 10);
}

void draw_beats(cairo_t* cr, const Frame& frame, std::span<const double> beats, double top,
                double bottom) {
  cairo_set_source_rgba(cr, 0.85, 0.2, 0.1, 0.45);
  cairo_set_line_width(cr, 1.0);
  for (const double b : beats) {
    if (b < frame.t0 || b > frame.t1) continue;
    cairo_move_to(cr, frame.x(b), top);
    cairo_line_to(cr, frame.x(b), bottom);
  }
  cairo_stroke(cr);
}

void draw_loudness(cairo_t* cr, const Frame& frame, const Rhythm& rhythm, Stretch stretch,
                   double top) {
  draw_row_back(cr, top, "Song loudness", "-70 to 0 dB");
  cairo_set_source_rgb(cr, 0.35, 0.45, 0.7);
  const double bottom = top + kRowHeight;
  cairo_move_to(cr, frame.x(static_cast<double>(stretch.first_step) * rhythm.step_seconds), bottom);
  for (std::size_t k = stretch.first_step; k < stretch.end_step; ++k) {
    const double v = std::clamp((rhythm.level_db[k] - kQuietestDb) / -kQuietestDb, 0.0, 1.0);
    cairo_line_to(cr, frame.x((static_cast<double>(k) + 0.5) * rhythm.step_seconds),
                  bottom - v * (kRowHeight - 4));
  }
  cairo_line_to(cr, frame.x(static_cast<double>(stretch.end_step) * rhythm.step_seconds), bottom);
  cairo_close_path(cr);
  cairo_fill(cr);
}

void draw_speed(cairo_t* cr, const Frame& frame, const DancerTrace& dancer,
                std::span<const double> speed, double top_speed, double top) {
  char scale[64];
  std::snprintf(scale, sizeof(scale), "0 to %.0f deg/s", top_speed);
  draw_row_back(cr, top, dancer.name, scale);
  cairo_set_source_rgb(cr, 0.1, 0.45, 0.25);
  cairo_set_line_width(cr, 1.2);
  const double fps = dancer.performance->fps;
  bool started = false;
  for (std::size_t f = 0; f < speed.size(); ++f) {
    const double t = static_cast<double>(f) / fps;
    if (t < frame.t0 || t > frame.t1) continue;
    const double y = top + kRowHeight - 2 - std::min(1.0, speed[f] / top_speed) * (kRowHeight - 4);
    if (!started)
      cairo_move_to(cr, frame.x(t), y), started = true;
    else
      cairo_line_to(cr, frame.x(t), y);
  }
  cairo_stroke(cr);
}

}  // namespace

Picture draw_dance_figure(const Rhythm& rhythm, std::span<const DancerTrace> dancers,
                          Stretch stretch, const std::string& title) {
  if (dancers.empty()) throw std::invalid_argument("a dance figure needs at least one dancer");
  if (stretch.end_step > rhythm.steps() || stretch.first_step >= stretch.end_step)
    throw std::invalid_argument("the stretch of steps " + std::to_string(stretch.first_step) +
                                " to " + std::to_string(stretch.end_step) +
                                " is not inside the song's " + std::to_string(rhythm.steps()));
  const Frame frame{static_cast<double>(stretch.first_step) * rhythm.step_seconds,
                    static_cast<double>(stretch.end_step) * rhythm.step_seconds};
  std::vector<std::vector<double>> speeds;
  double top_speed = 1.0;
  for (const DancerTrace& dancer : dancers) {
    if (dancer.performance == nullptr ||
        motion::frame_count(rhythm.steps(), rhythm.step_seconds, dancer.performance->fps) !=
            dancer.performance->frames)
      throw std::invalid_argument("the dance of " + dancer.name + " is not as long as the song");
    speeds.push_back(measure::joint_speed(*dancer.performance));
    for (std::size_t f = 0; f < speeds.back().size(); ++f) {
      const double t = static_cast<double>(f) / dancer.performance->fps;
      if (t >= frame.t0 && t <= frame.t1) top_speed = std::max(top_speed, speeds.back()[f]);
    }
  }
  top_speed = std::ceil(top_speed / 50.0) * 50.0;  // a round scale, the same for every dancer

  const double rows = static_cast<double>(dancers.size() + 1);
  const double height = kTop + rows * (kRowHeight + kRowGap) + 40;
  Canvas canvas(static_cast<int>(kWidth), static_cast<int>(height));
  cairo_t* cr = canvas.cr();
  start_page(cr, kLeft, title);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  draw_text(cr, kLeft, 42, "thin red lines: the beats", 11);
  double top = kTop;
  draw_loudness(cr, frame, rhythm, stretch, top);
  draw_beats(cr, frame, rhythm.beats, top, top + kRowHeight);
  for (std::size_t d = 0; d < dancers.size(); ++d) {
    top += kRowHeight + kRowGap;
    draw_speed(cr, frame, dancers[d], speeds[d], top_speed, top);
    draw_beats(cr, frame, rhythm.beats, top, top + kRowHeight);
  }
  draw_time_axis(cr, top + kRowHeight, kLeft, kWidth - kLeft - kRight, frame.t0, frame.t1);
  return canvas.picture();
}

void write_dance_figure_png(const std::filesystem::path& png, const Rhythm& rhythm,
                            std::span<const DancerTrace> dancers, Stretch stretch,
                            const std::string& title) {
  std::string bytes;
  try {
    bytes = encode_png(draw_dance_figure(rhythm, dancers, stretch, title));
  } catch (const std::runtime_error& error) {
    throw InputError(png, error.what());
  }
  write_file_atomically(png, bytes);
}

}  // namespace dancevo::figures
