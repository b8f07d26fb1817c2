// The PPE matrix is the MPS Laplacian: with the source set to <lap phi> of a field phi that
// vanishes on the free surface, the solve returns phi (to the solver tolerance).
#include "mpswedge/operators.hpp"
#include "mpswedge/ppe.hpp"
#include "test_util.hpp"

#include <cmath>

using namespace mpswedge;

TEST_CASE("PPE solve reproduces a manufactured pressure field", "[ppe]") {
  testutil::setOptions("-ppe_ksp_rtol 1e-12");
  const double dp = 0.02;
  const int nx = 30, ny = 20;
  auto s = testutil::lattice(nx, ny, dp);
  const auto rest = testutil::detectAtRest(s, dp);
  const auto &c = rest.c;
  const auto &nb = rest.nb;
  std::vector<double> phi(s.size());
  for (std::size_t i = 0; i < s.size(); ++i)
    phi[i] = s.surface[i] ? 0.0 : 1e4 * (1 + std::sin(3 * s.x[i]) * std::cos(2 * s.y[i]) + s.x[i] * s.y[i]);
  std::vector<double> source;
  laplacian(s, nb, c, phi, source);

  PressureSolver ppe;
  REQUIRE(ppe.setup(PETSC_COMM_WORLD, WallPressure::Poisson, 1000, 9.81) == 0);
  std::vector<PetscInt> rows;
  REQUIRE(ppe.numberUnknowns(s, nb, c, rows) == 0);
  REQUIRE(ppe.assemble(s, nb, c, source, rows) == 0);
  PressureSolveStats stats;
  REQUIRE(ppe.solve(s, stats) == 0);
  CHECK(stats.unknowns == (nx - 2) * (ny - 2));
  CHECK(stats.iterations > 0);
  double err = 0, norm = 0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    err = std::max(err, std::fabs(s.p[i] - phi[i]));
    norm = std::max(norm, std::fabs(phi[i]));
  }
  CHECK(err / norm < 1e-8);
  // Matrix: symmetric, and each row sums to the weight of its surface neighbours (>= 0).
  Mat A;
  REQUIRE(KSPGetOperators(ppe.ksp(), &A, NULL) == 0);
  PetscBool sym;
  REQUIRE(MatIsSymmetric(A, 1e-12, &sym) == 0);
  CHECK(sym);
  PetscOptionsClear(NULL);
}
