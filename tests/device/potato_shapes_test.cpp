// The three potato shape types as closed meshes (src/device/potato_shapes.h), their exact mass
// properties, inside test and OBJ files, and their multi-sphere fill (src/device/sphere_fill.h).
#include "device/potato_shapes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "device/sphere_fill.h"
#include "io/mesh_loader.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

constexpr int kModelResolution = 10;  // as committed in models/potatoes/

TriangleMesh paper_mesh(PotatoShape shape, int resolution = kModelResolution) {
  return make_potato_mesh(shape, paper_shape_dimensions(shape), resolution);
}

// The message of the std::invalid_argument that `f` throws ("" and a failure if it throws none).
template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument thrown";
  return "";
}

// ---- dimensions and shape indices ----

TEST(PotatoShapes, MixWeightedMeanIsThePapersMeanSeed) {
  // Shi et al.: 500 seeds, round : oval : irregular = 238 : 233 : 29, mean 89.5 x 74 x 63 mm.
  EXPECT_EQ(kPaperShapeMix[0] + kPaperShapeMix[1] + kPaperShapeMix[2], 500);
  Vec3 mean = Vec3::Zero();
  for (std::size_t s = 0; s < kPotatoShapes.size(); ++s) {
    const PotatoDimensions d = paper_shape_dimensions(kPotatoShapes[s]);
    mean += kPaperShapeMix[s] * Vec3(d.length, d.width, d.thickness) / 500.0;
  }
  EXPECT_NEAR(1e3 * mean.x(), 89.5, 0.1);
  EXPECT_NEAR(1e3 * mean.y(), 74.0, 0.1);
  EXPECT_NEAR(1e3 * mean.z(), 63.0, 0.1);
}

TEST(PotatoShapes, ShapeIndicesLieInTheirClasses) {
  EXPECT_DOUBLE_EQ(shape_index({0.1, 0.05, 0.1}), 200.0);  // f = L^2 / (W T) x 100
  EXPECT_DOUBLE_EQ(shape_index({100, 50, 100}), 200.0);    // dimensionless
  const double expected[] = {137.0, 213.6, 171.8};         // the documented values
  for (std::size_t s = 0; s < kPotatoShapes.size(); ++s) {
    const PotatoShape shape = kPotatoShapes[s];
    const double f = shape_index(paper_shape_dimensions(shape));
    const ShapeIndexRange range = shape_index_class(shape);
    EXPECT_GT(f, range.lo) << potato_shape_name(shape);
    EXPECT_LE(f, range.hi) << potato_shape_name(shape);
    EXPECT_NEAR(f, expected[s], 0.05) << potato_shape_name(shape);
  }
  EXPECT_LE(shape_index_class(PotatoShape::kRound).hi, shape_index_class(PotatoShape::kOval).lo);
  EXPECT_STREQ(potato_shape_name(PotatoShape::kRound), "round");
  EXPECT_STREQ(potato_shape_name(PotatoShape::kOval), "oval");
  EXPECT_STREQ(potato_shape_name(PotatoShape::kIrregular), "irregular");
}

// ---- meshes ----

