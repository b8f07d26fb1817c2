// Scene geometry: the tank's layers, the wedge's two placements (the conforming one exactly
// on offset lines with even spacing, eq. 11), unique ids, nothing overlapping the water.
#include "mpswedge/scene.hpp"
#include "test_util.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <set>
#include <vector>

using namespace mpswedge;

namespace {
Params wedgeParams(Placement placement) {
  Params p;
  p.scene = SceneType::Wedge;
  p.dp = 0.02;
  p.deadrise = 30;
  p.wedge_height = 0.2;
  p.wedge_x = 1.5;
  p.water_length = 3.0;
  p.placement = placement;
  return p;
}
}  // namespace

TEST_CASE("tank and water block", "[scene]") {
  Params p;
  p.scene = SceneType::Hydrostatic;
  p.tank_length = 1.0;
  p.tank_height = 1.2;
  p.water_depth = 0.5;
  p.water_length = 1.0;
  p.dp = 0.02;
  ParticleStore s;
  buildScene(p, s);
  std::size_t fluid = 0, wall = 0, dummy = 0;
  std::set<std::int64_t> ids(s.id.begin(), s.id.end());
  CHECK(ids.size() == s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    fluid += s.isFluid(i);
    wall += s.isWall(i);
    dummy += s.isDummy(i);
    if (s.isWall(i)) {  // every first-kind wall particle is half a spacing from the water side
      const double d = std::max({-s.x[i], s.x[i] - p.tank_length, -s.y[i]});
      CHECK(d == Approx(0.5 * p.dp).epsilon(1e-9));
    }
  }
  CHECK(fluid == 50 * 25);
  // Bottom 50 + two side walls of 60 rows + corners: (rows below 0: 3, each side 3 columns).
  CHECK(wall == 50 + 2 * 60 + 2 * 1);
  CHECK(dummy == 2 * 50 + 2 * (2 * 60) + 2 * (9 - 1 - 1));  // corners: 3x3 minus wall and far corner
  CHECK(s.owned == s.size());
}

TEST_CASE("conforming wedge: sides on offset lines, spacing dp, keel at the water line", "[scene]") {
  const Params p = wedgeParams(Placement::Conforming);
  ParticleStore s;
  addWedge(p, s);
  const double b = p.deadrise * M_PI / 180, tb = std::tan(b), cb = std::cos(b);
  int side_walls = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double d_side = (s.y[i] - p.water_depth - std::fabs(s.x[i] - p.wedge_x) * tb) * cb;
    const double d_top = p.water_depth + p.wedgeHeightValue() - s.y[i];
    CHECK(std::min(d_side, d_top) > 0);  // nothing below the outline
    if (s.isWall(i) && s.ny[i] < 0) {
      CHECK(d_side == Approx(0.5 * p.dp).epsilon(1e-9));
      ++side_walls;
    }
    if (s.isDummy(i) && d_side < d_top) {
      const double layer = d_side / p.dp - 0.5;  // 1 or 2
      CHECK(std::fabs(layer - std::round(layer)) < 1e-9);
    }
  }
  // Even spacing along one side: projections on the side direction are multiples of dp.
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!(s.isWall(i) && s.ny[i] < 0 && s.x[i] > p.wedge_x)) continue;
    const double along = (s.x[i] - p.wedge_x) / cb / p.dp;
    CHECK(std::fabs(along - std::round(along)) < 1e-9);
  }
  const double side_length = (p.wedgeHeightValue() - 0.5 * p.dp - 0.5 * p.dp / cb) / std::sin(b);
  CHECK(side_walls == 1 + 2 * static_cast<int>(std::floor(side_length / p.dp + 1e-9)));
}

TEST_CASE("conforming wedge: the wall weights tile the wetted outline", "[scene]") {
  // A uniform pressure P on the keel and the sides must push the wedge up with P times the
  // breadth they cover: from the keel to half a spacing past the last side particle, on
  // both sides. Each particle stands for the outline between the midpoints to its
  // neighbours (projected on the side).
  for (double deadrise : {30.0, 45.0, 60.0}) {
    INFO("deadrise " << deadrise);
    Params p = wedgeParams(Placement::Conforming);
    p.deadrise = deadrise;
    ParticleStore s;
    addWedge(p, s);
    const double b = deadrise * M_PI / 180, cb = std::cos(b), sb = std::sin(b);
    double fy = 0, fx = 0, s_last = 0;
    std::vector<double> along;  // outline coordinates of the right side's particles, from the keel
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.isWall(i) || s.ny[i] >= 0) continue;  // the keel and the sides, not the deck
      fy -= s.ds[i] * s.ny[i];
      fx -= s.ds[i] * s.nx[i];
      const double sx = s.x[i] - p.wedge_x, sy = s.y[i] - p.water_depth;
      if (sx >= -1e-12) along.push_back(sx * cb + sy * sb);
    }
    std::sort(along.begin(), along.end());
    s_last = along.back();
    CHECK(fx == Approx(0).margin(1e-12));
    CHECK(fy == Approx(2 * (s_last + 0.5 * p.dp) * cb).epsilon(1e-12));
    // The side particles stand dp apart on the outline, and the keel's weight reaches the
    // midpoint to the first of them.
    for (std::size_t k = 2; k < along.size(); ++k) CHECK(along[k] - along[k - 1] == Approx(p.dp).epsilon(1e-9));
    CHECK(along.size() >= 3);
  }
}

