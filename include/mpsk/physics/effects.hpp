#pragma once
// Optional physics, each created from the deck or absent: an absent effect allocates nothing
// and launches nothing. Host-side virtual dispatch only; kernels stay monomorphic.
#include "mpsk/boundary/wall_guard.hpp"
#include "mpsk/config/deck.hpp"
#include "mpsk/config/time_step_limits.hpp"
#include "mpsk/core/lattice.hpp"
#include "mpsk/core/neighbours.hpp"
#include "mpsk/core/particles.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace mpsk {

class GhostExchange;

// Adds an acceleration to fluid particles in the explicit part of the step.
template <int Dim> class ForceEffect {
public:
  virtual ~ForceEffect() = default;
  virtual const char* name() const = 0;
  virtual void addAcceleration(const Particles<Dim>& p, const NeighbourList& nl,
                               Vectors<Dim> acc) = 0;
  // The largest stable time step this effect allows (infinity when it sets none).
  virtual double timeStepLimit() const;
  // Whether it stores a surface energy (surface tension), and that energy, for the probes.
  virtual bool storesSurfaceEnergy() const { return false; }
  virtual double storedSurfaceEnergy(const Particles<Dim>&, const NeighbourList&) const {
    return 0.0;
  }
  // On a decomposed run: an effect whose neighbour sums chain refreshes its ghosts between them.
  void setGhostExchange(const GhostExchange* halo) { _halo = halo; }

protected:
  const GhostExchange* _halo = nullptr;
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
  // No-slip by mirrored wall velocities: the tanks give each particle's distance to the face.
  Viscosity(const LatticeConstants& lap, double l0, double nu, double diffusion_number,
            const std::vector<TankShape>& tanks, const std::array<bool, 3>& periodic);
  const char* name() const override { return "viscosity"; }
  void addAcceleration(const Particles<Dim>& p, const NeighbourList& nl, Vectors<Dim> acc) override;
  double timeStepLimit() const override { return viscousTimeStep(_diffusion_number, _l0, _nu); }

private:
  LatticeConstants _lap;
  double _l0, _nu, _diffusion_number;
  std::optional<WallGuard<Dim>> _faces; // only with mirrored walls
  Scalars _face_distance;
};

// Either surface-tension model: a force with a surface energy for the probes.
template <int Dim> class SurfaceTensionModel : public ForceEffect<Dim> {
public:
  const char* name() const override { return "surface_tension"; }
  virtual double surfaceEnergy(const Particles<Dim>& p, const NeighbourList& nl) const = 0;
  bool storesSurfaceEnergy() const override { return true; }
  double storedSurfaceEnergy(const Particles<Dim>& p, const NeighbourList& nl) const override {
    return surfaceEnergy(p, nl);
  }
};

// Kondo, Koshizuka, Takimoto 2007 (JSCES): surface tension from an inter-particle potential,
// F_i = sum_j -C (r - l0)(r - re) e_ij over fluid neighbours (C_wall = (1 + cos theta)/2 C for
// wall neighbours), acceleration F_i / (rho l0^d).
template <int Dim> class SurfaceTension final : public SurfaceTensionModel<Dim> {
public:
  SurfaceTension(const SurfaceTensionSettings& s, double l0, double density);
  void addAcceleration(const Particles<Dim>& p, const NeighbourList& nl, Vectors<Dim> acc) override;
  double timeStepLimit() const override; // the capillary limit
  // Energy of the missing pairs: (C/2) sum_i (bulk sum - sum_j p(r_ij)) over fluid particles.
  double surfaceEnergy(const Particles<Dim>& p, const NeighbourList& nl) const override;
  double coefficient() const { return _c; }

private:
  SurfacePotential _pot;
  double _sigma, _density, _c, _c_wall, _bulk;
};

// Drag of still air on free-surface particles, on the face they turn to the flow:
// F_i = -1/2 rho_air C_D(Re) |u| u l0^(d-1) max(0, n_i . u/|u|), n_i the outward normal from the
// number-density gradient, C_D = 24/Re (1 + Re^(2/3)/6) with Re = rho_air |u| L / mu_air.
template <int Dim> class AirDrag final : public ForceEffect<Dim> {
public:
  AirDrag(const AirDragSettings& s, const LatticeConstants& nd, double l0, double density)
      : _s(s), _nd(nd), _l0(l0), _density(density) {}
  const char* name() const override { return "air_drag"; }
  void addAcceleration(const Particles<Dim>& p, const NeighbourList& nl, Vectors<Dim> acc) override;

private:
  AirDragSettings _s;
  LatticeConstants _nd;
  double _l0, _density;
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

} // namespace mpsk
