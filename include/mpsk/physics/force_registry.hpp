#pragma once
// What the step makes of the deck's effects (in the spirit of SPlisHSPlasH's
// NonPressureForceRegistration): each entry of effectEntries() (config/model_entry.hpp: keys,
// check's words, limits, memory) that is a force names its maker in
// src/physics/force_registry.cpp. A model absent from the deck is not made: nothing allocated
// or launched.
#include "mpsk/config/deck.hpp"
#include "mpsk/core/lattice.hpp"
#include "mpsk/physics/effects.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mpsk {

template <int Dim>
using ForceEffectMaker = std::unique_ptr<ForceEffect<Dim>> (*)(const Deck&,
                                                               const LatticeConstants& laplacian);

struct ForceEffectMakers {
  const char* name; // its effect entry's
  ForceEffectMaker<2> make2;
  ForceEffectMaker<3> make3; // both null: the entry is no force (the step applies it itself)
};

// One line an effect entry.
const std::vector<ForceEffectMakers>& forceEffectMakers();

// The force effects the deck enables, in effectEntries()' order.
template <int Dim>
std::vector<std::unique_ptr<ForceEffect<Dim>>> makeForceEffects(const Deck& deck,
                                                                const LatticeConstants& lap);

} // namespace mpsk
