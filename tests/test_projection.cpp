// The consistent scheme's operators on a jittered lattice (an irregular particle set) and on
// the lattice: G of a linear field and D of a linear velocity exact to round-off wherever a
// particle has neighbours on more than a line, for every pair weight; D G and the compact
// Laplacian of a quadratic field exact to round-off in the lattice interior; and the exact
// projection itself: after the PPE solve and the correction the velocity's divergence D u
// vanishes at every unknown, to the solver's tolerance.
#include "mpswedge/ppe.hpp"
#include "mpswedge/projection.hpp"
#include "test_util.hpp"

#include <cmath>

using namespace mpswedge;

namespace {
constexpr double dp = 0.02;
constexpr int N = 24;

ParticleStore jittered(double jitter) {
  auto s = testutil::lattice(N, N, dp);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.x[i] += jitter * dp * std::sin(12.9898 * i);
    s.y[i] += jitter * dp * std::cos(78.233 * i);
  }
  return s;
}
// Rows 0 and 1 of the lattice become a flat wall (row 1 the wall particles, normal +y; row 0
// dummies) moving with (0, wall_v); the water above, jittered by 0.25 dp, moves with
// (water_u, water_v).
ParticleStore waterOverWall(double wall_v, double water_u, double water_v) {
  auto s = jittered(0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int row = static_cast<int>(s.y[i] / dp);
    if (row <= 1) {
      s.kind[i] = static_cast<int>(row == 1 ? Kind::Wall : Kind::Dummy);
      s.nx[i] = 0, s.ny[i] = 1;
      s.u[i] = 0, s.v[i] = wall_v;
    } else {
      s.x[i] += 0.25 * dp * std::sin(12.9898 * i);
      s.y[i] += 0.25 * dp * std::cos(78.233 * i);
      s.u[i] = water_u, s.v[i] = water_v;
    }
  }
  return s;
}
bool interior(const ParticleStore &s, std::size_t i, double margin) {
  const double L = N * dp;
  return s.x[i] > margin && s.x[i] < L - margin && s.y[i] > margin && s.y[i] < L - margin;
}
}  // namespace

TEST_CASE("projection G and D: exact for linear fields on a jittered lattice, edges and corners included", "[projection]") {
  const double jitter = GENERATE(0.0, 0.25);
  const auto weight = GENERATE(ConsistentWeight::Mps, ConsistentWeight::Kernel, ConsistentWeight::Quadratic);
  auto s = jittered(jitter);
  const auto rest = testutil::detectAtRest(s, dp);
  ProjectionWeights w;
  projectionWeights(s, rest.nb, rest.c, weight, w);
  std::vector<double> phi(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    phi[i] = 3.0 * s.x[i] - 7.0 * s.y[i] + 0.5;
    s.u[i] = 1.5 * s.x[i] + 0.8 * s.y[i] + 0.3;  // div = 1.5 - 0.25
    s.v[i] = -2.0 * s.x[i] - 0.25 * s.y[i] - 1.0;
  }
  std::vector<double> gx, gy, div;
  projectionGradient(s, w, phi, gx, gy);
  projectionDivergence(s, w, div);
  double eg = 0, ed = 0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    eg = std::max({eg, std::fabs(gx[i] - 3.0), std::fabs(gy[i] + 7.0)});
    ed = std::max(ed, std::fabs(div[i] - 1.25));
  }
  // Round-off: sums of ~12 terms of size |grad| ~ 10 and the 2x2 inverse.
  CHECK(eg < 1e-11);
  CHECK(ed < 1e-11);
}

TEST_CASE("projection D G: the Laplacian of a quadratic field, exact on the lattice interior", "[projection]") {
  auto s = jittered(0.0);
  const auto rest = testutil::detectAtRest(s, dp);
  ProjectionWeights w;
  projectionWeights(s, rest.nb, rest.c, ConsistentWeight::Quadratic, w);
  std::vector<double> phi(s.size()), gx, gy;
  for (std::size_t i = 0; i < s.size(); ++i) phi[i] = 2.0 * s.x[i] * s.x[i] - s.x[i] * s.y[i] + 3.0 * s.y[i] * s.y[i];
  projectionGradient(s, w, phi, gx, gy);
  for (std::size_t i = 0; i < s.owned; ++i) s.u[i] = gx[i], s.v[i] = gy[i];
  std::vector<double> lap;
  projectionDivergence(s, w, lap);
  // Two radii re_n from the edges every gradient in the divergence's stencil is exact (the
  // lattice is symmetric about every particle there): lap = 4 + 6.
  double err = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.owned; ++i)
    if (interior(s, i, 2 * rest.c.re_n + dp)) err = std::max(err, std::fabs(lap[i] - 10.0)), ++n;
  CHECK(n > 100);
  CHECK(err < 1e-9);  // round-off of two sums over 1/dp^2 ~ 2500 sized terms
}

