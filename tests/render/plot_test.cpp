// `spudsim plot` (render/plots/plots.h, plot_script.h): the paper's baseline scene run for 0.6 s with two
// potatoes (its /device series: activity and clearing samples, two spoon passages) plotted by the real
// gnuplot into PNGs of the requested size that are not one flat colour; the script's text; a sweep
// folder's runs by level; and the errors (no /device, gnuplot missing or failing, labels). These need
// gnuplot (setup.sh installs the Debian package gnuplot-nox), so they fail without it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "io/hdf5_handle.h"
#include "render/frames/png_reader.h"
#include "render/plots/plot_script.h"
#include "render/plots/plots.h"
#include "render/render_error.h"
#include "render_test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// One short metering run for every test of this file (0.4 s here).
const std::string& metering_results() {
  static const std::string path = [] {
    const fs::path dir = fs::temp_directory_path() / ("spudsim_plot_fixture_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const Scene scene = load_scene(std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml",
                                   {"fill[0].count=2", "simulation.duration=0.6"});
    RunOptions options;
    options.out_dir = dir.string();
    options.on_message = [](const std::string&) {};
    return run_scene(scene, options).results_path;
  }();
  return path;
}

std::string plot_error(const PlotRequest& r) {
  return render_error_of([&] { render_plots(r, [](const std::string&) {}); });
}

// Pixels that differ from the top-left one: a drawn figure has axes, text and lines on its background.
std::size_t other_pixels(const Image& image) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    n += image.rgba[i] != image.rgba[0] || image.rgba[i + 1] != image.rgba[1] || image.rgba[i + 2] != image.rgba[2];
  return n;
}

TEST(PlotFigures, FourPngsOfTheRequestedSizeFromTwoRuns) {
  const fs::path dir = temp_dir();
  const std::string before = file_bytes(metering_results());
  PlotRequest r;
  r.inputs = {metering_results(), metering_results()};
  r.labels = {"RF 0.01", "RF 'x'"};
  r.out_dir = (dir / "plots").string();
  r.width = 480;
  r.height = 300;
  const std::vector<std::string> written = render_plots(r, [](const std::string&) {});
  ASSERT_EQ(written.size(), 4u);
  for (const char* name :
       {"zone_velocity.png", "zone_angular_velocity.png", "seeds_per_large_spoon.png", "clearing.png"})
    EXPECT_THAT(written, ::testing::Contains((fs::absolute(r.out_dir) / name).string()));
  for (const std::string& png : written) {
    const Image image = read_png(png);
    EXPECT_EQ(image.width, 480) << png;
    EXPECT_EQ(image.height, 300) << png;
    EXPECT_GT(other_pixels(image), 2000u) << png;
  }
  const std::string script = file_bytes((dir / "plots" / "plots.gp").string());
  EXPECT_THAT(script, HasSubstr("set xlabel 'time (s)'"));
  EXPECT_THAT(script, HasSubstr("set ylabel 'mean velocity (m/s)'"));
  EXPECT_THAT(script, HasSubstr("title 'RF 0.01'"));
  EXPECT_THAT(script, HasSubstr("title 'RF ''x'''"));  // gnuplot's quote in a quoted string
  EXPECT_TRUE(fs::exists(dir / "plots" / "data" / "1" / "passages.csv"));
  EXPECT_EQ(file_bytes(metering_results()), before);  // read only
}

TEST(PlotFigures, ScriptNamesAxesColumnsAndColours) {
  const std::vector<PlotFigure> figures = paper_figures();
  ASSERT_EQ(figures.size(), 4u);
  EXPECT_EQ(figures[2].csv, "passages.csv");
  const std::string s = gnuplot_script({figures[2]}, {{{"/d/0", "a", 0}, {"/d/1", "", 0}}}, "/out", 640, 400);
  EXPECT_THAT(s, HasSubstr("set terminal pngcairo size 640,400"));
  EXPECT_THAT(s, HasSubstr("set output '/out/seeds_per_large_spoon.png'"));
  EXPECT_THAT(s, HasSubstr("'/d/0/passages.csv' skip 1 using 4:($5 >= 0 ? $5 : NaN)"));
  EXPECT_THAT(s, HasSubstr("lc rgb '#4e79a7' title 'a'"));  // palette colour 0, as the frames' shapes
  EXPECT_THAT(s, HasSubstr("lc rgb '#4e79a7' notitle"));    // a replicate of the same level
  EXPECT_THAT(s, HasSubstr("set xlabel 'collect time (s)'"));
}

