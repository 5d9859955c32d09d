#pragma once
// SIGINT/SIGTERM -> a flag the run loop polls after each step, so a stopped run ends with whole results
// frames, a closed file and a checkpoint instead of dying mid-write.
#include <csignal>

namespace spudsim {

// The number of the stop signal received, 0 until then.
extern volatile std::sig_atomic_t g_stop_signal;

// Installs the handlers (one-shot: a second Ctrl-C terminates at once, in case a step hangs).
void install_stop_handlers();

}  // namespace spudsim
