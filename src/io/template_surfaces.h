#pragma once
// Each template's surface mesh in its principal body frame: the frame of the template's spheres
// (origin at the centre of mass, principal axes: make_clump_template's), which a clump's orientation maps
// to world, so a surface drawn at a clump's pose lies where its spheres do. The results file keeps them
// (/templates/<k>/surface_vertices and surface_triangles, results_writer.h) for the pictures of a run.
// The mesh is the one scene_templates.cpp filled with spheres: a `shape:` template's built-in potato
// (make_potato_mesh with its dimensions and resolution) or a `mesh:` template's file (with its unit and
// scale, relative to the scene file), scaled per axis about its bounding-box centre as a size variant
// NAME#k was (by the factor the scene's fill report keeps), then taken from the frame it was given in to
// the body frame by the template's input_from_body.
#include <string>
#include <vector>

#include "core/kinematic_part.h"
#include "io/scene.h"

namespace spudsim {

struct TemplateSurface {
  TriangleMesh mesh;    // m, in the body frame; empty where the template has none
  std::string missing;  // why not, e.g. "given as spheres"; "" when `mesh` holds the surface
};

// One per scene.model.templates entry, in order, from the scene's text with its overrides (as load_scene
// read it). A template given as spheres has none; nor has one whose mesh file cannot be read now, or a
// template the text does not name (a model changed after loading), each with that reason. Never throws.
std::vector<TemplateSurface> template_surfaces(const Scene& scene);

}  // namespace spudsim
