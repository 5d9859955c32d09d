// What `spudsim` prints on a terminal: the progress line fits its width and carries the thermo numbers,
// a mistyped option or command names the nearest real one, and a metering run ends with its stage table
// and D and M1, or the reason there is no rate.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "app/command_suggestions.h"
#include "app/metering_report.h"
#include "app/progress.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(ProgressLine, FitsTheTerminalWidthAndKeepsItsLastColumnEmpty) {
  const std::string numbers =
      " 57.1 %  t 8.000 / 14.000 s  310 potatoes  1352 contacts  KE 1.59 J  2700 steps/s  0:14 left";
  for (int columns : {40, 80, 100, 132, 200}) {
    SCOPED_TRACE(columns);
    const std::string line = progress_bar_line(0.571, numbers, columns);
    EXPECT_LE(int(line.size()), columns - 1);
  }
  // Wide enough: a 30-column bar, 17 of it filled, then the numbers whole.
  EXPECT_EQ(progress_bar_line(0.571, numbers, 200), "[" + std::string(17, '#') + std::string(13, '.') + "] " + numbers);
  // Too narrow for a bar of 5: the numbers alone, cut.
  EXPECT_EQ(progress_bar_line(0.571, numbers, 40), numbers.substr(0, 39));
  // An 80-column terminal, the width that broke the old 85-column bar into a new line per redraw.
  EXPECT_THAT(progress_bar_line(0.5, "t 1.000 / 2.000 s", 80), HasSubstr("] t 1.000 / 2.000 s"));
}

TEST(ProgressLine, LinesWithoutATerminalCarryThePotatoesContactsAndKineticEnergy) {
  std::ostringstream out;
  ProgressReporter progress(out, ProgressReporter::Mode::kLines);
  int thermo_calls = 0;
  const auto thermo = [&] {
    ++thermo_calls;
    return ProgressThermo{310, 1352, 1.59};
  };
  for (std::uint64_t step = 0; step <= 100; ++step) progress.update(0.01 * double(step), 1.0, step, 100, thermo);
  std::istringstream lines(out.str());
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    ++count;
    EXPECT_THAT(line, HasSubstr("  310 potatoes  1352 contacts  KE 1.59 J  "));
  }
  EXPECT_EQ(count, 10);         // a line at every 10 %
  EXPECT_EQ(thermo_calls, 10);  // the numbers are summed only for the lines drawn
  EXPECT_THAT(out.str(), HasSubstr("100.0 %  t 1.000 / 1.000 s  310 potatoes"));
}

TEST(CommandSuggestions, TheNearestNameWithinAThirdOfItsLength) {
  const std::vector<std::string> options{"--out", "--quiet", "--threads", "--restart", "--strict"};
  EXPECT_EQ(nearest_name("--quite", options), "--quiet");
  EXPECT_EQ(nearest_name("--treads", options), "--threads");
  EXPECT_EQ(nearest_name("--restrat", options), "--restart");
  EXPECT_EQ(nearest_name("--colour", options), "");  // nothing near
  EXPECT_EQ(nearest_name("rn", {"run", "render", "sweep"}), "run");
}

// The failure message for `args` given to a copy of the run command's options.
std::string failure_of(const std::vector<std::string>& args) {
  CLI::App app{"spudsim"};
  app.require_subcommand(1);
  CLI::App* run = app.add_subcommand("run", "run a scene file");
  std::string scene, out;
  bool quiet = false;
  run->add_option("scene", scene)->required();
  run->add_option("-o,--out", out);
  run->add_flag("-q,--quiet", quiet);
  app.add_subcommand("render", "draw frames");
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return failure_with_suggestion(&app, e);
  }
  return "";
}

TEST(CommandSuggestions, AMistypedOptionOrCommandNamesTheNearestOne) {
  EXPECT_THAT(failure_of({"run", "scene.yaml", "--quite"}),
              HasSubstr("The following argument was not expected: --quite"));
  EXPECT_THAT(failure_of({"run", "scene.yaml", "--quite"}), HasSubstr("did you mean --quiet (not --quite)?\n"));
  EXPECT_THAT(failure_of({"rn", "scene.yaml"}), HasSubstr("did you mean run (not rn)?\n"));
  EXPECT_THAT(failure_of({"run", "scene.yaml", "--colour"}), Not(HasSubstr("did you mean")));
  EXPECT_EQ(failure_of({"run", "scene.yaml", "-q", "-o", "x"}), "");  // the short flags parse
}

const char* kSummaryHead = R"({"stage_totals": {
  "collecting": {"passages": 24, "seeds": 18.0, "mean_per_passage": 0.75},
  "bridging": {"passages": 21, "seeds": 10.0, "mean_per_passage": 0.476},
  "carrying": {"passages": 18, "seeds": 9.0, "mean_per_passage": 0.5},
  "throwing": {"passages": 14, "seeds": 7.0, "mean_per_passage": 0.5}},
  "complete_passages": 14, )";

TEST(MeteringReport, TheStageTableAndTheRatesWithTheirInterval) {
  const std::string path =
      write_file(temp_dir(), "summary.json",
                 std::string(kSummaryHead) +
                     R"("D": 50.0, "M1": 42.857, "multiple": 7.143, "D_interval": [35.7, 64.3], "warnings": []})");
  std::ostringstream out;
  print_metering_report(out, path);
  EXPECT_EQ(out.str(),
            "stage            passages   seeds  per passage\n"
            "I   collecting         24      18         0.75\n"
            "II  bridging           21      10         0.48\n"
            "III carrying           18       9         0.50\n"
            "IV  throwing           14       7         0.50\n"
            "D 50.0 % (95 % interval 35.7-64.3), M1 42.9 %, multiples 7.1 %, from 14 complete passages\n");
}

TEST(MeteringReport, ARunTooShortForARateSaysSoInsteadOfARate) {
  const std::string path =
      write_file(temp_dir(), "summary.json",
                 std::string(kSummaryHead) + R"json("rates": "not enough passages", "warnings": ["not enough )json"
                                             R"json(passages: 1 complete, fewer than one chain lap (12)"]})json");
  std::ostringstream out;
  print_metering_report(out, path);
  EXPECT_THAT(out.str(), Not(HasSubstr("D ")));
  EXPECT_THAT(out.str(), HasSubstr("\nwarning: not enough passages: 1 complete, fewer than one chain lap (12)\n"));
}

TEST(MeteringReport, AnUnreadableSummaryNamesTheFile) {
  const std::string path = write_file(temp_dir(), "summary.json", "{\"stage_totals\": ");
  try {
    std::ostringstream out;
    print_metering_report(out, path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ": cannot read the run summary: "));
  }
}

}  // namespace
}  // namespace spudsim
