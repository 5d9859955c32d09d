#include "device/metering_sensors.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace spudsim {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;  // rad

// Number of times coordinate c has passed x (laps), floor((c - x) / L).
std::int64_t laps_past(double c, double x, double length) { return std::int64_t(std::floor((c - x) / length)); }

}  // namespace

SensorSpec default_sensor_spec(const MeteringDevice& device, const DeviceLayoutDims& layout) {
  const ChainPath& path = *device.path;
  const SpoonAssemblyDims& d = device.spec.spoons.dims;
  const double p = path.pitch();
  SensorSpec s;
  // The default chain meets III, I, II: the rising run ends where wrap I starts, the top run where wrap II
  // starts, and the falling run is the span after wrap II.
  s.stages.collect = path.wrap_start("I") - p;
  s.stages.bridge = path.wrap_start("II") - p;
  const double fall_start = path.wrap_start("II") + path.wrap_length("II");
  s.stages.carry = fall_start + 0.5 * (path.wrap_start("III") - fall_start);
  s.stages.complete = path.length() + device.spacing();  // one spacing into the next lap: past the outlet
  const double reach = spoon_outward_reach(d);
  s.large_pocket = {Vec3(-d.large_spoon_depth - 0.01, -0.07, 0.0), Vec3(0.10, 0.07, reach + 0.04)};
  // A seed in the small spoon: its centre above the cup (the potato is larger than the cup, so it sits
  // on the rim, leaning on the large spoon's hollow) and below where a second seed on top would be.
  s.small_pocket = {Vec3(-0.02, -0.04, d.mount_height - 0.01),
                    Vec3(std::max(0.065, d.small_spoon_offset + 0.045), 0.04, d.mount_height + 0.07)};
  s.carry_pocket = {Vec3(0.0, -0.07, 0.0), Vec3(device.spacing() - 0.02, 0.07, reach + 0.02)};

  const Vec2 c3 = path.sprockets()[0].centre;
  const double r3 = path.pitch_radius(0);
  // The guard round III, as the sensors take it: the spoons' reach plus the clearance, from III's centre.
  const double guard_radius = r3 + reach + layout.spoon_clearance;
  const double guard_bottom = c3.y() - guard_radius;
  const double half = 0.5 * layout.box_width;
  const Vec2 top_rear = path.sprockets()[1].centre, top_front = path.sprockets()[2].centre;
  s.activity_zone = {Vec3(-0.45, -half, guard_bottom), Vec3(c3.x() - r3 - 0.01, half, 0.70)};
  // The bulk density zone: 0.40 x 0.24 x 0.20 m in the bed behind the spoons, its bottom one potato's
  // half thickness (0.04 m) above the highest point of the floor under it, where the floor meets its rear
  // face (device_geometry.cpp: the floor rises at floor_slope_deg from the guard's rear edge). A zone
  // partly under the floor counts the space below it as empty bed: the fixed zone it replaces (z 0.30-0.50)
  // read 550-585 kg/m^3 at a 15 deg floor and 11-176 kg/m^3 at 35 deg (docs/device.md).
  const double a0 = layout.guard_start_deg * kDegree;
  const Vec2 guard_rear = c3 + guard_radius * Vec2(std::cos(a0), std::sin(a0));
  const double zone_rear = -0.70, zone_front = -0.30;
  const double floor_at_rear =
      guard_rear.y() + std::max(0.0, guard_rear.x() - zone_rear) * std::tan(layout.floor_slope_deg * kDegree);
  s.bulk_density_zone = {Vec3(zone_rear, -0.12, floor_at_rear + 0.04), Vec3(zone_front, 0.12, floor_at_rear + 0.24)};
  s.clearing_zone = {Vec3(top_rear.x() - r3, -half, top_rear.y() - 0.10),
                     Vec3(top_front.x() + r3, half, top_rear.y() + r3)};
  s.outlet_z = guard_bottom - 0.03;
  s.ground_z = s.outlet_z - 0.10;  // choice: the furrow bottom 100 mm below the outlet plane
  s.bounds = {Vec3(layout.box_rear - 0.1, -0.5, s.outlet_z - 0.5), Vec3(0.6, 0.5, layout.box_top + 1.0)};
  return s;
}

