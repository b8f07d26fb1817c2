#include "mpswedge/neighbours.hpp"

#include <algorithm>
#include <cmath>

namespace mpswedge {

bool buildNeighbourList(const ParticleStore &s, double radius, NeighbourList &list) {
  const std::size_t n = s.size(), owned = s.owned;
  list.radius = radius;
  list.offset.assign(owned + 1, 0);
  list.index.clear();
  if (n == 0) return true;
  double xmin = s.x[0], xmax = s.x[0], ymin = s.y[0], ymax = s.y[0];
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) return false;
    xmin = std::min(xmin, s.x[i]);
    xmax = std::max(xmax, s.x[i]);
    ymin = std::min(ymin, s.y[i]);
    ymax = std::max(ymax, s.y[i]);
  }
  const double h = radius;
  const long ncx = static_cast<long>((xmax - xmin) / h) + 1;
  const long ncy = static_cast<long>((ymax - ymin) / h) + 1;
  const std::size_t ncell = static_cast<std::size_t>(ncx * ncy);
  // Counting sort of particles by cell.
  std::vector<std::uint32_t> cell_of(n), start(ncell + 1, 0), sorted(n);
  for (std::size_t i = 0; i < n; ++i) {
    const long cx = static_cast<long>((s.x[i] - xmin) / h), cy = static_cast<long>((s.y[i] - ymin) / h);
    cell_of[i] = static_cast<std::uint32_t>(cy * ncx + cx);
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sorted[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  const double r2 = radius * radius;
  list.index.reserve(owned * 56);
  for (std::size_t i = 0; i < owned; ++i) {
    const long cx = cell_of[i] % ncx, cy = cell_of[i] / ncx;
    const double xi = s.x[i], yi = s.y[i];
    for (long jy = std::max(0L, cy - 1); jy <= std::min(ncy - 1, cy + 1); ++jy) {
      for (long jx = std::max(0L, cx - 1); jx <= std::min(ncx - 1, cx + 1); ++jx) {
        const std::size_t c = static_cast<std::size_t>(jy * ncx + jx);
        for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
          const std::uint32_t j = sorted[k];
          if (j == i) continue;
          const double dx = s.x[j] - xi, dy = s.y[j] - yi;
          if (dx * dx + dy * dy < r2) list.index.push_back(j);
        }
      }
    }
    // In store order: memory-friendly access and sums in an order fixed by the store alone.
    std::sort(list.index.begin() + static_cast<long>(list.offset[i]), list.index.end());
    list.offset[i + 1] = list.index.size();
  }
  return true;
}

}  // namespace mpswedge
