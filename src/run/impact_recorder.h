#pragma once
// The impacts each clump receives, for bruising (EDEM's "collision" statistics, LIGGGHTS has none built in).
//
// An impact is a contact between two clumps, or between a clump and a part, that begins this step: no
// sphere of the one touched the other the step before. Its energy is the kinetic energy of the normal
// approach in the pair's centre-of-mass frame,
//     E = 1/2 m* v_n^2,   m* = m_a m_b / (m_a + m_b)   (m* = m_a against a part, of infinite mass),
// with v_n the normal approach speed at the first touching sphere pair (the contact point's velocities,
// spin included) as they were when the step began: the contact was found from that state, and the
// velocities after the step already hold one step of its force. That is the energy the contact must store and in part dissipate, the quantity drop tests
// relate to bruising; both clumps of a pair are credited it. Why onsets, not the contact's work: a bruise
// follows from the impact's peak, which onset energy bounds, while work summed over a resting contact
// grows with time and says nothing about damage.
//
// A contact that begins at a normal approach below `speed_floor` is a clump settling or rolling onto a
// new sphere pair, not an impact: it is not counted. Reads the World after a step, never changes it; keys
// are persistent ids, so sinks that remove clumps do not disturb it.
#include <cstdint>
#include <vector>

#include "core/world.h"
#include "io/impact_results.h"

namespace spudsim {

class ImpactRecorder {
 public:
  // speed_floor in m/s (>= 0; throws std::invalid_argument otherwise).
  explicit ImpactRecorder(double speed_floor);

  // Call before each World::step(): keeps the velocities the step's contacts will be judged by.
  void before_step(const World& world);
  // Reads the contacts the World's last step found and credits the impacts that began in it. Without a
  // before_step() since the last observe(), the velocities after the step are used.
  void observe(const World& world);

  // Every clump seen in contact so far (removed clumps kept), in id order.
  std::vector<ImpactTotals> totals() const;
  // What the results file and summary.json record: the totals and the floor they were counted above.
  ImpactReport report() const { return {speed_floor_, totals()}; }
  double speed_floor() const { return speed_floor_; }

 private:
  ImpactTotals& totals_of(std::uint64_t id);
  void credit(std::uint64_t id, double energy, double speed, bool against_part);

  double speed_floor_;
  bool have_before_ = false;
  std::vector<Vec3> velocity_, angular_velocity_;  // per clump, when the step began
  std::vector<Twist> part_twist_;                  // per part
  // Sorted keys of the pairs in contact after the previous step: the lower clump id in the high 32 bits,
  // the other clump's id or 0xffffffff - part index in the low 32 (ids of a run stay far below 2^32).
  std::vector<std::uint64_t> touching_;
  std::vector<std::uint64_t> now_;                             // this step's keys (buffer)
  std::vector<std::pair<std::uint64_t, std::uint32_t>> seen_;  // (key, contact) per sphere contact (buffer)
  std::vector<ImpactTotals> by_id_;                            // sorted by id
};

}  // namespace spudsim
