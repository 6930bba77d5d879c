#pragma once
// MPS weight function w(r) = re/r - 1 for r < re (Koshizuka & Oka 1996).
#include <Kokkos_Core.hpp>

namespace mpsk {

struct Weight {
  double re = 0.0;
  // Coincident particles would give w = inf; the floor keeps the sums finite so that the
  // collision model and the guards, not a NaN, deal with them.
  double r_min = 0.0;

  Weight() = default;
  Weight(double re_, double l0) : re(re_), r_min(1e-3 * l0) {}

  KOKKOS_INLINE_FUNCTION double operator()(double r) const {
    if (r >= re)
      return 0.0;
    return re / (r > r_min ? r : r_min) - 1.0;
  }
};

} // namespace mpsk
