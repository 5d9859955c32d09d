// Scene templates filled from a mesh or a built-in potato shape (multi-sphere from CAD), template mixes in
// `fill:` entries, and size variants: mass matched to the mesh, the fill report as fill_with_spheres gives
// it, mix counts within their binomial band, reproducible draws, variant statistics, and the errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "core/packing.h"
#include "device/potato_shapes.h"
#include "device/sphere_fill.h"
#include "io/checkpoint.h"
#include "io/mesh_loader.h"
#include "io/scene.h"
#include "io/scene_error.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

constexpr double kPotatoDensity = 1048.0;  // kg/m^3, paper_table4's potato

Scene load_text(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_scene(write_file(temp_dir(), "scene.yaml", text), overrides);
}

const std::string kSimulation = "simulation: {dt: 1.0e-5, duration: 0.01, output_interval: 0.005, seed: 5}\n";

const ClumpTemplate& named(const Scene& s, const std::string& name) {
  for (const ClumpTemplate& t : s.model.templates)
    if (t.name == name) return t;
  throw std::runtime_error("no template " + name);
}

// A coarse, quick fill of a low-resolution round potato: 5 spheres in 4 mm cells.
const std::string kRoundShape =
    "materials: paper_table4\n"
    "templates:\n"
    "  round:\n"
    "    material: potato\n"
    "    shape: round\n"
    "    resolution: 6\n"
    "    fill: {spheres: 5, cell: 0.004}\n";
SphereFillOptions coarse() {
  SphereFillOptions o;
  o.cell = 0.004;
  return o;
}

TEST(ScenePotatoTemplates, ShapeTemplateMassIsDensityTimesMeshVolume) {
  const Scene s = load_text(kRoundShape + kSimulation);
  ASSERT_EQ(s.model.templates.size(), 1u);
  const ClumpTemplate& t = s.model.templates[0];
  const TriangleMesh mesh = make_potato_mesh(PotatoShape::kRound, paper_shape_dimensions(PotatoShape::kRound), 6);
  const double volume = mesh_mass_properties(mesh).volume;
  EXPECT_NEAR(t.mass / (kPotatoDensity * volume), 1.0, 1e-9);
  EXPECT_EQ(t.spheres.size(), 5u);

  // The report is what fill_with_spheres gives for the same mesh and options, bit for bit.
  const SphereFill direct = fill_with_spheres(mesh, 5, coarse());
  ASSERT_EQ(s.template_fills.size(), 1u);
  const TemplateFillReport& r = s.template_fills[0];
  EXPECT_EQ(r.name, "round");
  EXPECT_EQ(r.source, "shape round");
  EXPECT_EQ(r.fill.volume_error, direct.report.volume_error);
  EXPECT_EQ(r.fill.max_inertia_error, direct.report.max_inertia_error);
  EXPECT_EQ(r.fill.max_protrusion, direct.report.max_protrusion);
  EXPECT_EQ(r.fill.mesh_volume, volume);
  EXPECT_LT(r.fill.volume_error, 0.0);  // inscribed spheres under-fill
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(t.spheres[k].radius, direct.spheres[k].radius);
  // The template's union volume is the fill's, to the two integrations' difference (0.1 %).
  EXPECT_NEAR(t.volume / volume - 1.0, r.fill.volume_error, 2e-3);
  // density = rho x density_scale, with density_scale = mesh volume / the template's union volume.
  EXPECT_NEAR(r.density_scale, volume / t.volume, 1e-12);
  EXPECT_NEAR(r.density, kPotatoDensity * r.density_scale, 1e-9);
  EXPECT_NEAR(r.density_scale, r.fill.density_scale, 2e-3 * r.density_scale);
  EXPECT_EQ(r.dimensions, Vec3(0.082, 0.0755, 0.065));

  // match_mass false: the material density, so mass rho x union volume, and the inertia lower by the scale.
  const Scene plain =
      load_text(kRoundShape + "    density: 1000\n" + kSimulation, {"templates.round.fill.match_mass=false"});
  const ClumpTemplate& p = plain.model.templates[0];
  EXPECT_NEAR(p.mass, 1000.0 * p.volume, 1e-12 * p.mass);
  EXPECT_EQ(plain.template_fills[0].density_scale, 1.0);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(t.principal_inertia[a] / p.principal_inertia[a], kPotatoDensity / 1000.0 * r.density_scale, 1e-9);
}

