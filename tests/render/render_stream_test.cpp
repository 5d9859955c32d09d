// The stream display (render/frames/stream_display.h) of a tiny known run: with no gravity and no contacts a
// ball rolls along x at 1 m/s and another rests above it, so the picture must hold a line in the map's
// colour for 1 m/s along the first path and the background away from it. The window's frames, the
// --stream-zone filter, the file name, the errors, and that the results file is left as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "render/frames/camera.h"
#include "render/frames/png_reader.h"
#include "render/frames/stream_display.h"
#include "render/render_error.h"
#include "render_test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// The mover: from x = -0.1 m to +0.1 m in 0.2 s, frames every 0.02 s; the resting ball at z = 0.06 m.
const char* kRolling = R"(materials: {builtin: paper_table4}
templates:
  ball: {material: potato, spheres: [[0, 0, 0, 0.01]]}
parts:
  - {name: floor, material: steel, mesh: {rectangle: {size: [0.3, 0.1], cells: [1, 1]}}, pose: {position: [0, 0, -0.1]}}
particles:
  - {template: ball, position: [-0.1, 0, 0], velocity: [1, 0, 0]}
  - {template: ball, position: [0, 0, 0.06], velocity: [0, 0, 0]}
simulation: {dt: 1.0e-4, duration: 0.2, output_interval: 0.02, gravity: [0, 0, 0]}
)";

// Looking along +y at the x-z plane, orthographic, 0.3 m tall: 800 pixels per metre at 320 x 240, the
// origin at pixel (160, 120).
const char* kCamera = "eye=0,-1,0;target=0,0,0;ortho=0.3";

RenderRequest stream_request(const std::filesystem::path& dir) {
  RenderRequest r;
  r.results = run_inline_scene(dir, "rolling", kRolling);
  r.out_dir = (dir / "stream").string();
  r.camera = kCamera;
  r.width = 320;
  r.height = 240;
  return r;
}

std::string stream_error(const RenderRequest& r, const StreamWindow& w) {
  return render_error_of([&] { render_stream(r, w, [](const std::string&) {}); });
}

