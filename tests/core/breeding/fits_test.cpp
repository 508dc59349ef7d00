// The one fits-check: the kind of song a dancer hears and its input and output
// counts, against a population, the first founder, a standard dancer or a
// song; every refusal names the dancer's file and both sides.
#include "breeding/fits.hpp"

#include <gtest/gtest.h>

#include <string>

#include "breeding/new_population.hpp"
#include "common/errors.hpp"
#include "sample_dancers.hpp"

namespace dancevo::breeding {
namespace {

using testing::other_body_text;
using testing::sample_dancer;
using testing::sample_text;

// The InputError's problem, after checking that it names `file`.
std::string refusal(const formats::DancerFile& dancer, const std::filesystem::path& file,
                    const FitTarget& target) {
  try {
    check_fits(dancer, file, target);
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), file);
    return error.problem();
  }
  ADD_FAILURE() << "the dancer fits";
  return {};
}

TEST(Fits, ADancerFitsAPopulationOfItsKindAndShape) {
  const auto population = new_population({.seed = 4});
  EXPECT_NO_THROW(check_fits(sample_dancer(InputKind::audio), "a.json",
                             population_dancers(population.population)));
  EXPECT_NO_THROW(
      check_fits(sample_dancer(InputKind::midi), "m.json", standard_dancer(InputKind::midi)));
}

TEST(Fits, AnotherKindOfSongIsRefusedNamingBothKinds) {
  const auto audio = new_population({.seed = 4});
  EXPECT_EQ(refusal(sample_dancer(InputKind::midi), "m.json", population_dancers(audio.population)),
            "this dancer hears midi songs, but the population hears audio songs");
  EXPECT_EQ(refusal(sample_dancer(InputKind::midi), "m.json",
                    first_founder(sample_dancer(InputKind::audio), "/dancers/a.json")),
            "this dancer hears midi songs, but dancer 1 (/dancers/a.json) hears audio songs");
  EXPECT_EQ(refusal(sample_dancer(InputKind::audio), "a.json",
                    song_of_kind(InputKind::midi, "/songs/beat.mid")),
            "this dancer hears audio songs, but /songs/beat.mid is a MIDI song");
  EXPECT_EQ(refusal(sample_dancer(InputKind::midi), "m.json",
                    song_of_kind(InputKind::audio, "/songs/beat.mp3")),
            "this dancer hears midi songs, but /songs/beat.mp3 is an audio song");
}

TEST(Fits, AnotherBodyIsRefusedNamingBothShapes) {
  const formats::DancerFile other = formats::parse_dancer(other_body_text(InputKind::audio, 20));
  const std::string because = " (it was made for another body or another kind of song)";
  EXPECT_EQ(refusal(other, "q.json", standard_dancer(InputKind::audio)),
            "this dancer has 16 inputs and 20 outputs, but audio dancers have 16 and 34" + because);
  const auto population = new_population({.seed = 4});
  EXPECT_EQ(
      refusal(other, "q.json", population_dancers(population.population)),
      "this dancer has 16 inputs and 20 outputs, but the population's dancers have 16 and 34" +
          because);
  EXPECT_EQ(
      refusal(other, "q.json", first_founder(sample_dancer(InputKind::audio), "a.json")),
      "this dancer has 16 inputs and 20 outputs, but dancer 1 (a.json) has 16 and 34" + because);
  EXPECT_EQ(refusal(other, "q.json", song_of_kind(InputKind::audio, "s.wav")),
            "this dancer has 16 inputs and 20 outputs, but audio dancers have 16 and 34" + because);
}

TEST(Fits, APopulationDancesToSongsOfItsKind) {
  const auto audio = new_population({.seed = 4});
  EXPECT_NO_THROW(check_song(audio.population, InputKind::audio, "/s/a.wav"));
  try {
    check_song(audio.population, InputKind::midi, "/s/beat.mid");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("/s/beat.mid"));
    EXPECT_EQ(error.problem(), "this is a MIDI song, but the dancers hear audio songs");
  }
  const auto midi = new_population({.seed = 4, .kind = InputKind::midi});
  EXPECT_THROW(check_song(midi.population, InputKind::audio, "/s/a.wav"), InputError);
}

TEST(Fits, ReadDancerChecksTheTextAndTheFit) {
  const std::string midi = sample_text(InputKind::midi);
  EXPECT_EQ(read_dancer({midi, "m.json"}).kind, InputKind::midi);
  const auto audio = new_population({.seed = 4});
  EXPECT_THROW(read_dancer({midi, "m.json"}, population_dancers(audio.population)), InputError);
  // Without a target, a standard dancer of its own kind.
  const std::string other = other_body_text(InputKind::midi, 3);
  try {
    read_dancer({other, "q.json"});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("q.json"));
    EXPECT_EQ(error.problem().rfind("this dancer has 4 inputs and 3 outputs, but midi dancers ", 0),
              0u)
        << error.problem();
  }
  // A text that is no dancer file is refused by the file's reader, named.
  try {
    read_dancer({"[1, 2]", "bad.json"});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("bad.json"));
    EXPECT_EQ(error.problem(), "must be an object, not an array");
  }
}

}  // namespace
}  // namespace dancevo::breeding
