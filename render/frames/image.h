#pragma once
// An 8-bit RGBA picture, rows from the TOP down (the PNG order). OpenGL's rows run from the bottom up:
// OsmesaContext::read_image() flips them once, so the overlay and the PNG writer both work top-down.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace spudsim {

struct Image {
  int width = 0, height = 0;       // pixels
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row-major from the top-left pixel

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(std::size_t(w) * std::size_t(h) * 4, 0) {}
  // Byte offset of pixel (x, y), y counted from the top. The caller keeps 0 <= x < width, 0 <= y < height.
  std::size_t at(int x, int y) const { return (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4; }
};

}  // namespace spudsim
