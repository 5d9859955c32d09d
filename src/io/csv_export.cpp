#include "io/csv_export.h"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/hdf5_handle.h"

namespace spudsim {

namespace fs = std::filesystem;

namespace {

std::string number(double x) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);   // shortest round-trip form
  return ec == std::errc() ? std::string(buffer, end) : std::string();
}

// Integer datasets are read as doubles (exact for the int32 HDF5 stores them as).
std::string integer(double x) { return std::to_string(static_cast<long long>(x)); }

std::string cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// One CSV file's text, built row by row.
class Table {
 public:
  explicit Table(const std::vector<std::string>& header) { row(header); }
  void row(const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) text_ << (i ? "," : "") << cells[i];
    text_ << "\n";
  }
  std::string str() const { return text_.str(); }

 private:
  std::ostringstream text_;
};

// The datasets of one /device subgroup, with the checks that they line up.
class Series {
 public:
  Series(hid_t device, const std::string& group) : name_("/device/" + group), group_(open_group(device, group)) {}
  std::vector<double> doubles(const std::string& dataset, std::size_t width = 1, std::size_t rows = npos) const {
    return checked(read_doubles(group_.get(), dataset), dataset, width, rows);
  }
  std::vector<std::uint64_t> uint64s(const std::string& dataset, std::size_t rows) const {
    return checked(read_uint64s(group_.get(), dataset), dataset, 1, rows);
  }
  std::vector<hsize_t> dims(const std::string& dataset) const { return dataset_dims(group_.get(), dataset); }
  const std::string& name() const { return name_; }
  static constexpr std::size_t npos = std::size_t(-1);

 private:
  template <typename T>
  std::vector<T> checked(std::vector<T> v, const std::string& dataset, std::size_t width, std::size_t rows) const {
    if (rows != npos && v.size() != rows * width) {
      std::ostringstream msg;
      msg << name_ << "/" << dataset << ": " << v.size() << " values, expected " << rows;
      if (width > 1) msg << " x " << width;
      throw Hdf5Error(msg.str());
    }
    return v;
  }
  std::string name_;
  H5Id group_;
};

struct CsvFile {
  std::string name, text;
};

CsvFile activity_csv(hid_t device) {
  const Series s(device, "activity");
  const auto time = s.doubles("time");
  const auto count = s.doubles("count", 1, time.size());
  const auto speed = s.doubles("mean_speed", 1, time.size());
  const auto angular = s.doubles("mean_angular_speed", 1, time.size());
  Table t({"time_s", "count", "mean_speed_m_s", "mean_angular_speed_rad_s"});
  for (std::size_t i = 0; i < time.size(); ++i)
    t.row({number(time[i]), integer(count[i]), number(speed[i]), number(angular[i])});
  return {"activity.csv", t.str()};
}

CsvFile clearing_csv(hid_t device) {
  const Series s(device, "clearing");
  const auto time = s.doubles("time");
  const auto entries = s.doubles("entries", 1, time.size());
  Table t({"time_s", "entries"});
  for (std::size_t i = 0; i < time.size(); ++i) t.row({number(time[i]), integer(entries[i])});
  return {"clearing.csv", t.str()};
}

CsvFile passages_csv(hid_t device) {
  const Series s(device, "passages");
  const auto assembly = s.doubles("assembly");
  const std::size_t n = assembly.size();
  const auto lap = s.doubles("lap", 1, n);
  const auto collect = s.doubles("collect_time", 1, n);
  const auto held = s.doubles("held", 4, n);
  const auto complete = s.doubles("complete", 1, n);
  Table t({"passage", "assembly", "lap", "collect_time_s", "held_I", "held_II", "held_III", "held_IV", "complete"});
  for (std::size_t i = 0; i < n; ++i)
    t.row({std::to_string(i), integer(assembly[i]), integer(lap[i]), number(collect[i]), integer(held[4 * i]),
           integer(held[4 * i + 1]), integer(held[4 * i + 2]), integer(held[4 * i + 3]), integer(complete[i])});
  return {"passages.csv", t.str()};
}

CsvFile deliveries_csv(hid_t device) {
  const Series s(device, "deliveries");
  const auto time = s.doubles("time");
  const std::size_t n = time.size();
  const auto id = s.uint64s("id", n);
  const auto passage = s.doubles("passage", 1, n);
  const auto position = s.doubles("position", 3, n);
  const auto velocity = s.doubles("velocity", 3, n);
  const auto landing = s.doubles("landing_time", 1, n);
  const auto ground_x = s.doubles("ground_x", 1, n);
  Table t({"id", "passage", "time_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "landing_time_s",
           "ground_x_m"});
  for (std::size_t i = 0; i < n; ++i)
    t.row({std::to_string(id[i]), integer(passage[i]), number(time[i]), number(position[3 * i]),
           number(position[3 * i + 1]), number(position[3 * i + 2]), number(velocity[3 * i]),
           number(velocity[3 * i + 1]), number(velocity[3 * i + 2]), number(landing[i]), number(ground_x[i])});
  return {"deliveries.csv", t.str()};
}

