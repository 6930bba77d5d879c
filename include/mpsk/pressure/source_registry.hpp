#pragma once
// The pressure sources a deck can name (pressure.source), one entry a model in
// src/pressure/source_registry.cpp: the step makes its source from the list, `mpsk check` names
// it from it, the memory estimate counts its arrays (and those that travel with a particle to
// another rank) from it.
#include "mpsk/config/deck.hpp"
#include "mpsk/core/lattice.hpp"
#include "mpsk/pressure/pressure_source.hpp"

#include <memory>
#include <vector>

namespace mpsk {

struct PressureSourceModel {
  SourceModel model;  // the deck's choice
  const char* effect; // how `mpsk check` lists it among the effects (null: the default source)
  int arrays;         // per-particle doubles it holds
  int carried;        // of those, the ones that travel with their particle to another rank
  std::unique_ptr<PressureSource> (*make)(const Deck&, const LatticeConstants& number_density,
                                          const LatticeConstants& gradient);
};

const std::vector<PressureSourceModel>& pressureSourceModels();
// The entry of the deck's source.
const PressureSourceModel& pressureSourceModel(const Deck& deck);

} // namespace mpsk
