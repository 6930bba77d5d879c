// Operator properties on a lattice: number density equals n0, the Laplacian of a quadratic and
// the gradient and divergence of a linear field are exact in the bulk (to round-off, tolerance
// 1e-9 relative).
#include "lattice_scene.hpp"
#include "mpsk/core/neighbours.hpp"
#include "mpsk/core/operators.hpp"
#include "mpsk/core/particle_shifting.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>

namespace {

using namespace mpsk;

template <int Dim> struct Bulk {
  double l0 = 0.01;
  ParticleSeed seed;
  Particles<Dim> p;
  NeighbourSearch<Dim> search;
  int centre;
  Bulk(double re_max)
      : seed(test::latticeBlock(Dim, Dim == 2 ? 15 : 11, l0)), p(Particles<Dim>::fromSeed(seed)),
        search(test::boundingBox<Dim>(seed, l0), re_max * l0), centre(test::centreIndex(seed)) {
    EXPECT_EQ(search.build(p.position, p.count), -1);
  }
};

// P = g . x + 5 on every particle.
template <int Dim> void setLinearPressure(Bulk<Dim>& b, const double (&g)[3]) {
  auto P = Kokkos::create_mirror_view(b.p.pressure);
  for (int i = 0; i < b.p.count; ++i) {
    P(i) = 5.0;
    for (int d = 0; d < Dim; ++d)
      P(i) += g[d] * b.seed.position[i * Dim + d];
  }
  Kokkos::deep_copy(b.p.pressure, P);
}

template <int Dim> void numberDensityIsN0(double re) {
  Bulk<Dim> b(re);
  const auto k = latticeConstants(Dim, re, b.l0);
  Scalars n("n", b.p.count);
  numberDensity(b.p, b.search.list(), Weight(k.re, b.l0), n);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), n);
  EXPECT_NEAR(h(b.centre), k.n0, 1e-12 * k.n0) << Dim << "D re=" << re;
}

TEST(Operators, NumberDensityOfLatticeIsN0) {
  numberDensityIsN0<2>(2.1);
  numberDensityIsN0<2>(4.0);
  numberDensityIsN0<3>(2.1);
  numberDensityIsN0<3>(3.1);
}

// A lattice periodic along every axis has no edge: every particle, also those at the faces,
// sees the full lattice neighbourhood through the nearest images.
template <int Dim> void periodicLatticeIsN0Everywhere(double re) {
  const double l0 = 0.01;
  const int side = 12; // >= 3 radii of 4 l0
  const ParticleSeed seed = test::latticeBlock(Dim, side, l0);
  Particles<Dim> p = Particles<Dim>::fromSeed(seed);
  Box<Dim> box;
  for (int d = 0; d < Dim; ++d) {
    box.lo[d] = -0.5 * side * l0; // particles sit half a spacing inside each face
    box.hi[d] = 0.5 * side * l0;
    p.periodic.length[d] = side * l0;
  }
  NeighbourSearch<Dim> search(box, re * l0, p.periodic);
  ASSERT_EQ(search.build(p.position, p.count), -1);
  const auto k = latticeConstants(Dim, re, l0);
  Scalars n("n", p.count);
  numberDensity(p, search.list(), Weight(k.re, l0), n);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), n);
  for (int i = 0; i < p.count; ++i)
    ASSERT_NEAR(h(i), k.n0, 1e-12 * k.n0) << Dim << "D re=" << re << " particle " << i;
}

TEST(Operators, PeriodicLatticeIsN0Everywhere) {
  periodicLatticeIsN0Everywhere<2>(4.0);
  periodicLatticeIsN0Everywhere<3>(3.1);
}

