// Cell-binned CRS neighbour lists equal an O(N^2) search on random particles, 2D and 3D, also
// through periodic faces (nearest images).
#include "mpsk/core/errors.hpp"
#include "mpsk/core/neighbours.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace mpsk;

// The search's lists hold exactly the pairs an O(N^2) search finds; returns the most neighbours
// a particle has.
template <int Dim>
int expectBruteForceLists(const NeighbourSearch<Dim>& search, const Vectors<Dim>& x, int n,
                          double cutoff, Periodic<Dim> per = {}) {
  auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
  const auto& nl = search.list();
  auto off = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nl.offsets);
  auto idx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nl.indices);
  long pairs = 0;
  int most = 0;
  for (int i = 0; i < n; ++i) {
    std::vector<int> expected;
    for (int j = 0; j < n; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        double dx = hx(j, d) - hx(i, d);
        if (per.length[d] > 0.0) // nearest image, written out independently of the library
          dx = dx > 0.5 * per.length[d]    ? dx - per.length[d]
               : dx < -0.5 * per.length[d] ? dx + per.length[d]
                                           : dx;
        r2 += dx * dx;
      }
      if (j != i && r2 < cutoff * cutoff)
        expected.push_back(j);
    }
    std::vector<int> got(idx.data() + off(i), idx.data() + off(i + 1));
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected) << "particle " << i;
    if (got != expected)
      break;
    pairs += expected.size();
    most = std::max(most, int(expected.size()));
  }
  EXPECT_EQ(nl.pairs, pairs);
  EXPECT_GT(pairs, 5L * n); // the test must exercise real neighbourhoods
  return most;
}

template <int Dim> void matchesBruteForce(int n, double cutoff, Periodic<Dim> per = {}) {
  std::mt19937 rng(1234 + Dim);
  std::uniform_real_distribution<double> uni(-0.3, 0.7);
  Vectors<Dim> x("x", n);
  auto hx = Kokkos::create_mirror_view(x);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d)
      hx(i, d) = uni(rng);
  Kokkos::deep_copy(x, hx);
  Box<Dim> box;
  for (int d = 0; d < Dim; ++d) {
    box.lo[d] = -0.3;
    box.hi[d] = per.length[d] > 0.0 ? 0.7 : 0.7 + 1e-9;
  }
  NeighbourSearch<Dim> search(box, cutoff, per);
  ASSERT_EQ(search.build(x, n), -1); // the first build counts, then fills
  expectBruteForceLists(search, x, n, cutoff, per);
  ASSERT_EQ(search.build(x, n), -1); // later builds gather in one pass
  expectBruteForceLists(search, x, n, cutoff, per);
}

TEST(Neighbours, MatchBruteForce2D) {
  matchesBruteForce<2>(3000, 0.05);
}
TEST(Neighbours, MatchBruteForce3D) {
  matchesBruteForce<3>(3000, 0.12);
}

TEST(Neighbours, PeriodicAxisMatchesNearestImage2D) {
  Periodic<2> per;
  per.length[0] = 1.0;
  matchesBruteForce<2>(3000, 0.05, per);
}
TEST(Neighbours, PeriodicAxesMatchNearestImage3D) {
  // 1/0.12 is not a whole number of cells: the periodic cells must grow to stay >= the cutoff.
  Periodic<3> per;
  per.length[0] = per.length[2] = 1.0;
  matchesBruteForce<3>(3000, 0.12, per);
}
TEST(Neighbours, PeriodicAxisNeedsThreeCells) {
  Box<2> box;
  box.lo[0] = box.lo[1] = 0.0;
  box.hi[0] = box.hi[1] = 1.0;
  Periodic<2> per;
  per.length[1] = 1.0;
  EXPECT_THROW(NeighbourSearch<2>(box, 0.4, per), std::invalid_argument);
}

TEST(Neighbours, ReportsParticleOutsideDomain) {
  Vectors<2> x("x", 3);
  auto hx = Kokkos::create_mirror_view(x);
  const double pts[3][2] = {{0.1, 0.1}, {0.5, 0.5}, {1.5, 0.2}};
  for (int i = 0; i < 3; ++i)
    for (int d = 0; d < 2; ++d)
      hx(i, d) = pts[i][d];
  Kokkos::deep_copy(x, hx);
  Box<2> box;
  box.lo[0] = box.lo[1] = 0.0;
  box.hi[0] = box.hi[1] = 1.0;
  NeighbourSearch<2> search(box, 0.1);
  EXPECT_EQ(search.build(x, 3), 2);
}

Box<3> unitCube() {
  Box<3> box;
  for (int d = 0; d < 3; ++d) {
    box.lo[d] = 0.0;
    box.hi[d] = 1.0;
  }
  return box;
}

// n random particles in the unit cube, x restricted to [x_lo, x_hi).
Vectors<3> randomParticles(int n, unsigned seed, double x_lo = 0.0, double x_hi = 1.0) {
  Vectors<3> x("x", n);
  auto hx = Kokkos::create_mirror_view(x);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> along(x_lo, x_hi), uni(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    hx(i, 0) = along(rng);
    hx(i, 1) = uni(rng);
    hx(i, 2) = uni(rng);
  }
  Kokkos::deep_copy(x, hx);
  return x;
}

TEST(Neighbours, ListsAreDeterministic) {
  // Same input twice gives the same order (atomics in binning are sorted away).
  const int n = 2000;
  const Vectors<3> x = randomParticles(n, 7);
  const Box<3> box = unitCube();
  NeighbourSearch<3> a(box, 0.15), b(box, 0.15);
  a.build(x, n);
  b.build(x, n);
  auto ia = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.list().indices);
  auto ib = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b.list().indices);
  ASSERT_EQ(a.list().pairs, b.list().pairs);
  for (int k = 0; k < a.list().pairs; ++k)
    ASSERT_EQ(ia(k), ib(k));
}

