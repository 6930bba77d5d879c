#pragma once
// Turns the deck's shapes into particles on the l0 lattice (host side, once at start).
#include "mpsk/deck.hpp"
#include "mpsk/particles.hpp"

namespace mpsk {

struct SceneCounts {
  long fluid = 0, wall = 0, dummy = 0;
  long total() const { return fluid + wall + dummy; }
};

// Upper bound of the particle count, computed from shape volumes before anything is allocated.
long estimateParticles(const Deck& deck);

// Builds the particles; throws DeckError for shapes that overlap or hold no particle.
ParticleSeed buildParticles(const Deck& deck);

SceneCounts countParticles(const ParticleSeed& seed);

// The domain box: the deck's, or the particles' bounding box grown by a margin.
std::array<Vec3, 2> sceneDomain(const Deck& deck, const ParticleSeed& seed);

} // namespace mpsk
