// Jacobi polynomial: `degree` Jacobi-Richardson sweeps from z = D^-1 r, a polynomial of degree
// `degree` in D^-1 A; positive definite for even degrees since the spectrum of D^-1 A lies in
// (0, 2] for the diagonally dominant PPE.
#include "mpsk/parallel/ghost_exchange.hpp"
#include "mpsk/pressure/solvers/solver_registry.hpp"

#include <KokkosBlas1_mult.hpp>
#include <KokkosSparse_spmv.hpp>

#include <stdexcept>

namespace mpsk {

namespace detail {

class JacobiPolynomial final : public Preconditioner {
public:
  explicit JacobiPolynomial(int degree) : _degree(degree) {}
  std::string name() const override { return "polynomial(" + std::to_string(_degree) + ")"; }
  int spmvPerApply() const override { return _degree; }
  void compute(const CrsMatrix& a) override {
    reserve(_inv_diag, a.numRows(), "mpsk::Preconditioner::inv_diag");
    inverseDiagonal(a, _inv_diag);
  }
  void apply(const CrsMatrix& a, const Scalars& r, const Scalars& z) override {
    const int n = a.numRows();
    reserve(_t, n, "mpsk::Preconditioner::residual");
    auto t = head(_t, n), d = head(_inv_diag, n);
    KokkosBlas::mult(0.0, z, 1.0, d, r);
    for (int k = 0; k < _degree; ++k) { // z += D^-1 (r - A z)
      if (_halo)
        _halo->refresh(z); // A z reads other ranks' z through the ghost columns
      Kokkos::deep_copy(t, r);
      KokkosSparse::spmv("N", -1.0, a, z, 1.0, t);
      KokkosBlas::mult(1.0, z, 1.0, d, t);
    }
  }

private:
  int _degree;
  Scalars _inv_diag, _t;
};

} // namespace detail

PreconditionerModel polynomialPreconditioner() {
  // Measured at degree 2 against Jacobi (perf/README.md): iterations x 0.51 and cost per iteration
  // x 2.1 on the 2-core machine, x 0.54 and x 2.7 on the H200; other degrees scaled by degree / 2.
  return {"polynomial",
          [](const Deck& d) {
            const double k = d.polynomial_degree / 2.0;
            return RelativeCost{0.51 / k, 2.1 * k};
          },
          [](const Deck& d) {
            const double k = d.polynomial_degree / 2.0;
            return RelativeCost{0.54 / k, 2.7 * k};
          },
          // The inverse diagonal and the sweeps' residual.
          [](const Deck&, const LinearSystemSize& s) { return s.rows * 8 * s.slack * 2; },
          [](const PreconditionerSettings& s) -> std::unique_ptr<Preconditioner> {
            const int degree = s.degree;
            if (degree < 2 || degree % 2 != 0)
              throw std::invalid_argument("polynomial preconditioner degree must be even and >= 2");
            return std::make_unique<detail::JacobiPolynomial>(degree);
          }};
}

} // namespace mpsk
