#include "figures/stretch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "figure_checks.hpp"

namespace dancevo::figures {
namespace {

using testing::expect_error;

// A song of `steps` analysis steps of 4 inputs; the values do not matter here.
InputMatrix song_of(std::size_t steps) {
  InputMatrix song;
  song.kind = InputKind::midi;
  song.names = {"a", "b", "c", "d"};
  song.values.assign(steps * 4, 0.5f);
  return song;
}

TEST(FigureStretch, DefaultsToTheWholeSongAndCutsAnEndPastIt) {
  const InputMatrix song = song_of(430);  // about 10 s
  const Stretch whole = stretch_of(song, std::nullopt, std::nullopt);
  EXPECT_EQ(whole.first_step, 0u);
  EXPECT_EQ(whole.end_step, 430u);
  const Stretch cut = stretch_of(song, 5.0, 1000.0);
  EXPECT_EQ(cut.first_step, static_cast<std::size_t>(std::floor(5.0 / song.step_seconds)));
  EXPECT_EQ(cut.end_step, 430u);
  const Stretch middle = stretch_of(song, 2.0, 3.0);
  EXPECT_EQ(middle.first_step, static_cast<std::size_t>(std::floor(2.0 / song.step_seconds)));
  EXPECT_EQ(middle.end_step, static_cast<std::size_t>(std::floor(3.0 / song.step_seconds)));
}

TEST(FigureStretch, RefusesAStretchOutsideTheSong) {
  const InputMatrix song = song_of(430);
  expect_error<std::invalid_argument>([&] { stretch_of(song, 20.0, 30.0); },
                                      "is outside the song (");
  expect_error<std::invalid_argument>([&] { stretch_of(song, song.seconds(), std::nullopt); },
                                      "is outside the song");
  expect_error<std::invalid_argument>([&] { stretch_of(song, -1.0, 2.0); },
                                      "starts before the song");
  expect_error<std::invalid_argument>([&] { stretch_of(song_of(0), std::nullopt, std::nullopt); },
                                      "is outside the song (0 s long)");
  // Shorter than one step: no step to draw.
  expect_error<std::invalid_argument>([&] { stretch_of(song, 1.0, 1.001); },
                                      "is shorter than one analysis step");
}

TEST(FigureStretch, RefusesAReversedOrEmptyStretch) {
  const InputMatrix song = song_of(430);
  expect_error<std::invalid_argument>([&] { stretch_of(song, 3.0, 2.0); },
                                      "from 3 s to 2 s must start before it ends");
  expect_error<std::invalid_argument>([&] { stretch_of(song, 2.0, 2.0); },
                                      "must start before it ends");
}

TEST(FigureStretch, RefusesWhatIsNotANumber) {
  const InputMatrix song = song_of(430);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_error<std::invalid_argument>([&] { stretch_of(song, nan, 2.0); },
                                      "is not a pair of numbers");
  expect_error<std::invalid_argument>([&] { stretch_of(song, 1.0, nan); },
                                      "is not a pair of numbers");
  expect_error<std::invalid_argument>([&] { stretch_of(song, 0.0, inf); },
                                      "is not a pair of numbers");
}

}  // namespace
}  // namespace dancevo::figures
