// The calibration of the mutation power (neat/mutation.hpp weight_step, NEAT.md
// "Mutation power"): by the clip measure, a variant differs from its parent by
// 0.02-0.12 of what unrelated dancers do at power 0.1, 0.15-0.35 at 0.5 and
// 0.45-0.80 at 1.0, for both motion models, on the songs of ../shared/media
// (skipped where they are absent); and so do the four variants a click shows
// (breeding/variants.hpp), which differ more from each other than plain mutants,
// for musical dancers half again as much at the default power (issue 16).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "breeding/new_population.hpp"
#include "breeding/variants.hpp"
#include "measure/mutation_distance.hpp"
#include "song/song.hpp"

namespace dancevo::measure {
namespace {

const std::filesystem::path kMedia = DANCEVO_SHARED_MEDIA;

struct Band {
  double power, low, high;
};
constexpr Band kBands[] = {{0.1, 0.02, 0.12}, {0.5, 0.15, 0.35}, {1.0, 0.45, 0.80}};

using Case = std::tuple<const char*, motion::MotionModel>;
class MutationCalibration : public ::testing::TestWithParam<Case> {};

// A shared song's kind and clips; nullopt when the shared media are absent.
struct SongClips {
  InputKind kind;
  std::vector<Clip> clips;
};
std::optional<SongClips> clips_of(const char* name) {
  const auto song = kMedia / name;
  if (!std::filesystem::exists(song)) return std::nullopt;
  const auto heard = song::listen(song);
  return SongClips{song::is_midi_file(song) ? InputKind::midi : InputKind::audio,
                   cut_clips(heard.inputs, heard.rhythm)};
}

formats::PopulationFile population_of(InputKind kind, motion::MotionModel model,
                                      std::uint64_t seed) {
  return breeding::new_population(
      {.seed = seed, .kind = kind, .motion = motion::motion_with_defaults(model)});
}

// The measure of the four a click shows (breeding/variants.hpp) on `clips`.
MutationMeasureOptions shown_options(const std::vector<Clip>& clips, const motion::Motion& motion) {
  MutationMeasureOptions shown;
  shown.breed = [&clips, motion](neat::Population& p, std::size_t pick,
                                 double power) -> const neat::Generation& {
    return breeding::mutate_worth_looking(p, pick, power, {}, clips, motion);
  };
  return shown;
}

// A new population (seed 16) of the song's kind with the case's motion model,
// and the song's clips; nullopt when the shared media are absent.
struct Setting {
  formats::PopulationFile file;
  std::vector<Clip> clips;
};
std::optional<Setting> setting_of(const Case& test) {
  const auto [name, model] = test;
  auto song = clips_of(name);
  if (!song) return std::nullopt;
  return Setting{population_of(song->kind, model, 16), std::move(song->clips)};
}

TEST_P(MutationCalibration, VariantsStayWithinTheBandsOfEachPower) {
  const auto setting = setting_of(GetParam());
  if (!setting) GTEST_SKIP() << "no shared media at " << kMedia;
  const auto& [file, clips] = *setting;
  double previous = 0.0;
  for (const Band& band : kBands) {
    const auto m = measure_mutation(file.population, clips, file.motion, band.power);
    RecordProperty("ratio_at_" + std::to_string(band.power), std::to_string(m.ratio));
    EXPECT_GE(m.ratio, band.low) << "power " << band.power;
    EXPECT_LE(m.ratio, band.high) << "power " << band.power;
    EXPECT_GT(m.ratio, previous) << "power " << band.power;
    previous = m.ratio;
  }
}

TEST_P(MutationCalibration, ShownVariantsStayWithinTheBandsAndDifferMoreFromEachOther) {
  const auto setting = setting_of(GetParam());
  if (!setting) GTEST_SKIP() << "no shared media at " << kMedia;
  const auto& [file, clips] = *setting;
  const MutationMeasureOptions shown = shown_options(clips, file.motion);
  for (const Band& band : kBands) {
    const auto plain = measure_mutation(file.population, clips, file.motion, band.power);
    const auto m = measure_mutation(file.population, clips, file.motion, band.power, shown);
    RecordProperty("shown_ratio_at_" + std::to_string(band.power), std::to_string(m.ratio));
    RecordProperty("sibling_gain_at_" + std::to_string(band.power),
                   std::to_string(m.sibling_difference / plain.sibling_difference));
    EXPECT_GE(m.ratio, band.low) << "power " << band.power;
    EXPECT_LE(m.ratio, band.high) << "power " << band.power;
    EXPECT_GT(m.sibling_difference, plain.sibling_difference) << "power " << band.power;
  }
}

// Issue 16's aim for the default power: the four a click shows differ from
// each other at least 1.5 times as much as four plain mutants, median over
// populations 1-5 (as tests/bench/variant_figures.py measures it: one round).
// Only `musical` dancers, the default, are held to it (README.md, "Variants
// worth looking at": paper dancers' choice leaves their farthest out).
class ShownSpread : public ::testing::TestWithParam<const char*> {};

TEST_P(ShownSpread, HalfAgainAsMuchAsPlainMutantsAtTheDefaultPower) {
  const auto song = clips_of(GetParam());
  if (!song) GTEST_SKIP() << "no shared media at " << kMedia;
  const auto& clips = song->clips;
  std::vector<double> gains;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto file = population_of(song->kind, motion::MotionModel::musical, seed);
    MutationMeasureOptions plain, shown = shown_options(clips, file.motion);
    plain.rounds = shown.rounds = 1;
    const auto a = measure_mutation(file.population, clips, file.motion, 0.5, plain);
    const auto b = measure_mutation(file.population, clips, file.motion, 0.5, shown);
    gains.push_back(b.sibling_difference / a.sibling_difference);
  }
  std::sort(gains.begin(), gains.end());
  RecordProperty("median_sibling_gain_at_0.5", std::to_string(gains[2]));
  EXPECT_GE(gains[2], 1.5) << "populations 1-5 spread " << gains.front() << " to " << gains.back();
}

const char* const kSongs[] = {"supertux_chipdisko.ogg", "midnight_snow_run.render.flac",
                              "midnight_snow_run.mid", "ttsong_iii_imuh3.mid"};

std::string test_name(std::string name) {
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(SharedSongs, ShownSpread, ::testing::ValuesIn(kSongs),
                         [](const auto& test) { return test_name(test.param); });

INSTANTIATE_TEST_SUITE_P(SharedSongs, MutationCalibration,
                         ::testing::Combine(::testing::ValuesIn(kSongs),
                                            ::testing::Values(motion::MotionModel::musical,
                                                              motion::MotionModel::paper)),
                         [](const auto& test) {
                           return test_name(std::get<0>(test.param)) + "_" +
                                  std::string(motion::motion_model_name(std::get<1>(test.param)));
                         });

}  // namespace
}  // namespace dancevo::measure
