#pragma once
// Domain decomposition in slabs along one axis (MPI builds): each rank owns the particles of its
// slab and holds, after them, copies (ghosts) of its neighbours' particles within one neighbour
// cutoff of its faces. Every kernel runs over owned and ghost particles alike; values a later
// kernel reads from neighbours are refreshed on the ghosts from their owners
// (docs/decomposition.md).
#include "mpsk/config/deck.hpp"
#include "mpsk/core/particles.hpp"
#include "mpsk/io/output.hpp"
#include "mpsk/parallel/decomposition.hpp"

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

namespace mpsk {

// How many particles of each type lie at each coordinate of each axis: all that cutting a scene
// into slabs needs of it (a lattice has few distinct coordinates an axis).
struct AxisCounts {
  int dim = 0;
  std::array<std::unordered_map<double, std::array<long, 3>>, 3> at;
  void add(const double* x, int type);
  // Axis d's coordinates in increasing order, with their particles by type.
  std::vector<std::pair<double, std::array<long, 3>>> sorted(int d) const;
  // The particles' bounding box, {min, max} (for sceneDomain).
  std::array<Vec3, 2> bounds() const;
};
AxisCounts axisCounts(const ParticleSeed& seed);

// Cuts `axis` (-1: the axis whose cut copies the fewest ghosts; a periodic one into a ring) so
// that every rank holds about as many particles of the seed; throws DeckError when a slab would
// be thinner than the halo (two slabs of a ring: than twice the halo, or a particle near both
// faces would reach the other rank twice).
SlabLayout chooseSlabs(const AxisCounts& counts, int ranks, const std::array<Vec3, 2>& domain,
                       const std::array<bool, 3>& periodic, double halo, int axis = -1);
SlabLayout chooseSlabs(const ParticleSeed& seed, int ranks, const std::array<Vec3, 2>& domain,
                       const std::array<bool, 3>& periodic, double halo, int axis = -1);
// The slab that owns a particle at x (outer slabs take what lies beyond them).
int slabOwning(const SlabLayout& s, const double* x);
// "x", "y", "z" or "auto" (-1) as an axis for chooseSlabs; throws std::invalid_argument.
int slabAxisNamed(const std::string& name, int dim);
// "3 slabs along x, cut at 0.1, 0.2 m" (", a ring: x is periodic"), for run summaries.
std::string describe(const SlabLayout& s);
// Owned and ghost particles of every slab for the seed (what `mpsk check` shows).
std::vector<std::array<long, 2>> slabCounts(const AxisCounts& counts, const SlabLayout& s);
std::vector<std::array<long, 2>> slabCounts(const ParticleSeed& seed, const SlabLayout& s);
// What each rank holds of the seed, owned and ghost particles together, by type.
std::vector<SceneCounts> slabScenes(const AxisCounts& counts, const SlabLayout& s);
std::vector<SceneCounts> slabScenes(const ParticleSeed& seed, const SlabLayout& s);
// The stretch of the cut axis that slab `rank`'s neighbour search bins (SlabHalo::binned), and
// that part of `domain`.
std::array<double, 2> slabBinned(const SlabLayout& s, int rank);
std::array<Vec3, 2> slabBinned(const SlabLayout& s, int rank, const std::array<Vec3, 2>& domain);
// The seed's particles inside slab `rank`, with their seed indices.
ParticleSeed slabSeed(const ParticleSeed& seed, const SlabLayout& s, int rank,
                      std::vector<int>& ids);

template <int Dim> class SlabHalo final : public Decomposition<Dim> {
public:
  SlabHalo(SlabLayout layout, int rank, int ranks, HaloTransfer transfer = HaloTransfer::Host);

  using Carried = typename Decomposition<Dim>::Carried;
  // Drops the ghosts and hands owned particles that left the slab to the rank they entered.
  void migrate(Particles<Dim>& p, const Carried& carried) override;
  // Re-cuts the slabs so that every rank holds about as many particles, when the fullest rank
  // holds more than `tolerance` above the mean, and migrates; returns whether it did.
  bool rebalance(Particles<Dim>& p, const Carried& carried) override;
  // The largest share of the fullest rank over the mean seen by rebalance's checks (1: none),
  // and how many checks there were.
  double worstImbalance() const override { return _worst_imbalance; }
  int balanceChecks() const override { return _balance_checks; }
  // Appends the neighbours' particles within the halo of this slab's faces as ghosts.
  void buildGhosts(Particles<Dim>& p, const Carried& carried) override;

  int owned() const override { return _owned; }
  int ghosts() const { return _ghosts_left + _ghosts_right; }
  void refresh(const Indices& v) const override;
  void refresh(const Scalars& v) const override;
  void refresh(const Vectors<2>& v) const override;
  void refresh(const Vectors<3>& v) const override;
  void refreshHost(double* v) const override;
  long sum(long v) const override;
  double sum(double v) const override;
  double min(double v) const override;

  // Rank 0 receives every rank's owned particles of a frame, in seed order; other ranks get an
  // empty frame.
  FrameData gather(const FrameData& local, const Indices& ids) const override;
  // Rank 0 receives every rank's `n` (a frame's pieces); the others get nothing.
  std::vector<long> gatherCounts(long n) const override;
  // Rank 0 receives every rank's values (`width` per owned particle) in seed order; the others
  // get nothing.
  std::vector<double> gatherInSeedOrder(const std::vector<double>& local, int width,
                                        const Indices& ids) const override;
  const SlabLayout& layout() const override { return _layout; }
  // The stretch of the cut axis this rank's particles and ghosts lie in (its slab, a halo each
  // side and a neighbour cell to spare): all that its neighbour search bins. The end slabs of a
  // ring hold ghosts from both ends of the axis: they bin it whole (-inf, inf).
  std::array<double, 2> binned() const override { return slabBinned(_layout, _rank); }
  std::string transferName() const override { return describe(_transfer); }
  // Wall time spent moving particles and refreshing ghosts (packing, host staging, MPI).
  double seconds() const override { return _seconds; }

private:
  template <class V> void exchange(const V& v) const;
  SlabLayout _layout;
  int _rank, _ranks, _left, _right; // neighbour ranks (MPI_PROC_NULL at the ends of a row)
  HaloTransfer _transfer;
  int _owned = 0;
  int _send_left = 0, _send_right = 0, _ghosts_left = 0, _ghosts_right = 0;
  Indices _send; // owned particles copied to the left neighbour, then to the right one
  std::vector<int> _send_host;                     // the same list, for host values
  mutable Scalars _outgoing, _incoming;            // packed ghost values, sent and received
  mutable std::vector<double> _out_host, _in_host; // their host copies (HaloTransfer::Host)
  mutable double _seconds = 0.0;
  double _worst_imbalance = 1.0;
  int _balance_checks = 0;
};

} // namespace mpsk
