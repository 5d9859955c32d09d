// Results files: frames with values and units, the header, and readability after a run stops part way.
#include "io/results_writer.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/version.h"
#include "run/runner.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

const char* kScene = R"(materials: paper_table4
templates:
  pair: {material: potato, unit: mm, spheres: [[-10, 0, 0, 10], [10, 0, 0, 10]]}
parts:
  - {name: floor, material: steel, mesh: {rectangle: {size: [0.2, 0.2]}}}
particles:
  - {template: pair, position: [0, 0, 0.02], velocity: [0.1, 0, -0.5], angular_velocity: [0, 0, 3]}
  - {template: pair, position: [0.05, 0, 0.05], rotation_deg: {axis: [0, 1, 0], angle: 30}}
simulation: {dt: 1.0e-5, duration: 0.01, output_interval: 0.002, seed: 5}
)";

Scene load(const std::filesystem::path& dir, const std::string& extra = "") {
  const std::string path = (dir / "pairs.yaml").string();
  std::ofstream(path) << kScene << extra;
  return load_scene(path);
}

H5Id open_read(const std::string& path) {
  silence_hdf5_errors();
  return H5Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path);
}

std::string units_of(hid_t group, const std::string& dataset) {
  const H5Id set(H5Dopen2(group, dataset.c_str(), H5P_DEFAULT), H5Dclose, "open " + dataset);
  return read_string_attribute(set.get(), "units");
}

