#pragma once

// Broken courses, each a small edit of a valid one, with the field the loader must name. Shared by the
// loader tests (tests/scene) and the `slalom validate` tests (tests/app).

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace slalom::test {

inline nlohmann::ordered_json valid_course_json() {
  return nlohmann::ordered_json::parse(R"({
    "format": "slalom-course",
    "version": 1,
    "name": "base",
    "world": { "min": [0, 0, 0], "max": [660, 660, 300] },
    "start": { "position": [40, 40, 60], "yaw_deg": 0, "pitch_deg": 0 },
    "gates": [
      { "id": "G1", "position": [300, 100, 60], "yaw_deg": 0, "pitch_deg": 0, "radius": 8 },
      { "id": "G2", "position": [300, 400, 90], "yaw_deg": 180, "pitch_deg": 0, "radius": 8 }
    ],
    "obstacles": [
      { "type": "box", "min": [150, 0, 0], "max": [200, 200, 120], "known": true },
      { "type": "sphere", "center": [420, 150, 70], "radius": 15, "known": false },
      { "type": "mesh", "file": "meshes/tower.obj" }
    ]
  })");
}

struct CourseErrorCase {
  std::string name;
  std::function<void(nlohmann::ordered_json&)> edit;
  std::string field;    // the field the message must name
  std::string message;  // a fragment the message must contain
};

