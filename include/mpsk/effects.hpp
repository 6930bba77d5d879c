#pragma once
// Optional physics, each created from the deck or absent: an absent effect allocates nothing
// and launches nothing. Host-side virtual dispatch only; kernels stay monomorphic.
#include "mpsk/deck.hpp"
#include "mpsk/lattice.hpp"
#include "mpsk/neighbours.hpp"
#include "mpsk/particles.hpp"

#include <memory>
#include <vector>

namespace mpsk {

// Adds an acceleration to fluid particles in the explicit part of the step.
template <int Dim> class ForceEffect {
public:
  virtual ~ForceEffect() = default;
  virtual const char* name() const = 0;
  virtual void addAcceleration(const Particles<Dim>& p, const NeighbourList& nl,
                               Vectors<Dim> acc) = 0;
  // The largest stable time step this effect allows (infinity when it sets none).
  virtual double timeStepLimit() const;
};

template <int Dim> class Gravity final : public ForceEffect<Dim> {
public:
  explicit Gravity(const Vec3& g) : _g(g) {}
  const char* name() const override { return "gravity"; }
  void addAcceleration(const Particles<Dim>& p, const NeighbourList& nl, Vectors<Dim> acc) override;

private:
  Vec3 _g;
};

template <int Dim> class Viscosity final : public ForceEffect<Dim> {
public:
  Viscosity(const LatticeConstants& lap, double l0, double nu, double diffusion_number)
      : _lap(lap), _l0(l0), _nu(nu), _diffusion_number(diffusion_number) {}
  const char* name() const override { return "viscosity"; }
  void addAcceleration(const Particles<Dim>& p, const NeighbourList& nl, Vectors<Dim> acc) override;
  double timeStepLimit() const override { return _diffusion_number * _l0 * _l0 / _nu; }

private:
  LatticeConstants _lap;
  double _l0, _nu, _diffusion_number;
};

// Inelastic impulse between approaching pairs closer than distance*l0 (textbook MPS).
template <int Dim> class Collision {
public:
  Collision(const CollisionSettings& s, double l0) : _s(s), _l0(l0) {}
  // Adjusts velocities of fluid particles and moves them by dt times the change.
  void apply(Particles<Dim>& p, const NeighbourList& nl, double dt);

private:
  CollisionSettings _s;
  double _l0;
  Vectors<Dim> _new_velocity;
};

template <int Dim>
std::vector<std::unique_ptr<ForceEffect<Dim>>> makeForceEffects(const Deck& deck,
                                                                const LatticeConstants& lap);

} // namespace mpsk
