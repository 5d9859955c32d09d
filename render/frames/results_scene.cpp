#include "render/frames/results_scene.h"

#include <yaml-cpp/yaml.h>

#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <fstream>

#include "io/scene_overrides.h"
#include "render/render_error.h"

namespace spudsim {

namespace fs = std::filesystem;

namespace {

// Every `file:` scalar of the document made absolute against `folder`. The schema's only paths are
// mesh files (of parts, templates and the spoons), all relative to the scene file's folder.
void make_files_absolute(YAML::Node node, const fs::path& folder) {
  if (node.IsSequence()) {
    for (YAML::Node child : node) make_files_absolute(child, folder);
  } else if (node.IsMap()) {
    for (auto entry : node) {
      YAML::Node value = entry.second;  // a handle: assigning to it changes the document
      if (entry.first.IsScalar() && entry.first.Scalar() == "file" && value.IsScalar()) {
        if (fs::path(value.Scalar()).is_relative()) value = (folder / value.Scalar()).lexically_normal().string();
      } else {
        make_files_absolute(value, folder);
      }
    }
  }
}

// A folder of our own under the system's temporary one, removed with everything in it on leaving.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    static std::atomic<int> count{0};
    path_ =
        fs::temp_directory_path() / ("spudsim_render_" + std::to_string(::getpid()) + "_" + std::to_string(count++));
    fs::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// `text` with every occurrence of `from` replaced by `to`: a loader's message names the copy, the user
// knows the original.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace

bool has_device_section(const StoredScene& stored) {
  try {
    const YAML::Node root = YAML::Load(stored.text);
    return root.IsMap() && root["device"].IsDefined();
  } catch (const YAML::Exception&) {
    return false;
  }
}

Scene rebuild_scene(const StoredScene& stored) {
  const std::string name = stored.file.empty() ? std::string("the run's scene") : stored.file;
  if (stored.text.empty()) throw RenderError(name + ": the results file keeps no scene text (scene_text)");
  std::string copy;  // the temporary copy's path, once there is one
  try {
    const TemporaryFolder folder;
    // Named as the original, so the rebuilt scene's name (its file stem) is the run's.
    copy = (folder.path() / fs::path(stored.file.empty() ? "scene.yaml" : stored.file).filename()).string();
    // The overrides go in before the paths are made absolute: an override may name a mesh file too.
    YAML::Node root = YAML::Load(stored.text);
    SceneSource source{stored.file, {}};
    apply_overrides(root, stored.overrides, source);
    const fs::path dir = fs::path(stored.file).parent_path();
    make_files_absolute(root, dir.empty() ? fs::current_path() : fs::absolute(dir));
    std::ofstream(copy) << YAML::Dump(root) << "\n";
    return load_scene(copy);
  } catch (const std::exception& e) {  // SceneError, YAML's, the file system's
    const std::string what = copy.empty() ? std::string(e.what()) : replaced(e.what(), copy, name);
    // The likeliest cause of a missing mesh with a relative scene_file: rendering from another folder.
    const std::string hint = fs::path(stored.file).is_relative()
                                 ? " (" + name + " is relative to the folder the run ran in: render from there)"
                                 : "";
    throw RenderError((what.find(name) == std::string::npos ? name + ": " + what : what) + hint);
  }
}

}  // namespace spudsim
