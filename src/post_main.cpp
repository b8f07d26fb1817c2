// mpswedge-post: recomputes loads, wetted width, pressures and the jet angle from a run's
// HDF5 snapshots. Usage: mpirun -n 2 mpswedge-post OUTPUT_DIR [-pressure_times 0.02,0.08]
#include "mpswedge/postprocess.hpp"

#include <petscsys.h>

static const char help[] =
    "mpswedge-post DIR: post-processes the HDF5 snapshots of a run (DIR/snapshots/snap_*.h5) or one\n"
    "snapshot file. Writes DIR/post/*.csv and prints a table.\n\n";

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  {
    mpswedge::PostOptions opt;
    for (int i = 1; i < argc; ++i)
      if (argv[i][0] != '-' && (i == 1 || argv[i - 1][0] != '-')) {
        opt.input = argv[i];
        break;
      }
    PetscReal times[64];
    PetscInt ntimes = 64;
    PetscBool set = PETSC_FALSE;
    PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "mpswedge-post options", "mpswedge-post");
    PetscCall(PetscOptionsRealArray("-pressure_times", "times (s) of the pressure profiles; default 0.3, 0.6, 0.9 t_sep", "", times, &ntimes, &set));
    PetscCall(PetscOptionsReal("-window_start", "force fit window start (units of t_sep)", "", opt.window_start, &opt.window_start, NULL));
    PetscCall(PetscOptionsReal("-window_end", "force fit window end (units of t_sep)", "", opt.window_end, &opt.window_end, NULL));
    PetscOptionsEnd();
    PetscBool help_asked;
    PetscCall(PetscOptionsHasHelp(NULL, &help_asked));
    if (!help_asked) {
      PetscCheck(!opt.input.empty(), PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT,
                 "usage: mpswedge-post DIR (a run's -output_dir) or mpswedge-post FILE.h5");
      if (set) opt.pressure_times.assign(times, times + ntimes);
      mpswedge::PostResult r;
      PetscCall(mpswedge::postProcess(PETSC_COMM_WORLD, opt, r));
    }
  }
  PetscCall(PetscFinalize());
  return 0;
}
