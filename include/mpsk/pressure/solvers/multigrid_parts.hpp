#pragma once
// The smoothed-aggregation multigrid's building blocks (defined in
// src/pressure/solvers/preconditioners/amg.cpp), declared so that tests can check each against a
// host reference on every backend.
#include "mpsk/pressure/solvers/preconditioner.hpp"

namespace mpsk::detail::amg {

// Row labels: an aggregate's number, or -1 for a row left to the smoother.
using Labels = CrsMatrix::index_type::non_const_type;

// The off-diagonal entries with |a_ij| >= theta max(m_i, m_j), m_i the largest |a_ik| of row i,
// as a symmetric matrix of ones.
CrsMatrix strongGraph(const CrsMatrix& a, double theta);
// Aggregates of a symmetric strength graph grown from a distance-2 independent set of roots.
Labels aggregate(const CrsMatrix& strong, int& count);
// A with only the strength graph's off-diagonal entries, the others added to the diagonal.
CrsMatrix filteredOperator(const CrsMatrix& a, double theta);
// P_tent(i, label(i)) = 1.
CrsMatrix tentativeProlongator(const Labels& labels, int n, int coarse);
// P = (I - w D^-1 A) P_tent.
CrsMatrix smoothedProlongator(const CrsMatrix& a, const CrsMatrix& tentative, const Labels& labels,
                              double w);
// The next level's strength graph: P_tent^T S P_tent less its diagonal, as ones.
CrsMatrix coarseGraph(const CrsMatrix& strong, const CrsMatrix& tentative,
                      const CrsMatrix& tentative_t);
// The finest level's values in single precision (`values` grown to hold them), and D^-1.
void singleValuesAndInverseDiagonal(const CrsMatrix& a, SingleValues& values, Scalars inverse);
// t = b - A x on the finest level, A's entries as stored or from `values`, summed in double.
void fineResidual(const CrsMatrix& a, const Scalars& b, const Scalars& x, const Scalars& t);
void fineResidual(const CrsMatrix& a, const SingleValues& values, const Scalars& b,
                  const Scalars& x, const Scalars& t);
// The transpose, its rows sorted by column.
CrsMatrix transpose(const CrsMatrix& p);
// Kokkos Kernels' SpGEMM accumulators: the backend's choice, or one named.
enum class Accumulator { Backend, Hashed, Dense, Memory };
// The sparse product A B.
CrsMatrix multiply(const CrsMatrix& a, const CrsMatrix& b,
                   Accumulator accumulator = Accumulator::Backend);
// The coarse operator R A P (R = P^T): P^T (A P) when A has at most `rows` rows, else the sum of
// P_b^T (A_b P) over blocks b of that many rows, so that only a block's A P is held at a time.
CrsMatrix galerkinProduct(const CrsMatrix& a, const CrsMatrix& p, const CrsMatrix& r, int rows);

} // namespace mpsk::detail::amg
