// Bad values on the command line: each is refused with exit status 2 and a message naming the option.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

TEST(CommandLineInputs, DiagnoseRefusesANonFiniteNamingThresholdAndMagnitude) {
  const auto dir = temp_dir();
  const std::string table5 = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/diagnosis/paper_table5.yaml";
  const std::string scene = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml";
  const std::string base = std::string(SPUDSIM_EXECUTABLE) + " diagnose --measured " + table5 + " --scene " + scene +
                           " --out " + (dir / "d").string();
  for (const char* value : {"nan", "inf", "-1"}) {
    const Shell s = shell(dir, base + " --naming-threshold " + value);
    EXPECT_EQ(s.status, 2) << s.output;
    EXPECT_THAT(s.output, HasSubstr("error: --naming-threshold "));
    EXPECT_THAT(s.output, HasSubstr(": expected a finite QAIC lead >= 0 (the default is 2)"));
  }
  const Shell m = shell(dir, base + " --magnitudes soil_adhesion=5000,nan");
  EXPECT_EQ(m.status, 2) << m.output;
  EXPECT_THAT(m.output, HasSubstr("error: --magnitudes soil_adhesion=5000,nan: 'nan' is not a finite number"));
  EXPECT_FALSE(std::filesystem::exists(dir / "d"));
}

TEST(CommandLineInputs, RunRefusesADeviceAsItsSceneOrCheckpoint) {
  const auto dir = temp_dir();
  const Shell scene = shell(dir, std::string(SPUDSIM_EXECUTABLE) + " run /dev/zero --quiet");
  EXPECT_EQ(scene.status, 2) << scene.output;
  EXPECT_THAT(scene.output, HasSubstr("error: /dev/zero: cannot open scene file: not a regular file"));
  const std::string balls = write_file(dir, "balls.yaml", kThreeBallsScene);
  const Shell checkpoint = shell(dir, std::string(SPUDSIM_EXECUTABLE) + " run " + balls +
                                          " --restart /dev/zero --out " + (dir / "out").string() + " --quiet");
  EXPECT_NE(checkpoint.status, 0) << checkpoint.output;
  EXPECT_THAT(checkpoint.output, HasSubstr("/dev/zero: cannot open checkpoint: not a regular file"));
}

}  // namespace
}  // namespace spudsim
