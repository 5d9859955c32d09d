#include "core/world.h"

#include <chrono>
#include <stdexcept>

#include "core/integrator.h"
#include "core/timestep.h"

namespace spudsim {

World::World(Model model)
    : model_(std::move(model)),
      pair_table_(make_pair_table(model_.materials)),
      rayleigh_time_(spudsim::rayleigh_time(model_.materials, model_.templates)),
      collision_(model_.broadphase_margin) {
  check_timestep(model_.dt, rayleigh_time_, model_.max_rayleigh_fraction);
  for (const KinematicPart& part : model_.parts) {
    if (!part.motion) throw std::invalid_argument("part '" + part.name + "' has no motion");
    collision_.add_part(part.mesh);
    part_states_.emplace_back();
  }
  spheres_.first_sphere.push_back(0);
  move_parts();
}

int World::add_clump(const ClumpInit& init) {
  if (init.template_id < 0 || std::size_t(init.template_id) >= model_.templates.size())
    throw std::out_of_range("add_clump: no template " + std::to_string(init.template_id));
  const ClumpTemplate& t = model_.templates[init.template_id];
  const Quat q = init.pose.orientation.normalized();
  particles_.template_id.push_back(init.template_id);
  particles_.id.push_back(next_id_++);
  particles_.position.push_back(init.pose.position);
  particles_.orientation.push_back(q);
  particles_.velocity.push_back(init.velocity);
  particles_.angular_momentum.push_back(angular_momentum_from_velocity(t, q, init.angular_velocity));
  particles_.angular_velocity.push_back(init.angular_velocity);
  particles_.force.push_back(Vec3::Zero());
  particles_.torque.push_back(Vec3::Zero());
  particles_.rolling_torque.push_back(Vec3::Zero());
  particles_.rolling_resistance.push_back(0.0);
  const int clump = int(particles_.size()) - 1;
  for (const Sphere& s : t.spheres) {
    spheres_.body.push_back(clump);
    spheres_.radius.push_back(s.radius);
    spheres_.centre.push_back(init.pose.position + q * s.centre);
  }
  spheres_.first_sphere.push_back(int(spheres_.size()));
  collision_.add_clump(t, init.template_id);
  return clump;
}

void World::set_clock(double time, std::uint64_t step_count) {
  time_ = time;
  step_count_ = step_count;
  move_parts();
}

void World::step() {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  update_sphere_centres();
  const auto t1 = Clock::now();
  collision_.detect(particles_, spheres_, model_.templates, part_states_, contacts_);   // Bullet + spheres
  const auto t2 = Clock::now();
  compute_contact_forces({model_.templates, model_.parts, pair_table_, model_.contact, model_.gravity, model_.dt},
                         contacts_, spheres_, particles_, part_states_, history_);    // Eqs 1-15
  const auto t3 = Clock::now();
  integrate_clumps(model_.templates, model_.dt, particles_);                          // Eqs 8-9
  ++step_count_;
  time_ = double(step_count_) * model_.dt;   // no drift from summing dt
  move_parts();                                                                       // poses at the new time
  const auto t4 = Clock::now();
  const auto seconds = [](auto d) { return std::chrono::duration<double>(d).count(); };
  stage_times_.kinematics += seconds(t1 - t0);
  stage_times_.collision += seconds(t2 - t1);
  stage_times_.contact_law += seconds(t3 - t2);
  stage_times_.integration += seconds(t4 - t3);
}

void World::move_parts() {
  for (std::size_t i = 0; i < model_.parts.size(); ++i) {
    part_states_[i].pose = model_.parts[i].motion->pose_at(time_);
    part_states_[i].twist = model_.parts[i].motion->twist_at(time_);
  }
}

void World::update_sphere_centres() {
  for (std::size_t c = 0; c < particles_.size(); ++c) {
    const ClumpTemplate& t = model_.templates[particles_.template_id[c]];
    const Eigen::Matrix3d R = particles_.orientation[c].toRotationMatrix();
    int s = spheres_.first_sphere[c];
    for (const Sphere& sphere : t.spheres) spheres_.centre[s++] = particles_.position[c] + R * sphere.centre;
  }
}

}  // namespace spudsim