TEST(PotatoMesh, ClosedOutwardAndBoxedByItsDimensions) {
  for (PotatoShape shape : kPotatoShapes) {
    for (int resolution : {2, 5, kModelResolution, 24}) {
      const PotatoDimensions d = paper_shape_dimensions(shape);
      const TriangleMesh mesh = make_potato_mesh(shape, d, resolution);
      SCOPED_TRACE(std::string(potato_shape_name(shape)) + " resolution " + std::to_string(resolution));
      EXPECT_EQ(manifold_defect(mesh), "");
      EXPECT_TRUE(is_closed_manifold(mesh));
      EXPECT_EQ(mesh.triangles.size(), std::size_t(8 * resolution * (2 * resolution - 1)));
      EXPECT_EQ(mesh.vertices.size(), std::size_t(4 * resolution * (2 * resolution - 1) + 2));
      EXPECT_GT(mesh_mass_properties(mesh).volume, 0.0);  // outward
      const Bounds b = bounding_box(mesh);
      const Vec3 half = 0.5 * Vec3(d.length, d.width, d.thickness);
      EXPECT_LT((b.hi - half).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LT((b.lo + half).cwiseAbs().maxCoeff(), 1e-15);
    }
  }
}

TEST(PotatoMesh, EllipsoidVolumeAndInertiaConvergeAsOneOverResolutionSquared) {
  // An inscribed UV ellipsoid: measured volume error -1.00/r^2 .. -1.03/r^2 (r = 4 .. 64) and inertia
  // error within -1.8/r^2. Tolerances: |volume error| in (0.9, 1.1) / r^2, |inertia error| < 2 / r^2.
  const PotatoDimensions d = paper_shape_dimensions(PotatoShape::kRound);
  const double a = d.length / 2, b = d.width / 2, c = d.thickness / 2, volume = 4.0 / 3.0 * M_PI * a * b * c;
  const Vec3 inertia = volume / 5.0 * Vec3(b * b + c * c, a * a + c * c, a * a + b * b);
  double previous = 1.0;
  for (int r : {4, 8, 16, 32}) {
    const MeshMassProperties mp = mesh_mass_properties(make_potato_mesh(PotatoShape::kRound, d, r));
    const double error = mp.volume / volume - 1.0;
    EXPECT_LT(error, -0.9 / (r * r)) << "r = " << r;  // inscribed: always under
    EXPECT_GT(error, -1.1 / (r * r)) << "r = " << r;
    EXPECT_LT(std::abs(error), previous);
    previous = std::abs(error);
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(std::abs(mp.inertia_per_density(k, k) / inertia[k] - 1.0), 2.0 / (r * r)) << "r = " << r;
    EXPECT_LT(mp.centroid.norm(), 1e-15);
    EXPECT_LT((mp.inertia_per_density - Mat3(mp.inertia_per_density.diagonal().asDiagonal())).cwiseAbs().maxCoeff(),
              1e-12 * inertia.minCoeff());
  }
}

TEST(PotatoMesh, EggAndIrregularShapesAreOffCentreAsDocumented) {
  // The oval's fuller end is +x, so its centroid lies on +x; the round one is symmetric.
  EXPECT_LT(mesh_mass_properties(paper_mesh(PotatoShape::kRound)).centroid.norm(), 1e-15);
  const Vec3 oval = mesh_mass_properties(paper_mesh(PotatoShape::kOval)).centroid;
  EXPECT_GT(oval.x(), 1e-3);
  EXPECT_LT(std::abs(oval.y()) + std::abs(oval.z()), 1e-15);
  // The irregular shape differs from the ellipsoid of its box by its bumps, yet stays within it.
  const PotatoDimensions d = paper_shape_dimensions(PotatoShape::kIrregular);
  const TriangleMesh irregular = paper_mesh(PotatoShape::kIrregular);
  const TriangleMesh ellipsoid = make_potato_mesh(PotatoShape::kRound, d, kModelResolution);
  double max_difference = 0.0;
  for (std::size_t v = 0; v < irregular.vertices.size(); ++v)
    max_difference = std::max(max_difference, (irregular.vertices[v] - ellipsoid.vertices[v]).norm());
  EXPECT_GT(max_difference, 2e-3);
  EXPECT_GT(mesh_mass_properties(irregular).centroid.norm(), 2e-4);
}

TEST(PotatoMesh, SameInputGivesTheSameMesh) {
  for (PotatoShape shape : kPotatoShapes) {
    const TriangleMesh a = paper_mesh(shape), b = paper_mesh(shape);
    EXPECT_EQ(a.triangles, b.triangles);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (std::size_t v = 0; v < a.vertices.size(); ++v) EXPECT_EQ(a.vertices[v], b.vertices[v]);
  }
}

TEST(PotatoMesh, RejectsBadDimensionsAndResolution) {
  const PotatoDimensions d = paper_shape_dimensions(PotatoShape::kRound);
  EXPECT_THAT(invalid_argument_message([&] {
                make_potato_mesh(PotatoShape::kRound, {0.0, d.width, d.thickness}, 10);
              }),
              HasSubstr("length must be finite and > 0, got 0"));
  EXPECT_THAT(invalid_argument_message([&] {
                make_potato_mesh(PotatoShape::kOval, {d.length, -0.01, d.thickness}, 10);
              }),
              HasSubstr("width must be finite and > 0"));
  EXPECT_THAT(invalid_argument_message([&] {
                make_potato_mesh(PotatoShape::kIrregular, {d.length, d.width, NAN}, 10);
              }),
              HasSubstr("thickness must be finite and > 0"));
  EXPECT_THAT(invalid_argument_message([&] { make_potato_mesh(PotatoShape::kRound, d, 1); }),
              HasSubstr("resolution must be >= 2, got 1"));
}

// ---- mesh utilities on boxes ----

TEST(MeshMassProperties, UnitCubeIsExact) {
  const MeshMassProperties mp = mesh_mass_properties(make_box_mesh(Vec3::Zero(), Vec3::Ones()));
  EXPECT_NEAR(mp.volume, 1.0, 1e-12);
  EXPECT_LT((mp.centroid - Vec3::Constant(0.5)).norm(), 1e-12);
  EXPECT_LT((mp.inertia_per_density - Mat3::Identity() / 6.0).cwiseAbs().maxCoeff(), 1e-12);  // a^2 / 6
}

TEST(MeshMassProperties, OffsetBoxMatchesTheFormula) {
  // 2 x 1 x 4 box far from the origin: I = V / 12 (b^2 + c^2, a^2 + c^2, a^2 + b^2), no products.
  const MeshMassProperties mp = mesh_mass_properties(make_box_mesh(Vec3(10, 20, 30), Vec3(12, 21, 34)));
  EXPECT_NEAR(mp.volume, 8.0, 1e-11);
  EXPECT_LT((mp.centroid - Vec3(11, 20.5, 32)).norm(), 1e-11);
  const Mat3 expected = Vec3(8.0 / 12 * (1 + 16), 8.0 / 12 * (4 + 16), 8.0 / 12 * (4 + 1)).asDiagonal();
  EXPECT_LT((mp.inertia_per_density - expected).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((principal_moments(mp.inertia_per_density) - Vec3(8.0 / 12 * 5, 8.0 / 12 * 17, 8.0 / 12 * 20)).norm(),
            1e-10);
}

TEST(MeshUtilities, OpenOrMiswoundMeshesAreNotClosed) {
  EXPECT_TRUE(is_closed_manifold(make_box_mesh(Vec3::Zero(), Vec3::Ones())));
  TriangleMesh open = make_box_mesh(Vec3::Zero(), Vec3::Ones());
  open.triangles.pop_back();
  EXPECT_FALSE(is_closed_manifold(open));
  EXPECT_THAT(manifold_defect(open), HasSubstr("in that direction"));
  TriangleMesh flipped = make_box_mesh(Vec3::Zero(), Vec3::Ones());
  std::swap(flipped.triangles[3][0], flipped.triangles[3][1]);
  EXPECT_FALSE(is_closed_manifold(flipped));
  TriangleMesh bad_index = make_box_mesh(Vec3::Zero(), Vec3::Ones());
  bad_index.triangles[0][2] = 8;
  EXPECT_THAT(manifold_defect(bad_index), HasSubstr("vertex index 8 outside [0, 8)"));
  EXPECT_THAT(manifold_defect(TriangleMesh{}), HasSubstr("no triangles"));
  EXPECT_THAT(invalid_argument_message([&] { mesh_mass_properties(open); }), HasSubstr("mesh is not closed"));
  EXPECT_FALSE(is_closed_manifold(make_rectangle_mesh(1.0, 1.0, 2, 2)));
}

TEST(PointInMesh, BoxGridIncludingRaysThroughEdgesAndVertices) {
  // Grid points at multiples of 0.25 in [-1.5, 1.5]^3 about the box [-1, 1]^3: rays along +x through
  // y = z (the faces' diagonal edges), y, z = 0 and +-1 boundaries of the faces' projections. Points on
  // the surface are skipped (the test is defined off the surface).
  const TriangleMesh box = make_box_mesh(Vec3::Constant(-1), Vec3::Constant(1));
  int tested = 0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j)
      for (int k = -6; k <= 6; ++k) {
        const Vec3 p = 0.25 * Vec3(i, j, k);
        const double m = p.cwiseAbs().maxCoeff();
        if (m == 1.0) continue;
        EXPECT_EQ(point_in_mesh(box, p), m < 1.0) << p.transpose();
        ++tested;
      }
  EXPECT_EQ(tested, 13 * 13 * 13 - (9 * 9 * 9 - 7 * 7 * 7));  // all but the 386 on the surface
}

TEST(PointInMesh, PotatoAxisThroughItsPolesAndRings) {
  // The x axis runs through both pole vertices; y = 0 through ring vertices.
  for (PotatoShape shape : kPotatoShapes) {
    const TriangleMesh mesh = paper_mesh(shape);
    const PotatoDimensions d = paper_shape_dimensions(shape);
    const Vec3 c = mesh_mass_properties(mesh).centroid;
    EXPECT_TRUE(point_in_mesh(mesh, c)) << potato_shape_name(shape);
    EXPECT_TRUE(point_in_mesh(mesh, Vec3(0, 0, 0))) << potato_shape_name(shape);
    EXPECT_TRUE(point_in_mesh(mesh, Vec3(0.3 * d.length, 0, 0))) << potato_shape_name(shape);
    EXPECT_FALSE(point_in_mesh(mesh, Vec3(0.51 * d.length, 0, 0))) << potato_shape_name(shape);
    EXPECT_FALSE(point_in_mesh(mesh, Vec3(-0.51 * d.length, 0, 0))) << potato_shape_name(shape);
    EXPECT_FALSE(point_in_mesh(mesh, Vec3(0, 0.51 * d.width, 0))) << potato_shape_name(shape);
    EXPECT_FALSE(point_in_mesh(mesh, Vec3(0, 0, -0.51 * d.thickness))) << potato_shape_name(shape);
  }
  // The round type against the ellipsoid, away from the surface band between mesh and ellipsoid.
  const PotatoDimensions d = paper_shape_dimensions(PotatoShape::kRound);
  const TriangleMesh mesh = paper_mesh(PotatoShape::kRound);
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j)
      for (int k = -10; k <= 10; ++k) {
        const Vec3 p(0.05 * i * d.length, 0.05 * j * d.width, 0.05 * k * d.thickness);
        const double e = (2 * p.cwiseQuotient(Vec3(d.length, d.width, d.thickness))).squaredNorm();
        if (std::abs(e - 1.0) < 0.05) continue;
        EXPECT_EQ(point_in_mesh(mesh, p), e < 1.0) << p.transpose();
      }
}

