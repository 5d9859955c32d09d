#pragma once
// What is printed over a frame, drawn in software into the Image after the 3-D pass in DejaVu Sans
// (font_face.h), sized by the image's text scale: the simulated time at the top
// left ("t = 3.00 s") and, at the top right, the colour bar of the speed map with its max and min
// labels and the unit, or the legend of a categorical colouring. Each sits on a light panel so it reads
// over parts and potatoes alike.
#include <string>
#include <vector>

#include "render/frames/colour_map.h"
#include "render/frames/image.h"
#include "render/text/font_face.h"

namespace spudsim {

struct LegendEntry {
  std::string label;
  Rgb colour;
};

struct Overlay {
  double time = 0.0;          // s, of the frame shown
  std::string label;          // shown instead of the time when not empty (a stream's window)
  bool colour_bar = false;    // the speed map from lo (bottom) to hi (top)
  double lo = 0.0, hi = 1.0;  // in `unit`
  std::string quantity = "speed";
  std::string unit = "m/s";
  std::vector<LegendEntry> legend;  // shown instead when there is no colour bar (and it is not empty)
  std::string caption;              // one extra line under the legend, e.g. "colour: seed id"; may be empty
};

// "t = 3.00 s": the time to 10 ms (frames come every 0.1 s or so).
std::string time_label(double time);
// A min/max label of the colour bar, to three significant figures of the range.
std::string bar_label(double value, double lo, double hi);

// The pixel scale of the font for an image: 1 below 240 rows, 3 at 720.
int text_scale(const Image& image);

void draw_overlay(Image& image, const Overlay& overlay);

}  // namespace spudsim
