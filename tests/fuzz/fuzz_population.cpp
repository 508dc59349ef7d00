// Fuzzes the population file reader, and what the user does next with a
// population it read: write it again (it must read back the same), run each
// current dancer's network, and breed (mutate, cross over, load a dancer), then
// save the result. Any text must give a population or an InputError, never a
// crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <vector>

#include "common/errors.hpp"
#include "formats/population_file.hpp"
#include "network_check.hpp"

namespace {

void check_networks(const dancevo::neat::Population& population) {
  for (const auto& dancer : population.current().dancers)
    dancevo::fuzz::check_network(dancer.genome, 2);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<dancevo::formats::PopulationFile> read;
  try {
    read = dancevo::formats::parse_population(text, "fuzz.json");
  } catch (const dancevo::InputError&) {
    return 0;  // refused with a message naming the file: what bad input must give
  }
  auto& file = *read;
  // Saving what was read must work and read back the same population.
  const dancevo::formats::PopulationFile again =
      dancevo::formats::parse_population(dancevo::formats::format_population(file), "saved.json");
  if (!(again.population.state() == file.population.state()) || again.song != file.song ||
      again.hearing != file.hearing || again.channel_map != file.channel_map) {
    std::abort();
  }
  check_networks(file.population);
  // Breeding on from a loaded file, as the add-on's buttons do.
  auto& population = file.population;
  const dancevo::neat::Genome visitor = population.dancer(3).genome;
  population.mutate(0);
  population.crossover(1);
  population.load(2, visitor);
  check_networks(population);
  (void)dancevo::formats::parse_population(dancevo::formats::format_population(file), "bred.json");
  return 0;
}
