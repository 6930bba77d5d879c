// HYPRE PCG + BoomerAMG. The solver needs MPI and HYPRE (MPSK_ENABLE_MPI); its registry entry is
// in every build, so that `mpsk check` and the estimates know it and the parser can say what it
// needs.
#include "mpsk/pressure/solvers/solver_registry.hpp"

#include <algorithm>
#include <sstream>

#ifdef MPSK_ENABLE_MPI
#include "mpsk/parallel/ghost_exchange.hpp"
#include "mpsk/pressure/solvers/hypre_solver.hpp"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <cmath>
#include <numeric>
#include <vector>
#endif

namespace mpsk {

#ifdef MPSK_ENABLE_MPI

namespace detail {

class HypreAmgPcg final : public PressureSolver {
public:
  HypreAmgPcg(const AmgSettings& amg, double tolerance, int max_iterations)
      : _amg(amg), _tolerance(tolerance), _max_iterations(max_iterations) {}
  ~HypreAmgPcg() override { release(); }

  std::string name() const override { return "hypre-pcg+boomeramg"; }
  int spmvPerIteration() const override { return 1; } // the V-cycle is not counted

  void compute(const CrsMatrix& a) override {
    release();
    const int n = a.numRows();
    _owned = _halo ? _halo->owned() : n; // rows beyond are other ranks' (ghosts)
    auto rows = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.graph.row_map);
    auto cols = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.graph.entries);
    auto vals = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.values);
    // A row with its diagonal alone is decoupled: x_i = b_i / a_ii.
    _index.assign(n, -1);
    _diagonal.assign(n, 0.0);
    _coupled.clear();
    for (int i = 0; i < _owned; ++i) {
      const int begin = rows(i), end = rows(i + 1);
      if (end - begin == 1 && cols(begin) == i)
        _diagonal[i] = vals(begin);
      else {
        _index[i] = static_cast<int>(_coupled.size());
        _coupled.push_back(i);
      }
    }
    const int m = static_cast<int>(_coupled.size());
    _lower = 0; // this rank's first row of the global system
    MPI_Exscan(&m, &_lower, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    MPI_Allreduce(&m, &_global_rows, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    if (_global_rows == 0)
      return;
    // Global row of every local particle (-1: decoupled); ghosts learn theirs from the owner.
    std::vector<double> global(n, -1.0);
    for (int k = 0; k < m; ++k)
      global[_coupled[k]] = _lower + k;
    if (_halo)
      _halo->refreshHost(global.data());
    // Reduced rows; entries in decoupled columns move to the right-hand side at solve time.
    std::vector<HYPRE_Int> sizes(m), row_ids(m), col_ids;
    std::vector<HYPRE_Real> values;
    col_ids.reserve(a.nnz());
    values.reserve(a.nnz());
    _moved.clear();
    for (int k = 0; k < m; ++k) {
      const int i = _coupled[k];
      row_ids[k] = _lower + k;
      int count = 0;
      for (int e = rows(i); e < rows(i + 1); ++e) {
        const int j = cols(e);
        if (global[j] < 0.0) {
          _moved.push_back({k, j, vals(e)});
          continue;
        }
        col_ids.push_back(static_cast<HYPRE_Int>(global[j]));
        values.push_back(vals(e));
        ++count;
      }
      sizes[k] = count;
    }
    const HYPRE_Int lo = _lower, hi = _lower + m - 1;
    HYPRE_IJMatrixCreate(MPI_COMM_WORLD, lo, hi, lo, hi, &_A);
    HYPRE_IJMatrixSetObjectType(_A, HYPRE_PARCSR);
    HYPRE_IJMatrixSetRowSizes(_A, sizes.data());
    HYPRE_IJMatrixInitialize(_A);
    HYPRE_IJMatrixSetValues(_A, m, sizes.data(), row_ids.data(), col_ids.data(), values.data());
    HYPRE_IJMatrixAssemble(_A);
    HYPRE_IJMatrixGetObject(_A, reinterpret_cast<void**>(&_parA));
    for (HYPRE_IJVector* v : {&_b, &_x}) {
      HYPRE_IJVectorCreate(MPI_COMM_WORLD, lo, hi, v);
      HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
      HYPRE_IJVectorInitialize(*v);
      HYPRE_IJVectorAssemble(*v);
    }
    HYPRE_IJVectorGetObject(_b, reinterpret_cast<void**>(&_parb));
    HYPRE_IJVectorGetObject(_x, reinterpret_cast<void**>(&_parx));

    HYPRE_BoomerAMGCreate(&_precond);
    HYPRE_BoomerAMGSetMaxIter(_precond, 1); // one V-cycle per application
    HYPRE_BoomerAMGSetTol(_precond, 0.0);
    HYPRE_BoomerAMGSetCoarsenType(_precond, 10); // HMIS: parallel coarsening, sparse hierarchy
    HYPRE_BoomerAMGSetInterpType(_precond, 6);   // extended+i, the usual partner of HMIS
    HYPRE_BoomerAMGSetPMaxElmts(_precond, 4);
    HYPRE_BoomerAMGSetAggNumLevels(_precond, _amg.aggressive_levels);
    HYPRE_BoomerAMGSetRelaxType(_precond, 8); // l1 symmetric Gauss-Seidel: keeps PCG symmetric
    HYPRE_BoomerAMGSetStrongThreshold(_precond, _amg.strong_threshold);
    HYPRE_BoomerAMGSetPrintLevel(_precond, 0);
    HYPRE_ParCSRPCGCreate(MPI_COMM_WORLD, &_pcg);
    HYPRE_PCGSetMaxIter(_pcg, _max_iterations);
    HYPRE_PCGSetTwoNorm(_pcg, 1); // ||r||_2 against ||b||_2, as mpsk's own CG
    HYPRE_PCGSetPrintLevel(_pcg, 0);
    HYPRE_PCGSetPrecond(_pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), _precond);
    HYPRE_ParCSRPCGSetup(_pcg, _parA, _parb, _parx);
  }

