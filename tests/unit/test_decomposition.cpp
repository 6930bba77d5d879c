// Slab layouts of the domain decomposition (MPI builds), on seeds with known answers.
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/parallel/halo.hpp"
#include "mpsk/parallel/runtime.hpp"
#include "mpsk/scene/geometry.hpp"
#include "mpsk/scene/slab_start.hpp"

#include <gtest/gtest.h>
#include <mpi.h>
#if defined(OPEN_MPI) && __has_include(<mpi-ext.h>)
#include <mpi-ext.h> // MPIX_CUDA_AWARE_SUPPORT
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <set>
#include <stdexcept>

namespace mpsk {
namespace {

// An nx x ny lattice of spacing 1 (2D), cell centres at 0.5, 1.5, ...
ParticleSeed lattice(int nx, int ny) {
  ParticleSeed s;
  s.dim = 2;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      s.position.insert(s.position.end(), {i + 0.5, j + 0.5});
      s.velocity.insert(s.velocity.end(), {0.0, 0.0});
      s.type.push_back(0);
    }
  return s;
}

std::array<Vec3, 2> box(double x, double y) {
  return {Vec3{0.0, 0.0, 0.0}, Vec3{x, y, 0.0}};
}

// Every particle of the seed lies in exactly one slab, and each slab holds `each`.
void expectEveryParticleInOneSlab(const ParticleSeed& seed, const SlabLayout& s, std::size_t each) {
  std::set<int> seen;
  for (int r = 0; r + 1 < int(s.cuts.size()); ++r) {
    std::vector<int> ids;
    EXPECT_EQ(slabSeed(seed, s, r, ids).count(), each) << r;
    for (int id : ids)
      EXPECT_TRUE(seen.insert(id).second) << id;
  }
  EXPECT_EQ(seen.size(), seed.count());
}

// A 40 x 10 strip on 4 ranks: cut across its length (fewest ghosts), 100 particles each, cuts
// between lattice planes, each particle in exactly one slab.
TEST(Decomposition, SlabsCutTheAxisWithTheFewestGhostsAtQuantiles) {
  const ParticleSeed seed = lattice(40, 10);
  const SlabLayout s = chooseSlabs(seed, 4, box(40, 10), {false, false, false}, 3.0);
  EXPECT_EQ(s.axis, 0);
  ASSERT_EQ(s.cuts.size(), 5u);
  EXPECT_DOUBLE_EQ(s.cuts[1], 10.0);
  EXPECT_DOUBLE_EQ(s.cuts[2], 20.0);
  EXPECT_DOUBLE_EQ(s.cuts[3], 30.0);
  const auto counts = slabCounts(seed, s);
  for (int r = 0; r < 4; ++r) {
    EXPECT_EQ(counts[r][0], 100) << r;
    // Ghosts: 3 columns of 10 from each neighbour.
    EXPECT_EQ(counts[r][1], (r == 0 || r == 3) ? 30 : 60) << r;
  }
  expectEveryParticleInOneSlab(seed, s, 100);
}

// The same strip standing upright is cut along y. A periodic axis is cut into a ring only where
// that copies fewer ghosts (its end slabs have two faces), or when asked; a scene periodic along
// every axis is still cut.
TEST(Decomposition, SlabsFollowTheLongSideAndPreferOpenAxes) {
  const ParticleSeed upright = [] {
    ParticleSeed s = lattice(40, 10);
    for (std::size_t i = 0; i < s.count(); ++i)
      std::swap(s.position[2 * i], s.position[2 * i + 1]);
    return s;
  }();
  EXPECT_EQ(chooseSlabs(upright, 4, box(10, 40), {false, false, false}, 3.0).axis, 1);
  const SlabLayout square = chooseSlabs(lattice(40, 40), 2, box(40, 40), {true, false, false}, 3.0);
  EXPECT_EQ(square.axis, 1);
  EXPECT_FALSE(square.ring);
  const SlabLayout asked =
      chooseSlabs(lattice(40, 40), 2, box(40, 40), {true, false, false}, 3.0, 0);
  EXPECT_EQ(asked.axis, 0);
  EXPECT_TRUE(asked.ring);
  const SlabLayout all = chooseSlabs(lattice(40, 10), 4, box(40, 10), {true, true, false}, 3.0);
  EXPECT_EQ(all.axis, 0);
  EXPECT_TRUE(all.ring);
}

// A periodic strip cut into a ring of 4: the outer cuts are the domain's faces, every slab has
// ghosts from both neighbours (the first and the last border each other), and every particle is
// in exactly one slab.
TEST(Decomposition, RingOfSlabsWrapsTheGhostsAroundAPeriodicAxis) {
  const ParticleSeed seed = lattice(40, 10);
  const SlabLayout s = chooseSlabs(seed, 4, box(40, 10), {true, false, false}, 3.0, 0);
  EXPECT_TRUE(s.ring);
  ASSERT_EQ(s.cuts.size(), 5u);
  EXPECT_DOUBLE_EQ(s.cuts[0], 0.0);
  EXPECT_DOUBLE_EQ(s.cuts[2], 20.0);
  EXPECT_DOUBLE_EQ(s.cuts[4], 40.0);
  const auto counts = slabCounts(seed, s);
  for (int r = 0; r < 4; ++r) {
    EXPECT_EQ(counts[r][0], 100) << r;
    EXPECT_EQ(counts[r][1], 60) << r; // 3 columns of 10 from each side
  }
  expectEveryParticleInOneSlab(seed, s, 100);
  EXPECT_EQ(describe(s), "4 slabs along x, cut at 10, 20, 30 m, a ring (x is periodic)");
  // What `mpsk check` sizes each rank's memory by: its owned and ghost particles (all fluid
  // here), and the stretch it bins: its slab and two halos each side, the whole axis for the
  // ring's end slabs, whose ghosts lie at both ends of it.
  const auto held = slabScenes(seed, s);
  for (int r = 0; r < 4; ++r) {
    EXPECT_EQ(held[r].fluid, counts[r][0] + counts[r][1]) << r;
    EXPECT_EQ(held[r].total(), held[r].fluid) << r;
    const double lo = r == 0 || r == 3 ? 0.0 : 10.0 * r - 6.0;
    EXPECT_DOUBLE_EQ(slabBinned(s, r, box(40, 10))[0][0], lo) << r;
    EXPECT_DOUBLE_EQ(slabBinned(s, r, box(40, 10))[1][0], r == 0 || r == 3 ? 40.0 : lo + 22.0) << r;
  }
  const SlabLayout row = chooseSlabs(seed, 4, box(40, 10), {false, false, false}, 3.0, 0);
  EXPECT_DOUBLE_EQ(slabBinned(row, 1, box(40, 10))[0][0], 4.0);
  EXPECT_DOUBLE_EQ(slabBinned(row, 1, box(40, 10))[1][0], 26.0);
  EXPECT_DOUBLE_EQ(slabBinned(row, 0, box(40, 10))[0][0], 0.0);
}

// Between one and two halos thick, a slab's middle particles are ghosts of both neighbours; a
// ring of two must be two halos thick, or such a particle would reach its one neighbour twice.
TEST(Decomposition, ThinSlabsSendTheirMiddleBothWaysAndRingsOfTwoNeedTwoHalos) {
  const ParticleSeed seed = lattice(20, 10);
  const SlabLayout row = chooseSlabs(seed, 4, box(20, 10), {false, false, false}, 3.0, 0);
  const auto counts = slabCounts(seed, row); // slabs of 5: columns 2 of each inner one go twice
  EXPECT_EQ(counts[1][1], 30 + 30);
  EXPECT_EQ(counts[0][1], 30);
  try {
    chooseSlabs(lattice(10, 10), 2, box(10, 10), {true, false, false}, 3.0, 0);
    FAIL() << "expected a DeckError";
  } catch (const DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("thinner than twice the neighbour cutoff"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--slab-axis"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(chooseSlabs(lattice(12, 10), 2, box(12, 10), {true, false, false}, 3.0, 0).ring);
}

// --slab-axis names an axis of the deck's dimension, or auto.
TEST(Decomposition, SlabAxisNamesAnAxisOfTheScene) {
  EXPECT_EQ(slabAxisNamed("auto", 2), -1);
  EXPECT_EQ(slabAxisNamed("y", 2), 1);
  EXPECT_EQ(slabAxisNamed("z", 3), 2);
  try {
    slabAxisNamed("z", 2);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"z\": expected \"x\", \"y\", or \"auto\""),
              std::string::npos)
        << e.what();
  }
}

// Slabs thinner than the halo would need ghosts from beyond the neighbour: refused, with the
// thickness that was possible.
TEST(Decomposition, SlabsThinnerThanTheHaloAreRefused) {
  try {
    chooseSlabs(lattice(8, 8), 4, box(8, 8), {false, false, false}, 3.0);
    FAIL() << "expected a DeckError";
  } catch (const DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("thinner than the neighbour cutoff"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("run on fewer ranks"), std::string::npos) << e.what();
  }
}

// Uniformly random particles in a 20 x 10 box, the same on every rank (seeded alike).
ParticleSeed scattered(int n, unsigned seed_value) {
  std::mt19937 random(seed_value);
  std::uniform_real_distribution<double> x(0.0, 20.0), y(0.0, 10.0);
  ParticleSeed s;
  s.dim = 2;
  for (int i = 0; i < n; ++i) {
    s.position.insert(s.position.end(), {x(random), y(random)});
    s.velocity.insert(s.velocity.end(), {0.0, 0.0});
    s.type.push_back(0);
  }
  return s;
}

// Distance along the cut axis from x to this rank's slab [lo, hi) (on a ring, to its nearest
// periodic image); 0 inside.
double distanceToSlab(double x, double lo, double hi, const SlabLayout& s) {
  auto gap = [&](double c) { return c < lo ? lo - c : (c >= hi ? c - hi : 0.0); };
  if (!s.ring)
    return gap(x);
  const double length = s.hi - s.lo;
  return std::min({gap(x), gap(x - length), gap(x + length)});
}

// What this rank holds after buildGhosts, checked against the positions of every particle
// (worked out here from all of them, not by the halo's selection): it owns exactly the particles
// of its slab, and its ghosts are exactly the others within one halo of the slab, each once.
void expectOwnedAndGhostsOfTheSlab(const Particles<2>& p, const SlabLayout& s,
                                   const std::vector<double>& all_x, const char* what) {
  const int rank = Runtime::rank();
  const double lo = s.cuts[rank], hi = s.cuts[rank + 1];
  const std::vector<double> id = hostCopy(p.id, p.count);
  std::set<int> owned, ghosts;
  for (int i = 0; i < p.count; ++i)
    EXPECT_TRUE((i < p.owned ? owned : ghosts).insert(int(id[i])).second)
        << what << ": particle " << id[i] << " twice on rank " << rank;
  std::set<int> want_owned, want_ghosts;
  for (std::size_t i = 0; i < all_x.size(); ++i) {
    const double gap = distanceToSlab(all_x[i], lo, hi, s);
    if (gap == 0.0)
      want_owned.insert(int(i));
    else if (gap < s.halo)
      want_ghosts.insert(int(i));
  }
  EXPECT_EQ(owned, want_owned) << what << ", rank " << rank;
  EXPECT_EQ(ghosts, want_ghosts) << what << ", rank " << rank;
}

// Each owned particle's cut-axis coordinate becomes x[its seed index].
void moveOwnedTo(Particles<2>& p, const std::vector<double>& x) {
  auto moved = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.position);
  const std::vector<double> ids = hostCopy(p.id, p.owned);
  for (int i = 0; i < p.owned; ++i)
    moved(i, 0) = x[std::size_t(ids[i])];
  Kokkos::deep_copy(p.position, moved);
}

