// Every parameter of a run. Values come from the case file, overridden by the command
// line; processOptions() reads them all once, between PetscOptionsBegin/End, so that
// -help lists every one with its value, and checks each against its allowed range.
#pragma once

#include "mpswedge/outline.hpp"
#include "mpswedge/petsc_compat.hpp"

#include <string>
#include <utility>

namespace mpswedge {

// Immersed: the wedge held at rest with its keel -wedge_depth below the still water line, the
// water around it still: the static check of the force integral (buoyancy).
enum class SceneType { Wedge, Hydrostatic, DamBreak, Immersed };
enum class Placement { Lattice, Conforming };
// How first-kind wall particles take their pressure inside the PPE (docs/method.md).
enum class WallPressure { Poisson = 0, Neumann = 1 };
// Pressure-gradient model: Sum (P_j + P_i, the paper's eq. 4), Min (P_j - P_min, Koshizuka &
// Oka), Diff (P_j - P_i) or Corrected (P_j - P_i with the corrective matrix of Khayyer & Gotoh
// 2011, exact for linear fields whatever the neighbour arrangement).
enum class GradientForm { Sum = 0, Min = 1, Diff = 2, Corrected = 3 };

// The divergence in the PPE source: the MPS divergence operator, or the one read off the rate
// of change of the number density (docs/method.md).
enum class SourceDivergence { Standard = 0, DensityRate = 1 };

// How the shift scales (docs/method.md, "Particle shifting"): Fixed, dr = -A l0^2 grad C every
// step; Velocity, dr = -A l0 |u| dt grad C (Skillen et al. 2013), a shift in proportion to how
// far the particle moves in the step.
enum class ShiftScale { Fixed = 0, Velocity = 1 };

// The pressure scheme (docs/method.md, "The consistent scheme"). Paper: the MPS Laplacian of
// radius re_lap, the MPS divergence in the source, the gradient of -pressure_gradient in the
// correction, Koshizuka's collisions (Chen, Rao & Wan 2017). Consistent: one weight family
// for the gradient G and divergence D, both corrected to be exact for linear fields on any
// arrangement; a compact Laplacian of the same radius (or the product D G); rows that blend
// into the surface's P = 0 where their support is partly air (wall rows too, so a wall
// particle takes its share of the water's pressure as the water reaches it); and collisions
// that separate positions without a velocity kick.
enum class Scheme { Paper = 0, Consistent = 1 };
// The consistent scheme's PPE operator: the compact MPS Laplacian of radius re_n (an
// approximate projection), or D G (an exact one, which needs -consistent_stabilisation).
enum class ConsistentOperator { Laplacian = 0, Product = 1 };
// Weight w(r) of the pairs in G and D (a_ij = M^-1 r_ij w): the MPS kernel over r^2, the
// kernel itself, or (1 - r/re)^2, which vanishes smoothly at re and stays bounded as r -> 0.
enum class ConsistentWeight { Mps = 0, Kernel = 1, Quadratic = 2 };
// How the collision model separates a pair that comes closer than collision_distance:
// Velocity, Koshizuka's restitution kick; Position, the pair moved apart, velocities kept.
enum class CollisionMode { Velocity = 0, Position = 1 };
// The velocity a wall neighbour shows the consistent scheme's divergence: Rigid, its own;
// Slip, its own normal one and the water's mean along it; Normal, each pair's relative
// velocity along the wall's normal only (docs/method.md, "The wall's velocity in the divergence").
enum class WallVelocity { Rigid = 0, Slip = 1, Normal = 2 };
// The body's outline (outline.hpp): the paper's wedge (with vertical sides above knuckles when
// -side_height > 0), a circular cylinder, or a polyline read from a file.
enum class BodyShape { Wedge = 0, Cylinder = 1, Points = 2 };
// How the body moves (body_motion.hpp): a constant velocity, a velocity table, free fall.
enum class MotionKind { Prescribed = 0, Table = 1, Free = 2 };

struct Params {
  std::string case_name;   // name of the case (file stem)
  std::string case_path;   // case file actually read
  SceneType scene = SceneType::Wedge;