TEST(ScenePotatoTemplates, MeshFileTemplateAndDimensions) {
  const auto dir = temp_dir();
  const PotatoDimensions d{0.09, 0.07, 0.06};
  write_obj((dir / "oval.obj").string(), make_potato_mesh(PotatoShape::kOval, d, 6), "test oval");
  const std::string text =
      "materials: paper_table4\n"
      "templates:\n"
      "  from_file: {material: potato, mesh: {file: oval.obj, unit: mm}, fill: {spheres: 4, "
      "cell: 0.004}}\n"
      "  built_in: {material: potato, shape: oval, dimensions: [0.09, 0.07, 0.06], "
      "resolution: 6, fill: {spheres: 4, cell: 0.004}}\n" +
      kSimulation;
  const Scene s = load_scene(write_file(dir, "scene.yaml", text));
  ASSERT_EQ(s.template_fills.size(), 2u);
  const double volume = mesh_mass_properties(load_mesh((dir / "oval.obj").string(), 1e-3).mesh).volume;
  EXPECT_NEAR(named(s, "from_file").mass / (kPotatoDensity * volume), 1.0, 1e-9);
  EXPECT_EQ(s.template_fills[0].source, (dir / "oval.obj").string());
  EXPECT_NEAR((s.template_fills[0].dimensions - Vec3(0.09, 0.07, 0.06)).norm(), 0.0, 1e-8);  // float OBJ
  // The same shape from the file (1 nm, float) and built in: the same fill to within the rounding's effect.
  EXPECT_NEAR(named(s, "from_file").mass, named(s, "built_in").mass, 1e-6 * named(s, "built_in").mass);
}

// Three sphere templates of different bounding radii (12, 20 and 31 mm), mixed as the paper's seeds.
const std::string kMixHead =
    "materials: paper_table4\n"                                                                // 1
    "templates:\n"                                                                             // 2
    "  potato_round: {material: potato, unit: mm, spheres: [[0, 0, 0, 12]]}\n"                 // 3
    "  potato_oval: {material: potato, unit: mm, spheres: [[-8, 0, 0, 12], [8, 0, 0, 12]]}\n"  // 4
    "  potato_irregular: {material: potato, unit: mm, spheres: [[-16, 0, 0, 15], [0, 6, 0, 12], [16, 0, 0, 15]]}\n"
    "fill:\n";  // 6
const std::string kMix500 =
    "  - templates: {potato_round: 238, potato_oval: 233, potato_irregular: 29}\n"
    "    count: 500\n"
    "    region: {lo: [0, 0, 0], hi: [0.8, 0.8, 0.8]}\n";

std::array<int, 3> counts_by_template(const World& w) {
  std::array<int, 3> n{};
  for (const int id : w.particles().template_id) ++n[std::size_t(id)];
  return n;
}

