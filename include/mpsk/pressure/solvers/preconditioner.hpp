#pragma once
// Preconditioners for CG on the PPE: z = M^-1 r with M symmetric positive definite.
//   jacobi      z = D^-1 r
//   polynomial  `degree` Jacobi-Richardson sweeps from z = D^-1 r: a polynomial of degree
//               `degree` in D^-1 A, positive definite for even degrees since the spectrum of
//               D^-1 A lies in (0, 2] for the diagonally dominant PPE
//   sgs         one symmetric (forward, then backward) multicolour Gauss-Seidel sweep from
//               z = 0 (Kokkos Kernels); the colouring is redone for every new matrix graph;
//               on several ranks each rank sweeps the block of its owned rows and columns
//   amg         one symmetric V-cycle of smoothed-aggregation algebraic multigrid, built on the
//               device; its hierarchy kept across matrices, its finest rows following the
//               particles through sorts and removals, until CG's iterations grow by half
//   none        z = r
// Each is one file in src/pressure/solvers/preconditioners/ with its registry entry.
#include "mpsk/core/types.hpp"

#include <KokkosSparse_CrsMatrix.hpp>

#include <memory>
#include <string>

namespace mpsk {

class GhostExchange;

using CrsMatrix = KokkosSparse::CrsMatrix<double, int, DeviceType, void, int>;
// A matrix's values rounded to single precision, in its entries' order.
using SingleValues = DeviceView<float*>;

class Preconditioner {
public:
  virtual ~Preconditioner() = default;
  virtual std::string name() const = 0;
  // Set-up for a freshly assembled matrix.
  virtual void compute(const CrsMatrix& a) = 0;
  // z = M^-1 r on the first a.numRows() entries.
  virtual void apply(const CrsMatrix& a, const Scalars& r, const Scalars& z) = 0;
  // After each solve: the iterations it took (a preconditioner that keeps its set-up across
  // matrices decides from them when to redo it).
  virtual void solved(int /*iterations*/) {}
  // The next compute() sets up from that matrix alone, as a run restarted from a checkpoint
  // written now would: a kept set-up would otherwise make the two runs' frames differ.
  virtual void setUpAfresh() {}
  // The unknowns were renumbered (a locality sort, particles removed): row i of the next matrix
  // is row order(i) of the last one, for i < kept, and the others are gone. A set-up that can
  // follow its rows keeps itself; the rest set up afresh.
  virtual void renumbered(const Indices& /*order*/, int /*kept*/) { setUpAfresh(); }
  // A's values in single precision when the preconditioner holds them for A itself (amg's finest
  // level with single values, one rank), else an empty view. The solver's products and its true
  // residual then read them too, so that CG solves the matrix it preconditions and reads 4 bytes
  // an entry instead of 8 (perf/README.md, "CG's products from the single values").
  virtual SingleValues singleValues(const CrsMatrix& /*a*/) const { return {}; }
  // Matrix-vector products one application costs (for the performance model).
  virtual int spmvPerApply() const { return 0; }
  // A line for the run's summary (what its set-ups cost), or nothing.
  virtual std::string summary() const { return {}; }
  // On several ranks: ghost entries to refresh before each product with A.
  void setGhostExchange(const GhostExchange* halo) { _halo = halo; }

protected:
  const GhostExchange* _halo = nullptr;
};

// amg's finest level in single precision by default on a GPU only: on one H200 its residuals took
// 7.27 against 8.16 ms a step of the study scene's 38.9; on two CPU cores the run took as long
// as with double and 8 % more memory (perf/README.md, "The multigrid's finest residuals").
constexpr bool single_values_by_default =
    !Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;

struct PreconditionerSettings {
  std::string kind = "jacobi"; // a name in preconditionerModels() (solver_registry.hpp)
  int degree = 2;              // polynomial degree (even)
  // amg: the finest level's residuals, and CG's products and true residual with them, read the
  // matrix's values rounded to single precision (4 bytes an entry instead of 8; sums and vectors
  // stay double)
  bool single_values = single_values_by_default;
};

std::unique_ptr<Preconditioner> makePreconditioner(const PreconditionerSettings& s);

// Inverse of the diagonal of a CRS matrix whose rows hold their diagonal entry (public for CUDA).
void inverseDiagonal(const CrsMatrix& a, Scalars inv_diag);

namespace detail {
// The first n entries of a work vector.
Scalars head(const Scalars& v, int n);
// Grows a work vector with some slack: particle counts change little from step to step.
void reserve(Scalars& v, int n, const char* label);
// The rows and columns of the first `owned` unknowns: what SGS sweeps on a rank of a decomposed
// run (other ranks' unknowns, the ghost columns, left out).
CrsMatrix ownedBlock(const CrsMatrix& a, int owned);
} // namespace detail

} // namespace mpsk
