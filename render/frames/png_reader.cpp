#include "render/frames/png_reader.h"

#include <png.h>

#include <cstring>

#include "render/render_error.h"

namespace spudsim {

Image read_png(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0)
    throw RenderError("cannot read " + path + ": libpng: " + png.message);
  png.format = PNG_FORMAT_RGBA;
  Image image(int(png.width), int(png.height));
  if (png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw RenderError("cannot read " + path + ": libpng: " + message);
  }
  return image;
}

}  // namespace spudsim
