#include "core/packing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/part_clearance.h"

namespace spudsim {

namespace {

// Uniform double in [-1, 1).
double uniform_pm1(std::mt19937_64& rng) { return 2.0 * uniform01(rng) - 1.0; }

// Bounding spheres in a uniform cell grid (cell edge >= the largest sum of two radii, so only the 3^3
// cells around a candidate can hold a sphere it overlaps). Cells are singly linked lists of entries.
class SphereGrid {
 public:
  SphereGrid(const Vec3& lo, const Vec3& hi, double cell) : origin_(lo), cell_(cell) {
    const Vec3 extent = (hi - lo).cwiseMax(0.0);
    // Keep the grid small even for a huge region: coarser cells only cost more distance tests.
    constexpr double kMaxCells = 1 << 22;
    for (;;) {
      for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, int(std::ceil(extent[a] / cell_)));
      if (double(dims_[0]) * dims_[1] * dims_[2] <= kMaxCells) break;
      cell_ *= 2.0;
    }
    head_.assign(std::size_t(dims_[0]) * dims_[1] * dims_[2], -1);
  }

  void insert(const Vec3& centre, double radius) {
    const int cell = index(clamped_coords(centre));
    entries_.push_back(Entry{centre, radius, head_[cell]});
    head_[cell] = int(entries_.size()) - 1;
  }

  // True when a sphere (centre, radius) overlaps (distance < sum of radii) a stored one whose radius is
  // at most max_other.
  bool overlaps(const Vec3& centre, double radius, double max_other) const {
    const double reach = radius + max_other;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::clamp(int(std::floor((centre[a] - reach - origin_[a]) / cell_)), 0, dims_[a] - 1);
      hi[a] = std::clamp(int(std::floor((centre[a] + reach - origin_[a]) / cell_)), 0, dims_[a] - 1);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          for (int e = head_[index({i, j, k})]; e >= 0; e = entries_[e].next) {
            const double touch = radius + entries_[e].radius;
            if ((entries_[e].centre - centre).squaredNorm() < touch * touch) return true;
          }
    return false;
  }

 private:
  struct Entry {
    Vec3 centre;
    double radius;
    int next;
  };
  std::array<int, 3> clamped_coords(const Vec3& p) const {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(std::floor((p[a] - origin_[a]) / cell_)), 0, dims_[a] - 1);
    return c;
  }
  int index(const std::array<int, 3>& c) const { return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0]; }

  Vec3 origin_;
  double cell_;
  int dims_[3] = {1, 1, 1};
  std::vector<int> head_;
  std::vector<Entry> entries_;
};

}  // namespace

// Marsaglia (1972) for a uniform point on S^3, i.e. a uniform rotation, with the same distribution as
// Shoemake's method but no sin/cos: only +, *, / and sqrt (all correctly rounded in IEEE 754), so the
// quaternion is bit-identical on every platform, which libm's trigonometric functions do not promise.
Quat uniform_random_rotation(std::mt19937_64& rng) {
  double x1, x2, s1, x3, x4, s2;
  do {
    x1 = uniform_pm1(rng);
    x2 = uniform_pm1(rng);
    s1 = x1 * x1 + x2 * x2;
  } while (s1 >= 1.0);
  do {
    x3 = uniform_pm1(rng);
    x4 = uniform_pm1(rng);
    s2 = x3 * x3 + x4 * x4;
  } while (s2 >= 1.0 || s2 == 0.0);
  const double f = std::sqrt((1.0 - s1) / s2);
  return Quat(/*w=*/x1, /*x=*/x2, /*y=*/x3 * f, /*z=*/x4 * f).normalized();
}

