#pragma once
// What the step and the run loop ask of a domain decomposition beyond ghost refreshes: moving
// particles between ranks, re-cutting, the ghosts, and gathering frames and checkpoints. SlabHalo
// (parallel/halo.hpp, MPI builds) is the one kind; a build without MPI never makes one, so the
// step holds an optional Decomposition and no #ifdef.
#include "mpsk/core/particles.hpp"
#include "mpsk/io/output.hpp"
#include "mpsk/parallel/ghost_exchange.hpp"

#include <array>
#include <string>
#include <vector>

namespace mpsk {

// How halo messages reach MPI. Direct: MPI reads and writes the buffers where the kernels pack
// them (host backends, or device memory under a CUDA-aware MPI). Host: each message is copied
// between the device and host memory on both sides.
enum class HaloTransfer { Direct, Host };
// "auto" (direct where this MPI library can read this build's memory, else host), "direct" or
// "host"; throws std::invalid_argument when "direct" cannot work or the name is unknown.
HaloTransfer chooseHaloTransfer(const std::string& requested);
// "in place" or "staged through the host", for the run summary.
const char* describe(HaloTransfer t);

// Slab bounds along `axis`: rank r owns cuts[r] <= x < cuts[r + 1]. The outer bounds are open,
// or, on a periodic axis (a ring), the domain's faces, and the last slab borders the first.
struct SlabLayout {
  int axis = 0;
  bool ring = false;
  std::vector<double> cuts;
  double halo = 0.0;      // ghost width: the neighbour cutoff
  double lo = 0.0;        // the domain along the axis
  double hi = 0.0;        //
  double tolerance = 0.1; // re-cut when the fullest rank holds this much more than the mean
};

template <int Dim> class Decomposition : public GhostExchange {
public:
  // Per-particle state of an enabled model that travels with its particles (unallocated: none).
  using Carried = std::vector<Scalars*>;
  // Drops the ghosts and hands owned particles that left the slab to the rank they entered.
  virtual void migrate(Particles<Dim>& p, const Carried& carried) = 0;
  // Re-cuts the slabs when the ranks' shares drifted apart, and migrates; returns whether it did.
  virtual bool rebalance(Particles<Dim>& p, const Carried& carried) = 0;
  // Appends the neighbours' particles within the halo as ghosts.
  virtual void buildGhosts(Particles<Dim>& p, const Carried& carried) = 0;
  // The cuts, and the stretch of the cut axis this rank's neighbour search bins.
  virtual const SlabLayout& layout() const = 0;
  virtual std::array<double, 2> binned() const = 0;
  // Rank 0 receives every rank's owned particles (a frame; `width` values each) in seed order.
  virtual FrameData gather(const FrameData& local, const Indices& ids) const = 0;
  virtual std::vector<double> gatherInSeedOrder(const std::vector<double>& local, int width,
                                                const Indices& ids) const = 0;
  // Rank 0 receives every rank's `n` (a frame's pieces).
  virtual std::vector<long> gatherCounts(long n) const = 0;
  // For the run summary: the worst imbalance seen and how many checks, the wall time spent moving
  // particles and refreshing ghosts, how messages reach MPI.
  virtual double worstImbalance() const = 0;
  virtual int balanceChecks() const = 0;
  virtual double seconds() const = 0;
  virtual std::string transferName() const = 0;
};

} // namespace mpsk
