#include "device/sphere_fill.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>

#include "device/potato_shapes.h"

namespace spudsim {

namespace {

// ---- exact distance from a point to a triangle mesh: a bounding-volume hierarchy over the triangles ----

// Squared distance from p to the triangle (a, b, c): the closest-point regions of Ericson, Real-Time
// Collision Detection, 5.1.5.
double point_triangle_distance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.squaredNorm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return (ap - (d1 / (d1 - d3)) * ab).squaredNorm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return (ap - (d2 / (d2 - d6)) * ac).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return (bp - ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)).squaredNorm();
  const double denom = 1.0 / (va + vb + vc);
  return (ap - (vb * denom) * ab - (vc * denom) * ac).squaredNorm();
}

double box_distance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

class DistanceTree {
 public:
  explicit DistanceTree(const TriangleMesh& mesh) : mesh_(mesh), order_(mesh.triangles.size()) {
    std::iota(order_.begin(), order_.end(), 0);
    centroids_.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) centroids_.push_back((vertex(t[0]) + vertex(t[1]) + vertex(t[2])) / 3.0);
    nodes_.reserve(2 * mesh.triangles.size() / kLeafSize + 2);
    build(0, int(order_.size()));
  }

  // Squared distance to the nearest triangle, if it is below `bound2`; otherwise `bound2`.
  double nearest2(const Vec3& p, double bound2) const {
    double best = bound2;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[std::size_t(stack[--top])];
      if (box_distance2(p, n.lo, n.hi) >= best) continue;
      if (n.left < 0) {
        for (int k = n.first; k < n.first + n.count; ++k) {
          const auto& t = mesh_.triangles[std::size_t(order_[std::size_t(k)])];
          best = std::min(best, point_triangle_distance2(p, vertex(t[0]), vertex(t[1]), vertex(t[2])));
        }
        continue;
      }
      // Nearer child last, so it is taken first.
      const Node &l = nodes_[std::size_t(n.left)], &r = nodes_[std::size_t(n.right)];
      const bool left_nearer = box_distance2(p, l.lo, l.hi) < box_distance2(p, r.lo, r.hi);
      stack[top++] = left_nearer ? n.right : n.left;
      stack[top++] = left_nearer ? n.left : n.right;
    }
    return best;
  }

  double distance(const Vec3& p) const { return std::sqrt(nearest2(p, 1e300)); }

 private:
  static constexpr int kLeafSize = 4;
  struct Node {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    int left = -1, right = -1;  // children; -1 for a leaf
    int first = 0, count = 0;   // a leaf's range in order_
  };

  const Vec3& vertex(int i) const { return mesh_.vertices[std::size_t(i)]; }

  int build(int first, int last) {  // median split along the longest axis of the centroids
    const int index = int(nodes_.size());
    nodes_.push_back(Node{});
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300), clo = lo, chi = hi;
    for (int k = first; k < last; ++k) {
      const auto& t = mesh_.triangles[std::size_t(order_[std::size_t(k)])];
      for (int v = 0; v < 3; ++v) {
        lo = lo.cwiseMin(vertex(t[v]));
        hi = hi.cwiseMax(vertex(t[v]));
      }
      clo = clo.cwiseMin(centroids_[std::size_t(order_[std::size_t(k)])]);
      chi = chi.cwiseMax(centroids_[std::size_t(order_[std::size_t(k)])]);
    }
    nodes_[std::size_t(index)].lo = lo;
    nodes_[std::size_t(index)].hi = hi;
    if (last - first <= kLeafSize) {
      nodes_[std::size_t(index)].first = first;
      nodes_[std::size_t(index)].count = last - first;
      return index;
    }
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const int mid = (first + last) / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + last, [&](int a, int b) {
      const double ca = centroids_[std::size_t(a)][axis], cb = centroids_[std::size_t(b)][axis];
      return ca < cb || (ca == cb && a < b);  // total order: deterministic
    });
    const int left = build(first, mid);
    const int right = build(mid, last);
    nodes_[std::size_t(index)].left = left;
    nodes_[std::size_t(index)].right = right;
    return index;
  }

  const TriangleMesh& mesh_;
  std::vector<int> order_;
  std::vector<Vec3> centroids_;
  std::vector<Node> nodes_;
};

