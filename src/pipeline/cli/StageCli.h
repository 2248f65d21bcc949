#pragma once
// What every stage executable shares: the common options (--params, --set, --root, --threads,
// --out), loading the params strictly, finding input artifacts by path or key, and the exit
// codes: 0 ok, 1 runtime failure, 2 bad input (bad params, bad command line, missing input),
// 4 paused with a checkpoint (store::StagePaused; the same command goes on from it).

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dem/ContactLaw.h"
#include "dem/Simulation.h"
#include "params/Params.h"
#include "pipeline/paths/InputArtifact.h"
#include "pipeline/cli/InputError.h"
#include "store/Artifact.h"
#include "store/StageRun.h"

namespace fj::pipeline {

struct StageOptions {
  std::string params_file;
  std::vector<std::string> sets;
  std::string root = "results";
  int threads = 0;  // 0: every core
  std::string out;  // also copy the artifact here
};

void add_common_options(CLI::App& app, StageOptions& options);

// The params of --params and --set (params::Params::load), with their warnings on stderr. The
// schema is the pipeline's (products::pipeline_schema()): a preset holds the products' keys too.
params::Params load_params(const StageOptions& options, const params::Schema& schema);

// InputError (pipeline/cli/InputError.h): bad input that is not a params error, exit code 2.


// The threads a run uses (--threads, or every core), and the execution settings of this run
// (recorded, never in the key).
int threads_used(const StageOptions& options);
store::ExecutionSettings execution(const StageOptions& options);

// The contact law of the model.* keys with friction mu (a compress artifact's own law:
// CompressArtifact.h, contact_law_of), and the integrator settings.
dem::ContactLaw contact_law(const params::Params& p, double mu);
dem::IntegratorSettings integrator(const params::Params& p, const StageOptions& options);

// Parses the command line and runs `body`; maps exceptions to exit codes with a message on
// stderr. `body` returns the exit code.
int stage_main(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// Runs the stage through the store, then copies the artifact to options.out if given. Before the
// artifact is published, every param the stage read from `p` must be in its key (unkeyed_reads,
// StageKeys.h): otherwise the run fails naming them, since an artifact whose numbers depend on a
// param its key leaves out would be found again under the same key with other numbers.
int finish_stage(store::StageRun& run, const StageOptions& options, const params::Params& p,
                 const std::function<store::Content()>& compute);
// The same for a stage that reads no params file (convert).
int finish_stage_without_params(store::StageRun& run, const StageOptions& options,
                                const std::function<store::Content()>& compute);

// The fit stages' input options: --in (shear artifacts), --phic (find_phic artifacts) and
// --linear (linear artifacts, with fit.g_lin_method = static).
void add_fit_input_options(CLI::App& app, std::vector<std::string>& shears,
                           std::vector<std::string>& phic, std::vector<std::string>& linear);

}  // namespace fj::pipeline