namespace {

// The templates a candidate can take (the mix's, or the one template), checked against the model; with a
// mix, `cumulative` gets the running sums of its weights.
std::vector<int> template_choices(const std::vector<ClumpTemplate>& templates, const PackingRequest& request,
                                  std::vector<double>& cumulative) {
  const bool mixed = !request.mix_templates.empty();
  const std::vector<int> choices = mixed ? request.mix_templates : std::vector<int>{request.template_id};
  for (const int id : choices)
    if (id < 0 || std::size_t(id) >= templates.size())
      throw std::out_of_range("random_packing: no template " + std::to_string(id));
  if (mixed) {
    if (request.mix_weights.size() != choices.size())
      throw std::invalid_argument("random_packing: " + std::to_string(request.mix_weights.size()) + " weights for " +
                                  std::to_string(choices.size()) + " mix templates");
    double sum = 0.0;
    for (const double w : request.mix_weights) {
      if (!(w > 0.0) || !std::isfinite(w))
        throw std::invalid_argument("random_packing: mix weights must be > 0 and finite");
      cumulative.push_back(sum += w);
    }
    if (!std::isfinite(sum)) throw std::invalid_argument("random_packing: mix weights sum to infinity");
  }
  return choices;
}

// Whether a clump at x with bounding radius r can reach the request's region.
bool reaches_region(const PackingRequest& request, const Vec3& x, double r) {
  return ((x - request.region_lo).array() > -r).all() && ((x - request.region_hi).array() < r).all();
}

// The largest radius the grid will hold: of the candidates' templates, and of the existing clumps
// (bounding spheres), or with by_spheres of the spheres of those that reach the region.
double largest_grid_radius(const World& world, const PackingRequest& request, const std::vector<int>& choices) {
  const std::vector<ClumpTemplate>& templates = world.model().templates;
  const ParticleState& p = world.particles();
  const bool by_spheres = request.overlap_by_spheres;
  double max_entry = 0.0;
  for (const int id : choices) {
    const ClumpTemplate& t = templates[std::size_t(id)];
    if (!by_spheres)
      max_entry = std::max(max_entry, t.bounding_radius);
    else
      for (const Sphere& s : t.spheres) max_entry = std::max(max_entry, s.radius);
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ClumpTemplate& t = templates[p.template_id[i]];
    if (!by_spheres)
      max_entry = std::max(max_entry, t.bounding_radius);
    else if (reaches_region(request, p.position[i], t.bounding_radius))
      for (const Sphere& s : t.spheres) max_entry = std::max(max_entry, s.radius);
  }
  return max_entry;
}

// The grid of what candidates must keep clear of: the bounding spheres, or (by_spheres) the clumps' own
// spheres, of the existing clumps that can reach the region.
SphereGrid occupied_grid(const World& world, const PackingRequest& request, double max_entry) {
  const std::vector<ClumpTemplate>& templates = world.model().templates;
  const ParticleState& p = world.particles();
  const bool by_spheres = request.overlap_by_spheres;
  const Vec3 margin = Vec3::Constant(by_spheres ? 2.0 * max_entry : max_entry);
  SphereGrid grid(request.region_lo - margin, request.region_hi + margin, 2.0 * max_entry);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ClumpTemplate& t = templates[p.template_id[i]];
    if (!reaches_region(request, p.position[i], t.bounding_radius)) continue;
    if (!by_spheres) {
      grid.insert(p.position[i], t.bounding_radius);
    } else {
      // From the pose, not World::spheres(), whose centres are those of the start of the last step.
      const Mat3 R = p.orientation[i].toRotationMatrix();
      for (const Sphere& s : t.spheres) grid.insert(p.position[i] + R * s.centre, s.radius);
    }
  }
  return grid;
}

}  // namespace

