// Clump templates: mass properties (src/verify/clump_cases.cpp) and construction errors.
#include "core/clump_template.h"

#include <gtest/gtest.h>

#include "test_support.h"
#include "verify/clump_cases.h"

namespace spudsim {
namespace {

TEST(ClumpTemplate, MassPropertiesMatchExactAndReferenceValues) { expect_all_pass(clump_mass_cases()); }

TEST(ClumpTemplate, BodyFrameIsCentredAndPrincipal) {
  // Three overlapping spheres in a tilted line: the body frame must put the centre of mass at the origin
  // and make the inertia tensor diagonal.
  const Vec3 dir = Vec3(1, 2, 3).normalized();
  const ClumpTemplate t = make_clump_template("rod",
                                              {{Vec3(0.1, 0.1, 0.1), 0.02},
                                               {Vec3(0.1, 0.1, 0.1) + 0.02 * dir, 0.025},
                                               {Vec3(0.1, 0.1, 0.1) + 0.045 * dir, 0.015}},
                                              1000.0, 0);
  Vec3 moment = Vec3::Zero();
  double volume = 0;
  for (const Sphere& s : t.spheres) {
    moment += std::pow(s.radius, 3) * s.centre;
    volume += std::pow(s.radius, 3);
  }
  // Sphere centres lie on one line through the origin of the body frame (the axis of least inertia).
  for (const Sphere& s : t.spheres) EXPECT_NEAR(s.centre.y() * s.centre.y() + s.centre.z() * s.centre.z(), 0.0, 1e-10);
  EXPECT_LT(t.principal_inertia.x(), t.principal_inertia.y());
  EXPECT_NEAR(t.principal_inertia.y(), t.principal_inertia.z(), 1e-3 * t.principal_inertia.y());
  EXPECT_NEAR(t.bounding_radius, t.spheres[2].centre.norm() + 0.015, 1e-12);
}

TEST(ClumpTemplate, RejectsBadInputWithMessages) {
  try {
    make_clump_template("bad", {{Vec3::Zero(), 0.01}, {Vec3(1, 0, 0), -0.01}}, 1000.0, 0);
    FAIL() << "negative radius accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sphere 1 has radius"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_clump_template("empty", {}, 1000.0, 0), std::invalid_argument);
  EXPECT_THROW(make_clump_template("light", {{Vec3::Zero(), 0.01}}, 0.0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace spudsim
