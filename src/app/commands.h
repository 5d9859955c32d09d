#pragma once
// The subcommands of the spudsim executable; main.cpp only parses the command line and dispatches.
#include <cstdint>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace spudsim {

// --restart of the ensemble commands (sweep, diagnose, synthetic-bench).
inline constexpr const char* kRestartHelp =
    "continue every run from this checkpoint (a filled box; replicates need simulation.restart_jitter > 0)";

struct RunArguments {
  std::string scene;                   // scene file
  std::string out;                     // output folder; empty: out/<scene name>/
  std::vector<std::string> overrides;  // --set key=value
  std::string restart;                 // --restart CHECKPOINT
  bool quiet = false;
  bool strict = false;  // --strict: the scene's load-time warnings are errors
  int threads = 1;      // --threads N; 0: every core (run_command.cpp: why 1 is the default)
};

struct SweepArguments {
  std::string scene;                   // scene file
  std::string parameter;               // --param KEY, a --set key path
  std::vector<std::string> values;     // --values v1,v2,...
  int replicates = 1;                  // --replicates N: seeds first_seed ... first_seed + N - 1
  std::uint64_t first_seed = 1;        // --first-seed S
  std::vector<std::string> overrides;  // --set key=value, for every run
  int jobs = 0;                        // --jobs J; 0: all cores
  int threads = 0;                     // --threads T per run; 0: the cores shared out between the runs at a time
  std::string out;                     // --out DIR; empty: out/<scene name>_<parameter leaf>_sweep/
  double anova_start = 1.0;            // --anova-start S (s): activity samples before it are left out of anova.md
  std::string restart;                 // --restart CHECKPOINT: every run continues from it
};

struct ExportArguments {
  std::string results;  // RESULTS.h5 of a metering run
  std::string out;      // --out DIR: the CSV files are written there (created)
};

// Returns the process exit status: 0 done, 1 failed, 2 bad scene, 3 stopped by the blow-up guard, 128 + signal
// when stopped by a signal.
int run_command(const RunArguments& args);
// 0 when every verification case passes; 1 when one fails or none are built in.
int verify_command();
// 0 when every run succeeded; 1 when one failed; 2 for bad input (nothing run); 128 + signal when stopped.
int sweep_command(const SweepArguments& args);
// CSV files of every /device sensor series of a results file; 0 on success, 1 on any error (message on stderr).
int export_command(const ExportArguments& args);

