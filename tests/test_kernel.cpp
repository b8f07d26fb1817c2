// The kernel and the lattice constants n0, lambda, |F|0 against sums written out by hand
// over the shells of the square lattice.
#include "mpswedge/kernel.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using mpswedge::kernel;

TEST_CASE("kernel values", "[kernel]") {
  const double re = 2.1;
  CHECK(kernel(0.0, re) == Approx(1.0 / 0.15 - 1.0));
  CHECK(kernel(1.0, re) == Approx(2.1 / (0.85 + 0.315) - 1.0));
  CHECK(kernel(1.0, re) == Approx(0.8025751073));
  CHECK(kernel(re, re) == 0.0);           // compact support: zero at re (W(re-) = 0 too)
  CHECK(kernel(re * (1 - 1e-12), re) == Approx(0.0).margin(1e-10));
  CHECK(kernel(3.0, re) == 0.0);
  // Monotonically decreasing on [0, re).
  for (double r = 0; r < re - 0.01; r += 0.01) CHECK(kernel(r + 0.01, re) < kernel(r, re));
}

TEST_CASE("lattice constants n0, lambda and |F|0 of the square lattice", "[kernel]") {
  const double l0 = 0.01;
  const auto c = mpswedge::latticeConstants(l0, 2.1, 4.0);
  auto W = [&](double r_over_l0, double re) { return kernel(r_over_l0 * l0, re * l0); };
  // re = 2.1 l0 reaches the shells r^2 = 1, 2, 4 (4 points each).
  const double n0 = 4 * W(1, 2.1) + 4 * W(std::sqrt(2.0), 2.1) + 4 * W(2, 2.1);
  CHECK(c.n0 == Approx(n0).epsilon(1e-13));
  CHECK(c.n0 == Approx(4.915981910).epsilon(1e-9));
  // re = 4.0 l0 reaches r^2 = 1, 2, 4, 5, 8, 9, 10, 13 with 4, 4, 4, 8, 4, 4, 8, 8 points.
  const int r2[] = {1, 2, 4, 5, 8, 9, 10, 13}, mult[] = {4, 4, 4, 8, 4, 4, 8, 8};
  double sw = 0, swr2 = 0;
  for (int k = 0; k < 8; ++k) {
    sw += mult[k] * W(std::sqrt(double(r2[k])), 4.0);
    swr2 += mult[k] * W(std::sqrt(double(r2[k])), 4.0) * r2[k] * l0 * l0;
  }
  CHECK(c.n0_lap == Approx(sw).epsilon(1e-13));
  CHECK(c.lambda == Approx(swr2 / sw).epsilon(1e-13));
  CHECK(c.lambda / (l0 * l0) == Approx(4.065986309).epsilon(1e-9));
  // A particle on a flat surface sees the half plane below: (0,-1), (+-1,-1), (0,-2) pull
  // it down; the row it sits in cancels sideways.
  const double fy = W(1, 2.1) + 2 * W(std::sqrt(2.0), 2.1) / std::sqrt(2.0) + W(2, 2.1);
  CHECK(c.f0 == Approx(2.0 / n0 * fy).epsilon(1e-13));
  CHECK(c.f0 == Approx(0.5647504710).epsilon(1e-9));
}