TEST(ScenePotatoTemplates, MixFillFollowsTheWeightsWithoutOverlaps) {
  const Scene s = load_text(kMixHead + kMix500 + kSimulation);
  ASSERT_EQ(s.fills.size(), 1u);
  EXPECT_EQ(s.fills[0].mix_templates, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(s.fills[0].mix_weights, (std::vector<double>{238, 233, 29}));
  std::vector<FillEvent> events;
  Simulation sim = Simulation::from_scene(s, [&](const FillEvent& e) { events.push_back(e); });
  ASSERT_EQ(sim.world().particles().size(), 500u);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(fill_line(events[0]),
            "fill[0] {potato_round: 238, potato_oval: 233, potato_irregular: 29}: +500 at t = 0.000 s (500/500)");
  // Each count is binomial(500, w / 500): the 99.9 % two-sided band is 500 p +- 3.29 sqrt(500 p (1 - p)),
  // i.e. 238 +- 36.7, 233 +- 36.7 and 29 +- 17.2. (Seed 5 gives 239, 226, 35.)
  const std::array<int, 3> n = counts_by_template(sim.world());
  const std::array<double, 3> p = {238 / 500.0, 233 / 500.0, 29 / 500.0};
  for (std::size_t k = 0; k < 3; ++k) {
    const double band = 3.29 * std::sqrt(500.0 * p[k] * (1.0 - p[k]));
    EXPECT_NEAR(n[k], 500.0 * p[k], band) << "template " << k;
    EXPECT_GT(n[k], 0);
  }
  // Mixed bounding radii, still no two bounding spheres overlap and every one is inside the region.
  const ParticleState& ps = sim.world().particles();
  const auto radius = [&](std::size_t i) { return s.model.templates[std::size_t(ps.template_id[i])].bounding_radius; };
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_TRUE((ps.position[i].array() >= radius(i)).all() && ((0.8 - ps.position[i].array()) >= radius(i)).all());
    for (std::size_t j = i + 1; j < ps.size(); ++j)
      ASSERT_GE((ps.position[i] - ps.position[j]).norm(), radius(i) + radius(j)) << i << " " << j;
  }
}

TEST(ScenePotatoTemplates, MixFillBySpheresHasNoOverlappingSpheres) {
  const Scene s = load_text(kMixHead +
                            "  - templates: {potato_round: 1, potato_oval: 1, potato_irregular: 1}\n"
                            "    count: 150\n    overlap_by_spheres: true\n"
                            "    region: {lo: [0, 0, 0], hi: [0.2, 0.2, 0.2]}\n" +
                            kSimulation);
  Simulation sim = Simulation::from_scene(s);
  const World& w = sim.world();
  const ParticleState& ps = w.particles();
  EXPECT_GT(ps.size(), 50u);
  std::vector<std::pair<std::size_t, Sphere>> spheres;  // (clump, world sphere)
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (const Sphere& sp : s.model.templates[std::size_t(ps.template_id[i])].spheres)
      spheres.push_back({i, Sphere{ps.position[i] + ps.orientation[i] * sp.centre, sp.radius}});
  for (std::size_t a = 0; a < spheres.size(); ++a)
    for (std::size_t b = a + 1; b < spheres.size(); ++b)
      if (spheres[a].first != spheres[b].first) {
        ASSERT_GE((spheres[a].second.centre - spheres[b].second.centre).norm(),
                  (spheres[a].second.radius + spheres[b].second.radius) * (1.0 - 1e-12));
      }
  const std::array<int, 3> n = counts_by_template(w);
  for (int k : n) EXPECT_GT(k, 0);
}

TEST(ScenePotatoTemplates, SameSeedSameTemplatesOtherSeedOthers) {
  const std::string text = kMixHead + kMix500 + kSimulation;
  const Scene a = load_text(text, {"fill[0].count=200"}), b = load_text(text, {"fill[0].count=200"}),
              c = load_text(text, {"fill[0].count=200", "simulation.seed=6"});
  Simulation sa = Simulation::from_scene(a), sb = Simulation::from_scene(b), sc = Simulation::from_scene(c);
  EXPECT_EQ(sa.world().particles().template_id, sb.world().particles().template_id);
  EXPECT_EQ(encode_checkpoint(sa.checkpoint()), encode_checkpoint(sb.checkpoint()));
  EXPECT_NE(sa.world().particles().template_id, sc.world().particles().template_id);
}

