#include "figures/figure2.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "figures/cairo_canvas.hpp"
#include "figures/plot_parts.hpp"

namespace dancevo::figures {

namespace {

constexpr double kWidth = 1400;
constexpr double kLeft = 110, kRight = 20, kTop = 50, kLaneHeight = 18, kRowGap = 60;

// A value of one input at one step, already scaled to [0, 1] for its lane.
using LaneValue = std::function<double(std::size_t step, std::size_t input)>;

struct Row {
  std::string label;
  LaneValue value;
};

double draw_row(cairo_t* cr, double top, const Row& row, const InputMatrix& pulses,
                Stretch stretch) {
  const std::size_t lanes = pulses.channels();
  const double plot_width = kWidth - kLeft - kRight;
  const auto steps =
      static_cast<double>(std::max<std::size_t>(1, stretch.end_step - stretch.first_step));
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  draw_text(cr, kLeft, top - 8, row.label, 14);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  for (std::size_t lane = 0; lane < lanes; ++lane) {
    const double base = top + static_cast<double>(lane + 1) * kLaneHeight;
    cairo_set_source_rgb(cr, lane % 2 ? 0.97 : 0.92, lane % 2 ? 0.97 : 0.92,
                         lane % 2 ? 0.97 : 0.94);
    cairo_rectangle(cr, kLeft, base - kLaneHeight, plot_width, kLaneHeight);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    draw_text(cr, 8, base - 4, pulses.names[lane], 11);
    const double hue = static_cast<double>(lane) / static_cast<double>(lanes);
    cairo_set_source_rgb(cr, 0.15 + 0.6 * hue, 0.25, 0.75 - 0.5 * hue);
    cairo_set_line_width(cr, 1.0);
    for (std::size_t step = stretch.first_step; step < stretch.end_step; ++step) {
      const double v = std::clamp(row.value(step, lane), 0.0, 1.0);
      const double x = kLeft + plot_width * static_cast<double>(step - stretch.first_step) / steps;
      const double y = base - 1 - v * (kLaneHeight - 2);
      if (step == stretch.first_step)
        cairo_move_to(cr, x, y);
      else
        cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
  }
  return top + static_cast<double>(lanes + 1) * kLaneHeight;
}

void draw_steps_axis(cairo_t* cr, double y, const InputMatrix& pulses, Stretch stretch) {
  draw_time_axis(cr, y, kLeft, kWidth - kLeft - kRight,
                 static_cast<double>(stretch.first_step) * pulses.step_seconds,
                 static_cast<double>(stretch.end_step) * pulses.step_seconds);
}

// Energies span many decades: show them in dB over each lane's own range.
LaneValue energy_lanes(const InputMatrix& pulses, const audio::PulseTraces& traces, Stretch s) {
  const std::size_t lanes = pulses.channels();
  auto low = std::make_shared<std::vector<double>>(lanes, 1e300);
  auto high = std::make_shared<std::vector<double>>(lanes, -1e300);
  for (std::size_t step = s.first_step; step < s.end_step; ++step)
    for (std::size_t c = 0; c < lanes; ++c) {
      const double db = 10 * std::log10(traces.energy[step * lanes + c] + 1e-12);
      (*low)[c] = std::min((*low)[c], db);
      (*high)[c] = std::max((*high)[c], db);
    }
  return [&traces, lanes, low, high](std::size_t step, std::size_t c) {
    const double db = 10 * std::log10(traces.energy[step * lanes + c] + 1e-12);
    return (db - (*low)[c]) / std::max(1e-9, (*high)[c] - (*low)[c]);
  };
}

}  // namespace

Picture draw_figure2(const InputMatrix& pulses, const audio::PulseTraces& traces, double beta,
                     Stretch stretch, const std::string& title) {
  const std::size_t lanes = pulses.channels();
  if (stretch.end_step > pulses.steps() || stretch.first_step >= stretch.end_step)
    throw std::invalid_argument("the stretch of steps " + std::to_string(stretch.first_step) +
                                " to " + std::to_string(stretch.end_step) +
                                " is not inside the song's " + std::to_string(pulses.steps()));
  std::vector<Row> rows;
  const bool has_traces = traces.energy.size() == pulses.values.size() &&
                          traces.ratio.size() == pulses.values.size() && !pulses.values.empty();
  // An audio song without them would be drawn as a plain input plot, silently
  // not the figure asked for: refuse instead (MIDI songs never have them).
  if (pulses.kind == InputKind::audio && !has_traces)
    throw std::invalid_argument(
        "the audio song was heard without Figure 2's traces (an energy and a novelty for every "
        "input at every step)");
  if (has_traces) {
    rows.push_back({"Energy per input (dB, each lane scaled to its own range)",
                    energy_lanes(pulses, traces, stretch)});
    rows.push_back({"Novelty x (the sigmoid's argument; lane top = 2 b)",
                    [&](std::size_t step, std::size_t c) {
                      // b is where the sigmoid is 1/2: put it mid-lane.
                      return traces.ratio[step * lanes + c] / std::max(1e-9, 2.0 * beta);
                    }});
  }
  rows.push_back({has_traces ? "Pulse I_t = f(x_t) + g I_(t-1): what the network hears"
                             : "The network's inputs",
                  [&](std::size_t step, std::size_t c) { return pulses.row(step)[c]; }});

  const double row_height = static_cast<double>(lanes + 1) * kLaneHeight + kRowGap;
  const double height = kTop + static_cast<double>(rows.size()) * row_height + 30;
  Canvas canvas(static_cast<int>(kWidth), static_cast<int>(height));
  cairo_t* cr = canvas.cr();
  start_page(cr, kLeft, title);
  double top = kTop + 10;
  for (const Row& row : rows) {
    const double bottom = draw_row(cr, top, row, pulses, stretch);
    draw_steps_axis(cr, bottom, pulses, stretch);
    top += row_height;
  }
  return canvas.picture();
}

void write_figure2_png(const std::filesystem::path& png, const InputMatrix& pulses,
                       const audio::PulseTraces& traces, double beta, Stretch stretch,
                       const std::string& title) {
  std::string bytes;
  try {
    bytes = encode_png(draw_figure2(pulses, traces, beta, stretch, title));
  } catch (const std::runtime_error& error) {
    throw InputError(png, error.what());
  }
  write_file_atomically(png, bytes);
}

}  // namespace dancevo::figures
