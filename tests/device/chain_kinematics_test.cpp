// Chain geometry and kinematics against hand-computed values: path length, tensioning, positions at
// known times, the link polygon on a sprocket, chordal speed variation 1 - cos(pi/z), and twists that
// are the time derivatives of the poses.
#include <cmath>
#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "device/chain_drive.h"
#include "device/chain_link_motion.h"
#include "device/chain_path.h"

namespace spudsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPitch = 0.0254;  // m, ISO 606 16B / ANSI 80 roller chain

double pitch_radius(int z) { return kPitch / (2.0 * std::sin(kPi / z)); }

// Two 12-tooth sprockets one above the other, 0.6 m apart: the chain climbs on the left, like a
// vertical elevator seen with the direction of travel counter-clockwise.
std::vector<Sprocket> vertical_pair() {
  return {Sprocket{"bottom", Vec2(0.0, 0.0), 12}, Sprocket{"top", Vec2(0.0, 0.6), 12}};
}

TEST(ChainPath, TwoEqualSprocketsHaveTwoSpansAndHalfTheTeethOnEach) {
  const ChainPath path(vertical_pair(), kPitch);
  // Each wrap is half a turn: 6 teeth = 6 pitches of chain.
  EXPECT_NEAR(path.length(), 2 * 0.6 + 12 * kPitch, 1e-12);
  EXPECT_NEAR(path.wrap_length("top"), 6 * kPitch, 1e-12);
  ASSERT_EQ(path.segments().size(), 4u);
  // Counter-clockwise (centres listed bottom then top, on the right-hand side going up): the first span
  // leaves the bottom sprocket on its right (+u) and climbs.
  const PathPoint p = path.at(0.1);
  EXPECT_TRUE(path.counter_clockwise());  // two centres enclose no area: counter-clockwise by convention
  EXPECT_NEAR(p.position.x(), pitch_radius(12), 1e-12);
  EXPECT_NEAR(p.position.y(), 0.1, 1e-12);
  EXPECT_NEAR(p.tangent.y(), 1.0, 1e-12);
  EXPECT_NEAR(p.outward.dot(p.tangent), 0.0, 1e-12);
  EXPECT_GT(p.outward.x() * p.position.x(), 0.0);  // outward points away from the centre line
}

TEST(ChainPath, WrapsOfAConvexLoopTurnOnceInAll) {
  const ChainPath path({{"I", Vec2(-0.05, 0.62), 12}, {"II", Vec2(0.10, 0.64), 10}, {"III", Vec2(0.0, 0.0), 14}},
                       kPitch);
  double turn = 0.0, arc = 0.0;
  for (const ChainPath::Segment& s : path.segments())
    if (s.kind == ChainPath::Segment::kWrap) {
      turn += s.sweep;
      arc += std::abs(s.sweep) / (2 * kPi / path.sprockets()[s.sprocket].teeth) * kPitch;
    }
  EXPECT_NEAR(std::abs(turn), 2 * kPi, 1e-12);
  // Spans are tangent: the path is continuous where segments meet.
  for (const ChainPath::Segment& s : path.segments()) {
    const PathPoint before = path.at(s.start - 1e-9), after = path.at(s.start + 1e-9);
    EXPECT_LT((before.position - after.position).norm(), 1e-8);
    EXPECT_LT((before.tangent - after.tangent).norm(), 1e-6);
  }
  EXPECT_GT(arc, 0.0);
}

TEST(ChainPath, TensionerClosesASeventyTwoLinkChain) {
  const auto sprockets =
      tension_chain({{"I", Vec2(-0.05, 0.62), 12}, {"II", Vec2(0.10, 0.64), 12}, {"III", Vec2(0.0, 0.0), 12}}, kPitch,
                    72, 2, Vec2(0.0, -1.0));
  const ChainPath path(sprockets, kPitch);
  EXPECT_NEAR(path.length(), 72 * kPitch, 1e-9);  // 1828.8 mm, the paper's chain
  EXPECT_NEAR(path.length(), 1.8288, 1e-9);
  EXPECT_NEAR(sprockets[2].centre.x(), 0.0, 1e-15);  // moved only along the take-up direction
}

