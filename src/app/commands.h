#pragma once
// The subcommands of the spudsim executable; main.cpp only parses the command line and dispatches.
#include <string>
#include <vector>

namespace spudsim {

struct RunArguments {
  std::string scene;                    // scene file
  std::string out;                      // output folder; empty: out/<scene name>/
  std::vector<std::string> overrides;   // --set key=value
  std::string restart;                  // --restart CHECKPOINT
  bool quiet = false;
};

// Returns the process exit status: 0 done, 1 failed, 2 bad scene, 128 + signal when stopped by a signal.
int run_command(const RunArguments& args);
// 0 when every verification case passes; 1 when one fails or none are built in.
int verify_command();

}  // namespace spudsim
