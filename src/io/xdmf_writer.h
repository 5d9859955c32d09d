#pragma once
// results.xdmf beside results.h5: the run as ParaView (its "XDMF Reader" and "Xdmf3 Reader" alike) and
// other XDMF readers open it. Written after every run from the results file as it then stands (through
// ResultsReader: a restart's earlier frames included), with its heavy data in results.xdmf.h5
// (xdmf_heavy_data.h) and in results.h5 itself.
//
// The XML (XDMF 3 in XDMF 2's spelling, TopologyType/NumberType, which both versions' readers take): a
// Temporal collection of the complete frames, each a Spatial collection with its <Time> and, in this order,
//   one grid per part, named as the part: Triangle topology (results.h5 /parts/<k>/triangles), world
//     vertices (results.xdmf.h5: per frame for a moving part, once for a static one);
//   metering runs: one grid per sensor zone (activity_zone, clearing_zone, bulk_density_zone): one
//     Hexahedron, its corners inline;
//   where the frame has clumps: "spheres", one Polyvertex point per potato sphere at its world centre, with
//     point attributes radius (m: ParaView's Glyph, sphere, scale array radius, factor 2), speed (m/s, of
//     its potato: the colouring of the paper's Fig 9), id and template_id of its potato; and "clumps", one
//     point per potato at its centre of mass (results.h5's datasets) with velocity, angular_velocity,
//     orientation (w, x, y, z, principal frame -> world), id and template_id.
// Every DataItem names its file relative to the XML's folder, so the three files move together.
#include <string>

#include "io/results_reader.h"
#include "io/xdmf_heavy_data.h"

namespace spudsim {

struct XdmfFiles {
  std::string xdmf;        // results.xdmf
  std::string heavy_data;  // results.xdmf.h5
};

// The XML for `results` with its heavy data `heavy` in the file named `heavy_name` (beside it).
std::string xdmf_text(const ResultsReader& results, const XdmfHeavyData& heavy, const std::string& heavy_name);

// Writes <stem>.xdmf and <stem>.xdmf.h5 beside `results_path` (<stem>.h5), each through a temporary file.
// Throws Hdf5Error (results file unreadable, heavy data unwritable) or std::runtime_error (XML unwritable).
XdmfFiles write_xdmf(const std::string& results_path);

}  // namespace spudsim
