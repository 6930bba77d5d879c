#pragma once
// Preconditioned conjugate gradients on a Kokkos Kernels CRS matrix (spmv, dot, axpby).
#include "mpsk/preconditioner.hpp"
#include "mpsk/types.hpp"

#include <memory>
#include <string>

namespace mpsk {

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
  // Matrix-vector products per iteration, the preconditioner's included.
  virtual int spmvPerIteration() const = 0;
};

std::unique_ptr<PressureSolver> makeCgSolver(const PreconditionerSettings& preconditioner,
                                             double tolerance, int max_iterations);

} // namespace mpsk
