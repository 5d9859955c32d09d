// `spudsim render --preview SCENE` (src/app/scene_preview.h): a tiny scene drawn at t = 0 with no run (its
// snapshot in a temporary folder, removed after), the particle where the camera must see it and the
// background elsewhere; the paper's baseline scene
// with its sensor zones drawn as wireframe boxes in their colours; the wireframe's edges; the errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "app/scene_preview.h"
#include "render/frames/camera.h"
#include "render/frames/png_reader.h"
#include "render/render_error.h"
#include "render_test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

const char* kOneBall = R"(materials: {builtin: paper_table4}
templates:
  ball: {material: potato, spheres: [[0, 0, 0, 0.02]]}
parts:
  - {name: floor, material: steel, mesh: {rectangle: {size: [0.3, 0.1], cells: [1, 1]}}, pose: {position: [0, 0, -0.1]}}
particles:
  - {template: ball, position: [0.05, 0, 0.03]}
simulation: {dt: 1.0e-4, duration: 1.0, output_interval: 0.1}
)";

// Looking along +y, orthographic, 0.3 m tall: 800 pixels per metre at 320 x 240.
const char* kCamera = "eye=0,-1,0;target=0,0,0;ortho=0.3";

std::string preview_error(const std::string& scene, const RenderRequest& r) {
  return render_error_of([&] { render_preview(scene, r, [](const std::string&) {}); });
}

TEST(RenderPreview, TheParticleAtItsPixelAndNothingRuns) {
  const std::filesystem::path dir = temp_dir();
  const std::string scene = write_file(dir, "one_ball.yaml", kOneBall);
  RenderRequest r;
  r.out_dir = (dir / "preview").string();
  r.camera = kCamera;
  r.width = 320;
  r.height = 240;
  const std::string path = render_preview(scene, r, [](const std::string&) {}).path;
  EXPECT_EQ(path, (dir / "preview" / "preview.png").string());
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "preview"), {}), 1);  // no results, no checkpoint
  // The t = 0 snapshot it drew from went to a temporary folder, removed since.
  const std::string snapshots = "spudsim_preview_" + std::to_string(::getpid()) + "_";
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    EXPECT_NE(e.path().filename().string().rfind(snapshots, 0), 0u) << e.path();
  const Image image = read_png(path);
  ASSERT_EQ(image.width, 320);
  const Camera camera = parse_camera(kCamera);
  const Eigen::Vector2d ball = project_to_pixel(camera, ClipRange{}, 320, 240, Vec3(0.05, 0, 0.03));
  const Pixel p = pixel(image, int(ball.x()), int(ball.y()));
  // Template 0's palette blue (78, 121, 167), lit: blue over red, far from white.
  EXPECT_GT(p.b, p.r + 30);
  EXPECT_LT(p.r + p.g + p.b, 3 * 200);
  const Eigen::Vector2d away = project_to_pixel(camera, ClipRange{}, 320, 240, Vec3(-0.05, 0, 0.03));
  EXPECT_TRUE(is_white(pixel(image, int(away.x()), int(away.y()))));
  // The command line, no results file.
  EXPECT_THAT(command_output(std::string(SPUDSIM_EXECUTABLE) + " render --preview " + scene + " --out " +
                             (dir / "cli").string() + " --size 64x48 2>&1"),
              HasSubstr("1 parts, 1 clumps, 0 zones -> " + (dir / "cli" / "preview.png").string()));
  EXPECT_EQ(read_png((dir / "cli" / "preview.png").string()).height, 48);
}

// How long a preview takes is a benchmark, not a test (README: about 0.8 s for the baseline here); a wall
// time limit failed under the sanitizers on a loaded machine.
TEST(RenderPreview, BaselineSceneWithItsSensorZones) {
  const std::filesystem::path dir = temp_dir();
  RenderRequest r;
  r.out_dir = dir.string();
  r.camera = "eye=-0.3,-3,0.6;target=-0.3,0,0.6;ortho=1.3";
  r.width = 480;
  r.height = 360;
  std::string line;
  const PreviewResult out = render_preview(std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml", r,
                                           [&](const std::string& l) { line = l; });
  EXPECT_THAT(line, HasSubstr("16 parts"));
  EXPECT_THAT(line, HasSubstr("3 zones"));
  EXPECT_EQ(out.parts, 16u);  // 4 static parts and the 12 spoons
  ASSERT_EQ(out.zones.size(), 3u);
  const Image image = read_png(out.path);
  const Camera camera = parse_camera(r.camera);
  // The bottom edge of each zone's front face, half way along, in the zone's colour (default_sensor_spec:
  // the zones lie below the t = 0 fill, so no potato hides these edges).
  for (const ZoneBox& z : out.zones) {
    const Vec3 mid(0.5 * (z.box.min().x() + z.box.max().x()), z.box.min().y(), z.box.min().z());
    const Eigen::Vector2d at = project_to_pixel(camera, ClipRange{}, r.width, r.height, mid);
    const Pixel want{int(255 * z.colour.r + 0.5), int(255 * z.colour.g + 0.5), int(255 * z.colour.b + 0.5)};
    EXPECT_TRUE(any_near(image, at.x(), at.y(), 1, [&](const Pixel& p) {
      return std::abs(p.r - want.r) + std::abs(p.g - want.g) + std::abs(p.b - want.b) < 12;
    })) << z.name;
  }
}

TEST(RenderPreview, BoxEdgesAndErrors) {
  const std::vector<Polyline> edges = box_edges(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(1, 2, 3)), Rgb{1, 0, 0});
  ASSERT_EQ(edges.size(), 6u);  // two loops of 4 edges, four uprights
  std::size_t segments = 0;
  for (const Polyline& l : edges) {
    segments += l.points.size() - 1;
    EXPECT_EQ(l.colours.size(), l.points.size());
  }
  EXPECT_EQ(segments, 12u);

  const std::filesystem::path dir = temp_dir();
  RenderRequest r;
  r.out_dir = (dir / "p").string();
  EXPECT_THAT(preview_error((dir / "none.yaml").string(), r), HasSubstr("none.yaml"));
  const std::string bad = write_file(dir, "bad.yaml", "materials: {builtin: paper_table4}\nsimulation: {dtt: 1}\n");
  EXPECT_THAT(preview_error(bad, r), HasSubstr("unknown key 'dtt'"));
  EXPECT_FALSE(std::filesystem::exists(r.out_dir));
}

}  // namespace
}  // namespace spudsim
