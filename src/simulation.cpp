#include "mpswedge/simulation.hpp"

#include "mpswedge/motion.hpp"
#include "mpswedge/operators.hpp"
#include "mpswedge/reference.hpp"
#include "mpswedge/scene.hpp"
#include "mpswedge/shifting.hpp"

#include <petsctime.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mpswedge {

namespace {

// PETSc log stages, one per phase of a step, so -log_view shows where the time goes.
struct Stages {
  PetscLogStage setup, halo, neighbours, operators, assembly, solve, output;
};

PetscErrorCode stages(Stages **out) {
  static Stages st;
  static bool registered = false;
  PetscFunctionBeginUser;
  if (!registered) {
    PetscCall(PetscLogStageRegister("Setup", &st.setup));
    PetscCall(PetscLogStageRegister("Halo exchange", &st.halo));
    PetscCall(PetscLogStageRegister("Neighbour search", &st.neighbours));
    PetscCall(PetscLogStageRegister("Operators", &st.operators));
    PetscCall(PetscLogStageRegister("PPE assembly", &st.assembly));
    PetscCall(PetscLogStageRegister("PPE solve", &st.solve));
    PetscCall(PetscLogStageRegister("Output", &st.output));
    registered = true;
  }
  *out = &st;
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace

PetscErrorCode Simulation::setup() {
  Stages *st;
  PetscBool help;
  PetscMPIInt size;
  PetscFunctionBeginUser;
  PetscCall(stages(&st));
  PetscCall(PetscLogStagePush(st->setup));
  PetscCall(PetscTime(&wall_start_));
  PetscCall(processOptions(comm_, p_));
  PetscCall(ppe_.setup(comm_, p_.wall_pressure, p_.rho, p_.gravity));
  PetscCall(PetscOptionsHasHelp(NULL, &help));
  if (help) {
    help_only_ = true;
    PetscCall(PetscLogStagePop());
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(checkUnusedOptions(comm_, PETSC_FALSE));
  PetscCallMPI(MPI_Comm_size(comm_, &size));

  c_ = latticeConstants(p_.dp, p_.re_density, p_.re_laplacian);
  if (p_.ppe_pmat_radius > 0 && p_.ppe_pmat_radius != p_.re_laplacian)
    ppe_.setPreconditionerRadius(p_.dp, p_.re_density, p_.ppe_pmat_radius);
  PetscCall(ppe_.setPreconditionerLag(p_.ppe_pc_lag));
  // Every rank builds the whole scene (ids 0..N-1) and lays the cell grid over it; then it
  // keeps the particles of its cells, or takes its block of a snapshot's.
  buildScene(p_, s_);
  summary_.particles = static_cast<long>(s_.size());
  PetscCall(halo_.layGrid(comm_, s_, c_.re_lap, p_.tank_height, p_.repartition_imbalance));
  nsteps_ = static_cast<PetscInt>(std::llround(p_.t_end / p_.dt));
  // A restart is read and checked before any output is opened: a bad -restart FILE must
  // leave the force.csv of the run being resumed as it was.
  if (!p_.restart.empty()) PetscCall(restartFrom());
  PetscCall(makeOutputDir(comm_, p_.output_dir));
  PetscCall(force_log_.open(comm_, p_.output_dir + "/force.csv", "step,t,Fy,C,Fy_exchange,p_bottom,front,Fy_contact,kinetic_energy,potential_energy,ppe_iterations"));
  if (p_.restart.empty()) {
    PetscCall(halo_.distribute(s_));
    PetscCall(halo_.buildGhosts(s_));
    PetscCall(searchNeighbours());
    numberDensity(s_, nb_, c_.re_n);
    s_.rememberListPositions();
    if (p_.output_interval > 0 || p_.output_interval_steps > 0) PetscCall(writeSnapshotNow());
  } else {
    for (std::size_t k = 0; k < t_hist_.size(); ++k) PetscCall(logRow(k));  // the history so far
  }
  PetscCall(PetscPrintf(comm_,
                        "mpswedge: case %s (%s), %ld particles on %d ranks, dp %g m, dt %g s, %d steps to t = %g s\n"
                        "  n0 %.6f, lambda/dp^2 %.6f, |F|0 %.6f\n",
                        p_.case_name.c_str(), sceneName(p_.scene), summary_.particles, (int)size, p_.dp, p_.dt,
                        (int)nsteps_, p_.t_end, c_.n0, c_.lambda / (p_.dp * p_.dp), c_.f0));
  if (p_.dt_scaled_from.second > 0)
    PetscCall(PetscPrintf(comm_, "  dt: the case's %g s at dp %g m, scaled with -dp to keep dt/dp (give -dt to fix it)\n",
                          p_.dt_scaled_from.first, p_.dt_scaled_from.second));
  if (p_.scene == SceneType::Immersed)
    PetscCall(PetscPrintf(comm_, "  immersed wedge at rest: deadrise %g deg, height %g m, %s placement, keel %g m below the water line\n",
                          p_.deadrise, p_.wedgeHeightValue(), placementName(p_.placement), p_.wedge_depth));
  if (p_.scene == SceneType::Wedge)
    PetscCall(PetscPrintf(comm_, "  wedge: deadrise %g deg, breadth %g m, height %g m, %s placement, t_sep %.4f s\n",
                          p_.deadrise, 2 * p_.wedgeHalfBreadth(), p_.wedgeHeightValue(),
                          placementName(p_.placement), p_.tSeparation()));
  PetscCall(PetscLogStagePop());
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::exchange() {
  Escape e;
  PetscFunctionBeginUser;
  PetscCall(halo_.migrate(s_, e));
  PetscCheck(e.cause != 1, comm_, PETSC_ERR_FP,
             "step %d (t = %g s): particle %lld has a NaN or Inf position; the run is unstable, try a smaller -dt",
             (int)step_, t_, e.id);
  PetscCheck(e.cause != 2, comm_, PETSC_ERR_FP,
             "step %d (t = %g s): particle %lld left the tank (at x = %g m, y = %g m); the run is unstable, try a "
             "smaller -dt",
             (int)step_, t_, e.id, e.x, e.y);
  PetscCall(halo_.buildGhosts(s_));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::searchNeighbours() {
  PetscFunctionBeginUser;
  int ok = buildNeighbourList(s_, c_.re_lap, nb_, c_.re_n);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &ok, 1, MPI_INT, MPI_MIN, comm_));
  PetscCheck(ok, comm_, PETSC_ERR_FP,
             "step %d (t = %g s): a particle position is NaN or Inf; the run is unstable, try a smaller -dt",
             (int)step_, t_);
  PetscFunctionReturn(PETSC_SUCCESS);
}

// One semi-implicit MPS step; each phase is its own PETSc log stage.
PetscErrorCode Simulation::step() {
  Stages *st;
  PetscInt its = 0;
  PetscFunctionBeginUser;
  PetscCall(stages(&st));
  ++step_;
  t_ = step_ * p_.dt;
  PetscCall(budgetMark(-1));
  PetscCall(PetscLogStagePush(st->operators));
  predict(s_, nb_, c_, p_, work_a_, work_b_);  // previous list: see motion.hpp
  PetscCall(PetscLogStagePop());
  PetscCall(budgetMark(kPredict));

  PetscCall(PetscLogStagePush(st->halo));
  PetscCall(exchange());
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->neighbours));
  PetscCall(searchNeighbours());
  s_.rememberListPositions();  // for checkpoints
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->operators));
  PetscCall(pressureSource());
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->assembly));
  PetscCall(ppe_.numberUnknowns(s_, nb_, c_, global_row_));
  PetscCall(halo_.refresh(s_, global_row_));
  PetscCall(ppe_.assemble(s_, nb_, c_, source_, global_row_));
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->solve));
  PetscCall(solvePressure(its));
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->halo));
  PetscCall(halo_.refresh(s_, {&s_.p}));
  PetscCall(PetscLogStagePop());

  PetscCall(budgetMark(-1));
  PetscCall(PetscLogStagePush(st->operators));
  correct(s_, nb_, c_, p_, work_a_, work_b_);
  PetscCall(PetscLogStagePop());
  PetscCall(budgetMark(kCorrect));

  // The next prediction's viscous term and the momentum-exchange force read the ghosts'
  // corrected state; without either, the ghosts are rebuilt before anything reads them.
  const bool shifting = p_.shift_coefficient > 0, ghosts_read = p_.nu > 0 || exchangeForceWanted();
  if (ghosts_read || shifting) {
    PetscCall(PetscLogStagePush(st->halo));
    PetscCall(halo_.refresh(s_, {&s_.x, &s_.y, &s_.u, &s_.v}));
    PetscCall(PetscLogStagePop());
  }
  if (shifting) {
    PetscCall(PetscLogStagePush(st->operators));
    const double largest = shiftParticles(s_, nb_, c_, global_row_, {p_.shift_coefficient, p_.shift_max, bool(p_.shift_velocity), p_.shift_scale == ShiftScale::Velocity ? p_.dt : 0.0}, work_a_, work_b_);
    summary_.shift_max_observed = std::max(summary_.shift_max_observed, largest);
    PetscCall(PetscLogStagePop());
    if (ghosts_read) {
      PetscCall(PetscLogStagePush(st->halo));
      PetscCall(halo_.refresh(s_, {&s_.x, &s_.y}));
      PetscCall(PetscLogStagePop());
    }
  }

  PetscCall(budgetMark(kShift));
  PetscCall(PetscLogStagePush(st->output));
  PetscCall(recordLoads(its));
  PetscCall(PetscLogStagePop());
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Collisions at the predicted positions, then n*, the free surface and the mixed source
// (Lee et al. 2011): divergence of u* and deviation of n* from n0.
PetscErrorCode Simulation::pressureSource() {
  PetscFunctionBeginUser;
  double hits_force[2] = {0, 0};  // collisions, and the vertical force they put on the wedge
  PetscCall(budgetMark(-1));
  hits_force[0] = static_cast<double>(collide(s_, nb_, p_, hits_force[1]));
  PetscCall(budgetMark(kCollide));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, hits_force, 2, MPI_DOUBLE, MPI_SUM, comm_));
  contact_fy_ = hits_force[1];
  if (hits_force[0] > 0) {  // collisions moved owned particles: the ghosts must follow
    Stages *st;
    PetscCall(stages(&st));
    PetscCall(PetscLogStagePush(st->halo));
    PetscCall(halo_.refresh(s_, {&s_.x, &s_.y, &s_.u, &s_.v}));
    PetscCall(PetscLogStagePop());
  }
  numberDensity(s_, nb_, c_.re_n);
  detectSurface(s_, nb_, c_, {p_.surface_beta_low, p_.surface_beta, p_.surface_alpha});
  if (p_.ppe_divergence == SourceDivergence::DensityRate)
    densityRateDivergence(s_, nb_, c_, work_a_);
  else
    velocityDivergence(s_, nb_, c_, work_a_);
  source_.resize(s_.owned);
  const double g = p_.densityWeight();  // ppe_gamma, or scaled to keep gamma rho/dt^2 fixed
  for (std::size_t i = 0; i < s_.owned; ++i)
    source_[i] = (1 - g) * p_.rho / p_.dt * work_a_[i] - g * p_.rho / (p_.dt * p_.dt) * (s_.n[i] - c_.n0) / c_.n0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// KSP solve, then the checks that stop a broken run at the step where it broke, and the