inline std::vector<CourseErrorCase> course_error_cases() {
  using J = nlohmann::ordered_json;
  return {
      {"missing format", [](J& j) { j.erase("format"); }, "format", "missing"},
      {"unknown format", [](J& j) { j["format"] = "slalom-track"; }, "format", "slalom-track"},
      {"missing version", [](J& j) { j.erase("version"); }, "version", "missing"},
      {"unknown version", [](J& j) { j["version"] = 2; }, "version", "not supported"},
      {"version a string", [](J& j) { j["version"] = "1"; }, "version", "expected a number, got a string"},
      {"missing world", [](J& j) { j.erase("world"); }, "world", "missing"},
      {"world not an object", [](J& j) { j["world"] = 5; }, "world", "expected an object"},
      {"world max too short", [](J& j) { j["world"]["max"] = {660, 660}; }, "world.max", "array of 3 numbers"},
      {"world min mistyped", [](J& j) { j["world"]["min"][1] = "zero"; }, "world.min[1]", "expected a number"},
      {"world min above max", [](J& j) { j["world"]["min"][0] = 700; }, "world.max", "greater than min x"},
      {"missing start", [](J& j) { j.erase("start"); }, "start", "missing"},
      {"missing start position", [](J& j) { j["start"].erase("position"); }, "start.position", "missing"},
      {"start outside world", [](J& j) { j["start"]["position"] = {40, 40, 400}; }, "start.position", "outside the world (max z 300)"},
      {"start inside known box", [](J& j) { j["start"]["position"] = {160, 50, 60}; }, "start.position", "inside known obstacle obstacles[0]"},
      {"start too steep", [](J& j) { j["start"]["pitch_deg"] = 60; }, "start.pitch_deg", "steeper"},
      {"missing gates", [](J& j) { j.erase("gates"); }, "gates", "missing"},
      {"no gate", [](J& j) { j["gates"] = J::array(); }, "gates", "at least one gate"},
      {"gates not an array", [](J& j) { j["gates"] = J::object(); }, "gates", "expected an array"},
      {"gate not an object", [](J& j) { j["gates"][1] = 3; }, "gates[1]", "expected an object"},
      {"gate without position", [](J& j) { j["gates"][0].erase("position"); }, "gates[0].position", "missing"},
      {"gate radius mistyped", [](J& j) { j["gates"][1]["radius"] = "big"; }, "gates[1].radius", "expected a number, got a string"},
      {"gate radius zero", [](J& j) { j["gates"][1]["radius"] = 0; }, "gates[1].radius", "at least 0.1"},
      {"gate outside world", [](J& j) { j["gates"][1]["position"] = {700, 10, 50}; }, "gates[1].position", "(700, 10, 50) is outside the world (max x 660)"},
      {"gate inside known box", [](J& j) { j["gates"][0]["position"] = {170, 100, 60}; }, "gates[0].position", "inside known obstacle obstacles[0]"},
      {"duplicate gate id", [](J& j) { j["gates"][1]["id"] = "G1"; }, "gates[1].id", "already the id of gates[0]"},
      {"gate id mistyped", [](J& j) { j["gates"][0]["id"] = 1; }, "gates[0].id", "expected a string"},
      {"negative speed", [](J& j) { j["aircraft"] = {{"speed", -2.0}}; }, "aircraft.speed", "greater than 0"},
      {"zero turn radius", [](J& j) { j["aircraft"] = {{"min_turn_radius", 0}}; }, "aircraft.min_turn_radius", "greater than 0"},
      {"negative vertical radius", [](J& j) { j["aircraft"] = {{"min_vertical_turn_radius", -1}}; }, "aircraft.min_vertical_turn_radius", "greater than 0"},
      {"climb 90", [](J& j) { j["aircraft"] = {{"max_climb_deg", 90}}; }, "aircraft.max_climb_deg", "between 1 and 89"},
      {"climb 0", [](J& j) { j["aircraft"] = {{"max_climb_deg", 0}}; }, "aircraft.max_climb_deg", "between 1 and 89"},
      {"negative sensor range", [](J& j) { j["aircraft"] = {{"sensor_range", -5}}; }, "aircraft.sensor_range", "negative"},
      {"unknown model", [](J& j) { j["aircraft"] = {{"model", "b747"}}; }, "aircraft.model", "b747"},
      {"align tolerance 0", [](J& j) { j["align_tolerance_deg"] = 0; }, "align_tolerance_deg", "greater than 0"},
      {"obstacle without type", [](J& j) { j["obstacles"][0].erase("type"); }, "obstacles[0].type", "missing"},
      {"unknown obstacle type", [](J& j) { j["obstacles"][0]["type"] = "cone"; }, "obstacles[0].type", "cone"},
      {"box min above max", [](J& j) { j["obstacles"][0]["min"][2] = 130; }, "obstacles[0].max", "greater than min z"},
      {"box without max", [](J& j) { j["obstacles"][0].erase("max"); }, "obstacles[0].max", "missing"},
      {"sphere radius negative", [](J& j) { j["obstacles"][1]["radius"] = -15; }, "obstacles[1].radius", "greater than 0"},
      {"known mistyped", [](J& j) { j["obstacles"][1]["known"] = "no"; }, "obstacles[1].known", "true or false"},
      {"mesh without file", [](J& j) { j["obstacles"][2].erase("file"); }, "obstacles[2].file", "missing"},
      {"mesh scale zero", [](J& j) { j["obstacles"][2]["scale"] = 0; }, "obstacles[2].scale", "greater than 0"},
      {"motion speed zero", [](J& j) { j["obstacles"][1]["motion"] = {{"waypoints", {{420, 300, 70}}}, {"speed", 0}}; }, "obstacles[1].motion.speed", "greater than 0"},
      {"motion without speed", [](J& j) { j["obstacles"][1]["motion"] = {{"waypoints", {{420, 300, 70}}}}; }, "obstacles[1].motion.speed", "missing"},
      {"motion without waypoints", [](J& j) { j["obstacles"][1]["motion"] = {{"speed", 1}}; }, "obstacles[1].motion.waypoints", "missing"},
      {"motion with no waypoint", [](J& j) { j["obstacles"][1]["motion"] = {{"waypoints", J::array()}, {"speed", 1}}; }, "obstacles[1].motion.waypoints", "at least one waypoint"},
      {"motion waypoint outside world", [](J& j) { j["obstacles"][0]["motion"] = {{"waypoints", {{420, 300, 70}, {420, 700, 70}}}, {"speed", 1}}; }, "obstacles[0].motion.waypoints[1]", "outside the world (max y 660)"},
      {"motion waypoint mistyped", [](J& j) { j["obstacles"][1]["motion"] = {{"waypoints", {{420, 300}}}, {"speed", 1}}; }, "obstacles[1].motion.waypoints[0]", "array of 3 numbers"},
      {"motion loop mistyped", [](J& j) { j["obstacles"][1]["motion"] = {{"waypoints", {{420, 300, 70}}}, {"speed", 1}, {"loop", 1}}; }, "obstacles[1].motion.loop", "true or false"},
      {"moving mesh", [](J& j) { j["obstacles"][2]["motion"] = {{"waypoints", {{420, 300, 70}}}, {"speed", 1}}; }, "obstacles[2].motion", "only a box or a sphere"},
      {"octomap without file", [](J& j) { j["octomap"] = J::object(); }, "octomap.file", "missing"},
      {"home without lat", [](J& j) { j["home"] = {{"lon", 1.0}}; }, "home.lat", "missing"},
      {"home lat out of range", [](J& j) { j["home"] = {{"lat", 91.0}, {"lon", 1.0}}; }, "home.lat", "between -90 and 90"},
  };
}

}  // namespace slalom::test
