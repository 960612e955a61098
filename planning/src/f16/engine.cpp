#include "slalom/planning/f16/engine.hpp"

#include "slalom/planning/f16/table_lookup.hpp"

#include <array>

namespace slalom::planning::f16 {
namespace {

using Row = std::array<double, 6>;  // altitude = 0, 10,000, ..., 50,000 ft
constexpr TableAxis kAltitudeAxis{0.0, 10000.0};
constexpr TableAxis kMachAxis{0.0, 0.2};

// Rows: Mach 0, 0.2, ..., 1.0. Thrust in lbf.
constexpr std::array<Row, 6> kIdle{{
    {1060, 670, 880, 1140, 1500, 1860},
    {635, 425, 690, 1010, 1330, 1700},
    {60, 25, 345, 755, 1130, 1525},
    {-1020, -710, -300, 350, 910, 1360},
    {-2700, -1900, -1300, -247, 600, 1100},
    {-3600, -1400, -595, -342, -200, 700},
}};
constexpr std::array<Row, 6> kMilitary{{
    {12680, 9150, 6200, 3950, 2450, 1400},
    {12680, 9150, 6313, 4040, 2470, 1400},
    {12610, 9312, 6610, 4290, 2600, 1560},
    {12640, 9839, 7090, 4660, 2840, 1660},
    {12390, 10176, 7750, 5320, 3250, 1930},
    {11680, 9848, 8050, 6100, 3800, 2310},
}};
constexpr std::array<Row, 6> kMaximum{{
    {20000, 15000, 10800, 7000, 4000, 2500},
    {21420, 15700, 11225, 7323, 4435, 2600},
    {22700, 16860, 12250, 8154, 5000, 2835},
    {24240, 18910, 13760, 9285, 5700, 3215},
    {26070, 21075, 15975, 11115, 6860, 3950},
    {28886, 23319, 18300, 13484, 8642, 5057},
}};

}  // namespace

double throttle_gearing(double throttle) {
  return throttle <= 0.77 ? 64.94 * throttle : 217.38 * throttle - 117.38;
}

double power_time_constant_inverse(double power_step) {
  if (power_step <= 25.0) return 1.0;
  if (power_step >= 50.0) return 0.1;
  return 1.9 - 0.036 * power_step;
}

double power_rate(double power, double commanded_power) {
  // Crossing the afterburner threshold (50 %) goes through 60 % (lighting) or 40 % (cutting out).
  double target = commanded_power;
  double rate = 5.0;
  if (commanded_power >= 50.0) {
    if (power < 50.0) {
      target = 60.0;
      rate = power_time_constant_inverse(target - power);
    }
  } else if (power >= 50.0) {
    target = 40.0;
  } else {
    rate = power_time_constant_inverse(target - power);
  }
  return rate * (target - power);
}

double thrust_lbf(double power, double altitude_ft, double mach) {
  const AxisPoint altitude = locate<6>(kAltitudeAxis, altitude_ft), speed = locate<6>(kMachAxis, mach);
  const double military = lookup(kMilitary, altitude, speed);
  if (power < 50.0) {
    const double idle = lookup(kIdle, altitude, speed);
    return idle + (military - idle) * power / 50.0;
  }
  const double maximum = lookup(kMaximum, altitude, speed);
  return military + (maximum - military) * (power - 50.0) / 50.0;
}

}  // namespace slalom::planning::f16
