#pragma once
// The pressure solver a deck asks for (pressure.solver, pressure.preconditioner): mpsk's CG on the
// device, or HYPRE's BoomerAMG-PCG where the build has MPI and HYPRE.
#include "mpsk/config/deck.hpp"
#include "mpsk/pressure/solvers/pressure_solver.hpp"

#include <memory>

namespace mpsk {

std::unique_ptr<PressureSolver> makePressureSolver(const Deck& deck);

} // namespace mpsk
