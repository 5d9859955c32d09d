#pragma once
// An MP4 written by ffmpeg from frames piped to it raw (RGB, 8 bits a channel, rows top-down): H.264 by
// libx264 in yuv420p, the pixel format every player takes, which halves the chroma resolution and so
// needs an even width and height. ffmpeg writes to a temporary file beside the target, renamed over it
// only once ffmpeg has exited cleanly, so a failed or interrupted video never leaves half a file under
// the final name (as png_writer does for frames).
#include <cstddef>
#include <memory>
#include <string>

#include "render/frames/image.h"

namespace spudsim {

class ChildProcess;

class VideoEncoder {
 public:
  // Checks the size (even, positive) and the rate (> 0 frames/s), creates the file's folder if missing
  // and checks that a file can be written there, then starts `ffmpeg` (a command on PATH, or a path).
  // Throws RenderError naming the problem: the size, the path and why it cannot be written, or ffmpeg
  // missing (naming the command and the Debian package).
  VideoEncoder(const std::string& path, int width, int height, double fps, const std::string& ffmpeg = "ffmpeg");
  ~VideoEncoder();  // unfinished: ffmpeg is stopped and the temporary file removed
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame of the encoder's size. Throws RenderError (with the tail of ffmpeg's messages) when ffmpeg
  // has stopped reading.
  void add_frame(const Image& image);
  // Ends the stream, waits for ffmpeg and moves the file into place. Throws RenderError with ffmpeg's
  // exit status and the tail of its messages when it failed.
  void finish();

  std::size_t frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what);

  std::string path_, temp_;
  int width_, height_;
  std::unique_ptr<ChildProcess> ffmpeg_;
  std::size_t frames_ = 0;
  bool finished_ = false;
};

}  // namespace spudsim
