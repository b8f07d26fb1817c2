// What varies between scenes, in one place each: a body entering the water (the wedge of the
// paper with its coefficient and references, or any other body), a body held at rest in
// still water (its buoyancy), and a tank without a body (hydrostatic, dam break). The
// Simulation asks its scene, never which scene it runs: what to say at the start, how the
// body moves, what C and the fit window mean, and what to measure and report at the end.
#pragma once

#include "mpswedge/body_motion.hpp"
#include "mpswedge/history.hpp"
#include "mpswedge/output.hpp"
#include "mpswedge/params.hpp"
#include "mpswedge/particles.hpp"
#include "mpswedge/run_summary.hpp"

#include <memory>
#include <utility>

namespace mpswedge {

class SceneKind {
 public:
  virtual ~SceneKind() = default;
  // The scene's line(s) of the run's header.
  virtual PetscErrorCode describe(MPI_Comm comm, const Params &p) const = 0;
  // Whether a body stands in the water, whose Fx and Mz the history records (NaN otherwise).
  virtual bool hasBody() const { return false; }
  // The body's motion; none where no body moves.
  virtual PetscErrorCode makeMotion(MPI_Comm comm, const Params &p, std::unique_ptr<Motion> &motion) const;
  // V of the coefficient C = F / (rho V^3 t) in force.csv; 0 where C means nothing (C = 0).
  virtual double coefficientSpeed(const Params &) const { return 0; }
  // The force fit window (s) of the fits and the energy budget; {0, 0}: none.
  virtual std::pair<double, double> window(const Params &) const { return {0, 0}; }
  // At the end: what the scene measures from the history (and the particles), into r.
  virtual PetscErrorCode measure(MPI_Comm comm, const Params &p, const ParticleStore &s, const History &h,
                                 RunSummary &r) const;
  // Its keys of summary.json and its lines of the printed result.
  virtual void report(const Params &, const RunSummary &, JsonObject &) const {}
  virtual PetscErrorCode print(MPI_Comm comm, const Params &p, const RunSummary &r) const;
  // The pressure the tank bottom should see at rest (Pa).
  virtual double bottomPressureExpected(const Params &p, const RunSummary &) const {
    return p.rho * p.gravity * p.water_depth;
  }
};

std::unique_ptr<SceneKind> makeSceneKind(const Params &p);

}  // namespace mpswedge
