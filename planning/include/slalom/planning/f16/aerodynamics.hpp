#pragma once

namespace slalom::planning::f16 {

// The low-fidelity F-16 aerodynamic tables of Stevens & Lewis, Aircraft Control and Simulation,
// Appendix A (data from NASA TP 1538). Angles in degrees as in the book: alpha (-10..45),
// beta (-30..30), elevator (-25..25), aileron (-21.5..21.5), rudder (-30..30); sources and the
// transcription cross-check are in docs/f16-model.md.
double cx_table(double alpha_deg, double elevator_deg);
double cy_table(double beta_deg, double aileron_deg, double rudder_deg);
double cz_table(double alpha_deg, double beta_deg, double elevator_deg);
double cm_table(double alpha_deg, double elevator_deg);
double cl_table(double alpha_deg, double beta_deg);  // rolling moment (odd in beta)
double cn_table(double alpha_deg, double beta_deg);  // yawing moment (odd in beta)
double dlda_table(double alpha_deg, double beta_deg);  // rolling moment per full (20 deg) aileron
double dldr_table(double alpha_deg, double beta_deg);  // rolling moment per full (30 deg) rudder
double dnda_table(double alpha_deg, double beta_deg);  // yawing moment per full aileron
double dndr_table(double alpha_deg, double beta_deg);  // yawing moment per full rudder

// The rate-damping derivatives of the book's DAMP subroutine, per unit non-dimensional rate.
struct DampingDerivatives {
  double cxq = 0.0, cyr = 0.0, cyp = 0.0, czq = 0.0, clr = 0.0, clp = 0.0, cmq = 0.0, cnr = 0.0, cnp = 0.0;
};
DampingDerivatives damping_table(double alpha_deg);

// Body-axis force and moment coefficients with control, damping and c.g. terms (the book's
// component build-up). Rates in rad/s, airspeed in ft/s, xcg as a fraction of the MAC.
struct AeroCoefficients {
  double cx = 0.0, cy = 0.0, cz = 0.0;  // forces
  double cl = 0.0, cm = 0.0, cn = 0.0;  // roll, pitch, yaw moments
};
struct AeroInput {
  double vt_fps = 0.0;
  double alpha_deg = 0.0;
  double beta_deg = 0.0;
  double p = 0.0, q = 0.0, r = 0.0;
  double elevator_deg = 0.0, aileron_deg = 0.0, rudder_deg = 0.0;
  double xcg = 0.35;
};
AeroCoefficients aero_coefficients(const AeroInput& in);

// Just aero_coefficients(in).cz for these inputs (the normal force, with its pitch-damping term): what
// the normal load factor needs.
double normal_force_coefficient(double vt_fps, double alpha_deg, double beta_deg, double q, double elevator_deg);

}  // namespace slalom::planning::f16
