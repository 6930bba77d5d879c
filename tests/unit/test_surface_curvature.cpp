// The curvature surface-tension model on particle sets with a known surface: a disc and a
// sphere of concentric shells (a relaxed drop), and a flat lattice face.
#include "lattice_scene.hpp"
#include "mpsk/core/operators.hpp"
#include "mpsk/physics/surface_curvature.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using namespace mpsk;

// Concentric shells of spacing l0 with points about l0 apart: circles in 2D, Fibonacci spheres
// in 3D. The outermost shell has radius shells * l0; the surface lies l0/2 beyond it.
ParticleSeed shellDrop(int dim, int shells, double l0) {
  ParticleSeed s;
  s.dim = dim;
  auto add = [&](double x, double y, double z) {
    const double c[3] = {x, y, z};
    for (int d = 0; d < dim; ++d) {
      s.position.push_back(c[d]);
      s.velocity.push_back(0.0);
    }
    s.type.push_back(Fluid);
  };
  add(0.0, 0.0, 0.0);
  for (int k = 1; k <= shells; ++k) {
    const double r = k * l0;
    if (dim == 2) {
      const int m = int(std::lround(2.0 * M_PI * k));
      for (int a = 0; a < m; ++a)
        add(r * std::cos(2.0 * M_PI * a / m + 0.37 * k),
            r * std::sin(2.0 * M_PI * a / m + 0.37 * k), 0.0);
    } else {
      const int m = int(std::lround(4.0 * M_PI * k * k));
      const double golden = M_PI * (3.0 - std::sqrt(5.0));
      for (int a = 0; a < m; ++a) {
        const double z = 1.0 - (a + 0.5) * 2.0 / m, rho = std::sqrt(1.0 - z * z);
        add(r * rho * std::cos(golden * a), r * rho * std::sin(golden * a), r * z);
      }
    }
  }
  return s;
}

template <int Dim> struct Scene {
  ParticleSeed seed;
  Particles<Dim> p;
  NeighbourSearch<Dim> search;
  Scene(ParticleSeed s, double l0, double cutoff)
      : seed(std::move(s)), p(Particles<Dim>::fromSeed(seed)),
        search(test::boundingBox<Dim>(seed, 6 * l0), cutoff * l0) {
    EXPECT_EQ(search.build(p.position, p.count), -1);
  }
};

template <int Dim> struct CurvatureFigures {
  double mean = 0.0, scatter = 0.0;
  Vec<Dim> net_force = Vec<Dim>::zero();
  double force_magnitudes = 0.0;
  double imbalance = 0.0;   // max |force - grad P / rho| / max |force|, P = sigma kappa inside
  double worst_kappa = 0.0; // max |kappa_i / exact - 1| over the outer shell
};

// Curvature over the outermost shell (relative to (d - 1)/R at the surface) and the force sum.
template <int Dim> CurvatureFigures<Dim> outerShell(int shells, double l0) {
  Scene<Dim> s(shellDrop(Dim, shells, l0), l0, 4.0);
  SurfaceTensionSettings st;
  st.model = SurfaceTensionSettings::Model::Curvature;
  st.sigma = 0.0728;
  st.radius = 4.0;
  SurfaceCurvature<Dim> model(st, l0, 1000.0, GradientChoice{latticeConstants(Dim, 2.1, l0)});
  // The free surface (the solver's Dirichlet layer, read by the balanced force): the outer shell.
  const auto surface = Kokkos::create_mirror_view(s.p.free_surface);
  for (int i = 0; i < s.p.count; ++i) {
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d)
      r2 += s.seed.position[Dim * i + d] * s.seed.position[Dim * i + d];
    surface(i) = std::sqrt(r2) > (shells - 0.5) * l0 ? 1 : 0;
  }
  Kokkos::deep_copy(s.p.free_surface, surface);
  Vectors<Dim> acc("acc", s.p.count);
  model.addAcceleration(s.p, s.search.list(), acc);
  const auto kappa =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), model.curvatureValues());
  const auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), acc);
  const double exact = (Dim - 1) / ((shells + 0.5) * l0);
  CurvatureFigures<Dim> f;
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int i = 0; i < s.p.count; ++i) {
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      r2 += s.seed.position[Dim * i + d] * s.seed.position[Dim * i + d];
      f.net_force[d] += a(i, d);
    }
    f.force_magnitudes += std::sqrt(a(i, 0) * a(i, 0) + a(i, 1) * a(i, 1) +
                                    (Dim == 3 ? a(i, Dim - 1) * a(i, Dim - 1) : 0.0));
    if (std::sqrt(r2) > (shells - 0.5) * l0) {
      sum += kappa(i) / exact;
      sum2 += (kappa(i) / exact) * (kappa(i) / exact);
      f.worst_kappa = std::max(f.worst_kappa, std::abs(kappa(i) / exact - 1.0));
      ++n;
    }
  }
  // The pressure a drop at rest builds: sigma (d-1)/R inside, zero on the free surface.
  auto P = Kokkos::create_mirror_view(s.p.pressure);
  for (int i = 0; i < s.p.count; ++i)
    P(i) = surface(i) ? 0.0 : st.sigma * exact;
  // Its gradient by the spec's section 4 formula, summed here over every pair on the host (not
  // by mpsk's gradient kernel, which the balanced force itself uses): <grad P>_i = d / n0
  // sum_j (P_j - P^_i) r_ij w_ij / r^2, P^_i the minimum of P over i and its neighbours in re.
  const double re = 2.1 * l0, n0 = latticeConstants(Dim, 2.1, l0).n0;
  auto near = [&](int i, int j, double* r) {
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      r[d] = s.seed.position[Dim * j + d] - s.seed.position[Dim * i + d];
      r2 += r[d] * r[d];
    }
    return r2;
  };
  std::vector<double> g(std::size_t(s.p.count) * Dim, 0.0);
  for (int i = 0; i < s.p.count; ++i) {
    double lowest = P(i), r[3];
    for (int j = 0; j < s.p.count; ++j)
      if (j != i && near(i, j, r) < re * re)
        lowest = std::min(lowest, P(j));
    for (int j = 0; j < s.p.count; ++j) {
      const double r2 = near(i, j, r);
      if (j == i || r2 >= re * re)
        continue;
      const double w = re / std::sqrt(r2) - 1.0;
      for (int d = 0; d < Dim; ++d)
        g[Dim * i + d] += Dim / n0 * (P(j) - lowest) * r[d] * w / r2;
    }
  }
  double worst = 0.0, largest = 0.0;
  for (int i = 0; i < s.p.count; ++i) {
    double d2 = 0.0, a2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      d2 += (a(i, d) - g[Dim * i + d] / 1000.0) * (a(i, d) - g[Dim * i + d] / 1000.0);
      a2 += a(i, d) * a(i, d);
    }
    worst = std::max(worst, std::sqrt(d2));
    largest = std::max(largest, std::sqrt(a2));
  }
  f.imbalance = worst / largest;
  f.mean = sum / n;
  f.scatter = std::sqrt(std::max(0.0, sum2 / n - f.mean * f.mean));
  std::printf("%dD drop of %d shells: kappa / exact %.4f, scatter %.4f (worst %.4f), imbalance "
              "against the Laplace pressure %.4f\n",
              Dim, shells, f.mean, f.scatter, f.worst_kappa, f.imbalance);
  return f;
}

