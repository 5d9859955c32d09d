#include "render/frames/colour_map.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/render_error.h"

namespace spudsim {

ColourBy parse_colour_by(const std::string& word) {
  if (word == "speed") return ColourBy::kSpeed;
  if (word == "shape") return ColourBy::kShape;
  if (word == "id") return ColourBy::kId;
  throw RenderError("--color " + word + ": expected speed, shape or id");
}

Rgb speed_map(double fraction) {
  static constexpr std::array<Rgb, 5> kStops = {{{0, 0, 1}, {0, 1, 1}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}};
  const double f = std::isnan(fraction) ? 0.0 : std::clamp(fraction, 0.0, 1.0);
  const double s = f * double(kStops.size() - 1);
  const std::size_t i = std::min(std::size_t(s), kStops.size() - 2);
  const double u = s - double(i);
  const Rgb& a = kStops[i];
  const Rgb& b = kStops[i + 1];
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b)};
}

Rgb speed_map(double value, double lo, double hi) { return speed_map((value - lo) / (hi - lo)); }

Rgb categorical(std::size_t k) {
  // Tableau 10 (Tableau Software's default categorical palette, 2016 revision).
  static constexpr std::array<std::array<int, 3>, 10> kPalette = {{{78, 121, 167},
                                                                   {242, 142, 43},
                                                                   {225, 87, 89},
                                                                   {118, 183, 178},
                                                                   {89, 161, 79},
                                                                   {237, 201, 72},
                                                                   {176, 122, 161},
                                                                   {255, 157, 167},
                                                                   {156, 117, 95},
                                                                   {186, 176, 172}}};
  const auto& c = kPalette[k % kPalette.size()];
  return {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0};
}

Rgb id_colour(std::uint64_t id) {
  // SplitMix64's finaliser: every bit of the id moves the palette index.
  std::uint64_t z = id + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return categorical(std::size_t((z ^ (z >> 31)) % 10));
}

}  // namespace spudsim
