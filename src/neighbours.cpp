#include "mpswedge/neighbours.hpp"

#include <algorithm>
#include <cmath>

namespace mpswedge {

// The visiting order of neighbours fixes the order of every floating-point sum, so it is
// made independent of where particles sit in the store (and so of the rank count): cells
// are aligned to the origin (cell k covers [k h, (k + 1) h)), visited row by row, and the
// particles of a cell in id order. Owned, ghost and one-rank runs then sum identically.
bool buildNeighbourList(const ParticleStore &s, double radius, NeighbourList &list, double inner_radius) {
  const std::size_t n = s.size(), owned = s.owned;
  list.radius = radius;
  list.inner_radius = inner_radius > 0 && inner_radius < radius ? inner_radius : 0;
  list.offset.assign(owned + 1, 0);
  list.inner.assign(owned, 0);
  list.index.clear();
  list.cell_order.clear();
  if (n == 0) return true;
  const double h = radius;
  long cxmin = 0, cxmax = 0, cymin = 0, cymax = 0;
  std::vector<long> cx(n), cy(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) return false;
    cx[i] = static_cast<long>(std::floor(s.x[i] / h));
    cy[i] = static_cast<long>(std::floor(s.y[i] / h));
    if (i == 0) {
      cxmin = cxmax = cx[0];
      cymin = cymax = cy[0];
    }
    cxmin = std::min(cxmin, cx[i]);
    cxmax = std::max(cxmax, cx[i]);
    cymin = std::min(cymin, cy[i]);
    cymax = std::max(cymax, cy[i]);
  }
  const long ncx = cxmax - cxmin + 1, ncy = cymax - cymin + 1;
  const std::size_t ncell = static_cast<std::size_t>(ncx * ncy);
  // Counting sort of particles by cell, then each cell in id order.
  std::vector<std::uint32_t> cell_of(n), start(ncell + 1, 0), sorted(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = static_cast<std::uint32_t>((cy[i] - cymin) * ncx + (cx[i] - cxmin));
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sorted[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  for (std::size_t c = 0; c < ncell; ++c)
    std::sort(sorted.begin() + start[c], sorted.begin() + start[c + 1],
              [&](std::uint32_t a, std::uint32_t b) { return s.id[a] < s.id[b]; });
  list.cell_order.reserve(owned);
  for (const std::uint32_t j : sorted)
    if (j < owned) list.cell_order.push_back(j);
  // Positions in visiting order: the candidates of a row of cells are then one contiguous
  // stretch of memory (cells are numbered row by row), read as a stream rather than
  // gathered particle by particle from the store.
  std::vector<double> xs(n), ys(n);
  for (std::size_t k = 0; k < n; ++k) xs[k] = s.x[sorted[k]], ys[k] = s.y[sorted[k]];
  const double r2 = radius * radius, ri2 = list.inner_radius * list.inner_radius;
  const bool split = list.inner_radius > 0;
  list.index.reserve(owned * 56);
  std::vector<std::uint32_t> outer;  // the row's pairs beyond the inner radius, in visit order
  for (std::size_t i = 0; i < owned; ++i) {
    outer.clear();
    const long ix = cx[i] - cxmin, iy = cy[i] - cymin;
    const long jx0 = std::max(0L, ix - 1), jx1 = std::min(ncx - 1, ix + 1);
    const double xi = s.x[i], yi = s.y[i];
    for (long jy = std::max(0L, iy - 1); jy <= std::min(ncy - 1, iy + 1); ++jy) {
      // Cells jx0..jx1 of this row, in order: one range of the visiting order.
      const std::uint32_t k0 = start[static_cast<std::size_t>(jy * ncx + jx0)];
      const std::uint32_t k1 = start[static_cast<std::size_t>(jy * ncx + jx1 + 1)];
      for (std::uint32_t k = k0; k < k1; ++k) {
        const double dx = xs[k] - xi, dy = ys[k] - yi;
        const double d2 = dx * dx + dy * dy;
        if (d2 >= r2) continue;
        const std::uint32_t j = sorted[k];
        if (j == i) continue;
        if (split && d2 >= ri2)
          outer.push_back(j);
        else
          list.index.push_back(j);
      }
    }
    list.inner[i] = list.index.size();
    list.index.insert(list.index.end(), outer.begin(), outer.end());
    list.offset[i + 1] = list.index.size();
  }
  return true;
}

}  // namespace mpswedge
