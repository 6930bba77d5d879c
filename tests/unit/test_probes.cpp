// Crater probe on a synthetic particle set with a known crater depth.
#include "lattice_scene.hpp"
#include "mpsk/core/operators.hpp"
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/probes/crater_probe.hpp"
#include "mpsk/probes/probe.hpp"
#include "mpsk/scene/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace mpsk;

enum class Flaw {
  None,
  Vacancy, // the particle 3 l0 under the floor on the axis is missing (a void in the liquid)
  Bubble,  // a void 5 l0 wide and 4 l0 tall, 3 l0 under the floor (air trapped under a roof)
  Tube,    // a slot 2 l0 wide from the floor 6 l0 down (an under-resolved wake)
};

// A 2D pool 40 l0 wide and 20 l0 deep with a parabolic dent under x = 0, depth 6 l0 at the axis,
// and one flaw under the floor.
ParticleSeed dentedPool(double l0, double depth, double half_width, Flaw flaw) {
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
      const double below = top - depth - z; // depth under the floor on the axis
      if (flaw == Flaw::Vacancy && i == 0 && std::abs(below - 3 * l0) < 0.6 * l0)
        continue;
      if (flaw == Flaw::Bubble && std::abs(x) < 2.6 * l0 && below > 2.9 * l0 && below < 7.1 * l0)
        continue;
      if (flaw == Flaw::Tube && std::abs(x) < 1.1 * l0 && below > 0.1 * l0 && below < 6.1 * l0)
        continue;
      s.position.insert(s.position.end(), {x, z});
      s.velocity.insert(s.velocity.end(), {0.0, 0.0});
      s.type.push_back(Fluid);
    }
  return s;
}

struct ProbedPool {
  ParticleSeed seed;
  Particles<2> p;
  NeighbourSearch<2> search;
  ProbedPool(ParticleSeed s, double l0)
      : seed(std::move(s)), p(Particles<2>::fromSeed(seed)),
        search(test::boundingBox<2>(seed, 4 * l0), 3.1 * l0) {
    EXPECT_EQ(search.build(p.position, p.count), -1);
    const auto nd = latticeConstants(2, 2.1, l0);
    numberDensity(p, search.list(), Weight(nd.re, l0), p.number_density);
    markFreeSurface(p, 0.97 * nd.n0, search.list(), nd.re, 0);
  }
};

TEST(CraterProbe, MeasuresKnownDepth) {
  const double l0 = 0.001, depth = 6 * l0;
  ProbedPool pool(dentedPool(l0, depth, 8 * l0, Flaw::None), l0);
  auto& p = pool.p;
  auto& search = pool.search;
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
  // No surface under an axis beside the pool: no floor, and NaN (not a huge number) in the CSV.
  cs.axis = {40.0 * l0, 0.0, 0.0};
  const CraterSample none = CraterProbe<2>(cs, 19.5 * l0, 2.1, l0).sample(p, search.list());
  EXPECT_FALSE(none.found);
  EXPECT_TRUE(std::isnan(none.depth) && std::isnan(none.z_min));
}

// A void under the floor (its lower rim is flagged free surface and faces up) is not the
// crater floor: the liquid above it covers it.
TEST(CraterProbe, IgnoresAVoidUnderTheFloor) {
  const double l0 = 0.001, depth = 6 * l0;
  ProbedPool pool(dentedPool(l0, depth, 8 * l0, Flaw::Vacancy), l0);
  CraterProbeSettings cs;
  cs.axis = {0.0, 0.0, 0.0};
  cs.radius = 2 * l0;
  const CraterSample c = CraterProbe<2>(cs, 19.5 * l0, 2.1, l0).sample(pool.p, pool.search.list());
  ASSERT_TRUE(c.found);
  EXPECT_NEAR(c.depth, depth, 0.5 * l0 + 1e-12) << "measured " << c.depth / l0 << " l0";
}

// Air trapped under a roof of liquid wider and taller than the number-density radius, and a
// slot too narrow to hold air, both deeper than the floor: the floor must be open to the air.
TEST(CraterProbe, IgnoresATrappedBubbleAndANarrowTube) {
  const double l0 = 0.001, depth = 6 * l0;
  CraterProbeSettings cs;
  cs.axis = {0.0, 0.0, 0.0};
  cs.radius = 2 * l0;
  for (Flaw flaw : {Flaw::Bubble, Flaw::Tube}) {
    ProbedPool pool(dentedPool(l0, depth, 8 * l0, flaw), l0);
    const CraterSample c =
        CraterProbe<2>(cs, 19.5 * l0, 2.1, l0).sample(pool.p, pool.search.list());
    ASSERT_TRUE(c.found);
    EXPECT_NEAR(c.depth, depth, 0.5 * l0 + 1e-12)
        << (flaw == Flaw::Bubble ? "bubble" : "tube") << ": measured " << c.depth / l0 << " l0";
  }
}

// A drop falling onto the pool is above the initial level: it does not hide the pool's surface.
TEST(CraterProbe, DropAboveThePoolDoesNotHideIt) {
  const double l0 = 0.001;
  ParticleSeed seed = dentedPool(l0, 0.0, 8 * l0, Flaw::None);
  for (int i = -3; i < 3; ++i)
    for (int j = 0; j < 6; ++j) {
      seed.position.insert(seed.position.end(), {(i + 0.5) * l0, (30.5 + j) * l0});
      seed.velocity.insert(seed.velocity.end(), {0.0, -1.0});
      seed.type.push_back(Fluid);
    }
  ProbedPool pool(seed, l0);
  CraterProbeSettings cs;
  cs.axis = {0.0, 0.0, 0.0};
  cs.radius = 2 * l0;
  const CraterSample c = CraterProbe<2>(cs, 19.5 * l0, 2.1, l0).sample(pool.p, pool.search.list());
  ASSERT_TRUE(c.found);
  EXPECT_NEAR(c.depth, 0.0, 1e-12);
}

