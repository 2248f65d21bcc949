#include "store/Audit.h"

#include <signal.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <map>
#include <set>

#include "store/Artifact.h"
#include "store/BuildInfo.h"
#include "store/CanonicalParams.h"
#include "store/Checkpoint.h"
#include "store/EventLog.h"
#include "store/Placement.h"
#include "store/ProvenanceCheck.h"
#include "store/Sha256.h"
#include "store/StoreIndex.h"
#include "store/StorePaths.h"

namespace fj::store {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The params line of a key text, i.e. the canonical parameters.
std::string params_of_key_text(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("params ", 0) == 0) return line.substr(7);
  return "";
}

bool pid_alive(std::int64_t pid) {
  return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

class Auditor {
 public:
  explicit Auditor(const AuditOptions& o) : opt_(o), executables_(o.bin_dir) {
    report_.log_lines = 0;
    lines_ = EventLog(log_path(opt_.root)).read(&torn_);
    index_ = StoreIndex::project(lines_);
    report_.log_lines = lines_.size();
    report_.log_head = index_.log_head();
    for (const auto& line : lines_) {
      if (!line.event) continue;
      const auto& e = *line.event;
      const std::string type = e.value("type", "");
      if (type == "started") started_by_key_[e.value("key", "")] = line.number;
      if (type == "rendered") rendered_[e.value("figure", "")] = line.number;
      if (type == "finished") last_finished_by_key_[e.value("key", "")] = line.number;
      if (type == "started") started_by_run_[e.value("run", "")] = line.number;
      if (type == "finished") finished_by_run_[e.value("run", "")] = line.number;
      if (type == "collected") collected_[e.value("key", "")] = line.number;
    }
  }

  void check_chain() {
    if (auto brk = fj::store::check_chain(lines_, torn_))
      add(Finding::error("log_chain", subject_line(brk->line), "chain broken at " + brk->problem));
  }

  void check_runs() {
    std::map<std::string, std::size_t> open;  // run -> line of its `started`
    for (const auto& line : lines_) {
      if (!line.event) continue;
      const auto& e = *line.event;
      const std::string type = e.value("type", ""), run = e.value("run", "");
      if (type == "started") {
        open[run] = line.number;
      } else if (type == "finished" || type == "failed") {
        if (open.erase(run) == 0)
          add(Finding::error("orphan_end", subject_line(line.number),
                    "a `" + type + "` event of run " + run + " that has no `started`"));
      } else if (type == "repaired") {
        add(Finding::warning("log_repaired", subject_line(line.number),
                    "audit --repair cut a torn last line of " +
                        std::to_string(e.value("removed_bytes", std::uint64_t{0})) +
                        " bytes here (its text is kept in this event)"));
      } else if (type != "rendered" && type != "collected") {
        add(Finding::error("unknown_event", subject_line(line.number), "unknown event type '" + type + "'"));
      }
    }
    for (const auto& [run, number] : open) {
      const auto& e = *lines_[number - 1].event;
      const Placement placement = Placement::from_json(e.value("slurm", json::object()));
      const std::string what =
          "stage " + e.value("stage", "?") + " key " + e.value("key", "?") + " (run " + run +
          ", pid " + std::to_string(e.value("pid", std::int64_t{0})) + " on " +
          e.value("host", "?") + (placement.under_slurm() ? ", " + placement.text() : "") + ")";
      const auto done = last_finished_by_key_.find(e.value("key", ""));
      if (e.value("host", "") == host_name() && pid_alive(e.value("pid", std::int64_t{0})))
        add(Finding::warning("running", subject_line(number), "started and still running: " + what));
      else if (done != last_finished_by_key_.end() && done->second > number)
        // A killed run that a later run of the same key completed (make figures, interrupted
        // and rerun): history, not damage.
        add(Finding::warning("interrupted_then_completed", subject_line(number),
                    "interrupted, and completed by the run finished at line " +
                        std::to_string(done->second) + ": " + what));
      else
        add(Finding::error("interrupted_run", subject_line(number),
                  "started but never finished or failed (an interrupted run): " + what));
    }
  }

  void check_store() {
    std::error_code ec;
    for (const auto& stage : fs::directory_iterator(store_dir(opt_.root), ec)) {
      if (!stage.is_directory()) {
        add(Finding::warning("unexpected_file", stage.path().string(), "not a stage folder"));
        continue;
      }
      for (const auto& entry : fs::directory_iterator(stage.path())) {
        const fs::path& p = entry.path();
        if (is_temporary_name(p)) {
          add(Finding::warning("temporary_file", p.string(),
                      "left by an interrupted write; the next write of that key removes it"));
        } else if (p.extension() == ".h5" && entry.is_symlink() && !entry.is_regular_file()) {
          add(Finding::error("artifact_symlink", p.string(), symlink_message(p)));
        } else if (p.extension() == ".h5" && entry.is_regular_file()) {
          const auto& c = check_artifact(p);
          for (const auto& f : c.findings) add(f);
          if (c.artifact)
            for (const auto& k : c.artifact->provenance.input_keys)
              if (!find_artifact(opt_.root, k))
                add(Finding::error("input_missing", p.string(), "its input " + k + " is missing"));
        } else {
          add(Finding::warning("unexpected_file", p.string(), "not an artifact"));
        }
      }
    }
  }

  // Temporaries outside the store's stage folders (the index, manifests, dag.mk, tables and
  // reports are written through a temporary): a crash or a full disk can leave one.
  void check_temporaries() {
    std::error_code ec;
    const fs::path store = store_dir(opt_.root);
    for (auto it = fs::recursive_directory_iterator(opt_.root, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it->path() == store) {
        it.disable_recursion_pending();  // check_store looks there
        continue;
      }
      if (it->path().filename().string().find(".tmp-") != std::string::npos)
        add(Finding::warning("temporary_file", it->path().string(),
                    "a temporary left by an interrupted or failed write (not by this audit); "
                    "nothing reads it: remove it"));
    }
  }

  // <root>/checkpoints (store/Checkpoint.h): a checkpoint whose artifact is published is left
  // over (its run removes it when it publishes; a copy put back, or a crash in between); a file
  // there that is not a checkpoint is not the pipeline's.
  void check_checkpoints() {
    const CheckpointFolder folder = list_checkpoints(opt_.root);
    const fs::path place = opt_.root / "checkpoints";
    if (folder.not_a_folder)
      add(Finding::warning("unexpected_file", place.string(),
                  "is " + *folder.not_a_folder + ", not the checkpoints folder: compress refuses "
                  "to start a run with checkpoints until it is moved away"));
    for (const auto& f : folder.foreign)
      add(Finding::warning("unexpected_file", f.string(),
                  "not a checkpoint (<root>/checkpoints/<stage>/<key>.h5): nothing reads it"));
    for (const auto& c : folder.checkpoints)
      if (find_artifact(opt_.root, c.key))
        add(Finding::warning("stale_checkpoint", c.file.string(),
                    "the artifact of its key is in the store, so nothing will resume from it; "
                    "`make gc` removes it"));
  }

  void check_finished_events() {
    for (const auto& [key, entry] : index_.entries()) {
      const fs::path p = opt_.root / entry.path;
      if (!fs::is_regular_file(p))
        add(Finding::error("artifact_missing", p.string(),
                  "the `finished` event at line " + std::to_string(entry.line) +
                      " records this artifact, but the file is gone"));
    }
  }

  void check_figures() {
    for (const auto& [figure, number] : rendered_) {
      for (const auto& f : figure_findings(number)) add(f);
    }
  }

  void check_index_file() {
    const fs::path p = index_path(opt_.root);
    if (!fs::exists(p)) return;
    try {
      if (StoreIndex::load_json(p) != index_.to_json())
        add(Finding::warning("index_stale", p.string(),
                    "differs from the projection of the log; run audit --rebuild-index"));
    } catch (const std::exception& e) {
      add(Finding::warning("index_stale", p.string(), std::string("unreadable: ") + e.what()));
    }
  }

  LineageNode figure_node(const fs::path& figure) {
    LineageNode node;
    node.kind = "figure";
    node.file = figure.string();
    std::size_t number = 0;
    for (const auto& [recorded, n] : rendered_) {
      std::error_code ec;
      if (fs::equivalent(resolve_figure(opt_.root, recorded), figure, ec)) number = n;
    }
    if (number == 0) {
      node.findings.push_back(Finding::error("figure_unrecorded", figure.string(),
                                    "no `rendered` event in the log records this figure"));
      return node;
    }
    const auto& e = *lines_[number - 1].event;
    node.made = "rendered at line " + std::to_string(number) + ", " + e.value("time", "?") +
                " on " + e.value("host", "?");
    node.code = "commit " + e.value("git_commit", "?");
    node.key = e.value("figure_sha256", "");
    node.findings = figure_findings(number);
    std::set<std::string> seen;
    for (const auto& k : e.value("input_keys", std::vector<std::string>{}))
      node.inputs.push_back(artifact_node(k, seen));
    return node;
  }

  LineageNode artifact_node_from_file(const fs::path& file) {
    const auto& c = check_artifact(file);
    std::set<std::string> seen;
    if (c.artifact) return artifact_node(c.artifact->provenance.key, seen, &file);
    LineageNode node;
    node.kind = "artifact";
    node.file = file.string();
    node.findings = c.findings;
    return node;
  }

  LineageNode artifact_node(const std::string& key, std::set<std::string>& seen,
                            const fs::path* file_hint = nullptr) {
    LineageNode node;
    node.kind = "artifact";
    node.key = key;
    if (!seen.insert(key).second) {
      node.repeated = true;
      return node;
    }
    std::optional<fs::path> file =
        file_hint ? std::optional<fs::path>(*file_hint) : find_artifact(opt_.root, key);
    std::vector<std::string> inputs;
    if (file) {
      node.file = file->string();
      const auto& c = check_artifact(*file);
      node.findings = c.findings;
      if (c.artifact) {
        const Provenance& p = c.artifact->provenance;
        node.stage = p.stage;
        node.parameters = params_of_key_text(p.key_text);
        node.code = "algorithm " + std::to_string(p.algorithm_version) + ", commit " +
                    p.git_commit + (p.git_dirty ? " (dirty)" : " (clean)") + ", executable " +
                    fs::path(p.executable).filename().string() + " sha256 " +
                    short_hash(p.executable_sha256);
        node.made = p.start_time + " .. " + p.end_time + " (" + std::to_string(p.wall_seconds) +
                    " s) on " + p.host + ", " + std::to_string(p.threads) + " thread(s)";
        if (p.placement.under_slurm()) node.made += ", " + p.placement.text();
        if (const auto* entry = index_.find(key))
          node.made += ", finished at line " + std::to_string(entry->line);
        inputs = p.input_keys;
      }
    } else {
      std::string msg = "no artifact with this key in " + store_dir(opt_.root).string();
      if (const auto* entry = index_.find(key))
        msg += " (its `finished` event is at line " + std::to_string(entry->line) + ")";
      node.findings.push_back(Finding::error("artifact_missing", key, msg));
      // The log still says what it was: show that, and keep walking.
      auto it = started_by_key_.find(key);
      if (it != started_by_key_.end()) {
        const auto& e = *lines_[it->second - 1].event;
        node.stage = e.value("stage", "");
        node.made = "from the log only: started at line " + std::to_string(it->second);
        node.code = "algorithm " + std::to_string(e.value("algorithm_version", 0)) + ", commit " +
                    e.value("git_commit", "?");
        try {
          node.parameters = canonical_params(YAML::Load(e.value("parameters", "")));
        } catch (const std::exception&) {
        }
        inputs = e.value("input_keys", std::vector<std::string>{});
      }
    }
    for (const auto& k : inputs) node.inputs.push_back(artifact_node(k, seen));
    return node;
  }

  void add(Finding f) { report_.findings.push_back(std::move(f)); }

  void collect(const LineageNode& node) {
    for (const auto& f : node.findings) add(f);
    for (const auto& in : node.inputs) collect(in);
  }

  AuditReport& report() { return report_; }

 private:
  struct ArtifactCheck {
    std::optional<Artifact> artifact;
    std::vector<Finding> findings;
  };

  static std::string symlink_message(const fs::path& file) {
    std::error_code ec;
    return "a symbolic link to " + fs::read_symlink(file, ec).string() +
           ", not an artifact file (the store holds files, never links)";
  }

  std::optional<LoggedEvent> event_at(std::size_t number) const {
    return LoggedEvent{&*lines_[number - 1].event, number};
  }

  std::string subject_line(std::size_t number) const {
    return log_path(opt_.root).string() + ":" + std::to_string(number);
  }

  const ArtifactCheck& check_artifact(const fs::path& file) {
    auto it = artifacts_.find(file.string());
    if (it != artifacts_.end()) return it->second;
    ArtifactCheck& c = artifacts_[file.string()];
    ++report_.artifacts_checked;
    const std::string s = file.string();
    // lstat: an artifact replaced by a link verifies through it, but the store holds files.
    if (fs::is_symlink(file)) c.findings.push_back(Finding::error("artifact_symlink", s, symlink_message(file)));
    try {
      c.artifact = load_artifact(file);
    } catch (const std::exception& e) {
      c.findings.push_back(Finding::error("artifact_invalid", s, e.what()));
      return c;
    }
    const Provenance& p = c.artifact->provenance;
    for (const auto& problem : verify_artifact(*c.artifact)) {
      const bool hash = problem.rfind("content hash mismatch", 0) == 0 ||
                        problem.find("after the HDF5 end of file") != std::string::npos;
      c.findings.push_back(Finding::error(hash ? "artifact_modified" : "artifact_invalid", s, problem));
    }
    if (file.parent_path().filename() != p.stage)
      c.findings.push_back(Finding::error(
          "artifact_invalid", s,
          "in folder " + file.parent_path().filename().string() + " but made by stage " + p.stage));
    const IndexEntry* entry = index_.find(p.key);
    if (entry == nullptr) {
      c.findings.push_back(Finding::error("artifact_unlogged", s,
                                 "no `finished` event in the log made this artifact (copied in "
                                 "by hand, or its event was lost)"));
    } else {
      if (entry->content_hash != p.content_hash)
        c.findings.push_back(Finding::error(
            "artifact_differs_from_log", s,
            "its content hash " + short_hash(p.content_hash) + " is not the one recorded at line " +
                std::to_string(entry->line) + " (" + short_hash(entry->content_hash) + ")"));
      if (entry->content_hashes.size() > 1)
        c.findings.push_back(Finding::warning("not_reproducible", s,
                                     "its key was made " +
                                         std::to_string(entry->content_hashes.size()) +
                                         " times with different content"));
    }
    if (entry != nullptr) {
      const auto started = started_by_run_.find(p.run);
      const auto finished = finished_by_run_.find(p.run);
      for (auto& f : provenance_against_run(
               p, s, started == started_by_run_.end() ? std::nullopt : event_at(started->second),
               finished == finished_by_run_.end() ? std::nullopt : event_at(finished->second)))
        c.findings.push_back(std::move(f));
    }
    if (opt_.head_commit && p.git_commit != *opt_.head_commit)
      c.findings.push_back(Finding::warning(
          "other_commit", s, "made by commit " + p.git_commit + ", HEAD is " + *opt_.head_commit));
    if (p.git_dirty)
      c.findings.push_back(
          Finding::warning("dirty_tree", s,
                  "made from a work tree with uncommitted changes (commit " + p.git_commit + ")"));
    if (auto f = executables_.check(p, s)) c.findings.push_back(std::move(*f));
    return c;
  }

  std::vector<Finding> figure_findings(std::size_t number) {
    std::vector<Finding> out;
    const auto& e = *lines_[number - 1].event;
    const fs::path figure = resolve_figure(opt_.root, e.value("figure", ""));
    const std::string s = figure.string();
    if (!fs::is_regular_file(figure)) {
      out.push_back(Finding::error("figure_missing", s,
                          "rendered at line " + std::to_string(number) + " but the file is gone"));
    } else {
      const std::string recorded = e.value("figure_sha256", "");
      std::string actual;
      try {
        actual = Sha256::of_file(figure);
      } catch (const std::exception& ex) {
        actual = ex.what();
      }
      if (actual != recorded)
        out.push_back(Finding::error("figure_modified", s,
                            "its SHA-256 " + short_hash(actual) + " is not the " +
                                short_hash(recorded) + " recorded when it was rendered (line " +
                                std::to_string(number) + ")"));
    }
    for (const auto& k : e.value("input_keys", std::vector<std::string>{}))
      if (!find_artifact(opt_.root, k)) {
        const auto c = collected_.find(k);
        if (c != collected_.end())
          out.push_back(Finding::warning("input_collected", s,
                                "its input " + k + " was removed by gc (line " +
                                    std::to_string(c->second) + "); re-render to rebuild it"));
        else
          out.push_back(Finding::error("input_missing", s, "its input " + k + " is missing"));
      }
    return out;
  }

  AuditOptions opt_;
  AuditReport report_;
  std::vector<EventLog::Line> lines_;
  bool torn_ = false;
  StoreIndex index_;
  std::map<std::string, std::size_t> started_by_key_;  // key -> line of its latest `started`
  std::map<std::string, std::size_t> rendered_;        // figure -> line of its latest `rendered`
  std::map<std::string, std::size_t> last_finished_by_key_;  // key -> line of its latest `finished`
  std::map<std::string, std::size_t> collected_;             // key -> line of its `collected`
  std::map<std::string, std::size_t> started_by_run_;        // run -> line of its `started`
  std::map<std::string, std::size_t> finished_by_run_;       // run -> line of its `finished`
  std::map<std::string, ArtifactCheck> artifacts_;
  ExecutableCheck executables_;
};

}  // namespace

AuditReport audit_all(const AuditOptions& options) {
  Auditor a(options);
  a.check_chain();
  a.check_runs();
  a.check_store();
  a.check_temporaries();
  a.check_checkpoints();
  a.check_finished_events();
  a.check_figures();
  a.check_index_file();
  return std::move(a.report());
}

AuditReport audit_target(const AuditOptions& options, const std::string& target) {
  Auditor a(options);
  a.check_chain();
  const fs::path p(target);
  LineageNode node;
  if (fs::is_regular_file(p)) {
    std::error_code ec;
    const bool is_artifact = p.extension() == ".h5" || p.extension() == ".hdf5";
    node = is_artifact ? a.artifact_node_from_file(p) : a.figure_node(p);
  } else if (is_sha256_hex(target)) {
    std::set<std::string> seen;
    node = a.artifact_node(target, seen);
  } else {
    throw AuditInputError("no such file, and not a key: " + target);
  }
  const std::size_t before = a.report().findings.size();
  a.collect(node);
  a.report().lineage_findings = a.report().findings.size() - before;
  a.report().lineage = std::move(node);
  return std::move(a.report());
}

}  // namespace fj::store