// ---- the voxel grid ----

struct Grid {
  int nx = 0, ny = 0, nz = 0;
  Vec3 start = Vec3::Zero();  // m, centre of voxel (0, 0, 0)
  double h = 0.0;             // m
  std::int64_t index(int i, int j, int k) const { return (std::int64_t(k) * ny + j) * nx + i; }
  std::int64_t row(int j, int k) const { return std::int64_t(k) * ny + j; }
  Vec3 centre(int i, int j, int k) const { return start + h * Vec3(i, j, k); }
  void coords(std::int64_t v, int& i, int& j, int& k) const {
    i = int(v % nx);
    j = int((v / nx) % ny);
    k = int(v / (std::int64_t(nx) * ny));
  }
};

// The x-ranges [i0, i1] of each row (j, k) whose voxel centres lie within `radius_cells` (radius / h) of
// voxel (ci, cj, ck): visit(j, k, i0, i1). Both the gain and the covering use this, so they agree exactly.
template <class Visit>
void for_each_row_in_ball(const Grid& g, int ci, int cj, int ck, double radius_cells, Visit&& visit) {
  const double r2 = radius_cells * radius_cells;
  const int rk = int(std::floor(radius_cells));
  for (int dk = -rk; dk <= rk; ++dk) {
    const int k = ck + dk;
    if (k < 0 || k >= g.nz) continue;
    const double remk = r2 - double(dk) * dk;
    if (remk < 0.0) continue;
    const int rj = int(std::floor(std::sqrt(remk)));
    for (int dj = -rj; dj <= rj; ++dj) {
      const int j = cj + dj;
      if (j < 0 || j >= g.ny) continue;
      const double rem = remk - double(dj) * dj;
      if (rem < 0.0) continue;
      const int ri = int(std::floor(std::sqrt(rem)));
      const int i0 = std::max(0, ci - ri), i1 = std::min(g.nx - 1, ci + ri);
      if (i0 <= i1) visit(j, k, i0, i1);
    }
  }
}

// Squared Euclidean distance transform (in cells^2) to the voxels where `source` is set, exact on the
// lattice: one pass per axis of the lower-envelope-of-parabolas algorithm (Felzenszwalb & Huttenlocher,
// "Distance transforms of sampled functions", 2012).
std::vector<double> squared_distance_transform(const Grid& g, const std::vector<unsigned char>& source) {
  constexpr double kFar = 1e30;
  std::vector<double> d(source.size());
  for (std::size_t v = 0; v < source.size(); ++v) d[v] = source[v] ? 0.0 : kFar;
  std::vector<double> f, out, z;
  std::vector<int> hull;
  auto pass = [&](int n, std::int64_t first, std::int64_t stride) {
    f.resize(std::size_t(n));
    out.resize(std::size_t(n));
    hull.resize(std::size_t(n));
    z.resize(std::size_t(n) + 1);
    for (int q = 0; q < n; ++q) f[std::size_t(q)] = d[std::size_t(first + q * stride)];
    int top = -1;
    for (int q = 0; q < n; ++q) {
      if (f[std::size_t(q)] >= kFar) continue;
      while (top >= 0) {  // intersection of parabola q with the hull's last
        const int p = hull[std::size_t(top)];
        const double s = ((f[std::size_t(q)] + double(q) * q) - (f[std::size_t(p)] + double(p) * p)) / (2.0 * (q - p));
        if (s <= z[std::size_t(top)])
          --top;
        else {
          hull[std::size_t(++top)] = q;
          z[std::size_t(top)] = s;
          break;
        }
      }
      if (top < 0) {
        hull[0] = q;
        z[0] = -kFar;
        top = 0;
      }
    }
    if (top < 0) return;  // no source on this line: leave it far
    z[std::size_t(top) + 1] = kFar;
    int h = 0;
    for (int q = 0; q < n; ++q) {
      while (z[std::size_t(h) + 1] < q) ++h;
      const int p = hull[std::size_t(h)];
      out[std::size_t(q)] = double(q - p) * (q - p) + f[std::size_t(p)];
    }
    for (int q = 0; q < n; ++q) d[std::size_t(first + q * stride)] = out[std::size_t(q)];
  };
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) pass(g.nx, g.index(0, j, k), 1);
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) pass(g.ny, g.index(i, 0, k), g.nx);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) pass(g.nz, g.index(i, j, 0), std::int64_t(g.nx) * g.ny);
  return d;
}

