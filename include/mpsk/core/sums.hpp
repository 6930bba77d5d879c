#pragma once
// N sums reduced together in one pass (Kokkos::Sum<Sums<N>>): a probe's sums, CG's dot products.
#include <Kokkos_Core.hpp>

namespace mpsk {

template <int N> struct Sums {
  double v[N];
  KOKKOS_INLINE_FUNCTION Sums() {
    for (int k = 0; k < N; ++k)
      v[k] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION Sums& operator+=(const Sums& o) {
    for (int k = 0; k < N; ++k)
      v[k] += o.v[k];
    return *this;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile Sums& o) volatile { // Kokkos 3's join
    for (int k = 0; k < N; ++k)
      v[k] += o.v[k];
  }
};

} // namespace mpsk

namespace Kokkos {
template <int N> struct reduction_identity<mpsk::Sums<N>> {
  KOKKOS_FORCEINLINE_FUNCTION static mpsk::Sums<N> sum() { return mpsk::Sums<N>(); }
};
} // namespace Kokkos
