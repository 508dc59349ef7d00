#include "midi/midi_features.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/errors.hpp"
#include "midi/metre_grid.hpp"

namespace dancevo::midi {

namespace {

void check(const MidiFeatureParams& params) {
  if (!(params.drum_decay >= 0.0 && params.drum_decay < 1.0)) {
    throw std::invalid_argument("MidiFeatureParams::drum_decay must be in [0, 1)");
  }
  if (params.drum_channel > 15) {
    throw std::invalid_argument("MidiFeatureParams::drum_channel must be 0..15");
  }
  for (const auto key : params.drum_keys) {
    if (key > 127) throw std::invalid_argument("MidiFeatureParams::drum_keys must be 0..127");
  }
}

float unit(double value) { return static_cast<float>(std::clamp(value, 0.0, 1.0)); }

// x_t: the loudest low-drum hit that starts within each step, as velocity / 127.
std::vector<double> drum_hits_per_step(const MidiFile& song, const MidiFeatureParams& params,
                                       std::size_t steps) {
  std::vector<double> hits(steps, 0.0);
  for (const auto& onset : note_onsets(song, params.drum_channel, params.drum_keys)) {
    const auto step = std::min(steps - 1, static_cast<std::size_t>(onset.seconds / kStepSeconds));
    hits[step] = std::max(hits[step], onset.velocity / 127.0);
  }
  return hits;
}

}  // namespace

double raised_cosine(double phase) {
  return 0.5 * (1.0 + std::cos(2.0 * std::numbers::pi * phase));
}

InputMatrix midi_features(const MidiFile& song, const MidiFeatureParams& params) {
  check(params);
  if (!(song.end_seconds > 0.0)) {
    throw InputError(song.source, "the song lasts 0 seconds (it ends at tick " +
                                      std::to_string(song.end_tick) + "): nothing to dance to");
  }
  const auto steps = static_cast<std::size_t>(std::ceil(song.end_seconds / kStepSeconds));

  InputMatrix matrix;
  matrix.kind = InputKind::midi;
  matrix.step_seconds = kStepSeconds;
  matrix.names = {"beat", "measure", "song", "drums"};
  matrix.values.resize(steps * matrix.names.size());

  const std::vector<double> hits = drum_hits_per_step(song, params, steps);
  const double quarter = song.ticks_per_quarter;
  double drums = 0.0;
  for (std::size_t step = 0; step < steps; ++step) {
    // Each row describes the moment its step starts, as an audio window does
    // the samples from its first one on.
    const double seconds = static_cast<double>(step) * kStepSeconds;
    const double tick = song.tempo_map.tick_at(seconds);
    const double beats = tick / quarter;
    drums = std::max(hits[step], params.drum_decay * drums);

    float* row = matrix.values.data() + step * matrix.names.size();
    row[0] = unit(raised_cosine(beats - std::floor(beats)));
    row[1] = unit(raised_cosine(bar_phase(song, signature_index_at(song, tick), tick)));
    row[2] = unit(raised_cosine(seconds / song.end_seconds));
    row[3] = unit(drums);
  }
  return matrix;
}

}  // namespace dancevo::midi
