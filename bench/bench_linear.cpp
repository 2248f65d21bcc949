// The static linear response (SPEC §7) against the dynamic G it replaces: seconds per state at
// N = 500, 4000 and 16000, and the ratio to the cost of one dynamic G point (2 cycles at
// omega = 1e-4, dt = 0.05: 2.5e6 steps of N disks) at this build's particle-steps per second,
// measured in the same run (one thread, dag::measure_throughput).
//
//   build/bin/bench_linear                  N = 500, 4000, 16000; median of --repeat solves
//   build/bin/bench_linear --n 4000 --mu 1
//
// stdout: one line per N; stderr: what was solved and the dynamic point's seconds.
//
// Each state is prepared untimed: random placement at phi, frictionless damped relaxation, then
// damped dynamics with friction mu through a quarter cycle of shear (tangential springs, some
// at the Coulomb limit) and relaxation again. One timed solve is the whole of
// linear::static_response: the network, both treatments of sliding contacts, floppy modes and G.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "dag/Cost.h"
#include "dem/RandomPlacement.h"
#include "dem/Relaxation.h"
#include "dem/Simulation.h"
#include "dem/SpatialOrder.h"
#include "linear/StaticResponse.h"

namespace {

using namespace fj;

dem::SystemState prepared(std::size_t n, double phi, double mu, std::uint64_t seed,
                          std::uint64_t steps) {
  dem::ContactLaw law;
  law.mu = mu;
  dem::Simulation start(dem::random_placement(n, phi, seed), dem::ContactLaw{}, {}, {0.05, 0.3, 1});
  start.run(steps);
  const double omega = 1e-2;
  dem::Simulation sheared(start.state(), law, {1e-3, omega}, {0.05, 0.3, 1});
  sheared.run(static_cast<std::uint64_t>(0.5 * std::numbers::pi / omega / 0.05));
  dem::Simulation rest(sheared.state(), law, {}, {0.05, 0.3, 1});
  rest.run(steps / 2);
  return dem::sorted_by_cells(rest.state());
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_linear: seconds per state of the static linear response (SPEC §7) and its "
               "speed-up over one dynamic G point (2 cycles at omega = 1e-4)"};
  std::vector<std::size_t> sizes = {500, 4000, 16000};
  double phi = 0.86, mu = 0.01;
  int repeat = 3;
  std::uint64_t seed = 4321, prep_steps = 20000;
  app.add_option("--n", sizes, "numbers of disks (even)");
  app.add_option("--phi", phi, "packing fraction of the prepared states");
  app.add_option("--mu", mu, "friction coefficient");
  app.add_option("--repeat", repeat, "solves per N; the median is reported")
      ->check(CLI::PositiveNumber);
  app.add_option("--prep-steps", prep_steps, "untimed relaxation steps of the preparation");
  app.add_option("--seed", seed, "placement seed");
  CLI11_PARSE(app, argc, argv);

  const double dynamic_steps = 2.0 * 2.0 * std::numbers::pi / (1e-4 * 0.05);
  for (std::size_t n : sizes) {
    const dem::SystemState s = prepared(n, phi, mu, seed, prep_steps);
    dem::ContactLaw law;
    law.mu = mu;
    std::vector<double> seconds;
    linear::StaticResult r;
    for (int k = 0; k < repeat; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      r = linear::static_response(s, law);
      seconds.push_back(seconds_since(t0));
    }
    std::sort(seconds.begin(), seconds.end());
    const double per_state = seconds[seconds.size() / 2];
    const double throughput = fj::dag::measure_throughput(n);
    const double dynamic_seconds = dynamic_steps * static_cast<double>(n) / throughput;
    std::printf("N = %-6zu seconds/state: %.3g  speed-up vs dynamic point: %.0f\n", n, per_state,
                dynamic_seconds / per_state);
    std::fprintf(stderr,
                "           (%s, G = %.4g, %zu contacts, %zu sliding, %zu rattlers, %zu floppy "
                "modes, residual %.1e; dynamic point %.3g s at %.3g particle-steps/s)\n",
                linear::to_string(r.response.status).c_str(), r.response.g, r.contacts, r.sliding,
                r.rattlers, r.response.floppy.floppy_modes, r.response.residual, dynamic_seconds,
                throughput);
    std::fflush(stdout);
  }
  return 0;
}
