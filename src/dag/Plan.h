#pragma once
// The plan of a preset: every artifact the figures and the report need (one Job per artifact,
// named by its key, computed without running anything: pipeline/cli/StageKeys.h) and every product
// (a figure or the report, with the manifest of its inputs). `plan` turns it into make rules
// (MakeRules.h), a cost (Cost.h), reasons for staleness (Staleness.h) and the list of keys that
// garbage collection keeps (Collect.h). docs/dag.md explains the whole.

#include <filesystem>
#include <map>
#include <string>
#include <deque>
#include <vector>

#include "dag/Job.h"
#include "params/Params.h"
#include "pipeline/files/Manifest.h"

namespace fj::dag {

// Where things are, as the rules name them (relative to the project folder unless absolute).
struct PlanPaths {
  std::filesystem::path params;                // the preset file
  std::filesystem::path root = "results";      // the store and the log
  std::filesystem::path figures;               // rendered figures; default figures/<preset>
  std::filesystem::path scripts = "figures";   // the gnuplot scripts
  std::vector<std::string> sets;               // --set overrides of the preset (key=value)
};

struct Product {
  std::string name;                 // a product of the registry (src/products/): fig1 ... S8, report
  std::filesystem::path output;     // the file make builds (the PNG, or report.md)
  std::filesystem::path script;     // the gnuplot script; empty for the report
  pipeline::Manifest manifest;
};

struct Plan {
  std::string preset;
  std::size_t disks = 0;            // generate.N
  PlanPaths paths;
  std::vector<Job> jobs;            // in dependency order (inputs first), each key once
  // A deque: adding a product keeps the others where they are, so the manifest writer plan
  // hands out for one stays valid while the next is added.
  std::deque<Product> products;
  std::map<std::string, std::size_t> job_of_key;

  const Job& job(const std::string& key) const { return jobs.at(job_of_key.at(key)); }
  std::filesystem::path artifact(const Job& j) const;  // <root>/store/<stage>/<key>.h5
  std::filesystem::path manifest_file(const Product& p) const;  // <root>/<preset>/manifests/
  std::filesystem::path dag_file() const;                       // <root>/<preset>/dag.mk
};

// The plan of the params at paths.params (loaded strictly, with paths.sets). Throws
// params::ParamError for values the plan cannot use (a figure's mu not in compress.mu, a phi not
// on the save grid, a path outside the plain alphabet), naming the key.
Plan make_plan(const PlanPaths& paths);

// The --set list a job's stage runs with: the plan's own (the user's), then the job's, a key the
// job sets taking the place of the plan's (a chain's variant is defined by its value; a key is
// given once, as params::Params requires).
std::vector<std::string> stage_sets(const std::vector<std::string>& plan_sets,
                                    const std::vector<std::string>& job_sets);

// Paths written into dag.mk must be plain: [A-Za-z0-9_./-], no "..". Throws ParamError.
void require_plain_path(const std::filesystem::path& path, const std::string& what);

}  // namespace fj::dag