// A single `template:` draws no template: the positions are those of a one-template request, which the
// mix of that one template also gives only after its extra draws (so they differ).
TEST(ScenePotatoTemplates, SingleTemplateEntryDrawsNoTemplate) {
  const std::string region = "    count: 50\n    region: {lo: [0, 0, 0], hi: [0.3, 0.3, 0.3]}\n";
  const Scene single = load_text(kMixHead + "  - template: potato_oval\n" + region + kSimulation);
  const Scene mix = load_text(kMixHead + "  - templates: {potato_oval: 1}\n" + region + kSimulation);
  EXPECT_TRUE(single.fills[0].mix_templates.empty());
  EXPECT_EQ(single.fills[0].label, "potato_oval");
  Simulation a = Simulation::from_scene(single), b = Simulation::from_scene(mix);
  World& w = a.world();
  std::mt19937_64 rng(5);
  PackingRequest r;
  r.template_id = 1;
  r.count = 50;
  r.region_hi = Vec3::Constant(0.3);
  r.max_attempts = 500 * 50;
  // Against a fresh empty world of the same model, as the scene's first pass saw it.
  World empty(single.model);
  const std::vector<ClumpInit> expected = random_packing(empty, r, rng);
  ASSERT_EQ(w.particles().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(w.particles().position[i], expected[i].pose.position);
  EXPECT_NE(b.world().particles().position[0], w.particles().position[0]);
}

// Size variants of a coarse one-sphere fill (cheap): K = 200 per-axis factors.
const std::string kVariants =
    "materials: paper_table4\n"               // 1
    "templates:\n"                            // 2
    "  seed_potato:\n"                        // 3
    "    material: potato\n"                  // 4
    "    shape: round\n"                      // 5
    "    dimensions: [0.09, 0.074, 0.063]\n"  // 6
    "    resolution: 4\n"                     // 7
    "    fill: {spheres: 1, cell: 0.008}\n"   // 8
    "    size_sd: [0.009, 0.006, 0.005]\n"    // 9
    "    size_variants: 200\n";               // 10

TEST(ScenePotatoTemplates, SizeVariantsHaveTheStatedMeanAndSpread) {
  const Scene s = load_text(kVariants + kSimulation);
  constexpr int kK = 200;
  ASSERT_EQ(s.model.templates.size(), std::size_t(kK));
  ASSERT_EQ(s.template_fills.size(), std::size_t(kK));
  const Vec3 mean_dims(0.09, 0.074, 0.063), sd(0.009, 0.006, 0.005);
  Vec3 sum = Vec3::Zero(), sum2 = Vec3::Zero();
  for (int k = 0; k < kK; ++k) {
    const TemplateFillReport& r = s.template_fills[std::size_t(k)];
    EXPECT_EQ(r.name, "seed_potato#" + std::to_string(k));
    EXPECT_EQ(s.model.templates[std::size_t(k)].name, r.name);
    // The filled mesh's extents are the dimensions times the factors; truncated at +-2 SD.
    EXPECT_NEAR((r.dimensions - mean_dims.cwiseProduct(r.scale)).norm(), 0.0, 1e-12);
    EXPECT_TRUE(((r.dimensions - mean_dims).cwiseAbs().array() <= 2.0 * sd.array() + 1e-12).all()) << k;
    EXPECT_NEAR(s.model.templates[std::size_t(k)].mass / (kPotatoDensity * r.fill.mesh_volume), 1.0, 1e-9);
    sum += r.dimensions;
    sum2 += r.dimensions.cwiseProduct(r.dimensions);
  }
  // A normal truncated at +-2 SD has SD 0.8796 sd. The mean of K is within 4 x 0.8796 sd / sqrt(K) of
  // the dimension (4 standard errors: a chance of 6e-5 per axis for a random seed); the sample SD is
  // within 4 x its standard error, sqrt((kurtosis - 1) / (4 K)) x 0.8796 sd with the truncated normal's
  // kurtosis 2.366, of 0.8796 sd. (Seed 5 gives means 90.18, 73.56, 62.65 mm and SDs 8.05, 5.30, 4.27 mm.)
  const double sd_factor = 0.8796;
  for (int a = 0; a < 3; ++a) {
    const double mean = sum[a] / kK, sample_sd = std::sqrt((sum2[a] - kK * mean * mean) / (kK - 1));
    EXPECT_NEAR(mean, mean_dims[a], 4.0 * sd_factor * sd[a] / std::sqrt(double(kK))) << "axis " << a;
    EXPECT_NEAR(sample_sd, sd_factor * sd[a], 4.0 * std::sqrt(1.366 / (4.0 * kK)) * sd_factor * sd[a]) << "axis " << a;
  }
}

TEST(ScenePotatoTemplates, SizeVariantsFollowTheSeedAndFillsDrawAmongThem) {
  const std::string text = kVariants +
                           "fill:\n  - {template: seed_potato, count: 40, region: {lo: [0, 0, 0], hi: "
                           "[0.6, 0.6, 0.6]}}\n" +
                           kSimulation;
  const std::vector<std::string> few = {"templates.seed_potato.size_variants=8"};
  std::vector<std::string> other = few;
  other.push_back("simulation.seed=6");
  const Scene a = load_text(text, few), b = load_text(text, few), c = load_text(text, other);
  ASSERT_EQ(a.template_fills.size(), 8u);
  bool differs = false;
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(a.template_fills[k].scale, b.template_fills[k].scale);
    differs = differs || a.template_fills[k].scale != c.template_fills[k].scale;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.fills[0].mix_templates.size(), 8u);
  EXPECT_EQ(a.fills[0].label, "seed_potato (8 size variants)");
  Simulation sim = Simulation::from_scene(a);
  ASSERT_EQ(sim.world().particles().size(), 40u);
  std::map<int, int> used;
  for (const int id : sim.world().particles().template_id) ++used[id];
  EXPECT_GE(used.size(), 5u);  // 40 uniform draws among 8: all 8 expected; < 5 has a chance below 1e-9
  for (const auto& [id, n] : used) EXPECT_LT(id, 8);
}

