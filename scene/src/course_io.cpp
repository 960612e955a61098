#include "slalom/scene/course_io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace slalom::scene {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "slalom-course";
constexpr int kVersion = 1;

std::string a_type(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    default: return "a number";
  }
}

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

// Reads fields of the JSON tree into the model, collecting a problem for each missing, mistyped or
// unknown field instead of stopping at the first.
class Reader {
 public:
  explicit Reader(std::vector<Problem>& problems) : problems_(problems) {}

  void error(std::string field, std::string message) {
    problems_.push_back({Problem::Severity::error, std::move(field), std::move(message), std::nullopt});
  }

  // The member `key` of `object`, or null when absent (an error when required).
  const Json* member(const Json& object, const std::string& path, std::string_view key, bool required) {
    const auto it = object.find(key);
    if (it == object.end()) {
      if (required) error(join(path, key), "missing (required)");
      return nullptr;
    }
    return &*it;
  }

  bool expect(const Json& v, const std::string& field, Json::value_t type, const char* what) {
    const bool ok = v.type() == type || (type == Json::value_t::number_float && v.is_number());
    if (!ok) error(field, std::string("expected ") + what + ", got " + a_type(v));
    return ok;
  }

  const Json* object(const Json& parent, const std::string& path, std::string_view key, bool required) {
    const Json* v = member(parent, path, key, required);
    return v && expect(*v, join(path, key), Json::value_t::object, "an object") ? v : nullptr;
  }

  const Json* array(const Json& parent, const std::string& path, std::string_view key) {
    const Json* v = member(parent, path, key, false);
    return v && expect(*v, join(path, key), Json::value_t::array, "an array") ? v : nullptr;
  }

  bool number_value(const Json& v, const std::string& field, double& out) {
    if (!expect(v, field, Json::value_t::number_float, "a number")) return false;
    const double d = v.get<double>();
    if (!std::isfinite(d)) {
      error(field, "expected a finite number");
      return false;
    }
    out = d;
    return true;
  }

  void number(const Json& parent, const std::string& path, std::string_view key, double& out, bool required = false) {
    if (const Json* v = member(parent, path, key, required)) number_value(*v, join(path, key), out);
  }

  void string(const Json& parent, const std::string& path, std::string_view key, std::string& out, bool required = false) {
    const Json* v = member(parent, path, key, required);
    if (v && expect(*v, join(path, key), Json::value_t::string, "a string")) out = v->get<std::string>();
  }

  void boolean(const Json& parent, const std::string& path, std::string_view key, bool& out) {
    const Json* v = member(parent, path, key, false);
    if (v && expect(*v, join(path, key), Json::value_t::boolean, "true or false")) out = v->get<bool>();
  }

  void vec3(const Json& parent, const std::string& path, std::string_view key, Eigen::Vector3d& out, bool required = false) {
    const Json* v = member(parent, path, key, required);
    if (!v) return;
    const std::string field = join(path, key);
    if (!v->is_array() || v->size() != 3) {
      error(field, "expected an array of 3 numbers [x, y, z], got " +
                       (v->is_array() ? "an array of " + std::to_string(v->size()) : a_type(*v)));
      return;
    }
    for (std::size_t i = 0; i < 3; ++i) number_value((*v)[i], field + "[" + std::to_string(i) + "]", out[static_cast<int>(i)]);
  }

  void unknown_fields(const Json& object, const std::string& path, std::initializer_list<std::string_view> known) {
    for (const auto& [key, value] : object.items()) {
      if (std::find(known.begin(), known.end(), key) == known.end())
        problems_.push_back({Problem::Severity::warning, join(path, key), "unknown field, ignored", std::nullopt});
    }
  }

 private:
  std::vector<Problem>& problems_;
};

