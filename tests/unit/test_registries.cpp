// The registries and the deck parser agree: every registered model is a name the parser takes,
// the parser's list of names for an option family is the registry's, and what the step makes
// from a deck is the registered model of that name. (The parser stays free of Kokkos so that the
// fuzzer and the host-only compile of a CUDA build hold; these tests keep its names in step.)
#include "mpsk/config/model_entry.hpp"
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/physics/force_registry.hpp"
#include "mpsk/pressure/solvers/solver_registry.hpp"
#include "mpsk/pressure/source_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace mpsk;

const char* tank = R"(
[simulation]
dim = 2
l0 = 0.01
dt = 1e-3
end_time = 1.0
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0]
max = [0.2, 0.1]
)";

// The quoted names of the parser's "one of ..." message for `key` given a name it cannot know.
std::set<std::string> namesTheParserTakes(const std::string& key) {
  try {
    parseDeck(tank, "registry.toml", {key + "=\"no-such-model\""});
  } catch (const DeckError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(key.substr(key.find('.') + 1)), std::string::npos) << message;
    std::set<std::string> names;
    const std::regex quoted("\"([^\"]+)\"");
    const std::string listed = message.substr(message.find("one of"));
    for (std::sregex_iterator m(listed.begin(), listed.end(), quoted), end; m != end; ++m)
      names.insert((*m)[1]);
    return names;
  }
  ADD_FAILURE() << key << " = \"no-such-model\" was accepted";
  return {};
}

TEST(Registries, TheParserTakesExactlyTheRegisteredSolvers) {
  std::set<std::string> registered;
  for (const PressureSolverModel& m : pressureSolverModels())
    registered.insert(m.name);
  EXPECT_EQ(namesTheParserTakes("pressure.solver"), registered);
  for (const PressureSolverModel& m : pressureSolverModels()) {
    if (!m.built) { // named, and refused with what the build lacks
      try {
        parseDeck(tank, "registry.toml", {std::string("pressure.solver=\"") + m.name + "\""});
        ADD_FAILURE() << m.name << " accepted by a build without it";
      } catch (const DeckError& e) {
        EXPECT_NE(std::string(e.what()).find(m.missing), std::string::npos) << e.what();
      }
      continue;
    }
    const Deck d =
        parseDeck(tank, "registry.toml", {std::string("pressure.solver=\"") + m.name + "\""});
    EXPECT_EQ(d.solver, m.name);
    EXPECT_TRUE(modelEntry(solverEntries(), m.name).enabled(d));
    EXPECT_FALSE(modelEntry(solverEntries(), m.name).describe(d).empty());
  }
}

TEST(Registries, TheParserTakesExactlyTheRegisteredPreconditioners) {
  std::set<std::string> registered;
  for (const PreconditionerModel& m : preconditionerModels())
    registered.insert(m.name);
  EXPECT_EQ(namesTheParserTakes("pressure.preconditioner"), registered);
  for (const PreconditionerModel& m : preconditionerModels()) {
    const Deck d = parseDeck(tank, "registry.toml",
                             {std::string("pressure.preconditioner=\"") + m.name + "\""});
    const auto made = makePressureSolver(d);
    // The CG solver names itself after its preconditioner: the deck's model is the one made.
    EXPECT_EQ(made->name().rfind(std::string("cg+") + m.name, 0), 0u) << made->name();
    // The figures the estimates use are the measured ones: positive, Jacobi's the unit.
    for (const RelativeCost c : {m.host(d), m.gpu(d)}) {
      EXPECT_GT(c.iterations, 0.0) << m.name;
      EXPECT_GT(c.cost, 0.0) << m.name;
    }
  }
  const Deck d = parseDeck(tank, "registry.toml", {"pressure.preconditioner=\"jacobi\""});
  EXPECT_EQ(preconditionerModel("jacobi").host(d).iterations, 1.0);
  EXPECT_THROW(preconditionerModel("no-such-model"), std::invalid_argument);
}

