#pragma once
// An assembled PPE for solver tests: a settled 2D tank, and the matrix copied to the host.
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/parallel/ghost_exchange.hpp"
#include "mpsk/scene/geometry.hpp"
#include "mpsk/stepping/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

namespace mpsk::test {

struct HostCrs {
  std::vector<int> rows, cols;
  std::vector<double> vals;
  explicit HostCrs(const CrsMatrix& a) {
    auto r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.graph.row_map);
    auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.graph.entries);
    auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.values);
    rows.assign(r.data(), r.data() + a.numRows() + 1);
    cols.assign(c.data(), c.data() + a.nnz());
    vals.assign(v.data(), v.data() + a.nnz());
  }
  int n() const { return static_cast<int>(rows.size()) - 1; }
  double trueRelativeResidual(const std::vector<double>& b, const std::vector<double>& x) const {
    double rr = 0.0, bb = 0.0;
    for (int i = 0; i < n(); ++i) {
      double ax = 0.0;
      for (int k = rows[i]; k < rows[i + 1]; ++k)
        ax += vals[k] * x[cols[k]];
      rr += (b[i] - ax) * (b[i] - ax);
      bb += b[i] * b[i];
    }
    return std::sqrt(rr / bb);
  }
  // 2^-24 || |A| |x| || / ||b||: how far the relative residual of A rounded to single precision
  // may lie from A's (each entry rounded within 2^-24 of itself).
  double singleRounding(const std::vector<double>& b, const std::vector<double>& x) const {
    double mm = 0.0, bb = 0.0;
    for (int i = 0; i < n(); ++i) {
      double magnitude = 0.0;
      for (int k = rows[i]; k < rows[i + 1]; ++k)
        magnitude += std::abs(vals[k] * x[cols[k]]);
      mm += magnitude * magnitude;
      bb += b[i] * b[i];
    }
    return std::ldexp(std::sqrt(mm / bb), -24) * 1.0000001;
  }
  // CG's contract against A: the true relative residual within 10x the tolerance of the matrix it
  // solved, which is A rounded to single precision when the multigrid holds single values (a
  // GPU's default: CG's products read them), so against A within that plus singleRounding.
  double contractBound(const std::vector<double>& b, const std::vector<double>& x, double tolerance,
                       const PreconditionerSettings& s) const {
    const bool single = s.kind == "amg" && s.single_values;
    return 10.0 * tolerance + (single ? singleRounding(b, x) : 0.0);
  }
  void expectSymmetricPositiveDiagonal() const {
    std::map<std::pair<int, int>, double> entries;
    for (int i = 0; i < n(); ++i)
      for (int k = rows[i]; k < rows[i + 1]; ++k)
        entries[{i, cols[k]}] = vals[k];
    for (const auto& [ij, v] : entries) {
      if (ij.first == ij.second) {
        EXPECT_GT(v, 0.0);
        continue;
      }
      auto it = entries.find({ij.second, ij.first});
      ASSERT_NE(it, entries.end());
      EXPECT_NEAR(it->second, v, 1e-12 * std::abs(v));
    }
  }
};

// A rank that owns the first `owned` rows of a matrix and has no neighbours to ask.
class LoneRank final : public GhostExchange {
public:
  explicit LoneRank(int owned) : _owned(owned) {}
  int owned() const override { return _owned; }
  void refresh(const Indices&) const override {}
  void refresh(const Scalars&) const override {}
  void refresh(const Vectors<2>&) const override {}
  void refresh(const Vectors<3>&) const override {}
  void refreshHost(double*) const override {}
  long sum(long v) const override { return v; }
  double sum(double v) const override { return v; }
  double min(double v) const override { return v; }

private:
  int _owned;
};

inline std::vector<double> toHost(const Scalars& v, int n) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  return std::vector<double>(h.data(), h.data() + n);
}

inline const char* tank_deck = R"(
[simulation]
dim = 2
l0 = 0.01
dt = 1e-3
end_time = 0.01
[effects]
gravity = [0.0, -9.81]
[pressure]
tolerance = 1e-9
clip_negative = false
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0]
max = [0.3, 0.2]
[[geometry.tank]]
min = [0.0, 0.0]
max = [0.3, 0.3]
)";

// Advances the tank a few steps (so that the source term is not trivially uniform), then
// assembles the next step's PPE.
template <int Dim> StepReport assembleTankPpe(Simulation<Dim>& sim, const Deck& deck) {
  for (int s = 0; s < 5; ++s)
    sim.step();
  sim.buildNeighbours();
  sim.explicitStep(deck.dt);
  StepReport r;
  sim.assemblePressure(deck.dt, r);
  return r;
}

} // namespace mpsk::test
