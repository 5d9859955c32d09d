// ResultsReader (io/results_reader.h): a file the writer made read back value for value (header, templates,
// parts, frames and their parts, /impacts), /device series as write_device_group lays them out, the datasets
// added within layout 1 (surfaces, parts' moves, sensor zones, chain joints) and a file without them, the
// layout version (a newer one refused, none read as 1), and the files it refuses, each naming the path.
#include "io/results_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "device/chain_joints.h"
#include "device/potato_shapes.h"
#include "io/results_writer.h"
#include "io/template_surfaces.h"
#include "io/version.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const char* kScene = R"(materials: paper_table4
templates:
  pair: {material: potato, unit: mm, spheres: [[-10, 0, 0, 10], [10, 0, 0, 10]]}
  ball: {material: potato, spheres: [[0, 0, 0, 0.012]]}
parts:
  - {name: floor, material: steel, mesh: {rectangle: {size: [0.2, 0.2]}}}
  - name: tilting
    material: steel
    mesh: {box: {lo: [-0.02, -0.02, -0.01], hi: [0.02, 0.02, 0]}}
    pose: {position: [0.3, 0, 0]}
    motion: {type: rotating, pivot: [0.3, 0, 0], axis: [1, 0, 0], rate: 2.0}
particles:
  - {template: pair, position: [0, 0, 0.02], velocity: [0.1, 0, -0.5], angular_velocity: [0, 0, 3]}
  - {template: ball, position: [0.05, 0, 0.05], rotation_deg: {axis: [0, 1, 0], angle: 30}}
  - {template: pair, position: [-0.05, 0.03, 0.04], velocity: [0, 0.2, 0]}
simulation: {dt: 1.0e-5, duration: 0.01, output_interval: 0.002, seed: 5}
)";

Scene load(const fs::path& dir, const std::vector<std::string>& overrides = {}) {
  const std::string path = (dir / "pairs.yaml").string();
  std::ofstream(path) << kScene;
  return load_scene(path, overrides);
}

// What the writer was given at each frame.
struct Written {
  std::vector<ParticleState> particles;
  std::vector<std::vector<PartState>> parts;
  std::vector<double> times;
};

// Three frames 100 steps apart, then /impacts from `impacts`.
Written write_run(const std::string& path, const Scene& scene, const ImpactReport& impacts) {
  Simulation sim = Simulation::from_scene(scene);
  Written w;
  ResultsWriter writer = ResultsWriter::create(path, scene);
  for (int frame = 0; frame < 3; ++frame) {
    if (frame > 0)
      for (int i = 0; i < 100; ++i) sim.world().step();
    writer.write_frame(sim.world());
    w.particles.push_back(sim.world().particles());
    w.parts.push_back(sim.world().parts());
    w.times.push_back(sim.world().time());
  }
  writer.write_impacts(impacts);
  return w;
}

ImpactReport some_impacts() {
  ImpactReport r;
  r.speed_floor = 0.05;
  r.totals.push_back({3, 2, 1, 0.25, 0.375, 0.125, 1.5});
  r.totals.push_back({7, 1, 0, 0.5, 0.5, 0.0, 2.25});
  return r;
}

void expect_equal(const Vec3& a, const Vec3& b) {
  EXPECT_EQ(a.x(), b.x());
  EXPECT_EQ(a.y(), b.y());
  EXPECT_EQ(a.z(), b.z());
}

void expect_equal(const Quat& a, const Quat& b) { EXPECT_EQ(a.coeffs(), b.coeffs()); }

template <typename T>
void expect_all_equal(const std::vector<T>& a, const std::vector<T>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("entry " + std::to_string(i));
    expect_equal(a[i], b[i]);
  }
}

