#pragma once
// results.xdmf.h5: what ParaView needs to draw a run that results.h5 does not hold as such, computed from it
// (through ResultsReader) after the run: the world centre of every potato sphere and the world vertices of
// the parts. results.xdmf (xdmf_writer.h) points into this file and into results.h5.
//
// Why a file of its own rather than datasets in results.h5: these are views, derived from the clumps' and
// parts' poses that results.h5 keeps, and about as large again (a sphere centre per sphere instead of a pose
// per clump). Kept apart, results.h5 and its layout are unchanged, the view can be deleted or made again
// from any results file (older ones included), and a restart that appends frames to results.h5 simply
// rewrites it. Values for viewing are float32 (0.1 um at 1 m), compressed (shuffle + deflate: the radii and
// ids repeat per sphere of a clump), and written without timestamps, so identical runs give identical bytes.
//
// Layout (every dataset has a "units" string attribute, "-": dimensionless):
//   /                   attributes format "spudsim-xdmf-heavy-data", results (the results file's name)
//   /index              (m) int32 0, 1, ..., m - 1, m the most spheres of any frame: every frame's
//                       Polyvertex connectivity is a hyperslab of its first n entries (an XDMF 3 reader
//                       counts no cells in a Polyvertex topology without connectivity)
//   /parts/<k>/vertices (v x 3) float32 m, world: a part that does not move (/parts/<k>/moves 0), at its
//                       pose in the first frame with part poses
//   /frames/NNNNNN/spheres/   absent for a frame with no clumps; one row per sphere: every clump in the
//                       frame's order, each clump's spheres in its template's order:
//                       centre (s x 3) float32 m world, radius (s) float32 m, speed (s) float32 m/s (its
//                       clump's |velocity|), id (s) int64 (its clump's) and template_id (s) int32
//   /frames/NNNNNN/parts/<k>/vertices (v x 3) float32 m, world: a moving part (moves 1, or unknown in an
//                       older file) at the frame's pose
// NNNNNN is the results file's frame name; a frame results.h5 holds incomplete (a run killed while writing
// it) is left out.
#include <cstddef>
#include <string>
#include <vector>

#include "io/results_reader.h"

namespace spudsim {

struct XdmfHeavyFrame {
  std::size_t results_index = 0;  // k of ResultsReader::frame_name(k)
  std::string name;               // "000042"
  double time = 0.0;              // s
  std::size_t clumps = 0;
  std::size_t spheres = 0;  // rows of spheres/ (0: no group)
  bool part_poses = false;  // the frame has part poses, hence parts/<k>/vertices for the moving parts
};

struct XdmfHeavyPart {
  std::string name;
  std::size_t vertices = 0, triangles = 0;
  bool moves = true;  // vertices per frame; else once, under /parts
};

// What write_xdmf_heavy_data wrote, for the XML that points into it.
struct XdmfHeavyData {
  std::size_t index_length = 0;  // m, the length of /index (0: no /index)
  std::vector<XdmfHeavyPart> parts;
  std::vector<XdmfHeavyFrame> frames;  // the complete frames of the results file, in time order
};

// Dataset paths in the file. `field`: centre, radius, speed, id or template_id.
std::string xdmf_sphere_dataset(const std::string& frame, const std::string& field);
std::string xdmf_part_vertices_dataset(std::size_t part, const XdmfHeavyFrame* frame);  // nullptr: static
inline const char* const kXdmfIndexDataset = "/index";

// Writes the file at `path` (through a temporary file, renamed when whole) from `results`. Throws Hdf5Error
// naming the results file for what it cannot read (a template id with no template, a frame whose parts
// differ in number from /parts) and naming `path` for what it cannot write.
XdmfHeavyData write_xdmf_heavy_data(const ResultsReader& results, const std::string& path);

}  // namespace spudsim
