#include "device/chain_path.h"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace spudsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec2 right_of(const Vec2& v) { return Vec2(v.y(), -v.x()); }
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Outward unit normal of the outer common tangent leaving circle (ci, ri) for circle (cj, rj); sigma
// = +1 when the loop runs counter-clockwise (outward is then to the right of travel).
Vec2 span_normal(const Vec2& ci, double ri, const Vec2& cj, double rj, double sigma) {
  const Vec2 d = cj - ci;
  const double distance = d.norm();
  const Vec2 e = d / distance;
  // n . (cj - ci) = ri - rj makes the line tangent to both circles on the outside.
  const double alpha = std::asin((ri - rj) / distance);
  return std::cos(alpha) * sigma * right_of(e) + std::sin(alpha) * e;
}

}  // namespace

ChainPath::ChainPath(std::vector<Sprocket> sprockets, double pitch) : sprockets_(std::move(sprockets)), pitch_(pitch) {
  const int n = int(sprockets_.size());
  if (n < 2) throw std::invalid_argument("chain: needs at least two sprockets, got " + std::to_string(n));
  if (!(pitch > 0.0)) throw std::invalid_argument("chain: pitch must be > 0 m");
  for (const Sprocket& s : sprockets_)
    if (s.teeth < 3) throw std::invalid_argument("chain: sprocket '" + s.name + "' needs at least 3 teeth");
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((sprockets_[i].centre - sprockets_[j].centre).norm() <= pitch_radius(i) + pitch_radius(j))
        throw std::invalid_argument("chain: the pitch circles of sprockets '" + sprockets_[i].name + "' and '" +
                                    sprockets_[j].name + "' overlap");
  // Orientation from the signed area of the centres; every turn must then have the same sign (convex).
  double area = 0.0;
  for (int i = 0; i < n; ++i) area += cross(sprockets_[i].centre, sprockets_[(i + 1) % n].centre);
  ccw_ = area >= 0.0;
  if (n >= 3) {
    for (int i = 0; i < n; ++i) {
      const Vec2 e0 = sprockets_[(i + 1) % n].centre - sprockets_[i].centre;
      const Vec2 e1 = sprockets_[(i + 2) % n].centre - sprockets_[(i + 1) % n].centre;
      if ((cross(e0, e1) > 0.0) != ccw_)
        throw std::invalid_argument(
            "chain: sprockets must be listed in the order the chain meets them round a "
            "convex loop; the turn at '" +
            sprockets_[(i + 1) % n].name + "' goes the other way");
    }
  }
  const double sigma = ccw_ ? 1.0 : -1.0;

  std::vector<Vec2> normal(n);  // outward normal of the span leaving sprocket i
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    normal[i] = span_normal(sprockets_[i].centre, pitch_radius(i), sprockets_[j].centre, pitch_radius(j), sigma);
  }
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    Segment span;
    span.kind = Segment::kSpan;
    span.a = sprockets_[i].centre + pitch_radius(i) * normal[i];
    span.b = sprockets_[j].centre + pitch_radius(j) * normal[i];
    span.start = s;
    span.length = (span.b - span.a).norm();
    s += span.length;
    segments_.push_back(span);

    Segment wrap;
    wrap.kind = Segment::kWrap;
    wrap.sprocket = j;
    wrap.angle0 = std::atan2(normal[i].y(), normal[i].x());
    const double angle1 = std::atan2(normal[j].y(), normal[j].x());
    const double turn = std::fmod(sigma * (angle1 - wrap.angle0) + 4.0 * kPi, 2.0 * kPi);
    wrap.sweep = sigma * turn;
    wrap.start = s;
    wrap.length = turn / (2.0 * kPi / sprockets_[j].teeth) * pitch_;  // one tooth = one pitch of chain
    s += wrap.length;
    segments_.push_back(wrap);
  }
  length_ = s;
}

double ChainPath::pitch_radius(int sprocket) const {
  return pitch_ / (2.0 * std::sin(kPi / sprockets_.at(sprocket).teeth));
}

