// CG on an assembled PPE: the true relative residual ||b - Ax|| / ||b|| meets the tolerance, the
// matrix is symmetric with a positive diagonal, and clusters without a Dirichlet particle are
// detected and solved.
#include "lattice_scene.hpp"
#include "mpsk/core/errors.hpp"
#include "mpsk/core/operators.hpp"
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/parallel/halo.hpp"
#include "mpsk/pressure/solvers/solver_registry.hpp"
#include "mpsk/scene/geometry.hpp"
#include "mpsk/stepping/simulation.hpp"
#include "ppe_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace {

using namespace mpsk;

using test::assembleTankPpe;
using test::HostCrs;
using test::LoneRank;
using test::tank_deck;
using test::toHost;

// CG's contract on the tank's assembled PPE: converged, the matrix symmetric with a positive
// diagonal, and the true relative residual (returned in `res`) within the tolerance.
void solveTankPpeToItsContract(Simulation<2>& sim, const Deck& deck, StepReport& r, double& res) {
  r = assembleTankPpe(sim, deck);
  sim.solvePressure(r);
  ASSERT_TRUE(r.solve.converged);
  const int n = sim.particles().count;
  const HostCrs a(sim.ppe().matrix());
  a.expectSymmetricPositiveDiagonal();
  const auto b = toHost(sim.ppe().rhs(), n), x = toHost(sim.particles().pressure, n);
  res = a.trueRelativeResidual(b, x);
  EXPECT_LT(res, a.contractBound(b, x, deck.tolerance,
                                 {deck.preconditioner, 2, multigridSingleValues(deck)}));
}

TEST(PressureSolver, TrueResidualBelowToleranceOnAssembledPpe) {
  const Deck deck = parseDeck(tank_deck, "tank");
  Simulation<2> sim(deck, buildParticles(deck));
  StepReport r;
  double res = 0.0;
  solveTankPpeToItsContract(sim, deck, r, res);
  if (testing::Test::HasFatalFailure())
    return;
  EXPECT_NEAR(res, r.solve.relative_residual, 1e-3 * deck.tolerance + 1e-2 * res);
  const int unknowns = r.ppe.rows - r.ppe.dirichlet - sim.particles().countOfType(Dummy);
  EXPECT_GT(r.solve.iterations, 1);
  EXPECT_LT(r.solve.iterations, unknowns); // CG must beat its n-step bound by far
  EXPECT_EQ(r.ppe.unconnected, 0);
}

// pressure.surface_depth = 0.5 (the free surface's P = 0 l0/2 above the top layer): on the first
// step of the resting tank, the level surface's particles away from the side walls carry the head
// rho g l0/2 as their Dirichlet pressure, no surface particle more. The change it makes to the
// solved pressure, dP, solves the PPE with those heads as its only data; each unknown row
// averages its neighbours (diagonal = the sum of its links), so by the discrete maximum principle
// dP of every unknown lies between the smallest and the largest head of the Dirichlet rows (dry
// walls included). The fluid's surface heads stay above 0.9 of rho g l0/2: a wall near the
// surface tilts a normal by less than 26 degrees.
TEST(PressureSolver, SurfaceDepthRaisesThePressureByTheHeadOverTheTopLayer) {
  StepReport r[2];
  std::vector<double> p[2], b;
  std::vector<int> rows;
  Vectors<2> x;
  Indices type;
  for (int k = 0; k < 2; ++k) {
    const Deck deck =
        parseDeck(tank_deck, "tank", {"pressure.surface_depth=" + std::string(k ? "0.5" : "0")});
    Simulation<2> sim(deck, buildParticles(deck));
    sim.buildNeighbours();
    sim.explicitStep(deck.dt);
    sim.assemblePressure(deck.dt, r[k]);
    sim.solvePressure(r[k]);
    ASSERT_TRUE(r[k].solve.converged);
    const int n = sim.particles().count;
    p[k] = toHost(sim.particles().pressure, n);
    if (k == 1) {
      const HostCrs a(sim.ppe().matrix());
      rows = a.rows;
      b = toHost(sim.ppe().rhs(), n);
      x = sim.particles().position;
      type = sim.particles().type;
    }
  }
  const auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
  const auto ht = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), type);
  const double l0 = 0.01, head = 1000.0 * 9.81 * l0 / 2;
  double lowest = head, highest = 0.0, fluid_lowest = head; // the Dirichlet rows' heads
  int level = 0, unknown = 0;
  for (std::size_t i = 0; i < p[0].size(); ++i) {
    if (ht(i) == Dummy || rows[i + 1] - rows[i] != 1)
      continue;
    lowest = std::min(lowest, b[i]);
    highest = std::max(highest, b[i]);
    if (ht(i) != Fluid)
      continue;
    fluid_lowest = std::min(fluid_lowest, b[i]);
    if (hx(i, 1) > 0.2 - l0 && hx(i, 0) > 4 * l0 && hx(i, 0) < 0.3 - 4 * l0) {
      EXPECT_NEAR(b[i], head, 1e-9 * head) << i;
      ++level;
    }
  }
  ASSERT_GT(level, 15);
  EXPECT_LE(highest, head * (1 + 1e-12));
  EXPECT_GT(fluid_lowest, 0.9 * head);
  double bottom = 0.0;
  int bottoms = 0;
  for (std::size_t i = 0; i < p[0].size(); ++i)
    if (ht(i) == Fluid && rows[i + 1] - rows[i] > 1) {
      ++unknown;
      const double dp = p[1][i] - p[0][i];
      ASSERT_GE(dp, lowest - 1e-3) << i; // 1e-3 Pa: the solves' tolerance
      ASSERT_LE(dp, highest + 1e-3) << i;
      if (hx(i, 1) < l0) {
        bottom += dp;
        ++bottoms;
      }
    }
  std::printf("heads %g to %g (fluid from %g), bottom layer's dP %g of rho g l0/2\n", lowest,
              highest, fluid_lowest, bottom / bottoms / head);
  EXPECT_GT(unknown, 400);
}

