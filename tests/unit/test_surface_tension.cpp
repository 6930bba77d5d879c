// Surface-tension coefficient C from the lattice sum (MPS_SPEC.md section 5) and the surface
// energy of a flat lattice surface.
#include "mpsk/core/lattice.hpp"

#include <gtest/gtest.h>

namespace {

using mpsk::SurfacePotential;

TEST(SurfaceTension, CoefficientMatchesSpecLatticeValues) {
  const double sigma = 0.0728;
  for (const double l0 : {1.0, 2e-4}) {
    struct Row {
      int dim;
      double re, c; // C in sigma/l0^(4-d)... i.e. sigma/l0 (3D), sigma/l0^2 (2D)
    } rows[] = {{3, 3.1, 0.075592}, {3, 2.1, 1.872262}, {2, 3.1, 0.206242}, {2, 2.1, 3.741943}};
    for (const auto& r : rows) {
      const SurfacePotential pot{l0, r.re * l0};
      const double unit = sigma / (r.dim == 3 ? l0 : l0 * l0);
      EXPECT_NEAR(pot.coefficient(r.dim, sigma) / unit, r.c, 1e-6)
          << r.dim << "D re=" << r.re << " l0=" << l0;
    }
  }
}

TEST(SurfaceTension, PotentialHasItsMinimumAtL0AndVanishesAtRe) {
  const SurfacePotential pot{1.0, 3.1};
  EXPECT_DOUBLE_EQ(pot.value(3.1), 0.0);
  EXPECT_GT(pot.value(1.0), pot.value(0.9));
  EXPECT_GT(pot.value(1.0), pot.value(1.1)); // -C p(r) has its well at r = l0
}

} // namespace
