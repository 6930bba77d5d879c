#pragma once
// Reads and validates a TOML deck. Host-only: kernel code never includes this header.
#include "mpsk/deck.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace mpsk {

// A deck that cannot run; the message names the key, the value and what was expected.
class DeckError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// `overrides` are "dotted.key=value" strings (value in TOML syntax) applied before validation.
Deck loadDeck(const std::string& path, const std::vector<std::string>& overrides = {});
Deck parseDeck(const std::string& text, const std::string& source,
               const std::vector<std::string>& overrides = {});

} // namespace mpsk
