// render: one figure of the paper from its manifest (docs/figures.md).
//
//   build/bin/render --manifest results/<preset>/manifests/<product>.txt
//                    --script figures/<product>.gp --out-dir figures/<preset> [--root results]
//
// Reads every artifact the manifest names (verified), writes the figure's data tables to
// <out-dir>/data/<product>/<name>.dat, runs gnuplot (no shell) for <out-dir>/<product>.pdf and
// .png, and appends one `rendered` event per file with the manifest's keys, so that
// `audit <figure>` walks from the figure to its inputs.

#include <iostream>

#include "figures/Render.h"
#include "pipeline/cli/StageCli.h"
#include "products/ManifestCheck.h"
#include "products/Registry.h"

using namespace fj;

int main(int argc, char** argv) {
  const std::string products = products::figure_names();
  CLI::App app{
      "render: reads a product's manifest (groups of artifact keys and params, written by plan), "
      "reads every input artifact verified, writes the figure's data tables as text to "
      "<out-dir>/data/<product>/, runs gnuplot on --script for <out-dir>/<product>.pdf and "
      ".png (temporary names, renamed when both exist) and records a `rendered` event per "
      "file. Products: " + products + ". Exit 0 ok, 1 gnuplot failed (no figure written), 2 bad "
      "input (manifest, missing artifact, a group or param its product does not declare "
      "(src/products/), wrong stage in a group, unknown product).",
      "render"};
  figures::RenderOptions options;
  std::string manifest, script, out_dir, root = "results";
  app.add_option("--manifest", manifest, "the product's manifest file")->required();
  app.add_option("--script", script, "the product's gnuplot script, figures/<product>.gp")
      ->required();
  app.add_option("--out-dir", out_dir, "where the figures go, figures/<preset>")->required();
  app.add_option("--root", root, "the results folder holding store/ and the event log")
      ->capture_default_str();

  return pipeline::stage_main(app, argc, argv, [&] {
    options.manifest = manifest;
    options.script = script;
    options.out_dir = out_dir;
    options.root = root;
    const figures::RenderResult r = figures::render(options, products::tables_for);
    if (!r.warnings.empty()) std::cerr << "[render] warnings (gnuplot's, and files left alone):\n" << r.warnings;
    for (const auto& f : r.figures) std::cout << f.string() << "\n";
    return 0;
  });
}