// Every preconditioner solves the same assembled PPE to the tolerance (true residual), and the
// stronger ones need fewer iterations than Jacobi.
TEST(PressureSolver, PreconditionersMeetToleranceAndBeatJacobi) {
  const Deck deck = parseDeck(tank_deck, "tank");
  Simulation<2> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  const int n = sim.particles().count;
  const HostCrs host(sim.ppe().matrix());
  const auto b = toHost(sim.ppe().rhs(), n);
  std::map<std::string, int> iterations;
  for (const PreconditionerSettings m : {PreconditionerSettings{"jacobi"},
                                         {"none"},
                                         {"sgs"},
                                         {"amg"},
                                         {"polynomial", 2},
                                         {"polynomial", 4}}) {
    auto solver = makeCgSolver(m, deck.tolerance, 5000);
    solver->compute(sim.ppe().matrix());
    Scalars x("x", n);
    const SolveResult res = solver->solve(sim.ppe().matrix(), sim.ppe().rhs(), x);
    const std::string name = solver->name();
    EXPECT_TRUE(res.converged) << name;
    const auto xh = toHost(x, n);
    EXPECT_LT(host.trueRelativeResidual(b, xh), host.contractBound(b, xh, deck.tolerance, m))
        << name;
    iterations[name] = res.iterations;
  }
  const int jacobi = iterations["cg+jacobi"];
  EXPECT_LT(iterations["cg+sgs"], 0.8 * jacobi);
  EXPECT_LT(iterations["cg+amg"], 0.8 * jacobi);
  EXPECT_LT(iterations["cg+polynomial(2)"], 0.8 * jacobi);
  EXPECT_LT(iterations["cg+polynomial(4)"], iterations["cg+polynomial(2)"]);
  for (const auto& [name, it] : iterations)
    std::printf("%-20s %d iterations\n", name.c_str(), it);
}

// Textbook PCG in plain host loops, with M^-1 = diag(d), from x = 0 for `iterations` steps.
std::vector<double> hostPcg(const HostCrs& a, const std::vector<double>& b,
                            const std::vector<double>& d, int iterations) {
  const int n = a.n();
  std::vector<double> x(n, 0.0), r = b, z(n), p(n), ap(n);
  const auto dot = [n](const std::vector<double>& u, const std::vector<double>& v) {
    double s = 0.0;
    for (int i = 0; i < n; ++i)
      s += u[i] * v[i];
    return s;
  };
  for (int i = 0; i < n; ++i)
    p[i] = z[i] = d[i] * r[i];
  double rz = dot(r, z);
  for (int it = 0; it < iterations; ++it) {
    for (int i = 0; i < n; ++i) {
      ap[i] = 0.0;
      for (int k = a.rows[i]; k < a.rows[i + 1]; ++k)
        ap[i] += a.vals[k] * p[a.cols[k]];
    }
    const double alpha = rz / dot(p, ap);
    for (int i = 0; i < n; ++i) {
      x[i] += alpha * p[i];
      r[i] -= alpha * ap[i];
      z[i] = d[i] * r[i];
    }
    const double rz_new = dot(r, z);
    for (int i = 0; i < n; ++i)
      p[i] = z[i] + rz_new / rz * p[i];
    rz = rz_new;
  }
  return x;
}

