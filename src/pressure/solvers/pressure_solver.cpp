#include "mpsk/pressure/solvers/pressure_solver.hpp"

#include "mpsk/parallel/ghost_exchange.hpp"

#include <KokkosBlas1_dot.hpp>
#include <KokkosBlas1_nrm2.hpp>
#include <KokkosSparse_spmv.hpp>

#include <cmath>

namespace mpsk {

namespace detail {

double dot(const Scalars& u, const Scalars& v, const GhostExchange* halo) {
  if (!halo)
    return KokkosBlas::dot(u, v);
  const auto mine = Kokkos::make_pair(0, halo->owned());
  return halo->sum(KokkosBlas::dot(Kokkos::subview(u, mine), Kokkos::subview(v, mine)));
}

double norm(const Scalars& v, const GhostExchange* halo) {
  return halo ? std::sqrt(dot(v, v, halo)) : KokkosBlas::nrm2(v);
}

SolveResult trueResidualResult(const CrsMatrix& a, const Scalars& b, const Scalars& x,
                               const Scalars& r, double b_norm, double tolerance, int iterations,
                               const GhostExchange* halo) {
  Kokkos::deep_copy(r, b);
  KokkosSparse::spmv("N", -1.0, a, x, 1.0, r);
  SolveResult result;
  result.iterations = iterations;
  result.relative_residual = norm(r, halo) / b_norm; // ghost rows are other ranks', unfinished
  result.converged = result.relative_residual <= 10.0 * tolerance;
  return result;
}

} // namespace detail

} // namespace mpsk
