// Slab layouts of the domain decomposition (MPI builds), on seeds with known answers.
#include "mpsk/deck_parser.hpp"
#include "mpsk/halo.hpp"

#include <gtest/gtest.h>
#include <mpi.h>
#if defined(OPEN_MPI) && __has_include(<mpi-ext.h>)
#include <mpi-ext.h> // MPIX_CUDA_AWARE_SUPPORT
#endif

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
