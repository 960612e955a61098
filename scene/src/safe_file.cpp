#include "slalom/scene/safe_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace slalom::scene {

namespace {

using Reason = FileReadError::Reason;

std::string what_it_is(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

std::string mib(std::uint64_t bytes) {
  const std::uint64_t whole = bytes >> 20;
  return (whole << 20) == bytes ? std::to_string(whole) + " MiB" : std::to_string(bytes) + " bytes";
}

[[noreturn]] void refuse(Reason reason, std::string_view kind, const std::filesystem::path& path, const std::string& why) {
  throw FileReadError(reason, std::string(kind) + " '" + path.string() + "': " + why);
}

void check_stat(const struct stat& st, const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view kind) {
  if (!S_ISREG(st.st_mode)) refuse(Reason::not_regular, kind, path, "not a regular file (" + what_it_is(st.st_mode) + ")");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > max_bytes)
    refuse(Reason::too_large, kind, path,
           "too large: " + std::to_string(size) + " bytes, more than the limit of " + mib(max_bytes));
}

// Opens without blocking (a FIFO swapped in after the check must not hang us) and checks what was opened.
int open_checked(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view kind) {
  check_input_file(path, max_bytes, kind);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) refuse(Reason::unreadable, kind, path, std::string("cannot be opened: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    refuse(Reason::unreadable, kind, path, std::string("cannot be examined: ") + std::strerror(errno));
  }
  try {
    check_stat(st, path, max_bytes, kind);
  } catch (...) {
    ::close(fd);
    throw;
  }
  return fd;
}

[[noreturn]] void write_failed(const std::filesystem::path& path, const std::string& what, int error) {
  throw FileWriteError(path.string() + ": cannot write: " + what + (error ? std::string(": ") + std::strerror(error) : ""));
}

std::filesystem::path folder_of(const std::filesystem::path& path) {
  return path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
}

// A flushed temporary file beside `path` holding `bytes`.
std::filesystem::path write_temporary(const std::filesystem::path& path, std::string_view bytes) {
  std::string temp = (folder_of(path) / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) write_failed(path, "cannot create a temporary file in " + folder_of(path).string(), errno);
  const auto fail = [&](const std::string& what) {
    const int saved = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    write_failed(path, what, saved);
  };
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) fail("chmod failed");
  if (::fsync(fd) != 0) fail("fsync failed");
  if (::close(fd) != 0) {
    const int saved = errno;
    ::unlink(temp.c_str());
    write_failed(path, "close failed", saved);
  }
  return temp;
}

void rename_into_place(const std::filesystem::path& temp, const std::filesystem::path& path) {
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    std::error_code ec;
    std::filesystem::remove_all(temp, ec);
    write_failed(path, "rename failed", saved);
  }
}

// Makes the renames in the folder durable.
void sync_folder(const std::filesystem::path& path) {
  if (const int dir = ::open(folder_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace

void check_input_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view kind) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int error = errno;
    if (error == ENOENT || error == ENOTDIR) refuse(Reason::not_found, kind, path, "file not found");
    refuse(Reason::unreadable, kind, path, std::string("cannot be examined: ") + std::strerror(error));
  }
  check_stat(st, path, max_bytes, kind);
  if (::access(path.c_str(), R_OK) != 0)
    refuse(Reason::unreadable, kind, path, std::string("unreadable: ") + std::strerror(errno));
}

std::string read_input_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view kind) {
  const int fd = open_checked(path, max_bytes, kind);
  std::string text;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      refuse(Reason::unreadable, kind, path, std::string("read failed: ") + std::strerror(saved));
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      ::close(fd);
      refuse(Reason::too_large, kind, path, "too large: grew past the limit of " + mib(max_bytes) + " while read");
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  StagedOutputs out;
  out.stage(path, bytes);
  out.commit();
}

StagedOutputs::~StagedOutputs() {
  for (const auto& [temp, target] : staged_) {
    std::error_code ec;
    std::filesystem::remove_all(temp, ec);
  }
}

void StagedOutputs::stage(const std::filesystem::path& path, std::string_view bytes) {
  staged_.emplace_back(write_temporary(path, bytes), path);
}

void StagedOutputs::commit() {
  while (!staged_.empty()) {
    const auto [temp, target] = staged_.front();
    staged_.erase(staged_.begin());
    rename_into_place(temp, target);
    sync_folder(target);
  }
}

std::vector<std::filesystem::path> remove_outputs(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::filesystem::path> stuck;
  for (const auto& p : paths) {
    if (::unlink(p.c_str()) != 0 && errno != ENOENT) stuck.push_back(p);
  }
  return stuck;
}

}  // namespace slalom::scene
