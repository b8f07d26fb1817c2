// Neighbour search by cell lists: for every owned particle, every other particle (owned or
// ghost) within a radius, as compressed rows. One list at the largest radius serves every
// operator. Each row can be split at a smaller inner radius (re_n): the neighbours within it
// come first, so the operators of that radius visit only about a quarter of the row
// (pi 2.1^2 of pi 4^2 lattice neighbours) instead of skipping the rest one by one.
// Each row lists its neighbours in an order set by positions and ids alone, never by store
// index, so sums over neighbours come out bit for bit the same on any number of ranks.
#pragma once

#include "mpswedge/particles.hpp"

#include <cstdint>
#include <vector>

namespace mpswedge {

struct NeighbourList {
  double radius = 0;
  double inner_radius = 0;          // 0: rows not split
  std::vector<std::size_t> offset;  // owned + 1 entries
  std::vector<std::size_t> inner;   // owned entries: end of row i's part within inner_radius
  std::vector<std::uint32_t> index; // indices into the store (owned and ghost)
  // The owned particles in the visiting order (cells row by row, each cell in id order). A
  // numbering in this order makes every row's owned neighbours come in increasing order
  // within each part of the split row, so the PPE rows need merging, not sorting.
  std::vector<std::uint32_t> cell_order;

  std::size_t begin(std::size_t i) const { return offset[i]; }
  std::size_t end(std::size_t i) const { return offset[i + 1]; }
  // End of the part of row i that holds every neighbour closer than re: the inner part when
  // re is within the inner radius. Callers still test r < re (the inner radius may be larger).
  std::size_t end(std::size_t i, double re) const {
    return inner_radius > 0 && re <= inner_radius ? inner[i] : offset[i + 1];
  }
  std::size_t pairs() const { return index.size(); }
};

// Returns false when a position is not finite (the caller reports which step broke).
// inner_radius > 0 (and below radius) splits every row there; the pairs within it keep their
// relative order, so sums over them are the same bit for bit as over the unsplit row.
bool buildNeighbourList(const ParticleStore &s, double radius, NeighbourList &list, double inner_radius = 0);

}  // namespace mpswedge
