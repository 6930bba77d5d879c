#pragma once
// The force effects a deck can enable, one entry a model in src/physics/force_registry.cpp (in
// the spirit of SPlisHSPlasH's NonPressureForceRegistration): the step makes its effects from the
// list, `mpsk check` lists them and their time-step limits from it, the memory estimate counts
// their arrays from it. A model absent from the deck is not made: nothing allocated or launched.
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

struct ForceEffectModel {
  const char* name;                     // as `mpsk check` lists it among the effects
  bool (*enabled)(const Deck&);         // whether the deck asks for it
  std::string (*describe)(const Deck&); // `mpsk check`'s words for it when on
  // The largest stable time step the deck's settings allow, what limits it and its formula
  // (timeStepLimit null: none).
  double (*timeStepLimit)(const Deck&);
  const char* limit_name;
  std::string (*limitBasis)(const Deck&);
  double (*bytesPerParticle)(const Deck&); // device memory it holds a particle
  ForceEffectMaker<2> make2;
  ForceEffectMaker<3> make3;
};

// Every force effect, in the order the step adds their accelerations.
const std::vector<ForceEffectModel>& forceEffectModels();

// The effects the deck enables, in the registry's order.
template <int Dim>
std::vector<std::unique_ptr<ForceEffect<Dim>>> makeForceEffects(const Deck& deck,
                                                                const LatticeConstants& lap);

} // namespace mpsk
