// Potatoes drawn as their surface meshes (--potatoes mesh): a tiny run of one oval potato filled from its
// built-in shape, whose surface the results file keeps (/templates/<k>/surface_*) in the template's
// principal body frame; the mesh and sphere pictures differ (the fill's spheres are inscribed, so the
// tips are the surface's alone) but both cover the potato's centre. A template of plain spheres falls back
// to spheres with one line naming the template; a mesh file's surface is the file's own, drawn whether the
// mesh file is still there or not; and a file written before the surfaces were kept draws spheres, with one
// line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "device/potato_shapes.h"
#include "io/hdf5_handle.h"
#include "io/mesh_loader.h"
#include "render/frames/frame_renderer.h"
#include "render/frames/png_reader.h"
#include "render/frames/render_job.h"
#include "render/frames/scene_extras.h"
#include "render_test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// Zero gravity, no contacts: the oval rests at the origin as written (its long axis along x, in the main
// view's plane), a ball to its right. The run overrides the fill (4 -> 3 spheres): the surface the writer
// keeps is that of the template as the overrides left it.
const char* kOvalAndBall = R"(materials: {builtin: paper_table4}
templates:
  oval: {material: potato, shape: oval, fill: {spheres: 4, cell: 0.004}}
  ball: {material: potato, spheres: [[0, 0, 0, 0.03]]}
particles:
  - {template: oval, position: [0, 0, 0]}
  - {template: ball, position: [0.15, 0, 0]}
simulation: {dt: 5.0e-5, duration: 0.002, output_interval: 0.001, gravity: [0, 0, 0]}
)";

// Each sphere's centre, and its surface points along the axes (0.95 r: the fill's radii are distances
// to the surface), inside `surface`: the mesh is in the spheres' frame.
void expect_spheres_inside(const TriangleMesh& surface, const std::vector<Sphere>& spheres) {
  for (const Sphere& s : spheres) {
    EXPECT_TRUE(point_in_mesh(surface, s.centre));
    for (int a = 0; a < 3; ++a)
      for (const double sign : {-1.0, 1.0})
        EXPECT_TRUE(point_in_mesh(surface, s.centre + sign * 0.95 * s.radius * Vec3::Unit(a))) << a << " " << sign;
  }
}

TEST(RenderSurfaces, ShapeTemplateDrawnAsItsMeshInTheBodyFrame) {
  const std::filesystem::path dir = temp_dir();
  const ResultsFrames results(run_inline_scene(dir, "oval", kOvalAndBall, {"templates.oval.fill.spheres=3"}));
  std::vector<std::string> lines;
  const auto sink = [&](const std::string& l) { lines.push_back(l); };
  const SceneExtras extras = scene_extras(results, PotatoLook::kMesh, sink);
  ASSERT_EQ(extras.geometry.templates.size(), 2u);
  ASSERT_EQ(extras.geometry.templates[0].spheres.size(), 3u);  // the override's fill
  const TriangleMesh& surface = extras.geometry.templates[0].surface;
  ASSERT_FALSE(surface.triangles.empty());
  EXPECT_TRUE(extras.geometry.templates[1].surface.triangles.empty());
  ASSERT_EQ(lines.size(), 1u);  // the ball, given as spheres, and nothing else
  EXPECT_THAT(lines[0], HasSubstr("--potatoes mesh: ball drawn as spheres: given as spheres"));
  EXPECT_FALSE(results.metering());  // no device: section, no chain
  EXPECT_TRUE(extras.chain_at(results.frame(0), DrawStyle{}).empty());

  // The body frame: the stored spheres (inscribed in the mesh by the fill) inside the surface, their
  // centroid near the origin (the fill's centre of mass, which under-fills the tips: a few mm off at
  // most), and the oval's length (97.2 mm) along body x, the axis of least moment.
  expect_spheres_inside(surface, extras.geometry.templates[0].spheres);
  EXPECT_LT(mesh_mass_properties(surface).centroid.norm(), 0.005);
  const Bounds b = bounding_box(surface);
  EXPECT_NEAR(b.hi.x() - b.lo.x(), 0.0972, 1e-3);

  // One camera for both looks, framed to the surfaces (which reach past the spheres).
  const FrameState frame = results.frame(0);
  const int w = 320, h = 240;
  const Eigen::AlignedBox3d bounds = frame_bounds(extras.geometry, frame);
  const Camera camera = framed_camera(View::kMain, bounds, double(w) / h);
  RenderStyle style;
  style.overlay = false;
  const Image spheres = FrameRenderer(w, h, results.geometry()).render(frame, camera, bounds, style);
  const Image mesh = FrameRenderer(w, h, extras.geometry).render(frame, camera, bounds, style);
  const ClipRange clip = clip_range(camera, bounds);
  const Eigen::Vector2d centre = project_to_pixel(camera, clip, w, h, frame.position[0]);
  EXPECT_FALSE(is_white(pixel(spheres, int(centre.x()), int(centre.y()))));
  EXPECT_FALSE(is_white(pixel(mesh, int(centre.x()), int(centre.y()))));
  int differ = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Pixel a = pixel(spheres, x, y), c = pixel(mesh, x, y);
      differ += a.r != c.r || a.g != c.g || a.b != c.b;
    }
  EXPECT_GT(differ, 100);
  // The surface's far tip along its longest axis, 2 mm in: the mesh covers it, the inscribed spheres
  // do not reach it.
  const Pose pose{frame.position[0], frame.orientation[0]};
  const Vec3* tip = &surface.vertices[0];
  for (const Vec3& v : surface.vertices)
    if (v.norm() > tip->norm()) tip = &v;
  const Vec3 inside = *tip - 0.002 * tip->normalized();
  const Eigen::Vector2d at = project_to_pixel(camera, clip, w, h, pose.to_world(inside));
  EXPECT_FALSE(is_white(pixel(mesh, int(at.x()), int(at.y()))));
  EXPECT_TRUE(is_white(pixel(spheres, int(at.x()), int(at.y()))));

  // The job and the command line take the option; the sphere look attaches no surface and warns of nothing.
  RenderRequest r;
  r.results = results.path();
  r.out_dir = (dir / "frames").string();
  r.times = {0.0};
  r.width = w;
  r.height = h;
  r.potatoes = "mesh";
  std::vector<std::string> job_lines;
  render_frames(r, [&](const std::string& l) { job_lines.push_back(l); });
  EXPECT_THAT(job_lines.front(), HasSubstr("ball drawn as spheres"));
  r.potatoes = "cubes";
  EXPECT_THAT(render_error_of([&] { render_frames(r, [](const std::string&) {}); }),
              HasSubstr("--potatoes cubes: expected spheres"));
  lines.clear();
  EXPECT_TRUE(scene_extras(results, PotatoLook::kSpheres, sink).geometry.templates[0].surface.triangles.empty());
  EXPECT_TRUE(lines.empty());
  const std::string out = command_output(std::string(SPUDSIM_EXECUTABLE) + " render " + results.path() + " --out " +
                                         (dir / "cli").string() + " --times 0 --size 64x48 --potatoes mesh 2>&1");
  EXPECT_THAT(out, HasSubstr("ball drawn as spheres"));
  EXPECT_THAT(out, HasSubstr("1 frames -> "));
}

