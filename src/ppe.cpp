#include "mpswedge/ppe.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace mpswedge {

PressureSolver::~PressureSolver() {
  // Destructors cannot propagate PETSc errors; these calls only free memory.
  (void)MatDestroy(&A_);
  (void)MatDestroy(&P_);
  (void)VecDestroy(&b_);
  (void)VecDestroy(&x_);
  (void)KSPDestroy(&ksp_);
}

namespace {
// True when particle i (a wall) has a fluid neighbour within re_n.
bool touchesFluid(const ParticleStore &s, const NeighbourList &nb, const LatticeConstants &c, std::size_t i) {
  const double re2 = c.re_n * c.re_n;
  for (std::size_t k = nb.begin(i); k < nb.end(i); ++k) {
    const std::size_t j = nb.index[k];
    if (!s.isFluid(j)) continue;
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
    if (dx * dx + dy * dy < re2) return true;
  }
  return false;
}
}  // namespace

PetscErrorCode PressureSolver::setup(MPI_Comm comm, WallPressure wall_rows, double rho, double gravity) {
  PC pc;
  PetscFunctionBeginUser;
  comm_ = comm;
  wall_rows_ = wall_rows;
  rho_ = rho;
  gravity_ = gravity;
  PetscCall(KSPCreate(comm, &ksp_));
  PetscCall(KSPSetOptionsPrefix(ksp_, "ppe_"));
  // CG needs the symmetric matrix of Poisson wall rows; Neumann rows break the symmetry.
  PetscCall(KSPSetType(ksp_, wall_rows == WallPressure::Poisson ? KSPCG : KSPGMRES));
  PetscCall(KSPGetPC(ksp_, &pc));
  PetscCall(PCSetType(pc, PCHYPRE));
  PetscCall(PCHYPRESetType(pc, "boomeramg"));
  // Relative tolerance on the preconditioned residual; the previous step's pressure is the
  // initial guess, so few iterations are needed once the flow is established.
  PetscCall(KSPSetTolerances(ksp_, 1e-8, 1e-30, PETSC_DEFAULT, 500));
  PetscCall(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
  // BoomerAMG defaults for these 2D particle Laplacians (about 50 entries a row), measured in
  // docs/validation.md ("PPE solver"): HMIS coarsening with ext+i interpolation, P_max 4,
  // one level of aggressive coarsening and strong threshold 0.5 cut the set-up cost, which
  // dominates because the operator changes every step. Options on the command line win.
  const char *amg[][2] = {{"-ppe_pc_hypre_boomeramg_coarsen_type", "HMIS"},
                          {"-ppe_pc_hypre_boomeramg_interp_type", "ext+i"},
                          {"-ppe_pc_hypre_boomeramg_P_max", "4"},
                          {"-ppe_pc_hypre_boomeramg_agg_nl", "1"},
                          {"-ppe_pc_hypre_boomeramg_strong_threshold", "0.5"}};
  for (const auto &o : amg) {
    PetscBool set;
    PetscCall(PetscOptionsHasName(NULL, NULL, o[0], &set));
    if (!set) PetscCall(PetscOptionsSetValue(NULL, o[0], o[1]));
  }
  PetscCall(KSPSetFromOptions(ksp_));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode PressureSolver::numberUnknowns(const ParticleStore &s, const NeighbourList &nb,
                                              const LatticeConstants &c, std::vector<PetscInt> &global_row) {
  PetscFunctionBeginUser;
  global_row.assign(s.size(), -1);
  nlocal_ = 0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (!s.inPressureSystem(i) || s.surface[i]) continue;
    if (wall_rows_ == WallPressure::Neumann && s.isWall(i) && !touchesFluid(s, nb, c, i)) continue;
    global_row[i] = nlocal_++;
  }
  PetscCallMPI(MPI_Exscan(&nlocal_, &first_row_, 1, MPIU_INT, MPI_SUM, comm_));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  if (rank == 0) first_row_ = 0;
  for (std::size_t i = 0; i < s.owned; ++i)
    if (global_row[i] >= 0) global_row[i] += first_row_;
  PetscFunctionReturn(PETSC_SUCCESS);
}

// One CSR of the PPE rows: fluid (and Poisson wall) rows are the MPS Laplacian with radius
// re_l and normalisation coef; Neumann wall rows always use re_n.
void PressureSolver::buildRows(const ParticleStore &s, const NeighbourList &nb, const LatticeConstants &c,
                               double re_l, double coef, const std::vector<double> *source,
                               const std::vector<PetscInt> &global_row, Csr &m) const {
  const double re2 = re_l * re_l;
  m.ia.assign(1, 0);
  m.ja.clear();
  m.va.clear();
  m.rhs.clear();
  m.ja.reserve(nb.pairs());
  m.va.reserve(nb.pairs());
  std::vector<std::pair<PetscInt, PetscScalar>> row;
  // Appends the diagonal, then the row in column order (MatCreateMPIAIJWithArrays wants sorted rows).
  auto finishRow = [&](PetscInt diag_col, double diag, double b) {
    row.emplace_back(diag_col, diag);
    std::sort(row.begin(), row.end());
    for (const auto &e : row) {
      m.ja.push_back(e.first);
      m.va.push_back(e.second);
    }
    m.ia.push_back(static_cast<PetscInt>(m.ja.size()));
    m.rhs.push_back(b);
  };
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (global_row[i] < 0) continue;
    row.clear();
    double diag = 0;
    if (wall_rows_ == WallPressure::Neumann && s.isWall(i)) {
      // Neumann row (after Adami, Hu & Adams 2012, for a wall at constant velocity):
      // sum_f W (P_w - P_f) = rho sum_f W g.(r_w - r_f), with W at radius re_n, scaled like
      // the Laplacian rows. Surface fluid neighbours have P_f = 0.
      const double re2n = c.re_n * c.re_n, cn = 4.0 / (c.n0_lap * c.lambda);
      double b = 0;
      for (std::size_t k = nb.begin(i); k < nb.end(i); ++k) {
        const std::size_t j = nb.index[k];
        if (!s.isFluid(j)) continue;
        const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], r2 = dx * dx + dy * dy;
        if (r2 >= re2n) continue;
        const double a = cn * kernel(std::sqrt(r2), c.re_n);
        diag += a;
        if (global_row[j] >= 0) row.emplace_back(global_row[j], -a);
        b += a * rho_ * gravity_ * dy;  // g.(r_w - r_f) = -g (y_w - y_f) = g dy
      }
      finishRow(global_row[i], diag, b);
      continue;
    }
    for (std::size_t k = nb.begin(i); k < nb.end(i); ++k) {
      const std::size_t j = nb.index[k];
      if (!s.inPressureSystem(j)) continue;
      const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], r2 = dx * dx + dy * dy;
      if (r2 >= re2) continue;
      const double a = coef * kernel(std::sqrt(r2), re_l);
      diag += a;  // surface neighbours: P_j = 0 (Dirichlet)
      if (global_row[j] >= 0) row.emplace_back(global_row[j], -a);
    }
    finishRow(global_row[i], diag, source ? -(*source)[i] : 0.0);
  }
}

