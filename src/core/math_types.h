#pragma once
// Small dense types used everywhere. SI units throughout the code: m, kg, s, N, Pa, rad.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/bullet_double.h"

namespace spudsim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// A rigid placement: world_point = position + orientation * local_point.
struct Pose {
  Vec3 position = Vec3::Zero();         // m
  Quat orientation = Quat::Identity();  // unit quaternion, body -> world

  Vec3 to_world(const Vec3& local) const { return position + orientation * local; }
  Vec3 to_local(const Vec3& world) const { return orientation.conjugate() * (world - position); }
};

// Rigid velocity field: v(p) = linear + angular x (p - origin).
struct Twist {
  Vec3 linear = Vec3::Zero();   // m/s, velocity of the point `origin`
  Vec3 angular = Vec3::Zero();  // rad/s
  Vec3 origin = Vec3::Zero();   // m, world point the linear velocity refers to

  Vec3 velocity_at(const Vec3& point) const { return linear + angular.cross(point - origin); }
};

inline btVector3 to_bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 from_bt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
inline btTransform to_bt(const Pose& p) {
  const Quat& q = p.orientation;
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), to_bt(p.position));
}

// Rotation by the rotation vector `theta` (axis * angle, rad) as a unit quaternion.
inline Quat quat_from_rotation_vector(const Vec3& theta) {
  const double angle = theta.norm();
  if (angle < 1e-300) return Quat::Identity();
  return Quat(Eigen::AngleAxisd(angle, theta / angle));
}

}  // namespace spudsim
