#include "app/mpi_ranks.h"

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#ifdef SPUDSIM_HAVE_MPI
#define OMPI_SKIP_MPICXX 1   // the C API only: the deprecated C++ bindings need libmpi_cxx
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

#include "experiments/job_bundle.h"
#include "experiments/sweep.h"

namespace spudsim {
namespace fs = std::filesystem;

namespace {

// Set in a rank's environment after MPI_Init: its child `spudsim run` processes inherit the launcher's
// variables too, and must not take themselves for ranks.
constexpr const char* kChildMarker = "SPUDSIM_ENSEMBLE_RANK";

MpiRanks* g_ranks = nullptr;
bool g_share_sent = false;

int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atoi(v) : 0;
}

#ifdef SPUDSIM_HAVE_MPI
constexpr int kSizeTag = 1, kChunkTag = 2;
constexpr std::size_t kChunk = std::size_t(1) << 30;   // MPI counts are int: send a bundle in 1 GiB pieces

void send_bytes(const std::string& bytes, int to) {
  const std::uint64_t n = bytes.size();
  MPI_Send(&n, 1, MPI_UINT64_T, to, kSizeTag, MPI_COMM_WORLD);
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    const std::size_t piece = std::min(kChunk, bytes.size() - at);
    MPI_Send(bytes.data() + at, int(piece), MPI_BYTE, to, kChunkTag, MPI_COMM_WORLD);
  }
}

std::string receive_bytes(int from) {
  std::uint64_t n = 0;
  MPI_Recv(&n, 1, MPI_UINT64_T, from, kSizeTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  std::string bytes(std::size_t(n), '\0');
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    const std::size_t piece = std::min(kChunk, bytes.size() - at);
    MPI_Recv(bytes.data() + at, int(piece), MPI_BYTE, from, kChunkTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }
  return bytes;
}

// The executor of SweepRunOptions on rank `rank` of `size`.
std::vector<JobResult> run_share(int rank, int size, const std::string& scene, const std::vector<SweepJob>& plan,
                                 int jobs, const SweepRunOptions& options) {
  const std::vector<std::size_t> mine = jobs_of_rank(plan.size(), rank, size);
  // Ranks > 0 run into a scratch folder of their own: the planned folders may not exist on their machine,
  // and on a shared file system rank 0's copy would race with them.
  const fs::path scratch = rank == 0 ? fs::path()
                                     : fs::temp_directory_path() / ("spudsim-rank" + std::to_string(rank) + "-" +
                                                                    std::to_string(::getpid()));
  std::vector<SweepJob> local;
  for (std::size_t i : mine) {
    SweepJob job = plan[i];
    if (rank != 0) {
      job.out_dir = (scratch / ("job" + std::to_string(i))).string();
      job.log_path = job.out_dir + "/log.txt";
    }
    local.push_back(std::move(job));
  }
  std::vector<JobResult> ran(local.size());
  try {
    ran = execute_jobs(scene, local, jobs, options);
  } catch (const std::exception& e) {   // cannot start any child: every job of the share failed, and says why
    for (JobResult& r : ran) r = JobResult{JobStatus::kFailed, -1, 0, 0.0, std::string("rank ") + std::to_string(rank) + ": " + e.what()};
  }

  if (rank != 0) {
    for (std::size_t k = 0; k < local.size(); ++k) {
      std::string bytes;
      try {
        bytes = pack_job(mine[k], ran[k], local[k].out_dir);
      } catch (const std::exception& e) {   // an unreadable file: the job is sent as failed, without files
        JobResult failed = ran[k];
        failed.status = JobStatus::kFailed;
        failed.error = "rank " + std::to_string(rank) + ": " + e.what();
        bytes = pack_job(mine[k], failed, "");
      }
      send_bytes(bytes, 0);
    }
    std::error_code ec;
    fs::remove_all(scratch, ec);
    std::cout << "rank " << rank << " of " << size << ": ran and sent " << local.size() << " of " << plan.size()
              << " runs" << std::endl;
    g_share_sent = true;
    throw RankShareSent{};
  }

  std::vector<JobResult> results(plan.size());
  for (std::size_t k = 0; k < mine.size(); ++k) results[mine[k]] = ran[k];
  for (int from = 1; from < size; ++from)
    for (std::size_t i : jobs_of_rank(plan.size(), from, size)) {
      JobBundle b = unpack_job(receive_bytes(from));
      if (b.index != i)
        throw std::runtime_error("rank " + std::to_string(from) + " sent job " + std::to_string(b.index) +
                                 " where job " + std::to_string(i) + " was expected");
      write_job_files(b, plan[i].out_dir);
      results[i] = b.result;
    }
  std::cout << "rank 0 of " << size << ": gathered " << plan.size() - mine.size() << " runs from " << size - 1
            << (size == 2 ? " rank" : " ranks") << std::endl;
  g_share_sent = true;
  return results;
}
#endif

}  // namespace

int launcher_ranks() {
  if (std::getenv(kChildMarker) != nullptr) return 1;
  const int n = std::max(env_int("OMPI_COMM_WORLD_SIZE"), env_int("PMI_SIZE"));   // Open MPI; MPICH, Slurm
  return std::max(n, 1);
}

MpiRanks::MpiRanks(bool ensemble) {
  const int asked = launcher_ranks();
  if (asked <= 1) return;
  if (!ensemble) {
    refusal_ = "started by an MPI launcher with " + std::to_string(asked) +
               " ranks: only sweep, calibrate DEVICE (not all), diagnose and synthetic-bench spread their "
               "runs over ranks; run this command without mpirun";
    return;
  }
#ifdef SPUDSIM_HAVE_MPI
  MPI_Init(nullptr, nullptr);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  setenv(kChildMarker, std::to_string(rank_).c_str(), 1);
  g_ranks = this;
#else
  refusal_ = "started by an MPI launcher with " + std::to_string(asked) +
             " ranks, but this spudsim was built without MPI (install libopenmpi-dev and rebuild)";
#endif
}

MpiRanks::~MpiRanks() {
  if (g_ranks == this) g_ranks = nullptr;
#ifdef SPUDSIM_HAVE_MPI
  int finalised = 0;
  if (initialised_) MPI_Finalized(&finalised);
  if (initialised_ && !finalised) MPI_Finalize();
#endif
}

int MpiRanks::finish(int status) {
#ifdef SPUDSIM_HAVE_MPI
  // Bad input is found by every rank alike, so all end with it; a rank that fails alone would leave the
  // others waiting in a send or a receive: end them all.
  if (initialised_ && size_ > 1 && status != 0 && !g_share_sent) {
    std::cerr << "rank " << rank_ << ": ending the MPI job (status " << status << ")" << std::endl;
    MPI_Abort(MPI_COMM_WORLD, status);
  }
#endif
  return status;
}

void spread_over_ranks(SweepRunOptions& options) {
#ifdef SPUDSIM_HAVE_MPI
  if (g_ranks == nullptr || g_ranks->size() < 2) return;
  const int rank = g_ranks->rank(), size = g_ranks->size();
  options.executor = [rank, size](const std::string& scene, const std::vector<SweepJob>& plan, int jobs,
                                  const SweepRunOptions& o) { return run_share(rank, size, scene, plan, jobs, o); };
#else
  (void)options;
#endif
}

}  // namespace spudsim
