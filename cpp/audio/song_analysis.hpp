#pragma once
// An audio file in, its pulses out: decode, mix to mono, resample to 44.1 kHz
// and analyse, one block at a time, so memory stays small for any length.
#include <filesystem>
#include <functional>
#include <optional>
#include <span>

#include "audio/beat_tracker.hpp"
#include "audio/hearing_params.hpp"
#include "audio/pulse_analyzer.hpp"
#include "common/input_matrix.hpp"
#include "common/rhythm.hpp"

namespace dancevo::audio {

// Called now and then with the fraction of the file done, in [0, 1]. Returning
// false cancels the analysis (std::runtime_error "cancelled").
using Progress = std::function<bool(double)>;

// Digital silence spliced into the song as it is heard: `seconds` of zeros
// after the first `at_seconds` (measured after resampling). For measuring how
// dancers behave in silence (dancevo eval-dance); the file is not changed.
struct SilenceSplice {
  double at_seconds = 0.0;
  double seconds = 0.0;
};

struct AudioAnalysisOptions {
  bool keep_traces = false;  // keep Figure 2's energies and ratios
  bool rhythm = true;        // levels and tracked beats (audio/rhythm_analyzer.hpp)
  BeatTrackerParams beats;
  std::optional<SilenceSplice> silence;
};

struct AudioAnalysis {
  InputMatrix pulses;
  Rhythm rhythm;       // empty unless asked for
  PulseTraces traces;  // empty unless asked for
  double source_sample_rate = 0;
  int source_channels = 0;
  std::string source_format;
};

// Throws InputError naming the file and the problem for anything unreadable.
AudioAnalysis analyze_audio_file(const std::filesystem::path& path, const HearingParams& params,
                                 const Progress& progress = {}, bool keep_traces = false);
AudioAnalysis analyze_audio_file(const std::filesystem::path& path, const HearingParams& params,
                                 const Progress& progress, const AudioAnalysisOptions& options);

// The same for mono samples already at 44.1 kHz (a synthesised song, say);
// the source fields say "samples". Throws std::invalid_argument for bad options.
AudioAnalysis analyze_samples(std::span<const float> samples, const HearingParams& params,
                              const AudioAnalysisOptions& options = {});

}  // namespace dancevo::audio
