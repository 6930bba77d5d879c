#include "mpsk/operators.hpp"

namespace mpsk {

using Policy = Kokkos::RangePolicy<ExecSpace>;

template <int Dim>
void numberDensity(const Particles<Dim>& p, const NeighbourList& nl, const Weight& w, Scalars out) {
  auto x = p.position;
  const Periodic<Dim> per = p.periodic;
  auto off = nl.offsets;
  auto nb = nl.indices;
  Kokkos::parallel_for(
      "mpsk::Operators::numberDensity", Policy(0, p.count), KOKKOS_LAMBDA(int i) {
        double n = 0.0;
        for (int k = off(i); k < off(i + 1); ++k)
          n += w(math::sqrt(separation<Dim>(x, i, nb(k), per).norm2()));
        out(i) = n;
      });
}

template <int Dim>
int markFreeSurface(Particles<Dim>& p, double threshold, const NeighbourList& nl, double re,
                    int min_neighbours) {
  auto x = p.position;
  const Periodic<Dim> per = p.periodic;
  auto n = p.number_density;
  auto type = p.type;
  auto surface = p.free_surface;
  auto off = nl.offsets;
  auto nb = nl.indices;
  const double re2 = re * re;
  int count = 0;
  Kokkos::parallel_reduce(
      "mpsk::Operators::markFreeSurface", Policy(0, p.count),
      KOKKOS_LAMBDA(int i, int& acc) {
        int s = type(i) != Dummy && n(i) < threshold ? 1 : 0;
        if (!s && type(i) == Fluid && min_neighbours > 0) {
          int within = 0;
          for (int k = off(i); k < off(i + 1); ++k)
            within += separation<Dim>(x, i, nb(k), per).norm2() < re2 ? 1 : 0;
          s = within < min_neighbours ? 1 : 0;
        }
        surface(i) = s;
        acc += s;
      },
      count);
  return count;
}

template <int Dim>
void addViscousAcceleration(const Particles<Dim>& p, const NeighbourList& nl,
                            const LatticeConstants& lap, double l0, double nu, Vectors<Dim> acc,
                            const Scalars& face_distance) {
  auto x = p.position;
  const Periodic<Dim> per = p.periodic;
  auto u = p.velocity;
  auto type = p.type;
  auto off = nl.offsets;
  auto nb = nl.indices;
  const Weight w(lap.re, l0);
  const double coef = nu * 2.0 * Dim / (lap.lambda * lap.n0);
  const bool mirror = face_distance.extent(0) > 0;
  auto dist = face_distance;
  Kokkos::parallel_for(
      "mpsk::Operators::viscosity", Policy(0, p.count), KOKKOS_LAMBDA(int i) {
        if (type(i) != Fluid)
          return;
        Vec<Dim> lap_u = Vec<Dim>::zero();
        for (int k = off(i); k < off(i + 1); ++k) {
          const int j = nb(k);
          const double wij = w(math::sqrt(separation<Dim>(x, i, j, per).norm2()));
          if (mirror && type(j) != Fluid) {
            // u_j - u_i = -(1 + ratio) u_i: u_i's profile continued linearly through zero at the
            // face (fluid outside every tank has d_i = 1e300, ratio 0: the wall at rest).
            const double ratio =
                math::min(dist(j) / math::max(dist(i), 1e-3 * l0), mirror_ratio_cap);
            for (int d = 0; d < Dim; ++d)
              lap_u[d] -= (1.0 + ratio) * u(i, d) * wij;
            continue;
          }
          for (int d = 0; d < Dim; ++d)
            lap_u[d] += (u(j, d) - u(i, d)) * wij;
        }
        for (int d = 0; d < Dim; ++d)
          acc(i, d) += coef * lap_u[d];
      });
}

namespace detail {

// Calls f(j, r_ij, |r_ij|^2) for the neighbours a gradient uses: fluid and wall within re.
template <int Dim, class F>
KOKKOS_INLINE_FUNCTION void
forGradientNeighbours(int i, const Vectors<Dim>& x, const Periodic<Dim>& per, const Indices& type,
                      const Indices& off, const Indices& nb, double re2, F&& f) {
  for (int k = off(i); k < off(i + 1); ++k) {
    const int j = nb(k);
    if (type(j) == Dummy)
      continue;
    const Vec<Dim> r = separation<Dim>(x, i, j, per);
    const double r2 = r.norm2();
    if (r2 < re2)
      f(j, r, r2);
  }
}

// P^_i: the minimum pressure over i and its fluid/wall neighbours within re, or P_i itself.
template <int Dim>
KOKKOS_INLINE_FUNCTION double referencePressure(int i, const Vectors<Dim>& x,
                                                const Periodic<Dim>& per, const Scalars& P,
                                                const Indices& type, const Indices& off,
                                                const Indices& nb, double re2, bool minimum) {
  double pmin = P(i);
  if (minimum)
    forGradientNeighbours<Dim>(i, x, per, type, off, nb, re2, [&](int j, const Vec<Dim>&, double) {
      pmin = math::min(pmin, P(j));
    });
  return pmin;
}

// Solves M v = b for a symmetric Dim x Dim matrix; returns det(M).
template <int Dim>
KOKKOS_INLINE_FUNCTION double solveSymmetric(const double (&m)[Dim][Dim], const Vec<Dim>& b,
                                             Vec<Dim>& v) {
  if constexpr (Dim == 2) {
    const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    v[0] = (m[1][1] * b[0] - m[0][1] * b[1]) / det;
    v[1] = (m[0][0] * b[1] - m[1][0] * b[0]) / det;
    return det;
  } else {
    const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    const double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    const double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    const double c11 = m[0][0] * m[2][2] - m[0][2] * m[2][0];
    const double c12 = m[0][2] * m[1][0] - m[0][0] * m[1][2];
    const double c22 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    // M is symmetric: its inverse is the cofactor matrix over det.
    v[0] = (c00 * b[0] + c01 * b[1] + c02 * b[2]) / det;
    v[1] = (c01 * b[0] + c11 * b[1] + c12 * b[2]) / det;
    v[2] = (c02 * b[0] + c12 * b[1] + c22 * b[2]) / det;
    return det;
  }
}

} // namespace detail

template <int Dim>
void pressureGradient(const Particles<Dim>& p, const NeighbourList& nl, const LatticeConstants& g,
                      double l0, bool minimum, Vectors<Dim> grad) {
  auto x = p.position;
  const Periodic<Dim> per = p.periodic;
  auto P = p.pressure;
  auto type = p.type;
  auto off = nl.offsets;
  auto nb = nl.indices;
  const double re2 = g.re * g.re;
  const Weight w(g.re, l0);
  const double coef = Dim / g.n0;
  Kokkos::parallel_for(
      "mpsk::Operators::pressureGradient", Policy(0, p.count), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d)
          grad(i, d) = 0.0;
        if (type(i) != Fluid)
          return;
        const double pref =
            detail::referencePressure<Dim>(i, x, per, P, type, off, nb, re2, minimum);
        Vec<Dim> sum = Vec<Dim>::zero();
        detail::forGradientNeighbours<Dim>(i, x, per, type, off, nb, re2,
                                           [&](int j, const Vec<Dim>& r, double r2) {
                                             sum += r * ((P(j) - pref) * w(math::sqrt(r2)) / r2);
                                           });
        for (int d = 0; d < Dim; ++d)
          grad(i, d) = coef * sum[d];
      });
}

