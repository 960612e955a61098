#pragma once

#include <array>
#include <cstddef>

namespace slalom::planning::f16 {

// A uniformly spaced breakpoint axis: first breakpoint and spacing.
struct TableAxis {
  double first = 0.0;
  double step = 1.0;
};

// The interval of breakpoint s (in steps from the first), clamped to [0, last]: floor(s) clamped, written
// with comparisons (floor, fmin and fmax are library calls here, and these run some 30 times per model
// evaluation). A NaN s (a state far outside the envelope, e.g. the F-16 asked to fly at 0.3 m/s) fails
// every comparison and gets interval 0, where a cast would be undefined; the NaN still reaches the result.
inline std::size_t table_interval(double s, std::size_t last) {
  if (!(s >= 1.0)) return 0;
  if (s >= static_cast<double>(last)) return last;
  return static_cast<std::size_t>(s);  // truncation is floor for s >= 1
}

// Where a value lies on an axis of N breakpoints: its interval and the fraction past the interval's
// lower breakpoint (beyond the ends, below 0 or above 1). Found once per variable and shared by every
// table over that axis.
struct AxisPoint {
  std::size_t interval = 0;
  double fraction = 0.0;
};

template <std::size_t N>
AxisPoint locate(TableAxis axis, double x) {
  static_assert(N >= 2);
  const double s = (x - axis.first) / axis.step;
  const std::size_t i = table_interval(s, N - 2);
  return {i, s - static_cast<double>(i)};
}

// The interpolation of Stevens & Lewis's table subroutines: linear between breakpoints and linear
// extrapolation from the end intervals beyond them (their K/L index clamping does exactly this).
template <std::size_t N>
double lookup(const std::array<double, N>& values, AxisPoint at) {
  return values[at.interval] + at.fraction * (values[at.interval + 1] - values[at.interval]);
}

template <std::size_t N>
double lookup(const std::array<double, N>& values, TableAxis axis, double x) {
  return lookup(values, locate<N>(axis, x));
}

// Rows along the second variable, columns along the first; bilinear with the same extrapolation.
template <std::size_t Rows, std::size_t Cols>
double lookup(const std::array<std::array<double, Cols>, Rows>& rows, AxisPoint column, AxisPoint row) {
  const double lower = lookup(rows[row.interval], column);
  const double upper = lookup(rows[row.interval + 1], column);
  return lower + row.fraction * (upper - lower);
}

template <std::size_t Rows, std::size_t Cols>
double lookup(const std::array<std::array<double, Cols>, Rows>& rows, TableAxis column_axis, double x,
              TableAxis row_axis, double y) {
  return lookup(rows, locate<Cols>(column_axis, x), locate<Rows>(row_axis, y));
}

}  // namespace slalom::planning::f16