// ---- OBJ files ----

TEST(PotatoObj, RoundTripThroughAssimp) {
  const auto dir = temp_dir();
  for (PotatoShape shape : kPotatoShapes) {
    const TriangleMesh mesh = paper_mesh(shape);
    const std::string path = (dir / "p.obj").string();
    write_obj(path, mesh, "a test\nsecond line");
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_THAT(text.str(), HasSubstr("# a test\n# second line\n# unit: mm"));
    const LoadedMesh loaded = load_mesh(path, 1e-3);  // the project's loader, unit mm
    ASSERT_EQ(loaded.mesh.vertices.size(), mesh.vertices.size());
    ASSERT_EQ(loaded.mesh.triangles.size(), mesh.triangles.size());
    double max_error = 0.0;  // assimp keeps floats: ~6e-8 x 0.05 m
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
      max_error = std::max(max_error, (loaded.mesh.vertices[v] - mesh.vertices[v]).cwiseAbs().maxCoeff());
    EXPECT_LT(max_error, 1e-8);
    EXPECT_TRUE(is_closed_manifold(loaded.mesh));
    EXPECT_NEAR(mesh_mass_properties(loaded.mesh).volume / mesh_mass_properties(mesh).volume, 1.0, 1e-6);
    const PotatoDimensions d = paper_shape_dimensions(shape);
    EXPECT_NEAR(loaded.bounds.hi.x() - loaded.bounds.lo.x(), d.length, 1e-8);
    EXPECT_NEAR(loaded.bounds.hi.y() - loaded.bounds.lo.y(), d.width, 1e-8);
    EXPECT_NEAR(loaded.bounds.hi.z() - loaded.bounds.lo.z(), d.thickness, 1e-8);
  }
}