  // Tank and water (m). The tank's inner bottom-left corner is the origin.
  double tank_length = 3.0, tank_height = 1.5;
  double water_depth = 1.0, water_length = 0;  // water_length 0: the whole tank
  int wall_layers = 1, dummy_layers = 2;

  // Discretisation.
  double dp = 0.005, dt = 0.0002, t_end = 0.15;
  bool dt_auto = false, t_end_auto = false;  // -dt auto, -t_end auto: derived in processOptions
  // -dp without -dt: dt is the case file's (dt, dp) pair scaled to this dp; {0, 0}: not scaled.
  std::pair<double, double> dt_scaled_from{0, 0};
  double re_density = 2.1, re_laplacian = 4.0;  // in units of dp
  double initial_jitter = 0;  // random displacement of the water particles at t = 0, units of dp
  PetscInt initial_jitter_seed = 0;  // which realisation of that displacement
  // Shifting iterations at t = 0 that relax the (jittered) water to a uniform, disordered
  // arrangement before the first step (docs/method.md, "A disordered start"); 0: none.
  PetscInt initial_relax = 0;

  // Physics.
  double rho = 1000, nu = 1e-6, gravity = 9.81;

  // Wedge: keel at the still water line at t = 0, moving down at constant velocity.
  double velocity = 1.0, deadrise = 30, wedge_breadth = 0, wedge_height = 0, wedge_x = -1;
  double wedge_depth = 0;  // immersed scene: the keel's depth below the still water line (m)
  Placement placement = Placement::Conforming;

