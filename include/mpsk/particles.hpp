#pragma once
// Particle state as a structure of arrays in device Views.
#include "mpsk/types.hpp"

#include <string>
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

template <int Dim> struct Particles {
  int count = 0;
  Vectors<Dim> position;
  Vectors<Dim> velocity;
  Scalars pressure;
  Scalars number_density; // of the latest evaluation (n* within a step)
  Indices type;
  // 1 where the particle is on the free surface (Dirichlet P = 0), else 0.
  Indices free_surface;
  // Lengths of the periodic axes, for the nearest-image separations of every pair kernel.
  Periodic<Dim> periodic;

  Particles() = default;
  explicit Particles(int n);
  static Particles fromSeed(const ParticleSeed& seed);

  // Reorders every per-particle array so that new index k holds old index perm(k).
  void permute(const Indices& perm);
  int countOfType(ParticleType t) const;
};

} // namespace mpsk