// A voxel is not a candidate centre when a neighbour's sphere nearly contains its own:
// r_neighbour >= r_self + kDominance x (distance between them). With kDominance = 1 that is exact
// containment; 0.9 also drops the voxels off the medial axis, whose distance grows by nearly the grid step
// toward it, and whose sphere is at most a sliver (0.1 x 1.7 cells thick) short of the neighbour's.
constexpr double kDominance = 0.9;

// The checks of fill_with_spheres' arguments; the mesh's own mass properties when they pass.
MeshMassProperties checked_mesh(const TriangleMesh& mesh, int sphere_count, const SphereFillOptions& options) {
  if (sphere_count < 1)
    throw std::invalid_argument("fill_with_spheres: sphere count must be >= 1, got " + std::to_string(sphere_count));
  if (!(options.radius_scale > 0.0) || !std::isfinite(options.radius_scale))
    throw std::invalid_argument("fill_with_spheres: radius_scale must be finite and > 0, got " +
                                std::to_string(options.radius_scale));
  if (!(options.cell >= 0.0) || !std::isfinite(options.cell))
    throw std::invalid_argument("fill_with_spheres: cell must be finite and >= 0 (0: automatic), got " +
                                std::to_string(options.cell));
  if (options.max_mass_grid < 8)
    throw std::invalid_argument("fill_with_spheres: max_mass_grid must be >= 8, got " +
                                std::to_string(options.max_mass_grid));
  const std::string defect = manifold_defect(mesh);
  if (!defect.empty()) throw std::invalid_argument("fill_with_spheres: mesh is not a closed manifold: " + defect);
  const MeshMassProperties mesh_mp = mesh_mass_properties(mesh);
  if (!(mesh_mp.volume > 0.0))
    throw std::invalid_argument("fill_with_spheres: mesh encloses volume " + std::to_string(mesh_mp.volume) +
                                " m^3: it is inward-wound or flat (expected outward winding, volume > 0)");
  return mesh_mp;
}

// The grid over the mesh's box with one voxel to spare on every side, so its outer layer is outside.
Grid grid_around(const TriangleMesh& mesh, double cell) {
  Vec3 lo = mesh.vertices.front(), hi = mesh.vertices.front();
  for (const Vec3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec3 extent = hi - lo;
  Grid g;
  g.h = cell > 0.0 ? cell : extent.minCoeff() / 40.0;
  const double cells =
      std::ceil(extent.x() / g.h + 2.0) * std::ceil(extent.y() / g.h + 2.0) * std::ceil(extent.z() / g.h + 2.0);
  // 2e6 voxels: 15 times a shipped potato's (1.5 mm cells, about 1.3e5), a few seconds of greedy cover.
  // The fuzzer found 2e7 too many: a potato mesh scaled by 4.5 at 1.5 mm took over a minute to load.
  if (!(cells <= 2e6))
    throw std::invalid_argument("fill_with_spheres: cell " + std::to_string(g.h) + " m gives " + std::to_string(cells) +
                                " voxels, more than 2e6: use a larger cell (or check the mesh's unit and scale)");
  g.nx = int(std::ceil(extent.x() / g.h)) + 2;
  g.ny = int(std::ceil(extent.y() / g.h)) + 2;
  g.nz = int(std::ceil(extent.z() / g.h)) + 2;
  g.start = 0.5 * (lo + hi) - 0.5 * g.h * Vec3(g.nx, g.ny, g.nz) + Vec3::Constant(0.5 * g.h);
  return g;
}

// Which voxels are inside the mesh: `open` (interior and not yet covered) and `outside`, a column along x
// at a time by the winding number of the crossings beyond each centre. Returns the interior count.
int mark_interior(const TriangleMesh& mesh, const Grid& g, std::vector<unsigned char>& open,
                  std::vector<unsigned char>& outside) {
  int interior = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const Vec3 c0 = g.centre(0, j, k);
      std::vector<LineCrossing> crossings = crossings_along_x(mesh, c0.y(), c0.z());
      std::sort(crossings.begin(), crossings.end(), [](const LineCrossing& a, const LineCrossing& b) {
        return a.x > b.x || (a.x == b.x && a.sign < b.sign);
      });
      std::size_t next = 0;
      int winding = 0;
      for (int i = g.nx - 1; i >= 0; --i) {
        const double x = g.centre(i, j, k).x();
        while (next < crossings.size() && crossings[next].x > x) winding += crossings[next++].sign;
        if (winding == 0) continue;
        open[std::size_t(g.index(i, j, k))] = 1;
        outside[std::size_t(g.index(i, j, k))] = 0;
        ++interior;
      }
    }
  return interior;
}

