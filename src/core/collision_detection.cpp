#include "core/collision_detection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>

#include "core/bullet_double.h"
#include "core/contact_key.h"
#include "core/sphere_triangle.h"

namespace spudsim {

namespace {

constexpr int kClumpGroup = 1;
constexpr int kPartGroup = 2;
constexpr int kKindClump = 0;
constexpr int kKindPart = 1;

// The plane of a triangle in the part's frame: unit normal . x = offset. A sphere whose centre is farther
// from the plane than its radius cannot touch the triangle (the triangle lies in the plane), so most listed
// triangles are ruled out by one dot product before the closest-point test. A degenerate triangle has a
// zero normal (Eigen's normalized() leaves a zero vector as it is) and is never ruled out.
struct TrianglePlane {
  // How much farther than the radius the plane must be before a triangle is skipped: far above the
  // rounding of the dot product (~1e-16 m per metre of coordinates), so a skipped triangle is one the
  // closest-point test would have rejected too, and the contacts are the same bits.
  static constexpr double kSlack = 1e-9;  // m

  Vec3 normal;
  double offset;

  // True when a sphere of `radius` at `centre` cannot touch the triangle.
  bool out_of_reach(const Vec3& centre, double radius) const {
    return std::abs(normal.dot(centre) - offset) > radius + kSlack;
  }
};

struct PartShape {
  std::unique_ptr<btTriangleMesh> mesh;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  std::unique_ptr<btCollisionObject> object;
  std::vector<std::array<Vec3, 3>> triangles;  // the mesh's triangles in the part's frame, by index
  std::vector<TrianglePlane> planes;           // their planes, by index
  Vec3 local_lo, local_hi;                     // AABB of the mesh in the part's frame
  double reach = 0.0;                          // largest distance of a vertex from the part's frame origin
};

// A candidate contact between one sphere and one triangle of a part, in the part's frame.
struct TriangleCandidate {
  Vec3 surface_point;
  Vec3 normal;
  double distance;
  int triangle;
  Vec3 vertices[3];
};

// Appends the triangle (in the part's frame) to `out` if its closest point to `centre` is nearer than
// `radius`.
void add_if_touching(const Vec3& centre, double radius, const Vec3& a, const Vec3& b, const Vec3& c, int triangle,
                     std::vector<TriangleCandidate>& out) {
  const ClosestPoint cp = closest_point_on_triangle(centre, a, b, c);
  const Vec3 d = centre - cp.point;
  const double dist2 = d.squaredNorm();
  if (dist2 >= radius * radius) return;
  const double dist = std::sqrt(dist2);
  Vec3 normal;
  if (dist > 1e-12 * radius) {
    normal = d / dist;  // two-sided: push the centre away from whichever side it is on
  } else {
    normal = (b - a).cross(c - a).normalized();  // centre on the surface: fall back to the face normal
  }
  out.push_back(TriangleCandidate{cp.point, normal, dist, triangle, {a, b, c}});
}

class TriangleCollector final : public btTriangleCallback {
 public:
  TriangleCollector(const Vec3& centre, double radius, const std::vector<TrianglePlane>& planes,
                    std::vector<TriangleCandidate>& out)
      : centre_(centre), radius_(radius), planes_(planes), out_(out) {}
  void processTriangle(btVector3* tri, int, int triangle_index) override {
    if (planes_[std::size_t(triangle_index)].out_of_reach(centre_, radius_)) return;
    add_if_touching(centre_, radius_, from_bt(tri[0]), from_bt(tri[1]), from_bt(tri[2]), triangle_index, out_);
  }

