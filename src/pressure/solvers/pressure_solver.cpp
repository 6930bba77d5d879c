#include "mpsk/pressure/solvers/pressure_solver.hpp"

#include "mpsk/core/row_lanes.hpp"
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

namespace {

// out(i) = b(i) - (A x)_i, or (A x)_i without b, A's entries read from `values`.
template <class Values>
void rowSums(const char* label, const CrsMatrix& a, const Values& values, const Scalars& b,
             const Scalars& x, const Scalars& out) {
  auto rows = a.graph.row_map;
  auto cols = a.graph.entries;
  const bool minus = b.extent(0) > 0;
  forEachRow(
      label, a.numRows(), KOKKOS_LAMBDA(int i, RowLanes lanes) {
        const int first = rows(i);
        const double ax = lanes.sum<double>(rows(i + 1) - first, [&](int k, double& s) {
          s += static_cast<double>(values(first + k)) * x(cols(first + k));
        });
        lanes.once([&] { out(i) = minus ? b(i) - ax : ax; });
      });
}

} // namespace

void product(const CrsMatrix& a, const SingleValues& values, const Scalars& x, const Scalars& y) {
  rowSums("mpsk::PressureSolver::singleProduct", a, values, Scalars(), x, y);
}

void residual(const CrsMatrix& a, const Scalars& b, const Scalars& x, const Scalars& t) {
  rowSums("mpsk::PressureSolver::residual", a, a.values, b, x, t);
}

void residual(const CrsMatrix& a, const SingleValues& values, const Scalars& b, const Scalars& x,
              const Scalars& t) {
  rowSums("mpsk::PressureSolver::singleResidual", a, values, b, x, t);
}

SolveResult trueResidualResult(const CrsMatrix& a, const Scalars& b, const Scalars& x,
                               const Scalars& r, double b_norm, double tolerance, int iterations,
                               const GhostExchange* halo, const SingleValues& single) {
  if (single.extent(0) > 0) {
    residual(a, single, b, x, r);
  } else {
    Kokkos::deep_copy(r, b);
    KokkosSparse::spmv("N", -1.0, a, x, 1.0, r);
  }
  SolveResult result;
  result.iterations = iterations;
  result.relative_residual = norm(r, halo) / b_norm; // ghost rows are other ranks', unfinished
  result.converged = result.relative_residual <= 10.0 * tolerance;
  return result;
}

} // namespace detail

} // namespace mpsk
