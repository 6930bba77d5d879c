#pragma once
// A decomposed run's set-up (MPI builds): each rank makes only its slab of the deck's scene.
#include "mpsk/config/deck.hpp"
#include "mpsk/parallel/halo.hpp"

#include <array>
#include <vector>

namespace mpsk {

// What a rank of a decomposed run starts from: the slabs, the domain, and its slab's particles
// with their seed indices.
struct SlabStart {
  SlabLayout layout;
  std::array<Vec3, 2> domain;
  ParticleSeed seed;
  std::vector<int> ids;
};
// The deck's scene cut as chooseSlabs cuts it, and this rank's slab of it, as slabSeed would
// take it from buildParticles(deck), without holding the scene: the particles are made twice,
// first counted along each axis, then kept where they lie in the slab (or within l0/2 of it, to
// find overlapping shapes). Every rank throws the same DeckError as buildParticles would.
SlabStart startSlab(const Deck& deck, int rank, int ranks, double halo, int axis);

} // namespace mpsk
