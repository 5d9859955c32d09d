#pragma once
// Colours for the potatoes. By speed: the blue-cyan-green-yellow-red map EDEM uses by default, so the
// frames read like the paper's figures (Fig 9 colours by velocity, blue slow to red fast). By shape
// (template) or seed id: a categorical palette of 10 colours that stay apart for colour-blind readers
// too (Tableau 10), repeated past 10.
#include <cstddef>
#include <cstdint>
#include <string>

namespace spudsim {

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;  // each in [0, 1]
};

enum class ColourBy { kSpeed, kShape, kId };

// "speed", "shape" or "id"; RenderError naming the word and the choices otherwise.
ColourBy parse_colour_by(const std::string& word);

// The EDEM-like map at `fraction` in [0, 1] (clamped): 0 blue, 0.25 cyan, 0.5 green, 0.75 yellow, 1 red,
// linear in RGB between the stops.
Rgb speed_map(double fraction);
// `value` placed in [lo, hi] (hi > lo), then speed_map; values outside take the end colours.
Rgb speed_map(double value, double lo, double hi);

// Palette colour k (mod 10): template ids for --color shape.
Rgb categorical(std::size_t k);
// A seed id's colour: the palette indexed by a hash of the id, so clumps inserted one after another
// (consecutive ids, often neighbours in the box) do not share a colour pattern by position.
Rgb id_colour(std::uint64_t id);

}  // namespace spudsim
