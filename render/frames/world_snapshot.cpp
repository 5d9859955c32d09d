#include "render/frames/world_snapshot.h"

namespace spudsim {

ResultsGeometry world_geometry(const Model& model) {
  ResultsGeometry g;
  // No surfaces: scene_extras.h adds them for --potatoes mesh.
  for (const ClumpTemplate& t : model.templates) g.templates.push_back({t.name, t.spheres, {}});
  for (const KinematicPart& p : model.parts)
    g.parts.push_back({p.name, p.mesh, dynamic_cast<const StaticMotion*>(p.motion.get()) == nullptr});
  return g;
}

FrameState world_frame(const World& world) {
  const ParticleState& p = world.particles();
  FrameState f;
  f.time = world.time();
  f.id = p.id;
  f.template_id = p.template_id;
  f.position = p.position;
  f.orientation = p.orientation;
  f.velocity = p.velocity;
  for (const PartState& s : world.parts()) f.parts.push_back(s.pose);
  return f;
}

}  // namespace spudsim
