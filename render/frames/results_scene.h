#pragma once
// The scene a run was made from, rebuilt from the copy its results file keeps (StoredScene), for what
// the file itself does not hold: the potatoes' surface meshes and the chain. load_scene reads a file, so
// the text goes through a temporary copy; its relative mesh paths are first made absolute against the
// original scene file's folder, where load_scene resolved them for the run (that folder is taken from
// the current directory when scene_file is relative, as the run took it). The results file is never
// written, and the copy is removed.
#include "io/scene.h"
#include "render/frames/results_frames.h"

namespace spudsim {

// Whether `stored` has a `device:` section (a metering run, whose chain can be drawn). False for a file
// without scene text or with text that is not YAML (rebuild_scene then says why).
bool has_device_section(const StoredScene& stored);

// `stored` loaded as load_scene(file, overrides) loaded it for the run. The Scene's `file` and `text` are
// the removed copy's (its paths absolute, the overrides applied; `overrides` empty). Throws RenderError
// naming the scene file and why: no scene text kept, a mesh file no longer where the scene says, any
// other SceneError (naming the original file, not the temporary copy).
Scene rebuild_scene(const StoredScene& stored);

}  // namespace spudsim
