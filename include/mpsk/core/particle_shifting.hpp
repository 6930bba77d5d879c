#pragma once
// Fickian particle shifting (Lind, Xu, Stansby & Rogers 2012, in MPS form): after the pressure
// correction each interior fluid particle moves down the number-density gradient,
// dr_i = -A l0 |u_i| dt grad(n)_i / n0, at most 0.1 l0, so that a disordered packing relaxes
// toward a uniform one. Free-surface particles stay put: their gradient is the surface's normal,
// and the tangential shift Lind keeps there is zero.
#include "mpsk/core/neighbours.hpp"
#include "mpsk/core/particles.hpp"

namespace mpsk {

// Shifts the owned interior fluid particles in place (`shift` is work space, grown as needed).
template <int Dim>
void shiftParticles(Particles<Dim>& p, const NeighbourList& nl, double re, double n0, double l0,
                    double coefficient, double dt, Vectors<Dim>& shift);

} // namespace mpsk
