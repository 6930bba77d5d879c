// The smoothed-aggregation multigrid preconditioner (pressure.preconditioner = "amg"): CG's
// iterations do not grow as the tank is refined, the cycle is symmetric positive definite (what
// CG needs) also with a hierarchy kept from an earlier matrix and on a rank's owned block, and a
// set-up started afresh is the set-up a new preconditioner makes, bit for bit.
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/scene/geometry.hpp"
#include "mpsk/stepping/simulation.hpp"
#include "ppe_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace {

using namespace mpsk;

using test::assembleTankPpe;
using test::HostCrs;
using test::LoneRank;
using test::tank_deck;
using test::toHost;

Scalars randomVector(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Scalars v("v", n);
  auto h = Kokkos::create_mirror_view(v);
  for (int i = 0; i < n; ++i)
    h(i) = uniform(gen);
  Kokkos::deep_copy(v, h);
  return v;
}

std::vector<double> applied(Preconditioner& m, const CrsMatrix& a, const Scalars& r) {
  Scalars z("z", a.numRows());
  Kokkos::deep_copy(z, 1.0); // what apply() must overwrite
  m.apply(a, r, z);
  return toHost(z, a.numRows());
}

double dot(const std::vector<double>& u, const Scalars& v, int n) {
  const auto h = toHost(v, n);
  double s = 0.0;
  for (int i = 0; i < n; ++i)
    s += u[i] * h[i];
  return s;
}

// The same set-up, applied: bit for bit on the host; on CUDA to round-off, since Kokkos Kernels'
// SpGEMM sums a coarse entry's products in the order its threads arrive.
void expectSameCycle(const std::vector<double>& a, const std::vector<double>& b) {
#ifdef KOKKOS_ENABLE_CUDA
  ASSERT_EQ(a.size(), b.size());
  double scale = 0.0;
  for (double v : a)
    scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_NEAR(a[i], b[i], 1e-10 * scale) << i;
#else
  EXPECT_EQ(a, b);
#endif
}

// (M^-1 u, v) = (u, M^-1 v) and (u, M^-1 u) > 0 on random vectors, over the first n entries.
void expectSymmetricPositive(Preconditioner& m, const CrsMatrix& a, int n) {
  const Scalars u = randomVector(a.numRows(), 3), v = randomVector(a.numRows(), 4);
  const auto mu = applied(m, a, u), mv = applied(m, a, v);
  const double uv = dot(mu, v, n), vu = dot(mv, u, n);
  EXPECT_NEAR(uv, vu, 1e-10 * (std::abs(uv) + std::abs(vu))); // round-off of the cycle's sums
  EXPECT_GT(dot(mu, u, n), 0.0);
  EXPECT_GT(dot(mv, v, n), 0.0);
}

// On CUDA the multigrid does not run yet (its solve diverged and this suite hung on an H200,
// 2026-12-23; CUDA decks refuse it): the suite is skipped there.
#ifdef KOKKOS_ENABLE_CUDA
#define MPSK_SKIP_ON_CUDA() GTEST_SKIP() << "the multigrid does not yet run on CUDA (issue 28)"
#else
#define MPSK_SKIP_ON_CUDA() (void)0
#endif

struct TankSolve {
  int jacobi = 0, amg = 0, fluid = 0;
};

TankSolve solveTank(double l0) {
  const Deck deck = parseDeck(tank_deck, "tank", {"simulation.l0=" + std::to_string(l0)});
  Simulation<2> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  const CrsMatrix& a = sim.ppe().matrix();
  const int n = a.numRows();
  const HostCrs host(a);
  const auto b = toHost(sim.ppe().rhs(), n);
  TankSolve out;
  out.fluid = static_cast<int>(sim.particles().countOfType(Fluid));
  for (const char* kind : {"jacobi", "amg"}) {
    auto solver = makeCgSolver({kind}, deck.tolerance, 5000);
    solver->compute(a);
    Scalars x("x", n);
    const SolveResult res = solver->solve(a, sim.ppe().rhs(), x);
    EXPECT_TRUE(res.converged) << kind << " at l0 = " << l0;
    EXPECT_LT(host.trueRelativeResidual(b, toHost(x, n)), 10 * deck.tolerance) << kind;
    (std::string(kind) == "amg" ? out.amg : out.jacobi) = res.iterations;
  }
  std::printf("l0 %g: %d fluid, CG iterations jacobi %d, amg %d\n", l0, out.fluid, out.jacobi,
              out.amg);
  return out;
}

