// Analytic reference models for constant-velocity wedge entry (docs/references.md): each
// gives the force coefficient C = F / (rho V^3 t) for a deadrise angle in degrees.
#pragma once

namespace mpswedge::reference {

double vonKarman(double deadrise_deg);  // pi / tan^2 b
double wagner(double deadrise_deg);     // pi^3 / (4 tan^2 b)
double mlm(double deadrise_deg);        // modified Logvinovich model (Korobkin 2004)
double wagnerK(double deadrise_deg);    // k = pi / (2 tan b), wetted half-width c = k V t
double wagnerPeakCp(double deadrise_deg);  // Cp_max = k^2

// MLM pressure p / (rho V^2) at s = x / c (c = k V t); zero from s* on (where it would be < 0).
double mlmPressure(double deadrise_deg, double s);
double mlmSurfaceZero(double deadrise_deg);  // s*

// Exact similarity solution: spray-root height above the still water, z / (V t), at 30, 40
// and 45 deg (60 deg has no root peak); NaN elsewhere.
double exactSprayRoot(double deadrise_deg);

// Exact similarity solution (tabulated at 30, 40, 45 and 60 deg); NaN at other angles.
double exactSimilarity(double deadrise_deg);
double exactSimilarityUncertainty(double deadrise_deg);
// The paper's Table 1 (MPS column, with gravity), at 30, 45 and 60 deg; NaN elsewhere.
double paperMps(double deadrise_deg);

// Wagner's time for the wetted half-width to reach the knuckle at half-breadth B/2.
double separationTime(double half_breadth, double deadrise_deg, double velocity);
// Hydrostatic part of F / (rho V^3 t) at time t: g t / (V tan b).
double hydrostaticPart(double deadrise_deg, double gravity, double velocity, double t);

// A wedge at rest with its keel at height keel_y in a tank of inner length L holding the water
// area `area` (per unit length): the still level y solves L y - (y - keel_y)^2 / tan b = area
// (the water fills the tank below y less the wedge's triangle), valid while the level lies
// between the keel and the deck. Archimedes then gives the vertical force rho g (y - keel_y)^2 / tan b.
double stillLevelAroundWedge(double tank_length, double keel_y, double deadrise_deg, double area);
double wedgeBuoyancy(double rho, double gravity, double deadrise_deg, double submergence);

}  // namespace mpswedge::reference
