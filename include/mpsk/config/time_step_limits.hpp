#pragma once
// The stability limits of the explicit effects: one formula each, for the step (which enforces
// them) and for `mpsk check` and the start-up warnings (which report them).
#include <cmath>

namespace mpsk {

// Capillary limit dt <= sqrt(rho l0^3 / (2 pi sigma)) (Brackbill et al. 1992), for either model.
inline double capillaryTimeStep(double density, double l0, double sigma) {
  return std::sqrt(density * l0 * l0 * l0 / (2.0 * M_PI * sigma));
}

// Viscous limit dt <= D l0^2 / nu, D the diffusion number.
inline double viscousTimeStep(double diffusion_number, double l0, double kinematic_viscosity) {
  return diffusion_number * l0 * l0 / kinematic_viscosity;
}

} // namespace mpsk