// u_d = |x|^2 for every component: the exact Laplacian is 2 Dim.
template <int Dim> void laplacianOfQuadratic(double re) {
  Bulk<Dim> b(re);
  const auto k = latticeConstants(Dim, re, b.l0);
  auto u = Kokkos::create_mirror_view(b.p.velocity);
  for (int i = 0; i < b.p.count; ++i) {
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d)
      r2 += b.seed.position[i * Dim + d] * b.seed.position[i * Dim + d];
    for (int d = 0; d < Dim; ++d)
      u(i, d) = r2 + 3.0; // the constant must not matter
  }
  Kokkos::deep_copy(b.p.velocity, u);
  Vectors<Dim> acc("acc", b.p.count);
  addViscousAcceleration(b.p, b.search.list(), k, b.l0, 1.0, acc);
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), acc);
  for (int d = 0; d < Dim; ++d)
    EXPECT_NEAR(a(b.centre, d), 2.0 * Dim, 1e-9 * 2.0 * Dim) << Dim << "D re=" << re;
}

TEST(Operators, LaplacianOfQuadraticIsExactInBulk) {
  laplacianOfQuadratic<2>(2.1);
  laplacianOfQuadratic<2>(4.0);
  laplacianOfQuadratic<3>(2.1);
  laplacianOfQuadratic<3>(3.1);
}

// P = g . x + 5: the standard gradient recovers g on the lattice, P^ (the minimum) included.
template <int Dim> void gradientOfLinear(double re) {
  Bulk<Dim> b(re);
  const auto k = latticeConstants(Dim, re, b.l0);
  const double g[3] = {1200.0, -345.0, 78.0};
  setLinearPressure(b, g);
  Vectors<Dim> grad("grad", b.p.count);
  pressureGradient(b.p, b.search.list(), k, b.l0, GradientReference::Minimum, grad);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grad);
  for (int d = 0; d < Dim; ++d)
    EXPECT_NEAR(h(b.centre, d), g[d], 1e-9 * 1200.0) << Dim << "D re=" << re << " axis " << d;
}

TEST(Operators, GradientOfLinearFieldIsExactInBulk) {
  gradientOfLinear<2>(2.1);
  gradientOfLinear<2>(3.1);
  gradientOfLinear<3>(2.1);
  gradientOfLinear<3>(3.1);
}

// u = A x + c: the MPS divergence recovers tr(A) on the lattice (the mixed source's operator).
template <int Dim> void divergenceOfLinear(double re) {
  Bulk<Dim> b(re);
  const auto k = latticeConstants(Dim, re, b.l0);
  const double a[3][3] = {{3.0, 1.5, 0.0}, {-2.0, -7.0, 0.5}, {0.25, 1.0, 2.0}};
  auto u = Kokkos::create_mirror_view(b.p.velocity);
  for (int i = 0; i < b.p.count; ++i)
    for (int r = 0; r < Dim; ++r) {
      u(i, r) = 0.3; // a uniform velocity has no divergence
      for (int c = 0; c < Dim; ++c)
        u(i, r) += a[r][c] * b.seed.position[i * Dim + c];
    }
  Kokkos::deep_copy(b.p.velocity, u);
  Scalars div("div", b.p.count);
  velocityDivergence(b.p, b.search.list(), k, b.l0, div);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), div);
  double trace = 0.0;
  for (int d = 0; d < Dim; ++d)
    trace += a[d][d];
  EXPECT_NEAR(h(b.centre), trace, 1e-9 * 7.0) << Dim << "D re=" << re;
}

TEST(Operators, DivergenceOfLinearFieldIsExactInBulk) {
  divergenceOfLinear<2>(2.1);
  divergenceOfLinear<2>(3.1);
  divergenceOfLinear<3>(2.1);
  divergenceOfLinear<3>(3.1);
}

