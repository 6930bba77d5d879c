// libFuzzer target for the deck parser and validator: any byte string must either parse into a
// deck or raise DeckError with a message; anything else (a crash, another exception, a hang, a
// sanitizer report) is a bug. Seeds: inputs/ and tests/decks/bad/.
#include "mpsk/io/deck_parser.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mpsk::Deck deck = mpsk::parseDeck(text, "fuzz.toml");
    if (!(deck.l0 > 0.0) || !(deck.dt > 0.0))
      std::abort(); // the validator lets no non-positive l0 or dt through
  } catch (const mpsk::DeckError& e) {
    if (std::string(e.what()).empty())
      std::abort(); // every refusal says why
  }
  return 0;
}
