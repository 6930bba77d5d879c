// Outflow (simulation.leave_domain = "remove"): fluid particles outside the domain are taken out
// of the scene; wall and dummy particles outside still stop the run (the neighbour search reports
// them).
#include "mpsk/boundary/boundary.hpp"

namespace mpsk {

namespace detail {

template <int Dim> class Outflow final : public Boundary<Dim> {
public:
  const char* name() const override { return "outflow"; }
  unsigned hooks() const override { return Boundary<Dim>::Removes; }
  ParticleRemoval leaving(const Particles<Dim>& p, const Box<Dim>& dom) override {
    using Policy = Kokkos::RangePolicy<ExecSpace>;
    const int n = p.count;
    auto x = p.position;
    auto type = p.type;
    Indices keep(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Step::keep"), n);
    int kept = 0;
    Kokkos::parallel_reduce(
        "mpsk::Step::findEscaped", Policy(0, n),
        KOKKOS_LAMBDA(int i, int& k) {
          bool inside = true;
          for (int d = 0; d < Dim; ++d)
            inside = inside && x(i, d) >= dom.lo[d] && x(i, d) < dom.hi[d]; // false for NaN
          keep(i) = inside || type(i) != Fluid ? 1 : 0; // walls outside still stop the run
          k += keep(i);
        },
        kept);
    if (kept == n)
      return {};
    // A stable partition: kept particles first, in their order, then the escaped ones.
    Indices perm(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Step::perm"), n);
    Kokkos::parallel_scan(
        "mpsk::Step::partitionEscaped", Policy(0, n),
        KOKKOS_LAMBDA(int i, int& before, bool final) {
          if (final)
            perm(keep(i) ? before : kept + i - before) = i;
          before += keep(i);
        });
    return {perm, kept};
  }
};

} // namespace detail

template <int Dim> std::unique_ptr<Boundary<Dim>> makeOutflow(const Deck&) {
  return std::make_unique<detail::Outflow<Dim>>();
}

template std::unique_ptr<Boundary<2>> makeOutflow<2>(const Deck&);
template std::unique_ptr<Boundary<3>> makeOutflow<3>(const Deck&);

} // namespace mpsk