// A `mesh:` template whose file lies beside the scene, named relative to it, its potato far from the
// file's origin and turned (long axis along y): kept in the results file in the body frame, and drawn from
// there even once the mesh file is gone. A file without the surfaces (written before they were kept, made
// here by deleting them) draws spheres, with one line naming the template.
TEST(RenderSurfaces, MeshFileSurfaceFromTheResultsFileAndAnOlderFileWithout) {
  const std::filesystem::path dir = temp_dir();
  TriangleMesh potato = make_potato_mesh(PotatoShape::kRound, {0.08, 0.07, 0.06}, 6);
  const Pose placed{Vec3(0.2, -0.1, 0.05), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()))};
  for (Vec3& v : potato.vertices) v = placed.to_world(v);
  write_obj((dir / "spud.obj").string(), potato, "test potato");
  const std::string yaml = R"(materials: {builtin: paper_table4}
templates:
  spud: {material: potato, mesh: {file: spud.obj, unit: mm}, fill: {spheres: 3, cell: 0.004}}
particles:
  - {template: spud, position: [0, 0, 0]}
simulation: {dt: 5.0e-5, duration: 0.001, output_interval: 0.001, gravity: [0, 0, 0]}
)";
  const std::string path = run_inline_scene(dir, "spud", yaml);
  std::filesystem::remove(dir / "spud.obj");  // the render reads the results file only
  std::vector<std::string> lines;
  const auto sink = [&](const std::string& l) { lines.push_back(l); };
  const TemplateShape there = scene_extras(ResultsFrames(path), PotatoLook::kMesh, sink).geometry.templates[0];
  EXPECT_TRUE(lines.empty());
  ASSERT_FALSE(there.surface.triangles.empty());
  expect_spheres_inside(there.surface, there.spheres);
  EXPECT_LT(mesh_mass_properties(there.surface).centroid.norm(), 0.003);
  const Bounds b = bounding_box(there.surface);
  EXPECT_NEAR(b.hi.x() - b.lo.x(), 0.08, 1e-3);

  {
    silence_hdf5_errors();
    const H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open " + path);
    for (const char* name : {"templates/0/surface_vertices", "templates/0/surface_triangles"})
      ASSERT_GE(H5Ldelete(file.get(), name, H5P_DEFAULT), 0) << name;
  }
  const SceneExtras old = scene_extras(ResultsFrames(path), PotatoLook::kMesh, sink);
  EXPECT_TRUE(old.geometry.templates[0].surface.triangles.empty());
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_THAT(lines[0], HasSubstr("--potatoes mesh: spud drawn as spheres: the results file holds no surfaces"));
  // It still renders, as spheres.
  RenderRequest r;
  r.results = path;
  r.out_dir = (dir / "frames").string();
  r.times = {0.0};
  r.width = 64;
  r.height = 48;
  r.potatoes = "mesh";
  lines.clear();
  EXPECT_EQ(render_frames(r, sink).size(), 1u);
  ASSERT_EQ(lines.size(), 2u);  // the warning, then the frame
  EXPECT_THAT(lines[0], HasSubstr("spud drawn as spheres"));
}

}  // namespace
}  // namespace spudsim
