#pragma once
// The one loop over a particle's neighbours: its CRS row, the nearest-image separation and the
// radius filter live here, so a pairwise kernel writes only what one pair adds (in the spirit of
// Cabana's neighbor_parallel_for and LAMMPS-KOKKOS's pair functors). Copied into kernels by value.
#include "mpsk/core/neighbours.hpp"
#include "mpsk/core/particles.hpp"

namespace mpsk {

// Takes every listed neighbour.
struct AnyNeighbour {
  KOKKOS_INLINE_FUNCTION bool operator()(int) const { return true; }
};

template <int Dim> struct NeighbourLoop {
  Vectors<Dim> x;
  Periodic<Dim> per;
  Indices off, nb;
  double radius2 = 0.0; // forEachWithin's filter: pairs with |r_ij|^2 < radius2

  NeighbourLoop(const Particles<Dim>& p, const NeighbourList& nl, double radius = 0.0)
      : x(p.position), per(p.periodic), off(nl.offsets), nb(nl.indices), radius2(radius * radius) {}

  // pair(j, r_ij, |r_ij|^2) for every listed neighbour j of i (the list holds the pairs within
  // the search cutoff: a weight that vanishes at its radius needs no filter).
  template <class Pair> KOKKOS_INLINE_FUNCTION void forEach(int i, Pair&& pair) const {
    for (int k = off(i); k < off(i + 1); ++k) {
      const int j = nb(k);
      const Vec<Dim> r = separation<Dim>(x, i, j, per);
      pair(j, r, r.norm2());
    }
  }

  // pair(j, r_ij, |r_ij|^2) for the neighbours j that take(j) accepts (asked before the
  // separation is formed) and that lie within the radius.
  template <class Take, class Pair>
  KOKKOS_INLINE_FUNCTION void forEachWithin(int i, Take&& take, Pair&& pair) const {
    for (int k = off(i); k < off(i + 1); ++k)
      atWithin(i, k, take, pair);
  }
  template <class Pair> KOKKOS_INLINE_FUNCTION void forEachWithin(int i, Pair&& pair) const {
    forEachWithin(i, AnyNeighbour{}, pair);
  }

  // The pair in slot k of the list (i's row is off(i) .. off(i + 1) - 1) as forEachWithin takes
  // it: for kernels that spread i's row over lanes (row_lanes.hpp).
  template <class Take, class Pair>
  KOKKOS_INLINE_FUNCTION void atWithin(int i, int k, Take&& take, Pair&& pair) const {
    const int j = nb(k);
    if (!take(j))
      return;
    const Vec<Dim> r = separation<Dim>(x, i, j, per);
    const double r2 = r.norm2();
    if (r2 < radius2)
      pair(j, r, r2);
  }
};

} // namespace mpsk
