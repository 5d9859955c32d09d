#pragma once
// CSV files of a metering run's sensor series, read from results.h5 /device (layout: io/device_results.h),
// for spreadsheets and plotting tools. The results file is opened read-only and never changed.
//
//   activity.csv    time_s,count,mean_speed_m_s,mean_angular_speed_rad_s
//   clearing.csv    time_s,entries
//   passages.csv    passage,assembly,lap,collect_time_s,held_I,held_II,held_III,held_IV,complete
//                   (passage: 0-based row index, the number deliveries.csv refers to; held -1: not counted)
//   deliveries.csv  id,passage,time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,landing_time_s,ground_x_m
//   loads.csv       time_s,drive_torque_N_m,drive_power_W, then per part (Model::parts order, named by the
//                   /parts/<k> "name" attribute, "part<k>" if absent) <name>_fx_N,<name>_fy_N,<name>_fz_N,
//                   <name>_tx_N_m,<name>_ty_N_m,<name>_tz_N_m
//   impacts.csv     id,impacts,part_impacts,max_energy_J,total_energy_J,part_energy_J,max_speed_m_s
//                   (from /impacts, io/impact_results.h; written when the results file has that group)
// One row per sample, a header row first, "\n" line ends. Numbers in shortest round-trip form (integers
// without a decimal point); a cell with a comma, quote or newline (a part name) is quoted (RFC 4180).
#include <stdexcept>
#include <string>
#include <vector>

namespace spudsim {

// Every error names the file it is about: "<results>: no such file", "<results>: not an HDF5 file",
// "<results>: no /device group (not a metering run)", "<results>: /device/loads: ..." (a missing or
// malformed dataset), "<dir>: cannot create ..." / "<file>: cannot write".
class ExportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads every series of results_path first, then writes the five files (six with /impacts) into out_dir
// (created if missing).
// Returns their paths in the order above. Throws ExportError.
std::vector<std::string> export_device_csv(const std::string& results_path, const std::string& out_dir);

}  // namespace spudsim
