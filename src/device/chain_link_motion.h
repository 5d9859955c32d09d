#pragma once
// The prescribed motion of a body bolted to one chain link (a spoon assembly): a PartMotion, so the
// core World moves it like any other kinematic part.
//
// The chain plane is the world's x-z plane through `plane_origin`: chain coordinates (u, w) map to
// plane_origin + (u, 0, w). The body frame: x along the link in the direction of travel, z outward
// from the loop (the side the spoons stand on), y = z cross x.
//
// kLinkPolygon: the link is the chord between its two joints (chain coordinates c and c + p), each on
// the path, so on a sprocket the link turns rigidly with it and the frame's origin, the link's midpoint,
// runs on the pitch polygon (R cos(pi/z) from the centre). kSmoothArc: the idealisation EDEM users
// often make: the origin runs on the path itself at c + p/2 and the frame follows its tangent.
#include <memory>

#include "core/kinematic_part.h"
#include "device/chain_drive.h"
#include "device/chain_path.h"

namespace spudsim {

enum class ChainPathModel { kLinkPolygon, kSmoothArc };

// Chain vibration (an effect of the gap diagnosis' library, issue #6; off by default): the paper names
// "chain shaking" as a likely cause of its bench's extra misses. A transverse wave on the chain: each
// link is displaced along its outward normal by a = A sin(2 pi f t + 2 pi c / wavelength), c the chain
// coordinate of its rear joint (wavelength 0: every link in phase, the whole chain shaking as one).
struct ChainVibration {
  double amplitude = 0.0;   // m, A (0: off)
  double frequency = 0.0;   // Hz, f
  double wavelength = 0.0;  // m along the chain; 0: in phase

  bool enabled() const { return amplitude > 0.0 && frequency > 0.0; }
};

class ChainLinkMotion final : public PartMotion {
 public:
  // `trailing_joint`: chain coordinate of the link's rear joint at t = 0 (m).
  ChainLinkMotion(std::shared_ptr<const ChainPath> path, std::shared_ptr<const ChainDrive> drive, double trailing_joint,
                  ChainPathModel model, Vec3 plane_origin, ChainVibration vibration = {});
  Pose pose_at(double t) const override;
  Twist twist_at(double t) const override;

  // Chain coordinate of the link's rear joint at time t (unwrapped: grows without bound).
  double trailing_joint_at(double t) const { return trailing_joint_ + drive_->coordinate(t); }

 private:
  Pose path_pose_at(double t) const;  // on the path, without the vibration
  Twist path_twist_at(double t) const;
  double vibration_phase(double t) const;  // rad
  Vec3 to_world(const Vec2& p) const { return plane_origin_ + Vec3(p.x(), 0.0, p.y()); }
  static Vec3 to_world_direction(const Vec2& d) { return Vec3(d.x(), 0.0, d.y()); }

  std::shared_ptr<const ChainPath> path_;
  std::shared_ptr<const ChainDrive> drive_;
  double trailing_joint_;
  ChainPathModel model_;
  Vec3 plane_origin_;
  ChainVibration vibration_;
};

}  // namespace spudsim
