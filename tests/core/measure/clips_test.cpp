// Clips of a song, each a song of its own (measure/clips.hpp).
#include <gtest/gtest.h>

#include <stdexcept>

#include "measure/clips.hpp"

namespace dancevo::measure {
namespace {

// A song whose single input holds the step number, so a clip shows where it was cut.
InputMatrix counting_song(std::size_t steps) {
  InputMatrix song;
  song.names = {"step"};
  for (std::size_t s = 0; s < steps; ++s) song.values.push_back(static_cast<float>(s));
  return song;
}

Rhythm rhythm_of(const InputMatrix& song, double beat_every) {
  Rhythm rhythm;
  rhythm.beat_source = BeatSource::tracked;
  for (std::size_t s = 0; s < song.steps(); ++s)
    rhythm.level_db.push_back(static_cast<float>(s % 50));
  for (double t = 0.25; t < song.seconds(); t += beat_every) rhythm.beats.push_back(t);
  return rhythm;
}

TEST(Clips, EightThreeSecondClipsCentredInEightParts) {
  const auto song = counting_song(8000);  // 186 s
  const auto clips = cut_clips(song, Rhythm{});
  ASSERT_EQ(clips.size(), 8u);
  const std::size_t length = 129;  // round(3 s / (1024 / 44100 s))
  for (std::size_t k = 0; k < clips.size(); ++k) {
    ASSERT_EQ(clips[k].inputs.steps(), length);
    const auto first = static_cast<std::size_t>(clips[k].inputs.values.front());
    EXPECT_EQ(first, (2 * k + 1) * 500 - 65) << k;  // centre of part k, less half a clip
    EXPECT_EQ(clips[k].inputs.values.back(), static_cast<float>(first + length - 1));
    EXPECT_EQ(clips[k].rhythm.steps(), 0u);
  }
}

TEST(Clips, TheRhythmIsCutAndItsBeatsMovedToTheClipsClock) {
  const auto song = counting_song(1000);
  const auto rhythm = rhythm_of(song, 0.5);
  const auto clips = cut_clips(song, rhythm, 3, 2.0);
  for (const auto& clip : clips) {
    const auto first = static_cast<std::size_t>(clip.inputs.values.front());
    ASSERT_EQ(clip.rhythm.steps(), clip.inputs.steps());
    EXPECT_EQ(clip.rhythm.level_db.front(), rhythm.level_db[first]);
    const double from = static_cast<double>(first) * song.step_seconds;
    std::size_t inside = 0;
    for (const double b : rhythm.beats)
      if (b >= from && b < from + clip.inputs.seconds()) ++inside;
    ASSERT_EQ(clip.rhythm.beats.size(), inside);
    for (const double b : clip.rhythm.beats) {
      EXPECT_GE(b, 0.0);
      EXPECT_LT(b, clip.inputs.seconds());
    }
    EXPECT_EQ(clip.rhythm.beat_source, BeatSource::tracked);
  }
}

TEST(Clips, ClipsOfAShortSongOverlapButStayInside) {
  const auto song = counting_song(200);  // 4.6 s, eight clips of 129 steps
  for (const auto& clip : cut_clips(song, Rhythm{})) EXPECT_LE(clip.inputs.values.back(), 199.0f);
}

TEST(Clips, RefusesWhatCannotBeCut) {
  const auto song = counting_song(100);
  EXPECT_THROW(cut_clips(song, Rhythm{}), std::invalid_argument);  // shorter than 3 s
  EXPECT_THROW(cut_clips(song, Rhythm{}, 0, 1.0), std::invalid_argument);
  EXPECT_THROW(cut_clips(song, Rhythm{}, 2, 0.0), std::invalid_argument);
  Rhythm wrong = rhythm_of(song, 0.5);
  wrong.level_db.pop_back();
  EXPECT_THROW(cut_clips(song, wrong, 2, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::measure
