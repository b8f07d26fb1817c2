#include "mpswedge/log_stages.hpp"

namespace mpswedge {

namespace {
// In the order of Stage; -log_view lists them by these names.
const char *const kStageNames[] = {"Setup",     "Halo exchange", "Neighbour search", "Operators",
                                   "PPE assembly", "PPE solve",  "Output"};
constexpr int kStages = sizeof(kStageNames) / sizeof(kStageNames[0]);
}  // namespace

PetscErrorCode ScopedStage::enter(Stage s) {
  static PetscLogStage ids[kStages];
  static bool registered = false;
  PetscFunctionBeginUser;
  PetscCheck(!pushed_, PETSC_COMM_SELF, PETSC_ERR_ORDER, "a ScopedStage is entered once");
  if (!registered) {
    for (int k = 0; k < kStages; ++k) PetscCall(PetscLogStageRegister(kStageNames[k], &ids[k]));
    registered = true;
  }
  PetscCall(PetscLogStagePush(ids[static_cast<int>(s)]));
  pushed_ = true;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// A destructor cannot return PETSc's error code; the pop fails only on an empty stage stack,
// which the push this object made rules out.
ScopedStage::~ScopedStage() {
  if (pushed_) (void)PetscLogStagePop();
}

}  // namespace mpswedge
