#include "store/StageRun.h"

#include <unistd.h>

#include <chrono>
#include <exception>
#include <iostream>
#include <random>
#include <stdexcept>

#include "store/BuildInfo.h"
#include "store/CanonicalParams.h"
#include "store/ProvenanceHash.h"
#include "store/Sha256.h"
#include "store/StorePaths.h"
#include "store/Utf8.h"

namespace fj::store {
namespace fs = std::filesystem;
namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string new_run_id() {
  std::random_device rd;
  std::string seed = host_name() + " " + utc_now_iso8601() + " " + std::to_string(getpid());
  for (int k = 0; k < 4; ++k) seed.append(" ").append(std::to_string(rd()));
  return Sha256::of(seed).substr(0, 32);
}

}  // namespace

std::string ExecutionSettings::yaml() const {
  YAML::Node n = extra ? YAML::Clone(extra) : YAML::Node(YAML::NodeType::Map);
  n["threads"] = threads;
  n["verbosity"] = verbosity;
  YAML::Emitter out;
  out << n;
  return utf8_escaped(std::string(out.c_str()) + "\n");  // paths may hold any byte (Utf8.h)
}

StageRun::StageRun(fs::path root, std::string stage, int algorithm_version, YAML::Node params,
                   std::vector<std::string> input_keys, ExecutionSettings execution)
    : root_(std::move(root)),
      stage_(std::move(stage)),
      algorithm_version_(algorithm_version),
      input_keys_(std::move(input_keys)),
      execution_(std::move(execution)),
      log_(log_path(root_)) {
  if (stage_.empty() || stage_.find_first_of("/\\ ") != std::string::npos)
    throw std::invalid_argument("stage name must be one plain word: '" + stage_ + "'");
  for (const auto& k : input_keys_)
    if (!is_sha256_hex(k)) throw std::invalid_argument("input key is not a key: '" + k + "'");
  params_ = YAML::Clone(params);
  params_yaml_ = params_yaml(params);
  key_text_ = key_text(stage_, algorithm_version_, params, input_keys_);
  key_ = Sha256::of(key_text_);
  run_ = new_run_id();
  output_ = artifact_path(root_, stage_, key_);
  start_time_ = utc_now_iso8601();
  start_seconds_ = now_seconds();
  log_.append(events::started(run_, stage_, key_, algorithm_version_, input_keys_, params_yaml_,
                              execution_.yaml()));
}

StageRun::~StageRun() {
  if (ended_) return;
  try {
    fail(std::uncaught_exceptions() > 0 ? "exception escaped the stage before finish()"
                                        : "the stage ended without finish() or fail()");
  } catch (...) {
    // A destructor must not throw; the missing end is reported by the audit as interrupted.
  }
}

std::string StageRun::finish(const Content& content, const WriteOptions& options) {
  if (ended_) throw std::logic_error("StageRun: finish after the run ended");
  const auto& b = build_info();
  Provenance p;
  p.key = key_;
  p.stage = stage_;
  p.algorithm_version = algorithm_version_;
  p.parameters = params_yaml_;
  p.key_text = key_text_;
  p.input_keys = input_keys_;
  p.run = run_;
  p.git_commit = b.git_commit;
  p.git_dirty = b.git_dirty;
  p.compiler = b.compiler;
  p.flags = b.flags;
  p.build_type = b.build_type;
  p.threads = execution_.threads;
  p.execution = execution_.yaml();
  p.host = host_name();
  p.placement = current_placement();
  p.start_time = start_time_;
  p.end_time = utc_now_iso8601();
  p.wall_seconds = now_seconds() - start_seconds_;
  p.executable = executable_text();
  p.executable_sha256 = executable_sha256();
  require_finite(content);  // before anything is published
  const std::string hash = write_artifact(output_, content, p, options);
  const std::string rel = output_.lexically_relative(root_).string();
  ended_ = true;  // the artifact exists; a failure to log it is reported by the audit
  log_.append(events::finished(run_, stage_, key_, rel, hash, p.wall_seconds, provenance_hash(p)));
  return hash;
}

void StageRun::fail(const std::string& error) {
  if (ended_) throw std::logic_error("StageRun: fail after the run ended");
  ended_ = true;
  log_.append(events::failed(run_, stage_, key_, error));
}

int run_stage(StageRun& run, const std::function<Content()>& compute) {
  try {
    run.finish(compute());
    return 0;
  } catch (const StagePaused& e) {
    std::cerr << "stage paused: " << e.what() << "\n";
    try {
      run.fail(std::string("paused: ") + e.what());
    } catch (const std::exception& e2) {
      std::cerr << "and could not log the pause: " << e2.what() << "\n";
    }
    return kPausedExitCode;
  } catch (const std::exception& e) {
    std::cerr << "stage failed: " << e.what() << "\n";
    try {
      run.fail(e.what());
    } catch (const std::exception& e2) {
      std::cerr << "and could not log the failure: " << e2.what() << "\n";
    }
    return 1;
  }
}

nlohmann::json record_rendered(const fs::path& root, const fs::path& figure,
                               const std::vector<std::string>& input_keys) {
  for (const auto& k : input_keys)
    if (!is_sha256_hex(k)) throw std::invalid_argument("input key is not a key: '" + k + "'");
  const std::string hash = Sha256::of_file(figure);
  return EventLog(log_path(root))
      .append(events::rendered(figure_record_path(root, figure), hash, input_keys));
}

}  // namespace fj::store