 private:
  Vec3 centre_;
  double radius_;
  const std::vector<TrianglePlane>& planes_;
  std::vector<TriangleCandidate>& out_;
};

// A mesh reports one sphere through every triangle within reach: the triangle under the centre and its
// neighbours, whose closest points lie on their edges and vertices. A genuine contact is a local minimum
// of the distance from the centre over the surface. So a candidate is kept only if no triangle whose
// closest point is at least as near contains the candidate's point: then no step along the surface from
// it gets nearer. That drops the neighbours of a flat or gently curved patch (one contact, whatever the
// triangulation), merges the copies of an edge or vertex contact reported by each triangle sharing it,
// and keeps the genuine separate contacts of a sphere in a concave spoon or a V-groove (each a local
// minimum, on triangles not containing each other's points).
void keep_genuine_contacts(std::vector<TriangleCandidate>& candidates, double tolerance) {
  std::sort(candidates.begin(), candidates.end(), [](const TriangleCandidate& x, const TriangleCandidate& y) {
    if (x.distance != y.distance) return x.distance < y.distance;
    return x.triangle < y.triangle;
  });
  std::vector<char> keep(candidates.size(), 1);
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    for (std::size_t k = 0; k < i && keep[i]; ++k) {
      const TriangleCandidate& nearer = candidates[k];
      const ClosestPoint on = closest_point_on_triangle(candidates[i].surface_point, nearer.vertices[0],
                                                        nearer.vertices[1], nearer.vertices[2]);
      if ((on.point - candidates[i].surface_point).squaredNorm() <= tolerance * tolerance) keep[i] = 0;
    }
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (keep[i]) candidates[kept++] = candidates[i];
  candidates.resize(kept);
}

}  // namespace

struct CollisionDetection::Candidates : std::vector<TriangleCandidate> {};

struct CollisionDetection::Bullet {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  std::map<int, std::unique_ptr<btCompoundShape>> template_shapes;  // one compound of spheres per template
  std::vector<std::unique_ptr<btSphereShape>> sphere_shapes;        // the compounds' children
  std::vector<std::unique_ptr<btCollisionObject>> clumps;
  std::vector<PartShape> parts;
  std::vector<TriangleCandidate> scratch;  // the lists' upkeep
  std::vector<Candidates> chunk_scratch;   // detect's, one per thread chunk
};

namespace {

// Largest displacement of any point of a mesh (within `reach` of its frame origin) from pose p0 to p1.
double max_mesh_displacement(const Pose& p0, const Pose& p1, double reach) {
  const Quat rel = p1.orientation * p0.orientation.conjugate();
  // |(R1 - R0) v| = |(R_rel - I) R0 v| <= 2 sin(theta/2) |v|, and sin(theta/2) = |vec(q_rel)|.
  return (p1.position - p0.position).norm() + 2.0 * rel.vec().norm() * reach;
}

}  // namespace

CollisionDetection::CollisionDetection(double broadphase_margin)
    : bullet_(std::make_unique<Bullet>()), skin_(broadphase_margin) {
  // Bullet's default fattening is 5 cm, which floods the broadphase of a potato bed with far pairs.
  gDbvtMargin = broadphase_margin;
  bullet_->world.setForceUpdateAllAabbs(true);
}

CollisionDetection::~CollisionDetection() {
  for (auto& o : bullet_->clumps) bullet_->world.removeCollisionObject(o.get());
  for (auto& p : bullet_->parts) bullet_->world.removeCollisionObject(p.object.get());
}

void CollisionDetection::add_clump(const ClumpTemplate& shape, int template_id) {
  // A potato is, to Bullet, a btCompoundShape of btSphereShape children (shared by all clumps of a
  // template). Only its broadphase box is used: Bullet's box of the rotated compound, grown by half the
  // skin (the compound's margin), contains every sphere grown by skin / 2, so two clumps with spheres
  // within the skin of each other always make a broadphase pair.
  auto& bound = bullet_->template_shapes[template_id];
  if (!bound) {
    bound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false, int(shape.spheres.size()));
    for (const Sphere& s : shape.spheres) {
      bullet_->sphere_shapes.push_back(std::make_unique<btSphereShape>(s.radius));
      btTransform local;
      local.setIdentity();
      local.setOrigin(to_bt(s.centre));
      bound->addChildShape(local, bullet_->sphere_shapes.back().get());
    }
    bound->setMargin(0.5 * skin_);
  }
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(bound.get());
  object->setActivationState(DISABLE_DEACTIVATION);  // a DEM bed never sleeps
  object->setUserIndex(int(bullet_->clumps.size()));
  object->setUserIndex2(kKindClump);
  bullet_->world.addCollisionObject(object.get(), kClumpGroup, kClumpGroup | kPartGroup);
  bullet_->clumps.push_back(std::move(object));
  lists_valid_ = false;
}

