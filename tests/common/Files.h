#pragma once
// Reading small text files in tests (event logs, tables).

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fj::test_support {

// Every line of `file`, without newlines; none when it cannot be read.
inline std::vector<std::string> read_lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

}  // namespace fj::test_support
