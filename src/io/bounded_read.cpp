#include "io/bounded_read.h"

#include <filesystem>
#include <fstream>

namespace spudsim {

namespace {

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= (std::uintmax_t(1) << 30) && bytes % (std::uintmax_t(1) << 30) == 0)
    return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (std::uintmax_t(1) << 20) && bytes % (std::uintmax_t(1) << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

std::optional<std::string> read_file_bounded(const std::string& path, std::uintmax_t max_bytes, std::string& why) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    why = "no such file";
    return std::nullopt;
  }
  if (!std::filesystem::is_regular_file(status)) {
    why = "not a regular file (a directory, device or pipe cannot be read as one)";
    return std::nullopt;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    why = "cannot read its size";
    return std::nullopt;
  }
  if (size > max_bytes) {
    why = "is " + std::to_string(size) + " bytes, larger than the " + size_text(max_bytes) + " allowed";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = "permission denied or unreadable";
    return std::nullopt;
  }
  // Read at most max_bytes + 1, in case the file grew since its size was taken.
  std::string bytes(std::size_t(size), '\0');
  in.read(bytes.data(), std::streamsize(size));
  bytes.resize(std::size_t(in.gcount()));
  if (in.bad()) {
    why = "cannot be read";
    return std::nullopt;
  }
  return bytes;
}

}  // namespace spudsim
