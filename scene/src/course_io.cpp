#include "slalom/scene/course_io.hpp"

#include "course_fields.hpp"
#include "slalom/scene/safe_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <span>
#include <optional>
#include <type_traits>
#include <variant>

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
    if (const Json* v = member(parent, path, key, required)) vec3_value(*v, join(path, key), out);
  }

  void vec3_value(const Json& v, const std::string& field, Eigen::Vector3d& out) {
    if (!v.is_array() || v.size() != 3) {
      error(field, "expected an array of 3 numbers [x, y, z], got " +
                       (v.is_array() ? "an array of " + std::to_string(v.size()) : a_type(v)));
      return;
    }
    for (std::size_t i = 0; i < 3; ++i) number_value(v[i], field + "[" + std::to_string(i) + "]", out[static_cast<int>(i)]);
  }

  void warning(std::string field, std::string message) {
    problems_.push_back({Problem::Severity::warning, std::move(field), std::move(message), std::nullopt});
  }

 private:
  std::vector<Problem>& problems_;
};

// Reads every field of `table` from `object` into `out`, then warns about any member neither in the
// table nor in `extra`.
template <class T, std::size_t N>
void read_fields(Reader& r, const Json& object, const std::string& path, const std::array<fields::Field<T>, N>& table,
                 T& out, std::span<const std::string_view> extra = {}) {
  for (const fields::Field<T>& f : table) {
    std::visit(
        [&](auto member) {
          using V = std::remove_reference_t<decltype(out.*member)>;
          if constexpr (std::is_same_v<V, std::string>) r.string(object, path, f.name, out.*member, f.required);
          else if constexpr (std::is_same_v<V, double>) r.number(object, path, f.name, out.*member, f.required);
          else if constexpr (std::is_same_v<V, bool>) r.boolean(object, path, f.name, out.*member);
          else r.vec3(object, path, f.name, out.*member, f.required);
        },
        f.member);
  }
  for (const auto& item : object.items()) {
    const std::string& key = item.key();  // not a structured binding: clang 14 cannot capture one
    const bool known = std::any_of(table.begin(), table.end(), [&](const auto& f) { return f.name == key; }) ||
                       std::find(extra.begin(), extra.end(), key) != extra.end();
    if (!known) r.warning(join(path, key), "unknown field, ignored");
  }
}

