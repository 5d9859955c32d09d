// results.xdmf and results.xdmf.h5 (io/xdmf_writer.h, io/xdmf_heavy_data.h) on the XML itself: well formed,
// a Spatial collection per complete frame with its time, the counts of spheres, potatoes, triangles and zones
// the results file implies, every HDF DataItem naming a dataset of its shape in the file it names; the heavy
// data's values (sphere centres and moving parts' vertices equal pose x body), identical bytes for identical
// inputs, results.h5 left untouched, a frame without potatoes, and every run writing it. ParaView's readers
// themselves are not here: python/tests/test_xdmf.py reads the files with Kitware's Xdmf3 library.
#include "io/xdmf_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "io/hdf5_handle.h"
#include "io/results_writer.h"
#include "run/runner.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;

// Two templates (2 spheres and 1), a static floor and a rotating part, three potatoes.
const char* kScene = R"(materials: paper_table4
templates:
  pair: {material: potato, unit: mm, spheres: [[-10, 0, 0, 10], [10, 0, 0, 10]]}
  ball: {material: potato, spheres: [[0, 0, 0, 0.012]]}
parts:
  - {name: floor, material: steel, mesh: {rectangle: {size: [0.2, 0.2]}}}
  - name: "tilting <&>"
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
constexpr std::size_t kSpheres = 2 + 1 + 2;

// Three frames 100 steps apart of `scene_text`, as results.h5 in `dir`.
std::string write_run(const fs::path& dir, const std::string& scene_text) {
  const Scene scene = load_scene(write_file(dir, "scene.yaml", scene_text));
  Simulation sim = Simulation::from_scene(scene);
  const std::string path = (dir / "results.h5").string();
  ResultsWriter writer = ResultsWriter::create(path, scene);
  for (int frame = 0; frame < 3; ++frame) {
    if (frame > 0)
      for (int i = 0; i < 100; ++i) sim.world().step();
    writer.write_frame(sim.world());
  }
  return path;
}

// A well-formedness check and a tree, enough for the XML the writer makes: elements, attributes in double
// quotes, text, comments and the declaration. Throws std::runtime_error at the first fault.
struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<Element> children;
  std::vector<const Element*> all(const std::string& tag) const {  // this and every descendant so named
    std::vector<const Element*> out;
    if (name == tag) out.push_back(this);
    for (const Element& c : children)
      for (const Element* e : c.all(tag)) out.push_back(e);
    return out;
  }
  const Element& child(const std::string& tag, std::size_t k = 0) const {
    for (const Element& c : children)
      if (c.name == tag && k-- == 0) return c;
    throw std::runtime_error("<" + name + "> has no <" + tag + "> number " + std::to_string(k));
  }
  const std::string& at(const std::string& key) const {
    const auto it = attributes.find(key);
    if (it == attributes.end()) throw std::runtime_error("<" + name + "> has no attribute " + key);
    return it->second;
  }
};

std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const std::size_t end = s.find(';', i);
    if (end == std::string::npos) throw std::runtime_error("unterminated entity");
    const std::string entity = s.substr(i + 1, end - i - 1);
    const std::map<std::string, char> known = {{"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
    if (!known.count(entity)) throw std::runtime_error("unknown entity &" + entity + ";");
    out += known.at(entity);
    i = end;
  }
  return out;
}

