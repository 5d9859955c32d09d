// Every committed fuzz input (fuzz/corpus: the seed files; fuzz/regressions: inputs that once crashed or
// hung) through the fuzz targets' entries (fuzz/fuzz_entries.h) in this build, so a crash found by the
// fuzzer stays fixed in the optimised and sanitizer builds too. An entry that throws anything but its
// format's own error fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <vector>

#include "fuzz_entries.h"
#include "test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;

using Entry = std::function<void(const std::uint8_t*, std::size_t)>;

const std::map<std::string, Entry>& entries() {
  static const std::map<std::string, Entry> e = {{"scene", fuzz::scene_input},
                                                 {"measurements", fuzz::measurements_input},
                                                 {"checkpoint", fuzz::checkpoint_input},
                                                 {"mesh", fuzz::mesh_input},
                                                 {"results", fuzz::results_input}};
  return e;
}

std::vector<fs::path> inputs(const std::string& kind, const std::string& format) {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(SPUDSIM_SOURCE_DIR) / "fuzz" / kind / format;
  if (fs::is_directory(dir))
    for (const auto& f : fs::directory_iterator(dir))
      if (f.is_regular_file() && f.path().filename() != "README.md") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  return files;
}

void replay(const std::string& kind) {
  for (const auto& [format, entry] : entries())
    for (const fs::path& file : inputs(kind, format)) {
      SCOPED_TRACE(file.string());
      const std::string bytes = file_text(file);
      EXPECT_NO_THROW(entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    }
}

TEST(FuzzRegressions, EverySeedInputIsReadOrRefusedWithItsFormatsError) {
  for (const auto& [format, entry] : entries()) EXPECT_FALSE(inputs("corpus", format).empty()) << format;
  replay("corpus");
}

TEST(FuzzRegressions, EveryInputThatOnceCrashedIsReadOrRefusedWithItsFormatsError) { replay("regressions"); }

}  // namespace
}  // namespace spudsim
