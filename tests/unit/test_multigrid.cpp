// The smoothed-aggregation multigrid preconditioner (pressure.preconditioner = "amg"): CG's
// iterations do not grow as the tank is refined, the cycle is symmetric positive definite (what
// CG needs) also with a hierarchy kept from an earlier matrix and on a rank's owned block, the
// hierarchy follows its particles through sorts and removals, a set-up started afresh is the
// set-up a new preconditioner makes, bit for bit, and the finest level's residuals sum in double
// from A's values as stored or in single precision, at the same iterations.
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/pressure/solvers/multigrid_parts.hpp"
#include "mpsk/scene/geometry.hpp"
#include "mpsk/stepping/simulation.hpp"
#include "ppe_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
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

// The same set-up, applied: bit for bit on every backend (the products' accumulators add each
// entry in a fixed order and their rows are sorted), which bitwise restarts need.
void expectSameCycle(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a, b);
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
    const auto xh = toHost(x, n);
    EXPECT_LT(host.trueRelativeResidual(b, xh), host.contractBound(b, xh, deck.tolerance, {kind}))
        << kind;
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

Indices toDevice(const std::vector<int>& h) {
  Indices v("copy", h.size());
  deviceCopy(std::vector<double>(h.begin(), h.end()), v);
  return v;
}

// Row i of the result is row order[i] of a, for i < kept, its columns renumbered alike and the
// dropped rows' columns left out: the PPE after a locality sort and a removal.
CrsMatrix renumberedMatrix(const CrsMatrix& a, const std::vector<int>& order, int kept) {
  const HostCrs h(a);
  std::vector<int> at(h.n(), -1), rows{0}, cols;
  std::vector<double> vals;
  for (int i = 0; i < kept; ++i)
    at[order[i]] = i;
  for (int i = 0; i < kept; ++i) {
    for (int k = h.rows[order[i]]; k < h.rows[order[i] + 1]; ++k)
      if (at[h.cols[k]] >= 0) {
        cols.push_back(at[h.cols[k]]);
        vals.push_back(h.vals[k]);
      }
    rows.push_back(static_cast<int>(cols.size()));
  }
  Scalars v("values", vals.size());
  deviceCopy(vals, v);
  return CrsMatrix("renumbered", kept, kept, static_cast<int>(vals.size()), v, toDevice(rows),
                   toDevice(cols));
}

Scalars renumberedVector(const Scalars& x, const std::vector<int>& order, int kept) {
  const auto h = toHost(x, static_cast<int>(order.size()));
  std::vector<double> picked(kept);
  for (int i = 0; i < kept; ++i)
    picked[i] = h[order[i]];
  Scalars v("renumbered", kept);
  deviceCopy(picked, v);
  return v;
}

