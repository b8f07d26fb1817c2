#include "mpswedge/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpswedge::reference {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double rad(double deg) { return deg * M_PI / 180.0; }
// Table lookup at exactly tabulated angles.
double lookup(double deg, const double (*table)[2], int n) {
  for (int i = 0; i < n; ++i)
    if (std::fabs(deg - table[i][0]) < 1e-9) return table[i][1];
  return kNaN;
}
}  // namespace

double wagnerK(double deg) { return M_PI / (2.0 * std::tan(rad(deg))); }
double vonKarman(double deg) { return M_PI / std::pow(std::tan(rad(deg)), 2); }
double wagner(double deg) { return std::pow(M_PI, 3) / (4.0 * std::pow(std::tan(rad(deg)), 2)); }
double wagnerPeakCp(double deg) { return std::pow(wagnerK(deg), 2); }

double mlm(double deg) {
  const double b = rad(deg), k = wagnerK(deg);
  const double s2 = std::pow(std::sin(b), 2), c2 = std::pow(std::cos(b), 2);
  // Pressure zero at s* = sqrt(1 - u*^2), u* the smaller root of k u - s2/2 u^2 - c2/2 = 0.
  const double u = (k - std::sqrt(k * k - s2 * c2)) / s2;
  const double ss = std::sqrt(1.0 - u * u);
  const double I = k * std::asin(ss) - 0.5 * s2 * ss - 0.5 * c2 * std::atanh(ss);
  return 2.0 * k * I;
}

double mlmSurfaceZero(double deg) {
  const double b = rad(deg), k = wagnerK(deg);
  const double s2 = std::pow(std::sin(b), 2), c2 = std::pow(std::cos(b), 2);
  const double u = (k - std::sqrt(k * k - s2 * c2)) / s2;
  return std::sqrt(1.0 - u * u);
}

double mlmPressure(double deg, double s) {
  s = std::fabs(s);
  if (s >= mlmSurfaceZero(deg)) return 0.0;
  const double tb2 = std::pow(std::tan(rad(deg)), 2), k = wagnerK(deg);
  return std::max(0.0, k / std::sqrt(1 - s * s) - 0.5 - s * s / (2 * (1 - s * s) * (1 + tb2)));
}

double exactSprayRoot(double deg) {
  static const double t[][2] = {{30, 0.424}, {40, 0.289}, {45, 0.167}};
  return lookup(deg, t, 3);
}

double exactSimilarity(double deg) {
  static const double t[][2] = {{30, 13.99}, {40, 5.442}, {45, 3.447}, {60, 0.805}};
  return lookup(deg, t, 4);
}

double exactSimilarityUncertainty(double deg) {
  static const double t[][2] = {{30, 0.03}, {40, 0.01}, {45, 0.01}, {60, 0.002}};
  return lookup(deg, t, 4);
}

double paperMps(double deg) {
  static const double t[][2] = {{30, 15.40}, {45, 4.17}, {60, 1.17}};
  return lookup(deg, t, 3);
}

double separationTime(double half_breadth, double deg, double velocity) {
  return half_breadth / (wagnerK(deg) * velocity);
}

double hydrostaticPart(double deg, double gravity, double velocity, double t) {
  return gravity * t / (velocity * std::tan(rad(deg)));
}

double stillLevelAroundWedge(double L, double keel_y, double deg, double area) {
  // With z = y - keel_y: z^2 / tan b - L z + (area - L keel_y) = 0; the smaller root is the
  // one that tends to (area - L keel_y) / L for a thin wedge.
  const double tb = std::tan(rad(deg)), c = area - L * keel_y;
  const double z = 0.5 * tb * (L - std::sqrt(L * L - 4 * c / tb));
  return keel_y + z;
}

double wedgeBuoyancy(double rho, double gravity, double deg, double submergence) {
  return rho * gravity * submergence * submergence / std::tan(rad(deg));
}

}  // namespace mpswedge::reference
