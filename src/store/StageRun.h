#pragma once
// The one object a stage's main() needs (docs/store.md, "Writing a stage"):
//
//   fj::store::StageRun run(root, "shear", /*algorithm_version=*/1, params, {state_key}, exec);
//   // the constructor has computed run.key() and run.output_path() and appended `started`
//   fj::store::Content out = compute(...);   // may throw
//   run.finish(out);                        // atomic write, then `finished`
//
// An exception that escapes before finish() is logged as `failed` by the destructor; fail()
// records an error explicitly. run_stage() wraps the pattern and returns the exit code.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "store/Artifact.h"
#include "store/Content.h"
#include "store/EventLog.h"

namespace fj::store {

// How a run was executed: recorded in the artifact and the `started` event, never in the key.
struct ExecutionSettings {
  int threads = 1;
  int verbosity = 0;
  YAML::Node extra;  // anything else (paths, launcher, ...), a map

  std::string yaml() const;
};

class StageRun {
 public:
  StageRun(std::filesystem::path root, std::string stage, int algorithm_version, YAML::Node params,
           std::vector<std::string> input_keys, ExecutionSettings execution = {});
  ~StageRun();
  StageRun(const StageRun&) = delete;
  StageRun& operator=(const StageRun&) = delete;

  const std::string& key() const { return key_; }
  const std::string& stage() const { return stage_; }
  const std::string& run_id() const { return run_; }
  const std::filesystem::path& output_path() const { return output_; }
  const std::filesystem::path& root() const { return root_; }
  const YAML::Node& params() const { return params_; }  // the resolved params in the key

  // Writes the artifact atomically, then appends `finished`; returns the content hash.
  std::string finish(const Content& content, const WriteOptions& options = {});
  // Appends `failed` with the error.
  void fail(const std::string& error);

 private:
  std::filesystem::path root_;
  std::string stage_;
  int algorithm_version_;
  YAML::Node params_;
  std::string params_yaml_;
  std::string key_text_;
  std::vector<std::string> input_keys_;
  ExecutionSettings execution_;
  std::string key_, run_;
  std::filesystem::path output_;
  EventLog log_;
  std::string start_time_;
  double start_seconds_ = 0.0;
  bool ended_ = false;
};

// Thrown by a stage that stops on purpose before it is done, its work kept in a checkpoint
// (store/Checkpoint.h), e.g. at its time limit: run_stage logs it as `failed` ("paused: ...")
// and returns kPausedExitCode; the same command run again goes on from the checkpoint.
class StagePaused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
inline constexpr int kPausedExitCode = 4;

// Runs `compute`, finishes the run with its content, and returns 0; on an exception appends
// `failed`, prints the error to stderr and returns 1 (kPausedExitCode for StagePaused).
int run_stage(StageRun& run, const std::function<Content()>& compute);

// Appends a `rendered` event for a figure file made from the artifacts `input_keys`.
nlohmann::json record_rendered(const std::filesystem::path& root,
                               const std::filesystem::path& figure,
                               const std::vector<std::string>& input_keys);

}  // namespace fj::store
