#pragma once
// Shared helpers of the store tests: a temporary folder, running the audit and the helper
// writer, a random state, flipping a byte inside a dataset.

#include "common/Files.h"
#include "common/TempDir.h"
#include <gtest/gtest.h>
#include <hdf5.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "dem/SystemState.h"
#include "store/Content.h"
#include "store/Sha256.h"
#include "store/StageRun.h"
#include "store/StateIO.h"

namespace fj::store::test {

namespace fs = std::filesystem;

using fj::test_support::quote;
using fj::test_support::TempDir;

struct RunResult {
  int rc;
  std::string out;
};

// Runs a command line through the shell; `out` holds its stdout (stderr too when merge).
inline RunResult run(const std::string& cmd, bool merge = true) {
  FILE* p = popen((cmd + (merge ? " 2>&1" : " 2>/dev/null")).c_str(), "r");
  if (p == nullptr) return {-1, ""};
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline RunResult audit(const fs::path& root, const std::string& args, bool merge = true) {
  return run(std::string(FJ_AUDIT_EXE) + " --root " + quote(root.string()) + " " + args, merge);
}

inline nlohmann::json audit_json(const fs::path& root, const std::string& args, int* rc = nullptr) {
  const auto r = audit(root, args + " --json", false);
  if (rc) *rc = r.rc;
  return nlohmann::json::parse(r.out);
}

// Findings of one check in an audit JSON report.
inline std::vector<nlohmann::json> findings(const nlohmann::json& report,
                                            const std::string& check) {
  std::vector<nlohmann::json> out;
  for (const auto& f : report["findings"])
    if (f["check"] == check) out.push_back(f);
  return out;
}

inline dem::SystemState random_state(std::size_t n, std::size_t contacts, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  dem::SystemState s = {};
  for (std::size_t k = 0; k < n; ++k) {
    s.particles.add(u(rng), u(rng), k % 2 ? 1.0 : 1.0 / 1.4);
    s.particles.px.back() = u(rng) * 1e-7;
    s.particles.py.back() = u(rng);
    s.particles.spin.back() = u(rng) * 1e-3;
  }
  if (n > 3) {  // values whose bits a lossy path would change
    s.particles.px[0] = -0.0;
    s.particles.px[1] = 4.9e-324;
    s.particles.px[2] = 0.1;
    s.particles.py[3] = 1.0 / 3.0;
  }
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(n - 2));
  for (std::size_t k = 0; k < contacts; ++k) {
    const std::uint32_t i = pick(rng);
    s.contacts.push_back({i, i + 1, u(rng) * 1e-4});
  }
  s.box.L = 37.123456789;
  s.box.strain = 1.2345e-7;
  s.dt = 0.05;
  s.time_origin = 12.5;
  s.step = 123456789012345ull;
  return s;
}

inline Content state_content(std::size_t n, std::size_t contacts, unsigned seed) {
  Content c;
  put_state(c, random_state(n, contacts, seed), "");
  return c;
}

// Runs a stage that writes a random state, returns its key.
inline std::string make_artifact(const fs::path& root, const std::string& stage,
                                 const std::string& params_yaml,
                                 const std::vector<std::string>& inputs = {}, unsigned seed = 1) {
  StageRun run(root, stage, 1, YAML::Load(params_yaml), inputs);
  run.finish(state_content(16, 8, seed));
  return run.key();
}

// File offset of a dataset's data (contiguous layout).
inline haddr_t dataset_offset(const fs::path& file, const std::string& dataset) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const haddr_t off = H5Dget_offset(d);
  H5Dclose(d);
  H5Fclose(f);
  return off;
}

inline void flip_byte(const fs::path& file, std::uint64_t offset) {
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  io.seekg(static_cast<std::streamoff>(offset));
  char c = 0;
  io.read(&c, 1);
  c = static_cast<char>(c ^ 0x10);
  io.seekp(static_cast<std::streamoff>(offset));
  io.write(&c, 1);
  if (!io) throw std::runtime_error("flip_byte failed on " + file.string());
}

using fj::test_support::read_lines;

inline void write_lines(const fs::path& file, const std::vector<std::string>& lines) {
  std::ofstream out(file, std::ios::trunc | std::ios::binary);
  for (const auto& l : lines) out << l << "\n";
}

// Rewrites every event of the log through `edit` and chains the lines again (seq, prev), as a
// log written that way from the start would be.
inline void rewrite_log(const fs::path& file, const std::function<void(nlohmann::json&)>& edit) {
  std::vector<std::string> out;
  std::string prev(64, '0');
  std::uint64_t seq = 0;
  for (const auto& line : read_lines(file)) {
    nlohmann::json e = nlohmann::json::parse(line);
    edit(e);
    e["seq"] = ++seq;
    e["prev"] = prev;
    out.push_back(e.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    prev = Sha256::of(out.back());
  }
  write_lines(file, out);
}

inline void write_file(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::trunc | std::ios::binary);
  out << bytes;
}

}  // namespace fj::store::test
