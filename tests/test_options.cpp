// The options' table (option_table.hpp): its ranges read and print as intended, the shipped
// defaults and cases lie inside them, and every end of every ranged option is enforced by
// the table's own check, with a message naming the option, the value and the range. The
// table is where the ranges are specified, so these tests check that a row's range is what
// runs refuse, not which range a row should have; the one list kept here besides it is the
// snapshot attributes every earlier file holds, a compatibility the table must keep.
#include "mpswedge/option_table.hpp"
#include "test_util.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>

using namespace mpswedge;

namespace {
// The first message of an error, instead of PETSc's print to stderr.
std::string g_message;
PetscErrorCode keepMessage(MPI_Comm, int, const char *, const char *, PetscErrorCode n, PetscErrorType, const char *mess,
                           void *) {
  if (g_message.empty() && mess) g_message = mess;
  return n;
}
// The handler for a scope: popped on every way out (a failed REQUIRE too).
struct KeptMessages {
  KeptMessages() { g_message.clear(), PetscPushErrorHandler(keepMessage, NULL); }
  ~KeptMessages() { PetscPopErrorHandler(); }
};
// processOptions on opts: the first error message, "" when it passes.
std::string refusal(const std::string &opts, Params *out = nullptr) {
  testutil::setOptions(opts);
  Params p;
  PetscErrorCode err;
  {
    KeptMessages keep;
    err = processOptions(PETSC_COMM_WORLD, p);
  }
  PetscOptionsClear(NULL);
  if (out) *out = p;
  return err ? (g_message.empty() ? "error without a message" : g_message) : "";
}
}  // namespace

TEST_CASE("option ranges: open and closed ends, other options' values, 0 or a range", "[options]") {
  Params p;
  p.tank_height = 1.5;
  const Range depth = in(excluded(0), option(&Params::tank_height, "tank_height"));
  CHECK(depth.text() == "in (0, tank_height]");
  CHECK(depth.text(&p) == "in (0, tank_height = 1.5]");
  CHECK(!depth.holds(p, 0));
  CHECK(depth.holds(p, 1e-12));
  CHECK(depth.holds(p, 1.5));
  CHECK(!depth.holds(p, 1.5000001));
  const Range gain = in(0, excluded(2));
  CHECK(gain.text() == "in [0, 2)");
  CHECK(gain.holds(p, 0));
  CHECK(!gain.holds(p, 2));
  CHECK(above(0).text() == "> 0");
  CHECK(!above(0).holds(p, 0));
  CHECK(atLeast(1).text() == ">= 1");
  CHECK(atLeast(1).holds(p, 1));
  const Range radius = orZero("off", in(2.1, 4));
  CHECK(radius.text() == "0 (off) or in [2.1, 4]");
  CHECK(radius.holds(p, 0));
  CHECK(!radius.holds(p, 1));
  CHECK(radius.holds(p, 2.1));
  CHECK(!radius.holds(p, std::nan("")));  // a NaN is in no range
}

TEST_CASE("option table: unique names and fields, defaults inside their ranges", "[options]") {
  std::set<std::string> names;
  std::set<const void *> fields;  // two rows on one field: one of them reads the wrong one
  const Params defaults;
  for (const OptionRow &r : optionTable()) {
    INFO(r.name);
    CHECK(r.name[0] == '-');
    CHECK(names.insert(r.name).second);
    const void *field = r.real ? (const void *)&(defaults.*r.real)
                        : r.integer ? (const void *)&(defaults.*r.integer)
                        : r.logical ? (const void *)&(defaults.*r.logical)
                        : r.path ? (const void *)&(defaults.*r.path) : nullptr;
    if (field) CHECK(fields.insert(field).second);
    if (r.kind == OptionRow::Custom) CHECK(!r.range.any());  // a Custom row checks its own range
    if (!r.range.any()) continue;
    REQUIRE((r.kind == OptionRow::Real || r.kind == OptionRow::Int));
    const double v = r.kind == OptionRow::Real ? defaults.*r.real : double(defaults.*r.integer);
    // -water_length's default 0 stands for the whole tank: its row's range allows 0 too.
    CHECK(r.range.holds(defaults, v));
  }
  CHECK(names.size() > 80);  // every option of -help, not a part of them
}

TEST_CASE("every case file passes the options' checks", "[options]") {
  for (const char *c : {"wedge30", "wedge30b", "wedge45", "wedge60", "wedge30_heel10", "zhao1996", "cylinder", "hydrostatic",
                        "dambreak", "immersed60"}) {
    INFO(c);
    CHECK(refusal(std::string("-case ") + c) == "");
  }
}

// Files of every earlier version hold these attributes, and a restart refuses a file without
// one: a row that left this class would read such files as its default, one that joined it
// would refuse every file written before.
TEST_CASE("snapshots: the attributes every snapshot holds", "[options]") {
  const std::set<std::string> first = {
      "tank_length", "tank_height", "water_depth", "water_length", "dummy_layers", "dp", "dt", "t_end", "re_density",
      "re_laplacian", "rho", "nu", "gravity", "velocity", "deadrise", "wedge_x", "ppe_gamma", "surface_alpha",
      "surface_beta", "surface_beta_low", "clamp_negative_pressure", "collision_distance", "collision_restitution",
      "shift_coefficient", "shift_max", "shift_velocity", "window_start", "window_end", "scene", "placement",
      "wall_pressure", "pressure_gradient", "ppe_divergence", "shift_scale"};
  std::set<std::string> rows;
  for (const OptionRow &r : optionTable())
    if (r.saved == Saved::First) rows.insert(r.name + 1);
  CHECK(rows == first);
}

// Every end of every ranged option is given a value just outside it (at an open end, the end
// itself; an end that is another option's value, at the case's value of it) on the cases'
// wedge45: the run must stop with the table's message for that option (or, where two
// options bound each other, the other's).
TEST_CASE("each ranged option is refused just outside its range, by name", "[options]") {
  Params base;
  REQUIRE(refusal("-case wedge45", &base) == "");
  int tried = 0;
  for (const OptionRow &r : optionTable()) {
    for (const Bound *b : {&r.range.lo, &r.range.hi}) {
      if (!b->set) continue;
      const double end = b->at(base);
      const double step = r.kind == OptionRow::Int ? 1 : 0.5 * std::max(1e-3, std::fabs(end));
      double v = b->open ? end : (b == &r.range.lo ? end - step : end + step);
      if (r.range.zero && v == 0) v = b == &r.range.lo ? -step : step;  // 0 is allowed: go past it
      char text[32];
      if (r.kind == OptionRow::Int) std::snprintf(text, sizeof(text), "%lld", (long long)v);
      else std::snprintf(text, sizeof(text), "%g", v);
      const std::string opts = std::string("-case wedge45 ") + r.name + " " + text;
      INFO(opts);
      const std::string msg = refusal(opts);
      // Ends that are other options' values are printed with those values: then the prefix.
      const bool constant = !r.range.lo.field && !r.range.hi.field;
      const bool named = msg.rfind(std::string(r.name) + " " + text + ": must be " + (constant ? r.range.text() : ""), 0) == 0;
      const bool by_other = b->field && msg.rfind(std::string("-") + b->field_name + " ", 0) == 0;
      CHECK((named || by_other));
      ++tried;
    }
  }
  CHECK(tried > 50);
}
