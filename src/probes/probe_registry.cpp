#include "mpsk/probes/probe.hpp"

#include "mpsk/config/registry.hpp"

#include <sstream>

namespace mpsk {

// Each maker is defined next to its probe, in its own file.
template <int Dim> std::unique_ptr<Probe<Dim>> makeEnergies(const Deck&);    // energies.cpp
template <int Dim> std::unique_ptr<Probe<Dim>> makeCraterDepth(const Deck&); // crater_probe.cpp

namespace {

template <int Dim> using ProbeMaker = std::unique_ptr<Probe<Dim>> (*)(const Deck&);

struct ProbeModel {
  const char* name;
  bool (*enabled)(const Deck&);
  std::string (*describe)(const Deck&);
  ProbeMaker<2> make2;
  ProbeMaker<3> make3;
};

const std::vector<ProbeModel>& probeModels() {
  static const std::vector<ProbeModel> models = {
      {"energies", [](const Deck&) { return true; },
       [](const Deck& d) {
         return std::string(d.surface_tension ? "energies(kinetic, potential, surface; probes.csv)"
                                              : "energies(kinetic, potential; probes.csv)");
       },
       makeEnergies<2>, makeEnergies<3>},
      {"crater", [](const Deck& d) { return d.crater.has_value(); },
       [](const Deck& d) {
         std::ostringstream s;
         s << "crater(axis";
         for (int k = 0; k + 1 < d.dim; ++k)
           s << (k ? ", " : " ") << d.crater->axis[k];
         s << ", radius " << (d.crater->radius > 0.0 ? d.crater->radius : 2.0 * d.l0)
           << " m; crater.csv)";
         return s.str();
       },
       makeCraterDepth<2>, makeCraterDepth<3>},
  };
  return models;
}

} // namespace

template <int Dim> std::vector<std::unique_ptr<Probe<Dim>>> makeProbes(const Deck& deck) {
  return makeEnabled<Dim>(probeModels(), deck);
}

std::string describeProbes(const Deck& deck) {
  return describeEnabled(probeModels(), deck, "");
}

template std::vector<std::unique_ptr<Probe<2>>> makeProbes<2>(const Deck&);
template std::vector<std::unique_ptr<Probe<3>>> makeProbes<3>(const Deck&);

} // namespace mpsk