// Every rank's ghosts are the particles within one halo of its slab, on the ranks that ctest
// runs this under (unit.mpi.2ranks, .3ranks, .4ranks): slabs along an open axis and a ring of
// them along a periodic one, two or more halos thick and (on 4 ranks, 5 wide with a halo of 3)
// thinner, where a slab's middle is a ghost of both neighbours; then after every particle
// moved (up to a halo, across faces and round the ring) and was migrated, and after a re-cut.
// The positions are every rank's to compare with: nothing is taken from the halo's own
// selection.
TEST(Decomposition, GhostsAreEveryParticleWithinAHaloOfTheSlabOnSeveralRanks) {
  const int ranks = Runtime::ranks();
  if (ranks < 2)
    GTEST_SKIP() << "needs 2 to 4 MPI ranks (ctest unit.mpi.*ranks)";
  const ParticleSeed seed = scattered(4000, 7);
  for (bool periodic : {false, true}) {
    const SlabLayout s = chooseSlabs(seed, ranks, box(20, 10), {periodic, false, false}, 3.0, 0);
    ASSERT_EQ(s.ring, periodic);
    std::vector<int> ids;
    Particles<2> p = Particles<2>::fromSeed(slabSeed(seed, s, Runtime::rank(), ids));
    p.owned = p.count;
    p.id = Indices("id", p.capacity());
    deviceCopy(std::vector<double>(ids.begin(), ids.end()), p.id);
    if (periodic)
      p.periodic.length[0] = 20.0;
    SlabHalo<2> halo(s, Runtime::rank(), ranks);
    std::vector<double> x(seed.count());
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = seed.position[2 * i];
    halo.buildGhosts(p, {});
    expectOwnedAndGhostsOfTheSlab(p, s, x, periodic ? "ring" : "row");

    // Every particle moves by its own random shift of up to a halo (the same on every rank).
    std::mt19937 random(11);
    std::uniform_real_distribution<double> shift(-3.0, 3.0);
    for (double& c : x) {
      c += shift(random);
      c = periodic ? std::fmod(c + 20.0, 20.0) : std::clamp(c, 0.0, 19.999);
    }
    moveOwnedTo(p, x);
    halo.migrate(p, {});
    halo.buildGhosts(p, {});
    expectOwnedAndGhostsOfTheSlab(p, s, x, periodic ? "ring, moved" : "row, moved");
    EXPECT_EQ(halo.sum(long(p.owned)), long(seed.count()));

    // Crowd the particles into the first three quarters of the box: the slabs are re-cut.
    for (double& c : x)
      c = 0.75 * c;
    moveOwnedTo(p, x);
    halo.migrate(p, {});
    const bool recut = halo.rebalance(p, {});
    halo.buildGhosts(p, {});
    EXPECT_TRUE(recut) << describe(halo.layout());
    EXPECT_EQ(halo.balanceChecks(), 1);
    EXPECT_GT(halo.worstImbalance(), 1.1); // what made it re-cut
    if (Runtime::rank() == 0)
      std::printf("%s re-cut: %s\n", periodic ? "ring" : "row", describe(halo.layout()).c_str());
    expectOwnedAndGhostsOfTheSlab(p, halo.layout(), x, periodic ? "ring, re-cut" : "row, re-cut");
  }
}

