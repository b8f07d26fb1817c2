// The analytic reference library reproduces the table of docs/references.md.
#include "mpswedge/reference.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace ref = mpswedge::reference;

TEST_CASE("reference models reproduce the table", "[reference]") {
  struct Row {
    double b, vk, w, mlm;
  };
  const Row rows[] = {{10, 101.04, 249.32, 209.27},
                      {20, 23.71, 58.51, 42.87},
                      {30, 9.425, 23.25, 15.086},
                      {45, 3.142, 7.752, 4.205},
                      {60, 1.047, 2.584, 1.078}};
  for (const auto &r : rows) {
    INFO("deadrise " << r.b);
    // The table gives 4-5 significant digits: agree to its last digit.
    CHECK(ref::vonKarman(r.b) == Approx(r.vk).epsilon(6e-4));
    CHECK(ref::wagner(r.b) == Approx(r.w).epsilon(6e-4));
    CHECK(ref::mlm(r.b) == Approx(r.mlm).epsilon(6e-4));
  }
  // The paper's MLM column (3 digits).
  CHECK(ref::mlm(30) == Approx(15.10).epsilon(2e-3));
  CHECK(ref::mlm(45) == Approx(4.20).epsilon(2e-3));
  CHECK(ref::mlm(60) == Approx(1.08).epsilon(3e-3));
  // Wagner's peak pressure coefficient k^2.
  // The table rounds to two decimals: agree to half a unit in the last place.
  CHECK(ref::wagnerPeakCp(30) == Approx(7.40).margin(0.005));
  CHECK(ref::wagnerPeakCp(45) == Approx(2.47).margin(0.005));
  CHECK(ref::wagnerPeakCp(60) == Approx(0.82).margin(0.005));
}

TEST_CASE("separation times, hydrostatic part and tabulated data", "[reference]") {
  // 0.6 m breadth, 30 deg: t_sep = 0.110 s; 0.2 m high wedges: 2H/(pi V) = 0.127 s.
  CHECK(ref::separationTime(0.3, 30, 1.0) == Approx(0.110).epsilon(3e-3));
  for (double b : {30.0, 45.0, 60.0})
    CHECK(ref::separationTime(0.2 / std::tan(b * M_PI / 180), b, 1.0) == Approx(2 * 0.2 / M_PI).epsilon(1e-12));
  CHECK(ref::hydrostaticPart(30, 9.81, 1.0, 0.1) == Approx(1.70).margin(0.005));
  CHECK(ref::hydrostaticPart(45, 9.81, 1.0, 0.1) == Approx(0.98).margin(0.005));
  CHECK(ref::hydrostaticPart(60, 9.81, 1.0, 0.1) == Approx(0.57).margin(0.005));
  CHECK(ref::exactSimilarity(30) == 13.99);
  CHECK(ref::exactSimilarity(45) == 3.447);
  CHECK(ref::exactSimilarity(60) == 0.805);
  CHECK(std::isnan(ref::exactSimilarity(50)));
  CHECK(ref::paperMps(45) == 4.17);
  CHECK(std::isnan(ref::paperMps(40)));
  // MLM lies above the exact solution by 8%, 22% and 34% at 30, 45, 60 deg.
  CHECK(ref::mlm(30) / ref::exactSimilarity(30) - 1 == Approx(0.08).margin(0.005));
  CHECK(ref::mlm(45) / ref::exactSimilarity(45) - 1 == Approx(0.22).margin(0.005));
  CHECK(ref::mlm(60) / ref::exactSimilarity(60) - 1 == Approx(0.34).margin(0.005));
}

TEST_CASE("still level around a wedge at rest and its buoyancy", "[reference]") {
  // The level solves L y - (y - yk)^2 / tan b = area; check the equation and the limits.
  const double L = 1.0, yk = 0.43, area = 0.49;
  for (double b : {30.0, 45.0, 60.0}) {
    INFO("deadrise " << b);
    const double tb = std::tan(b * M_PI / 180), y = ref::stillLevelAroundWedge(L, yk, b, area);
    CHECK(L * y - (y - yk) * (y - yk) / tb == Approx(area).epsilon(1e-13));
    CHECK(y > area / L);  // the wedge raises the level above that of the same water alone
    // Archimedes: rho g times the triangle below the level, half-width z / tan b each side.
    const double z = y - yk;
    CHECK(ref::wedgeBuoyancy(1000, 9.81, b, z) == Approx(1000 * 9.81 * z * z / tb).epsilon(1e-14));
  }
  // A wedge whose keel stands at the level the water alone would have displaces nothing.
  CHECK(ref::stillLevelAroundWedge(L, area / L, 60, area) == Approx(area / L).epsilon(1e-14));
}
