#include "slalom/planning/f16/atmosphere.hpp"

#include <cmath>

namespace slalom::planning::f16 {

AirMass air_mass(double altitude_ft) {
  constexpr double kSeaLevelDensity = 2.377e-3;  // slug/ft^3
  const double temperature_factor = 1.0 - 0.703e-5 * altitude_ft;
  const double temperature_r = altitude_ft >= 35000.0 ? 390.0 : 519.0 * temperature_factor;
  return {kSeaLevelDensity * std::pow(temperature_factor, 4.14), std::sqrt(1.4 * 1716.3 * temperature_r)};
}

AirData air_data(double vt_fps, const AirMass& air) {
  return {vt_fps / air.speed_of_sound_fps, 0.5 * air.density_slug_ft3 * vt_fps * vt_fps, air.density_slug_ft3};
}

AirData air_data(double vt_fps, double altitude_ft) { return air_data(vt_fps, air_mass(altitude_ft)); }

}  // namespace slalom::planning::f16