void read_obstacle(Reader& r, const Json& o, const std::string& f, Obstacle& out) {
  std::string type;
  r.string(o, f, "type", type, true);
  r.boolean(o, f, "known", out.known);
  if (type == "box") {
    BoxShape box;
    r.vec3(o, f, "min", box.min, true);
    r.vec3(o, f, "max", box.max, true);
    r.unknown_fields(o, f, {"type", "known", "min", "max"});
    out.shape = box;
  } else if (type == "sphere") {
    SphereShape sphere;
    r.vec3(o, f, "center", sphere.center, true);
    r.number(o, f, "radius", sphere.radius, true);
    r.unknown_fields(o, f, {"type", "known", "center", "radius"});
    out.shape = sphere;
  } else if (type == "mesh") {
    MeshShape mesh;
    r.string(o, f, "file", mesh.file, true);
    r.vec3(o, f, "translate", mesh.translate);
    r.vec3(o, f, "rotate_deg", mesh.rotate_deg);
    r.number(o, f, "scale", mesh.scale);
    r.unknown_fields(o, f, {"type", "known", "file", "translate", "rotate_deg", "scale"});
    out.shape = mesh;
  } else if (o.contains("type") && o["type"].is_string()) {
    r.error(f + ".type", "\"" + type + "\" is not an obstacle type (\"box\", \"sphere\" or \"mesh\")");
  }
}

void read_course(Reader& r, const Json& root, Course& c) {
  r.string(root, "", "name", c.name);

  if (const Json* w = r.object(root, "", "world", true)) {
    r.vec3(*w, "world", "min", c.world.min, true);
    r.vec3(*w, "world", "max", c.world.max, true);
    r.unknown_fields(*w, "world", {"min", "max"});
  }
  if (const Json* a = r.object(root, "", "aircraft", false)) {
    AircraftSpec& s = c.aircraft;
    r.string(*a, "aircraft", "model", s.model);
    r.number(*a, "aircraft", "speed", s.speed);
    r.number(*a, "aircraft", "min_turn_radius", s.min_turn_radius);
    r.number(*a, "aircraft", "min_vertical_turn_radius", s.min_vertical_turn_radius);
    r.number(*a, "aircraft", "max_climb_deg", s.max_climb_deg);
    r.number(*a, "aircraft", "sensor_range", s.sensor_range);
    r.unknown_fields(*a, "aircraft", {"model", "speed", "min_turn_radius", "min_vertical_turn_radius", "max_climb_deg", "sensor_range"});
  }
  if (const Json* s = r.object(root, "", "start", true)) {
    r.vec3(*s, "start", "position", c.start.position, true);
    r.number(*s, "start", "yaw_deg", c.start.yaw_deg);
    r.number(*s, "start", "pitch_deg", c.start.pitch_deg);
    r.unknown_fields(*s, "start", {"position", "yaw_deg", "pitch_deg"});
  }
  if (!root.contains("gates")) r.error("gates", "missing (required)");
  if (const Json* gates = r.array(root, "", "gates")) {
    for (std::size_t i = 0; i < gates->size(); ++i) {
      const std::string f = "gates[" + std::to_string(i) + "]";
      const Json& g = (*gates)[i];
      if (!r.expect(g, f, Json::value_t::object, "an object")) continue;
      Gate gate;
      gate.id = "G" + std::to_string(i + 1);
      r.string(g, f, "id", gate.id);
      r.vec3(g, f, "position", gate.position, true);
      r.number(g, f, "yaw_deg", gate.yaw_deg);
      r.number(g, f, "pitch_deg", gate.pitch_deg);
      r.number(g, f, "radius", gate.radius);
      r.unknown_fields(g, f, {"id", "position", "yaw_deg", "pitch_deg", "radius"});
      c.gates.push_back(std::move(gate));
    }
  }
  r.number(root, "", "align_tolerance_deg", c.align_tolerance_deg);
  if (const Json* obstacles = r.array(root, "", "obstacles")) {
    for (std::size_t i = 0; i < obstacles->size(); ++i) {
      const std::string f = "obstacles[" + std::to_string(i) + "]";
      const Json& o = (*obstacles)[i];
      if (!r.expect(o, f, Json::value_t::object, "an object")) continue;
      Obstacle obstacle;
      read_obstacle(r, o, f, obstacle);
      c.obstacles.push_back(std::move(obstacle));
    }
  }
  if (const Json* m = r.object(root, "", "octomap", false)) {
    OctomapRef ref;
    r.string(*m, "octomap", "file", ref.file, true);
    r.unknown_fields(*m, "octomap", {"file"});
    c.octomap = ref;
  }
  if (const Json* h = r.object(root, "", "home", false)) {
    GeoHome home;
    r.number(*h, "home", "lat", home.lat, true);
    r.number(*h, "home", "lon", home.lon, true);
    r.number(*h, "home", "alt", home.alt);
    r.unknown_fields(*h, "home", {"lat", "lon", "alt"});
    c.home = home;
  }
  if (const Json* e = r.object(root, "", "expect", false)) {
    for (auto [key, out] : {std::pair{"max_replans", &c.expect.max_replans}, std::pair{"max_flight_time_s", &c.expect.max_flight_time_s}}) {
      double v = 0;
      if (const Json* j = r.member(*e, "expect", key, false); j && r.number_value(*j, join("expect", key), v)) *out = v;
    }
    r.unknown_fields(*e, "expect", {"max_replans", "max_flight_time_s"});
  }
  r.unknown_fields(root, "", {"format", "version", "name", "world", "aircraft", "start", "gates",
                              "align_tolerance_deg", "obstacles", "octomap", "home", "expect"});
}

