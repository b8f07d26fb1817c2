// The body's options, checked against each other and the tank: its shape and size, its
// placement over the water, the heel. Split from options.cpp, which reads them.
#include "mpswedge/outline.hpp"
#include "mpswedge/params.hpp"

#include <algorithm>
#include <cmath>

namespace mpswedge {

namespace {

PetscErrorCode checkWedgeSize(MPI_Comm comm, const Params &p) {
  PetscFunctionBeginUser;
  PetscCheck((p.wedge_breadth > 0) != (p.wedge_height > 0), comm, PETSC_ERR_USER_INPUT,
             "-wedge_breadth %g, -wedge_height %g: give exactly one of them, > 0", p.wedge_breadth, p.wedge_height);
  const double half = p.wedgeHalfBreadth();
  // The breadth first: a wedge wider than the water fits at no wedge_x.
  if (p.wedge_breadth > 0)
    PetscCheck(2 * half < p.water_length, comm, PETSC_ERR_USER_INPUT,
               "-wedge_breadth %g: wider than the water (water_length %g m); allowed breadth in (0, %g)", p.wedge_breadth,
               p.water_length, p.water_length);
  else
    PetscCheck(2 * half < p.water_length, comm, PETSC_ERR_USER_INPUT,
               "-wedge_height %g with -deadrise %g: the breadth 2 H / tan(deadrise) = %g m is wider than the water "
               "(water_length %g m); allowed wedge_height < %g m at this deadrise",
               p.wedge_height, p.deadrise, 2 * half, p.water_length, 0.5 * p.water_length * p.tanb());
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace

PetscErrorCode checkBody(MPI_Comm comm, Params &p) {
  PetscFunctionBeginUser;
  PetscCheck(p.scene == SceneType::Wedge || (p.body == BodyShape::Wedge && p.side_height == 0 && p.heel == 0), comm,
             PETSC_ERR_USER_INPUT, "-scene immersed: only the plain wedge, unheeled (-body wedge, -side_height 0, -heel 0)");
  PetscCheck(p.body == BodyShape::Cylinder || p.radius == 0, comm, PETSC_ERR_USER_INPUT, "-radius %g: only for -body cylinder",
             p.radius);
  PetscCheck(p.body == BodyShape::Points || p.body_points.empty(), comm, PETSC_ERR_USER_INPUT,
             "-body_points %s: only for -body points", p.body_points.c_str());
  // The outline's extent about the reference point, before the heel.
  Outline o;
  switch (p.body) {
    case BodyShape::Wedge:
      PetscCall(checkWedgeSize(comm, p));
      o = chineWedgeOutline(p.deadrise, p.wedgeHalfBreadth(), p.side_height, {0, 0});
      break;
    case BodyShape::Cylinder:
      PetscCheck(p.radius > 0, comm, PETSC_ERR_USER_INPUT, "-radius %g: must be > 0 (m) with -body cylinder", p.radius);
      o = circleOutline(p.radius, {0, 0}, p.dp);
      break;
    case BodyShape::Points: {
      PetscCheck(!p.body_points.empty(), comm, PETSC_ERR_USER_INPUT, "-body points: needs -body_points FILE");
      const std::string err = readOutline(p.body_points, o);
      PetscCheck(err.empty(), comm, PETSC_ERR_USER_INPUT, "-body_points %s", err.c_str());
      p.body_points_outline = o;  // every later pass over the scene uses this copy, not the file
      break;
    }
  }
  o = rotated(o, p.heel * M_PI / 180, {0, 0});
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (const Vec2 &v : o)
    lo[0] = std::min(lo[0], v.x), lo[1] = std::min(lo[1], v.y), hi[0] = std::max(hi[0], v.x), hi[1] = std::max(hi[1], v.y);
  p.body_half_breadth = 0.5 * (hi[0] - lo[0]);
  p.body_top = hi[1];
  if (p.wedge_x < 0) p.wedge_x = 0.5 * p.water_length - 0.5 * (hi[0] + lo[0]);
  const char *what = p.body == BodyShape::Points ? "-body_points' outline" : "the body";
  PetscCheck(p.wedge_x + lo[0] > 0 && p.wedge_x + hi[0] < p.water_length, comm, PETSC_ERR_USER_INPUT,
             "-wedge_x %g: %s (x from %g to %g m about it) must lie over the water, allowed wedge_x in (%g, %g)",
             p.wedge_x, what, lo[0], hi[0], -lo[0], p.water_length - hi[0]);
  PetscCheck(p.water_depth + lo[1] > 3 * p.dp && p.water_depth + hi[1] < 1.5 * p.tank_height, comm, PETSC_ERR_USER_INPUT,
             "%s: y from %g to %g m about the reference point at the water line (%g m): it must lie above the tank "
             "bottom (3 dp) and below 1.5 tank_height = %g m",
             what, lo[1], hi[1], p.water_depth, 1.5 * p.tank_height);
  if (p.placement == Placement::Conforming && !(p.body == BodyShape::Wedge && p.side_height == 0)) {
    std::vector<OutlineParticle> parts;
    const std::string err = conformingParticles(o, p.dp, p.wall_layers, parts);
    PetscCheck(err.empty(), comm, PETSC_ERR_USER_INPUT, "-dp %g with -placement conforming: %s", p.dp, err.c_str());
  }
  PetscCheck(p.body_half_breadth >= 3 * p.dp, comm, PETSC_ERR_USER_INPUT,
             "-dp %g: too coarse for a body of half-breadth %g m; allowed dp <= %g", p.dp, p.body_half_breadth,
             p.body_half_breadth / 3);
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace mpswedge
