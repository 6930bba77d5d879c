// Crater probe on a synthetic particle set with a known crater depth.
#include "lattice_scene.hpp"
#include "mpsk/operators.hpp"
#include "mpsk/probes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace mpsk;

// A 2D pool 40 l0 wide and 20 l0 deep with a parabolic dent under x = 0, depth 6 l0 at the axis.
TEST(CraterProbe, MeasuresKnownDepth) {
  const double l0 = 0.001, depth = 6 * l0, half_width = 8 * l0;
  ParticleSeed s;
  s.dim = 2;
  for (int i = -20; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = (i + 0.5) * l0, z = (j + 0.5) * l0;
      const double top = 19.5 * l0;
      const double floor =
          std::abs(x) < half_width ? top - depth * (1 - x * x / (half_width * half_width)) : top;
      if (z > floor + 1e-12)
        continue;
      s.position.insert(s.position.end(), {x, z});
      s.velocity.insert(s.velocity.end(), {0.0, 0.0});
      s.type.push_back(Fluid);
    }
  Particles<2> p = Particles<2>::fromSeed(s);
  NeighbourSearch<2> search(test::boundingBox<2>(s, 4 * l0), 3.1 * l0);
  ASSERT_EQ(search.build(p.position, p.count), -1);
  const auto nd = latticeConstants(2, 2.1, l0);
  numberDensity(p, search.list(), Weight(nd.re, l0), p.number_density);
  markFreeSurface(p, 0.97 * nd.n0, search.list(), nd.re, 0);
  CraterProbeSettings cs;
  cs.axis = {0.0, 0.0, 0.0};
  cs.radius = 2 * l0;
  const CraterProbe<2> probe(cs, 19.5 * l0, 2.1, l0);
  const CraterSample c = probe.sample(p, search.list());
  ASSERT_TRUE(c.found);
  // The lattice resolves the floor to one spacing: the deepest particle under the axis sits
  // at the top minus the depth rounded down to the lattice.
  EXPECT_NEAR(c.depth, depth, 0.5 * l0 + 1e-12) << "measured " << c.depth / l0 << " l0";
  // Away from the dent the probe sees the undisturbed surface.
  cs.axis = {15.5 * l0, 0.0, 0.0};
  const CraterSample flat = CraterProbe<2>(cs, 19.5 * l0, 2.1, l0).sample(p, search.list());
  ASSERT_TRUE(flat.found);
  EXPECT_NEAR(flat.depth, 0.0, 1e-12);
}

} // namespace
