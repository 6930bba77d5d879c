#pragma once
// Lattice sums n0 and lambda of the MPS operators, evaluated on the initial square/cubic
// lattice for each radius the solver uses (MPS_SPEC.md section 2).
namespace mpsk {

struct LatticeConstants {
  double re = 0.0;     // effective radius in metres
  double n0 = 0.0;     // reference number density
  double lambda = 0.0; // sum r^2 w / sum w, in m^2
  int neighbours = 0;  // lattice neighbours within re
};

LatticeConstants latticeConstants(int dim, double re_over_l0, double l0);

} // namespace mpsk