MeteringSensors::MeteringSensors(const MeteringDevice& device, const SensorSpec& spec, const World& world)
    : device_(device), spec_(spec), previous_time_(world.time()), next_sample_(world.time()) {
  const StageCoordinates& c = spec.stages;
  if (!(c.collect < c.bridge && c.bridge < c.carry && c.carry < c.complete &&
        c.complete <= c.collect + device.path->length()))
    throw std::invalid_argument(
        "sensors: stage coordinates must increase along one lap: collect < bridge < carry < "
        "complete <= collect + chain length");
  if (!(spec.sample_interval > 0.0)) throw std::invalid_argument("sensors: sample_interval must be > 0 s");
  passage_of_lap_.resize(device.spoon_motions.size());
  // Laps are counted from the lap each assembly is on at the start, so vectors index from there.
  first_lap_ =
      laps_past(device.spoon_motions[0]->trailing_joint_at(world.time()), c.collect, device.path->length()) - 2;
  const double length = device.path->length();
  for (int k = 0; k < int(device.spoon_motions.size()); ++k) {
    const double joint = device.spoon_motions[k]->trailing_joint_at(world.time());
    start_lap_.push_back(laps_past(joint, c.collect, length));
    // A spoon already past its carrying count (a restart mid-carry): what its cell holds now came in it.
    // Such a spoon may already be round sprocket III in the bed, so here only what moves with it counts.
    const double along = joint - c.collect - double(start_lap_.back()) * length;
    if (along > c.carry - c.collect && along < c.complete - c.collect) {
      std::vector<std::uint64_t> ids;
      count_in(world, k, spec_.carry_pocket, &ids);
      mark_carried(ids, kPassageBeforeSensors);
    }
  }
}

void MeteringSensors::mark_carried(const std::vector<std::uint64_t>& ids, int passage) {
  for (std::uint64_t id : ids) {
    if (id >= carried_by_.size()) carried_by_.resize(id + 1, -1);
    carried_by_[id] = passage;
  }
}

bool moves_with_spoon(const SensorSpec& spec, const Twist& twist, const Vec3& position, const Vec3& velocity) {
  return spec.held_relative_speed <= 0.0 || (velocity - twist.velocity_at(position)).norm() < spec.held_relative_speed;
}

int MeteringSensors::count_in(const World& world, int assembly, const Box3& pocket, std::vector<std::uint64_t>* ids,
                              bool co_moving_only) const {
  const Pose& pose = world.parts()[device_.spoon_parts[assembly]].pose;
  const Twist twist = device_.spoon_motions[assembly]->twist_at(world.time());
  const ParticleState& p = world.particles();
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (pocket.contains(pose.to_local(p.position[i])) &&
        (!co_moving_only || moves_with_spoon(spec_, twist, p.position[i], p.velocity[i]))) {
      ++n;
      if (ids) ids->push_back(p.id[i]);
    }
  return n;
}

void MeteringSensors::check_stages(const World& world, double previous, double now) {
  const double length = device_.path->length();
  const StageCoordinates& c = spec_.stages;
  for (int k = 0; k < int(device_.spoon_motions.size()); ++k) {
    const double before = device_.spoon_motions[k]->trailing_joint_at(previous);
    const double after = device_.spoon_motions[k]->trailing_joint_at(now);
    auto passed = [&](double x, std::int64_t* lap) {
      const std::int64_t a = laps_past(before, x, length), b = laps_past(after, x, length);
      *lap = b;
      return b > a;
    };
    auto slot = [&](std::int64_t lap) -> int* {
      std::vector<int>& laps = passage_of_lap_[k];
      const std::int64_t i = lap - first_lap_;
      if (i < 0) return nullptr;
      if (std::size_t(i) >= laps.size()) laps.resize(std::size_t(i) + 1, -1);
      return &laps[std::size_t(i)];
    };
    std::int64_t lap = 0;
    if (passed(c.collect, &lap)) {
      if (int* s = slot(lap)) {
        PassageRecord r;
        r.assembly = k;
        r.lap = lap;
        r.collect_time = now;
        r.held[0] = count_in(world, k, spec_.large_pocket, nullptr);
        *s = int(passages_.size());
        passages_.push_back(r);
      }
    }
    auto record = [&](double x, auto&& count) {
      std::int64_t l = 0;
      if (!passed(x, &l)) return;
      int* s = slot(l);
      if (s && *s >= 0) count(passages_[*s], *s);
    };
    record(c.bridge, [&](PassageRecord& r, int) { r.held[1] = count_in(world, k, spec_.small_pocket, nullptr); });
    record(c.carry, [&](PassageRecord& r, int index) {
      std::vector<std::uint64_t> ids;
      r.held[2] = count_in(world, k, spec_.carry_pocket, &ids, false);
      mark_carried(ids, index);
      r.held[3] = 0;
    });
    // The passage this spoon was in when the sensors began has no record; what its cell carries came in a
    // spoon all the same (the fill drops potatoes onto spoons past the collecting count; a restart finds
    // seeds mid-passage), so its deliveries are not strays.
    if (std::int64_t l = 0; passed(c.carry, &l) && l == start_lap_[std::size_t(k)]) {
      int* s = slot(l);
      if (!s || *s < 0) {
        std::vector<std::uint64_t> ids;
        count_in(world, k, spec_.carry_pocket, &ids, false);
        mark_carried(ids, kPassageBeforeSensors);
      }
    }
    record(c.complete, [&](PassageRecord& r, int) {
      if (r.held[3] < 0) r.held[3] = 0;
      r.complete = true;
    });
  }
}

