#include "io/child_process.h"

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

extern char** environ;

namespace spudsim {

namespace {

// posix_spawn file actions and attributes, freed on every path out.
struct SpawnActions {
  posix_spawn_file_actions_t actions;
  SpawnActions() { posix_spawn_file_actions_init(&actions); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions); }
};

struct SpawnAttributes {
  posix_spawnattr_t attr;
  SpawnAttributes() { posix_spawnattr_init(&attr); }
  ~SpawnAttributes() { posix_spawnattr_destroy(&attr); }
};

}  // namespace

pid_t spawn_child(const std::vector<std::string>& argv, const ChildOptions& options, int stdin_fd, int stderr_fd) {
  const std::string& program = argv.at(0);
  SpawnActions a;
  // dup2 clears O_CLOEXEC on the copy only: the caller's originals stay out of the child.
  if (stdin_fd >= 0) {
    posix_spawn_file_actions_adddup2(&a.actions, stdin_fd, STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&a.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  if (options.stdout_path.empty()) {
    posix_spawn_file_actions_addopen(&a.actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  } else {
    posix_spawn_file_actions_addopen(&a.actions, STDOUT_FILENO, options.stdout_path.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (stderr_fd >= 0) {
    posix_spawn_file_actions_adddup2(&a.actions, stderr_fd, STDERR_FILENO);
  } else if (options.stderr_to_stdout) {
    posix_spawn_file_actions_adddup2(&a.actions, STDOUT_FILENO, STDERR_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&a.actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }

  SpawnAttributes at;
  short flags = 0;
  if (options.own_process_group) {
    posix_spawnattr_setpgroup(&at.attr, 0);
    flags |= POSIX_SPAWN_SETPGROUP;
  }
  if (options.default_signals) {
    sigset_t none, defaults;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&at.attr, &none);
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    sigaddset(&defaults, SIGPIPE);
    posix_spawnattr_setsigdefault(&at.attr, &defaults);
    flags |= POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF;
  }
  posix_spawnattr_setflags(&at.attr, flags);

  std::vector<char*> args;
  for (const std::string& s : argv) args.push_back(const_cast<char*>(s.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = options.search_path ? posix_spawnp(&pid, program.c_str(), &a.actions, &at.attr, args.data(), environ)
                                     : posix_spawn(&pid, program.c_str(), &a.actions, &at.attr, args.data(), environ);
  if (rc == ENOENT)
    throw ChildProcessError(program + " not found" + (options.missing_hint.empty() ? "" : ": " + options.missing_hint),
                            rc);
  if (rc != 0) throw ChildProcessError("cannot start " + program + ": " + std::strerror(rc), rc);
  return pid;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options)
    : program_(argv.at(0)), own_group_(options.own_process_group) {
  int err_fd = -1;
  if (!options.stderr_to_stdout) {
    std::string temp = (std::filesystem::temp_directory_path() / "spudsim_stderr_XXXXXX").string();
    err_fd = mkostemp(temp.data(), O_CLOEXEC);
    if (err_fd < 0) {
      const int e = errno;
      throw ChildProcessError("cannot start " + program_ + ": no temporary file for its messages: " + std::strerror(e),
                              e);
    }
    stderr_path_ = temp;
  }
  int fds[2] = {-1, -1};
  if (options.pipe_stdin && pipe2(fds, O_CLOEXEC) != 0) {
    const int e = errno;
    if (err_fd >= 0) ::close(err_fd);
    if (!stderr_path_.empty()) std::remove(stderr_path_.c_str());
    throw ChildProcessError("cannot start " + program_ + ": pipe: " + std::strerror(e), e);
  }
  try {
    pid_ = spawn_child(argv, options, fds[0], err_fd);
  } catch (...) {
    if (err_fd >= 0) ::close(err_fd);
    if (fds[0] >= 0) ::close(fds[0]);
    if (fds[1] >= 0) ::close(fds[1]);
    if (!stderr_path_.empty()) std::remove(stderr_path_.c_str());
    throw;
  }
  if (err_fd >= 0) ::close(err_fd);
  if (fds[0] >= 0) ::close(fds[0]);
  stdin_fd_ = fds[1];
}

ChildProcess::~ChildProcess() {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  if (pid_ > 0 && !reaped_) {
    signal(SIGTERM);
    finish();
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
  if (!ok && errno == EPIPE) {  // take back the SIGPIPE now pending on this thread before unblocking
    const timespec now{0, 0};
    sigtimedwait(&pipe_signal, nullptr, &now);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

void ChildProcess::ended(int wait_status) {
  reaped_ = true;
  if (WIFEXITED(wait_status)) {
    status_ = WEXITSTATUS(wait_status);
  } else {
    term_signal_ = WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0;
    status_ = 128 + term_signal_;
  }
}

int ChildProcess::finish() {
  if (stdin_fd_ >= 0) {
    ::close(stdin_fd_);
    stdin_fd_ = -1;
  }
  if (reaped_ || pid_ <= 0) return status_;
  int wait_status = 0;
  while (waitpid(pid_, &wait_status, 0) < 0) {
    if (errno != EINTR) {
      reaped_ = true;  // lost: nothing left to wait for
      return status_;
    }
  }
  ended(wait_status);
  return status_;
}

std::optional<int> ChildProcess::poll() {
  if (reaped_ || pid_ <= 0) return status_;
  int wait_status = 0;
  const pid_t r = waitpid(pid_, &wait_status, WNOHANG);
  if (r == 0 || (r < 0 && errno == EINTR)) return std::nullopt;
  if (r < 0) {
    const int e = errno;
    reaped_ = true;
    throw ChildProcessError(std::string("lost the child process: ") + std::strerror(e), e);
  }
  ended(wait_status);
  return status_;
}

void ChildProcess::signal(int sig) {
  if (pid_ <= 0 || reaped_) return;
  if (own_group_ && kill(-pid_, sig) == 0) return;
  kill(pid_, sig);  // the child alone
}

std::string ChildProcess::stderr_tail(std::size_t lines) const {
  if (stderr_path_.empty()) return "";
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
