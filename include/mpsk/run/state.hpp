#pragma once
// The state a restart needs, to a checkpoint and back: the checkpointed particle fields, the
// pressure source's history, the step's counters and the binning domain (so that a restart bins,
// and sums neighbours, in the same order).
#include "mpsk/io/checkpoint.hpp"
#include "mpsk/stepping/simulation.hpp"

#include <string>
#include <utility>
#include <vector>

namespace mpsk {

// The per-particle arrays of a checkpoint and their widths.
template <int Dim>
std::vector<std::pair<std::string, int>> checkpointedArrays(const Simulation<Dim>& sim);

// On several ranks: with per-rank checkpoints this rank's piece, else the whole scene's in seed
// order (collective; rank 0 writes it).
template <int Dim> void saveState(const Simulation<Dim>& sim, Checkpoint& c);

// Same deck, same particles: on several ranks this rank's of the whole scene's, or with `own` the
// arrays of this rank's particles as they are.
template <int Dim> void restoreState(Simulation<Dim>& sim, const Checkpoint& c, bool own = false);

} // namespace mpsk