// Refining the 2D tank twice (16x the particles): Jacobi-CG's iterations grow as the square root
// of the condition number, ~ N^(1/2) = x4 in 2D; a multigrid's must not grow, and issue 28 asks
// them flat within 30 %. The bound on Jacobi (at least x2, half the x4 it should show) checks that
// the refinement made the problem harder, so that a flat count means something.
TEST(Multigrid, IterationsStayFlatAsTheTankIsRefined) {
  MPSK_SKIP_ON_CUDA();
  const TankSolve coarse = solveTank(0.01), fine = solveTank(0.0025);
  ASSERT_GT(fine.fluid, 12 * coarse.fluid);
  EXPECT_GE(fine.jacobi, 2 * coarse.jacobi);
  EXPECT_LE(fine.amg, 1.3 * coarse.amg);
  EXPECT_LT(fine.amg, fine.jacobi);
}

// The cycle on the matrix it was built for, then on a later step's matrix of the same size with
// the coarse levels kept: symmetric positive definite both times. After setUpAfresh() (a
// checkpoint) and after CG's iterations grew by half, the next set-up is a new one's (bit for bit
// on the host).
TEST(Multigrid, CycleIsSymmetricPositiveDefiniteAlsoWithAKeptHierarchy) {
  MPSK_SKIP_ON_CUDA();
  const Deck deck = parseDeck(tank_deck, "tank", {"simulation.l0=0.005"});
  Simulation<2> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  const CrsMatrix first("first", sim.ppe().matrix());
  auto kept = makePreconditioner({"amg"});
  kept->compute(first);
  const int n = first.numRows();
  expectSymmetricPositive(*kept, first, n);
  StepReport r;
  for (int s = 0; s < 10; ++s)
    sim.step();
  sim.buildNeighbours();
  sim.explicitStep(deck.dt);
  sim.assemblePressure(deck.dt, r);
  const CrsMatrix& later = sim.ppe().matrix();
  ASSERT_EQ(later.numRows(), n);
  kept->compute(later); // keeps its coarse levels
  expectSymmetricPositive(*kept, later, n);

  const auto fresh = [&]() {
    auto m = makePreconditioner({"amg"});
    m->compute(later);
    return applied(*m, later, randomVector(n, 5));
  };
  const auto kept_result = applied(*kept, later, randomVector(n, 5));
  EXPECT_NE(kept_result, fresh()); // the kept levels are the first matrix's
  kept->setUpAfresh();
  kept->compute(later);
  expectSameCycle(applied(*kept, later, randomVector(n, 5)), fresh());

  auto grown = makePreconditioner({"amg"});
  grown->compute(first);
  grown->solved(10);
  grown->solved(15); // within half again: kept
  grown->compute(later);
  EXPECT_NE(applied(*grown, later, randomVector(n, 5)), fresh());
  grown->solved(18); // 18 > 1.5 x 10 + 2: rebuilt at the next set-up
  grown->compute(later);
  expectSameCycle(applied(*grown, later, randomVector(n, 5)), fresh());
}

// On a rank of a decomposed run the cycle runs on the owned block: zero in the ghost entries
// (other ranks' cycles), symmetric positive definite on the owned ones.
TEST(Multigrid, OnSeveralRanksCyclesTheOwnedBlock) {
  MPSK_SKIP_ON_CUDA();
  const Deck deck = parseDeck(tank_deck, "tank");
  Simulation<2> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  const CrsMatrix& a = sim.ppe().matrix();
  const int n = a.numRows(), owned = n / 2;
  const LoneRank rank(owned);
  auto amg = makePreconditioner({"amg"});
  amg->setGhostExchange(&rank);
  amg->compute(a);
  const auto z = applied(*amg, a, randomVector(n, 6));
  for (int i = owned; i < n; ++i)
    ASSERT_EQ(z[i], 0.0) << i;
  expectSymmetricPositive(*amg, a, owned);
}

} // namespace
