#include "render/video/video_encoder.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "io/child_process.h"
#include "render/render_error.h"

namespace spudsim {

namespace fs = std::filesystem;

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps, const std::string& ffmpeg)
    : path_(path), temp_(path + ".tmp" + std::to_string(getpid())), width_(width), height_(height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < 2 || height < 2 || width % 2 != 0 || height % 2 != 0)
    throw RenderError("--size " + size + ": a video needs an even width and height (H.264 in yuv420p)");
  if (!(fps > 0.0 && std::isfinite(fps))) throw RenderError("--fps: expected frames per second > 0");
  if (fs::is_directory(path))
    throw RenderError("cannot write " + path + ": it is a folder; give the video's file name");
  const fs::path folder = fs::path(path).parent_path();
  std::error_code ec;
  if (!folder.empty()) fs::create_directories(folder, ec);
  if (ec || (!folder.empty() && !fs::is_directory(folder)))
    throw RenderError("cannot write " + path + ": cannot create its folder " + folder.string() + ": " +
                      (ec ? ec.message() : std::string("a file of that name is in the way")));
  // Try the temporary file ourselves: a clear message now instead of ffmpeg's after the first frame.
  std::FILE* probe = std::fopen(temp_.c_str(), "wb");
  if (probe == nullptr) throw RenderError("cannot write " + path + ": " + std::strerror(errno));
  std::fclose(probe);

  std::ostringstream rate;
  rate << fps;
  const std::vector<std::string> argv = {
      ffmpeg, "-hide_banner", "-loglevel", "error", "-nostats", "-y",
      // input: raw RGB frames on stdin
      "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-framerate", rate.str(), "-i", "pipe:0",
      // output: H.264 in an MP4, moov atom first so players start before the whole file is read
      "-an", "-c:v", "libx264", "-preset", "fast", "-crf", "20", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f",
      "mp4", temp_};
  ChildOptions options;
  options.pipe_stdin = true;
  options.missing_hint =
      "spudsim render --video needs this command to encode the MP4; install the Debian package ffmpeg "
      "(apt-get install ffmpeg, or ./setup.sh)";
  try {
    ffmpeg_ = std::make_unique<ChildProcess>(argv, options);
  } catch (const ChildProcessError& e) {
    std::remove(temp_.c_str());
    throw RenderError(e.what());
  } catch (...) {
    std::remove(temp_.c_str());
    throw;
  }
}

VideoEncoder::~VideoEncoder() {
  ffmpeg_.reset();  // stops ffmpeg if it is still running
  if (!finished_) std::remove(temp_.c_str());
}

void VideoEncoder::fail(const std::string& what) {
  const int status = ffmpeg_->finish();
  std::string message =
      "ffmpeg failed to write " + path_ + " (" + what + ", exit status " + std::to_string(status) + ")";
  const std::string tail = ffmpeg_->stderr_tail();
  message += tail.empty() ? std::string(", no message") : ":\n" + tail;
  finished_ = true;
  std::remove(temp_.c_str());
  throw RenderError(message);
}

void VideoEncoder::add_frame(const Image& image) {
  if (image.width != width_ || image.height != height_) throw RenderError("video frame of the wrong size");
  std::vector<std::uint8_t> rgb(std::size_t(width_) * std::size_t(height_) * 3);
  for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) std::memcpy(&rgb[3 * i], &image.rgba[4 * i], 3);
  if (!ffmpeg_->write(rgb.data(), rgb.size())) fail("it stopped reading frames after " + std::to_string(frames_));
  ++frames_;
}

void VideoEncoder::finish() {
  if (finished_) return;
  if (ffmpeg_->finish() != 0) fail(std::to_string(frames_) + " frames sent");
  finished_ = true;
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) {
    std::remove(temp_.c_str());
    throw RenderError("cannot write " + path_ + ": " + ec.message());
  }
}

}  // namespace spudsim
