#include "device/chain_link_motion.h"

#include <cmath>

namespace spudsim {
namespace {

// Body frame from the direction of travel and the outward normal (both unit, perpendicular).
Quat frame_orientation(const Vec3& along, const Vec3& outward) {
  Mat3 r;
  r.col(0) = along;
  r.col(1) = outward.cross(along);
  r.col(2) = outward;
  return Quat(r).normalized();
}

Vec2 outward_of(const Vec2& along, bool ccw) {
  const Vec2 right(along.y(), -along.x());
  return ccw ? right : Vec2(-right);
}

}  // namespace

ChainLinkMotion::ChainLinkMotion(std::shared_ptr<const ChainPath> path, std::shared_ptr<const ChainDrive> drive,
                                 double trailing_joint, ChainPathModel model, Vec3 plane_origin,
                                 ChainVibration vibration)
    : path_(std::move(path)),
      drive_(std::move(drive)),
      trailing_joint_(trailing_joint),
      model_(model),
      plane_origin_(plane_origin),
      vibration_(vibration) {}

double ChainLinkMotion::vibration_phase(double t) const {
  const double along = vibration_.wavelength > 0.0 ? 2.0 * M_PI * trailing_joint_at(t) / vibration_.wavelength : 0.0;
  return 2.0 * M_PI * vibration_.frequency * t + along;
}

Pose ChainLinkMotion::pose_at(double t) const {
  Pose pose = path_pose_at(t);
  if (vibration_.enabled())
    pose.position += vibration_.amplitude * std::sin(vibration_phase(t)) * (pose.orientation * Vec3::UnitZ());
  return pose;
}

Twist ChainLinkMotion::twist_at(double t) const {
  Twist twist = path_twist_at(t);
  if (!vibration_.enabled()) return twist;
  // The displaced origin a n moves with the link's rotation (w x a n) and along n at da/dt, which has the
  // time term and, for a travelling wave, the chain's motion through it.
  const Pose pose = path_pose_at(t);
  const Vec3 n = pose.orientation * Vec3::UnitZ();
  const double phase = vibration_phase(t);
  const double rate = 2.0 * M_PI * vibration_.frequency +
                      (vibration_.wavelength > 0.0 ? 2.0 * M_PI * drive_->speed(t) / vibration_.wavelength : 0.0);
  const Vec3 offset = vibration_.amplitude * std::sin(phase) * n;
  twist.linear = twist.velocity_at(pose.position) + twist.angular.cross(offset) +
                 vibration_.amplitude * std::cos(phase) * rate * n;
  twist.origin = pose.position + offset;
  return twist;
}

Pose ChainLinkMotion::path_pose_at(double t) const {
  const double c = trailing_joint_at(t);
  Pose pose;
  if (model_ == ChainPathModel::kLinkPolygon) {
    const Vec2 a = path_->at(c).position, b = path_->at(c + path_->pitch()).position;
    const Vec2 along = (b - a).normalized();
    pose.position = to_world(0.5 * (a + b));
    pose.orientation =
        frame_orientation(to_world_direction(along), to_world_direction(outward_of(along, path_->counter_clockwise())));
  } else {
    const PathPoint p = path_->at(c + 0.5 * path_->pitch());
    pose.position = to_world(p.position);
    pose.orientation = frame_orientation(to_world_direction(p.tangent), to_world_direction(p.outward));
  }
  return pose;
}

Twist ChainLinkMotion::path_twist_at(double t) const {
  const double c = trailing_joint_at(t);
  const double sdot = drive_->speed(t);
  Twist twist;
  if (model_ == ChainPathModel::kLinkPolygon) {
    const Vec3 a = to_world(path_->at(c).position), b = to_world(path_->at(c + path_->pitch()).position);
    const Vec3 va = sdot * to_world_direction(path_->velocity_per_chain_length(c));
    const Vec3 vb = sdot * to_world_direction(path_->velocity_per_chain_length(c + path_->pitch()));
    const Vec3 d = b - a;
    twist.origin = 0.5 * (a + b);
    twist.linear = 0.5 * (va + vb);
    twist.angular = d.cross(vb - va) / d.squaredNorm();  // rigid link: the rate its chord turns
  } else {
    const double s = c + 0.5 * path_->pitch();
    const PathPoint p = path_->at(s);
    twist.origin = to_world(p.position);
    twist.linear = sdot * to_world_direction(path_->velocity_per_chain_length(s));
    const ChainPath::Segment& seg = path_->segments()[p.segment];
    if (seg.kind == ChainPath::Segment::kWrap) {
      // The tangent turns by `sweep` over the wrap's chain length.
      const double rate = sdot * seg.sweep / seg.length;  // rad/s, counter-clockwise in (u, w)
      twist.angular = Vec3(0.0, -rate, 0.0);              // (u, w) counter-clockwise is -y in the world
    }
  }
  return twist;
}

}  // namespace spudsim