TEST(RenderStream, LineAlongThePathInItsSpeedColourAndBackgroundAway) {
  const std::filesystem::path dir = temp_dir();
  const RenderRequest r = stream_request(dir);
  const std::string results_before = file_bytes(r.results);
  std::vector<std::string> lines;
  const StreamResult out =
      render_stream(r, {0.0, 0.2, std::nullopt}, [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(out.path, (dir / "stream" / "stream_t00.000-00.200s.png").string());
  EXPECT_EQ(out.frames, 11u);
  EXPECT_EQ(out.trajectories, 2u);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_THAT(lines[0], HasSubstr("2 potatoes over 11 frames"));

  const Image image = read_png(out.path);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  const Camera camera = parse_camera(kCamera);
  const ClipRange clip;  // an orthographic projection's x and y do not depend on the clip range
  const auto green = [](const Pixel& p) { return p.g > 200 && p.r < 60 && p.b < 60; };  // 1 m/s in 0..2 m/s
  for (double x = -0.09; x <= 0.09; x += 0.02) {
    const Eigen::Vector2d at = project_to_pixel(camera, clip, 320, 240, Vec3(x, 0, 0));
    EXPECT_TRUE(any_near(image, at.x(), at.y(), 1, green)) << "no line at x = " << x;
    // 2 cm above and below the path: nothing drawn there.
    const Eigen::Vector2d above = project_to_pixel(camera, clip, 320, 240, Vec3(x, 0, 0.02));
    EXPECT_TRUE(is_white(pixel(image, int(above.x()), int(above.y())))) << "not background above x = " << x;
    const Eigen::Vector2d below = project_to_pixel(camera, clip, 320, 240, Vec3(x, 0, -0.02));
    EXPECT_TRUE(is_white(pixel(image, int(below.x()), int(below.y())))) << "not background below x = " << x;
  }
  // Past the path's ends: no line (the potatoes themselves are not drawn).
  const Eigen::Vector2d beyond = project_to_pixel(camera, clip, 320, 240, Vec3(0.13, 0, 0));
  EXPECT_FALSE(any_near(image, beyond.x(), beyond.y(), 1, green));
  EXPECT_EQ(file_bytes(r.results), results_before);  // read-only
}

TEST(RenderStream, WindowFramesAndZoneFilter) {
  const std::filesystem::path dir = temp_dir();
  const RenderRequest r = stream_request(dir);
  const ResultsFrames results(r.results);
  // [0.05, 0.1]: the frames at 0.06, 0.08 and 0.1 s (the last within the 1 % slack of whole steps).
  const std::vector<std::size_t> frames = window_frames(results.times(), results.output_interval(), {0.05, 0.1, {}});
  EXPECT_EQ(frames, (std::vector<std::size_t>{3, 4, 5}));
  // Only the mover starts in a box around (-0.1, 0, 0); its path runs on out of the box.
  const Eigen::AlignedBox3d start(Vec3(-0.12, -0.02, -0.02), Vec3(-0.08, 0.02, 0.02));
  const std::vector<Trajectory> paths =
      collect_trajectories(results, window_frames(results.times(), 0.02, {0.0, 0.2, {}}), start);
  ASSERT_EQ(paths.size(), 1u);
  ASSERT_EQ(paths[0].points.size(), 11u);
  EXPECT_NEAR(paths[0].points.back().x(), 0.1, 1e-9);
  EXPECT_NEAR(paths[0].speeds.front(), 1.0, 1e-12);
  EXPECT_EQ(stream_file_name(6.0, 8.0), "stream_t06.000-08.000s.png");
  EXPECT_THAT(stream_error(r, {0.0, 0.2, Eigen::AlignedBox3d(Vec3(1, 1, 1), Vec3(2, 2, 2))}),
              HasSubstr("--stream-zone (1, 1, 1) .. (2, 2, 2) m: no potato's centre is inside it"));
}

TEST(RenderStream, ErrorsNameTheWindowAndTheRun) {
  const std::filesystem::path dir = temp_dir();
  RenderRequest r = stream_request(dir);
  EXPECT_THAT(
      stream_error(r, {0.005, 0.015, {}}),
      HasSubstr("--stream 0.005,0.015: no saved frame in this window; the run's frames span 0 to 0.2 s, every 0.02 s"));
  EXPECT_THAT(stream_error(r, {0.1, 0.1, {}}), HasSubstr("--stream 0.1,0.1: expected T0,T1 with T1 > T0 (s)"));
  EXPECT_THAT(stream_error(r, {0.2, 0.1, {}}), HasSubstr("T1 > T0"));
  EXPECT_FALSE(std::filesystem::exists(r.out_dir));  // nothing written before the inputs are checked
  r.results = (dir / "none.h5").string();
  EXPECT_THAT(stream_error(r, {0.0, 0.1, {}}), HasSubstr(r.results + ": no such file"));
}

TEST(RenderStream, CommandLine) {
  const std::filesystem::path dir = temp_dir();
  const std::string results = run_inline_scene(dir, "rolling", kRolling);
  const std::string render = std::string(SPUDSIM_EXECUTABLE) + " render " + results + " --out " + (dir / "s").string();
  EXPECT_THAT(command_output(render + " --stream 0,0.1 --size 96x64 --stream-zone -0.2,-1,-1,-0.05,1,1 2>&1"),
              HasSubstr("stream t = 0.00 - 0.10 s: 1 potatoes over 6 frames -> " + (dir / "s").string()));
  EXPECT_EQ(read_png((dir / "s" / "stream_t00.000-00.100s.png").string()).width, 96);
  const int status = std::system((render + " --stream 0.3,0.2 > /dev/null 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
}

}  // namespace
}  // namespace spudsim