// negative-pressure clamp.
PetscErrorCode Simulation::solvePressure(PetscInt &iterations) {
  PressureSolveStats stats;
  PetscFunctionBeginUser;
  {
    PetscErrorCode ierr = ppe_.solve(s_, stats);
    PetscCheck(ierr == 0, comm_, PETSC_ERR_NOT_CONVERGED,
               "step %d (t = %g s): the pressure solve failed (see above); try a smaller -dt", (int)step_, t_);
  }
  iterations = stats.iterations;
  ppe_its_total_ += stats.iterations;
  if (!solved_once_) PetscCall(checkUnusedOptions(comm_, PETSC_TRUE));
  solved_once_ = true;
  int finite = 1;
  for (std::size_t i = 0; i < s_.owned; ++i) {
    if (!std::isfinite(s_.p[i])) finite = 0;
    if (p_.clamp_negative_pressure && s_.p[i] < 0) s_.p[i] = 0;
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &finite, 1, MPI_INT, MPI_MIN, comm_));
  PetscCheck(finite, comm_, PETSC_ERR_FP, "step %d (t = %g s): the pressure is NaN or Inf; try a smaller -dt",
             (int)step_, t_);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::budgetMark(int phase) {
  PetscFunctionBeginUser;
  if (!p_.energy_budget) PetscFunctionReturn(PETSC_SUCCESS);
  double e = 0;
  for (std::size_t i = 0; i < s_.owned; ++i)
    if (s_.isFluid(i)) e += 0.5 * (s_.u[i] * s_.u[i] + s_.v[i] * s_.v[i]) + p_.gravity * s_.y[i];
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &e, 1, MPI_DOUBLE, MPI_SUM, comm_));
  e *= p_.rho * p_.dp * p_.dp;
  // The steps that take the history from its first row in the window to its last (the
  // rows energyBalance compares): so the phases sum to energy_gain_window exactly.
  const double ts = p_.scene == SceneType::Wedge ? p_.tSeparation() : 0, t_prev = (step_ - 1) * p_.dt;
  // Step 1 starts from t = 0, which has no history row.
  if (phase >= 0 && step_ >= 2 && t_prev >= p_.window_start * ts && t_ <= p_.window_end * ts)
    budget_[phase] += e - budget_last_;
  budget_last_ = e;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Loads on the wedge and the tank, one row of force.csv.
