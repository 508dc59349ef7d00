#pragma once
// Checking that the pulses hear the beat: onsets picked from the rising edges
// of the pulses, scored against known drum hits within a tolerance.
#include <filesystem>
#include <string>
#include <vector>

#include "common/input_matrix.hpp"

namespace dancevo::audio {

// An onset is a step where the pulses rise steeply: the weighted mean over the
// inputs of the rise I_t - I_(t-1) (rectified) reaches `threshold`, and it is
// the largest rise within `min_gap_seconds` on either side. Input c weighs c^2
// (the DC input nothing), as aubio's high-frequency content weighs bins by
// frequency: a hi-hat lights few bands, a kick many, and both are onsets.
struct OnsetPicking {
  double threshold = 0.08;
  double min_gap_seconds = 0.05;
};

// Onset times in seconds, at the start of the window that rose.
std::vector<double> pick_onsets(const InputMatrix& pulses, const OnsetPicking& picking = {});

struct OnsetScore {
  std::size_t detected = 0, truth = 0, matched = 0;
  double precision = 0, recall = 0, f_measure = 0;
};

// One-to-one matching of sorted times within `tolerance` seconds (greedy in
// time order, which is optimal for points on a line).
OnsetScore score_onsets(const std::vector<double>& detected, const std::vector<double>& truth,
                        double tolerance = 0.05);

// The times of the rows of one `kind` in a truth CSV (time_s,tick,kind,value),
// sorted, with hits closer than `merge_seconds` counted once: a kick and a
// hi-hat struck together are one onset to the ear. Throws InputError (also
// when the file has no row of that kind).
std::vector<double> read_truth_times(const std::filesystem::path& csv, const std::string& kind,
                                     double merge_seconds = 0.03);

// Onset times printed one per line (in seconds), as aubioonset writes them.
std::vector<double> parse_onset_lines(const std::string& text);

}  // namespace dancevo::audio
