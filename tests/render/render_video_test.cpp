// `spudsim render --video` (render/video/video_job.h, video_encoder.h): a tiny run's frames piped to the real
// ffmpeg, then counted by ffprobe (frames decoded, width and height); --step; and the errors: an
// unwritable path, an odd size, ffmpeg missing, and ffmpeg failing (its own message quoted). These
// need ffmpeg and ffprobe (setup.sh installs the Debian package ffmpeg), so they fail without them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "render/render_error.h"
#include "render/video/video_job.h"
#include "render_test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// Five frames, at 0, 5, 10, 15 and 20 ms: a ball moving along x over a floor plate.
const char* kFiveFrames = R"(materials: {builtin: paper_table4}
templates:
  ball: {material: potato, spheres: [[0, 0, 0, 0.02]]}
parts:
  - {name: floor, material: steel, mesh: {rectangle: {size: [0.3, 0.1], cells: [1, 1]}}, pose: {position: [0, 0, -0.05]}}
particles:
  - {template: ball, position: [-0.05, 0, 0], velocity: [2, 0, 0]}
simulation: {dt: 1.0e-4, duration: 0.02, output_interval: 0.005, gravity: [0, 0, 0]}
)";

RenderRequest small_request(const std::filesystem::path& dir) {
  RenderRequest r;
  r.results = run_inline_scene(dir, "five", kFiveFrames);
  r.width = 96;
  r.height = 64;
  return r;
}

// "frames,width,height" of the first video stream, as ffprobe decodes it.
std::string probe(const std::string& video) {
  std::string out = command_output(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height -of "
      "csv=p=0 '" +
      video + "' 2>&1");
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;  // ffprobe prints width,height,nb_read_frames in its own field order
}

std::string video_error(const RenderRequest& r, const VideoOptions& v) {
  return render_error_of([&] { render_video(r, v, nullptr); });
}

TEST(RenderVideo, EveryFrameAtTenFramesPerSecondOfTheRequestedSize) {
  const std::filesystem::path dir = temp_dir();
  const RenderRequest r = small_request(dir);
  const std::string results_before = file_bytes(r.results);
  VideoOptions v;
  v.path = (dir / "videos" / "five.mp4").string();  // its folder is created
  v.fps = 10;
  std::size_t calls = 0;
  double end = 0.0;
  const VideoResult out = render_video(r, v, [&](std::size_t done, std::size_t total, double, double end_time) {
    EXPECT_EQ(done, ++calls);
    EXPECT_EQ(total, 5u);
    end = end_time;
  });
  EXPECT_EQ(out.frames, 5u);
  EXPECT_EQ(calls, 5u);
  EXPECT_NEAR(end, 0.02, 1e-9);
  EXPECT_EQ(probe(v.path), "96,64,5");
  // 5 frames at 10 frames/s: half a second.
  const std::string duration =
      command_output("ffprobe -v error -show_entries format=duration -of csv=p=0 '" + v.path + "'");
  EXPECT_NEAR(std::atof(duration.c_str()), 0.5, 0.01) << duration;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "videos"))
    EXPECT_EQ(entry.path().filename(), "five.mp4");  // no temporary file left beside it
  EXPECT_EQ(file_bytes(r.results), results_before);
}

TEST(RenderVideo, StepAndTimesChooseTheFrames) {
  const std::filesystem::path dir = temp_dir();
  RenderRequest r = small_request(dir);
  VideoOptions v;
  v.path = (dir / "step.mp4").string();
  v.step = 2;  // frames 0, 2, 4
  EXPECT_EQ(render_video(r, v, nullptr).frames, 3u);
  EXPECT_EQ(probe(v.path), "96,64,3");
  r.times = {0.0, 0.01};
  v.path = (dir / "times.mp4").string();
  EXPECT_EQ(render_video(r, v, nullptr).frames, 2u);
  EXPECT_EQ(probe(v.path), "96,64,2");
  // The command line: the frames on stdout's last line, the progress on stderr.
  const std::string cli = (dir / "cli.mp4").string();
  EXPECT_THAT(command_output(std::string(SPUDSIM_EXECUTABLE) + " render " + r.results + " --video " + cli +
                             " --fps 10 --step 2 --size 64x48 2>/dev/null"),
              HasSubstr("3 frames at 10 frames/s (0.1 x real time) -> " + cli));
  EXPECT_EQ(probe(cli), "64,48,3");
}

TEST(RenderVideo, TheDefaultRatePlaysInRealTimeAndSpeedScalesIt) {
  const std::filesystem::path dir = temp_dir();
  const RenderRequest r = small_request(dir);  // frames 0.005 s apart
  VideoOptions v;
  v.path = (dir / "real_time.mp4").string();
  VideoResult out = render_video(r, v, nullptr);
  EXPECT_DOUBLE_EQ(out.fps, 200.0);  // 1 / 0.005 s
  EXPECT_DOUBLE_EQ(out.speed, 1.0);
  EXPECT_EQ(command_output("ffprobe -v error -select_streams v:0 -show_entries stream=r_frame_rate -of csv=p=0 '" +
                           v.path + "'"),
            "200/1\n");
  v.path = (dir / "slow.mp4").string();
  v.speed = 0.25;  // slow motion
  out = render_video(r, v, nullptr);
  EXPECT_DOUBLE_EQ(out.fps, 50.0);
  EXPECT_DOUBLE_EQ(out.speed, 0.25);
  v.speed = 0.0;
  EXPECT_THROW(render_video(r, v, nullptr), RenderError);
}

TEST(RenderVideo, ErrorsNameThePathTheSizeAndTheEncoder) {
  const std::filesystem::path dir = temp_dir();
  RenderRequest r = small_request(dir);
  VideoOptions v;
  // A file stands where the video's folder should be (holds even for root).
  const std::string blocker = write_file(dir, "blocker", "a file");
  v.path = blocker + "/out.mp4";
  EXPECT_THAT(video_error(r, v), HasSubstr("cannot write " + v.path + ": cannot create its folder " + blocker));

  v.path = dir.string();
  EXPECT_THAT(video_error(r, v), HasSubstr("cannot write " + v.path + ": it is a folder"));

  v.path = (dir / "v.mp4").string();
  r.width = 95;
  EXPECT_THAT(video_error(r, v), HasSubstr("--size 95x64: a video needs an even width and height"));
  r.width = 96;
  v.step = 0;
  EXPECT_THAT(video_error(r, v), HasSubstr("--step 0: expected a whole number >= 1"));
  v.step = 1;

  v.ffmpeg = "spudsim-no-such-ffmpeg";
  EXPECT_THAT(video_error(r, v), HasSubstr("spudsim-no-such-ffmpeg not found: spudsim render --video needs this "
                                           "command to encode the MP4; install the Debian package ffmpeg"));
  // An encoder that fails at once with a message of its own.
  const std::string fake = write_file(dir, "fake_ffmpeg", "#!/bin/sh\necho 'fake encoder: no codec' >&2\nexit 3\n");
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  v.ffmpeg = fake;
  const std::string failed = video_error(r, v);
  EXPECT_THAT(failed, HasSubstr("ffmpeg failed to write " + v.path));
  EXPECT_THAT(failed, HasSubstr("exit status 3"));
  EXPECT_THAT(failed, HasSubstr("fake encoder: no codec"));
  EXPECT_FALSE(std::filesystem::exists(v.path));
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
        << entry.path();  // temporary file removed
}

}  // namespace
}  // namespace spudsim