// The standard gradient is not exact next to a free surface: the truncated kernel under-counts.
TEST(Operators, StandardGradientUnderestimatesAtFreeSurface) {
  Bulk<2> b(2.1);
  const auto k = latticeConstants(2, 2.1, b.l0);
  auto P = Kokkos::create_mirror_view(b.p.pressure);
  for (int i = 0; i < b.p.count; ++i)
    P(i) = 1000.0 * b.seed.position[i * 2 + 1];
  Kokkos::deep_copy(b.p.pressure, P);
  Vectors<2> grad("grad", b.p.count);
  pressureGradient(b.p, b.search.list(), k, b.l0, GradientReference::Minimum, grad);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grad);
  int top = 0; // top-row particle in the middle column
  for (int i = 0; i < b.p.count; ++i)
    if (std::abs(b.seed.position[i * 2]) < 1e-12 &&
        b.seed.position[i * 2 + 1] > b.seed.position[top * 2 + 1])
      top = i;
  // The known error: the one-sided neighbourhood and P^ (the minimum, below the particle) turn
  // the gradient around; measured -485 Pa/m against the true +1000 Pa/m.
  EXPECT_GT(std::abs(h(top, 1) - 1000.0), 0.5 * 1000.0) << "gradient " << h(top, 1);
}

// Iribe's corrected gradient with P^_i = P_i is exact for linear fields wherever M_i is
// invertible: in the bulk and on the free surface itself (one-sided neighbourhood).
template <int Dim> void iribeExactForLinear(double re) {
  Bulk<Dim> b(re);
  const auto k = latticeConstants(Dim, re, b.l0);
  const double g[3] = {1200.0, -345.0, 78.0};
  setLinearPressure(b, g);
  Vectors<Dim> grad("grad", b.p.count), standard("standard", b.p.count);
  const int fallbacks =
      iribeGradient(b.p, b.search.list(), k, b.l0, GradientReference::Own, 0.1, grad);
  pressureGradient(b.p, b.search.list(), k, b.l0, GradientReference::Own, standard);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grad);
  auto hs = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), standard);
  // The top face centre: a flat free surface (nothing above), and the block centre.
  double top = -1e300;
  for (int i = 0; i < b.p.count; ++i)
    top = std::max(top, b.seed.position[i * Dim + Dim - 1]);
  int surface = -1;
  for (int i = 0; i < b.p.count; ++i) {
    double lateral = 0.0;
    for (int d = 0; d < Dim - 1; ++d)
      lateral += std::abs(b.seed.position[i * Dim + d]);
    if (lateral < 1e-12 && std::abs(b.seed.position[i * Dim + Dim - 1] - top) < 1e-12)
      surface = i;
  }
  ASSERT_GE(surface, 0);
  double standard_error = 0.0;
  for (int d = 0; d < Dim; ++d) {
    EXPECT_NEAR(h(b.centre, d), g[d], 1e-9 * 1200.0) << Dim << "D bulk, axis " << d;
    EXPECT_NEAR(h(surface, d), g[d], 1e-9 * 1200.0) << Dim << "D surface, axis " << d;
    standard_error = std::max(standard_error, std::abs(hs(surface, d) - g[d]));
  }
  // For contrast: the standard gradient is off by a large fraction at the same particle.
  EXPECT_GT(standard_error, 0.2 * std::abs(g[Dim - 1])) << Dim << "D";
  EXPECT_EQ(fallbacks, 0) << "a block's corners and edges still have invertible M";
}

TEST(Operators, IribeGradientExactForLinearFieldInBulkAndAtSurface) {
  iribeExactForLinear<2>(2.1);
  iribeExactForLinear<2>(3.1);
  iribeExactForLinear<3>(2.1);
  iribeExactForLinear<3>(3.1);
}

