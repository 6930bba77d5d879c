#pragma once
// Boundary conditions on the particles: what happens at the scene's edges, at fixed points of the
// step. makeBoundaries (src/boundary/boundaries.cpp) makes those the deck asks for, one line each;
// a scene without one holds and launches nothing.
//   periodic_axes  particles that crossed a periodic face re-enter through the opposite one
//   outflow        fluid particles that left the domain are removed (leave_domain = "remove")
//   tank_walls     fluid found inside a tank wall is moved back out (WallGuard)
// Two more conditions act on operators rather than on particles: the PPE's Dirichlet rows of
// dummy and free-surface particles (pressure/ppe) and the viscosity's mirrored no-slip walls
// (physics/effects, from WallGuard::faceDistance).
#include "mpsk/config/deck.hpp"
#include "mpsk/core/particles.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mpsk {

// Particles a boundary takes out: a stable partition of [0, count) with the kept ones first. The
// step applies it to every per-particle array (the particle fields, the pressure source's
// history) and shortens them, so a boundary never needs to know them.
struct ParticleRemoval {
  Indices order; // unset: none removed
  int kept = 0;
};

template <int Dim> class Boundary {
public:
  // The points of the step a boundary acts at (the step calls only those a boundary names).
  enum Hook : unsigned {
    BeforeSearch = 1u,    // moves particles before the neighbour search and migration
    Removes = 2u,         // takes particles out (outflow)
    Adds = 4u,            // appends particles (inflow)
    AfterCorrection = 8u, // moves particles after the pressure correction
  };
  virtual ~Boundary() = default;
  virtual const char* name() const = 0;
  virtual unsigned hooks() const = 0;
  virtual void beforeSearch(Particles<Dim>&, const Box<Dim>& /*domain*/) {}
  virtual ParticleRemoval leaving(const Particles<Dim>&, const Box<Dim>& /*domain*/) { return {}; }
  // Appends particles at [count, count + added) and returns how many: the boundary reserves room
  // (Particles::reserve, which zeroes the new entries), writes their position, velocity and type
  // (and any other field it wants non-zero) and raises count and owned; the
  // step grows its own arrays and tells the pressure source (PressureSource::added). On one rank
  // only: a decomposed run refuses a boundary that adds (the seed index of a new particle).
  virtual int entering(Particles<Dim>&, const Box<Dim>& /*domain*/) { return 0; }
  // Returns how many fluid particles it moved.
  virtual int afterCorrection(Particles<Dim>&) { return 0; }
};

// The deck's boundaries, in the order the step consults them.
template <int Dim> std::vector<std::unique_ptr<Boundary<Dim>>> makeBoundaries(const Deck& deck);

// `mpsk check`'s words for them ("none" without any).
std::string describeBoundaries(const Deck& deck);

} // namespace mpsk
