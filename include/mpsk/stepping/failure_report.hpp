#pragma once
// What a failure report says of where a run went wrong.
#include "mpsk/core/neighbours.hpp"
#include "mpsk/core/particles.hpp"

#include <string>

namespace mpsk {

// "(x, y)" or "(x, y, z)".
std::string describePoint(double x, double y, double z, int dim);

// The state of particle i and of its nearest neighbours (from the list): type, position,
// distance in l0, speed, pressure, n/n0 and free-surface flag, and how many are non-finite.
template <int Dim>
std::string describeNeighbourhood(const Particles<Dim>& p, const NeighbourList& nl, int i,
                                  double l0, double n0);

} // namespace mpsk
