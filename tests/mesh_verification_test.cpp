// Mesh-contact verification (src/verify/mesh_cases.cpp) and the merge rule for one contact seen
// through several triangles.
#include <gtest/gtest.h>

#include "verify/mesh_cases.h"

namespace spudsim {
namespace {

TEST(MeshVerification, AllCasesPass) {
  for (const CaseResult& r : mesh_contact_cases())
    EXPECT_TRUE(r.passed()) << r.name << ": " << r.quantity << " measured " << r.measured << " expected "
                            << r.expected << " error " << r.error() << " > " << r.tolerance;
}

TEST(MeshVerification, FinerCupMeshKeepsExactlyTheFourGenuineContacts) {
  for (int n : {1, 3, 10}) {
    const CupRecord r = sphere_in_pyramid_cup(n, 50.0);
    EXPECT_EQ(r.contacts, 4) << n << " subdivisions";
    EXPECT_NEAR(r.support_over_weight, 1.0, 0.005) << n << " subdivisions";
  }
}

}  // namespace
}  // namespace spudsim
