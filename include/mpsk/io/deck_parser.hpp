#pragma once
// Reads and validates a TOML deck. Host-only: kernel code never includes this header.
#include "mpsk/config/deck.hpp"
#include "mpsk/config/deck_error.hpp"

#include <string>
#include <vector>

namespace mpsk {

// `overrides` are "dotted.key=value" strings (value in TOML syntax) applied before validation.
Deck loadDeck(const std::string& path, const std::vector<std::string>& overrides = {});
Deck parseDeck(const std::string& text, const std::string& source,
               const std::vector<std::string>& overrides = {});

// Overrides given to a restart: throws DeckError naming the first that sets what the checkpoint's
// particles depend on (dimension, l0, domain, periodic axes, density, radii, source, geometry);
// end time, output, solver settings and effects' coefficients may change.
void checkRestartOverrides(const std::vector<std::string>& overrides);

} // namespace mpsk
