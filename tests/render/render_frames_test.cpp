// Frames drawn off-screen (OSMesa: no display, no GPU) from a real results file: a tiny run of two free
// spheres over a floor plate, written by the real ResultsWriter. Pixels where the camera must see each
// sphere, the background in a corner, the colour map's ends, the PNG's size, byte-identical repeats, and
// the errors of `spudsim render`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "io/hdf5_handle.h"
#include "render/frames/camera.h"
#include "render/frames/frame_renderer.h"
#include "render/frames/png_reader.h"
#include "render/frames/render_job.h"
#include "render/frames/results_frames.h"
#include "render/render_error.h"
#include "render_test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// Zero gravity, no contacts: the slow ball rests at x = -0.06 m, the fast one starts at x = +0.06 m
// moving up at 2 m/s; the floor plate lies 0.1 m below, and a small pusher block moves along it.
const char* kTwoBalls = R"(materials: {builtin: paper_table4}
templates:
  ball: {material: potato, spheres: [[0, 0, 0, 0.03]]}
parts:
  - {name: floor, material: steel, mesh: {rectangle: {size: [0.3, 0.1], cells: [1, 1]}}, pose: {position: [0, 0, -0.1]}}
  - name: pusher
    material: steel
    mesh: {box: {lo: [0.10, -0.01, -0.095], hi: [0.12, 0.01, -0.085]}}
    motion: {type: linear, velocity: [0.5, 0, 0]}
particles:
  - {template: ball, position: [-0.06, 0, 0], velocity: [0, 0, 0]}
  - {template: ball, position: [0.06, 0, 0], velocity: [0, 0, 2]}
simulation: {dt: 1.0e-4, duration: 0.01, output_interval: 0.005, gravity: [0, 0, 0]}
)";

std::string two_ball_results(const std::filesystem::path& dir) { return run_inline_scene(dir, "two_balls", kTwoBalls); }

Pixel pixel(const Image& image, const Eigen::Vector2d& at) { return pixel(image, int(at.x()), int(at.y())); }

TEST(RenderPixels, SpheresWhereTheCameraSeesThemInTheirSpeedColours) {
  const std::filesystem::path dir = temp_dir();
  const ResultsFrames results(two_ball_results(dir));
  ASSERT_EQ(results.times().size(), 3u);
  EXPECT_DOUBLE_EQ(results.output_interval(), 0.005);
  ASSERT_EQ(results.geometry().templates.size(), 1u);
  EXPECT_EQ(results.geometry().templates[0].name, "ball");
  ASSERT_EQ(results.geometry().parts.size(), 2u);
  EXPECT_EQ(results.geometry().parts[0].name, "floor");
  EXPECT_FALSE(results.geometry().parts[0].moves);
  EXPECT_TRUE(results.geometry().parts[1].moves);  // the pusher: drawn darker and nearly opaque
  const FrameState frame = results.frame(0);       // t = 0: the balls at their initial places
  ASSERT_EQ(frame.position.size(), 2u);
  const int w = 320, h = 240;
  const Eigen::AlignedBox3d bounds = frame_bounds(results.geometry(), frame);
  const Camera camera = framed_camera(View::kMain, bounds, double(w) / h);
  RenderStyle style;
  style.speed_lo = 0.0;
  style.speed_hi = 2.0;
  style.overlay = false;
  const FrameRenderer renderer(w, h, results.geometry());
  const Image image = renderer.render(frame, camera, bounds, style);
  ASSERT_EQ(image.width, w);
  ASSERT_EQ(image.height, h);

  const ClipRange clip = clip_range(camera, bounds);
  const Pixel slow = pixel(image, project_to_pixel(camera, clip, w, h, frame.position[0]));
  const Pixel fast = pixel(image, project_to_pixel(camera, clip, w, h, frame.position[1]));
  // The slow ball at the blue end, lit: blue well above red and green; the fast one at the red end.
  EXPECT_GT(slow.b, 120);
  EXPECT_GT(slow.b, 2 * slow.r + 20);
  EXPECT_GT(slow.b, 2 * slow.g + 20);
  EXPECT_GT(fast.r, 120);
  EXPECT_GT(fast.r, 2 * fast.g + 20);
  EXPECT_GT(fast.r, 2 * fast.b + 20);
  // Top-left corner: nothing there but the white background.
  const Pixel corner = pixel(image, 0, 0);
  EXPECT_EQ(corner.r, 255);
  EXPECT_EQ(corner.g, 255);
  EXPECT_EQ(corner.b, 255);
  // Between the balls at their height: background too (they are apart by a diameter).
  const Pixel gap = pixel(image, project_to_pixel(camera, clip, w, h, Vec3(0, 0, 0.02)));
  EXPECT_EQ(gap.r + gap.g + gap.b, 3 * 255);
  // The floor plate below the balls, seen from a little above, is drawn: grey, see-through, over white.
  const Pixel floor = pixel(image, project_to_pixel(camera, clip, w, h, Vec3(-0.06, 0, -0.1)));
  EXPECT_LT(floor.r + floor.g + floor.b, 3 * 255 - 30);
  EXPECT_GT(floor.r + floor.g + floor.b, 3 * 150);
}

