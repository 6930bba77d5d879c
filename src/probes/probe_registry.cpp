#include "mpsk/probes/probe.hpp"

#include "mpsk/config/registry.hpp"

namespace mpsk {

// Each maker is defined next to its probe, in its own file.
template <int Dim> std::unique_ptr<Probe<Dim>> makeEnergies(const Deck&);    // energies.cpp
template <int Dim> std::unique_ptr<Probe<Dim>> makeCraterDepth(const Deck&); // crater_probe.cpp

namespace {

template <int Dim> using ProbeMaker = std::unique_ptr<Probe<Dim>> (*)(const Deck&);

struct ProbeMakers {
  const char* name; // its probe entry's (config/probes/)
  ProbeMaker<2> make2;
  ProbeMaker<3> make3;
};

const std::vector<ProbeMakers>& probeMakers() {
  static const std::vector<ProbeMakers> makers = {
      {"energies", makeEnergies<2>, makeEnergies<3>},
      {"crater", makeCraterDepth<2>, makeCraterDepth<3>},
  };
  return makers;
}

} // namespace

template <int Dim> std::vector<std::unique_ptr<Probe<Dim>>> makeProbes(const Deck& deck) {
  return makeNamed<Dim>(probeEntries(), probeMakers(), deck);
}

std::string describeProbes(const Deck& deck) {
  return describeEnabled(probeEntries(), deck, "");
}

template std::vector<std::unique_ptr<Probe<2>>> makeProbes<2>(const Deck&);
template std::vector<std::unique_ptr<Probe<3>>> makeProbes<3>(const Deck&);

} // namespace mpsk