TEST(ResultsWriter, ThreeFramesWithValuesAndUnits) {
  const auto dir = temp_dir();
  const Scene scene = load(dir);
  Simulation sim = Simulation::from_scene(scene);
  const std::string path = (dir / "results.h5").string();
  std::vector<ParticleState> saved;
  std::vector<double> times;
  {
    ResultsWriter w = ResultsWriter::create(path, scene);
    for (int frame = 0; frame < 3; ++frame) {
      if (frame > 0)
        for (int i = 0; i < 100; ++i) sim.world().step();
      w.write_frame(sim.world());
      saved.push_back(sim.world().particles());
      times.push_back(sim.world().time());
    }
    EXPECT_EQ(w.frames(), 3u);
  }

  const H5Id file = open_read(path);
  EXPECT_EQ(read_string_attribute(file.get(), "scene_file"), scene.file);
  EXPECT_EQ(read_string_attribute(file.get(), "scene_text"), scene.text);
  EXPECT_EQ(read_string_attribute(file.get(), "spudsim_version"), kVersion);
  EXPECT_EQ(read_double_attribute(file.get(), "dt"), 1.0e-5);
  EXPECT_EQ(read_uint64_attribute(file.get(), "seed"), 5u);
  EXPECT_EQ(read_uint64_attribute(file.get(), "scene_hash"), scene.hash);

  const H5Id tmpl = open_group(file.get(), "templates/0");
  EXPECT_EQ(read_string_attribute(tmpl.get(), "name"), "pair");
  EXPECT_EQ(read_doubles(tmpl.get(), "radius"), (std::vector<double>{0.01, 0.01}));
  EXPECT_EQ(read_doubles(tmpl.get(), "mass").at(0), scene.model.templates[0].mass);
  EXPECT_EQ(read_doubles(tmpl.get(), "principal_inertia").at(2), scene.model.templates[0].principal_inertia.z());
  EXPECT_EQ(units_of(tmpl.get(), "principal_inertia"), "kg m^2");
  EXPECT_EQ(dataset_dims(tmpl.get(), "offset"), (std::vector<hsize_t>{2, 3}));
  const H5Id part = open_group(file.get(), "parts/0");
  EXPECT_EQ(read_string_attribute(part.get(), "name"), "floor");
  EXPECT_EQ(dataset_dims(part.get(), "triangles"), (std::vector<hsize_t>{2, 3}));

  const H5Id frames = open_group(file.get(), "frames");
  EXPECT_EQ(member_names(frames.get()), (std::vector<std::string>{"000000", "000001", "000002"}));
  for (int f = 0; f < 3; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const H5Id g = open_group(frames.get(), "00000" + std::to_string(f));
    const ParticleState& p = saved[std::size_t(f)];
    EXPECT_EQ(read_doubles(g.get(), "time").at(0), times[std::size_t(f)]);
    EXPECT_EQ(read_uint64s(g.get(), "step").at(0), std::uint64_t(100 * f));
    EXPECT_EQ(read_uint64s(g.get(), "id"), (std::vector<std::uint64_t>{0, 1}));
    EXPECT_EQ(dataset_dims(g.get(), "position"), (std::vector<hsize_t>{2, 3}));
    EXPECT_EQ(dataset_dims(g.get(), "orientation"), (std::vector<hsize_t>{2, 4}));
    const std::vector<double> x = read_doubles(g.get(), "position");
    const std::vector<double> q = read_doubles(g.get(), "orientation");
    const std::vector<double> v = read_doubles(g.get(), "velocity");
    const std::vector<double> w = read_doubles(g.get(), "angular_velocity");
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(x[3 * i + k], p.position[i][int(k)]);
        EXPECT_EQ(v[3 * i + k], p.velocity[i][int(k)]);
        EXPECT_EQ(w[3 * i + k], p.angular_velocity[i][int(k)]);
      }
      EXPECT_EQ(q[4 * i + 0], p.orientation[i].w());  // w first
      EXPECT_EQ(q[4 * i + 1], p.orientation[i].x());
      EXPECT_EQ(q[4 * i + 3], p.orientation[i].z());
    }
    EXPECT_EQ(units_of(g.get(), "time"), "s");
    EXPECT_EQ(units_of(g.get(), "id"), "-");
    EXPECT_EQ(units_of(g.get(), "template_id"), "-");
    EXPECT_EQ(units_of(g.get(), "position"), "m");
    EXPECT_EQ(units_of(g.get(), "orientation"), "-");
    EXPECT_EQ(units_of(g.get(), "velocity"), "m/s");
    EXPECT_EQ(units_of(g.get(), "angular_velocity"), "rad/s");
    const H5Id parts = open_group(g.get(), "parts");
    EXPECT_EQ(units_of(parts.get(), "position"), "m");
    EXPECT_EQ(units_of(parts.get(), "force"), "N");
    EXPECT_EQ(units_of(parts.get(), "torque"), "N m");
  }
  // The particles moved between frames: the frames are not copies of one state.
  EXPECT_NE(saved[0].position[0].z(), saved[2].position[0].z());
}

TEST(ResultsWriter, FlushedFramesSurviveAProcessThatDies) {
  const auto dir = temp_dir();
  const Scene scene = load(dir);
  const std::string path = (dir / "results.h5").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child writes two frames, then dies without closing the file (as a killed run would).
    Simulation sim = Simulation::from_scene(scene);
    ResultsWriter w = ResultsWriter::create(path, scene);
    w.write_frame(sim.world());
    for (int i = 0; i < 50; ++i) sim.world().step();
    w.write_frame(sim.world());
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);

  const H5Id file = open_read(path);
  const H5Id frames = open_group(file.get(), "frames");
  EXPECT_EQ(member_names(frames.get()).size(), 2u);
  const H5Id last = open_group(frames.get(), "000001");
  EXPECT_EQ(read_uint64s(last.get(), "step").at(0), 50u);
  EXPECT_EQ(read_doubles(last.get(), "position").size(), 6u);
}

