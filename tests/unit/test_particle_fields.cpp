// The table of per-particle fields (Particles::forEachField): every field it lists is allocated,
// permuted, grown and counted, so a field added to the table needs nothing else.
#include "mpsk/core/memory_meter.hpp"
#include "mpsk/core/particles.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace mpsk;

// Field k, particle i, component d holds 1000 k + 10 i + d (exact in every value type).
double tag(int k, int i, int d) {
  return 1000.0 * k + 10.0 * i + d;
}

template <int Dim> void fill(Particles<Dim>& p) {
  int k = 0;
  p.forEachField([&](const char*, const auto& v, unsigned) {
    auto h = Kokkos::create_mirror_view(v);
    for (int i = 0; i < int(v.extent(0)); ++i)
      for (int d = 0; d < Particles<Dim>::template components<std::decay_t<decltype(v)>>(); ++d) {
        if constexpr (std::decay_t<decltype(v)>::rank == 1)
          h(i) = typename std::decay_t<decltype(v)>::non_const_value_type(tag(k, i, d));
        else
          h(i, d) = tag(k, i, d);
      }
    Kokkos::deep_copy(v, h);
    ++k;
  });
}

// Calls check(field index, name, host copy of the first n entries as doubles, width).
template <int Dim, class F> void readBack(const Particles<Dim>& p, int n, F&& check) {
  int k = 0;
  p.forEachField([&](const char* name, const auto& v, unsigned) {
    const int width = Particles<Dim>::template components<std::decay_t<decltype(v)>>();
    check(k++, std::string(name), hostCopy(v, n), width);
  });
}

template <int Dim> Particles<Dim> tagged(int n) {
  Particles<Dim> p(n);
  p.id = Indices("mpsk::Particles::id", n); // the OnDemand field, as a decomposition has it
  fill(p);
  return p;
}

template <int Dim> void permuteMovesEveryField() {
  const int n = 7;
  Particles<Dim> p = tagged<Dim>(n);
  std::vector<int> order = {3, 0, 6, 1, 5, 2, 4};
  Indices perm("perm", n);
  deviceCopy(std::vector<double>(order.begin(), order.end()), perm);
  p.permute(perm);
  int fields = 0;
  readBack(p, n, [&](int k, const std::string& name, const std::vector<double>& h, int width) {
    ++fields;
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < width; ++d)
        EXPECT_EQ(h[i * width + d], tag(k, order[i], d)) << name << " entry " << i;
  });
  EXPECT_EQ(fields, 7);
}

template <int Dim> void reserveKeepsEveryField() {
  const int n = 5;
  Particles<Dim> p = tagged<Dim>(n);
  p.reserve(4 * n);
  EXPECT_EQ(p.capacity(), 4 * n);
  readBack(p, n, [&](int k, const std::string& name, const std::vector<double>& h, int width) {
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < width; ++d)
        EXPECT_EQ(h[i * width + d], tag(k, i, d)) << name << " entry " << i;
  });
  p.forEachField([&](const char* name, const auto& v, unsigned) {
    EXPECT_EQ(int(v.extent(0)), 4 * n) << name;
  });
}

TEST(ParticleFields, PermuteMovesEveryFieldOfTheTable) {
  permuteMovesEveryField<2>();
  permuteMovesEveryField<3>();
}

TEST(ParticleFields, ReserveGrowsEveryFieldAndKeepsItsEntries) {
  reserveKeepsEveryField<2>();
  reserveKeepsEveryField<3>();
}

// The memory estimate's share of the particle arrays is what constructing them allocates, and
// the on-demand seed index is not allocated until a decomposition asks for it.
template <int Dim> void bytesAreWhatIsAllocated() {
  const int n = 1000;
  const DeviceMemoryMeter meter;
  {
    const Particles<Dim> p(n);
    EXPECT_EQ(meter.currentBytes(), n * Particles<Dim>::bytesPerParticle(false));
    EXPECT_EQ(p.id.data(), nullptr);
  }
  // 2 Dim doubles, two doubles, two ints; with the seed index one int more.
  EXPECT_EQ(Particles<Dim>::bytesPerParticle(false), 16.0 * Dim + 24.0);
  EXPECT_EQ(Particles<Dim>::bytesPerParticle(true), 16.0 * Dim + 28.0);
}

TEST(ParticleFields, BytesPerParticleIsWhatTheArraysAllocate) {
  bytesAreWhatIsAllocated<2>();
  bytesAreWhatIsAllocated<3>();
}

TEST(ParticleFields, EveryFieldHasOneNameAndTheContractIsFramed) {
  std::set<std::string> names, framed;
  int travelling = 0;
  Particles<3>().forEachField([&](const char* name, const auto& v, unsigned roles) {
    EXPECT_TRUE(names.insert(name).second) << name << " listed twice";
    if (roles & Framed)
      framed.insert(name);
    if (roles & Travels)
      travelling += Particles<3>::components<std::decay_t<decltype(v)>>();
  });
  // The output contract's datasets (README), nothing more.
  EXPECT_EQ(framed,
            (std::set<std::string>{"position", "velocity", "pressure", "number_density", "type"}));
  EXPECT_EQ(Particles<3>::travellingComponents(), travelling);
}

} // namespace