// The one-pass search gathers a few rows at a time into scratch of that many rows: 3,000
// particles in passes of 257 rows (12 passes, the last one short) give the brute-force lists in
// the order one whole pass gives them, holding at most 257 rows of 1.25 the most neighbours + 4
// slots (and an eighth more). Packed closer, they overflow the capacity in a pass and the build
// counts every row again; the next build gathers with the larger capacity.
TEST(Neighbours, PassesOfFewRowsGiveTheWholePassLists) {
  const int n = 3000, rows = 257;
  const double cutoff = 0.15;
  const Box<3> box = unitCube();
  Vectors<3> x = randomParticles(n, 11);
  NeighbourSearch<3> passes(box, cutoff), whole(box, cutoff);
  passes.setRowsPerPass(rows);
  ASSERT_EQ(passes.rowsPerPass(), rows);
  for (int build = 0; build < 2; ++build) {
    ASSERT_EQ(passes.build(x, n), -1);
    ASSERT_EQ(whole.build(x, n), -1);
  }
  const int most = expectBruteForceLists(passes, x, n, cutoff);
  EXPECT_LE(passes.scratchSlots(), long(rows) * (most + most / 4 + 4) * 9 / 8);
  EXPECT_GT(whole.scratchSlots(), long(n) * most); // a whole pass holds every row
  auto ip = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), passes.list().indices);
  auto iw = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), whole.list().indices);
  ASSERT_EQ(passes.list().pairs, whole.list().pairs);
  for (int k = 0; k < whole.list().pairs; ++k)
    ASSERT_EQ(ip(k), iw(k)) << "entry " << k;

  // Packed into 0.6 of the cube: 4.6x the neighbours, more than the capacity allows.
  auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d)
      hx(i, d) *= 0.6;
  Kokkos::deep_copy(x, hx);
  ASSERT_EQ(passes.build(x, n), -1);
  const int packed = expectBruteForceLists(passes, x, n, cutoff);
  EXPECT_GT(packed, most + most / 4 + 4); // the overflow really happened
  ASSERT_EQ(passes.build(x, n), -1);
  expectBruteForceLists(passes, x, n, cutoff);
  EXPECT_LE(passes.scratchSlots(), long(rows) * (packed + packed / 4 + 4) * 9 / 8);
}

// 32-bit offsets index the lists and the pressure matrix (the pairs and a diagonal a row): a
// scene beyond them (about 1.8e7 particles in 3D at 3.1 l0) is refused with its counts.
TEST(Neighbours, PairsBeyondThirtyTwoBitOffsetsAreRefused) {
  const long most = std::numeric_limits<int>::max();
  EXPECT_EQ(detail::checkedPairs(most - 10, 10), int(most - 10));
  try {
    detail::checkedPairs(most - 9, 10);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("10 particles have at least 2147483638 neighbour pairs"),
              std::string::npos)
        << e.what();
  }
}

// A rank's search bins only its slab and halo (binOnly): particles in 0.4 <= x < 0.6 of a unit
// cube give the same lists, in the same order, as the whole domain's grid gives them, from a
// fifth of the cells. A periodic axis narrowed clear of its faces (an inner slab of a ring) gives
// the periodic grid's lists there without wrapping; one that reaches a face is refused, and the
// whole axis restores the wrap.
TEST(Neighbours, NarrowedGridGivesTheWholeGridsLists) {
  const int n = 3000;
  const Vectors<3> x = randomParticles(n, 11, 0.4, 0.6);
  const Box<3> box = unitCube();
  NeighbourSearch<3> whole(box, 0.1), narrow(box, 0.1);
  narrow.binOnly(0, 0.4, 0.6);
  const int k = whole.cellsPerCutoff(); // half-cutoff cells on a GPU
  EXPECT_EQ(whole.cells(), 1000 * k * k * k);
  EXPECT_EQ(narrow.cells(), 200 * k * k * k);
  ASSERT_EQ(whole.build(x, n), -1);
  ASSERT_EQ(narrow.build(x, n), -1);
  ASSERT_EQ(narrow.list().pairs, whole.list().pairs);
  EXPECT_GT(whole.list().pairs, 5 * n);
  auto iw = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), whole.list().indices);
  auto in = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), narrow.list().indices);
  for (int k = 0; k < whole.list().pairs; ++k)
    ASSERT_EQ(in(k), iw(k)) << "pair " << k;
  Periodic<3> per;
  per.length[0] = 1.0;
  NeighbourSearch<3> periodic(box, 0.1, per), ring(box, 0.1, per);
  ring.binOnly(0, 0.3, 0.7);
  EXPECT_EQ(ring.cells(), 400);
  ASSERT_EQ(periodic.build(x, n), -1);
  ASSERT_EQ(ring.build(x, n), -1);
  ASSERT_EQ(ring.list().pairs, periodic.list().pairs);
  auto ip = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), periodic.list().indices);
  auto ir = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), ring.list().indices);
  for (int k = 0; k < periodic.list().pairs; ++k)
    ASSERT_EQ(ir(k), ip(k)) << "pair " << k;
  EXPECT_THROW(ring.binOnly(0, -0.1, 0.3), std::invalid_argument);
  // Particles across the periodic face are neighbours again once the whole axis is binned.
  const Vectors<3> seam = randomParticles(n, 13, 0.0, 1.0);
  ring.binOnly(0, -1e300, 1e300);
  EXPECT_EQ(ring.cells(), 1000);
  ASSERT_EQ(ring.build(seam, n), -1);
  ASSERT_EQ(periodic.build(seam, n), -1);
  EXPECT_EQ(ring.list().pairs, periodic.list().pairs);
}

} // namespace