// A locality sort renumbers the particles and a removal drops some: the hierarchy follows them
// (its finest prolongator's rows renumbered or dropped) instead of being built again. After the
// sort it is the same cycle in the new numbering, to the round-off of sums taken in another order;
// after a removal it is still symmetric positive definite, and CG on the remaining rows needs no
// more iterations than the run's rule for building afresh allows (1.5 x a fresh build's + 2).
TEST(Multigrid, HierarchyFollowsTheParticlesThroughSortsAndRemovals) {
  const Deck deck = parseDeck(tank_deck, "tank", {"simulation.l0=0.005"});
  Simulation<2> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  const CrsMatrix a("a", sim.ppe().matrix());
  const int n = a.numRows();
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i)
    order[i] = i;
  std::mt19937 gen(7);
  std::shuffle(order.begin(), order.end(), gen);

  auto m = makePreconditioner({"amg"});
  m->compute(a);
  const Scalars r = randomVector(n, 5);
  const auto z = applied(*m, a, r);
  m->renumbered(toDevice(order), n);
  const CrsMatrix sorted = renumberedMatrix(a, order, n);
  m->compute(sorted);
  const auto zs = applied(*m, sorted, renumberedVector(r, order, n));
  double worst = 0.0, largest = 0.0;
  for (int i = 0; i < n; ++i) {
    worst = std::max(worst, std::abs(zs[i] - z[order[i]]));
    largest = std::max(largest, std::abs(z[i]));
  }
  EXPECT_LT(worst, 1e-12 * largest);

  // A removal of particles off the liquid (free-surface rows, the diagonal alone: splash leaving
  // the domain), a stable partition with the kept rows first: followed.
  const auto removalOf = [](const std::vector<char>& gone) {
    std::vector<int> order;
    for (int pass = 0; pass < 2; ++pass)
      for (int i = 0; i < static_cast<int>(gone.size()); ++i)
        if (gone[i] == pass)
          order.push_back(i);
    return order;
  };
  const HostCrs host(sorted);
  std::vector<char> surface(n, 0);
  int dropped = 0;
  for (int i = 0; i < n && dropped < 40; ++i)
    if (host.rows[i + 1] - host.rows[i] == 1 && i % 3 == 0)
      surface[i] = 1, ++dropped;
  ASSERT_EQ(dropped, 40);
  const int kept = n - dropped;
  const std::vector<int> removal = removalOf(surface);
  m->renumbered(toDevice(removal), kept);
  const CrsMatrix fewer = renumberedMatrix(sorted, removal, kept);
  m->compute(fewer);
  expectSymmetricPositive(*m, fewer, kept);
  EXPECT_NE(m->summary().find("built 1 times"), std::string::npos) << m->summary();
  EXPECT_NE(m->summary().find("through 2 locality sorts and removals"), std::string::npos);

  const auto iterations = [&](bool follow) {
    auto solver = makeCgSolver({"amg"}, deck.tolerance, 5000);
    solver->compute(follow ? a : fewer);
    if (follow) {
      solver->renumbered(toDevice(order), n);
      solver->compute(sorted);
      solver->renumbered(toDevice(removal), kept);
      solver->compute(fewer);
    }
    const Scalars b = randomVector(kept, 9);
    Scalars x("x", kept);
    const SolveResult res = solver->solve(fewer, b, x);
    EXPECT_TRUE(res.converged);
    return res.iterations;
  };
  const int fresh = iterations(false), followed = iterations(true);
  std::printf("CG iterations after a sort and a removal: %d with the hierarchy followed, %d built "
              "afresh\n",
              followed, fresh);
  EXPECT_LE(followed, 1.5 * fresh + 2);

  // Unknowns removed (2 % of the rows, spread through the tank): a hole in the coarse space,
  // built again.
  std::vector<char> inside(kept, 0);
  for (int i = 0; i < kept; i += 50)
    inside[(i * 7919) % kept] = 1;
  const int left = kept - static_cast<int>(std::count(inside.begin(), inside.end(), 1));
  m->renumbered(toDevice(removalOf(inside)), left);
  m->compute(renumberedMatrix(fewer, removalOf(inside), left));
  EXPECT_NE(m->summary().find("1 after renumberings it could not follow"), std::string::npos)
      << m->summary();

  // Rows it never saw (particles added since the last set-up): built again.
  auto added = makePreconditioner({"amg"});
  added->compute(fewer);
  std::vector<int> longer(kept + 3);
  for (int i = 0; i < kept + 3; ++i)
    longer[i] = i;
  added->renumbered(toDevice(longer), kept + 3);
  added->compute(fewer);
  EXPECT_NE(added->summary().find("1 after renumberings it could not follow"), std::string::npos)
      << added->summary();
}

// The run's summary counts the hierarchy's builds by their cause: the first set-up, a set-up
// after setUpAfresh() (a checkpoint), one for a matrix of another size (the
// particle count changed) and one after CG's iterations grew by half; a kept set-up is none.
TEST(Multigrid, SummaryCountsTheBuildsByTheirCause) {
  const auto tank = [](double l0) {
    const Deck deck = parseDeck(tank_deck, "tank", {"simulation.l0=" + std::to_string(l0)});
    Simulation<2> sim(deck, buildParticles(deck));
    assembleTankPpe(sim, deck);
    return CrsMatrix("tank", sim.ppe().matrix());
  };
  const CrsMatrix small = tank(0.01), large = tank(0.005);
  auto m = makePreconditioner({"amg"});
  m->compute(small); // the first
  m->solved(10);
  m->compute(small); // kept
  m->setUpAfresh();
  m->compute(small); // afresh
  m->compute(large); // another size
  m->solved(10);
  m->solved(18); // 18 > 1.5 x 10 + 2
  m->compute(large);
  m->compute(large); // kept
  const std::string line = m->summary();
  EXPECT_NE(line.find("built 4 times"), std::string::npos) << line;
  EXPECT_NE(line.find("1 at the start, 1 after checkpoints, 0 after renumberings it could not "
                      "follow, 1 as the particle count changed, 1 as CG's iterations grew by half"),
            std::string::npos)
      << line;
}

