// A finished job as bytes (experiments/job_bundle.h), as MPI ranks send it to rank 0: the round-robin share,
// a folder's files through pack and unpack unchanged, and corrupt or unsafe bundles refused with a reason.
#include "experiments/job_bundle.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string message_of(const std::string& bytes) {
  try {
    unpack_job(bytes);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JobBundle, AFoldersFilesAndTheResultComeBackUnchanged) {
  const fs::path dir = temp_dir();
  const fs::path job = dir / "rank1" / "job3";
  fs::create_directories(job / "frames");
  std::string binary(70000, '\0');
  for (std::size_t i = 0; i < binary.size(); ++i) binary[i] = char(i * 7919 % 256);  // every byte value
  write_file(job, "results.h5", binary);
  write_file(job, "log.txt", "run: 100 steps\n");
  write_file(job / "frames", "a.png", "");
  JobResult result;
  result.status = JobStatus::kFailed;
  result.exit_code = 137;
  result.term_signal = 9;
  result.wall_seconds = 12.25;
  result.error = "killed";

  const JobBundle b = unpack_job(pack_job(3, result, job.string()));
  EXPECT_EQ(b.index, 3u);
  EXPECT_EQ(b.result.status, JobStatus::kFailed);
  EXPECT_EQ(b.result.exit_code, 137);
  EXPECT_EQ(b.result.term_signal, 9);
  EXPECT_EQ(b.result.wall_seconds, 12.25);
  EXPECT_EQ(b.result.error, "killed");
  ASSERT_EQ(b.files.size(), 3u);

  const fs::path planned = dir / "sweep" / "value=1" / "seed2";
  write_job_files(b, planned.string());
  EXPECT_EQ(read_bytes(planned / "results.h5"), binary);
  EXPECT_EQ(read_bytes(planned / "log.txt"), "run: 100 steps\n");
  EXPECT_TRUE(fs::exists(planned / "frames" / "a.png"));
}

TEST(JobBundle, AJobThatNeverStartedHasNoFiles) {
  JobResult result;  // kNotRun
  const JobBundle b = unpack_job(pack_job(0, result, (temp_dir() / "never_made").string()));
  EXPECT_EQ(b.result.status, JobStatus::kNotRun);
  EXPECT_THAT(b.files, IsEmpty());
}

TEST(JobBundle, CorruptOrUnsafeBundlesAreRefusedWithTheReason) {
  const fs::path job = temp_dir() / "job";
  fs::create_directories(job);
  write_file(job, "summary.json", "{}");
  const std::string good = pack_job(1, JobResult{}, job.string());
  EXPECT_THAT(message_of("abc"), HasSubstr("job bundle: truncated at its header"));
  EXPECT_THAT(message_of(std::string(8, 'x')), HasSubstr("not a spudsim job bundle"));
  EXPECT_THAT(message_of(good.substr(0, good.size() - 1)), HasSubstr("truncated at its file content"));
  EXPECT_THAT(message_of(good + "x"), HasSubstr("trailing bytes"));
  std::string bad_status = good;
  bad_status[12] = 9;  // after the magic (4) and the index (8): the status
  EXPECT_THAT(message_of(bad_status), HasSubstr("unknown job status 9"));

  // A bundle whose file name climbs out of the folder: the same layout, the name replaced.
  std::string escaping = good;
  const std::string name = "summary.json", evil = "../escape.js";
  ASSERT_EQ(name.size(), evil.size());
  escaping.replace(escaping.find(name), name.size(), evil);
  EXPECT_THAT(message_of(escaping), HasSubstr("file path '../escape.js' leaves the job's folder"));
}

}  // namespace
}  // namespace spudsim