// Ten iterations of CG (Kokkos Kernels' spmv, dot and axpby), with Jacobi and with none, stopped
// short of convergence, match ten of the textbook iteration above: the two differ only in the
// order of the sums' round-off (~1e-13 here), so the iterates must agree far inside the tolerance
// the solver itself accepts as converged (the bound: that tolerance, relative to ||x||). A fused
// variant of CG's updates was checked by it (a 0.1 % error in one sum failed it at 6e-3).
TEST(PressureSolver, CgFollowsTheTextbookIteration) {
  const Deck deck = parseDeck(tank_deck, "tank");
  Simulation<2> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  const int n = sim.particles().count;
  const HostCrs a(sim.ppe().matrix());
  const auto b = toHost(sim.ppe().rhs(), n);
  std::vector<double> jacobi(n), none(n, 1.0);
  for (int i = 0; i < n; ++i)
    for (int k = a.rows[i]; k < a.rows[i + 1]; ++k)
      if (a.cols[k] == i)
        jacobi[i] = 1.0 / a.vals[k];
  constexpr int iterations = 10;
  for (const auto& [kind, d] : {std::pair{"jacobi", jacobi}, std::pair{"none", none}}) {
    auto solver = makeCgSolver({kind}, 1e-30, iterations);
    solver->compute(sim.ppe().matrix());
    Scalars x("x", n);
    const SolveResult res = solver->solve(sim.ppe().matrix(), sim.ppe().rhs(), x);
    EXPECT_EQ(res.iterations, iterations) << kind;
    const auto mine = toHost(x, n), textbook = hostPcg(a, b, d, iterations);
    double diff = 0.0, size = 0.0;
    for (int i = 0; i < n; ++i) {
      diff += (mine[i] - textbook[i]) * (mine[i] - textbook[i]);
      size += textbook[i] * textbook[i];
    }
    EXPECT_LT(std::sqrt(diff / size), deck.tolerance) << kind;
  }
}

// Two clusters: one touches a Dirichlet particle, the other has none (a splash droplet that is all
// interior). Without the remedy the second block of the matrix is singular.
TEST(PressureSolver, ClusterWithoutDirichletParticleIsSolved) {
  const double l0 = 0.01;
  ParticleSeed a = test::latticeBlock(2, 8, l0), b = test::latticeBlock(2, 5, l0);
  const int na = static_cast<int>(a.count());
  for (std::size_t p = 0; p < b.count(); ++p) {
    a.position.push_back(b.position[2 * p] + 0.5); // far away: not neighbours
    a.position.push_back(b.position[2 * p + 1]);
    a.velocity.insert(a.velocity.end(), {0.0, 0.0});
    a.type.push_back(Fluid);
  }
  Particles<2> p = Particles<2>::fromSeed(a);
  NeighbourSearch<2> search(test::boundingBox<2>(a, l0), 4.0 * l0);
  ASSERT_EQ(search.build(p.position, p.count), -1);
  const auto nd = latticeConstants(2, 2.1, l0);
  const auto lap = latticeConstants(2, 4.0, l0);
  auto n = Kokkos::create_mirror_view(p.number_density);
  auto surface = Kokkos::create_mirror_view(p.free_surface);
  for (int i = 0; i < p.count; ++i) {
    n(i) = nd.n0 * (1.0 + 0.01 * std::sin(0.3 * i)); // compressed and stretched particles
    surface(i) = i == 0 ? 1 : 0;                     // one Dirichlet particle, in cluster a
  }
  Kokkos::deep_copy(p.number_density, n);
  Kokkos::deep_copy(p.free_surface, surface);
  PpeSettings s;
  s.laplacian = lap;
  s.density = 1000.0;
  s.l0 = l0;
  PressurePoissonSystem<2> ppe(s);
  Scalars source("source", p.count);
  StandardSource(0.2, nd.n0).compute(p.number_density, p.type, p.count, 1e-3, source);
  const PpeStats stats = ppe.assemble(p, search.list(), 1e-3, source);
  EXPECT_EQ(stats.unconnected, p.count - na);
  EXPECT_EQ(stats.dirichlet, 1);
  auto solver = makeCgSolver({"jacobi"}, 1e-10, 5000);
  solver->compute(ppe.matrix());
  Scalars x("x", p.count);
  const SolveResult r = solver->solve(ppe.matrix(), ppe.rhs(), x);
  EXPECT_TRUE(r.converged) << r.iterations << " iterations, residual " << r.relative_residual;
  const HostCrs host(ppe.matrix());
  host.expectSymmetricPositiveDiagonal();
  EXPECT_LT(host.trueRelativeResidual(toHost(ppe.rhs(), p.count), toHost(x, p.count)), 1e-9);
}