// On a rank of a decomposed run the cycle runs on the owned block: zero in the ghost entries
// (other ranks' cycles), symmetric positive definite on the owned ones.
TEST(Multigrid, OnSeveralRanksCyclesTheOwnedBlock) {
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

// A 3D tank of ~1e4 particles: its coarse strength graphs have 16 and more neighbours a row,
// where Kokkos Kernels' distance-2 independent set switches to team kernels on a GPU.
const char* tank_deck_3d = R"(
[simulation]
dim = 3
l0 = 0.01
dt = 1e-3
end_time = 0.01
[effects]
gravity = [0.0, 0.0, -9.81]
[pressure]
tolerance = 1e-9
clip_negative = false
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.2, 0.2, 0.15]
[[geometry.tank]]
min = [0.0, 0.0, 0.0]
max = [0.2, 0.2, 0.2]
)";

// The finest level's residual t = b - A x, from A's values as stored and rounded to single
// precision, against the host's sums over each row in order, on the 3D tank's PPE (up to ~125
// entries a row). Bounds: a sum of m products in double is within m 2^-53 sum |a_k x_k| of the
// exact one, for the host's order and the GPU lanes' alike, so two orders differ by at most
// twice that; with values rounded to single precision the same holds against the host's sum of
// the rounded values, and that sum differs from A's by about 2^-24 sum |a_k x_k| (each rounding
// within 2^-24 |a_k|), which the double one must not. D^-1 from the same pass is inverseDiagonal's.
// CG's product y = A x from the single values (the solver reads them when the cycle holds them)
// is bounded the same way.
TEST(Multigrid, FinestResidualSumsInDoubleFromStoredOrSingleValues) {
  const Deck deck = parseDeck(tank_deck_3d, "tank");
  Simulation<3> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  const CrsMatrix& a = sim.ppe().matrix();
  const int n = a.numRows();
  const HostCrs host(a);
  const Scalars x = randomVector(n, 7), b = randomVector(n, 8);
  const auto xh = toHost(x, n), bh = toHost(b, n);
  SingleValues single;
  Scalars inverse("inverse", n), reference_inverse("reference_inverse", n);
  detail::amg::singleValuesAndInverseDiagonal(a, single, inverse);
  inverseDiagonal(a, reference_inverse);
  EXPECT_EQ(toHost(inverse, n), toHost(reference_inverse, n));
  Scalars t("t", n), ts("ts", n), ys("ys", n);
  detail::amg::fineResidual(a, b, x, t);
  detail::amg::fineResidual(a, single, b, x, ts);
  detail::product(a, single, x, ys);
  const auto th = toHost(t, n), tsh = toHost(ts, n), ysh = toHost(ys, n);
  int longest = 0;
  double largest_rounding = 0.0; // over rows, |single sum - double sum| / sum |a_k x_k|
  for (int i = 0; i < n; ++i) {
    double ax = 0.0, ax_single = 0.0, magnitude = 0.0;
    const int first = host.rows[i], m = host.rows[i + 1] - first;
    longest = std::max(longest, m);
    for (int k = first; k < first + m; ++k) {
      ax += host.vals[k] * xh[host.cols[k]];
      ax_single += double(float(host.vals[k])) * xh[host.cols[k]];
      magnitude += std::abs(host.vals[k] * xh[host.cols[k]]);
    }
    const double order = 2.0 * m * std::ldexp(magnitude, -53) + std::ldexp(std::abs(bh[i]), -52);
    ASSERT_NEAR(th[i], bh[i] - ax, order) << "row " << i;
    ASSERT_NEAR(tsh[i], bh[i] - ax_single, order) << "row " << i;
    ASSERT_NEAR(ysh[i], ax_single, 2.0 * m * std::ldexp(magnitude, -53)) << "row " << i;
    ASSERT_LE(std::abs(ax_single - ax), std::ldexp(magnitude, -24) * 1.0000001) << "row " << i;
    if (magnitude > 0.0)
      largest_rounding = std::max(largest_rounding, std::abs(tsh[i] - th[i]) / magnitude);
  }
  EXPECT_GE(longest, 100);                           // the 3D Laplacian's rows at r_e = 3.1 l0
  EXPECT_GT(largest_rounding, std::ldexp(1.0, -30)); // the single values were rounded
}

// With the finest level in single precision the cycle stays symmetric positive definite and CG
// converges in about as many iterations: the cycle differs from the double one by ~2^-24
// relative, far below what changes CG's rate, so at most one iteration more or fewer (where the
// residual crosses the tolerance). CG then solves the matrix of single values A_s (its products
// read them): its reported true residual is A_s's, within 10x the tolerance and within the sums'
// round-off (m 2^-53 |A_s||x| a row, twice for two orders) of the host's; against A itself the
// residual may exceed that by ||(A - A_s) x|| <= 2^-24 || |A| |x| || (each entry rounded within
// 2^-24 of itself), and no more. On the 2D tank at three sizes and the 3D tank.
// ||b - A x|| / ||b|| with A's values as stored and rounded to single precision, the bound on
// two summation orders' difference, and 2^-24 || |A| |x| || / ||b||.
struct RoundedResiduals {
  double stored = 0.0, single = 0.0, order = 0.0, rounding = 0.0;
};

