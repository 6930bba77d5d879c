// The energies probe (probes.csv): kinetic, potential and, with surface tension, surface energy
// at every frame. Every run has it; it reads no keys.
#include "mpsk/config/model_entry.hpp"

namespace mpsk {

ModelEntry energiesEntry() {
  return {"energies", nullptr, [](const Deck&) { return true; },
          [](const Deck& d) {
            return std::string(d.surface_tension
                                   ? "energies(kinetic, potential, surface; probes.csv)"
                                   : "energies(kinetic, potential; probes.csv)");
          }};
}

} // namespace mpsk