void CollisionDetection::remove_clumps(const std::vector<bool>& keep) {
  std::vector<std::unique_ptr<btCollisionObject>> kept;
  for (std::size_t c = 0; c < bullet_->clumps.size(); ++c) {
    if (c < keep.size() && !keep[c]) {
      bullet_->world.removeCollisionObject(bullet_->clumps[c].get());
      continue;
    }
    bullet_->clumps[c]->setUserIndex(int(kept.size()));
    kept.push_back(std::move(bullet_->clumps[c]));
  }
  bullet_->clumps = std::move(kept);
  lists_valid_ = false;
}

void CollisionDetection::add_part(const TriangleMesh& mesh) {
  PartShape p;
  p.local_lo = Vec3::Constant(1e300);
  p.local_hi = Vec3::Constant(-1e300);
  p.reach = 0.0;
  for (const auto& v : mesh.vertices) {
    p.local_lo = p.local_lo.cwiseMin(v);
    p.local_hi = p.local_hi.cwiseMax(v);
    p.reach = std::max(p.reach, v.norm());
  }
  // 32-bit indices, 4-component (btScalar = double) vertices: the 3-component storage would be float.
  p.mesh = std::make_unique<btTriangleMesh>(true, true);
  for (const auto& t : mesh.triangles) {
    p.triangles.push_back({mesh.vertices.at(t[0]), mesh.vertices.at(t[1]), mesh.vertices.at(t[2])});
    const std::array<Vec3, 3>& v = p.triangles.back();
    const Vec3 normal = (v[1] - v[0]).cross(v[2] - v[0]).normalized();
    p.planes.push_back(TrianglePlane{normal, normal.dot(v[0])});
    p.mesh->addTriangle(to_bt(mesh.vertices.at(t[0])), to_bt(mesh.vertices.at(t[1])), to_bt(mesh.vertices.at(t[2])),
                        /*removeDuplicateVertices=*/false);
  }
  p.shape = std::make_unique<btBvhTriangleMeshShape>(p.mesh.get(), /*useQuantizedAabbCompression=*/true);
  // The part's broadphase box is grown by half the skin, like the clumps' (the sum covers the skin).
  p.shape->setMargin(0.5 * skin_);
  p.object = std::make_unique<btCollisionObject>();
  p.object->setCollisionShape(p.shape.get());
  p.object->setActivationState(DISABLE_DEACTIVATION);
  p.object->setUserIndex(int(bullet_->parts.size()));
  p.object->setUserIndex2(kKindPart);
  bullet_->world.addCollisionObject(p.object.get(), kPartGroup, kClumpGroup);
  bullet_->parts.push_back(std::move(p));
  lists_valid_ = false;
}

// Drops the near walls for which drop(wall) is true, and their triangles; the rest keep their order.
template <typename Predicate>
void CollisionDetection::drop_walls_if(Predicate drop) {
  std::vector<int> triangles;
  triangles.reserve(wall_triangles_.size());
  std::size_t kept = 0;
  for (const NearWall& wall : near_walls_) {
    if (drop(wall)) continue;
    NearWall moved = wall;
    moved.first = std::uint32_t(triangles.size());
    triangles.insert(triangles.end(), wall_triangles_.begin() + wall.first,
                     wall_triangles_.begin() + wall.first + wall.count);
    near_walls_[kept++] = moved;
  }
  near_walls_.resize(kept);
  wall_triangles_ = std::move(triangles);
}

bool CollisionDetection::lists_match(const SphereArrays& spheres, std::size_t parts) const {
  return lists_valid_ && reference_centres_.size() == spheres.size() && reference_part_poses_.size() == parts;
}

namespace {

// Collects the clumps and parts whose broadphase boxes overlap a query box.
class ProxyCollector final : public btBroadphaseAabbCallback {
 public:
  explicit ProxyCollector(std::vector<const btCollisionObject*>& out) : out_(out) {}
  bool process(const btBroadphaseProxy* proxy) override {
    out_.push_back(static_cast<const btCollisionObject*>(proxy->m_clientObject));
    return true;
  }

 private:
  std::vector<const btCollisionObject*>& out_;
};

}  // namespace

