// What it costs to hand cache lines from one core to the other and back, as a 2-thread engine
// step does at the border of the threads' strips: each thread writes its own lines, a barrier,
// each reads the other's, a barrier. Prints TSC cycles per round for several line counts and
// the cost per line (the slope), which README's Performance section sets against the engine's
// 2-thread loss.
//
//   build/bin/bench_line_handoff

#include <CLI/CLI.hpp>
#include <omp.h>
#include <x86intrin.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "dem/ThreadPinning.h"

namespace {

// Best of `repeat` runs of `rounds` rounds, in TSC cycles per round.
double cycles_per_round(int lines, int rounds, int repeat) {
  constexpr int kDoublesPerLine = 8;
  struct alignas(64) Line {
    double value[kDoublesPerLine];
  };
  std::vector<Line> a(static_cast<std::size_t>(std::max(lines, 1)));
  std::vector<Line> b(a.size());
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    std::uint64_t t0 = 0, t1 = 0;
    double sink = 0.0;
#pragma omp parallel num_threads(2) reduction(+ : sink)
    {
      const int t = omp_get_thread_num();
      fj::dem::pin_this_thread(t);
      Line* mine = t == 0 ? a.data() : b.data();
      const Line* theirs = t == 0 ? b.data() : a.data();
#pragma omp barrier
      if (t == 0) t0 = __rdtsc();
      for (int k = 0; k < rounds; ++k) {
        for (int l = 0; l < lines; ++l) mine[l].value[0] += 1.0;  // the owner updates its lines
#pragma omp barrier
        for (int l = 0; l < lines; ++l) sink += theirs[l].value[0];  // the other reads them
#pragma omp barrier
      }
      if (t == 0) t1 = __rdtsc();
    }
    if (sink == -1.0) std::puts("");  // keeps the reads
    best = std::min(best, static_cast<double>(t1 - t0) / rounds);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Cost of handing cache lines between two pinned threads, per round and per line"};
  int rounds = 20000, repeat = 5;
  app.add_option("--rounds", rounds, "rounds per run")->check(CLI::PositiveNumber);
  app.add_option("--repeat", repeat, "runs; the best is reported")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  const double base = cycles_per_round(0, rounds, repeat);
  std::printf("lines each way   TSC cycles per round (two barriers included)\n");
  std::printf("%14d   %.0f\n", 0, base);
  double slope = 0.0;
  for (int lines : {40, 160, 320, 640}) {
    const double c = cycles_per_round(lines, rounds, repeat);
    std::printf("%14d   %.0f\n", lines, c);
    slope = (c - base) / lines;
  }
  std::printf("TSC cycles per line handed over and back: %.0f\n", slope);
  return 0;
}