// Two serpentine chains of single particles, indices shuffled: the connectivity pass must carry
// the one Dirichlet end of the first chain through all of it (a chain is the longest path a
// component can have), and find no Dirichlet particle in the second, a dummy particle bridging
// them.
TEST(PressureSolver, ConnectivityFollowsALongShuffledChain) {
  const double l0 = 0.01;
  struct Site {
    double x, y;
    int type, surface;
  };
  std::vector<Site> sites;
  auto chain = [&](double y0, int surface_at) {
    // Rows of 40 particles 6 l0 apart (beyond re = 4 l0), joined at alternate ends by columns.
    int k = 0;
    for (int row = 0; row < 10; ++row) {
      const double y = y0 + 6.0 * l0 * row;
      for (int c = 0; c < 40; ++c)
        sites.push_back({(row % 2 ? 39 - c : c) * l0, y, Fluid, k++ == surface_at});
      if (row < 9)
        for (int c = 1; c < 6; ++c)
          sites.push_back({(row % 2 ? 0 : 39) * l0, y + c * l0, Fluid, 0});
    }
  };
  chain(0.0, 0);
  const int first = static_cast<int>(sites.size());
  chain(1.0, -1);
  sites.push_back({0.0, 1.0 - 2.0 * l0, Dummy, 1}); // a Dirichlet-flagged dummy links nothing
  std::mt19937 shuffle(7);
  std::shuffle(sites.begin(), sites.end(), shuffle);
  ParticleSeed seed;
  seed.dim = 2;
  for (const Site& s : sites) {
    seed.position.insert(seed.position.end(), {s.x, s.y});
    seed.velocity.insert(seed.velocity.end(), {0.0, 0.0});
    seed.type.push_back(s.type);
  }
  Particles<2> p = Particles<2>::fromSeed(seed);
  auto surface = Kokkos::create_mirror_view(p.free_surface);
  for (int i = 0; i < p.count; ++i)
    surface(i) = sites[i].surface;
  Kokkos::deep_copy(p.free_surface, surface);
  NeighbourSearch<2> search(test::boundingBox<2>(seed, l0), 4.0 * l0);
  ASSERT_EQ(search.build(p.position, p.count), -1);
  PpeSettings s;
  s.laplacian = latticeConstants(2, 4.0, l0);
  Kokkos::deep_copy(p.number_density, s.laplacian.n0);
  s.density = 1000.0;
  s.l0 = l0;
  PressurePoissonSystem<2> ppe(s);
  Scalars source("source", p.count);
  const PpeStats stats = ppe.assemble(p, search.list(), 1e-3, source);
  EXPECT_EQ(stats.unconnected, p.count - 1 - first); // the second chain, every particle of it
}