TEST(PotatoObj, GeneratorWritesTheThreeModels) {
  const auto dir = temp_dir() / "models";
  write_potato_models(dir.string(), 4);
  for (PotatoShape shape : kPotatoShapes) {
    const std::string path = (dir / (std::string("potato_") + potato_shape_name(shape) + ".obj")).string();
    const LoadedMesh loaded = load_mesh(path, 1e-3);
    EXPECT_EQ(loaded.mesh.triangles.size(), std::size_t(8 * 4 * 7));
    EXPECT_TRUE(is_closed_manifold(loaded.mesh)) << path;
  }
  EXPECT_THROW(write_obj((dir / "no_such_folder" / "x.obj").string(), paper_mesh(PotatoShape::kRound), ""),
               std::runtime_error);
}

TEST(PotatoObj, CommittedModelsAreTheGeneratorsOutput) {
  // models/potatoes/*.obj are write_potato_models(folder, 10): regenerate them if a shape changes.
  for (PotatoShape shape : kPotatoShapes) {
    const std::string path =
        std::string(SPUDSIM_SOURCE_DIR) + "/models/potatoes/potato_" + potato_shape_name(shape) + ".obj";
    const LoadedMesh loaded = load_mesh(path, 1e-3);
    const TriangleMesh mesh = paper_mesh(shape);
    ASSERT_EQ(loaded.mesh.vertices.size(), mesh.vertices.size()) << path;
    EXPECT_EQ(loaded.mesh.triangles, mesh.triangles) << path;
    double max_error = 0.0;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
      max_error = std::max(max_error, (loaded.mesh.vertices[v] - mesh.vertices[v]).cwiseAbs().maxCoeff());
    EXPECT_LT(max_error, 1e-8) << path;
  }
}

