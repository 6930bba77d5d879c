#pragma once
// What the registries of models share (force effects, boundaries, probes): an entry names itself,
// says whether a deck enables it and how `mpsk check` describes it, and makes it for 2D and 3D
// (make2, make3). These make and describe the entries a deck enables, in the list's order.
#include "mpsk/config/deck.hpp"
#include "mpsk/config/model_entry.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace mpsk {

template <int Dim, class Model, class... Args>
auto makeEnabled(const std::vector<Model>& models, const Deck& deck, const Args&... args) {
  using Made = decltype(models.front().make2(deck, args...));
  using Made3 = decltype(models.front().make3(deck, args...));
  std::vector<std::conditional_t<Dim == 2, Made, Made3>> made;
  for (const Model& m : models)
    if (m.enabled(deck)) {
      if constexpr (Dim == 2)
        made.push_back(m.make2(deck, args...));
      else
        made.push_back(m.make3(deck, args...));
    }
  return made;
}

// What a family's maker list makes of the model entries the deck enables, in the entries' order:
// each entry's makers are found by its name; a line whose makers are null makes nothing (the step
// applies that model itself).
template <int Dim, class Makers, class... Args>
auto makeNamed(const std::vector<ModelEntry>& entries, const std::vector<Makers>& makers,
               const Deck& deck, const Args&... args) {
  using Made = decltype(makers.front().make2(deck, args...));
  using Made3 = decltype(makers.front().make3(deck, args...));
  std::vector<std::conditional_t<Dim == 2, Made, Made3>> made;
  for (const ModelEntry& e : entries) {
    if (!e.enabled(deck))
      continue;
    const Makers* m = nullptr;
    for (const Makers& candidate : makers)
      if (std::string(candidate.name) == e.name)
        m = &candidate;
    if (!m)
      throw std::logic_error(std::string("model entry ") + e.name + " has no line of makers");
    if constexpr (Dim == 2) {
      if (m->make2)
        made.push_back(m->make2(deck, args...));
    } else if (m->make3) {
      made.push_back(m->make3(deck, args...));
    }
  }
  return made;
}

// The enabled entries' descriptions, space-separated (`none` without one).
template <class Model>
std::string describeEnabled(const std::vector<Model>& models, const Deck& deck,
                            const std::string& none) {
  std::string text;
  for (const Model& m : models)
    if (m.enabled(deck))
      text += (text.empty() ? "" : " ") + m.describe(deck);
  return text.empty() ? none : text;
}

} // namespace mpsk
