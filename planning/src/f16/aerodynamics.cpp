#include "slalom/planning/f16/aerodynamics.hpp"

#include "slalom/planning/f16/table_lookup.hpp"

#include <array>
#include <cmath>

namespace slalom::planning::f16 {
namespace {

using Row = std::array<double, 12>;  // alpha = -10, -5, ..., 45 deg
constexpr TableAxis kAlpha{-10.0, 5.0};
constexpr TableAxis kElevator{-24.0, 12.0};
constexpr TableAxis kAbsBeta{0.0, 5.0};
constexpr TableAxis kBeta{-30.0, 10.0};

// Rows: elevator -24, -12, 0, 12, 24 deg.
constexpr std::array<Row, 5> kCx{{
    {-.099, -.081, -.081, -.063, -.025, .044, .097, .113, .145, .167, .174, .166},
    {-.048, -.038, -.040, -.021, .016, .083, .127, .137, .162, .177, .179, .167},
    {-.022, -.020, -.021, -.004, .032, .094, .128, .130, .154, .161, .155, .138},
    {-.040, -.038, -.039, -.025, .006, .062, .087, .085, .100, .110, .104, .091},
    {-.083, -.073, -.076, -.072, -.046, .012, .024, .025, .043, .053, .047, .040},
}};

constexpr std::array<Row, 5> kCm{{
    {.205, .168, .186, .196, .213, .251, .245, .238, .252, .231, .198, .192},
    {.081, .077, .107, .110, .110, .141, .127, .119, .133, .108, .081, .093},
    {-.046, -.020, -.009, -.005, -.006, .010, .006, -.001, .014, .000, -.013, .032},
    {-.174, -.145, -.121, -.127, -.129, -.102, -.097, -.113, -.087, -.084, -.069, -.006},
    {-.259, -.202, -.184, -.193, -.199, -.150, -.160, -.167, -.104, -.076, -.041, -.005},
}};

constexpr Row kCz{.770, .241, -.100, -.416, -.731, -1.053, -1.366, -1.646, -1.917, -2.120, -2.248, -2.229};

// Rows: |beta| = 0, 5, ..., 30 deg.
// The 3rd edition's values (also Russell's 2003 model); the 2nd edition printed different numbers at
// alpha 15..25 deg (docs/f16-model.md).
constexpr std::array<Row, 7> kCl{{
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
    {-.001, -.004, -.008, -.012, -.016, -.019, -.020, -.020, -.015, -.008, -.013, -.015},
    {-.003, -.009, -.017, -.024, -.030, -.034, -.040, -.037, -.016, -.002, -.010, -.019},
    {-.001, -.010, -.020, -.030, -.039, -.044, -.050, -.049, -.023, -.006, -.014, -.027},
    {.000, -.010, -.022, -.034, -.047, -.046, -.059, -.061, -.033, -.036, -.035, -.035},
    {.007, -.010, -.023, -.034, -.049, -.046, -.068, -.071, -.060, -.058, -.062, -.059},
    {.009, -.011, -.023, -.037, -.050, -.047, -.074, -.079, -.091, -.076, -.077, -.076},
}};

constexpr std::array<Row, 7> kCn{{
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
    {.018, .019, .018, .019, .019, .018, .013, .007, .004, -.014, -.017, -.033},
    {.038, .042, .042, .042, .043, .039, .030, .017, .004, -.035, -.047, -.057},
    {.056, .057, .059, .058, .058, .053, .032, .012, .002, -.046, -.071, -.073},
    {.064, .077, .076, .074, .073, .057, .029, .007, .012, -.034, -.065, -.041},
    {.074, .086, .093, .089, .080, .062, .049, .022, .028, -.012, -.002, -.013},
    {.079, .090, .106, .106, .096, .080, .068, .030, .064, .015, .011, -.001},
}};

// Rows: beta = -30, -20, ..., 30 deg.
constexpr std::array<Row, 7> kDlda{{
    {-.041, -.052, -.053, -.056, -.050, -.056, -.082, -.059, -.042, -.038, -.027, -.017},
    {-.041, -.053, -.053, -.053, -.050, -.051, -.066, -.043, -.038, -.027, -.023, -.016},
    {-.042, -.053, -.052, -.051, -.049, -.049, -.043, -.035, -.026, -.016, -.018, -.014},
    {-.040, -.052, -.051, -.052, -.048, -.048, -.042, -.037, -.031, -.026, -.017, -.012},
    {-.043, -.049, -.048, -.049, -.043, -.042, -.042, -.036, -.025, -.021, -.016, -.011},
    {-.044, -.048, -.048, -.047, -.042, -.041, -.020, -.028, -.013, -.014, -.011, -.010},
    {-.043, -.049, -.047, -.045, -.042, -.037, -.003, -.013, -.010, -.003, -.007, -.008},
}};

constexpr std::array<Row, 7> kDldr{{
    {.005, .017, .014, .010, -.005, .009, .019, .005, .000, -.005, -.011, .008},
    {.007, .016, .014, .014, .013, .009, .012, .005, .000, .004, .009, .007},
    {.013, .013, .011, .012, .011, .009, .008, .005, -.002, .005, .003, .005},
    {.018, .015, .015, .014, .014, .014, .014, .015, .013, .011, .006, .001},
    {.015, .014, .013, .013, .012, .011, .011, .010, .008, .008, .007, .003},
    {.021, .011, .010, .011, .010, .009, .008, .010, .006, .005, .000, .001},
    {.023, .010, .011, .011, .011, .010, .008, .010, .006, .014, .020, .000},
}};

// Beta -20, alpha 35 deg: 0.015 as in the 3rd edition (the 2nd edition and Russell print 0.016).
constexpr std::array<Row, 7> kDnda{{
    {.001, -.027, -.017, -.013, -.012, -.016, .001, .017, .011, .017, .008, .016},
    {.002, -.014, -.016, -.016, -.014, -.019, -.021, .002, .012, .015, .015, .011},
    {-.006, -.008, -.006, -.006, -.005, -.008, -.005, .007, .004, .007, .006, .006},
    {-.011, -.011, -.010, -.009, -.008, -.006, .000, .004, .007, .010, .004, .010},
    {-.015, -.015, -.014, -.012, -.011, -.008, -.002, .002, .006, .012, .011, .011},
    {-.024, -.010, -.004, -.002, -.001, .003, .014, .006, -.001, .004, .004, .006},
    {-.022, .002, -.003, -.005, -.003, -.001, -.009, -.009, -.001, .003, -.002, .001},
}};

constexpr std::array<Row, 7> kDndr{{
    {-.018, -.052, -.052, -.052, -.054, -.049, -.059, -.051, -.030, -.037, -.026, -.013},
    {-.028, -.051, -.043, -.046, -.045, -.049, -.057, -.052, -.030, -.033, -.030, -.008},
    {-.037, -.041, -.038, -.040, -.040, -.038, -.037, -.030, -.027, -.024, -.019, -.013},
    {-.048, -.045, -.045, -.045, -.044, -.045, -.047, -.048, -.049, -.045, -.033, -.016},
    {-.043, -.044, -.041, -.041, -.040, -.038, -.034, -.035, -.035, -.029, -.022, -.009},
    {-.052, -.034, -.036, -.036, -.035, -.028, -.024, -.023, -.020, -.016, -.010, -.014},
    {-.062, -.034, -.027, -.028, -.027, -.027, -.023, -.023, -.019, -.009, -.025, -.010},
}};

// Rows: CXq, CYr, CYp, CZq, Clr, Clp, Cmq, Cnr, Cnp. Two printing errors of the book's listing are
// corrected as in its later printings (docs/f16-model.md): CYp at 45 deg and Cmq at -5 deg.
constexpr std::array<Row, 9> kDamping{{
    {-.267, -.110, .308, 1.34, 2.08, 2.91, 2.76, 2.05, 1.50, 1.49, 1.83, 1.21},
    {.882, .852, .876, .958, .962, .974, .819, .483, .590, 1.21, -.493, -1.04},
    {-.108, -.108, -.188, .110, .258, .226, .344, .362, .611, .529, .298, -.227},
    {-8.80, -25.8, -28.9, -31.4, -31.2, -30.7, -27.7, -28.2, -29.0, -29.8, -38.3, -35.3},
    {-.126, -.026, .063, .113, .208, .230, .319, .437, .680, .100, .447, -.330},
    {-.360, -.359, -.443, -.420, -.383, -.375, -.329, -.294, -.230, -.210, -.120, -.100},
    {-7.21, -5.40, -5.23, -5.26, -6.11, -6.64, -5.69, -6.00, -6.20, -6.40, -6.60, -6.00},
    {-.380, -.363, -.378, -.386, -.370, -.453, -.550, -.582, -.595, -.637, -1.02, -.840},
    {.061, .052, .052, -.012, -.013, -.024, .050, .150, .130, .158, .240, .150},
}};

// Geometry of the book's F-16: wing span and mean aerodynamic chord (ft), reference c.g. (MAC fraction).
constexpr double kSpanFt = 30.0;
constexpr double kChordFt = 11.32;
constexpr double kReferenceXcg = 0.35;

using AlphaPoint = AxisPoint;  // on kAlpha (12 breakpoints)

AlphaPoint at_alpha(double alpha_deg) { return locate<12>(kAlpha, alpha_deg); }
AxisPoint at_elevator(double elevator_deg) { return locate<5>(kElevator, elevator_deg); }
AxisPoint at_abs_beta(double beta_deg) { return locate<7>(kAbsBeta, std::abs(beta_deg)); }
AxisPoint at_beta(double beta_deg) { return locate<7>(kBeta, beta_deg); }

double odd_in_beta(const std::array<Row, 7>& table, AlphaPoint alpha, AxisPoint abs_beta, double beta_deg) {
  const double magnitude_side = lookup(table, alpha, abs_beta);
  return beta_deg < 0.0 ? -magnitude_side : magnitude_side;
}

double cz_at(AlphaPoint alpha, double beta_deg, double elevator_deg) {
  const double beta_rad = beta_deg / 57.3;  // the book's constant
  return lookup(kCz, alpha) * (1.0 - beta_rad * beta_rad) - 0.19 * (elevator_deg / 25.0);
}

DampingDerivatives damping_at(AlphaPoint alpha) {
  std::array<double, 9> d{};
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = lookup(kDamping[i], alpha);
  return {d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], d[8]};
}

// The pitch-rate term of the normal force: the chord over twice the airspeed times q.
double pitch_rate_term(double vt_fps, double q) { return kChordFt * q * (0.5 / vt_fps); }

}  // namespace