// ---- the multi-sphere fill ----

// Fills of the committed models with the default options, computed once per test binary (each takes
// about 0.1 s optimised, 1 s under the sanitizers).
const SphereFill& paper_fill(PotatoShape shape, int spheres) {
  static std::map<std::pair<PotatoShape, int>, SphereFill> cache;
  auto it = cache.find({shape, spheres});
  if (it == cache.end())
    it = cache.emplace(std::make_pair(shape, spheres), fill_with_spheres(paper_mesh(shape), spheres)).first;
  return it->second;
}

// Bounds from the fills measured with the default options (cell = T / 40, about 1.5 mm; see
// models/potatoes/README.md): worst over the three shapes, N = 10: volume -11.8 %, inertia 18.9 %,
// inertia at the mass-matched density 8.0 %; N = 20: -7.2 %, 12.0 %, 5.2 %. Each bound is about 1.25 x
// the worst.
struct FillBound {
  int spheres;
  double volume, inertia, inertia_mass_matched;
};
constexpr FillBound kFillBounds[] = {{10, 0.15, 0.24, 0.10}, {20, 0.09, 0.15, 0.065}};

TEST(SphereFill, PotatoFillErrorsAreBoundedAndFallWithN) {
  for (PotatoShape shape : kPotatoShapes) {
    const TriangleMesh mesh = paper_mesh(shape);
    const MeshMassProperties mp = mesh_mass_properties(mesh);
    double previous_volume = 1.0, previous_inertia = 1.0;
    for (const FillBound& bound : kFillBounds) {
      SCOPED_TRACE(std::string(potato_shape_name(shape)) + " N = " + std::to_string(bound.spheres));
      const SphereFill& fill = paper_fill(shape, bound.spheres);
      const SphereFillReport& r = fill.report;
      ASSERT_EQ(fill.spheres.size(), std::size_t(bound.spheres));
      EXPECT_NEAR(r.mesh_volume, mp.volume, 1e-18);
      EXPECT_LT(r.volume_error, 0.0);  // inscribed spheres under-fill
      EXPECT_LT(std::abs(r.volume_error), bound.volume);
      EXPECT_LT(r.max_inertia_error, bound.inertia);
      EXPECT_LT(r.max_inertia_error_mass_matched, bound.inertia_mass_matched);
      EXPECT_NEAR(r.density_scale * r.fill_volume, r.mesh_volume, 1e-12 * r.mesh_volume);
      EXPECT_NEAR(r.volume_error, r.fill_volume / r.mesh_volume - 1.0, 1e-15);
      EXPECT_LT(std::abs(r.volume_error), previous_volume);
      EXPECT_LT(r.max_inertia_error, previous_inertia);
      previous_volume = std::abs(r.volume_error);
      previous_inertia = r.max_inertia_error;
      EXPECT_LT(r.centroid_offset, 1e-3);
      // The report's fill properties are the union's, as a clump template computes them.
      if (bound.spheres == 10) {
        const MassProperties u = union_mass_properties(fill.spheres, MassPropertiesOptions{});
        EXPECT_NEAR(r.fill_volume / u.volume, 1.0, 1e-3);
      }
      EXPECT_TRUE(r.mesh_principal_inertia[0] <= r.mesh_principal_inertia[1] &&
                  r.mesh_principal_inertia[1] <= r.mesh_principal_inertia[2]);
      EXPECT_TRUE(r.fill_principal_inertia[0] <= r.fill_principal_inertia[1] &&
                  r.fill_principal_inertia[1] <= r.fill_principal_inertia[2]);
    }
  }
}

