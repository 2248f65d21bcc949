// linear: the static linear response of every saved state of a compress artifact (SPEC §7,
// docs/linear.md): G = d sigma_xy / d gamma in the limit gamma0 -> 0, omega -> 0 from the
// frictional stiffness matrix, its affine and non-affine parts, floppy modes, rattlers, stuck
// and sliding contacts, the solve's residual; with sliding contacts as sliding (the paper's rule)
// and all stuck. The contact law is the compression's own (its model.* and compress.mu).
//
//   build/bin/linear --params params/smoke.yaml --in <compress key or file>

#include <omp.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "analysis/Format.h"
#include "linear/StaticResponse.h"
#include "pipeline/CompressArtifact.h"
#include "pipeline/LinearArtifact.h"
#include "pipeline/OutPath.h"
#include "pipeline/StageCli.h"
#include "pipeline/StageKeys.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{"linear: the static shear modulus of every state saved in a compress artifact, "
               "from the frictional stiffness matrix (SPEC §7): one sparse solve per state "
               "instead of an oscillatory shear. Stores the table linear/states (phi, G and its "
               "affine and non-affine parts, status rigid/unjammed/flowing, floppy modes, "
               "rattlers, stuck and sliding contacts, residuals, and G with every contact stuck); "
               "prints one line per state and the artifact path. Exit 1 when a solve fails that "
               "no floppy mode explains (linear.max_residual).",
               "linear"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  std::string input;
  app.add_option("--in", input, "a compress artifact: file or key")->required();

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = params::Params::load(options.params_file, options.sets);
    const store::Artifact in = pipeline::read_input(options.root, input);
    if (in.provenance.stage != "compress")
      throw pipeline::InputError("--in must be a compress artifact, not " + in.provenance.stage +
                                 " (" + in.file.string() + ")");
    const dem::ContactLaw law = pipeline::contact_law_of(in);
    const linear::StaticOptions solve{p.real("linear.max_residual")};
    const pipeline::RunKey key = pipeline::linear_key(p, in.provenance.key);

    pipeline::check_out_path(options.out, key.key());  // before anything is logged
    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, [&] {
      const pipeline::CompressInput compress = pipeline::compress_input(in);
      const std::size_t n = compress.index.size();
      std::vector<pipeline::LinearRow> rows(n);
      std::size_t done = 0;
      // One state per thread at a time; each solve is sequential, so the result does not
      // depend on the thread count.
#pragma omp parallel for schedule(dynamic, 1) num_threads(pipeline::threads_used(options))
      for (std::size_t k = 0; k < n; ++k) {
        const dem::SystemState s = pipeline::compress_state(in, k);
        pipeline::LinearRow& row = rows[k];
        const pipeline::CompressRow& at = compress.index[k];
        row.state = k;
        row.phi = at.phi;
        row.z = at.z;
        row.z_raw = at.z_raw;
        row.pressure = at.pressure;
        row.result = linear::static_response(s, law, solve);
        const linear::ShearResponse& r = row.result.response;
#pragma omp critical(linear_progress)
        std::fprintf(stderr,
                     "[linear] %zu/%zu phi = %.5f: %s G = %.6e (stuck %.6e), %zu rattlers, "
                     "%zu sliding, %zu floppy modes, residual %.1e%s%s\n",
                     ++done, n, row.phi, linear::to_string(r.status).c_str(), r.g,
                     row.result.all_stuck.g, row.result.rattlers, row.result.sliding,
                     r.floppy.floppy_modes, r.residual, r.message.empty() ? "" : ": ",
                     r.message.c_str());
      }
      for (const pipeline::LinearRow& row : rows)
        for (const linear::ShearResponse* r : {&row.result.response, &row.result.all_stuck})
          if (r->status == linear::ResponseStatus::kFailed)
            throw std::runtime_error("the static solve of state " + std::to_string(row.state) +
                                     " (phi = " + analysis::fmt_g(row.phi) + ") failed: " +
                                     r->message);
      store::Content out;
      pipeline::put_linear(out, law.mu, rows);
      return out;
    });
  });
}
