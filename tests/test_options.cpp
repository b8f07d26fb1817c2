// The options' table (option_table.hpp): its ranges read and print as intended, the shipped
// defaults and cases lie inside them, and every ranged option is refused just outside its
// range by the table's own check, with a message naming the option, the value and the range.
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
// processOptions on opts: the first error message, "" when it passes.
std::string refusal(const std::string &opts) {
  testutil::setOptions(opts);
  g_message.clear();
  Params p;
  REQUIRE(PetscPushErrorHandler(keepMessage, NULL) == 0);
  const PetscErrorCode err = processOptions(PETSC_COMM_WORLD, p);
  REQUIRE(PetscPopErrorHandler() == 0);
  PetscOptionsClear(NULL);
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

TEST_CASE("option table: unique names, defaults inside their ranges", "[options]") {
  std::set<std::string> names;
  const Params defaults;
  for (const OptionRow &r : optionTable()) {
    INFO(r.name);
    CHECK(r.name[0] == '-');
    CHECK(names.insert(r.name).second);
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

// Every option with a constant end is given a value just outside it (at an open end, the end
// itself) on the cases' wedge45: the run must stop with the table's message for that option.
TEST_CASE("each ranged option is refused just outside its range, by name", "[options]") {
  int tried = 0;
  for (const OptionRow &r : optionTable()) {
    for (const Bound *b : {&r.range.lo, &r.range.hi}) {
      if (!b->set || b->field) continue;
      const double step = r.kind == OptionRow::Int ? 1 : 0.5 * std::max(1e-3, std::fabs(b->value));
      double v = b->open ? b->value : (b == &r.range.lo ? b->value - step : b->value + step);
      if (r.range.zero && v == 0) v = b == &r.range.lo ? -step : step;  // 0 is allowed: go past it
      char text[32];
      std::snprintf(text, sizeof(text), "%g", v);
      const std::string opts = std::string("-case wedge45 ") + r.name + " " + text;
      INFO(opts);
      const std::string msg = refusal(opts);
      // Ends that are other options' values are printed with those values: then the prefix.
      const bool constant = !r.range.lo.field && !r.range.hi.field;
      CHECK(msg.rfind(std::string(r.name) + " " + text + ": must be " + (constant ? r.range.text() : ""), 0) == 0);
      ++tried;
    }
  }
  CHECK(tried > 40);
}
