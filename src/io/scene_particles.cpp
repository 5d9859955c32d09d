// `particles:` section: the clumps present at t = 0.
#include "io/scene_sections.h"

namespace spudsim {

int read_template_name(const Field& name, const Model& model) {
  const std::string s = name.text();
  std::vector<std::string> known;
  for (std::size_t i = 0; i < model.templates.size(); ++i) {
    if (model.templates[i].name == s) return int(i);
    known.push_back(model.templates[i].name);
  }
  name.fail("unknown template '" + s + "'; expected " +
            (known.empty() ? "a template defined in templates:" : list_choices(known)));
}

namespace {

// One explicitly placed clump. position and rotation_deg place the frame the template's spheres were
// written in; the World wants the pose of the centre of mass and principal frame, hence input_from_body.
ClumpInit read_clump(const Field& f, const Model& model) {
  f.allow_only({"template", "position", "rotation_deg", "velocity", "angular_velocity"});
  ClumpInit c;
  c.template_id = read_template_name(f.at("template"), model);
  const ClumpTemplate& t = model.templates[std::size_t(c.template_id)];
  const Vec3 position = f.at("position").vec3();  // m
  const Quat rotation = f.has("rotation_deg") ? read_rotation_deg(f.at("rotation_deg")) : Quat::Identity();
  c.pose = t.body_pose(Pose{position, rotation});
  if (const auto v = f.get("velocity")) c.velocity = v->vec3();                  // m/s
  if (const auto w = f.get("angular_velocity")) c.angular_velocity = w->vec3();  // rad/s
  return c;
}

}  // namespace

std::vector<ClumpInit> read_particles(const Field& particles, const Model& model) {
  std::vector<ClumpInit> out;
  for (const Field& entry : particles.items()) {
    // Random insertions are a section of their own (scene_fill.cpp): they happen during the run.
    if (entry.has("fill"))
      entry.at("fill").fail("a random fill belongs in the top-level `fill:` section, not in particles:");
    out.push_back(read_clump(entry, model));
  }
  return out;
}

}  // namespace spudsim
