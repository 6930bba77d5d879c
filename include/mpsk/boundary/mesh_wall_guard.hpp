#pragma once
// Keeps fluid out of STL walls, as tank_walls does for tanks: a thin fast jet that slips between
// wall particles is moved back onto the surface and loses the velocity that carried it in (times
// -restitution). The surface is known from its file, so the guard holds its signed distance
// (positive on the fluid's side, the union of every wall's solid negative) at the lattice points
// within the wall band (a LatticeField); between points it is interpolated trilinearly, and the
// way out is its gradient.
#include "mpsk/boundary/boundary.hpp"
#include "mpsk/config/deck.hpp"
#include "mpsk/core/particles.hpp"
#include "mpsk/scene/lattice_field.hpp"

namespace mpsk {

// The deck's STL walls' signed distance at the lattice points within (wall + dummy layers + 2) l0
// of their surfaces: positive on the fluid's side, the union of their solids negative.
LatticeField meshDistance(const Deck& deck);

template <int Dim> class MeshWallGuard final : public Boundary<Dim> {
public:
  MeshWallGuard(const Deck& deck, double restitution);
  const char* name() const override { return "stl_walls"; }
  unsigned hooks() const override { return Boundary<Dim>::AfterCorrection; }
  int afterCorrection(Particles<Dim>& p) override { return apply(p); }
  // Returns how many fluid particles were moved out of a wall.
  int apply(Particles<Dim>& p);
  const LatticeField& distance() const { return _phi; }

private:
  LatticeField _phi;
  double _restitution;
};

} // namespace mpsk
