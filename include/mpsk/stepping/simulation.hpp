#pragma once
// One semi-implicit MPS time step (MPS_SPEC.md section 2) and the run loop around it.
#include "mpsk/boundary/wall_guard.hpp"
#include "mpsk/config/deck.hpp"
#include "mpsk/core/lattice.hpp"
#include "mpsk/core/neighbours.hpp"
#include "mpsk/core/particles.hpp"
#include "mpsk/core/phase_timer.hpp"
#include "mpsk/io/checkpoint.hpp"
#include "mpsk/io/output.hpp"
#include "mpsk/parallel/halo.hpp"
#include "mpsk/physics/effects.hpp"
#include "mpsk/pressure/ppe.hpp"
#include "mpsk/pressure/pressure_source.hpp"
#include "mpsk/pressure/solvers/pressure_solver.hpp"
#include "mpsk/probes/probes.hpp"
#include "mpsk/scene/geometry.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mpsk {

struct StepReport {
  int step = 0;
  double time = 0.0;
  double dt = 0.0;
  SolveResult solve;
  PpeStats ppe;
  int surface = 0;
  double max_speed = 0.0;
  double max_pressure = 0.0;  // over fluid and wall particles (slamming loads)
  int wall_corrections = 0;   // fluid particles moved back out of a tank wall
  int gradient_fallbacks = 0; // corrected-gradient particles that used the standard gradient
  int removed = 0;            // fluid particles that left the domain (leave_domain = "remove")
  std::optional<CraterSample> crater;
};

struct RunSummary {
  int steps = 0;
  double time = 0.0;
  double wall_seconds = 0.0;
  double seconds_per_particle_step = 0.0;
  double mean_cg_iterations = 0.0;
  int max_cg_iterations = 0;
  int frames = 0;
  int solver_failures = 0;      // non-converged solves accepted under on_failure = "warn"
  long removed = 0;             // fluid particles removed on leaving the domain
  int rebalances = 0;           // re-cuts of the slabs of a decomposed run
  int balance_checks = 0;       // the checks that decide on a re-cut, and the fullest rank's
  double worst_imbalance = 1.0; // largest share over the mean they saw
  double halo_seconds = 0;      // its particle moves and ghost refreshes, on the busiest rank
  std::string halo_transfer;    // how those reached MPI (describe(HaloTransfer))
  std::optional<double> max_crater_depth, max_crater_time;
  std::string directory;
  PhaseTimes phases; // wall time per phase over the whole run
};

struct RunOptions {
  std::string output_directory; // overrides the deck's when non-empty
  bool progress = true;
  const Checkpoint* restart = nullptr; // continue from this state (the simulation restored it)
  HaloTransfer halo_transfer = HaloTransfer::Host; // on several ranks (chooseHaloTransfer)
  int slab_axis = -1;                              // the axis cut on several ranks (-1: auto)
};