  SolveResult solve(const CrsMatrix& a, const Scalars& b, Scalars& x) override {
    const int n = a.numRows();
    auto bs = Kokkos::subview(b, Kokkos::make_pair(0, n));
    auto xs = Kokkos::subview(x, Kokkos::make_pair(0, n));
    SolveResult result;
    const double b_norm = norm(bs, _halo);
    if (b_norm == 0.0) {
      Kokkos::deep_copy(xs, 0.0);
      result.converged = true;
      return result;
    }
    HYPRE_Int iterations = 0;
    auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bs);
    auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), xs);
    for (int i = 0; i < _owned; ++i)
      if (_index[i] < 0)
        hx(i) = hb(i) / _diagonal[i];
    refreshGhosts(hx); // decoupled ghost columns move to the right-hand side with their values
    const int m = static_cast<int>(_coupled.size());
    if (_global_rows > 0) {
      std::vector<HYPRE_Int> ids(m);
      std::iota(ids.begin(), ids.end(), _lower);
      std::vector<HYPRE_Real> rhs(m), guess(m);
      for (int k = 0; k < m; ++k) {
        rhs[k] = hb(_coupled[k]);
        guess[k] = hx(_coupled[k]);
      }
      for (const Moved& e : _moved)
        rhs[e.row] -= e.value * hx(e.column);
      HYPRE_IJVectorSetValues(_b, m, ids.data(), rhs.data());
      HYPRE_IJVectorSetValues(_x, m, ids.data(), guess.data());
      // Decoupled rows are solved exactly, so the full system's residual is the reduced one's.
      HYPRE_PCGSetTol(_pcg, 0.0);
      HYPRE_PCGSetAbsoluteTol(_pcg, _tolerance * b_norm);
      HYPRE_ParCSRPCGSolve(_pcg, _parA, _parb, _parx);
      HYPRE_ClearAllErrors(); // non-convergence is judged from the true residual below
      HYPRE_PCGGetNumIterations(_pcg, &iterations);
      HYPRE_IJVectorGetValues(_x, m, ids.data(), guess.data());
      for (int k = 0; k < m; ++k)
        hx(_coupled[k]) = guess[k];
      refreshGhosts(hx);
    }
    Kokkos::deep_copy(xs, hx);
    // The true residual on the device, as the CG reports it; the work vector lives across steps.
    if (static_cast<int>(_r.extent(0)) < n)
      _r = Scalars(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::HypreSolver::r"), n);
    auto r = Kokkos::subview(_r, Kokkos::make_pair(0, n));
    return trueResidualResult(a, bs, xs, r, b_norm, _tolerance, iterations, _halo);
  }