Json vec3_json(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// The fields of `table` as JSON members of `into`, in table order.
template <class T, std::size_t N>
void write_fields(Json& into, const std::array<fields::Field<T>, N>& table, const T& value) {
  for (const fields::Field<T>& f : table) {
    std::visit(
        [&](auto member) {
          using V = std::remove_cvref_t<decltype(value.*member)>;
          if constexpr (std::is_same_v<V, Eigen::Vector3d>) into[std::string(f.name)] = vec3_json(value.*member);
          else into[std::string(f.name)] = value.*member;
        },
        f.member);
  }
}

template <class T, std::size_t N>
Json fields_json(const std::array<fields::Field<T>, N>& table, const T& value) {
  Json j = Json::object();
  write_fields(j, table, value);
  return j;
}

constexpr std::array<std::string_view, 3> kObstacleExtra{"type", "known", "motion"};
constexpr std::array<std::string_view, 1> kMotionExtra{"waypoints"};

void read_motion(Reader& r, const Json& o, const std::string& f, std::optional<ObstacleMotion>& out) {
  const Json* m = r.object(o, f, "motion", false);
  if (!m) return;
  const std::string path = f + ".motion";
  ObstacleMotion motion;
  read_fields(r, *m, path, fields::kMotion, motion, kMotionExtra);
  if (const Json* w = r.array(*m, path, "waypoints")) {
    // Bounded before reading: each waypoint is a leg the planner predicts along.
    if (w->size() > fields::kMaxWaypoints)
      r.error(path + ".waypoints", std::to_string(w->size()) + " waypoints, more than the " +
                                       std::to_string(fields::kMaxWaypoints) + " a motion may have");
    else
      for (std::size_t i = 0; i < w->size(); ++i)
        r.vec3_value((*w)[i], path + ".waypoints[" + std::to_string(i) + "]", motion.waypoints.emplace_back());
  } else if (!m->contains("waypoints")) {
    r.error(path + ".waypoints", "missing (required)");
  }
  out = std::move(motion);
}
// The root's members that are not plain fields of Course.
constexpr std::array<std::string_view, 10> kRootExtra{"format", "version", "world", "aircraft", "start",
                                                      "gates", "obstacles", "octomap", "home", "expect"};

void read_obstacle(Reader& r, const Json& o, const std::string& f, Obstacle& out) {
  std::string type;
  r.string(o, f, "type", type, true);
  r.boolean(o, f, "known", out.known);
  if (type == "box") {
    BoxShape box;
    read_fields(r, o, f, fields::kBox, box, kObstacleExtra);
    out.shape = box;
  } else if (type == "sphere") {
    SphereShape sphere;
    read_fields(r, o, f, fields::kSphere, sphere, kObstacleExtra);
    out.shape = sphere;
  } else if (type == "mesh") {
    MeshShape mesh;
    read_fields(r, o, f, fields::kMesh, mesh, kObstacleExtra);
    out.shape = mesh;
    if (o.contains("motion")) r.error(f + ".motion", "only a box or a sphere can move, not a mesh");
    return;
  } else if (o.contains("type") && o["type"].is_string()) {
    r.error(f + ".type", "\"" + type + "\" is not an obstacle type (\"box\", \"sphere\" or \"mesh\")");
  }
  read_motion(r, o, f, out.motion);
}

// Each element of the array `key` that is an object, read by `read_one(field, element)`.
template <class ReadOne>
void read_array(Reader& r, const Json& root, std::string_view key, ReadOne read_one) {
  const Json* items = r.array(root, "", key);
  if (!items) return;
  for (std::size_t i = 0; i < items->size(); ++i) {
    const std::string f = std::string(key) + "[" + std::to_string(i) + "]";
    if (r.expect((*items)[i], f, Json::value_t::object, "an object")) read_one(f, (*items)[i], i);
  }
}

void read_course(Reader& r, const Json& root, Course& c) {
  if (const Json* w = r.object(root, "", "world", true)) read_fields(r, *w, "world", fields::kWorld, c.world);
  if (const Json* a = r.object(root, "", "aircraft", false)) read_fields(r, *a, "aircraft", fields::kAircraft, c.aircraft);
  if (const Json* s = r.object(root, "", "start", true)) read_fields(r, *s, "start", fields::kStart, c.start);
  if (!root.contains("gates")) r.error("gates", "missing (required)");
  read_array(r, root, "gates", [&](const std::string& f, const Json& g, std::size_t i) {
    Gate gate;
    gate.id = "G" + std::to_string(i + 1);
    read_fields(r, g, f, fields::kGate, gate);
    c.gates.push_back(std::move(gate));
  });
  read_array(r, root, "obstacles", [&](const std::string& f, const Json& o, std::size_t) {
    Obstacle obstacle;
    read_obstacle(r, o, f, obstacle);
    c.obstacles.push_back(std::move(obstacle));
  });
  if (const Json* m = r.object(root, "", "octomap", false)) read_fields(r, *m, "octomap", fields::kOctomap, c.octomap.emplace());
  if (const Json* h = r.object(root, "", "home", false)) read_fields(r, *h, "home", fields::kHome, c.home.emplace());
  // Optional numbers, which the field tables do not hold.
  if (const Json* e = r.object(root, "", "expect", false)) {
    for (auto [key, out] : {std::pair{"max_replans", &c.expect.max_replans}, std::pair{"max_flight_time_s", &c.expect.max_flight_time_s}}) {
      double v = 0;
      if (const Json* j = r.member(*e, "expect", key, false); j && r.number_value(*j, join("expect", key), v)) *out = v;
    }
    for (const auto& [key, value] : e->items())
      if (key != "max_replans" && key != "max_flight_time_s") r.warning(join("expect", key), "unknown field, ignored");
  }
  read_fields(r, root, "", fields::kCourse, c, kRootExtra);  // last: the root's unknown fields after the rest
}

// What nlohmann's parser would choke on, found before it runs: nesting deep enough to overflow the stack
// of its recursive copies, so many values that the tree alone takes gigabytes, and numbers beyond a
// double (which it reports without a position). One pass over the text, tracking the field path.
class JsonGuard {
 public:
  static constexpr std::size_t kMaxDepth = 256;
  static constexpr std::size_t kMaxValues = 4'000'000;

  // The first problem, as (byte offset, field, message); nullopt when the text may be parsed.
  struct Finding {
    std::size_t byte;
    std::string field;
    std::string message;
  };
  std::optional<Finding> scan(std::string_view text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      const char ch = text[i];
      switch (ch) {
        case '"': {
          const std::size_t begin = i + 1;
          for (++i; i < text.size() && text[i] != '"'; ++i)
            if (text[i] == '\\') ++i;
          if (!frames_.empty() && frames_.back().object && frames_.back().expect_key) {
            frames_.back().key.assign(text.substr(begin, std::min(i, text.size()) - begin));
            frames_.back().expect_key = false;
          } else if (auto f = value(i)) {
            return f;
          }
          break;
        }
        case '{':
        case '[':
          if (auto f = value(i)) return f;
          frames_.push_back({ch == '{', ch == '{', {}, 0});
          if (frames_.size() > kMaxDepth) {
            // The field holding the deep value: the path through its first frames, without the run of
            // indices into the nesting itself.
            std::string field = path(16);
            while (field.ends_with(']')) field.erase(field.rfind('['));
            return Finding{i + 1, field, "nested deeper than " + std::to_string(kMaxDepth) + " levels"};
          }
          break;
        case '}':
        case ']':
          if (!frames_.empty()) frames_.pop_back();
          break;
        case ',':
          if (!frames_.empty()) {
            if (frames_.back().object) frames_.back().expect_key = true;
            else ++frames_.back().index;
          }
          break;
        default:
          if (ch == '-' || (ch >= '0' && ch <= '9')) {
            std::size_t end = i;
            while (end < text.size() && std::strchr("+-.eE0123456789", text[end]) != nullptr && text[end] != '\0') ++end;
            if (auto f = value(i)) return f;
            const std::string number(text.substr(i, end - i));
            if (!std::isfinite(std::strtod(number.c_str(), nullptr)))
              return Finding{end, path(), number + " is too large for a number (beyond 1.8e308)"};
            i = end - 1;
          } else if (ch == 't' || ch == 'f' || ch == 'n') {
            if (auto f = value(i)) return f;
            while (i + 1 < text.size() && text[i + 1] >= 'a' && text[i + 1] <= 'z') ++i;
          }
      }
    }
    return std::nullopt;
  }

 private:
  struct Frame {
    bool object;
    bool expect_key;
    std::string key;
    std::size_t index;
  };

  std::optional<Finding> value(std::size_t at) {
    if (++values_ > kMaxValues)
      return Finding{at + 1, path(), "more than " + std::to_string(kMaxValues) + " values: not a course this program can hold"};
    return std::nullopt;
  }

  std::string path(std::size_t max_frames = kMaxDepth + 1) const {
    std::string out;
    for (const Frame& f : std::span(frames_).first(std::min(max_frames, frames_.size()))) {
      if (f.object) out = f.key.empty() ? out : join(out, f.key);
      else out += "[" + std::to_string(f.index) + "]";
    }
    return out;
  }

  std::vector<Frame> frames_;
  std::size_t values_ = 0;
};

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

