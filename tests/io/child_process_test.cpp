// The one place children are started (io/child_process.h): found on PATH or by path, exit statuses
// (128 + the signal for a killed child), a missing program named, stdin piped, stderr's tail, output to
// a file with stderr joined, a process group of its own, the signal mask, and poll().
#include "io/child_process.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <optional>
#include <string>
#include <thread>

#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// poll() until the child ends (at most ~10 s).
std::optional<int> poll_until_ended(ChildProcess& child) {
  for (int i = 0; i < 1000; ++i) {
    if (const std::optional<int> status = child.poll()) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

TEST(ChildProcess, AProgramIsFoundAndRunAndItsExitStatusReturned) {
  ChildOptions by_path;
  by_path.search_path = false;
  ChildProcess t({"/bin/true"}, by_path);
  EXPECT_GT(t.pid(), 0);
  EXPECT_EQ(t.finish(), 0);
  EXPECT_EQ(t.term_signal(), 0);
  EXPECT_EQ(t.finish(), 0);  // again: the same, without a second wait

  ChildProcess on_path({"sh", "-c", "exit 3"});
  EXPECT_EQ(on_path.finish(), 3);
  EXPECT_EQ(on_path.term_signal(), 0);
}

TEST(ChildProcess, AMissingProgramIsRefusedByName) {
  ChildOptions options;
  options.missing_hint = "install the package spudsim-test";
  try {
    ChildProcess child({"spudsim-no-such-program", "x"}, options);
    FAIL() << "started a missing program";
  } catch (const ChildProcessError& e) {
    EXPECT_STREQ(e.what(), "spudsim-no-such-program not found: install the package spudsim-test");
    EXPECT_EQ(e.error_number(), ENOENT);
  }
  ChildOptions by_path;
  by_path.search_path = false;
  try {
    ChildProcess child({"/nonexistent/spudsim-no-such-program"}, by_path);
    FAIL() << "started a missing program";
  } catch (const ChildProcessError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/spudsim-no-such-program not found");
    EXPECT_EQ(e.error_number(), ENOENT);
  }
  // Not searched on PATH: a bare name is a path relative to the working folder.
  try {
    ChildProcess child({"true"}, by_path);
    FAIL() << "posix_spawn searched PATH";
  } catch (const ChildProcessError& e) {
    EXPECT_EQ(e.error_number(), ENOENT);
  }
}

TEST(ChildProcess, StdinIsAPipeThatWriteFeedsAndFinishCloses) {
  const std::filesystem::path dir = temp_dir();
  ChildOptions options;
  options.pipe_stdin = true;
  options.stdout_path = (dir / "count.txt").string();
  ChildProcess wc({"wc", "-c"}, options);
  const std::string text(100000, 'x');  // more than a pipe holds: write() waits for the reader
  EXPECT_TRUE(wc.write(text.data(), text.size()));
  EXPECT_TRUE(wc.write("hello", 5));
  EXPECT_EQ(wc.finish(), 0);
  EXPECT_EQ(std::stoul(file_text(dir / "count.txt")), 100005u);
  EXPECT_FALSE(wc.write("late", 4));  // stdin is closed

  options.stdout_path = (dir / "cat.txt").string();
  ChildProcess cat({"cat"}, options);
  EXPECT_TRUE(cat.write("one\ntwo\n", 8));
  EXPECT_EQ(cat.finish(), 0);
  EXPECT_EQ(file_text(dir / "cat.txt"), "one\ntwo\n");

  // Without a pipe stdin is /dev/null: cat ends at once, and write() has nowhere to go.
  ChildProcess no_pipe({"cat"});
  EXPECT_FALSE(no_pipe.write("x", 1));
  EXPECT_EQ(no_pipe.finish(), 0);
}

TEST(ChildProcess, WritingToAChildThatHasExitedFailsInsteadOfRaisingSigpipe) {
  ChildOptions options;
  options.pipe_stdin = true;
  ChildProcess child({"true"}, options);
  ASSERT_EQ(poll_until_ended(child), 0);  // the read end is gone with it
  const std::string text(1 << 16, 'x');
  EXPECT_FALSE(child.write(text.data(), text.size()));  // EPIPE; this process is still here
  EXPECT_EQ(child.finish(), 0);
}

TEST(ChildProcess, StderrTailQuotesTheLastLinesOfTheChildsMessages) {
  ChildProcess oops({"sh", "-c", "echo oops >&2; exit 1"});
  EXPECT_EQ(oops.finish(), 1);
  EXPECT_EQ(oops.stderr_tail(), "oops");

  ChildProcess many({"sh", "-c", "for i in 1 2 3 4 5; do echo line$i >&2; echo; done; echo out"});
  EXPECT_EQ(many.finish(), 0);
  EXPECT_EQ(many.stderr_tail(2), "line4\nline5");  // blank lines skipped, stdout not there
}

TEST(ChildProcess, OutputGoesToAFileWithStderrJoinedAndTheFileIsTruncated) {
  const std::filesystem::path dir = temp_dir();
  const std::string log = write_file(dir, "log.txt", "an earlier run's log, longer than this one's\n");
  ChildOptions options;
  options.search_path = false;
  options.stdout_path = log;
  options.stderr_to_stdout = true;
  ChildProcess child({"/bin/sh", "-c", "echo out; echo err >&2; exit 2"}, options);
  EXPECT_EQ(child.finish(), 2);
  EXPECT_EQ(file_text(log), "out\nerr\n");
  EXPECT_EQ(child.stderr_tail(), "");

  // A file that cannot be opened: the child does not start, and the reason is the open's.
  options.stdout_path = (dir / "no_such_folder" / "log.txt").string();
  try {
    ChildProcess missing_folder({"/bin/true"}, options);
    FAIL() << "started with an unopenable stdout";
  } catch (const ChildProcessError& e) {
    EXPECT_EQ(e.error_number(), ENOENT);
  }
}

TEST(ChildProcess, AChildKilledByASignalGives128PlusTheSignal) {
  ChildProcess killed({"sh", "-c", "kill -KILL $$"});
  EXPECT_EQ(killed.finish(), 128 + SIGKILL);
  EXPECT_EQ(killed.term_signal(), SIGKILL);
}

TEST(ChildProcess, PollDoesNotWaitAndSignalReachesTheChildsOwnGroup) {
  ChildOptions options;
  options.own_process_group = true;
  options.default_signals = true;
  ChildProcess child({"sleep", "30"}, options);
  EXPECT_EQ(getpgid(child.pid()), child.pid());  // the leader of a group of its own
  EXPECT_EQ(child.poll(), std::nullopt);
  child.signal(SIGTERM);
  EXPECT_EQ(poll_until_ended(child), 128 + SIGTERM);
  EXPECT_EQ(child.term_signal(), SIGTERM);
  EXPECT_EQ(child.poll(), 128 + SIGTERM);  // again: the same, without a second wait
  child.signal(SIGTERM);                   // waited for: nothing is sent

  // The whole group: a grandchild started by the shell gets the signal too.
  const std::filesystem::path dir = temp_dir();
  const std::string pid_file = (dir / "grandchild.pid").string();
  ChildProcess shell({"sh", "-c", "sleep 30 & echo $! > " + pid_file + "; wait"}, options);
  pid_t grandchild = -1;
  for (int i = 0; i < 500 && grandchild <= 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const std::string text = file_text(pid_file);
    if (!text.empty() && text.back() == '\n') grandchild = pid_t(std::stol(text));
  }
  ASSERT_GT(grandchild, 0);
  shell.signal(SIGTERM);
  EXPECT_EQ(poll_until_ended(shell), 128 + SIGTERM);
  // Gone, or a zombie waiting for its new parent.
  const std::string stat = "/proc/" + std::to_string(grandchild) + "/stat";
  bool ended = false;
  for (int i = 0; i < 500 && !ended; ++i) {
    const std::string text = file_text(stat);
    const auto paren = text.rfind(')');
    ended = text.empty() || (paren != std::string::npos && text.compare(paren, 3, ") Z") == 0);
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(ended) << file_text(stat);
}

// The hexadecimal mask of `field` ("SigBlk", "SigIgn") in a /proc/<pid>/status text.
unsigned long long signal_field(const std::string& status, const std::string& field) {
  const auto at = status.find(field + ":");
  if (at == std::string::npos) return ~0ULL;
  return std::stoull(status.substr(at + field.size() + 1), nullptr, 16);
}

TEST(ChildProcess, DefaultSignalsClearTheInheritedMaskAndIgnoredSignals) {
  const std::filesystem::path dir = temp_dir();
  sigset_t usr1, old;
  sigemptyset(&usr1);
  sigaddset(&usr1, SIGUSR1);
  pthread_sigmask(SIG_BLOCK, &usr1, &old);
  struct sigaction ignore {
  }, old_pipe{};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &old_pipe);
  ChildOptions options;
  options.stdout_path = (dir / "inherited.txt").string();
  ChildProcess inherited({"cat", "/proc/self/status"}, options);
  const int inherited_status = inherited.finish();
  options.stdout_path = (dir / "cleared.txt").string();
  options.default_signals = true;
  ChildProcess cleared({"cat", "/proc/self/status"}, options);
  const int cleared_status = cleared.finish();
  sigaction(SIGPIPE, &old_pipe, nullptr);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  ASSERT_EQ(inherited_status, 0);
  ASSERT_EQ(cleared_status, 0);
  const unsigned long long usr1_bit = 1ULL << (SIGUSR1 - 1), pipe_bit = 1ULL << (SIGPIPE - 1);
  const std::string before = file_text(dir / "inherited.txt"), after = file_text(dir / "cleared.txt");
  EXPECT_NE(signal_field(before, "SigBlk") & usr1_bit, 0u) << before;
  EXPECT_NE(signal_field(before, "SigIgn") & pipe_bit, 0u) << before;
  EXPECT_EQ(signal_field(after, "SigBlk"), 0u) << after;
  EXPECT_EQ(signal_field(after, "SigIgn") & pipe_bit, 0u) << after;
}

TEST(ChildProcess, AChildStillRunningIsStoppedWhenItsObjectGoes) {
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = -1;
  {
    ChildOptions options;
    options.pipe_stdin = true;
    ChildProcess child({"sleep", "30"}, options);
    pid = child.pid();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_NE(kill(pid, 0), 0);  // waited for: no such process (nor a zombie)
}

}  // namespace
}  // namespace spudsim
