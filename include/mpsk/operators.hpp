#pragma once
// MPS particle interaction operators as Kokkos kernels over CRS neighbour lists.
#include "mpsk/lattice.hpp"
#include "mpsk/neighbours.hpp"
#include "mpsk/particles.hpp"
#include "mpsk/weight.hpp"

namespace mpsk {

// n_i = sum_j w(|r_ij|) over every neighbour, dummies included.
template <int Dim>
void numberDensity(const Particles<Dim>& p, const NeighbourList& nl, const Weight& w, Scalars out);

// Flags fluid and wall particles with n* < threshold (= beta n0) as free surface; returns count.
template <int Dim> int markFreeSurface(Particles<Dim>& p, double threshold);

// acc_i += nu (2d / (lambda n0)) sum_j (u_j - u_i) w_ij for fluid particles.
template <int Dim>
void addViscousAcceleration(const Particles<Dim>& p, const NeighbourList& nl,
                            const LatticeConstants& lap, double l0, double nu, Vectors<Dim> acc);

// Standard MPS gradient (d/n0) sum_j (P_j - P^_i) r_ij w_ij / r^2, P^_i the neighbourhood minimum
// (dummies excluded); written to grad for fluid particles, zero elsewhere.
template <int Dim>
void pressureGradient(const Particles<Dim>& p, const NeighbourList& nl, const LatticeConstants& g,
                      double l0, Vectors<Dim> grad);

} // namespace mpsk
