#pragma once
// Preconditioned conjugate gradients on a Kokkos Kernels CRS matrix (spmv, dot, axpby).
#include "mpsk/core/types.hpp"
#include "mpsk/pressure/solvers/preconditioner.hpp"

#include <memory>
#include <string>

namespace mpsk {

class GhostExchange;

struct SolveResult {
  int iterations = 0;
  double relative_residual = 0.0; // true residual ||b - Ax|| / ||b||, recomputed after the loop
  bool converged = false;
};

class PressureSolver {
public:
  virtual ~PressureSolver() = default;
  virtual std::string name() const = 0;
  // Numeric set-up for a freshly assembled matrix (preconditioner values).
  virtual void compute(const CrsMatrix& a) = 0;
  // Solves A x = b from the initial guess in x.
  virtual SolveResult solve(const CrsMatrix& a, const Scalars& b, Scalars& x) = 0;
  // The next compute() keeps nothing of earlier matrices (Preconditioner::setUpAfresh).
  virtual void setUpAfresh() {}
  // The unknowns were renumbered (Preconditioner::renumbered).
  virtual void renumbered(const Indices& /*order*/, int /*kept*/) { setUpAfresh(); }
  // Matrix-vector products per iteration, the preconditioner's included.
  virtual int spmvPerIteration() const = 0;
  // A line for the run's summary (the preconditioner's set-ups), or nothing.
  virtual std::string summary() const { return {}; }
  // On several ranks every rank owns its first rows; the rest are ghosts of other ranks' rows.
  void setGhostExchange(const GhostExchange* halo) { _halo = halo; }

protected:
  const GhostExchange* _halo = nullptr;
};

namespace detail {
// Dot product and 2-norm over the owned entries of every rank (all entries without a halo).
double dot(const Scalars& u, const Scalars& v, const GhostExchange* halo);
double norm(const Scalars& v, const GhostExchange* halo);

// What every solver reports: the true residual ||b - A x|| / ||b|| (computed in the work vector r,
// n entries), converged when it is within 10x the tolerance (round-off lets the true residual sit
// slightly above a recursive one that met the target; NaN never converges). With a halo the norm
// runs over every rank's owned rows (x's ghost entries must hold their owners' values). With
// `single`, A's entries are read from it (the matrix the solver solved), summed in double.
SolveResult trueResidualResult(const CrsMatrix& a, const Scalars& b, const Scalars& x,
                               const Scalars& r, double b_norm, double tolerance, int iterations,
                               const GhostExchange* halo = nullptr,
                               const SingleValues& single = {});

// y = A x and t = b - A x with A's entries read from `values` (A's own or single ones), each row
// summed in double in its entries' order.
void product(const CrsMatrix& a, const SingleValues& values, const Scalars& x, const Scalars& y);
void residual(const CrsMatrix& a, const Scalars& b, const Scalars& x, const Scalars& t);
void residual(const CrsMatrix& a, const SingleValues& values, const Scalars& b, const Scalars& x,
              const Scalars& t);
} // namespace detail

std::unique_ptr<PressureSolver> makeCgSolver(const PreconditionerSettings& preconditioner,
                                             double tolerance, int max_iterations);

} // namespace mpsk