std::string reader_error(const std::string& path) {
  try {
    ResultsReader reader(path);
  } catch (const Hdf5Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no Hdf5Error for " << path;
  return "";
}

H5Id open_rw(const std::string& path) {
  silence_hdf5_errors();
  return H5Id(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open " + path);
}

TEST(ResultsReader, ReadsBackWhatTheWriterWrote) {
  const fs::path dir = temp_dir();
  const Scene scene = load(dir, {"simulation.seed=9", "simulation.duration=0.01"});
  const std::string path = (dir / "results.h5").string();
  const ImpactReport impacts = some_impacts();
  const Written w = write_run(path, scene, impacts);

  const ResultsReader reader(path);
  EXPECT_EQ(reader.path(), path);
  EXPECT_EQ(reader.layout_version(), 1u);

  const ResultsHeader h = reader.header();
  EXPECT_EQ(h.layout_version, kResultsLayoutVersion);
  EXPECT_EQ(h.format, "spudsim-results");
  EXPECT_EQ(h.spudsim_version, kVersion);
  EXPECT_EQ(h.scene_file, scene.file);
  EXPECT_EQ(h.scene_name, scene.name);
  EXPECT_EQ(h.scene_text, scene.text);
  EXPECT_EQ(h.overrides, scene.overrides);
  EXPECT_EQ(h.overrides.size(), 2u);
  EXPECT_EQ(h.scene_hash, scene.hash);
  EXPECT_EQ(h.seed, std::uint64_t(9));
  EXPECT_EQ(h.dt, 1.0e-5);
  EXPECT_EQ(h.duration, 0.01);
  EXPECT_EQ(h.output_interval, 0.002);

  ASSERT_TRUE(reader.has_templates());
  const std::vector<ResultsTemplate> templates = reader.templates();
  ASSERT_EQ(templates.size(), scene.model.templates.size());
  for (std::size_t k = 0; k < templates.size(); ++k) {
    SCOPED_TRACE("template " + std::to_string(k));
    const ClumpTemplate& t = scene.model.templates[k];
    EXPECT_EQ(templates[k].name, t.name);
    EXPECT_EQ(templates[k].material, "potato");
    ASSERT_EQ(templates[k].spheres.size(), t.spheres.size());
    for (std::size_t i = 0; i < t.spheres.size(); ++i) {
      expect_equal(templates[k].spheres[i].centre, t.spheres[i].centre);
      EXPECT_EQ(templates[k].spheres[i].radius, t.spheres[i].radius);
    }
    EXPECT_EQ(templates[k].mass, t.mass);
    EXPECT_EQ(templates[k].volume, t.volume);
    expect_equal(templates[k].principal_inertia, t.principal_inertia);
    EXPECT_TRUE(templates[k].surface.vertices.empty()) << "given as spheres: no surface";
  }

  const std::vector<ResultsPart> parts = reader.parts();
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(reader.part_names(), (std::vector<std::string>{"floor", "tilting"}));
  for (std::size_t k = 0; k < parts.size(); ++k) {
    SCOPED_TRACE("part " + std::to_string(k));
    const KinematicPart& p = scene.model.parts[k];
    EXPECT_EQ(parts[k].name, p.name);
    EXPECT_EQ(parts[k].material, "steel");
    expect_all_equal(parts[k].mesh.vertices, p.mesh.vertices);
    EXPECT_EQ(parts[k].mesh.triangles, p.mesh.triangles);
    EXPECT_EQ(parts[k].moves, std::optional<bool>(k == 1));  // the floor is static, `tilting` rotates
  }
  EXPECT_TRUE(reader.sensor_zones().empty()) << "no device: no zones";
  EXPECT_TRUE(reader.frame_chain_joints(0).empty()) << "no device: no chain";

  ASSERT_TRUE(reader.has_frames());
  ASSERT_EQ(reader.frame_count(), 3u);
  for (std::size_t f = 0; f < 3; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const ParticleState& p = w.particles[f];
    EXPECT_EQ(reader.frame_name(f), "00000" + std::to_string(f));
    EXPECT_TRUE(reader.frame_complete(f));
    EXPECT_EQ(reader.frame_time(f), w.times[f]);
    EXPECT_EQ(reader.frame_clumps(f), p.size());
    EXPECT_EQ(reader.frame_dataset(f, kFrameVelocity), "/frames/00000" + std::to_string(f) + "/velocity");
    const ClumpFrame c = reader.frame(f);
    EXPECT_EQ(c.time, w.times[f]);
    EXPECT_EQ(c.id, p.id);
    EXPECT_EQ(c.template_id, p.template_id);
    expect_all_equal(c.position, p.position);
    expect_all_equal(c.orientation, p.orientation);  // as stored: w, x, y, z, bit for bit
    expect_all_equal(c.velocity, p.velocity);
    expect_all_equal(c.angular_velocity, p.angular_velocity);

    const std::optional<PartsFrame> s = reader.frame_parts(f);
    ASSERT_TRUE(s.has_value());
    const std::vector<PartState>& expected = w.parts[f];
    ASSERT_EQ(s->position.size(), expected.size());
    ASSERT_EQ(s->orientation.size(), expected.size());
    ASSERT_EQ(s->force.size(), expected.size());
    ASSERT_EQ(s->torque.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      expect_equal(s->position[k], expected[k].pose.position);
      expect_equal(s->orientation[k], expected[k].pose.orientation);
      expect_equal(s->force[k], expected[k].force);
      expect_equal(s->torque[k], expected[k].torque);
    }
  }
  // The frames differ (not copies of one state), and the tilting part turned.
  EXPECT_NE(reader.frame(0).position[0].z(), reader.frame(2).position[0].z());
  EXPECT_NE(reader.frame_parts(0)->orientation[1].coeffs(), reader.frame_parts(2)->orientation[1].coeffs());

  // Only the fields asked for are read.
  const ClumpFrame some = reader.frame(1, kFramePosition | kFrameId);
  EXPECT_EQ(some.id, w.particles[1].id);
  EXPECT_EQ(some.position.size(), w.particles[1].size());
  EXPECT_TRUE(some.template_id.empty());
  EXPECT_TRUE(some.orientation.empty());
  EXPECT_TRUE(some.velocity.empty());
  EXPECT_TRUE(some.angular_velocity.empty());
  EXPECT_EQ(some.time, w.times[1]);

  ASSERT_TRUE(reader.has_impacts());
  const ImpactReport read = reader.impacts();
  EXPECT_EQ(read.speed_floor, impacts.speed_floor);
  ASSERT_EQ(read.totals.size(), impacts.totals.size());
  for (std::size_t i = 0; i < read.totals.size(); ++i) {
    const ImpactTotals &a = read.totals[i], &b = impacts.totals[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.impacts, b.impacts);
    EXPECT_EQ(a.part_impacts, b.part_impacts);
    EXPECT_EQ(a.max_energy, b.max_energy);
    EXPECT_EQ(a.total_energy, b.total_energy);
    EXPECT_EQ(a.part_energy, b.part_energy);
    EXPECT_EQ(a.max_speed, b.max_speed);
  }

  // No metering device: /device reads as absent and empty.
  EXPECT_FALSE(reader.has_device());
  EXPECT_FALSE(reader.activity().present);
  EXPECT_TRUE(reader.activity().time.empty());
  EXPECT_FALSE(reader.device_attributes().theoretical_spacing.has_value());
  EXPECT_FALSE(reader.loads().present);
}

// A metering scene with a filled `shape:` template (two size variants), a sphere template and a static
// floor besides the spoons.
const char* kMeteringScene = R"(materials: {builtin: paper_table4}
templates:
  oval: {material: potato, shape: oval, fill: {spheres: 3, cell: 0.004},
         size_sd: [0.004, 0.003, 0.002], size_variants: 2}
  ball: {material: potato, spheres: [[0, 0, 0, 0.03]]}
parts:
  - {name: floor, material: steel, mesh: {rectangle: {size: [0.2, 0.2]}}, pose: {position: [0, -0.6, 0]}}
particles:
  - {template: oval#1, position: [0, -0.6, 0.2]}
  - {template: ball, position: [0.1, -0.6, 0.2]}
device: {spoons: {material: plastic}}
simulation: {dt: 5.0e-5, duration: 0.002, output_interval: 0.001, gravity: [0, 0, 0]}
)";

void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
  expect_all_equal(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
}

// What the pictures need, in the file: each filled template's surface (the mesh io/template_surfaces.h
// builds, bit for bit), which parts move, the sensor zones and each frame's chain joints (the device's at
// the frame's time, bit for bit).
TEST(ResultsReader, SurfacesMovesZonesAndChainJointsRoundTrip) {
  const fs::path dir = temp_dir();
  const Scene scene = load_scene(write_file(dir, "metering.yaml", kMeteringScene));
  ASSERT_TRUE(scene.device);
  const std::string path = (dir / "results.h5").string();
  std::vector<double> times;
  {
    Simulation sim = Simulation::from_scene(scene);
    ResultsWriter writer = ResultsWriter::create(path, scene);
    for (int frame = 0; frame < 2; ++frame) {
      for (int i = 0; i < (frame == 0 ? 0 : 20); ++i) sim.world().step();
      writer.write_frame(sim.world());
      times.push_back(sim.world().time());
    }
  }
  const ResultsReader reader(path);

  const std::vector<ResultsTemplate> templates = reader.templates();
  const std::vector<TemplateSurface> surfaces = template_surfaces(scene);
  ASSERT_EQ(templates.size(), 3u);  // oval#0, oval#1, ball
  for (std::size_t k = 0; k < 2; ++k) {
    SCOPED_TRACE(templates[k].name);
    EXPECT_EQ(surfaces[k].missing, "");
    ASSERT_FALSE(templates[k].surface.triangles.empty());
    expect_same_mesh(templates[k].surface, surfaces[k].mesh);
    // In the body frame of the variant's own spheres (inscribed in it), as filled: the mesh's volume.
    for (const Sphere& sphere : templates[k].spheres) EXPECT_TRUE(point_in_mesh(templates[k].surface, sphere.centre));
    const double volume = scene.template_fills[k].fill.mesh_volume;
    EXPECT_NEAR(mesh_mass_properties(templates[k].surface).volume, volume, 1e-9 * volume);
  }
  EXPECT_NE(templates[0].surface.vertices[0], templates[1].surface.vertices[0]) << "each variant its own size";
  EXPECT_TRUE(templates[2].surface.triangles.empty());
  EXPECT_THAT(surfaces[2].missing, HasSubstr("given as spheres"));

  const std::vector<ResultsPart> parts = reader.parts();
  ASSERT_EQ(parts.size(), 13u);  // the floor and 12 spoons
  EXPECT_EQ(parts[0].moves, std::optional<bool>(false));
  for (const int k : scene.device->spoon_parts) EXPECT_EQ(parts[std::size_t(k)].moves, std::optional<bool>(true));

  const std::vector<ResultsZone> zones = reader.sensor_zones();
  ASSERT_EQ(zones.size(), 3u);
  const std::pair<const char*, Box3> want[] = {{"activity_zone", scene.sensors.activity_zone},
                                               {"clearing_zone", scene.sensors.clearing_zone},
                                               {"bulk_density_zone", scene.sensors.bulk_density_zone}};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(zones[k].name, want[k].first);
    expect_equal(zones[k].lo, want[k].second.lo);
    expect_equal(zones[k].hi, want[k].second.hi);
  }

  ASSERT_EQ(reader.frame_count(), 2u);
  for (std::size_t f = 0; f < 2; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const std::vector<Vec3> joints = reader.frame_chain_joints(f);
    ASSERT_EQ(joints.size(), std::size_t(scene.device->spec.chain.links));
    expect_all_equal(joints, chain_joints(*scene.device, times[f]));
  }
  EXPECT_NE(reader.frame_chain_joints(0)[0], reader.frame_chain_joints(1)[0]) << "the chain moved";
}

// A file written before those datasets came reads as before, with them empty or unknown.
TEST(ResultsReader, AFileWithoutTheAddedDatasetsReadsThemAsAbsent) {
  const fs::path dir = temp_dir();
  const Scene scene = load_scene(write_file(dir, "metering.yaml", kMeteringScene));
  const std::string path = (dir / "results.h5").string();
  {
    Simulation sim = Simulation::from_scene(scene);
    ResultsWriter writer = ResultsWriter::create(path, scene);
    writer.write_frame(sim.world());
  }
  {
    const H5Id file = open_rw(path);
    for (const char* name :
         {"templates/0/surface_vertices", "templates/0/surface_triangles", "templates/1/surface_vertices",
          "templates/1/surface_triangles", "sensor_zones", "frames/000000/chain_joints"})
      ASSERT_GE(H5Ldelete(file.get(), name, H5P_DEFAULT), 0) << name;
    for (std::size_t k = 0; k < scene.model.parts.size(); ++k)
      ASSERT_GE(H5Ldelete(file.get(), ("parts/" + std::to_string(k) + "/moves").c_str(), H5P_DEFAULT), 0);
  }
  const ResultsReader reader(path);
  for (const ResultsTemplate& t : reader.templates()) {
    EXPECT_TRUE(t.surface.vertices.empty());
    EXPECT_FALSE(t.spheres.empty());
  }
  for (const ResultsPart& p : reader.parts()) {
    EXPECT_FALSE(p.moves.has_value());
    EXPECT_FALSE(p.mesh.triangles.empty());
  }
  EXPECT_TRUE(reader.sensor_zones().empty());
  EXPECT_TRUE(reader.frame_chain_joints(0).empty());
  EXPECT_EQ(reader.frame(0).id.size(), 2u);
}

// /device as write_device_group (io/device_results.cpp) lays it out: the same names, types and shapes.
TEST(ResultsReader, DeviceSeries) {
  const fs::path dir = temp_dir();
  const Scene scene = load(dir);
  const std::string path = (dir / "results.h5").string();
  { ResultsWriter::create(path, scene); }
  {
    const H5Id file = open_rw(path);
    const H5Id d = create_group(file.get(), "device");
    write_attribute(d.get(), "chain_speed", 0.5);
    write_attribute(d.get(), "forward_speed", 1.25);
    write_attribute(d.get(), "spacing", 0.125);
    write_attribute(d.get(), "theoretical_spacing", 0.3125);
    write_attribute(d.get(), "lost", std::uint64_t(4));
    const auto ints = [](hid_t g, const char* name, const std::vector<std::int32_t>& v, std::vector<hsize_t> dims) {
      write_int32s(g, name, v.data(), dims, "-");
    };
    const auto doubles = [](hid_t g, const char* name, const std::vector<double>& v, std::vector<hsize_t> dims) {
      write_doubles(g, name, v.data(), dims, "-");
    };
    {
      const H5Id g = create_group(d.get(), "passages");
      ints(g.get(), "assembly", {0, 1}, {2});
      ints(g.get(), "lap", {0, -1}, {2});
      doubles(g.get(), "collect_time", {1.5, 2.25}, {2});
      ints(g.get(), "held", {3, 1, 1, 1, 2, 1, -1, -1}, {2, 4});
      ints(g.get(), "complete", {1, 0}, {2});
    }
    {
      const H5Id g = create_group(d.get(), "deliveries");
      const std::vector<std::uint64_t> id = {42};
      write_uint64s(g.get(), "id", id.data(), {1}, "-");
      ints(g.get(), "passage", {0}, {1});
      doubles(g.get(), "time", {3.5}, {1});
      doubles(g.get(), "position", {0.1, -0.2, 0.3}, {1, 3});
      doubles(g.get(), "velocity", {0.5, 0.0, -1.25}, {1, 3});
      doubles(g.get(), "landing_time", {3.75}, {1});
      doubles(g.get(), "ground_x", {0.125}, {1});
    }
    {
      const H5Id g = create_group(d.get(), "activity");  // no bulk_density: an older file
      doubles(g.get(), "time", {0.2, 0.4}, {2});
      ints(g.get(), "count", {3, 0}, {2});
      doubles(g.get(), "mean_speed", {0.5, 0.0}, {2});
      doubles(g.get(), "mean_angular_speed", {2.25, 0.0}, {2});
    }
    {
      const H5Id g = create_group(d.get(), "loads");
      doubles(g.get(), "time", {0.2}, {1});
      doubles(g.get(), "force", {1, 2, 3, 4, 5, 6}, {1, 2, 3});
      doubles(g.get(), "torque", {0.5, 0, 0, 0, 0, -0.5}, {1, 2, 3});
      doubles(g.get(), "drive_torque", {1.5}, {1});
      doubles(g.get(), "drive_power", {0.25}, {1});
    }
  }
  const ResultsReader reader(path);
  ASSERT_TRUE(reader.has_device());
  const DeviceAttributes a = reader.device_attributes();
  EXPECT_EQ(a.chain_speed, 0.5);
  EXPECT_EQ(a.forward_speed, 1.25);
  EXPECT_EQ(a.spacing, 0.125);
  EXPECT_EQ(a.theoretical_spacing, 0.3125);
  EXPECT_EQ(a.lost, std::uint64_t(4));

  const PassageSeries p = reader.passages();
  EXPECT_TRUE(p.present);
  EXPECT_EQ(p.assembly, (std::vector<int>{0, 1}));
  EXPECT_EQ(p.lap, (std::vector<int>{0, -1}));
  EXPECT_EQ(p.collect_time, (std::vector<double>{1.5, 2.25}));
  EXPECT_EQ(p.held, (std::vector<std::array<int, 4>>{{3, 1, 1, 1}, {2, 1, -1, -1}}));
  EXPECT_EQ(p.complete, (std::vector<int>{1, 0}));

  const DeliverySeries del = reader.deliveries();
  EXPECT_EQ(del.id, (std::vector<std::uint64_t>{42}));
  EXPECT_EQ(del.passage, (std::vector<int>{0}));
  EXPECT_EQ(del.time, (std::vector<double>{3.5}));
  expect_all_equal(del.position, {Vec3(0.1, -0.2, 0.3)});
  expect_all_equal(del.velocity, {Vec3(0.5, 0.0, -1.25)});
  EXPECT_EQ(del.landing_time, (std::vector<double>{3.75}));
  EXPECT_EQ(del.ground_x, (std::vector<double>{0.125}));

  const ActivitySeries act = reader.activity();
  EXPECT_EQ(act.time, (std::vector<double>{0.2, 0.4}));
  EXPECT_EQ(act.count, (std::vector<int>{3, 0}));
  EXPECT_EQ(act.mean_speed, (std::vector<double>{0.5, 0.0}));
  EXPECT_EQ(act.mean_angular_speed, (std::vector<double>{2.25, 0.0}));
  EXPECT_TRUE(act.bulk_density.empty()) << "a dataset the file lacks reads as empty";

  EXPECT_FALSE(reader.clearing().present) << "a group the file lacks";
  EXPECT_TRUE(reader.clearing().time.empty());

  const LoadSeries l = reader.loads();
  EXPECT_EQ(l.time, (std::vector<double>{0.2}));
  EXPECT_EQ(l.parts, 2u);
  expect_all_equal(l.force, {Vec3(1, 2, 3), Vec3(4, 5, 6)});
  expect_all_equal(l.torque, {Vec3(0.5, 0, 0), Vec3(0, 0, -0.5)});
  EXPECT_EQ(l.drive_torque, (std::vector<double>{1.5}));
  EXPECT_EQ(l.drive_power, (std::vector<double>{0.25}));

  EXPECT_FALSE(reader.has_impacts());
  EXPECT_TRUE(reader.impacts().totals.empty());
  EXPECT_TRUE(std::isnan(reader.impacts().speed_floor));
}

TEST(ResultsReader, TheWriterWritesLayoutVersionOneAndKeepsItOnReopen) {
  const fs::path dir = temp_dir();
  const Scene scene = load(dir);
  const std::string path = (dir / "results.h5").string();
  write_run(path, scene, {});
  {
    silence_hdf5_errors();
    const H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path);
    EXPECT_EQ(read_uint64_attribute(file.get(), "format_version"), 1u);
  }
  { ResultsWriter::reopen(path, scene, 100); }
  const ResultsReader reader(path);
  EXPECT_EQ(reader.layout_version(), 1u);
  EXPECT_EQ(reader.frame_count(), 2u);  // frames after step 100 were dropped
}