// The probe registry makes what the deck asks for: the energies always, the crater with
// [probes.crater], each with its file and columns.
const char* moving_block = R"(
[simulation]
dim = 2
l0 = 0.01
dt = 1e-3
end_time = 1.0
[effects]
gravity = [0.0, -9.81]
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0]
max = [0.2, 0.1]
velocity = [1.0, 0.0]
)";

TEST(Probes, TheDeckMakesOnlyTheProbesItAsksFor) {
  const Deck plain = parseDeck(moving_block, "block.toml");
  const auto made = makeProbes<2>(plain);
  ASSERT_EQ(made.size(), 1u);
  EXPECT_EQ(made[0]->file(), "probes.csv");
  EXPECT_EQ(made[0]->columns(),
            (std::vector<std::string>{"kinetic_energy", "potential_energy", "max_speed"}));
  const Deck crater =
      parseDeck(std::string(moving_block) + "[probes.crater]\naxis = [0.1]\n", "block.toml");
  const auto both = makeProbes<2>(crater);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[1]->file(), "crater.csv");
  EXPECT_EQ(both[1]->columns(), (std::vector<std::string>{"crater_depth", "crater_floor_z",
                                                          "kinetic_energy_below_surface",
                                                          "kinetic_energy_above_surface"}));
  EXPECT_NE(describeProbes(crater).find("crater(axis 0.1"), std::string::npos)
      << describeProbes(crater);
}

// A block of 20 x 10 particles of mass rho l0^2 = 0.1 kg moving at 1 m/s, centres at
// z = (k + 1/2) l0, k = 0..9: kinetic energy N m u^2 / 2 = 10 J, potential energy
// m g sum z = 0.1 kg * 9.81 m/s^2 * 20 * 0.5 m = 9.81 J, largest speed 1 m/s.
TEST(Probes, EnergiesOfAMovingBlockAreTheAnalyticSums) {
  const Deck deck = parseDeck(moving_block, "block.toml");
  Simulation<2> sim(deck, buildParticles(deck));
  ASSERT_EQ(sim.particles().countOfType(Fluid), 200);
  auto probes = makeProbes<2>(deck);
  const std::vector<double> row = probes[0]->row(sim);
  ASSERT_EQ(row.size(), 3u);
  EXPECT_NEAR(row[0], 10.0, 1e-12);
  EXPECT_NEAR(row[1], 9.81, 1e-12);
  EXPECT_DOUBLE_EQ(row[2], 1.0);
}

// The same block split at z = 0.05 m: rows k = 0..4 (100 particles, 0.05 J each) lie below,
// k = 5..9 above; a split above the block leaves none over it.
TEST(Probes, KineticEnergySplitsAtAHeightIntoTheAnalyticSums) {
  const Deck deck = parseDeck(moving_block, "block.toml");
  Simulation<2> sim(deck, buildParticles(deck));
  const double mass = deck.density * deck.l0 * deck.l0;
  const KineticEnergySplit half = kineticEnergyBelowAndAbove(sim.particles(), mass, 0.05);
  EXPECT_NEAR(half.below, 5.0, 1e-12);
  EXPECT_NEAR(half.above, 5.0, 1e-12);
  const KineticEnergySplit over = kineticEnergyBelowAndAbove(sim.particles(), mass, 0.2);
  EXPECT_NEAR(over.below, 10.0, 1e-12);
  EXPECT_EQ(over.above, 0.0);
}

// A pool of ten particles of mass m, nine drifting sideways at 0.1 m/s and one sinking at 0.3 m/s,
// one of them risen to 0.9 m, and a drop of three falling at 2 m/s from 1.0-1.2 m: the falling
// fluid is the drop (faster down than half of 2 m/s), 3 m 2^2 / 2 = 6 m; the pool keeps the
// sinking and the risen particle, 9 m 0.1^2 / 2 + m 0.3^2 / 2 = 0.09 m; the drop's lowest is 1.0.
TEST(Probes, FallingFluidIsTheDropAndThePoolTheRest) {
  ParticleSeed s;
  s.dim = 2;
  const auto add = [&](double x, double z, double ux, double uz) {
    s.position.insert(s.position.end(), {x, z});
    s.velocity.insert(s.velocity.end(), {ux, uz});
    s.type.push_back(Fluid);
  };
  for (int i = 0; i < 9; ++i)
    add(0.1 * i, i == 4 ? 0.9 : 0.0, 0.1, 0.0);
  add(0.95, 0.0, 0.0, -0.3);
  for (int k = 0; k < 3; ++k)
    add(0.5, 1.0 + 0.1 * k, 0.0, -2.0);
  s.position.insert(s.position.end(), {0.0, 2.0}); // a wall particle moving down is no fluid
  s.velocity.insert(s.velocity.end(), {0.0, -5.0});
  s.type.push_back(Wall);
  const Particles<2> p = Particles<2>::fromSeed(s);
  const double m = 0.5;
  EXPECT_DOUBLE_EQ(fastestDownwardSpeed(p), 2.0);
  const FallingFluid f = fallingFluid(p, m, 1.0);
  EXPECT_NEAR(f.falling_kinetic, 6.0 * m, 1e-12);
  EXPECT_NEAR(f.pool_kinetic, 0.09 * m, 1e-12);
  EXPECT_DOUBLE_EQ(f.lowest, 1.0);
  const FallingFluid none = fallingFluid(p, m, 3.0);
  EXPECT_EQ(none.falling_kinetic, 0.0);
  EXPECT_TRUE(std::isinf(none.lowest));
}

} // namespace
