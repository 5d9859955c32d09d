#pragma once
// A helper program run as a child process (ffmpeg for videos, gnuplot for plots), started with
// posix_spawnp (found on PATH, no shell, so no quoting of paths). Its stdin is a pipe this process
// writes to, or /dev/null; its stdout goes to /dev/null; its stderr to a temporary file, so that a
// failure can quote the tool's own last lines without a second pipe to drain while writing the first.
#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace spudsim {

class ChildProcess {
 public:
  // Starts argv[0] with `argv`. Throws RenderError: "<argv[0]> not found: <missing_hint>" when it is
  // not on PATH, or naming the reason it could not start.
  ChildProcess(const std::vector<std::string>& argv, bool pipe_stdin, const std::string& missing_hint);
  // A child still running is sent EOF (its stdin closed) and SIGTERM, then waited for.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes all `bytes` to the child's stdin. False when the child has closed it (exited): SIGPIPE is
  // held off on this thread for the call, so the write fails with EPIPE instead of killing the process.
  bool write(const void* bytes, std::size_t size);
  // Closes stdin and waits. Returns the exit status, or 128 + the signal that ended the child.
  int finish();
  // The last `lines` lines of what the child wrote to stderr (finish() first), trimmed.
  std::string stderr_tail(std::size_t lines = 8) const;

 private:
  std::string program_;
  pid_t pid_ = -1;
  int stdin_fd_ = -1;        // write end of the pipe; -1 without one, or once closed
  std::string stderr_path_;  // temporary file, removed by the destructor
  int status_ = -1;          // set by finish()
};

}  // namespace spudsim