// A fragment of two particles has a singular M: the corrected gradient falls back.
TEST(Operators, IribeGradientFallsBackOnFragments) {
  ParticleSeed s;
  s.dim = 2;
  s.position = {0.0, 0.0, 0.01, 0.0};
  s.velocity = {0.0, 0.0, 0.0, 0.0};
  s.type = {Fluid, Fluid};
  Particles<2> p = Particles<2>::fromSeed(s);
  NeighbourSearch<2> search(test::boundingBox<2>(s, 0.05), 0.021);
  ASSERT_EQ(search.build(p.position, p.count), -1);
  auto P = Kokkos::create_mirror_view(p.pressure);
  P(0) = 10.0;
  P(1) = 30.0;
  Kokkos::deep_copy(p.pressure, P);
  const auto k = latticeConstants(2, 2.1, 0.01);
  Vectors<2> grad("grad", 2), standard("standard", 2);
  EXPECT_EQ(iribeGradient(p, search.list(), k, 0.01, GradientReference::Minimum, 0.1, grad), 2);
  pressureGradient(p, search.list(), k, 0.01, GradientReference::Minimum, standard);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grad);
  auto hs = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), standard);
  for (int i = 0; i < 2; ++i)
    for (int d = 0; d < 2; ++d) {
      EXPECT_TRUE(std::isfinite(h(i, d)));
      EXPECT_DOUBLE_EQ(h(i, d), hs(i, d));
    }
}

// The pair form f_j + f_i gives every pair equal and opposite central forces: on a jittered block
// with an uneven pressure, sum_i grad P_i (the momentum the pressure step adds, times -m/rho) and
// sum_i x_i x grad P_i (the angular momentum) vanish to round-off. The bound is 1e-12 of
// sum_i |grad P_i| (|x| |grad P_i| for the torque), many times the ~1e-16 per pair that cancels;
// the neighbourhood-minimum form, checked alongside, misses by far more (it is not antisymmetric).
template <int Dim> void pairGradientConservesMomentum() {
  ParticleSeed seed = test::latticeBlock(Dim, Dim == 2 ? 15 : 9, 0.01);
  std::uint64_t state = 12345;
  const auto uniform = [&] { // a fixed LCG: the same cloud on every backend
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(1ull << 53);
  };
  for (double& x : seed.position)
    x += 0.003 * (uniform() - 0.5);
  Particles<Dim> p = Particles<Dim>::fromSeed(seed);
  NeighbourSearch<Dim> search(test::boundingBox<Dim>(seed, 0.01), 0.021);
  ASSERT_EQ(search.build(p.position, p.count), -1);
  auto P = Kokkos::create_mirror_view(p.pressure);
  for (int i = 0; i < p.count; ++i)
    P(i) = 100.0 + 50.0 * uniform() + 2000.0 * seed.position[i * Dim];
  Kokkos::deep_copy(p.pressure, P);
  const auto k = latticeConstants(Dim, 2.1, 0.01);
  const auto imbalance = [&](GradientReference ref, double& force, double& torque) {
    Vectors<Dim> grad("grad", p.count);
    pressureGradient(p, search.list(), k, 0.01, ref, grad);
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grad);
    double sum[Dim] = {}, moment[3] = {}, size = 0.0, moment_size = 0.0;
    for (int i = 0; i < p.count; ++i) {
      const double* x = &seed.position[i * Dim];
      double norm = 0.0, r = 0.0;
      for (int d = 0; d < Dim; ++d) {
        sum[d] += h(i, d);
        norm += h(i, d) * h(i, d);
        r += x[d] * x[d];
      }
      moment[2] += x[0] * h(i, 1) - x[1] * h(i, 0);
      if constexpr (Dim == 3) {
        moment[0] += x[1] * h(i, 2) - x[2] * h(i, 1);
        moment[1] += x[2] * h(i, 0) - x[0] * h(i, 2);
      }
      size += std::sqrt(norm);
      moment_size += std::sqrt(norm * r);
    }
    force = torque = 0.0;
    for (int d = 0; d < Dim; ++d)
      force += sum[d] * sum[d];
    for (double m : moment)
      torque += m * m;
    force = std::sqrt(force) / size;
    torque = std::sqrt(torque) / moment_size;
  };
  double force = 0.0, torque = 0.0;
  imbalance(GradientReference::Pair, force, torque);
  EXPECT_LT(force, 1e-12) << Dim << "D";
  EXPECT_LT(torque, 1e-12) << Dim << "D";
  imbalance(GradientReference::Minimum, force, torque);
  EXPECT_GT(force, 1e-6) << Dim << "D: the minimum form should not conserve momentum";
}

