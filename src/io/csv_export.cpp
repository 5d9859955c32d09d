#include "io/csv_export.h"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/results_reader.h"

namespace spudsim {

namespace fs = std::filesystem;

namespace {

std::string number(double x) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);  // shortest round-trip form
  return ec == std::errc() ? std::string(buffer, end) : std::string();
}

std::string integer(long long x) { return std::to_string(x); }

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

// The checks that the columns of one /device series line up, naming the file and the dataset.
class Series {
 public:
  Series(const std::string& path, const std::string& name, bool present) : path_(path), name_(name) {
    if (!present) throw ExportError(path_ + ": no " + name_ + " group");
  }
  // A column of `values` numbers must hold `rows` rows of `width`.
  void check(std::size_t values, const char* dataset, std::size_t rows, std::size_t width = 1) const {
    if (values == rows * width) return;
    std::ostringstream msg;
    msg << path_ << ": " << name_ << "/" << dataset << ": " << values << " values, expected " << rows;
    if (width > 1) msg << " x " << width;
    throw ExportError(msg.str());
  }

 private:
  const std::string& path_;
  std::string name_;
};

struct CsvFile {
  std::string name, text;
};

CsvFile activity_csv(const ResultsReader& reader) {
  const ActivitySeries a = reader.activity();
  const Series s(reader.path(), "/device/activity", a.present);
  const std::size_t n = a.time.size();
  s.check(a.count.size(), "count", n);
  s.check(a.mean_speed.size(), "mean_speed", n);
  s.check(a.mean_angular_speed.size(), "mean_angular_speed", n);
  Table t({"time_s", "count", "mean_speed_m_s", "mean_angular_speed_rad_s"});
  for (std::size_t i = 0; i < n; ++i)
    t.row({number(a.time[i]), integer(a.count[i]), number(a.mean_speed[i]), number(a.mean_angular_speed[i])});
  return {"activity.csv", t.str()};
}

CsvFile clearing_csv(const ResultsReader& reader) {
  const ClearingSeries c = reader.clearing();
  const Series s(reader.path(), "/device/clearing", c.present);
  const std::size_t n = c.time.size();
  s.check(c.entries.size(), "entries", n);
  Table t({"time_s", "entries"});
  for (std::size_t i = 0; i < n; ++i) t.row({number(c.time[i]), integer(c.entries[i])});
  return {"clearing.csv", t.str()};
}

CsvFile passages_csv(const ResultsReader& reader) {
  const PassageSeries p = reader.passages();
  const Series s(reader.path(), "/device/passages", p.present);
  const std::size_t n = p.assembly.size();
  s.check(p.lap.size(), "lap", n);
  s.check(p.collect_time.size(), "collect_time", n);
  s.check(4 * p.held.size(), "held", n, 4);
  s.check(p.complete.size(), "complete", n);
  Table t({"passage", "assembly", "lap", "collect_time_s", "held_I", "held_II", "held_III", "held_IV", "complete"});
  for (std::size_t i = 0; i < n; ++i)
    t.row({std::to_string(i), integer(p.assembly[i]), integer(p.lap[i]), number(p.collect_time[i]),
           integer(p.held[i][0]), integer(p.held[i][1]), integer(p.held[i][2]), integer(p.held[i][3]),
           integer(p.complete[i])});
  return {"passages.csv", t.str()};
}

CsvFile deliveries_csv(const ResultsReader& reader) {
  const DeliverySeries d = reader.deliveries();
  const Series s(reader.path(), "/device/deliveries", d.present);
  const std::size_t n = d.time.size();
  s.check(d.id.size(), "id", n);
  s.check(d.passage.size(), "passage", n);
  s.check(3 * d.position.size(), "position", n, 3);
  s.check(3 * d.velocity.size(), "velocity", n, 3);
  s.check(d.landing_time.size(), "landing_time", n);
  s.check(d.ground_x.size(), "ground_x", n);
  Table t(
      {"id", "passage", "time_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "landing_time_s", "ground_x_m"});
  for (std::size_t i = 0; i < n; ++i)
    t.row({std::to_string(d.id[i]), integer(d.passage[i]), number(d.time[i]), number(d.position[i].x()),
           number(d.position[i].y()), number(d.position[i].z()), number(d.velocity[i].x()), number(d.velocity[i].y()),
           number(d.velocity[i].z()), number(d.landing_time[i]), number(d.ground_x[i])});
  return {"deliveries.csv", t.str()};
}

CsvFile loads_csv(const ResultsReader& reader) {
  const LoadSeries l = reader.loads();  // throws unless force is (samples x parts x 3)
  const Series s(reader.path(), "/device/loads", l.present);
  const std::size_t n = l.time.size();
  s.check(l.drive_torque.size(), "drive_torque", n);
  s.check(l.drive_power.size(), "drive_power", n);
  // force and torque are (samples x parts x 3); with no samples the writer stores 0 parts, so the header
  // then takes the parts from /parts (named by their "name" attribute, "part<k>" where absent).
  const std::vector<std::string> names = reader.part_names();
  const std::size_t parts = n > 0 ? l.parts : names.size();
  if (n > 0) {
    s.check(3 * l.force.size(), "force", n, 3 * parts);
    s.check(3 * l.torque.size(), "torque", n, 3 * parts);
  }

  std::vector<std::string> header = {"time_s", "drive_torque_N_m", "drive_power_W"};
  for (std::size_t p = 0; p < parts; ++p) {
    const std::string name = p < names.size() ? names[p] : "part" + std::to_string(p);
    for (const char* column : {"_fx_N", "_fy_N", "_fz_N", "_tx_N_m", "_ty_N_m", "_tz_N_m"})
      header.push_back(cell(name + column));
  }
  Table t(header);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::string> row = {number(l.time[i]), number(l.drive_torque[i]), number(l.drive_power[i])};
    for (std::size_t p = 0; p < parts; ++p) {
      const Vec3& f = l.force[i * parts + p];
      const Vec3& m = l.torque[i * parts + p];
      for (int c = 0; c < 3; ++c) row.push_back(number(f[c]));
      for (int c = 0; c < 3; ++c) row.push_back(number(m[c]));
    }
    t.row(row);
  }
  return {"loads.csv", t.str()};
}

CsvFile impacts_csv(const ResultsReader& reader) {
  const ImpactReport report = reader.impacts();  // throws where the columns differ in length
  Table t({"id", "impacts", "part_impacts", "max_energy_J", "total_energy_J", "part_energy_J", "max_speed_m_s"});
  for (const ImpactTotals& x : report.totals)
    t.row({std::to_string(x.id), integer(x.impacts), integer(x.part_impacts), number(x.max_energy),
           number(x.total_energy), number(x.part_energy), number(x.max_speed)});
  return {"impacts.csv", t.str()};
}

}  // namespace

std::vector<std::string> export_device_csv(const std::string& results_path, const std::string& out_dir) {
  std::vector<CsvFile> files;
  try {
    const ResultsReader reader(results_path);  // "<results>: no such file", "not a file", "not an HDF5 file"
    if (!reader.has_device()) throw ExportError(results_path + ": no /device group (not a metering run)");
    files.push_back(activity_csv(reader));
    files.push_back(clearing_csv(reader));
    files.push_back(passages_csv(reader));
    files.push_back(deliveries_csv(reader));
    files.push_back(loads_csv(reader));
    if (reader.has_impacts()) files.push_back(impacts_csv(reader));
  } catch (const Hdf5Error& e) {
    throw ExportError(e.what());  // the reader's messages name the file
  }

  std::error_code ec;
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
