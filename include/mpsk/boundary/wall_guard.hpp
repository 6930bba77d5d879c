#pragma once
// Keeps fluid out of tank walls. Wall particles repel fluid only through the pressure of
// compressed fluid; a thin fast jet is not compressed and can slip between wall particles (the
// gaps are 0.7 l0 in 2D, 0.87 l0 in 3D, wider than the collision distance). Tanks are known boxes,
// so a fluid particle found inside a wall is moved back out along the shortest way and loses the
// velocity that carried it in (times -restitution).
#include "mpsk/boundary/boundary.hpp"
#include "mpsk/config/deck.hpp"
#include "mpsk/core/particles.hpp"

#include <vector>

namespace mpsk {

template <int Dim> struct TankBox {
  Vec<Dim> inner_lo, inner_hi, outer_lo, outer_hi;
  bool open_top;
};

template <int Dim> class WallGuard final : public Boundary<Dim> {
public:
  WallGuard(const std::vector<TankShape>& tanks, double l0, double restitution,
            const std::array<bool, 3>& periodic = {});
  const char* name() const override { return "tank_walls"; }
  unsigned hooks() const override { return Boundary<Dim>::AfterCorrection; }
  int afterCorrection(Particles<Dim>& p) override { return apply(p); }
  // Returns how many fluid particles were moved out of a wall.
  int apply(Particles<Dim>& p);
  // Distance of every particle to the nearest tank face: from inside for fluid (to the closest
  // closed face of its tank), from outside for wall and dummy particles (to the tank's inside).
  void faceDistance(const Particles<Dim>& p, Scalars out) const;

private:
  Kokkos::View<TankBox<Dim>*, MemSpace> _tanks;
  int _count;
  double _restitution;
};

} // namespace mpsk