PetscErrorCode PressureSolver::assemble(const ParticleStore &s, const NeighbourList &nb,
                                        const LatticeConstants &c, const std::vector<double> &source,
                                        const std::vector<PetscInt> &global_row) {
  PetscFunctionBeginUser;
  Csr a;
  buildRows(s, nb, c, c.re_lap, 4.0 / (c.n0_lap * c.lambda), &source, global_row, a);  // 2D/(n0 lambda)
  PetscCall(MatDestroy(&A_));
  PetscCall(MatDestroy(&P_));
  PetscCall(VecDestroy(&b_));
  PetscCall(VecDestroy(&x_));
  // The sparsity changes every step; building from CSR gives exact preallocation at once.
  PetscCall(MatCreateMPIAIJWithArrays(comm_, nlocal_, nlocal_, PETSC_DETERMINE, PETSC_DETERMINE, a.ia.data(),
                                      a.ja.data(), a.va.data(), &A_));
  if (wall_rows_ == WallPressure::Poisson) PetscCall(MatSetOption(A_, MAT_SYMMETRIC, PETSC_TRUE));
  if (pmat_.re_lap > 0) {
    // The preconditioner is built from the Laplacian of a smaller radius: about a quarter of
    // the entries at 2.1 l0, so a cheaper BoomerAMG set-up, for a few more iterations.
    Csr pm;
    buildRows(s, nb, c, pmat_.re_lap, 4.0 / (pmat_.n0_lap * pmat_.lambda), nullptr, global_row, pm);
    PetscCall(MatCreateMPIAIJWithArrays(comm_, nlocal_, nlocal_, PETSC_DETERMINE, PETSC_DETERMINE, pm.ia.data(),
                                        pm.ja.data(), pm.va.data(), &P_));
  }
  PetscCall(MatCreateVecs(A_, &x_, &b_));
  {
    PetscScalar *bb;
    PetscCall(VecGetArray(b_, &bb));
    std::copy(a.rhs.begin(), a.rhs.end(), bb);
    PetscCall(VecRestoreArray(b_, &bb));
  }
  {
    PetscScalar *xx;
    PetscCall(VecGetArray(x_, &xx));
    PetscInt r = 0;
    for (std::size_t i = 0; i < s.owned; ++i)
      if (global_row[i] >= 0) xx[r++] = s.p[i];
    row_.assign(global_row.begin(), global_row.begin() + static_cast<long>(s.owned));
    PetscCall(VecRestoreArray(x_, &xx));
  }
  // The number of unknowns changes as the free surface moves: drop the old operators and
  // preconditioner data (KSPReset keeps the KSP and PC types and their options).
  PetscCall(KSPReset(ksp_));
  PetscCall(KSPSetOperators(ksp_, A_, P_ ? P_ : A_));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode PressureSolver::solve(ParticleStore &s, PressureSolveStats &stats) {
  KSPConvergedReason reason;
  PetscFunctionBeginUser;
  PetscCall(VecGetSize(b_, &stats.unknowns));
  if (stats.unknowns > 0) {
    PetscCall(KSPSolve(ksp_, b_, x_));
    PetscCall(KSPGetConvergedReason(ksp_, &reason));
    PetscCall(KSPGetIterationNumber(ksp_, &stats.iterations));
    PetscCall(KSPGetResidualNorm(ksp_, &stats.residual));
    PetscCheck(reason > 0, comm_, PETSC_ERR_NOT_CONVERGED,
               "pressure solve did not converge: %s after %d iterations (see -ppe_ksp_converged_reason, "
               "-ppe_ksp_rtol, -ppe_ksp_max_it)",
               KSPConvergedReasons[reason], (int)stats.iterations);
  } else {
    stats.iterations = 0;
    stats.residual = 0;
  }
  const PetscScalar *xx;
  PetscCall(VecGetArrayRead(x_, &xx));
  PetscInt r = 0;
  for (std::size_t i = 0; i < s.owned; ++i) s.p[i] = row_[i] >= 0 ? xx[r++] : 0;
  PetscCall(VecRestoreArrayRead(x_, &xx));
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace mpswedge