namespace {
// The operator of one configuration on the jittered lattice `s`, with the solver set up.
struct Assembled {
  PressureSolver ppe;
  ProjectionOperator proj;
  ProjectionWeights w;
  std::vector<PetscInt> rows, grad_rows;
};
void assemble(Assembled &a, ParticleStore &s, const testutil::SceneAtRest &rest, const ProjectionSettings &set,
              const std::vector<double> &source) {
  projectionWeights(s, rest.nb, rest.c, ConsistentWeight::Quadratic, a.w);
  REQUIRE(a.ppe.setup(PETSC_COMM_WORLD, WallPressure::Neumann, set.rho, 0) == 0);
  a.proj.configure(set, rest.c);
  REQUIRE(a.ppe.numberUnknowns(s, rest.nb, rest.c, a.rows) == 0);
  REQUIRE(a.proj.numberRows(PETSC_COMM_WORLD, s, a.rows, a.grad_rows) == 0);
  Mat A;
  std::vector<PetscScalar> rhs;
  REQUIRE(a.proj.build(PETSC_COMM_WORLD, s, rest.nb, rest.c, a.w, a.w, source, a.rows, a.grad_rows, a.ppe.rows(),
                       &A, rhs) == 0);
  REQUIRE(a.ppe.useOperator(A, s, rhs, a.rows) == 0);
}
}  // namespace

TEST_CASE("consistent scheme's compact Laplacian: exact for a quadratic field in the lattice interior", "[projection]") {
  auto s = jittered(0.0);
  const auto rest = testutil::detectAtRest(s, dp);
  Assembled a;
  ProjectionSettings set;  // Laplacian, no blending
  assemble(a, s, rest, set, std::vector<double>(s.owned, 0.0));
  Mat A;
  REQUIRE(KSPGetOperators(a.ppe.ksp(), &A, NULL) == 0);
  Vec x, y;
  REQUIRE(MatCreateVecs(A, &x, &y) == 0);
  PetscScalar *xx;
  REQUIRE(VecGetArray(x, &xx) == 0);
  for (std::size_t r = 0; r < a.ppe.rows().size(); ++r) {
    const std::size_t i = a.ppe.rows()[r];
    xx[r] = 2.0 * s.x[i] * s.x[i] - s.x[i] * s.y[i] + 3.0 * s.y[i] * s.y[i];
  }
  REQUIRE(VecRestoreArray(x, &xx) == 0);
  REQUIRE(MatMult(A, x, y) == 0);
  const PetscScalar *yy;
  REQUIRE(VecGetArrayRead(y, &yy) == 0);
  double err = 0;
  int n = 0;
  for (std::size_t r = 0; r < a.ppe.rows().size(); ++r)
    if (interior(s, a.ppe.rows()[r], rest.c.re_n + dp)) err = std::max(err, std::fabs(yy[r] + 10.0)), ++n;
  REQUIRE(VecRestoreArrayRead(y, &yy) == 0);
  VecDestroy(&x), VecDestroy(&y);
  CHECK(n > 200);
  CHECK(err < 1e-9);  // -lap = -(4 + 6); round-off of sums of ~2500-sized terms
}