// The deck's inputs, found from the build (or MPSK_SOURCE_DIR where the tests run elsewhere).
Deck inputDeck(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const char* dir = std::getenv("MPSK_SOURCE_DIR");
  return loadDeck(std::string(dir && *dir ? dir : MPSK_SOURCE_DIR) + "/inputs/" + name, overrides);
}

// A rank's start made without the whole scene is what it takes of the whole scene: the same
// cuts, domain, particles, seed indices and order, on the ranks ctest runs this under. Scenes:
// the coarse drop (two lattices half a spacing apart: the drop's and the pool's), the dam break
// in a row of slabs and, periodic along x, in a ring.
TEST(Decomposition, SlabStartIsTheWholeScenesSlabOnSeveralRanks) {
  const int ranks = Runtime::ranks();
  if (ranks < 2)
    GTEST_SKIP() << "needs 2 to 4 MPI ranks (ctest unit.mpi.*ranks)";
  const std::vector<std::string> ring = {"simulation.periodic=[true,false]",
                                         "simulation.domain_min=[0.0,-0.05]",
                                         "simulation.domain_max=[0.4,0.4]"};
  const struct {
    Deck deck;
    int axis;
  } scenes[] = {{inputDeck("droplet_impact_coarse.toml"), -1},
                {inputDeck("dam_break_2d.toml"), -1},
                {inputDeck("dam_break_2d.toml", ring), 0}};
  for (const auto& [deck, axis] : scenes) {
    SCOPED_TRACE(deck.source + (deck.periodic[0] ? " (periodic x)" : ""));
    const double halo = deck.largestRadius() * deck.l0;
    const ParticleSeed whole = buildParticles(deck);
    const auto domain = sceneDomain(deck, whole);
    const SlabLayout s = chooseSlabs(whole, ranks, domain, deck.periodic, halo, axis);
    std::vector<int> ids;
    const ParticleSeed mine = slabSeed(whole, s, Runtime::rank(), ids);

    const SlabStart start = startSlab(deck, Runtime::rank(), ranks, halo, axis);
    EXPECT_EQ(start.layout.axis, s.axis);
    EXPECT_EQ(start.layout.ring, s.ring);
    EXPECT_EQ(start.layout.cuts, s.cuts);
    EXPECT_EQ(start.domain, domain);
    EXPECT_EQ(start.ids, ids);
    EXPECT_EQ(start.seed.position, mine.position);
    EXPECT_EQ(start.seed.velocity, mine.velocity);
    EXPECT_EQ(start.seed.type, mine.type);
    EXPECT_GT(mine.count(), 0u);
    if (Runtime::rank() == 0)
      std::printf("%s: %s\n", deck.source.c_str(), describe(s).c_str());
  }
}

