#pragma once
// What the suites that run the figure DAG with make share (tests/dag, tests/slurm): a temporary
// root with the smoke params, the make command that runs a goal on it, and what the run left:
// the event log, the store's content hashes, the jobs of the plan. The including target defines
// FJ_PROJECT_DIR, FJ_BUILD_DIR, FJ_SMOKE_PARAMS and FJ_PLAN_EXE (tests/CMakeLists.txt).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/RunExecutable.h"
#include "common/TempDir.h"
#include "store/Artifact.h"
#include "store/EventLog.h"

namespace fj::test_support {

namespace fs = std::filesystem;
using nlohmann::json;

using Cmd = RunResult;  // out: stdout and stderr

inline Cmd shell(const std::string& command) {
  return run_shell(command + " 2>&1");
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A folder with a params file, a results root and a figures folder, as the test's make sees it.
struct Root {
  fs::path dir;
  fs::path params() const { return dir / "smoke.yaml"; }
  fs::path results() const { return dir / "results"; }
  fs::path figures() const { return dir / "figures"; }
  fs::path log() const { return results() / "events.jsonl"; }
  fs::path manifests() const { return results() / "smoke" / "manifests"; }
  fs::path report() const { return results() / "smoke" / "report.md"; }
};

inline Root fresh_root(const TempDir& tmp) {
  Root r{tmp.path()};
  fs::copy_file(FJ_SMOKE_PARAMS, r.params(), fs::copy_options::overwrite_existing);
  return r;
}

// A recursive copy that keeps every file's modification time: make compares them (a manifest
// copied after its figure would look newer than it).
inline void copy_tree(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& e : fs::recursive_directory_iterator(from)) {
    const fs::path dst = to / fs::relative(e.path(), from);
    if (e.is_directory()) {
      fs::create_directories(dst);
    } else if (e.is_regular_file()) {
      fs::copy_file(e.path(), dst, fs::copy_options::overwrite_existing);
      fs::last_write_time(dst, fs::last_write_time(e.path()));
    }
  }
}

inline Root copy_root(const Root& from, const TempDir& tmp) {
  Root r{tmp.path()};
  fs::copy_file(from.params(), r.params(), fs::copy_options::overwrite_existing);
  fs::last_write_time(r.params(), fs::last_write_time(from.params()));
  copy_tree(from.results(), r.results());
  copy_tree(from.figures(), r.figures());
  return r;
}

inline std::string make_command(const Root& r, const std::string& goal,
                                const std::string& extra = "",
                                const std::string& preset = "smoke") {
  // The test may itself run under make (make test): its jobserver and flags stay out.
  std::string c =
      "env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u MAKEOVERRIDES make --no-print-directory -C ";
  c += quote(FJ_PROJECT_DIR);
  c += " " + goal;
  c += " PRESET=" + quote(preset);
  c += " PARAMS=" + quote(r.params().string());
  c += " RESULTS=" + quote(r.results().string());
  c += " FIGDIR=" + quote(r.figures().string());
  c += " BUILD_DIR=" + quote(FJ_BUILD_DIR);
  c += " NO_BUILD=1";
  if (!extra.empty()) c += " " + extra;
  return c;
}

inline Cmd make(const Root& r, const std::string& goal, const std::string& extra = "") {
  return shell(make_command(r, goal, extra));
}

// The log's events, read as the audit reads it (under its shared lock, so a poll while stages
// append never sees a line half written).
inline std::vector<json> events(const Root& r) {
  std::vector<json> out;
  bool torn = false;
  for (const auto& line : fj::store::EventLog(r.log()).read(&torn)) {
    if (!line.event) throw std::runtime_error(r.log().string() + ": line " +
                                              std::to_string(line.number) + " is not an event");
    out.push_back(*line.event);
  }
  if (torn) throw std::runtime_error(r.log().string() + ": torn last line");
  return out;
}

inline std::vector<json> since(const std::vector<json>& all, std::size_t n) {
  return {all.begin() + static_cast<std::ptrdiff_t>(std::min(n, all.size())), all.end()};
}

inline std::multiset<std::string> field_of(const std::vector<json>& evs, const std::string& type,
                                           const std::string& field) {
  std::multiset<std::string> out;
  for (const auto& e : evs)
    if (e.value("type", "") == type) out.insert(e.value(field, ""));
  return out;
}

// The products named by `rendered` events (fig2.png, fig2.pdf -> fig2; report.md -> report).
inline std::set<std::string> rendered_products(const std::vector<json>& evs) {
  std::set<std::string> out;
  for (const auto& f : field_of(evs, "rendered", "figure")) out.insert(fs::path(f).stem().string());
  return out;
}

struct Job {
  std::string stage, label;
};

// `plan --list`: key -> stage and label.
inline std::map<std::string, Job> plan_list(const Root& r) {
  const Cmd c = shell(quote(FJ_PLAN_EXE) + " --params " + quote(r.params().string()) +
                      " --preset smoke --root " + quote(r.results().string()) + " --figures " +
                      quote(r.figures().string()) + " --list");
  EXPECT_EQ(c.rc, 0) << c.out;
  std::map<std::string, Job> jobs;
  std::istringstream in(c.out);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string stage, key, label;
    w >> stage >> key;
    std::getline(w >> std::ws, label);
    EXPECT_EQ(key.size(), 64u) << line;
    jobs[key] = {stage, label};
  }
  return jobs;
}

inline std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file()) out.push_back(it->path());
  return out;
}

// key -> content hash of every artifact of the store (read and verified by the store API).
inline std::map<std::string, std::string> content_hashes(const Root& r) {
  std::map<std::string, std::string> out;
  for (const auto& f : files_under(r.results() / "store")) {
    if (f.extension() != ".h5") continue;
    try {
      out[f.stem().string()] = fj::store::read_artifact(f).provenance.content_hash;
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
  return out;
}

}  // namespace fj::test_support