void CollisionDetection::rebuild_moved_clumps(const ParticleState& particles, const SphereArrays& spheres,
                                              const std::vector<ClumpTemplate>& templates,
                                              const std::vector<PartState>& parts) {
  // Each clump has its own reference centres. A clump whose spheres have moved more than skin / 2 since
  // gets new pairs while the others keep theirs (LIGGGHTS rebuilds every list when one atom has moved,
  // which on a metering device is every few steps: a falling seed covers skin / 2 in three). A pair with
  // a clump d that is not rebuilt is taken within skin + disp_d, disp_d being how far d's spheres have
  // moved since d's reference: from now until one of the two is rebuilt, the rebuilt clump moves at most
  // skin / 2 and d at most skin / 2 + disp_d. A part counts as such a d with its surface's displacement.
  // So no pair outside the lists can touch before a check fires, as with full rebuilds, and the contacts,
  // sorted by key, are the same.
  const std::size_t n = particles.size();
  std::vector<double>& moved_by = clump_displacement_;
  moved_by.assign(n, 0.0);
  for (std::size_t s = 0; s < spheres.size(); ++s) {
    const double d2 = (spheres.centre[s] - reference_centres_[s]).squaredNorm();
    double& m = moved_by[spheres.body[s]];
    if (!(d2 <= m) && !std::isnan(m)) m = d2;  // a NaN stays: the clump counts as moved
  }
  std::vector<int> moved;
  for (std::size_t c = 0; c < n; ++c) {
    moved_by[c] = std::sqrt(moved_by[c]);
    if (!(moved_by[c] <= 0.5 * skin_)) moved.push_back(int(c));
  }
  if (moved.empty()) return;
  // Past half the bed, one broadphase pass over every pair costs less than a query per clump.
  if (2 * moved.size() > n) {
    rebuild_lists(particles, spheres, templates, parts);
    return;
  }
  std::vector<char> is_moved(n, 0);
  for (int c : moved) {
    is_moved[c] = 1;
    moved_by[c] = 0.0;
    for (int s = spheres.first_sphere[c]; s < spheres.first_sphere[c + 1]; ++s)
      reference_centres_[s] = spheres.centre[s];
  }
  near_pairs_.erase(std::remove_if(near_pairs_.begin(), near_pairs_.end(),
                                   [&](std::uint64_t key) {
                                     return is_moved[spheres.body[key_high(key)]] ||
                                            is_moved[spheres.body[key_low(key)]];
                                   }),
                    near_pairs_.end());
  drop_walls_if([&](const NearWall& wall) { return is_moved[spheres.body[key_high(wall.key)]] != 0; });
  const std::size_t kept_pairs = near_pairs_.size(), kept_walls = near_walls_.size();

  // Only the moved clumps' and the parts' boxes are brought up to date: every other clump's box, taken at
  // its reference and grown by skin / 2, still holds its spheres.
  for (int c : moved) {
    bullet_->clumps[c]->setWorldTransform(to_bt(Pose{particles.position[c], particles.orientation[c]}));
    bullet_->world.updateSingleAabb(bullet_->clumps[c].get());
  }
  for (std::size_t i = 0; i < parts.size(); ++i) {
    bullet_->parts[i].object->setWorldTransform(to_bt(parts[i].pose));
    bullet_->world.updateSingleAabb(bullet_->parts[i].object.get());
  }
  std::vector<double> part_moved_by(parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p)
    part_moved_by[p] = max_mesh_displacement(reference_part_poses_[p], parts[p].pose, bullet_->parts[p].reach);
  std::vector<const btCollisionObject*> near;
  ProxyCollector collector(near);
  for (int c : moved) {
    // The query box holds every point within the widest reach (1.5 skins) of the clump's spheres; every
    // other proxy's box holds its spheres or mesh.
    const Vec3 half = Vec3::Constant(templates[particles.template_id[c]].bounding_radius + 1.5 * skin_);
    near.clear();
    bullet_->broadphase.aabbTest(to_bt(Vec3(particles.position[c] - half)), to_bt(Vec3(particles.position[c] + half)),
                                 collector);
    for (const btCollisionObject* o : near) {
      const int other = o->getUserIndex();
      if (o->getUserIndex2() == kKindPart) {
        near_clump_part(c, other, spheres, parts[other], skin_ + part_moved_by[other]);
      } else if (other != c && !(is_moved[other] && other < c)) {  // a moved pair once, from its lower clump
        near_clump_clump(c, other, particles, spheres, templates, skin_ + moved_by[other]);
      }
    }
  }
  // The kept pairs are still sorted: sort the new ones and merge.
  std::sort(near_pairs_.begin() + kept_pairs, near_pairs_.end());
  std::inplace_merge(near_pairs_.begin(), near_pairs_.begin() + kept_pairs, near_pairs_.end());
  sort_new_walls(kept_walls);
  ++counters_.partial_rebuilds;
  counters_.clumps_rebuilt += moved.size();
}