double cx_table(double alpha_deg, double elevator_deg) {
  return lookup(kCx, at_alpha(alpha_deg), at_elevator(elevator_deg));
}

double cy_table(double beta_deg, double aileron_deg, double rudder_deg) {
  return -0.02 * beta_deg + 0.021 * (aileron_deg / 20.0) + 0.086 * (rudder_deg / 30.0);
}

double cz_table(double alpha_deg, double beta_deg, double elevator_deg) {
  return cz_at(at_alpha(alpha_deg), beta_deg, elevator_deg);
}

double cm_table(double alpha_deg, double elevator_deg) {
  return lookup(kCm, at_alpha(alpha_deg), at_elevator(elevator_deg));
}

double cl_table(double alpha_deg, double beta_deg) {
  return odd_in_beta(kCl, at_alpha(alpha_deg), at_abs_beta(beta_deg), beta_deg);
}
double cn_table(double alpha_deg, double beta_deg) {
  return odd_in_beta(kCn, at_alpha(alpha_deg), at_abs_beta(beta_deg), beta_deg);
}

double dlda_table(double alpha_deg, double beta_deg) { return lookup(kDlda, at_alpha(alpha_deg), at_beta(beta_deg)); }
double dldr_table(double alpha_deg, double beta_deg) { return lookup(kDldr, at_alpha(alpha_deg), at_beta(beta_deg)); }
double dnda_table(double alpha_deg, double beta_deg) { return lookup(kDnda, at_alpha(alpha_deg), at_beta(beta_deg)); }
double dndr_table(double alpha_deg, double beta_deg) { return lookup(kDndr, at_alpha(alpha_deg), at_beta(beta_deg)); }

