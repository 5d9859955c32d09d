#include "io/mesh_reader_process.h"

#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdint>
#include <cstring>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "io/mesh_loader.h"

namespace spudsim {

namespace {

constexpr std::uint64_t kMaxPathBytes = 1 << 16;

// Writes all of data; false when the other end is gone (no SIGPIPE: MSG_NOSIGNAL).
bool send_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= std::size_t(n);
  }
  return true;
}

using Clock = std::chrono::steady_clock;

// Reads exactly `size` bytes, waiting at most until `deadline` when there is one. false: the stream
// ended, failed, or the time ran out (then `timed_out` is set).
bool receive_all(int fd, void* data, std::size_t size, std::optional<Clock::time_point> deadline = std::nullopt,
                 bool* timed_out = nullptr) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    if (deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      pollfd ready{fd, POLLIN, 0};
      const int r = left > 0 ? ::poll(&ready, 1, int(std::min<long long>(left, INT_MAX))) : 0;
      if (r < 0 && errno == EINTR) continue;
      if (r == 0) {
        if (timed_out) *timed_out = true;
        return false;
      }
      if (r < 0) return false;
    }
    const ssize_t n = ::recv(fd, p, size, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= std::size_t(n);
  }
  return true;
}

// One reply: 'M', vertex count, vertices, triangle count, triangles; or 'E' and the reader's message.
std::string reply_for(const std::string& path, double metres_per_unit, MeshFileReader read) {
  try {
    const TriangleMesh mesh = read(path, metres_per_unit);
    const std::uint64_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
    std::string out = "M";
    out.append(reinterpret_cast<const char*>(&nv), sizeof nv);
    out.append(reinterpret_cast<const char*>(mesh.vertices.data()), nv * sizeof(Vec3));
    out.append(reinterpret_cast<const char*>(&nt), sizeof nt);
    out.append(reinterpret_cast<const char*>(mesh.triangles.data()), nt * sizeof(mesh.triangles[0]));
    return out;
  } catch (const std::exception& e) {
    return std::string("E") + e.what();
  }
}

// The child: a request is (path length, path, metres per unit, reader, deadline), a reply (length,
// reply_for). The reader travels as a function pointer, valid in the child since it is a fork of the
// parent's image. The child ends when the parent closes its end.
[[noreturn]] void serve(int fd) {
  // A crash in the reader should end the child at once, as the parent's message says: not run the
  // handlers inherited from the parent (a sanitizer's report, a fuzzer's artifact writer), which can take
  // seconds.
  for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::signal(sig, SIG_DFL);
  // Nor run the parent's stop handlers (a fuzzer's writes a crash file for the empty input): a terminal's
  // Ctrl-C, which reaches the whole group, is the parent's to act on (the child ends with it, and a read
  // under way is not blamed on the file); a SIGTERM sent to the child ends it (the next read replaces it).
  ::signal(SIGINT, SIG_IGN);
  ::signal(SIGTERM, SIG_DFL);
  // Nor outlive its parent. Idle, it ends when the socket closes, which the parent's end does; busy, its
  // alarm ends it a little after the parent's deadline (a reader stuck in a loop would otherwise spin on
  // after the parent has given up or died). Not PR_SET_PDEATHSIG: that follows the thread that forked, and
  // a scene loaded on a thread that then ends would take the child with it.
  ::signal(SIGALRM, SIG_DFL);
  for (;;) {
    std::uint64_t length = 0;
    if (!receive_all(fd, &length, sizeof length) || length > kMaxPathBytes) ::_exit(0);
    std::string path(std::size_t(length), '\0');
    double metres_per_unit = 0.0;
    MeshFileReader read = nullptr;
    int deadline_seconds = 0;
    if (!receive_all(fd, path.data(), path.size()) || !receive_all(fd, &metres_per_unit, sizeof metres_per_unit) ||
        !receive_all(fd, &read, sizeof read) || !receive_all(fd, &deadline_seconds, sizeof deadline_seconds) ||
        read == nullptr || deadline_seconds <= 0)
      ::_exit(0);
    ::alarm(unsigned(deadline_seconds) + 5);
    const std::string reply = reply_for(path, metres_per_unit, read);
    ::alarm(0);
    const std::uint64_t size = reply.size();
    if (!send_all(fd, &size, sizeof size) || !send_all(fd, reply.data(), reply.size())) ::_exit(1);
  }
}

struct Child {
  pid_t pid = -1;
  int fd = -1;       // the parent's end of the socket pair
  pid_t owner = -1;  // the process that forked it
};

std::mutex g_mutex;  // one read at a time, and guards g_child
Child g_child;

