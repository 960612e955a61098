#pragma once

namespace slalom::planning::f16 {

// The book's air data computer (ADC): a standard-atmosphere fit, valid to 50,000 ft (isothermal above
// 35,000 ft). British units, as the tables.
struct AirData {
  double mach = 0.0;
  double qbar_psf = 0.0;  // dynamic pressure, lbf/ft^2
  double density_slug_ft3 = 0.0;
};
AirData air_data(double vt_fps, double altitude_ft);

// What air_data() takes from the altitude, for evaluations that share one (the scaled F-16 flies in one
// air mass: a power and a square root per model evaluation otherwise).
struct AirMass {
  double density_slug_ft3 = 0.0;
  double speed_of_sound_fps = 0.0;
};
AirMass air_mass(double altitude_ft);
AirData air_data(double vt_fps, const AirMass& air);  // == air_data(vt_fps, altitude) for its altitude

}  // namespace slalom::planning::f16
