#pragma once
// A quiet start ([settle], issue 25): the scene's fluid at rest settles under the deck's own
// physics, its velocities damped, before t = 0, and the run starts from the packing it reached
// with every velocity zero. Fluid given a velocity (a falling drop) takes no part: it is placed
// as the deck builds it once the rest has settled. The settled particles go to DIR/settled.h5, a
// frame another run of the scene starts from (settle.from) without settling again.
#include "mpsk/config/deck.hpp"
#include "mpsk/core/particles.hpp"

#include <string>

namespace mpsk {

// The deck's particles with those at rest settled (or read from settle.from); `directory` gets
// settled.h5. Without [settle]: buildParticles(deck). Throws RunError if settling fails, DeckError
// for a settle.from file that is not of this scene.
ParticleSeed settledParticles(const Deck& deck, const std::string& directory);

// The particles of `seed` at rest (every wall and dummy, the fluid without a velocity) and the
// rest.
struct SeedParts {
  ParticleSeed at_rest, moving;
};
SeedParts splitAtRest(const ParticleSeed& seed);

} // namespace mpsk