TEST_CASE("exact projection: after the solve and the correction D u = 0 at every unknown", "[projection]") {
  // A direct solve: D G alone is near-singular on the modes the gradient does not see.
  testutil::setOptions("-ppe_ksp_type gmres -ppe_pc_type lu -ppe_ksp_rtol 1e-13");
  const double stabilisation = GENERATE(0.0, 0.2);
  auto s = jittered(0.25);
  const auto rest = testutil::detectAtRest(s, dp);
  // A velocity with divergence everywhere (not in the range of any gradient alone).
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.u[i] = std::sin(5 * s.x[i]) * std::cos(3 * s.y[i]) + s.x[i] * s.y[i];
    s.v[i] = std::cos(4 * s.x[i] + s.y[i]);
  }
  const double rho = 1000, dt = 1e-3;
  ProjectionWeights w;
  projectionWeights(s, rest.nb, rest.c, ConsistentWeight::Quadratic, w);
  std::vector<double> div, source(s.owned);
  projectionDivergence(s, w, div);
  for (std::size_t i = 0; i < s.owned; ++i) source[i] = rho / dt * div[i];
  ProjectionSettings set;
  set.op = ConsistentOperator::Product;
  set.stabilisation = stabilisation;
  set.rho = rho;
  Assembled a;
  assemble(a, s, rest, set, source);
  PressureSolveStats stats;
  REQUIRE(a.ppe.solve(s, stats) == 0);
  std::vector<double> gx, gy, hx, hy;
  REQUIRE(a.proj.gradient(s, a.w, a.ppe.rows(), a.grad_rows, gx, gy) == 0);
  projectionGradient(s, a.w, s.p, hx, hy);  // the matrix G' is this operator
  double eg = 0, scale = 0, before = 0, after = 0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    eg = std::max({eg, std::fabs(gx[i] - hx[i]), std::fabs(gy[i] - hy[i])});
    scale = std::max({scale, std::fabs(hx[i]), std::fabs(hy[i])});
    s.u[i] -= dt / rho * gx[i];
    s.v[i] -= dt / rho * gy[i];
  }
  std::vector<double> div_after;
  projectionDivergence(s, w, div_after);
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (a.rows[i] < 0) continue;
    before = std::max(before, std::fabs(div[i]));
    after = std::max(after, std::fabs(div_after[i]));
  }
  CHECK(eg < 1e-12 * scale);  // the same sums in another order
  if (stabilisation == 0)
    CHECK(after < 1e-8 * before);  // the direct solve's round-off, times the conditioning
  else
    CHECK(after > 1e-3 * before);  // the compact Laplacian's share is not a projection
  PetscOptionsClear(NULL);
}

TEST_CASE("wall slip: a uniform stream sliding along a moving wall has D u = 0 with the slip velocity", "[projection]") {
  // A flat wall moving with (0, W); the water above streams with (U, W): it slides along the
  // wall and does not go through it, so its divergence is zero.
  const double U = 0.7, W = -1.3;
  auto s = waterOverWall(W, U, W);
  const auto rest = testutil::detectAtRest(s, dp);
  ProjectionWeights w;
  projectionWeights(s, rest.nb, rest.c, ConsistentWeight::Quadratic, w);
  std::vector<double> wu, wv, div_rigid, div_slip;
  wallSlipVelocity(s, rest.nb, rest.c.re_n, wu, wv);
  projectionDivergence(s, w, div_rigid);
  projectionDivergence(s, w, div_slip, WallVelocity::Slip, &wu, &wv);
  std::vector<double> div_normal;
  projectionDivergence(s, w, div_normal, WallVelocity::Normal);
  double e_wall = 0, rigid = 0, slip = 0, normal = 0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (s.isWall(i)) e_wall = std::max({e_wall, std::fabs(wu[i] - U), std::fabs(wv[i] - W)});
    if (!s.isWall(i) && !s.isFluid(i)) CHECK((wu[i] == s.u[i] && wv[i] == s.v[i]));  // dummies keep theirs
    if (!s.isFluid(i)) continue;
    rigid = std::max(rigid, std::fabs(div_rigid[i]));
    slip = std::max(slip, std::fabs(div_slip[i]));
    normal = std::max(normal, std::fabs(div_normal[i]));
  }
  // The wall takes the water's tangential velocity and keeps its own normal one, to round-off
  // of a weighted mean of equal values.
  CHECK(e_wall < 1e-14);
  // Against a rigid (no-slip) wall the first rows see U / dp of divergence; with the slip
  // velocity only round-off of sums of ~|U| / dp sized terms remains.
  CHECK(rigid > 0.1 * U / dp);
  CHECK(slip < 1e-11 * U / dp);
  CHECK(normal < 1e-11 * U / dp);  // each pair's slide left out: the same, pair by pair
}