TEST(ChainPath, TensionerReportsAChainThatCannotClose) {
  try {
    tension_chain(vertical_pair(), kPitch, 10, 1, Vec2(0.0, 1.0), 0.05);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("closes a chain of 10 links"));
  }
}

TEST(ChainPath, RejectsANonConvexOrderAndOverlappingSprockets) {
  EXPECT_THROW(
      ChainPath({{"a", Vec2(0, 0), 12}, {"b", Vec2(1, 1), 12}, {"c", Vec2(1, 0), 12}, {"d", Vec2(0, 1), 12}}, kPitch),
      std::invalid_argument);
  try {
    ChainPath({{"a", Vec2(0, 0), 12}, {"b", Vec2(0.05, 0), 12}}, kPitch);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("'a' and 'b' overlap"));
  }
}

TEST(ChainLinkMotion, SpoonOnTheRisingSpanIsWhereHandArithmeticPutsIt) {
  auto path = std::make_shared<const ChainPath>(vertical_pair(), kPitch);
  auto drive = std::make_shared<const ChainDrive>(0.6, ChainSpeedModel::kUniform, kPitch, 12);
  const Vec3 origin(1.0, 0.2, 0.5);
  const ChainLinkMotion link(path, drive, 0.0, ChainPathModel::kLinkPolygon, origin);
  // At t = 0.5 s the rear joint is 0.3 m up the first span, the front one 0.3254 m: midpoint 0.3127 m.
  const PathPoint start = path->at(0.0);
  const Pose pose = link.pose_at(0.5);
  const Vec2 expected = start.position + 0.3127 * start.tangent;
  EXPECT_NEAR(pose.position.x(), origin.x() + expected.x(), 1e-12);
  EXPECT_NEAR(pose.position.y(), origin.y(), 1e-15);
  EXPECT_NEAR(pose.position.z(), origin.z() + expected.y(), 1e-12);
  // Body x is the direction of travel, body z the outward normal.
  const Vec3 along = pose.orientation * Vec3::UnitX(), outward = pose.orientation * Vec3::UnitZ();
  EXPECT_NEAR(along.z(), start.tangent.y(), 1e-12);
  EXPECT_NEAR(outward.x(), start.outward.x(), 1e-12);
  const Twist twist = link.twist_at(0.5);
  EXPECT_NEAR((twist.linear - 0.6 * along).norm(), 0.0, 1e-12);
  EXPECT_NEAR(twist.angular.norm(), 0.0, 1e-12);
  // One lap later everything is back.
  const Pose lap = link.pose_at(0.5 + path->length() / 0.6);
  EXPECT_NEAR((lap.position - pose.position).norm(), 0.0, 1e-9);
}

TEST(ChainLinkMotion, LinkOnASprocketIsAChordOfOnePitchTurningWithIt) {
  auto path = std::make_shared<const ChainPath>(vertical_pair(), kPitch);
  auto drive = std::make_shared<const ChainDrive>(0.6, ChainSpeedModel::kUniform, kPitch, 12);
  // Put the link wholly on the top wrap, one tooth after the chain arrives.
  const double c = path->wrap_start("top") + kPitch;
  const ChainLinkMotion link(path, drive, c, ChainPathModel::kLinkPolygon, Vec3::Zero());
  const Vec2 a = path->at(c).position, b = path->at(c + kPitch).position;
  EXPECT_NEAR((b - a).norm(), kPitch, 1e-12);  // a real link, not a shortened arc
  const Pose pose = link.pose_at(0.0);
  const Vec3 top(0.0, 0.0, 0.6);
  EXPECT_NEAR((pose.position - top).norm(), pitch_radius(12) * std::cos(kPi / 12), 1e-12);
  // It turns at the sprocket's rate v / R_eff where one tooth of angle is one pitch of chain.
  const double rate = 0.6 * (2 * kPi / 12) / kPitch;
  EXPECT_NEAR(link.twist_at(0.0).angular.norm(), rate, 1e-9);
  // The smooth-arc idealisation puts it on the pitch circle instead.
  const ChainLinkMotion smooth(path, drive, c, ChainPathModel::kSmoothArc, Vec3::Zero());
  EXPECT_NEAR((smooth.pose_at(0.0).position - top).norm(), pitch_radius(12), 1e-12);
  EXPECT_NEAR(smooth.twist_at(0.0).angular.norm(), rate, 1e-9);
}

