#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace slalom::planning::f16 {

// A uniformly spaced breakpoint axis: first breakpoint and spacing.
struct TableAxis {
  double first = 0.0;
  double step = 1.0;
};

// The interval of breakpoint s (in steps from the first), clamped to [0, last]. fmax/fmin map a NaN s
// (a state far outside the envelope, e.g. the F-16 asked to fly at 0.3 m/s) to interval 0, where
// std::clamp would pass the NaN to the integer conversion (undefined); the NaN still reaches the result.
inline std::size_t table_interval(double s, std::size_t last) {
  return static_cast<std::size_t>(std::fmin(std::fmax(std::floor(s), 0.0), static_cast<double>(last)));
}

// The interpolation of Stevens & Lewis's table subroutines: linear between breakpoints and linear
// extrapolation from the end intervals beyond them (their K/L index clamping does exactly this).
template <std::size_t N>
double lookup(const std::array<double, N>& values, TableAxis axis, double x) {
  static_assert(N >= 2);
  const double s = (x - axis.first) / axis.step;
  const std::size_t i = table_interval(s, N - 2);
  const double t = s - static_cast<double>(i);
  return values[i] + t * (values[i + 1] - values[i]);
}

// Rows along the second variable, columns along the first; bilinear with the same extrapolation.
template <std::size_t Rows, std::size_t Cols>
double lookup(const std::array<std::array<double, Cols>, Rows>& rows, TableAxis column_axis, double x,
              TableAxis row_axis, double y) {
  static_assert(Rows >= 2);
  const double s = (y - row_axis.first) / row_axis.step;
  const std::size_t j = table_interval(s, Rows - 2);
  const double t = s - static_cast<double>(j);
  const double lower = lookup(rows[j], column_axis, x);
  const double upper = lookup(rows[j + 1], column_axis, x);
  return lower + t * (upper - lower);
}

}  // namespace slalom::planning::f16
