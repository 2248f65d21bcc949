// Engine throughput on the benchmark system of issue 2: N = 4000 disks at phi ~ 0.87, mu = 0.01,
// oscillatory shear gamma0 = 1e-3, omega = 1e-3, dt = 0.05. Preparation is untimed; the timed
// part is `--steps` steps, neighbour-list rebuilds included.
//
//   build/bin/bench_engine --threads 1             particle-steps/s of one thread
//   build/bin/bench_engine --threads 2 --scaling   1 and 2 threads in one run, the speed-up, and
//                                                  the ceiling the machine allows (ParallelCeiling.h)
//
// Compare with ../shared/bench/lammps/particle_steps_per_s.sh 4000 on the same machine.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <vector>
#include <cstdio>

#include "dem/Observables.h"
#include "dem/Protocols.h"
#include "dem/Simulation.h"
#include "dem/ThreadPinning.h"
#include "ParallelCeiling.h"

int main(int argc, char** argv) {
  using namespace fj::dem;
  CLI::App app{"Engine benchmark: particle-steps per second under oscillatory shear"};
  std::size_t n = 4000;
  double phi = 0.87, mu = 0.01, gamma0 = 1e-3, omega = 1e-3, dt = 0.05, skin = 0.3;
  std::uint64_t steps = 20000, prep_steps = 20000, seed = 9876, measure_every = 100;
  int threads = 1;
  bool scaling = false;
  int repeat = 3;
  app.add_option("--threads", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  app.add_flag("--scaling", scaling,
               "time the same system with 1 thread and with --threads threads, in this run, and "
               "print the speed-up");
  app.add_option("--repeat", repeat,
                 "timed runs; the median is reported (these machines are noisy)")
      ->check(CLI::PositiveNumber);
  app.add_option("--n", n, "number of disks (even)");
  app.add_option("--phi", phi, "packing fraction");
  app.add_option("--mu", mu, "friction coefficient during the timed shear");
  app.add_option("--steps", steps, "timed steps (>= 20000 for the issue's figure)");
  app.add_option("--prep-steps", prep_steps, "untimed frictionless relaxation steps");
  app.add_option("--skin", skin, "neighbour-list skin");
  app.add_option("--measure-every", measure_every,
                 "steps between stress/energy measurements, as the shear stage samples (0: none)");
  app.add_option("--seed", seed, "placement seed");
  CLI11_PARSE(app, argc, argv);

  // Preparation: random placement at phi, frictionless damped relaxation (not timed).
  SystemState start = random_placement(n, phi, seed);
  Simulation prep(start, ContactLaw{}, ShearProtocol{}, {dt, skin, threads});
  prep.run(prep_steps);

  ContactLaw law;
  law.mu = mu;
  SystemState packed = prep.state();
  packed.time_origin = 0.0;
  packed.step = 0;

  // Times `steps` steps of the shear with `k` threads; returns particle-steps per second.
  auto timed = [&](int k, bool report) {
    Simulation sim(packed, law, ShearProtocol{gamma0, omega}, {dt, skin, k});
    sim.run(100, 1);  // warm-up: first touch of every buffer
    const auto builds0 = sim.neighbours().builds();
    const auto t0 = std::chrono::steady_clock::now();
    sim.run(steps, measure_every);
    const auto t1 = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(t1 - t0).count();
    const double rate = static_cast<double>(n) * static_cast<double>(steps) / seconds;
    if (report) {
      const StepSample s = sim.measure();
      std::printf("system: N = %zu, phi = %.4f, mu = %g, gamma0 = %g, omega = %g, dt = %g, "
                  "skin = %g, measured every %llu steps\n",
                  n, packing_fraction(sim), mu, gamma0, omega, dt, skin,
                  static_cast<unsigned long long>(measure_every));
      std::printf("threads: %d, timed steps: %llu, wall: %.3f s, list rebuilds: %llu, "
                  "pairs/disk: %.2f, contacts/disk: %.2f, sliding: %.3f\n",
                  sim.threads(), static_cast<unsigned long long>(steps), seconds,
                  static_cast<unsigned long long>(sim.neighbours().builds() - builds0),
                  static_cast<double>(sim.neighbours().pair_count()) / static_cast<double>(n),
                  static_cast<double>(s.contacts) / static_cast<double>(n), sliding_fraction(s));
      std::printf("bytes/particle: %.1f\n",
                  static_cast<double>(sim.bytes()) / static_cast<double>(n));
    }
    return rate;
  };

  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  // With --scaling both counts run pinned (a team of several threads pins itself, see
  // ThreadPinning.h; the one-thread runs are pinned here too), so that the speed-up compares
  // like with like. Without --scaling a single thread runs as the scheduler places it.
  if (scaling) fj::dem::pin_this_thread(0);
  std::vector<double> one, many, ceiling;
  for (int r = 0; r < repeat; ++r) {  // interleaved, so all see the same machine load
    if (scaling) one.push_back(timed(1, false));
    many.push_back(timed(threads, r == 0));
    if (scaling) ceiling.push_back(fj::bench::parallel_ceiling(threads));
  }
  std::printf("runs: %d (median reported)\n", repeat);
  if (scaling) {
    std::printf("particle-steps/s (1 thread): %.4e\n", median(one));
    std::printf("particle-steps/s (%d threads): %.4e\n", threads, median(many));
    std::printf("speed-up: %.2f\n", median(many) / median(one));
    // What independent FP work gets from the same threads (ParallelCeiling.h): the bound.
    std::printf("ceiling (independent FP work, %d threads): %.2f\n", threads, median(ceiling));
    return 0;
  }
  std::printf("particle-steps/s: %.4e\n", median(many));
  return 0;
}
