#include "protocol/ShearRun.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem/Observables.h"

namespace fj::protocol {

ShearRecord shear(const dem::SystemState& start, const ShearSpec& spec,
                  const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
  if (!(spec.omega > 0.0) || !(spec.gamma0 > 0.0) || spec.cycles < 1 || spec.sample_every < 1)
    throw std::invalid_argument("shear: need omega > 0, gamma0 > 0, cycles >= 1, sample_every >= 1");
  dem::SystemState s = start;
  s.time_origin = 0.0;
  s.step = 0;
  s.box.strain = 0.0;
  dem::Simulation sim(s, spec.law, dem::ShearProtocol{spec.gamma0, spec.omega}, spec.integrator);

  ShearRecord r;
  const double period = 2.0 * std::numbers::pi / spec.omega;
  r.steps_per_cycle = static_cast<std::uint64_t>(std::llround(period / spec.integrator.dt));
  // A few samples past the last cycle's end, so that an integration rule with end corrections
  // (analysis/Moduli.h) has the points it needs around it.
  const std::uint64_t total =
      r.steps_per_cycle * static_cast<std::uint64_t>(spec.cycles) + 3 * spec.sample_every + 1;
  const double L = sim.box().L;

  auto record = [&](const dem::StepSample& m) {
    const dem::StressTensor sigma = dem::stress(m, L);
    r.time.push_back(m.time);
    r.strain.push_back(m.strain);
    r.shear_stress.push_back(sigma.xy);
    r.pressure.push_back(sigma.pressure());
    r.sliding_fraction.push_back(dem::sliding_fraction(m));
  };
  auto record_cycle = [&]() {
    const dem::SystemState now = sim.state();
    const dem::Coordination z = dem::coordination(now, spec.law.frictional());
    r.cycle_end_time.push_back(sim.time());
    r.z.push_back(z.without_rattlers);
    r.z_raw.push_back(z.raw);
  };

  // Step n evaluates forces at t_n; its sample describes t_n. Samples are taken at the steps
  // n = 0, k, 2k, ... (k = sample_every); the steps in between run as one batch (one parallel
  // region), cut at cycle ends, where Z is recorded.
  const std::uint64_t every = spec.sample_every, spc = r.steps_per_cycle;
  const auto cycles = static_cast<std::size_t>(spec.cycles);
  std::uint64_t n = 0, reported = 0;
  auto after_steps = [&]() {
    if (n % spc == 0 && r.z.size() < cycles) record_cycle();
    if (progress && n - reported >= 10000) progress(reported = n, total);
  };
  while (n < total) {
    if (n % every == 0) {
      sim.step(true);
      record(sim.sample());
      ++n;
    } else {
      const std::uint64_t next_sample = (n / every + 1) * every;
      const std::uint64_t next_cycle_end = (n / spc + 1) * spc;
      const std::uint64_t batch = std::min({next_sample, next_cycle_end, total}) - n;
      sim.run(batch);
      n += batch;
    }
    after_steps();
  }
  r.final_state = sim.state();
  return r;
}

}  // namespace fj::protocol
