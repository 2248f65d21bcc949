#include "store/BuildInfo.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>

#include "store/BuildConfig.h"  // generated at configure time
#include "store/Sha256.h"
#include "store/Utf8.h"

namespace fj::store {

// Defined in the generated GitInfo.cpp.
extern const char* const kGitCommit;
extern const bool kGitDirty;

const BuildInfo& build_info() {
  static const BuildInfo info{
      kGitCommit, kGitDirty,  std::string(kCompilerId) + " (" + __VERSION__ + ")",
      kCxxFlags,  kBuildType, kSourceDir};
  return info;
}

std::string host_name() {
  std::array<char, 256> buf{};
  if (gethostname(buf.data(), buf.size() - 1) != 0) return "unknown";
  return utf8_escaped(buf.data());
}

std::filesystem::path executable_path() {
  // Read once, at the run's start (its `started` event): a binary rebuilt while the stage runs
  // would read back as "<path> (deleted)" at the end and disagree with the log.
  static const std::filesystem::path path = [] {
    std::error_code ec;
    auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path("/proc/self/exe") : p;
  }();
  return path;
}

std::string executable_text() { return utf8_escaped(executable_path().string()); }

bool same_executable(const std::string& logged, const std::string& recorded) {
  static const std::string kDeleted = " (deleted)";
  return recorded == logged || recorded == logged + kDeleted;
}

const std::string& executable_sha256() {
  // /proc/self/exe, not the resolved path: the running image even if the file was replaced.
  static const std::string hash = Sha256::of_file("/proc/self/exe");
  return hash;
}

namespace {

// Runs a shell command and returns its stdout and exit status.
std::optional<std::string> run_capture(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return std::nullopt;
  std::string out;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return out;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::optional<GitState> git_state(const std::filesystem::path& source_dir) {
  const std::string git = "git -C " + shell_quote(source_dir.string()) + " ";
  auto head = run_capture(git + "rev-parse HEAD 2>/dev/null");
  if (!head) return std::nullopt;
  while (!head->empty() && (head->back() == '\n' || head->back() == '\r')) head->pop_back();
  auto status = run_capture(git + "status --porcelain 2>/dev/null");
  return GitState{*head, !status || !status->empty()};
}

std::string utc_now_iso8601() {
  const auto now = std::chrono::system_clock::now();
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return buf;
}

}  // namespace fj::store
