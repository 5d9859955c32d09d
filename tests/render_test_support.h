#pragma once
// Helpers shared by the rendering and plotting tests (render_*_test.cpp, plot_test.cpp): a real results
// file from a tiny scene written inline, file bytes, pixels, and a shell command's output.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "render/frames/image.h"
#include "render/render_error.h"
#include "run/runner.h"
#include "test_support.h"

namespace spudsim {

// Runs the scene `yaml` (written to dir/name.yaml) to its end with the real writer; returns results.h5.
inline std::string run_inline_scene(const std::filesystem::path& dir, const std::string& name, const std::string& yaml,
                                    const std::vector<std::string>& overrides = {}) {
  const Scene scene = load_scene(write_file(dir, name + ".yaml", yaml), overrides);
  RunOptions options;
  options.out_dir = (dir / (name + "_run")).string();
  options.on_message = [](const std::string&) {};
  return run_scene(scene, options).results_path;
}

inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct Pixel {
  int r, g, b;
};
inline Pixel pixel(const Image& image, int x, int y) {
  const std::uint8_t* p = &image.rgba[image.at(x, y)];
  return {p[0], p[1], p[2]};
}
inline bool is_white(const Pixel& p) { return p.r == 255 && p.g == 255 && p.b == 255; }

// Whether any pixel within `reach` pixels of (x, y) (a square, clipped to the image) satisfies `test`:
// a one-pixel line may land on either side of the row its centre line grazes.
template <class Test>
bool any_near(const Image& image, double x, double y, int reach, Test test) {
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const int px = int(x) + dx, py = int(y) + dy;
      if (px >= 0 && py >= 0 && px < image.width && py < image.height && test(pixel(image, px, py))) return true;
    }
  return false;
}

// The message of the RenderError `f()` throws; "no error" when it throws none.
template <class F>
std::string render_error_of(F f) {
  try {
    f();
  } catch (const RenderError& e) {
    return e.what();
  }
  return "no error";
}

// The standard output of a shell command (its stderr too with "2>&1" in it); empty when it cannot run.
inline std::string command_output(const std::string& command) {
  std::string out;
  if (std::FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
    pclose(pipe);
  }
  return out;
}

}  // namespace spudsim
