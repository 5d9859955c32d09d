#pragma once
// Reads a PNG file back into an RGBA Image (top-down rows): for the tests, and for tools that check a
// written frame.
#include <string>

#include "render/frames/image.h"

namespace spudsim {

// Any PNG libpng reads, converted to 8-bit RGBA (an opaque file gets alpha 255). Throws RenderError
// naming the path and libpng's reason.
Image read_png(const std::string& path);

}  // namespace spudsim