// Interior voxels not dominated by a neighbour (kDominance), judged on the distance transform `edt2`
// (cells^2, to the nearest outside voxel centre: an upper bound of the distance to the surface, within
// about a cell of it).
std::vector<std::int64_t> undominated_voxels(const Grid& g, const std::vector<unsigned char>& open,
                                             const std::vector<unsigned char>& outside,
                                             const std::vector<double>& edt2) {
  std::vector<std::int64_t> candidates;
  for (int k = 1; k < g.nz - 1; ++k)
    for (int j = 1; j < g.ny - 1; ++j)
      for (int i = 1; i < g.nx - 1; ++i) {
        const std::int64_t v = g.index(i, j, k);
        if (!open[std::size_t(v)]) continue;
        const double dp = std::sqrt(edt2[std::size_t(v)]);
        bool dominated = false;
        for (int dk = -1; dk <= 1 && !dominated; ++dk)
          for (int dj = -1; dj <= 1 && !dominated; ++dj)
            for (int di = -1; di <= 1 && !dominated; ++di) {
              if ((di | dj | dk) == 0) continue;
              const std::int64_t q = g.index(i + di, j + dj, k + dk);
              dominated =
                  !outside[std::size_t(q)] &&
                  std::sqrt(edt2[std::size_t(q)]) >= dp + kDominance * std::sqrt(double(di * di + dj * dj + dk * dk));
            }
        if (!dominated) candidates.push_back(v);
      }
  return candidates;
}

// Each candidate's radius: radius_scale x its exact distance to the surface (the tree, bounded by the
// transform's value).
std::vector<double> exact_radii(const Grid& g, const std::vector<std::int64_t>& candidates,
                                const std::vector<double>& edt2, const DistanceTree& tree, double radius_scale) {
  std::vector<double> radius(candidates.size());  // m
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    int i, j, k;
    g.coords(candidates[c], i, j, k);
    const double bound = g.h * std::sqrt(edt2[std::size_t(candidates[c])]) * (1.0 + 1e-9) + 1e-12;
    double d2 = tree.nearest2(g.centre(i, j, k), bound * bound);
    if (!(d2 < bound * bound)) d2 = tree.nearest2(g.centre(i, j, k), 1e300);  // the bound was not an upper one
    radius[c] = radius_scale * std::sqrt(d2);
  }
  return radius;
}

