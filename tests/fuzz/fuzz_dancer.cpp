// Fuzzes the dancer file reader, and what the product does next with a dancer
// it read: write it again (it must read back the same), hear with its hearing
// settings, build its network and run a step (every output in [0, 1]). Any
// text must give a dancer or an InputError, never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "common/errors.hpp"
#include "formats/dancer_file.hpp"
#include "network_check.hpp"
#include "song/hearing_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dancevo::formats::DancerFile dancer;
  try {
    dancer = dancevo::formats::parse_dancer(text, "fuzz.json");
  } catch (const dancevo::InputError&) {
    return 0;  // refused with a message naming the file: what bad input must give
  }
  // Saving what was read must work and read back the same dancer.
  const std::string saved = dancevo::formats::format_dancer(dancer);
  if (!(dancevo::formats::parse_dancer(saved, "saved.json") == dancer)) std::abort();
  try {
    (void)dancevo::song::hearing_from_json(dancer.hearing, "fuzz.json");
  } catch (const dancevo::InputError&) {
    // Hearing settings are checked when the dancer hears a song.
  }
  dancevo::fuzz::check_network(dancer.genome, 3);
  return 0;
}
