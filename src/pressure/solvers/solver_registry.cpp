#include "mpsk/pressure/solvers/solver_registry.hpp"

#include <stdexcept>

namespace mpsk {

// Each entry is defined next to its model, in its own file.
PressureSolverModel cgSolver();                 // cg_solver.cpp
PressureSolverModel hypreAmgSolver();           // hypre_solver.cpp
PreconditionerModel jacobiPreconditioner();     // preconditioners/jacobi.cpp
PreconditionerModel polynomialPreconditioner(); // preconditioners/polynomial.cpp
PreconditionerModel sgsPreconditioner();        // preconditioners/sgs.cpp
PreconditionerModel amgPreconditioner();        // preconditioners/amg.cpp
PreconditionerModel noPreconditioner();         // preconditioners/none.cpp

const std::vector<PressureSolverModel>& pressureSolverModels() {
  static const std::vector<PressureSolverModel> models = {cgSolver(), hypreAmgSolver()};
  return models;
}

const std::vector<PreconditionerModel>& preconditionerModels() {
  static const std::vector<PreconditionerModel> models = {
      jacobiPreconditioner(), polynomialPreconditioner(), sgsPreconditioner(), amgPreconditioner(),
      noPreconditioner()};
  return models;
}

namespace {
template <class Model>
const Model& named(const std::vector<Model>& models, const std::string& name, const char* family) {
  for (const Model& m : models)
    if (name == m.name)
      return m;
  throw std::invalid_argument(std::string("unknown ") + family + " " + name);
}
} // namespace

const PressureSolverModel& pressureSolverModel(const std::string& name) {
  return named(pressureSolverModels(), name, "pressure solver");
}

const PreconditionerModel& preconditionerModel(const std::string& name) {
  return named(preconditionerModels(), name, "preconditioner");
}

bool multigridSingleValues(const Deck& deck) {
  return deck.multigrid_values.empty() ? single_values_by_default
                                       : deck.multigrid_values == "single";
}

std::unique_ptr<PressureSolver> makePressureSolver(const Deck& deck) {
  return pressureSolverModel(deck.solver).make(deck);
}

} // namespace mpsk
