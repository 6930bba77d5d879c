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
