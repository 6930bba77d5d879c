// Geometry from STL: a box and a sphere read from ASCII and binary files fill the lattice as the
// analytic shapes do (the box exactly, the sphere to within one lattice layer of its surface),
// walls from a closed box are the tank's layers within their reach, and an open surface is
// refused naming its file; a single point is inside a surface where it is inside the shape, and
// the STL walls' guard moves fluid out of a box vessel's walls as the tank's guard does, and a
// force probe on an STL obstacle integrates its pressure over its surface.
#include "mpsk/boundary/mesh_wall_guard.hpp"
#include "mpsk/boundary/wall_guard.hpp"
#include "mpsk/config/deck_error.hpp"
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/probes/probe.hpp"
#include "mpsk/scene/geometry.hpp"
#include "mpsk/scene/stl_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

namespace {

using namespace mpsk;
namespace fs = std::filesystem;
using Triangle = std::array<Vec3, 3>;

std::vector<Triangle> boxTriangles(const Vec3& lo, const Vec3& hi) {
  const Vec3 v[8] = {{lo[0], lo[1], lo[2]}, {hi[0], lo[1], lo[2]}, {hi[0], hi[1], lo[2]},
                     {lo[0], hi[1], lo[2]}, {lo[0], lo[1], hi[2]}, {hi[0], lo[1], hi[2]},
                     {hi[0], hi[1], hi[2]}, {lo[0], hi[1], hi[2]}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  std::vector<Triangle> t;
  for (const auto& q : quads) {
    t.push_back({v[q[0]], v[q[1]], v[q[2]]});
    t.push_back({v[q[0]], v[q[2]], v[q[3]]});
  }
  return t;
}

// A UV sphere of radius r about c: n rings, 2n sectors, the poles fans.
std::vector<Triangle> sphereTriangles(const Vec3& c, double r, int n) {
  auto at = [&](int ring, int sector) {
    const double th = M_PI * ring / n, ph = M_PI * sector / n;
    return Vec3{c[0] + r * std::sin(th) * std::cos(ph), c[1] + r * std::sin(th) * std::sin(ph),
                c[2] + r * std::cos(th)};
  };
  std::vector<Triangle> t;
  for (int ring = 0; ring < n; ++ring)
    for (int s = 0; s < 2 * n; ++s) {
      const Vec3 a = at(ring, s), b = at(ring + 1, s), cc = at(ring + 1, s + 1),
                 d = at(ring, s + 1);
      if (ring > 0)
        t.push_back({a, b, d});
      if (ring < n - 1)
        t.push_back({b, cc, d});
    }
  return t;
}

fs::path writeStl(const std::string& name, const std::vector<Triangle>& tris, bool binary) {
  const fs::path p = fs::temp_directory_path() / ("mpsk_test_" + name);
  if (binary) {
    std::ofstream f(p, std::ios::binary);
    char header[80] = "mpsk test";
    f.write(header, 80);
    const uint32_t n = uint32_t(tris.size());
    f.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : tris) {
      float v[12] = {0, 0, 0};
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d)
          v[3 + 3 * k + d] = float(t[k][d]);
      f.write(reinterpret_cast<const char*>(v), sizeof v);
      f.write("\0\0", 2);
    }
  } else {
    std::ofstream f(p);
    f.precision(17);
    f << "solid test\n";
    for (const auto& t : tris) {
      f << "facet normal 0 0 0\nouter loop\n";
      for (const auto& v : t)
        f << "vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
      f << "endloop\nendfacet\n";
    }
    f << "endsolid test\n";
  }
  return p;
}

std::string deck3d(const std::string& geometry) {
  return R"(
[simulation]
dim = 3
l0 = 0.01
dt = 1e-3
end_time = 1.0
)" + geometry;
}

std::set<std::array<long, 3>> fluidPoints(const ParticleSeed& s, int type = Fluid) {
  std::set<std::array<long, 3>> pts;
  for (std::size_t p = 0; p < s.count(); ++p)
    if (s.type[p] == type)
      pts.insert({std::lround(s.position[3 * p] / 0.005),
                  std::lround(s.position[3 * p + 1] / 0.005),
                  std::lround(s.position[3 * p + 2] / 0.005)});
  return pts;
}