TEST(ResultsReader, ANewerLayoutIsRefused) {
  const fs::path dir = temp_dir();
  const Scene scene = load(dir);
  const std::string path = (dir / "results.h5").string();
  write_run(path, scene, {});
  {
    const H5Id file = open_rw(path);
    write_attribute(file.get(), "format_version", std::uint64_t(2));
  }
  EXPECT_EQ(reader_error(path), path + ": results layout version 2; this spudsim reads up to 1");
  try {
    ResultsWriter::reopen(path, scene, 100);
    ADD_FAILURE() << "a newer layout continued";
  } catch (const Hdf5Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": results layout version 2; this spudsim reads up to 1");
  }
}

TEST(ResultsReader, AFileWithoutLayoutVersionIsVersionOne) {
  const fs::path dir = temp_dir();
  const Scene scene = load(dir);
  const std::string path = (dir / "results.h5").string();
  const Written w = write_run(path, scene, {});
  {
    const H5Id file = open_rw(path);
    ASSERT_GE(H5Adelete(file.get(), "format_version"), 0);
  }
  const ResultsReader reader(path);
  EXPECT_EQ(reader.layout_version(), 1u);
  EXPECT_EQ(reader.header().layout_version, 1u);
  ASSERT_EQ(reader.frame_count(), 3u);
  EXPECT_EQ(reader.frame(2).id, w.particles[2].id);
  expect_all_equal(reader.frame(2).position, w.particles[2].position);
}

