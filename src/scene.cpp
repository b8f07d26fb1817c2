#include "mpswedge/scene.hpp"

#include "mpswedge/outline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace mpswedge {

namespace {
constexpr double kEps = 1e-9;

// Hands the particles to a sink in order, numbering them: the id is the place in the order.
struct Emitter {
  const SceneSink &sink;
  std::int64_t next;
  void operator()(Kind k, Body b, double x, double y, double nx = 0, double ny = 0, double ds = 0) {
    sink(SceneParticle{next++, k, b, x, y, nx, ny, ds});
  }
  std::int64_t id() const { return next; }  // the id the next particle gets
};

void emitTank(const Params &p, Emitter &emit) {
  const double dp = p.dp, L = p.tank_length;
  const int layers = p.wall_layers + p.dummy_layers;
  const double thick = layers * dp;
  // Lattice points (k + 1/2) dp from each wall face; the right wall is mirrored from x = L.
  const int nx_in = static_cast<int>(std::floor(L / dp + kEps));
  const int ny = static_cast<int>(std::floor(p.tank_height / dp + kEps));
  auto classify = [&](double x, double y, double nxv, double nyv) {
    const double dx = std::max({0.0, -x, x - L}), dy = std::max(0.0, -y);
    const double d = std::hypot(dx, dy);  // distance to the water side of the walls
    if (d < p.wall_layers * dp - kEps) {
      emit(Kind::Wall, Body::Tank, x, y, nxv, nyv, dp);
    } else if (d < thick - kEps) {
      emit(Kind::Dummy, Body::Tank, x, y, nxv, nyv, 0);
    }
  };
  for (int j = -layers; j < ny; ++j) {
    const double y = (j + 0.5) * dp;
    for (int i = -layers; i < 0; ++i) {  // left wall and its corner
      const double x = (i + 0.5) * dp;
      classify(x, y, y < 0 && -y > -x ? 0 : 1, y < 0 && -y > -x ? 1 : 0);
    }
    if (j < 0) {  // bottom
      for (int i = 0; i < nx_in; ++i) classify((i + 0.5) * dp, y, 0, 1);
    }
    for (int i = 0; i < layers; ++i) {  // right wall and its corner
      const double x = L + (i + 0.5) * dp;
      classify(x, y, y < 0 && -y > x - L ? 0 : -1, y < 0 && -y > x - L ? 1 : 0);
    }
  }
}

}  // namespace

double hashNoise(std::int64_t id, int stream) {
  std::uint64_t z = static_cast<std::uint64_t>(id) * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(stream) * 0xD1B54A32D192ED03ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) / double(1ull << 52) - 1.0;
}

double keelHeight(const Params &p) {
  return p.water_depth - (p.scene == SceneType::Immersed ? p.wedge_depth : 0.0);
}

double wedgeClearance(const Params &p, double x, double y) {
  const double b = p.deadrise * M_PI / 180.0, tb = std::tan(b);
  const double ax = std::fabs(x - p.wedge_x), dy = y - keelHeight(p);
  // Below the keel, inside the cone between the two sides' outward normals (each at b from
  // the downward vertical), the nearest point of the outline is the keel itself.
  if (dy <= 0 && ax <= -dy * tb) return std::hypot(ax, dy);
  return (ax * tb - dy) * std::cos(b);  // to the nearer side, > 0 below it
}