void CollisionDetection::refresh_moved_parts(const ParticleState& particles, const SphereArrays& spheres,
                                             const std::vector<ClumpTemplate>& templates,
                                             const std::vector<PartState>& parts) {
  // A part that has moved more than skin / 2 gets a new list of (sphere, part) pairs while the sphere
  // lists stay. Its pairs are taken within 1.5 skins: a sphere may have moved up to skin / 2 since its
  // clump's reference and may move skin / 2 more before its clump is rebuilt, and the part skin / 2,
  // so no pair outside the list can come into contact before one of the checks fires.
  std::vector<int> moved;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (!(max_mesh_displacement(reference_part_poses_[i], parts[i].pose, bullet_->parts[i].reach) <= 0.5 * skin_))
      moved.push_back(int(i));
  if (moved.empty()) return;
  std::vector<char> is_moved(parts.size(), 0);
  for (int i : moved) is_moved[i] = 1;
  drop_walls_if([&](const NearWall& wall) { return is_moved[key_low(wall.key)] != 0; });
  const std::size_t kept_walls = near_walls_.size();
  const double reach = 1.5 * skin_;
  for (int i : moved) {
    const PartShape& ps = bullet_->parts[i];
    // The part's box in the world: its local box's centre moved, grown by the local box's half diagonal.
    const Vec3 centre = parts[i].pose.to_world(0.5 * (ps.local_lo + ps.local_hi));
    const double half_diagonal = 0.5 * (ps.local_hi - ps.local_lo).norm();
    for (std::size_t c = 0; c < particles.size(); ++c) {
      const double r = templates[particles.template_id[c]].bounding_radius + reach + half_diagonal;
      if ((particles.position[c] - centre).squaredNorm() < r * r) near_clump_part(int(c), i, spheres, parts[i], reach);
    }
    reference_part_poses_[i] = parts[i].pose;
  }
  sort_new_walls(kept_walls);
  ++counters_.part_refreshes;
}

void CollisionDetection::update_broadphase(const ParticleState& particles, const std::vector<PartState>& parts) {
  for (std::size_t i = 0; i < particles.size(); ++i)
    bullet_->clumps[i]->setWorldTransform(to_bt(Pose{particles.position[i], particles.orientation[i]}));
  for (std::size_t i = 0; i < parts.size(); ++i) bullet_->parts[i].object->setWorldTransform(to_bt(parts[i].pose));
  bullet_->world.updateAabbs();
}

void CollisionDetection::rebuild_lists(const ParticleState& particles, const SphereArrays& spheres,
                                       const std::vector<ClumpTemplate>& templates,
                                       const std::vector<PartState>& parts) {
  update_broadphase(particles, parts);
  bullet_->broadphase.calculateOverlappingPairs(&bullet_->dispatcher);

  near_pairs_.clear();
  near_walls_.clear();
  wall_triangles_.clear();
  btBroadphasePairArray& pairs = bullet_->broadphase.getOverlappingPairCache()->getOverlappingPairArray();
  for (int i = 0; i < pairs.size(); ++i) {
    const auto* o0 = static_cast<const btCollisionObject*>(pairs[i].m_pProxy0->m_clientObject);
    const auto* o1 = static_cast<const btCollisionObject*>(pairs[i].m_pProxy1->m_clientObject);
    if (o0->getUserIndex2() == kKindClump && o1->getUserIndex2() == kKindClump) {
      near_clump_clump(o0->getUserIndex(), o1->getUserIndex(), particles, spheres, templates, skin_);
    } else if (o0->getUserIndex2() == kKindClump) {
      near_clump_part(o0->getUserIndex(), o1->getUserIndex(), spheres, parts[o1->getUserIndex()], skin_);
    } else if (o1->getUserIndex2() == kKindClump) {
      near_clump_part(o1->getUserIndex(), o0->getUserIndex(), spheres, parts[o0->getUserIndex()], skin_);
    }
  }
  // Sorted once per rebuild, so the contacts of every step come out in key order without a sort, and
  // force sums, and so whole runs, do not depend on Bullet's pair-cache order.
  std::sort(near_pairs_.begin(), near_pairs_.end());
  sort_new_walls(0);
  reference_centres_ = spheres.centre;
  reference_part_poses_.clear();
  for (const PartState& p : parts) reference_part_poses_.push_back(p.pose);
  lists_valid_ = true;
  ++counters_.rebuilds;
}

