// Periodic axes: a particle that crossed a periodic face re-enters through the opposite one (the
// neighbour search sees across the faces through Periodic's nearest image).
#include "mpsk/boundary/boundary.hpp"

namespace mpsk {

namespace detail {

template <int Dim> class PeriodicAxes final : public Boundary<Dim> {
public:
  const char* name() const override { return "periodic_axes"; }
  unsigned hooks() const override { return Boundary<Dim>::BeforeSearch; }
  void beforeSearch(Particles<Dim>& p, const Box<Dim>& dom) override {
    auto x = p.position;
    const Periodic<Dim> per = p.periodic;
    Kokkos::parallel_for(
        "mpsk::Step::wrapPeriodic", Kokkos::RangePolicy<ExecSpace>(0, p.count),
        KOKKOS_LAMBDA(int i) {
          for (int d = 0; d < Dim; ++d) {
            const double L = per.length[d];
            if (!(L > 0.0))
              continue;
            double s = x(i, d) - dom.lo[d];
            s -= L * math::floor(s / L);
            x(i, d) = dom.lo[d] + (s < L ? s : 0.0); // s == L after rounding: the lower face
          }
        });
  }
};

} // namespace detail

template <int Dim> std::unique_ptr<Boundary<Dim>> makePeriodicAxes(const Deck&) {
  return std::make_unique<detail::PeriodicAxes<Dim>>();
}

template std::unique_ptr<Boundary<2>> makePeriodicAxes<2>(const Deck&);
template std::unique_ptr<Boundary<3>> makePeriodicAxes<3>(const Deck&);

} // namespace mpsk