TEST(SphereFill, NoSphereProtrudes) {
  // Inscribed (radius_scale 1): every point of every sphere, sampled at 0.999999 of its radius, is inside
  // (by the inside test, independent of the fill's distances); the reported protrusion is 0 to rounding,
  // far below a cell.
  const std::vector<Vec3> directions = [] {
    std::vector<Vec3> out;  // a Fibonacci sphere of 150 directions, and the axes
    for (int n = 0; n < 150; ++n) {
      const double z = 1.0 - (n + 0.5) / 75.0, s = std::sqrt(1.0 - z * z), phi = n * M_PI * (3.0 - std::sqrt(5.0));
      out.emplace_back(s * std::cos(phi), s * std::sin(phi), z);
    }
    for (int a = 0; a < 3; ++a) out.push_back(Vec3::Unit(a)), out.push_back(-Vec3::Unit(a));
    return out;
  }();
  for (PotatoShape shape : kPotatoShapes) {
    const TriangleMesh mesh = paper_mesh(shape);
    const SphereFill& fill = paper_fill(shape, 20);
    EXPECT_LT(fill.report.max_protrusion, 1e-12) << potato_shape_name(shape);
    EXPECT_LT(fill.report.max_protrusion, fill.report.cell);
    int outside = 0;
    for (const Sphere& s : fill.spheres)
      for (const Vec3& u : directions) outside += !point_in_mesh(mesh, s.centre + 0.999999 * s.radius * u);
    EXPECT_EQ(outside, 0) << potato_shape_name(shape);
  }
  // Inflated spheres protrude by (scale - 1) x radius, and say so; they fill more.
  const TriangleMesh mesh = paper_mesh(PotatoShape::kOval);
  SphereFillOptions inflated;
  inflated.radius_scale = 1.05;
  const SphereFill big = fill_with_spheres(mesh, 20, inflated);
  const SphereFill& exact = paper_fill(PotatoShape::kOval, 20);
  double largest = 0.0;
  for (const Sphere& s : big.spheres) largest = std::max(largest, s.radius);
  EXPECT_NEAR(big.report.max_protrusion, largest * 0.05 / 1.05, 1e-9);
  EXPECT_GT(big.report.volume_error, exact.report.volume_error);
}

