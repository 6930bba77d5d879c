// Device memory: `mpsk check`'s estimate holds against what a run really allocates (counted by
// Kokkos Tools callbacks) within a stated margin, and the study scene fits a 12 GB TITAN X.
#include "mpsk/app/memory_estimate.hpp"
#include "mpsk/core/memory_meter.hpp"
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/parallel/runtime.hpp"
#include "mpsk/scene/geometry.hpp"
#include "mpsk/stepping/simulation.hpp"
#ifdef MPSK_ENABLE_MPI
#include "mpsk/parallel/halo.hpp"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace mpsk;

// A small drop-impact scene (pool, drop, walled tank) with every effect that allocates.
const char* scene3d = R"(
[simulation]
dim = 3
l0 = 0.001
dt = 1e-4
end_time = 1.0
[fluid]
viscosity = 1e-3
[effects]
gravity = [0.0, 0.0, -9.81]
viscosity = true
collision = true
surface_tension = { sigma = 0.07 }
[operators]
gradient = "iribe"
[pressure]
source = "kondo2011"
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.012, 0.012, 0.006]
[[geometry.fluid]]
shape = "sphere"
centre = [0.006, 0.006, 0.009]
radius = 0.002
[[geometry.tank]]
min = [0.0, 0.0, 0.0]
max = [0.012, 0.012, 0.012]
)";

const char* scene2d = R"(
[simulation]
dim = 2
l0 = 0.005
dt = 1e-3
end_time = 1.0
[effects]
gravity = [0.0, -9.81]
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0]
max = [0.3, 0.2]
[[geometry.tank]]
min = [0.0, 0.0]
max = [0.6, 0.4]
)";

std::vector<std::pair<std::string, std::int64_t>>
largestFirst(const std::map<std::string, std::int64_t>& bytes, std::size_t count) {
  std::vector<std::pair<std::string, std::int64_t>> v(bytes.begin(), bytes.end());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  v.resize(std::min(count, v.size()));
  return v;
}

template <int Dim>
void expectEstimateHolds(const std::string& text, const std::vector<std::string>& overrides) {
  const Deck deck = parseDeck(text, "memory.toml", overrides);
  const ParticleSeed seed = buildParticles(deck);
  const double estimate = estimateMemoryBytes(deck, countParticles(seed), sceneDomain(deck, seed));
  double peak = 0.0;
  {
    DeviceMemoryMeter meter;
    Simulation<Dim> sim(deck, seed);
    for (int s = 0; s < 3; ++s)
      sim.step();
    peak = meter.peakBytes();
    if (estimate < peak || estimate > 1.3 * peak) // what the peak was made of, largest first
      for (const auto& [label, bytes] : largestFirst(meter.peakBytesByLabel(), 8))
        std::printf("  at the peak: %8.2f MiB %s\n", bytes / 1048576.0, label.c_str());
  }
  std::printf("%dD, %zu particles, %s: measured %.2f MiB, estimated %.2f MiB (%.2f)\n", Dim,
              seed.count(), deck.preconditioner.c_str(), peak / 1048576, estimate / 1048576,
              estimate / peak);
  // Measured 1.07-1.20 on the shipped decks: the estimate errs on the safe side, by < 30 %.
  EXPECT_GE(estimate, peak);
  EXPECT_LE(estimate, 1.3 * peak);
}

TEST(Memory, EstimateHoldsFor3dDropImpactScene) {
  for (const char* m : {"jacobi", "sgs", "polynomial", "amg"})
    expectEstimateHolds<3>(scene3d, {std::string("pressure.preconditioner=\"") + m + "\""});
}

TEST(Memory, EstimateHoldsFor2dTank) {
  for (const char* m : {"jacobi", "amg"})
    expectEstimateHolds<2>(scene2d, {std::string("pressure.preconditioner=\"") + m + "\""});
}

// Mirrored no-slip walls hold every particle's distance to its tank face.
TEST(Memory, EstimateHoldsWithMirroredWalls) {
  expectEstimateHolds<3>(scene3d, {"effects.viscosity={wall=\"mirror\"}"});
}

#ifdef MPSK_ENABLE_MPI
// On several ranks `mpsk check` estimates the busiest rank's share (its owned and ghost particles,
// the stretch it bins, the halo's buffers, SGS's owned block): each of two ranks' estimate holds
// against what that rank allocates, within the margin of one rank's. Runs under `mpirun -np 2`
// (ctest unit.mpi.2ranks); a singleton skips it.
TEST(Memory, EstimateHoldsForEachRanksShareOnTwoRanks) {
  if (Runtime::ranks() != 2)
    GTEST_SKIP() << "needs 2 MPI ranks (ctest unit.mpi.2ranks)";
  for (const char* m : {"jacobi", "sgs", "polynomial"}) {
    Deck deck =
        parseDeck(scene3d, "memory.toml", {std::string("pressure.preconditioner=\"") + m + "\""});
    const ParticleSeed seed = buildParticles(deck);
    deck.domain = sceneDomain(deck, seed); // as a decomposed run: every rank bins the scene's
    const SlabLayout s =
        chooseSlabs(seed, 2, *deck.domain, deck.periodic, deck.largestRadius() * deck.l0);
    const int rank = Runtime::rank();
    const double estimate =
        estimateMemoryBytes(deck, slabScenes(seed, s)[rank], slabBinned(s, rank, *deck.domain),
                            slabCounts(seed, s)[rank][1]);
    std::vector<int> ids;
    const ParticleSeed mine = slabSeed(seed, s, rank, ids);
    double peak = 0.0;
    {
      DeviceMemoryMeter meter;
      Simulation<3> sim(deck, mine, std::make_unique<SlabHalo<3>>(s, rank, 2), ids);
      for (int k = 0; k < 3; ++k)
        sim.step();
      peak = meter.peakBytes();
    }
    std::printf("rank %d of 2, %s: measured %.2f MiB, estimated %.2f MiB (%.2f)\n", rank, m,
                peak / 1048576, estimate / 1048576, estimate / peak);
    EXPECT_GE(estimate, peak) << m;
    EXPECT_LE(estimate, 1.3 * peak) << m;
  }
}
#endif

TEST(Memory, StudySceneFitsTitanX) {
  const char* dir = std::getenv("MPSK_SOURCE_DIR");
  const Deck deck =
      loadDeck(std::string(dir && *dir ? dir : MPSK_SOURCE_DIR) + "/inputs/droplet_impact.toml");
  const ParticleSeed seed = buildParticles(deck);
  const SceneCounts c = countParticles(seed);
  const double estimate = estimateMemoryBytes(deck, c, sceneDomain(deck, seed));
  std::printf("study scene: %ld particles, %.0f MiB estimated\n", c.total(), estimate / 1048576);
  EXPECT_LT(estimate, 0.8 * 12e9); // the TITAN X Pascal's 12 GB, with room for the CUDA context
}

} // namespace
