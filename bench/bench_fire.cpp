// FIRE's work on one compression step of a saved packing (docs/rest.md, "Relaxation by FIRE"):
// the state of a compress artifact nearest --phi, compressed by --dphi and relaxed by FIRE to the
// rule of rest at (--force-tol, --floor); prints the iterations, the class
// reached, the seconds and the particle-steps (iterations x N) per second. --dt-max and
// --alpha-start vary FIRE's own parameters, for the choice docs/rest.md records.
//
//   build/bin/bench_fire --params results/x.yaml --in <compress artifact> --phi 0.786

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "dem/Relaxation.h"
#include "params/Params.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/paths/InputArtifact.h"
#include "products/Registry.h"
#include "store/Artifact.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{"bench_fire: FIRE iterations and seconds for one compression step of a saved state"};
  std::string params_file, input;
  double phi = 0.8, dphi = 1e-4, force_tol = 1e-3, floor = 1e-8, dt_max = 0.25, alpha = 0.25;
  int threads = 1, steps = 1;
  app.add_option("--params", params_file, "params file (the law's params)")->required();
  app.add_option("--in", input, "a compress artifact file")->required();
  app.add_option("--phi", phi, "start from the saved state nearest this phi");
  app.add_option("--dphi", dphi, "the compression step");
  app.add_option("--steps", steps, "compression steps, each relaxed");
  app.add_option("--force-tol", force_tol, "relax.force_tol");
  app.add_option("--floor", floor, "relax.P_floor");
  app.add_option("--dt-max", dt_max, "FIRE's largest step (tau)");
  app.add_option("--alpha-start", alpha, "FIRE's alpha_start");
  app.add_option("--threads", threads, "OpenMP threads");
  CLI11_PARSE(app, argc, argv);

  const params::Params p = params::Params::load(params_file, {}, products::pipeline_schema());
  const store::Artifact a = store::read_artifact(input);
  const pipeline::CompressInput index = pipeline::compress_input(a);
  const std::size_t k = index.nearest(phi);
  dem::Simulation sim(pipeline::compress_state(a, k), pipeline::law_of_compress_input(a, p), {},
                      {0.05, 0.3, threads});
  dem::RelaxSettings r;
  r.method = dem::RelaxMethod::kFire;
  r.mechanical_rest = true;
  r.criteria.force_tolerance = force_tol;
  r.criteria.pressure_floor = floor;
  r.max_steps = 100'000'000;
  r.fire.dt_max = dt_max;
  r.fire.alpha_start = alpha;
  std::printf("phi\tclass\titerations\tP\tforce_ratio\tseconds\tparticle_steps_per_s\n");
  for (int s = 0; s < steps; ++s) {
    dem::compress_to(sim, dem::packing_fraction(sim) + dphi);
    const auto t0 = std::chrono::steady_clock::now();
    const dem::RelaxResult res = dem::relax(sim, r);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%.5f\t%s\t%llu\t%.3e\t%.3e\t%.3f\t%.3e\n", dem::packing_fraction(sim),
                dem::to_string(res.rest_class), static_cast<unsigned long long>(res.steps),
                res.rest.pressure, res.rest.force_ratio, sec,
                static_cast<double>(res.steps) * static_cast<double>(sim.particles().size()) / sec);
  }
  return 0;
}