RoundedResiduals roundedResiduals(const HostCrs& a, const std::vector<double>& b,
                                  const std::vector<double>& x) {
  double rr = 0.0, rs = 0.0, bb = 0.0, mm = 0.0, worst = 0.0;
  for (int i = 0; i < a.n(); ++i) {
    double ax = 0.0, as = 0.0, magnitude = 0.0;
    const int m = a.rows[i + 1] - a.rows[i];
    for (int k = a.rows[i]; k < a.rows[i + 1]; ++k) {
      ax += a.vals[k] * x[a.cols[k]];
      as += double(float(a.vals[k])) * x[a.cols[k]];
      magnitude += std::abs(a.vals[k] * x[a.cols[k]]);
    }
    rr += (b[i] - ax) * (b[i] - ax);
    rs += (b[i] - as) * (b[i] - as);
    bb += b[i] * b[i];
    mm += magnitude * magnitude;
    worst += std::pow(2.0 * m * std::ldexp(magnitude, -53) + std::ldexp(std::abs(b[i]), -52), 2);
  }
  const double nb = std::sqrt(bb);
  return {std::sqrt(rr) / nb, std::sqrt(rs) / nb, std::sqrt(worst) / nb,
          std::ldexp(std::sqrt(mm), -24) * 1.0000001 / nb};
}

TEST(Multigrid, SinglePrecisionFinestLevelKeepsCgsIterations) {
  const auto check = [](auto& sim, const Deck& deck, const char* what) {
    assembleTankPpe(sim, deck);
    const CrsMatrix& a = sim.ppe().matrix();
    const int n = a.numRows();
    const HostCrs host(a);
    const auto b = toHost(sim.ppe().rhs(), n);
    int iterations[2] = {};
    std::vector<double> pressures[2];
    for (const bool single : {true, false}) {
      auto m = makePreconditioner({"amg", 2, single});
      m->compute(a);
      expectSymmetricPositive(*m, a, n);
      auto solver = makeCgSolver({"amg", 2, single}, deck.tolerance, 5000);
      solver->compute(a);
      Scalars x("x", n);
      const SolveResult res = solver->solve(a, sim.ppe().rhs(), x);
      EXPECT_TRUE(res.converged) << what << (single ? " single" : " double");
      const auto xh = toHost(x, n);
      const RoundedResiduals e = roundedResiduals(host, b, xh);
      if (single) {
        std::printf("%s, single values: residual of A_s %.3g, of A %.3g, rounding bound %.3g\n",
                    what, e.single, e.stored, e.rounding);
        EXPECT_LT(e.single, 10 * deck.tolerance) << what;
        EXPECT_NEAR(res.relative_residual, e.single, e.order) << what;
        EXPECT_LE(e.stored, 10 * deck.tolerance + e.rounding) << what;
      } else {
        EXPECT_LT(e.stored, 10 * deck.tolerance) << what;
        EXPECT_NEAR(res.relative_residual, e.stored, e.order) << what;
      }
      iterations[single] = res.iterations;
      pressures[single] = xh;
    }
    double largest = 0.0, apart = 0.0; // how far the two matrices' pressures lie apart
    for (int i = 0; i < n; ++i) {
      largest = std::max(largest, std::abs(pressures[0][i]));
      apart = std::max(apart, std::abs(pressures[1][i] - pressures[0][i]));
    }
    std::printf("%s: CG iterations, finest level single %d, double %d; pressures apart by %.3g "
                "of the largest\n",
                what, iterations[1], iterations[0], apart / largest);
    EXPECT_NEAR(iterations[1], iterations[0], 1) << what;
  };
  for (const char* l0 : {"0.01", "0.005", "0.0025"}) {
    const Deck deck = parseDeck(tank_deck, "tank", {std::string("simulation.l0=") + l0});
    Simulation<2> sim(deck, buildParticles(deck));
    check(sim, deck, (std::string("2D tank, l0 = ") + l0).c_str());
  }
  const Deck deck = parseDeck(tank_deck_3d, "tank");
  Simulation<3> sim(deck, buildParticles(deck));
  check(sim, deck, "3D tank");
}

using Rows = std::vector<std::map<int, double>>;

std::vector<int> labelsOnHost(const detail::amg::Labels& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  return std::vector<int>(h.data(), h.data() + h.extent(0));
}

