#pragma once
// Creation times in files: ISO 8601 in UTC, "2025-01-31T14:05:09Z".
#include <string>
#include <string_view>

namespace dancevo::formats {

// Now, to the second.
std::string utc_timestamp_now();

// True for "YYYY-MM-DDTHH:MM:SSZ", optionally with a fraction of a second
// ("...:09.25Z"), with plausible field ranges.
bool is_utc_timestamp(std::string_view text) noexcept;

}  // namespace dancevo::formats
