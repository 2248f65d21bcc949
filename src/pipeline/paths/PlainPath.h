#pragma once
// The one rule of a plain path: non-empty and only [A-Za-z0-9_./-], so that it can be written
// into a gnuplot command or a make rule without quoting. A make target must also be canonical
// (no ".." component): make takes a/../b and b for two targets, and staleness would be decided
// twice for one file.

#include <filesystem>

namespace fj::pipeline {

bool is_plain_path(const std::filesystem::path& path);
// Plain, and no ".." component (the paths the plan writes into make rules).
bool is_plain_canonical_path(const std::filesystem::path& path);

}  // namespace fj::pipeline