Rows rowsOf(const HostCrs& a) {
  Rows out(a.n());
  for (int i = 0; i < a.n(); ++i)
    for (int k = a.rows[i]; k < a.rows[i + 1]; ++k)
      out[i][a.cols[k]] += a.vals[k];
  return out;
}

// A B by rows: every product a_ik b_kj lands in (i, j), a zero sum too, as in a symbolic phase.
Rows hostProduct(const Rows& a, const Rows& b) {
  Rows c(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (const auto& [k, aik] : a[i])
      for (const auto& [j, bkj] : b[k])
        c[i][j] += aik * bkj;
  return c;
}

Rows hostTranspose(const Rows& a, int columns) {
  Rows t(columns);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (const auto& [j, v] : a[i])
      t[j][static_cast<int>(i)] = v;
  return t;
}

// Same pattern, each row's values within round-off of its largest |entry| (the sums' order
// differs from Kokkos Kernels', 1e-12 leaves room for a few hundred terms at 1e-16 each).
void expectSameMatrix(const CrsMatrix& device, const Rows& reference, const char* what) {
  const HostCrs h(device);
  ASSERT_EQ(h.n(), static_cast<int>(reference.size())) << what;
  const Rows got = rowsOf(h);
  int pattern = 0, values = 0;
  for (int i = 0; i < h.n(); ++i) {
    double scale = 0.0;
    for (const auto& [j, v] : reference[i])
      scale = std::max(scale, std::abs(v));
    if (got[i].size() != reference[i].size() || h.rows[i + 1] - h.rows[i] != int(got[i].size()))
      ++pattern; // a missing, extra or repeated column
    for (const auto& [j, v] : reference[i]) {
      const auto it = got[i].find(j);
      if (it == got[i].end())
        continue;
      if (!(std::abs(it->second - v) <= 1e-12 * scale))
        ++values;
    }
  }
  EXPECT_EQ(pattern, 0) << what << ": rows whose columns differ from the host's";
  EXPECT_EQ(values, 0) << what << ": rows whose values differ from the host's";
}

void expectSymmetric(const Rows& a, double tolerance, const char* what) {
  int asymmetric = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (const auto& [j, v] : a[i]) {
      const auto it = a[j].find(static_cast<int>(i));
      const double back = it == a[j].end() ? 0.0 : it->second;
      if (!(std::abs(back - v) <= tolerance * std::abs(v)))
        ++asymmetric;
    }
  EXPECT_EQ(asymmetric, 0) << what;
}

// Each building block of every level, on the device, against the same step done on the host: the
// strength graph symmetric without its diagonal, every row with a strong neighbour in an
// aggregate (the independent set is maximal at distance 2) and the aggregates the same on a
// second call, P_tent, P^T, P = (I - w D^-1 A) P_tent, P^T A P (symmetric to round-off) and the
// next strength graph as the host computes them.
TEST(Multigrid, EachLevelMatchesAHostReference) {
  const Deck deck = parseDeck(tank_deck_3d, "tank3d");
  Simulation<3> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  CrsMatrix a = sim.ppe().matrix();
  CrsMatrix strong = detail::amg::strongGraph(a, 0.8);
  int levels = 0;
  while (a.numRows() > 400 && levels < 12) {
    const int n = a.numRows();
    const Rows s = rowsOf(HostCrs(strong));
    expectSymmetric(s, 0.0, "strength graph");
    for (int i = 0; i < n; ++i)
      ASSERT_EQ(s[i].count(i), 0u) << "a strength graph's diagonal, row " << i;

    int count = 0, again = 0;
    const auto labels = labelsOnHost(detail::amg::aggregate(strong, count));
    EXPECT_EQ(labels, labelsOnHost(detail::amg::aggregate(strong, again))) << "level " << levels;
    ASSERT_EQ(count, again);
    ASSERT_GT(count, 0);
    std::vector<int> size(count, 0);
    for (int i = 0; i < n; ++i) {
      ASSERT_GE(labels[i], s[i].empty() ? -1 : 0) << "row " << i << " of level " << levels;
      ASSERT_LT(labels[i], count);
      ASSERT_TRUE(!s[i].empty() || labels[i] == -1) << "a row without strong neighbours";
      if (labels[i] >= 0)
        ++size[labels[i]];
    }
    for (int c = 0; c < count; ++c)
      ASSERT_GT(size[c], 0) << "aggregate " << c << " is empty";

    const auto device_labels = detail::amg::aggregate(strong, again);
    const CrsMatrix t = detail::amg::tentativeProlongator(device_labels, n, count);
    Rows t_ref(n);
    for (int i = 0; i < n; ++i)
      if (labels[i] >= 0)
        t_ref[i][labels[i]] = 1.0;
    expectSameMatrix(t, t_ref, "P_tent");
    const CrsMatrix tt = detail::amg::transpose(t);
    const Rows tt_ref = hostTranspose(t_ref, count);
    expectSameMatrix(tt, tt_ref, "P_tent^T");
    const HostCrs tt_host(tt);
    for (int r = 0; r < count; ++r)
      ASSERT_TRUE(std::is_sorted(tt_host.cols.begin() + tt_host.rows[r],
                                 tt_host.cols.begin() + tt_host.rows[r + 1]))
          << "row " << r << " of a transpose";

    const Rows a_ref = rowsOf(HostCrs(a));
    const double w = 0.7;
    const CrsMatrix p = detail::amg::smoothedProlongator(a, t, device_labels, w);
    Rows p_ref = hostProduct(a_ref, t_ref);
    for (int i = 0; i < n; ++i)
      for (auto& [j, v] : p_ref[i])
        v = (j == labels[i] ? 1.0 : 0.0) - w * v / a_ref[i].at(i);
    expectSameMatrix(p, p_ref, "P");
    const CrsMatrix r = detail::amg::transpose(p);
    const Rows r_ref = hostTranspose(p_ref, count);
    expectSameMatrix(r, r_ref, "P^T");
    const CrsMatrix next = detail::amg::multiply(r, detail::amg::multiply(a, p));
    const Rows next_ref = hostProduct(r_ref, hostProduct(a_ref, p_ref));
    expectSameMatrix(next, next_ref, "P^T A P");
    expectSymmetric(next_ref, 1e-10, "the host's P^T A P");

    const CrsMatrix next_strong = detail::amg::coarseGraph(strong, t, tt);
    Rows g_ref = hostProduct(tt_ref, hostProduct(s, t_ref));
    for (int c = 0; c < count; ++c) {
      g_ref[c].erase(c);
      for (auto& [j, v] : g_ref[c])
        v = 1.0; // a graph: ones
    }
    expectSameMatrix(next_strong, g_ref, "next strength graph");
    std::printf("level %d: %d rows, %.1f strong neighbours a row, %d aggregates\n", levels, n,
                double(strong.nnz()) / n, count);
    if (count > 0.8 * n)
      break;
    a = next;
    strong = next_strong;
    ++levels;
  }
  EXPECT_GE(levels, 2);
}

// The finest level's prolongator is smoothed with A filtered: the entries with |a_ij| >= theta
// max(m_i, m_j) kept (m_i the largest off-diagonal |a_ik| of row i), the others added to the
// diagonal, so that each row sums as A's does (A's constants stay in its near null space) and the
// matrix stays symmetric. Against the same filter done on the host, at the multigrid's 0.5.
TEST(Multigrid, FilteredOperatorKeepsTheStrongEntriesAndTheRowSums) {
  const Deck deck = parseDeck(tank_deck_3d, "tank3d");
  Simulation<3> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  const CrsMatrix& a = sim.ppe().matrix();
  const double theta = 0.5;
  const Rows a_ref = rowsOf(HostCrs(a));
  const int n = static_cast<int>(a_ref.size());
  std::vector<double> largest(n, 0.0);
  for (int i = 0; i < n; ++i)
    for (const auto& [j, v] : a_ref[i])
      if (j != i)
        largest[i] = std::max(largest[i], std::abs(v));
  Rows f_ref(n);
  for (int i = 0; i < n; ++i) {
    f_ref[i][i] = 0.0;
    for (const auto& [j, v] : a_ref[i]) {
      const bool kept =
          j != i && std::abs(v) > 0.0 && std::abs(v) >= theta * std::max(largest[i], largest[j]);
      (kept ? f_ref[i][j] : f_ref[i][i]) += v;
    }
  }
  const CrsMatrix f = detail::amg::filteredOperator(a, theta);
  expectSameMatrix(f, f_ref, "filtered A");
  expectSymmetric(rowsOf(HostCrs(f)), 1e-12, "filtered A");
  const Rows got = rowsOf(HostCrs(f));
  for (int i = 0; i < n; ++i) {
    double sum_a = 0.0, sum_f = 0.0, scale = 0.0;
    for (const auto& [j, v] : a_ref[i]) {
      sum_a += v;
      scale = std::max(scale, std::abs(v));
    }
    for (const auto& [j, v] : got[i])
      sum_f += v;
    ASSERT_NEAR(sum_f, sum_a, 1e-12 * scale * a_ref[i].size()) << "row " << i;
  }
  EXPECT_LT(f.nnz(), a.nnz()) << "nothing was filtered";
  std::printf("filtered A: %.1f entries a row, A %.1f\n", double(f.nnz()) / n, double(a.nnz()) / n);
}

// The aggregates of a 27-point lattice graph, 26 neighbours a row (where Kokkos Kernels'
// distance-2 independent set runs team kernels on a GPU; the tank's graphs have fewer): every
// row in an aggregate, the same on a second call, and as many aggregates as roots 3 to 5 lattice
// steps apart allow on a 24^3 lattice (roots at distance > 2 are >= 3 steps apart in some
// direction, and every row lies within 2 steps of one): between (24/5)^3 = 110 and (24/3)^3 = 512.
TEST(Multigrid, AggregatesADenseLatticeGraph) {
  const int m = 24, n = m * m * m;
  std::vector<int> rows{0}, cols;
  for (int x = 0; x < m; ++x)
    for (int y = 0; y < m; ++y)
      for (int z = 0; z < m; ++z) {
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              const int i = x + dx, j = y + dy, k = z + dz;
              if ((dx || dy || dz) && i >= 0 && i < m && j >= 0 && j < m && k >= 0 && k < m)
                cols.push_back((i * m + j) * m + k);
            }
        rows.push_back(static_cast<int>(cols.size()));
      }
  const int nnz = static_cast<int>(cols.size());
  CrsMatrix::row_map_type::non_const_type map("map", n + 1);
  detail::amg::Labels entries("entries", nnz);
  CrsMatrix::values_type::non_const_type ones("ones", nnz);
  auto hm = Kokkos::create_mirror_view(map);
  auto he = Kokkos::create_mirror_view(entries);
  for (int i = 0; i <= n; ++i)
    hm(i) = rows[i];
  for (int k = 0; k < nnz; ++k)
    he(k) = cols[k];
  Kokkos::deep_copy(map, hm);
  Kokkos::deep_copy(entries, he);
  Kokkos::deep_copy(ones, 1.0);
  const CrsMatrix graph("lattice", n, n, nnz, ones, map, entries);
  int count = 0, again = 0;
  const auto labels = labelsOnHost(detail::amg::aggregate(graph, count));
  EXPECT_EQ(labels, labelsOnHost(detail::amg::aggregate(graph, again)));
  std::printf("27-point lattice %d^3: %d aggregates\n", m, count);
  EXPECT_GE(count, 110);
  EXPECT_LE(count, 512);
  std::vector<int> size(std::max(count, 1), 0);
  for (int i = 0; i < n; ++i) {
    ASSERT_GE(labels[i], 0) << i;
    ASSERT_LT(labels[i], count) << i;
    ++size[labels[i]];
  }
  EXPECT_EQ(*std::min_element(size.begin(), size.end()) > 0, true);
}

