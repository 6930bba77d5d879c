#pragma once
// Crater depth under an impact axis: the initial free-surface height minus the lowest upward-facing
// free-surface fluid particle within `radius` of the axis that has no wall particle within the
// number-density radius, no fluid neighbour within 30 degrees of the vertical above it, and is open
// to the air: no fluid over it in a column 2 l0 in radius from 1.5 l0 above it up to the initial
// level (a void, a trapped bubble or a tube narrower than the column is not the crater).
#include "mpsk/config/deck.hpp"
#include "mpsk/core/neighbours.hpp"
#include "mpsk/core/particles.hpp"

#include <optional>

namespace mpsk {

struct CraterSample {
  double depth = 0.0; // level - z_min, m
  double z_min = 0.0; // lowest crater-surface particle
  bool found = false; // a crater-surface particle lies in the probe cylinder
};

// The height of the initial top particle layer of the pool under the axis (deck default).
double craterSurfaceLevel(const Deck& deck);

// Kinetic energy of the fluid below and above the height `split`, summed over this rank's owned
// particles of mass `mass`.
struct KineticEnergySplit {
  double below = 0.0, above = 0.0;
};
template <int Dim>
KineticEnergySplit kineticEnergyBelowAndAbove(const Particles<Dim>& p, double mass, double split);

// Before an impact, the falling fluid is the fluid moving down faster than `threshold` (half the
// fastest downward speed: a pool's particles, even those risen above its surface, move far slower)
// and the pool is the rest: their kinetic energies and the falling fluid's lowest height
// (infinity: none), over this rank's owned particles.
struct FallingFluid {
  double pool_kinetic = 0.0, falling_kinetic = 0.0, lowest = 0.0;
};
template <int Dim> double fastestDownwardSpeed(const Particles<Dim>& p);
template <int Dim>
FallingFluid fallingFluid(const Particles<Dim>& p, double mass, double threshold);

template <int Dim> class CraterProbe {
public:
  CraterProbe(const CraterProbeSettings& s, double level, double re_number_density, double l0);
  // Uses the free-surface flags in the particles; the normal comes from the neighbour weights.
  CraterSample sample(const Particles<Dim>& p, const NeighbourList& nl) const;
  double level() const { return _level; }

  // The two passes of sample(); public only because CUDA lambdas may not live in private members.
  int collectCandidates(const Particles<Dim>& p, const NeighbourList& nl) const;
  void coverCandidates(const Particles<Dim>& p, int count) const;

private:
  CraterProbeSettings _s;
  double _level, _re, _l0;
  mutable Indices _candidates; // surface particles that may be the floor, refilled every sample
  mutable Indices _covered;    // per candidate: fluid lies over it
  Kokkos::View<int, MemSpace> _count;
};

} // namespace mpsk
