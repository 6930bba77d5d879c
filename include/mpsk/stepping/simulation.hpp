#pragma once
// One semi-implicit MPS time step (MPS_SPEC.md section 2); the run loop is in run/.
#include "mpsk/boundary/boundary.hpp"
#include "mpsk/config/deck.hpp"
#include "mpsk/core/lattice.hpp"
#include "mpsk/core/neighbours.hpp"
#include "mpsk/core/particles.hpp"
#include "mpsk/core/phase_timer.hpp"
#include "mpsk/parallel/decomposition.hpp"
#include "mpsk/physics/effects.hpp"
#include "mpsk/pressure/ppe.hpp"
#include "mpsk/pressure/pressure_source.hpp"
#include "mpsk/pressure/solvers/pressure_solver.hpp"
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
};

template <int Dim> class Simulation {
public:
  using Halo = Decomposition<Dim>; // only a decomposed run (an MPI build) has one

  // With a halo, one rank's part of a decomposed run: `seed` holds its slab's particles, `ids`
  // their seed indices, and the deck the whole scene's domain.
  Simulation(const Deck& deck, const ParticleSeed& seed, std::unique_ptr<Halo> halo = nullptr,
             const std::vector<int>& ids = {});
  ~Simulation();

  // Advances one step; throws RunError for instability, solver failure or escaping particles.
  StepReport step();

  Particles<Dim>& particles() { return _p; }
  const Particles<Dim>& particles() const { return _p; }
  double time() const { return _time; }
  int stepIndex() const { return _step; }
  double speedLimit() const { return _speed_limit; }
  const LatticeConstants& numberDensityConstants() const { return _nd; }
  const LatticeConstants& gradientConstants() const { return _grad; }
  const LatticeConstants& laplacianConstants() const { return _lap; }
  const NeighbourSearch<Dim>& neighbours() const { return _search; }
  const PressurePoissonSystem<Dim>& ppe() const { return _ppe; }
  const PressureSolver& ppeSolver() const { return *_solver; }
  // A checkpoint is being written: the next step's solver set-up starts afresh, as a restart's.
  void setUpSolverAfresh() { _solver->setUpAfresh(); }
  const Deck& deck() const { return _deck; }
  // This rank's part of a decomposition (none on one rank).
  const Halo* halo() const { return _halo.get(); }
  double maxSpeed() const { return _max_speed; }
  int solverFailures() const { return _solver_failures; }
  // Fluid particles this rank removed on leaving the domain, and the slabs' re-cuts.
  long removedHere() const { return _removed; }
  int rebalances() const { return _rebalances; }
  // The force effects the deck enabled, in the order the step adds them.
  const std::vector<std::unique_ptr<ForceEffect<Dim>>>& forces() const { return _forces; }
  // Sums and extrema over the ranks (the value itself on one rank).
  long globalSum(long v) const;
  double globalSum(double v) const;
  double globalMax(double v) const;
  double globalMin(double v) const;
  // Wall time per phase since construction or the last reset.
  PhaseTimes& phaseTimes() { return _times; }

  // What a restart carries besides the particle fields (run/state saves and restores it).
  struct Counters {
    int step = 0;
    double time = 0.0, max_speed = 0.0, speed_limit = 0.0;
    int solver_failures = 0;
    long removed = 0; // by this rank
  };
  Counters counters() const {
    return {_step, _time, _max_speed, _speed_limit, _solver_failures, _removed};
  }
  void setCounters(const Counters& k);
  // After the particles were replaced (a restart): the ghosts of a decomposed run.
  void rebuildGhosts();
  const PressureSource& pressureSource() const { return *_source; }
  PressureSource& pressureSource() { return *_source; }

  // The phases of a step; public only because CUDA lambdas may not live in private members.
  void buildNeighbours();
  // The boundaries' hooks (boundary/boundary.hpp): particles moved across periodic faces, taken
  // out (returns how many) or added (returns how many).
  void moveAcrossBoundaries();
  int removeLeaving();
  int addEntering();
  // A boundary beyond the deck's (the deck's are made from it); one that adds particles only on
  // one rank.
  void addBoundary(std::unique_ptr<Boundary<Dim>> b);
  double chooseTimeStep() const;
  void explicitStep(double dt);
  void assemblePressure(double dt, StepReport& r);
  void solvePressure(StepReport& r);
  void correctVelocity(double dt, StepReport& r);
  void checkHealth(StepReport& r);
  int markSurface();
  // Migration, re-ordering and the ghosts of a decomposed run, before the neighbour search.
  void exchangeParticles();

private:
  // Ghost values from their owners (no-ops on one rank), and sums and extrema over the ranks.
  template <class V> void refreshGhosts(const V& v) const;
  void ensureCapacity();
  std::unique_ptr<Halo> _halo;
  Deck _deck;
  Particles<Dim> _p;
  LatticeConstants _nd, _grad, _lap;
  NeighbourSearch<Dim> _search;
  std::vector<std::unique_ptr<ForceEffect<Dim>>> _forces;
  std::optional<Collision<Dim>> _collision;
  std::vector<std::unique_ptr<Boundary<Dim>>> _boundaries;
  unsigned _boundary_hooks = 0; // the union of their hooks
  std::unique_ptr<PressureSource> _source;
  Scalars _source_values;
  PressurePoissonSystem<Dim> _ppe;
  std::unique_ptr<PressureSolver> _solver;
  Vectors<Dim> _work;  // accelerations, then the pressure gradient
  Vectors<Dim> _shift; // operators.shifting's displacements (allocated when it is on)
  double _time = 0.0;
  int _step = 0;
  double _max_speed = 0.0;
  double _speed_limit = 0.0;
  int _solver_failures = 0;
  long _removed = 0, _removed_this_step = 0;
  int _rebalances = 0;
  PhaseTimes _times;
};

} // namespace mpsk