TEST(SphereFill, CubeWithOneSphereIsItsInscribedSphere) {
  SphereFillOptions options;
  options.cell = 0.02;
  const SphereFill fill = fill_with_spheres(make_box_mesh(Vec3::Zero(), Vec3::Ones()), 1, options);
  ASSERT_EQ(fill.spheres.size(), 1u);
  EXPECT_LT((fill.spheres[0].centre - Vec3::Constant(0.5)).cwiseAbs().maxCoeff(), options.cell);
  EXPECT_NEAR(fill.spheres[0].radius, 0.5, options.cell);
  EXPECT_NEAR(fill.report.fill_volume, 4.0 / 3.0 * M_PI * std::pow(fill.spheres[0].radius, 3), 1e-12);
  EXPECT_DOUBLE_EQ(fill.report.cell, 0.02);
}

TEST(SphereFill, SameInputGivesIdenticalSpheres) {
  // A fresh fill against the one computed earlier in this process (paper_fill), bit for bit.
  const PotatoShape shape = PotatoShape::kIrregular;
  const SphereFill& a = paper_fill(shape, 20);
  const SphereFill b = fill_with_spheres(paper_mesh(shape), 20);
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  for (std::size_t s = 0; s < a.spheres.size(); ++s) {
    EXPECT_EQ(a.spheres[s].centre, b.spheres[s].centre);
    EXPECT_EQ(a.spheres[s].radius, b.spheres[s].radius);
  }
  EXPECT_EQ(a.report.fill_volume, b.report.fill_volume);
  EXPECT_EQ(a.report.max_inertia_error, b.report.max_inertia_error);
}

TEST(SphereFill, RejectsBadInputWithMessages) {
  const TriangleMesh mesh = paper_mesh(PotatoShape::kRound, 4);
  EXPECT_THAT(invalid_argument_message([&] { fill_with_spheres(mesh, 0); }),
              HasSubstr("sphere count must be >= 1, got 0"));
  TriangleMesh open = mesh;
  open.triangles.erase(open.triangles.begin() + 5);
  EXPECT_THAT(invalid_argument_message([&] { fill_with_spheres(open, 10); }), HasSubstr("not a closed manifold"));
  TriangleMesh inward = mesh;
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  EXPECT_THAT(invalid_argument_message([&] { fill_with_spheres(inward, 10); }), HasSubstr("inward-wound"));
  SphereFillOptions options;
  options.radius_scale = 0.0;
  EXPECT_THAT(invalid_argument_message([&] { fill_with_spheres(mesh, 10, options); }),
              HasSubstr("radius_scale must be finite and > 0"));
  options = {};
  options.cell = -1e-3;
  EXPECT_THAT(invalid_argument_message([&] { fill_with_spheres(mesh, 10, options); }), HasSubstr("cell must be"));
  options.cell = 1e-5;
  EXPECT_THAT(invalid_argument_message([&] { fill_with_spheres(mesh, 10, options); }), HasSubstr("more than 2e6"));
  options.cell = 0.05;  // 4 x 4 x 4 voxels (padded), every centre outside the 82 x 75.5 x 65 mm potato
  EXPECT_THAT(invalid_argument_message([&] { fill_with_spheres(mesh, 10, options); }),
              HasSubstr("no voxel centre of cell"));
  options = {};
  options.max_mass_grid = 2;
  EXPECT_THAT(invalid_argument_message([&] { fill_with_spheres(mesh, 10, options); }), HasSubstr("max_mass_grid"));
}

}  // namespace
}  // namespace spudsim