void CollisionDetection::detect(const ParticleState& particles, const SphereArrays& spheres,
                                const std::vector<ClumpTemplate>& templates, const std::vector<PartState>& parts,
                                ContactList& out, ThreadPool& pool) {
  out.clear();
  if (!lists_match(spheres, parts.size())) {
    rebuild_lists(particles, spheres, templates, parts);
  } else {
    rebuild_moved_clumps(particles, spheres, templates, parts);  // only the clumps that moved
    refresh_moved_parts(particles, spheres, templates, parts);   // only the machine parts that moved
  }
  const int chunks = pool.size();
  chunk_contacts_.resize(std::size_t(chunks));
  bullet_->chunk_scratch.resize(std::size_t(chunks));
  std::vector<std::uint64_t>& triangle_tests = chunk_triangle_tests_;
  triangle_tests.assign(std::size_t(chunks), 0);
  pool.for_chunks(near_pairs_.size(), [&](std::size_t begin, std::size_t end, int chunk) {
    ContactList& mine = chunks == 1 ? out : chunk_contacts_[std::size_t(chunk)];
    mine.sphere_sphere.clear();
    for (std::size_t k = begin; k < end; ++k)
      sphere_sphere(int(key_high(near_pairs_[k])), int(key_low(near_pairs_[k])), spheres, mine);
  });
  pool.for_chunks(near_walls_.size(), [&](std::size_t begin, std::size_t end, int chunk) {
    ContactList& mine = chunks == 1 ? out : chunk_contacts_[std::size_t(chunk)];
    mine.sphere_wall.clear();
    for (std::size_t k = begin; k < end; ++k)
      sphere_part(near_walls_[k], spheres, parts, mine, bullet_->chunk_scratch[std::size_t(chunk)],
                  triangle_tests[std::size_t(chunk)]);
  });
  if (chunks > 1)
    for (const ContactList& mine : chunk_contacts_) {  // chunk order is key order
      out.sphere_sphere.insert(out.sphere_sphere.end(), mine.sphere_sphere.begin(), mine.sphere_sphere.end());
      out.sphere_wall.insert(out.sphere_wall.end(), mine.sphere_wall.begin(), mine.sphere_wall.end());
    }
  for (const std::uint64_t n : triangle_tests) counters_.triangle_tests += n;
  counters_.sphere_pair_tests += near_pairs_.size();
  counters_.wall_pair_tests += near_walls_.size();
}

void CollisionDetection::detect(const ParticleState& particles, const SphereArrays& spheres,
                                const std::vector<ClumpTemplate>& templates, const std::vector<PartState>& parts,
                                ContactList& out) {
  ThreadPool serial(1);
  detect(particles, spheres, templates, parts, out, serial);
}

// near_walls_[0, sorted) is sorted by key; sorts the rest and merges the two.
void CollisionDetection::sort_new_walls(std::size_t sorted) {
  const auto by_key = [](const NearWall& x, const NearWall& y) { return x.key < y.key; };
  std::sort(near_walls_.begin() + std::ptrdiff_t(sorted), near_walls_.end(), by_key);
  std::inplace_merge(near_walls_.begin(), near_walls_.begin() + std::ptrdiff_t(sorted), near_walls_.end(), by_key);
}

// Every pair of spheres of clumps a and b closer than `reach` (surface to surface), as keys.
void CollisionDetection::near_clump_clump(int a, int b, const ParticleState& particles, const SphereArrays& spheres,
                                          const std::vector<ClumpTemplate>& templates, double reach_ab) {
  const double bound_a = templates[particles.template_id[a]].bounding_radius + reach_ab;
  const double bound_b = templates[particles.template_id[b]].bounding_radius;
  const Vec3& xa = particles.position[a];
  const Vec3& xb = particles.position[b];
  if ((xa - xb).squaredNorm() >= (bound_a + bound_b) * (bound_a + bound_b)) return;
  for (int i = spheres.first_sphere[a]; i < spheres.first_sphere[a + 1]; ++i) {
    const double reach = spheres.radius[i] + bound_b + reach_ab;
    if ((spheres.centre[i] - xb).squaredNorm() >= reach * reach) continue;
    for (int j = spheres.first_sphere[b]; j < spheres.first_sphere[b + 1]; ++j) {
      const double touch = spheres.radius[i] + spheres.radius[j] + reach_ab;
      if ((spheres.centre[i] - spheres.centre[j]).squaredNorm() < touch * touch)
        near_pairs_.push_back(pair_key(std::min(i, j), std::max(i, j)));
    }
  }
}

