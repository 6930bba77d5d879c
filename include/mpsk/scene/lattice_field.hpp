#pragma once
// Values at the lattice points x = (i + 1/2) l0 near a surface, sparse: blocks of 4^3 points
// wherever one is wanted, `components` values a point, read on the device by lattice index (the
// STL walls' signed distance, an STL force probe's area vectors).
#include "mpsk/core/types.hpp"

#include <array>
#include <functional>
#include <vector>

namespace mpsk {

struct LatticeField {
  static constexpr int block = 4;       // lattice points per block edge
  Kokkos::View<int***, MemSpace> index; // block -> its slot, -1: none
  // slot, (point in the block, x fastest) * components + c; rows contiguous on every backend
  Kokkos::View<double**, Kokkos::LayoutRight, MemSpace> values;
  long lo[3] = {0, 0, 0}; // lattice index of block (0, 0, 0)'s first point
  int blocks[3] = {0, 0, 0};
  int components = 1;
  double l0 = 0.0;

  // The values at lattice point (i, j, k), or nullptr where no block holds it.
  KOKKOS_INLINE_FUNCTION const double* at(long i, long j, long k) const {
    const long a = i - lo[0], b = j - lo[1], c = k - lo[2];
    if (a < 0 || b < 0 || c < 0 || a / block >= blocks[0] || b / block >= blocks[1] ||
        c / block >= blocks[2])
      return nullptr;
    const int slot = index(a / block, b / block, c / block);
    if (slot < 0)
      return nullptr;
    return &values(slot, (((c % block) * block + b % block) * block + a % block) * components);
  }
};

// A field with blocks about `points` (lattice indices), every point of each block set by
// value(i, j, k, out): `components` values.
LatticeField makeLatticeField(double l0, int components,
                              const std::vector<std::array<long, 3>>& points,
                              const std::function<void(long, long, long, double*)>& value);

} // namespace mpsk
