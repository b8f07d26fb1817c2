#include "mpswedge/decomposition.hpp"

#include <metis.h>

#include <algorithm>
#include <cmath>

namespace mpswedge {

void CellPartition::setGrid(double x0, double y0, double x1, double y1, double h) {
  ncx_ = std::max(1L, static_cast<long>(std::floor((x1 - x0) / h)));
  ncy_ = std::max(1L, static_cast<long>(std::floor((y1 - y0) / h)));
  // Square cells no smaller than h that cover the box exactly along the longer fit.
  h_ = std::max((x1 - x0) / ncx_, (y1 - y0) / ncy_);
  ncx_ = static_cast<long>(std::ceil((x1 - x0) / h_ - 1e-12));
  ncy_ = static_cast<long>(std::ceil((y1 - y0) / h_ - 1e-12));
  x0_ = x0;
  y0_ = y0;
  owner_.assign(static_cast<std::size_t>(cells()), 0);
  boundary_.assign(static_cast<std::size_t>(cells()), 0);
}

long CellPartition::cellOf(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) return -1;
  const double fx = std::floor((x - x0_) / h_), fy = std::floor((y - y0_) / h_);
  if (fx < 0 || fy < 0 || fx >= ncx_ || fy >= ncy_) return -1;
  return static_cast<long>(fy) * ncx_ + static_cast<long>(fx);
}

double CellPartition::distance2(long cell, double x, double y) const {
  const double ax = x0_ + (cell % ncx_) * h_, ay = y0_ + (cell / ncx_) * h_;
  const double dx = std::max({0.0, ax - x, x - (ax + h_)}), dy = std::max({0.0, ay - y, y - (ay + h_)});
  return dx * dx + dy * dy;
}

void CellPartition::markBoundary() {
  for (long c = 0; c < cells(); ++c) {
    const long cx = c % ncx_, cy = c / ncx_;
    char b = 0;
    for (long jy = std::max(0L, cy - 1); jy <= std::min(ncy_ - 1, cy + 1); ++jy)
      for (long jx = std::max(0L, cx - 1); jx <= std::min(ncx_ - 1, cx + 1); ++jx)
        if (owner_[jy * ncx_ + jx] != owner_[c]) b = 1;
    boundary_[c] = b;
  }
}

bool CellPartition::setOwners(const std::vector<int> &owner, int ranks) {
  if ((long)owner.size() != cells()) return false;
  for (int o : owner)
    if (o < 0 || o >= ranks) return false;
  owner_ = owner;
  markBoundary();
  return true;
}

PetscErrorCode CellPartition::partition(MPI_Comm comm, const std::vector<long> &count) {
  PetscMPIInt size, rank;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const long nc = cells();
  PetscCheck((long)count.size() == nc, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ, "cell counts: %ld entries for %ld cells",
             (long)count.size(), nc);
  if (size == 1) {
    std::fill(owner_.begin(), owner_.end(), 0);
    markBoundary();
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  std::vector<long> total(rank == 0 ? nc : 0);
  PetscCallMPI(MPI_Reduce(count.data(), total.data(), (int)nc, MPI_LONG, MPI_SUM, 0, comm));
  int ok = 1;
  if (rank == 0) {
    // Graph of the cells with their 8 neighbours (ghosts cross corners too).
    std::vector<idx_t> xadj(1, 0), adjncy, vwgt(nc), part(nc);
    adjncy.reserve(8 * nc);
    for (long c = 0; c < nc; ++c) {
      const long cx = c % ncx_, cy = c / ncx_;
      for (long jy = std::max(0L, cy - 1); jy <= std::min(ncy_ - 1, cy + 1); ++jy)
        for (long jx = std::max(0L, cx - 1); jx <= std::min(ncx_ - 1, cx + 1); ++jx)
          if (jy * ncx_ + jx != c) adjncy.push_back(static_cast<idx_t>(jy * ncx_ + jx));
      xadj.push_back(static_cast<idx_t>(adjncy.size()));
      // Particles weigh; an empty cell (air the jets may reach) weighs almost nothing.
      vwgt[c] = static_cast<idx_t>(16 * total[c] + 1);
    }
    idx_t nvtxs = static_cast<idx_t>(nc), ncon = 1, nparts = size, objval = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;  // the same partition on every run
    const int status =
        size <= 8 ? METIS_PartGraphRecursive(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), NULL, NULL,
                                             &nparts, NULL, NULL, options, &objval, part.data())
                  : METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), NULL, NULL, &nparts,
                                        NULL, NULL, options, &objval, part.data());
    ok = status == METIS_OK;
    for (long c = 0; c < nc; ++c) owner_[c] = static_cast<int>(part[c]);
  }
  PetscCallMPI(MPI_Bcast(&ok, 1, MPI_INT, 0, comm));
  PetscCheck(ok, comm, PETSC_ERR_LIB, "METIS could not partition %ld cells among %d ranks", nc, (int)size);
  PetscCallMPI(MPI_Bcast(owner_.data(), (int)nc, MPI_INT, 0, comm));
  markBoundary();
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace mpswedge
