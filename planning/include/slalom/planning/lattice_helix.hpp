#pragma once

#include "slalom/planning/direction26.hpp"
#include "slalom/planning/vertical_policy.hpp"

#include <Eigen/Core>

#include <vector>

namespace slalom::planning {

// The lattice's spiral move: one full turn of a helix flown at exactly mu_max, from a cell centre back
// over the same centre `layers` layers higher or lower, with the heading it started with.
//
// Why: with a shallow mu_max (the F-16's 10 degrees makes 2.2 m layers) a leg steeper than mu_max must
// spiral, and in the plain lattice every placement and shape of the loops costs nearly the same: a big
// square loop costs only four diagonals more than climbing straight, so A* expands every cell of the
// lens between start and gate at every layer (millions of states). A helix at mu_max costs exactly as
// much per layer as the straight climb, Sz / sin(mu_max), so the climb bound becomes exact on a leg
// flown as "straight climb + helices" and A* walks that plateau in a line instead of flooding it.
//
// The turn radius follows from the lattice: a helix at mu_max climbs 2 pi R tan(mu_max) per turn, which
// must be a whole number n of layers with R >= Rh,min = 1.5 Sx: successive n >= 10 (R = n Sx / 2 pi, 1.06
// Rh,min at 10), alternating n >= 5 (the same radii); none under looping, whose vertical moves climb
// directly. Sizes n = min .. 2 min - 1 are moves, so that any climb of at least `min` layers is a sum of
// helices: a leg then needs no lattice loop to use up a remainder of layers, which would cost diagonals.
struct LatticeHelix {
  int min_layers = 0;         // the smallest helix; 0: the policy has no helix move
  double layer_length = 0.0;  // cost per layer: hypot(Sx, Sz) under successive, as a straight climb
  double layer_circumference = 0.0;  // plan-view length per layer, metres

  bool enabled() const { return min_layers > 0; }
  int max_layers() const { return 2 * min_layers - 1; }
  double radius(int layers) const;  // of the plan-view circle of a helix of `layers`, metres
  double length(int layers) const { return layers * layer_length; }  // the move's cost
};

LatticeHelix lattice_helix(VerticalPolicy policy, const Eigen::Vector3d& cell_size);

// Whether a helix climbing (sign +1) or descending (-1) may follow `parent` under `policy` (the same
// rule as a move with that vertical sign: successive never flips climb to descent directly; alternating
// climbs or descends only after a level move). The helix arrives with direction helix_arrival().
bool helix_allowed(Direction26 parent, int sign, VerticalPolicy policy);
inline Direction26 helix_arrival(Direction26 parent, int sign) { return {parent.dx(), parent.dy(), sign}; }

enum class HelixSide { left, right };

// 24 chords: each deviates from the circle by R (1 - cos(pi / 24)) = 0.0086 R (0.17 m at 20 m).
inline constexpr int kHelixSegments = 24;

// The helix of `layers` flown from `start` along the horizontal heading of `parent`, as `segments` chords
// after `start` (the last point is `start` moved `sign * layers * Sz` vertically).
std::vector<Eigen::Vector3d> helix_points(const LatticeHelix& helix, int layers, const Eigen::Vector3d& start,
                                          Direction26 parent, int sign, HelixSide side, double layer_height,
                                          int segments = kHelixSegments);

}  // namespace slalom::planning
