#pragma once
// An audio file in, its pulses out: decode, mix to mono, resample to 44.1 kHz
// and analyse, one block at a time, so memory stays small for any length.
#include <filesystem>
#include <functional>

#include "audio/hearing_params.hpp"
#include "audio/pulse_analyzer.hpp"
#include "common/input_matrix.hpp"

namespace dancevo::audio {

// Called now and then with the fraction of the file done, in [0, 1]. Returning
// false cancels the analysis (std::runtime_error "cancelled").
using Progress = std::function<bool(double)>;

struct AudioAnalysis {
  InputMatrix pulses;
  PulseTraces traces;  // empty unless asked for
  double source_sample_rate = 0;
  int source_channels = 0;
  std::string source_format;
};

// Throws InputError naming the file and the problem for anything unreadable.
AudioAnalysis analyze_audio_file(const std::filesystem::path& path, const HearingParams& params,
                                 const Progress& progress = {}, bool keep_traces = false);

}  // namespace dancevo::audio
