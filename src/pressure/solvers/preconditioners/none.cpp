// No preconditioner: z = r (plain CG, for comparison).
#include "mpsk/pressure/solvers/solver_registry.hpp"

namespace mpsk {

namespace detail {

class Identity final : public Preconditioner {
public:
  std::string name() const override { return "none"; }
  void compute(const CrsMatrix&) override {}
  void apply(const CrsMatrix&, const Scalars& r, const Scalars& z) override {
    Kokkos::deep_copy(z, r);
  }
};

} // namespace detail

PreconditionerModel noPreconditioner() {
  // Measured: as many iterations as Jacobi's on the PPE (its diagonal is nearly uniform), each
  // 0.9 of the cost.
  const auto cost = [](const Deck&) { return RelativeCost{1.0, 0.9}; };
  return {"none", cost, cost, [](const Deck&, const LinearSystemSize&) { return 0.0; },
          [](const PreconditionerSettings&) -> std::unique_ptr<Preconditioner> {
            return std::make_unique<detail::Identity>();
          }};
}

} // namespace mpsk
