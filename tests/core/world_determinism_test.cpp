// The same model and initial state, stepped twice by the same binary, gives bit-identical state
// (Jolt's PhysicsDeterminismTests; spudsim builds with -ffp-contract=off and sorts contacts by key).
#include <gtest/gtest.h>

#include <cstring>

#include "core/timestep.h"
#include "verify/test_worlds.h"

namespace spudsim {
namespace {

std::unique_ptr<World> make_pile() { return make_tripod_pile(12); }

template <class T>
bool bit_identical(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(WorldDeterminism, TwoRunsAreBitIdentical) {
  auto pa = make_pile(), pb = make_pile();
  World &a = *pa, &b = *pb;
  for (int i = 0; i < 20000; ++i) {  // 0.4 s: the pile has landed
    a.step();
    b.step();
  }
  ASSERT_GT(a.contacts().sphere_sphere.size() + a.contacts().sphere_wall.size(), 10u);  // they did collide
  EXPECT_TRUE(bit_identical(a.particles().position, b.particles().position));
  EXPECT_TRUE(bit_identical(a.particles().velocity, b.particles().velocity));
  EXPECT_TRUE(bit_identical(a.particles().angular_momentum, b.particles().angular_momentum));
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    EXPECT_EQ(std::memcmp(&a.particles().orientation[i], &b.particles().orientation[i], sizeof(Quat)), 0);
}

TEST(WorldDeterminism, PileInBoxStaysInsideAndSettles) {
  auto pw = make_pile();
  World& w = *pw;
  for (int i = 0; i < 40000; ++i) w.step();  // 0.8 s
  double kinetic = 0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    const Vec3& x = w.particles().position[i];
    EXPECT_LT(std::abs(x.x()), 0.05);
    EXPECT_LT(std::abs(x.y()), 0.05);
    EXPECT_GT(x.z(), 0.0);
    kinetic += 0.5 * w.model().templates[0].mass * w.particles().velocity[i].squaredNorm();
  }
  EXPECT_LT(kinetic, 1e-4);  // J: settled (it started with about 2e-2 J of potential energy above rest)
}

TEST(Timestep, RayleighTimeAndRefusal) {
  const Material potato{"potato", 1048.0, 1.336e6, 0.57};
  const double tr = rayleigh_time(potato, 0.021);
  // pi r sqrt(rho/G) / (0.1631 nu + 0.8766) = 1.8e-3 s for the paper's potato and a 21 mm sphere.
  EXPECT_NEAR(tr, M_PI * 0.021 * std::sqrt(1048.0 / 1.336e6) / (0.1631 * 0.57 + 0.8766), 1e-15);
  EXPECT_NO_THROW(check_timestep(1.11e-4, tr));
  try {
    check_timestep(1e-3, tr);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Rayleigh time"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spudsim
