#include "io/xdmf_writer.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/version.h"

namespace spudsim {

namespace {

// The shortest decimal that reads back as `x` (a frame's time must match the one readers compare it with).
std::string number(double x) {
  char text[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    const char* entity = c == '&'    ? "&amp;"
                         : c == '<'  ? "&lt;"
                         : c == '>'  ? "&gt;"
                         : c == '"'  ? "&quot;"
                         : c == '\'' ? "&apos;"
                                     : nullptr;
    if (entity != nullptr)
      out += entity;
    else
      out += c;
  }
  return out;
}

// An XML comment may not hold "--".
std::string comment_safe(std::string text) {
  for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at)) text[at + 1] = '_';
  return text;
}

// Number types as XDMF spells them.
struct Type {
  const char* number;
  int precision;
};
constexpr Type kFloat32{"Float", 4}, kFloat64{"Float", 8}, kInt32{"Int", 4}, kInt64{"Int", 8};

class Xml {
 public:
  Xml(std::string results, std::string heavy) : results_(std::move(results)), heavy_(std::move(heavy)) {}
  std::ostringstream& out() { return x_; }

  // <DataItem> of a dataset in results.h5 (`in_results`) or in the heavy data file.
  std::string hdf(bool in_results, const std::string& dataset, std::size_t rows, int columns, Type t) const {
    return "<DataItem Dimensions=\"" + dims(rows, columns) + "\" NumberType=\"" + t.number + "\" Precision=\"" +
           std::to_string(t.precision) + "\" Format=\"HDF\">" + (in_results ? results_ : heavy_) + ":" + dataset +
           "</DataItem>";
  }
  // n points, each its own Polyvertex cell: connectivity 0 .. n-1, the first n entries of /index.
  void points_topology(std::size_t n, std::size_t index_length) {
    x_ << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">"
       << "<DataItem ItemType=\"HyperSlab\" Type=\"HyperSlab\" Dimensions=\"" << n << "\">\n"
       << "     <DataItem Dimensions=\"3 1\" NumberType=\"Int\" Format=\"XML\">0 1 " << n << "</DataItem>\n     "
       << hdf(false, kXdmfIndexDataset, index_length, 0, kInt32) << "</DataItem></Topology>\n";
  }
  void geometry(const std::string& item) { x_ << "    <Geometry GeometryType=\"XYZ\">" << item << "</Geometry>\n"; }
  void attribute(const char* name, const char* type, const char* centre, const std::string& item) {
    x_ << "    <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"" << centre << "\">" << item
       << "</Attribute>\n";
  }

 private:
  static std::string dims(std::size_t rows, int columns) {
    return std::to_string(rows) + (columns > 0 ? " " + std::to_string(columns) : std::string());
  }
  std::string results_, heavy_;
  std::ostringstream x_;
};

// `triangles`: each part's triangles dataset in results.h5.
void write_parts(Xml& xml, const std::vector<std::string>& triangles, const XdmfHeavyData& heavy,
                 const XdmfHeavyFrame& frame) {
  for (std::size_t p = 0; p < heavy.parts.size(); ++p) {
    const XdmfHeavyPart& part = heavy.parts[p];
    if (part.moves && !frame.part_poses) continue;  // no pose in this frame to place it by
    xml.out() << "   <Grid Name=\"" << escaped(part.name) << "\" GridType=\"Uniform\">\n"
              << "    <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << part.triangles << "\">"
              << xml.hdf(true, triangles[p], part.triangles, 3, kInt32) << "</Topology>\n";
    xml.geometry(
        xml.hdf(false, xdmf_part_vertices_dataset(p, part.moves ? &frame : nullptr), part.vertices, 3, kFloat32));
    xml.out() << "   </Grid>\n";
  }
}

// A zone's box as one hexahedron, corners in VTK's (and XDMF's) order: the lower face anticlockwise seen
// from above, then the upper one.
void write_zones(Xml& xml, const std::vector<ResultsZone>& zones) {
  for (const ResultsZone& z : zones) {
    std::string corners;
    for (int c = 0; c < 8; ++c) {
      const bool x_hi = c == 1 || c == 2 || c == 5 || c == 6, y_hi = c == 2 || c == 3 || c == 6 || c == 7;
      corners += (c > 0 ? " " : "") + number(x_hi ? z.hi.x() : z.lo.x()) + " " + number(y_hi ? z.hi.y() : z.lo.y()) +
                 " " + number(c >= 4 ? z.hi.z() : z.lo.z());
    }
    xml.out()
        << "   <Grid Name=\"" << escaped(z.name) << "\" GridType=\"Uniform\">\n"
        << "    <Topology TopologyType=\"Hexahedron\" NumberOfElements=\"1\">"
           "<DataItem Dimensions=\"1 8\" NumberType=\"Int\" Format=\"XML\">0 1 2 3 4 5 6 7</DataItem></Topology>\n";
    xml.geometry("<DataItem Dimensions=\"8 3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" + corners +
                 "</DataItem>");
    xml.out() << "   </Grid>\n";
  }
}

