#pragma once
// What the deck's errors show of a toml++ node: where it is, and its value as the user wrote it.
// Internal to the deck reader (src/config/deck_section.cpp, src/io/deck_parser.cpp).
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace mpsk {

// The deck's lines, so that errors quote a value exactly as the user wrote it.
struct DeckText {
  std::vector<std::string> lines;
  explicit DeckText(const std::string& text);
};

std::string where(const std::string& source, const toml::node* node); // file:line:column
std::string show(const toml::node& node, const DeckText* text);       // at most 60 characters

} // namespace mpsk
