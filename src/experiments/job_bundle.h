#pragma once
// A finished ensemble job as one byte string: its result and every file of its folder, so that a job run on
// another machine (an MPI rank: app/mpi_ranks.h) is written back into the folder its plan gave it on the
// machine that analyses the ensemble. No shared file system is assumed.
//
//   pack_job         the job's index, result and files (paths relative to its folder) -> bytes
//   unpack_job       bytes -> JobBundle; a truncated or corrupt bundle throws, naming what was wrong
//   write_job_files  the bundle's files into a folder (created); a path leaving the folder is refused
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "experiments/sweep.h"

namespace spudsim {

struct JobFile {
  std::string path;     // relative to the job's folder, '/'-separated
  std::string content;  // the bytes
};

struct JobBundle {
  std::size_t index = 0;  // the job's position in the plan
  JobResult result;
  std::vector<JobFile> files;
};

// Reads every regular file under `folder` (a missing folder gives no files: a job that could not start).
// Throws std::runtime_error naming a file it cannot read.
std::string pack_job(std::size_t index, const JobResult& result, const std::string& folder);

// Throws std::runtime_error ("job bundle: ...") for a bundle that is truncated, has trailing bytes, an
// unknown status or an unsafe path.
JobBundle unpack_job(const std::string& bytes);

// Creates `folder` and writes the files under it. Throws std::runtime_error naming a file it cannot write.
void write_job_files(const JobBundle& bundle, const std::string& folder);

}  // namespace spudsim
