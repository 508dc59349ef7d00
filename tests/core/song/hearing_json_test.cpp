#include "song/hearing_json.hpp"

#include <gtest/gtest.h>

#include "common/errors.hpp"

namespace dancevo::song {
namespace {

TEST(HearingJson, RoundTripsEveryField) {
  audio::HearingParams p = audio::musical_preset();
  p.alpha = 1.25;
  p.gamma = 0.33;
  p.history = 20;
  p.bands = audio::BandLayout::paper;
  const auto back = hearing_from_json(hearing_to_json(p), "x.json");
  EXPECT_EQ(hearing_to_json(back), hearing_to_json(p));
  EXPECT_EQ(back.preset, "musical");
  EXPECT_EQ(back.bands, audio::BandLayout::paper);
  EXPECT_DOUBLE_EQ(back.gamma, 0.33);
}

TEST(HearingJson, MissingFieldsComeFromThePreset) {
  const auto p = hearing_from_json({{"preset", "musical"}}, "x.json");
  EXPECT_EQ(hearing_to_json(p), hearing_to_json(audio::musical_preset()));
}

TEST(HearingJson, RejectsBadValuesNamingTheFile) {
  for (const nlohmann::json& bad :
       {nlohmann::json{{"preset", "loud"}}, nlohmann::json{{"gamma", 1.5}},
        nlohmann::json{{"bands", "mel"}}, nlohmann::json{{"alpha", "steep"}},
        nlohmann::json::array(), nlohmann::json{{"history", -3}}}) {
    try {
      hearing_from_json(bad, "dancer.json");
      FAIL() << bad.dump();
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), "dancer.json");
      EXPECT_EQ(error.problem().rfind("hearing: ", 0), 0u) << error.what();
    }
  }
}

}  // namespace
}  // namespace dancevo::song
