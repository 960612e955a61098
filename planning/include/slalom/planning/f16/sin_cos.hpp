#pragma once

#include <cmath>

namespace slalom::planning::f16 {

struct SinCos {
  double sin, cos;
};

// sin and cos of one angle, inline: the F-16's state derivative takes five of them per evaluation, and
// the library's sincos call was 36 % of a shot's CPU. The angle is reduced by pi/2 in two parts (Cody and
// Waite; exact for |x| < 2^20 pi/2), then fdlibm's minimax polynomials on [-pi/4, pi/4] give both within
// about an ulp of std::sin and std::cos (tests/planning/f16_sin_cos_test.cpp).
inline SinCos sin_cos(double x) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPiOver2Hi = 1.57079632673412561417e+00;  // the first 33 bits of pi/2
  constexpr double kPiOver2Lo = 6.07710050650619224932e-11;  // pi/2 - kPiOver2Hi
  constexpr double kS1 = -1.66666666666666324348e-01, kS2 = 8.33333333332248946124e-03,
                   kS3 = -1.98412698298579493134e-04, kS4 = 2.75573137070700676789e-06,
                   kS5 = -2.50507602534068634195e-08, kS6 = 1.58969099521155010221e-10;
  constexpr double kC1 = 4.16666666666666019037e-02, kC2 = -1.38888888888741095749e-03,
                   kC3 = 2.48015872894767294178e-05, kC4 = -2.75573143513906633035e-07,
                   kC5 = 2.08757232129817482790e-09, kC6 = -1.13596475577881948265e-11;
  const double n = std::nearbyint(x * kTwoOverPi);
  const double r = (x - n * kPiOver2Hi) - n * kPiOver2Lo;
  const double z = r * r;
  const double s = r + r * z * (kS1 + z * (kS2 + z * (kS3 + z * (kS4 + z * (kS5 + z * kS6)))));
  const double c = 1.0 - (0.5 * z - z * z * (kC1 + z * (kC2 + z * (kC3 + z * (kC4 + z * (kC5 + z * kC6))))));
  switch (static_cast<long long>(n) & 3) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

}  // namespace slalom::planning::f16