TEST_CASE("wall velocity normal: water going through a wall shows the rigid wall's divergence", "[projection]") {
  // The set of the test above, the water now moving with (0, W2) against a wall moving with
  // (0, W): the relative velocity is along the wall's normal, so leaving out each pair's
  // tangential part changes nothing, and D u sees the water going through the wall.
  const double W = -1.3, W2 = 0.4;
  auto s = waterOverWall(W, 0, W2);
  const auto rest = testutil::detectAtRest(s, dp);
  ProjectionWeights w;
  projectionWeights(s, rest.nb, rest.c, ConsistentWeight::Quadratic, w);
  std::vector<double> div_rigid, div_normal;
  projectionDivergence(s, w, div_rigid);
  projectionDivergence(s, w, div_normal, WallVelocity::Normal);
  double largest = 0, diff = 0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (!s.isFluid(i)) continue;
    largest = std::max(largest, std::fabs(div_rigid[i]));
    diff = std::max(diff, std::fabs(div_normal[i] - div_rigid[i]));
  }
  CHECK(largest > 0.1 * (W2 - W) / dp);       // the first rows see the water entering the wall
  CHECK(diff < 1e-12 * (W2 - W) / dp);        // the same sums, to round-off
}

// A particle pressed onto the water from the air (the spray root's particle closing on the
// wedge, docs/method.md "The rows' blend by asymmetry") passes from the surface (P = 0) into the PPE.
// Its row's share theta of its own value must not jump there. With the blend by n alone it
// does: the |F| test is made only below n = surface_beta n0, so a one-sided particle pressed
// above that density leaves the surface with theta 1 in one step. The asymmetry band makes the
// share continuous along the whole path.
TEST_CASE("row blend: a particle's share of its row's pressure is continuous from the air onto the water",
          "[projection]") {
  const double dp = 0.01;
  const int nx = 15, ny = 8;
  auto s = testutil::lattice(nx, ny, dp);
  const double top = (ny - 0.5) * dp, xc = 7.0 * dp;  // the top row, and midway between two of its particles
  s.add(nx * ny, Kind::Fluid, Body::None, xc, top + 2.5 * dp);
  s.owned = s.size();
  const std::size_t probe = s.size() - 1;
  const SurfaceCriteria crit;
  auto settings = [&](double width) {  // the blend by n, and by |F| over the band width
    ProjectionSettings set;
    set.blend_low = crit.beta_low, set.blend_high = crit.beta;
    set.blend_alpha = crit.alpha, set.blend_alpha_width = width;
    return set;
  };
  const ProjectionSettings n_only = settings(0.0), band = settings(0.2);
  // From 2.5 dp above the top row down into it, in steps of 0.005 dp.
  double jump_n_only = 0, jump_band = 0, prev_n_only = -1, prev_band = -1, n_max = 0;
  for (int k = 0; k <= 500; ++k) {
    s.y[probe] = top + (2.5 - 0.005 * k) * dp;
    const auto rest = testutil::detectAtRest(s, dp);
    const double n_ratio = s.n[probe] / rest.c.n0, asym = asymmetry(s, rest.nb, probe, rest.c) / rest.c.f0;
    const bool surface = s.surface[probe];  // P = 0: no row
    const double a = surface ? 0.0 : rowBlend(n_only, n_ratio, asym), b = surface ? 0.0 : rowBlend(band, n_ratio, asym);
    n_max = std::max(n_max, n_ratio);
    if (prev_n_only >= 0) {
      jump_n_only = std::max(jump_n_only, std::fabs(a - prev_n_only));
      jump_band = std::max(jump_band, std::fabs(b - prev_band));
    }
    prev_n_only = a, prev_band = b;
  }
  // The band leaves the water's own rows whole: on the block every particle the test does not
  // flag (all but its outer layer) keeps theta 1; the second row's |F| is 0.03 |F|^0.
  s.y[probe] = top + 10 * dp;
  const auto rest = testutil::detectAtRest(s, dp);
  int whole = 0;
  for (std::size_t i = 0; i < probe; ++i) {
    if (s.surface[i]) continue;
    CHECK(rowBlend(band, s.n[i] / rest.c.n0, asymmetry(s, rest.nb, i, rest.c) / rest.c.f0) == 1.0);
    ++whole;
  }
  CHECK(whole == (nx - 2) * (ny - 2));
  INFO("largest n/n0 on the path " << n_max);
  CHECK(n_max > crit.beta);      // the path does press the particle past surface_beta n0
  CHECK(jump_n_only > 0.5);      // by n alone: 0 to (nearly) 1 in one 0.005 dp step
  CHECK(jump_band < 0.05);       // the band: |dtheta/dy| ~ 1/(0.2 f0) per unit |F|, ~0.02 per step
}