// A box's STL fills exactly the lattice points of the same box shape, from ASCII or binary.
TEST(Stl, ABoxFillsTheBoxShapesLattice) {
  const ParticleSeed box = buildParticles(parseDeck(deck3d(R"(
[[geometry.fluid]]
shape = "box"
min = [0.02, 0.0, 0.04]
max = [0.1, 0.06, 0.08]
)"),
                                                    "box.toml"));
  ASSERT_EQ(box.count(), 8u * 6u * 4u);
  for (bool binary : {false, true}) {
    // In mm, as CAD writes it, moved by translate after scaling.
    const fs::path f = writeStl(binary ? "box.stl.bin" : "box.stl",
                                boxTriangles({0.0, 0.0, 0.0}, {80.0, 60.0, 40.0}), binary);
    const ParticleSeed stl = buildParticles(parseDeck(deck3d(R"(
[[geometry.fluid]]
shape = "stl"
file = ")" + f.string() + R"("
scale = 0.001
translate = [0.02, 0.0, 0.04]
)"),
                                                      "stl.toml"));
    EXPECT_EQ(fluidPoints(stl), fluidPoints(box)) << (binary ? "binary" : "ASCII");
  }
}

// A faceted sphere (60 x 30 facets, R = 5 l0) against the lattice points strictly inside the
// true sphere: the polyhedron is inscribed (its faces lie within R (1 - cos(pi/30)) = 0.03 l0 of
// the sphere), so the two fills differ only by points within one lattice layer of the surface.
TEST(Stl, ASphereFillsTheSpheresLatticeToOneLayer) {
  const Vec3 c{0.105, 0.105, 0.105};
  const double R = 0.05;
  const fs::path f = writeStl("sphere.stl", sphereTriangles(c, R, 30), true);
  const ParticleSeed stl = buildParticles(parseDeck(deck3d(R"(
[[geometry.fluid]]
shape = "stl"
file = ")" + f.string() + R"("
)"),
                                                    "stl.toml"));
  long differ = 0, inside = 0;
  for (long i = 0; i < 22; ++i)
    for (long j = 0; j < 22; ++j)
      for (long k = 0; k < 22; ++k) {
        const double x = (i + 0.5) * 0.01 - c[0], y = (j + 0.5) * 0.01 - c[1],
                     z = (k + 0.5) * 0.01 - c[2];
        const double r = std::sqrt(x * x + y * y + z * z);
        const bool in_sphere = r < R;
        const bool in_stl = fluidPoints(stl).count({2 * i + 1, 2 * j + 1, 2 * k + 1}) > 0;
        inside += in_sphere;
        if (in_sphere != in_stl) {
          ++differ;
          EXPECT_LT(std::abs(r - R), 0.01) << "a point " << (r - R) / 0.01 << " l0 off the surface";
        }
      }
  EXPECT_GT(inside, 400);
  std::printf("stl sphere: %zu particles, the true sphere's lattice %ld, %ld differ\n", stl.count(),
              inside, differ);
}

// A single point against a closed surface (what a probe's place is checked with): inside a
// sphere of facets exactly where it is inside the true sphere, away from its facets' chords.
TEST(Stl, APointIsInsideTheSurfaceWhereItIsInsideTheShape) {
  const Vec3 c{0.105, 0.105, 0.105};
  const double R = 0.05;
  const fs::path f = writeStl("sphere_points.stl", sphereTriangles(c, R, 30), false);
  MeshSource m;
  m.path = f.string();
  const TriangleMesh mesh = readStl(m, "geometry.wall[0]");
  int checked = 0;
  for (int i = 0; i < 2000; ++i) { // points on a spiral through and about the sphere
    const double s = i / 2000.0, r = 1.6 * R * s, a = 97.0 * s, b = 41.0 * s;
    const Vec3 p{c[0] + r * std::cos(a) * std::sin(b + 0.3),
                 c[1] + r * std::sin(a) * std::sin(b + 0.3), c[2] + r * std::cos(b + 0.3)};
    if (std::abs(r - R) < 0.01 * R)
      continue; // the facets lie a fraction of a per cent of R inside the sphere
    EXPECT_EQ(insideMesh(mesh, p), r < R) << "r / R = " << r / R;
    ++checked;
  }
  EXPECT_GT(checked, 1900);
  EXPECT_FALSE(insideMesh(mesh, {c[0] + 2 * R, c[1], c[2]})); // beyond its box
}