TEST(RenderJob, AnIncompleteFrameIsLeftOut) {
  const std::filesystem::path dir = temp_dir();
  const std::string path = two_ball_results(dir);
  {  // a frame group as a run killed while writing it leaves it: a time, no `step`
    silence_hdf5_errors();
    const H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open " + path);
    const H5Id frames = open_group(file.get(), "frames");
    const H5Id partial = create_group(frames.get(), "000003");
    const double time = 0.015;
    write_doubles(partial.get(), "time", &time, {}, "s");
  }
  const ResultsFrames results(path);
  ASSERT_EQ(results.times().size(), 3u);
  EXPECT_NEAR(results.times().back(), 0.01, 1e-12);
}

// Which parts move: the file's /parts/<k>/moves (the motion is not static), so one frame is enough (a
// preview's snapshot); a file without it (written before it came), whether the pose changes between the
// first and the last frame.
TEST(RenderPixels, MovingPartsFromTheFileOrFromTheirPoses) {
  const std::filesystem::path dir = temp_dir();
  const std::string path = two_ball_results(dir);
  const auto moves = [&] {
    const ResultsFrames results(path);
    return std::vector<bool>{results.geometry().parts[0].moves, results.geometry().parts[1].moves};
  };
  const auto remove = [&](const std::vector<std::string>& names) {
    silence_hdf5_errors();
    const H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open " + path);
    for (const std::string& name : names) ASSERT_GE(H5Ldelete(file.get(), name.c_str(), H5P_DEFAULT), 0) << name;
  };
  const std::string old_file = (dir / "old.h5").string();
  std::filesystem::copy_file(path, old_file);
  remove({"frames/000001", "frames/000002"});
  EXPECT_EQ(moves(), (std::vector<bool>{false, true})) << "one frame: as the file says";
  remove({"parts/0/moves", "parts/1/moves"});
  EXPECT_EQ(moves(), (std::vector<bool>{false, false})) << "one frame, nothing said: no pose changes";
  std::filesystem::rename(old_file, path);
  remove({"parts/0/moves", "parts/1/moves"});
  EXPECT_EQ(moves(), (std::vector<bool>{false, true})) << "three frames, nothing said: the pusher's pose changes";
}

TEST(RenderPixels, ColourByShapeAndByIdUseThePalette) {
  const std::filesystem::path dir = temp_dir();
  const ResultsFrames results(two_ball_results(dir));
  const FrameState frame = results.frame(0);
  RenderStyle style;
  style.colour_by = ColourBy::kShape;
  const std::vector<Rgb> shape = clump_colours(frame, style);
  ASSERT_EQ(shape.size(), 2u);
  EXPECT_DOUBLE_EQ(shape[0].r, categorical(0).r);  // one template: one colour
  EXPECT_DOUBLE_EQ(shape[1].g, categorical(0).g);
  style.colour_by = ColourBy::kId;
  const std::vector<Rgb> id = clump_colours(frame, style);
  EXPECT_DOUBLE_EQ(id[1].b, id_colour(frame.id[1]).b);
}

