// The scene builder: a tank (first-kind wall particles with dummy layers behind them), a
// water block, and for wedge scenes a wedge with either particle placement of the paper.
// Geometric surfaces sit half a spacing outside the particle rows, so the still water line
// (water_depth) and the wedge outline (keel at the water line at t = 0, or -wedge_depth
// below it in the immersed scene) are where the
// volumes the particles stand for meet.
#pragma once

#include "mpswedge/params.hpp"
#include "mpswedge/particles.hpp"

#include <cstdint>

namespace mpswedge {

// Appends the whole scene, with ids 0..N-1 in a fixed order, to `all` (owned = size).
void buildScene(const Params &p, ParticleStore &all);

// A pseudo-random number in [-1, 1) from an id and a stream (splitmix64): the same on every
// rank and every run (the -initial_jitter of the water, and the tests' disturbances).
double hashNoise(std::int64_t id, int stream);

// The parts, exposed for tests.
void addTank(const Params &p, ParticleStore &s);
void addWaterBlock(const Params &p, ParticleStore &s);
void addWedge(const Params &p, ParticleStore &s);

// The keel's height above the tank bottom at t = 0: the still water line, or -wedge_depth
// below it for the immersed scene.
double keelHeight(const Params &p);
// Distance from (x, y) to the wedge's sides at t = 0, > 0 outside (below them), <= 0 inside;
// valid below the deck.
double wedgeClearance(const Params &p, double x, double y);

}  // namespace mpswedge
