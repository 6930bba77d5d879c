#include "mpsk/pressure_solver.hpp"

#include <KokkosBlas1_axpby.hpp>
#include <KokkosBlas1_dot.hpp>
#include <KokkosBlas1_mult.hpp>
#include <KokkosBlas1_nrm2.hpp>
#include <KokkosSparse_spmv.hpp>

#include <stdexcept>

namespace mpsk {

namespace detail {

// Inverse diagonal of a CRS matrix whose rows hold their diagonal entry.
void inverseDiagonal(const CrsMatrix& a, Scalars inv_diag) {
  auto rows = a.graph.row_map;
  auto cols = a.graph.entries;
  auto vals = a.values;
  Kokkos::parallel_for(
      "mpsk::PressureSolver::inverseDiagonal", Kokkos::RangePolicy<ExecSpace>(0, a.numRows()),
      KOKKOS_LAMBDA(int i) {
        double d = 0.0;
        for (int k = rows(i); k < rows(i + 1); ++k)
          if (cols(k) == i)
            d += vals(k);
        inv_diag(i) = d != 0.0 ? 1.0 / d : 1.0;
      });
}

class ConjugateGradient final : public PressureSolver {
public:
  ConjugateGradient(bool jacobi, double tolerance, int max_iterations)
      : _jacobi(jacobi), _tolerance(tolerance), _max_iterations(max_iterations) {}

  std::string name() const override { return _jacobi ? "cg+jacobi" : "cg"; }

  void compute(const CrsMatrix& a) override {
    resize(a.numRows());
    if (_jacobi)
      inverseDiagonal(a, _inv_diag);
  }

  SolveResult solve(const CrsMatrix& a, const Scalars& b, Scalars& x) override {
    const int n = a.numRows();
    resize(n);
    auto r = sub(_r, n), z = sub(_z, n), p = sub(_p, n), ap = sub(_ap, n);
    auto xs = sub(x, n), bs = sub(b, n);
    SolveResult result;
    const double b_norm = KokkosBlas::nrm2(bs);
    if (b_norm == 0.0) {
      Kokkos::deep_copy(xs, 0.0);
      result.converged = true;
      return result;
    }
    Kokkos::deep_copy(r, bs);
    KokkosSparse::spmv("N", -1.0, a, xs, 1.0, r); // r = b - A x
    precondition(r, z, n);
    Kokkos::deep_copy(p, z);
    double rz = KokkosBlas::dot(r, z);
    double r_norm = KokkosBlas::nrm2(r);
    int it = 0;
    while (r_norm > _tolerance * b_norm && it < _max_iterations) {
      KokkosSparse::spmv("N", 1.0, a, p, 0.0, ap);
      const double pap = KokkosBlas::dot(p, ap);
      if (!(pap > 0.0))
        break; // not positive definite along p, or NaN: report non-convergence
      const double alpha = rz / pap;
      KokkosBlas::axpby(alpha, p, 1.0, xs);  // x += alpha p
      KokkosBlas::axpby(-alpha, ap, 1.0, r); // r -= alpha A p
      precondition(r, z, n);
      const double rz_new = KokkosBlas::dot(r, z);
      KokkosBlas::axpby(1.0, z, rz_new / rz, p); // p = z + beta p
      rz = rz_new;
      r_norm = KokkosBlas::nrm2(r);
      ++it;
    }
    // The recursive residual drifts: report the true one.
    Kokkos::deep_copy(r, bs);
    KokkosSparse::spmv("N", -1.0, a, xs, 1.0, r);
    result.iterations = it;
    result.relative_residual = KokkosBlas::nrm2(r) / b_norm;
    // Round-off lets the true residual sit slightly above a recursive one that met the target.
    result.converged = result.relative_residual <= 10.0 * _tolerance;
    return result;
  }

private:
  static Scalars sub(const Scalars& v, int n) {
    return Kokkos::subview(v, Kokkos::make_pair(0, n));
  }
  void precondition(const Scalars& r, const Scalars& z, int n) {
    if (_jacobi)
      KokkosBlas::mult(0.0, z, 1.0, sub(_inv_diag, n), r);
    else
      Kokkos::deep_copy(z, r);
  }
  void resize(int n) {
    if (static_cast<int>(_r.extent(0)) >= n)
      return;
    auto alloc = [n](const char* label) {
      return Scalars(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)),
                     n + n / 8);
    };
    _r = alloc("mpsk::PressureSolver::r");
    _z = alloc("mpsk::PressureSolver::z");
    _p = alloc("mpsk::PressureSolver::p");
    _ap = alloc("mpsk::PressureSolver::Ap");
    if (_jacobi)
      _inv_diag = alloc("mpsk::PressureSolver::inv_diag");
  }

  bool _jacobi;
  double _tolerance;
  int _max_iterations;
  Scalars _r, _z, _p, _ap, _inv_diag;
};

} // namespace detail

std::unique_ptr<PressureSolver> makeCgSolver(const std::string& preconditioner, double tolerance,
                                             int max_iterations) {
  if (preconditioner != "jacobi" && preconditioner != "none")
    throw std::invalid_argument("unknown preconditioner " + preconditioner);
  return std::make_unique<detail::ConjugateGradient>(preconditioner == "jacobi", tolerance,
                                                     max_iterations);
}

} // namespace mpsk