TEST(ResultsWriter, ReopenDropsFramesAfterTheCheckpointStep) {
  const auto dir = temp_dir();
  const Scene scene = load(dir);
  Simulation sim = Simulation::from_scene(scene);
  const std::string path = (dir / "results.h5").string();
  {
    ResultsWriter w = ResultsWriter::create(path, scene);
    for (int f = 0; f < 4; ++f) {
      for (int i = 0; i < (f == 0 ? 0 : 10); ++i) sim.world().step();
      w.write_frame(sim.world());  // steps 0, 10, 20, 30
    }
  }
  {
    ResultsWriter w = ResultsWriter::reopen(path, scene, 15);
    EXPECT_EQ(w.frames(), 2u);  // steps 0 and 10 kept
    w.write_frame(sim.world());
  }
  const H5Id file = open_read(path);
  const H5Id frames = open_group(file.get(), "frames");
  EXPECT_EQ(member_names(frames.get()), (std::vector<std::string>{"000000", "000001", "000002"}));
  const H5Id g = open_group(frames.get(), "000002");
  EXPECT_EQ(read_uint64s(g.get(), "step").at(0), 30u);
}

TEST(ResultsWriter, ReopenDropsAnIncompleteFrame) {
  const auto dir = temp_dir();
  const Scene scene = load(dir);
  Simulation sim = Simulation::from_scene(scene);
  const std::string path = (dir / "results.h5").string();
  {
    ResultsWriter w = ResultsWriter::create(path, scene);
    w.write_frame(sim.world());
  }
  {
    // A frame cut short before its `step` dataset (written last), as a killed writer could leave it.
    H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open");
    const double t = 1.0;
    const H5Id partial = create_group(file.get(), "frames/000001");
    write_doubles(partial.get(), "time", &t, {}, "s");
  }
  ResultsWriter w = ResultsWriter::reopen(path, scene, 1000);
  EXPECT_EQ(w.frames(), 1u);
}

TEST(ResultsWriter, ReopenRefusesResultsOfAnotherScene) {
  const auto dir = temp_dir();
  const Scene scene = load(dir);
  const std::string path = (dir / "results.h5").string();
  ResultsWriter::create(path, scene).close();
  const Scene other = load(dir, "# same text plus a comment, and a different seed:\n");
  Scene changed = other;
  changed.hash ^= 1;
  EXPECT_THROW(ResultsWriter::reopen(path, changed, 0), Hdf5Error);
  EXPECT_NO_THROW(ResultsWriter::reopen(path, other, 0));
}

