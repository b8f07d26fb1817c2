// Neighbour search by cell lists: for every owned particle, every other particle (owned or
// ghost) within a radius, as compressed rows. One list at the largest radius serves every
// operator; the smaller-radius operators skip pairs beyond their radius (W = 0 there).
// Each row lists its neighbours in an order set by positions and ids alone, never by store
// index, so sums over neighbours come out bit for bit the same on any number of ranks.
#pragma once

#include "mpswedge/particles.hpp"

#include <cstdint>
#include <vector>

namespace mpswedge {

struct NeighbourList {
  double radius = 0;
  std::vector<std::size_t> offset;  // owned + 1 entries
  std::vector<std::uint32_t> index; // indices into the store (owned and ghost)

  std::size_t begin(std::size_t i) const { return offset[i]; }
  std::size_t end(std::size_t i) const { return offset[i + 1]; }
  std::size_t pairs() const { return index.size(); }
};

// Returns false when a position is not finite (the caller reports which step broke).
bool buildNeighbourList(const ParticleStore &s, double radius, NeighbourList &list);

}  // namespace mpswedge
