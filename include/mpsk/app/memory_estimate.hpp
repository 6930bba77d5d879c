#pragma once
// What `mpsk check` says a scene will hold in device memory, before anything is allocated.
#include "mpsk/config/deck.hpp"
#include "mpsk/core/particles.hpp"

#include <array>

namespace mpsk {

// Estimated device memory of a scene in bytes (what `mpsk check` reports), from its particle
// counts by type and its domain; tests hold it against what a run allocates. `ghosts` >= 0: one
// rank of a decomposed run, whose counts include that many ghosts and whose domain is what it bins.
double estimateMemoryBytes(const Deck& deck, const SceneCounts& counts,
                           const std::array<Vec3, 2>& domain, long ghosts = -1);

// Neighbour pairs the search will list: a full sphere for fluid and wall particles, about 3/4 of
// one for dummy particles (the outer layers see nothing beyond the tank).
double estimateNeighbourPairs(const Deck& deck, const SceneCounts& counts);

} // namespace mpsk
