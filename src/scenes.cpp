#include "mpswedge/scenes.hpp"

#include "mpswedge/force.hpp"
#include "mpswedge/reference.hpp"
#include "mpswedge/scene.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace mpswedge {

namespace {

// Mean of a history over its rows from `from` (a fraction of the run) to the end.
double tailMean(const std::vector<double> &h, double from) {
  const std::size_t k0 = static_cast<std::size_t>(h.size() * from);
  double sum = 0;
  for (std::size_t k = k0; k < h.size(); ++k) sum += h[k];
  return h.size() > k0 ? sum / double(h.size() - k0) : 0.0;
}

// A tank without a body: the hydrostatic tank and the dam break.
class Tank : public SceneKind {
 public:
  PetscErrorCode describe(MPI_Comm, const Params &) const override { return PETSC_SUCCESS; }
};

// Any body entering the water at the options' motion.
class BodyEntry : public SceneKind {
 public:
  PetscErrorCode describe(MPI_Comm comm, const Params &p) const override {
    return PetscPrintf(comm, "  body: %s, breadth %g m, height %g m above its reference point, heel %g deg, %s placement, %s motion\n",
                       bodyShapeName(p.body), 2 * p.body_half_breadth, p.body_top, p.heel, placementName(p.placement),
                       motionName(p.motion));
  }
  PetscErrorCode makeMotion(MPI_Comm comm, const Params &p, std::unique_ptr<Motion> &motion) const override {
    return mpswedge::makeMotion(comm, p, motion);
  }
  bool hasBody() const override { return true; }
  double coefficientSpeed(const Params &p) const override { return p.velocity; }
};

// The paper's wedge (with knuckles too): the coefficient fit over [window_start, window_end]
// t_sep, the energy balance over it, and the references of the wedge.
class WedgeEntry : public BodyEntry {
 public:
  PetscErrorCode describe(MPI_Comm comm, const Params &p) const override {
    if (!plainWedge(p) || p.heel != 0) return BodyEntry::describe(comm, p);
    return PetscPrintf(comm, "  wedge: deadrise %g deg, breadth %g m, height %g m, %s placement, t_sep %.4f s\n",
                       p.deadrise, 2 * p.wedgeHalfBreadth(), p.wedgeHeightValue(), placementName(p.placement),
                       p.tSeparation());
  }
  std::pair<double, double> window(const Params &p) const override {
    return {p.window_start * p.tSeparation(), p.window_end * p.tSeparation()};
  }
  PetscErrorCode measure(MPI_Comm comm, const Params &p, const ParticleStore &s, const History &h,
                         RunSummary &r) const override {
    PetscFunctionBeginUser;
    PetscCall(SceneKind::measure(comm, p, s, h, r));
    const auto w = window(p);
    r.fit = fitForce(h[kTime], h[kFy], p.rho, p.velocity, w.first, w.second);
    r.fit_exchange = fitForce(h[kTime], h[kFyExchange], p.rho, p.velocity, w.first, w.second);
    r.fit_contact = fitForce(h[kTime], h[kFyContact], p.rho, p.velocity, w.first, w.second);
    r.energy = energyBalance(h[kTime], h[kFy], h[kFyContact], h[kKinetic], h[kPotential], p.velocity, w.first, w.second);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  void report(const Params &p, const RunSummary &r, JsonObject &j) const override;
  PetscErrorCode print(MPI_Comm comm, const Params &p, const RunSummary &r) const override;
};

// The wedge held at rest with its keel -wedge_depth under the water: its force against
// Archimedes' at the level the water settles to.
class ImmersedBody : public SceneKind {
 public:
  bool hasBody() const override { return true; }
  PetscErrorCode describe(MPI_Comm comm, const Params &p) const override {
    return PetscPrintf(comm, "  immersed wedge at rest: deadrise %g deg, height %g m, %s placement, keel %g m below the water line\n",
                       p.deadrise, p.wedgeHeightValue(), placementName(p.placement), p.wedge_depth);
  }
  PetscErrorCode measure(MPI_Comm comm, const Params &p, const ParticleStore &s, const History &h,
                         RunSummary &r) const override {
    PetscFunctionBeginUser;
    PetscCall(SceneKind::measure(comm, p, s, h, r));
    long fluid = 0;
    for (std::size_t i = 0; i < s.owned; ++i) fluid += s.isFluid(i);
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &fluid, 1, MPI_LONG, MPI_SUM, comm));
    // The water actually placed (the lattice less what the wedge displaced) sets the level.
    const double yk = keelHeight(p);
    r.still_level = reference::stillLevelAroundWedge(p.tank_length, yk, p.deadrise, fluid * p.dp * p.dp);
    r.buoyancy = reference::wedgeBuoyancy(p.rho, p.gravity, p.deadrise, r.still_level - yk);
    r.force_mean = tailMean(h[kFy], 0.5);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  void report(const Params &p, const RunSummary &r, JsonObject &j) const override {
    j.add("deadrise", p.deadrise);
    j.add("placement", std::string(placementName(p.placement)));
    j.add("wedge_depth", p.wedge_depth);
    j.add("still_level", r.still_level);
    j.add("buoyancy", r.buoyancy);
    j.add("force_mean_second_half", r.force_mean);
    j.add("force_error_vs_buoyancy", r.force_mean / r.buoyancy - 1);
  }
  PetscErrorCode print(MPI_Comm comm, const Params &p, const RunSummary &r) const override {
    return PetscPrintf(comm,
                       "wedge at rest, keel %g m below the water line: Fy %.4g N/m (mean over the second half) against "
                       "Archimedes %.4g N/m at the still level %.5f m (error %+.2f%%)\n",
                       p.wedge_depth, r.force_mean, r.buoyancy, r.still_level, 100 * (r.force_mean / r.buoyancy - 1));
  }
  double bottomPressureExpected(const Params &p, const RunSummary &r) const override {
    return p.rho * p.gravity * r.still_level;
  }
};

void WedgeEntry::report(const Params &p, const RunSummary &r, JsonObject &j) const {
  const double b = p.deadrise, ts = p.tSeparation();
  const ForceFit &f = r.fit;
  j.add("deadrise", b);
  j.add("placement", std::string(placementName(p.placement)));
  j.add("velocity", p.velocity);
  j.add("t_sep", ts);
  j.addRaw("window", "[" + std::to_string(p.window_start * ts) + ", " + std::to_string(p.window_end * ts) + "]");
  j.add("window_samples", (long)f.samples);
  j.add("force_coefficient", f.coefficient);
  j.add("force_coefficient_raw", f.raw);
  j.add("force_coefficient_raw_se", f.raw_se);
  j.add("force_quadratic", f.quadratic);
  j.add("force_oscillation", f.oscillation);
  {
    std::string parts = "[";
    for (int q = 0; q < ForceFit::kParts; ++q) {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%s%.6g", q ? ", " : "", f.parts[q]);
      parts += std::isfinite(f.parts[q]) ? buf : (q ? ", null" : "null");
    }
    j.addRaw("force_coefficient_fifths", parts + "]");
  }
  j.add("exchange_force_coefficient", r.fit_exchange.coefficient);
  j.add("exchange_force_coefficient_raw", r.fit_exchange.raw);
  j.add("contact_force_coefficient_raw", r.fit_contact.raw);
  j.add("energy_gain_window", r.energy.gain);
  j.add("work_pressure_window", r.energy.work_pressure);
  j.add("work_contact_window", r.energy.work_contact);
  j.add("energy_ratio", r.energy.ratio());
  if (r.has_budget) {
    char buf[256];
    std::snprintf(buf, sizeof(buf), "{\"predict\": %.10g, \"collide\": %.10g, \"correct\": %.10g, \"shift\": %.10g}",
                  r.budget[0], r.budget[1], r.budget[2], r.budget[3]);
    j.addRaw("energy_budget_window", buf);
  }
  j.add("mlm", reference::mlm(b));
  j.add("wagner", reference::wagner(b));
  j.add("von_karman", reference::vonKarman(b));
  j.add("exact_similarity", reference::exactSimilarity(b));
  j.add("paper_mps", reference::paperMps(b));
  j.add("error_vs_mlm", f.coefficient / reference::mlm(b) - 1);
  j.add("error_vs_exact", f.coefficient / reference::exactSimilarity(b) - 1);
  j.add("raw_error_vs_paper_mps", f.raw / reference::paperMps(b) - 1);
}

PetscErrorCode WedgeEntry::print(MPI_Comm comm, const Params &p, const RunSummary &r) const {
  const double b = p.deadrise;
  const ForceFit &f = r.fit;
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(comm,
                        "force coefficient C = F/(rho V^3 t) over [%.3f, %.3f] s (%d samples):\n"
                        "  fitted (slamming part) %.4f   raw mean %.4f +- %.4f (noise, batch means)   oscillation %.3f\n"
                        "  mean over each fifth of the window %.4f %.4f %.4f %.4f %.4f\n"
                        "  collisions with the wedge add %.4f (raw); energy the fluid gained over the window / work of the wall pressures %.3f\n"
                        "  MLM %.4f (error %+.1f%%)   exact similarity %.4f   paper MPS %.2f   Wagner %.3f   von Karman %.3f\n",
                        p.window_start * p.tSeparation(), p.window_end * p.tSeparation(), f.samples, f.coefficient, f.raw,
                        f.raw_se, f.oscillation, f.parts[0], f.parts[1], f.parts[2], f.parts[3], f.parts[4],
                        r.fit_contact.raw, r.energy.ratio(), reference::mlm(b),
                        100 * (f.coefficient / reference::mlm(b) - 1), reference::exactSimilarity(b),
                        reference::paperMps(b), reference::wagner(b), reference::vonKarman(b)));
  // Only the pairwise (P_j + P_i) gradient defines the momentum-exchange force.
  if (std::isfinite(r.fit_exchange.raw))
    PetscCall(PetscPrintf(comm, "  momentum exchange: fitted %.4f, raw %.4f\n", r.fit_exchange.coefficient, r.fit_exchange.raw));
  PetscFunctionReturn(PETSC_SUCCESS);
}

}  // namespace

PetscErrorCode SceneKind::makeMotion(MPI_Comm, const Params &, std::unique_ptr<Motion> &motion) const {
  motion.reset();
  return PETSC_SUCCESS;
}

PetscErrorCode SceneKind::measure(MPI_Comm, const Params &, const ParticleStore &, const History &h,
                                  RunSummary &r) const {
  r.bottom_pressure = tailMean(h[kPBottom], 0.75);
  return PETSC_SUCCESS;
}

PetscErrorCode SceneKind::print(MPI_Comm, const Params &, const RunSummary &) const { return PETSC_SUCCESS; }

std::unique_ptr<SceneKind> makeSceneKind(const Params &p) {
  // The one place that asks which scene the options name.
  switch (p.scene) {
    case SceneType::Wedge:
      if (p.body == BodyShape::Wedge) return std::make_unique<WedgeEntry>();
      return std::make_unique<BodyEntry>();
    case SceneType::Immersed:
      return std::make_unique<ImmersedBody>();
    case SceneType::Hydrostatic:
    case SceneType::DamBreak:
      break;
  }
  return std::make_unique<Tank>();
}

}  // namespace mpswedge