private:
  struct Moved {
    int row;      // reduced row
    int column;   // decoupled original column
    double value; // its entry
  };

  template <class H> void refreshGhosts(H& hx) const {
    if (_halo)
      _halo->refreshHost(hx.data());
  }

  void release() {
    if (_pcg)
      HYPRE_ParCSRPCGDestroy(_pcg);
    if (_precond)
      HYPRE_BoomerAMGDestroy(_precond);
    if (_A)
      HYPRE_IJMatrixDestroy(_A);
    if (_b)
      HYPRE_IJVectorDestroy(_b);
    if (_x)
      HYPRE_IJVectorDestroy(_x);
    _pcg = _precond = nullptr;
    _A = nullptr;
    _b = _x = nullptr;
  }

  AmgSettings _amg;
  double _tolerance;
  int _max_iterations;
  std::vector<int> _index, _coupled; // original -> reduced row (-1: decoupled), and back
  std::vector<double> _diagonal;
  std::vector<Moved> _moved;
  int _lower = 0, _owned = 0, _global_rows = 0;
  Scalars _r; // the true residual
  HYPRE_IJMatrix _A = nullptr;
  HYPRE_IJVector _b = nullptr, _x = nullptr;
  HYPRE_ParCSRMatrix _parA = nullptr;
  HYPRE_ParVector _parb = nullptr, _parx = nullptr;
  HYPRE_Solver _pcg = nullptr, _precond = nullptr;
};

} // namespace detail

std::unique_ptr<PressureSolver> makeHypreAmgSolver(const AmgSettings& amg, double tolerance,
                                                   int max_iterations) {
  return std::make_unique<detail::HypreAmgPcg>(amg, tolerance, max_iterations);
}
#endif

namespace {

// HYPRE PCG + BoomerAMG (one rank, one thread, on the host whatever the backend), per fluid
// particle (free-surface and dummy rows are solved directly, outside the AMG; per particle of any
// type the coarse drop, 36 % fluid, cost half what the tanks, 55-73 %, did): hydrostatic 3D
// 1.2e5-7.0e5 particles and the coarse drop on the 2-core machine (perf/README.md, 2026-12-16):
// 7.6-11.5 iterations, set-up 4.7-6.6 us, one iteration 1.05-1.64 us per fluid particle; 2D tanks
// 5-7 iterations.
constexpr double amg_setup = 5.7e-6;
constexpr double amg_iteration = 1.5e-6;

SolveCost amgCost(const Deck& deck, const SolveCostQuery& q) {
  SolveCost c;
  c.iterations = deck.dim == 3 ? 11.0 : 6.0;
  c.one_host_thread_a_rank = true;
  const double fluid_share = double(q.counts.fluid) / double(std::max(1L, q.counts.total()));
  c.seconds = fluid_share * (amg_setup + c.iterations * amg_iteration);
  std::ostringstream s;
  s << "HYPRE PCG + BoomerAMG on one host thread a rank, measured on the 2-core machine "
       "(perf/README.md): "
    << amg_setup * 1e6 << " us per fluid particle a step of set-up, " << amg_iteration * 1e6
    << " us per fluid particle per iteration, about " << c.iterations
    << " iterations whatever the size";
  c.basis = s.str();
  return c;
}

} // namespace

PressureSolverModel hypreAmgSolver() {
  return {"hypre-amg",
#ifdef MPSK_ENABLE_MPI
          true,
#else
          false,
#endif
          "MPSK_ENABLE_MPI, so without HYPRE",
          // The true residual; HYPRE's own copy and hierarchy live in host memory.
          [](const Deck&, const LinearSystemSize& s) { return s.rows * 8; }, amgCost,
          [](const Deck& d) -> std::unique_ptr<PressureSolver> {
#ifdef MPSK_ENABLE_MPI
            return makeHypreAmgSolver({d.amg_strong_threshold, d.amg_aggressive_levels},
                                      d.tolerance, d.max_iterations);
#else
            (void)d;
            return nullptr; // the parser refuses the name in a build without MPI
#endif
          }};
}

} // namespace mpsk
