// The Simulation's snapshots and restart (the HDF5 format itself is in snapshot.cpp, on hdf5_rows.cpp).
#include "mpswedge/simulation.hpp"

#include "mpswedge/log_stages.hpp"
#include "mpswedge/scenes.hpp"

#include <cmath>
#include <cstdio>

namespace mpswedge {

namespace {

// The snapshots of an earlier run up to `last_step`, for the XDMF index (rank 0 lists them).
void recoverSeries(const std::string &output_dir, long last_step, std::vector<SnapshotEntry> &series) {
  series.clear();
  for (const auto &f : listSnapshots(output_dir)) {
    const double t = snapshotTime(output_dir + "/snapshots/" + f.name);
    if (f.step <= last_step && std::isfinite(t)) series.push_back({"snapshots/" + f.name, t, f.step});
  }
}

}  // namespace

RunState Simulation::runState() const {
  RunState st;
  PetscMPIInt size;
  MPI_Comm_size(comm_, &size);
  st.step = step_;
  st.t = t_;
  st.ppe_iterations_total = ppe_its_total_;
  st.history = history_;
  st.left = halo_.leftTank();
  st.has_body = motion_ != nullptr;
  st.body = body_;
  st.load = body_load_;
  for (int k = 0; k < kPhases; ++k) st.budget[k] = budget_[k];
  st.cell_owner = halo_.cells().owners();
  st.ranks = size;
  st.migrations_since_partition = halo_.migrationsSincePartition();
  return st;
}

bool Simulation::snapshotDue() const {
  if (p_.output_interval_steps > 0 && step_ % p_.output_interval_steps == 0) return true;
  if (p_.output_interval > 0) {
    const double k = std::floor(t_ / p_.output_interval + 1e-9), prev = std::floor((t_ - p_.dt) / p_.output_interval + 1e-9);
    return k > prev;
  }
  return false;
}

PetscErrorCode Simulation::writeSnapshotNow() {
  ScopedStage stage;
  PetscLogDouble t0, t1;
  PetscFunctionBeginUser;
  PetscCall(stage.enter(Stage::Output));
  PetscCall(PetscTime(&t0));
  const std::string dir = p_.output_dir + "/snapshots";
  PetscCall(makeOutputDir(comm_, dir));
  char name[64];
  std::snprintf(name, sizeof(name), "snap_%06ld.h5", (long)step_);
  PetscCall(writeSnapshot(comm_, dir + "/" + name, p_, s_, summary_.particles, runState()));
  series_.push_back({std::string("snapshots/") + name, t_, (long)step_});
  PetscCall(writeXdmf(comm_, p_.output_dir + "/particles.xmf", summary_.particles, series_));
  last_snapshot_step_ = step_;
  PetscCall(PetscTime(&t1));
  last_snapshot_seconds_ = t1 - t0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Resumes exactly where the snapshot was taken. The particles are first placed by where
// the last neighbour list was built (as ownership and ghosts were then), the list is
// rebuilt there, and only then do the particles return to their current positions: the
// next step sees the same owners, ghosts and list as the uninterrupted run.
PetscErrorCode Simulation::resumeSeries() {
  PetscMPIInt rank;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  if (rank == 0) recoverSeries(p_.output_dir, step_, series_);
  long kept = static_cast<long>(series_.size());
  PetscCallMPI(MPI_Bcast(&kept, 1, MPI_LONG, 0, comm_));
  if (kept) PetscCall(writeXdmf(comm_, p_.output_dir + "/particles.xmf", summary_.particles, series_));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::restartFrom() {
  SnapshotInfo info;
  RunState st;
  PetscMPIInt size;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(comm_, &size));
  PetscCall(readSnapshot(comm_, "-restart", p_.restart, s_, info, &st));
  PetscCall(checkRestartCompatible(comm_, p_.restart, info, p_));
  PetscCheck(info.particles == summary_.particles, comm_, PETSC_ERR_USER_INPUT,
             "-restart %s: the snapshot holds %ld particles, this case builds %ld; give the case and options "
             "of the run that wrote it",
             p_.restart.c_str(), info.particles, summary_.particles);
  PetscCheck(st.step <= nsteps_, comm_, PETSC_ERR_USER_INPUT,
             "-restart %s: the snapshot is at step %ld (t = %g s), past -t_end %g s", p_.restart.c_str(), st.step,
             st.t, p_.t_end);
  std::swap(s_.x, s_.lx);
  std::swap(s_.y, s_.ly);
  const bool same = st.ranks == size && halo_.restoreOwners(st.cell_owner, st.migrations_since_partition);
  if (!same) PetscCall(halo_.partitionBy(s_));
  Escape e;
  PetscCall(halo_.migrate(s_, e, false));
  PetscCheck(e.cause == 0, comm_, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: particle %lld lies outside the tank",
             p_.restart.c_str(), e.id);
  PetscCall(halo_.buildGhosts(s_));
  PetscCall(searchNeighbours());
  std::swap(s_.x, s_.lx);
  std::swap(s_.y, s_.ly);
  PetscCall(halo_.refresh(s_, {&s_.x, &s_.y, &s_.u, &s_.v}));

  step_ = first_step_ = static_cast<PetscInt>(st.step);
  t_ = st.t;
  ppe_its_total_ = st.ppe_iterations_total;
  history_ = st.history;
  halo_.restoreLeftTank(st.left);
  if (motion_ && st.has_body) {
    body_ = st.body, body_load_ = st.load;
  } else if (motion_) {
    // A snapshot from before the motions: the body moved at the constant prescribed velocity.
    PetscCheck(p_.motion == MotionKind::Prescribed, comm_, PETSC_ERR_FILE_UNEXPECTED,
               "-restart %s: the snapshot records no body state (an older version), so only -motion prescribed can "
               "continue it", p_.restart.c_str());
    body_.x += p_.velocity_x * st.t, body_.y -= p_.velocity * st.t;
    if (!history_.empty()) body_load_ = {0, history_.back(kFy) + history_.back(kFyContact), 0};
  }
  history_.deriveColumns(p_.rho, scene_->coefficientSpeed(p_));
  for (int k = 0; k < kPhases; ++k) budget_[k] = st.budget[k];
  if (!history_.empty()) summary_.front = history_.back(kFront);
  last_snapshot_step_ = step_;
  PetscCall(PetscPrintf(comm_, "mpswedge: restart from %s at step %ld, t = %g s (written on %ld ranks, %s partition)\n",
                        p_.restart.c_str(), st.step, st.t, st.ranks, same ? "its" : "a new"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace mpswedge
