#pragma once
// Preconditioned conjugate gradients on a Kokkos Kernels CRS matrix (spmv, dot, axpby).
#include "mpsk/types.hpp"

#include <KokkosSparse_CrsMatrix.hpp>

#include <memory>
#include <string>

namespace mpsk {

using CrsMatrix = KokkosSparse::CrsMatrix<double, int, DeviceType, void, int>;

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
};

// preconditioner: "jacobi" or "none"
std::unique_ptr<PressureSolver> makeCgSolver(const std::string& preconditioner, double tolerance,
                                             int max_iterations);

} // namespace mpsk
