#include "mpsk/operators.hpp"

namespace mpsk {

using Policy = Kokkos::RangePolicy<ExecSpace>;

template <int Dim>
void numberDensity(const Particles<Dim>& p, const NeighbourList& nl, const Weight& w, Scalars out) {
  auto x = p.position;
  auto off = nl.offsets;
  auto nb = nl.indices;
  Kokkos::parallel_for(
      "mpsk::Operators::numberDensity", Policy(0, p.count), KOKKOS_LAMBDA(int i) {
        double n = 0.0;
        for (int k = off(i); k < off(i + 1); ++k)
          n += w(math::sqrt(separation<Dim>(x, i, nb(k)).norm2()));
        out(i) = n;
      });
}

template <int Dim> int markFreeSurface(Particles<Dim>& p, double threshold) {
  auto n = p.number_density;
  auto type = p.type;
  auto surface = p.free_surface;
  int count = 0;
  Kokkos::parallel_reduce(
      "mpsk::Operators::markFreeSurface", Policy(0, p.count),
      KOKKOS_LAMBDA(int i, int& acc) {
        const int s = type(i) != Dummy && n(i) < threshold ? 1 : 0;
        surface(i) = s;
        acc += s;
      },
      count);
  return count;
}

template <int Dim>
void addViscousAcceleration(const Particles<Dim>& p, const NeighbourList& nl,
                            const LatticeConstants& lap, double l0, double nu, Vectors<Dim> acc) {
  auto x = p.position;
  auto u = p.velocity;
  auto type = p.type;
  auto off = nl.offsets;
  auto nb = nl.indices;
  const Weight w(lap.re, l0);
  const double coef = nu * 2.0 * Dim / (lap.lambda * lap.n0);
  Kokkos::parallel_for(
      "mpsk::Operators::viscosity", Policy(0, p.count), KOKKOS_LAMBDA(int i) {
        if (type(i) != Fluid)
          return;
        Vec<Dim> lap_u = Vec<Dim>::zero();
        for (int k = off(i); k < off(i + 1); ++k) {
          const int j = nb(k);
          const double wij = w(math::sqrt(separation<Dim>(x, i, j).norm2()));
          for (int d = 0; d < Dim; ++d)
            lap_u[d] += (u(j, d) - u(i, d)) * wij;
        }
        for (int d = 0; d < Dim; ++d)
          acc(i, d) += coef * lap_u[d];
      });
}

template <int Dim>
void pressureGradient(const Particles<Dim>& p, const NeighbourList& nl, const LatticeConstants& g,
                      double l0, Vectors<Dim> grad) {
  auto x = p.position;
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
        double pmin = P(i);
        for (int k = off(i); k < off(i + 1); ++k) {
          const int j = nb(k);
          if (type(j) != Dummy && separation<Dim>(x, i, j).norm2() < re2)
            pmin = math::min(pmin, P(j));
        }
        Vec<Dim> sum = Vec<Dim>::zero();
        for (int k = off(i); k < off(i + 1); ++k) {
          const int j = nb(k);
          if (type(j) == Dummy)
            continue;
          const Vec<Dim> r = separation<Dim>(x, i, j);
          const double r2 = r.norm2();
          if (r2 >= re2)
            continue;
          sum += r * ((P(j) - pmin) * w(math::sqrt(r2)) / r2);
        }
        for (int d = 0; d < Dim; ++d)
          grad(i, d) = coef * sum[d];
      });
}

#define MPSK_INSTANTIATE(D)                                                                        \
  template void numberDensity<D>(const Particles<D>&, const NeighbourList&, const Weight&,         \
                                 Scalars);                                                         \
  template int markFreeSurface<D>(Particles<D>&, double);                                          \
  template void addViscousAcceleration<D>(const Particles<D>&, const NeighbourList&,               \
                                          const LatticeConstants&, double, double, Vectors<D>);    \
  template void pressureGradient<D>(const Particles<D>&, const NeighbourList&,                     \
                                    const LatticeConstants&, double, Vectors<D>);
MPSK_INSTANTIATE(2)
MPSK_INSTANTIATE(3)
#undef MPSK_INSTANTIATE

} // namespace mpsk
