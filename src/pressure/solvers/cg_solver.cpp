// Preconditioned conjugate gradients on the device (Kokkos Kernels spmv, dot, axpby).
#include "mpsk/pressure/solvers/solver_registry.hpp"

#include "mpsk/parallel/ghost_exchange.hpp"

#include <KokkosBlas1_axpby.hpp>
#include <KokkosSparse_spmv.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mpsk {

namespace detail {

class ConjugateGradient final : public PressureSolver {
public:
  ConjugateGradient(std::unique_ptr<Preconditioner> m, double tolerance, int max_iterations)
      : _m(std::move(m)), _tolerance(tolerance), _max_iterations(max_iterations) {}

  std::string name() const override { return "cg+" + _m->name(); }
  int spmvPerIteration() const override { return 1 + _m->spmvPerApply(); }
  void setUpAfresh() override { _m->setUpAfresh(); }
  void renumbered(const Indices& order, int kept) override { _m->renumbered(order, kept); }
  std::string summary() const override { return _m->summary(); }

  void compute(const CrsMatrix& a) override {
    resize(a.numRows());
    _m->setGhostExchange(_halo);
    _m->compute(a);
  }

  // On several ranks every rank holds its owned rows first and ghost rows after them (other
  // ranks' rows, cut at the halo): dot products run over owned rows and are summed over ranks,
  // and a vector's ghost entries take their owners' values before each product with A.
  SolveResult solve(const CrsMatrix& a, const Scalars& b, Scalars& x) override {
    const int n = a.numRows();
    resize(n);
    auto r = sub(_r, n), z = sub(_z, n), p = sub(_p, n), ap = sub(_ap, n);
    auto xs = sub(x, n), bs = sub(b, n);
    SolveResult result;
    const double b_norm = norm(bs);
    if (b_norm == 0.0) {
      Kokkos::deep_copy(xs, 0.0);
      result.converged = true;
      return result;
    }
    // The matrix the preconditioner holds in single precision, if it does: CG solves that one.
    const SingleValues single = _m->singleValues(a);
    refresh(xs);
    if (single.extent(0) > 0) {
      residual(a, single, bs, xs, r);
    } else {
      Kokkos::deep_copy(r, bs);
      KokkosSparse::spmv("N", -1.0, a, xs, 1.0, r); // r = b - A x
    }
    _m->apply(a, r, z);
    Kokkos::deep_copy(p, z);
    double rz = dot(r, z);
    double r_norm = norm(r);
    int it = 0;
    while (r_norm > _tolerance * b_norm && it < _max_iterations) {
      refresh(p);
      if (single.extent(0) > 0)
        product(a, single, p, ap);
      else
        KokkosSparse::spmv("N", 1.0, a, p, 0.0, ap);
      const double pap = dot(p, ap);
      if (!(pap > 0.0))
        break; // not positive definite along p, or NaN: report non-convergence
      const double alpha = rz / pap;
      KokkosBlas::axpby(alpha, p, 1.0, xs);  // x += alpha p
      KokkosBlas::axpby(-alpha, ap, 1.0, r); // r -= alpha A p
      _m->apply(a, r, z);
      const double rz_new = dot(r, z);
      KokkosBlas::axpby(1.0, z, rz_new / rz, p); // p = z + beta p
      rz = rz_new;
      r_norm = norm(r);
      ++it;
    }
    _m->solved(it);
    refresh(xs); // the ghosts' pressures, which the gradient reads
    // The recursive residual drifts: report the true one.
    return trueResidualResult(a, bs, xs, r, b_norm, _tolerance, it, _halo, single);
  }

private:
  static Scalars sub(const Scalars& v, int n) {
    return Kokkos::subview(v, Kokkos::make_pair(0, n));
  }
  double dot(const Scalars& u, const Scalars& v) const { return detail::dot(u, v, _halo); }
  double norm(const Scalars& v) const { return detail::norm(v, _halo); }
  void refresh(const Scalars& v) const {
    if (_halo)
      _halo->refresh(v);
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
  }

  std::unique_ptr<Preconditioner> _m;
  double _tolerance;
  int _max_iterations;
  Scalars _r, _z, _p, _ap;
};

} // namespace detail

std::unique_ptr<PressureSolver> makeCgSolver(const PreconditionerSettings& preconditioner,
                                             double tolerance, int max_iterations) {
  return std::make_unique<detail::ConjugateGradient>(makePreconditioner(preconditioner), tolerance,
                                                     max_iterations);
}

namespace {

// Measured (perf/baselines/openmp-2core.json 2026-12-14/15, perf/baselines/cuda-h200.json
// 2026-12-15): Jacobi iterations ~ 2.1 N_fluid^(1/d) (2D tank 400-1600 fluid: 2.2-1.9; 3D tanks
// 8e3-1e6: 2.4-2.1; coarse drop 1.8); one Jacobi-CG iteration 29-38 ns per particle at 2 threads
// on the 2-core machine, 0.7 ns on one H200 on the study scene (1.2 at 1e5 particles,
// launch-bound). The preconditioners' figures relative to Jacobi's are in their files.
constexpr double jacobi_iterations = 2.1;
constexpr double openmp_iteration = 3.4e-8;
constexpr double cuda_iteration = 7.0e-10;

SolveCost cgCost(const Deck& deck, const SolveCostQuery& q) {
  const PreconditionerModel& m = preconditionerModel(deck.preconditioner);
  const RelativeCost pc = q.gpu ? m.gpu(deck) : m.host(deck);
  SolveCost c;
  c.iterations = pc.flat > 0.0 ? pc.flat
                               : jacobi_iterations * pc.iterations *
                                     std::pow(double(std::max(1L, q.counts.fluid)), 1.0 / deck.dim);
  const double iteration = (q.gpu ? cuda_iteration : openmp_iteration) * pc.cost;
  c.seconds = c.iterations * iteration;
  std::ostringstream s;
  s << iteration * 1e9 << " ns per particle per CG iteration (" << deck.preconditioner
    << (pc.measured ? ")" : "; its ratios to Jacobi measured on the other backend only)");
  c.basis = s.str();
  return c;
}

} // namespace

PressureSolverModel cgSolver() {
  return {"cg",
          true,
          "",
          [](const Deck& d, const LinearSystemSize& s) {
            return s.rows * 4 * 8 * s.slack + // CG vectors r, z, p, Ap
                   preconditionerModel(d.preconditioner).bytes(d, s);
          },
          cgCost,
          [](const Deck& d) {
            return makeCgSolver({d.preconditioner, d.polynomial_degree, multigridSingleValues(d)},
                                d.tolerance, d.max_iterations);
          }};
}

} // namespace mpsk
