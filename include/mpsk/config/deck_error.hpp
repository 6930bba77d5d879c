#pragma once
// The error of a deck that cannot run, thrown wherever the deck is read (parser, geometry, probes,
// decomposition); the message names the key, the value and what was expected.
#include <stdexcept>

namespace mpsk {

class DeckError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace mpsk
