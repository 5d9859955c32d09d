#pragma once
// Ensembles across machines (issue #6): `mpirun -np N spudsim sweep|calibrate DEVICE|diagnose|synthetic-bench`
// (DEVICE: repose, incline, drop, slide, or device with --stage screen, explore or predict).
// Every rank plans the same ensemble from the same arguments. Rank 0 holds the queue: it hands out the
// plan's runs in order, one whenever a rank (itself included) has one of its `--jobs` slots free, so a
// faster machine or a shorter run takes more and no rank idles while runs are left. Each rank runs them as
// the usual child processes; ranks > 0 run into a scratch folder of their own and send each finished job
// (result and files, experiments/job_bundle.h) to rank 0 as it ends, which writes it into the planned
// folder, shows the progress of the whole plan and does everything after the runs (tables, ANOVA,
// diagnosis report). Ranks > 0 end after their last send. Which rank ran a job never changes its result
// (its seed is in the plan). No shared file system is needed for the results; every machine needs spudsim
// and the scene's files at the same paths.
//
// Started without an MPI launcher, nothing of MPI is touched (MPI_Init is not called), so one machine needs
// no MPI at all; a build without MPI (no libopenmpi-dev) refuses to run under a launcher with several ranks.
#include <string>

namespace spudsim {

struct SweepRunOptions;

// Thrown on ranks > 0 once their share is sent: the command ends there, with status 0. Not an
// std::exception, so no command's error handler reports it.
struct RankShareSent {};

// RAII for the process's MPI state. `ensemble` says whether the command can spread runs over ranks.
class MpiRanks {
 public:
  explicit MpiRanks(bool ensemble);
  ~MpiRanks();
  MpiRanks(const MpiRanks&) = delete;
  MpiRanks& operator=(const MpiRanks&) = delete;

  // Empty when this process can go on; else why not (printed by main, exit status 2).
  const std::string& refusal() const { return refusal_; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  // The exit status to return: `status`, except that a rank > 0 that fails before sending its share aborts
  // the whole MPI job (rank 0 would wait for it for ever) and a failing rank 0 does the same for the others.
  int finish(int status);

 private:
  std::string refusal_;
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

// Sets options.executor so that run_jobs spreads the plan over the ranks, when there are several.
void spread_over_ranks(SweepRunOptions& options);

// The number of ranks an MPI launcher asked for (its environment), 1 when none started this process or when
// it is a child run of an ensemble rank.
int launcher_ranks();

}  // namespace spudsim