void write_spheres(Xml& xml, const XdmfHeavyData& heavy, const XdmfHeavyFrame& f) {
  const std::size_t n = f.spheres;
  const auto at = [&](const char* field, int columns, Type t) {
    return xml.hdf(false, xdmf_sphere_dataset(f.name, field), n, columns, t);
  };
  xml.out() << "   <Grid Name=\"spheres\" GridType=\"Uniform\">\n";
  xml.points_topology(n, heavy.index_length);
  xml.geometry(at("centre", 3, kFloat32));
  xml.attribute("radius", "Scalar", "Node", at("radius", 0, kFloat32));
  xml.attribute("speed", "Scalar", "Node", at("speed", 0, kFloat32));
  xml.attribute("id", "Scalar", "Node", at("id", 0, kInt64));
  xml.attribute("template_id", "Scalar", "Node", at("template_id", 0, kInt32));
  xml.out() << "   </Grid>\n";
}

void write_clumps(Xml& xml, const ResultsReader& results, const XdmfHeavyData& heavy, const XdmfHeavyFrame& f) {
  const std::size_t n = f.clumps;
  const auto at = [&](FrameFields field, int columns, Type t) {
    return xml.hdf(true, results.frame_dataset(f.results_index, field), n, columns, t);
  };
  xml.out() << "   <Grid Name=\"clumps\" GridType=\"Uniform\">\n";
  xml.points_topology(n, heavy.index_length);
  xml.geometry(at(kFramePosition, 3, kFloat64));
  xml.attribute("velocity", "Vector", "Node", at(kFrameVelocity, 3, kFloat64));
  xml.attribute("angular_velocity", "Vector", "Node", at(kFrameAngularVelocity, 3, kFloat64));
  // Four components: a Matrix attribute (a Vector has three).
  xml.attribute("orientation", "Matrix", "Node", at(kFrameOrientation, 4, kFloat64));
  // Stored as uint64; read as int64 (XDMF 2 readers have no 64-bit unsigned type), HDF5 converting.
  xml.attribute("id", "Scalar", "Node", at(kFrameId, 0, kInt64));
  xml.attribute("template_id", "Scalar", "Node", at(kFrameTemplateId, 0, kInt32));
  xml.out() << "   </Grid>\n";
}

}  // namespace

std::string xdmf_text(const ResultsReader& results, const XdmfHeavyData& heavy, const std::string& heavy_name) {
  namespace fs = std::filesystem;
  Xml xml(fs::path(results.path()).filename().string(), heavy_name);
  const std::vector<ResultsZone> zones = results.sensor_zones();
  std::vector<std::string> triangles;
  for (std::size_t p = 0; p < heavy.parts.size(); ++p) triangles.push_back(results.part_triangles_dataset(p));
  xml.out() << "<?xml version=\"1.0\" ?>\n"
            << "<!-- spudsim " << kVersion << ": " << comment_safe(fs::path(results.path()).filename().string())
            << " as ParaView opens it (src/io/xdmf_writer.h). The potatoes: Glyph on \"spheres\", Sphere, Scale "
               "Array radius, Scale Factor 2, Glyph Mode All Points, coloured by speed; "
               "tools/paraview/show_run.py does that. -->\n"
            << "<Xdmf Version=\"3.0\">\n <Domain>\n"
            << "  <Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfHeavyFrame& f : heavy.frames) {
    xml.out() << "  <Grid Name=\"frame " << f.name << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
              << "   <Time Value=\"" << number(f.time) << "\"/>\n";
    write_parts(xml, triangles, heavy, f);
    write_zones(xml, zones);
    if (f.spheres > 0) write_spheres(xml, heavy, f);
    if (f.clumps > 0) write_clumps(xml, results, heavy, f);
    xml.out() << "  </Grid>\n";
  }
  xml.out() << "  </Grid>\n </Domain>\n</Xdmf>\n";
  return xml.out().str();
}

XdmfFiles write_xdmf(const std::string& results_path) {
  namespace fs = std::filesystem;
  XdmfFiles files;
  files.xdmf = fs::path(results_path).replace_extension(".xdmf").string();
  files.heavy_data = files.xdmf + ".h5";
  const ResultsReader results(results_path);
  const XdmfHeavyData heavy = write_xdmf_heavy_data(results, files.heavy_data);
  const std::string text = xdmf_text(results, heavy, fs::path(files.heavy_data).filename().string());
  const std::string temporary = files.xdmf + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error(temporary + ": cannot write the XDMF file");
  }
  std::error_code error;
  fs::rename(temporary, files.xdmf, error);
  if (error) throw std::runtime_error(files.xdmf + ": cannot replace it with " + temporary + ": " + error.message());
  return files;
}

}  // namespace spudsim
