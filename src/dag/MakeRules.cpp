#include "dag/MakeRules.h"

#include <sstream>

namespace fj::dag {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += " " + x;
  return s;
}

}  // namespace

std::string make_rules(const Plan& plan) {
  std::ostringstream o;
  const std::string params = plan.paths.params.string(), root = plan.paths.root.string();
  o << "# Written by plan from " << params << " (preset " << plan.preset
    << "): do not edit; docs/dag.md.\n";
  o << "DAG_PRESET := " << plan.preset << "\n";
  o << "DAG_FIGURES :=";
  for (const Product& p : plan.products)
    if (!p.script.empty()) o << " " << p.output.string();
  o << "\nDAG_REPORT :=";
  for (const Product& p : plan.products)
    if (p.script.empty()) o << " " << p.output.string();
  o << "\nDAG_ARTIFACTS :=";
  for (const Job& j : plan.jobs) o << " " << plan.artifact(j).string();
  o << "\n\n";

  for (const Job& j : plan.jobs) {
    const std::string target = plan.artifact(j).string();
    o << target << ":";
    if (!j.inputs.empty()) {
      o << " |";
      for (const auto& k : j.inputs) o << " " << plan.artifact(plan.job(k)).string();
    }
    o << "\n\t@echo '[dag] " << j.label << "'\n";
    o << "\t$(LAUNCH) $(BIN)/" << j.stage << " --params " << params << " --root " << root
      << " --threads $(STAGE_THREADS)";
    for (const auto& s : stage_sets(plan.paths.sets, j.sets)) o << " --set " << s;
    o << join(j.args) << " >/dev/null\n";
    // A stage that wrote another key than plan computed is a bug in StageKeys; say so.
    o << "\t@test -f $@ || { echo 'dag: " << j.stage << " did not write $@ (plan and stage "
      << "disagree on the key)' >&2; exit 1; }\n\n";
  }

  for (const Product& p : plan.products) {
    const std::string manifest = plan.manifest_file(p).string();
    o << p.output.string() << ": " << manifest;
    if (!p.script.empty())
      o << " " << p.script.string() << " " << (plan.paths.scripts / "style.gp").string();
    o << " |";
    for (const auto& k : p.manifest.all_keys()) o << " " << plan.artifact(plan.job(k)).string();
    o << "\n\t@echo '[dag] " << p.name << "'\n";
    if (!p.script.empty())
      o << "\t$(LAUNCH) $(BIN)/render --manifest " << manifest << " --script " << p.script.string()
        << " --out-dir " << plan.paths.figures.string() << " --root " << root << " >/dev/null\n\n";
    else
      // The tables beside the figures' data tables: a gallery commits them all (docs/figures.md).
      o << "\t$(LAUNCH) $(BIN)/report --manifest " << manifest << " --out " << p.output.string()
        << " --root " << root << " --tables-dir " << (plan.paths.figures / "data" / "report").string()
        << " >/dev/null\n\n";
  }
  return o.str();
}

}  // namespace fj::dag
