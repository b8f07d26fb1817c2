// PETSc log stages, one per phase of a step, so that -log_view shows where the time goes.
// Each component opens the stage of its own work for the span of a scope; a stage opened
// inside another (a ghost refresh in the middle of the shift, a neighbour search in the
// set-up) takes its time for itself, as PETSc's nested stages do.
#pragma once

#include "mpswedge/petsc_compat.hpp"

namespace mpswedge {

enum class Stage { Setup, Halo, Neighbours, Operators, Assembly, Solve, Output };

// PetscCall(stage.enter(Stage::Halo)) at the top of a function; the stage ends with the
// scope, on every path out of it (an error return included).
class ScopedStage {
 public:
  ScopedStage() = default;
  ScopedStage(const ScopedStage &) = delete;
  ScopedStage &operator=(const ScopedStage &) = delete;
  ~ScopedStage();
  PetscErrorCode enter(Stage s);  // registers the stages the first time

 private:
  bool pushed_ = false;
};

}  // namespace mpswedge