// Walls outside a closed box (a vessel) are the closed tank's layers within (wall + dummy) l0
// of the box, Euclidean: walls within 2 l0, dummies within 4 l0 (the tank's square corners,
// which it types by the Chebyshev distance, reach farther than any fluid particle's kernel).
TEST(Stl, WallsOutsideABoxAreTheTanksLayersWithinReach) {
  const fs::path f =
      writeStl("vessel.stl", boxTriangles({0.0, 0.0, 0.0}, {0.1, 0.08, 0.06}), false);
  const ParticleSeed stl = buildParticles(parseDeck(deck3d(R"(
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.05, 0.05, 0.03]
[[geometry.wall]]
file = ")" + f.string() + R"("
)"),
                                                    "stl.toml"));
  const ParticleSeed tank = buildParticles(parseDeck(deck3d(R"(
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.05, 0.05, 0.03]
[[geometry.tank]]
min = [0.0, 0.0, 0.0]
max = [0.1, 0.08, 0.06]
open_top = false
)"),
                                                     "tank.toml"));
  // Every wall or dummy point of the tank, typed by its Euclidean distance to the box.
  std::set<std::array<long, 3>> walls, dummies;
  for (int type : {Wall, Dummy})
    for (const auto& p : fluidPoints(tank, type)) {
      double d2 = 0.0;
      const double hi[3] = {0.1, 0.08, 0.06};
      for (int d = 0; d < 3; ++d) {
        const double x = p[d] * 0.005;
        const double out = x < 0.0 ? -x : x > hi[d] ? x - hi[d] : 0.0;
        d2 += out * out;
      }
      const double e = std::sqrt(d2);
      if (e <= 0.02 + 1e-12)
        walls.insert(p);
      else if (e <= 0.04 + 1e-12)
        dummies.insert(p);
    }
  EXPECT_EQ(fluidPoints(stl, Wall), walls);
  EXPECT_EQ(fluidPoints(stl, Dummy), dummies);
  EXPECT_EQ(fluidPoints(stl), fluidPoints(tank));
}

// An obstacle's walls are inside its surface; an open surface is refused naming its file.
TEST(Stl, AnObstacleHasItsWallsInsideAndAnOpenSurfaceIsRefused) {
  const fs::path f = writeStl("block.stl", boxTriangles({0.2, 0.0, 0.0}, {0.25, 0.05, 0.05}), true);
  const ParticleSeed s = buildParticles(parseDeck(deck3d(R"(
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.05, 0.05, 0.05]
[[geometry.wall]]
file = ")" + f.string() + R"("
solid = "inside"
)"),
                                                  "stl.toml"));
  EXPECT_EQ(fluidPoints(s, Wall).size() + fluidPoints(s, Dummy).size(), 125u); // 5^3, all inside
  for (const auto& p : fluidPoints(s, Wall))
    EXPECT_GT(p[0] * 0.005, 0.2);
  auto open = boxTriangles({0.2, 0.0, 0.0}, {0.25, 0.05, 0.05});
  open.pop_back();
  const fs::path g = writeStl("open.stl", open, false);
  const Deck deck = parseDeck(deck3d(R"(
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.05, 0.05, 0.05]
[[geometry.wall]]
file = ")" + g.string() + R"("
)"),
                              "open.toml");
  try {
    buildParticles(deck);
    ADD_FAILURE() << "an open surface was accepted";
  } catch (const DeckError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(g.string()), std::string::npos) << what;
    EXPECT_NE(what.find("the surface is open: 3 of 11 facets"), std::string::npos) << what;
  }
}