PetscErrorCode Simulation::recordLoads(PetscInt iterations) {
  Loads loads;
  PetscFunctionBeginUser;
  PetscCall(computeLoads(comm_, s_, p_.tank_length, p_.dp, p_.rho, p_.gravity, p_.deadrise, loads));
  PetscCheck(loads.fluid_ymin > -(p_.wall_layers + p_.dummy_layers) * p_.dp, comm_, PETSC_ERR_FP,
             "step %d (t = %g s): a fluid particle left the tank through the bottom (y = %g m); the run is "
             "unstable, try a smaller -dt",
             (int)step_, t_, loads.fluid_ymin);
  // The Courant number of the fastest fluid particle: past 1 a particle crosses a spacing in
  // one step and the neighbour search no longer sees its collisions.
  const double cfl = loads.speed_max * p_.dt / p_.dp;
  summary_.cfl_max_observed = std::max(summary_.cfl_max_observed, cfl);
  PetscCheck(cfl <= 1.0, comm_, PETSC_ERR_FP,
             "step %d (t = %g s): Courant number %g (fluid speed %g m/s * dt / dp) exceeds 1; the run is unstable, "
             "reduce -dt (allowed by -cfl_max at the start: see -help) or use -dt auto",
             (int)step_, t_, cfl, loads.speed_max);
  double fy_exchange = std::numeric_limits<double>::quiet_NaN();
  // Momentum exchange is pairwise only for the sum form (Newton's third law holds per pair).
  if (exchangeForceWanted())
    PetscCall(exchangeForce(comm_, s_, nb_, c_, fy_exchange));
  t_hist_.push_back(t_);
  f_hist_.push_back(loads.fy);
  fx_hist_.push_back(fy_exchange);
  pb_hist_.push_back(loads.p_bottom);
  front_hist_.push_back(loads.front);
  fc_hist_.push_back(contact_fy_);
  ke_hist_.push_back(loads.kinetic);
  pe_hist_.push_back(loads.potential);
  its_hist_.push_back(double(iterations));
  summary_.front = loads.front;
  PetscCall(logRow(t_hist_.size() - 1));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::logRow(std::size_t k) {
  PetscFunctionBeginUser;
  const double t = t_hist_[k];
  const double C = p_.scene == SceneType::Wedge ? f_hist_[k] / (p_.rho * std::pow(p_.velocity, 3) * t) : 0.0;
  PetscCall(force_log_.row({double(k + 1), t, f_hist_[k], C, fx_hist_[k], pb_hist_[k], front_hist_[k], fc_hist_[k],
                            ke_hist_[k], pe_hist_[k], its_hist_[k]},
                           10));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::progress(double elapsed) {
  PetscFunctionBeginUser;
  const double eta = elapsed / std::max<PetscInt>(1, step_ - first_step_) * (nsteps_ - step_);
  const double C = p_.scene == SceneType::Wedge ? f_hist_.back() / (p_.rho * std::pow(p_.velocity, 3) * t_) : 0;
  PetscCall(PetscPrintf(comm_, "  step %6d/%d  t %.4f s  Fy %10.4g N/m  C %8.4g  p_bottom %9.4g Pa  elapsed %6.1f s  ETA %6.1f s\n",
                        (int)step_, (int)nsteps_, t_, f_hist_.back(), C, pb_hist_.back(), elapsed, eta));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::run() {
  PetscFunctionBeginUser;
  PetscCall(setup());
  if (help_only_) PetscFunctionReturn(PETSC_SUCCESS);
  const PetscInt every = p_.progress_interval > 0 ? p_.progress_interval : std::max<PetscInt>(1, nsteps_ / 20);
  PetscLogDouble loop_start;
  PetscCall(PetscTime(&loop_start));
  while (step_ < nsteps_) {
    PetscCall(step());
    if (snapshotDue()) {
      Stages *st;
      PetscCall(stages(&st));
      PetscCall(PetscLogStagePush(st->output));
      PetscCall(writeSnapshotNow());
      PetscCall(PetscLogStagePop());
    }
    if (step_ % every == 0 || step_ == nsteps_) {
      PetscLogDouble now;
      PetscCall(PetscTime(&now));
      PetscCall(progress(now - wall_start_));
    }
    bool stop = false;
    PetscCall(wallTimeLimitReached(loop_start, stop));
    if (stop) {
      PetscCall(writeSnapshotNow());
      stopped_early_ = true;
      PetscCall(PetscPrintf(comm_,
                            "mpswedge: -wall_time_limit %g s reached: stopped at step %d (t = %g s); resume with\n"
                            "  -restart %s/%s\n",
                            p_.wall_time_limit, (int)step_, t_, p_.output_dir.c_str(), series_.back().file.c_str()));
      break;
    }
  }
  PetscCall(finish());
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Stops when the next steps and a checkpoint might not fit in the wall time left (rank 0's
// clock decides for all).
PetscErrorCode Simulation::wallTimeLimitReached(double loop_start, bool &stop) {
  PetscLogDouble now;
  PetscFunctionBeginUser;
  stop = false;
  if (p_.wall_time_limit <= 0 || step_ >= nsteps_) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscTime(&now));
  const double per_step = (now - loop_start) / std::max<PetscInt>(1, step_ - first_step_);
  int s = (now - wall_start_) + 3 * per_step + 2 * last_snapshot_seconds_ + 5 > p_.wall_time_limit;
  PetscCallMPI(MPI_Bcast(&s, 1, MPI_INT, 0, comm_));
  stop = s;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::finish() {
  PetscLogDouble now;
  PetscFunctionBeginUser;
  PetscCall(force_log_.close());
  // The last state is always kept when snapshots are on: a run can be extended from it.
  if ((p_.output_interval > 0 || p_.output_interval_steps > 0) && last_snapshot_step_ != step_)
    PetscCall(writeSnapshotNow());
  PetscCall(PetscTime(&now));
  summary_.wall_seconds = now - wall_start_;
  summary_.steps = step_;
  summary_.ppe_iterations_mean = step_ ? double(ppe_its_total_) / step_ : 0;  // over the whole history
  if (p_.scene == SceneType::Wedge) {
    const double ts = p_.tSeparation();
    summary_.fit = fitForce(t_hist_, f_hist_, p_.rho, p_.velocity, p_.window_start * ts, p_.window_end * ts);
    summary_.fit_exchange = fitForce(t_hist_, fx_hist_, p_.rho, p_.velocity, p_.window_start * ts, p_.window_end * ts);
    summary_.fit_contact = fitForce(t_hist_, fc_hist_, p_.rho, p_.velocity, p_.window_start * ts, p_.window_end * ts);
    summary_.energy = energyBalance(t_hist_, f_hist_, fc_hist_, ke_hist_, pe_hist_, p_.velocity,
                                    p_.window_start * ts, p_.window_end * ts);
  }
  // Mean of a history over its rows from `from` (a fraction of the run) to the end.
  auto tailMean = [](const std::vector<double> &h, double from) {
    const std::size_t k0 = static_cast<std::size_t>(h.size() * from);
    double sum = 0;
    for (std::size_t k = k0; k < h.size(); ++k) sum += h[k];
    return h.size() > k0 ? sum / double(h.size() - k0) : 0.0;
  };
  summary_.bottom_pressure = tailMean(pb_hist_, 0.75);
  if (p_.scene == SceneType::Immersed) {
    long fluid = 0;
    for (std::size_t i = 0; i < s_.owned; ++i) fluid += s_.isFluid(i);
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &fluid, 1, MPI_LONG, MPI_SUM, comm_));
    // The water actually placed (the lattice less what the wedge displaced) sets the level.
    const double yk = keelHeight(p_);
    summary_.still_level = reference::stillLevelAroundWedge(p_.tank_length, yk, p_.deadrise, fluid * p_.dp * p_.dp);
    summary_.buoyancy = reference::wedgeBuoyancy(p_.rho, p_.gravity, p_.deadrise, summary_.still_level - yk);
    summary_.force_mean = tailMean(f_hist_, 0.5);
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &summary_.shift_max_observed, 1, MPI_DOUBLE, MPI_MAX, comm_));
  PetscCall(decompositionSummary());
  PetscCall(writeSummary());
  if (p_.particles_csv) PetscCall(writeParticlesCsv());
  PetscFunctionReturn(PETSC_SUCCESS);
}

// The id check of the whole run, and the decomposition's costs per rank (mean and max).
PetscErrorCode Simulation::decompositionSummary() {
  PetscMPIInt size;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(comm_, &size));
  PetscCall(checkParticleIds(comm_, s_, summary_.particles, summary_.ids));
  summary_.particles_end = static_cast<long>(s_.owned);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &summary_.particles_end, 1, MPI_LONG, MPI_SUM, comm_));
  const HaloStats &h = halo_.stats();
  const double steps = std::max<double>(1, step_);
  double v[3] = {double(h.ghosts), h.bytes_received / steps, double(h.immigrants) / steps}, mx[3];
  PetscCallMPI(MPI_Allreduce(v, mx, 3, MPI_DOUBLE, MPI_MAX, comm_));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, v, 3, MPI_DOUBLE, MPI_SUM, comm_));
  summary_.ghosts_mean = v[0] / size;
  summary_.ghosts_max = mx[0];
  summary_.halo_bytes_per_step_mean = v[1] / size;
  summary_.halo_bytes_per_step_max = mx[1];
  summary_.immigrants_per_step = v[2];
  summary_.imbalance = halo_.imbalance();
  summary_.repartitions = h.repartitions;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Every particle's final state, in id order whatever the rank count (a debugging aid; the
