// Free-surface detection on still blocks: exactly the outer layer of a free block, and
// exactly the top row of water at rest in the tank.
#include "mpswedge/operators.hpp"
#include "mpswedge/scene.hpp"
#include "test_util.hpp"

#include <cmath>

using namespace mpswedge;

TEST_CASE("surface detection marks exactly the outer layer of a free block", "[surface]") {
  const double dp = 0.03;
  const int nx = 17, ny = 11;
  auto s = testutil::lattice(nx, ny, dp);
  testutil::detectAtRest(s, dp);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const bool outer = i == 0 || j == 0 || i == nx - 1 || j == ny - 1;
      INFO("particle (" << i << ", " << j << ")");
      CHECK(static_cast<bool>(s.surface[j * nx + i]) == outer);
    }
}

TEST_CASE("water at rest in the tank: the surface is exactly its top row", "[surface]") {
  Params p;
  p.scene = SceneType::Hydrostatic;
  p.tank_length = 0.6;
  p.tank_height = 0.5;
  p.water_depth = 0.3;
  p.water_length = 0.6;
  p.dp = 0.02;
  ParticleStore s;
  buildScene(p, s);
  testutil::detectAtRest(s, p.dp);
  int top = 0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (!s.isFluid(i)) continue;
    const bool top_row = s.y[i] > p.water_depth - p.dp;
    INFO("fluid particle at (" << s.x[i] << ", " << s.y[i] << ")");
    CHECK(static_cast<bool>(s.surface[i]) == top_row);
    top += top_row;
  }
  CHECK(top == 30);
  // Wall particles below the water line are inside the PPE; those in air well above it are surface.
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (!s.isWall(i)) continue;
    if (s.y[i] < p.water_depth - 3 * p.dp) CHECK_FALSE(s.surface[i]);
    if (s.y[i] > p.water_depth + 3 * p.dp) CHECK(s.surface[i]);
  }
}