TEST(ChainDrive, ChordalSpeedSwingsByOneMinusCosPiOverZ) {
  for (int z : {8, 12, 17}) {
    const ChainDrive drive(0.6, ChainSpeedModel::kChordal, kPitch, z);
    const double tooth_period = kPitch / 0.6;
    double lo = 1e9, hi = 0.0;
    for (int k = 0; k <= 2000; ++k) {
      const double v = drive.speed(tooth_period * k / 2000.0);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    EXPECT_NEAR((hi - lo) / hi, 1.0 - std::cos(kPi / z), 1e-6) << "z = " << z;
    // One tooth later exactly one pitch of chain has passed: the mean speed is the nominal one.
    EXPECT_NEAR(drive.coordinate(tooth_period), kPitch, 1e-12);
    EXPECT_NEAR(drive.coordinate(7 * tooth_period), 7 * kPitch, 1e-12);
  }
}

TEST(ChainDrive, ChordalCoordinateIsTheIntegralOfItsSpeed) {
  const ChainDrive drive(0.45, ChainSpeedModel::kChordal, kPitch, 12, 0.3);
  EXPECT_EQ(drive.coordinate(0.0), 0.0);
  const double h = 1e-6;
  for (double t : {0.013, 0.05, 0.21, 1.7}) {
    const double numeric = (drive.coordinate(t + h) - drive.coordinate(t - h)) / (2 * h);
    EXPECT_NEAR(numeric, drive.speed(t), 1e-7) << "t = " << t;
  }
}

// The twist a part reports must be the derivative of its pose, or contacts see the wrong velocity.
TEST(ChainLinkMotion, TwistIsTheTimeDerivativeOfThePose) {
  auto path = std::make_shared<const ChainPath>(
      std::vector<Sprocket>{{"I", Vec2(-0.05, 0.62), 12}, {"II", Vec2(0.10, 0.64), 10}, {"III", Vec2(0.0, 0.0), 14}},
      kPitch);
  auto drive = std::make_shared<const ChainDrive>(0.6, ChainSpeedModel::kChordal, kPitch, 12, 0.25);
  for (ChainPathModel model : {ChainPathModel::kLinkPolygon, ChainPathModel::kSmoothArc}) {
    const ChainLinkMotion link(path, drive, 0.37, model, Vec3(0.0, 0.1, 0.0));
    int kinks = 0;
    for (int k = 0; k < 200; ++k) {
      const double t = 0.0157 * k, h = 1e-7;
      const Pose p0 = link.pose_at(t - h), p1 = link.pose_at(t + h);
      const Twist tw = link.twist_at(t);
      const Pose p = link.pose_at(t);
      // Skip instants within a step of a segment boundary, where the derivative jumps.
      const Vec3 numeric_v = (p1.position - p0.position) / (2 * h);
      const Quat dq = p1.orientation * p0.orientation.conjugate();
      const Eigen::AngleAxisd aa(dq);
      const Vec3 numeric_w = aa.axis() * aa.angle() / (2 * h);
      if ((numeric_v - tw.velocity_at(p.position)).norm() > 1e-4) {
        const Pose q0 = link.pose_at(t - 1e-5), q1 = link.pose_at(t + 1e-5);
        const bool kink = ((q1.position - q0.position) / 2e-5 - numeric_v).norm() > 1e-3;
        if (kink) {
          ++kinks;
          continue;
        }
      }
      EXPECT_NEAR((numeric_v - tw.velocity_at(p.position)).norm(), 0.0, 1e-5) << "t = " << t;
      EXPECT_NEAR((numeric_w - tw.angular).norm(), 0.0, 1e-3) << "t = " << t;
    }
    EXPECT_LT(kinks, 10);  // only instants at segment ends are skipped
  }
}

TEST(ChainLinkMotion, TwelveAssembliesEverySixLinksAreEvenlySpacedAlongTheChain) {
  auto path = std::make_shared<const ChainPath>(
      tension_chain({{"I", Vec2(-0.05, 0.62), 12}, {"II", Vec2(0.10, 0.64), 12}, {"III", Vec2(0.0, 0.0), 12}}, kPitch,
                    72, 2, Vec2(0.0, -1.0)),
      kPitch);
  auto drive = std::make_shared<const ChainDrive>(0.6, ChainSpeedModel::kChordal, kPitch, 12);
  const double spacing = 6 * kPitch;  // 152.4 mm
  EXPECT_NEAR(12 * spacing, path->length(), 1e-9);
  // Assembly k is assembly 0 shifted by k spacings: after k spacings' worth of chain, 0 is where k was.
  const ChainLinkMotion first(path, drive, 0.0, ChainPathModel::kLinkPolygon, Vec3::Zero());
  for (int k = 1; k < 12; ++k) {
    const ChainLinkMotion other(path, drive, k * spacing, ChainPathModel::kLinkPolygon, Vec3::Zero());
    const double t = k * spacing / 0.6;  // a whole number of tooth periods: the coordinate is exact
    EXPECT_NEAR((first.pose_at(t).position - other.pose_at(0.0).position).norm(), 0.0, 1e-9) << k;
  }
}

}  // namespace
}  // namespace spudsim