// Fluid particles that got into the walls of a box vessel (a thin jet between wall particles):
// the STL walls' guard, which knows the surface by its sampled distance, moves each back onto the
// face and reflects its normal velocity times -restitution, as tank_walls does for the same box
// (the distance is linear across a face, so its interpolation is exact there); fluid on the
// fluid's side, even touching the face, is left alone.
TEST(Stl, TheGuardMovesFluidOutOfAVesselsWallsAsTheTanksGuardDoes) {
  const double l0 = 0.01, e = 0.2;
  const Vec3 lo{0.0, 0.0, 0.0}, hi{0.2, 0.2, 0.2};
  const fs::path f = writeStl("guard_vessel.stl", boxTriangles(lo, hi), false);
  const Deck deck = parseDeck(deck3d(R"(
[[geometry.fluid]]
shape = "box"
min = [0.05, 0.05, 0.05]
max = [0.1, 0.1, 0.1]
[[geometry.wall]]
file = ")" + f.string() + R"("
solid = "outside"
)"),
                              "guard.toml");
  // (position, velocity): inside the x- wall at 0.3 and 1.7 l0, under the floor at 0.5 l0, in
  // the z+ wall at 1.5 l0, then on the fluid's side: touching the x+ face, and
  // at 0.2 l0 from the floor, both moving towards the wall. (Deeper than half the wall, tank_walls
  // takes the way out through the wall's outer face; the STL guard, which knows no outer face,
  // always returns fluid to the fluid's side.)
  const std::vector<std::array<double, 6>> cases = {
      {-0.003, 0.101, 0.052, -1.0, 0.3, 0.1}, {-0.017, 0.073, 0.11, -2.0, 0.0, 0.5},
      {0.121, 0.064, -0.005, 0.2, 0.1, -3.0}, {0.087, 0.133, 0.215, 0.0, -0.4, 1.5},
      {0.2, 0.111, 0.077, 0.7, 0.0, 0.0},     {0.066, 0.144, 0.002, 0.0, 0.0, -1.0}};
  ParticleSeed seed;
  seed.dim = 3;
  for (const auto& c : cases) {
    for (int d = 0; d < 3; ++d) {
      seed.position.push_back(c[d]);
      seed.velocity.push_back(c[3 + d]);
    }
    seed.type.push_back(Fluid);
  }
  Particles<3> by_mesh = Particles<3>::fromSeed(seed), by_tank = Particles<3>::fromSeed(seed);
  MeshWallGuard<3> mesh_guard(deck, e);
  TankShape tank;
  tank.min = lo;
  tank.max = hi;
  tank.wall_layers = tank.dummy_layers = 2;
  tank.open_top = false; // closed, as the STL box
  WallGuard<3> tank_guard({tank}, l0, e);
  EXPECT_EQ(mesh_guard.apply(by_mesh), 4);
  EXPECT_EQ(tank_guard.apply(by_tank), 4);
  const auto xm = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), by_mesh.position);
  const auto um = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), by_mesh.velocity);
  const auto xt = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), by_tank.position);
  const auto ut = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), by_tank.velocity);
  // STL vertices are single precision (the format's, ADMesh's): the face at 0.2 m lies at
  // 0.2000000030 m, so positions agree to float's rounding of 0.2, 3e-9 m.
  const double vertex_rounding = 0.2 * 1.5e-8;
  for (std::size_t i = 0; i < cases.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(xm(i, d), xt(i, d), vertex_rounding) << "case " << i << ", axis " << d;
      EXPECT_NEAR(um(i, d), ut(i, d), 1e-9) << "case " << i << ", axis " << d;
      if (i >= 4) // on the fluid's side: untouched
        EXPECT_EQ(xm(i, d), cases[i][d]);
    }
  EXPECT_NEAR(xm(0, 0), 0.0, vertex_rounding); // onto the face
  EXPECT_NEAR(um(0, 0), 0.2, 1e-12);           // -e times the -1 m/s that carried it in
}