// The PPE's rows on a lattice block, its outer layer the free surface: every row whose Laplacian
// neighbourhood is whole applies -(1/rho) laplacian to a quadratic exactly (each shape is
// normalised on this lattice, and a lattice's symmetry cancels the odd and mixed moments), and
// the higher-order shape is re / r^3: a nearest neighbour weighs 8 times one at 2 l0.
template <int Dim> void checkPpeRowsOnALattice(bool higher_order) {
  const double l0 = 0.01, re = 3.1 * l0, rho = 1000.0;
  const int side = Dim == 2 ? 21 : 13;
  const ParticleSeed seed = test::latticeBlock(Dim, side, l0);
  Particles<Dim> p = Particles<Dim>::fromSeed(seed);
  const double edge = 0.5 * (side - 1) * l0;
  auto farthest = [&](int i) { // the largest |x_d|
    double far = 0.0;
    for (int d = 0; d < Dim; ++d)
      far = std::max(far, std::abs(seed.position[i * Dim + d]));
    return far;
  };
  auto surface = Kokkos::create_mirror_view(p.free_surface);
  for (int i = 0; i < p.count; ++i)
    surface(i) = farthest(i) > edge - 0.5 * l0 ? 1 : 0;
  Kokkos::deep_copy(p.free_surface, surface);
  NeighbourSearch<Dim> search(test::boundingBox<Dim>(seed, l0), re);
  ASSERT_EQ(search.build(p.position, p.count), -1);
  PpeSettings s;
  s.laplacian = latticeConstants(Dim, 3.1, l0);
  s.density = rho;
  s.l0 = l0;
  s.higher_order_laplacian = higher_order;
  Kokkos::deep_copy(p.number_density, s.laplacian.n0);
  PressurePoissonSystem<Dim> ppe(s);
  Scalars source("source", p.count);
  ppe.assemble(p, search.list(), 1e-3, source);
  const HostCrs a(ppe.matrix());
  a.expectSymmetricPositiveDiagonal();
  // q = 3 x^2 - x y + 2 y^2 (+ z^2 - 2 y z in 3D): laplacian 10 (12 in 3D)
  auto q = [&](int i) {
    const double* x = &seed.position[i * Dim];
    double v = 3 * x[0] * x[0] - x[0] * x[1] + 2 * x[1] * x[1];
    if (Dim == 3)
      v += x[2] * x[2] - 2 * x[1] * x[2];
    return v;
  };
  const double laplacian = Dim == 2 ? 10.0 : 12.0;
  int whole = 0;
  for (int i = 0; i < p.count; ++i) {
    if (farthest(i) > edge - l0 - re) // a neighbour on the surface or beyond the block
      continue;
    ++whole;
    double aq = 0.0, nearest = 0.0, second = 0.0;
    for (int k = a.rows[i]; k < a.rows[i + 1]; ++k) {
      const int j = a.cols[k];
      aq += a.vals[k] * q(j);
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d)
        r2 += std::pow(seed.position[j * Dim + d] - seed.position[i * Dim + d], 2);
      if (std::abs(r2 - l0 * l0) < 1e-3 * l0 * l0)
        nearest = -a.vals[k];
      if (std::abs(r2 - 4 * l0 * l0) < 1e-3 * l0 * l0)
        second = -a.vals[k];
    }
    ASSERT_EQ(a.rows[i + 1] - a.rows[i], s.laplacian.neighbours + 1) << i;
    // round-off: ~100 terms of q ~ (side l0)^2 against laplacian / rho
    EXPECT_NEAR(aq, -laplacian / rho, 1e-9 * laplacian / rho) << i;
    const double ratio = higher_order ? 8.0 : (re / l0 - 1.0) / (re / (2 * l0) - 1.0);
    EXPECT_NEAR(nearest / second, ratio, 1e-12 * ratio) << i;
  }
  EXPECT_GT(whole, Dim == 2 ? 50 : 20);
}

TEST(PressureSolver, StandardLaplacianRowsAreExactForQuadraticsOnTheLattice) {
  checkPpeRowsOnALattice<2>(false);
  checkPpeRowsOnALattice<3>(false);
}

TEST(PressureSolver, HigherOrderLaplacianRowsAreExactForQuadraticsOnTheLattice) {
  checkPpeRowsOnALattice<2>(true);
  checkPpeRowsOnALattice<3>(true);
}

// The higher-order Laplacian in a running tank: symmetric with a positive diagonal, and CG meets
// the tolerance on the true residual, as with the standard one.
TEST(PressureSolver, HigherOrderLaplacianKeepsTheSolverContract) {
  const Deck deck = parseDeck(tank_deck, "tank", {"pressure.laplacian=\"higher_order\""});
  ASSERT_TRUE(deck.higher_order_laplacian);
  Simulation<2> sim(deck, buildParticles(deck));
  StepReport r;
  double res = 0.0;
  solveTankPpeToItsContract(sim, deck, r, res);
}

TEST(PressureSolver, ReportsNonConvergence) {
  const Deck deck = parseDeck(tank_deck, "tank", {"pressure.max_iterations=2"});
  Simulation<2> sim(deck, buildParticles(deck));
  EXPECT_THROW(sim.step(), RunError);
}