TEST(Registries, TheParserTakesExactlyTheRegisteredPressureSources) {
  std::set<std::string> registered;
  for (const PressureSourceModel& m : pressureSourceModels())
    registered.insert(sourceName(m.model));
  EXPECT_EQ(namesTheParserTakes("pressure.source"), registered);
  for (const PressureSourceModel& m : pressureSourceModels()) {
    const Deck d = parseDeck(tank, "registry.toml",
                             {std::string("pressure.source=\"") + sourceName(m.model) + "\""});
    EXPECT_EQ(d.source_model, m.model);
    EXPECT_TRUE(modelEntry(sourceEntries(), sourceName(m.model)).enabled(d));
  }
}

// A key of another source or solver than the chosen one is refused, naming the models that
// take it; a tolerated coefficient of another model is kept unread, so that switching models with
// --set alone works on a deck that sets the old model's coefficients.
TEST(Registries, AKeyOfAModelNotChosenIsRefusedNamingItsModels) {
  for (const auto& [choice, family] : {std::pair{std::string("source"), &sourceEntries()},
                                       {std::string("solver"), &solverEntries()}})
    for (const ModelEntry& chosen : *family)
      for (const ModelEntry& other : *family)
        for (const std::string& k : other.keys) {
          if (std::find(chosen.keys.begin(), chosen.keys.end(), k) != chosen.keys.end())
            continue;
          const std::vector<std::string> set = {"pressure." + choice + "=\"" + chosen.name + "\"",
                                                "pressure." + k + "=2"};
          try {
            parseDeck(tank, "registry.toml", set);
            ADD_FAILURE() << k << " accepted with " << choice << " " << chosen.name;
          } catch (const DeckError& e) {
            const std::string message = e.what();
            if (message.find("without MPSK_ENABLE_MPI") != std::string::npos)
              continue; // the chosen model is not in this build: refused before its keys
            EXPECT_NE(message.find("pressure." + k), std::string::npos) << message;
            EXPECT_NE(message.find(std::string("\"") + other.name + "\""), std::string::npos)
                << message;
          }
        }
  for (const ModelEntry& source : sourceEntries())
    for (const ModelEntry& other : sourceEntries())
      for (const std::string& k : other.tolerated) {
        const std::vector<std::string> set = {
            "pressure.source=\"" + std::string(source.name) + "\"", "pressure." + k + "=0.5"};
        EXPECT_NO_THROW(parseDeck(tank, "registry.toml", set)) << source.name << " with " << k;
      }
}

// Every effect entry has one line of makers and every line an entry: a model added to one list
// and forgotten in the other fails here, not in a run.
TEST(Registries, EveryEffectEntryHasItsMakersAndEveryMakerItsEntry) {
  std::vector<std::string> entries, makers;
  for (const ModelEntry& e : effectEntries())
    entries.push_back(e.name);
  for (const ForceEffectMakers& m : forceEffectMakers()) {
    makers.push_back(m.name);
    EXPECT_EQ(m.make2 == nullptr, m.make3 == nullptr) << m.name; // a force in 2D is one in 3D
    EXPECT_NO_THROW(modelEntry(effectEntries(), m.name)) << m.name;
  }
  std::sort(entries.begin(), entries.end());
  std::sort(makers.begin(), makers.end());
  EXPECT_EQ(entries, makers);
  EXPECT_THROW(modelEntry(effectEntries(), "no-such-model"), std::invalid_argument);
}

// A model's keys are read by its entry: a key of a model the family lacks is an unknown key of
// the family's table, named with the keys the entries read.
TEST(Registries, TheFamilyTablesTakeTheKeysTheirEntriesRead) {
  for (const auto& [table, family] :
       {std::pair{std::string("effects"), &effectEntries()}, {"probes", &probeEntries()}}) {
    try {
      parseDeck(tank, "registry.toml", {table + ".no_such_model=true"});
      ADD_FAILURE() << table << ".no_such_model accepted";
    } catch (const DeckError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("unknown key " + table + ".no_such_model"), std::string::npos)
          << message;
      for (const ModelEntry& m : *family)
        if (m.read) // each entry reads the key of its own name
          EXPECT_NE(message.find(m.name), std::string::npos) << m.name << ": " << message;
    }
  }
}

} // namespace
