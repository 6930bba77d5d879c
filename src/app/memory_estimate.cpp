#include "mpsk/app/memory_estimate.hpp"

#include "mpsk/config/model_entry.hpp"
#include "mpsk/core/lattice.hpp"
#include "mpsk/core/neighbours.hpp"
#include "mpsk/pressure/solvers/solver_registry.hpp"
#include "mpsk/pressure/source_registry.hpp"

#include <algorithm>
#include <cmath>

namespace mpsk {

double estimateNeighbourPairs(const Deck& deck, const SceneCounts& c) {
  const double nb = latticeConstants(deck.dim, deck.largestRadius(), deck.l0).neighbours;
  return nb * (c.fluid + c.wall + 0.75 * c.dummy);
}

double estimateMemoryBytes(const Deck& deck, const SceneCounts& c,
                           const std::array<Vec3, 2>& domain, long ghosts) {
  const int d = deck.dim;
  const double n = double(c.total());
  const double slack = 1.125; // capacity growth of the lists and CG vectors
  const double nb = latticeConstants(d, deck.largestRadius(), deck.l0).neighbours;
  const double pairs = estimateNeighbourPairs(deck, c);
  // PPE entries: fluid rows hold the Laplacian stencil, wall rows about half of it (their dummy
  // neighbours carry no unknown), dummy and free-surface rows only the diagonal.
  const double lap = latticeConstants(d, deck.re_laplacian, deck.l0).neighbours + 1.0;
  const double nnz = c.fluid * lap + c.wall * 0.5 * lap + c.dummy;
  double bytes = 0.0;
  // The particle arrays (with the seed index on a rank of a decomposed run), a work vector, the
  // pressure source.
  const bool decomposed = ghosts >= 0;
  bytes += n * (d == 2 ? Particles<2>::bytesPerParticle(decomposed)
                       : Particles<3>::bytesPerParticle(decomposed));
  bytes += n * (d * 8 + 8);
  bytes += n * (4 * 4);       // cell of, cell members, neighbour offsets, PPE row map
  bytes += n * (4 + 4 + 8);   // PPE connectivity and component parents, right-hand side
  bytes += n * 8 * d;         // the largest array once more while particles are permuted
  bytes += pairs * 4 * slack; // neighbour indices
  // Fixed-capacity rows of the one-pass pair search, a pass of at most 2^20 particles at a time.
  bytes +=
      std::min(n, double(NeighbourSearch<3>::default_rows_per_pass)) * (1.25 * nb + 4) * 4 * slack;
  bytes += nnz * 12 * slack; // PPE column indices and values
  LinearSystemSize system;   // what the solver and its preconditioner hold
  system.rows = n;
  system.nonzeros = nnz;
  system.decomposed = decomposed;
  system.owned = decomposed ? (n - double(ghosts)) / std::max(n, 1.0) : 1.0;
  system.slack = slack;
  system.dim = deck.dim;
#ifdef KOKKOS_ENABLE_CUDA
  system.device_threads = Kokkos::is_initialized() ? ExecSpace().concurrency() : 0;
#endif
  bytes += pressureSolverModel(deck.solver).bytes(deck, system);
  for (const ModelEntry& m : effectEntries()) // what each enabled effect holds
    if (m.enabled(deck) && m.bytesPerParticle)
      bytes += n * m.bytesPerParticle(deck);
  bytes += n * 8.0 * pressureSourceModel(deck).arrays; // the source's own arrays
  // Cells of half the cutoff on a GPU (core/neighbours.cpp; whole cutoffs with a periodic axis
  // or on the host, where this counts up to 8x their few bytes a cell).
  const bool periodic = deck.periodic[0] || deck.periodic[1] || deck.periodic[2];
  const double cell = deck.largestRadius() * deck.l0 / (periodic ? 1.0 : 2.0);
  double cells = 1.0;
  for (int k = 0; k < d; ++k)
    cells *= std::ceil((domain[1][k] - domain[0][k]) / cell);
  bytes += cells * 8; // cell starts and fill counters
  if (ghosts >= 0) {
    // Ghost records sent and received (the fields that travel, the source's history) and the
    // send list.
    const int carried = pressureSourceModel(deck).carried;
    const int fields =
        d == 2 ? Particles<2>::travellingComponents() : Particles<3>::travellingComponents();
    bytes += double(ghosts) * (2 * (fields + carried) * 8 + 4) * slack;
  }
  return bytes;
}

} // namespace mpsk
