// The calibration of the mutation power (neat/mutation.hpp weight_step, NEAT.md
// "Mutation power"): by the clip measure, a variant differs from its parent by
// 0.02-0.12 of what unrelated dancers do at power 0.1, 0.15-0.35 at 0.5 and
// 0.45-0.80 at 1.0, for both motion models, on the songs of ../shared/media
// (skipped where they are absent); and so do the four variants a click shows
// (breeding/variants.hpp), which differ more from each other than plain mutants.
#include <gtest/gtest.h>

#include <cctype>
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

// A new population of the song's kind with the case's motion model, and the
// song's clips; nullopt when the shared media are absent.
struct Setting {
  formats::PopulationFile file;
  std::vector<Clip> clips;
};
std::optional<Setting> setting_of(const Case& test) {
  const auto [name, model] = test;
  const auto song = kMedia / name;
  if (!std::filesystem::exists(song)) return std::nullopt;
  const InputKind kind = song::is_midi_file(song) ? InputKind::midi : InputKind::audio;
  const auto heard = song::listen(song);
  return Setting{breeding::new_population(
                     {.seed = 16, .kind = kind, .motion = motion::motion_with_defaults(model)}),
                 cut_clips(heard.inputs, heard.rhythm)};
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
  MutationMeasureOptions shown;
  shown.breed = [&](neat::Population& p, std::size_t pick,
                    double power) -> const neat::Generation& {
    return breeding::mutate_worth_looking(p, pick, power, {}, clips, file.motion);
  };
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

INSTANTIATE_TEST_SUITE_P(
    SharedSongs, MutationCalibration,
    ::testing::Combine(::testing::Values("supertux_chipdisko.ogg", "midnight_snow_run.render.flac",
                                         "midnight_snow_run.mid", "ttsong_iii_imuh3.mid"),
                       ::testing::Values(motion::MotionModel::musical, motion::MotionModel::paper)),
    [](const auto& test) {
      std::string name = std::get<0>(test.param);
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name + "_" + std::string(motion::motion_model_name(std::get<1>(test.param)));
    });

}  // namespace
}  // namespace dancevo::measure