TEST_CASE("lattice wedge: background-lattice points in the band below the outline", "[scene]") {
  const Params p = wedgeParams(Placement::Lattice);
  ParticleStore s;
  addWedge(p, s);
  const double b = p.deadrise * M_PI / 180, tb = std::tan(b), cb = std::cos(b);
  for (std::size_t i = 0; i < s.size(); ++i) {
    // On the background lattice.
    const double fx = s.x[i] / p.dp - 0.5, fy = s.y[i] / p.dp - 0.5;
    CHECK(std::fabs(fx - std::round(fx)) < 1e-9);
    CHECK(std::fabs(fy - std::round(fy)) < 1e-9);
    const double d_side = (s.y[i] - p.water_depth - std::fabs(s.x[i] - p.wedge_x) * tb) * cb;
    const double d_top = p.water_depth + p.wedgeHeightValue() - s.y[i];
    const double d = std::min(d_side, d_top);
    CHECK(d >= 0);
    if (s.isWall(i)) CHECK(d < p.dp);
    if (s.isDummy(i)) CHECK(d >= p.dp - 1e-12);
  }
  // Lowest wedge particle is above the top water row by at least dp.
  double ymin = 1e9;
  for (double y : s.y) ymin = std::min(ymin, y);
  CHECK(ymin - (p.water_depth - 0.5 * p.dp) >= p.dp - 1e-12);
}

// -initial_jitter moves each water particle by up to a dp in x and y; -initial_jitter_seed
// picks another realisation of it: every particle moved, within the same bound, the same
// particles in the same order, and seed 0 the start without the option.
TEST_CASE("jitter seeds: other displacements within the same bound", "[scene]") {
  Params p;
  p.scene = SceneType::Hydrostatic;
  p.tank_length = 0.4, p.tank_height = 0.4, p.water_depth = 0.2, p.water_length = 0.4, p.dp = 0.02;
  p.initial_jitter = 0.2;
  const double a = p.initial_jitter * p.dp;
  std::vector<ParticleStore> starts;
  for (PetscInt seed : {0, 1, 2}) {
    p.initial_jitter_seed = seed;
    starts.emplace_back();
    buildScene(p, starts.back());
  }
  const ParticleStore &s0 = starts[0];
  for (std::size_t k = 1; k < starts.size(); ++k) {
    const ParticleStore &s = starts[k];
    REQUIRE(s.size() == s0.size());
    std::size_t fluid = 0, moved = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      REQUIRE(s.id[i] == s0.id[i]);
      if (!s.isFluid(i)) continue;
      ++fluid;
      // The lattice point both started from, (i + 1/2) dp in each direction: a displacement
      // below dp/2 leaves x in [i dp, (i + 1) dp).
      const double lx = (std::floor(s0.x[i] / p.dp) + 0.5) * p.dp, ly = (std::floor(s0.y[i] / p.dp) + 0.5) * p.dp;
      CHECK(std::fabs(s.x[i] - lx) <= a * (1 + 1e-12));
      CHECK(std::fabs(s.y[i] - ly) <= a * (1 + 1e-12));
      moved += s.x[i] != s0.x[i] && s.y[i] != s0.y[i];
    }
    CHECK(fluid == 20 * 10);
    CHECK(moved == fluid);
  }
}

// A case file's dt goes with its dp: -dp alone keeps the case's dt/dp; -dt wins; the case's
// own dp keeps its dt.
TEST_CASE("case time step follows -dp unless -dt is given", "[scene]") {
  struct Expect {
    const char *opts;
    double dt;
    bool scaled;
  } cases[] = {{"-case wedge45", 0.0002, false},
               {"-case wedge45 -dp 0.01", 0.0004, true},
               {"-case wedge45 -dp 0.0025", 0.0001, true},
               {"-case wedge45 -dp 0.01 -dt 0.0003", 0.0003, false},
               {"-case wedge45 -dp 0.005", 0.0002, false},
               {"-case hydrostatic -dp 0.04", 0.002, true}};
  for (const auto &e : cases) {
    INFO(e.opts);
    testutil::setOptions(e.opts);
    mpswedge::Params p;
    REQUIRE(mpswedge::processOptions(PETSC_COMM_WORLD, p) == 0);
    CHECK(p.dt == e.dt);  // exactly: the scaled step is rounded to 12 digits, as if typed
    CHECK((p.dt_scaled_from.second > 0) == e.scaled);
  }
  PetscOptionsClear(NULL);
}

