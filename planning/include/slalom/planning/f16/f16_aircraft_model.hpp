#pragma once

#include "slalom/planning/aircraft_model.hpp"
#include "slalom/planning/f16/f16_flight.hpp"

#include <memory>

namespace slalom::planning::f16 {

// What the scaled F-16 does at the edge of its autopilot's envelope, measured by flying it
// (model units: metres, m/s).
struct F16Envelope {
  double speed = 0.0;                  // the speed the manoeuvres were flown at
  double turn_radius = 0.0;            // level turn at the bank limit, horizontal radius
  double pull_up_radius = 0.0;         // from level to the climb limit at the load-factor limit
  double push_over_radius = 0.0;       // from level to the dive limit at the negative load-factor limit
  double bank = 0.0;                   // steady bank held in the measured turn
  double steepest_descent = 0.0;       // steepest steady descent at `speed`, flight-path angle magnitude
};
F16Envelope measure_f16_envelope(const F16ModelConfig& config = {}, double speed = 2.0);

// The planner's limits from the measurement: Rh,min = the turn radius, Rv,min = the larger of the
// pull-up and push-over radii (the planner assumes either), mu_max = the steepest steady descent (about
// 10 deg at 2 m/s; it climbs steeper, but mu_max bounds the flight-path angle both ways).
AircraftLimits f16_limits(const F16ModelConfig& config = {}, double speed = 2.0);

// The paper's aircraft behind the planner's model interface: the full-scale low-fidelity F-16 with its
// autopilot, scaled by config.length_scale. limits() are measured once, at construction.
//
// Roll convention: the planner's world has real gravity (coordinated_turn.hpp: tan(roll) = V^2 kappa / g),
// while the scaled F-16 keeps full-scale time and so flies as under g * length_scale. The same path at the
// same speed therefore needs tan(phi_F16) = tan(roll) / length_scale. Roll in states, commands and
// max_roll() is the planner's (about 1.2 deg at the F-16's 65 deg bank limit); flight() shows the F-16's.
class F16AircraftModel final : public AircraftModel {
 public:
  explicit F16AircraftModel(const F16ModelConfig& config = {}, double speed = 2.0);
  F16AircraftModel(const F16ModelConfig& config, const AircraftLimits& limits);

  void reset(const AircraftState& state) override;
  AircraftState state() const override;
  void advance(const GuidanceCommand& command, double dt) override;
  AircraftLimits limits() const override { return limits_; }
  double max_roll() const override { return planner_roll(flight_.config().autopilot.max_bank); }
  std::unique_ptr<AircraftModel> clone() const override { return std::make_unique<F16AircraftModel>(*this); }

  double planner_roll(double f16_bank) const;
  double f16_bank(double planner_roll) const;

  const F16Flight& flight() const { return flight_; }

 private:
  F16Flight flight_;
  AircraftLimits limits_;
};

}  // namespace slalom::planning::f16
