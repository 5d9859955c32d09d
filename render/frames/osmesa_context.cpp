#include "render/frames/osmesa_context.h"

#include <GL/gl.h>

#include <cstring>
#include <string>

#include "render/render_error.h"

#if defined(__SANITIZE_ADDRESS__)
// Sanitizer builds only (run_tests.sh's second build): Mesa's OSMesa (22.3) never frees the framebuffer
// record OSMesaMakeCurrent allocates, about 480 bytes per context, whatever the caller does (unbinding
// before OSMesaDestroyContext does not help). LeakSanitizer reads this hook at exit and passes over
// only leaks allocated inside libOSMesa, so a leak of spudsim's own is still reported.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace spudsim {

OsmesaContext::OsmesaContext(int width, int height) : width_(width), height_(height) {
  const std::string size = std::to_string(width) + " x " + std::to_string(height);
  if (width < 1 || height < 1) throw RenderError("OSMesa: cannot make a " + size + " image (size must be positive)");
  // 24-bit depth, no stencil or accumulation buffer, no shared display lists.
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context_ == nullptr)
    throw RenderError("OSMesa: cannot create an off-screen RGBA context (OSMesaCreateContextExt failed)");
  buffer_.assign(std::size_t(width) * std::size_t(height) * 4, 0);
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context_);
    context_ = nullptr;
    throw RenderError("OSMesa: cannot make the " + size + " context current (larger than OSMESA_MAX_WIDTH/HEIGHT?)");
  }
  GLint max_width = 0, max_height = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
  if ((max_width > 0 && width > max_width) || (max_height > 0 && height > max_height)) {
    OSMesaDestroyContext(context_);
    context_ = nullptr;
    throw RenderError("OSMesa: " + size + " exceeds the largest buffer, " + std::to_string(max_width) + " x " +
                      std::to_string(max_height));
  }
}

OsmesaContext::~OsmesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(context_);
}

Image OsmesaContext::read_image() const {
  glFinish();
  Image image(width_, height_);
  const std::size_t row = std::size_t(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::memcpy(&image.rgba[std::size_t(height_ - 1 - y) * row], &buffer_[std::size_t(y) * row], row);
  return image;
}

}  // namespace spudsim
