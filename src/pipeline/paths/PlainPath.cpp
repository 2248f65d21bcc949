#include "pipeline/paths/PlainPath.h"

#include <string>

namespace fj::pipeline {

bool is_plain_path(const std::filesystem::path& path) {
  const std::string s = path.string();
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '/' || c == '-';
    if (!ok) return false;
  }
  return true;
}

bool is_plain_canonical_path(const std::filesystem::path& path) {
  if (!is_plain_path(path)) return false;
  for (const auto& part : path)
    if (part == "..") return false;
  return true;
}

}  // namespace fj::pipeline
