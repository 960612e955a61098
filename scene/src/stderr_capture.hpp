#pragma once

// scene-private: what a library prints to stderr (OctoMap's "ERROR: ..." lines) while we call it, kept
// for our message instead of reaching the user raw. Redirects file descriptor 2 for its lifetime; one at
// a time (a mutex), as the descriptor is the process's.

#include <cstdio>
#include <mutex>
#include <string>
#include <unistd.h>

namespace slalom::scene {

class StderrCapture {
 public:
  StderrCapture() : lock_(mutex()) {
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = file_ ? ::dup(2) : -1;
    if (saved_ >= 0) ::dup2(::fileno(file_), 2);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;
  ~StderrCapture() { finish(); }

  // Restores stderr; what was printed, one line, newlines turned into "; ", at most 500 bytes.
  std::string finish() {
    if (saved_ < 0) return {};
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
    std::string text;
    std::rewind(file_);
    char buf[512];
    const std::size_t n = std::fread(buf, 1, sizeof buf, file_);
    std::fclose(file_);
    file_ = nullptr;
    for (std::size_t i = 0; i < n; ++i) {
      if (buf[i] == '\n') {
        if (i + 1 < n) text += "; ";
      } else if (buf[i] != '\r') {
        text += buf[i];
      }
    }
    return text;
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

}  // namespace slalom::scene