// Every sphere of the clump closer than `skin` to the part's mesh, as (sphere, part) keys, each with the
// triangles closer than `skin` (surface to surface): until the lists are rebuilt no other triangle can
// touch the sphere, so each step tests those without walking the part's BVH.
void CollisionDetection::near_clump_part(int clump, int part, const SphereArrays& spheres, const PartState& part_state,
                                         double skin) {
  const PartShape& ps = bullet_->parts[part];
  auto& candidates = bullet_->scratch;
  for (int s = spheres.first_sphere[clump]; s < spheres.first_sphere[clump + 1]; ++s) {
    const double reach = spheres.radius[s] + skin;
    const Vec3 local = part_state.pose.to_local(spheres.centre[s]);
    if (((local.array() + reach) < ps.local_lo.array()).any() || ((local.array() - reach) > ps.local_hi.array()).any())
      continue;
    candidates.clear();
    TriangleCollector collector(local, reach, ps.planes, candidates);
    ps.shape->processAllTriangles(&collector, to_bt(local - Vec3::Constant(reach)),
                                  to_bt(local + Vec3::Constant(reach)));
    if (candidates.empty()) continue;
    near_walls_.push_back(
        NearWall{pair_key(s, part), std::uint32_t(wall_triangles_.size()), std::uint32_t(candidates.size())});
    for (const TriangleCandidate& c : candidates) wall_triangles_.push_back(c.triangle);
  }
}

void CollisionDetection::sphere_sphere(int i, int j, const SphereArrays& spheres, ContactList& out) const {
  const double touch = spheres.radius[i] + spheres.radius[j];
  const Vec3 d = spheres.centre[i] - spheres.centre[j];
  const double dist2 = d.squaredNorm();
  if (dist2 >= touch * touch) return;
  const double dist = std::sqrt(dist2);
  SphereSphereContact c;
  c.sphere_a = i;
  c.sphere_b = j;
  c.normal = dist > 0.0 ? Vec3(d / dist) : Vec3::UnitZ();
  c.overlap = touch - dist;
  c.point = spheres.centre[j] + c.normal * (spheres.radius[j] - 0.5 * c.overlap);
  out.sphere_sphere.push_back(c);
}

void CollisionDetection::sphere_part(const NearWall& wall, const SphereArrays& spheres,
                                     const std::vector<PartState>& parts, ContactList& out, Candidates& scratch,
                                     std::uint64_t& triangle_tests) const {
  const int s = int(key_high(wall.key));
  const int part = int(key_low(wall.key));
  const PartShape& ps = bullet_->parts[part];
  const PartState& part_state = parts[part];
  std::vector<TriangleCandidate>& candidates = scratch;
  const double r = spheres.radius[s];
  const Vec3 local = part_state.pose.to_local(spheres.centre[s]);
  candidates.clear();
  for (std::uint32_t k = wall.first; k < wall.first + wall.count; ++k) {
    const int triangle = wall_triangles_[k];
    if (ps.planes[triangle].out_of_reach(local, r)) continue;
    const std::array<Vec3, 3>& v = ps.triangles[triangle];
    add_if_touching(local, r, v[0], v[1], v[2], triangle, candidates);
  }
  triangle_tests += wall.count;
  if (candidates.empty()) return;
  keep_genuine_contacts(candidates, 1e-9 + 1e-6 * r);
  for (const TriangleCandidate& c : candidates) {
    SphereWallContact w;
    w.sphere = s;
    w.part = part;
    w.normal = part_state.pose.orientation * c.normal;
    w.overlap = r - c.distance;
    w.point = part_state.pose.to_world(c.surface_point) - w.normal * (0.5 * w.overlap);
    out.sphere_wall.push_back(w);
  }
}

}  // namespace spudsim
