// The boundary interface: the deck's boundaries are made from the deck alone, and the step applies
// a boundary's particle changes (removed, added) to every per-particle array it holds, the
// pressure source's history included, so that a boundary never needs to know them.
#include "mpsk/boundary/boundary.hpp"
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/pressure/pressure_source.hpp"
#include "mpsk/scene/geometry.hpp"
#include "mpsk/stepping/simulation.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace mpsk;

const char* pool = R"(
[simulation]
dim = 2
l0 = 0.01
dt = 1e-3
end_time = 1.0
[effects]
gravity = [0.0, -9.81]
[pressure]
source = "kondo2011"
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0]
max = [0.2, 0.1]
[[geometry.tank]]
min = [0.0, 0.0]
max = [0.2, 0.4]
)";

std::vector<std::string> names(const Deck& d) {
  std::vector<std::string> made;
  for (const auto& b : makeBoundaries<2>(d))
    made.push_back(b->name());
  return made;
}

TEST(Boundaries, TheDeckMakesOnlyTheBoundariesItAsksFor) {
  const Deck tank = parseDeck(pool, "pool.toml");
  EXPECT_EQ(names(tank), std::vector<std::string>{"tank_walls"});
  EXPECT_EQ(describeBoundaries(tank), "tank_walls(1 tank)");
  const Deck free_fall =
      parseDeck(pool, "pool.toml",
                {"simulation.leave_domain=\"remove\"", "simulation.domain_min=[-0.1, -0.1]",
                 "simulation.domain_max=[0.3, 0.5]"});
  EXPECT_EQ(names(free_fall), (std::vector<std::string>{"outflow", "tank_walls"}));
  EXPECT_EQ(describeBoundaries(parseDeck(R"(
[simulation]
dim = 2
l0 = 0.01
dt = 1e-3
end_time = 1.0
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0]
max = [0.2, 0.1]
)",
                                         "bare.toml")),
            "none");
}

// An inflow stand-in: one fluid particle a step at rest on a row high above the pool.
class Dropper final : public Boundary<2> {
public:
  const char* name() const override { return "dropper"; }
  unsigned hooks() const override { return Adds; }
  int entering(Particles<2>& p, const Box<2>&) override {
    const int i = p.count;
    p.reserve(i + 1);
    // What the boundary does not write is zero (its pressure is the solver's first guess).
    EXPECT_EQ(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.pressure)(i), 0.0);
    EXPECT_EQ(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.free_surface)(i), 0);
    auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.position);
    auto hu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.velocity);
    auto ht = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.type);
    hx(i, 0) = 0.02 + 0.03 * dropped;
    hx(i, 1) = height;
    hu(i, 0) = hu(i, 1) = 0.0;
    ht(i) = Fluid;
    Kokkos::deep_copy(p.position, hx);
    Kokkos::deep_copy(p.velocity, hu);
    Kokkos::deep_copy(p.type, ht);
    p.count = p.owned = i + 1;
    ++dropped;
    return 1;
  }
  static constexpr double height = 0.35;
  int dropped = 0;
};

TEST(Boundaries, ParticlesABoundaryAddsJoinEveryArrayAndFallFreely) {
  const Deck deck = parseDeck(pool, "pool.toml");
  Simulation<2> sim(deck, buildParticles(deck));
  sim.step(); // Kondo's source has a history from here on
  const int before = sim.particles().count;
  auto dropper = std::make_unique<Dropper>();
  Dropper* d = dropper.get();
  sim.addBoundary(std::move(dropper));
  const auto& kondo = dynamic_cast<const KondoSource&>(sim.pressureSource());
  const int steps = 4;
  for (int s = 0; s < steps; ++s) {
    // A pool particle's history must survive an addition: n^{k-1} of the next step is n^k now.
    const double pool_nk =
        Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kondo.current())(0);
    sim.step();
    EXPECT_EQ(sim.particles().count, before + s + 1);
    const auto prev = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kondo.previous());
    EXPECT_EQ(prev(0), pool_nk) << "step " << s;
    // The newest particle enters with the lattice's history, n^{k-1} = n0.
    EXPECT_DOUBLE_EQ(prev(sim.particles().count - 1), sim.numberDensityConstants().n0);
  }
  EXPECT_EQ(d->dropped, steps);
  // An isolated particle is a free surface (p = 0, no neighbours): it falls as the explicit
  // update integrates, u += g dt then x += u dt, so after m steps it is g dt^2 m (m + 1) / 2 lower.
  const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.particles().position);
  const double g = 9.81, dt = deck.dt;
  for (int k = 0; k < steps; ++k) {
    const int m = steps - k; // steps taken since particle k entered
    EXPECT_DOUBLE_EQ(x(before + k, 0), 0.02 + 0.03 * k);
    EXPECT_NEAR(x(before + k, 1), Dropper::height - g * dt * dt * m * (m + 1) / 2.0, 1e-12);
  }
}

} // namespace