// The dominance test again among the candidates, on their exact radii (the transform's distances come in
// steps, which lets many voxels off the medial axis through the first test). Keeps the survivors.
void drop_dominated_candidates(const Grid& g, std::vector<std::int64_t>& candidates, std::vector<double>& radius) {
  const std::int64_t voxel_count = std::int64_t(g.nx) * g.ny * g.nz;
  std::vector<int> candidate_at(std::size_t(voxel_count), -1);
  for (std::size_t c = 0; c < candidates.size(); ++c) candidate_at[std::size_t(candidates[c])] = int(c);
  std::vector<std::int64_t> kept_voxels;
  std::vector<double> kept_radii;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    int i, j, k;
    g.coords(candidates[c], i, j, k);
    bool dominated = false;
    for (int dk = -1; dk <= 1 && !dominated; ++dk)
      for (int dj = -1; dj <= 1 && !dominated; ++dj)
        for (int di = -1; di <= 1 && !dominated; ++di) {
          if ((di | dj | dk) == 0) continue;
          const int q = candidate_at[std::size_t(g.index(i + di, j + dj, k + dk))];
          dominated = q >= 0 && radius[std::size_t(q)] >=
                                    radius[c] + kDominance * g.h * std::sqrt(double(di * di + dj * dj + dk * dk));
        }
    if (dominated) continue;
    kept_voxels.push_back(candidates[c]);
    kept_radii.push_back(radius[c]);
  }
  candidates.swap(kept_voxels);
  radius.swap(kept_radii);
}

// Greedy maximum coverage of the `open` voxels by up to sphere_count candidate spheres, lazily: a
// candidate's gain (open voxels in its sphere) only falls as spheres are chosen, so a stale gain is an
// upper bound; the top of the queue is re-evaluated until its gain is current. Ties: the lower voxel
// index. Clears the covered voxels of `open`; adds the voxels covered to `covered`.
std::vector<Sphere> greedy_cover(const Grid& g, std::vector<unsigned char>& open,
                                 const std::vector<std::int64_t>& candidates, const std::vector<double>& radius,
                                 int sphere_count, std::int64_t& covered) {
  // Open voxels per row as prefix counts (row (j, k): open_before[row * (nx + 1) + i] = open voxels of the
  // row before i), so a sphere's gain is a sum over its rows.
  std::vector<int> open_before(std::size_t(g.ny) * std::size_t(g.nz) * std::size_t(g.nx + 1), 0);
  auto recount_row = [&](int j, int k) {
    int* p = &open_before[std::size_t(g.row(j, k)) * std::size_t(g.nx + 1)];
    const unsigned char* o = &open[std::size_t(g.index(0, j, k))];
    for (int i = 0; i < g.nx; ++i) p[i + 1] = p[i] + o[i];
  };
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) recount_row(j, k);
  auto gain_of = [&](std::size_t c) {
    int ci, cj, ck;
    g.coords(candidates[c], ci, cj, ck);
    std::int64_t n = 0;
    for_each_row_in_ball(g, ci, cj, ck, radius[c] / g.h, [&](int j, int k, int i0, int i1) {
      const int* p = &open_before[std::size_t(g.row(j, k)) * std::size_t(g.nx + 1)];
      n += p[i1 + 1] - p[i0];
    });
    return n;
  };

  struct Entry {
    std::int64_t gain;
    std::int64_t voxel;
    std::size_t candidate;
    int stamp;  // spheres chosen when `gain` was evaluated
    bool operator<(const Entry& o) const { return gain < o.gain || (gain == o.gain && voxel > o.voxel); }
  };
  std::priority_queue<Entry> queue;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const std::int64_t gain = gain_of(c);
    if (gain > 0) queue.push({gain, candidates[c], c, 0});
  }
  std::vector<Sphere> spheres;
  while (int(spheres.size()) < sphere_count && !queue.empty()) {
    Entry top = queue.top();
    queue.pop();
    if (top.stamp != int(spheres.size())) {
      top.gain = gain_of(top.candidate);
      top.stamp = int(spheres.size());
      if (top.gain > 0) queue.push(top);
      continue;
    }
    int ci, cj, ck;
    g.coords(top.voxel, ci, cj, ck);
    spheres.push_back(Sphere{g.centre(ci, cj, ck), radius[top.candidate]});
    for_each_row_in_ball(g, ci, cj, ck, radius[top.candidate] / g.h, [&](int j, int k, int i0, int i1) {
      std::fill(open.begin() + g.index(i0, j, k), open.begin() + g.index(i1, j, k) + 1, 0);
      recount_row(j, k);
    });
    covered += top.gain;
  }
  return spheres;
}

