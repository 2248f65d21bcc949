#pragma once
// What built the running program and where it runs: recorded in every artifact and event.
//
// The git commit and dirty flag are captured at build time (GitInfo.cmake runs on every build and
// rewrites the generated file only when they change); compiler and flags at configure time. The
// executable's SHA-256 is computed from /proc/self/exe, i.e. the bytes actually running.

#include <filesystem>
#include <optional>
#include <string>

namespace fj::store {

struct BuildInfo {
  std::string git_commit;  // 40 hex digits, or "unknown" outside a git checkout
  bool git_dirty = true;   // tracked changes or untracked files at build time
  std::string compiler;    // e.g. "GNU 12.2.0"
  std::string flags;       // the C++ flags of the build, including the project's options
  std::string build_type;
  std::string source_dir;  // where the build was configured from (used to ask git for HEAD)
};

const BuildInfo& build_info();

std::string host_name();
std::filesystem::path executable_path();  // resolved /proc/self/exe, read once per process
std::string executable_text();            // the same as the log and the artifacts record it (Utf8.h)
// An artifact's recorded executable against its `started` event's: equal, or the event's path
// with the kernel's " (deleted)" (artifacts of builds before executable_path was read once,
// whose binary was rebuilt while they ran).
bool same_executable(const std::string& logged, const std::string& recorded);
const std::string& executable_sha256();   // cached after the first call

// HEAD and dirty state of a git work tree now, by running git; nullopt when git cannot tell.
struct GitState {
  std::string commit;
  bool dirty = false;
};
std::optional<GitState> git_state(const std::filesystem::path& source_dir);

// UTC time as ISO 8601 with milliseconds, e.g. 2024-05-01T12:00:00.123Z.
std::string utc_now_iso8601();

}  // namespace fj::store
