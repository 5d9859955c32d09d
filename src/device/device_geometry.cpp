#include "device/device_geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace spudsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Radius of the circle through a segment of chord c and depth h.
double segment_radius(double chord, double depth) { return (0.25 * chord * chord + depth * depth) / (2.0 * depth); }

Vec3 in_plane(const Vec2& p, double y) { return Vec3(p.x(), y, p.y()); }

// A surface x(i, j) sampled on an (n + 1) x (m + 1) grid, as 2 n m triangles.
template <typename Surface>
TriangleMesh grid_mesh(int n, int m, Surface surface) {
  TriangleMesh mesh;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) mesh.vertices.push_back(surface(double(i) / n, double(j) / m));
  const auto at = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return mesh;
}

// A strip along the chain from coordinate s0 to s1, a cell every centimetre of chain (at least 8) and two
// across: point(s, path.at(s), v) places it, v in [0, 1] across.
template <typename Point>
TriangleMesh path_strip(const ChainPath& path, double s0, double s1, Point point) {
  const int samples = std::max(8, int(std::ceil((s1 - s0) / 0.01)));
  return grid_mesh(samples, 2, [&](double u, double v) {
    const double s = s0 + (s1 - s0) * u;
    return point(s, path.at(s), v);
  });
}

// The span of `path` that leaves sprocket `from` for sprocket `to`.
const ChainPath::Segment& span_between(const ChainPath& path, int from, int to) {
  const auto& segs = path.segments();
  for (std::size_t k = 0; k + 1 < segs.size(); ++k)
    if (segs[k].kind == ChainPath::Segment::kSpan && segs[k + 1].sprocket == to &&
        segs[(k + segs.size() - 1) % segs.size()].sprocket == from)
      return segs[k];
  throw std::invalid_argument("device: the chain has no span from '" + path.sprockets()[from].name + "' to '" +
                              path.sprockets()[to].name + "'");
}

int sprocket_index(const ChainPath& path, const std::string& name) {
  for (std::size_t i = 0; i < path.sprockets().size(); ++i)
    if (path.sprockets()[i].name == name) return int(i);
  throw std::invalid_argument("device: no sprocket named '" + name + "'");
}

// The spoon guides: for each side, a strip in the plane y = +-(half the large spoon's width + clearance)
// between the chain's path and guide_reach_margin beyond the spoons' reach, sampled along the path.
TriangleMesh spoon_guides_mesh(const ChainPath& path, const SpoonAssemblyDims& spoon, const DeviceLayoutDims& d,
                               const std::string& top_rear) {
  if (!(d.guide_clearance > 0.0 && d.guide_reach_margin >= 0.0 && d.guide_rear_drop >= 0.0 &&
        d.guide_top_run_length >= 0.0 && d.guide_entry_length >= 0.0 && d.guide_entry_flare >= 0.0))
    throw std::invalid_argument(
        "device: the spoon guides need guide_clearance > 0 and non-negative "
        "guide_reach_margin, guide_rear_drop, guide_top_run_length, guide_entry_length and guide_entry_flare");
  const int i = sprocket_index(path, top_rear);
  const double wrap0 = path.wrap_start(top_rear), wrap1 = wrap0 + path.wrap_length(top_rear);
  // Where the rising run passes guide_rear_drop below sprocket I's centre: walk back from the wrap.
  const double target_z = path.sprockets()[i].centre.y() - d.guide_rear_drop;
  double s0 = wrap0;
  while (s0 > wrap0 - 1.0 && path.at(s0).position.y() > target_z) s0 -= 0.001;
  const double s1 = wrap1 + d.guide_top_run_length;
  const double outer = spoon_outward_reach(spoon) + d.guide_reach_margin;
  TriangleMesh mesh;
  // The lead-in: the plates' distance from the chain's plane, wider by the flare at the mouth (s0).
  const auto half_gap = [&](double s) {
    const double into = d.guide_entry_length > 0.0 ? std::clamp((s - s0) / d.guide_entry_length, 0.0, 1.0) : 1.0;
    return 0.5 * spoon.large_spoon_width + d.guide_clearance + d.guide_entry_flare * (1.0 - into);
  };
  for (double sign : {-1.0, 1.0}) {
    append_mesh(mesh, path_strip(path, s0, s1, [&](double s, const PathPoint& p, double v) {
                  return in_plane(p.position + outer * v * p.outward, sign * half_gap(s));
                }));
  }
  return mesh;
}

}  // namespace

