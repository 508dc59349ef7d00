#pragma once
// Writing a file so that a failure or a kill midway leaves the old one intact:
// the text goes to a temporary name beside the target, then is renamed over it.
//
// The rename replaces whatever the path was, so two kinds of path are written
// otherwise, keeping what the path is:
// - a path that exists and is neither a regular file nor a folder (a device
//   such as /dev/null, a FIFO) is written directly, in place;
// - a symbolic link stays a link: the temporary goes beside the file the link
//   points at (followed link by link) and is renamed onto that file.
#include <filesystem>
#include <string_view>

namespace dancevo {

// Throws InputError naming `target` when the directory is not writable or the
// write fails; the target is then left exactly as it was (a device or FIFO
// may have received part of the text: it cannot be taken back).
void write_file_atomically(const std::filesystem::path& target, std::string_view contents);

}  // namespace dancevo