namespace spudsim {
namespace {

TEST(ChainLinkMotion, VibrationDisplacesALinkAlongItsNormalAndItsTwistFollows) {
  auto path = std::make_shared<const ChainPath>(
      std::vector<Sprocket>{{"I", Vec2(-0.05, 0.62), 12}, {"II", Vec2(0.10, 0.64), 10}, {"III", Vec2(0.0, 0.0), 14}},
      kPitch);
  auto drive = std::make_shared<const ChainDrive>(0.6, ChainSpeedModel::kChordal, kPitch, 12, 0.25);
  for (const double wavelength : {0.0, 0.4}) {
    const ChainVibration shake{0.003, 25.0, wavelength};
    for (ChainPathModel model : {ChainPathModel::kLinkPolygon, ChainPathModel::kSmoothArc}) {
      const ChainLinkMotion still(path, drive, 0.37, model, Vec3::Zero());
      const ChainLinkMotion shaken(path, drive, 0.37, model, Vec3::Zero(), shake);
      int kinks = 0;
      for (int k = 0; k < 200; ++k) {
        const double t = 0.0157 * k, h = 1e-7;
        // The offset is A sin(2 pi f t + 2 pi c / wavelength) along the outward normal, orientation unchanged.
        const Pose p = shaken.pose_at(t), q = still.pose_at(t);
        const double c = still.trailing_joint_at(t);
        const double a = 0.003 * std::sin(2 * kPi * 25.0 * t + (wavelength > 0 ? 2 * kPi * c / wavelength : 0.0));
        EXPECT_NEAR((p.position - q.position - a * (q.orientation * Vec3::UnitZ())).norm(), 0.0, 1e-12);
        EXPECT_NEAR(p.orientation.angularDistance(q.orientation), 0.0, 1e-12);
        // Twist against the finite difference, as for the still chain (segment ends skipped).
        const Vec3 numeric_v = (shaken.pose_at(t + h).position - shaken.pose_at(t - h).position) / (2 * h);
        const Twist tw = shaken.twist_at(t);
        if ((numeric_v - tw.velocity_at(p.position)).norm() > 1e-4) {
          const Vec3 coarse = (shaken.pose_at(t + 1e-5).position - shaken.pose_at(t - 1e-5).position) / 2e-5;
          if ((coarse - numeric_v).norm() > 1e-3) {
            ++kinks;
            continue;
          }
        }
        EXPECT_NEAR((numeric_v - tw.velocity_at(p.position)).norm(), 0.0, 2e-5) << "t = " << t;
        EXPECT_NEAR((tw.angular - still.twist_at(t).angular).norm(), 0.0, 1e-12);
      }
      EXPECT_LT(kinks, 10);
    }
  }
}

}  // namespace
}  // namespace spudsim