TriangleMesh quad_mesh(const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01, int n, int m) {
  return grid_mesh(n, m, [&](double u, double v) {
    return Vec3((1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * p11 + (1 - u) * v * p01);
  });
}

void append_mesh(TriangleMesh& to, const TriangleMesh& from) {
  const int offset = int(to.vertices.size());
  to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
  for (const auto& t : from.triangles) to.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

TriangleMesh spoon_assembly_mesh(const SpoonAssemblyDims& d) {
  if (!(d.small_spoon_diameter > d.small_spoon_hole && d.small_spoon_hole >= 0.0 && d.small_spoon_depth > 0.0 &&
        d.large_spoon_width > 0.0 && d.large_spoon_depth > 0.0 && d.large_spoon_length > 0.0 &&
        d.mount_height >= d.small_spoon_depth && d.end_plate_lip >= 0.0 && std::isfinite(d.small_spoon_offset) &&
        d.rack_cheek_reach >= 0.0 && d.rack_cheek_gap >= 0.0 && d.large_spoon_tilt_deg >= 0.0 &&
        d.large_spoon_tilt_deg <= 40.0 && d.end_plate_flare_deg >= 0.0 && d.end_plate_flare_deg <= 45.0))
    throw std::invalid_argument(
        "spoon assembly: need diameter > hole >= 0, positive depths, width and length, and "
        "mount_height >= small spoon depth (the cup must not reach through the chain), and "
        "non-negative rack_cheek_reach and rack_cheek_gap, large_spoon_tilt_deg in [0, 40] and end_plate_flare_deg in "
        "[0, 45]");
  if (d.resolution < 6) throw std::invalid_argument("spoon assembly: resolution must be >= 6");
  TriangleMesh mesh;
  // Small spoon: a spherical cap with its rim in the plane z = mount_height, opening outward (+z),
  // from the rim down to the hole at its bottom, centred small_spoon_offset ahead of the trough's rims.
  const double rs = segment_radius(d.small_spoon_diameter, d.small_spoon_depth);
  const double centre_z = d.mount_height - d.small_spoon_depth + rs;
  const double theta_rim = std::asin(0.5 * d.small_spoon_diameter / rs);
  const double theta_hole = std::asin(0.5 * d.small_spoon_hole / rs);
  const int around = d.resolution, rings = std::max(3, d.resolution / 4);
  append_mesh(mesh, grid_mesh(around, rings, [&](double u, double v) {
                const double phi = 2.0 * kPi * u, theta = theta_hole + (theta_rim - theta_hole) * v;
                return Vec3(d.small_spoon_offset + rs * std::sin(theta) * std::cos(phi),
                            rs * std::sin(theta) * std::sin(phi), centre_z - rs * std::cos(theta));
              }));
  // Large spoon: a cylindrical trough along z from the small spoon's rim outward, hollow towards +x
  // (the direction of travel), its rim edges in the plane x = 0, small_spoon_offset behind the cup's centre;
  // it, its end plate and the cheeks are then turned forward by large_spoon_tilt_deg about its root.
  const std::size_t large_spoon_first_vertex = mesh.vertices.size();
  const double rl = segment_radius(d.large_spoon_width, d.large_spoon_depth);
  const double axis_x = rl - d.large_spoon_depth;
  const double psi_rim = std::asin(0.5 * d.large_spoon_width / rl);
  const int across = std::max(4, d.resolution / 2), along = std::max(4, d.resolution / 2);
  append_mesh(mesh, grid_mesh(across, along, [&](double u, double v) {
                const double psi = -psi_rim + 2.0 * psi_rim * u;
                return Vec3(axis_x - rl * std::cos(psi), rl * std::sin(psi), d.mount_height + d.large_spoon_length * v);
              }));
  if (d.end_plate_lip > 0.0) {
    // End plate at the outer end: from the trough's curved back forward to x = end_plate_lip, its part
    // ahead of the rims leaning outward by end_plate_flare_deg.
    const double flare = std::tan(d.end_plate_flare_deg * kPi / 180.0);
    append_mesh(mesh, grid_mesh(across, 3, [&](double u, double v) {
                  const double psi = -psi_rim + 2.0 * psi_rim * u;
                  const double back = axis_x - rl * std::cos(psi);
                  const double x = back + (d.end_plate_lip - back) * v;
                  return Vec3(x, rl * std::sin(psi), d.mount_height + d.large_spoon_length + std::max(0.0, x) * flare);
                }));
  }
  if (d.rack_cheek_reach > 0.0) {
    // Scoop rack cheeks: flat plates in y = +-(width / 2 + gap), from the trough's back (x = -depth) to
    // rack_cheek_reach ahead of its rims, and from the cup's bottom (clear of the chain racks just
    // outward of the chain) to the trough's outer end.
    const double x0 = -d.large_spoon_depth, x1 = d.rack_cheek_reach, z1 = d.mount_height + d.large_spoon_length;
    const double z0 = d.mount_height - d.small_spoon_depth;
    const int cells = std::max(2, d.resolution / 4);
    for (double sign : {-1.0, 1.0}) {
      const double y = sign * (0.5 * d.large_spoon_width + d.rack_cheek_gap);
      append_mesh(mesh,
                  quad_mesh(Vec3(x0, y, z0), Vec3(x1, y, z0), Vec3(x1, y, z1), Vec3(x0, y, z1), cells, 2 * cells));
    }
  }
  if (d.large_spoon_tilt_deg > 0.0)
    for (std::size_t k = large_spoon_first_vertex; k < mesh.vertices.size(); ++k)
      mesh.vertices[k] = turned_with_large_spoon(d, mesh.vertices[k]);
  return mesh;
}

Vec3 turned_with_large_spoon(const SpoonAssemblyDims& d, const Vec3& v) {
  const double a = d.large_spoon_tilt_deg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  const double dx = v.x(), dz = v.z() - d.mount_height;
  return Vec3(c * dx + s * dz, v.y(), d.mount_height - s * dx + c * dz);
}

double spoon_outward_reach(const SpoonAssemblyDims& dims) {
  const double flared_lip = dims.end_plate_lip * std::tan(dims.end_plate_flare_deg * kPi / 180.0);
  return dims.mount_height + dims.large_spoon_length + flared_lip;
}

namespace {

// The hopper's two side plates (DeviceLayoutDims::hopper_side_slope_deg): each a ruled surface over the
// floor's profile (the guard's arc from a1 back to a0 round sprocket III, then the floor up to the rear
// wall), from the lane's edge at the profile up to the side wall, rising at the slope; closed at the
// guard's front end, so nothing creeps in under a plate. The rear wall closes the other end.
void append_hopper_sides(TriangleMesh& box, const DeviceLayoutDims& d, const Vec2& c3, double guard_radius, double a0,
                         double a1, const Vec2& rear_floor) {
  const double half = 0.5 * d.box_width, lane = 0.5 * d.hopper_lane_width;
  if (!(d.hopper_side_slope_deg < 75.0 && lane > 0.0 && lane < half))
    throw std::invalid_argument(
        "device: the hopper needs hopper_side_slope_deg in [0, 75) and 0 < hopper_lane_width < box_width");
  const double rise = (half - lane) * std::tan(d.hopper_side_slope_deg * kPi / 180.0);
  const Vec2 g = c3 + guard_radius * Vec2(std::cos(a0), std::sin(a0));
  const Vec2 e = c3 + guard_radius * Vec2(std::cos(a1), std::sin(a1));
  const int n = d.cells;
  for (double sign : {-1.0, 1.0}) {
    const auto plate = [&](const Vec2& p, double v) {
      return Vec3(p.x(), sign * (lane + (half - lane) * v), p.y() + rise * v);
    };
    append_mesh(box, grid_mesh(3 * n, n, [&](double u, double v) {
                  const double a = a0 + (a1 - a0) * u;
                  return plate(c3 + guard_radius * Vec2(std::cos(a), std::sin(a)), v);
                }));
    append_mesh(box, quad_mesh(plate(rear_floor, 0.0), plate(g, 0.0), plate(g, 1.0), plate(rear_floor, 1.0), n, n));
    // The front end: a triangle under the plate's end, from the guard's edge up to the plate.
    TriangleMesh end;
    end.vertices = {plate(e, 0.0), plate(e, 1.0), Vec3(e.x(), sign * half, e.y())};
    end.triangles = {{0, 1, 2}};
    append_mesh(box, end);
  }
}

// The top run's chain rack: rack_offset outward of the chain from the end of wrap I along the top run,
// then round sprocket II on a circle rack_offset outside its pitch circle (its links are chords inside
// that circle, so the spoons' roots clear it as they do the straight racks) to where the falling run's
// rack begins.
void append_top_rack(TriangleMesh& rack, const ChainPath& path, const DeviceLayoutDims& d, int i, int ii) {
  const ChainPath::Segment& top = span_between(path, i, ii);
  const std::string& front = path.sprockets()[ii].name;
  const double s0 = top.start, s_wrap = path.wrap_start(front), s1 = s_wrap + path.wrap_length(front);
  const Vec2 c2 = path.sprockets()[ii].centre;
  const double r2 = path.pitch_radius(ii) + d.rack_offset;
  const double w = 0.5 * d.top_rack_width;
  append_mesh(rack, path_strip(path, s0, s1, [&](double s, const PathPoint& p, double v) {
                const Vec2 at = s < s_wrap ? Vec2(p.position + d.rack_offset * p.outward)
                                           : Vec2(c2 + r2 * (p.position - c2).normalized());
                return in_plane(at, -w + 2.0 * w * v);
              }));
}

}  // namespace

DeviceMeshes device_meshes(const ChainPath& path, const SpoonAssemblyDims& spoon, const DeviceLayoutDims& d,
                           const std::string& bottom, const std::string& top_rear, const std::string& top_front) {
  const int iii = sprocket_index(path, bottom), i = sprocket_index(path, top_rear),
            ii = sprocket_index(path, top_front);
  const ChainPath::Segment& lift = span_between(path, iii, i);
  const ChainPath::Segment& fall = span_between(path, ii, iii);
  const Vec2 c3 = path.sprockets()[iii].centre;
  const double half = 0.5 * d.box_width;
  const int n = d.cells;

  // How far the spoons sweep round the bottom sprocket: the mesh's farthest point from its centre.
  const double link_radius = path.pitch_radius(iii) * std::cos(kPi / path.sprockets()[iii].teeth);
  double sweep = 0.0;
  for (const Vec3& v : spoon_assembly_mesh(spoon).vertices)
    sweep = std::max(sweep, std::hypot(v.x(), v.z() + link_radius));
  const double guard_radius = sweep + d.spoon_clearance;

  DeviceMeshes out;
  // Guard: the seed box's bottom, a cylinder round sprocket III just outside the spoons' sweep. Behind
  // the point where the spoons leave III's circle for the rising run, a run that leans back carries them
  // outward of it: at an angle delta before that point a spoon's tip is sweep / cos(delta) from III's
  // centre. Where that eats more than half the clearance, the guard would pinch potatoes against the
  // spoons (or cut through them), so such a start is refused.
  const double leave_deg = std::fmod(std::atan2(lift.a.y() - c3.y(), lift.a.x() - c3.x()) * 180.0 / kPi + 360.0, 360.0);
  const double before = std::max(0.0, leave_deg - d.guard_start_deg) * kPi / 180.0;
  if (before >= 0.5 * kPi || sweep / std::cos(before) - sweep > 0.5 * d.spoon_clearance) {
    const double limit = leave_deg - std::acos(sweep / (sweep + 0.5 * d.spoon_clearance)) * 180.0 / kPi;
    std::ostringstream m;
    m << "device: the guard round sprocket III begins at guard_start_deg = " << d.guard_start_deg
      << " deg, but the spoons leave III's circle for the rising run at " << leave_deg
      << " deg (the run leans back over the box), so before that they pass within half of spoon_clearance of "
         "the guard or through it: set guard_start_deg to at least "
      << std::ceil(limit);
    throw std::invalid_argument(m.str());
  }
  const double a0 = d.guard_start_deg * kPi / 180.0, a1 = d.guard_end_deg * kPi / 180.0;
  append_mesh(out.seed_box, grid_mesh(3 * n, n, [&](double u, double v) {
                const double a = a0 + (a1 - a0) * u;
                return in_plane(c3 + guard_radius * Vec2(std::cos(a), std::sin(a)), -half + 2.0 * half * v);
              }));
  // Floor: from the guard's rear edge up to the rear wall at floor_slope_deg.
  const Vec2 g = c3 + guard_radius * Vec2(std::cos(a0), std::sin(a0));
  if (!(d.box_rear < g.x())) throw std::invalid_argument("device: box_rear must lie behind the guard");
  const Vec2 rear_floor(d.box_rear, g.y() + (g.x() - d.box_rear) * std::tan(d.floor_slope_deg * kPi / 180.0));
  append_mesh(out.seed_box, quad_mesh(in_plane(g, -half), in_plane(rear_floor, -half), in_plane(rear_floor, half),
                                      in_plane(g, half), n, n));
  // Rear wall and side walls (the side walls are rectangles from the rear wall to past the guard).
  const Vec2 rear_top(d.box_rear, d.box_top);
  append_mesh(out.seed_box, quad_mesh(in_plane(rear_floor, -half), in_plane(rear_top, -half), in_plane(rear_top, half),
                                      in_plane(rear_floor, half), n, n));
  const double side_front = c3.x() + guard_radius + 0.01, side_bottom = c3.y() - guard_radius - 0.01;
  for (double y : {-half, half})
    append_mesh(out.seed_box, quad_mesh(Vec3(d.box_rear, y, side_bottom), Vec3(side_front, y, side_bottom),
                                        Vec3(side_front, y, d.box_top), Vec3(d.box_rear, y, d.box_top), 2 * n, 2 * n));

  if (d.hopper_side_slope_deg > 0.0) append_hopper_sides(out.seed_box, d, c3, guard_radius, a0, a1, rear_floor);

  if (d.close_outlet_sides) {
    if (!(d.carrying_width < d.box_width && d.outlet_side_slope_deg >= 0.0 && d.outlet_side_slope_deg < 80.0))
      throw std::invalid_argument(
          "device: close_outlet_sides needs carrying_width < box_width and outlet_side_slope_deg in [0, 80)");
    const Vec2 e = c3 + guard_radius * Vec2(std::cos(a1), std::sin(a1));
    const Vec2 front(side_front, e.y() + (side_front - e.x()) * std::tan(d.outlet_side_slope_deg * kPi / 180.0));
    const double cw = 0.5 * d.carrying_width;
    for (double sign : {-1.0, 1.0})
      append_mesh(out.seed_box, quad_mesh(in_plane(e, sign * cw), in_plane(front, sign * cw),
                                          in_plane(front, sign * half), in_plane(e, sign * half), n, n));
  }

  // Chain rack on the rising run: from its foot up to the separator's rear edge, rack_offset outward.
  const Vec2 lift_dir = (lift.b - lift.a).normalized();
  const Vec2 lift_out = path.at(lift.start + 0.5 * lift.length).outward;
  const Vec2 rack_foot = lift.a + d.rack_offset * lift_out;
  const double up = (path.sprockets()[i].centre.y() - d.separator_rear_drop - lift.a.y()) / lift_dir.y();
  const Vec2 rack_top = rack_foot + up * lift_dir;
  if (!(d.separator_cross_slope_deg >= 0.0 && d.separator_cross_slope_deg < 60.0))
    throw std::invalid_argument("device: separator_cross_slope_deg must lie in [0, 60)");
  // The separator's ridge falls by `fall_to_side` from the chain's plane to the side walls.
  const double fall_to_side = half * std::tan(d.separator_cross_slope_deg * kPi / 180.0);
  const Vec2 rack_side_top = rack_top - fall_to_side / lift_dir.y() * lift_dir;
  if (!((rack_side_top - rack_foot).dot(lift_dir) > 0.0))
    throw std::invalid_argument(
        "device: the separator's sides fall below the rising rack's foot (reduce "
        "separator_cross_slope_deg or separator_rear_drop)");
  for (double sign : {-1.0, 1.0})
    append_mesh(out.chain_rack,
                quad_mesh(in_plane(rack_foot, 0.0), in_plane(rack_top, 0.0), in_plane(rack_side_top, sign * half),
                          in_plane(rack_foot, sign * half), n, 4 * n));
  // Chain rack on the falling run: the seed carrying box's back wall, its full length.
  const Vec2 fall_out = path.at(fall.start + 0.5 * fall.length).outward;
  const Vec2 fall_dir = (fall.b - fall.a).normalized();
  const double cw = 0.5 * d.carrying_width;
  const Vec2 back_top = fall.a + d.rack_offset * fall_out, back_foot = fall.b + d.rack_offset * fall_out;
  append_mesh(out.chain_rack, quad_mesh(in_plane(back_top, -cw), in_plane(back_foot, -cw), in_plane(back_foot, cw),
                                        in_plane(back_top, cw), n, 4 * n));
  if (d.top_rack_width > 0.0) append_top_rack(out.chain_rack, path, d, i, ii);
  // Seed separator: inside the loop, from the rising rack's top forward and up to the falling rack, so
  // seeds that fall off the spoons slide back into the seed box; with a cross slope, a ridge along the
  // chain's plane that also sends them to the sides.
  const double front_z = path.sprockets()[ii].centre.y() - d.separator_front_drop;
  const Vec2 separator_front = back_top + (front_z - back_top.y()) / fall_dir.y() * fall_dir;
  if (!(front_z > rack_top.y()) || !(front_z < back_top.y()))
    throw std::invalid_argument(
        "device: the seed separator must rise from the rising rack's top to a point on the "
        "falling rack (check separator_rear_drop and separator_front_drop)");
  const Vec2 separator_side_front = separator_front - fall_to_side / fall_dir.y() * fall_dir;
  for (double sign : {-1.0, 1.0})
    append_mesh(out.seed_separator,
                quad_mesh(in_plane(rack_top, 0.0), in_plane(separator_front, 0.0),
                          in_plane(separator_side_front, sign * half), in_plane(rack_side_top, sign * half), 2 * n, n));
  // Seed carrying box: front wall parallel to the falling run beyond the spoons' reach, and side walls,
  // from the top sprocket II's centre height down to sprocket III's (below it: the outlet).
  const double depth = d.rack_offset + spoon_outward_reach(spoon) + d.carrying_clearance;
  auto on_fall = [&](double z) { return fall.a + (z - fall.a.y()) / fall_dir.y() * fall_dir; };
  const double z_top = path.sprockets()[ii].centre.y(), z_bottom = c3.y();
  const Vec2 f_top = on_fall(z_top) + depth * fall_out, f_bottom = on_fall(z_bottom) + depth * fall_out;
  append_mesh(out.carrying_box, quad_mesh(in_plane(f_top, -cw), in_plane(f_bottom, -cw), in_plane(f_bottom, cw),
                                          in_plane(f_top, cw), n, 4 * n));
  const Vec2 b_top = on_fall(z_top) + d.rack_offset * fall_out, b_bottom = on_fall(z_bottom) + d.rack_offset * fall_out;
  for (double y : {-cw, cw})
    append_mesh(out.carrying_box, quad_mesh(in_plane(b_top, y), in_plane(f_top, y), in_plane(f_bottom, y),
                                            in_plane(b_bottom, y), n, 4 * n));
  // Above the carrying box, close the device's front: a wall up to the seed box's top and decks beside
  // the carrying box, so seeds pushed forward over sprocket II stay in (they fall back onto the separator
  // or into the carrying box, never past its sides).
  const Vec2 front_top(f_top.x(), d.box_top);
  append_mesh(out.carrying_box, quad_mesh(in_plane(f_top, -half), in_plane(front_top, -half), in_plane(front_top, half),
                                          in_plane(f_top, half), n, 2 * n));
  if (!(d.carrying_lead_in_deg >= 0.0 && d.carrying_lead_in_deg <= 75.0))
    throw std::invalid_argument("device: carrying_lead_in_deg must lie in [0, 75]");
  const double deck_rise = (half - cw) * std::tan(d.carrying_lead_in_deg * kPi / 180.0);
  const Vec3 deck_lift(0.0, 0.0, deck_rise);
  // The separator's front edge at a distance from the chain's plane (a ridge falls to the sides).
  const auto separator_edge = [&](double y_abs) {
    return Vec2(separator_front + (y_abs / half) * (separator_side_front - separator_front));
  };
  for (double sign : {-1.0, 1.0}) {
    append_mesh(out.carrying_box,
                quad_mesh(in_plane(b_top, sign * cw), in_plane(f_top, sign * cw),
                          in_plane(f_top, sign * half) + deck_lift, in_plane(b_top, sign * half) + deck_lift, n, n));
    const double y = sign * half;
    append_mesh(out.carrying_box, quad_mesh(Vec3(side_front, y, z_top), Vec3(f_top.x(), y, z_top),
                                            Vec3(f_top.x(), y, d.box_top), Vec3(side_front, y, d.box_top), n, 2 * n));
    // Under a rising deck's rear edge, beside the falling rack (which is only as wide as the carrying
    // box), the slot above the separator's front edge grows from 0.05 m to a potato's size: one fell
    // through it and down beside the carrying box into the outlet (a stray, docs/device.md). Close it in
    // the falling rack's plane. Flat decks keep the 0.05 m slot, which no potato passes.
    if (deck_rise > 0.0)
      append_mesh(out.carrying_box,
                  quad_mesh(in_plane(separator_edge(cw), sign * cw), in_plane(separator_edge(half), sign * half),
                            in_plane(b_top, sign * half) + deck_lift, in_plane(b_top, sign * cw), n, n));
  }
  out.spoon_guides = spoon_guides_mesh(path, spoon, d, top_rear);
  return out;
}

}  // namespace spudsim
