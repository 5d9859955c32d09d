#pragma once
// The closed path of a roller chain wrapped round its sprockets, in the chain's own plane (u, w).
//
// The path is the belt round the sprockets' pitch circles: straight spans along the outer common
// tangents, and wraps along the pitch circles. It is parametrised by the *chain coordinate* s (m of
// chain): on a span s is the distance along it; on a wrap one tooth (2 pi / z of angle) is one pitch
// of chain, so that joints one pitch apart on a wrap sit on neighbouring teeth and the link between
// them is a chord of exactly one pitch, as on a real sprocket. (Measured along the arc, a wrap is
// longer than its chain by the factor (pi/z) / sin(pi/z): 1.1 % for z = 12.)
//
// Only the geometry lives here; how fast the chain moves along s is ChainDrive (chain_drive.h).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace spudsim {

using Vec2 = Eigen::Vector2d;

struct Sprocket {
  std::string name;
  Vec2 centre = Vec2::Zero();  // m, in the chain plane
  int teeth = 12;              // z >= 3; pitch radius R = p / (2 sin(pi / z))
};

// A point of the path: where, which way the chain moves, and which way is outward (away from the
// loop's inside: the side the spoons stand on).
struct PathPoint {
  Vec2 position = Vec2::Zero();  // m
  Vec2 tangent = Vec2::Zero();   // unit, direction of travel
  Vec2 outward = Vec2::Zero();   // unit, perpendicular to tangent, away from the loop's inside
  int segment = 0;               // index into ChainPath::segments()
};

class ChainPath {
 public:
  struct Segment {
    enum Kind { kSpan, kWrap } kind = kSpan;
    double start = 0.0;   // chain coordinate where the segment begins, m
    double length = 0.0;  // chain length of the segment, m
    // Span: from `a` to `b`. Wrap: round sprocket `sprocket`, from angle `angle0` sweeping `sweep` rad
    // (positive counter-clockwise in (u, w)).
    Vec2 a = Vec2::Zero(), b = Vec2::Zero();
    int sprocket = -1;
    double angle0 = 0.0, sweep = 0.0;
  };

  // Sprockets in the order the chain meets them; the loop may run either way round but must be convex
  // (every sprocket wrapped from outside). Throws std::invalid_argument for fewer than two sprockets,
  // overlapping pitch circles, a non-convex order or a bad pitch or tooth count.
  ChainPath(std::vector<Sprocket> sprockets, double pitch);

  double pitch() const { return pitch_; }    // m
  double length() const { return length_; }  // m of chain round the loop
  const std::vector<Sprocket>& sprockets() const { return sprockets_; }
  const std::vector<Segment>& segments() const { return segments_; }
  double pitch_radius(int sprocket) const;  // m
  bool counter_clockwise() const { return ccw_; }

  // The point at chain coordinate s (taken modulo length()); s = 0 is the start of the span leaving
  // the first sprocket.
  PathPoint at(double s) const;
  // d(position)/ds at s: the tangent on spans, (R 2 pi / (z p)) times it on wraps.
  Vec2 velocity_per_chain_length(double s) const;
  // The chain coordinate where `name`'s wrap begins (the chain arrives on it) and its chain length.
  double wrap_start(const std::string& sprocket_name) const;
  double wrap_length(const std::string& sprocket_name) const;

 private:
  int find_segment(double s) const;
  const Segment& wrap_of(const std::string& sprocket_name) const;

  std::vector<Sprocket> sprockets_;
  double pitch_ = 0.0;
  bool ccw_ = true;
  std::vector<Segment> segments_;
  double length_ = 0.0;
};

// A chain of `links` links closes only on a path `links` pitches long. Moves sprocket `tensioner` along
// the unit direction `direction` (a take-up, as a chain tensioner does) until the path length equals
// links * pitch; returns the sprockets with that centre moved. Throws std::invalid_argument when no
// offset within +-`max_travel` closes the chain.
std::vector<Sprocket> tension_chain(std::vector<Sprocket> sprockets, double pitch, int links, int tensioner,
                                    Vec2 direction, double max_travel = 0.5);

}  // namespace spudsim
