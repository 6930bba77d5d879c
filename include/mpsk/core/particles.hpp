#pragma once
// Particle state as a structure of arrays in device Views.
#include "mpsk/core/types.hpp"

#include <string>
#include <type_traits>
#include <vector>

namespace mpsk {

// Host-side description of the initial particles, produced by geometry.
struct ParticleSeed {
  int dim = 0;
  std::vector<double> position; // N*dim, row-major
  std::vector<double> velocity; // N*dim
  std::vector<int> type;
  std::size_t count() const { return type.size(); }
};

// Particle counts by type, of a seed or of what a rank holds.
struct SceneCounts {
  long fluid = 0, wall = 0, dummy = 0;
  long total() const { return fluid + wall + dummy; }
};
SceneCounts countParticles(const ParticleSeed& seed);

// A copy of a per-particle array with entry k taken from perm(k) (same label).
// Host copies of the first n entries as doubles (checkpoints), and back.
std::vector<double> hostCopy(const Scalars& v, int n);
std::vector<double> hostCopy(const Indices& v, int n);
template <int Dim> std::vector<double> hostCopy(const Vectors<Dim>& v, int n);
void deviceCopy(const std::vector<double>& h, const Scalars& v);
void deviceCopy(const std::vector<double>& h, const Indices& v);
template <int Dim> void deviceCopy(const std::vector<double>& h, const Vectors<Dim>& v);

Scalars permuted(const Scalars& src, const Indices& perm);
Indices permuted(const Indices& src, const Indices& perm);
template <int Dim> Vectors<Dim> permuted(const Vectors<Dim>& src, const Indices& perm);

// Reallocates v to n entries when it holds fewer, keeping its first `keep` and zeroing the rest
// (unallocated views stay so: an effect that is off owns nothing). Zero, not whatever the heap
// held: a field its writer leaves alone (a new particle's pressure, CG's first guess) is defined.
template <class V> void growKeeping(V& v, int n, int keep) {
  if (!v.data() || static_cast<int>(v.extent(0)) >= n)
    return;
  V bigger(Kokkos::view_alloc(Kokkos::WithoutInitializing, v.label()), n);
  const auto live = Kokkos::make_pair(0, keep), fresh = Kokkos::make_pair(keep, n);
  if constexpr (V::rank == 1) {
    Kokkos::deep_copy(Kokkos::subview(bigger, live), Kokkos::subview(v, live));
    Kokkos::deep_copy(Kokkos::subview(bigger, fresh), 0);
  } else {
    Kokkos::deep_copy(Kokkos::subview(bigger, live, Kokkos::ALL),
                      Kokkos::subview(v, live, Kokkos::ALL));
    Kokkos::deep_copy(Kokkos::subview(bigger, fresh, Kokkos::ALL), 0);
  }
  v = bigger;
}

// What a run does with a per-particle field besides computing with it (flags of the field table).
enum FieldRole : unsigned {
  Checkpointed = 1u, // saved and restored by checkpoints, under its name
  Framed = 2u,       // a dataset of every output frame (the output contract)
  Travels = 4u,      // sent with its particle to another rank: migration and ghosts
  OnDemand = 8u,     // allocated only where needed (the seed index: a decomposition)
};

template <int Dim> struct Particles {
  int count = 0; // live entries: the owned particles, then the ghosts of other ranks
  int owned = 0; // equals count on one rank; reductions sum and compare owned particles only
  Vectors<Dim> position;
  Vectors<Dim> velocity;
  Scalars pressure;
  Scalars number_density; // of the latest evaluation (n* within a step)
  Indices type;
  // 1 where the particle is on the free surface (Dirichlet P = 0), else 0.
  Indices free_surface;
  // Index in the initial seed, carried across ranks (allocated only by a domain decomposition).
  Indices id;
  // Lengths of the periodic axes, for the nearest-image separations of every pair kernel.
  Periodic<Dim> periodic;

  // The table of per-particle fields, the one place a field is listed: f(name, view, roles) for
  // each, in the order of checkpoints, frames and halo records. Allocation, permute, reserve,
  // halo records, checkpoints, frames and the memory estimate go through it.
  template <class F> KOKKOS_INLINE_FUNCTION void forEachField(F&& f) const {
    visitFields(*this, f);
  }
  template <class F> void forEachField(F&& f) { visitFields(*this, f); }
  // Values per particle of a field (a View of the table).
  template <class V> KOKKOS_INLINE_FUNCTION static constexpr int components() {
    return V::rank == 1 ? 1 : Dim;
  }
  // f(column, value) for each value of particle i that travels, columns counted in the table's
  // order (a halo record's layout); value refers into the field's View.
  template <class F> KOKKOS_INLINE_FUNCTION void forEachTravellingValue(int i, F&& f) const {
    int column = 0;
    forEachField([&](const char*, const auto& v, unsigned roles) {
      using V = std::decay_t<decltype(v)>;
      if (!(roles & Travels))
        return;
      if constexpr (V::rank == 1)
        f(column, v(i));
      else
        for (int d = 0; d < Dim; ++d)
          f(column + d, v(i, d));
      column += components<V>();
    });
  }
  // Bytes per particle of the fields allocated (with the OnDemand ones: a decomposed run's).
  static double bytesPerParticle(bool on_demand);
  // Values per particle of a halo record: the fields that travel.
  static int travellingComponents();

  Particles() = default;
  explicit Particles(int n);
  static Particles fromSeed(const ParticleSeed& seed);

  // Reorders every per-particle array so that new index k holds old index perm(k).
  void permute(const Indices& perm);
  // Grows every per-particle array to hold n entries, keeping the first `count`.
  void reserve(int n);
  int capacity() const { return static_cast<int>(type.extent(0)); }
  int countOfType(ParticleType t) const;

private:
#if defined(__CUDACC__)
#pragma nv_exec_check_disable
#endif
  template <class Self, class F> KOKKOS_INLINE_FUNCTION static void visitFields(Self& p, F& f) {
    f("position", p.position, Checkpointed | Framed | Travels);
    f("velocity", p.velocity, Checkpointed | Framed | Travels);
    f("pressure", p.pressure, Checkpointed | Framed | Travels);
    f("number_density", p.number_density, Checkpointed | Framed | Travels);
    f("type", p.type, Checkpointed | Framed | Travels);
    f("free_surface", p.free_surface, Checkpointed | Travels);
    f("id", p.id, Travels | OnDemand);
  }
};

} // namespace mpsk
