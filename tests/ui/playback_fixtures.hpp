#pragma once

// The course the playback tests fly: straight east to one gate over an empty world, so the first plan
// flies through the middle of it and anything injected on that line must be flown around.

#include "slalom/scene/course.hpp"

namespace slalom::ui::testing {

inline scene::Course straight_course() {
  scene::Course c;
  c.name = "straight";
  c.world = {{0, 0, 0}, {600, 240, 120}};
  c.start = {{40, 120, 60}, 0, 0};
  c.gates = {{"G1", {540, 120, 60}, 0, 0, 10}};
  return c;
}

}  // namespace slalom::ui::testing
