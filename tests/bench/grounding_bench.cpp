// Grounding cost: one dancer's 4-minute dance (7,201 frames at 30 fps) grounded
// on the dancer's body mesh (2,340 points), with planted feet and without; a
// generation of five at once; a bake's grounding onto a rig of bone ends.
// The dances are the musical model's, of a fresh population, on the shared
// 158 s chipdisko.ogg played twice over (a synthetic song when it is absent).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../core/grounding/grounding_rigs.hpp"  // the dancer's body mesh at rest

#include "dance/choreographer.hpp"
#include "formats/input_kinds.hpp"
#include "grounding/grounder.hpp"
#include "motion/bone_map_presets.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "neat/population.hpp"
#include "song/song.hpp"

namespace {

using namespace dancevo;

constexpr double kFps = 30.0;
constexpr std::size_t kFrames = 7201;  // 4 minutes

// Five musical dances of 4 minutes (the song looped to length).
const std::vector<std::vector<double>>& dances() {
  static const std::vector<std::vector<double>> five = [] {
    const std::filesystem::path song =
        std::filesystem::path(DANCEVO_SHARED_MEDIA) / "supertux_chipdisko.ogg";
    const song::Heard heard = song::listen(song);
    auto population =
        neat::Population::random(heard.inputs.kind, formats::dancer_shape(heard.inputs.kind), 1);
    dance::Choreographer choreographer(motion::humanoid_34());
    const motion::Motion musical = motion::default_motion();
    std::vector<std::vector<double>> result;
    for (std::size_t d = 0; d < 5; ++d) {
      const auto performance = choreographer.perform(population.dancer(d).genome, heard.inputs,
                                                     heard.rhythm, musical, kFps);
      std::vector<double> degrees;
      while (degrees.size() < kFrames * 34)
        degrees.insert(degrees.end(), performance.degrees.begin(), performance.degrees.end());
      degrees.resize(kFrames * 34);
      result.push_back(std::move(degrees));
    }
    return result;
  }();
  return five;
}

grounding::Grounder dancer_grounder(bool plant) {
  const auto& body = motion::humanoid_34();
  const auto skeleton = grounding::dancer_skeleton(body);
  grounding::GroundingParameters parameters;
  parameters.plant_feet = plant;
  return grounding::Grounder(
      body, motion::parse_bone_map(motion::bone_map_preset_json("dancer"), "dancer", body),
      skeleton, grounding::rigs::dancer_mesh(skeleton), 0.0, "bench", 0.0, parameters);
}

// Into buffers of the caller's, as the add-on grounds (the bindings hand in
// their arrays): ground() would also time a fresh copy of the result.
void ground_into_buffers(benchmark::State& state, const grounding::Grounder& grounder,
                         const std::vector<double>& degrees) {
  std::vector<double> planted(degrees.size()), location(degrees.size() / 34 * 3);
  for (auto _ : state) {
    grounder.ground_into(degrees, kFps, planted, location);
    benchmark::DoNotOptimize(location.data());
  }
}

void BM_GroundOneDancer(benchmark::State& state) {
  const grounding::Grounder grounder = dancer_grounder(state.range(0) != 0);
  ground_into_buffers(state, grounder, dances()[0]);
  state.SetLabel(state.range(0) ? "planted feet, 4 min" : "root only, 4 min");
}
BENCHMARK(BM_GroundOneDancer)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_GroundFiveDancers(benchmark::State& state) {
  const grounding::Grounder grounder = dancer_grounder(true);
  std::vector<std::span<const double>> spans(dances().begin(), dances().end());
  std::vector<double> planted(5 * kFrames * 34), locations(5 * kFrames * 3);
  for (auto _ : state) grounding::ground_all_into(grounder, spans, kFps, planted, locations);
  state.SetLabel("five dancers, 4 min, real time");
}
BENCHMARK(BM_GroundFiveDancers)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GroundBakedRig(benchmark::State& state) {
  const auto& body = motion::humanoid_34();
  const grounding::Grounder grounder(
      body, motion::parse_bone_map(motion::bone_map_preset_json("dancer"), "dancer", body),
      grounding::dancer_skeleton(body), {}, std::nullopt, "bench");
  ground_into_buffers(state, grounder, dances()[1]);
  state.SetLabel("bone ends, 4 min");
}
BENCHMARK(BM_GroundBakedRig)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
