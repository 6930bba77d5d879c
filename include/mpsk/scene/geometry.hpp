#pragma once
// Turns the deck's shapes into particles on the l0 lattice (host side, once at start).
#include "mpsk/config/deck.hpp"
#include "mpsk/core/particles.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mpsk {

// Upper bound of the particle count, computed from shape volumes before anything is allocated.
long estimateParticles(const Deck& deck);

// Builds the particles; throws DeckError for shapes that overlap or hold no particle.
ParticleSeed buildParticles(const Deck& deck);

// Receives each particle as it is made: position, velocity, type, index of its shape.
using SeedSink = std::function<void(const double* x, const Vec3& u, int type, int shape)>;
// Makes the deck's particles in seed order, keeping none (a decomposed run's set-up keeps its
// slab's); throws DeckError for a scene too large or a shape that holds no particle. Returns
// the shapes' names, by shape index.
std::vector<std::string> generateParticles(const Deck& deck, const SeedSink& sink);

// A particle that makes the scene wrong: its seed index and what the deck must change.
struct SeedFault {
  long index;
  std::string message;
};
// The first particle (in the order given) within l0/2 of an earlier one: overlapping shapes.
// `x` holds dim coordinates a particle, `shape` each one's shape index; `index` their seed
// indices (empty: their positions in `x`).
std::optional<SeedFault> firstOverlap(const std::vector<double>& x, int dim,
                                      const std::vector<int>& shape, const std::vector<long>& index,
                                      const Deck& deck, const std::vector<std::string>& names);
// The complaint about a particle of shape `shape` at x outside the deck's domain, if it is.
std::optional<std::string> outsideDomain(const Deck& deck, const double* x,
                                         const std::string& shape);

// The domain box: the deck's, or the particles' bounding box grown by a margin.
std::array<Vec3, 2> sceneDomain(const Deck& deck, const ParticleSeed& seed);
// The same from the bounding box itself ({min, max} of the particles' coordinates).
std::array<Vec3, 2> sceneDomain(const Deck& deck, const std::array<Vec3, 2>& bounds);

} // namespace mpsk
