#pragma once
// spudsim_bench: benchmark scenes, one subcommand each (bench_main.cpp dispatches).
#include <string>
#include <vector>

namespace spudsim::bench {

// `spudsim_bench heap [--settle S] [--time T] [--json] [--seed N] [--margin M] [--insert-bounding]`: the LIGGGHTS
// heap_ms.in scene (310 ten-sphere clumps settled in a 0.4 x 0.4 m steel box). Returns the exit code.
int heap_main(const std::vector<std::string>& args);

// `spudsim_bench bridging SCENE [--spoons 40] [--rng 1] [--set key=value]... [-v]`: one seed dropped onto
// each spoon low on the rising run of the scene's device, no bed; prints how many are delivered and
// where on the chain the others left their spoons (bridging_bench.cpp).
int bridging_main(const std::vector<std::string>& args);

// `spudsim_bench passage-trace SCENE [--from 5] [--set key=value]...`: the whole run, each spoon passage
// counted at probes from below sprocket I, round it and along the top run (passage_trace_bench.cpp).
int passage_trace_main(const std::vector<std::string>& args);

}  // namespace spudsim::bench
