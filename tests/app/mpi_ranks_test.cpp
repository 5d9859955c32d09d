// Ensembles across machines (app/mpi_ranks.h), run here as `mpirun -np 2` on one machine: two ranks share a
// sweep, rank 0 gathers every run into the planned folders, byte for byte what a run on one machine writes,
// and no scratch folder is left; a command that is not an ensemble is refused under the launcher.
// Built only where CMake found MPI and its launcher (SPUDSIM_MPIEXEC).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.h"

#ifdef SPUDSIM_MPIEXEC
namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The launcher with what it needs in a container: root allowed, more ranks than cores, no leak check of
// Open MPI's own allocations under the sanitizers, and a scratch TMPDIR the test can inspect.
std::string mpirun(const fs::path& tmp, int ranks) {
  return "TMPDIR='" + tmp.string() +
         "' OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
         "ASAN_OPTIONS=detect_leaks=0 " SPUDSIM_MPIEXEC " -np " +
         std::to_string(ranks) + " ";
}

// The number between `before` and `after` in a rank's closing line; -1 (and a failure) when it is not there.
int ranks_count(const std::string& output, const std::string& before, const std::string& after) {
  const std::size_t at = output.find(before);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no '" << before << "' in:\n" << output;
    return -1;
  }
  const std::size_t from = at + before.size(), to = output.find(after, from);
  if (to == std::string::npos) {
    ADD_FAILURE() << "no '" << after << "' after '" << before << "' in:\n" << output;
    return -1;
  }
  return std::stoi(output.substr(from, to - from));
}

std::string sweep_arguments(const std::string& scene, const fs::path& out) {
  return std::string(" sweep '") + scene +
         "' --param interactions[0].rolling_friction --values 0.01,0.12 --replicates 2 --first-seed 3 --jobs 1 --out "
         "'" +
         out.string() + "'";
}

TEST(MpiRanks, TwoRanksShareASweepAndRankZeroGathersEveryRunAsOneMachineWritesIt) {
  const fs::path dir = temp_dir();
  const fs::path tmp = dir / "tmp";
  fs::create_directories(tmp);
  const std::string scene = write_file(dir, "tiny.yaml", kThreeBallsScene);

  const Shell alone = shell(dir, std::string(SPUDSIM_EXECUTABLE) + sweep_arguments(scene, dir / "alone"));
  ASSERT_EQ(alone.status, 0) << alone.output;
  const Shell spread = shell(dir, mpirun(tmp, 2) + SPUDSIM_EXECUTABLE + sweep_arguments(scene, dir / "spread"));
  ASSERT_EQ(spread.status, 0) << spread.output;
  // Rank 0's queue hands each run to whichever rank has a slot free, so the split may vary; what rank 1 sent
  // is what rank 0 gathered.
  const int sent = ranks_count(spread.output, "rank 1 of 2: ran and sent ", " of 4 runs");
  EXPECT_EQ(ranks_count(spread.output, "rank 0 of 2: gathered ", " runs from 1 rank"), sent);

  // Every run, those rank 1 ran included, is in its planned folder with the same results as on one
  // machine: the same seed gives the same bytes.
  for (const char* value : {"rolling_friction=0.01", "rolling_friction=0.12"})
    for (const char* seed : {"seed3", "seed4"}) {
      SCOPED_TRACE(std::string(value) + "/" + seed);
      const fs::path a = dir / "alone" / value / seed, b = dir / "spread" / value / seed;
      ASSERT_TRUE(fs::exists(b / "checkpoint.bin"));
      EXPECT_EQ(file_text(b / "checkpoint.bin"), file_text(a / "checkpoint.bin"));
      EXPECT_THAT(file_text(b / "log.txt"), HasSubstr("--set simulation.seed=" + std::string(seed).substr(4)));
    }
  const std::string csv = file_text(dir / "spread" / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_THAT(csv, HasSubstr(",0.12,4,1,ok,0,"));
  EXPECT_THAT(csv, ::testing::Not(HasSubstr("failed")));
  // Rank 1's scratch folder is gone.
  for (const fs::directory_entry& e : fs::directory_iterator(tmp))
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr("spudsim-rank"))) << e.path();
}