// The 3D tank's PPE and its first level's prolongator P (and R = P^T) over `aggregates`
// aggregates: the operands of the Galerkin product tests.
struct TankFirstLevel {
  CrsMatrix a, p, r;
  int aggregates = 0;
};

TankFirstLevel tankFirstLevel() {
  const Deck deck = parseDeck(tank_deck_3d, "tank3d");
  Simulation<3> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  TankFirstLevel l;
  l.a = sim.ppe().matrix(); // its views outlive the simulation
  const auto labels = detail::amg::aggregate(detail::amg::strongGraph(l.a, 0.8), l.aggregates);
  l.p = detail::amg::smoothedProlongator(
      l.a, detail::amg::tentativeProlongator(labels, l.a.numRows(), l.aggregates), labels, 0.7);
  l.r = detail::amg::transpose(l.p);
  return l;
}

// P^T (A P) on the 3D tank's first level with one of Kokkos Kernels' accumulators, against the
// host's product (each accumulator its own test: on a GPU a failing one can end the process).
void expectGalerkinProductMatchesTheHost(detail::amg::Accumulator accumulator, const char* name) {
  const TankFirstLevel l = tankFirstLevel();
  const CrsMatrix &a = l.a, &p = l.p, &r = l.r;
  const int n = a.numRows();
  const auto start = std::chrono::steady_clock::now();
  const CrsMatrix ap = detail::amg::multiply(a, p, accumulator);
  const CrsMatrix rap = detail::amg::multiply(r, ap, accumulator);
  Kokkos::fence();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Rows p_ref = rowsOf(HostCrs(p)), a_ref = rowsOf(HostCrs(a)), r_ref = rowsOf(HostCrs(r));
  const Rows ap_ref = hostProduct(a_ref, p_ref);
  expectSameMatrix(ap, ap_ref, name);
  expectSameMatrix(rap, hostProduct(r_ref, ap_ref), name);
  // Reported, not asserted: the backend's choice is (GalerkinProductRepeatsBitForBit).
  const HostCrs once(rap),
      twice(detail::amg::multiply(r, detail::amg::multiply(a, p, accumulator), accumulator));
  std::printf("%s accumulator: A P and P^T (A P) of %d rows in %.3f s, %s a second time\n", name, n,
              seconds, once.vals == twice.vals ? "bit for bit" : "different");
}

