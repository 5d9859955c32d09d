#pragma once
// Each template's surface mesh, rebuilt from its scene, in the template's principal body frame: the frame
// of the spheres in /templates/<k> (origin at the centre of mass, principal axes: make_clump_template's),
// which a clump's orientation maps to world, so a surface is drawn at the clump's pose as its spheres are.
// The mesh is the one scene_templates.cpp filled with spheres: a `shape:` template's built-in potato
// (make_potato_mesh with its dimensions and resolution) or a `mesh:` template's file (with its unit and
// scale), scaled per axis about its bounding-box centre as a size variant NAME#k was (by the factor the
// scene's fill report keeps), then taken from the frame it was given in to the body frame by the
// template's input_from_body.
#include <string>
#include <vector>

#include "io/scene.h"
#include "render/frames/results_frames.h"

namespace spudsim {

struct TemplateSurface {
  TriangleMesh mesh;    // m, in the body frame; empty when it cannot be rebuilt
  std::string missing;  // why not, e.g. "given as spheres"; "" when `mesh` holds the surface
};

// One per entry of `templates` (a results file's, matched by name), from `scene` (rebuilt by
// results_scene.h, or loaded for a preview). A template the scene lacks, or whose spheres are not the
// scene's (a file written by other code: its body frame may differ too), gets none, with that reason.
std::vector<TemplateSurface> template_surfaces(const Scene& scene, const std::vector<TemplateShape>& templates);

}  // namespace spudsim
