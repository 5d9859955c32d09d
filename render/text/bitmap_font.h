#pragma once
// A 5 x 7 pixel font of printable ASCII (the classic HD44780-style glyphs), built in so frame labels need
// no font files or font library. Each glyph is 5 columns, left to right; bit r of a column is row r from
// the top (rows 0-6).
#include <array>
#include <cstdint>

namespace spudsim {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
constexpr int kGlyphAdvance = 6;  // pixels from one glyph to the next at scale 1 (one blank column)

// The glyph of `c`; characters outside ' '..'~' show as '?'.
const std::array<std::uint8_t, 5>& glyph(char c);

}  // namespace spudsim
