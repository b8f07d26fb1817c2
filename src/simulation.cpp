#include "mpswedge/simulation.hpp"

#include "mpswedge/motion.hpp"
#include "mpswedge/operators.hpp"
#include "mpswedge/reference.hpp"
#include "mpswedge/scene.hpp"

#include <petsctime.h>

#include <cmath>
#include <limits>

namespace mpswedge {

namespace {

// PETSc log stages, one per phase of a step, so -log_view shows where the time goes.
struct Stages {
  PetscLogStage setup, neighbours, operators, assembly, solve, output;
};

PetscErrorCode stages(Stages **out) {
  static Stages st;
  static bool registered = false;
  PetscFunctionBeginUser;
  if (!registered) {
    PetscCall(PetscLogStageRegister("Setup", &st.setup));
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

const char *sceneName(SceneType s) {
  return s == SceneType::Wedge ? "wedge" : s == SceneType::Hydrostatic ? "hydrostatic" : "dambreak";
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
  PetscCheck(size == 1, comm_, PETSC_ERR_SUP,
             "this build runs on one MPI rank; the domain decomposition is not in it yet (got %d ranks)",
             (int)size);

  c_ = latticeConstants(p_.dp, p_.re_density, p_.re_laplacian);
  buildScene(p_, s_);
  nsteps_ = static_cast<PetscInt>(std::llround(p_.t_end / p_.dt));
  summary_.particles = static_cast<long>(s_.owned);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &summary_.particles, 1, MPI_LONG, MPI_SUM, comm_));

  PetscCall(makeOutputDir(comm_, p_.output_dir));
  PetscCall(force_log_.open(comm_, p_.output_dir + "/force.csv", "step,t,Fy,C,Fy_exchange,p_bottom,front,ppe_iterations"));
  PetscCall(searchNeighbours());
  numberDensity(s_, nb_, c_.re_n);
  PetscCall(PetscPrintf(comm_,
                        "mpswedge: case %s (%s), %ld particles, dp %g m, dt %g s, %d steps to t = %g s\n"
                        "  n0 %.6f, lambda/dp^2 %.6f, |F|0 %.6f\n",
                        p_.case_name.c_str(), sceneName(p_.scene), summary_.particles, p_.dp, p_.dt,
                        (int)nsteps_, p_.t_end, c_.n0, c_.lambda / (p_.dp * p_.dp), c_.f0));
  if (p_.scene == SceneType::Wedge)
    PetscCall(PetscPrintf(comm_, "  wedge: deadrise %g deg, breadth %g m, height %g m, %s placement, t_sep %.4f s\n",
                          p_.deadrise, 2 * p_.wedgeHalfBreadth(), p_.wedgeHeightValue(),
                          p_.placement == Placement::Lattice ? "lattice" : "conforming", p_.tSeparation()));
  PetscCall(PetscLogStagePop());
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::searchNeighbours() {
  PetscFunctionBeginUser;
  int ok = buildNeighbourList(s_, c_.re_lap, nb_);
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
  PetscCall(PetscLogStagePush(st->operators));
  predict(s_, nb_, c_, p_, work_a_, work_b_);  // previous list: see motion.hpp
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->neighbours));
  PetscCall(searchNeighbours());
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->operators));
  PetscCall(pressureSource());
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->assembly));
  PetscCall(ppe_.numberUnknowns(s_, nb_, c_, global_row_));
  PetscCall(ppe_.assemble(s_, nb_, c_, source_, global_row_));
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->solve));
  PetscCall(solvePressure(its));
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->operators));
  correct(s_, nb_, c_, p_, work_a_, work_b_);
  PetscCall(PetscLogStagePop());

  PetscCall(PetscLogStagePush(st->output));
  PetscCall(recordLoads(its));
  PetscCall(PetscLogStagePop());
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Collisions at the predicted positions, then n*, the free surface and the mixed source
// (Lee et al. 2011): divergence of u* and deviation of n* from n0.
PetscErrorCode Simulation::pressureSource() {
  PetscFunctionBeginUser;
  collide(s_, nb_, p_);
  numberDensity(s_, nb_, c_.re_n);
  detectSurface(s_, nb_, c_, {p_.surface_beta_low, p_.surface_beta, p_.surface_alpha});
  velocityDivergence(s_, nb_, c_, work_a_);
  source_.resize(s_.owned);
  const double g = p_.ppe_gamma;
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
  if (step_ == 1) PetscCall(checkUnusedOptions(comm_, PETSC_TRUE));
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

// Loads on the wedge and the tank, one row of force.csv.
PetscErrorCode Simulation::recordLoads(PetscInt iterations) {
  Loads loads;
  PetscFunctionBeginUser;
  PetscCall(computeLoads(comm_, s_, p_.tank_length, p_.dp, loads));
  PetscCheck(loads.fluid_ymin > -(p_.wall_layers + p_.dummy_layers) * p_.dp, comm_, PETSC_ERR_FP,
             "step %d (t = %g s): a fluid particle left the tank through the bottom (y = %g m); the run is "
             "unstable, try a smaller -dt",
             (int)step_, t_, loads.fluid_ymin);
  double fy_exchange = std::numeric_limits<double>::quiet_NaN();
  // Momentum exchange is pairwise only for the sum form (Newton's third law holds per pair).
  if (p_.scene == SceneType::Wedge && p_.pressure_gradient == GradientForm::Sum)
    PetscCall(exchangeForce(comm_, s_, nb_, c_, fy_exchange));
  const double C = p_.scene == SceneType::Wedge ? loads.fy / (p_.rho * std::pow(p_.velocity, 3) * t_) : 0.0;
  t_hist_.push_back(t_);
  f_hist_.push_back(loads.fy);
  fx_hist_.push_back(fy_exchange);
  pb_hist_.push_back(loads.p_bottom);
  summary_.front = loads.front;
  PetscCall(force_log_.row(
      {(double)step_, t_, loads.fy, C, fy_exchange, loads.p_bottom, loads.front, (double)iterations}, 7));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::progress(double elapsed) {
  PetscFunctionBeginUser;
  const double eta = elapsed / step_ * (nsteps_ - step_);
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
  while (step_ < nsteps_) {
    PetscCall(step());
    if (step_ % every == 0 || step_ == nsteps_) {
      PetscLogDouble now;
      PetscCall(PetscTime(&now));
      PetscCall(progress(now - wall_start_));
    }
  }
  PetscCall(finish());
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::finish() {
  PetscLogDouble now;
  PetscFunctionBeginUser;
  PetscCall(force_log_.close());
  PetscCall(PetscTime(&now));
  summary_.wall_seconds = now - wall_start_;
  summary_.steps = step_;
  summary_.ppe_iterations_mean = step_ ? double(ppe_its_total_) / step_ : 0;
  if (p_.scene == SceneType::Wedge) {
    const double ts = p_.tSeparation();
    summary_.fit = fitForce(t_hist_, f_hist_, p_.rho, p_.velocity, p_.window_start * ts, p_.window_end * ts);
    summary_.fit_exchange = fitForce(t_hist_, fx_hist_, p_.rho, p_.velocity, p_.window_start * ts, p_.window_end * ts);
  }
  {
    double sum = 0;
    int n = 0;
    for (std::size_t k = pb_hist_.size() * 3 / 4; k < pb_hist_.size(); ++k, ++n) sum += pb_hist_[k];
    summary_.bottom_pressure = n ? sum / n : 0;
  }
  PetscCall(writeSummary());
  if (p_.particles_csv) PetscCall(writeParticlesCsv());
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode Simulation::writeParticlesCsv() {
  PetscFunctionBeginUser;
  // Debugging aid for one rank; the parallel snapshots are HDF5.
  std::string text = "id,kind,body,x,y,u,v,p,n,surface\n";
  char buf[256];
  for (std::size_t i = 0; i < s_.owned; ++i) {
    std::snprintf(buf, sizeof(buf), "%lld,%d,%d,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%d\n", (long long)s_.id[i], s_.kind[i],
                  s_.body[i], s_.x[i], s_.y[i], s_.u[i], s_.v[i], s_.p[i], s_.n[i], (int)s_.surface[i]);
    text += buf;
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
  j.add("gravity", p_.gravity);
  j.add("wall_seconds", summary_.wall_seconds);
  j.add("ppe_iterations_mean", summary_.ppe_iterations_mean);
  if (p_.scene == SceneType::Wedge) {
    const double b = p_.deadrise, ts = p_.tSeparation();
    const ForceFit &f = summary_.fit;
    j.add("deadrise", b);
    j.add("placement", std::string(p_.placement == Placement::Lattice ? "lattice" : "conforming"));
    j.add("velocity", p_.velocity);
    j.add("t_sep", ts);
    j.addRaw("window", "[" + std::to_string(p_.window_start * ts) + ", " + std::to_string(p_.window_end * ts) + "]");
    j.add("window_samples", (long)f.samples);
    j.add("force_coefficient", f.coefficient);
    j.add("force_coefficient_raw", f.raw);
    j.add("force_quadratic", f.quadratic);
    j.add("force_oscillation", f.oscillation);
    j.add("exchange_force_coefficient", summary_.fit_exchange.coefficient);
    j.add("exchange_force_coefficient_raw", summary_.fit_exchange.raw);
    j.add("mlm", reference::mlm(b));
    j.add("wagner", reference::wagner(b));
    j.add("von_karman", reference::vonKarman(b));
    j.add("exact_similarity", reference::exactSimilarity(b));
    j.add("paper_mps", reference::paperMps(b));
    j.add("error_vs_mlm", f.coefficient / reference::mlm(b) - 1);
    j.add("error_vs_exact", f.coefficient / reference::exactSimilarity(b) - 1);
    j.add("raw_error_vs_paper_mps", f.raw / reference::paperMps(b) - 1);
  }
  const double p_expected = p_.rho * p_.gravity * p_.water_depth;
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
                          "  fitted (slamming part) %.4f   raw mean %.4f   oscillation %.3f   (momentum exchange: fitted %.4f, raw %.4f)\n"
                          "  MLM %.4f (error %+.1f%%)   exact similarity %.4f   paper MPS %.2f   Wagner %.3f   von Karman %.3f\n",
                          p_.window_start * p_.tSeparation(), p_.window_end * p_.tSeparation(), f.samples,
                          f.coefficient, f.raw, f.oscillation, summary_.fit_exchange.coefficient,
                          summary_.fit_exchange.raw, reference::mlm(b),
                          100 * (f.coefficient / reference::mlm(b) - 1), reference::exactSimilarity(b),
                          reference::paperMps(b), reference::wagner(b), reference::vonKarman(b)));
  }
  PetscCall(PetscPrintf(comm_, "  bottom pressure %.2f Pa (rho g d = %.2f Pa), outputs in %s\n",
                        summary_.bottom_pressure, p_expected, p_.output_dir.c_str()));
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace mpswedge
