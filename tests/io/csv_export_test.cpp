// `spudsim export` (io/csv_export.h): a results.h5 made by hand with every /device series, the exact CSV
// text of each file, part names from /parts, and the errors (missing, corrupt, no /device).
#include "io/csv_export.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/hdf5_handle.h"
#include "io/impact_results.h"
#include "run/impact_recorder.h"
#include "test_support.h"
#include "verify/test_worlds.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

void doubles(hid_t g, const std::string& name, const std::vector<double>& v, std::vector<hsize_t> dims = {}) {
  if (dims.empty()) dims = {hsize_t(v.size())};
  write_doubles(g, name, v.data(), dims, "-");
}
void ints(hid_t g, const std::string& name, const std::vector<std::int32_t>& v, std::vector<hsize_t> dims = {}) {
  if (dims.empty()) dims = {hsize_t(v.size())};
  write_int32s(g, name, v.data(), dims, "-");
}

// A results file with two parts ("spoons" and "box, left") and, when `device`, a /device group with two
// activity and clearing samples, two passages, one delivery and `load_samples` (0 or 1) load samples.
std::string write_results(const fs::path& dir, bool device, int load_samples = 1) {
  silence_hdf5_errors();
  const std::string path = (dir / "results.h5").string();
  const H5Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + path);
  {
    const H5Id parts = create_group(file.get(), "parts");
    const H5Id p0 = create_group(parts.get(), "0");
    write_attribute(p0.get(), "name", std::string("spoons"));
    const H5Id p1 = create_group(parts.get(), "1");
    write_attribute(p1.get(), "name", std::string("box, left"));
  }
  if (!device) return path;
  const H5Id d = create_group(file.get(), "device");
  {
    const H5Id g = create_group(d.get(), "activity");
    doubles(g.get(), "time", {0.2, 0.4});
    ints(g.get(), "count", {3, 0});
    doubles(g.get(), "mean_speed", {0.5, 0.0});
    doubles(g.get(), "mean_angular_speed", {2.25, 0.0});
  }
  {
    const H5Id g = create_group(d.get(), "clearing");
    doubles(g.get(), "time", {0.2, 0.4});
    ints(g.get(), "entries", {1, 0});
  }
  {
    const H5Id g = create_group(d.get(), "passages");
    ints(g.get(), "assembly", {0, 1});
    ints(g.get(), "lap", {0, -1});
    doubles(g.get(), "collect_time", {1.5, 2.25});
    ints(g.get(), "held", {3, 1, 1, 1, 2, 1, -1, -1}, {2, 4});
    ints(g.get(), "complete", {1, 0});
  }
  {
    const H5Id g = create_group(d.get(), "deliveries");
    const std::uint64_t id = 42;
    write_uint64s(g.get(), "id", &id, {1}, "-");
    ints(g.get(), "passage", {0});
    doubles(g.get(), "time", {3.5});
    doubles(g.get(), "position", {0.1, -0.2, 0.3}, {1, 3});
    doubles(g.get(), "velocity", {0.5, 0.0, -1.25}, {1, 3});
    doubles(g.get(), "landing_time", {3.75});
    doubles(g.get(), "ground_x", {0.125});
  }
  {
    const H5Id g = create_group(d.get(), "loads");
    const hsize_t s = hsize_t(load_samples), parts = load_samples > 0 ? 2 : 0;  // as write_device_group
    doubles(g.get(), "time", std::vector<double>(s, 0.2), {s});
    doubles(g.get(), "force", load_samples > 0 ? std::vector<double>{1, 2, 3, 4, 5, 6} : std::vector<double>{},
            {s, parts, 3});
    doubles(g.get(), "torque", load_samples > 0 ? std::vector<double>{0.5, 0, 0, 0, 0, -0.5} : std::vector<double>{},
            {s, parts, 3});
    doubles(g.get(), "drive_torque", std::vector<double>(s, 1.5), {s});
    doubles(g.get(), "drive_power", std::vector<double>(s, 0.25), {s});
  }
  return path;
}

