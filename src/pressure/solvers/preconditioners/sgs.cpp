// Symmetric Gauss-Seidel: one forward, then backward, multicolour sweep from z = 0 (Kokkos
// Kernels); the colouring is redone for every new matrix graph; on several ranks each rank sweeps
// the block of its owned rows and columns.
#include "mpsk/parallel/ghost_exchange.hpp"
#include "mpsk/pressure/solvers/solver_registry.hpp"

#include <KokkosKernels_Handle.hpp>
#include <KokkosSparse_gauss_seidel.hpp>

namespace mpsk {

namespace detail {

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

PreconditionerModel sgsPreconditioner() {
  // Measured against Jacobi, recoloured every step (perf/README.md): iterations x 0.65 and cost
  // per iteration x 6.8 on the 2-core machine, x 0.63 and x 22 on the H200.
  return {"sgs",
          [](const Deck&) {
            return RelativeCost{0.65, 6.8};
          },
          [](const Deck&) {
            return RelativeCost{0.63, 22.0};
          },
          // SGS sweeps the owned rows and columns only: on a rank of a decomposed run a block of
          // them is cut out, and Kokkos Kernels keeps a permuted copy of what it sweeps, and
          // colours.
          [](const Deck&, const LinearSystemSize& s) {
            return (s.nonzeros * 12 * s.slack + s.rows * 16) * s.owned +
                   (s.decomposed ? s.nonzeros * 12 * s.owned : 0.0);
          },
          [](const PreconditionerSettings&) -> std::unique_ptr<Preconditioner> {
            return std::make_unique<detail::SymmetricGaussSeidel>();
          }};
}

} // namespace mpsk
