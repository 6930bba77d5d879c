#pragma once
// The run loop around the step: output cadence (frames, CSV series, checkpoints), progress lines,
// signals and failure reports.
#include "mpsk/core/phase_timer.hpp"
#include "mpsk/io/checkpoint.hpp"
#include "mpsk/parallel/decomposition.hpp"
#include "mpsk/stepping/simulation.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mpsk {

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
  std::vector<std::string> probe_lines; // the probes' summaries (the crater's maximum depth)
  std::string solver_line;              // the pressure solver's (the multigrid's set-ups)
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

// Steps `sim` to the deck's end time, writing what the deck asks for; throws RunError (its report
// also in DIR/failure.txt) when a step fails.
template <int Dim> RunSummary runLoop(Simulation<Dim>& sim, const RunOptions& options);

// Set from SIGINT/SIGTERM: the run loop finishes its step, writes a checkpoint and stops.
void requestStop(int signal);

} // namespace mpsk
