#include "app/mpi_ranks.h"

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#ifdef SPUDSIM_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only: the deprecated C++ bindings need libmpi_cxx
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
constexpr std::size_t kChunk = std::size_t(1) << 30;  // MPI counts are int: send a bundle in 1 GiB pieces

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

// The queue (mpi_ranks.h). Messages: a worker's request for a job (kRequestTag), rank 0's answer (kAssignTag:
// a plan index, or kNoJob), a finished job's bundle (kSizeTag + kChunkTag), and a worker's last message
// (kDoneTag: how many bundles it sent, since MPI orders messages per tag only).
constexpr int kRequestTag = 3, kAssignTag = 4, kDoneTag = 5;
constexpr long long kNoJob = -1;

// Calls take(source) for each message with `tag` that has arrived, until none is waiting; take receives it.
template <typename Take>
void for_each_waiting(int tag, Take take) {
  int flag = 0;
  MPI_Status status;
  for (MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &flag, &status); flag;
       MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &flag, &status))
    take(status.MPI_SOURCE);
}

// Rank 0's side: hands out the plan in order to itself and to the workers as each has a free slot, and
// writes every job a worker sends back into its planned folder.
class Dispatcher {
 public:
  Dispatcher(const std::vector<SweepJob>& plan, int size, const SweepRunOptions& options)
      : plan_(plan),
        options_(options),
        results_(plan.size()),
        owner_(plan.size(), -1),
        sent_(std::size_t(size), -1),
        received_(std::size_t(size), 0) {}

  bool take(std::size_t& job, int rank) {
    if (next_ == plan_.size() || (options_.stop != nullptr && *options_.stop != 0)) return false;
    job = next_++;
    owner_[job] = rank;
    return true;
  }

  // The result of a job that ended (here or on a worker): kept, and counted in the progress over the plan.
  void ended(std::size_t job, const JobResult& result) {
    results_[job] = result;
    ++ended_;
    if (options_.on_end) options_.on_end(plan_[job], result, ended_, plan_.size());
  }

