// HYPRE's PCG + BoomerAMG on the assembled PPE (MPI builds): the true residual meets the
// tolerance, the pressure equals CG's within it, and the iteration count stays nearly flat as
// the lattice refines while Jacobi-preconditioned CG's grows with the side of the tank.
#include "mpsk/pressure/solvers/hypre_solver.hpp"
#include "ppe_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace mpsk;

struct Solved {
  int iterations = 0;
  double residual = 0.0;
  std::vector<double> x;
};

Solved solveWith(PressureSolver& solver, const Simulation<2>& sim) {
  const int n = sim.particles().count;
  solver.compute(sim.ppe().matrix());
  Scalars x("x", n);
  const SolveResult r = solver.solve(sim.ppe().matrix(), sim.ppe().rhs(), x);
  EXPECT_TRUE(r.converged) << solver.name() << ": " << r.iterations << " iterations, residual "
                           << r.relative_residual;
  const test::HostCrs host(sim.ppe().matrix());
  Solved s{r.iterations, 0.0, test::toHost(x, n)};
  s.residual = host.trueRelativeResidual(test::toHost(sim.ppe().rhs(), n), s.x);
  return s;
}

TEST(HypreAmg, MeetsToleranceAndMatchesCg) {
  const Deck deck = parseDeck(test::tank_deck, "tank");
  Simulation<2> sim(deck, buildParticles(deck));
  test::assembleTankPpe(sim, deck);
  auto amg = makeHypreAmgSolver({0.25}, deck.tolerance, 500);
  auto cg = makeCgSolver({"jacobi"}, 1e-12, 5000);
  const Solved a = solveWith(*amg, sim), c = solveWith(*cg, sim);
  EXPECT_LT(a.residual, 10 * deck.tolerance);
  double diff = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    diff = std::max(diff, std::abs(a.x[i] - c.x[i]));
    largest = std::max(largest, std::abs(c.x[i]));
  }
  // The error of a solve is at most cond(A) times its residual; 1e-5 of the largest value
  // leaves room for the tank's condition number at tolerance 1e-9.
  EXPECT_LT(diff, 1e-5 * largest) << "largest " << largest;
  EXPECT_GT(largest, 0.0);
}

// Tank sides of 15, 30 and 60 particles: CG + Jacobi needs ~ side iterations, AMG a few more
// at most (measured: AMG 5 / 6 / 7 against Jacobi 26 / 44 / 82 iterations at these sizes).
TEST(HypreAmg, IterationsStayFlatAsTheLatticeRefines) {
  std::vector<int> amg_its, jacobi_its;
  for (const double l0 : {0.02, 0.01, 0.005}) {
    const Deck deck = parseDeck(test::tank_deck, "tank", {"simulation.l0=" + std::to_string(l0)});
    Simulation<2> sim(deck, buildParticles(deck));
    test::assembleTankPpe(sim, deck);
    auto amg = makeHypreAmgSolver({0.25}, deck.tolerance, 500);
    auto cg = makeCgSolver({"jacobi"}, deck.tolerance, 5000);
    amg_its.push_back(solveWith(*amg, sim).iterations);
    jacobi_its.push_back(solveWith(*cg, sim).iterations);
    std::printf("l0 %g: %d particles, AMG %d, CG+Jacobi %d iterations\n", l0, sim.particles().count,
                amg_its.back(), jacobi_its.back());
  }
  EXPECT_GT(jacobi_its.back(), 2.5 * jacobi_its.front());
  EXPECT_LT(amg_its.back(), 1.6 * amg_its.front());
  EXPECT_LT(amg_its.back(), jacobi_its.back() / 5);
}

// A system of diagonal rows only (every particle Dirichlet or dummy) never reaches HYPRE.
TEST(HypreAmg, SolvesDecoupledRowsDirectly) {
  const Deck deck = parseDeck(test::tank_deck, "tank");
  Simulation<2> sim(deck, buildParticles(deck));
  test::assembleTankPpe(sim, deck);
  const int n = sim.particles().count;
  const CrsMatrix& full = sim.ppe().matrix();
  // The diagonal of the assembled matrix as a matrix of its own.
  auto rows = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), full.graph.row_map);
  auto cols = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), full.graph.entries);
  auto vals = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), full.values);
  Indices r("r", n + 1), c("c", n);
  Scalars v("v", n);
  auto hr = Kokkos::create_mirror_view(r);
  auto hc = Kokkos::create_mirror_view(c);
  auto hv = Kokkos::create_mirror_view(v);
  for (int i = 0; i < n; ++i) {
    hr(i) = i;
    hc(i) = i;
    for (int k = rows(i); k < rows(i + 1); ++k)
      if (cols(k) == i)
        hv(i) = vals(k);
  }
  hr(n) = n;
  Kokkos::deep_copy(r, hr);
  Kokkos::deep_copy(c, hc);
  Kokkos::deep_copy(v, hv);
  const CrsMatrix diagonal("diagonal", n, n, n, v, r, c);
  auto amg = makeHypreAmgSolver({0.25}, 1e-10, 10);
  amg->compute(diagonal);
  Scalars x("x", n);
  const SolveResult res = amg->solve(diagonal, sim.ppe().rhs(), x);
  EXPECT_TRUE(res.converged);
  EXPECT_EQ(res.iterations, 0);
  EXPECT_LT(res.relative_residual, 1e-14);
}

} // namespace
