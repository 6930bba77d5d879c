// Jacobi: z = D^-1 r, the reference the other preconditioners' figures are measured against.
#include "mpsk/pressure/solvers/solver_registry.hpp"

#include <KokkosBlas1_mult.hpp>

namespace mpsk {

namespace detail {

class Jacobi final : public Preconditioner {
public:
  std::string name() const override { return "jacobi"; }
  void compute(const CrsMatrix& a) override {
    reserve(_inv_diag, a.numRows(), "mpsk::Preconditioner::inv_diag");
    inverseDiagonal(a, _inv_diag);
  }
  void apply(const CrsMatrix& a, const Scalars& r, const Scalars& z) override {
    KokkosBlas::mult(0.0, z, 1.0, head(_inv_diag, a.numRows()), r);
  }

private:
  Scalars _inv_diag;
};

} // namespace detail

PreconditionerModel jacobiPreconditioner() {
  return {"jacobi", [](const Deck&) { return RelativeCost{}; },
          [](const Deck&) { return RelativeCost{}; },
          // The inverse diagonal.
          [](const Deck&, const LinearSystemSize& s) { return s.rows * 8 * s.slack; },
          [](const PreconditionerSettings&) -> std::unique_ptr<Preconditioner> {
            return std::make_unique<detail::Jacobi>();
          }};
}

} // namespace mpsk