// Line and column (1-based) of the byte at which the parser stopped.
std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t byte) {
  const std::size_t end = std::min(text.size(), byte > 0 ? byte - 1 : 0);
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, end - line_start + 1};
}

Json vec3_json(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json course_json(const Course& c) {
  Json root;
  root["format"] = kFormat;
  root["version"] = kVersion;
  root["name"] = c.name;
  root["world"] = {{"min", vec3_json(c.world.min)}, {"max", vec3_json(c.world.max)}};
  root["aircraft"] = {{"model", c.aircraft.model},
                      {"speed", c.aircraft.speed},
                      {"min_turn_radius", c.aircraft.min_turn_radius},
                      {"min_vertical_turn_radius", c.aircraft.min_vertical_turn_radius},
                      {"max_climb_deg", c.aircraft.max_climb_deg},
                      {"sensor_range", c.aircraft.sensor_range}};
  root["start"] = {{"position", vec3_json(c.start.position)}, {"yaw_deg", c.start.yaw_deg}, {"pitch_deg", c.start.pitch_deg}};
  root["gates"] = Json::array();
  for (const Gate& g : c.gates)
    root["gates"].push_back({{"id", g.id}, {"position", vec3_json(g.position)}, {"yaw_deg", g.yaw_deg},
                             {"pitch_deg", g.pitch_deg}, {"radius", g.radius}});
  root["align_tolerance_deg"] = c.align_tolerance_deg;
  root["obstacles"] = Json::array();
  for (const Obstacle& o : c.obstacles) {
    Json j;
    if (const auto* box = std::get_if<BoxShape>(&o.shape)) {
      j = {{"type", "box"}, {"min", vec3_json(box->min)}, {"max", vec3_json(box->max)}};
    } else if (const auto* sphere = std::get_if<SphereShape>(&o.shape)) {
      j = {{"type", "sphere"}, {"center", vec3_json(sphere->center)}, {"radius", sphere->radius}};
    } else if (const auto* mesh = std::get_if<MeshShape>(&o.shape)) {
      j = {{"type", "mesh"}, {"file", mesh->file}, {"translate", vec3_json(mesh->translate)},
           {"rotate_deg", vec3_json(mesh->rotate_deg)}, {"scale", mesh->scale}};
    }
    j["known"] = o.known;
    root["obstacles"].push_back(std::move(j));
  }
  if (c.octomap) root["octomap"] = {{"file", c.octomap->file}};
  if (c.home) root["home"] = {{"lat", c.home->lat}, {"lon", c.home->lon}, {"alt", c.home->alt}};
  if (c.expect.max_replans) root["expect"]["max_replans"] = *c.expect.max_replans;
  if (c.expect.max_flight_time_s) root["expect"]["max_flight_time_s"] = *c.expect.max_flight_time_s;
  return root;
}

bool is_flat(const Json& v) {
  if (v.is_primitive()) return true;
  if (v.is_array()) return std::all_of(v.begin(), v.end(), [](const Json& e) { return e.is_primitive(); });
  return false;
}

void write_inline(std::string& out, const Json& v) {
  if (v.is_primitive()) {
    out += v.dump();
  } else if (v.is_array()) {
    out += "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out += ", ";
      write_inline(out, v[i]);
    }
    out += "]";
  } else {
    out += "{ ";
    bool first = true;
    for (const auto& [key, value] : v.items()) {
      if (!first) out += ", ";
      first = false;
      out += Json(key).dump() + ": ";
      write_inline(out, value);
    }
    out += " }";
  }
}

