#include "render/text/text_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/text/font_face.h"

namespace spudsim {

namespace {

// Neutral black: its anti-aliased edges over the white panel are greys, never the chain's blue-grey
// (chain_lines.h), which the render tests count.
const Rgb kInk{0.0, 0.0, 0.0};
const Rgb kPanel{1.0, 1.0, 1.0};
constexpr double kPanelOpacity = 0.82;

std::uint8_t byte(double x) { return std::uint8_t(std::lround(255.0 * std::clamp(x, 0.0, 1.0))); }

// Blends `colour` over the pixels of [x0, x1) x [y0, y1) with `opacity`, clipped to the image.
void fill_rect(Image& image, int x0, int y0, int x1, int y1, const Rgb& colour, double opacity = 1.0) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, image.width), y1 = std::min(y1, image.height);
  const double c[3] = {colour.r, colour.g, colour.b};
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = &image.rgba[image.at(x, y)];
      for (int k = 0; k < 3; ++k) p[k] = byte(opacity * c[k] + (1.0 - opacity) * p[k] / 255.0);
      p[3] = 255;
    }
}

}  // namespace

std::string time_label(double time) {
  char text[64];
  std::snprintf(text, sizeof text, "t = %.2f s", time);
  return text;
}

std::string bar_label(double value, double lo, double hi) {
  const double range = std::abs(hi - lo);
  const int decimals = range > 0.0 ? std::clamp(2 - int(std::floor(std::log10(range))), 0, 6) : 2;
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

int text_scale(const Image& image) { return std::max(1, image.height / 240); }

void draw_overlay(Image& image, const Overlay& overlay) {
  const int s = text_scale(image);
  const int glyph_h = text_height(s);  // a line of text, ascender to descender
  const int pad = 3 * s, line = glyph_h + 4 * s, margin = 4 * s;

  // Top left: the time.
  const std::string t = overlay.label.empty() ? time_label(overlay.time) : overlay.label;
  fill_rect(image, margin, margin, margin + text_width(t, s) + 2 * pad, margin + glyph_h + 2 * pad, kPanel,
            kPanelOpacity);
  draw_text(image, margin + pad, margin + pad, t, kInk, s);

  const int right = image.width - margin;  // everything at the top right ends here
  if (overlay.colour_bar) {
    // "speed (m/s)" over a vertical bar, hi at its top, lo at its bottom, the labels to its right.
    const std::string title = overlay.quantity + " (" + overlay.unit + ")";
    const std::string hi = bar_label(overlay.hi, overlay.lo, overlay.hi),
                      lo = bar_label(overlay.lo, overlay.lo, overlay.hi);
    const int bar_w = 5 * s, bar_h = std::max(image.height * 2 / 5, 8);
    const int labels_w = std::max(text_width(hi, s), text_width(lo, s));
    const int width = std::max(text_width(title, s), bar_w + 2 * s + labels_w);
    const int half_glyph = glyph_h / 2;  // the labels are centred on the bar's ends
    const int x0 = right - width - 2 * pad, y0 = margin;
    const int bar_x = x0 + pad, bar_y = y0 + pad + line + half_glyph;
    fill_rect(image, x0, y0, right, bar_y + bar_h + half_glyph + pad, kPanel, kPanelOpacity);
    draw_text(image, x0 + pad, y0 + pad, title, kInk, s);
    for (int y = 0; y < bar_h; ++y)
      fill_rect(image, bar_x, bar_y + y, bar_x + bar_w, bar_y + y + 1, speed_map(1.0 - double(y) / (bar_h - 1)));
    draw_text(image, bar_x + bar_w + 2 * s, bar_y - half_glyph, hi, kInk, s);
    draw_text(image, bar_x + bar_w + 2 * s, bar_y + bar_h - half_glyph, lo, kInk, s);
  } else if (!overlay.legend.empty() || !overlay.caption.empty()) {
    // One row per entry: a swatch and its label.
    const int swatch = glyph_h;
    int width = text_width(overlay.caption, s);
    for (const LegendEntry& e : overlay.legend) width = std::max(width, swatch + 2 * s + text_width(e.label, s));
    const int rows = int(overlay.legend.size()) + (overlay.caption.empty() ? 0 : 1);
    const int x0 = right - width - 2 * pad, y0 = margin;
    fill_rect(image, x0, y0, right, y0 + 2 * pad + rows * line - 4 * s, kPanel, kPanelOpacity);
    int y = y0 + pad;
    for (const LegendEntry& e : overlay.legend) {
      fill_rect(image, x0 + pad, y, x0 + pad + swatch, y + swatch, e.colour);
      draw_text(image, x0 + pad + swatch + 2 * s, y, e.label, kInk, s);
      y += line;
    }
    if (!overlay.caption.empty()) draw_text(image, x0 + pad, y, overlay.caption, kInk, s);
  }
}

}  // namespace spudsim
