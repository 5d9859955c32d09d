#include "render/frames/png_writer.h"

#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "render/render_error.h"

namespace spudsim {

void write_png(const std::string& path, const Image& image) {
  std::vector<std::uint8_t> rgb(std::size_t(image.width) * std::size_t(image.height) * 3);
  for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) std::memcpy(&rgb[3 * i], &image.rgba[4 * i], 3);

  // Same folder, so the rename is atomic; the pid keeps two processes writing one name apart.
  const std::string temp = path + ".tmp" + std::to_string(getpid());
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) throw RenderError("cannot write " + path + ": " + std::strerror(errno));
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGB;
  const bool written = png_image_write_to_stdio(&png, file, 0, rgb.data(), 0, nullptr) != 0;
  const std::string libpng_message = png.message;
  png_image_free(&png);
  const bool closed = std::fclose(file) == 0;  // a full disk shows here, when the last block is flushed
  if (!written || !closed) {
    const std::string reason = !written ? "libpng: " + libpng_message : std::string(std::strerror(errno));
    std::remove(temp.c_str());
    throw RenderError("cannot write " + path + ": " + reason);
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw RenderError("cannot write " + path + ": " + ec.message());
  }
}

}  // namespace spudsim
