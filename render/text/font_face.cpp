#include "render/text/font_face.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>

#include "render/render_error.h"

namespace spudsim {

namespace {

constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// The library and the face, opened once; FreeType objects are not safe to share between threads
// without a lock, and frames may be drawn on several.
struct Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int pixels = 0;  // the size last set
};

std::mutex& face_lock() {
  static std::mutex m;
  return m;
}

// The face at `pixels` per em; the caller holds face_lock().
FT_Face face_at(int pixels) {
  static Face f;
  if (f.face == nullptr) {
    const std::string path = font_path();
    if (f.library == nullptr && FT_Init_FreeType(&f.library) != 0) throw RenderError("FreeType: cannot start");
    if (FT_New_Face(f.library, path.c_str(), 0, &f.face) != 0) {
      f.face = nullptr;
      throw RenderError(path + ": cannot open the font (Debian's fonts-dejavu-core, or set SPUDSIM_FONT)");
    }
  }
  if (f.pixels != pixels) {
    FT_Set_Pixel_Sizes(f.face, 0, FT_UInt(pixels));
    f.pixels = pixels;
  }
  return f.face;
}

int pixel_size(int scale) { return 10 * std::max(1, scale); }

}  // namespace

std::string font_path() {
  const char* env = std::getenv("SPUDSIM_FONT");
  return env != nullptr && *env != '\0' ? env : kDefaultFont;
}

int text_height(int scale) {
  std::lock_guard<std::mutex> lock(face_lock());
  const FT_Face face = face_at(pixel_size(scale));
  return int((face->size->metrics.ascender - face->size->metrics.descender) >> 6);
}

int text_width(const std::string& text, int scale) {
  std::lock_guard<std::mutex> lock(face_lock());
  const FT_Face face = face_at(pixel_size(scale));
  long width = 0;  // 26.6 fixed point
  for (const char c : text)
    if (FT_Load_Char(face, FT_ULong(static_cast<unsigned char>(c)), FT_LOAD_DEFAULT) == 0)
      width += face->glyph->advance.x;
  return int((width + 63) >> 6);
}

void draw_text(Image& image, int x, int y, const std::string& text, const Rgb& colour, int scale) {
  std::lock_guard<std::mutex> lock(face_lock());
  const FT_Face face = face_at(pixel_size(scale));
  const int baseline = y + int(face->size->metrics.ascender >> 6);
  const double ink[3] = {colour.r, colour.g, colour.b};
  long pen = long(x) * 64;  // 26.6 fixed point (x may be negative: text clipped at the left edge)
  for (const char c : text) {
    if (FT_Load_Char(face, FT_ULong(static_cast<unsigned char>(c)), FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    const int left = int(pen >> 6) + g->bitmap_left, top = baseline - g->bitmap_top;
    for (int r = 0; r < int(g->bitmap.rows); ++r)
      for (int col = 0; col < int(g->bitmap.width); ++col) {
        const int px = left + col, py = top + r;
        if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
        const double alpha = g->bitmap.buffer[r * g->bitmap.pitch + col] / 255.0;  // coverage
        if (alpha <= 0.0) continue;
        std::uint8_t* p = &image.rgba[image.at(px, py)];
        for (int k = 0; k < 3; ++k)
          p[k] = std::uint8_t(std::lround(255.0 * std::clamp(alpha * ink[k] + (1.0 - alpha) * p[k] / 255.0, 0.0, 1.0)));
        p[3] = 255;
      }
    pen += g->advance.x;
  }
}

}  // namespace spudsim
