// The domain decomposition: a grid of square cells over the tank (at least the largest
// interaction radius wide, so a particle's neighbours lie in its own and the 8 adjacent
// cells), partitioned among the ranks by METIS on the graph of cell adjacency with the
// particle count of each cell as its weight. A rank owns the particles in its cells.
#pragma once

#include "mpswedge/petsc_compat.hpp"

#include <vector>

namespace mpswedge {

class CellPartition {
 public:
  // Cells of side >= h covering [x0, x1] x [y0, y1]; every cell starts on rank 0.
  void setGrid(double x0, double y0, double x1, double y1, double h);

  long cells() const { return ncx_ * ncy_; }
  long cellsX() const { return ncx_; }
  long cellsY() const { return ncy_; }
  double cellSize() const { return h_; }
  // The cell holding (x, y); -1 when the point lies outside the grid or is not finite.
  long cellOf(double x, double y) const;
  int owner(long cell) const { return owner_[cell]; }
  // True when one of the 8 cells around `cell` belongs to another rank.
  bool onBoundary(long cell) const { return boundary_[cell]; }
  // Squared distance from (x, y) to the rectangle of `cell`.
  double distance2(long cell, double x, double y) const;

  // Partitions the cells among the ranks of comm; `count` holds, per cell, the particles
  // this rank owns there (summed over ranks for the weights). METIS runs on rank 0 and the
  // owner map is broadcast. Collective.
  PetscErrorCode partition(MPI_Comm comm, const std::vector<long> &count);
  // The owner of every cell, as partition() left it (for checkpoints), and back.
  const std::vector<int> &owners() const { return owner_; }
  bool setOwners(const std::vector<int> &owner, int ranks);

 private:
  void markBoundary();
  double x0_ = 0, y0_ = 0, h_ = 1;
  long ncx_ = 1, ncy_ = 1;
  std::vector<int> owner_;
  std::vector<char> boundary_;
};

}  // namespace mpswedge