// Measured 1.0015 (scatter 0.002) at 10 shells and 0.9994 at 20.
TEST(SurfaceCurvature, DiscCurvatureIsOneOverRadius) {
  for (int shells : {10, 20}) {
    const auto f = outerShell<2>(shells, 1e-3);
    EXPECT_NEAR(f.mean, 1.0, 0.02) << shells << " shells";
    EXPECT_LT(f.scatter, 0.02) << shells << " shells";
    // The force is a surface pressure: on a closed surface it sums to nothing.
    EXPECT_LT(std::sqrt(f.net_force.norm2()), 1e-3 * f.force_magnitudes);
    // Balanced: the Laplace pressure's gradient cancels it up to the curvature's own error (see
    // the 3D test).
    EXPECT_LT(f.imbalance, f.worst_kappa) << shells << " shells";
  }
}

// Measured 1.014 (scatter 0.007) at 8 shells.
TEST(SurfaceCurvature, SphereCurvatureIsTwoOverRadius) {
  const auto f = outerShell<3>(8, 1e-3);
  EXPECT_NEAR(f.mean, 1.0, 0.03);
  EXPECT_LT(f.scatter, 0.03);
  EXPECT_LT(std::sqrt(f.net_force.norm2()), 1e-2 * f.force_magnitudes);
  // Balanced: the force is the gradient of the jump sigma kappa_i, the Laplace pressure the same
  // gradient of sigma kappa_exact; their difference is the gradient of sigma (kappa_i -
  // kappa_exact), at most the worst relative curvature error of the force where the surface's
  // one-sided sums do not cancel. Measured 0.0021, 0.0032 (2D) and 0.031 (3D) against worst
  // curvature errors 0.0038, 0.0040 and 0.075.
  EXPECT_LT(f.imbalance, f.worst_kappa);
}

// A flat face of a lattice block is not curved, and a flat lattice surface costs sigma per
// unit length: the block's perimeter less a little at its four corners.
TEST(SurfaceCurvature, FlatLatticeFaceHasNoCurvatureAndEnergySigmaTimesLength) {
  const double l0 = 1e-3, sigma = 0.05;
  Scene<2> s(test::latticeBlock(2, 40, l0), l0, 4.0);
  SurfaceTensionSettings st;
  st.model = SurfaceTensionSettings::Model::Curvature;
  st.sigma = sigma;
  st.radius = 4.0;
  SurfaceCurvature<2> model(st, l0, 1000.0, GradientChoice{latticeConstants(2, 2.1, l0)});
  Vectors<2> acc("acc", s.p.count);
  model.addAcceleration(s.p, s.search.list(), acc);
  const auto kappa =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), model.curvatureValues());
  double worst = 0.0;
  for (int i = 0; i < s.p.count; ++i) {
    const double x = s.seed.position[2 * i], y = s.seed.position[2 * i + 1];
    if (std::abs(x) < 12 * l0 && y > 0) // the top face, away from the corners
      worst = std::max(worst, std::abs(kappa(i)) * l0);
  }
  EXPECT_LT(worst, 1e-9);
  const double energy = model.surfaceEnergy(s.p, s.search.list());
  const double expected = sigma * 4 * 40 * l0;
  std::printf("flat face: worst |kappa| l0 %.2e, block energy / (sigma perimeter) %.4f\n", worst,
              energy / expected);
  EXPECT_NEAR(energy / expected, 1.0, 0.05);
}

} // namespace