Json course_json(const Course& c) {
  Json root;
  root["format"] = kFormat;
  root["version"] = kVersion;
  write_fields(root, fields::kCourse, c);
  root["world"] = fields_json(fields::kWorld, c.world);
  root["aircraft"] = fields_json(fields::kAircraft, c.aircraft);
  root["start"] = fields_json(fields::kStart, c.start);
  root["gates"] = Json::array();
  for (const Gate& g : c.gates) root["gates"].push_back(fields_json(fields::kGate, g));
  root["obstacles"] = Json::array();
  for (const Obstacle& o : c.obstacles) {
    Json j = Json::object();
    std::visit(
        [&](const auto& shape) {
          using S = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<S, BoxShape>) j["type"] = "box", write_fields(j, fields::kBox, shape);
          else if constexpr (std::is_same_v<S, SphereShape>) j["type"] = "sphere", write_fields(j, fields::kSphere, shape);
          else j["type"] = "mesh", write_fields(j, fields::kMesh, shape);
        },
        o.shape);
    j["known"] = o.known;
    if (o.motion) {
      Json m = Json::object();
      m["waypoints"] = Json::array();
      for (const Eigen::Vector3d& w : o.motion->waypoints) m["waypoints"].push_back(vec3_json(w));
      write_fields(m, fields::kMotion, *o.motion);
      j["motion"] = std::move(m);
    }
    root["obstacles"].push_back(std::move(j));
  }
  if (c.octomap) root["octomap"] = fields_json(fields::kOctomap, *c.octomap);
  if (c.home) root["home"] = fields_json(fields::kHome, *c.home);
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

  if (const auto finding = JsonGuard().scan(json_text)) {
    const auto [line, column] = line_column(json_text, finding->byte);
    load.problems.push_back({Problem::Severity::error, finding->field,
                             "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + finding->message,
                             std::nullopt});
    return load;
  }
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

CourseLoad load_course(const std::filesystem::path& path, std::uint64_t max_bytes) {
  std::string text;
  try {
    text = read_input_file(path, max_bytes, "course");
  } catch (const FileReadError& e) {
    CourseLoad load;
    load.source = path.string();
    // The message starts "course '<file>': "; the source already names the file.
    std::string why = e.what();
    why = why.substr(std::min(why.size(), why.find("': ") + 3));
    load.problems.push_back({Problem::Severity::error, "", why, std::nullopt});
    return load;
  }
  return parse_course(text, path.string());
}

std::string serialize_course(const Course& course) {
  std::string out;
  write_pretty(out, course_json(course), 0);
  return out + "\n";
}

void save_course(const Course& course, const std::filesystem::path& path) {
  try {
    write_file_atomically(path, serialize_course(course));
  } catch (const FileWriteError& e) {
    throw CourseSaveError(e.what());
  }
}

}  // namespace slalom::scene