void MeteringSensors::sample(const World& world) {
  const ParticleState& p = world.particles();
  ActivitySample a;
  a.time = world.time();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (spec_.activity_zone.contains(p.position[i])) {
      ++a.count;
      a.mean_speed += p.velocity[i].norm();
      a.mean_angular_speed += p.angular_velocity[i].norm();
    }
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (spec_.bulk_density_zone.contains(p.position[i])) mass += world.model().templates[p.template_id[i]].mass;
  const Vec3 size = spec_.bulk_density_zone.hi - spec_.bulk_density_zone.lo;
  a.bulk_density = mass / (size.x() * size.y() * size.z());
  if (a.count > 0) {
    a.mean_speed /= a.count;
    a.mean_angular_speed /= a.count;
  }
  activity_.push_back(a);
  clearing_.push_back(ClearingSample{world.time(), clearing_entries_});
  clearing_entries_ = 0;

  LoadSample load;
  load.time = world.time();
  for (const PartState& part : world.parts()) {
    load.force.push_back(part.force);
    load.torque.push_back(part.torque);
  }
  // Power the spoons give the potatoes: minus the rate of work of the potatoes' forces on them (the twist's
  // origin is the part's position, about which the torque is summed).
  for (int index : device_.spoon_parts) {
    const PartState& part = world.parts()[index];
    load.drive_power -= part.force.dot(part.twist.linear) + part.torque.dot(part.twist.angular);
  }
  load.drive_torque = load.drive_power / device_.drive->drive_rate();
  loads_.push_back(std::move(load));
}

std::vector<int> MeteringSensors::observe(const World& world) {
  const double now = world.time();
  check_stages(world, previous_time_, now);
  previous_time_ = now;

  const ParticleState& p = world.particles();
  if (in_clearing_.size() < world.next_id()) in_clearing_.resize(world.next_id(), 0);
  std::vector<int> remove;
  const double g = world.model().gravity.norm();
  const double forward = device_.forward_speed();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const bool inside = spec_.clearing_zone.contains(x);
    if (inside && !in_clearing_[p.id[i]]) ++clearing_entries_;
    in_clearing_[p.id[i]] = inside;
    if (x.z() < spec_.outlet_z) {
      Delivery d;
      d.id = p.id[i];
      d.passage = d.id < carried_by_.size() ? carried_by_[d.id] : -1;
      d.time = now;
      d.position = x;
      d.velocity = p.velocity[i];
      // Ballistic fall to the ground; the machine (and this frame) moves forward at `forward`.
      const double h = x.z() - spec_.ground_z, vz = d.velocity.z();
      const double fall = g > 0.0 && h > 0.0 ? (vz + std::sqrt(vz * vz + 2.0 * g * h)) / g : 0.0;
      d.landing_time = now + fall;
      d.ground_x = forward * now + x.x() + (d.velocity.x() + forward) * fall;
      if (d.passage >= 0) ++passages_[d.passage].held[3];
      deliveries_.push_back(d);
      remove.push_back(int(i));
    } else if (!spec_.bounds.contains(x)) {
      ++lost_;
      remove.push_back(int(i));
    }
  }
  if (now + 1e-12 >= next_sample_) {
    sample(world);
    next_sample_ += spec_.sample_interval;
  }
  return remove;
}

std::vector<int> MeteringSensors::delivered_per_passage() const {
  std::vector<int> out;
  for (const PassageRecord& r : passages_)
    if (r.complete) out.push_back(r.held[3]);
  return out;
}

MissesByStage misses_by_stage(const std::vector<PassageRecord>& passages) {
  MissesByStage out;
  for (const PassageRecord& r : passages) {
    if (!r.complete || r.held[3] != 0) continue;
    if (r.held[0] == 0)
      ++out.collecting;
    else if (r.held[1] == 0)
      ++out.bridging;
    else if (r.held[2] == 0)
      ++out.carrying;
    else
      ++out.throwing;
  }
  return out;
}

}  // namespace spudsim
