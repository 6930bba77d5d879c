#pragma once
// The pressure solvers and CG preconditioners a deck can name (pressure.solver,
// pressure.preconditioner). Each model lives in its own file under src/pressure/solvers/ with
// its entry; src/pressure/solvers/solver_registry.cpp lists the entries once. The step makes
// its solver from the list, `mpsk check` describes it, the memory estimate counts what it holds
// and the cost model takes its measured figures from it.
#include "mpsk/config/deck.hpp"
#include "mpsk/core/particles.hpp"
#include "mpsk/pressure/solvers/pressure_solver.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mpsk {

// What the memory estimate knows of one rank's linear system.
struct LinearSystemSize {
  double rows = 0.0;     // particles of the rank, ghosts included (every particle has a row)
  double nonzeros = 0.0; // PPE entries
  double owned = 1.0;    // the share of rows the rank owns (1 on one rank)
  bool decomposed = false;
  double slack = 1.125;        // capacity growth of the CG vectors and lists
  double device_threads = 0.0; // a GPU's concurrency as Kokkos counts it; 0 on the host
  int dim = 3;
};

// Measured against Jacobi-preconditioned CG on the same scenes (perf/README.md).
struct RelativeCost {
  double iterations = 1.0; // iterations x
  double cost = 1.0;       // cost of one iteration x
  double flat = 0.0;       // > 0: this many iterations whatever the size (a multigrid's)
  bool measured = true;    // false: borrowed from the other backend until measured on this one
};

// Where the cost model runs: the backend and its workers.
struct SolveCostQuery {
  const SceneCounts& counts;
  bool gpu = false;  // CUDA
  bool host = false; // OpenMP or Serial
};

// A solve's measured cost per particle-step, and how it scales.
struct SolveCost {
  double iterations = 0.0;
  double seconds = 0.0; // per particle-step, as measured (2 threads on the host)
  // One host thread a rank whatever the backend (HYPRE), rather than the backend's workers.
  bool one_host_thread_a_rank = false;
  std::string basis; // the figures' words for `mpsk check`
};

struct PreconditionerModel {
  const char* name;                                      // pressure.preconditioner
  RelativeCost (*host)(const Deck&);                     // OpenMP, 2-core machine
  RelativeCost (*gpu)(const Deck&);                      // CUDA, H200
  double (*bytes)(const Deck&, const LinearSystemSize&); // device memory it holds
  std::unique_ptr<Preconditioner> (*make)(const PreconditionerSettings&);
};

struct PressureSolverModel {
  const char* name;    // pressure.solver
  bool built;          // false: this mpsk lacks what it needs
  const char* missing; // what that is (the parser's words)
  double (*bytes)(const Deck&, const LinearSystemSize&);
  SolveCost (*cost)(const Deck&, const SolveCostQuery&);
  std::unique_ptr<PressureSolver> (*make)(const Deck&);
};

const std::vector<PressureSolverModel>& pressureSolverModels();
const std::vector<PreconditionerModel>& preconditionerModels();
// The entries a deck names (std::invalid_argument for a name not listed).
const PressureSolverModel& pressureSolverModel(const std::string& name);
const PreconditionerModel& preconditionerModel(const std::string& name);

std::unique_ptr<PressureSolver> makePressureSolver(const Deck& deck);

// pressure.multigrid_values as this backend takes it: the deck's word, else
// single_values_by_default (single on a GPU, double on a CPU).
bool multigridSingleValues(const Deck& deck);

} // namespace mpsk
