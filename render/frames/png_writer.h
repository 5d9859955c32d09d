#pragma once
// PNG files with libpng (its simplified png_image API: no setjmp error handling to get wrong). The
// frame is opaque, so the file is 8-bit RGB; the Image is already top-down (OsmesaContext::read_image
// flipped OpenGL's bottom-up rows), as PNG stores rows.
#include <string>

#include "render/frames/image.h"

namespace spudsim {

// Writes `image` to `path` by way of a temporary file in the same folder, renamed over `path` only once
// complete, so a failed write never leaves half a file under the final name. Throws RenderError naming
// the path and the reason (the folder missing or not writable, a full disk, a libpng error).
void write_png(const std::string& path, const Image& image);

}  // namespace spudsim