Element parse_xml(const std::string& xml) {
  std::vector<Element> open;
  open.emplace_back();  // the document
  std::size_t i = 0;
  while (i < xml.size()) {
    if (xml[i] != '<') {
      const std::size_t end = xml.find('<', i);
      const std::string text = xml.substr(i, end - i);
      if (text.find('>') != std::string::npos) throw std::runtime_error("stray '>' in text");
      open.back().text += unescape(text);
      i = end == std::string::npos ? xml.size() : end;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      const std::size_t end = xml.find("-->", i + 4);
      if (end == std::string::npos || xml.substr(i + 4, end - i - 4).find("--") != std::string::npos)
        throw std::runtime_error("bad comment");
      i = end + 3;
      continue;
    }
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) throw std::runtime_error("unterminated tag");
    std::string tag = xml.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.front() == '?') continue;  // the declaration
    if (tag.front() == '/') {
      if (open.size() < 2 || open.back().name != tag.substr(1))
        throw std::runtime_error("</" + tag.substr(1) + "> closes <" + open.back().name + ">");
      Element done = std::move(open.back());
      open.pop_back();
      open.back().children.push_back(std::move(done));
      continue;
    }
    const bool empty = tag.back() == '/';
    if (empty) tag.pop_back();
    std::istringstream in(tag);
    Element e;
    in >> e.name;
    std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t p = 0; (p = rest.find_first_not_of(" \n", p)) != std::string::npos;) {
      const std::size_t eq = rest.find("=\"", p), close = rest.find('"', eq + 2);
      if (eq == std::string::npos || close == std::string::npos) throw std::runtime_error("bad attribute in " + tag);
      const std::string key = rest.substr(p, eq - p);
      if (!e.attributes.emplace(key, unescape(rest.substr(eq + 2, close - eq - 2))).second)
        throw std::runtime_error("attribute " + key + " twice");
      p = close + 1;
    }
    if (empty)
      open.back().children.push_back(std::move(e));
    else
      open.push_back(std::move(e));
  }
  if (open.size() != 1) throw std::runtime_error("<" + open.back().name + "> not closed");
  if (open[0].children.size() != 1) throw std::runtime_error("not one root element");
  return open[0].children[0];
}

std::vector<hsize_t> dims_of(const std::string& text) {
  std::vector<hsize_t> out;
  std::istringstream in(text);
  for (hsize_t d; in >> d;) out.push_back(d);
  return out;
}

struct Written {
  std::string results;
  XdmfFiles files;
  Element xml;
};

Written write(const fs::path& dir, const std::string& scene_text = kScene) {
  Written w;
  w.results = write_run(dir, scene_text);
  w.files = write_xdmf(w.results);
  w.xml = parse_xml(file_text(w.files.xdmf));
  return w;
}

const Element& temporal(const Element& xdmf) { return xdmf.child("Domain").child("Grid"); }

std::vector<std::string> grid_names(const Element& spatial) {
  std::vector<std::string> out;
  for (const Element& g : spatial.children)
    if (g.name == "Grid") out.push_back(g.at("Name"));
  return out;
}

const Element& grid(const Element& spatial, const std::string& name) {
  for (const Element& g : spatial.children)
    if (g.name == "Grid" && g.at("Name") == name) return g;
  throw std::runtime_error("no grid " + name);
}

TEST(XdmfWriter, ATimeStepPerFrameWithEverySphereEveryPotatoAndEveryPart) {
  const fs::path dir = temp_dir();
  const Written w = write(dir);
  EXPECT_EQ(w.files.xdmf, (dir / "results.xdmf").string());
  EXPECT_EQ(w.files.heavy_data, (dir / "results.xdmf.h5").string());
  ASSERT_EQ(w.xml.name, "Xdmf");
  const Element& t = temporal(w.xml);
  EXPECT_EQ(t.at("GridType"), "Collection");
  EXPECT_EQ(t.at("CollectionType"), "Temporal");
  const ResultsReader reader(w.results);
  const std::vector<ResultsPart> parts = reader.parts();
  ASSERT_EQ(t.children.size(), reader.frame_count());
  for (std::size_t k = 0; k < reader.frame_count(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const Element& step = t.children[k];
    EXPECT_EQ(step.at("CollectionType"), "Spatial");
    EXPECT_EQ(std::stod(step.child("Time").at("Value")), reader.frame_time(k));  // round trip, exact
    EXPECT_THAT(grid_names(step), ::testing::ElementsAre("floor", "tilting <&>", "spheres", "clumps"));
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const Element& topology = grid(step, parts[p].name).child("Topology");
      EXPECT_EQ(topology.at("TopologyType"), "Triangle");
      EXPECT_EQ(topology.at("NumberOfElements"), std::to_string(parts[p].mesh.triangles.size()));
    }
    const Element& spheres = grid(step, "spheres");
    EXPECT_EQ(spheres.child("Topology").at("TopologyType"), "Polyvertex");
    EXPECT_EQ(spheres.child("Topology").at("NumberOfElements"), std::to_string(kSpheres));
    std::vector<std::string> attributes;
    for (const Element* a : spheres.all("Attribute")) attributes.push_back(a->at("Name"));
    EXPECT_THAT(attributes, ::testing::ElementsAre("radius", "speed", "id", "template_id"));
    EXPECT_EQ(grid(step, "clumps").child("Topology").at("NumberOfElements"), "3");
  }
}