  // Pressure Poisson equation and stabilisation.
  // The default: the smoother force, kept as dt alone is refined (docs/method.md, "The
  // consistent scheme", "Why it is the default"); -scheme paper is the paper's, bit for bit.
  Scheme scheme = Scheme::Consistent;
  ConsistentOperator consistent_operator = ConsistentOperator::Laplacian;
  ConsistentWeight consistent_weight = ConsistentWeight::Quadratic;
  // Product: weight of the compact Laplacian added to D G, which has no hold on the pressure
  // modes the gradient cannot see (checkerboards).
  double consistent_stabilisation = 1;
  // How walls enter D (WallVelocity): with Slip and Normal the water sliding along a wall is
  // no divergence. Normal by default: of the three it alone stays smooth at every dt.
  WallVelocity consistent_wall_velocity = WallVelocity::Normal;
  PetscBool consistent_surface_blend = PETSC_TRUE;  // rows (fluid, wall) blend into P = 0 for n/n0 in [beta_low, beta)
  CollisionMode consistent_collisions = CollisionMode::Position;
  CollisionMode collisionMode() const { return scheme == Scheme::Paper ? CollisionMode::Velocity : consistent_collisions; }
  double ppe_gamma = 0.01;
  // > 0: the time step at which ppe_gamma holds; at another dt the density weight is
  // ppe_gamma (dt / ppe_gamma_dt)^2, so that the density term's stiffness gamma rho / dt^2
  // stays that of ppe_gamma_dt and dt can be refined alone (docs/method.md). 0: off.
  double ppe_gamma_dt = 0;
  // Consistent scheme, > 0 (>= dt): the time over which the source removes what its
  // projection cannot (the divergence the last correction left, and the density deviation),
  // in place of one step; the divergence made within the step is still removed at once.
  // Then the pressure that this part drives does not grow as dt falls (docs/method.md). 0: dt.
  double consistent_relaxation_time = 0;
  bool relaxation_from_case = false;  // set to the case's step at this dp, -dt being below it
  // Consistent scheme: the largest gain of the shift on any lattice mode (shifting.hpp); the
  // velocity form's |u| dt is limited to keep it. 1: no mode overshoots; 0: no limit.
  double consistent_shift_gain = 1;
  // Width, in |F|/|F|^0, of the band below surface_alpha over which a consistent PPE row blends
  // into P = 0 as its particle's asymmetry rises (with -consistent_surface_blend); 0: by n only.
  double consistent_asymmetry_blend = 0.2;
  // Consistent scheme, > 0: the density term of the source measures n with a Wendland C2
  // kernel of this radius (units of l0, self included), whose sum follows the water's volume
  // on a disordered set where the MPS kernel's reads its arrangement; 0: the MPS n (re_density).
  double consistent_density_radius = 0;
  double densityRadius() const { return scheme == Scheme::Consistent ? consistent_density_radius : 0; }
  double asymmetryBlendWidth() const {
    return scheme == Scheme::Consistent && consistent_surface_blend ? consistent_asymmetry_blend : 0;
  }
  double shiftGainMax() const { return scheme == Scheme::Consistent ? consistent_shift_gain : 0; }
  double relaxationTime() const { return scheme == Scheme::Consistent ? consistent_relaxation_time : 0; }
  // The share of the last correction's residual divergence that the next source leaves out.
  double residualCarry() const { return relaxationTime() > 0 ? 1 - dt / relaxationTime() : 0; }
  // The density weight of the PPE source at this dt.
  double densityWeight() const {
    const double t = relaxationTime() > 0 ? relaxationTime() : ppe_gamma_dt;
    return t > 0 ? ppe_gamma * (dt / t) * (dt / t) : ppe_gamma;
  }
  SourceDivergence ppe_divergence = SourceDivergence::Standard;
  double ppe_pmat_radius = 2.1;  // preconditioner from the Laplacian of this radius (units of dp); 0: the operator
  PetscInt ppe_pc_lag = 1;       // steps a BoomerAMG set-up serves (1: a new one every step)
  WallPressure wall_pressure = WallPressure::Neumann;
  GradientForm pressure_gradient = GradientForm::Min;
  double surface_alpha = 0.9, surface_beta = 0.97, surface_beta_low = 0.8;
  PetscBool clamp_negative_pressure = PETSC_TRUE;
  double collision_distance = 0.8, collision_restitution = 0.2;  // distance in units of dp
  double cfl_max = 0.25;
  // Particle shifting after the correction (docs/method.md): dr = -A l0^2 grad C (fixed) or
  // -A l0 |u| dt grad C (velocity), |dr| <= max l0. Each form has its own default A, the
  // same shift where the water moves at V at the paper's step (V dt / l0 = 0.04).
  static constexpr double kShiftFixedDefault = 0.2, kShiftVelocityDefault = 5;
  double shift_coefficient = kShiftVelocityDefault, shift_max = 0.2;
  ShiftScale shift_scale = ShiftScale::Velocity;
  PetscBool shift_velocity = PETSC_FALSE;  // carry the velocity to the shifted position (Taylor)

  // The body's motion: -velocity (down) and -velocity_x are the prescribed velocity, or the
  // initial one in free fall; -velocity_table the file of a table motion; -body_mass (kg per
  // metre of span) the free-falling body's.
  MotionKind motion = MotionKind::Prescribed;
  // The body: its shape, the wedge's vertical sides above the knuckles, the cylinder's
  // radius, the points file, and a heel angle (deg, counterclockwise) about the reference point.
  BodyShape body = BodyShape::Wedge;
  double side_height = 0, radius = 0, heel = 0;
  double body_half_breadth = 0, body_top = 0;  // derived (checkBody): half the breadth, the height above the keel
  std::string body_points;
  Outline body_points_outline;  // derived (checkBody): the file's outline, read once, about the reference point
  std::string probes;  // pressure gauges on the body: a file of 'x y length' rows (probes.hpp)
  double velocity_x = 0, body_mass = 0;
  PetscBool body_added_mass = PETSC_TRUE;
  double body_inertia = 0;  // free fall: moment of inertia about the reference point (kg m^2/m); > 0: 3 degrees of freedom  // free fall: the added-mass term that keeps a light body stable
  std::string velocity_table;

