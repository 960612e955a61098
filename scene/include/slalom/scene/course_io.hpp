#pragma once

#include "slalom/scene/course.hpp"
#include "slalom/scene/course_validation.hpp"
#include "slalom/scene/safe_file.hpp"

#include <cstdint>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace slalom::scene {

// The outcome of reading a v1 course (course-format.md): the course when there is no error, and every
// problem found, errors and warnings. Unknown fields are warnings and are not kept.
struct CourseLoad {
  std::optional<Course> course;   // empty exactly when some problem is an error
  std::vector<Problem> problems;  // JSON syntax errors carry "line L, column C" in the message
  std::string source;             // the file name used in messages

  bool ok() const { return course.has_value(); }
  std::string message() const;  // one format_problem() line per problem, each ending in '\n'
};

// Reads and validates (validate()) a course file: a regular file of at most `max_bytes` (FileLimits),
// nested at most 256 deep, every number within a double; each refusal is a problem naming the line.
CourseLoad load_course(const std::filesystem::path& path, std::uint64_t max_bytes = FileLimits{}.course_bytes);
// The same for JSON text; `source` names it in messages.
CourseLoad parse_course(std::string_view json_text, std::string source = "<course>");

// JSON text of a course, every field written, doubles in their shortest exact form, so that
// parse_course(serialize_course(c)).course == c.
std::string serialize_course(const Course& course);

struct CourseSaveError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes atomically: a temporary file in the same folder, flushed to disk, then renamed over `path`.
// Throws CourseSaveError naming the file and the reason.
void save_course(const Course& course, const std::filesystem::path& path);

}  // namespace slalom::scene