// Shapes that overlap only inside one rank's slab (the last one's, or the first's) stop every
// rank with what buildParticles says of the whole scene, naming the shapes and the place.
TEST(Decomposition, OverlappingShapesStopEveryRankWithOneMessageOnSeveralRanks) {
  const int ranks = Runtime::ranks();
  if (ranks < 2)
    GTEST_SKIP() << "needs 2 to 4 MPI ranks (ctest unit.mpi.*ranks)";
  for (const char* where : {"0.375", "0.025"}) { // a disc on the pool's lattice, right or left
    const std::string text = std::string(R"(
[simulation]
dim = 2
l0 = 0.01
dt = 1e-3
end_time = 0.01
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0]
max = [0.4, 0.1]
[[geometry.fluid]]
shape = "disc"
centre = [)") + where + R"(, 0.125]
radius = 0.035
[[geometry.tank]]
min = [0.0, 0.0]
max = [0.4, 0.3]
)";
    const Deck deck = parseDeck(text, "overlap.toml");
    std::string whole_says;
    try {
      buildParticles(deck);
    } catch (const DeckError& e) {
      whole_says = e.what();
    }
    ASSERT_NE(whole_says.find("geometry.fluid[1] overlaps geometry.fluid[0]"), std::string::npos)
        << whole_says;
    try {
      startSlab(deck, Runtime::rank(), ranks, deck.largestRadius() * deck.l0, 0);
      ADD_FAILURE() << "rank " << Runtime::rank() << " started from overlapping shapes";
    } catch (const DeckError& e) {
      EXPECT_EQ(std::string(e.what()), whole_says) << "rank " << Runtime::rank();
    }
  }
}

