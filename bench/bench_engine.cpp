// Engine throughput on the benchmark system of issue 2: N = 4000 disks at phi ~ 0.87, mu = 0.01,
// oscillatory shear gamma0 = 1e-3, omega = 1e-3, dt = 0.05. Preparation is untimed; the timed
// part is `--steps` steps, neighbour-list rebuilds included.
//
//   build/bin/bench_engine --threads 1             particle-steps/s of one thread
//   build/bin/bench_engine --threads 2 --scaling   1 and 2 threads in one run, the speed-up, and
//                                                  the ceiling the machine allows (see below)
//
// --lammps-data FILE writes the prepared packing (before the timed shear) as a LAMMPS data file,
// so that LAMMPS shears the same state: `make bench` (scripts/bench.sh) pairs the two in one run.

#include <CLI/CLI.hpp>
#include <omp.h>
#include <algorithm>
#include <chrono>
#include <vector>
#include <cstdio>
#include <fstream>
#include <string>

#include "dem/Observables.h"
#include "dem/RandomPlacement.h"
#include "dem/Relaxation.h"
#include "dem/Simulation.h"
#include "dem/SpatialOrder.h"
#include "dem/ThreadPinning.h"
#include "interchange/LammpsData.h"

int main(int argc, char** argv) {
  using namespace fj::dem;
  CLI::App app{"Engine benchmark: particle-steps per second under oscillatory shear"};
  std::size_t n = 4000;
  double phi = 0.87, mu = 0.01, gamma0 = 1e-3, omega = 1e-3, dt = 0.05, skin = 0.3;
  std::uint64_t steps = 20000, prep_steps = 20000, seed = 9876, measure_every = 100;
  int threads = 1;
  bool scaling = false;
  int repeat = 3;
  std::string lammps_data;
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
  app.add_option("--lammps-data", lammps_data,
                 "also write the prepared packing, before the timed shear, as a LAMMPS data file "
                 "(for LAMMPS to shear the same state: bench/lammps/in.shear.lmp)");
  CLI11_PARSE(app, argc, argv);

  // Preparation of `count` disks (not timed): random placement at phi, frictionless damped
  // relaxation, then renumbered in spatial order, as the generate stage saves its states
  // (protocol/Generate.cpp): the threads' shares of the box then have the shortest borders.
  auto prepared = [&](std::size_t count, int k) {
    Simulation prep(random_placement(count, phi, seed), ContactLaw{}, ShearProtocol{},
                    {dt, skin, k});
    prep.run(prep_steps);
    SystemState s = sorted_by_cells(prep.state());
    s.time_origin = 0.0;
    s.step = 0;
    return s;
  };
  const SystemState packed = prepared(n, threads);
  if (!lammps_data.empty()) {
    std::ofstream out(lammps_data);
    fj::interchange::write_lammps_data(packed, out);
    if (!out.flush()) {
      std::fprintf(stderr, "bench_engine: cannot write %s\n", lammps_data.c_str());
      return 1;
    }
  }

  ContactLaw law;
  law.mu = mu;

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

  // The ceiling of the speed-up on this machine: the same engine on independent data, `k`
  // one-thread Simulations of n/k disks at once, one per pinned thread. No shared data and no
  // barriers, and the same cache footprint per thread as the k-thread run of n disks: what a
  // perfect parallelisation could get. (Plain arithmetic is no bound here: it scales by 2.0 even
  // when the engine's memory traffic does not.)
  SystemState part_state;
  auto independent = [&](int k) {
    const std::size_t part = n / static_cast<std::size_t>(k) / 2 * 2;  // placement needs it even
    if (part_state.particles.size() != part) part_state = prepared(part, 1);  // once, as `packed`
    double slowest = 0.0;
#pragma omp parallel num_threads(k) reduction(max : slowest)
    {
      fj::dem::pin_this_thread(omp_get_thread_num());
      Simulation sim(part_state, law, ShearProtocol{gamma0, omega}, {dt, skin, 1});
      sim.run(100, 1);
#pragma omp barrier
      const auto t0 = std::chrono::steady_clock::now();
      sim.run(steps, measure_every);
      slowest = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return static_cast<double>(part) * k * static_cast<double>(steps) / slowest;
  };

  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  // With --scaling both counts run pinned (a team of several threads pins itself, see
  // ThreadPinning.h; the one-thread runs are pinned here too), so that the speed-up compares
  // like with like. Without --scaling a single thread runs as the scheduler places it.
  if (scaling) fj::dem::pin_this_thread(0);
  // Interleaved, so that the runs of one round see the same machine load; the speed-up is the
  // median over rounds of each round's own ratio.
  std::vector<double> one, many, ratio, ceiling;
  for (int r = 0; r < repeat; ++r) {
    if (scaling) one.push_back(timed(1, false));
    many.push_back(timed(threads, r == 0));
    if (!scaling) continue;
    ratio.push_back(many.back() / one.back());
    ceiling.push_back(independent(threads) / one.back());
  }
  std::printf("runs: %d (median reported)\n", repeat);
  if (scaling) {
    std::printf("particle-steps/s (1 thread): %.4e\n", median(one));
    std::printf("particle-steps/s (%d threads): %.4e\n", threads, median(many));
    std::printf("speed-up: %.2f\n", median(ratio));
    std::printf("ceiling (%d independent systems of N/%d, one per thread): %.2f\n", threads,
                threads, median(ceiling));
    return 0;
  }
  std::printf("particle-steps/s: %.4e\n", median(many));
  return 0;
}