TEST(PlotFigures, SweepFolderGivesItsFinishedRunsByLevel) {
  const fs::path dir = temp_dir();
  const fs::path sweep = dir / "sweep";
  for (const std::string run :
       {"rolling_friction=0.01/seed1", "rolling_friction=0.01/seed2", "rolling_friction=0.12/seed1"}) {
    fs::create_directories(sweep / run);
    write_file(sweep / run, "results.h5", "");
  }
  write_file(sweep, "sweep.json", R"({"parameter": "interactions[0].rolling_friction", "values": ["0.01", "0.12"],
    "jobs": [{"value": "0.01", "seed": 1, "status": "ok"}, {"value": "0.01", "seed": 2, "status": "ok"},
             {"value": "0.12", "seed": 1, "status": "ok"}, {"value": "0.12", "seed": 2, "status": "failed"}]})");
  PlotRequest r;
  r.inputs = {sweep.string()};
  const std::vector<PlotInput> in = plot_inputs(r);
  ASSERT_EQ(in.size(), 3u);
  EXPECT_EQ(in[0].results, (sweep / "rolling_friction=0.01" / "seed1" / "results.h5").string());
  EXPECT_EQ(in[0].label, "rolling_friction = 0.01");
  EXPECT_EQ(in[1].label, "");  // the second replicate: same colour, no second legend entry
  EXPECT_EQ(in[1].colour, 0);
  EXPECT_EQ(in[2].label, "rolling_friction = 0.12");
  EXPECT_EQ(in[2].colour, 1);
  r.labels = {"RF 0.01", "RF 0.12"};
  EXPECT_EQ(plot_inputs(r)[2].label, "RF 0.12");
  r.labels = {"only one"};
  EXPECT_THAT(plot_error(r), HasSubstr("--labels: 1 labels for a sweep of 2 values"));
}

TEST(PlotFigures, ErrorsNameTheFileTheToolAndItsPackage) {
  const fs::path dir = temp_dir();
  PlotRequest r;
  r.out_dir = (dir / "plots").string();
  r.inputs = {(dir / "none.h5").string()};
  EXPECT_THAT(plot_error(r), HasSubstr(r.inputs[0] + ": no such file"));
  {  // an HDF5 file without /device: not a metering run
    silence_hdf5_errors();
    const std::string path = (dir / "plain.h5").string();
    H5Id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + path);
    r.inputs = {path};
    EXPECT_THAT(plot_error(r), HasSubstr(path + ": no /device group (not a metering run)"));
  }
  r.inputs = {metering_results()};
  r.labels = {"a", "b"};
  EXPECT_THAT(plot_error(r), HasSubstr("--labels: 2 labels for 1 results files"));
  r.labels = {};
  r.gnuplot = "spudsim-no-such-gnuplot";
  EXPECT_THAT(plot_error(r), HasSubstr("spudsim-no-such-gnuplot not found: spudsim plot needs this command to draw "
                                       "the figures; install the Debian package gnuplot-nox"));
  const std::string fake = write_file(dir, "fake_gnuplot", "#!/bin/sh\necho 'line 3: unknown terminal' >&2\nexit 2\n");
  fs::permissions(fake, fs::perms::owner_all);
  r.gnuplot = fake;
  const std::string failed = plot_error(r);
  EXPECT_THAT(failed, HasSubstr("failed on " + (fs::absolute(r.out_dir) / "plots.gp").string() + " (exit status 2)"));
  EXPECT_THAT(failed, HasSubstr("line 3: unknown terminal"));
}

}  // namespace
}  // namespace spudsim
