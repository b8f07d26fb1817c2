// The options' checks once they are read (options.cpp): each message names the option, its
// value and what is allowed. Some set what follows from the options (t_end auto, dt auto).
#include "mpswedge/option_table.hpp"
#include "mpswedge/params.hpp"

#include <algorithm>
#include <cmath>

namespace mpswedge {

PetscErrorCode checkRanges(MPI_Comm comm, const Params &p) {
  PetscFunctionBeginUser;
  PetscCall(checkOptionRanges(comm, p));  // each option against its row's range (option_table.cpp)
  PetscCheck(p.water_depth >= 4 * p.dp && p.water_length >= 4 * p.dp, comm, PETSC_ERR_USER_INPUT,
             "-dp %g: too coarse for the water block (%g x %g m); allowed dp <= %g", p.dp,
             p.water_length, p.water_depth, std::min(p.water_depth, p.water_length) / 4);
  PetscCheck(p.t_end > 0, comm, PETSC_ERR_USER_INPUT, "-t_end %g: must be > 0", p.t_end);
  {
    const bool fixed = p.shift_scale == ShiftScale::Fixed;
    PetscCheck(p.shift_coefficient >= 0 && p.shift_coefficient <= (fixed ? 1 : 10), comm, PETSC_ERR_USER_INPUT,
               "-shift_coefficient %g: must be in %s with -shift_scale %s (0: no shifting)", p.shift_coefficient,
               fixed ? "[0, 1]" : "[0, 10]", shiftScaleName(p.shift_scale));
  }
  PetscCheck(p.scheme == Scheme::Paper || p.ppe_pc_lag == 1, comm, PETSC_ERR_USER_INPUT,
             "-ppe_pc_lag %d with -scheme consistent: allowed only 1 (its operator is made anew each step)",
             (int)p.ppe_pc_lag);
  PetscCheck(p.scheme == Scheme::Paper || p.ppe_divergence == SourceDivergence::Standard, comm, PETSC_ERR_USER_INPUT,
             "-ppe_divergence %s with -scheme consistent: allowed only standard (the scheme's divergence is its own)",
             divergenceName(p.ppe_divergence));
  PetscCheck(p.scheme == Scheme::Paper || p.wall_pressure == WallPressure::Neumann, comm, PETSC_ERR_USER_INPUT,
             "-wall_pressure %s with -scheme consistent: allowed only neumann", wallPressureName(p.wall_pressure));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode checkBodyAndMotion(MPI_Comm comm, Params &p) {
  PetscFunctionBeginUser;
  PetscCheck(p.scene == SceneType::Immersed || p.wedge_depth == 0, comm, PETSC_ERR_USER_INPUT,
             "-wedge_depth %g: only for -scene immersed (a wedge scene starts with the keel at the water line)",
             p.wedge_depth);
  PetscCheck(p.motion != MotionKind::Free || p.body_mass > 0, comm, PETSC_ERR_USER_INPUT,
             "-body_mass %g: must be > 0 (kg per metre of span) with -motion free", p.body_mass);
  PetscCheck(p.body_inertia == 0 || p.motion == MotionKind::Free, comm, PETSC_ERR_USER_INPUT,
             "-body_inertia %g: only for -motion free", p.body_inertia);
  PetscCheck(p.motion == MotionKind::Free || p.body_mass == 0, comm, PETSC_ERR_USER_INPUT,
             "-body_mass %g: only for -motion free", p.body_mass);
  PetscCheck(p.motion == MotionKind::Table || p.velocity_table.empty(), comm, PETSC_ERR_USER_INPUT,
             "-velocity_table %s: only for -motion table", p.velocity_table.c_str());
  PetscCheck(p.motion != MotionKind::Table || !p.velocity_table.empty(), comm, PETSC_ERR_USER_INPUT,
             "-motion table: needs -velocity_table FILE (rows 't vx vy')");
  PetscCheck(p.motion == MotionKind::Prescribed || p.scene == SceneType::Wedge, comm, PETSC_ERR_USER_INPUT,
             "-motion %s: only for -scene wedge (an entering body)", motionName(p.motion));
  if (p.hasWedge()) PetscCall(checkBody(comm, p));
  if (p.scene == SceneType::Immersed) {
    const double H = p.wedgeHeightValue();
    PetscCheck(p.wedge_depth >= 2 * p.dp && p.wedge_depth <= H - 2 * p.dp, comm, PETSC_ERR_USER_INPUT,
               "-wedge_depth %g: allowed [%g, %g] m (2 dp below the water line to 2 dp under the deck)",
               p.wedge_depth, 2 * p.dp, H - 2 * p.dp);
    PetscCheck(p.wedge_depth < p.water_depth - 3 * p.dp, comm, PETSC_ERR_USER_INPUT,
               "-wedge_depth %g: the keel would touch the tank bottom; allowed < %g m", p.wedge_depth,
               p.water_depth - 3 * p.dp);
  }
  if (p.scene == SceneType::Wedge) {
    if (p.t_end_auto) p.t_end = 1.2 * p.tSeparation();
    const double keel_travel = p.velocity * p.t_end;
    PetscCheck(keel_travel < p.water_depth - 3 * p.dp, comm, PETSC_ERR_USER_INPUT,
               "-t_end %g: the keel would hit the tank bottom; allowed t_end < %g s", p.t_end,
               (p.water_depth - 3 * p.dp) / p.velocity);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode boundTimeStep(MPI_Comm comm, Params &p) {
  PetscFunctionBeginUser;
  double u_ref = std::sqrt(2.0 * p.gravity * p.water_depth);  // free-fall speed over the depth
  // Wagner's spray root runs at dc/dt = k V and the jet at about twice that.
  // Another body: twice the root speed of a 27 deg wedge's (the Courant check of each step
  // stops a run whose jet is faster).
  if (p.scene == SceneType::Wedge)
    u_ref = std::max({u_ref, p.velocity, (p.body == BodyShape::Wedge ? M_PI / p.tanb() : 2 * M_PI) * p.velocity});
  const double dt_max_cfl = p.cfl_max * p.dp / std::max(u_ref, 1e-12);
  const double dt_max_visc = p.nu > 0 ? 0.2 * p.dp * p.dp / p.nu : dt_max_cfl;
  const double dt_max = std::min(dt_max_cfl, dt_max_visc);
  if (p.dt_auto) {
    // 0.8 of the bound, rounded down to two significant digits.
    const double scale = std::pow(10.0, std::floor(std::log10(0.8 * dt_max)) - 1);
    p.dt = std::floor(0.8 * dt_max / scale) * scale;
  }
  PetscCheck(p.dt > 0 && p.dt <= dt_max, comm, PETSC_ERR_USER_INPUT,
             "-dt %g: unstable; allowed 0 < dt <= %g s (cfl_max %g * dp / u_ref, u_ref = %g m/s; "
             "viscous bound %g s)",
             p.dt, dt_max, p.cfl_max, u_ref, dt_max_visc);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode checkSchemeOptions(MPI_Comm comm, const Params &p) {
  PetscFunctionBeginUser;
  PetscCheck(!p.force_attribution || p.hasWedge(), comm, PETSC_ERR_USER_INPUT,
             "-force_attribution with -scene %s: there is no body whose force it splits; allowed with -scene wedge "
             "or immersed",
             sceneName(p.scene));
  PetscCheck(!p.force_attribution || p.restart.empty(), comm, PETSC_ERR_USER_INPUT,
             "-force_attribution with -restart: not supported (attribution.csv covers one run from its start); "
             "run it from step 0");
  PetscCheck(p.consistent_relaxation_time == 0 || p.consistent_relaxation_time >= p.dt, comm, PETSC_ERR_USER_INPUT,
             "-consistent_relaxation_time %g: must be 0 (one step) or >= dt = %g s", p.consistent_relaxation_time, p.dt);
  PetscCheck(p.relaxationTime() == 0 || p.ppe_gamma_dt == 0, comm, PETSC_ERR_USER_INPUT,
             "-ppe_gamma_dt %g with -consistent_relaxation_time %g: give one (the relaxation time also sets the "
             "density weight, ppe_gamma (dt / T)^2)",
             p.ppe_gamma_dt, p.consistent_relaxation_time);
  PetscCheck(p.densityWeight() <= 1, comm, PETSC_ERR_USER_INPUT,
             "-ppe_gamma_dt %g: the density weight ppe_gamma (dt / ppe_gamma_dt)^2 = %g exceeds 1 at dt %g s; "
             "allowed ppe_gamma_dt >= dt sqrt(ppe_gamma) = %g s",
             p.ppe_gamma_dt, p.densityWeight(), p.dt, p.dt * std::sqrt(p.ppe_gamma));
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace mpswedge