// The datasets added within layout 1 for the pictures: their shapes and units, only where they apply, and
// the chain's joints in frames written after a reopen too.
TEST(ResultsWriter, SurfacesMovesZonesAndChainJointsWithTheirUnits) {
  const auto dir = temp_dir();
  {  // No device, spheres only: no surfaces, zones or joints; the floor's moves is 0.
    const Scene scene = load(dir);
    const std::string path = (dir / "plain.h5").string();
    {
      Simulation sim = Simulation::from_scene(scene);
      ResultsWriter w = ResultsWriter::create(path, scene);
      w.write_frame(sim.world());
    }
    const H5Id file = open_read(path);
    EXPECT_FALSE(link_exists(file.get(), "sensor_zones"));
    EXPECT_FALSE(link_exists(file.get(), "templates/0/surface_vertices"));
    EXPECT_FALSE(link_exists(file.get(), "frames/000000/chain_joints"));
    const H5Id part = open_group(file.get(), "parts/0");
    EXPECT_EQ(read_doubles(part.get(), "moves"), (std::vector<double>{0}));
    EXPECT_EQ(dataset_dims(part.get(), "moves"), (std::vector<hsize_t>{}));
    EXPECT_EQ(units_of(part.get(), "moves"), "-");
  }
  const std::string path = (dir / "metering.yaml").string();
  std::ofstream(path) << "materials: {builtin: paper_table4}\n"
                         "templates:\n"
                         "  oval: {material: potato, shape: oval, fill: {spheres: 3, cell: 0.004}}\n"
                         "device: {spoons: {material: plastic}}\n"
                         "simulation: {dt: 5.0e-5, duration: 0.002, output_interval: 0.001}\n";
  const Scene scene = load_scene(path);
  const std::string results = (dir / "metering.h5").string();
  Simulation sim = Simulation::from_scene(scene);
  {
    ResultsWriter w = ResultsWriter::create(results, scene);
    w.write_frame(sim.world());
  }
  for (int i = 0; i < 10; ++i) sim.world().step();
  {
    ResultsWriter w = ResultsWriter::reopen(results, scene, 0);
    w.write_frame(sim.world());
  }
  const H5Id file = open_read(results);
  const H5Id tmpl = open_group(file.get(), "templates/0");
  const std::vector<hsize_t> v = dataset_dims(tmpl.get(), "surface_vertices");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_GT(v[0], 100u);
  EXPECT_EQ(v[1], 3u);
  EXPECT_EQ(dataset_dims(tmpl.get(), "surface_triangles").at(1), 3u);
  EXPECT_EQ(units_of(tmpl.get(), "surface_vertices"), "m");
  EXPECT_EQ(units_of(tmpl.get(), "surface_triangles"), "-");
  const H5Id spoon = open_group(file.get(), "parts/0");  // spoon_00: the scene has no other parts
  EXPECT_EQ(read_string_attribute(spoon.get(), "name"), "spoon_00");
  EXPECT_EQ(read_doubles(spoon.get(), "moves"), (std::vector<double>{1}));
  const H5Id zones = open_group(file.get(), "sensor_zones");
  EXPECT_EQ(member_names(zones.get()), (std::vector<std::string>{"0", "1", "2"}));
  const H5Id zone = open_group(zones.get(), "2");
  EXPECT_EQ(read_string_attribute(zone.get(), "name"), "bulk_density_zone");
  EXPECT_EQ(read_doubles(zone.get(), "lo"),
            (std::vector<double>{scene.sensors.bulk_density_zone.lo.x(), scene.sensors.bulk_density_zone.lo.y(),
                                 scene.sensors.bulk_density_zone.lo.z()}));
  EXPECT_EQ(units_of(zone.get(), "hi"), "m");
  for (const char* frame : {"frames/000000", "frames/000001"}) {
    SCOPED_TRACE(frame);
    const H5Id g = open_group(file.get(), frame);
    EXPECT_EQ(dataset_dims(g.get(), "chain_joints"), (std::vector<hsize_t>{72, 3}));
    EXPECT_EQ(units_of(g.get(), "chain_joints"), "m");
  }
}

TEST(ResultsWriter, SceneTextLargerThan64KiB) {
  const auto dir = temp_dir();
  const Scene scene = load(dir, "# " + std::string(100000, 'x') + "\n");
  const std::string path = (dir / "results.h5").string();
  ResultsWriter::create(path, scene).close();
  const H5Id file = open_read(path);
  EXPECT_EQ(read_string_attribute(file.get(), "scene_text"), scene.text);
}

TEST(ResultsRunner, StopRequestLeavesWholeFramesAClosedFileAndACheckpoint) {
  const auto dir = temp_dir();
  const Scene scene = load(dir);
  volatile std::sig_atomic_t stop = 0;
  RunOptions options;
  options.out_dir = (dir / "out").string();
  options.stop = &stop;
  options.on_step = [&](const RunProgress& p) {
    if (p.world.step_count() == 450) stop = SIGTERM;
  };
  const RunSummary s = run_scene(scene, options);
  EXPECT_TRUE(s.interrupted);
  EXPECT_EQ(s.last_step, 450u);
  EXPECT_EQ(s.frames, 3u);  // steps 0, 200, 400
  const H5Id file = open_read(s.results_path);
  const H5Id frames = open_group(file.get(), "frames");
  EXPECT_EQ(member_names(frames.get()).size(), 3u);
  EXPECT_TRUE(std::filesystem::exists(s.checkpoint_path));
}

}  // namespace
}  // namespace spudsim