  // Answers every waiting request and takes every bundle and last message that has arrived.
  void serve() {
    for_each_waiting(kRequestTag, [&](int from) {
      long long ignored = 0;
      MPI_Recv(&ignored, 1, MPI_LONG_LONG, from, kRequestTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::size_t job = 0;
      const long long answer = take(job, from) ? static_cast<long long>(job) : kNoJob;
      MPI_Send(&answer, 1, MPI_LONG_LONG, from, kAssignTag, MPI_COMM_WORLD);
    });
    for_each_waiting(kSizeTag, [&](int from) {
      JobBundle b = unpack_job(receive_bytes(from));
      if (b.index >= plan_.size() || owner_[b.index] != from)
        throw std::runtime_error("rank " + std::to_string(from) + " sent job " + std::to_string(b.index) +
                                 ", which it was not given");
      write_job_files(b, plan_[b.index].out_dir);
      ++received_[std::size_t(from)];
      ended(b.index, b.result);
    });
    for_each_waiting(kDoneTag, [&](int from) {
      long long count = 0;
      MPI_Recv(&count, 1, MPI_LONG_LONG, from, kDoneTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      sent_[std::size_t(from)] = count;
    });
  }

  // Every worker has said it is done and everything it sent has arrived.
  bool done() const {
    for (std::size_t r = 1; r < sent_.size(); ++r)
      if (sent_[r] < 0 || received_[r] != sent_[r]) return false;
    return true;
  }

  std::vector<JobResult>& results() { return results_; }
  // The jobs the workers sent back.
  long long gathered() const { return std::accumulate(received_.begin(), received_.end(), 0LL); }

 private:
  const std::vector<SweepJob>& plan_;
  const SweepRunOptions& options_;
  std::vector<JobResult> results_;
  std::vector<int> owner_;                  // the rank each job was given to, -1 before
  std::vector<long long> sent_, received_;  // per worker: bundles it says it sent (-1: not done), arrived
  std::size_t next_ = 0, ended_ = 0;
};

std::vector<JobResult> run_rank_zero(int size, const std::string& scene, const std::vector<SweepJob>& plan, int jobs,
                                     const SweepRunOptions& options) {
  Dispatcher dispatcher(plan, size, options);
  // A bundle that cannot be read or written ends the command (and, through MpiRanks::finish, the MPI job),
  // once this rank's own children have ended.
  std::exception_ptr failure;
  SweepRunOptions here = options;
  here.next_job = [&](std::size_t& job) { return !failure && dispatcher.take(job, 0); };
  here.on_poll = [&] {
    if (failure) return;
    try {
      dispatcher.serve();
    } catch (...) {
      failure = std::current_exception();
    }
  };
  here.on_end = [&](const SweepJob& job, const JobResult& result, std::size_t, std::size_t) {
    dispatcher.ended(std::size_t(&job - plan.data()), result);
  };
  try {
    execute_jobs(scene, plan, jobs, here);
  } catch (const std::runtime_error& e) {  // cannot start any child here: the workers run the plan
    std::cerr << "rank 0: " << e.what() << "; the other ranks run every job" << std::endl;
  }
  if (failure) std::rethrow_exception(failure);
  while (!dispatcher.done()) {
    dispatcher.serve();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::cout << "rank 0 of " << size << ": gathered " << dispatcher.gathered() << " runs from " << size - 1
            << (size == 2 ? " rank" : " ranks") << std::endl;
  g_share_sent = true;
  return std::move(dispatcher.results());
}

// A worker: asks rank 0 for a job whenever a slot is free, runs it into a scratch folder of its own (the
// planned folders may not exist on its machine, and on a shared file system rank 0's copy would race with
// it), sends it back as soon as it ends, and ends with RankShareSent.
[[noreturn]] void run_worker(int rank, int size, const std::string& scene, const std::vector<SweepJob>& plan, int jobs,
                             const SweepRunOptions& options) {
  const fs::path scratch =
      fs::temp_directory_path() / ("spudsim-rank" + std::to_string(rank) + "-" + std::to_string(::getpid()));
  std::vector<SweepJob> local = plan;
  for (std::size_t i = 0; i < local.size(); ++i) {
    local[i].out_dir = (scratch / ("job" + std::to_string(i))).string();
    local[i].log_path = local[i].out_dir + "/log.txt";
  }
  long long sent = 0;
  auto send = [&](std::size_t index, const JobResult& result) {
    std::string bytes;
    try {
      bytes = pack_job(index, result, local[index].out_dir);
    } catch (const std::exception& e) {  // an unreadable file: the job is sent as failed, without files
      JobResult failed = result;
      failed.status = JobStatus::kFailed;
      failed.error = "rank " + std::to_string(rank) + ": " + e.what();
      bytes = pack_job(index, failed, "");
    }
    send_bytes(bytes, 0);
    ++sent;
    std::error_code ec;
    fs::remove_all(local[index].out_dir, ec);
  };
  SweepRunOptions here = options;
  here.on_start = nullptr;  // rank 0 shows the progress of the whole plan
  here.next_job = [](std::size_t& job) {
    const long long request = 0;
    long long answer = kNoJob;
    MPI_Send(&request, 1, MPI_LONG_LONG, 0, kRequestTag, MPI_COMM_WORLD);
    MPI_Recv(&answer, 1, MPI_LONG_LONG, 0, kAssignTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (answer < 0) return false;
    job = std::size_t(answer);
    return true;
  };
  here.on_end = [&](const SweepJob& job, const JobResult& result, std::size_t, std::size_t) {
    send(std::size_t(&job - local.data()), result);
  };
  try {
    execute_jobs(scene, local, jobs, here);
  } catch (const std::runtime_error& e) {  // cannot start any child: every job it is given fails, and says why
    std::size_t job = 0;
    while (here.next_job(job))
      send(job, JobResult{JobStatus::kFailed, -1, 0, 0.0, "rank " + std::to_string(rank) + ": " + e.what()});
  }
  MPI_Send(&sent, 1, MPI_LONG_LONG, 0, kDoneTag, MPI_COMM_WORLD);
  std::error_code ec;
  fs::remove_all(scratch, ec);
  std::cout << "rank " << rank << " of " << size << ": ran and sent " << sent << " of " << plan.size() << " runs"
            << std::endl;
  g_share_sent = true;
  throw RankShareSent{};
}

// The executor of SweepRunOptions on rank `rank` of `size`.
std::vector<JobResult> run_share(int rank, int size, const std::string& scene, const std::vector<SweepJob>& plan,
                                 int jobs, const SweepRunOptions& options) {
  if (rank != 0) run_worker(rank, size, scene, plan, jobs, options);
  return run_rank_zero(size, scene, plan, jobs, options);
}
#endif

}  // namespace

int launcher_ranks() {
  if (std::getenv(kChildMarker) != nullptr) return 1;
  const int n = std::max(env_int("OMPI_COMM_WORLD_SIZE"), env_int("PMI_SIZE"));  // Open MPI; MPICH, Slurm
  return std::max(n, 1);
}

MpiRanks::MpiRanks(bool ensemble) {
  const int asked = launcher_ranks();
  if (asked <= 1) return;
  if (!ensemble) {
    refusal_ = "started by an MPI launcher with " + std::to_string(asked) +
               " ranks: only sweep, calibrate repose|incline|drop|slide (not all), calibrate device with --stage "
               "screen, explore or predict, diagnose and synthetic-bench spread their runs over ranks; run this "
               "command without mpirun";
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
