// The F-16 dynamics' inline sin_cos against the library's std::sin and std::cos.
#include "slalom/planning/f16/sin_cos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace slalom::planning::f16 {
namespace {

void expect_as_library(double x) {
  const SinCos v = sin_cos(x);
  // About an ulp of 1 (2.2e-16): the reduction and the polynomials, not a different function.
  EXPECT_NEAR(v.sin, std::sin(x), 4e-16) << "x = " << x;
  EXPECT_NEAR(v.cos, std::cos(x), 4e-16) << "x = " << x;
}

TEST(F16SinCos, MatchesTheLibraryOverTheAnglesTheModelMeets) {
  std::mt19937_64 rng(7);
  // Flow and Euler angles within a turn or two, and a heading integrated over many turns.
  for (const double range : {0.01, 1.0, 4.0, 100.0, 5000.0}) {
    std::uniform_real_distribution<double> angle(-range, range);
    for (int i = 0; i < 20000; ++i) expect_as_library(angle(rng));
  }
}

TEST(F16SinCos, AtAndBesideTheQuadrantBoundaries) {
  EXPECT_EQ(sin_cos(0.0).sin, 0.0);
  EXPECT_EQ(sin_cos(0.0).cos, 1.0);
  for (int k = -40; k <= 40; ++k)
    for (const double d : {-1e-9, -1e-3, 0.0, 1e-3, 1e-9, 0.785, -0.785})
      expect_as_library(k * std::numbers::pi / 2 + d);
  // Small angles keep their relative accuracy (sin x = x to within rounding).
  for (const double x : {1e-300, -1e-20, 1e-10, 3e-6}) EXPECT_DOUBLE_EQ(sin_cos(x).sin, std::sin(x));
}

}  // namespace
}  // namespace slalom::planning::f16