TEST(MpiRanks, ThreeRanksDrawFromOneQueueAndEveryRunArrivesOnce) {
  const fs::path dir = temp_dir();
  const fs::path tmp = dir / "tmp";
  fs::create_directories(tmp);
  const std::string scene = write_file(dir, "tiny.yaml", kThreeBallsScene);
  const Shell s = shell(dir, mpirun(tmp, 3) + SPUDSIM_EXECUTABLE + " sweep '" + scene +
                                 "' --param interactions[0].rolling_friction --values 0.01,0.06,0.12 --replicates 2"
                                 " --first-seed 3 --jobs 1 --out '" +
                                 (dir / "spread").string() + "'");
  ASSERT_EQ(s.status, 0) << s.output;
  const int one = ranks_count(s.output, "rank 1 of 3: ran and sent ", " of 6 runs");
  const int two = ranks_count(s.output, "rank 2 of 3: ran and sent ", " of 6 runs");
  const int gathered = ranks_count(s.output, "rank 0 of 3: gathered ", " runs from 2 ranks");
  EXPECT_EQ(gathered, one + two);
  EXPECT_LE(gathered, 6);
  const std::string csv = file_text(dir / "spread" / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  EXPECT_THAT(csv, ::testing::Not(HasSubstr("failed")));
  EXPECT_THAT(csv, ::testing::Not(HasSubstr("not_run")));
  for (const char* value : {"rolling_friction=0.01", "rolling_friction=0.06", "rolling_friction=0.12"})
    for (const char* seed : {"seed3", "seed4"})
      EXPECT_TRUE(fs::exists(dir / "spread" / value / seed / "checkpoint.bin")) << value << "/" << seed;
  for (const fs::directory_entry& e : fs::directory_iterator(tmp))
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr("spudsim-rank"))) << e.path();
}

TEST(MpiRanks, ACommandThatIsNotAnEnsembleIsRefusedUnderTheLauncher) {
  const fs::path dir = temp_dir();
  const std::string scene = write_file(dir, "tiny.yaml", kThreeBallsScene);
  const Shell s =
      shell(dir, mpirun(dir, 2) + SPUDSIM_EXECUTABLE + " run '" + scene + "' --out '" + (dir / "run").string() + "'");
  EXPECT_NE(s.status, 0);
  EXPECT_THAT(s.output,
              HasSubstr("only sweep, calibrate repose|incline|drop|slide (not all), calibrate device with --stage "
                        "screen, explore or predict, diagnose and synthetic-bench spread their runs over ranks"));
  EXPECT_FALSE(fs::exists(dir / "run" / "results.h5"));
  // `calibrate all` runs a sweep per device and plate: the ranks could not follow it past the first.
  const Shell all =
      shell(dir, mpirun(dir, 2) + SPUDSIM_EXECUTABLE + " calibrate all --out '" + (dir / "cal").string() + "'");
  EXPECT_NE(all.status, 0);
  EXPECT_THAT(all.output, HasSubstr("calibrate repose|incline|drop|slide (not all)"));
  EXPECT_FALSE(fs::exists(dir / "cal"));
  // `calibrate device --stage all` runs up to three ensembles, and `fit` none: both are refused too.
  const Shell device = shell(dir, mpirun(dir, 2) + SPUDSIM_EXECUTABLE + " calibrate device campaign.yaml --stage all");
  EXPECT_NE(device.status, 0);
  EXPECT_THAT(device.output, HasSubstr("calibrate device with --stage screen, explore or predict"));
}

TEST(MpiRanks, BadInputEndsEveryRankWithTheMessage) {
  const fs::path dir = temp_dir();
  const std::string scene = write_file(dir, "tiny.yaml", kThreeBallsScene);
  const Shell s =
      shell(dir, mpirun(dir, 2) + SPUDSIM_EXECUTABLE + " sweep '" + scene +
                     "' --param interactions[0].no_such_key --values 1,2 --out '" + (dir / "s").string() + "'");
  EXPECT_NE(s.status, 0);
  EXPECT_THAT(s.output, HasSubstr("no_such_key"));
}

}  // namespace
}  // namespace spudsim
#endif
