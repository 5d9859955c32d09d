#include "render/frames/results_frames.h"

#include <algorithm>
#include <optional>

#include "render/render_error.h"

namespace spudsim {

namespace {

// The reader of `path`, its errors (missing, not a file, not HDF5, a newer layout) as RenderErrors.
ResultsReader open_results(const std::string& path) {
  try {
    return ResultsReader(path);
  } catch (const Hdf5Error& e) {
    throw RenderError(e.what());
  }
}

// /templates/<k>: each template's spheres in its principal body frame, and its surface (empty: none) into
// `surfaces`.
std::vector<TemplateShape> read_templates(const ResultsReader& reader, std::vector<TriangleMesh>& surfaces) {
  std::vector<TemplateShape> out;
  for (ResultsTemplate& t : reader.templates()) {
    out.push_back({std::move(t.name), std::move(t.spheres), {}});
    surfaces.push_back(std::move(t.surface));
  }
  return out;
}

// /parts/<k>: each part's mesh in its own frame (the reader checks the triangles against the vertices),
// and whether the file says it moves (nullopt: it does not say) into `moves`.
std::vector<PartShape> read_parts(const ResultsReader& reader, std::vector<std::optional<bool>>& moves) {
  std::vector<PartShape> out;
  for (ResultsPart& p : reader.parts()) {
    out.push_back({std::move(p.name), std::move(p.mesh), false});
    moves.push_back(p.moves);
  }
  return out;
}

double median_spacing(const std::vector<double>& times) {
  if (times.size() < 2) return 0.0;
  std::vector<double> d;
  for (std::size_t i = 1; i < times.size(); ++i) d.push_back(times[i] - times[i - 1]);
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
  return d[d.size() / 2];
}

std::string rows(std::size_t n, int width) { return std::to_string(n) + " x " + std::to_string(width) + " values"; }

}  // namespace

ResultsFrames::ResultsFrames(const std::string& path) : path_(path), reader_(open_results(path)) {
  try {
    if (!reader_.has_frames()) throw RenderError(path + ": no /frames group (not a spudsim results file)");
    // A frame is complete once it holds `step`, written last (results_writer.cpp); one without it (a run
    // killed while writing it) is passed over.
    for (std::size_t k = 0; k < reader_.frame_count(); ++k) {
      if (!reader_.frame_complete(k)) continue;
      frames_.push_back(k);
      times_.push_back(reader_.frame_time(k));
    }
    if (frames_.empty()) throw RenderError(path + ": no frames saved");
    geometry_.templates = read_templates(reader_, surfaces_);
    std::vector<std::optional<bool>> moves;
    geometry_.parts = read_parts(reader_, moves);
    zones_ = reader_.sensor_zones();
    const ResultsHeader header = reader_.header();
    const FrameState first = frame(0), last = frame(frames_.size() - 1);
    for (std::size_t k = 0; k < geometry_.parts.size(); ++k)
      geometry_.parts[k].moves =
          moves[k].value_or(!(first.parts[k].position == last.parts[k].position &&
                              first.parts[k].orientation.coeffs() == last.parts[k].orientation.coeffs()));
    has_chain_joints_ = !first.chain_joints.empty() || !last.chain_joints.empty();
    metering_ = !zones_.empty() || has_chain_joints_ || reader_.has_device();
    interval_ = header.output_interval ? *header.output_interval : median_spacing(times_);
  } catch (const Hdf5Error& e) {
    throw RenderError(e.what());  // the reader's messages name the file (and the group)
  }
}

FrameState ResultsFrames::frame(std::size_t index) const {
  const std::size_t k = frames_.at(index);
  const std::string where = path_ + ": /frames/" + reader_.frame_name(k);
  try {
    ClumpFrame c = reader_.frame(k, kFrameId | kFrameTemplateId | kFramePosition | kFrameOrientation | kFrameVelocity);
    FrameState f;
    f.time = times_[index];
    f.id = std::move(c.id);
    const std::size_t n = f.id.size();
    for (const int t : c.template_id)
      if (t < 0 || std::size_t(t) >= geometry_.templates.size())
        throw RenderError(where + "/template_id: " + std::to_string(t) + " names no /templates entry");
    f.template_id = std::move(c.template_id);
    if (f.template_id.size() != n) throw RenderError(where + "/template_id: expected " + std::to_string(n) + " values");
    if (c.position.size() != n) throw RenderError(where + "/position: expected " + rows(n, 3));
    if (c.orientation.size() != n) throw RenderError(where + "/orientation: expected " + rows(n, 4));
    if (c.velocity.size() != n) throw RenderError(where + "/velocity: expected " + rows(n, 3));
    f.position = std::move(c.position);
    for (const Quat& q : c.orientation) f.orientation.push_back(q.normalized());
    f.velocity = std::move(c.velocity);
    const std::size_t p = geometry_.parts.size();
    if (const std::optional<PartsFrame> parts = reader_.frame_parts(k)) {
      if (parts->position.size() != p) throw RenderError(where + "/parts/position: expected " + rows(p, 3));
      if (parts->orientation.size() != p) throw RenderError(where + "/parts/orientation: expected " + rows(p, 4));
      for (std::size_t j = 0; j < p; ++j) f.parts.push_back({parts->position[j], parts->orientation[j].normalized()});
    } else {
      f.parts.assign(p, Pose{});  // a file of static parts only: the parts' own frames
    }
    f.chain_joints = reader_.frame_chain_joints(k);
    return f;
  } catch (const Hdf5Error& e) {
    throw RenderError(e.what());  // "<path>: /frames/NNNNNN: ...", from the reader
  }
}

Eigen::AlignedBox3d frame_bounds(const ResultsGeometry& geometry, const FrameState& frame) {
  Eigen::AlignedBox3d box;  // empty
  for (std::size_t k = 0; k < geometry.parts.size() && k < frame.parts.size(); ++k)
    for (const Vec3& v : geometry.parts[k].mesh.vertices) box.extend(frame.parts[k].to_world(v));
  for (std::size_t i = 0; i < frame.position.size(); ++i) {
    const Pose pose{frame.position[i], frame.orientation[i]};
    const TemplateShape& shape = geometry.templates[std::size_t(frame.template_id[i])];
    for (const Vec3& v : shape.surface.vertices) box.extend(pose.to_world(v));
    for (const Sphere& s : shape.spheres) {
      const Vec3 c = pose.to_world(s.centre);
      box.extend(c - Vec3::Constant(s.radius));
      box.extend(c + Vec3::Constant(s.radius));
    }
  }
  return box;
}

}  // namespace spudsim
