#include "experiments/job_bundle.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace spudsim {
namespace fs = std::filesystem;

namespace {

// Fixed-width little-endian-as-the-machine fields: both ends run the same spudsim build on the same kind of
// machine (an MPI job does not mix architectures), so no byte swapping.
template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}
void put_text(std::string& out, const std::string& text) {
  put<std::uint64_t>(out, text.size());
  out += text;
}

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof value);
    at_ += sizeof value;
    return value;
  }
  std::string text(const char* what) {
    const std::uint64_t n = get<std::uint64_t>(what);
    need(n, what);
    std::string s = bytes_.substr(at_, std::size_t(n));
    at_ += std::size_t(n);
    return s;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > bytes_.size() - at_)
      throw std::runtime_error(std::string("job bundle: truncated at its ") + what + " (" +
                               std::to_string(bytes_.size()) + " bytes)");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

constexpr std::uint32_t kMagic = 0x4a445053;  // "SPDJ"

// A relative path that stays inside the folder: no root, no "..", not empty.
bool safe_relative(const std::string& path) {
  const fs::path p(path);
  if (path.empty() || p.is_absolute() || p.has_root_name() || p.has_root_directory()) return false;
  for (const fs::path& part : p)
    if (part == "..") return false;
  return true;
}

}  // namespace

std::string pack_job(std::size_t index, const JobResult& result, const std::string& folder) {
  std::string out;
  put(out, kMagic);
  put<std::uint64_t>(out, index);
  put<std::int32_t>(out, std::int32_t(result.status));
  put<std::int32_t>(out, result.exit_code);
  put<std::int32_t>(out, result.term_signal);
  put<double>(out, result.wall_seconds);
  put_text(out, result.error);
  std::vector<JobFile> files;
  std::error_code ec;
  if (fs::is_directory(folder, ec)) {
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder)) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path(), std::ios::binary);
      std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (in.bad() || !in.is_open()) throw std::runtime_error(e.path().string() + ": cannot read");
      files.push_back({fs::relative(e.path(), folder).generic_string(), std::move(content)});
    }
  }
  put<std::uint64_t>(out, files.size());
  for (const JobFile& f : files) {
    put_text(out, f.path);
    put_text(out, f.content);
  }
  return out;
}

JobBundle unpack_job(const std::string& bytes) {
  Reader in(bytes);
  if (in.get<std::uint32_t>("header") != kMagic) throw std::runtime_error("job bundle: not a spudsim job bundle");
  JobBundle b;
  b.index = std::size_t(in.get<std::uint64_t>("job index"));
  const std::int32_t status = in.get<std::int32_t>("status");
  if (status < int(JobStatus::kNotRun) || status > int(JobStatus::kInterrupted))
    throw std::runtime_error("job bundle: unknown job status " + std::to_string(status));
  b.result.status = JobStatus(status);
  b.result.exit_code = in.get<std::int32_t>("exit code");
  b.result.term_signal = in.get<std::int32_t>("signal");
  b.result.wall_seconds = in.get<double>("wall time");
  b.result.error = in.text("error text");
  const std::uint64_t count = in.get<std::uint64_t>("file count");
  for (std::uint64_t k = 0; k < count; ++k) {
    JobFile f;
    f.path = in.text("file name");
    if (!safe_relative(f.path))
      throw std::runtime_error("job bundle: file path '" + f.path + "' leaves the job's folder");
    f.content = in.text("file content");
    b.files.push_back(std::move(f));
  }
  if (!in.done()) throw std::runtime_error("job bundle: trailing bytes after its last file");
  return b;
}

void write_job_files(const JobBundle& bundle, const std::string& folder) {
  fs::create_directories(folder);
  for (const JobFile& f : bundle.files) {
    if (!safe_relative(f.path)) throw std::runtime_error(folder + ": refused file path '" + f.path + "'");
    const fs::path target = fs::path(folder) / f.path;
    fs::create_directories(target.parent_path());
    std::ofstream out(target, std::ios::binary | std::ios::trunc);
    out.write(f.content.data(), std::streamsize(f.content.size()));
    out.close();
    if (!out) throw std::runtime_error(target.string() + ": cannot write");
  }
}

}  // namespace spudsim