// Part k's name from /parts/<k>, "part<k>" when the file has none.
std::string part_name(hid_t file, std::size_t k) {
  const std::string key = std::to_string(k);
  if (link_exists(file, "parts")) {
    const H5Id parts = open_group(file, "parts");
    if (link_exists(parts.get(), key)) {
      const H5Id part = open_group(parts.get(), key);
      if (H5Aexists(part.get(), "name") > 0) return read_string_attribute(part.get(), "name");
    }
  }
  return "part" + key;
}

std::size_t parts_in_file(hid_t file) {
  return link_exists(file, "parts") ? member_names(open_group(file, "parts").get()).size() : 0;
}

CsvFile loads_csv(hid_t file, hid_t device) {
  const Series s(device, "loads");
  const auto time = s.doubles("time");
  const std::size_t n = time.size();
  const auto drive_torque = s.doubles("drive_torque", 1, n);
  const auto drive_power = s.doubles("drive_power", 1, n);
  // force and torque are (samples x parts x 3); with no samples the writer stores 0 parts, so the header
  // then takes the parts from /parts.
  const std::vector<hsize_t> dims = s.dims("force");
  if (dims.size() != 3 || dims[2] != 3)
    throw Hdf5Error(s.name() + "/force: expected a (samples x parts x 3) dataset");
  const std::size_t parts = n > 0 ? std::size_t(dims[1]) : parts_in_file(file);
  const auto force = n > 0 ? s.doubles("force", 3 * parts, n) : std::vector<double>();
  const auto torque = n > 0 ? s.doubles("torque", 3 * parts, n) : std::vector<double>();

  std::vector<std::string> header = {"time_s", "drive_torque_N_m", "drive_power_W"};
  for (std::size_t p = 0; p < parts; ++p) {
    const std::string name = part_name(file, p);
    for (const char* column : {"_fx_N", "_fy_N", "_fz_N", "_tx_N_m", "_ty_N_m", "_tz_N_m"})
      header.push_back(cell(name + column));
  }
  Table t(header);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::string> row = {number(time[i]), number(drive_torque[i]), number(drive_power[i])};
    for (std::size_t p = 0; p < parts; ++p) {
      const std::size_t at = 3 * (i * parts + p);
      for (int c = 0; c < 3; ++c) row.push_back(number(force[at + std::size_t(c)]));
      for (int c = 0; c < 3; ++c) row.push_back(number(torque[at + std::size_t(c)]));
    }
    t.row(row);
  }
  return {"loads.csv", t.str()};
}

CsvFile impacts_csv(hid_t file) {
  const Series s(file, "impacts");
  const auto impacts = s.doubles("impacts");
  const std::size_t n = impacts.size();
  const auto id = s.uint64s("id", n);
  const auto part_impacts = s.doubles("part_impacts", 1, n);
  const auto max_energy = s.doubles("max_energy", 1, n);
  const auto total_energy = s.doubles("total_energy", 1, n);
  const auto part_energy = s.doubles("part_energy", 1, n);
  const auto max_speed = s.doubles("max_speed", 1, n);
  Table t({"id", "impacts", "part_impacts", "max_energy_J", "total_energy_J", "part_energy_J", "max_speed_m_s"});
  for (std::size_t i = 0; i < n; ++i)
    t.row({std::to_string(id[i]), integer(impacts[i]), integer(part_impacts[i]), number(max_energy[i]),
           number(total_energy[i]), number(part_energy[i]), number(max_speed[i])});
  return {"impacts.csv", t.str()};
}

}  // namespace

std::vector<std::string> export_device_csv(const std::string& results_path, const std::string& out_dir) {
  std::error_code ec;
  if (!fs::exists(results_path, ec)) throw ExportError(results_path + ": no such file");
  if (!fs::is_regular_file(results_path, ec)) throw ExportError(results_path + ": not a file");
  silence_hdf5_errors();
  if (H5Fis_hdf5(results_path.c_str()) <= 0)
    throw ExportError(results_path + ": not an HDF5 file (corrupt, or not a spudsim results file)");

  std::vector<CsvFile> files;
  try {
    const H5Id file(H5Fopen(results_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open it read-only");
    if (!link_exists(file.get(), "device"))
      throw ExportError(results_path + ": no /device group (not a metering run)");
    const H5Id device = open_group(file.get(), "device");
    files.push_back(activity_csv(device.get()));
    files.push_back(clearing_csv(device.get()));
    files.push_back(passages_csv(device.get()));
    files.push_back(deliveries_csv(device.get()));
    files.push_back(loads_csv(file.get(), device.get()));
    if (link_exists(file.get(), "impacts")) files.push_back(impacts_csv(file.get()));
  } catch (const Hdf5Error& e) {
    throw ExportError(results_path + ": " + e.what());
  }

  fs::create_directories(out_dir, ec);
  if (ec) throw ExportError(out_dir + ": cannot create the folder: " + ec.message());
  std::vector<std::string> paths;
  for (const CsvFile& f : files) {
    const std::string path = (fs::path(out_dir) / f.name).string();
    std::ofstream out(path, std::ios::binary);
    if (!out) throw ExportError(path + ": cannot create");
    out << f.text;
    out.close();
    if (!out) throw ExportError(path + ": cannot write");
    paths.push_back(path);
  }
  return paths;
}

}  // namespace spudsim
