#pragma once
// The typeface of the text over frames: DejaVu Sans through FreeType (Debian's libfreetype and
// fonts-dejavu-core), anti-aliased, instead of the built-in 5 x 7 bitmap font it replaced (in which "g"
// read as "9"). One face is opened per process, on first use, and shared under a lock.
#include <string>

#include "render/frames/colour_map.h"
#include "render/frames/image.h"

namespace spudsim {

// The font file: $SPUDSIM_FONT when set, else Debian's DejaVu Sans.
std::string font_path();

// Line metrics at a text scale (text_overlay.h: 1 below 240 rows, 3 at 720): the pixel size is 10 per
// scale; height is the ascender plus the descender, pixels.
int text_height(int scale);
// The advance width of `text` (UTF-8 bytes are taken one by one; the labels are ASCII), pixels.
int text_width(const std::string& text, int scale);
// Blends `text` in `colour` into the image, the top of its line at y and its pen starting at x, clipped.
// Throws RenderError naming the font file when it cannot be opened.
void draw_text(Image& image, int x, int y, const std::string& text, const Rgb& colour, int scale);

}  // namespace spudsim