// snapshots are HDF5). Gathered on rank 0.
PetscErrorCode Simulation::writeParticlesCsv() {
  PetscMPIInt rank;
  constexpr int kw = 10;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  std::vector<double> mine;
  for (std::size_t i = 0; i < s_.owned; ++i)
    mine.insert(mine.end(), {double(s_.id[i]), double(s_.kind[i]), double(s_.body[i]), s_.x[i], s_.y[i], s_.u[i],
                             s_.v[i], s_.p[i], s_.n[i], double(s_.surface[i])});
  std::vector<double> all;
  PetscCall(gatherOnRoot(comm_, mine, all));
  std::string text = "id,kind,body,x,y,u,v,p,n,surface\n";
  if (rank == 0) {
    std::vector<std::size_t> order(all.size() / kw);
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return all[a * kw] < all[b * kw]; });
    char buf[256];
    for (std::size_t k : order) {
      const double *r = &all[k * kw];
      std::snprintf(buf, sizeof(buf), "%lld,%d,%d,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%d\n", (long long)r[0], (int)r[1],
                    (int)r[2], r[3], r[4], r[5], r[6], r[7], r[8], (int)r[9]);
      text += buf;
    }
  }
  PetscCall(writeFileAtomic(comm_, p_.output_dir + "/particles.csv", text));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::writeSummary() {
  PetscMPIInt size;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(comm_, &size));
  JsonObject j;
  j.add("case", p_.case_name);
  j.add("scene", std::string(sceneName(p_.scene)));
  j.add("ranks", (long)size);
  j.add("particles", summary_.particles);
  j.add("steps", summary_.steps);
  j.add("t_end", t_);
  j.add("dp", p_.dp);
  j.add("dt", p_.dt);
  {
    std::string src = p_.dt_auto ? "auto: 0.8 of the CFL and viscous bound" : "given";
    if (p_.dt_scaled_from.second > 0) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "the case's %g s at dp %g m, scaled with -dp", p_.dt_scaled_from.first,
                    p_.dt_scaled_from.second);
      src = buf;
    }
    j.add("dt_source", src);
  }
  j.add("ppe_gamma_dt", p_.ppe_gamma_dt);
  j.add("ppe_density_weight", p_.densityWeight());
  j.add("courant_max_observed", summary_.cfl_max_observed);
  j.add("shift_max_observed", summary_.shift_max_observed);
  j.add("t_end_source", std::string(p_.t_end_auto ? "auto: 1.2 t_sep" : "given"));
  j.add("gravity", p_.gravity);
  j.add("wall_seconds", summary_.wall_seconds);
  j.add("completed", std::string(stopped_early_ ? "no: stopped at -wall_time_limit" : "yes"));
  if (!series_.empty()) j.add("last_snapshot", p_.output_dir + "/" + series_.back().file);
  j.add("particles_end", summary_.particles_end);
  j.add("particle_ids", std::string(summary_.ids.ok() ? "identical to the start" : "CHANGED"));
  j.add("particle_ids_missing", summary_.ids.missing);
  j.add("particle_ids_duplicated", summary_.ids.duplicated);
  j.add("ghosts_per_rank_mean", summary_.ghosts_mean);
  j.add("ghosts_per_rank_max", summary_.ghosts_max);
  j.add("halo_bytes_per_rank_step_mean", summary_.halo_bytes_per_step_mean);
  j.add("halo_bytes_per_rank_step_max", summary_.halo_bytes_per_step_max);
  j.add("migrated_per_step", summary_.immigrants_per_step);
  j.add("load_imbalance", summary_.imbalance);
  j.add("repartitions", summary_.repartitions);
  j.add("ppe_iterations_mean", summary_.ppe_iterations_mean);
  j.add("ppe_pc_lag", (long)p_.ppe_pc_lag);
  j.add("ppe_pc_builds", ppe_.preconditionerBuilds());  // in this run (a restart counts from 0)
  if (p_.scene == SceneType::Wedge) {
    const double b = p_.deadrise, ts = p_.tSeparation();
    const ForceFit &f = summary_.fit;
    j.add("deadrise", b);
    j.add("placement", std::string(placementName(p_.placement)));
    j.add("velocity", p_.velocity);
    j.add("t_sep", ts);
    j.addRaw("window", "[" + std::to_string(p_.window_start * ts) + ", " + std::to_string(p_.window_end * ts) + "]");
    j.add("window_samples", (long)f.samples);
    j.add("force_coefficient", f.coefficient);
    j.add("force_coefficient_raw", f.raw);
    j.add("force_coefficient_raw_se", f.raw_se);
    j.add("force_quadratic", f.quadratic);
    j.add("force_oscillation", f.oscillation);
    j.add("exchange_force_coefficient", summary_.fit_exchange.coefficient);
    j.add("exchange_force_coefficient_raw", summary_.fit_exchange.raw);
    j.add("contact_force_coefficient_raw", summary_.fit_contact.raw);
    j.add("energy_gain_window", summary_.energy.gain);
    j.add("work_pressure_window", summary_.energy.work_pressure);
    j.add("work_contact_window", summary_.energy.work_contact);
    j.add("energy_ratio", summary_.energy.ratio());
    if (p_.energy_budget) {
      char buf[256];
      std::snprintf(buf, sizeof(buf), "{\"predict\": %.10g, \"collide\": %.10g, \"correct\": %.10g, \"shift\": %.10g}",
                    budget_[kPredict], budget_[kCollide], budget_[kCorrect], budget_[kShift]);
      j.addRaw("energy_budget_window", buf);
    }
    j.add("mlm", reference::mlm(b));
    j.add("wagner", reference::wagner(b));
    j.add("von_karman", reference::vonKarman(b));
    j.add("exact_similarity", reference::exactSimilarity(b));
    j.add("paper_mps", reference::paperMps(b));
    j.add("error_vs_mlm", f.coefficient / reference::mlm(b) - 1);
    j.add("error_vs_exact", f.coefficient / reference::exactSimilarity(b) - 1);
    j.add("raw_error_vs_paper_mps", f.raw / reference::paperMps(b) - 1);
  }
  if (p_.scene == SceneType::Immersed) {
    j.add("deadrise", p_.deadrise);
    j.add("placement", std::string(placementName(p_.placement)));
    j.add("wedge_depth", p_.wedge_depth);
    j.add("still_level", summary_.still_level);
    j.add("buoyancy", summary_.buoyancy);
    j.add("force_mean_second_half", summary_.force_mean);
    j.add("force_error_vs_buoyancy", summary_.force_mean / summary_.buoyancy - 1);
  }
  const double p_expected = p_.rho * p_.gravity * (p_.scene == SceneType::Immersed ? summary_.still_level : p_.water_depth);
  j.add("bottom_pressure", summary_.bottom_pressure);
  j.add("bottom_pressure_hydrostatic", p_expected);
  j.add("front", summary_.front);
  PetscCall(writeFileAtomic(comm_, p_.output_dir + "/summary.json", j.str()));

  PetscCall(PetscPrintf(comm_, "mpswedge: %ld steps in %.1f s (%.3g s per step, %.3g us per particle-step), PPE %.1f iterations per step\n",
                        summary_.steps, summary_.wall_seconds, summary_.wall_seconds / std::max(1L, summary_.steps),
                        1e6 * summary_.wall_seconds / std::max(1L, summary_.steps) / std::max(1L, summary_.particles),
                        summary_.ppe_iterations_mean));
  if (p_.scene == SceneType::Wedge) {
    const double b = p_.deadrise;
    const ForceFit &f = summary_.fit;
    PetscCall(PetscPrintf(comm_,
                          "force coefficient C = F/(rho V^3 t) over [%.3f, %.3f] s (%d samples):\n"
                          "  fitted (slamming part) %.4f   raw mean %.4f +- %.4f (noise, batch means)   oscillation %.3f\n"
                          "  collisions with the wedge add %.4f (raw); energy the fluid gained over the window / work of the wall pressures %.3f\n"
                          "  MLM %.4f (error %+.1f%%)   exact similarity %.4f   paper MPS %.2f   Wagner %.3f   von Karman %.3f\n",
                          p_.window_start * p_.tSeparation(), p_.window_end * p_.tSeparation(), f.samples,
                          f.coefficient, f.raw, f.raw_se, f.oscillation, summary_.fit_contact.raw,
                          summary_.energy.ratio(), reference::mlm(b), 100 * (f.coefficient / reference::mlm(b) - 1),
                          reference::exactSimilarity(b), reference::paperMps(b), reference::wagner(b),
                          reference::vonKarman(b)));
    // Only the pairwise (P_j + P_i) gradient defines the momentum-exchange force.
    if (std::isfinite(summary_.fit_exchange.raw))
      PetscCall(PetscPrintf(comm_, "  momentum exchange: fitted %.4f, raw %.4f\n", summary_.fit_exchange.coefficient,
                            summary_.fit_exchange.raw));
  }
  if (p_.scene == SceneType::Immersed)
    PetscCall(PetscPrintf(comm_,
                          "wedge at rest, keel %g m below the water line: Fy %.4g N/m (mean over the second half) against "
                          "Archimedes %.4g N/m at the still level %.5f m (error %+.2f%%)\n",
                          p_.wedge_depth, summary_.force_mean, summary_.buoyancy, summary_.still_level,
                          100 * (summary_.force_mean / summary_.buoyancy - 1)));
  PetscCall(PetscPrintf(comm_, "  particle ids at the end: %s (%ld particles; %ld missing, %ld duplicated)\n",
                        summary_.ids.ok() ? "identical to the start" : "CHANGED", summary_.particles_end,
                        summary_.ids.missing, summary_.ids.duplicated));
  PetscCall(PetscPrintf(comm_, "  bottom pressure %.2f Pa (rho g d = %.2f Pa), outputs in %s\n",
                        summary_.bottom_pressure, p_expected, p_.output_dir.c_str()));
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace mpswedge
