// spudsim_bench: benchmark scenes that reproduce peer-code inputs (see docs/benchmarks.md).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "bench.h"

int main(int argc, char** argv) {
  const std::string usage =
      "usage: spudsim_bench heap [--settle 1.5] [--time 1.0] [--json] [--seed N] [--margin M] [--insert-bounding]\n"
      "  heap   LIGGGHTS heap_ms.in: 310 ten-sphere clumps in a 0.4 x 0.4 m steel box; times --time s\n"
      "         of simulated time on the bed settled for --settle s; --margin: broadphase margin (m);\n"
      "         --insert-bounding: insertion overlap check on bounding spheres, not the clumps' spheres\n";
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << usage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "heap") return spudsim::bench::heap_main(args);
  } catch (const std::exception& e) {
    std::cerr << "spudsim_bench " << command << ": " << e.what() << "\n";
    return 1;
  }
  std::cerr << "spudsim_bench: unknown benchmark '" << command << "'\n" << usage;
  return 2;
}
