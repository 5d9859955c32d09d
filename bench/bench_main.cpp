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
      "         --insert-bounding: insertion overlap check on bounding spheres, not the clumps' spheres\n"
      "usage: spudsim_bench bridging SCENE [--spoons 40] [--rng 1] [--set key=value]... [-v]\n"
      "  bridging  the single-seed bench of a device scene: no bed, one seed dropped onto each spoon low\n"
      "            on the rising run; how many are delivered, and where on the chain the rest were lost\n"
      "usage: spudsim_bench passage-trace SCENE [--from 5] [--set key=value]...\n"
      "  passage-trace  the scene's whole run; what each spoon holds at probes below, round and past\n"
      "                 sprocket I, over the passages collected after --from s\n";
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << usage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "heap") return spudsim::bench::heap_main(args);
    if (command == "bridging") return spudsim::bench::bridging_main(args);
    if (command == "passage-trace") return spudsim::bench::passage_trace_main(args);
  } catch (const std::exception& e) {
    std::cerr << "spudsim_bench " << command << ": " << e.what() << "\n";
    return 1;
  }
  std::cerr << "spudsim_bench: unknown benchmark '" << command << "'\n" << usage;
  return 2;
}
