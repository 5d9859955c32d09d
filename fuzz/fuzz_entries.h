#pragma once
// One entry per input format a user hands spudsim, each taking arbitrary bytes. The libFuzzer targets
// (fuzz/targets/) call them, and so does the test suite on every committed regression input
// (tests/io/fuzz_regressions_test.cpp), so a crash found once stays fixed in every build.
//
// An entry returns normally when the input is read or refused with the format's own error (SceneError,
// CheckpointError, MeshError, Hdf5Error): that is the contract. Any other exception escapes, and the fuzzer
// reports it as a crash, as it does a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

namespace spudsim::fuzz {

// A scene file. Leading lines "#set key=value" are --set overrides. The file is written into a scratch
// copy of the repository's layout (scenes/x/ next to a link to models/), so shipped scenes' mesh paths resolve.
void scene_input(const std::uint8_t* data, std::size_t size);
// A diagnosis measurements file.
void measurements_input(const std::uint8_t* data, std::size_t size);
// A checkpoint file, decoded and, when it decodes, restored into a small fixed scene's World.
void checkpoint_input(const std::uint8_t* data, std::size_t size);
// A mesh file: the first byte picks the extension (obj, stl, ply), the rest is the file.
void mesh_input(const std::uint8_t* data, std::size_t size);
// A results file, opened and every part of it read.
void results_input(const std::uint8_t* data, std::size_t size);

// The scratch folder the entries write their files into (made once per process).
const std::string& scratch_dir();

}  // namespace spudsim::fuzz
