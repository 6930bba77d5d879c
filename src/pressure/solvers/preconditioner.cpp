#include "mpsk/pressure/solvers/preconditioner.hpp"

#include "mpsk/parallel/ghost_exchange.hpp"

#include <KokkosBlas1_axpby.hpp>
#include <KokkosBlas1_mult.hpp>
#include <KokkosKernels_Handle.hpp>
#include <KokkosSparse_gauss_seidel.hpp>
#include <KokkosSparse_spmv.hpp>

#include <stdexcept>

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

// Grows a work vector with some slack: particle counts change little from step to step.
void reserve(Scalars& v, int n, const char* label) {
  if (static_cast<int>(v.extent(0)) < n)
    v = Scalars(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), n + n / 8);
}

class Identity final : public Preconditioner {
public:
  std::string name() const override { return "none"; }
  void compute(const CrsMatrix&) override {}
  void apply(const CrsMatrix&, const Scalars& r, const Scalars& z) override {
    Kokkos::deep_copy(z, r);
  }
};

class Jacobi : public Preconditioner {
public:
  std::string name() const override { return "jacobi"; }
  void compute(const CrsMatrix& a) override {
    reserve(_inv_diag, a.numRows(), "mpsk::Preconditioner::inv_diag");
    inverseDiagonal(a, _inv_diag);
  }
  void apply(const CrsMatrix& a, const Scalars& r, const Scalars& z) override {
    KokkosBlas::mult(0.0, z, 1.0, head(_inv_diag, a.numRows()), r);
  }

protected:
  Scalars _inv_diag;
};

class JacobiPolynomial final : public Jacobi {
public:
  explicit JacobiPolynomial(int degree) : _degree(degree) {}
  std::string name() const override { return "polynomial(" + std::to_string(_degree) + ")"; }
  int spmvPerApply() const override { return _degree; }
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
  Scalars _t;
};

// The rows and columns of the owned unknowns (the first `owned` of each): on several ranks every
// rank sweeps its own block, and the ghost columns (other ranks' unknowns) are left out.
CrsMatrix ownedBlock(const CrsMatrix& a, int owned) {
  auto rows = a.graph.row_map;
  auto cols = a.graph.entries;
  auto vals = a.values;
  CrsMatrix::row_map_type::non_const_type map("mpsk::Preconditioner::block_rows", owned + 1);
  Kokkos::parallel_scan(
      "mpsk::Preconditioner::ownedBlockCount", Kokkos::RangePolicy<ExecSpace>(0, owned),
      KOKKOS_LAMBDA(int i, int& offset, bool last) {
        int k = 0;
        for (int j = rows(i); j < rows(i + 1); ++j)
          k += cols(j) < owned;
        if (last)
          map(i + 1) = offset + k;
        offset += k;
      });
  int nnz = 0;
  Kokkos::deep_copy(nnz, Kokkos::subview(map, owned));
  CrsMatrix::index_type::non_const_type block_cols(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Preconditioner::block_cols"), nnz);
  CrsMatrix::values_type::non_const_type block_vals(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Preconditioner::block_values"), nnz);
  Kokkos::parallel_for(
      "mpsk::Preconditioner::ownedBlockFill", Kokkos::RangePolicy<ExecSpace>(0, owned),
      KOKKOS_LAMBDA(int i) {
        int k = map(i);
        for (int j = rows(i); j < rows(i + 1); ++j)
          if (cols(j) < owned) {
            block_cols(k) = cols(j);
            block_vals(k++) = vals(j);
          }
      });
  return CrsMatrix("mpsk::Preconditioner::owned_block", owned, owned, nnz, block_vals, map,
                   block_cols);
}

// On several ranks one sweep over each rank's owned block (block Jacobi between ranks, Gauss-Seidel
// within): still symmetric positive definite, so CG stays CG, but the preconditioner, and with it
// the iteration count, changes with the rank count.
class SymmetricGaussSeidel final : public Preconditioner {
public:
  using Handle = KokkosKernels::Experimental::KokkosKernelsHandle<int, int, double, ExecSpace,
                                                                  MemSpace, MemSpace>;
  std::string name() const override { return "sgs"; }
  void compute(const CrsMatrix& a) override {
    // The neighbour graph changes every step: colour it afresh.
    release();
    const bool ghosts = _halo && _halo->owned() < a.numRows();
    _block = ghosts ? ownedBlock(a, _halo->owned()) : a;
    _handle = std::make_unique<Handle>();
    _handle->create_gs_handle(KokkosSparse::GS_DEFAULT);
    const int n = _block.numRows();
    KokkosSparse::Experimental::gauss_seidel_symbolic(_handle.get(), n, n, _block.graph.row_map,
                                                      _block.graph.entries, true);
    KokkosSparse::Experimental::gauss_seidel_numeric(_handle.get(), n, n, _block.graph.row_map,
                                                     _block.graph.entries, _block.values, true);
  }
  void apply(const CrsMatrix& a, const Scalars& r, const Scalars& z) override {
    const int n = _block.numRows();
    if (n < a.numRows()) // ghost entries: other ranks' sweeps, refreshed before each product
      Kokkos::deep_copy(Kokkos::subview(z, Kokkos::make_pair(n, a.numRows())), 0.0);
    KokkosSparse::Experimental::symmetric_gauss_seidel_apply(
        _handle.get(), n, n, _block.graph.row_map, _block.graph.entries, _block.values, head(z, n),
        head(r, n), true, true, 1.0, 1);
  }
  ~SymmetricGaussSeidel() override { release(); }

private:
  void release() {
    if (_handle)
      _handle->destroy_gs_handle();
    _handle.reset();
  }

  CrsMatrix _block; // the matrix itself on one rank
  std::unique_ptr<Handle> _handle;
};

} // namespace detail

std::unique_ptr<Preconditioner> makePreconditioner(const PreconditionerSettings& s) {
  if (s.kind == "jacobi")
    return std::make_unique<detail::Jacobi>();
  if (s.kind == "none")
    return std::make_unique<detail::Identity>();
  if (s.kind == "sgs")
    return std::make_unique<detail::SymmetricGaussSeidel>();
  if (s.kind == "polynomial") {
    if (s.degree < 2 || s.degree % 2 != 0)
      throw std::invalid_argument("polynomial preconditioner degree must be even and >= 2");
    return std::make_unique<detail::JacobiPolynomial>(s.degree);
  }
  throw std::invalid_argument("unknown preconditioner " + s.kind);
}

} // namespace mpsk