DampingDerivatives damping_table(double alpha_deg) { return damping_at(at_alpha(alpha_deg)); }

AeroCoefficients aero_coefficients(const AeroInput& in) {
  // Each axis is located once for all the tables over it.
  const AlphaPoint alpha = at_alpha(in.alpha_deg);
  const AxisPoint elevator = at_elevator(in.elevator_deg), abs_beta = at_abs_beta(in.beta_deg),
                  beta = at_beta(in.beta_deg);
  const double aileron = in.aileron_deg / 20.0;
  const double rudder = in.rudder_deg / 30.0;
  AeroCoefficients c;
  c.cx = lookup(kCx, alpha, elevator);
  c.cy = cy_table(in.beta_deg, in.aileron_deg, in.rudder_deg);
  c.cz = cz_at(alpha, in.beta_deg, in.elevator_deg);
  c.cl = odd_in_beta(kCl, alpha, abs_beta, in.beta_deg) + lookup(kDlda, alpha, beta) * aileron +
         lookup(kDldr, alpha, beta) * rudder;
  c.cm = lookup(kCm, alpha, elevator);
  c.cn = odd_in_beta(kCn, alpha, abs_beta, in.beta_deg) + lookup(kDnda, alpha, beta) * aileron +
         lookup(kDndr, alpha, beta) * rudder;

  const DampingDerivatives d = damping_at(alpha);
  const double cq = pitch_rate_term(in.vt_fps, in.q);
  const double b2v = kSpanFt * (0.5 / in.vt_fps);
  c.cx += cq * d.cxq;
  c.cy += b2v * (d.cyr * in.r + d.cyp * in.p);
  c.cz += cq * d.czq;
  c.cl += b2v * (d.clr * in.r + d.clp * in.p);
  c.cm += cq * d.cmq + c.cz * (kReferenceXcg - in.xcg);
  c.cn += b2v * (d.cnr * in.r + d.cnp * in.p) - c.cy * (kReferenceXcg - in.xcg) * kChordFt / kSpanFt;
  return c;
}

double normal_force_coefficient(double vt_fps, double alpha_deg, double beta_deg, double q, double elevator_deg) {
  const AlphaPoint alpha = at_alpha(alpha_deg);
  return cz_at(alpha, beta_deg, elevator_deg) + pitch_rate_term(vt_fps, q) * lookup(kDamping[3], alpha);
}

}  // namespace slalom::planning::f16
