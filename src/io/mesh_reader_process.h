#pragma once
// A child process that reads mesh files for this process, so that a crash or an endless read inside a
// library (assimp's readers crash on some malformed files, and its code is not ours to fix) becomes a
// MeshError naming the file while the caller and its output survive.
//
// The child is forked at the first read and kept: later reads are a request and a reply on a socket,
// about a millisecond instead of a fork each (a fork of a sanitizer build costs tens of milliseconds,
// which held the mesh fuzzer to 18-45 inputs a second). A child that crashed or overran its deadline is
// killed and reaped, and the next read forks a fresh one. The child ends when its parent does.
#include <sys/types.h>

#include <string>

#include "core/kinematic_part.h"

namespace spudsim {

// The reader the child runs (it travels with each request: the child is a fork of this image): throws
// MeshError (or any std::exception) for a file it refuses.
using MeshFileReader = TriangleMesh (*)(const std::string& path, double metres_per_unit);

// Reads `path` with `read` in the child, within `deadline_seconds`. Throws MeshError naming the path when
// the reader refuses the file (its message), crashes (the signal), or does not finish in time.
// Thread-safe: reads are taken one at a time.
TriangleMesh read_in_child(const std::string& path, double metres_per_unit, MeshFileReader read, int deadline_seconds);

// The running child's process id, or -1 when none runs (for tests).
pid_t mesh_reader_pid();

}  // namespace spudsim
