#pragma once
// Whole-file reads with a size limit, for the inputs a user names (scenes, checkpoints, measurements):
// a device or a pipe (/dev/zero) is refused instead of read for ever, and a file past the limit is refused
// before it is read.
#include <cstdint>
#include <optional>
#include <string>

namespace spudsim {

// The file's bytes, or nullopt with `why` set ("not a regular file", "larger than 64 MiB", ...).
std::optional<std::string> read_file_bounded(const std::string& path, std::uintmax_t max_bytes, std::string& why);

}  // namespace spudsim
