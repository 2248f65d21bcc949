#include "dem/Relaxation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem/Observables.h"

namespace fj::dem {

const char* to_string(RelaxMethod m) { return m == RelaxMethod::kFire ? "fire" : "dynamics"; }

namespace {

[[noreturn]] void not_relaxed(const Simulation& sim, const RelaxSettings& settings,
                              const RestMeasure& last, double temperature) {
  std::ostringstream msg;
  msg << "relaxation (" << to_string(settings.method) << ") at phi = " << packing_fraction(sim)
      << " did not reach ";
  if (settings.method == RelaxMethod::kFire)
    msg << "mechanical rest within " << settings.max_steps << " FIRE iterations";
  else
    msg << "T < " << settings.criteria.temperature_threshold
        << (settings.mechanical_rest ? " and mechanical rest" : "") << " within "
        << settings.max_steps << " steps (t = "
        << static_cast<double>(settings.max_steps) * sim.settings().dt << ")";
  msg << ": T = " << temperature << " at the last step";
  if (settings.mechanical_rest)
    msg << ", static force ratio " << last.force_ratio << " (tolerance "
        << settings.criteria.force_tolerance << "), P = " << last.pressure << " (floor "
        << settings.criteria.pressure_floor << ")";
  throw RelaxationError(msg.str());
}

std::uint64_t steps_of(double time, double dt) {
  return static_cast<std::uint64_t>(std::max(1.0, std::ceil(time / dt)));
}

// FIRE from rest until the rule of rest holds, tested every check_interval iterations once
// min_time is done; the state it leaves is halted.
RelaxResult relax_by_fire(Simulation& sim, const RelaxSettings& settings) {
  if (!settings.mechanical_rest)
    throw std::invalid_argument("relax: the method fire needs the rule of rest (relax.rule = rest)");
  const double dt = sim.settings().dt;
  const std::uint64_t min_steps = steps_of(settings.min_time, dt);
  const std::uint64_t check = steps_of(settings.check_interval, dt);
  const std::uint64_t cap = settings.max_steps;
  const RestCriteria& rest_criteria = settings.criteria;
  sim.halt();
  FireState state = fire_start(settings.fire, dt);
  std::uint64_t k = 0, reported = 0;
  RestMeasure last{};
  while (k < cap) {
    const std::uint64_t todo = std::min(std::max(check, min_steps > k ? min_steps - k : 0), cap - k);
    sim.fire(state, settings.fire, todo);
    k += todo;
    last = measure_rest(sim.state(), sim.law());
    last.temperature = 0.0;  // FIRE's velocities are not a temperature; halted below
    if (settings.progress && settings.report_every && k - reported >= settings.report_every) {
      settings.progress(k, last.force_ratio);
      reported = k;
    }
    if (at_rest(last, rest_criteria)) {
      sim.halt();
      return RelaxResult{k, 0.0, last, classify(last, rest_criteria)};
    }
  }
  not_relaxed(sim, settings, last, 0.0);
}

RelaxResult relax_by_dynamics(Simulation& sim, const RelaxSettings& settings) {
  const std::size_t n = sim.particles().size();
  const double dt = sim.settings().dt;
  // Stop at the first step k with k dt >= min_time and T < T_th.
  const auto min_steps =
      static_cast<std::uint64_t>(std::max(1.0, std::ceil(settings.min_time / dt)));
  const std::uint64_t cap = settings.max_steps;
  const std::uint64_t chunk = settings.report_every ? settings.report_every : cap;
  const double threshold = settings.criteria.temperature_threshold;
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
  const RestCriteria& rest_criteria = settings.criteria;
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
  not_relaxed(sim, settings, last, temperature(sim.sample(), n));
}

}  // namespace

RelaxResult relax(Simulation& sim, const RelaxSettings& settings) {
  return settings.method == RelaxMethod::kFire ? relax_by_fire(sim, settings)
                                               : relax_by_dynamics(sim, settings);
}

void relax_for(Simulation& sim, const RelaxSettings& settings, double time) {
  const std::uint64_t steps = static_cast<std::uint64_t>(std::ceil(time / sim.settings().dt));
  if (settings.method == RelaxMethod::kDynamics) {
    sim.run(steps);
    return;
  }
  sim.halt();
  FireState state = fire_start(settings.fire, sim.settings().dt);
  sim.fire(state, settings.fire, steps);
  sim.halt();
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
