// plan: a preset as a make DAG (docs/dag.md). Computes the key of every artifact the preset's
// figures and report need (without running anything), and
//   --write    writes <root>/<preset>/dag.mk and one manifest per product (each rewritten only
//              when its text changes, so make sees a change only where there is one);
//   --cost     prints the runs per stage, particle-steps and CPU hours at this build's speed, and
//              the wall clock on --cores cores (the longest chain of jobs and the work per core);
//   --explain  says for each stale target why it is stale;
//   --gc       removes store artifacts that no preset's plan references (--dry-run: lists them);
//   --list     prints one line per job, in dependency order: `<stage> <key> <label>`.
//
//   build/bin/plan --params params/quick.yaml --write --cost

#include "dag/Plan.h"

#include <cstdio>
#include <set>

#include "dag/Collect.h"
#include "dag/Cost.h"
#include "dag/CriticalPath.h"
#include "dag/MakeRules.h"
#include "dag/Staleness.h"
#include "pipeline/cli/NumberOption.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"
#include "products/Registry.h"
#include "store/AtomicFile.h"

using namespace fj;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  CLI::App app{"plan: the make DAG of a preset. Computes every artifact key the figures and the "
               "report need and writes <root>/<preset>/dag.mk and the products' manifests "
               "(--write), prints the cost and the wall clock on --cores cores (--cost), why "
               "targets are stale (--explain), or collects unreferenced artifacts (--gc), or lists "
               "the jobs: <stage> <key> <label> (--list).",
               "plan"};
  dag::PlanPaths paths;
  std::string params, figures, scripts = "figures", root = "results";
  std::vector<std::string> sets, gc_presets;
  bool write = false, cost = false, explain = false, gc = false, dry_run = false, list = false;
  double throughput = 0.0;
  std::size_t cores = 1;
  std::string preset;
  app.add_option("--params", params, "the preset's params file")->required();
  app.add_option("--preset", preset, "the preset name the params file must declare (make's PRESET)");
  app.add_option("--set", sets, "override a key: key=value (repeatable)");
  app.add_option("--root", root, "results folder (store, log, dag.mk)")->capture_default_str();
  app.add_option("--figures", figures, "folder of the rendered figures (default figures/<preset>)");
  app.add_option("--scripts", scripts, "folder of the gnuplot scripts")->capture_default_str();
  app.add_flag("--write", write, "write dag.mk and the manifests");
  app.add_flag("--cost", cost, "print runs, particle-steps and CPU hours per stage");
  app.add_option("--throughput", throughput,
                 "particle-steps/s per process for --cost (default: measured now)")
      ->check(pipeline::real_in({0, 1e12, false, true}));
  app.add_option("--cores", cores,
                 "for --cost: the cores the wall clock is bounded on, one job per core")
      ->check(pipeline::integer_in({1, 1e7, true, true}))  // a cluster's cores, for the estimate
      ->capture_default_str();
  app.add_flag("--explain", explain, "say why each stale target is stale");
  app.add_flag("--gc", gc, "remove artifacts that no plan of --keep-presets (and this one) references");
  app.add_option("--keep-presets", gc_presets, "with --gc: other params files whose plans are kept");
  app.add_flag("--dry-run", dry_run, "with --gc: list, remove nothing");
  app.add_flag("--list", list, "print one line per job (inputs first): <stage> <key> <label>");

  return pipeline::stage_main(app, argc, argv, [&] {
    paths.params = params;
    paths.sets = sets;
    paths.root = root;
    paths.figures = figures;
    paths.scripts = scripts;
    const dag::Plan plan = dag::make_plan(paths);
    if (!preset.empty() && preset != plan.preset)
      throw params::ParamError(params + ": preset is '" + plan.preset + "', but PRESET=" + preset +
                               " (the DAG of " + preset + " would be written elsewhere)");

    if (write) {
      std::size_t changed = 0;
      for (const dag::Product& p : plan.products) changed += p.manifest.write_if_changed(plan.manifest_file(p));
      const fs::path dag_file = plan.dag_file();
      // Unchanged: left alone, so that make does not restart on a dag.mk it already read.
      const bool written = store::write_file_if_changed(dag_file, dag::make_rules(plan));
      // What this make is about to run, before it runs it. A freshly written dag.mk makes make
      // restart and run plan again, so it is said on the run that finds dag.mk unchanged: once.
      std::size_t stale = 0;
      double stale_steps = 0.0;
      for (const auto& c : dag::cost_by_stage(plan)) {
        stale += c.stale;
        stale_steps += c.stale_particle_steps;
      }
      if (stale > 0 && !written) {
        const double rate = dag::measure_throughput(plan.disks);
        std::fprintf(stderr,
                     "[plan] %s: %zu stage run(s) to do, %.3g particle-steps, ~%.3g CPU hours at "
                     "%.3g particle-steps/s (make cost: per stage)\n",
                     plan.preset.c_str(), stale, stale_steps,
                     dag::critical_path(plan, rate, true).work_seconds / 3600.0, rate);
      }
      std::fprintf(stderr, "[plan] %s: %zu artifacts, %zu products; %s%s, %zu manifest(s) rewritten\n",
                   plan.preset.c_str(), plan.jobs.size(), plan.products.size(),
                   dag_file.string().c_str(), written ? " written" : " unchanged", changed);
    }
    if (cost) {
      const bool measure = throughput <= 0.0;
      if (measure) {
        throughput = dag::measure_throughput(plan.disks);
      }
      std::fputs(dag::cost_report(plan, throughput, measure).c_str(), stdout);
      std::fputs(dag::wall_clock_report(plan, throughput, cores).c_str(), stdout);
      const params::Params q =
          params::Params::load(paths.params, paths.sets, products::pipeline_schema());
      std::fputs(dag::paper_omega_report(q, throughput).c_str(), stdout);
      // What the static method (SPEC §7) would save this preset.
      if (!pipeline::static_phi_c(q) || !pipeline::static_g_lin(q)) {
        dag::PlanPaths alt = paths;
        alt.sets.insert(alt.sets.end(), {"find_phic.method=static", "fit.g_lin_method=static"});
        const dag::Plan with_static = dag::make_plan(alt);
        std::printf("with the static method (--set find_phic.method=static --set "
                    "fit.g_lin_method=static):\n%s",
                    dag::cost_report(with_static, throughput, measure).c_str());
      }
    }
    if (list)
      for (const dag::Job& j : plan.jobs)
        std::printf("%s %s %s\n", j.stage.c_str(), j.key.c_str(), j.label.c_str());
    if (explain) std::fputs(dag::explain_text(plan).c_str(), stdout);
    if (gc) {
      std::set<std::string> keep;
      for (const auto& j : plan.jobs) keep.insert(j.key);
      for (const auto& other : gc_presets) {
        dag::PlanPaths q = paths;
        q.params = other;
        q.figures.clear();
        for (const auto& j : dag::make_plan(q).jobs) keep.insert(j.key);
      }
      const dag::Garbage garbage = dag::find_garbage(paths.root, keep);
      if (!dry_run) dag::collect(paths.root, garbage);
      std::fputs(dag::garbage_text(garbage, dry_run).c_str(), stdout);
    }
    if (!write && !cost && !explain && !gc && !list)
      std::printf("%zu artifacts, %zu products (give --write, --cost, --explain, --gc or --list)\n",
                  plan.jobs.size(), plan.products.size());
    return 0;
  });
}
