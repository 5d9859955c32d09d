#pragma once
// `spudsim render --video FILE.mp4`: the run's frames (every step-th saved frame, or the requested
// times) drawn as the frames are, with one camera for all, and piped to ffmpeg (video_encoder.h).
#include <cstddef>
#include <functional>
#include <string>

#include "render/frames/render_job.h"

namespace spudsim {

struct VideoOptions {
  std::string path;  // FILE.mp4; its folder is created if missing
  // Frames per second of the video; 0: real time times `speed`, speed / the chosen frames' spacing (a run
  // written every 0.1 s plays at 10 frames/s, not 2.5 times too fast at a fixed 25).
  double fps = 0.0;
  double speed = 1.0;             // simulated seconds per second of video, when fps is 0
  int step = 1;                   // every step-th saved frame (>= 1); not used when times are requested
  std::string ffmpeg = "ffmpeg";  // the encoder command (on PATH, or a path)
};

struct VideoResult {
  std::string path;
  std::size_t frames = 0;
  double fps = 0.0;             // frames per second written
  double speed = 0.0;           // simulated seconds per second of video, at that rate
  double seconds = 0.0;         // wall time, all of it
  double render_seconds = 0.0;  // of which drawing the frames (the rest: reading, and waiting on ffmpeg)
};

// Progress after each frame: frames done, of total, the simulated time (s) of the frame just sent and
// of the video's last frame.
using VideoProgress = std::function<void(std::size_t done, std::size_t total, double time, double end_time)>;

// Renders request.results's frames (request.times, or every video.step-th frame; request.out_dir is not
// used), with the chain and request.potatoes as render_frames draws them, into video.path; scene_extras'
// warnings go to `on_message` (none when it is empty). Throws RenderError for bad input before ffmpeg
// starts, and for ffmpeg's failures (its exit status and last messages). The results file is only read.
VideoResult render_video(const RenderRequest& request, const VideoOptions& video, const VideoProgress& on_progress,
                         const MessageSink& on_message = {});

}  // namespace spudsim