// Ends the child: killed first unless it has already ended; returns its wait status.
int stop_child(bool kill) {
  int status = 0;
  if (g_child.fd >= 0) ::close(g_child.fd);
  if (g_child.pid > 0) {
    if (kill) ::kill(g_child.pid, SIGKILL);
    while (::waitpid(g_child.pid, &status, 0) < 0 && errno == EINTR) {}
  }
  g_child = Child{};
  return status;
}

void start_child(const std::string& path) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw MeshError("mesh file " + path + ": cannot create a socket to read it");
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw MeshError("mesh file " + path + ": cannot fork to read it");
  }
  if (pid == 0) {
    ::close(fds[0]);
    serve(fds[1]);
  }
  ::close(fds[1]);
  g_child.pid = pid;
  g_child.fd = fds[0];
  g_child.owner = parent;
}

TriangleMesh parse_reply(const std::string& path, const std::string& bytes) {
  if (!bytes.empty() && bytes[0] == 'E') throw MeshError(bytes.substr(1));
  if (bytes.empty() || bytes[0] != 'M') throw MeshError("mesh file " + path + ": reading it failed");
  TriangleMesh mesh;
  std::size_t at = 1;
  const auto take = [&](void* out, std::size_t n) {
    if (bytes.size() < at + n) throw MeshError("mesh file " + path + ": reading it ended early");
    if (n > 0) std::memcpy(out, bytes.data() + at, n);
    at += n;
  };
  std::uint64_t nv = 0, nt = 0;
  take(&nv, sizeof nv);
  if (nv > bytes.size() / sizeof(Vec3)) throw MeshError("mesh file " + path + ": reading it ended early");
  mesh.vertices.resize(std::size_t(nv));
  take(mesh.vertices.data(), std::size_t(nv) * sizeof(Vec3));
  take(&nt, sizeof nt);
  if (nt > bytes.size() / sizeof(mesh.triangles[0])) throw MeshError("mesh file " + path + ": reading it ended early");
  mesh.triangles.resize(std::size_t(nt));
  take(mesh.triangles.data(), std::size_t(nt) * sizeof(mesh.triangles[0]));
  return mesh;
}

}  // namespace

TriangleMesh read_in_child(const std::string& path, double metres_per_unit, MeshFileReader read, int deadline_seconds) {
  if (read == nullptr || deadline_seconds <= 0) throw std::invalid_argument("read_in_child: no reader or deadline");
  if (path.size() > kMaxPathBytes) throw MeshError("mesh file " + path.substr(0, 200) + "...: the path is too long");
  const std::lock_guard<std::mutex> lock(g_mutex);
  // A process forked from the one that started the child shares its socket but not its child: it starts
  // its own (closing only its copy of the socket).
  if (g_child.pid > 0 && g_child.owner != ::getpid()) {
    ::close(g_child.fd);
    g_child = Child{};
  }
  // A child that has ended since the last read (killed from outside) is reaped and replaced before the
  // file is handed over.
  int status = 0;
  if (g_child.pid > 0 && ::waitpid(g_child.pid, &status, WNOHANG) == g_child.pid) {
    g_child.pid = -1;
    stop_child(false);
  }
  const std::uint64_t length = path.size();
  bool sent = false;
  for (int attempt = 0; attempt < 2 && !sent; ++attempt) {  // a child that has ended is replaced once
    if (g_child.pid < 0) start_child(path);
    sent = send_all(g_child.fd, &length, sizeof length) && send_all(g_child.fd, path.data(), path.size()) &&
           send_all(g_child.fd, &metres_per_unit, sizeof metres_per_unit) && send_all(g_child.fd, &read, sizeof read) &&
           send_all(g_child.fd, &deadline_seconds, sizeof deadline_seconds);
    if (!sent) stop_child(true);
  }
  if (!sent) throw MeshError("mesh file " + path + ": cannot hand it to the reading process");

  const Clock::time_point deadline = Clock::now() + std::chrono::seconds(deadline_seconds);
  bool timed_out = false;
  std::uint64_t size = 0;
  std::string bytes;
  bool whole = receive_all(g_child.fd, &size, sizeof size, deadline, &timed_out);
  if (whole) {
    bytes.resize(std::size_t(size));
    whole = receive_all(g_child.fd, bytes.data(), bytes.size(), deadline, &timed_out);
  }
  if (!whole) {
    const int status = stop_child(timed_out);
    if (timed_out)
      throw MeshError("mesh file " + path + ": assimp did not finish reading it in " +
                      std::to_string(deadline_seconds) + " s");
    if (WIFSIGNALED(status))
      throw MeshError("mesh file " + path + ": assimp crashed reading it (signal " + std::to_string(WTERMSIG(status)) +
                      "): the file is corrupt or in a form assimp cannot read");
    throw MeshError("mesh file " + path + ": reading it failed");
  }
  return parse_reply(path, bytes);
}

pid_t mesh_reader_pid() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  return g_child.pid;
}

}  // namespace spudsim