// ---- errors: file, line, key path and expectation ----

const std::string kErrHead =
    "materials: paper_table4\n"  // 1
    "templates:\n"               // 2
    "  spud:\n"                  // 3
    "    material: potato\n";    // 4

TEST(ScenePotatoTemplateErrors, FillNeedsAtLeastOneSphere) {
  expect_names(scene_error_of(kErrHead + "    shape: round\n    fill: {spheres: 0}\n" + kSimulation), 6,
               "templates.spud.fill.spheres", "expected a whole number of spheres in [1, 1000], got 0");
}

TEST(ScenePotatoTemplateErrors, SpheresAndShapeTogether) {
  expect_names(scene_error_of(kErrHead + "    spheres: [[0, 0, 0, 0.01]]\n    shape: round\n" + kSimulation), 4,
               "templates.spud", "expected exactly one of spheres (a list [[x, y, z, r], ...]), mesh");
  expect_names(scene_error_of(kErrHead + "    spheres: [[0, 0, 0, 0.01]]\n    mesh: {file: a.obj}\n" + kSimulation), 4,
               "templates.spud", "more than one shape given");
  expect_names(scene_error_of(kErrHead + "    density: 1000\n" + kSimulation), 4, "templates.spud",
               "missing the clump's shape");
  expect_names(scene_error_of(kErrHead + "    spheres: [[0, 0, 0, 0.01]]\n    fill: {spheres: 3}\n" + kSimulation), 6,
               "templates.spud.fill", "fill applies to a mesh or shape template");
}

TEST(ScenePotatoTemplateErrors, UnknownShape) {
  expect_names(scene_error_of(kErrHead + "    shape: square\n    fill: {spheres: 3}\n" + kSimulation), 5,
               "templates.spud.shape", "expected round, oval or irregular, got 'square'");
}

TEST(ScenePotatoTemplateErrors, NonPositiveDimensions) {
  expect_names(scene_error_of(kErrHead +
                              "    shape: oval\n    dimensions: [0.09, -0.07, 0.06]\n"
                              "    fill: {spheres: 3}\n" +
                              kSimulation),
               6, "templates.spud.dimensions[1]", "expected a dimension [L, W, T] > 0 in m, got -0.07");
  expect_names(scene_error_of(kErrHead + "    shape: oval\n    dimensions: [0.09, 0.07]\n    fill: {spheres: 3}\n" +
                              kSimulation),
               6, "templates.spud.dimensions", "expected [L, W, T] in m");
  expect_names(scene_error_of(kErrHead + "    shape: oval\n    resolution: 1\n    fill: {spheres: 3}\n" + kSimulation),
               6, "templates.spud.resolution", "expected a whole number in [2, 100], got 1");
}