// SGS on a rank that owns half the rows sweeps only its block of owned rows and columns: the
// preconditioner stays symmetric positive definite, reads neither the ghost entries of r nor the
// ghost columns of A, and leaves zero in the ghost entries of z (other ranks' sweeps).
TEST(PressureSolver, SgsOnSeveralRanksSweepsTheOwnedBlockSymmetrically) {
  const Deck deck = parseDeck(tank_deck, "tank");
  Simulation<2> sim(deck, buildParticles(deck));
  assembleTankPpe(sim, deck);
  const CrsMatrix& a = sim.ppe().matrix();
  const int n = a.numRows(), owned = n / 2;
  const LoneRank rank(owned);
  auto sgs = makePreconditioner({"sgs"});
  sgs->setGhostExchange(&rank);
  sgs->compute(a);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const auto random = [&](const char* label) {
    Scalars v(std::string(label), n);
    auto h = Kokkos::create_mirror_view(v);
    for (int i = 0; i < n; ++i)
      h(i) = uniform(gen);
    Kokkos::deep_copy(v, h);
    return v;
  };
  const auto apply = [&](const CrsMatrix& m, const Scalars& r) {
    Scalars z("z", n);
    Kokkos::deep_copy(z, 1.0); // what the sweep must overwrite
    sgs->apply(m, r, z);
    return toHost(z, n);
  };
  const auto dot = [owned](const std::vector<double>& u, const Scalars& v) {
    const auto h = toHost(v, owned);
    double s = 0.0;
    for (int i = 0; i < owned; ++i)
      s += u[i] * h[i];
    return s;
  };
  const Scalars u = random("u"), v = random("v");
  const auto mu = apply(a, u), mv = apply(a, v);
  for (int i = owned; i < n; ++i)
    ASSERT_EQ(mu[i], 0.0) << i;
  const double uv = dot(mu, v), vu = dot(mv, u);
  EXPECT_NEAR(uv, vu, 1e-10 * std::abs(uv)); // symmetric
  EXPECT_GT(dot(mu, u), 0.0);                // positive
  EXPECT_GT(dot(mv, v), 0.0);

  // Other ranks' entries changed: r's ghost entries and the values of A's ghost columns.
  Scalars w("w", n);
  Kokkos::deep_copy(w, u);
  Kokkos::deep_copy(Kokkos::subview(w, Kokkos::make_pair(owned, n)), 3.0);
  CrsMatrix b("b", a);
  b.values = CrsMatrix::values_type::non_const_type("values", a.nnz());
  Kokkos::deep_copy(b.values, a.values);
  {
    const HostCrs host(a);
    auto vals = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b.values);
    for (int k = 0; k < a.nnz(); ++k)
      if (host.cols[k] >= owned)
        vals(k) *= 2.0;
    Kokkos::deep_copy(b.values, vals);
  }
  sgs->compute(b);
  // Under one colouring the sweep ignores r's ghost entries exactly.
  const auto mw = apply(b, w), mub = apply(b, u);
  for (int i = 0; i < owned; ++i)
    ASSERT_EQ(mw[i], mub[i]) << i;
  // A's ghost columns: the sweep reads only the owned block that compute() cuts out, and the
  // block of b is the block of a, value for value. (Comparing two sweeps across two computes
  // would compare two colourings: Kokkos Kernels 3.4's Gauss-Seidel colours with its default,
  // nondeterministic algorithm on threads and on CUDA, and the sweeps moved by up to 1.5 % of
  // the largest |z| on an H100, issue 28.)
  const HostCrs block_a(detail::ownedBlock(a, owned)), block_b(detail::ownedBlock(b, owned));
  ASSERT_EQ(block_a.rows, block_b.rows);
  ASSERT_EQ(block_a.cols, block_b.cols);
  ASSERT_EQ(block_a.vals, block_b.vals);
  const HostCrs full(a);
  for (int i = 0; i < owned; ++i) { // the block is a's owned rows with their owned columns
    std::vector<std::pair<int, double>> expected, got;
    for (int k = full.rows[i]; k < full.rows[i + 1]; ++k)
      if (full.cols[k] < owned)
        expected.emplace_back(full.cols[k], full.vals[k]);
    for (int k = block_a.rows[i]; k < block_a.rows[i + 1]; ++k)
      got.emplace_back(block_a.cols[k], block_a.vals[k]);
    ASSERT_EQ(got, expected) << "row " << i;
  }
}

} // namespace