// The backend's product, four times: the same columns in the same order and the same values,
// bit for bit (on a GPU, Kokkos Kernels' hashed accumulator adds a long row's products in the order
// its threads arrive and places columns as they insert them).
TEST(Multigrid, GalerkinProductRepeatsBitForBit) {
  const TankFirstLevel l = tankFirstLevel();
  const CrsMatrix &a = l.a, &p = l.p, &r = l.r;
  const HostCrs first(detail::amg::multiply(r, detail::amg::multiply(a, p)));
  for (int again = 0; again < 3; ++again) {
    const HostCrs next(detail::amg::multiply(r, detail::amg::multiply(a, p)));
    ASSERT_EQ(next.rows, first.rows);
    ASSERT_EQ(next.cols, first.cols);
    ASSERT_EQ(next.vals, first.vals) << "product " << again + 2;
  }
}

// The coarse operator in row blocks (a big scene's set-up holds one block's A P at a time): on
// the 3D tank in blocks of a third of its rows and one row more (the last block short), the
// pattern of P^T (A P) taken whole and its values within the round-off of the blocks' sums.
TEST(Multigrid, GalerkinProductInRowBlocksIsTheWholeOne) {
  const TankFirstLevel l = tankFirstLevel();
  const CrsMatrix &a = l.a, &p = l.p, &r = l.r;
  const int n = a.numRows(), count = l.aggregates;
  const Rows whole = rowsOf(HostCrs(detail::amg::multiply(r, detail::amg::multiply(a, p))));
  const CrsMatrix blocked = detail::amg::galerkinProduct(a, p, r, n / 3 + 1);
  EXPECT_EQ(blocked.numRows(), count);
  EXPECT_EQ(blocked.numCols(), count);
  expectSameMatrix(blocked, whole, "three row blocks");
  expectSameMatrix(detail::amg::galerkinProduct(a, p, r, n), whole, "one block");
}

