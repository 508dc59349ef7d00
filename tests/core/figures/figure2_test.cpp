#include "figures/figure2.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "common/errors.hpp"
#include "figure_checks.hpp"

namespace dancevo::figures {
namespace {

using testing::demo_audio;
using testing::demo_midi;
using testing::expect_error;

constexpr double kBeta = 2.0;

Picture audio_figure(double from, double to) {
  const song::Heard& song = demo_audio(true);
  return draw_figure2(song.inputs, song.traces, kBeta, stretch_of(song.inputs, from, to), "demo");
}

// The share of pixels that differ between two pictures of the same size.
double changed_share(const Picture& a, const Picture& b) {
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    changed +=
        a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2];
  return static_cast<double>(changed) / static_cast<double>(a.rgba.size() / 4);
}

TEST(Figure2, IsWideAndGrowsWithTheInputsAndRows) {
  const Picture audio = audio_figure(1.0, 5.0);
  const song::Heard& midi_song = demo_midi();
  const Picture midi = draw_figure2(midi_song.inputs, midi_song.traces, kBeta,
                                    stretch_of(midi_song.inputs, 1.0, 5.0), "demo midi");
  EXPECT_EQ(audio.width, 1400);
  EXPECT_EQ(midi.width, 1400);
  EXPECT_EQ(audio.rgba.size(), static_cast<std::size_t>(audio.width * audio.height * 4));
  EXPECT_EQ(midi.rgba.size(), static_cast<std::size_t>(midi.width * midi.height * 4));
  // Audio: three rows (energy, novelty, pulse) of 16 lanes; MIDI: one row of 4.
  ASSERT_EQ(demo_audio(true).inputs.channels(), 16u);
  ASSERT_EQ(midi_song.inputs.channels(), 4u);
  EXPECT_GT(audio.height, 4 * midi.height);
  EXPECT_GT(midi.height, 100);
}

TEST(Figure2, ChangesWithTheStretchAndNotOtherwise) {
  const Picture early = audio_figure(1.0, 5.0);
  const Picture again = audio_figure(1.0, 5.0);
  const Picture later = audio_figure(9.0, 13.0);
  const Picture longer = audio_figure(1.0, 15.0);
  ASSERT_EQ(early.height, later.height);  // the size depends on the inputs only
  EXPECT_EQ(early.rgba, again.rgba);
  // Traces and time labels move: a clear share of the picture, not a pixel or two.
  EXPECT_GT(changed_share(early, later), 0.01);
  EXPECT_GT(changed_share(early, longer), 0.01);
}

TEST(Figure2, RefusesAnAudioSongHeardWithoutTraces) {
  const song::Heard& song = demo_audio(false);
  ASSERT_TRUE(song.traces.energy.empty());
  const Stretch stretch = stretch_of(song.inputs, 1.0, 5.0);
  expect_error<std::invalid_argument>(
      [&] { draw_figure2(song.inputs, song.traces, kBeta, stretch, "t"); },
      "heard without Figure 2's traces");
  // Traces of another song (here: cut short) are refused the same way.
  audio::PulseTraces short_traces = demo_audio(true).traces;
  short_traces.energy.resize(short_traces.energy.size() / 2);
  expect_error<std::invalid_argument>(
      [&] { draw_figure2(song.inputs, short_traces, kBeta, stretch, "t"); },
      "heard without Figure 2's traces");
}

TEST(Figure2, RefusesAStretchNotInsideTheSong) {
  const song::Heard& song = demo_audio(true);
  const std::size_t steps = song.inputs.steps();
  for (const Stretch bad : {Stretch{0, steps + 1}, Stretch{10, 10}, Stretch{20, 10}})
    expect_error<std::invalid_argument>(
        [&] { draw_figure2(song.inputs, song.traces, kBeta, bad, "t"); },
        "is not inside the song's " + std::to_string(steps));
}

TEST(Figure2, WritesADecodablePngOrNamesTheFileItCannotWrite) {
  const song::Heard& song = demo_audio(true);
  const Stretch stretch = stretch_of(song.inputs, 2.0, 4.0);
  const auto dir = std::filesystem::temp_directory_path() / "dancevo_figure2_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto png = dir / "figure2.png";
  write_figure2_png(png, song.inputs, song.traces, kBeta, stretch, "demo");
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> decoded(
      cairo_image_surface_create_from_png(png.c_str()), &cairo_surface_destroy);
  ASSERT_EQ(cairo_surface_status(decoded.get()), CAIRO_STATUS_SUCCESS);
  const Picture drawn = draw_figure2(song.inputs, song.traces, kBeta, stretch, "demo");
  EXPECT_EQ(cairo_image_surface_get_width(decoded.get()), drawn.width);
  EXPECT_EQ(cairo_image_surface_get_height(decoded.get()), drawn.height);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1)
      << "a temporary file was left beside the PNG";

  const auto nowhere = dir / "no such folder" / "figure2.png";
  expect_error<InputError>(
      [&] { write_figure2_png(nowhere, song.inputs, song.traces, kBeta, stretch, "demo"); },
      nowhere.string());
  EXPECT_FALSE(std::filesystem::exists(nowhere));
  // A bad stretch writes nothing, even where writing would work.
  const auto refused = dir / "refused.png";
  EXPECT_THROW(write_figure2_png(refused, song.inputs, song.traces, kBeta, Stretch{5, 5}, "demo"),
               std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(refused));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dancevo::figures
