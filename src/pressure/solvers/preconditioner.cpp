#include "mpsk/pressure/solvers/preconditioner.hpp"

#include "mpsk/pressure/solvers/solver_registry.hpp"

namespace mpsk {

void inverseDiagonal(const CrsMatrix& a, Scalars inv_diag) {
  auto rows = a.graph.row_map;
  auto cols = a.graph.entries;
  auto vals = a.values;
  Kokkos::parallel_for(
      "mpsk::Preconditioner::inverseDiagonal", Kokkos::RangePolicy<ExecSpace>(0, a.numRows()),
      KOKKOS_LAMBDA(int i) {
        double d = 0.0;
        for (int k = rows(i); k < rows(i + 1); ++k)
          if (cols(k) == i)
            d += vals(k);
        inv_diag(i) = d != 0.0 ? 1.0 / d : 1.0;
      });
}

namespace detail {

Scalars head(const Scalars& v, int n) {
  return Kokkos::subview(v, Kokkos::make_pair(0, n));
}

void reserve(Scalars& v, int n, const char* label) {
  if (static_cast<int>(v.extent(0)) < n)
    v = Scalars(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), n + n / 8);
}

} // namespace detail

std::unique_ptr<Preconditioner> makePreconditioner(const PreconditionerSettings& s) {
  return preconditionerModel(s.kind).make(s);
}

} // namespace mpsk
