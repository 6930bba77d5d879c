// Operator properties on a lattice: number density equals n0, the Laplacian of a quadratic and
// the gradient of a linear field are exact in the bulk (to round-off, tolerance 1e-9 relative).
#include "lattice_scene.hpp"
#include "mpsk/neighbours.hpp"
#include "mpsk/operators.hpp"

#include <gtest/gtest.h>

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
  auto P = Kokkos::create_mirror_view(b.p.pressure);
  for (int i = 0; i < b.p.count; ++i) {
    P(i) = 5.0;
    for (int d = 0; d < Dim; ++d)
      P(i) += g[d] * b.seed.position[i * Dim + d];
  }
  Kokkos::deep_copy(b.p.pressure, P);
  Vectors<Dim> grad("grad", b.p.count);
  pressureGradient(b.p, b.search.list(), k, b.l0, grad);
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

// The standard gradient is not exact next to a free surface: the truncated kernel under-counts.
TEST(Operators, StandardGradientUnderestimatesAtFreeSurface) {
  Bulk<2> b(2.1);
  const auto k = latticeConstants(2, 2.1, b.l0);
  auto P = Kokkos::create_mirror_view(b.p.pressure);
  for (int i = 0; i < b.p.count; ++i)
    P(i) = 1000.0 * b.seed.position[i * 2 + 1];
  Kokkos::deep_copy(b.p.pressure, P);
  Vectors<2> grad("grad", b.p.count);
  pressureGradient(b.p, b.search.list(), k, b.l0, grad);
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

} // namespace
