#include "mpsk/core/particle_shifting.hpp"

#include "mpsk/core/neighbour_loop.hpp"

namespace mpsk {

template <int Dim>
void shiftParticles(Particles<Dim>& p, const NeighbourList& nl, double re, double n0, double l0,
                    double coefficient, double dt, Vectors<Dim>& shift) {
  const int n = p.owned;
  if (static_cast<int>(shift.extent(0)) < n)
    shift =
        Vectors<Dim>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Shift::dr"), n + n / 8);
  auto dr = shift;
  auto x = p.position;
  auto u = p.velocity;
  auto type = p.type;
  auto surface = p.free_surface;
  const NeighbourLoop<Dim> loop(p, nl, re);
  const double r_min = 1e-3 * l0, cap = 0.1 * l0;
  const double scale = coefficient * l0 * dt / n0;
  // Into dr first: the gradients read the neighbours' positions, which the shift moves.
  Kokkos::parallel_for(
      "mpsk::Shift::fickian", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        Vec<Dim> s = Vec<Dim>::zero();
        if (type(i) == Fluid && !surface(i)) {
          // grad(n)_i = sum_j -w'(r) r_ij / r = sum_j re r_ij / r^3 for w = re/r - 1
          Vec<Dim> g = Vec<Dim>::zero();
          loop.forEachWithin(i, [&](int, const Vec<Dim>& r, double r2) {
            const double d = math::max(math::sqrt(r2), r_min);
            for (int k = 0; k < Dim; ++k)
              g[k] += re * r[k] / (d * d * d);
          });
          const double speed = math::sqrt(load<Dim>(u, i).norm2());
          for (int k = 0; k < Dim; ++k)
            s[k] = -scale * speed * g[k];
          const double len = math::sqrt(s.norm2());
          if (len > cap)
            for (int k = 0; k < Dim; ++k)
              s[k] *= cap / len;
        }
        for (int k = 0; k < Dim; ++k)
          dr(i, k) = s[k];
      });
  Kokkos::parallel_for(
      "mpsk::Shift::apply", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        for (int k = 0; k < Dim; ++k)
          x(i, k) += dr(i, k);
      });
}

template void shiftParticles<2>(Particles<2>&, const NeighbourList&, double, double, double, double,
                                double, Vectors<2>&);
template void shiftParticles<3>(Particles<3>&, const NeighbourList&, double, double, double, double,
                                double, Vectors<3>&);

} // namespace mpsk