template <int Dim>
void velocityDivergence(const Particles<Dim>& p, const NeighbourList& nl, const LatticeConstants& g,
                        double l0, Scalars div) {
  auto x = p.position;
  const Periodic<Dim> per = p.periodic;
  auto u = p.velocity;
  auto type = p.type;
  auto off = nl.offsets;
  auto nb = nl.indices;
  const double re2 = g.re * g.re;
  const Weight w(g.re, l0);
  const double coef = Dim / g.n0;
  Kokkos::parallel_for(
      "mpsk::Operators::velocityDivergence", Policy(0, p.count), KOKKOS_LAMBDA(int i) {
        div(i) = 0.0;
        if (type(i) == Dummy)
          return;
        double sum = 0.0;
        detail::forGradientNeighbours<Dim>(
            i, x, per, type, off, nb, re2, [&](int j, const Vec<Dim>& r, double r2) {
              sum += separation<Dim>(u, i, j).dot(r) * w(math::sqrt(r2)) / r2;
            });
        div(i) = coef * sum;
      });
}

template <int Dim>
int iribeGradient(const Particles<Dim>& p, const NeighbourList& nl, const LatticeConstants& g,
                  double l0, bool minimum, double min_det, Vectors<Dim> grad) {
  auto x = p.position;
  const Periodic<Dim> per = p.periodic;
  auto P = p.pressure;
  auto type = p.type;
  auto off = nl.offsets;
  auto nb = nl.indices;
  const double re2 = g.re * g.re;
  const Weight w(g.re, l0);
  const double inv_n0 = 1.0 / g.n0;
  int fallbacks = 0;
  Kokkos::parallel_reduce(
      "mpsk::Operators::iribeGradient", Policy(0, p.count),
      KOKKOS_LAMBDA(int i, int& acc) {
        for (int d = 0; d < Dim; ++d)
          grad(i, d) = 0.0;
        if (type(i) != Fluid)
          return;
        const double pref =
            detail::referencePressure<Dim>(i, x, per, P, type, off, nb, re2, minimum);
        double m[Dim][Dim] = {};
        Vec<Dim> b = Vec<Dim>::zero();
        int count = 0;
        detail::forGradientNeighbours<Dim>(i, x, per, type, off, nb, re2,
                                           [&](int j, const Vec<Dim>& r, double r2) {
                                             const double dist = math::sqrt(r2);
                                             const double wij = w(dist) * inv_n0;
                                             const Vec<Dim> e = r * (1.0 / dist);
                                             for (int a = 0; a < Dim; ++a)
                                               for (int c = 0; c < Dim; ++c)
                                                 m[a][c] += wij * e[a] * e[c];
                                             b += e * (wij * (P(j) - pref) / dist);
                                             ++count;
                                           });
        Vec<Dim> v = Vec<Dim>::zero();
        // Scale-free conditioning: det(M) / (tr(M)/d)^d is 1 for an isotropic neighbourhood,
        // ~0.5 at a block corner and 0 for a line of particles.
        double trace = 0.0;
        for (int a = 0; a < Dim; ++a)
          trace += m[a][a] / Dim;
        double iso = 1.0;
        for (int a = 0; a < Dim; ++a)
          iso *= trace;
        const double det = count >= Dim + 2 ? detail::solveSymmetric<Dim>(m, b, v) : 0.0;
        if (!(iso > 0.0 && det / iso >= min_det)) {
          v = b * double(Dim); // standard gradient
          ++acc;
        }
        for (int d = 0; d < Dim; ++d)
          grad(i, d) = v[d];
      },
      fallbacks);
  return fallbacks;
}

#define MPSK_INSTANTIATE(D)                                                                        \
  template void numberDensity<D>(const Particles<D>&, const NeighbourList&, const Weight&,         \
                                 Scalars);                                                         \
  template int markFreeSurface<D>(Particles<D>&, double, const NeighbourList&, double, int);       \
  template void addViscousAcceleration<D>(const Particles<D>&, const NeighbourList&,               \
                                          const LatticeConstants&, double, double, Vectors<D>,     \
                                          const Scalars&);                                         \
  template void pressureGradient<D>(const Particles<D>&, const NeighbourList&,                     \
                                    const LatticeConstants&, double, bool, Vectors<D>);            \
  template void velocityDivergence<D>(const Particles<D>&, const NeighbourList&,                   \
                                      const LatticeConstants&, double, Scalars);                   \
  template int iribeGradient<D>(const Particles<D>&, const NeighbourList&,                         \
                                const LatticeConstants&, double, bool, double, Vectors<D>);
MPSK_INSTANTIATE(2)
MPSK_INSTANTIATE(3)
#undef MPSK_INSTANTIATE

} // namespace mpsk