namespace {

void emitWater(const Params &p, Emitter &emit) {
  const int nx = static_cast<int>(std::floor(p.water_length / p.dp + kEps));
  const int ny = static_cast<int>(std::floor(p.water_depth / p.dp + kEps));
  const double a = p.initial_jitter * p.dp;  // -initial_jitter: a disordered start for stress tests
  const bool immersed = p.scene == SceneType::Immersed;
  // A body placed from its outline displaces the lattice points inside it or nearer than
  // dp/2 to it (the plain wedge starts above the water, or is the immersed one below).
  const bool outline_body = p.hasWedge() && !plainWedge(p);
  const Outline o = outline_body ? bodyOutline(p) : Outline{};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * p.dp, y = (j + 0.5) * p.dp;
      // An immersed wedge displaces the lattice points closer than dp/2 to its outline, as the
      // tank walls do: its wall particles stand dp/2 inside it, so no fluid particle starts
      // nearer than dp to them.
      if (immersed && wedgeClearance(p, x, y) < 0.5 * p.dp - kEps) continue;
      if (outline_body && y > p.water_depth - 2 * p.body_half_breadth - p.dp &&
          outlineClearance(o, x, y) < 0.5 * p.dp - kEps)
        continue;
      const std::int64_t id = emit.id();
      // Two streams per seed; seed 0 is streams 1 and 2.
      const int sx = 1 + 2 * static_cast<int>(p.initial_jitter_seed), sy = sx + 1;
      emit(Kind::Fluid, Body::None, x + a * hashNoise(id, sx), y + a * hashNoise(id, sy));
    }
}

void emitWedge(const Params &p, Emitter &emit) {
  const double dp = p.dp, xc = p.wedge_x, yk = keelHeight(p);
  const double b = p.deadrise * M_PI / 180.0, tb = std::tan(b), cb = std::cos(b), sb = std::sin(b);
  const double H = p.wedgeHeightValue(), half = p.wedgeHalfBreadth();
  const int layers = p.wall_layers + p.dummy_layers;
  auto add = [&](int layer, double x, double y, double nxv, double nyv, double ds = -1) {
    if (layer < p.wall_layers)
      emit(Kind::Wall, Body::Wedge, x, y, nxv, nyv, ds < 0 ? dp : ds);
    else
      emit(Kind::Dummy, Body::Wedge, x, y, nxv, nyv, 0);
  };
  if (p.placement == Placement::Lattice) {
    // Original placement: background-lattice points inside the outline, by depth below it.
    const int i0 = static_cast<int>(std::floor((xc - half) / dp)) - 1;
    const int i1 = static_cast<int>(std::ceil((xc + half) / dp)) + 1;
    const int j0 = static_cast<int>(std::floor(yk / dp)) - 1;
    const int j1 = static_cast<int>(std::ceil((yk + H) / dp)) + 1;
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const double x = (i + 0.5) * dp, y = (j + 0.5) * dp;
        const double d_side = -wedgeClearance(p, x, y);  // depth inside the sides
        const double d_top = yk + H - y;
        const double d = std::min(d_side, d_top);
        if (d < -kEps || d >= layers * dp - kEps) continue;
        const int layer = static_cast<int>(std::floor(d / dp + kEps));
        const double sgn = x >= xc ? 1.0 : -1.0;
        if (d_side <= d_top)
          add(layer, x, y, sgn * sb, -cb);
        else
          add(layer, x, y, 0, 1);
      }
    }
    return;
  }
  // Conforming placement (paper eq. 11): even spacing dp along each side from the keel,
  // every further layer on a line parallel to the side, one dp deeper along its normal.
  for (int m = 0; m < layers; ++m) {
    const double o = (m + 0.5) * dp;          // depth of this layer below the outline
    const double apex_y = yk + o / cb;        // where the two offset sides meet
    const double y_top = yk + H - o;          // this layer's line under the deck
    if (apex_y > y_top) break;
    // The wall particles' weights ds must tile the outline, for the force integral
    // -sum P ds n. Side particle k projects onto its side at k dp + o tan b from the keel
    // (the offset lines meet o / cos b above it) and stands for dp around that; the keel
    // particle stands for the rest, [0, dp/2 + o tan b] of each side, dp (cos b + sin b)
    // projected at o = dp/2. (With dp cos b the strip [dp/2, dp/2 + o tan b] of each side
    // would be in no particle's weight: docs/validation.md, "Energy balance".)
    add(m, xc, apex_y, 0, -1, 2 * (0.5 * dp + o * tb) * cb);
    for (int k = 1;; ++k) {
      const double y = apex_y + k * dp * sb;
      if (y > y_top + kEps) break;
      for (double sgn : {-1.0, 1.0}) add(m, xc + sgn * k * dp * cb, y, sgn * sb, -cb);
    }
    // The deck: a row along the top, kept clear of the side particles.
    const double x_side_top = (y_top - apex_y) / tb;
    for (int q = 0; (q + 0.5) * dp <= x_side_top - 0.7 * dp; ++q)
      for (double sgn : {-1.0, 1.0}) add(m, xc + sgn * (q + 0.5) * dp, y_top, 0, 1);
  }
}

