// The post-processor behind mpswedge-post: reads a run's HDF5 snapshot series and
// recomputes, from what was written, the vertical force on the wedge (from the wall-particle
// pressures, as the solver does), its coefficient fit, the wetted half-width and spray root
// against Wagner's c = k V t, the pressure along the wedge sides against MLM, and the jet
// angle after flow separation. Writes CSV files in DIR/post and prints a short table.
#pragma once

#include "mpswedge/petsc_compat.hpp"

#include <string>
#include <vector>

namespace mpswedge {

struct PostOptions {
  std::string input;                  // a run's output directory, or one snapshot file
  std::vector<double> pressure_times;  // s; empty: 0.3, 0.6 and 0.9 t_sep
  double window_start = 0.2, window_end = 0.9;  // force fit window, units of t_sep
};

struct PostResult {
  int snapshots = 0;
  double max_force_difference = 0;  // against force.csv, relative (NaN without force.csv)
  double raw = 0, coefficient = 0;  // fit of the snapshots' force over the window
  double jet_angle = 0;             // deg from horizontal, mean over snapshots after t_sep (NaN: none)
};

PetscErrorCode postProcess(MPI_Comm comm, const PostOptions &opt, PostResult &result);

}  // namespace mpswedge