TEST(CsvExportTest, EverySeriesExactly) {
  const fs::path dir = temp_dir();
  const std::string results = write_results(dir, true);
  const std::string before = file_text(results);
  const fs::path out = dir / "csv" / "nested";  // created
  const std::vector<std::string> paths = export_device_csv(results, out.string());
  ASSERT_EQ(paths.size(), 5u);
  EXPECT_EQ(paths[0], (out / "activity.csv").string());

  EXPECT_EQ(file_text(out / "activity.csv"),
            "time_s,count,mean_speed_m_s,mean_angular_speed_rad_s\n"
            "0.2,3,0.5,2.25\n"
            "0.4,0,0,0\n");
  EXPECT_EQ(file_text(out / "clearing.csv"),
            "time_s,entries\n"
            "0.2,1\n"
            "0.4,0\n");
  EXPECT_EQ(file_text(out / "passages.csv"),
            "passage,assembly,lap,collect_time_s,held_I,held_II,held_III,held_IV,complete\n"
            "0,0,0,1.5,3,1,1,1,1\n"
            "1,1,-1,2.25,2,1,-1,-1,0\n");
  EXPECT_EQ(file_text(out / "deliveries.csv"),
            "id,passage,time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,landing_time_s,ground_x_m\n"
            "42,0,3.5,0.1,-0.2,0.3,0.5,0,-1.25,3.75,0.125\n");
  EXPECT_EQ(file_text(out / "loads.csv"),
            "time_s,drive_torque_N_m,drive_power_W,"
            "spoons_fx_N,spoons_fy_N,spoons_fz_N,spoons_tx_N_m,spoons_ty_N_m,spoons_tz_N_m,"
            "\"box, left_fx_N\",\"box, left_fy_N\",\"box, left_fz_N\","
            "\"box, left_tx_N_m\",\"box, left_ty_N_m\",\"box, left_tz_N_m\"\n"
            "0.2,1.5,0.25,1,2,3,0.5,0,0,4,5,6,0,0,-0.5\n");
  EXPECT_EQ(file_text(results), before);  // opened read-only, never changed
}

// /impacts as the real writer makes it (io/impact_results.h), from a head-on pair of spheres.
TEST(CsvExportTest, ImpactsWhenTheResultsHaveThem) {
  const fs::path dir = temp_dir();
  const std::string results = write_results(dir, true);
  const auto pair = make_head_on_pair(1.0);
  World& world = *pair;
  ImpactRecorder recorder(0.0);
  for (int i = 0; i < 2000; ++i) {
    recorder.before_step(world);
    world.step();
    recorder.observe(world);
  }
  {
    const H5Id file(H5Fopen(results.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open " + results);
    write_impacts_group(file.get(), recorder.report());
  }
  const std::vector<std::string> paths = export_device_csv(results, dir.string());
  ASSERT_EQ(paths.size(), 6u);
  const std::string text = file_text(dir / "impacts.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "id,impacts,part_impacts,max_energy_J,total_energy_J,part_energy_J,max_speed_m_s");
  EXPECT_THAT(text, ::testing::HasSubstr("\n0,1,0,"));
  EXPECT_THAT(text, ::testing::HasSubstr("\n1,1,0,"));
  EXPECT_THAT(text, ::testing::HasSubstr(",0,2\n"));  // no part energy, approach 2 m/s
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
}

TEST(CsvExportTest, NoLoadSamplesStillNamesTheParts) {
  const fs::path dir = temp_dir();
  export_device_csv(write_results(dir, true, 0), dir.string());
  EXPECT_EQ(file_text(dir / "loads.csv"),
            "time_s,drive_torque_N_m,drive_power_W,"
            "spoons_fx_N,spoons_fy_N,spoons_fz_N,spoons_tx_N_m,spoons_ty_N_m,spoons_tz_N_m,"
            "\"box, left_fx_N\",\"box, left_fy_N\",\"box, left_fz_N\","
            "\"box, left_tx_N_m\",\"box, left_ty_N_m\",\"box, left_tz_N_m\"\n");
}

std::string error_of(const std::string& results, const std::string& out) {
  try {
    export_device_csv(results, out);
  } catch (const ExportError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ExportError for " << results;
  return "";
}

TEST(CsvExportTest, ClearErrors) {
  const fs::path dir = temp_dir();
  const std::string out = (dir / "out").string();

  const std::string plain = write_results(dir, false);
  EXPECT_EQ(error_of(plain, out), plain + ": no /device group (not a metering run)");

  const std::string missing = (dir / "nope.h5").string();
  EXPECT_EQ(error_of(missing, out), missing + ": no such file");

  const std::string corrupt = write_file(dir, "corrupt.h5", "this is not HDF5\n");
  EXPECT_THAT(error_of(corrupt, out), HasSubstr(corrupt + ": not an HDF5 file"));

  // A /device group missing a series: the file and the dataset are named.
  const std::string partial = (dir / "partial.h5").string();
  {
    const H5Id file(H5Fcreate(partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create");
    const H5Id d = create_group(file.get(), "device");
    const H5Id g = create_group(d.get(), "activity");
    doubles(g.get(), "time", {0.2});
  }
  const std::string message = error_of(partial, out);
  EXPECT_THAT(message, HasSubstr(partial + ": "));
  EXPECT_THAT(message, HasSubstr("count"));
  EXPECT_FALSE(fs::exists(out)) << "nothing is written when a series cannot be read";
}

}  // namespace
}  // namespace spudsim
