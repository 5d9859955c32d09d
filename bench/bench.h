#pragma once
// spudsim_bench: benchmark scenes, one subcommand each (bench_main.cpp dispatches).
#include <string>
#include <vector>

namespace spudsim::bench {

// `spudsim_bench heap [--settle S] [--time T] [--json] [--seed N] [--margin M] [--insert-bounding]`: the LIGGGHTS
// heap_ms.in scene (310 ten-sphere clumps settled in a 0.4 x 0.4 m steel box). Returns the exit code.
int heap_main(const std::vector<std::string>& args);

}  // namespace spudsim::bench