TEST(Multigrid, DenseAccumulatorProductMatchesTheHost) {
  expectGalerkinProductMatchesTheHost(detail::amg::Accumulator::Dense, "dense");
}

TEST(Multigrid, HashedAccumulatorProductMatchesTheHost) {
  expectGalerkinProductMatchesTheHost(detail::amg::Accumulator::Hashed, "hashed");
}

TEST(Multigrid, MemoryAccumulatorProductMatchesTheHost) {
  expectGalerkinProductMatchesTheHost(detail::amg::Accumulator::Memory, "memory");
}

// The 3D tank: CG with the multigrid converges to the tolerance in the true residual, in fewer
// than a third of Jacobi-CG's iterations (10 and 44 on the 2D tank of the same l0 above).
TEST(Multigrid, SolvesThe3dTank) {
  const Deck deck = parseDeck(tank_deck_3d, "tank3d");
  Simulation<3> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  const CrsMatrix& a = sim.ppe().matrix();
  const int n = a.numRows();
  const HostCrs host(a);
  const auto b = toHost(sim.ppe().rhs(), n);
  int iterations[2] = {0, 0};
  for (int m = 0; m < 2; ++m) {
    auto solver = makeCgSolver({m == 0 ? "jacobi" : "amg"}, deck.tolerance, 5000);
    solver->compute(a);
    Scalars x("x", n);
    const SolveResult res = solver->solve(a, sim.ppe().rhs(), x);
    EXPECT_TRUE(res.converged) << m;
    const auto xh = toHost(x, n);
    EXPECT_LT(host.trueRelativeResidual(b, xh),
              host.contractBound(b, xh, deck.tolerance, {m == 0 ? "jacobi" : "amg"}))
        << m;
    iterations[m] = res.iterations;
  }
  std::printf("3D tank, %d rows: CG iterations jacobi %d, amg %d\n", n, iterations[0],
              iterations[1]);
  auto amg = makePreconditioner({"amg"});
  amg->compute(a);
  expectSymmetricPositive(*amg, a, n);
  EXPECT_LT(3 * iterations[1], iterations[0]);
}

} // namespace
