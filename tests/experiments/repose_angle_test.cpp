// The repose-angle measurement (experiments/calibration/repose_angle.h) on synthetic heaps of known angle.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "experiments/calibration/repose_angle.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// A cone of half-base R and angle `deg` about (ax, ay) on the floor z = fz: spheres of radius r whose
// tops lie on its surface (jittered down by up to `rough`), on rings every 4 mm with a sphere every
// 4 mm of arc (angle 0 included, so each axis direction has a sphere at the rim), plus `inside` spheres
// at random below the surface, which neither method may see.
std::vector<HeapSphere> cone(double deg, double R, double r, double rough, int inside, double ax = 0.0, double ay = 0.0,
                             double fz = 0.0) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double slope = std::tan(deg * M_PI / 180.0);
  std::vector<HeapSphere> out;
  const auto add = [&](double s, double phi, double top) {
    out.push_back({Vec3(ax + s * std::cos(phi), ay + s * std::sin(phi), fz + top - r), r});
  };
  for (double s = 0.0; s <= R - r + 1e-12; s += 0.004) {
    const int n = std::max(1, int(std::floor(2.0 * M_PI * s / 0.004)));
    for (int k = 0; k < n; ++k) add(s, 2.0 * M_PI * k / n, (R - s) * slope - rough * u(rng));
  }
  add(R - r, 0.0, r * slope);  // rim spheres exactly on each axis
  add(R - r, M_PI / 2, r * slope);
  add(R - r, M_PI, r * slope);
  add(R - r, 3 * M_PI / 2, r * slope);
  for (int i = 0; i < inside; ++i) {
    const double s = (R - r) * std::sqrt(u(rng)), phi = 2.0 * M_PI * u(rng);
    add(s, phi, ((R - s) * slope - r) * u(rng));
  }
  return out;
}

TEST(ReposeAngle, AnExactConeReadsItsAngleBothWays) {
  for (const double deg : {20.0, 24.39, 35.0}) {
    const auto heap = cone(deg, 0.218, 0.004, 0.0, 500);
    const ReposeMeasurement m = measure_repose(heap, {});
    for (const ProfileAngle& p : m.profiles) {
      EXPECT_NEAR(p.paper_deg, deg, 0.5) << p.direction;
      EXPECT_NEAR(p.envelope_deg, deg, 0.5)
          << p.direction << " bins " << p.envelope_bins << " half base " << p.half_base;
      EXPECT_GE(p.envelope_bins, 3);
    }
    EXPECT_NEAR(m.paper_mean_deg, deg, 0.5);
    EXPECT_NEAR(m.envelope_mean_deg, deg, 0.5);
    EXPECT_NEAR(m.envelope_all_deg, deg, 0.5);
  }
}

TEST(ReposeAngle, ARoughSurfaceOffTheOriginStillReadsWithinHalfADegree) {
  const auto heap = cone(28.0, 0.2, 0.01, 0.004, 800, 0.3, -0.1, 0.05);
  ReposeSettings s;
  s.axis_x = 0.3;
  s.axis_y = -0.1;
  s.floor_z = 0.05;
  const ReposeMeasurement m = measure_repose(heap, s);
  EXPECT_NEAR(m.height, 0.2 * std::tan(28.0 * M_PI / 180.0), 0.004);
  EXPECT_NEAR(m.envelope_mean_deg, 28.0, 0.5);
  // The paper's method reads the apex, which the roughness lowers by up to 4 mm: a degree lower.
  EXPECT_LT(m.paper_mean_deg, 28.0);
  EXPECT_GT(m.paper_mean_deg, 26.5);
}

// The paper's simulated heap: base 436 mm, height 99 mm -> atan(99 / 218) = 24.42 degrees (its 24.39).
TEST(ReposeAngle, ThePapersBaseAndHeight) {
  std::vector<HeapSphere> heap = {{Vec3(0, 0, 0.099 - 0.01), 0.01}};
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)})
    heap.push_back({0.208 * d + Vec3(0, 0, 0.01), 0.01});
  const ReposeMeasurement m = measure_repose(heap, {});
  EXPECT_NEAR(m.height, 0.099, 1e-12);
  for (const ProfileAngle& p : m.profiles) {
    EXPECT_NEAR(p.half_base, 0.218, 1e-12);
    EXPECT_NEAR(p.paper_deg, std::atan(99.0 / 218.0) * 180.0 / M_PI, 1e-9);
    EXPECT_TRUE(std::isnan(p.envelope_deg)) << "two spheres per side are no surface to fit";
  }
}

TEST(ReposeAngle, SpheresAboveTheCeilingAreNotHeap) {
  auto heap = cone(25.0, 0.2, 0.005, 0.0, 100);
  heap.push_back({Vec3(0.01, 0.0, 0.6), 0.03});  // a potato wedged in the lifted drum
  ReposeSettings s;
  EXPECT_GT(measure_repose(heap, s).paper_mean_deg, 50.0);
  s.ceiling_z = 0.3;
  const ReposeMeasurement m = measure_repose(heap, s);
  EXPECT_EQ(m.excluded, 1);
  EXPECT_NEAR(m.paper_mean_deg, 25.0, 0.5);
}

TEST(ReposeAngle, BadInputIsNamed) {
  const auto message = [](const std::vector<HeapSphere>& h, const ReposeSettings& s) {
    try {
      measure_repose(h, s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message({}, {}), HasSubstr("no spheres"));
  EXPECT_THAT(message({{Vec3(0, 0, 0.1), -0.01}}, {}), HasSubstr("sphere 0"));
  ReposeSettings bad;
  bad.fit_from = 0.9;
  EXPECT_THAT(message({{Vec3(0, 0, 0.1), 0.01}}, bad), HasSubstr("fit_from < fit_to"));
  ReposeSettings below;
  below.floor_z = 1.0;
  EXPECT_THAT(message({{Vec3(0, 0, 0.1), 0.01}}, below), HasSubstr("no sphere reaches above the floor"));
}

}  // namespace
}  // namespace spudsim
