#pragma once
// An off-screen OpenGL context (Mesa's OSMesa, software rasterised: no display, no GPU) drawing into
// an RGBA buffer of its own, with a 24-bit depth buffer. Legacy fixed-function OpenGL is all the
// renderer uses. Making one makes it current on this thread; one at a time per thread.
#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

#include "render/frames/image.h"

namespace spudsim {

class OsmesaContext {
 public:
  // Throws RenderError naming what failed: a size outside 1..OSMESA_MAX_WIDTH/HEIGHT, the context, or
  // making it current.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Waits for the drawing to finish and copies the buffer out, rows flipped to top-down (OpenGL's
  // origin is the bottom-left pixel, an Image's the top-left).
  Image read_image() const;

 private:
  int width_, height_;
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;  // width * height * 4, bottom row first (OSMesa's default, Y up)
};

}  // namespace spudsim