template <int Dim> class Simulation {
public:
#ifdef MPSK_ENABLE_MPI
  using Halo = SlabHalo<Dim>;
#else
  using Halo = GhostExchange; // a build without MPI never decomposes
#endif

  // With a halo, one rank's part of a decomposed run: `seed` holds its slab's particles, `ids`
  // their seed indices, and the deck the whole scene's domain.
  Simulation(const Deck& deck, const ParticleSeed& seed, std::unique_ptr<Halo> halo = nullptr,
             const std::vector<int>& ids = {});
  ~Simulation();

  // Advances one step; throws RunError for instability, solver failure or escaping particles.
  StepReport step();
  RunSummary run(const RunOptions& options);

  Particles<Dim>& particles() {
    return _p;
  }
  const Particles<Dim>& particles() const {
    return _p;
  }
  double time() const {
    return _time;
  }
  int stepIndex() const {
    return _step;
  }
  double speedLimit() const {
    return _speed_limit;
  }
  const LatticeConstants& numberDensityConstants() const {
    return _nd;
  }
  const LatticeConstants& gradientConstants() const {
    return _grad;
  }
  const LatticeConstants& laplacianConstants() const {
    return _lap;
  }
  const NeighbourSearch<Dim>& neighbours() const {
    return _search;
  }
  const PressurePoissonSystem<Dim>& ppe() const {
    return _ppe;
  }
  const PressureSolver& ppeSolver() const {
    return *_solver;
  }
  // Wall time per phase since construction or the last reset.
  PhaseTimes& phaseTimes() {
    return _times;
  }

  // The state a restart needs, and putting it back (same deck, same particles; on several ranks
  // this rank's of the whole scene's, or with `own` the arrays of this rank's particles as they
  // are).
  void saveState(Checkpoint& c) const;
  void restoreState(const Checkpoint& c, bool own = false);

  // Rebuilds neighbours and number density at the current positions and copies a frame out.
  FrameData frame();
  // This rank's piece of frame `index` (output.frames = "per_rank"); rank 0 lists the frame.
  void writePiece(const FrameData& f, int index, const std::string& directory, FrameSeries* series);
  // Kinetic and potential energy of the fluid (potential only with gravity).
  std::pair<double, double> energies() const;
  // Surface energy of the surface-tension model (only with surface tension).
  std::optional<double> surfaceEnergy() const;
  const PressureSource& pressureSource() const {
    return *_source;
  }
  const std::optional<CraterProbe<Dim>>& craterProbe() const {
    return _crater;
  }

  // The phases of a step; public only because CUDA lambdas may not live in private members.
  void buildNeighbours();
  void wrapPeriodic();
  // Drops fluid particles outside the domain (kept order otherwise); returns how many.
  int removeEscaped();
  double chooseTimeStep() const;
  void explicitStep(double dt);
  void assemblePressure(double dt, StepReport& r);
  void solvePressure(StepReport& r);
  void correctVelocity(double dt, StepReport& r);
  void checkHealth(StepReport& r);
  std::string describeNeighbourhood(int i) const;
  int markSurface();
  // Migration, re-ordering and the ghosts of a decomposed run, before the neighbour search.
  void exchangeParticles();
  CraterSample sampleCrater() const;
  std::vector<std::pair<std::string, int>> particleArrays() const;

private:
  // Ghost values from their owners (no-ops on one rank), and sums and extrema over the ranks.
  template <class V> void refreshGhosts(const V& v) const;
  long globalSum(long v) const;
  double globalSum(double v) const;
  double globalMax(double v) const;
  double globalMin(double v) const;
  void ensureCapacity();
  std::unique_ptr<Halo> _halo;
  Deck _deck;
  Particles<Dim> _p;
  LatticeConstants _nd, _grad, _lap;
  NeighbourSearch<Dim> _search;
  std::vector<std::unique_ptr<ForceEffect<Dim>>> _forces;
  std::optional<Collision<Dim>> _collision;
  std::optional<WallGuard<Dim>> _wall_guard;
  std::unique_ptr<PressureSource> _source;
  Scalars _source_values;
  const SurfaceTensionModel<Dim>* _surface_tension = nullptr; // owned by _forces
  std::optional<CraterProbe<Dim>> _crater;
  PressurePoissonSystem<Dim> _ppe;
  std::unique_ptr<PressureSolver> _solver;
  Vectors<Dim> _work; // accelerations, then the pressure gradient
  double _time = 0.0;
  int _step = 0;
  double _max_speed = 0.0;
  double _speed_limit = 0.0;
  int _solver_failures = 0;
  long _removed = 0, _removed_this_step = 0;
  int _rebalances = 0;
  PhaseTimes _times;
};

// Estimated device memory of a scene in bytes (what `mpsk check` reports), from its particle
// counts by type and its domain; tests hold it against what a run allocates. `ghosts` >= 0: one
// rank of a decomposed run, whose counts include that many ghosts and whose domain is what it bins.
double estimateMemoryBytes(const Deck& deck, const SceneCounts& counts,
                           const std::array<Vec3, 2>& domain, long ghosts = -1);

// Runs a deck of either dimension.
RunSummary runDeck(const Deck& deck, const RunOptions& options);
// Continues the run saved in `c`; `deck` is the checkpoint's deck (with any new overrides). The
// particle arrays of `c` are dropped once restored.
RunSummary restartRun(const Deck& deck, Checkpoint c, const RunOptions& options);

// Set from SIGINT/SIGTERM: the run loop finishes its step, writes a checkpoint and stops.
void requestStop(int signal);

} // namespace mpsk
