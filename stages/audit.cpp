// audit: proves where a figure or an artifact came from, and checks the whole store and log.
//
//   audit FIGURE_OR_ARTIFACT_OR_KEY   the lineage tree back to the params and commits
//   audit --all                       every artifact, figure and log line
//   audit --rebuild-index             rewrite <root>/index.json from the log alone
//   audit --repair                    cut a torn last line of the log (a full disk, a crash),
//                                     recorded as a `repaired` event (docs/store.md)
//
// Exit status: 0 nothing wrong (warnings allowed), 1 something wrong or a runtime failure,
// 2 bad input.

#include "store/Audit.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "store/BuildInfo.h"
#include "store/EventLog.h"
#include "store/StoreIndex.h"
#include "store/StorePaths.h"

namespace fs = std::filesystem;
using namespace fj::store;

int main(int argc, char** argv) {
  CLI::App app{
      "Audit the artifact store and the event log: re-hash every artifact and figure, check the "
      "log's hash chain and that log and store agree, and print the lineage of a figure or an "
      "artifact back to its parameters and code. Exit 0 when nothing is wrong (warnings "
      "allowed), 1 when something is wrong, 2 on bad input."};
  std::string target;
  bool all = false, as_json = false, rebuild = false, repair = false;
  std::string root = "results";
  std::string bin_dir = executable_path().parent_path().string();
  std::string head, source = build_info().source_dir;
  app.add_option("target", target, "a figure file, an artifact file (.h5) or a key");
  app.add_flag("--all", all, "check the whole store and the whole log");
  app.add_flag("--json", as_json, "machine-readable output (JSON) instead of text");
  app.add_flag("--rebuild-index", rebuild, "rebuild <root>/index.json from the event log alone");
  app.add_flag("--repair", repair,
               "cut a torn last line of the event log (left by a full disk or a crash) and "
               "record that in a `repaired` event holding the removed bytes");
  app.add_option("--root", root, "the results folder")->capture_default_str();
  app.add_option("--bin", bin_dir,
                 "folder of the current build's executables, to compare executable hashes")
      ->capture_default_str();
  app.add_option("--head", head,
                 "the commit artifacts should come from (default: HEAD of --source, else the "
                 "commit this audit was built from)");
  app.add_option("--source", source, "the git work tree whose HEAD is compared")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  if (target.empty() && !all && !rebuild && !repair) {
    std::cerr << "audit: give a figure, artifact or key, or --all, --rebuild-index or --repair\n"
              << app.help();
    return 2;
  }
  if (!fs::is_directory(root)) {
    std::cerr << "audit: no results folder " << root << "\n";
    return 2;
  }

  try {
    if (repair) {
      const auto done = EventLog(log_path(root)).repair_torn_tail();
      if (done)
        std::cout << "audit: repaired " << log_path(root).string() << ": cut a torn last line of "
                  << (*done)["removed_bytes"] << " bytes at byte " << (*done)["truncated_at"]
                  << ", recorded at line " << (*done)["seq"] << "\n";
      else
        std::cout << "audit: " << log_path(root).string() << " ends with a whole line; nothing "
                  << "to repair\n";
      if (target.empty() && !all && !rebuild) return 0;
    }
    if (rebuild) {
      const StoreIndex index = rebuild_index(root);
      std::cout << "audit: rebuilt " << index_path(root).string() << " from " << index.log_lines()
                << " log lines: " << index.entries().size() << " keys\n";
      if (target.empty() && !all) return 0;
    }
    AuditOptions options;
    options.root = root;
    options.bin_dir = bin_dir;
    if (!head.empty()) {
      options.head_commit = head;
    } else if (auto git = git_state(source)) {
      options.head_commit = git->commit;
    } else if (build_info().git_commit != "unknown") {
      options.head_commit = build_info().git_commit;
    }
    AuditReport report = all ? audit_all(options) : audit_target(options, target);
    if (all && !target.empty()) {  // both: the lineage as well as the whole store
      AuditReport lineage = audit_target(options, target);
      report.lineage = std::move(lineage.lineage);
    }
    if (as_json)
      std::cout << report.to_json().dump(2) << "\n";
    else
      std::cout << report.to_text();
    return report.ok() ? 0 : 1;
  } catch (const AuditInputError& e) {
    std::cerr << "audit: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "audit: " << e.what() << "\n";
    return 1;
  }
}