// The fill's volume and inertia against the mesh's. Union integration: cells_per_min_radius as asked,
// lowered (not below 4) so that its grid has at most options.max_mass_grid cells along the fill's longest
// side. Needs r.min_radius.
void compare_mass_properties(const std::vector<Sphere>& spheres, const MeshMassProperties& mesh_mp,
                             const SphereFillOptions& options, SphereFillReport& r) {
  r.mesh_volume = mesh_mp.volume;
  r.mesh_principal_inertia = principal_moments(mesh_mp.inertia_per_density);
  Vec3 flo = Vec3::Constant(1e300), fhi = Vec3::Constant(-1e300);
  for (const Sphere& s : spheres) {
    flo = flo.cwiseMin(s.centre - Vec3::Constant(s.radius));
    fhi = fhi.cwiseMax(s.centre + Vec3::Constant(s.radius));
  }
  MassPropertiesOptions mass = options.mass_options;
  const int affordable = int(std::floor(options.max_mass_grid * r.min_radius / (fhi - flo).maxCoeff()));
  mass.cells_per_min_radius = std::max(std::min(mass.cells_per_min_radius, affordable), 4);
  const MassProperties fill_mp = union_mass_properties(spheres, mass);
  r.fill_volume = fill_mp.volume;
  r.volume_error = (r.fill_volume - r.mesh_volume) / r.mesh_volume;
  r.fill_principal_inertia = principal_moments(fill_mp.inertia_per_density);
  r.density_scale = r.mesh_volume / r.fill_volume;
  for (int a = 0; a < 3; ++a) {
    const double m = r.mesh_principal_inertia[a], f = r.fill_principal_inertia[a];
    r.max_inertia_error = std::max(r.max_inertia_error, std::abs(f - m) / m);
    r.max_inertia_error_mass_matched =
        std::max(r.max_inertia_error_mass_matched, std::abs(r.density_scale * f - m) / m);
  }
  r.centroid_offset = (fill_mp.centre_of_mass - mesh_mp.centroid).norm();
}

}  // namespace

// The stages in order: the interior voxels; candidate centres on the medial axis with exact radii; the
// greedy cover; the report.
SphereFill fill_with_spheres(const TriangleMesh& mesh, int sphere_count, const SphereFillOptions& options) {
  const MeshMassProperties mesh_mp = checked_mesh(mesh, sphere_count, options);
  const Grid g = grid_around(mesh, options.cell);
  const std::int64_t voxel_count = std::int64_t(g.nx) * g.ny * g.nz;
  std::vector<unsigned char> open(std::size_t(voxel_count), 0);  // interior and not yet covered
  std::vector<unsigned char> outside(std::size_t(voxel_count), 1);
  const int interior = mark_interior(mesh, g, open, outside);
  if (interior == 0)
    throw std::invalid_argument("fill_with_spheres: no voxel centre of cell " + std::to_string(g.h) +
                                " m lies inside the mesh: use a smaller cell");

  const std::vector<double> edt2 = squared_distance_transform(g, outside);  // cells^2
  std::vector<std::int64_t> candidates = undominated_voxels(g, open, outside, edt2);
  const DistanceTree tree(mesh);
  std::vector<double> radius = exact_radii(g, candidates, edt2, tree, options.radius_scale);
  drop_dominated_candidates(g, candidates, radius);

  SphereFill fill;
  std::int64_t covered = 0;
  fill.spheres = greedy_cover(g, open, candidates, radius, sphere_count, covered);

  SphereFillReport& r = fill.report;
  r.cell = g.h;
  r.interior_voxels = interior;
  r.candidates = int(candidates.size());
  r.covered_fraction = double(covered) / interior;
  r.min_radius = 1e300;
  for (const Sphere& s : fill.spheres) {
    r.min_radius = std::min(r.min_radius, s.radius);
    r.max_protrusion = std::max(r.max_protrusion, s.radius - tree.distance(s.centre));  // centres are inside
  }
  compare_mass_properties(fill.spheres, mesh_mp, options, r);
  return fill;
}

}  // namespace spudsim
