// Shared helpers for the tests: square lattices, option strings, running a case in-process.
#pragma once

#include "mpswedge/neighbours.hpp"
#include "mpswedge/operators.hpp"
#include "mpswedge/particles.hpp"
#include "mpswedge/simulation.hpp"

#include <catch2/catch.hpp>
#include <string>

namespace testutil {

// nx x ny fluid particles at ((i + 1/2) dp, (j + 1/2) dp).
inline mpswedge::ParticleStore lattice(int nx, int ny, double dp) {
  mpswedge::ParticleStore s;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s.add(j * nx + i, mpswedge::Kind::Fluid, mpswedge::Body::None, (i + 0.5) * dp, (j + 0.5) * dp);
  s.owned = s.size();
  return s;
}

// Number density and free-surface flags of a scene at rest, with the paper's radii.
struct SceneAtRest {
  mpswedge::LatticeConstants c;
  mpswedge::NeighbourList nb;
};
inline SceneAtRest detectAtRest(mpswedge::ParticleStore &s, double dp) {
  SceneAtRest r{mpswedge::latticeConstants(dp, 2.1, 4.0), {}};
  REQUIRE(mpswedge::buildNeighbourList(s, r.c.re_lap, r.nb, r.c.re_n));
  mpswedge::numberDensity(s, r.nb, r.c.re_n);
  mpswedge::detectSurface(s, r.nb, r.c, {});
  return r;
}

// Replaces the options database with the given string.
inline void setOptions(const std::string &opts) {
  REQUIRE(PetscOptionsClear(NULL) == 0);
  REQUIRE(PetscOptionsInsertString(NULL, opts.c_str()) == 0);
}

}  // namespace testutil