int ChainPath::find_segment(double s) const {
  int lo = 0, hi = int(segments_.size()) - 1;
  while (lo < hi) {  // last segment whose start <= s
    const int mid = (lo + hi + 1) / 2;
    if (segments_[mid].start <= s)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

PathPoint ChainPath::at(double s) const {
  s = std::fmod(s, length_);
  if (s < 0.0) s += length_;
  const int index = find_segment(s);
  const Segment& seg = segments_[index];
  const double q = std::min(s - seg.start, seg.length);
  PathPoint p;
  p.segment = index;
  const double sigma = ccw_ ? 1.0 : -1.0;
  if (seg.kind == Segment::kSpan) {
    p.tangent = (seg.b - seg.a) / seg.length;
    p.position = seg.a + q * p.tangent;
    p.outward = sigma * right_of(p.tangent);
  } else {
    const double phi = seg.angle0 + seg.sweep * (q / seg.length);
    const Vec2 radial(std::cos(phi), std::sin(phi));
    p.position = sprockets_[seg.sprocket].centre + pitch_radius(seg.sprocket) * radial;
    p.outward = radial;
    p.tangent = sigma * Vec2(-radial.y(), radial.x());
  }
  return p;
}

Vec2 ChainPath::velocity_per_chain_length(double s) const {
  const PathPoint p = at(s);
  const Segment& seg = segments_[p.segment];
  if (seg.kind == Segment::kSpan) return p.tangent;
  return pitch_radius(seg.sprocket) * (std::abs(seg.sweep) / seg.length) * p.tangent;
}

const ChainPath::Segment& ChainPath::wrap_of(const std::string& sprocket_name) const {
  for (const Segment& seg : segments_)
    if (seg.kind == Segment::kWrap && sprockets_[seg.sprocket].name == sprocket_name) return seg;
  throw std::invalid_argument("chain: no sprocket named '" + sprocket_name + "'");
}
double ChainPath::wrap_start(const std::string& sprocket_name) const { return wrap_of(sprocket_name).start; }
double ChainPath::wrap_length(const std::string& sprocket_name) const { return wrap_of(sprocket_name).length; }

std::vector<Sprocket> tension_chain(std::vector<Sprocket> sprockets, double pitch, int links, int tensioner,
                                    Vec2 direction, double max_travel) {
  if (tensioner < 0 || tensioner >= int(sprockets.size()))
    throw std::invalid_argument("chain: no tensioner sprocket " + std::to_string(tensioner));
  if (!(direction.norm() > 0.0)) throw std::invalid_argument("chain: tensioner direction must be non-zero");
  direction.normalize();
  const double target = links * pitch;
  const Vec2 centre0 = sprockets[tensioner].centre;
  auto excess = [&](double offset) -> std::optional<double> {
    std::vector<Sprocket> moved = sprockets;
    moved[tensioner].centre = centre0 + offset * direction;
    try {
      return ChainPath(moved, pitch).length() - target;
    } catch (const std::invalid_argument&) {
      return std::nullopt;  // this offset makes an impossible loop
    }
  };
  // Scan outward from zero for a sign change, nearest offsets first, then bisect.
  const int steps = 400;
  const double h = max_travel / steps;
  std::optional<double> f0 = excess(0.0);
  if (f0 && *f0 == 0.0) return sprockets;
  for (int k = 1; k <= steps; ++k) {
    for (double sign : {1.0, -1.0}) {
      const double a = sign * (k - 1) * h, b = sign * k * h;
      std::optional<double> fa = excess(a), fb = excess(b);
      if (!fa || !fb || (*fa > 0.0) == (*fb > 0.0)) continue;
      double lo = a, hi = b, flo = *fa;
      for (int it = 0; it < 200 && std::abs(hi - lo) > 1e-13; ++it) {
        const double mid = 0.5 * (lo + hi);
        const std::optional<double> fm = excess(mid);
        if (!fm) break;
        if ((*fm > 0.0) == (flo > 0.0)) {
          lo = mid;
          flo = *fm;
        } else {
          hi = mid;
        }
      }
      sprockets[tensioner].centre = centre0 + 0.5 * (lo + hi) * direction;
      return sprockets;
    }
  }
  throw std::invalid_argument("chain: no position of tensioner sprocket '" + sprockets[tensioner].name + "' within " +
                              std::to_string(max_travel) + " m closes a chain of " + std::to_string(links) +
                              " links of " + std::to_string(pitch) + " m");
}

}  // namespace spudsim
