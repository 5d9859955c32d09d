// `spudsim calibrate repose|incline|drop|slide SCENE ...` and `spudsim calibrate all`: the calibration lab
// (experiments/calibration/). Each device is a sweep of one pair coefficient in parallel, each run
// measured, and a report; `all` runs every device on every plate the paper measured and writes one table
// against the bench (and a plot of it).
#include <cmath>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/mpi_ranks.h"
#include "app/stop_signal.h"
#include "experiments/calibration/calibration_suite.h"
#include "experiments/calibration/device_calibration.h"
#include "experiments/calibration/device_campaign.h"
#include "experiments/calibration/device_campaign_file.h"
#include "experiments/calibration/drop_calibration.h"
#include "experiments/calibration/incline_calibration.h"
#include "experiments/calibration/repose_calibration.h"
#include "experiments/calibration/slide_calibration.h"
#include "io/scene_error.h"
#include "render/plots/calibration_plot.h"

namespace spudsim {

namespace {

// The sweep options every device takes (the fields of its Arguments that set_sweep reads), on its
// subcommand.
template <typename Arguments>
CLI::App* add_device(CLI::App* calibrate, const std::string& device, const std::string& what, Arguments& args) {
  CLI::App* sub = calibrate->add_subcommand(device, what);
  sub->add_option("scene", args.scene, "scene file (scenes/calibration/ holds one per device)")->required();
  sub->add_option("--param", args.parameter, "the --set key path swept")->capture_default_str();
  sub->add_option("--values", args.values, "its values, comma-separated")->delimiter(',')->capture_default_str();
  sub->add_option("--replicates", args.replicates, "runs per value (seeds first-seed, +1, ...)")->capture_default_str();
  sub->add_option("--first-seed", args.first_seed, "simulation.seed of the first replicate")->capture_default_str();
  sub->add_option("--set", args.overrides, "override a scene value in every run");
  sub->add_option("-j,--jobs", args.jobs, "runs at a time (0: all cores)")->capture_default_str();
  sub->add_option("--threads", args.threads, "threads per run (0: the cores shared out between the runs at a time)")
      ->capture_default_str();
  sub->add_option("-o,--out", args.out, "folder (default out/<scene name>_" + device + "_calibration/)");
  return sub;
}

}  // namespace

CLI::App* add_calibrate_subcommand(CLI::App& app, CalibrateArgumentSet& set) {
  ReposeArguments& args = set.repose;
  InclineArguments& incline_args = set.incline;
  CLI::App* calibrate = app.add_subcommand("calibrate", "the paper's calibration experiments as virtual devices");
  calibrate->require_subcommand(1);
  CLI::App* repose =
      add_device(calibrate, "repose",
                 "repose angle of a drum heap over rolling friction values: fit angle = a + b RF, invert it", args);
  repose->add_option("--measured", args.measured_angle, "angle to invert, degrees (paper bench: 24.72)")
      ->capture_default_str();
  repose->add_option("--measured-count", args.measured_count, "angles averaged into --measured (0: exact)")
      ->capture_default_str();
  repose->add_option("--axis", args.axis, "the heap's vertical axis x,y (m)")->delimiter(',')->capture_default_str();
  repose->add_option("--floor", args.floor_z, "floor height z (m)")->capture_default_str();
  repose->add_option("--ceiling", args.ceiling_z, "spheres above this z (m) are not heap: still in the lifted drum")
      ->capture_default_str();

  CLI::App* incline =
      add_device(calibrate, "incline",
                 "onset of rolling on a tilting plate, with the pair's rolling friction and without it", incline_args);
  incline
      ->add_option("--speed-threshold", incline_args.speed_threshold,
                   "speed over the plate (m/s) that counts as the onset")
      ->capture_default_str();
  incline->add_option("--settle", incline_args.settle, "time (s) by which the dropped potato has settled")
      ->capture_default_str();

  add_device(calibrate, "drop", "rebound of a potato dropped onto a plate, for values of the pair restitution given",
             set.drop);

  SlideArguments& slide = set.slide;
  CLI::App* slide_cmd =
      add_device(calibrate, "slide",
                 "force at which a pulled potato slides (Eq 17), for values of the pair static friction given", slide);
  slide_cmd->add_option("--bench", slide.bench, "bench SF to invert (Table 1; steel washed 0.455)")
      ->capture_default_str();
  slide_cmd->add_option("--bench-count", slide.bench_count, "measurements averaged into --bench")
      ->capture_default_str();
  slide_cmd->add_option("--threshold-mm", slide.threshold_mm, "travel along the pull (mm) that marks the onset")
      ->capture_default_str();
  slide_cmd
      ->add_option("--rolled-share", slide.rolled_share,
                   "share of the travel explained by rotation beyond which the potato rolled, not slid")
      ->capture_default_str();

  DeviceCalibrationArguments& device = set.device;
  CLI::App* device_cmd = calibrate->add_subcommand(
      "device",
      "the metering device's free dimensions against the paper's own simulation: screening, a "
      "space-filling design, emulators, history matching (resumable; docs/calibration.md)");
  device_cmd->add_option("campaign", device.campaign, "campaign file (scenes/paper/calibration/ holds one)")
      ->required();
  device_cmd->add_option("--stage", device.stage, "screen, explore, fit (no runs), predict or all")
      ->capture_default_str();
  device_cmd->add_option("-j,--jobs", device.jobs, "runs at a time (0: all cores)")->capture_default_str();
  device_cmd
      ->add_option("--threads", device.threads, "threads per run (0: the cores shared out between the runs at a time)")
      ->capture_default_str();
  device_cmd->add_option("-o,--out", device.out,
                         "campaign folder; runs already in it are kept and reused "
                         "(default out/<campaign name>/)");

  CalibrateAllArguments& all = set.all;
  CLI::App* all_cmd = calibrate->add_subcommand(
      "all", "every device on every plate of the paper (Tables 1-3, Fig 8): one table and plot against the bench");
  all_cmd->add_option("--scenes", all.scenes, "folder of the device scenes")->capture_default_str();
  all_cmd->add_option("--scale", all.scale, "replicates x this (at least 2 per value)")->capture_default_str();
  all_cmd->add_option("-j,--jobs", all.jobs, "runs at a time (0: all cores)")->capture_default_str();
  all_cmd->add_option("--threads", all.threads, "threads per run (0: the cores shared out between the runs at a time)")
      ->capture_default_str();
  all_cmd->add_option("-o,--out", all.out, "folder of the table, the plot and each device's report")
      ->capture_default_str();
  return calibrate;
}

namespace {

SweepRunOptions progress_options(int threads_per_run) {
  SweepRunOptions options;
  options.threads_per_run = threads_per_run;
  options.stop = &g_stop_signal;
  spread_over_ranks(options);  // under mpirun: this rank's share of the runs (app/mpi_ranks.h)
  options.on_end = [](const SweepJob& job, const JobResult& r, std::size_t ended, std::size_t all) {
    std::cout << "[" << ended << "/" << all << "] " << job.value << " seed " << job.seed << ": " << to_string(r.status)
              << " in " << r.wall_seconds << " s" << std::endl;
  };
  install_stop_handlers();
  return options;
}

// The sweep options every device shares, into `sweep`; the folder
// defaults to out/<scene name>_<device>_calibration/.
template <typename Arguments>
void set_sweep(SweepSpec& sweep, const Arguments& args, const std::string& device) {
  sweep.parameter = args.parameter;
  sweep.values = args.values;
  sweep.replicates = args.replicates;
  sweep.first_seed = args.first_seed;
  sweep.extra_overrides = args.overrides;
  sweep.jobs = args.jobs;
  sweep.out_dir = !args.out.empty()
                      ? args.out
                      : "out/" + std::filesystem::path(args.scene).stem().string() + "_" + device + "_calibration";
}

// Every input error before a run starts: SceneError names the file and key, invalid_argument the input.
bool sweep_is_valid(const SweepSpec& sweep) {
  try {
    validate_sweep(sweep);
    return true;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return false;
  }
}

template <typename Runs>
void warn_unmeasured(const Runs& runs) {
  for (const auto& r : runs)
    if (!r.measured) std::cerr << "warning: " << r.value << " seed " << r.seed << ": " << r.error << "\n";
}

int incline_command(const InclineArguments& args) {
  InclineCalibrationSpec spec = default_incline_spec(args.scene, "");
  set_sweep(spec.sweep, args, "incline");
  spec.settings.speed_threshold = args.speed_threshold;
  spec.settings.settle_time = args.settle;
  if (!(args.speed_threshold > 0.0)) {
    std::cerr << "error: --speed-threshold must be a speed > 0 m/s\n";
    return 2;
  }
  if (!sweep_is_valid(spec.sweep)) return 2;
  try {
    const InclineCalibration c = calibrate_incline(spec, progress_options(args.threads));
    warn_unmeasured(c.runs);
    for (const std::string& path : write_incline_report(spec, c)) std::cout << "report " << path << "\n";
    for (const InclineLevel& l : c.levels)
      std::cout << spec.sweep.parameter << " = " << l.value << ": " << l.moved << " of " << l.runs
                << " moved, mean onset " << l.mean_deg << " deg (tan " << l.rf_of_mean << ")\n";
    return c.stopped ? 130 : 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

int drop_command(const DropArguments& args) {
  DropCalibrationSpec spec = default_drop_spec(args.scene, "");
  set_sweep(spec.sweep, args, "drop");
  if (!sweep_is_valid(spec.sweep)) return 2;
  try {
    const DropCalibration c = calibrate_drop(spec, progress_options(args.threads));
    warn_unmeasured(c.runs);
    for (const std::string& path : write_drop_report(spec, c)) std::cout << "report " << path << "\n";
    for (const DropLevel& l : c.levels)
      std::cout << spec.sweep.parameter << " = " << l.value << ": measured e " << l.e.mean << " over " << l.runs
                << " potatoes\n";
    return c.stopped ? 130 : 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

int slide_command(const SlideArguments& args) {
  SlideCalibrationSpec spec = default_slide_spec(args.scene, "");
  set_sweep(spec.sweep, args, "slide");
  spec.bench_value = args.bench;
  spec.bench_count = args.bench_count;
  spec.displacement_threshold = args.threshold_mm / 1000.0;
  spec.rolled_share = args.rolled_share;
  if (!(args.threshold_mm > 0.0) || !(args.rolled_share > 0.0) || args.bench_count < 0) {
    std::cerr << "error: --threshold-mm and --rolled-share must be > 0, --bench-count >= 0\n";
    return 2;
  }
  if (!sweep_is_valid(spec.sweep)) return 2;
  try {
    const SlideCalibration c = calibrate_slide(spec, progress_options(args.threads));
    warn_unmeasured(c.runs);
    for (const std::string& path : write_slide_report(spec, c)) std::cout << "report " << path << "\n";
    for (const SlideLevel& l : c.levels)
      std::cout << spec.sweep.parameter << " = " << l.value << ": measured SF " << l.friction.mean << " over " << l.slid
                << " potatoes that slid (" << l.rolled << " rolled)\n";
    return c.stopped ? 130 : 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

int all_command(const CalibrateAllArguments& args) {
  SuiteSpec spec;
  spec.scene_dir = args.scenes;
  spec.out_dir = args.out;
  spec.replicate_scale = args.scale;
  spec.jobs = args.jobs;
  if (!(args.scale > 0.0)) {
    std::cerr << "error: --scale must be > 0\n";
    return 2;
  }
  try {
    validate_calibration_suite(spec);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  try {
    const SuiteResult r = run_calibration_suite(spec, progress_options(args.threads));
    for (const std::string& path : write_suite_report(spec, r)) std::cout << "report " << path << "\n";
    try {
      std::cout << "plot " << plot_calibration_summary(spec.out_dir + "/calibration.csv", spec.out_dir) << "\n";
    } catch (const std::exception& e) {
      std::cerr << "warning: no plot: " << e.what() << "\n";
    }
    return r.stopped ? 130 : 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

int device_command(const DeviceCalibrationArguments& args) {
  DeviceCalibrationSpec spec;
  try {
    check_stage(args.stage);
    spec.campaign = read_device_campaign(args.campaign);
    validate_campaign(spec.campaign);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  spec.stage = args.stage;
  spec.jobs = args.jobs;
  spec.out_dir = !args.out.empty() ? args.out : "out/" + std::filesystem::path(args.campaign).stem().string();
  std::cout << "calibrate device: campaign " << args.campaign << ", stage " << spec.stage << ", into " << spec.out_dir
            << "/" << std::endl;
  try {
    const DeviceCalibrationOutcome out = calibrate_device(spec, progress_options(args.threads), std::cout);
    for (const std::string& path : out.reports) std::cout << "report " << path << "\n";
    std::cout << out.runs << " runs in the stages asked for, " << out.reused << " found done, " << out.failed
              << " failed\n";
    if (out.stopped) std::cout << "stopped: run the same command again to continue (finished runs are kept)\n";
    return out.stopped ? 130 : out.failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int calibrate_command(const CalibrateArgumentSet& set, const std::string& device) {
  if (device == "device") return device_command(set.device);
  if (device == "incline") return incline_command(set.incline);
  if (device == "drop") return drop_command(set.drop);
  if (device == "slide") return slide_command(set.slide);
  if (device == "all") return all_command(set.all);
  const ReposeArguments& args = set.repose;
  ReposeCalibrationSpec spec = default_repose_spec(args.scene, "");
  set_sweep(spec.sweep, args, "repose");
  spec.measured_angle = args.measured_angle;
  spec.measured_count = args.measured_count;
  if (args.axis.size() != 2 || !std::isfinite(args.axis[0]) || !std::isfinite(args.axis[1])) {
    std::cerr << "error: --axis expects two numbers x,y (m)\n";
    return 2;
  }
  spec.settings.axis_x = args.axis[0];
  spec.settings.axis_y = args.axis[1];
  spec.settings.floor_z = args.floor_z;
  spec.settings.ceiling_z = args.ceiling_z;
  if (!sweep_is_valid(spec.sweep)) return 2;
  std::cout << "calibrate repose: " << spec.sweep.values.size() * std::size_t(spec.sweep.replicates) << " runs of "
            << spec.sweep.scene << " over " << spec.sweep.parameter << ", " << effective_jobs(spec.sweep.jobs)
            << " at a time, into " << spec.sweep.out_dir << "/" << std::endl;
  try {
    const ReposeCalibration c = calibrate_repose(spec, progress_options(args.threads));
    warn_unmeasured(c.runs);
    for (const std::string& path : write_repose_report(spec, c)) std::cout << "report " << path << "\n";
    for (const auto* f : {&c.paper, &c.envelope}) {
      const char* name = f == &c.paper ? "paper method" : "envelope";
      if (!f->fitted) {
        std::cout << name << ": no fit: " << f->error << "\n";
        continue;
      }
      std::cout << name << ": angle = " << f->line.slope << " RF + " << f->line.intercept << " (p " << f->line.slope_p
                << "); " << args.measured_angle << " deg -> RF " << f->inverse.x
                << (f->inverse.bounded ? "" : " (unbounded: the slope is not significant)") << "\n";
    }
    return c.stopped ? 130 : 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace spudsim
