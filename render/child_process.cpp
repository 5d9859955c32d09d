#include "render/child_process.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/render_error.h"

extern char** environ;

namespace spudsim {

namespace {

// posix_spawn file actions, freed on every path out.
struct SpawnActions {
  posix_spawn_file_actions_t actions;
  SpawnActions() { posix_spawn_file_actions_init(&actions); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions); }
};

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, bool pipe_stdin, const std::string& missing_hint)
    : program_(argv.at(0)) {
  std::string temp = (std::filesystem::temp_directory_path() / "spudsim_stderr_XXXXXX").string();
  const int err_fd = mkostemp(temp.data(), O_CLOEXEC);
  if (err_fd < 0) throw RenderError("cannot start " + program_ + ": no temporary file for its messages: " + std::strerror(errno));
  stderr_path_ = temp;
  int fds[2] = {-1, -1};
  if (pipe_stdin && pipe2(fds, O_CLOEXEC) != 0) {
    ::close(err_fd);
    throw RenderError("cannot start " + program_ + ": pipe: " + std::strerror(errno));
  }
  SpawnActions a;
  // O_CLOEXEC keeps the originals (and the pipe's write end) out of the child; dup2 clears it on 0 and 2.
  if (pipe_stdin) {
    posix_spawn_file_actions_adddup2(&a.actions, fds[0], 0);
  } else {
    posix_spawn_file_actions_addopen(&a.actions, 0, "/dev/null", O_RDONLY, 0);
  }
  posix_spawn_file_actions_addopen(&a.actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&a.actions, err_fd, 2);
  std::vector<char*> args;
  for (const std::string& s : argv) args.push_back(const_cast<char*>(s.c_str()));
  args.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, program_.c_str(), &a.actions, nullptr, args.data(), environ);
  ::close(err_fd);
  if (pipe_stdin) ::close(fds[0]);
  if (rc != 0) {
    if (pipe_stdin) ::close(fds[1]);
    pid_ = -1;
    std::remove(stderr_path_.c_str());
    if (rc == ENOENT) throw RenderError(program_ + " not found: " + missing_hint);
    throw RenderError("cannot start " + program_ + ": " + std::strerror(rc));
  }
  stdin_fd_ = pipe_stdin ? fds[1] : -1;
}

ChildProcess::~ChildProcess() {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  if (pid_ > 0 && status_ < 0) {
    kill(pid_, SIGTERM);
    wait_for(pid_);
  }
  if (!stderr_path_.empty()) std::remove(stderr_path_.c_str());
}

bool ChildProcess::write(const void* bytes, std::size_t size) {
  if (stdin_fd_ < 0) return false;
  sigset_t pipe_signal, old;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &old);
  const char* p = static_cast<const char*>(bytes);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(stdin_fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    p += n;
    size -= std::size_t(n);
  }
  if (!ok && errno == EPIPE) {   // take back the SIGPIPE now pending on this thread before unblocking
    const timespec now{0, 0};
    sigtimedwait(&pipe_signal, nullptr, &now);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

int ChildProcess::finish() {
  if (stdin_fd_ >= 0) {
    ::close(stdin_fd_);
    stdin_fd_ = -1;
  }
  if (status_ < 0 && pid_ > 0) status_ = wait_for(pid_);
  return status_;
}

std::string ChildProcess::stderr_tail(std::size_t lines) const {
  std::ifstream in(stderr_path_);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) all.push_back(line);
  std::ostringstream out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i)
    out << (out.tellp() > 0 ? "\n" : "") << all[i];
  return out.str();
}

}  // namespace spudsim
