// The slamming-coefficient fit of a force history (fitForce): the fit F = a t + b t^2 is
// exact on such a history, the raw mean is the mean of F / (rho V^3 t), and the standard
// error of the raw mean comes from batch means of the residuals about the fit.
#include "mpswedge/force.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

using mpswedge::fitForce;
using mpswedge::ForceFit;

namespace {
constexpr double kRho = 1000, kV = 2, kScale = kRho * kV * kV * kV;
constexpr double kA = 4.2, kB = 7.5;  // C = a + b t

struct History {
  std::vector<double> t, F;
};

// Steps of dt from t = 0 (skipped by the fit) to n dt, C = a + b t + noise[k].
History history(int n, double dt, const std::vector<double> &noise) {
  History h;
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt, c = kA + kB * t + (noise.empty() ? 0.0 : noise[static_cast<std::size_t>(k)]);
    h.t.push_back(t);
    h.F.push_back(kScale * c * t);
  }
  return h;
}
}  // namespace

TEST_CASE("the fit recovers an exact linear-plus-quadratic force", "[fit]") {
  const History h = history(400, 2.5e-4, {});
  const double t0 = 0.02, t1 = 0.09;
  const ForceFit f = fitForce(h.t, h.F, kRho, kV, t0, t1);
  double mean = 0;
  int n = 0;
  for (double t : h.t)
    if (t >= t0 && t <= t1) mean += kA + kB * t, ++n;
  mean /= n;
  CHECK(f.samples == n);
  CHECK(f.coefficient == Approx(kA).epsilon(1e-10));
  CHECK(f.quadratic == Approx(kB).epsilon(1e-8));
  CHECK(f.raw == Approx(mean).epsilon(1e-12));
  CHECK(f.oscillation < 1e-10);
  CHECK(std::fabs(f.raw_se) < 1e-10 * kA);
}

TEST_CASE("the noise of the raw mean comes from batch means of the residuals", "[fit]") {
  // Noise orthogonal to t^2 and t^3 over the window leaves the fit as it is (the normal
  // equations see sum t F and sum t^2 F only), so the residuals are the noise itself and
  // the standard error can be computed here from it directly.
  const int n = 400;
  const double dt = 2.5e-4, t0 = 0.0, t1 = 1.0;  // the whole history (t = 0 skipped)
  std::vector<double> noise(n + 1, 0.0);
  for (int k = 1; k <= n; ++k) noise[k] = 0.3 * std::sin(0.05 * k) + 0.1 * ((k / 7) % 3 - 1.0);
  double s22 = 0, s23 = 0, s33 = 0, p2 = 0, p3 = 0;
  for (int k = 1; k <= n; ++k) {
    const double t = k * dt, t2 = t * t, t3 = t2 * t;
    s22 += t2 * t2, s23 += t2 * t3, s33 += t3 * t3, p2 += t2 * noise[k], p3 += t3 * noise[k];
  }
  const double det = s22 * s33 - s23 * s23, al = (p2 * s33 - p3 * s23) / det, be = (s22 * p3 - s23 * p2) / det;
  for (int k = 1; k <= n; ++k) noise[k] -= al * std::pow(k * dt, 2) + be * std::pow(k * dt, 3);

  const History h = history(n, dt, noise);
  const ForceFit f = fitForce(h.t, h.F, kRho, kV, t0, t1);
  REQUIRE(f.samples == n);
  CHECK(f.coefficient == Approx(kA).epsilon(1e-9));
  CHECK(f.quadratic == Approx(kB).epsilon(1e-7));
  // 10 batches of 40 consecutive samples.
  const int nb = ForceFit::kBatches, len = n / nb;
  std::vector<double> bm(nb, 0.0);
  double grand = 0, ss = 0;
  for (int q = 0; q < nb; ++q) {
    for (int k = 1 + q * len; k <= (q + 1) * len; ++k) bm[q] += noise[k] / len;
    grand += bm[q] / nb;
  }
  for (double m : bm) ss += (m - grand) * (m - grand);
  const double se = std::sqrt(ss / (nb - 1) / nb);
  REQUIRE(se > 1e-3);  // the pattern does not average out within a batch
  CHECK(f.raw_se == Approx(se).epsilon(1e-8));

  // The fit is linear in F: twice the noise, twice the standard error.
  std::vector<double> twice(noise);
  for (double &x : twice) x *= 2;
  const History h2 = history(n, dt, twice);
  CHECK(fitForce(h2.t, h2.F, kRho, kV, t0, t1).raw_se == Approx(2 * se).epsilon(1e-8));
}

TEST_CASE("white noise gives a standard error near sigma / sqrt(samples)", "[fit]") {
  const int n = 4000;
  const double sigma = 0.5;
  std::mt19937 gen(12345);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> noise(n + 1);
  for (double &x : noise) x = normal(gen);
  const History h = history(n, 2.5e-5, noise);
  const ForceFit f = fitForce(h.t, h.F, kRho, kV, 0.0, 1.0);
  // 10 batch means estimate it with about 24% spread (chi with 9 degrees of freedom). The
  // seed is fixed, so with libstdc++ (Debian's) the draw, and so the test, is deterministic;
  // std::normal_distribution's sequence is implementation-defined elsewhere.
  const double expected = sigma / std::sqrt(static_cast<double>(n));
  CHECK(f.raw_se > 0.5 * expected);
  CHECK(f.raw_se < 1.6 * expected);
  // Too few samples for batches of two: not a number, never a made-up zero.
  const History few = history(15, 1e-3, {});
  CHECK(std::isnan(fitForce(few.t, few.F, kRho, kV, 0.0, 1.0).raw_se));
  // No sample in the window at all (a run that stopped before it): every number NaN.
  const ForceFit none = fitForce(few.t, few.F, kRho, kV, 2.0, 3.0);
  CHECK(none.samples == 0);
  CHECK(std::isnan(none.raw));
  CHECK(std::isnan(none.raw_se));
}