TEST(ResultsReader, RefusesFilesNamingThePath) {
  const fs::path dir = temp_dir();
  const std::string missing = (dir / "none.h5").string();
  EXPECT_EQ(reader_error(missing), missing + ": no such file");
  const std::string text = write_file(dir, "text.h5", "this is not HDF5\n");
  EXPECT_EQ(reader_error(text), text + ": not an HDF5 file");
  const std::string empty = write_file(dir, "empty.h5", "");
  EXPECT_EQ(reader_error(empty), empty + ": not an HDF5 file");
  EXPECT_EQ(reader_error(dir.string()), dir.string() + ": not a file");

  // An HDF5 file of another format.
  const std::string foreign = (dir / "foreign.h5").string();
  {
    silence_hdf5_errors();
    const H5Id file(H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create");
    write_attribute(file.get(), "format", std::string("netcdf-thing"));
  }
  EXPECT_EQ(reader_error(foreign), foreign + ": not a spudsim results file (format 'netcdf-thing')");

  // A plain HDF5 file (a hand-made one) opens and reads as empty.
  const std::string plain = (dir / "plain.h5").string();
  { const H5Id file(H5Fcreate(plain.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create"); }
  const ResultsReader reader(plain);
  EXPECT_FALSE(reader.has_frames());
  EXPECT_EQ(reader.frame_count(), 0u);
  EXPECT_FALSE(reader.has_templates());
  EXPECT_TRUE(reader.templates().empty());
  EXPECT_TRUE(reader.parts().empty());
  EXPECT_EQ(reader.header().scene_text, "");
  EXPECT_FALSE(reader.header().output_interval.has_value());
}

TEST(ResultsReader, ReadErrorsNameTheFileAndTheGroup) {
  const fs::path dir = temp_dir();
  const Scene scene = load(dir);
  const std::string path = (dir / "results.h5").string();
  write_run(path, scene, {});
  {
    const H5Id file = open_rw(path);
    ASSERT_GE(H5Ldelete(file.get(), "frames/000001/velocity", H5P_DEFAULT), 0);
    ASSERT_GE(H5Ldelete(file.get(), "frames/000002/step", H5P_DEFAULT), 0);  // as a run killed mid-frame
  }
  const ResultsReader reader(path);
  EXPECT_TRUE(reader.frame_complete(1));
  EXPECT_FALSE(reader.frame_complete(2));
  EXPECT_NO_THROW(reader.frame(1, kFramePosition));
  try {
    reader.frame(1);
    ADD_FAILURE() << "no error for a missing dataset";
  } catch (const Hdf5Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ": /frames/000001: "));
    EXPECT_THAT(e.what(), HasSubstr("velocity"));
  }
}

}  // namespace
}  // namespace spudsim
