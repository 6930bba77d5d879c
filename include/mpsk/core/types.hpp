#pragma once
// Basic types shared by every kernel: spaces, small fixed-size vectors, particle kinds.
#include <Kokkos_Core.hpp>

#include <cmath>

namespace mpsk {

// Math usable in kernels on Kokkos 3.4 (Kokkos::Experimental) and 4.x (Kokkos::).
namespace math {
#if KOKKOS_VERSION >= 30700
namespace km = Kokkos;
#else
namespace km = Kokkos::Experimental;
#endif
KOKKOS_INLINE_FUNCTION double sqrt(double x) {
  return km::sqrt(x);
}
KOKKOS_INLINE_FUNCTION double floor(double x) {
  return km::floor(x);
}
KOKKOS_INLINE_FUNCTION double cbrt(double x) {
  return km::cbrt(x);
}
KOKKOS_INLINE_FUNCTION bool isfinite(double x) {
  return km::isfinite(x);
}
template <class T> KOKKOS_INLINE_FUNCTION T min(T a, T b) {
  return b < a ? b : a;
}
template <class T> KOKKOS_INLINE_FUNCTION T max(T a, T b) {
  return a < b ? b : a;
}
} // namespace math

using ExecSpace = Kokkos::DefaultExecutionSpace;
using MemSpace = ExecSpace::memory_space;
using DeviceType = Kokkos::Device<ExecSpace, MemSpace>;

template <class T> using DeviceView = Kokkos::View<T, MemSpace>;
using Scalars = DeviceView<double*>;
using Indices = DeviceView<int*>;
template <int Dim> using Vectors = DeviceView<double* [Dim]>;

// Particle kinds as written to the `type` dataset of every frame.
enum ParticleType : int { Fluid = 0, Wall = 1, Dummy = 2 };

// A small value-type vector used inside kernels; Dim is 2 or 3.
template <int Dim> struct Vec {
  double c[Dim];
  KOKKOS_INLINE_FUNCTION static Vec zero() {
    Vec v;
    for (int d = 0; d < Dim; ++d)
      v.c[d] = 0.0;
    return v;
  }
  KOKKOS_INLINE_FUNCTION double& operator[](int d) { return c[d]; }
  KOKKOS_INLINE_FUNCTION double operator[](int d) const { return c[d]; }
  KOKKOS_INLINE_FUNCTION Vec& operator+=(const Vec& o) {
    for (int d = 0; d < Dim; ++d)
      c[d] += o.c[d];
    return *this;
  }
  KOKKOS_INLINE_FUNCTION Vec operator-(const Vec& o) const {
    Vec v;
    for (int d = 0; d < Dim; ++d)
      v.c[d] = c[d] - o.c[d];
    return v;
  }
  KOKKOS_INLINE_FUNCTION Vec operator*(double s) const {
    Vec v;
    for (int d = 0; d < Dim; ++d)
      v.c[d] = c[d] * s;
    return v;
  }
  KOKKOS_INLINE_FUNCTION double dot(const Vec& o) const {
    double s = 0.0;
    for (int d = 0; d < Dim; ++d)
      s += c[d] * o.c[d];
    return s;
  }
  KOKKOS_INLINE_FUNCTION double norm2() const { return dot(*this); }
};

template <int Dim, class View> KOKKOS_INLINE_FUNCTION Vec<Dim> load(const View& v, int i) {
  Vec<Dim> r;
  for (int d = 0; d < Dim; ++d)
    r.c[d] = v(i, d);
  return r;
}

// r_ij = r_j - r_i
template <int Dim, class View>
KOKKOS_INLINE_FUNCTION Vec<Dim> separation(const View& x, int i, int j) {
  Vec<Dim> r;
  for (int d = 0; d < Dim; ++d)
    r.c[d] = x(j, d) - x(i, d);
  return r;
}

// Periodic axes (length > 0): separations along them go to the nearest periodic image.
template <int Dim> struct Periodic {
  Kokkos::Array<double, Dim> length{}; // 0 on an axis that is not periodic

  KOKKOS_INLINE_FUNCTION void nearestImage(Vec<Dim>& r) const {
    for (int d = 0; d < Dim; ++d)
      if (length[d] > 0.0)
        r.c[d] -= length[d] * math::floor(r.c[d] / length[d] + 0.5);
  }
  bool any() const {
    for (int d = 0; d < Dim; ++d)
      if (length[d] > 0.0)
        return true;
    return false;
  }
};

// r_ij = r_j - r_i, through the periodic boundaries.
template <int Dim, class View>
KOKKOS_INLINE_FUNCTION Vec<Dim> separation(const View& x, int i, int j, const Periodic<Dim>& per) {
  Vec<Dim> r = separation<Dim>(x, i, j);
  per.nearestImage(r);
  return r;
}

// Axis-aligned box used for the domain and for shapes.
template <int Dim> struct Box { Vec<Dim> lo, hi; };

} // namespace mpsk
