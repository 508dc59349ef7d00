#pragma once
// Writing a file so that a failure or a kill midway leaves the old one intact:
// the text goes to a temporary name beside the target, then is renamed over it.
#include <filesystem>
#include <string_view>

namespace dancevo {

// Throws InputError naming `target` when the directory is not writable or the
// write fails; the target is then left exactly as it was.
void write_file_atomically(const std::filesystem::path& target, std::string_view contents);

}  // namespace dancevo