// Refining dt alone below the case's step at this dp and speed (the same V dt / dp) gives the
// consistent scheme that step as its relaxation time, unless one is given (0 included) or
// -ppe_gamma_dt is; at or above the case's step, and with the paper scheme, one step.
TEST_CASE("relaxation time: the case's step when -dt refines it", "[scene]") {
  struct Expect {
    const char *opts;
    double relaxation;
  } cases[] = {{"-case wedge45 -dp 0.01", 0},
               {"-case wedge45 -dp 0.01 -dt 0.0004", 0},
               {"-case wedge45 -dp 0.01 -dt 0.0002", 0.0004},
               {"-case wedge45 -dt 0.0001", 0.0002},
               {"-case wedge45 -dp 0.01 -dt 0.0005", 0},
               {"-case wedge45 -dp 0.01 -dt 0.0002 -consistent_relaxation_time 0", 0},
               {"-case wedge45 -dp 0.01 -dt 0.0001 -consistent_relaxation_time 0.0002", 0.0002},
               {"-case wedge45 -dp 0.01 -dt 0.0002 -ppe_gamma_dt 0.0004", 0},
               {"-case wedge45 -scheme paper -dp 0.01 -dt 0.0002", 0},
               {"-case wedge45 -dp 0.02 -velocity 5 -dt 0.0002", 0},
               {"-case wedge45 -velocity 2 -dt 0.00005", 0.0001}};
  for (const auto &e : cases) {
    INFO(e.opts);
    testutil::setOptions(e.opts);
    mpswedge::Params p;
    REQUIRE(mpswedge::processOptions(PETSC_COMM_WORLD, p) == 0);
    CHECK(p.consistent_relaxation_time == e.relaxation);  // exactly: rounded to 12 digits, as typed
    CHECK(p.relaxation_from_case == (e.relaxation > 0 && !std::strstr(e.opts, "-consistent_relaxation_time")));
  }
  PetscOptionsClear(NULL);
}

TEST_CASE("immersed wedge: keel at -wedge_depth, no water within dp/2 of the outline", "[scene]") {
  Params p = wedgeParams(Placement::Conforming);
  p.scene = SceneType::Immersed;
  p.deadrise = 60;
  p.tank_length = 1.0;
  p.water_length = 1.0;
  p.water_depth = 0.5;
  p.wedge_x = 0.5;
  p.wedge_depth = 0.1;
  ParticleStore s;
  buildScene(p, s);
  const double yk = keelHeight(p), tb = std::tan(p.deadrise * M_PI / 180);
  CHECK(yk == Approx(0.4));
  int fluid = 0, removed_by_hand = 0;
  double keel_wall_y = 1e9;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.isFluid(i)) {
      ++fluid;
      CHECK(wedgeClearance(p, s.x[i], s.y[i]) >= 0.5 * p.dp - 1e-9);
    } else if (s.isWall(i) && s.body[i] == static_cast<int>(Body::Wedge)) {
      keel_wall_y = std::min(keel_wall_y, s.y[i]);
      CHECK(wedgeClearance(p, s.x[i], s.y[i]) < 0);  // inside the body
    }
  }
  // The keel particle stands dp/2 inside the outline, along the bisector: dp/2 / cos b above it.
  CHECK(keel_wall_y == Approx(yk + 0.5 * p.dp / std::cos(p.deadrise * M_PI / 180)).epsilon(1e-12));
  // Every lattice point the wedge does not displace is water, and only those: count them
  // with the clearance written out independently (nearest point of two half-lines).
  const int nx = static_cast<int>(std::round(p.water_length / p.dp)), ny = static_cast<int>(std::round(p.water_depth / p.dp));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * p.dp, y = (j + 0.5) * p.dp;
      double best = 1e9;  // distance to the union of the two sides, rays from the keel
      for (double sgn : {-1.0, 1.0}) {
        const double ex = sgn * std::cos(std::atan(tb)), ey = std::sin(std::atan(tb));
        const double along = std::max(0.0, (x - p.wedge_x) * ex + (y - yk) * ey);
        best = std::min(best, std::hypot(x - p.wedge_x - along * ex, y - yk - along * ey));
      }
      const bool inside = y > yk + std::fabs(x - p.wedge_x) * tb;
      if (inside || best < 0.5 * p.dp - 1e-9) ++removed_by_hand;
    }
  CHECK(fluid == nx * ny - removed_by_hand);
  CHECK(removed_by_hand > 0);
}
