#include "render/frames/frame_renderer.h"

namespace spudsim {

std::vector<Rgb> clump_colours(const FrameState& frame, const RenderStyle& style) {
  std::vector<Rgb> out;
  out.reserve(frame.position.size());
  for (std::size_t i = 0; i < frame.position.size(); ++i) {
    switch (style.colour_by) {
      case ColourBy::kSpeed:
        out.push_back(speed_map(frame.velocity[i].norm(), style.speed_lo, style.speed_hi));
        break;
      case ColourBy::kShape:
        out.push_back(categorical(std::size_t(frame.template_id[i])));
        break;
      case ColourBy::kId:
        out.push_back(id_colour(frame.id[i]));
        break;
    }
  }
  return out;
}

namespace {

Overlay overlay_for(const ResultsGeometry& geometry, const FrameState& frame, const RenderStyle& style) {
  Overlay o;
  o.time = frame.time;
  o.label = style.label;
  switch (style.colour_by) {
    case ColourBy::kSpeed:
      o.colour_bar = true;
      o.lo = style.speed_lo;
      o.hi = style.speed_hi;
      break;
    case ColourBy::kShape:
      for (std::size_t k = 0; k < geometry.templates.size(); ++k)
        o.legend.push_back({geometry.templates[k].name, categorical(k)});
      break;
    case ColourBy::kId:
      o.caption = "colour: seed id";
      break;
  }
  o.legend.insert(o.legend.end(), style.legend.begin(), style.legend.end());
  return o;
}

}  // namespace

FrameRenderer::FrameRenderer(int width, int height, const ResultsGeometry& geometry)
    : context_(width, height), geometry_(geometry), drawer_(geometry) {}

Image FrameRenderer::render(const FrameState& frame, const Camera& camera, const Eigen::AlignedBox3d& bounds,
                            const RenderStyle& style, const std::vector<Polyline>& lines) const {
  drawer_.draw(frame, clump_colours(frame, style), camera, clip_range(camera, bounds), context_.width(),
               context_.height(), style.draw, lines);
  Image image = context_.read_image();
  if (style.overlay) draw_overlay(image, overlay_for(geometry_, frame, style));
  return image;
}

}  // namespace spudsim