TEST(ScenePotatoTemplateErrors, OpenMeshNamesTheFileAndTheDefect) {
  const auto dir = temp_dir();
  TriangleMesh mesh = make_potato_mesh(PotatoShape::kRound, paper_shape_dimensions(PotatoShape::kRound), 4);
  mesh.triangles.pop_back();  // a hole
  write_obj((dir / "open.obj").string(), mesh, "open");
  const std::string path =
      write_file(dir, "scene.yaml",
                 kErrHead + "    mesh: {file: open.obj, unit: mm}\n" + "    fill: {spheres: 3}\n" + kSimulation);
  try {
    load_scene(path);
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    expect_names({path, e.what()}, 5, "templates.spud.mesh.file", "is not a closed, consistently wound surface (edge");
    EXPECT_THAT(e.what(), HasSubstr((dir / "open.obj").string()));
  }
  expect_names(scene_error_of(kErrHead + "    mesh: {file: none.obj}\n    fill: {spheres: 3}\n" + kSimulation), 5,
               "templates.spud.mesh.file", "not found");
}

TEST(ScenePotatoTemplateErrors, SizeKeys) {
  const std::string shape = kErrHead + "    shape: round\n    fill: {spheres: 1, cell: 0.01}\n";  // lines 5-6
  expect_names(scene_error_of(shape + "    size_sd: [0.01, 0.01, 0.01]\n" + kSimulation), 7, "templates.spud.size_sd",
               "size_sd and size_variants go together");
  expect_names(scene_error_of(shape + "    size_sd: [0.01, 0.05, 0.01]\n    size_variants: 2\n" + kSimulation), 7,
               "templates.spud.size_sd[1]", "expected a standard deviation below half the dimension (0.03775 m)");
  expect_names(scene_error_of(shape + "    size_sd: [0.01, 0.01, 0.01]\n    size_variants: 0\n" + kSimulation), 8,
               "templates.spud.size_variants", "expected a whole number in [1, 1000], got 0");
  expect_names(scene_error_of(kErrHead + "    spheres: [[0, 0, 0, 0.01]]\n    size_variants: 2\n" + kSimulation), 6,
               "templates.spud.size_variants", "applies to a mesh or shape template");
  expect_names(
      scene_error_of("materials: paper_table4\ntemplates:\n  a#1: {material: potato, spheres: [[0, 0, 0, 0.01]]}\n" +
                     kSimulation),
      3, "templates.a#1", "may not contain '#'");
}

TEST(ScenePotatoTemplateErrors, MixEntries) {
  const std::string region = "    count: 5\n    region: {lo: [0, 0, 0], hi: [0.3, 0.3, 0.3]}\n";
  expect_names(
      scene_error_of(kMixHead + "  - template: potato_round\n    templates: {potato_oval: 1}\n" + region + kSimulation),
      8, "fill[0].templates", "both template and templates given");
  expect_names(scene_error_of(kMixHead + "  - templates: {potato_round: 1, tater: 2}\n" + region + kSimulation), 7,
               "fill[0].templates.tater",
               "unknown template 'tater'; expected potato_round, potato_oval or potato_irregular");
  expect_names(scene_error_of(kMixHead + "  - templates: {potato_round: 0}\n" + region + kSimulation), 7,
               "fill[0].templates.potato_round", "expected a weight > 0, got 0");
  expect_names(scene_error_of(kMixHead + "  - templates: [potato_round]\n" + region + kSimulation), 7,
               "fill[0].templates", "expected a map of template names to weights");
  expect_names(scene_error_of(kMixHead + "  - templates: {potato_round: 1}\n    evry: 1\n" + region + kSimulation), 8,
               "fill[0].evry", "unknown key 'evry'; expected templates, template, count");
  // The region must hold the largest template of the mix (potato_irregular, bounding radius 31 mm).
  expect_names(scene_error_of(kMixHead +
                              "  - templates: {potato_round: 1, potato_irregular: 1}\n    count: 5\n"
                              "    region: {lo: [0, 0, 0], hi: [0.05, 0.3, 0.3]}\n" +
                              kSimulation),
               9, "fill[0].region", "cannot hold one 'potato_irregular' clump");
}

}  // namespace
}  // namespace spudsim
