#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace slalom::test {

// The whole file as bytes; empty when it cannot be read.
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace slalom::test
