#pragma once
// Machine parts: triangle meshes whose motion is prescribed (static, translating, rotating, or any
// PartMotion a device defines), never integrated. Potatoes push on them; the force and torque they
// receive are recorded (e.g. for the chain's drive torque), but do not move them.
#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/math_types.h"

namespace spudsim {

struct TriangleMesh {
  std::vector<Vec3> vertices;                 // m, in the part's own frame
  std::vector<std::array<int, 3>> triangles;  // vertex indices
};

// Prescribed rigid motion of a part: its pose and velocity field at time t (s).
class PartMotion {
 public:
  virtual ~PartMotion() = default;
  virtual Pose pose_at(double t) const = 0;
  virtual Twist twist_at(double t) const = 0;
};

class StaticMotion final : public PartMotion {
 public:
  explicit StaticMotion(Pose pose) : pose_(pose) {}
  Pose pose_at(double) const override { return pose_; }
  Twist twist_at(double) const override { return Twist{}; }

 private:
  Pose pose_;
};

// Translation at constant velocity from `start` (the pose at t = 0), while from <= t <= until: at rest at
// `start` before, at rest where it got to after (a drum lifted off a heap once the heap has settled).
class LinearMotion final : public PartMotion {
 public:
  LinearMotion(Pose start, Vec3 velocity, double from = 0.0, double until = std::numeric_limits<double>::infinity());
  Pose pose_at(double t) const override;
  Twist twist_at(double t) const override;

 private:
  double moving_time(double t) const;  // s spent moving by time t
  Pose start_;
  Vec3 velocity_;        // m/s
  double from_, until_;  // s
};

// Rotation at constant rate about a fixed world axis through `pivot`, from `start` at t = 0.
class RotatingMotion final : public PartMotion {
 public:
  RotatingMotion(Pose start, Vec3 pivot, Vec3 axis, double rate);
  Pose pose_at(double t) const override;
  Twist twist_at(double t) const override;

 private:
  Pose start_;
  Vec3 pivot_;   // m
  Vec3 axis_;    // unit
  double rate_;  // rad/s
};

struct KinematicPart {
  std::string name;
  TriangleMesh mesh;
  int material = 0;  // index into the MaterialTable
  std::shared_ptr<const PartMotion> motion;
};

// Per-step state of a part: where it is, how it moves, and what the particles do to it.
struct PartState {
  Pose pose;
  Twist twist;
  Vec3 force = Vec3::Zero();   // N, from all particle contacts this step
  Vec3 torque = Vec3::Zero();  // N m, about pose.position
};

// Axis-aligned box (from `lo` to `hi`) as 12 outward-wound triangles, and a flat rectangle in z = 0
// split into 2 * nx * ny triangles: building blocks for tests, benchmarks and simple scenes.
TriangleMesh make_box_mesh(const Vec3& lo, const Vec3& hi);
TriangleMesh make_rectangle_mesh(double size_x, double size_y, int nx, int ny);
// An open tube (no end caps) about the z axis from z = 0 to `height`, radius `radius` (m), with
// `segments` flat sides (>= 3): the drum of a repose-angle test. Its sides are chords, so the inscribed
// radius is radius cos(pi / segments).
TriangleMesh make_tube_mesh(double radius, double height, int segments);

}  // namespace spudsim
