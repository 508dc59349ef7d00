// The tempo map and the beat and bar grid: times worked out by hand.
#include <gtest/gtest.h>

#include <string>

#include "common/errors.hpp"
#include "midi/metre_grid.hpp"
#include "midi/smf_reader.hpp"
#include "midi/tempo_map.hpp"
#include "smf_builder.hpp"

namespace dancevo::midi {
namespace {

using testing::TrackBuilder;

MidiFile parse(const TrackBuilder& track, int division) {
  return parse_smf(testing::as_bytes(testing::smf(0, division, {track})), "grid.mid");
}

TEST(TempoMap, DefaultsTo120BeatsPerMinute) {
  const TempoMap map(480, {});
  EXPECT_DOUBLE_EQ(map.seconds_at(480), 0.5);
  EXPECT_DOUBLE_EQ(map.seconds_at(4800), 5.0);
  EXPECT_DOUBLE_EQ(map.tick_at(2.0), 1920.0);
}

TEST(TempoMap, FollowsTempoChangesBothWays) {
  // 120 bpm, then 60 bpm from tick 960 (1 s), then 240 bpm from tick 1920 (3 s).
  const TempoMap map(480, {{1920, 250000}, {960, 1000000}});
  ASSERT_EQ(map.changes().size(), 3u);
  EXPECT_EQ(map.changes()[0].tick, 0u);
  EXPECT_EQ(map.changes()[0].microseconds_per_quarter, 500000u);
  EXPECT_DOUBLE_EQ(map.seconds_at(960), 1.0);
  EXPECT_DOUBLE_EQ(map.seconds_at(1440), 2.0);
  EXPECT_DOUBLE_EQ(map.seconds_at(1920), 3.0);
  EXPECT_DOUBLE_EQ(map.seconds_at(2400), 3.25);
  EXPECT_DOUBLE_EQ(map.tick_at(0.5), 480.0);
  EXPECT_DOUBLE_EQ(map.tick_at(2.0), 1440.0);
  EXPECT_DOUBLE_EQ(map.tick_at(3.25), 2400.0);
  EXPECT_DOUBLE_EQ(map.tick_at(-1.0), 0.0);
  for (double tick = 0; tick < 5000; tick += 37.5) {
    EXPECT_NEAR(map.tick_at(map.seconds_at(tick)), tick, 1e-9);
  }
}

TEST(TempoMap, ATempoAtTickZeroReplacesTheDefault) {
  const TempoMap map(96, {{0, 1000000}});
  ASSERT_EQ(map.changes().size(), 1u);
  EXPECT_DOUBLE_EQ(map.seconds_at(96), 1.0);
}

TEST(MetreGrid, BeatTimesFollowATempoChangeMidSong) {
  TrackBuilder track;
  // Four quarters at 120 bpm, then 90 bpm (666667 us) for four more.
  track.tempo(0, 500000).tempo(4 * 480, 666667).end_of_track(4 * 480);
  const MidiFile song = parse(track, 480);
  const auto beats = beat_times(song);
  ASSERT_EQ(beats.size(), 8u);  // beats before the end only: tick 3840 is the end
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(beats[k].index, k);
    EXPECT_DOUBLE_EQ(beats[k].tick, 480.0 * static_cast<double>(k));
    const double expected =
        k <= 4 ? 0.5 * static_cast<double>(k) : 2.0 + 0.666667 * static_cast<double>(k - 4);
    EXPECT_NEAR(beats[k].seconds, expected, 1e-12) << k;
  }
  EXPECT_NEAR(song.end_seconds, 2.0 + 4 * 0.666667, 1e-12);
}

TEST(MetreGrid, FourFourBarsByDefault) {
  TrackBuilder track;
  track.end_of_track(96 * 9);
  const auto bars = bar_times(parse(track, 96));
  ASSERT_EQ(bars.size(), 3u);
  EXPECT_EQ(bars[0].number, 1u);
  EXPECT_DOUBLE_EQ(bars[1].tick, 384.0);
  EXPECT_DOUBLE_EQ(bars[1].seconds, 2.0);
  EXPECT_DOUBLE_EQ(bars[2].seconds, 4.0);
  EXPECT_EQ(bars[2].signature.numerator, 4);
}

TEST(MetreGrid, SixEightBarsAreThreeQuartersLong) {
  TrackBuilder track;
  track.time_signature(0, 6, 3).end_of_track(96 * 9);
  const MidiFile song = parse(track, 96);
  EXPECT_DOUBLE_EQ(ticks_per_bar(song.time_signatures[0], song.ticks_per_quarter), 288.0);
  const auto bars = bar_times(song);
  ASSERT_EQ(bars.size(), 3u);
  EXPECT_DOUBLE_EQ(bars[1].seconds, 1.5);
  EXPECT_DOUBLE_EQ(bars[2].seconds, 3.0);
  const auto eighths = metre_beat_times(song);
  ASSERT_EQ(eighths.size(), 18u);
  EXPECT_DOUBLE_EQ(eighths[1].tick, 48.0);
  EXPECT_EQ(eighths[5].beat_in_bar, 6u);
  EXPECT_EQ(eighths[6].beat_in_bar, 1u);
  EXPECT_EQ(eighths[6].bar_number, 2u);
  EXPECT_DOUBLE_EQ(eighths[6].seconds, 1.5);
}

TEST(MetreGrid, ASignatureChangeMidBarRestartsTheGrid) {
  TrackBuilder track;
  // 4/4 for one and a half bars, then 3/4 from tick 576 (mid-bar).
  track.time_signature(0, 4, 2).time_signature(576, 3, 2).end_of_track(1152);
  const MidiFile song = parse(track, 96);
  const auto bars = bar_times(song);
  ASSERT_EQ(bars.size(), 6u);
  const double expected[] = {0, 384, 576, 864, 1152, 1440};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(bars[i].tick, expected[i]) << i;
  EXPECT_EQ(bars[2].signature.numerator, 3);
  EXPECT_EQ(signature_index_at(song, 575.0), 0u);
  EXPECT_EQ(signature_index_at(song, 576.0), 1u);
  EXPECT_DOUBLE_EQ(bar_phase(song, 0, 480.0), 0.25);
  EXPECT_DOUBLE_EQ(bar_phase(song, 1, 576.0), 0.0);
  EXPECT_DOUBLE_EQ(bar_phase(song, 1, 576.0 + 144.0), 0.5);
  const auto beats = metre_beat_times(song);
  EXPECT_EQ(beats[5].bar_number, 2u);
  EXPECT_EQ(beats[5].beat_in_bar, 2u);  // the half bar of 4/4 held only two beats
  EXPECT_EQ(beats[6].bar_number, 3u);
  EXPECT_EQ(beats[6].beat_in_bar, 1u);
}

TEST(MetreGrid, TooManyGridPointsRaiseInputError) {
  TrackBuilder track;
  // 1 tick a quarter at 1 us a quarter: 200 million quarter notes in 200 s.
  track.tempo(0, 1).end_of_track(200'000'000);
  const MidiFile song = parse(track, 1);
  try {
    beat_times(song);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "grid.mid: the song has 200000000 quarter notes, more than the limit of 1000000");
  }
  EXPECT_THROW(bar_times(song), InputError);
  EXPECT_THROW(metre_beat_times(song), InputError);
}

}  // namespace
}  // namespace dancevo::midi
