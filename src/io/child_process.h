#pragma once
// Child processes, started in one place (posix_spawn, no shell, so no quoting of paths): the helper
// tools of render/ (ffmpeg for videos, gnuplot for plots: found on PATH, stdin a pipe this process writes
// to or /dev/null, stdout /dev/null, stderr a temporary file so that a failure can quote the tool's own
// last lines without a second pipe to drain while writing the first) and the sweep's jobs (the spudsim
// executable by its path: stdin /dev/null, stdout and stderr the job's log, a process group of its own,
// an empty signal mask and default dispositions; polled, and stopped through its group).
#include <sys/types.h>

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace spudsim {

// A child that could not be started, or was lost. The message names the program and the reason:
// "<program> not found[: <missing_hint>]" when it does not exist (error_number() ENOENT), else
// "cannot start <program>: <reason>".
class ChildProcessError : public std::runtime_error {
 public:
  ChildProcessError(const std::string& what, int error_number)
      : std::runtime_error(what), error_number_(error_number) {}
  // The errno behind it: ENOENT when the program (or, with stdout_path, the file's folder) is missing.
  int error_number() const { return error_number_; }

 private:
  int error_number_;
};

// How a child is started. The defaults are a helper tool's: found on PATH, every stream but stderr on
// /dev/null, stderr to a temporary file.
struct ChildOptions {
  bool search_path = true;         // argv[0] looked up on PATH (posix_spawnp); false: argv[0] is the path
  bool pipe_stdin = false;         // stdin: a pipe that ChildProcess::write feeds; false: /dev/null
  std::string stdout_path;         // stdout: this file, created or truncated (mode 0644); empty: /dev/null
  bool stderr_to_stdout = false;   // stderr: where stdout goes; false: a temporary file (stderr_tail)
  bool own_process_group = false;  // the child leads a new process group (a terminal's Ctrl-C misses it)
  bool default_signals = false;    // an empty signal mask, and SIGINT, SIGTERM, SIGPIPE at their defaults
  std::string missing_hint;        // said after "<argv[0]> not found: " when the program is missing
};

// The spawn primitive. Starts argv[0] with `argv` as `options` say; `stdin_fd` and `stderr_fd`, when
// >= 0, are descriptors made the child's stdin and stderr (a pipe's read end, a temporary file), else
// stdin is /dev/null and stderr goes with stdout (options.stderr_to_stdout) or to /dev/null. The caller
// keeps its descriptors (mark them O_CLOEXEC so that only the copies reach the child). Returns the
// child's pid; throws ChildProcessError when it could not start (also a stdout_path that cannot be
// opened: the reason is the open's).
pid_t spawn_child(const std::vector<std::string>& argv, const ChildOptions& options, int stdin_fd = -1,
                  int stderr_fd = -1);

class ChildProcess {
 public:
  // Starts argv[0] with `argv` (spawn_child, with the pipe and the temporary file that `options` ask for).
  // Throws ChildProcessError.
  explicit ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options = {});
  // A child still running is sent EOF (its stdin closed) and SIGTERM (to its group when it has one),
  // then waited for.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes all `bytes` to the child's stdin. False when the child has closed it (exited), or without a
  // pipe: SIGPIPE is held off on this thread for the call, so the write fails with EPIPE instead of
  // killing the process.
  bool write(const void* bytes, std::size_t size);
  // Closes stdin and waits. Returns the exit status, or 128 + the signal that ended the child.
  int finish();
  // Does not wait: nothing while the child runs, else what finish() returns. Throws ChildProcessError
  // ("lost the child process: <reason>") when it can no longer be waited for.
  std::optional<int> poll();
  // The signal that ended the child, 0 when it exited (or has not ended yet).
  int term_signal() const { return term_signal_; }
  // Sends `signal` to the child's process group (own_process_group; the child alone if that fails) or
  // to the child. Nothing once the child has been waited for (its pid may be another's by then).
  void signal(int sig);
  pid_t pid() const { return pid_; }
  // The last `lines` lines of what the child wrote to stderr (finish() first), trimmed; empty when
  // stderr went with stdout.
  std::string stderr_tail(std::size_t lines = 8) const;

 private:
  void ended(int wait_status);

  std::string program_;
  bool own_group_ = false;
  pid_t pid_ = -1;
  int stdin_fd_ = -1;        // write end of the pipe; -1 without one, or once closed
  std::string stderr_path_;  // temporary file, removed by the destructor; empty without one
  bool reaped_ = false;      // waited for (or lost): pid_ is no longer this child's
  int status_ = -1;          // exit status or 128 + signal, once reaped
  int term_signal_ = 0;
};

}  // namespace spudsim