// The stages: the templates a candidate can take; the grid of what is there (existing clumps reaching
// the region, then each accepted one) and the parts' triangles; then candidates at uniform random centres
// (and orientations) until `count` are placed or `max_attempts` are spent.
std::vector<ClumpInit> random_packing(const World& world, const PackingRequest& request, std::mt19937_64& rng) {
  const std::vector<ClumpTemplate>& templates = world.model().templates;
  const bool mixed = !request.mix_templates.empty();
  std::vector<double> cumulative;  // of the mix weights
  const std::vector<int> choices = template_choices(templates, request, cumulative);
  std::vector<ClumpInit> out;
  if (request.count <= 0) return out;

  // Centres that keep the whole bounding sphere of a `radius` inside the region; false if there are none.
  const auto centre_range = [&](double radius, Vec3& lo, Vec3& hi) {
    lo = request.region_lo + Vec3::Constant(radius);
    hi = request.region_hi - Vec3::Constant(radius);
    return !((hi - lo).minCoeff() < 0.0 || !lo.allFinite() || !hi.allFinite());
  };
  if (!mixed) {
    Vec3 lo, hi;
    if (!centre_range(templates[std::size_t(request.template_id)].bounding_radius, lo, hi)) return out;
  }
  const bool by_spheres = request.overlap_by_spheres;
  const double max_entry = largest_grid_radius(world, request, choices);
  SphereGrid grid = occupied_grid(world, request, max_entry);

  // Candidates' spheres all lie inside the region, so only triangles reaching into it matter.
  std::optional<PartClearance> walls;
  if (request.clear_of_parts) walls.emplace(world, request.region_lo, request.region_hi, 2.0 * max_entry);
  // The floors under the region: every part triangle in its column, down to the lowest part.
  std::optional<PartClearance> floors;
  if (request.over_parts) {
    double lowest = request.region_lo.z();
    for (std::size_t p = 0; p < world.model().parts.size(); ++p)
      for (const Vec3& x : world.model().parts[p].mesh.vertices)
        lowest = std::min(lowest, world.parts()[p].pose.to_world(x).z());
    const Vec3 lo(request.region_lo.x(), request.region_lo.y(), lowest - 1e-3);
    floors.emplace(world, lo, request.region_hi, 2.0 * max_entry);
  }

  // The template of the clump being placed (a mix: drawn before its first candidate, -1 until then).
  int current = mixed ? -1 : request.template_id;
  const auto draw_template = [&]() {
    const double u = uniform01(rng) * cumulative.back();
    std::size_t k = 0;
    while (k + 1 < cumulative.size() && !(u < cumulative[k])) ++k;
    return choices[k];
  };
  std::vector<Vec3> centres;
  out.reserve(std::size_t(request.count));
  for (int attempt = 0; attempt < request.max_attempts && int(out.size()) < request.count; ++attempt) {
    if (current < 0) current = draw_template();
    const ClumpTemplate& shape = templates[std::size_t(current)];
    const double radius = shape.bounding_radius;
    Vec3 centre_lo, centre_hi;
    if (!centre_range(radius, centre_lo, centre_hi)) {  // only a mix gets here: draw another template
      current = -1;
      continue;
    }
    const Vec3 span = centre_hi - centre_lo;
    Vec3 c;
    for (int a = 0; a < 3; ++a) c[a] = std::min(centre_lo[a] + uniform01(rng) * span[a], centre_hi[a]);
    if (floors && !floors->over_a_triangle(c)) continue;
    Quat q = Quat::Identity();
    if (by_spheres) {
      if (request.random_orientation) q = uniform_random_rotation(rng);
      const Mat3 R = q.toRotationMatrix();
      centres.resize(shape.spheres.size());
      bool free = true;
      for (std::size_t k = 0; k < shape.spheres.size() && free; ++k) {
        centres[k] = c + R * shape.spheres[k].centre;
        free = !grid.overlaps(centres[k], shape.spheres[k].radius, max_entry) &&
               !(walls && walls->overlaps(centres[k], shape.spheres[k].radius));
      }
      if (!free) continue;
      for (std::size_t k = 0; k < shape.spheres.size(); ++k) grid.insert(centres[k], shape.spheres[k].radius);
    } else {
      if (grid.overlaps(c, radius, max_entry) || (walls && walls->overlaps(c, radius))) continue;
      grid.insert(c, radius);
      // Bounding spheres do not depend on the orientation: draw it for accepted candidates only.
      if (request.random_orientation) q = uniform_random_rotation(rng);
    }
    ClumpInit init;
    init.template_id = current;
    init.pose.position = c;
    init.pose.orientation = q;
    init.velocity = request.velocity;
    out.push_back(init);
    if (mixed) current = -1;  // the next clump draws its template
  }
  return out;
}

}  // namespace spudsim