  // Force fit window, in units of Wagner's t_sep.
  double window_start = 0.2, window_end = 0.9;

  // Domain decomposition: repartition when max/mean owned particles exceeds this.
  double repartition_imbalance = 1.2;

  // Output.
  std::string output_dir;
  PetscInt progress_interval = 0;  // steps between progress lines; 0: about 20 lines per run
  PetscBool particles_csv = PETSC_FALSE;  // write every particle's final state to particles.csv
  PetscBool force_attribution = PETSC_FALSE;  // attribution.csv: which PPE sources make the force (attribution.hpp)
  PetscBool energy_budget = PETSC_FALSE;  // the fluid's energy change per phase of the step (summary.json)
  // HDF5 snapshots (which are also checkpoints): every output_interval seconds of physical
  // time and/or every output_interval_steps steps; both 0: none.
  double output_interval = 0;
  PetscInt output_interval_steps = 0;
  std::string restart;  // snapshot to resume from; empty: start at t = 0
  // A restart whose physics options differ from the snapshot's stops unless this is set.
  PetscBool restart_allow_changes = PETSC_FALSE;
  PetscBool overwrite = PETSC_FALSE;  // replace another run's outputs in output_dir
  double memory_limit_gb = 0;         // memory the run may use per node (GB); 0: 0.9 of what is available
  double spray_limit = 0.001;         // fraction of the particles that may leave over the tank's top
  // Batch jobs: stop with a checkpoint before this many seconds of wall time; 0: no limit.
  double wall_time_limit = 0;

  // Derived by processOptions.
  bool hasWedge() const { return scene == SceneType::Wedge || scene == SceneType::Immersed; }
  double tanb() const;
  double wedgeHalfBreadth() const;  // B / 2
  double wedgeHeightValue() const;  // H
  double tSeparation() const;       // Wagner's t_sep = (B/2) / (k V)
};

// The names the options, summary.json and the snapshots use.
const char *sceneName(SceneType s);
const char *placementName(Placement p);
const char *wallPressureName(WallPressure w);
const char *gradientName(GradientForm f);
const char *divergenceName(SourceDivergence d);
const char *shiftScaleName(ShiftScale s);
const char *schemeName(Scheme s);
const char *consistentOperatorName(ConsistentOperator o);
const char *consistentWeightName(ConsistentWeight w);
const char *wallVelocityName(WallVelocity w);
const char *collisionModeName(CollisionMode m);
const char *motionName(MotionKind m);
const char *bodyShapeName(BodyShape b);

// The case names in cases/ (or $MPSWEDGE_CASES), sorted, comma-separated.
std::string availableCases();

// Loads -case (a name in cases/ or a path) into the options database without overriding
// what the command line gave, then reads and checks every option. Collective.
PetscErrorCode processOptions(MPI_Comm comm, Params &p);
// The body's options (shape, size, placement over the water), from processOptions: sets
// body_half_breadth and body_top. Collective.
PetscErrorCode checkBody(MPI_Comm comm, Params &p);
// The rest of processOptions' checks, in the order it calls them (src/options_check.cpp): each
// option against its range (its row in option_table.cpp) and the ranges that depend on
// another option's choice; the body, its motion and the run's length (sets t_end auto); the
// time step against its stability bound (sets dt auto); the scheme's options together.
PetscErrorCode checkRanges(MPI_Comm comm, const Params &p);
PetscErrorCode checkBodyAndMotion(MPI_Comm comm, Params &p);
PetscErrorCode boundTimeStep(MPI_Comm comm, Params &p);
PetscErrorCode checkSchemeOptions(MPI_Comm comm, const Params &p);

// Stops with an error naming every option that was given but never used (misspelt ones).
// Before the first pressure solve, -ppe_ options are left for that solve to read.
PetscErrorCode checkUnusedOptions(MPI_Comm comm, PetscBool after_first_solve);

}  // namespace mpswedge
