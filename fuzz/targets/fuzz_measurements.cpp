// libFuzzer target: the measurements input (fuzz/fuzz_entries.h). Built by -DSPUDSIM_FUZZ=ON with clang.
#include "fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  spudsim::fuzz::measurements_input(data, size);
  return 0;
}