void emitOutlineBody(const Params &p, Emitter &emit) {
  const Outline o = bodyOutline(p);
  std::vector<OutlineParticle> parts;
  const int layers = p.wall_layers + p.dummy_layers;
  if (p.placement == Placement::Conforming) {
    const std::string err = conformingParticles(o, p.dp, layers, parts);
    if (!err.empty()) throw std::runtime_error(err);  // checked in checkBody before this is reached
  } else {
    latticeParticles(o, p.dp, layers, parts);
  }
  for (const auto &q : parts)
    emit(q.layer < p.wall_layers ? Kind::Wall : Kind::Dummy, Body::Wedge, q.x, q.y, q.nx, q.ny, q.ds);
}

void emitBody(const Params &p, Emitter &emit) {
  if (!plainWedge(p)) {
    emitOutlineBody(p, emit);
    return;
  }
  if (p.heel == 0) {
    emitWedge(p, emit);
    return;
  }
  const double a = p.heel * M_PI / 180;
  const Vec2 keel = {p.wedge_x, keelHeight(p)};
  const SceneSink turn = [&](const SceneParticle &q) {
    const Vec2 r = rotated(Vec2{q.x - keel.x, q.y - keel.y}, a), n = rotated(Vec2{q.nx, q.ny}, a);
    emit.sink(SceneParticle{q.id, q.kind, q.body, keel.x + r.x, keel.y + r.y, n.x, n.y, q.ds});
  };
  Emitter turned{turn, emit.next};
  emitWedge(p, turned);
  emit.next = turned.next;
}

// A sink that appends to a store, numbering on from what it holds.
SceneSink storeSink(ParticleStore &s) {
  return [&s](const SceneParticle &q) { s.add(q.id, q.kind, q.body, q.x, q.y, q.nx, q.ny, q.ds); };
}

template <void (*Part)(const Params &, Emitter &)>
void addPart(const Params &p, ParticleStore &s) {
  const SceneSink sink = storeSink(s);
  Emitter emit{sink, static_cast<std::int64_t>(s.size())};
  Part(p, emit);
  s.owned = s.size();
}

}  // namespace

std::int64_t emitScene(const Params &p, const SceneSink &sink) {
  Emitter emit{sink, 0};
  emitTank(p, emit);
  emitWater(p, emit);
  if (p.hasWedge()) emitBody(p, emit);
  return emit.id();
}

// The plain wedge keeps the paper's own placements (emitWedge); every other body is placed
// from its outline, heel included; a heeled plain wedge is turned about its keel.
bool plainWedge(const Params &p) {
  return p.body == BodyShape::Wedge && p.side_height == 0 && (p.heel == 0 || p.placement == Placement::Conforming);
}

void addTank(const Params &p, ParticleStore &s) { addPart<emitTank>(p, s); }
void addWaterBlock(const Params &p, ParticleStore &s) { addPart<emitWater>(p, s); }
void addWedge(const Params &p, ParticleStore &s) { addPart<emitBody>(p, s); }

Outline bodyOutline(const Params &p) {
  const Vec2 ref = {p.wedge_x, keelHeight(p)};
  Outline o;
  switch (p.body) {
    case BodyShape::Wedge: o = chineWedgeOutline(p.deadrise, p.wedgeHalfBreadth(), p.side_height, ref); break;
    case BodyShape::Cylinder: o = circleOutline(p.radius, ref, p.dp); break;
    case BodyShape::Points:
      o = p.body_points_outline;  // read and checked once, in checkBody
      for (Vec2 &v : o) v = {ref.x + v.x, ref.y + v.y};
      break;
  }
  return rotated(o, p.heel * M_PI / 180, ref);
}

void buildScene(const Params &p, ParticleStore &all) {
  emitScene(p, storeSink(all));
  all.owned = all.size();
}

}  // namespace mpswedge
