// The roller chain of a metering run, drawn from the joints its results file keeps for each frame
// (/frames/NNNNNN/chain_joints) as the polygon of its link joints (a dark line, a dot at each joint). A tiny
// device run (the committed models, copied beside the scene and named relative to it; no potatoes): the
// file's joints the device's at the frame's time, one pitch apart, the first spoon on its link's chord,
// chain pixels along the path in a frame, a stream display and a preview; a file without the joints
// (written before they were kept), no chain and one line saying why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "app/scene_preview.h"
#include "device/chain_joints.h"
#include "io/hdf5_handle.h"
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
  EXPECT_TRUE(results.metering());
  EXPECT_TRUE(results.has_chain_joints());
  std::vector<std::string> lines;
  const auto sink = [&](const std::string& l) { lines.push_back(l); };
  const SceneExtras extras = scene_extras(results, PotatoLook::kSpheres, sink);
  EXPECT_TRUE(lines.empty());

  // At t = 0.1 s: the file's 72 joints are the device's at the frame's time, bit for bit, and the chain
  // drawn goes through them and closes; each link a chord of one pitch (to 0.1 mm: exact on a wrap and a
  // span, a little off for the link that straddles where they meet: chain_path.h), and spoon_00 (on link
  // 0: first_link) at the midpoint of that link's joints, where the file has it.
  const FrameState frame = results.frame(1);
  const Scene run = load_scene(scene);
  ASSERT_TRUE(run.device);
  const std::vector<Vec3> device_joints = chain_joints(*run.device, frame.time);
  const std::vector<Vec3>& joints = frame.chain_joints;
  ASSERT_EQ(joints.size(), 72u);
  ASSERT_EQ(device_joints.size(), 72u);
  RenderStyle style = request_style(RenderRequest{});
  const std::vector<Polyline> chain = extras.chain_at(frame, style.draw);
  ASSERT_EQ(chain.size(), 1u);
  ASSERT_EQ(chain[0].points.size(), 73u);  // closed
  for (std::size_t j = 0; j < joints.size(); ++j) {
    EXPECT_EQ(joints[j], device_joints[j]) << j;
    EXPECT_EQ(chain[0].points[j], device_joints[j]) << j;
    EXPECT_NEAR((joints[(j + 1) % joints.size()] - joints[j]).norm(), 0.0254, 1e-4) << j;
    EXPECT_DOUBLE_EQ(joints[j].y(), 0.0);  // the x-z plane
  }
  EXPECT_EQ(chain[0].points.back(), device_joints.front());
  EXPECT_EQ(chain[0].dot_size, 2.0 * style.draw.line_width + 1.0);
  const std::size_t spoon = std::size_t(run.device->spoon_parts[0]);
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
  style = request_style(r);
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

// A file written before the joints were kept: drawn without the chain, with one line saying why, however
// the scene's files stand now (the render never reads them).
TEST(RenderChain, SkippedWithOneLineForAFileWithoutJoints) {
  const std::filesystem::path dir = temp_dir();
  const std::string path = run_inline_scene(dir, "device", device_scene(dir));
  std::filesystem::remove(dir / "models" / "spoon_assembly.obj");
  {
    silence_hdf5_errors();
    const H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open " + path);
    ASSERT_GE(H5Ldelete(file.get(), "sensor_zones", H5P_DEFAULT), 0);
    for (const char* frame : {"000000", "000001", "000002"})
      ASSERT_GE(H5Ldelete(file.get(), ("frames/" + std::string(frame) + "/chain_joints").c_str(), H5P_DEFAULT), 0);
  }
  const ResultsFrames results(path);
  EXPECT_TRUE(results.metering()) << "its /device group says so";
  EXPECT_FALSE(results.has_chain_joints());
  EXPECT_TRUE(results.frame(1).chain_joints.empty());
  RenderRequest r;
  r.results = path;
  r.out_dir = (dir / "frames").string();
  r.times = {0.1};
  r.width = 320;
  r.height = 180;
  std::vector<std::string> lines;
  const std::vector<RenderedFrame> written = render_frames(r, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_EQ(lines.size(), 2u);  // the warning, then the frame
  EXPECT_THAT(lines[0], HasSubstr("chain not drawn: " + path + " holds no chain joints"));
  EXPECT_EQ(chain_pixels(read_png(written.at(0).path)), 0);
}

}  // namespace
}  // namespace spudsim
