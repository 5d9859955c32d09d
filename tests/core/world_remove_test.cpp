// Removing clumps (a sink, as LIGGGHTS delete_atoms) leaves the others' motion untouched: their contacts
// keep their order and tangential histories, so the run goes on bit for bit as if nothing had happened.
#include <gtest/gtest.h>

#include <cstring>

#include "verify/test_worlds.h"

namespace spudsim {
namespace {

// Twelve tripods falling into a box, and (as clump 5) one far outside it that touches nothing.
std::unique_ptr<World> make_pile_with_stray() { return make_tripod_pile(13, 5); }

TEST(WorldRemove, RemovingAClumpThatTouchesNothingChangesNoOtherBit) {
  auto pa = make_pile_with_stray(), pb = make_pile_with_stray();
  World &a = *pa, &b = *pb;
  for (int i = 0; i < 20000; ++i) {
    if (i == 15000) {
      ASSERT_GT(b.history().pairs.size() + b.history().walls.size(), 5u);  // histories exist to keep
      const std::size_t pairs = b.history().pairs.size(), walls = b.history().walls.size();
      b.remove_clumps({5});
      EXPECT_EQ(b.history().pairs.size(), pairs);
      EXPECT_EQ(b.history().walls.size(), walls);
    }
    a.step();
    b.step();
  }
  ASSERT_EQ(b.particles().size(), 12u);
  for (std::size_t i = 0, j = 0; i < a.particles().size(); ++i) {
    if (i == 5) continue;
    EXPECT_EQ(a.particles().id[i], b.particles().id[j]);
    EXPECT_EQ(std::memcmp(&a.particles().position[i], &b.particles().position[j], sizeof(Vec3)), 0) << i;
    EXPECT_EQ(std::memcmp(&a.particles().angular_momentum[i], &b.particles().angular_momentum[j], sizeof(Vec3)), 0)
        << i;
    ++j;
  }
}

TEST(WorldRemove, RemovingATouchingClumpDropsItsContactsAndKeepsTheRest) {
  auto pw = make_pile_with_stray();
  World& w = *pw;
  for (int i = 0; i < 20000; ++i) w.step();
  // Remove the clump on the box floor that also touches another clump.
  int low = -1;
  for (const auto& h : w.history().pairs) {
    const int c = w.spheres().body[h.key >> 32];
    for (const auto& wall : w.history().walls)
      if (w.spheres().body[wall.key >> 32] == c) low = c;
    if (low >= 0) break;
  }
  ASSERT_GE(low, 0);
  const int first = w.spheres().first_sphere[low], last = w.spheres().first_sphere[low + 1];
  auto touches = [&](std::uint64_t key) {
    const int s = int(key >> 32);
    return s >= first && s < last;
  };
  std::size_t pairs_without = 0, walls_without = 0;
  for (const auto& h : w.history().pairs)
    if (!touches(h.key) && !(int(h.key & 0xffffffffu) >= first && int(h.key & 0xffffffffu) < last)) {
      ++pairs_without;
    }
  for (const auto& h : w.history().walls)
    if (!touches(h.key)) ++walls_without;
  ASSERT_LT(walls_without, w.history().walls.size());
  const std::uint64_t next_id = w.particles().id[low + 1];
  w.remove_clumps({low, low});
  EXPECT_EQ(w.particles().size(), 12u);
  EXPECT_EQ(w.particles().id[low], next_id);
  EXPECT_EQ(w.history().pairs.size(), pairs_without);
  EXPECT_EQ(w.history().walls.size(), walls_without);
  EXPECT_EQ(w.spheres().first_sphere.back(), int(w.spheres().size()));
  for (int i = 0; i < 2000; ++i) w.step();  // and the pile goes on without it
  for (const Vec3& x : w.particles().position) {
    if (x.x() < 5.0) {
      EXPECT_GT(x.z(), 0.0);
    }
  }
  EXPECT_THROW(w.remove_clumps({99}), std::out_of_range);
}

}  // namespace
}  // namespace spudsim