struct ZoneArguments {
  std::string results;         // RESULTS.h5 (any run)
  std::vector<double> lo, hi;  // --lo x,y,z --hi x,y,z: the box, m
  std::string out;             // --out FILE.csv
};
// 0 when the CSV is written; 1 for a bad file or box (the message names it).
int zone_command(const ZoneArguments& args);
struct RenderArguments {
  std::string results;                           // RESULTS.h5 (any run), opened read-only; not with --preview
  std::string out;                               // --out DIR: frame_tSS.SSSs.png, stream_t..png, preview.png (created)
  std::vector<double> times;                     // --times 1,3,6 (s); empty: every saved frame
  std::string preset;                            // --preset fig9: 1, 3, 6, 9, 12, 15 s
  std::string view = "main";                     // --view main|side|left
  std::string camera;                            // --camera "eye=x,y,z;target=x,y,z;fov=30"
  bool orthographic = false;                     // --ortho
  std::string colour = "speed";                  // --color speed|shape|id
  std::vector<double> speed_range = {0.0, 2.0};  // --speed-range lo,hi (m/s)
  double part_opacity = 0.35;                    // --part-opacity 0..1
  std::string size = "1280x720";                 // --size WxH (pixels)
  std::string potatoes = "spheres";              // --potatoes spheres|mesh
  std::vector<double> stream;                    // --stream T0,T1 (s): a stream display of that window
  std::vector<double> stream_zone;               // --stream-zone x,y,z,x,y,z (m): only the potatoes in this box at T0
  std::string video;                             // --video FILE.mp4
  double fps = 0.0;                              // --fps (frames/s of the video); 0: real time x --speed
  double speed = 1.0;                            // --speed: the video's simulated seconds per second
  int step = 1;                                  // --step N: every N-th saved frame into the video
  std::string preview;                           // --preview SCENE.yaml: the scene at t = 0, no results file
};
// Adds `render` and its options (render_command.cpp) to the command line, filling `args`.
CLI::App* add_render_subcommand(CLI::App& app, RenderArguments& args);
// PNG frames of a results file (render/); 0 on success, 1 for bad input (the message names it).
int render_command(const RenderArguments& args);
struct PlotArguments {
  std::vector<std::string> inputs;  // RESULTS.h5 files of metering runs, or one sweep folder
  std::string out;                  // --out DIR: the PNG figures, plots.gp and data/ (created)
  std::string labels;               // --labels "RF 0.01,RF 0.06": one per file (or sweep level)
  std::string size = "900x560";     // --size WxH (pixels)
};
struct ReposeArguments {
  std::string scene;  // drum scene
  std::string parameter = "interactions[0].rolling_friction";
  std::vector<std::string> values = {"0.01", "0.04", "0.07", "0.10", "0.13"};
  int replicates = 2;
  std::uint64_t first_seed = 1;
  double measured_angle = 24.72;          // deg (the paper's bench)
  int measured_count = 4;                 // angles averaged into it
  std::vector<double> axis = {0.0, 0.0};  // m
  double floor_z = 0.0;                   // m
  double ceiling_z = 0.3;                 // m: the drum's height; potatoes above it are still in the drum
  std::vector<std::string> overrides;
  int jobs = 0;
  int threads = 0;  // --threads T per run; 0: the cores shared out between the runs at a time
  std::string out;  // empty: out/<scene name>_repose_calibration/
};
struct InclineArguments {
  std::string scene;  // tilting-plate scene
  std::string parameter = "interactions[0].rolling_friction";
  std::vector<std::string> values = {"0.269", "0"};  // Table 4's potato-steel RF, and none
  int replicates = 8;
  std::uint64_t first_seed = 1;
  double speed_threshold = 0.01;  // m/s over the plate that counts as the onset
  double settle = 0.5;            // s: the potato has landed and settled by then
  std::vector<std::string> overrides;
  int jobs = 0;
  int threads = 0;  // --threads T per run; 0: the cores shared out between the runs at a time
  std::string out;  // empty: out/<scene name>_incline_calibration/
};
struct DropArguments {
  std::string scene;  // drop scene
  std::string parameter = "interactions[0].restitution";
  std::vector<std::string> values = {"0.5", "0.71", "0.9"};
  int replicates = 6;
  std::uint64_t first_seed = 1;
  std::vector<std::string> overrides;
  int jobs = 0;
  int threads = 0;  // --threads T per run; 0: the cores shared out between the runs at a time
  std::string out;  // empty: out/<scene name>_drop_calibration/
};
struct SlideArguments {
  std::string scene;  // pulled-potato scene (with a loads: entry)
  std::string parameter = "interactions[0].static_friction";
  std::vector<std::string> values = {"0.3", "0.45", "0.6"};
  int replicates = 6;
  std::uint64_t first_seed = 1;
  double bench = 0.455;       // Table 1 value to invert (potato-steel, washed)
  int bench_count = 3;        // measurements averaged into it
  double threshold_mm = 1.0;  // travel along the pull that marks the onset
  double rolled_share = 0.5;  // share of the travel rotation explains that marks rolling
  std::vector<std::string> overrides;
  int jobs = 0;
  int threads = 0;  // --threads T per run; 0: the cores shared out between the runs at a time
  std::string out;  // empty: out/<scene name>_slide_calibration/
};
struct CalibrateAllArguments {
  std::string scenes = "scenes/calibration";  // folder of the device scenes
  double scale = 1.0;                         // replicates x scale (at least 2 per value)
  int jobs = 0;
  int threads = 0;  // --threads T per run; 0: the cores shared out between the runs at a time
  std::string out = "out/calibration";
};
// `calibrate device CAMPAIGN`: the metering device's free dimensions against the paper's simulation.
struct DeviceCalibrationArguments {
  std::string campaign;       // the campaign file (experiments/calibration/device_campaign_file.h)
  std::string stage = "all";  // screen | explore | fit | predict | all
  int jobs = 0;
  int threads = 0;  // --threads T per run; 0: the cores shared out between the runs at a time
  std::string out;  // empty: out/<campaign name>/
};
// Every device's arguments: `calibrate repose|incline|drop|slide|device|all`.
struct CalibrateArgumentSet {
  DeviceCalibrationArguments device;
  ReposeArguments repose;
  InclineArguments incline;
  DropArguments drop;
  SlideArguments slide;
  CalibrateAllArguments all;
};
// Adds `calibrate` and its devices (calibrate_command.cpp) to the command line, filling `args`.
CLI::App* add_calibrate_subcommand(CLI::App& app, CalibrateArgumentSet& args);
// 0 when the report is written; 2 for bad input (named), 1 when the runs could not be made.
// `device`: the subcommand chosen (repose, incline, drop, slide, device or all).
int calibrate_command(const CalibrateArgumentSet& args, const std::string& device);
struct DiagnoseArguments {
  std::string measured;                 // --measured FILE
  std::string scene;                    // --scene SCENE
  std::vector<std::string> effects;     // --effects a,b (empty: the whole library)
  std::vector<std::string> magnitudes;  // --magnitudes EFFECT=m1,m2 (repeatable)
  int replicates = 4;
  std::uint64_t first_seed = 1;
  std::vector<std::string> overrides;  // --set, every run
  int jobs = 0;
  int threads = 0;  // --threads T per run; 0: the cores shared out between the runs at a time
  double naming_threshold = 2.0;
  std::string hold_out;  // --hold-out CONDITION: checked on the others' joint fit
  std::string out;       // empty: out/<scene name>_diagnosis/
  std::string restart;   // --restart CHECKPOINT: every run continues from it
};
// Adds `diagnose` (diagnose_command.cpp) to the command line, filling `args`.
CLI::App* add_diagnose_subcommand(CLI::App& app, DiagnoseArguments& args);
// 0 when the report is written; 2 for bad input (named), 1 when the runs could not be made, 130 if stopped.
int diagnose_command(const DiagnoseArguments& args);
struct SyntheticBenchArguments {
  std::string scene, out;
  std::vector<std::string> conditions;  // NAME=CHAIN_SPEED
  std::string effect = "none";          // EFFECT=MAGNITUDE or none
  int runs = 3;
  std::uint64_t seed = 1;
  bool stages = false;
  std::vector<std::string> overrides;
  int jobs = 0;
  int threads = 0;      // --threads T per run; 0: the cores shared out between the runs at a time
  std::string restart;  // --restart CHECKPOINT: every run continues from it
};
CLI::App* add_synthetic_bench_subcommand(CLI::App& app, SyntheticBenchArguments& args);
int synthetic_bench_command(const SyntheticBenchArguments& args);
// Adds `plot` and its options (plot_command.cpp) to the command line, filling `args`.
CLI::App* add_plot_subcommand(CLI::App& app, PlotArguments& args);
// The paper's time series as PNG figures through gnuplot (render/plots/plots.h); 0 on success, 1 on any error.
int plot_command(const PlotArguments& args);
// Writes the default device meshes into FOLDER/device and the potato shapes into FOLDER/potatoes; 0 on success.
int generate_models_command(const std::string& folder);

}  // namespace spudsim
