#include "pipeline/cli/StageCli.h"

#include <omp.h>

#include <cstdio>
#include <iostream>

#include "pipeline/cli/ContactLawParams.h"
#include "pipeline/cli/NumberOption.h"
#include "pipeline/paths/OutPath.h"
#include "pipeline/cli/StageKeys.h"
#include "store/StorePaths.h"

namespace fj::pipeline {

namespace fs = std::filesystem;

void add_common_options(CLI::App& app, StageOptions& o) {
  app.add_option("--params", o.params_file, "params file (YAML), e.g. params/smoke.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--set", o.sets, "override one parameter, key=value (repeatable)");
  app.add_option("--root", o.root, "results folder holding the store and the event log")
      ->capture_default_str();
  app.add_option("--threads", o.threads, "OpenMP threads (0: every core); never changes results")
      ->check(integer_in({0, 1024, true, true}))
      ->capture_default_str();
  app.add_option("--out", o.out,
                 "also copy the artifact to this path: a new file, or an artifact of the same key");
}

params::Params load_params(const StageOptions& o, const params::Schema& schema) {
  params::Params p = params::Params::load(o.params_file, o.sets, schema);
  for (const std::string& w : p.warnings()) std::cerr << "warning: " << w << "\n";
  return p;
}

int threads_used(const StageOptions& o) { return o.threads > 0 ? o.threads : omp_get_max_threads(); }

store::ExecutionSettings execution(const StageOptions& o) {
  store::ExecutionSettings e;
  e.threads = threads_used(o);
  e.extra = YAML::Node(YAML::NodeType::Map);
  e.extra["params_file"] = o.params_file;
  e.extra["root"] = o.root;
  if (!o.out.empty()) e.extra["out"] = o.out;
  return e;
}

dem::ContactLaw contact_law(const params::Params& p, double mu) {
  return contact_law_from([&](const std::string& k) { return p.real(k); },
                          [&](const std::string& k) { return p.text(k); }, mu);
}

dem::IntegratorSettings integrator(const params::Params& p, const StageOptions& o) {
  return {p.real("integrator.dt"), p.real("integrator.skin"), o.threads};
}

int stage_main(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return body();
  } catch (const params::ParamError& e) {
    std::cerr << app.get_name() << ": bad params:\n" << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n";
    return 2;
  } catch (const store::ArtifactError& e) {
    std::cerr << app.get_name() << ": input refused: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n";
    return 1;
  }
}

int finish_stage(store::StageRun& run, const StageOptions& o, const params::Params& p,
                 const std::function<store::Content()>& compute) {
  return finish_stage_without_params(run, o, [&] {
    store::Content content = compute();
    if (const std::vector<std::string> unkeyed = unkeyed_reads(p, run.params()); !unkeyed.empty()) {
      std::string names;
      for (const std::string& k : unkeyed) names += (names.empty() ? "" : ", ") + k;
      throw std::logic_error(run.stage() + " read params that are not in its key: " +
                             names + " (add them to the stage's key in src/pipeline/cli/StageKeys.cpp "
                             "and bump its version); nothing was published");
    }
    return content;
  });
}

int finish_stage_without_params(store::StageRun& run, const StageOptions& o,
                                const std::function<store::Content()>& compute) {
  const int code = store::run_stage(run, compute);
  if (code == 0) {
    std::cout << run.output_path().string() << "\n";
    if (!o.out.empty()) {
      try {
        copy_to_out(run.output_path(), o.out, run.key(), o.root);
      } catch (const std::exception& e) {
        std::cerr << "the artifact is stored, but not copied: " << e.what() << "\n";
        return 1;
      }
    }
  }
  return code;
}

void add_fit_input_options(CLI::App& app, std::vector<std::string>& shears,
                           std::vector<std::string>& phic, std::vector<std::string>& linear) {
  app.add_option("--in", shears, "shear artifacts: files or keys");
  app.add_option("--phic", phic, "find_phic artifacts: files or keys")->required();
  app.add_option("--linear", linear,
                 "linear artifacts (files or keys), with fit.g_lin_method = static: G_lin is "
                 "then G_static of the state");
}

}  // namespace fj::pipeline
