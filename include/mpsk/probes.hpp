#pragma once
// Crater depth under an impact axis: the initial free-surface height minus the lowest upward-facing
// free-surface fluid particle within `radius` of the axis that has no wall particle within the
// number-density radius.
#include "mpsk/deck.hpp"
#include "mpsk/neighbours.hpp"
#include "mpsk/particles.hpp"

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

private:
  CraterProbeSettings _s;
  double _level, _re, _l0;
};

} // namespace mpsk
