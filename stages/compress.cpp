// compress: from a generated state, with friction mu, compress by Delta phi and relax at each
// step (the cold rule, or the rule of rest: docs/rest.md); saves the relaxed states of the save
// grid in one artifact (SPEC §4).
//
//   build/bin/compress --params params/smoke.yaml --in <generate key or file> --mu 0.01
//
// A long compression keeps a checkpoint (<root>/checkpoints/compress/<key>.h5, every
// --checkpoint-every seconds): the same command run again after any stop goes on from it, and
// publishes the artifact an uninterrupted run would have. --time-limit stops it on purpose.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>

#include "dem/Observables.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/GenerateArtifact.h"
#include "pipeline/cli/CompressSettings.h"
#include "pipeline/cli/NumberOption.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"
#include "pipeline/paths/CompressCheckpoint.h"
#include "pipeline/paths/OutPath.h"
#include "pipeline/runs/StateMeasurement.h"
#include "products/Registry.h"
#include "protocol/Compress.h"
#include "protocol/Progress.h"
#include "store/Checkpoint.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{"compress: from a generated state, with friction mu on, repeat (scale L and "
               "positions by sqrt(phi_n/phi_n+1), relax for at least t_relax_min and until "
               "T < T_th, and with relax.rule = rest until the static forces balance or the "
               "state unjams; relax.method = fire relaxes by FIRE instead of the damped "
               "dynamics, docs/rest.md) up to phi_max. Writes one artifact holding the "
               "relaxed state at every phi of the save grid, with its rest test in the index; "
               "prints its path.", "compress"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  std::string input;
  double mu = 0.0;
  app.add_option("--in", input, "the generated state: artifact file or key")->required();
  app.add_option("--mu", mu, "friction coefficient (one of compress.mu)")
      ->required()
      ->check(pipeline::real_in(pipeline::range_of("compress.mu")));
  double checkpoint_every = 600.0, time_limit = -1.0;
  app.add_option("--checkpoint-every", checkpoint_every,
                 "seconds of wall time between checkpoints (0: none); a rerun goes on from the "
                 "last one")
      ->check(pipeline::real_in({0.0, 1e9, true, true}))
      ->capture_default_str();
  app.add_option("--time-limit", time_limit,
                 "stop with a checkpoint at the first step after this many seconds (exit 4; the "
                 "same command goes on); default: none")
      ->check(pipeline::real_in({0.0, 1e9, true, true}));

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = pipeline::load_params(options, products::pipeline_schema());
    const store::Artifact in = pipeline::read_input(options.root, input);
    if (in.provenance.stage != "generate")
      throw pipeline::InputError("--in must be a generate artifact, not " + in.provenance.stage);
    const dem::SystemState start = pipeline::generated_state(in);
    const std::vector<double> grid = pipeline::save_grid(start.packing_fraction(), p);

    const pipeline::RunKey key = pipeline::compress_key(p, mu, in.provenance.key);

    const protocol::CompressSpec spec =
        pipeline::compress_spec(p, mu, grid, pipeline::integrator(p, options));

    pipeline::check_out_path(options.out, key.key(), options.root);  // before anything is logged
    // A checkpoint of this key, if a run of it stopped: refused (exit 2) when it does not verify.
    const std::filesystem::path checkpoint_file =
        store::checkpoint_path(options.root, key.stage, key.key());
    if (checkpoint_every > 0.0 || time_limit >= 0.0)
      store::prepare_checkpoint_folder(checkpoint_file);
    std::optional<pipeline::CompressSoFar> so_far;
    store::CheckpointOrigin origin;
    if (const auto c = store::read_checkpoint(checkpoint_file, key.stage, key.key())) {
      origin = c->origin;
      try {
        so_far = pipeline::read_compress_checkpoint(c->content);
      } catch (const std::exception& e) {
        throw store::ArtifactError(checkpoint_file, std::string("refused as a checkpoint: ") +
                                                        e.what());
      }
      std::fprintf(stderr, "[compress] going on from %s: phi = %.5f, %zu states saved (written %s by %s%s)\n",
                   checkpoint_file.string().c_str(), so_far->cursor.state.packing_fraction(),
                   so_far->index.size(), c->origin.written_at.c_str(),
                   c->origin.git_commit.substr(0, 12).c_str(), c->origin.git_dirty ? ", dirty" : "");
    }
    store::ExecutionSettings execution = pipeline::execution(options);
    execution.extra["checkpoint_every"] = checkpoint_every;
    if (time_limit >= 0.0) execution.extra["time_limit"] = time_limit;
    if (so_far) {  // who did the first part: recorded, not keyed (the numbers are the same)
      YAML::Node from;
      from["checkpoint"] = checkpoint_file.string();
      from["phi"] = so_far->cursor.state.packing_fraction();
      from["states_saved"] = so_far->index.size();
      from["git_commit"] = origin.git_commit;
      from["git_dirty"] = origin.git_dirty;
      from["host"] = origin.host;
      from["written_at"] = origin.written_at;
      execution.extra["resumed_from"] = from;
    }
    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs, execution);
    const int code = pipeline::finish_stage(run, options, p, [&] {
      store::Content out = so_far ? std::move(so_far->states) : store::Content{};
      std::vector<pipeline::CompressRow> index = so_far ? so_far->index : std::vector<pipeline::CompressRow>{};
      std::size_t saved = index.size();
      const double phi0 = so_far ? so_far->cursor.state.packing_fraction() : start.packing_fraction();
      const double phi_end = grid.back();
      protocol::Progress progress("compress", phi_end - phi0);
      using Clock = std::chrono::steady_clock;
      const Clock::time_point begun = Clock::now();
      Clock::time_point last_checkpoint = begun;
      const auto seconds_since = [](Clock::time_point t) {
        return std::chrono::duration<double>(Clock::now() - t).count();
      };
      const auto time_is_up = [&] { return time_limit >= 0.0 && seconds_since(begun) >= time_limit; };

      protocol::CompressHooks hooks;
      hooks.progress = [&](double phi) {
        char detail[64];
        std::snprintf(detail, sizeof detail, "phi = %.5f", phi);
        progress.update(phi - phi0, detail);
      };
      hooks.checkpoint_due = [&] {
        return time_is_up() ||
               (checkpoint_every > 0.0 && seconds_since(last_checkpoint) >= checkpoint_every);
      };
      hooks.checkpoint = [&](const protocol::CompressCursor& cursor) {
        store::write_checkpoint(checkpoint_file, key.stage, key.key(),
                                pipeline::compress_checkpoint(out, index, cursor));
        last_checkpoint = Clock::now();
        if (time_is_up()) {
          char what[512];
          std::snprintf(what, sizeof what,
                        "stopped at the time limit (%g s) at phi = %.5f with %zu states saved; "
                        "%s holds them: run the same command again to go on",
                        time_limit, cursor.state.packing_fraction(), index.size(),
                        checkpoint_file.string().c_str());
          throw store::StagePaused(what);
        }
      };
      protocol::compress(
          start, spec,
          [&](double phi, const dem::SystemState& s, const protocol::SavedRest& rest) {
            const pipeline::StateMeasurement m = pipeline::measure_state(s, spec.law, spec.integrator);
            pipeline::CompressRow row{phi, m.z, m.z_raw, m.pressure};
            row.rest_class = static_cast<double>(rest.rest_class);
            row.force_ratio = rest.rest.force_ratio;
            row.temperature = rest.rest.temperature;
            row.static_pressure = rest.rest.pressure;
            row.pressure_change = rest.pressure_change;
            row.relax_time = rest.relax_time;
            row.windows = rest.windows;
            index.push_back(row);
            pipeline::put_compress_state(out, saved++, s);
          },
          hooks, so_far ? &so_far->cursor : nullptr);
      pipeline::put_compress_index(out, index);
      return out;
    });
    // Published: the checkpoint has done its work (kept when anything failed, or the copy to
    // --out did: a rerun then only redoes the steps after it).
    if (code == 0) store::remove_checkpoint(checkpoint_file);
    return code;
  });
}
