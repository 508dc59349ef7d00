// The grounding on real dances (issue 12's setting, through the core): five
// `musical` dancers of a fresh population bred four times, a minute of each
// song of ../shared/media at 30 fps, bred both as plain mutants and as the
// add-on's clicks breed them (the four variants worth looking at on the song:
// the Blender test's dancers), grounded on the dancer's body mesh and, as
// a bake onto a rig of bone ends would be, on the ends of the bones. Prints the
// figures of every dancer (GROUNDING.md's Measured tables come from here) and
// asserts the aims the grounding meets (depth, pops, the body mesh's slide, the
// floor share on the mesh and on the bone ends); skipped when the media are
// absent.
//
//   build/tests/core/grounding/grounding_song_tests --gtest_filter='*Songs*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../common/bit_digest.hpp"
#include "breeding/mutate.hpp"
#include "breeding/new_population.hpp"
#include "dance/choreographer.hpp"
#include "formats/input_kinds.hpp"
#include "grounding/grounder.hpp"
#include "grounding_rigs.hpp"
#include "motion/motion_model.hpp"
#include "neat/population.hpp"
#include "song/song.hpp"

namespace dancevo::grounding {
namespace {

using namespace rigs;

constexpr double kFps = 30.0;
constexpr std::size_t kFrames = 1 + 60 * 30;  // a minute, as the Blender test
// Issue 12's aims (GROUNDING.md, Measured, "Snapping feet": 99.7 to 100% of frames on the floor on the
// mesh and on the bone ends, on a minute of every song, both breedings).
constexpr double kAimOnFloor = 0.98, kAimDeepest = 0.01, kAimSlide = 0.05, kAimSpeedChange = 0.5;

// How the five were bred: four plain mutations of population 1, or four
// clicks on population 1 as the add-on makes them (tests/addon/test_grounding.py:
// seed 1, dancers 1 to 4 kept in turn at power 0.5, the variants chosen on the song).
enum class Bred { plain, clicked };

neat::Population bred_on(const song::Heard& heard, Bred bred) {
  if (bred == Bred::plain) {
    auto population =
        neat::Population::random(heard.inputs.kind, formats::dancer_shape(heard.inputs.kind), 1);
    for (std::size_t k = 0; k < 4; ++k) population.mutate(k % 5, 0.5);
    return population;
  }
  formats::PopulationFile file = breeding::new_population({.seed = 1, .kind = heard.inputs.kind});
  for (std::size_t k = 0; k < 4; ++k)
    breeding::mutate(file, {.pick = k % 5, .power = 0.5, .parts = std::nullopt, .song = &heard});
  return file.population;
}

std::vector<std::vector<double>> musical_dances(const std::filesystem::path& song, Bred bred) {
  const song::Heard heard = song::listen(song);
  const neat::Population population = bred_on(heard, bred);
  dance::Choreographer choreographer(body());
  std::vector<std::vector<double>> dances;
  for (std::size_t d = 0; d < 5; ++d) {
    auto degrees = choreographer
                       .perform(population.dancer(d).genome, heard.inputs, heard.rhythm,
                                motion::default_motion(), kFps)
                       .degrees;
    degrees.resize(std::min(degrees.size(), kFrames * motion::kChannelCount));
    dances.push_back(std::move(degrees));
  }
  return dances;
}

// A digest of every bit of a grounded dance (its planted angles and root
// locations), printed so that a change meant to leave the results as they were
// (a cheaper grounding) can be shown to leave them to the bit.
unsigned long long digest_of(const RootPath& path) {
  test::BitDigest digest;
  digest.add(path.degrees);
  digest.add(path.location);
  return digest.value();
}

struct Range {
  double low = 1e300, high = -1e300;
  void add(double v) { low = std::min(low, v), high = std::max(high, v); }
};

void measure(const std::string& song, Bred bred) {
  const std::filesystem::path path = std::filesystem::path(DANCEVO_SHARED_MEDIA) / song;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs " << path;
  const char* const how = bred == Bred::plain ? "plain mutants" : "clicked";
  const RestSkeleton skeleton = dancer_skeleton(body());
  const Grounder mesh(body(), dancer_map(), skeleton, dancer_mesh(skeleton), 0.0, "dancer");
  const Grounder bones(body(), dancer_map(), skeleton, {}, std::nullopt, "bone ends");
  Range floor, slide, deepest, jump, rig_floor, rig_slide, snapping, rig_snapping, danced;
  for (const auto& degrees : musical_dances(path, bred)) {
    const RootPath on_mesh = mesh.ground(degrees, kFps), on_bones = bones.ground(degrees, kFps);
    const FloorFigures f = figures_of(mesh, degrees, on_mesh, kFps);
    // A rig's bone-end soles count as on the floor within -1..+3 cm of their rest height.
    const FloorFigures r = figures_of(bones, degrees, on_bones, kFps, 0.03);
    // The dance as danced, the hips where they were, for its own snaps.
    RootPath still = on_mesh;
    still.degrees = degrees;
    std::fill(still.translation.begin(), still.translation.end(), 0.0);
    const double danced_snapping = figures_of(mesh, degrees, still, kFps).snapping;
    std::printf("%s, %s: digest %016llx, bone ends %016llx\n", song.c_str(), how,
                digest_of(on_mesh), digest_of(on_bones));
    std::printf(
        "%s, %s: on the floor %.1f%%, median height %.1f cm, deepest %.2f cm, slide %.3f m/s, "
        "root speed change %.2f m/s, snapping %.2f%% of frames (danced %.2f%%); bone ends: on the "
        "floor %.1f%%, slide %.3f m/s, snapping %.2f%%\n",
        song.c_str(), how, 100 * f.on_floor, 100 * f.median_height, 100 * f.deepest, f.median_slide,
        f.largest_speed_change, 100 * f.snapping, 100 * danced_snapping, 100 * r.on_floor,
        r.median_slide, 100 * r.snapping);
    snapping.add(f.snapping), rig_snapping.add(r.snapping), danced.add(danced_snapping);
    floor.add(f.on_floor), slide.add(f.median_slide), deepest.add(f.deepest);
    jump.add(std::max(f.largest_speed_change, r.largest_speed_change));
    rig_floor.add(r.on_floor), rig_slide.add(r.median_slide);
    EXPECT_LE(std::max(f.deepest, r.deepest), kAimDeepest);
    EXPECT_LE(f.median_slide, kAimSlide);  // the dancers' own soles; a rig's bone ends slide more
    EXPECT_GE(std::min(f.on_floor, r.on_floor), kAimOnFloor);
    EXPECT_LT(std::max(f.largest_speed_change, r.largest_speed_change), kAimSpeedChange);
  }
  std::printf(
      "%s, five dancers %s: on the floor %.1f-%.1f%% (aim %.0f%%), slide %.3f-%.3f m/s (aim "
      "%.2f), deepest %.2f cm, speed change %.2f m/s, snapping %.2f-%.2f%% (danced %.2f-%.2f%%); "
      "bone ends on the floor %.1f-%.1f%%, slide %.3f-%.3f m/s, snapping %.2f-%.2f%%\n",
      song.c_str(), how, 100 * floor.low, 100 * floor.high, 100 * kAimOnFloor, slide.low,
      slide.high, kAimSlide, 100 * deepest.high, jump.high, 100 * snapping.low, 100 * snapping.high,
      100 * danced.low, 100 * danced.high, 100 * rig_floor.low, 100 * rig_floor.high, rig_slide.low,
      rig_slide.high, 100 * rig_snapping.low, 100 * rig_snapping.high);
}

class GroundingSongs : public testing::TestWithParam<Bred> {};

TEST_P(GroundingSongs, Chipdisko) { measure("supertux_chipdisko.ogg", GetParam()); }
TEST_P(GroundingSongs, MidnightSnowRunRendered) {
  measure("midnight_snow_run.render.flac", GetParam());
}
TEST_P(GroundingSongs, MidnightSnowRunMidi) { measure("midnight_snow_run.mid", GetParam()); }
TEST_P(GroundingSongs, SkydiveRendered) { measure("ttsong_iii_imuh3.render.flac", GetParam()); }
TEST_P(GroundingSongs, SkydiveMidi) { measure("ttsong_iii_imuh3.mid", GetParam()); }
// A 6.9 s drum loop.
TEST_P(GroundingSongs, AmenLoop) { measure("sonicpi_loop_amen_full.flac", GetParam()); }

INSTANTIATE_TEST_SUITE_P(Breedings, GroundingSongs, testing::Values(Bred::plain, Bred::clicked),
                         [](const testing::TestParamInfo<Bred>& bred) {
                           return bred.param == Bred::plain ? "PlainMutants" : "Clicked";
                         });

}  // namespace
}  // namespace dancevo::grounding
