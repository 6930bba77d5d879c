#include "mpsk/effects.hpp"

#include "mpsk/operators.hpp"
#include "mpsk/weight.hpp"

#include <limits>

namespace mpsk {

using Policy = Kokkos::RangePolicy<ExecSpace>;

template <int Dim> double ForceEffect<Dim>::timeStepLimit() const {
  return std::numeric_limits<double>::infinity();
}

template <int Dim>
void Gravity<Dim>::addAcceleration(const Particles<Dim>& p, const NeighbourList&,
                                   Vectors<Dim> acc) {
  auto type = p.type;
  Vec<Dim> g;
  for (int d = 0; d < Dim; ++d)
    g[d] = _g[d];
  Kokkos::parallel_for(
      "mpsk::Gravity::add", Policy(0, p.count), KOKKOS_LAMBDA(int i) {
        if (type(i) == Fluid)
          for (int d = 0; d < Dim; ++d)
            acc(i, d) += g[d];
      });
}

template <int Dim>
void Viscosity<Dim>::addAcceleration(const Particles<Dim>& p, const NeighbourList& nl,
                                     Vectors<Dim> acc) {
  addViscousAcceleration(p, nl, _lap, _l0, _nu, acc);
}

template <int Dim>
void Collision<Dim>::apply(Particles<Dim>& p, const NeighbourList& nl, double dt) {
  if (static_cast<int>(_new_velocity.extent(0)) < p.count)
    _new_velocity = Vectors<Dim>(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Collision::velocity"), p.count);
  auto x = p.position;
  auto u = p.velocity;
  auto type = p.type;
  auto off = nl.offsets;
  auto nb = nl.indices;
  auto un = _new_velocity;
  const double reach2 = (_s.distance * _l0) * (_s.distance * _l0);
  const double e = _s.restitution;
  // Wall and dummy particles both take part, so fluid that reaches a dummy layer is turned back.
  Kokkos::parallel_for(
      "mpsk::Collision::impulse", Policy(0, p.count), KOKKOS_LAMBDA(int i) {
        Vec<Dim> ui = load<Dim>(u, i);
        if (type(i) == Fluid)
          for (int k = off(i); k < off(i + 1); ++k) {
            const int j = nb(k);
            const Vec<Dim> r = separation<Dim>(x, i, j);
            const double r2 = r.norm2();
            if (r2 >= reach2 || r2 == 0.0)
              continue;
            const double inv_r = 1.0 / math::sqrt(r2);
            double approach = 0.0;
            for (int d = 0; d < Dim; ++d)
              approach += (ui[d] - u(j, d)) * r[d] * inv_r;
            if (approach <= 0.0)
              continue;
            // Fluid pairs share the impulse (equal masses); walls do not move, so the fluid
            // particle takes it all and leaves with -e times its approach speed.
            const double share = type(j) == Fluid ? 0.5 : 1.0;
            for (int d = 0; d < Dim; ++d)
              ui[d] -= share * (1.0 + e) * approach * r[d] * inv_r;
          }
        for (int d = 0; d < Dim; ++d)
          un(i, d) = ui[d];
      });
  Kokkos::parallel_for(
      "mpsk::Collision::update", Policy(0, p.count), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) {
          x(i, d) += dt * (un(i, d) - u(i, d));
          u(i, d) = un(i, d);
        }
      });
}

template <int Dim>
std::vector<std::unique_ptr<ForceEffect<Dim>>> makeForceEffects(const Deck& deck,
                                                                const LatticeConstants& lap) {
  std::vector<std::unique_ptr<ForceEffect<Dim>>> effects;
  if (deck.gravity)
    effects.push_back(std::make_unique<Gravity<Dim>>(*deck.gravity));
  if (deck.viscosity_enabled)
    effects.push_back(std::make_unique<Viscosity<Dim>>(lap, deck.l0, deck.viscosity / deck.density,
                                                       deck.diffusion_number));
  return effects;
}

template class ForceEffect<2>;
template class ForceEffect<3>;
template class Gravity<2>;
template class Gravity<3>;
template class Viscosity<2>;
template class Viscosity<3>;
template class Collision<2>;
template class Collision<3>;
template std::vector<std::unique_ptr<ForceEffect<2>>> makeForceEffects<2>(const Deck&,
                                                                          const LatticeConstants&);
template std::vector<std::unique_ptr<ForceEffect<3>>> makeForceEffects<3>(const Deck&,
                                                                          const LatticeConstants&);

} // namespace mpsk
