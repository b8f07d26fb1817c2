// Loads on the solids from wall-particle pressures, reduced over the communicator, and the
// slamming-coefficient fit of a force history.
#pragma once

#include "mpswedge/kernel.hpp"
#include "mpswedge/neighbours.hpp"
#include "mpswedge/particles.hpp"
#include "mpswedge/petsc_compat.hpp"

#include <vector>

namespace mpswedge {

struct Loads {
  double fy = 0;          // vertical force per unit length on the wedge (N/m), up positive
  double p_bottom = 0;    // pressure on the tank bottom, middle half (see computeLoads)
  double front = 0;       // largest x of any fluid particle (surge front)
  double fluid_ymin = 0;  // lowest fluid particle (a leak through the bottom shows here)
  double speed_max = 0;   // largest fluid speed (for the Courant number)
};

// F = -sum P ds n over the wedge's first-kind wall particles (n points into the water).
PetscErrorCode computeLoads(MPI_Comm comm, const ParticleStore &s, double tank_length, double dp, Loads &loads);

// Cross-check of Fy by momentum exchange: the vertical force the wedge's wall particles exert
// on the fluid through the pressure-gradient model, with the sign reversed (Newton's third
// law). Equals Fy when the wall pressures are consistent with what the fluid feels. Only
// the sum gradient (P_j + P_i) is pairwise, so this is defined for it alone.
PetscErrorCode exchangeForce(MPI_Comm comm, const ParticleStore &s, const NeighbourList &nb,
                             const LatticeConstants &c, double &fy);

struct ForceFit {
  double raw = 0;          // mean of F / (rho V^3 t) over the window (gravity included)
  double coefficient = 0;  // a / (rho V^3) of the least-squares fit F = a t + b t^2
  double quadratic = 0;    // b / (rho V^3), 1/s
  double oscillation = 0;  // std of F/(rho V^3 t) about the fit, relative to coefficient
  int samples = 0;
};

// Fit over t0 <= t <= t1; samples with t <= 0 are skipped.
ForceFit fitForce(const std::vector<double> &t, const std::vector<double> &F, double rho, double V,
                  double t0, double t1);

}  // namespace mpswedge
