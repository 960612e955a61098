#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace slalom::scene {

// Reading what a user hands us, and writing what we produce, without hanging on a FIFO, filling memory
// from /dev/zero or leaving half-written files behind.

// How large an input may be, per kind, checked before reading (course-format.md, "Limits").
struct FileLimits {
  std::uint64_t course_bytes = std::uint64_t{64} << 20;
  std::uint64_t mesh_bytes = std::uint64_t{2} << 30;
  std::uint64_t map_bytes = std::uint64_t{2} << 30;
};

// Why an input file cannot be used. The message is "<kind> '<file>': <reason>", e.g. "map 'a.bt': not a
// regular file (a FIFO)".
class FileReadError : public std::runtime_error {
 public:
  enum class Reason { not_found, not_regular, unreadable, too_large, malformed };
  FileReadError(Reason reason, const std::string& message) : std::runtime_error(message), reason_(reason) {}
  Reason reason() const { return reason_; }

 private:
  Reason reason_;
};

// Throws FileReadError unless `path` names a regular file of at most `max_bytes` that can be opened for
// reading; `kind` ("course", "mesh", "map") starts the message. Never blocks: a FIFO is refused by type.
void check_input_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view kind);

// The whole file, after check_input_file(); a file that grows past the limit while read is refused too.
std::string read_input_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view kind);

// Thrown when an output cannot be written; the message names the file and the reason.
class FileWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `bytes` to a temporary file in the folder of `path`, flushes it and renames it over `path`, so
// a reader sees the old file or the new one, never a part. Throws FileWriteError.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// Outputs of one run, made visible together at commit(): each stage() writes a temporary file beside its
// target; commit() renames them in the order staged (stage report.json last: its presence means a
// complete run). Destroyed uncommitted, it removes its temporary files.
class StagedOutputs {
 public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  void stage(const std::filesystem::path& path, std::string_view bytes);  // FileWriteError
  void commit();  // FileWriteError; the files renamed so far stay

 private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // temporary, target
};

// Removes the files a failed run would have written, so that no earlier run's output is mistaken for its
// own. Missing files are fine; returns the ones that could not be removed.
std::vector<std::filesystem::path> remove_outputs(const std::vector<std::filesystem::path>& paths);

}  // namespace slalom::scene
