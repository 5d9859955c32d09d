// The roller chain, which the results file does not hold: rebuilt from the scene it keeps and drawn at
// each frame's time as the polygon of its link joints (a dark line, a dot at each joint). A tiny device
// run (the committed models, copied beside the scene and named relative to it; no potatoes): the joints
// one pitch apart, the first spoon on its link's chord, chain pixels along the path in a frame, a stream
// display and a preview; with a model gone since the run, no chain and one line saying why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "app/scene_preview.h"
#include "render/frames/chain_lines.h"
#include "render/frames/png_reader.h"
#include "render/frames/render_job.h"
#include "render/frames/scene_extras.h"
#include "render/frames/stream_display.h"
#include "render_test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// The default device (metering_device.h) with the committed static and spoon meshes in dir/models.
std::string device_scene(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "models");
  for (const char* f : {"seed_box", "chain_rack", "seed_separator", "carrying_box", "spoon_assembly"})
    std::filesystem::copy_file(std::string(SPUDSIM_SOURCE_DIR) + "/models/device/" + f + ".obj",
                               dir / "models" / (std::string(f) + ".obj"));
  return "materials: {builtin: paper_table4}\n"
         "templates:\n"
         "  potato: {material: potato, spheres: [[0, 0, 0, 0.03]]}\n"
         "parts:\n"
         "  - {name: seed_box, material: steel, mesh: {file: models/seed_box.obj, unit: mm}}\n"
         "  - {name: chain_rack, material: steel, mesh: {file: models/chain_rack.obj, unit: mm}}\n"
         "  - {name: seed_separator, material: steel, mesh: {file: models/seed_separator.obj, unit: mm}}\n"
         "  - {name: carrying_box, material: steel, mesh: {file: models/carrying_box.obj, unit: mm}}\n"

         "device:\n"
         "  spoons: {material: plastic, mesh: {file: models/spoon_assembly.obj, unit: mm}}\n"
         "simulation: {dt: 1.11e-4, duration: 0.2, output_interval: 0.1, seed: 3}\n";
}

// Whether `p` is the chain's colour, as 8 bits round it.
bool is_chain(const Pixel& p) {
  const auto near = [](int v, double c) { return std::abs(v - 255.0 * c) <= 1.5; };
  return near(p.r, kChainColour.r) && near(p.g, kChainColour.g) && near(p.b, kChainColour.b);
}

int chain_pixels(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += is_chain(pixel(image, x, y));
  return n;
}

TEST(RenderChain, JointPolygonDrawnAlongThePathAtTheFramesTime) {
  const std::filesystem::path dir = temp_dir();
  const std::string path = run_inline_scene(dir, "device", device_scene(dir));
  const std::string scene = (dir / "device.yaml").string();  // run_inline_scene's copy of the scene
  const ResultsFrames results(path);
  ASSERT_EQ(results.times().size(), 3u);
  std::vector<std::string> lines;
  const auto sink = [&](const std::string& l) { lines.push_back(l); };
  const SceneExtras extras = scene_extras(results, PotatoLook::kSpheres, sink);
  EXPECT_TRUE(lines.empty());
  ASSERT_TRUE(extras.device);

  // At t = 0.1 s: 72 joints, each link a chord of one pitch (to 0.1 mm: exact on a wrap and a span, a
  // little off for the link that straddles where they meet: chain_path.h), and spoon_00 (on link 0: first_link) at
  // the midpoint of that link's joints, where the file has it.
  const FrameState frame = results.frame(1);
  const std::vector<Vec3> joints = chain_joints(*extras.device, frame.time);
  ASSERT_EQ(joints.size(), 72u);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    EXPECT_NEAR((joints[(j + 1) % joints.size()] - joints[j]).norm(), 0.0254, 1e-4) << j;
    EXPECT_DOUBLE_EQ(joints[j].y(), 0.0);  // the x-z plane
  }
  const std::size_t spoon = std::size_t(extras.device->spoon_parts[0]);
  EXPECT_EQ(results.geometry().parts[spoon].name, "spoon_00");
  EXPECT_LT((0.5 * (joints[0] + joints[1]) - frame.parts[spoon].position).norm(), 1e-9);

  // The frame as `spudsim render` draws it: chain pixels at nearly every joint (a spoon in front hides
  // a few), and none in the same frame drawn without the chain.
  RenderRequest r;
  r.results = path;
  r.out_dir = (dir / "frames").string();
  r.times = {frame.time};
  r.width = 640;
  r.height = 360;
  const std::vector<RenderedFrame> written = render_frames(r, sink);
  const Image image = read_png(written.at(0).path);
  const std::vector<FrameChoice> choices = choose_frames(results.times(), results.output_interval(), r.times);
  const ChosenFrames chosen = read_chosen_frames(results, extras.geometry, choices);
  const Camera camera = request_camera(r, chosen.bounds);
  const ClipRange clip = clip_range(camera, chosen.bounds);
  int seen = 0;
  for (const Vec3& j : joints) {
    const Eigen::Vector2d at = project_to_pixel(camera, clip, r.width, r.height, j);
    seen += any_near(image, at.x(), at.y(), 1, is_chain);
  }
  EXPECT_GE(seen, 68) << "of 72 joints";
  RenderStyle style = request_style(r);
  const Image bare = FrameRenderer(r.width, r.height, extras.geometry).render(frame, camera, chosen.bounds, style);
  EXPECT_EQ(chain_pixels(bare), 0);
  EXPECT_GT(chain_pixels(image), 72 * 9);  // at least the dots

  // The stream display's device at its window's end, and the preview of the scene at t = 0.
  r.out_dir = (dir / "stream").string();
  EXPECT_GT(chain_pixels(read_png(render_stream(r, {0.0, 0.2, std::nullopt}, [](const std::string&) {}).path)), 72 * 9);
  r.out_dir = (dir / "preview").string();
  EXPECT_GT(chain_pixels(read_png(render_preview(scene, r, [](const std::string&) {}).path)), 72 * 9);
  EXPECT_EQ(lines.size(), 1u) << "only the frame's own line";
}

TEST(RenderChain, SkippedWithOneLineWhenTheSceneCannotBeRebuilt) {
  const std::filesystem::path dir = temp_dir();
  const std::string path = run_inline_scene(dir, "device", device_scene(dir));
  std::filesystem::remove(dir / "models" / "spoon_assembly.obj");
  RenderRequest r;
  r.results = path;
  r.out_dir = (dir / "frames").string();
  r.times = {0.1};
  r.width = 320;
  r.height = 180;
  std::vector<std::string> lines;
  const std::vector<RenderedFrame> written = render_frames(r, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_EQ(lines.size(), 2u);  // the warning, then the frame
  EXPECT_THAT(lines[0], HasSubstr("chain not drawn: cannot rebuild the run's scene: "));
  EXPECT_THAT(lines[0], HasSubstr("spoon_assembly.obj"));
  EXPECT_EQ(chain_pixels(read_png(written.at(0).path)), 0);
}

}  // namespace
}  // namespace spudsim