TEST(XdmfWriter, EveryHdfDataItemNamesADatasetOfItsShape) {
  const fs::path dir = temp_dir();
  const Written w = write(dir);
  silence_hdf5_errors();
  std::map<std::string, H5Id> files;
  std::size_t checked = 0;
  for (const Element* item : w.xml.all("DataItem")) {
    if (item->attributes.count("Format") == 0 || item->at("Format") != "HDF") continue;
    const std::string& where = item->text;
    const std::size_t colon = where.find(':');
    ASSERT_NE(colon, std::string::npos) << where;
    const std::string file = where.substr(0, colon), dataset = where.substr(colon + 1);
    ASSERT_TRUE(file == "results.h5" || file == "results.xdmf.h5") << where;  // beside the XML
    if (!files.count(file))
      files.emplace(file, H5Id(H5Fopen((dir / file).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + file));
    std::vector<hsize_t> dims;
    ASSERT_NO_THROW(dims = dataset_dims(files.at(file).get(), dataset)) << where;
    EXPECT_EQ(dims, dims_of(item->at("Dimensions"))) << where;
    ++checked;
  }
  // Per frame: 2 parts' triangles and vertices, 2 x /index, 5 sphere datasets and 6 of the potatoes.
  EXPECT_EQ(checked, 3u * (2 * 2 + 2 + 5 + 6));
}

TEST(XdmfWriter, SphereCentresAndTheMovingPartsVerticesArePoseTimesBody) {
  const fs::path dir = temp_dir();
  const Written w = write(dir);
  const ResultsReader reader(w.results);
  const std::vector<ResultsTemplate> templates = reader.templates();
  const std::vector<ResultsPart> parts = reader.parts();
  ASSERT_EQ(parts.size(), 2u);
  ASSERT_FALSE(*parts[0].moves);
  ASSERT_TRUE(*parts[1].moves);
  const H5Id heavy(H5Fopen(w.files.heavy_data.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open heavy");
  const auto expect_points = [](const std::vector<double>& xyz, const std::vector<Vec3>& expected) {
    ASSERT_EQ(xyz.size(), 3 * expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(xyz[3 * i + c], expected[i][c], 1e-7) << "point " << i;
  };
  for (std::size_t k = 0; k < reader.frame_count(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const ClumpFrame f = reader.frame(k);
    std::vector<Vec3> centres;
    std::vector<double> radii, speeds;
    for (std::size_t c = 0; c < f.position.size(); ++c)
      for (const Sphere& s : templates[std::size_t(f.template_id[c])].spheres) {
        centres.push_back(f.position[c] + f.orientation[c].normalized() * s.centre);
        radii.push_back(s.radius);
        speeds.push_back(f.velocity[c].norm());
      }
    const std::string name = reader.frame_name(k);
    expect_points(read_doubles(heavy.get(), "/frames/" + name + "/spheres/centre"), centres);
    const std::vector<double> r = read_doubles(heavy.get(), "/frames/" + name + "/spheres/radius");
    const std::vector<double> v = read_doubles(heavy.get(), "/frames/" + name + "/spheres/speed");
    ASSERT_EQ(r.size(), kSpheres);
    for (std::size_t i = 0; i < kSpheres; ++i) {
      EXPECT_FLOAT_EQ(r[i], radii[i]);
      EXPECT_FLOAT_EQ(v[i], speeds[i]);
    }
    const PartsFrame poses = *reader.frame_parts(k);
    std::vector<Vec3> tilting;
    for (const Vec3& x : parts[1].mesh.vertices)
      tilting.push_back(poses.position[1] + poses.orientation[1].normalized() * x);
    expect_points(read_doubles(heavy.get(), "/frames/" + name + "/parts/1/vertices"), tilting);
    EXPECT_FALSE(link_exists(open_group(heavy.get(), "/frames/" + name).get(), "parts/0"));  // the floor: once
  }
  std::vector<Vec3> floor;
  const PartsFrame first = *reader.frame_parts(0);
  for (const Vec3& x : parts[0].mesh.vertices) floor.push_back(first.position[0] + first.orientation[0] * x);
  expect_points(read_doubles(heavy.get(), "/parts/0/vertices"), floor);
}

TEST(XdmfWriter, IdenticalResultsGiveIdenticalBytesAndTheResultsFileIsUntouched) {
  const fs::path dir = temp_dir();
  const Written w = write(dir);
  const std::string results = file_text(w.results), xml = file_text(w.files.xdmf);
  const std::string heavy = file_text(w.files.heavy_data);
  ASSERT_GT(heavy.size(), 1000u);
  write_xdmf(w.results);  // again, over the first
  EXPECT_TRUE(file_text(w.files.heavy_data) == heavy);
  EXPECT_EQ(file_text(w.files.xdmf), xml);
  EXPECT_TRUE(file_text(w.results) == results);
  EXPECT_FALSE(fs::exists(w.files.heavy_data + ".tmp"));
  EXPECT_FALSE(fs::exists(w.files.xdmf + ".tmp"));
}

TEST(XdmfWriter, SensorZonesAreHexahedraWithTheirCorners) {
  const fs::path dir = temp_dir();
  const std::string results = write_run(dir, kScene);
  {  // A metering run's zones, added by hand (the scene above has no device)
    silence_hdf5_errors();
    const H5Id file(H5Fopen(results.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open");
    const H5Id zones = create_group(file.get(), "sensor_zones");
    const char* names[] = {"activity_zone", "clearing_zone", "bulk_density_zone"};
    const double lo[3][3] = {{0, 0, 0}, {-0.1, 0.1, 0.2}, {1, 1, 1}},
                 hi[3][3] = {{1, 1, 1}, {0.3, 1.4, 0.5}, {2, 2, 2}};
    for (int k = 0; k < 3; ++k) {
      const H5Id g = create_group(zones.get(), std::to_string(k));
      write_attribute(g.get(), "name", std::string(names[k]));
      write_doubles(g.get(), "lo", lo[k], {3}, "m");
      write_doubles(g.get(), "hi", hi[k], {3}, "m");
    }
  }
  const XdmfFiles files = write_xdmf(results);
  const Element xml = parse_xml(file_text(files.xdmf));
  const Element& step = temporal(xml).children.back();
  EXPECT_THAT(grid_names(step), ::testing::ElementsAre("floor", "tilting <&>", "activity_zone", "clearing_zone",
                                                       "bulk_density_zone", "spheres", "clumps"));
  const Element& zone = grid(step, "clearing_zone");
  EXPECT_EQ(zone.child("Topology").at("TopologyType"), "Hexahedron");
  EXPECT_EQ(zone.child("Topology").child("DataItem").text, "0 1 2 3 4 5 6 7");
  // VTK's order: the lower face anticlockwise from lo, then the upper face above it.
  EXPECT_EQ(zone.child("Geometry").child("DataItem").text,
            "-0.1 0.1 0.2 0.3 0.1 0.2 0.3 1.4 0.2 -0.1 1.4 0.2 -0.1 0.1 0.5 0.3 0.1 0.5 0.3 1.4 0.5 -0.1 1.4 0.5");
}

TEST(XdmfWriter, AFrameWithoutPotatoesHasOnlyTheParts) {
  const fs::path dir = temp_dir();
  std::string scene = kScene;
  scene.replace(scene.find("particles:"), scene.find("simulation:") - scene.find("particles:"), "particles: []\n");
  const Written w = write(dir, scene);
  for (const Element& step : temporal(w.xml).children)
    EXPECT_THAT(grid_names(step), ::testing::ElementsAre("floor", "tilting <&>"));
  silence_hdf5_errors();
  const H5Id heavy(H5Fopen(w.files.heavy_data.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open heavy");
  EXPECT_FALSE(link_exists(heavy.get(), "index"));
}

TEST(XdmfWriter, EveryRunWritesItNotOnlyAMeteringOne) {
  const fs::path dir = temp_dir();
  RunOptions options;
  options.out_dir = (dir / "out").string();
  options.on_message = [](const std::string&) {};
  const RunSummary summary = run_scene(load_scene(write_file(dir, "balls.yaml", kThreeBallsScene)), options);
  EXPECT_EQ(summary.xdmf_path, (dir / "out" / "results.xdmf").string());
  const Element xml = parse_xml(file_text(summary.xdmf_path));
  EXPECT_EQ(temporal(xml).children.size(), summary.frames);
  EXPECT_TRUE(fs::exists(dir / "out" / "results.xdmf.h5"));
}

}  // namespace
}  // namespace spudsim
