#include "app/run_report.h"

#include <cstdio>
#include <filesystem>
#include <limits>

#include "core/timestep.h"

namespace spudsim {

namespace {

std::string count(std::size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

std::string vec(const Vec3& v) {
  char s[96];
  std::snprintf(s, sizeof s, "[%.4g, %.4g, %.4g]", v.x(), v.y(), v.z());
  return s;
}

std::size_t sphere_count(const Scene& scene, const std::string& template_name) {
  for (const ClumpTemplate& t : scene.model.templates)
    if (t.name == template_name) return t.spheres.size();
  return 0;
}

bool same_mesh(const MeshReport& a, const MeshReport& b) {
  return a.source == b.source && a.vertices == b.vertices && a.triangles == b.triangles && a.lo == b.lo && a.hi == b.hi;
}

}  // namespace

void print_scene_report(std::ostream& out, const Scene& scene) {
  const Model& m = scene.model;
  out << "scene " << scene.file << ": " << count(scene.particles.size(), "clump") << ", "
      << count(m.templates.size(), "template") << ", " << count(m.parts.size(), "part") << "\n";
  for (const std::string& o : scene.overrides) out << "  --set " << o << "\n";
  for (const std::string& w : scene.warnings) out << "warning: " << w << "\n";

  // The sphere that sets the Rayleigh time (timestep.h), named so the user knows what limits dt.
  double rayleigh = std::numeric_limits<double>::infinity();
  std::string limiting;
  for (const ClumpTemplate& t : m.templates)
    for (const Sphere& s : t.spheres) {
      const double tr = rayleigh_time(m.materials.material(std::size_t(t.material)), s.radius);
      if (tr < rayleigh) {
        rayleigh = tr;
        char what[128];
        std::snprintf(what, sizeof what, "template '%s', r = %.4g mm", t.name.c_str(), 1e3 * s.radius);
        limiting = what;
      }
    }
  char line[256];
  if (limiting.empty()) {
    std::snprintf(line, sizeof line, "dt = %.4g s (no templates: no Rayleigh limit)\n", m.dt);
  } else {
    std::snprintf(line, sizeof line, "Rayleigh time %.4g s (%s); dt = %.4g s = %.2f %% of it (limit %.0f %%)\n",
                  rayleigh, limiting.c_str(), m.dt, 100.0 * m.dt / rayleigh, 100.0 * m.max_rayleigh_fraction);
  }
  out << line;
  std::snprintf(line, sizeof line, "duration %.4g s, output every %.4g s\n", scene.run.duration,
                scene.run.output_interval);
  out << line;

  // One line per part, or per run of identical parts (the device's 12 spoon assemblies: the same mesh,
  // each at its own place on the chain), with the world box round all of them at t = 0.
  for (std::size_t i = 0; i < scene.meshes.size();) {
    const MeshReport& r = scene.meshes[i];
    std::size_t end = i + 1;
    while (end < scene.meshes.size() && same_mesh(scene.meshes[end], r)) ++end;
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (std::size_t k = i; k < end; ++k) {
      // The part frame box as read, and where it sits in the world at t = 0 (corners moved by the pose).
      const Pose pose = m.parts[k].motion->pose_at(0.0);
      for (int c = 0; c < 8; ++c) {
        const Vec3 corner((c & 1) ? r.hi.x() : r.lo.x(), (c & 2) ? r.hi.y() : r.lo.y(), (c & 4) ? r.hi.z() : r.lo.z());
        const Vec3 w = pose.to_world(corner);
        lo = lo.cwiseMin(w);
        hi = hi.cwiseMax(w);
      }
    }
    const std::string names =
        end - i == 1 ? "part '" + r.part + "'"
                     : std::to_string(end - i) + " parts '" + r.part + "' .. '" + scene.meshes[end - 1].part + "'";
    const std::string source = std::filesystem::path(r.source).lexically_normal().string();
    out << names << " (" << source << "): " << r.vertices << " vertices, " << r.triangles << " triangles, box "
        << vec(r.lo) << " .. " << vec(r.hi) << " m";
    if (!(lo.isApprox(r.lo, 1e-12) && hi.isApprox(r.hi, 1e-12)) || end - i > 1)
      out << "; at t = 0 " << vec(lo) << " .. " << vec(hi) << " m";  // where it sits, if not as read
    out << "\n";
    i = end;
  }

  // Templates filled from a mesh or shape: how far the spheres are from the solid they stand for.
  for (const TemplateFillReport& t : scene.template_fills) {
    const SphereFillReport& f = t.fill;
    char fill_line[512];
    std::snprintf(fill_line, sizeof fill_line,
                  "template '%s' (%s, %.4g x %.4g x %.4g mm): %zu spheres (cell %.3g mm), volume error %+.2f %%, "
                  "inertia error %.2f %% (%.2f %% mass-matched), density %.5g kg/m^3 (x %.4f), protrusion %.3g mm, "
                  "smallest radius %.4g mm\n",
                  t.name.c_str(), t.source.c_str(), 1e3 * t.dimensions.x(), 1e3 * t.dimensions.y(),
                  1e3 * t.dimensions.z(), sphere_count(scene, t.name), 1e3 * f.cell, 100.0 * f.volume_error,
                  100.0 * f.max_inertia_error, 100.0 * f.max_inertia_error_mass_matched, t.density, t.density_scale,
                  1e3 * f.max_protrusion, 1e3 * f.min_radius);
    out << fill_line;
  }
}

}  // namespace spudsim