TEST(RenderJob, PngOfTheRequestedSizeAndIdenticalBytesTwice) {
  const std::filesystem::path dir = temp_dir();
  RenderRequest r;
  r.results = two_ball_results(dir);
  const std::string results_before = file_bytes(r.results);
  r.times = {0.0, 0.01};
  r.width = 200;
  r.height = 100;
  r.out_dir = (dir / "a").string();
  std::vector<std::string> lines;
  const auto a = render_frames(r, [&](const std::string& line) { lines.push_back(line); });
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].path, (dir / "a" / "frame_t00.000s.png").string());
  EXPECT_EQ(a[1].path, (dir / "a" / "frame_t00.010s.png").string());
  EXPECT_EQ(lines.size(), 2u);  // one line per frame; no frame was far from its time
  const Image image = read_png(a[1].path);
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 100);

  r.out_dir = (dir / "b").string();
  const auto b = render_frames(r, [](const std::string&) {});
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::string bytes = file_bytes(a[k].path);
    EXPECT_FALSE(bytes.empty());
    EXPECT_EQ(bytes, file_bytes(b[k].path)) << a[k].path;
  }
  EXPECT_EQ(file_bytes(r.results), results_before);  // read-only: the results file is untouched
}

TEST(RenderJob, ErrorsNameTheFileTheTimeAndTheFolder) {
  const std::filesystem::path dir = temp_dir();
  const auto message = [](const RenderRequest& r) {
    return render_error_of([&] { render_frames(r, [](const std::string&) {}); });
  };
  RenderRequest r;
  r.width = 64;
  r.height = 48;
  r.out_dir = (dir / "out").string();
  r.results = (dir / "none.h5").string();
  EXPECT_THAT(message(r), HasSubstr(r.results + ": no such file"));
  r.results = write_file(dir, "text.h5", "not hdf5");
  EXPECT_THAT(message(r), HasSubstr("text.h5: not an HDF5 file"));

  r.results = two_ball_results(dir);
  r.times = {5.0};
  EXPECT_THAT(message(r), HasSubstr("t = 5 s is outside the run: its frames span 0 to 0.01 s"));
  EXPECT_FALSE(std::filesystem::exists(r.out_dir));  // nothing written before the inputs are checked

  // An output folder that cannot be made: a file stands where a folder of the path should be (this
  // holds even for root, whom permission bits do not stop).
  r.times = {0.0};
  const std::string blocker = write_file(dir, "blocker", "a file");
  r.out_dir = blocker + "/frames";
  EXPECT_THAT(message(r), HasSubstr("cannot create the output folder " + r.out_dir));
  if (geteuid() != 0) {  // a read-only folder stops everyone else
    const std::filesystem::path locked = dir / "locked";
    std::filesystem::create_directories(locked);
    std::filesystem::permissions(locked, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    r.out_dir = locked.string();
    EXPECT_THAT(message(r), HasSubstr("cannot write " + (locked / "frame_t00.000s.png").string()));
    std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
  }
  r.out_dir = (dir / "out").string();
  r.colour = "mass";
  EXPECT_THAT(message(r), HasSubstr("--color mass: expected speed, shape or id"));
}

TEST(RenderCommand, PresetOutsideTheRunFailsNamingTheRange) {
  const std::filesystem::path dir = temp_dir();
  const std::string results = two_ball_results(dir);
  const std::string log = (dir / "log.txt").string();
  const std::string command = std::string(SPUDSIM_EXECUTABLE) + " render " + results + " --out " +
                              (dir / "f").string() + " --preset fig9 > " + log + " 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_THAT(file_bytes(log), HasSubstr("error: t = 1 s is outside the run: its frames span 0 to 0.01 s"));

  const std::string ok = std::string(SPUDSIM_EXECUTABLE) + " render " + results + " --out " + (dir / "g").string() +
                         " --times 0.005 --size 96x64 --color shape > " + log + " 2>&1";
  EXPECT_EQ(std::system(ok.c_str()), 0) << file_bytes(log);
  EXPECT_EQ(read_png((dir / "g" / "frame_t00.005s.png").string()).width, 96);
}

}  // namespace
}  // namespace spudsim
