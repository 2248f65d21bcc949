#include "dem/Relaxation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem/Observables.h"

namespace fj::dem {

RelaxResult relax(Simulation& sim, const RelaxSettings& settings) {
  const std::size_t n = sim.particles().size();
  const double dt = sim.settings().dt;
  // Stop at the first step k with k dt >= min_time and T < T_th.
  const auto min_steps =
      static_cast<std::uint64_t>(std::max(1.0, std::ceil(settings.min_time / dt)));
  const std::uint64_t cap = settings.max_steps;
  const std::uint64_t chunk = settings.report_every ? settings.report_every : cap;
  const double threshold = settings.temperature_threshold;
  auto cold = [n, threshold](const StepSample& m) { return temperature(m, n) < threshold; };
  auto report = [&](std::uint64_t k) {
    if (settings.progress && settings.report_every) settings.progress(k, temperature(sim.sample(), n));
  };
  std::uint64_t k = 0;
  while (k + 1 < min_steps && k < cap) {  // these steps may not end the relaxation
    const std::uint64_t todo = std::min({chunk, min_steps - 1 - k, cap - k});
    sim.run(todo);
    k += todo;
    report(k);
  }
  const RestCriteria rest_criteria = criteria(settings);
  const auto check_steps =
      static_cast<std::uint64_t>(std::max(1.0, std::ceil(settings.check_interval / dt)));
  auto result = [&](const RestMeasure& m) {
    return RelaxResult{k, temperature(sim.sample(), n), m, classify(m, rest_criteria)};
  };
  RestMeasure last{};
  while (k < cap) {
    k += sim.run_until(std::min(chunk, cap - k), 0, cold);
    if (!cold(sim.sample())) {
      report(k);
      continue;
    }
    if (!settings.mechanical_rest) return result(measure_rest(sim.state(), sim.law()));
    // Cold: test the static forces every check_interval until at rest (or warm again).
    while (k < cap && cold(sim.sample())) {
      last = measure_rest(sim.state(), sim.law());
      if (at_rest(last, rest_criteria)) return result(last);
      const std::uint64_t todo = std::min(check_steps, cap - k);
      sim.run(todo);
      if ((k + todo) / chunk != k / chunk) report(k + todo);
      k += todo;
    }
  }
  std::ostringstream msg;
  msg << "relaxation did not reach T < " << settings.temperature_threshold
      << (settings.mechanical_rest ? " and mechanical rest" : "") << " within "
      << settings.max_steps << " steps (t = " << static_cast<double>(settings.max_steps) * dt
      << "): T = " << temperature(sim.sample(), n) << " at the last step";
  if (settings.mechanical_rest)
    msg << ", static force ratio " << last.force_ratio << " (tolerance "
        << settings.force_tolerance << "), P = " << last.pressure;
  throw RelaxationError(msg.str());
}

double packing_fraction(const Simulation& sim) {
  return sim.particles().disk_area() / sim.box().area();
}

void compress_to(Simulation& sim, double phi_new) {
  if (!(phi_new > 0.0 && phi_new < 1.0))
    throw std::invalid_argument("packing fraction must be in (0, 1)");
  sim.rescale(std::sqrt(packing_fraction(sim) / phi_new));
}

}  // namespace fj::dem
