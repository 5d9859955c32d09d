// Zones defined after a run, on the saved frames: counts and mean speeds against the known motion of
// three free spheres, and the errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/zone_series.h"
#include "run/runner.h"
#include "test_support.h"

namespace spudsim {
namespace {

// Three spheres in zero gravity, far apart: they keep their velocities exactly.
const char* kFreeSpheres = R"(materials: {builtin: paper_table4}
templates:
  ball: {material: potato, spheres: [[0, 0, 0, 0.02]]}
particles:
  - {template: ball, position: [-0.1, 0, 0], velocity: [0, 0, 5]}
  - {template: ball, position: [0.0, 0, 0], velocity: [1, 0, 0], angular_velocity: [0, 0, 3]}
  - {template: ball, position: [0.1, 0, 0], velocity: [0, 2, 0]}
simulation: {dt: 1.0e-4, duration: 0.01, output_interval: 0.005, gravity: [0, 0, 0]}
)";

TEST(ZoneSeries, CountsAndMeansOfTheSpheresInTheBox) {
  const std::string dir = temp_dir().string();
  const Scene scene = load_scene(write_file(dir, "free.yaml", kFreeSpheres));
  RunOptions options;
  options.out_dir = dir + "/out";
  options.on_message = [](const std::string&) {};
  const RunSummary run = run_scene(scene, options);
  const std::vector<ZoneSample> s = zone_series(run.results_path, Vec3(-0.05, -0.1, -0.1), Vec3(0.2, 0.1, 0.1));
  ASSERT_EQ(s.size(), 3u);  // frames at 0, 0.005 and 0.01 s
  for (const ZoneSample& z : s) {
    EXPECT_EQ(z.count, 2);
    EXPECT_NEAR(z.mean_speed, 1.5, 1e-12);          // (1 + 2) / 2 m/s
    EXPECT_NEAR(z.mean_angular_speed, 1.5, 1e-12);  // (3 + 0) / 2 rad/s
  }
  EXPECT_NEAR(s.back().time, 0.01, 1e-9);
  const std::vector<ZoneSample> empty = zone_series(run.results_path, Vec3(1, 1, 1), Vec3(2, 2, 2));
  EXPECT_EQ(empty[0].count, 0);
  EXPECT_EQ(empty[0].mean_speed, 0.0);
  write_zone_csv(dir + "/zone.csv", s);
  std::ifstream in(dir + "/zone.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "time_s,count,mean_speed_m_s,mean_angular_speed_rad_s");
}

TEST(ZoneSeries, ErrorsNameTheFileOrTheBox) {
  const std::string dir = temp_dir().string();
  try {
    zone_series(dir + "/none.h5", Vec3::Zero(), Vec3::Ones());
    FAIL() << "no error";
  } catch (const ZoneError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("none.h5: no such file"));
  }
  const std::string text = write_file(dir, "text.h5", "not hdf5");
  try {
    zone_series(text, Vec3::Zero(), Vec3::Ones());
    FAIL() << "no error";
  } catch (const ZoneError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("text.h5: not an HDF5 file"));
  }
  EXPECT_THROW(zone_series(text, Vec3::Ones(), Vec3::Zero()), ZoneError);
}

}  // namespace
}  // namespace spudsim