// Pretty JSON in the style of course-format.md: arrays of numbers and small flat objects on one line.
void write_pretty(std::string& out, const Json& v, int indent) {
  constexpr std::size_t kMaxInline = 110;
  std::string flat;
  write_inline(flat, v);
  const bool small_flat_object =
      v.is_object() && flat.size() <= kMaxInline && std::all_of(v.begin(), v.end(), [](const Json& e) { return is_flat(e); });
  if (is_flat(v) || small_flat_object || v.empty()) {
    out += flat;
    return;
  }
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const bool is_object = v.is_object();
  out += is_object ? "{\n" : "[\n";
  std::size_t i = 0;
  for (auto it = v.begin(); it != v.end(); ++it, ++i) {
    out += pad;
    if (is_object) out += Json(it.key()).dump() + ": ";
    write_pretty(out, *it, indent + 2);
    out += i + 1 < v.size() ? ",\n" : "\n";
  }
  out += std::string(static_cast<std::size_t>(indent), ' ') + (is_object ? "}" : "]");
}

[[noreturn]] void save_failed(const std::filesystem::path& path, const std::string& what) {
  throw CourseSaveError(path.string() + ": cannot save: " + what + ": " + std::strerror(errno));
}

}  // namespace

std::string CourseLoad::message() const {
  std::string out;
  for (const Problem& p : problems) out += format_problem(p, source) + "\n";
  return out;
}

CourseLoad parse_course(std::string_view json_text, std::string source) {
  CourseLoad load;
  load.source = std::move(source);
  Reader r(load.problems);

  Json root;
  try {
    root = Json::parse(json_text);
  } catch (const Json::parse_error& e) {
    const auto [line, column] = line_column(json_text, e.byte);
    std::string what = e.what();
    if (const auto pos = what.find("syntax error"); pos != std::string::npos) what = what.substr(pos);
    r.error("", "line " + std::to_string(line) + ", column " + std::to_string(column) + ": JSON " + what);
    return load;
  }
  if (!root.is_object()) {
    r.error("", "expected a course (a JSON object), got " + a_type(root));
    return load;
  }
  std::string format;
  r.string(root, "", "format", format, true);
  if (root.contains("format") && root["format"].is_string() && format != kFormat)
    r.error("format", "\"" + format + "\" is not a course file format (expected \"" + kFormat + "\")");
  double version = 0;
  r.number(root, "", "version", version, true);
  if (root.contains("version") && root["version"].is_number() && version != kVersion)
    r.error("version", "version " + format_number(version) + " is not supported (this program reads version " +
                           std::to_string(kVersion) + ")");
  if (has_errors(load.problems)) return load;  // not a course we understand: the rest would be noise

  Course course;
  read_course(r, root, course);
  if (has_errors(load.problems)) return load;
  std::vector<Problem> semantic = validate(course);
  load.problems.insert(load.problems.end(), semantic.begin(), semantic.end());
  if (!has_errors(load.problems)) load.course = std::move(course);
  return load;
}

CourseLoad load_course(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    CourseLoad load;
    load.source = path.string();
    load.problems.push_back({Problem::Severity::error, "", std::string("cannot open: ") + std::strerror(errno), std::nullopt});
    return load;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_course(text.str(), path.string());
}

std::string serialize_course(const Course& course) {
  std::string out;
  write_pretty(out, course_json(course), 0);
  return out + "\n";
}

void save_course(const Course& course, const std::filesystem::path& path) {
  const std::string text = serialize_course(course);
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string temp = (folder / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) save_failed(path, "cannot create a temporary file in " + folder.string());
  const auto fail = [&](const std::string& what) {
    const int saved = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    errno = saved;
    save_failed(path, what);
  };
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) fail("chmod failed");
  if (::fsync(fd) != 0) fail("fsync failed");
  if (::close(fd) != 0) {
    ::unlink(temp.c_str());
    save_failed(path, "close failed");
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temp.c_str());
    errno = saved;
    save_failed(path, "rename failed");
  }
  // Make the rename itself durable.
  if (const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY); dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace slalom::scene