// A force probe on an STL block (solid inside) above a pool: its first wall layer is the block's
// boundary shell of lattice points, each face's row counted with the face's normal and l0^2 (an
// edge's point for both faces). Under a uniform pressure the closed surface's vector areas
// cancel; under p = rho g (H - z) the force is the buoyancy of the layer, rho g A (h - l0) up
// (the layer lies half a spacing inside the top and bottom faces), none sideways. A missed or
// doubled row, a flipped normal or a wrong area shows as l0 / 4 cm or more.
TEST(Stl, TheForceOnAnObstacleIsTheIntegralOfItsPressure) {
  const double l0 = 0.01, a = 0.04, b = 0.06, h = 0.03, z0 = 0.05;
  const fs::path f = writeStl("force_block.stl",
                              boxTriangles({0.03, 0.02, z0}, {0.03 + a, 0.02 + b, z0 + h}), true);
  const Deck deck = parseDeck(deck3d(R"(
[effects]
gravity = [0.0, 0.0, -9.81]
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.1, 0.1, 0.03]
[[geometry.tank]]
min = [0.0, 0.0, 0.0]
max = [0.1, 0.1, 0.1]
[[geometry.wall]]
file = ")" + f.string() + R"("
solid = "inside"
[[probes.force]]
name = "block"
wall = 0
[[probes.force]]
name = "top_half"
wall = 0
min = [0.0, 0.0, 0.065]
max = [0.1, 0.1, 0.1]
)"),
                              "force.toml");
  Simulation<3> sim(deck, buildParticles(deck));
  auto setPressure = [&](const std::function<double(double)>& of_z) {
    Particles<3>& p = sim.particles();
    auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.position);
    auto pr = Kokkos::create_mirror_view(p.pressure);
    for (int i = 0; i < p.count; ++i)
      pr(i) = of_z(x(i, 2));
    Kokkos::deep_copy(p.pressure, pr);
  };
  auto probes = makeProbes<3>(deck);
  ASSERT_EQ(probes.size(), 3u); // the energies, then the two
  EXPECT_EQ(probes[1]->columns(),
            (std::vector<std::string>{"force_x", "force_y", "force_z", "wall_particles"}));
  const long na = std::lround(a / l0), nb = std::lround(b / l0), nh = std::lround(h / l0);
  const double shell = double(na * nb * nh - (na - 2) * (nb - 2) * (nh - 2));
  setPressure([](double) { return 1234.5; });
  auto uniform = probes[1]->row(sim);
  EXPECT_EQ(uniform[3], shell);
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(uniform[d], 0.0, 1e-9 * 1234.5 * a * b) << "axis " << d;
  const double rho_g = 1000.0 * 9.81, H = 0.1;
  setPressure([&](double z) { return rho_g * (H - z); });
  const auto block = probes[1]->row(sim), top = probes[2]->row(sim);
  EXPECT_NEAR(block[0], 0.0, 1e-9 * rho_g * H * a * b);
  EXPECT_NEAR(block[1], 0.0, 1e-9 * rho_g * H * a * b);
  EXPECT_NEAR(block[2], rho_g * a * b * (h - l0), 1e-9 * rho_g * H * a * b);
  // The upper half of the shell: the top face's layer (na nb points) and the sides' upper row.
  EXPECT_EQ(top[3], double(na * nb + 2 * (na + nb - 2)));
  EXPECT_NEAR(top[2], -rho_g * (H - (z0 + h - 0.5 * l0)) * a * b, 1e-9 * rho_g * H * a * b);
  std::printf("force on a block: %.0f wall particles, uniform pressure (%.2e, %.2e, %.2e) N, "
              "hydrostatic %.4f N up (rho g A (h - l0) = %.4f N)\n",
              uniform[3], uniform[0], uniform[1], uniform[2], block[2], rho_g * a * b * (h - l0));
}

} // namespace
