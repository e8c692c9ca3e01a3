#pragma once
// The whole content of a file, bytes as they are ("" if it cannot be opened), for the tests that
// inspect what a run wrote.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace episervo::test {

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace episervo::test
