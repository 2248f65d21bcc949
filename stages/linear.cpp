// linear: the static linear response of every saved state of a compress artifact (SPEC §7,
// docs/linear.md): G = d sigma_xy / d gamma in the limit gamma0 -> 0, omega -> 0 from the
// frictional stiffness matrix, its affine and non-affine parts, floppy modes, rattlers, stuck
// and sliding contacts, the solve's residual; with sliding contacts as sliding (the paper's rule)
// and all stuck. The contact law is the compression's own (its model.* and compress.mu).
//
//   build/bin/linear --params params/smoke.yaml --in <compress key or file>
//   build/bin/linear ... --in <compress key or file> --state 3      (the 4th saved state alone)
//   build/bin/linear ... --in <convert key or file> --mu 0.01       (its one state, law model.*)

#include <omp.h>

#include <cstdio>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <vector>

#include "analysis/Format.h"
#include "dem/Observables.h"
#include "linear/StaticResponse.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/LinearArtifact.h"
#include "pipeline/cli/LinearSettings.h"
#include "pipeline/cli/NumberOption.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"
#include "pipeline/cli/StateInput.h"
#include "pipeline/paths/OutPath.h"
#include "pipeline/runs/JammingScan.h"
#include "pipeline/runs/StateMeasurement.h"
#include "products/Registry.h"

using namespace fj;

namespace {

void print_row(const pipeline::LinearRow& row, std::size_t done, std::size_t n) {
  const linear::ShearResponse& r = row.result.response;
  std::fprintf(stderr,
               "[linear] %zu/%zu phi = %.5f: %s G = %.6e (stuck %.6e), %zu rattlers, "
               "%zu sliding, %zu floppy modes, residual %.1e%s%s\n",
               done, n, row.phi, linear::to_string(r.status).c_str(), r.g, row.result.all_stuck.g,
               row.result.rattlers, row.result.sliding, r.floppy.floppy_modes, r.residual,
               r.message.empty() ? "" : ": ", r.message.c_str());
}

// A solve that failed and that no floppy mode explains is a runtime fault (exit 1).
void require_solved(const std::vector<pipeline::LinearRow>& rows) {
  for (const pipeline::LinearRow& row : rows)
    for (const linear::ShearResponse* r : {&row.result.response, &row.result.all_stuck})
      if (r->status == linear::ResponseStatus::kFailed)
        throw std::runtime_error("the static solve of state " + std::to_string(row.state) +
                                 " (phi = " + analysis::fmt_g(row.phi) + ") failed: " +
                                 r->message);
}

// The one state of a convert or generate artifact, with friction --mu and the law of model.*.
int single_state_response(const store::Artifact& in, const params::Params& p,
                          const pipeline::StageOptions& options,
                          const linear::StaticOptions& solve,
                          const pipeline::StateOptions& in_options) {
  const double mu = pipeline::single_state_friction(in, in_options.state_given(), "--state",
                                                    in_options.mu_given());
  const dem::ContactLaw law = pipeline::contact_law(p, mu);
  const pipeline::RunKey key = pipeline::linear_key_of_state(p, in.provenance.key, mu);
  const dem::SystemState given = pipeline::single_state(in);
  store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                      pipeline::execution(options));
  return pipeline::finish_stage(run, options, p, [&] {
    // z and the pressure as the compress stage measures a saved state's (the engine finds the
    // overlapping pairs of a LAMMPS state first).
    const pipeline::StateMeasurement m = pipeline::measure_state(given, law, pipeline::integrator(p, options));
    const dem::SystemState& s = m.state;
    std::vector<pipeline::LinearRow> rows(1);
    pipeline::LinearRow& row = rows[0];
    row.phi = s.packing_fraction();
    row.z = m.z;
    row.z_raw = m.z_raw;
    row.pressure = m.pressure;
    row.result = linear::static_response(s, law, solve);
    print_row(row, 1, 1);
    require_solved(rows);
    store::Content out;
    pipeline::put_linear(out, law.mu, rows);
    return out;
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"linear: the static shear modulus of every state saved in a compress artifact "
               "(or of the one chosen by --state), or of the one state of a single-state "
               "artifact (convert from-lammps, generate; with --mu and the law of model.*), "
               "from the frictional stiffness matrix (SPEC §7): one sparse solve per state "
               "instead of an oscillatory shear. Stores the table linear/states (phi, G and its "
               "affine and non-affine parts, status rigid/unjammed/flowing, floppy modes, "
               "rattlers, stuck and sliding contacts, residuals, and G with every contact stuck); "
               "prints one line per state and the artifact path. Exit 1 when a solve fails that "
               "no floppy mode explains (linear.max_residual).",
               "linear"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  pipeline::StateOptions in_options;
  pipeline::add_state_options(
      app, in_options,
      {"a state artifact, file or key: a compress artifact (every saved state, or the one "
       "--state names) or a single-state artifact (convert, generate; give --mu)",
       "one saved state of a compress artifact: its index (0, 1, ... in the order saved) or its "
       "phi (within 1e-9)",
       "friction coefficient, for a single-state artifact only (a compress artifact's law is its "
       "compress.mu and model.*)"});

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = pipeline::load_params(options, products::pipeline_schema());
    const store::Artifact in = pipeline::read_input(options.root, in_options.input);
    const linear::StaticOptions solve = pipeline::static_options(p);
    if (pipeline::holds_one_state(in))
      return single_state_response(in, p, options, solve, in_options);
    pipeline::require_compress(in, in_options.mu_given().has_value(),
                               "its own compress.mu (with model.*)");
    const dem::ContactLaw law = pipeline::law_of_compress_input(in, p);
    // The input's layout and index are read before the first event, as every stage does.
    const pipeline::CompressInput compress = pipeline::compress_input(in);
    // The saved states to solve: all of them, or the one --state names (the key says which).
    std::optional<std::size_t> chosen;
    if (in_options.state_given()) {
      const pipeline::StateChoice choice = pipeline::parse_state_choice(in_options.state_text);
      chosen = choice.index ? pipeline::saved_state_index(compress, *choice.index)
                            : pipeline::saved_state_at(compress, *choice.phi);
    }
    const pipeline::RunKey key = chosen
                                     ? pipeline::linear_key_of_saved_state(p, in.provenance.key, *chosen)
                                     : pipeline::linear_key(p, in.provenance.key);

    pipeline::check_out_path(options.out, key.key(), options.root);  // before anything is logged
    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, p, [&] {
      std::vector<std::size_t> states(chosen ? 1 : compress.index.size());
      std::iota(states.begin(), states.end(), chosen.value_or(0));
      const std::size_t n = states.size();
      std::vector<pipeline::LinearRow> rows(n);
      std::size_t done = 0;
      // One state per thread at a time; each solve is sequential, so the result does not
      // depend on the thread count.
#pragma omp parallel for schedule(dynamic, 1) num_threads(pipeline::threads_used(options))
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = states[i];
        const dem::SystemState s = pipeline::compress_state(in, k);
        pipeline::LinearRow& row = rows[i];
        const pipeline::CompressRow& at = compress.index[k];
        row.state = k;
        row.phi = at.phi;
        row.z = at.z;
        row.z_raw = at.z_raw;
        row.pressure = at.pressure;
        row.unjammed_by_rule = pipeline::unjammed_by_rule(compress, k);
        row.result = linear::static_response(s, law, solve);
#pragma omp critical(linear_progress)
        print_row(row, ++done, n);
      }
      require_solved(rows);
      store::Content out;
      pipeline::put_linear(out, law.mu, rows);
      return out;
    });
  });
}
