// Momentum and energy bookkeeping of the wedge's loads: the collision force on the wedge is
// exactly what the collisions take from the fluid, and the energy balance of a history that
// conserves energy is exactly 1.
#include "mpswedge/force.hpp"
#include "mpswedge/motion.hpp"
#include "test_util.hpp"

#include <cmath>

using namespace mpswedge;

TEST_CASE("collisions with the wedge: its force is the fluid's momentum change per step", "[balance]") {
  Params p;
  p.scheme = Scheme::Paper;  // its collisions kick velocities (the consistent scheme's move positions)
  p.dp = 0.01;
  p.dt = 0.0004;
  p.rho = 1000;
  p.collision_distance = 0.8;
  p.collision_restitution = 0.2;
  ParticleStore s;
  // Two fluid particles under a row of wedge wall particles moving down at 1 m/s, closer than
  // the collision distance; a third fluid particle hits the first one from the side.
  const double V = 1.0, d = 0.6 * p.dp;
  for (int k = 0; k < 3; ++k) s.add(10 + k, Kind::Wall, Body::Wedge, k * p.dp, d);
  s.add(0, Kind::Fluid, Body::None, 0.0, 0.0);
  s.add(1, Kind::Fluid, Body::None, 1.3 * p.dp, 0.1 * p.dp);
  s.add(2, Kind::Fluid, Body::None, -0.7 * p.dp, 0.1 * p.dp);
  // A fourth, away from the others, falls onto a tank wall particle: that collision is not
  // the wedge's.
  s.add(3, Kind::Fluid, Body::None, 0.1, 0.0);
  s.add(20, Kind::Wall, Body::Tank, 0.1, -0.6 * p.dp);
  s.owned = s.size();
  for (std::size_t i = 0; i < 3; ++i) s.v[i] = -V;
  s.u[3] = 0.1, s.v[3] = 0.3;
  s.u[4] = -0.2, s.v[4] = 0.5;
  s.u[5] = 0.8, s.v[5] = 0.0;
  s.v[6] = -0.5;
  NeighbourList nb;
  REQUIRE(buildNeighbourList(s, 4.0 * p.dp, nb, 2.1 * p.dp));
  double before_x = 0, before_y = 0;
  for (std::size_t i = 3; i < 6; ++i) before_x += s.u[i], before_y += s.v[i];
  double fy = 0;
  const std::size_t hits = collide(s, nb, p, fy);
  double after_x = 0, after_y = 0;
  for (std::size_t i = 3; i < 6; ++i) after_x += s.u[i], after_y += s.v[i];
  const double m = p.rho * p.dp * p.dp;
  INFO("hits " << hits << ", wedge force " << fy << " N/m");
  CHECK(hits >= 4);  // both fluid particles on the wedge, the pair (off the horizontal), the tank hit
  CHECK(s.v[6] > 0);  // the tank wall stopped the fourth particle
  CHECK(fy > 0);     // the wedge comes down on the water: the water pushes it up
  // The fluid's vertical momentum change is minus the wedge's impulse; the fluid pair's
  // collision conserves momentum and moves nothing else.
  CHECK(m * (after_y - before_y) == Approx(-fy * p.dt).epsilon(1e-12));
  // Without collisions there is no force.
  p.collision_distance = 0;
  CHECK(collide(s, nb, p, fy) == 0);
  CHECK(fy == 0);
}

TEST_CASE("energy balance: exact for a force linear in time and the energy it gives", "[balance]") {
  // F = a t on a wedge at speed V does work a V t^2 / 2; a fluid that gains exactly that,
  // split between kinetic and potential energy, balances to 1 (the trapezoidal rule is exact
  // for linear F). A contact force is counted apart.
  const double a = 37.0, V = 2.0, dt = 0.001;
  std::vector<double> t, f, fc, ke, pe;
  for (int k = 1; k <= 200; ++k) {
    const double tk = k * dt, w = a * V * tk * tk / 2;
    t.push_back(tk);
    f.push_back(a * tk);
    fc.push_back(0.5);
    ke.push_back(0.75 * w);
    pe.push_back(1000 + 0.25 * w);
  }
  const EnergyBalance e = energyBalance(t, f, fc, ke, pe, V, 0.05, 0.15);
  CHECK(e.rows == 101);
  const double work = a * V * (0.15 * 0.15 - 0.05 * 0.05) / 2;
  CHECK(e.work_pressure == Approx(work).epsilon(1e-12));
  CHECK(e.gain == Approx(work).epsilon(1e-12));
  CHECK(e.ratio() == Approx(1.0).epsilon(1e-12));
  CHECK(e.work_contact == Approx(0.5 * V * 0.1).epsilon(1e-12));
  // A window without two rows has no ratio.
  CHECK(std::isnan(energyBalance(t, f, fc, ke, pe, V, 0.5, 0.6).ratio()));
}

TEST_CASE("energy budget of a wedge run: the phases sum to the gain, gravity's share is exact", "[balance]") {
  // Without viscosity the prediction u* = u + g dt, y* = y + dt v* changes each fluid
  // particle's energy by exactly -m g^2 dt^2 / 2, whatever the flow: a check of the budget's
  // bookkeeping on a real run, with collisions, the PPE and shifting in between.
  testutil::setOptions("-case wedge45 -dp 0.04 -dt 0.0016 -nu 0 -energy_budget -output_interval 0 "
                       "-output_dir test_out/balance -progress_interval 1000");
  Simulation sim(PETSC_COMM_WORLD);
  REQUIRE(sim.run() == 0);
  const auto &p = sim.params();
  const auto &e = sim.summary().energy;
  const double sum = sim.budget(Simulation::kPredict) + sim.budget(Simulation::kCollide) +
                     sim.budget(Simulation::kCorrect) + sim.budget(Simulation::kShift);
  INFO("phases " << sim.budget(0) << " " << sim.budget(1) << " " << sim.budget(2) << " " << sim.budget(3) << ", gain "
                 << e.gain);
  CHECK(sum == Approx(e.gain).epsilon(1e-9));
  long fluid = 0;
  for (std::size_t i = 0; i < sim.particles().owned; ++i) fluid += sim.particles().isFluid(i);
  REQUIRE(MPI_Allreduce(MPI_IN_PLACE, &fluid, 1, MPI_LONG, MPI_SUM, PETSC_COMM_WORLD) == MPI_SUCCESS);
  const auto &t = sim.times();
  const double ts = p.tSeparation(), t0 = p.window_start * ts, t1 = p.window_end * ts;
  long steps = 0;
  for (std::size_t k = 1; k < t.size(); ++k) steps += t[k - 1] >= t0 && t[k] <= t1;
  REQUIRE(steps == e.rows - 1);
  const double m = p.rho * p.dp * p.dp;
  CHECK(sim.budget(Simulation::kPredict) == Approx(-0.5 * m * p.gravity * p.gravity * p.dt * p.dt * fluid * steps).epsilon(1e-9));
  PetscOptionsClear(NULL);
}