TEST(Operators, PairGradientConservesMomentumAndAngularMomentum) {
  pairGradientConservesMomentum<2>();
  pairGradientConservesMomentum<3>();
}

// Fickian shifting (operators.shifting) on a 2D lattice moving at 1 m/s, A = 2, dt = 1 ms: a
// particle on its lattice site stays put (grad n = 0 by symmetry, to round-off); moved 0.05 l0
// along x it is shifted back along -x by -A l0 |u| dt grad(n)/n0, grad(n) = sum_j re r_ij / r^3
// summed here over every particle within re; flagged free-surface it stays put; at 1e4 m/s the
// shift is capped at 0.1 l0.
TEST(Operators, ShiftingMovesADisplacedParticleBackAndLeavesTheLatticeAlone) {
  const double re_l0 = 2.1, A = 2.0, dt = 1e-3;
  Bulk<2> b(re_l0);
  const auto k = latticeConstants(2, re_l0, b.l0);
  const auto shiftOf = [&](double offset, double speed, bool surface) {
    auto x = Kokkos::create_mirror_view(b.p.position);
    auto u = Kokkos::create_mirror_view(b.p.velocity);
    auto s = Kokkos::create_mirror_view(b.p.free_surface);
    for (int i = 0; i < b.p.count; ++i) {
      for (int d = 0; d < 2; ++d) {
        x(i, d) = b.seed.position[2 * i + d];
        u(i, d) = d == 0 ? speed : 0.0;
      }
      s(i) = 0;
    }
    x(b.centre, 0) += offset * b.l0;
    s(b.centre) = surface;
    Kokkos::deep_copy(b.p.position, x);
    Kokkos::deep_copy(b.p.velocity, u);
    Kokkos::deep_copy(b.p.free_surface, s);
    EXPECT_EQ(b.search.build(b.p.position, b.p.count), -1);
    double g[2] = {0.0, 0.0}; // grad n at the centre, by hand
    for (int j = 0; j < b.p.count; ++j) {
      const double r[2] = {x(j, 0) - x(b.centre, 0), x(j, 1) - x(b.centre, 1)};
      const double d = std::hypot(r[0], r[1]);
      if (j != b.centre && d < k.re)
        for (int c = 0; c < 2; ++c)
          g[c] += k.re * r[c] / (d * d * d);
    }
    Vectors<2> work;
    const double before[2] = {x(b.centre, 0), x(b.centre, 1)}; // x may alias the device's view
    shiftParticles(b.p, b.search.list(), k.re, k.n0, b.l0, A, dt, work);
    auto after = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b.p.position);
    const double expected = -A * b.l0 * speed * dt * g[0] / k.n0;
    return std::array<double, 3>{after(b.centre, 0) - before[0], after(b.centre, 1) - before[1],
                                 expected};
  };
  const auto still = shiftOf(0.0, 1.0, false);
  EXPECT_LT(std::hypot(still[0], still[1]), 1e-12 * b.l0);
  const auto back = shiftOf(0.05, 1.0, false);
  EXPECT_LT(back[0], 0.0);
  EXPECT_NEAR(back[0], back[2], 1e-12 * std::abs(back[2]));
  EXPECT_LT(std::abs(back[1]), 1e-12 * std::abs(back[0]));
  const auto surface = shiftOf(0.05, 1.0, true);
  EXPECT_EQ(surface[0], 0.0);
  EXPECT_EQ(surface[1], 0.0);
  const auto capped = shiftOf(0.05, 1e4, false);
  EXPECT_NEAR(capped[0], -0.1 * b.l0, 1e-12 * b.l0);
}

} // namespace
