#pragma once
// What the sensor probes share (probes/{pressure,velocity,height,force}_probe.cpp): their file and
// interval from the deck, and sums over the owned particles reduced in one pass and over the ranks.
#include "mpsk/probes/probe.hpp"

#include <string>

namespace mpsk {

// N sums reduced together: what one pass over the particles gives a probe.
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

template <int Dim> class SensorProbe : public Probe<Dim> {
public:
  explicit SensorProbe(const SensorSettings& s) : _s(s) {}
  std::string file() const override { return _s.name + ".csv"; }
  double interval() const override { return _s.interval; }

  // The sums over every rank's owned particles of f(i, sums) (f adds particle i's terms).
  template <int N, class F>
  Sums<N> reduce(const Simulation<Dim>& sim, const char* label, F f) const {
    Sums<N> total;
    Kokkos::parallel_reduce(label, Kokkos::RangePolicy<ExecSpace>(0, sim.particles().owned), f,
                            Kokkos::Sum<Sums<N>>(total));
    if (sim.halo())
      for (int k = 0; k < N; ++k)
        total.v[k] = sim.globalSum(total.v[k]);
    return total;
  }

protected:
  SensorSettings _s;
};

// A smooth bounded weight for interpolating at a point (Wendland C2, support re): the MPS weight
// re/r - 1 is unbounded at r = 0, so a particle on the point would take all of it.
KOKKOS_INLINE_FUNCTION double interpolationWeight(double r, double re) {
  const double q = r / re;
  if (q >= 1.0)
    return 0.0;
  const double a = 1.0 - q;
  return a * a * a * a * (1.0 + 4.0 * q);
}

// A sensor's point (its first Dim coordinates).
template <int Dim> Vec<Dim> pointOf(const SensorSettings& s) {
  Vec<Dim> v = Vec<Dim>::zero();
  for (int d = 0; d < Dim; ++d)
    v[d] = s.point[d];
  return v;
}

// The wall particles of the sensor's face: its first wall layer, whose centres lie l0/2 behind it.
struct FaceLayer {
  int axis;
  double face, inward, l0;
  KOKKOS_INLINE_FUNCTION bool holds(int type, double x_axis) const {
    const double behind = (face - x_axis) * inward;
    return type == Wall && behind > 0.0 && behind < l0;
  }
  // The squared distance of particle i from the point `at` along the face.
  template <int Dim, class View>
  KOKKOS_INLINE_FUNCTION double along2(const View& x, int i, const Vec<Dim>& at) const {
    double t2 = 0.0;
    for (int d = 0; d < Dim; ++d)
      if (d != axis)
        t2 += (x(i, d) - at[d]) * (x(i, d) - at[d]);
    return t2;
  }
};

} // namespace mpsk

namespace Kokkos {
template <int N> struct reduction_identity<mpsk::Sums<N>> {
  KOKKOS_FORCEINLINE_FUNCTION static mpsk::Sums<N> sum() { return mpsk::Sums<N>(); }
};
} // namespace Kokkos