// Halo messages reach MPI in place where the library can read the Views' memory (always on a
// host backend; on CUDA only under a CUDA-aware MPI, which Debian's OpenMPI is not), and through
// the host when asked; "direct" is refused where it cannot work, unknown names always.
TEST(Decomposition, HaloTransferIsInPlaceOnlyWhereMpiCanReadTheBuffers) {
  constexpr bool host_memory = Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;
  EXPECT_EQ(chooseHaloTransfer("host"), HaloTransfer::Host);
  if (host_memory) {
    EXPECT_EQ(chooseHaloTransfer("auto"), HaloTransfer::Direct);
    EXPECT_EQ(chooseHaloTransfer("direct"), HaloTransfer::Direct);
  }
#if defined(MPIX_CUDA_AWARE_SUPPORT) && !MPIX_CUDA_AWARE_SUPPORT
  if (!host_memory) {
    EXPECT_EQ(chooseHaloTransfer("auto"), HaloTransfer::Host);
    EXPECT_THROW(chooseHaloTransfer("direct"), std::invalid_argument);
  }
#endif
  try {
    chooseHaloTransfer("device");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"device\": expected \"auto\", \"direct\" or \"host\""),
              std::string::npos)
        << e.what();
  }
}

} // namespace
} // namespace mpsk
