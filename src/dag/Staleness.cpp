#include "dag/Staleness.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "store/AtomicFile.h"
#include "store/EventLog.h"
#include "store/StorePaths.h"

namespace fj::dag {

namespace fs = std::filesystem;

namespace {

struct PastRun {
  std::string key, params_yaml;
  std::vector<std::string> inputs;
};

// Leaves of a params tree as "a.b.c" -> scalar text.
void flatten(const YAML::Node& n, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) flatten(kv.second, prefix.empty() ? kv.first.as<std::string>() : prefix + "." + kv.first.as<std::string>(), out);
  } else if (n.IsSequence()) {
    std::string s = "[";
    for (std::size_t i = 0; i < n.size(); ++i) s += (i ? ", " : "") + n[i].as<std::string>();
    out[prefix] = s + "]";
  } else if (n.IsScalar()) {
    out[prefix] = n.as<std::string>();
  }
}

std::map<std::string, std::string> leaves(const std::string& yaml) {
  std::map<std::string, std::string> out;
  flatten(YAML::Load(yaml), "", out);
  return out;
}

std::string short_key(const std::string& k) { return k.substr(0, 12); }

// The differences from the closest past run of the same stage (fewest differing params, then
// inputs), or "" when there is none.
std::string closest_difference(const Job& job, const std::vector<PastRun>& past) {
  const auto mine = leaves(job.params_yaml);
  std::size_t best_score = SIZE_MAX;
  std::string best;
  for (const PastRun& r : past) {
    const auto theirs = leaves(r.params_yaml);
    std::vector<std::string> diffs;
    std::set<std::string> names;
    for (const auto& [k, v] : mine) names.insert(k);
    for (const auto& [k, v] : theirs) names.insert(k);
    for (const auto& k : names) {
      const auto a = mine.find(k), b = theirs.find(k);
      const std::string va = a == mine.end() ? "(absent)" : a->second;
      const std::string vb = b == theirs.end() ? "(absent)" : b->second;
      if (va != vb) diffs.push_back(k + " = " + va + " here, " + vb + " there");
    }
    const bool same_inputs = r.inputs == job.inputs;
    const std::size_t score = diffs.size() * 2 + (same_inputs ? 0 : 1);
    if (score >= best_score) continue;
    best_score = score;
    std::ostringstream s;
    s << "closest existing " << job.stage << " artifact " << short_key(r.key) << ": ";
    if (diffs.empty()) {
      s << "same params, other inputs";
    } else {
      for (std::size_t i = 0; i < diffs.size() && i < 4; ++i) s << (i ? "; " : "") << diffs[i];
      if (diffs.size() > 4) s << "; and " << diffs.size() - 4 << " more";
      if (!same_inputs) s << "; other inputs";
    }
    best = s.str();
  }
  return best;
}

}  // namespace

std::vector<StaleTarget> explain(const Plan& plan) {
  // Past runs whose artifact is still in the store, by stage.
  std::map<std::string, std::vector<PastRun>> past;
  const fs::path log = store::log_path(plan.paths.root);
  if (fs::exists(log)) {
    std::set<std::string> seen;
    for (const auto& line : store::EventLog(log).read()) {
      if (!line.event) continue;
      const auto& e = *line.event;
      const std::string type = e.value("type", "");
      if (type == "started") {
        const std::string key = e.value("key", ""), stage = e.value("stage", "");
        if (!seen.insert(key).second || !fs::exists(store::artifact_path(plan.paths.root, stage, key)))
          continue;
        past[stage].push_back({key, e.value("parameters", ""),
                               e.value("input_keys", std::vector<std::string>{})});
      }
    }
  }

  std::vector<StaleTarget> out;
  std::set<std::string> stale;
  for (const Job& j : plan.jobs) {
    if (fs::exists(plan.artifact(j))) continue;
    stale.insert(j.key);
    StaleTarget t{plan.artifact(j).string(), j.label, {}};
    std::size_t stale_inputs = 0;
    for (const auto& k : j.inputs)
      if (stale.count(k)) {
        ++stale_inputs;
        if (stale_inputs <= 3) t.reasons.push_back("its input is stale: " + plan.job(k).label);
      }
    if (stale_inputs > 3) t.reasons.push_back("and " + std::to_string(stale_inputs - 3) + " more stale inputs");
    if (stale_inputs == 0) {
      t.reasons.push_back("not in the store: no run has made key " + short_key(j.key) + " yet");
      const std::string d = closest_difference(j, past[j.stage]);
      t.reasons.push_back(d.empty() ? "no " + j.stage + " artifact exists yet" : d);
    }
    out.push_back(std::move(t));
  }

  for (const Product& p : plan.products) {
    StaleTarget t{p.output.string(), p.name, {}};
    const fs::path manifest = plan.manifest_file(p);
    std::string on_disk;
    try {
      on_disk = store::read_file(manifest);
    } catch (const std::exception&) {
    }
    if (!fs::exists(p.output)) {
      t.reasons.push_back("not rendered yet");
    } else {
      const auto time = fs::last_write_time(p.output);
      if (on_disk != p.manifest.text())
        t.reasons.push_back("its inputs changed: plan will rewrite " + manifest.string());
      else if (fs::last_write_time(manifest) > time)
        t.reasons.push_back(manifest.string() + " changed after the last render");
      if (!p.script.empty() && fs::exists(p.script) && fs::last_write_time(p.script) > time)
        t.reasons.push_back("its script " + p.script.string() + " is newer");
      const fs::path style = plan.paths.scripts / "style.gp";
      if (!p.script.empty() && fs::exists(style) && fs::last_write_time(style) > time)
        t.reasons.push_back(style.string() + " is newer");
    }
    std::size_t stale_inputs = 0;
    for (const auto& k : p.manifest.all_keys()) stale_inputs += stale.count(k);
    if (stale_inputs > 0)
      t.reasons.push_back(std::to_string(stale_inputs) + " of its " +
                          std::to_string(p.manifest.all_keys().size()) + " inputs are stale");
    if (!t.reasons.empty()) out.push_back(std::move(t));
  }
  return out;
}

std::string explain_text(const Plan& plan) {
  const auto targets = explain(plan);
  std::ostringstream o;
  if (targets.empty()) {
    o << "preset " << plan.preset << ": nothing is stale (" << plan.jobs.size() << " artifacts, "
      << plan.products.size() << " products)\n";
    return o.str();
  }
  o << "preset " << plan.preset << ": " << targets.size() << " stale target(s)\n";
  for (const auto& t : targets) {
    o << t.label << "  (" << t.target << ")\n";
    for (const auto& r : t.reasons) o << "    - " << r << "\n";
  }
  return o.str();
}

}  // namespace fj::dag
