#pragma once
// Internal to the scene reader: one function per top-level section of a scene file, called in this
// order by load_scene() (scene_reader.cpp), and the small readers they share.
#include <string>
#include <vector>

#include "core/model.h"
#include "io/scene.h"
#include "io/yaml_field.h"

namespace spudsim {

// `materials:` and `interactions:` (the latter may be absent when the builtin table covers every pair).
MaterialTable read_materials(const Field& root);
// `templates:`, appended to model.templates in file order.
// `top` for simulation.seed (the size variants); one TemplateFillReport per template filled from a mesh.
void read_templates(const Field& templates, const Field& top, Model& model,
                    std::vector<TemplateFillReport>& fill_reports);
// `parts:`; mesh files are resolved relative to scene_dir.
void read_parts(const Field& parts, const std::string& scene_dir, Model& model, std::vector<MeshReport>& meshes);
// `device:` (after `parts:`): the metering device's chain and spoon assemblies, appended to model.parts
// (and one MeshReport each), and its sensors.
void read_device(const Field& device, const std::string& scene_dir, Model& model, std::vector<MeshReport>& meshes,
                 Scene& scene);
// `particles:`, the clumps present at t = 0.
std::vector<ClumpInit> read_particles(const Field& particles, const Model& model);
// `fill:`, the random insertions done during the run (needs the templates).
std::vector<FillSpec> read_fills(const Field& fill, const Model& model);
// `loads:` (after particles and fill): forces on clumps by persistent id, each below `reserved_ids`.
std::vector<ExternalLoad> read_loads(const Field& loads, std::uint64_t reserved_ids);
// `simulation:`, into the model (dt, gravity, contact options...) and the run settings.
void read_simulation(const Field& simulation, Model& model, RunSettings& run);

// ---- shared small readers ----
// A part's `mesh:` (file, box or rectangle); fills `report.source`.
TriangleMesh read_mesh_field(const Field& mesh, const std::string& scene_dir, MeshReport& report);
// A box {lo: [x, y, z], hi: [x, y, z]} (m), lo < hi.
Box3 read_box3(const Field& box);
// "m", "mm" or "cm" -> metres per unit.
double read_length_unit(const Field& unit);
// {axis: [x, y, z], angle: deg} -> unit quaternion.
Quat read_rotation_deg(const Field& rotation);
// The template named by a scalar field (its index), or a failure listing the known names.
int read_template_name(const Field& name, const Model& model);
// The material named by a scalar field, or a failure listing the known names.
int read_material_name(const Field& name, const MaterialTable& materials);
// Fails at `where` unless every pair (material, m) for m in `others` has an interaction: an undefined pair
// would silently get zero stiffness.
void require_interactions(const Field& where, int material, const std::vector<int>& others,
                          const MaterialTable& materials);

}  // namespace spudsim
