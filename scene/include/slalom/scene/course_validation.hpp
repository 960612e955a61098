#pragma once

#include "slalom/scene/course.hpp"
#include "slalom/scene/item_ref.hpp"

#include "slalom/planning/vertical_policy.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace slalom::scene {

// One thing wrong with a course, as the problems panel and the CLI show it.
struct Problem {
  enum class Severity { error, warning };
  Severity severity = Severity::error;
  std::string field;            // path in the file, e.g. "gates[1].position"; empty for the file as a whole
  std::string message;          // for a person: "(700, 10, 50) is outside the world (max x 660)"
  std::optional<ItemRef> item;  // the start, gate or obstacle it concerns, when it concerns one
  friend bool operator==(const Problem&, const Problem&) = default;
};

// Everything semantically wrong with an in-memory course: every number outside its limit (the field
// table, course_fields.hpp), turn radii and sensor range against the world, gates and the start outside
// the world or inside a known box or sphere (meshes and the octomap are not looked at), no gate,
// duplicate gate ids, too many gates or obstacles, names with control characters, and check_map_cost()
// at the default scale. Pure and cheap, so the editor can call it on every change; `slalom validate`,
// `plan` and `export` all go through it.
std::vector<Problem> validate(const Course& course);

// The scale a course is planned at: the map's voxel size and the lattice's vertical policy (the CLI's
// --resolution and --vertical-policy).
struct PlanScale {
  double resolution = 1.0;
  planning::VerticalPolicy policy = planning::VerticalPolicy::successive;
};

// What planning the course would take, estimated from the course alone (meshes and the map unread).
struct MapCost {
  double map_bytes = 0.0;               // estimate_map_footprint of the known boxes and spheres
  std::vector<double> obstacle_voxels;  // per obstacle: unknown boxes and spheres clipped to the world, else 0
  Eigen::Vector3d lattice_cell = Eigen::Vector3d::Zero();    // metres
  Eigen::Vector3d lattice_counts = Eigen::Vector3d::Zero();  // the global lattice's cells per axis
};
// The one place that knows the map's and the lattice's capacity: update it with the map's data structure.
MapCost estimate_map_cost(const Course& course, const PlanScale& scale = {});
// Errors where the estimate exceeds what the map or the lattice can hold, each naming the field to change.
std::vector<Problem> check_map_cost(const Course& course, const PlanScale& scale = {});

bool has_errors(const std::vector<Problem>& problems);

// "SOURCE: FIELD: MESSAGE", with "warning: " before MESSAGE for warnings; FIELD is left out when empty.
std::string format_problem(const Problem& problem, std::string_view source);

// "(700, 10, 50)": shortest exact decimal form of each coordinate.
std::string format_point(const Eigen::Vector3d& p);
std::string format_number(double value);

}  // namespace slalom::scene
